# SPDX-License-Identifier: MIT
# Stilts servo table (a test robot): servo order is the row order; the neck comes first on purpose.
encoder:
  counts_per_revolution: 1024 # 10-bit encoder; the resolution follows (2 pi / 1024 rad per count)
  zero_count: 512

calibration_defaults:
  direction: 1
  offset: 0.0 # rad

models:
  toy-servo:
    stall_torque: 6.0 # N m
    max_velocity: 6.0 # rad/s
    sim: { kp: 25.0, kd: 0.6, force_limit: 6.0, armature: 0.005, damping: 0.05, frictionloss: 0.0 }

servos:
  - { id: 0, name: NECK,        joint: neck_pan, model: toy-servo, lower: -1.2, upper: 1.2, mirror_sign: 1, bus_id: 1 }
  - { id: 1, name: LEFT_HIP,    joint: l_hip,    model: toy-servo, lower: -1.5, upper: 1.0, mirror: RIGHT_HIP, mirror_sign: 1, bus_id: 2 }
  - { id: 2, name: LEFT_KNEE,   joint: l_knee,   model: toy-servo, lower: 0.0,  upper: 2.0, mirror: RIGHT_KNEE, mirror_sign: 1, bus_id: 3 }
  - { id: 3, name: LEFT_ANKLE,  joint: l_ankle,  model: toy-servo, lower: -1.0, upper: 1.0, mirror: RIGHT_ANKLE, mirror_sign: 1, bus_id: 4 }
  - { id: 4, name: RIGHT_HIP,   joint: r_hip,    model: toy-servo, lower: -1.5, upper: 1.0, mirror: LEFT_HIP, mirror_sign: 1, bus_id: 5 }
  - { id: 5, name: RIGHT_KNEE,  joint: r_knee,   model: toy-servo, lower: 0.0,  upper: 2.0, mirror: LEFT_KNEE, mirror_sign: 1, bus_id: 6 }
  - { id: 6, name: RIGHT_ANKLE, joint: r_ankle,  model: toy-servo, lower: -1.0, upper: 1.0, mirror: LEFT_ANKLE, mirror_sign: 1, bus_id: 7 }
