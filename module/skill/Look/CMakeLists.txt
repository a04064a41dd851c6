# SPDX-License-Identifier: MIT
kestrel_add_library(module_skill_Look
    SOURCES src/Look.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message)
target_include_directories(kestrel_module_skill_Look PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(skill_Look SOURCES tests/Look_test.cpp
    DEPS kestrel::module_skill_Look kestrel::module_actuation_HeadIK kestrel::module_actuation_Servos kestrel::module_platform_Simulator kestrel::director kestrel::nugus_sim)
