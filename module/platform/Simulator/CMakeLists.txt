# SPDX-License-Identifier: MIT
kestrel_add_library(module_platform_Simulator
    SOURCES src/Simulator.cpp src/Lockstep.cpp src/ServoBus.cpp
    PUBLIC kestrel::framework kestrel::framework_config kestrel::message kestrel::visualmesh_lens kestrel::sim_render)
target_include_directories(kestrel_module_platform_Simulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(platform_Simulator SOURCES tests/Simulator_test.cpp DEPS kestrel::module_platform_Simulator kestrel::nugus_sim)
kestrel_add_test(platform_ServoBus SOURCES tests/ServoBus_test.cpp DEPS kestrel::module_platform_Simulator kestrel::config)
kestrel_add_test(platform_Lockstep SOURCES tests/Lockstep_test.cpp DEPS kestrel::module_platform_Simulator)
set_tests_properties(platform_Simulator PROPERTIES ENVIRONMENT "${KESTREL_SIM_LSAN}")
