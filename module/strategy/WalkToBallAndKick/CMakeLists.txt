# SPDX-License-Identifier: MIT
kestrel_add_library(module_strategy_WalkToBallAndKick
    SOURCES src/WalkToBallAndKick.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::framework_config kestrel::message
    PRIVATE kestrel::math kestrel::config)
target_include_directories(kestrel_module_strategy_WalkToBallAndKick PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(strategy_WalkToBallAndKick SOURCES tests/WalkToBallAndKick_test.cpp
    DEPS kestrel::module_strategy_WalkToBallAndKick kestrel::director kestrel::framework_testing kestrel::config)
