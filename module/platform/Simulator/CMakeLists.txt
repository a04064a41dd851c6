# SPDX-License-Identifier: MIT
kestrel_add_library(module_platform_Simulator
    SOURCES src/Simulator.cpp src/Lockstep.cpp
    PUBLIC kestrel::framework kestrel::framework_config kestrel::message kestrel::visualmesh_lens kestrel::sim_render)
target_include_directories(kestrel_module_platform_Simulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
kestrel_add_test(platform_Simulator SOURCES tests/Simulator_test.cpp DEPS kestrel::module_platform_Simulator kestrel::nugus_sim)
kestrel_add_test(platform_Lockstep SOURCES tests/Lockstep_test.cpp DEPS kestrel::module_platform_Simulator)
set_tests_properties(platform_Simulator PROPERTIES ENVIRONMENT "${KESTREL_SIM_LSAN}")
