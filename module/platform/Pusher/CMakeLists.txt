# SPDX-License-Identifier: MIT
# Pusher: a test and evaluation module (the experimenter's hand); no role installs it
kestrel_add_library(module_platform_Pusher
    SOURCES src/Pusher.cpp
    PUBLIC kestrel::framework kestrel::message kestrel::sim)
target_include_directories(kestrel_module_platform_Pusher PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)

# pushes on the simulated NUgus with the whole stack (the scenario lives with the safety monitor's tests)
set(PUSH_SCENARIO_DEPS kestrel::module_strategy_SafetyMonitor kestrel::module_input_ServoHealth
    kestrel::module_platform_Pusher kestrel::module_skill_GetUp kestrel::module_skill_Walk
    kestrel::module_actuation_Script kestrel::module_actuation_Servos kestrel::module_input_SensorFilter
    kestrel::module_platform_Simulator kestrel::director kestrel::nugus kestrel::nugus_sim kestrel::sim)
kestrel_add_test(platform_Pusher SOURCES tests/Pusher_test.cpp DEPS ${PUSH_SCENARIO_DEPS})
kestrel_add_test(platform_PushScenario_slow SOURCES tests/PushScenario_slow_test.cpp DEPS ${PUSH_SCENARIO_DEPS}
    LABELS slow TIMEOUT 3000)
foreach(t test_platform_Pusher test_platform_PushScenario_slow)
    target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/module/strategy/SafetyMonitor/tests)
endforeach()
