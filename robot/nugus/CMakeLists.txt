# SPDX-License-Identifier: MIT
# The NUgus robot: a folder of data files (robot.yaml, nugus.urdf, servos.yaml, camera.yaml, scripts/) plus a
# small typed accessor (kestrel::nugus: ServoID, the servo table, where the files are) and the simulator's NUgus
# (kestrel::nugus_sim: the folder read by robot/common's loader, the stand pose).
kestrel_add_library(nugus SOURCES src/ServoTable.cpp src/RobotFiles.cpp PRIVATE kestrel::robot_folder)
kestrel_add_library(nugus_sim SOURCES src/SimRobot.cpp PUBLIC kestrel::sim kestrel::nugus PRIVATE kestrel::robot)

find_package(tinyxml2 REQUIRED)
kestrel_add_test(nugus_servo_table SOURCES tests/ServoTable_test.cpp DEPS kestrel::nugus yaml-cpp tinyxml2::tinyxml2)
kestrel_add_test(nugus_robot_files SOURCES tests/RobotFiles_test.cpp DEPS kestrel::nugus yaml-cpp tinyxml2::tinyxml2
                 Eigen3::Eigen)
kestrel_add_test(nugus_sim_robot SOURCES tests/SimRobot_test.cpp DEPS kestrel::nugus_sim kestrel::robot)
