# SPDX-License-Identifier: MIT
# "Stilts": a made-up robot for tests, deliberately unlike the NUgus: 7 servos in its own order and names, 3-joint
# legs and a one-joint neck, a root link called pelvis, the IMU on its own board, a camera link `eye` with a
# 320 x 240, 60 degree lens and a 10-bit encoder. It shows that another robot is a folder of files, not code.

urdf: stilts.urdf
servos: servos.yaml
camera: camera.yaml
# servos and camera keep their default file names (servos.yaml, camera.yaml)
imu_link: imu_board
foot_links: [l_foot, r_foot]
sole_links: [l_sole, r_sole]
foot_friction: 0.9
