# SPDX-License-Identifier: MIT
# RollSideToBack for the simulated NUgus: from a side, arms forward, legs back and head back roll the robot onto
# its back, then arms down along the body and legs straight for StandUpBack, which skill/GetUp plays next.
# Set by hand in the simulator (lib/sim); arms behind the torso instead did not roll it.
frames:
  - duration: 0.3
    targets:
      - { servo: R_SHOULDER_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.1500, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.1500, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: 1.2000, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: 1.2000, gain: 1.0 }
      - { servo: R_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: -0.6000, gain: 1.0 }
  - duration: 0.6
    targets:
      - { servo: R_SHOULDER_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.1500, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.1500, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: 1.2000, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: 1.2000, gain: 1.0 }
      - { servo: R_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: -0.6000, gain: 1.0 }
  - duration: 0.6
    targets:
      - { servo: R_SHOULDER_PITCH, position: 3.1400, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 3.1400, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.1500, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.1500, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.0000, gain: 1.0 }
