# SPDX-License-Identifier: MIT
# The NUgus as a folder of files: this file names the others and the links the simulator needs. Read by
# robot/common's kestrel::robot::load_robot (kestrel::nugus::sim_robot() for this folder). Sources: README.md.

urdf: nugus.urdf     # links, joints, inertials, collision boxes
servos: servos.yaml  # servo order, joints, ranges, servo models and their simulated gains, encoder
camera: camera.yaml  # head camera link, pose and lenses

imu_link: imu                                   # accelerometer and gyro at this link's origin, in its axes
foot_links: [left_foot, right_foot]             # links holding the foot collision boxes (left, right)
sole_links: [left_foot_base, right_foot_base]   # sole frames (left, right): x forward, z up
foot_friction: 1.0                              # sliding friction coefficient of the soles on turf
