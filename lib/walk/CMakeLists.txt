# SPDX-License-Identifier: MIT
# The open-loop quintic walk generator (pure: no runtime, no physics).
kestrel_add_library(walk SOURCES src/WalkConfig.cpp src/VelocityLimiter.cpp src/WalkGenerator.cpp
                    PUBLIC kestrel::math Eigen3::Eigen)

kestrel_add_test(walk_WalkConfig SOURCES tests/WalkConfig_test.cpp DEPS kestrel::walk)
kestrel_add_test(walk_VelocityLimiter SOURCES tests/VelocityLimiter_test.cpp DEPS kestrel::walk)
kestrel_add_test(walk_WalkGenerator SOURCES tests/WalkGenerator_test.cpp DEPS kestrel::walk)

# the YAML reader of WalkConfig, kept apart so lib/walk itself has no YAML dependency
kestrel_add_library(walk_config SOURCES src/WalkConfig_config.cpp PUBLIC kestrel::walk PRIVATE kestrel::config)
kestrel_add_test(walk_WalkConfig_config SOURCES tests/WalkConfig_config_test.cpp DEPS kestrel::walk_config kestrel::config)

# walk -> joints: both legs' IK per tick through lib/kinematics
kestrel_add_library(walk_ik SOURCES src/LegSolver.cpp PUBLIC kestrel::walk PRIVATE kestrel::kinematics)
kestrel_add_test(walk_LegSolver SOURCES tests/LegSolver_test.cpp DEPS kestrel::walk_ik kestrel::kinematics kestrel::nugus)

# scenario tests: the walk on the simulated NUgus (lib/sim), no runtime
kestrel_add_test(walk_scenarios SOURCES tests/WalkScenario_test.cpp
                 DEPS kestrel::walk_ik kestrel::walk_config kestrel::config kestrel::kinematics kestrel::nugus kestrel::nugus_sim kestrel::sim kestrel::filter)
kestrel_add_test(walk_scenarios_slow SOURCES tests/WalkScenario_slow_test.cpp
                 DEPS kestrel::walk_ik kestrel::walk_config kestrel::config kestrel::kinematics kestrel::nugus kestrel::nugus_sim kestrel::sim kestrel::filter LABELS slow TIMEOUT 900)
# ./b bench motion: walk + IK per tick, real-time factor of a walking robot, fastest walks
kestrel_add_bench(motion SOURCES bench/motion_bench.cpp
                  DEPS kestrel::walk_ik kestrel::walk_config kestrel::config kestrel::kinematics kestrel::nugus kestrel::nugus_sim kestrel::sim)
target_include_directories(bench_motion PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
