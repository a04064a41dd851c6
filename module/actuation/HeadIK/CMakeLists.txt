# SPDX-License-Identifier: MIT
kestrel_add_library(module_actuation_HeadIK
    SOURCES src/HeadIK.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message
    PRIVATE kestrel::kinematics kestrel::nugus)
target_include_directories(kestrel_module_actuation_HeadIK PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(actuation_HeadIK SOURCES tests/HeadIK_test.cpp
    DEPS kestrel::module_actuation_HeadIK kestrel::module_actuation_Servos kestrel::director kestrel::kinematics
         kestrel::nugus)
