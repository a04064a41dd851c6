# SPDX-License-Identifier: MIT
# Kick with the right foot: shift the torso over the left foot, lift the right foot and wind it up far behind
# (hip pitch -0.33), swing it through a ball 0.22 m in front of the sole, retract slowly (a fast retract spins the
# stance foot), set it down, return to the walk's stand pose. Shift, retract, set-down and return angles are the
# leg IK of sole targets (torso 0.40 m high and 10 cm over the left sole). The wind-up and swing angles and times
# come from a seeded random search (150 candidates) in the simulator: the swing frame asks for more than the hip
# can do in 0.05 s, so the leg swings at the torque limit the whole way from the wind-up; the ball rolls about
# 2.6 m. The stance leg then got 0.16 rad of forward lean in the first five frames (ankle pitch -0.16, hip pitch
# +0.16: the robot tilts forward over the stance ankle, the torso keeps its attitude) from a sweep of that lean
# against a 3x3 grid of ball placements within +-3 cm of the nominal ball (skill_KickPlacement_slow): without it
# a ball 3 cm nearer or further went 1.0-1.4 m; with it every placement goes 2.9 m or more; 0.25 falls.
# KickLeft.yaml is its mirror image.
frames:
  - duration: 1.0
    targets:
      - { servo: R_SHOULDER_PITCH, position: 1.7000, gain: 1.0 }
      - { servo: L_SHOULDER_PITCH, position: 1.7000, gain: 1.0 }
      - { servo: R_SHOULDER_ROLL, position: -0.2000, gain: 1.0 }
      - { servo: L_SHOULDER_ROLL, position: 0.2000, gain: 1.0 }
      - { servo: R_ELBOW, position: -0.7000, gain: 1.0 }
      - { servo: L_ELBOW, position: -0.7000, gain: 1.0 }
      - { servo: R_HIP_YAW, position: -0.1733, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0142, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.5121, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.0462, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -1.1268, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1076, gain: 1.0 }
      - { servo: R_KNEE, position: 1.3649, gain: 1.0 }
      - { servo: L_KNEE, position: 1.7642, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.5814, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.9547, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.5382, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0484, gain: 1.0 }
      - { servo: HEAD_YAW, position: 0.0000, gain: 1.0 }
      - { servo: HEAD_PITCH, position: 0.0000, gain: 1.0 }
  - duration: 0.947
    targets:
      - { servo: R_HIP_YAW, position: -0.2225, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0142, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.6234, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.0462, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -0.3267, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1076, gain: 1.0 }
      - { servo: R_KNEE, position: 1.3971, gain: 1.0 }
      - { servo: L_KNEE, position: 1.7642, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -1.1136, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.9547, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.6569, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0484, gain: 1.0 }
  - duration: 0.05
    targets:
      - { servo: R_HIP_YAW, position: -0.2318, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0142, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.6427, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.0462, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -2.1538, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1076, gain: 1.0 }
      - { servo: R_KNEE, position: 2.1643, gain: 1.0 }
      - { servo: L_KNEE, position: 1.7642, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.5794, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.9547, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.6776, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0484, gain: 1.0 }
  - duration: 0.8
    targets:
      - { servo: R_HIP_YAW, position: -0.1984, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0142, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.5710, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.0462, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -1.2733, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1076, gain: 1.0 }
      - { servo: R_KNEE, position: 1.6486, gain: 1.0 }
      - { servo: L_KNEE, position: 1.7642, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.7314, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.9547, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.6009, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0484, gain: 1.0 }
  - duration: 0.6
    targets:
      - { servo: R_HIP_YAW, position: -0.1733, gain: 1.0 }
      - { servo: L_HIP_YAW, position: -0.0142, gain: 1.0 }
      - { servo: R_HIP_ROLL, position: -0.5121, gain: 1.0 }
      - { servo: L_HIP_ROLL, position: -0.0462, gain: 1.0 }
      - { servo: R_HIP_PITCH, position: -1.1268, gain: 1.0 }
      - { servo: L_HIP_PITCH, position: -1.1076, gain: 1.0 }
      - { servo: R_KNEE, position: 1.3649, gain: 1.0 }
      - { servo: L_KNEE, position: 1.7642, gain: 1.0 }
      - { servo: R_ANKLE_PITCH, position: -0.5814, gain: 1.0 }
      - { servo: L_ANKLE_PITCH, position: -0.9547, gain: 1.0 }
      - { servo: R_ANKLE_ROLL, position: 0.5382, gain: 1.0 }
      - { servo: L_ANKLE_ROLL, position: 0.0484, gain: 1.0 }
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
