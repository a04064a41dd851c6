# SPDX-License-Identifier: MIT
# Keyframe scripts: the format (frames of servo targets with durations), its timing and interpolation (pure), and
# the YAML reader (kestrel::script_config, through lib/config).
kestrel_add_library(script SOURCES src/Script.cpp)
kestrel_add_library(script_config SOURCES src/Script_config.cpp PUBLIC kestrel::script PRIVATE kestrel::config)

kestrel_add_test(script_Script SOURCES tests/Script_test.cpp DEPS kestrel::script)
kestrel_add_test(script_Script_config SOURCES tests/Script_config_test.cpp DEPS kestrel::script_config kestrel::config)

# the NUgus scripts on the simulated robot (harness from lib/walk/tests)
kestrel_add_test(script_scenarios SOURCES tests/ScriptScenario_test.cpp
                 DEPS kestrel::script_config kestrel::walk_ik kestrel::walk_config kestrel::config kestrel::kinematics
                      kestrel::nugus kestrel::nugus_sim kestrel::sim)
target_include_directories(test_script_scenarios PRIVATE ${CMAKE_SOURCE_DIR}/lib/walk/tests)
