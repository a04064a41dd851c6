# SPDX-License-Identifier: MIT
kestrel_add_library(module_skill_Kick
    SOURCES src/Kick.cpp
    PUBLIC kestrel::director kestrel::framework kestrel::message
    PRIVATE kestrel::script_config kestrel::nugus)
target_include_directories(kestrel_module_skill_Kick PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# the skill on the module harness: Done after its script, Failed with a missing or broken script
kestrel_add_test(skill_Kick SOURCES tests/Kick_test.cpp
    DEPS kestrel::module_skill_Kick kestrel::director kestrel::framework_testing kestrel::nugus)
# the kick's stack on the simulated NUgus (tests/KickScenario.hpp)
set(KICK_SCENARIO_DEPS kestrel::module_skill_Kick kestrel::module_skill_Walk kestrel::module_actuation_Servos
    kestrel::module_input_SensorFilter kestrel::module_platform_Simulator kestrel::director kestrel::nugus_sim)
kestrel_add_test(skill_WalkKick SOURCES tests/WalkKick_test.cpp DEPS ${KICK_SCENARIO_DEPS})
# the kick from placements within +-3 cm of the nominal ball: one seeded per foot (default), the 3x3 grid (slow)
kestrel_add_test(skill_KickPlacement SOURCES tests/KickPlacement_test.cpp DEPS ${KICK_SCENARIO_DEPS})
kestrel_add_test(skill_KickPlacement_slow SOURCES tests/KickPlacement_slow_test.cpp DEPS ${KICK_SCENARIO_DEPS}
    LABELS slow TIMEOUT 900)
