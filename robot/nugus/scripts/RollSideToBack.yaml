# SPDX-License-Identifier: MIT
# RollSideToBack for the simulated NUgus: from a side, arms forward and a little out and the legs back 1.16 rad,
# then the arms swing back and the legs straighten, which rolls it onto its back; it settles for 0.3 s before
# skill/GetUp classifies again and plays StandUpBack. From a seeded random search in the simulator
# (module/skill/GetUp/tools/sidesearch.py 1 30 1 10: the hand-set roll and 29 candidates drawn in ranges, scored
# on getup_trial's left and right seeds 1-10); the pick stood 20 of 20 there, 40 of 40 on seeds 11-30 and 60 of 60
# on seeds 31-60 (left and right together).
frames:
  - duration: 0.21
    targets:
      - { servo: R_SHOULDER_PITCH, position: 0.1120, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 0.1120, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.5890, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.5890, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: 1.1630, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: 1.1630, gain: 1.0 }
      - { servo: R_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: -0.0100, gain: 1.0 }
  - duration: 0.58
    targets:
      - { servo: R_SHOULDER_PITCH, position: 0.1120, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 0.1120, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.5890, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.5890, gain: 1.0 }
      - { servo: R_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: L_ELBOW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_YAW, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: 1.1630, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: 1.1630, gain: 1.0 }
      - { servo: R_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: L_KNEE, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: 0.0000, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: -0.0100, gain: 1.0 }
  - duration: 0.50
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
  - duration: 0.30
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
