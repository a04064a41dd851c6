# SPDX-License-Identifier: MIT
# The NUgus robot: URDF, servo table and camera as data files plus a small typed accessor (kestrel::nugus).
kestrel_add_library(nugus SOURCES src/ServoTable.cpp src/RobotFiles.cpp)
target_compile_definitions(kestrel_nugus PRIVATE KESTREL_NUGUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

find_package(tinyxml2 REQUIRED)
kestrel_add_test(nugus_servo_table SOURCES tests/ServoTable_test.cpp DEPS kestrel::nugus yaml-cpp tinyxml2::tinyxml2)
kestrel_add_test(nugus_robot_files SOURCES tests/RobotFiles_test.cpp DEPS kestrel::nugus yaml-cpp tinyxml2::tinyxml2
                 Eigen3::Eigen)
