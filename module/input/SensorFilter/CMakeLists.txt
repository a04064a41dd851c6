# SPDX-License-Identifier: MIT
kestrel_add_library(module_input_SensorFilter
    SOURCES src/SensorFilter.cpp
    PUBLIC kestrel::framework kestrel::framework_config kestrel::message kestrel::visualmesh_lens kestrel::filter
    PRIVATE kestrel::kinematics kestrel::nugus kestrel::config)
target_include_directories(kestrel_module_input_SensorFilter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(input_SensorFilter SOURCES tests/SensorFilter_test.cpp
                 DEPS kestrel::module_input_SensorFilter kestrel::module_platform_Simulator kestrel::config kestrel::nugus_sim)
