# SPDX-License-Identifier: MIT
kestrel_add_library(module_skill_GetUp
    SOURCES src/GetUp.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message kestrel::filter)
target_include_directories(kestrel_module_skill_GetUp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)

# get-up on the simulated NUgus through the Director: one seed per lying case; ten seeds from the back (slow)
set(GETUP_TEST_DEPS kestrel::module_skill_GetUp kestrel::module_actuation_Script kestrel::module_actuation_Servos
    kestrel::module_input_SensorFilter kestrel::module_platform_Simulator kestrel::director kestrel::script_config
    kestrel::nugus kestrel::nugus_sim kestrel::sim)
kestrel_add_test(skill_GetUp SOURCES tests/GetUp_test.cpp DEPS ${GETUP_TEST_DEPS})
kestrel_add_test(skill_GetUp_slow SOURCES tests/GetUpScenario_slow_test.cpp DEPS ${GETUP_TEST_DEPS} LABELS slow)

# getup_trial: the scenario for one case over a range of seeds with a given scripts folder (for the scripts' searches)
kestrel_add_tool(getup_trial SOURCES tools/GetUpTrial.cpp DEPS ${GETUP_TEST_DEPS} kestrel::cli)
target_include_directories(getup_trial PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_compile_definitions(getup_trial PRIVATE KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# the tool run as a program: bad command lines (status 64) and bad scripts (status 1, the file named)
kestrel_add_test(skill_GetUpTrial SOURCES tests/GetUpTrial_test.cpp DEPS kestrel::process kestrel::framework_testing)
target_compile_definitions(test_skill_GetUpTrial PRIVATE KESTREL_GETUP_TRIAL="$<TARGET_FILE:getup_trial>")
add_dependencies(test_skill_GetUpTrial getup_trial)
