# SPDX-License-Identifier: MIT
kestrel_add_library(module_skill_Walk
    SOURCES src/Walk.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::framework_config kestrel::message kestrel::walk
    PRIVATE kestrel::walk_ik kestrel::walk_config kestrel::kinematics kestrel::nugus kestrel::config)
target_include_directories(kestrel_module_skill_Walk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# the walk on the simulated NUgus through the Director: the Stability it announces against the measurement and truth
kestrel_add_test(skill_Walk SOURCES tests/Walk_test.cpp
    DEPS kestrel::module_skill_Walk kestrel::module_actuation_Servos kestrel::module_input_SensorFilter
         kestrel::module_platform_Simulator kestrel::director kestrel::nugus_sim)
