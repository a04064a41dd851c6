# SPDX-License-Identifier: MIT
# Kick with the right foot: shift the torso over the left foot, lift and draw back the right foot, swing it
# through the ball in front of it, retract, set it down, return to the walk's stand pose. Leg angles from the
# leg IK of sole targets (torso 0.41 m high, 11.5 cm over the left sole; swing from 6 cm behind to 16 cm ahead
# at 4-5 cm height), timed in the simulator. KickLeft.yaml is its mirror image.
frames:
  - duration: 1.0
    targets:
      - { servo: R_SHOULDER_PITCH, position: 1.7000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 1.7000, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.2000, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.2000, gain: 1.0 }
      - { servo: R_ELBOW, position: -0.7000, gain: 1.0 }
      - { servo: L_ELBOW, position: -0.7000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: -0.1265, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0228, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.5358, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.1070, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -0.9434, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1222, gain: 1.0 }
      - { servo: R_KNEE, position: 1.2175, gain: 1.0 }
      - { servo: L_KNEE, position: 1.6741, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.5183, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.7626, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.5491, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.1094, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.0000, gain: 1.0 }
  - duration: 0.6
    targets:
      - { servo: R_HIP_YAW, position: -0.1682, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0228, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.6673, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.1070, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -0.6715, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1222, gain: 1.0 }
      - { servo: R_KNEE, position: 1.5054, gain: 1.0 }
      - { servo: L_KNEE, position: 1.6741, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -1.1017, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.7626, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.6850, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.1094, gain: 1.0 }
  - duration: 0.2
    targets:
      - { servo: R_SHOULDER_PITCH, position: 3.0000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: -0.5000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: -0.1740, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0228, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.6836, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.1070, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -1.6425, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1222, gain: 1.0 }
      - { servo: R_KNEE, position: 0.9634, gain: 1.0 }
      - { servo: L_KNEE, position: 1.6741, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: 0.4076, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.7626, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.7000, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.1094, gain: 1.0 }
  - duration: 0.4
    targets:
      - { servo: R_SHOULDER_PITCH, position: 1.7000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 1.7000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: -0.1444, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0228, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.5953, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.1070, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -1.0989, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1222, gain: 1.0 }
      - { servo: R_KNEE, position: 1.5286, gain: 1.0 }
      - { servo: L_KNEE, position: 1.6741, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.6835, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.7626, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.6105, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.1094, gain: 1.0 }
  - duration: 0.4
    targets:
      - { servo: R_HIP_YAW, position: -0.1265, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0228, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.5358, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.1070, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -0.9434, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1222, gain: 1.0 }
      - { servo: R_KNEE, position: 1.2175, gain: 1.0 }
      - { servo: L_KNEE, position: 1.6741, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.5183, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.7626, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.5491, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.1094, gain: 1.0 }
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
