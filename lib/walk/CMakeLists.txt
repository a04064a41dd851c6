# SPDX-License-Identifier: MIT
# The open-loop quintic walk generator (pure: no runtime, no physics).
kestrel_add_library(walk SOURCES src/WalkConfig.cpp src/VelocityLimiter.cpp src/WalkGenerator.cpp
                    PUBLIC kestrel::math Eigen3::Eigen)

kestrel_add_test(walk_WalkConfig SOURCES tests/WalkConfig_test.cpp DEPS kestrel::walk)
kestrel_add_test(walk_VelocityLimiter SOURCES tests/VelocityLimiter_test.cpp DEPS kestrel::walk)
kestrel_add_test(walk_WalkGenerator SOURCES tests/WalkGenerator_test.cpp DEPS kestrel::walk)
