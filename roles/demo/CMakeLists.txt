# SPDX-License-Identifier: MIT
# The robot demo: a simulated NUgus stands, walks to a ball 3 m away, turns to face the goal, kicks, and prints what
# happened, with the play (strategy/WalkToBallAndKick) driving the skills through the Director. `./b run demo`
# (`./b run demo -- --video out.mp4` records the overview camera through ffmpeg).
kestrel_add_role(demo SOURCES main.cpp
    DEPS kestrel::framework kestrel::framework_config kestrel::director kestrel::module_platform_Simulator
         kestrel::module_input_SensorFilter kestrel::module_actuation_Servos kestrel::module_actuation_HeadIK kestrel::module_skill_Walk
         kestrel::module_skill_Kick kestrel::module_skill_Look kestrel::module_strategy_WalkToBallAndKick
         kestrel::module_input_ServoHealth kestrel::module_actuation_Script kestrel::module_strategy_SafetyMonitor
         kestrel::walk_ik kestrel::walk_config kestrel::kinematics kestrel::nugus kestrel::nugus_sim kestrel::sim_render
         kestrel::config kestrel::math kestrel::cli kestrel::process)

# the demo run as a program: the whole demo (it kicks, status 0; about 1.5 s), bad command lines, short runs whose
# headline and status say they did not kick, videos that fail
kestrel_add_test(role_demo SOURCES tests/main_test.cpp DEPS kestrel::process kestrel::framework_testing)
target_compile_definitions(test_role_demo PRIVATE KESTREL_ROLE_DEMO="$<TARGET_FILE:role_demo>")
add_dependencies(test_role_demo role_demo)
set_tests_properties(role_demo PROPERTIES ENVIRONMENT "${KESTREL_SIM_LSAN}")
# the headline and status from what was measured
kestrel_add_test(role_demo_verdict SOURCES tests/DemoVerdict_test.cpp DEPS kestrel::framework kestrel::math kestrel::message kestrel::cli)
target_include_directories(test_role_demo_verdict PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
