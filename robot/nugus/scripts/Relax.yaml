# SPDX-License-Identifier: MIT
# Relax: every servo limp (torque 0), e.g. while someone holds the robot upside down.
frames:
  - duration: 0.5
    targets:
      - { servo: R_SHOULDER_PITCH, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_SHOULDER_PITCH, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: R_SHOULDER_ROLL, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: R_ELBOW, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_ELBOW, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: R_HIP_YAW, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_HIP_YAW, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: R_HIP_ROLL, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_HIP_ROLL, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: R_HIP_PITCH, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_HIP_PITCH, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: R_KNEE, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_KNEE, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: HEAD_YAW, position: 0.0, gain: 0.0, torque: 0.0 }
      - { servo: HEAD_PITCH, position: 0.0, gain: 0.0, torque: 0.0 }
