# SPDX-License-Identifier: MIT
kestrel_add_library(module_actuation_Servo
    SOURCES src/Servo.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message kestrel::visualmesh_lens
    PRIVATE kestrel::nugus)
target_include_directories(kestrel_module_actuation_Servo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(actuation_Servo SOURCES tests/Servo_test.cpp DEPS kestrel::module_actuation_Servo kestrel::director)
