# SPDX-License-Identifier: MIT
kestrel_add_library(module_input_ServoHealth
    SOURCES src/ServoHealth.cpp
    PUBLIC kestrel::framework kestrel::framework_config kestrel::message
    PRIVATE kestrel::nugus kestrel::config)
target_include_directories(kestrel_module_input_ServoHealth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(input_ServoHealth SOURCES tests/ServoHealth_test.cpp
    DEPS kestrel::module_input_ServoHealth kestrel::framework_testing kestrel::config)
