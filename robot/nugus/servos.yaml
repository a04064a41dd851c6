# SPDX-License-Identifier: MIT
# NUgus servo table: ServoID order (NUbots shared/utility/input/ServoID.hpp), the URDF joint each servo drives,
# servo model, position limits and sign rules. Angles are URDF joint angles in radians (scripts, walk and the
# simulator use the same numbers). Sources and reasoning for each number: robot/nugus/README.md.
# The C++ table in include/kestrel/nugus/ServoTable.hpp holds the same values; a test keeps them equal.

encoder:
  counts_per_revolution: 4096       # Dynamixel MX and X series, 12-bit absolute encoder
  resolution: 0.0015339807878856412 # rad per count (2 pi / 4096)
  zero_count: 2048                  # count at joint angle 0 (Dynamixel centre position)

# angle = direction * (count - zero_count) * resolution + offset. direction and offset are per-robot calibration
# values (hardware config); the defaults below are the identity mapping.
calibration_defaults:
  direction: 1
  offset: 0.0 # rad

# stall_torque, max_velocity: N m, rad/s at 14.8 V. sim: the simulated servo (a PD actuator whose output is clamped
# to force_limit) with the joint's passive dynamics: kp N m/rad, kd N m s/rad, force_limit N m, armature kg m^2
# (reflected rotor inertia), damping N m s/rad (passive, acts when limp too), frictionloss N m. The PD gains, effort
# limits and armature are mjlab's nugus_constants.py (motion.md §1.7); the XH540 uses the MX-106 numbers as mjlab
# does; the small passive damping keeps a limp joint from swinging.
models:
  MX-64:      # Webots PROTO, datasheet
    stall_torque: 7.3
    max_velocity: 8.17
    sim: { kp: 31.16, kd: 0.678, force_limit: 6.16, armature: 0.01195, damping: 0.05, frictionloss: 0.0 }
  MX-106:     # Webots PROTO, datasheet
    stall_torque: 10.0
    max_velocity: 5.76
    sim: { kp: 56.05, kd: 1.655, force_limit: 11.09, armature: 0.0266, damping: 0.05, frictionloss: 0.0 }
  XH540-W270: # datasheet, unverified
    stall_torque: 12.9
    max_velocity: 6.0
    sim: { kp: 56.05, kd: 1.655, force_limit: 11.09, armature: 0.0266, damping: 0.05, frictionloss: 0.0 }

# mirror: the servo on the other side (itself for the head); mirror_sign: q_mirror = mirror_sign * q for a pose
# reflected through the sagittal (x-z) plane. All URDF axes point the same way on both sides, so yaw and roll
# joints flip sign and pitch joints keep it. Limits obey the same rule: lower_mirror = min(s lower, s upper).
# bus_id: Dynamixel bus ID, ServoID + 1 (NUbots convention, unverified on a real robot).
servos:
  - { id: 0,  name: R_SHOULDER_PITCH, joint: right_shoulder_pitch, model: MX-64,      lower: -2.0,  upper: 3.14,  mirror: L_SHOULDER_PITCH, mirror_sign: 1,  bus_id: 1 }
  - { id: 1,  name: L_SHOULDER_PITCH, joint: left_shoulder_pitch,  model: MX-64,      lower: -2.0,  upper: 3.14,  mirror: R_SHOULDER_PITCH, mirror_sign: 1,  bus_id: 2 }
  - { id: 2,  name: R_SHOULDER_ROLL,  joint: right_shoulder_roll,  model: MX-64,      lower: -2.0,  upper: 0.5,   mirror: L_SHOULDER_ROLL,  mirror_sign: -1, bus_id: 3 }
  - { id: 3,  name: L_SHOULDER_ROLL,  joint: left_shoulder_roll,   model: MX-64,      lower: -0.5,  upper: 2.0,   mirror: R_SHOULDER_ROLL,  mirror_sign: -1, bus_id: 4 }
  - { id: 4,  name: R_ELBOW,          joint: right_elbow_pitch,    model: MX-64,      lower: -2.8,  upper: 0.0,   mirror: L_ELBOW,          mirror_sign: 1,  bus_id: 5 }
  - { id: 5,  name: L_ELBOW,          joint: left_elbow_pitch,     model: MX-64,      lower: -2.8,  upper: 0.0,   mirror: R_ELBOW,          mirror_sign: 1,  bus_id: 6 }
  - { id: 6,  name: R_HIP_YAW,        joint: right_hip_yaw,        model: MX-106,     lower: -1.0,  upper: 1.0,   mirror: L_HIP_YAW,        mirror_sign: -1, bus_id: 7 }
  - { id: 7,  name: L_HIP_YAW,        joint: left_hip_yaw,         model: MX-106,     lower: -1.0,  upper: 1.0,   mirror: R_HIP_YAW,        mirror_sign: -1, bus_id: 8 }
  - { id: 8,  name: R_HIP_ROLL,       joint: right_hip_roll,       model: XH540-W270, lower: -1.0,  upper: 0.5,   mirror: L_HIP_ROLL,       mirror_sign: -1, bus_id: 9 }
  - { id: 9,  name: L_HIP_ROLL,       joint: left_hip_roll,        model: XH540-W270, lower: -0.5,  upper: 1.0,   mirror: R_HIP_ROLL,       mirror_sign: -1, bus_id: 10 }
  - { id: 10, name: R_HIP_PITCH,      joint: right_hip_pitch,      model: XH540-W270, lower: -2.4,  upper: 1.4,   mirror: L_HIP_PITCH,      mirror_sign: 1,  bus_id: 11 }
  - { id: 11, name: L_HIP_PITCH,      joint: left_hip_pitch,       model: XH540-W270, lower: -2.4,  upper: 1.4,   mirror: R_HIP_PITCH,      mirror_sign: 1,  bus_id: 12 }
  - { id: 12, name: R_KNEE,           joint: right_knee_pitch,     model: XH540-W270, lower: 0.0,   upper: 2.7,   mirror: L_KNEE,           mirror_sign: 1,  bus_id: 13 }
  - { id: 13, name: L_KNEE,           joint: left_knee_pitch,      model: XH540-W270, lower: 0.0,   upper: 2.7,   mirror: R_KNEE,           mirror_sign: 1,  bus_id: 14 }
  - { id: 14, name: R_ANKLE_PITCH,    joint: right_ankle_pitch,    model: XH540-W270, lower: -1.6,  upper: 1.0,   mirror: L_ANKLE_PITCH,    mirror_sign: 1,  bus_id: 15 }
  - { id: 15, name: L_ANKLE_PITCH,    joint: left_ankle_pitch,     model: XH540-W270, lower: -1.6,  upper: 1.0,   mirror: R_ANKLE_PITCH,    mirror_sign: 1,  bus_id: 16 }
  - { id: 16, name: R_ANKLE_ROLL,     joint: right_ankle_roll,     model: XH540-W270, lower: -0.7,  upper: 0.7,   mirror: L_ANKLE_ROLL,     mirror_sign: -1, bus_id: 17 }
  - { id: 17, name: L_ANKLE_ROLL,     joint: left_ankle_roll,      model: XH540-W270, lower: -0.7,  upper: 0.7,   mirror: R_ANKLE_ROLL,     mirror_sign: -1, bus_id: 18 }
  - { id: 18, name: HEAD_YAW,         joint: neck_yaw,             model: MX-64,      lower: -1.5708, upper: 1.5708, mirror: HEAD_YAW,      mirror_sign: -1, bus_id: 19 }
  - { id: 19, name: HEAD_PITCH,       joint: head_pitch,           model: MX-64,      lower: -0.6,  upper: 1.3,   mirror: HEAD_PITCH,       mirror_sign: 1,  bus_id: 20 }
