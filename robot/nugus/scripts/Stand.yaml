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
      - { servo: R_HIP_YAW, position: -0.0690, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0690, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.2211, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.2211, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -1.0406, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.0406, gain: 1.0 }
      - { servo: R_KNEE, position: 1.2645, gain: 1.0 }
      - { servo: L_KNEE, position: 1.2645, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.5293, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.5293, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.2315, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: -0.2315, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.0000, gain: 1.0 }
