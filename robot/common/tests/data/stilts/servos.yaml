# SPDX-License-Identifier: MIT
# Stilts servo table (a test robot): servo order is the row order; the neck comes first on purpose.
encoder:
  counts_per_revolution: 1024 # 10-bit encoder; the resolution follows (2 pi / 1024 rad per count)
  zero_count: 512

models:
  toy-servo:
    stall_torque: 6.0 # N m
    max_velocity: 6.0 # rad/s
    sim: { kp: 25.0, kd: 0.6, force_limit: 6.0, armature: 0.005, damping: 0.05, frictionloss: 0.0 }

servos:
  - { name: NECK,        joint: neck_pan, model: toy-servo, lower: -1.2, upper: 1.2 }
  - { name: LEFT_HIP,    joint: l_hip,    model: toy-servo, lower: -1.5, upper: 1.0, mirror: RIGHT_HIP }
  - { name: LEFT_KNEE,   joint: l_knee,   model: toy-servo, lower: 0.0,  upper: 2.0, mirror: RIGHT_KNEE }
  - { name: LEFT_ANKLE,  joint: l_ankle,  model: toy-servo, lower: -1.0, upper: 1.0, mirror: RIGHT_ANKLE }
  - { name: RIGHT_HIP,   joint: r_hip,    model: toy-servo, lower: -1.5, upper: 1.0, mirror: LEFT_HIP }
  - { name: RIGHT_KNEE,  joint: r_knee,   model: toy-servo, lower: 0.0,  upper: 2.0, mirror: LEFT_KNEE }
  - { name: RIGHT_ANKLE, joint: r_ankle,  model: toy-servo, lower: -1.0, upper: 1.0, mirror: LEFT_ANKLE }
