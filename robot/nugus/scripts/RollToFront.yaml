# SPDX-License-Identifier: MIT
# RollToFront, FIRST DRAFT, NOT TUNED (docs/motion.md): from a side, arms and hips swing forward so the robot
# topples onto its front; skill/GetUp plays it before the front get-up.
frames:
  - duration: 0.6
    targets:
      - { servo: R_SHOULDER_PITCH, position: -0.3000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: -0.3000, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.1000, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.1000, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.0000, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -1.6000, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.6000, gain: 1.0 }
      - { servo: R_KNEE, position: 0.6000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.6000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: -0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.8000, gain: 1.0 }
  - duration: 0.6
    targets:
      - { servo: R_SHOULDER_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.1500, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.1500, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.0000, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -1.6000, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.6000, gain: 1.0 }
      - { servo: R_KNEE, position: 0.6000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.6000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: -0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.0000, gain: 1.0 }
