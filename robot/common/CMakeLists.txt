# SPDX-License-Identifier: MIT
# A robot is a folder of files (robot.yaml, a URDF, servos.yaml, camera.yaml). kestrel::robot_folder finds a
# robot's folder at run time; kestrel::robot reads one into the simulator's sim::RobotSpec.
kestrel_add_library(robot_folder SOURCES src/RobotFolder.cpp)
# the last place looked in: the source tree this build was configured from
target_compile_definitions(kestrel_robot_folder PRIVATE KESTREL_ROBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}/robot")

# its errors are config::Errors (file and key), so kestrel::config is part of its interface
kestrel_add_library(robot SOURCES src/RobotLoader.cpp
    PUBLIC kestrel::sim kestrel::robot_folder kestrel::config
    PRIVATE kestrel::kinematics)

# `kestrel_find_robot nugus`: prints the folder a robot is read from, or every place looked in
kestrel_add_tool(kestrel_find_robot SOURCES tools/find_robot.cpp DEPS kestrel::robot_folder kestrel::cli)

kestrel_add_test(robot_folder SOURCES tests/RobotFolder_test.cpp DEPS kestrel::robot_folder kestrel::framework_testing)
target_compile_definitions(test_robot_folder PRIVATE KESTREL_FIND_ROBOT="$<TARGET_FILE:kestrel_find_robot>")
add_dependencies(test_robot_folder kestrel_find_robot)
# the tool's command line and exit statuses
kestrel_add_test(robot_find_robot SOURCES tests/find_robot_test.cpp DEPS kestrel::process)
target_compile_definitions(test_robot_find_robot PRIVATE KESTREL_FIND_ROBOT="$<TARGET_FILE:kestrel_find_robot>")
add_dependencies(test_robot_find_robot kestrel_find_robot)
kestrel_add_test(robot_loader SOURCES tests/RobotLoader_test.cpp DEPS kestrel::robot kestrel::sim_render)
set_tests_properties(robot_loader PROPERTIES ENVIRONMENT "${KESTREL_SIM_LSAN}")
