# SPDX-License-Identifier: MIT
kestrel_add_library(module_actuation_LegIK
    SOURCES src/LegIK.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message
    PRIVATE kestrel::walk_ik kestrel::kinematics kestrel::nugus)
target_include_directories(kestrel_module_actuation_LegIK PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(actuation_LegIK SOURCES tests/LegIK_test.cpp
    DEPS kestrel::module_actuation_LegIK kestrel::module_actuation_Servos kestrel::director kestrel::kinematics
         kestrel::nugus)
