# SPDX-License-Identifier: MIT
kestrel_add_library(module_actuation_Servos
    SOURCES src/Servos.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message kestrel::visualmesh_lens
    PUBLIC kestrel::module_actuation_Servo
    PRIVATE kestrel::nugus)
target_include_directories(kestrel_module_actuation_Servos PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(actuation_Servos SOURCES tests/Servos_test.cpp
    DEPS kestrel::module_actuation_Servos kestrel::module_actuation_Servo kestrel::director)
