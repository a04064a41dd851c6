# SPDX-License-Identifier: MIT
kestrel_add_library(module_strategy_SafetyMonitor
    SOURCES src/SafetyMonitor.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::framework_config kestrel::message
    PRIVATE kestrel::nugus kestrel::config)
target_include_directories(kestrel_module_strategy_SafetyMonitor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# the reaction on the module harness with stand-in skills
kestrel_add_test(strategy_SafetyMonitor SOURCES tests/SafetyMonitor_test.cpp
    DEPS kestrel::module_strategy_SafetyMonitor kestrel::director kestrel::framework_testing kestrel::config)

# servo faults on the simulated NUgus with the whole stack (tests/FaultScenario.hpp, shared with platform/Pusher)
set(FAULT_SCENARIO_DEPS kestrel::module_strategy_SafetyMonitor kestrel::module_input_ServoHealth
    kestrel::module_platform_Pusher kestrel::module_skill_GetUp kestrel::module_skill_Walk
    kestrel::module_actuation_Script kestrel::module_actuation_Servos kestrel::module_input_SensorFilter
    kestrel::module_platform_Simulator kestrel::director kestrel::nugus kestrel::nugus_sim kestrel::sim)
kestrel_add_test(strategy_ServoFaultScenario SOURCES tests/ServoFaultScenario_test.cpp DEPS ${FAULT_SCENARIO_DEPS})
