# SPDX-License-Identifier: MIT
# Stand in the walk engine's parked pose (feet at step width, torso 0.44 m over the soles, 12 deg lean),
# arms beside the torso. Leg angles from the leg IK of that pose, so a walk starts from it without a jump.
frames:
  - duration: 1.0
    targets:
      - { servo: R_SHOULDER_PITCH, position: 1.7000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 1.7000, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.2000, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.2000, gain: 1.0 }
      - { servo: R_ELBOW, position: -0.7000, gain: 1.0 }
      - { servo: L_ELBOW, position: -0.7000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: -0.0477, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0477, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.2205, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.2205, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -0.9541, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -0.9541, gain: 1.0 }
      - { servo: R_KNEE, position: 1.3639, gain: 1.0 }
      - { servo: L_KNEE, position: 1.3639, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.6245, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.6245, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.2255, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: -0.2255, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.0000, gain: 1.0 }
