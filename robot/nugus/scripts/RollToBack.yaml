# SPDX-License-Identifier: MIT
# RollToBack for the simulated NUgus: from the front, the right arm reaches up past the head and out while the left
# arm swings back, the right leg spreads and the head turns, which tips the robot over onto its side (frames 1-2);
# then as RollSideToBack (arms forward, legs back, head back) it rolls onto its back and straightens out for
# StandUpBack. skill/GetUp plays it before StandUpBack. Frame 1 comes from a seeded random search in the simulator
# (lib/sim; 9 of 10 of skill_GetUp_slow's seeds, 7 of 10 on seeds 11-20), the rest was set by hand.
frames:
  - duration: 0.31
    targets:
      - { servo: R_SHOULDER_PITCH, position: 0.6380, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: -0.4370, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -1.5270, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: -0.2450, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -1.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.2670, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -0.4200, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -0.4200, gain: 1.0 }
      - { servo: R_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 1.5000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.0000, gain: 1.0 }
  - duration: 0.5
    targets:
      - { servo: R_SHOULDER_PITCH, position: 0.6380, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: -0.4370, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -1.5270, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: -0.2450, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -1.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.2670, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -0.4200, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -0.4200, gain: 1.0 }
      - { servo: R_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 1.5000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.0000, gain: 1.0 }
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
