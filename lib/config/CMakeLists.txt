# SPDX-License-Identifier: MIT
# Typed configuration from layered YAML files.
kestrel_add_library(config SOURCES src/Config.cpp PUBLIC yaml-cpp Eigen3::Eigen)
kestrel_add_test(config SOURCES tests/Config_test.cpp DEPS kestrel::config)
