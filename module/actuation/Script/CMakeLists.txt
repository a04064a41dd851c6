# SPDX-License-Identifier: MIT
kestrel_add_library(module_actuation_Script
    SOURCES src/Script.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message
    PRIVATE kestrel::script_config kestrel::nugus)
target_include_directories(kestrel_module_actuation_Script PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(actuation_Script SOURCES tests/Script_test.cpp
    DEPS kestrel::module_actuation_Script kestrel::module_actuation_Servos kestrel::director)
