# SPDX-License-Identifier: MIT
# The reactive runtime (namespace kestrel): PowerPlant, Reactor, the DSL words, the clock, logging.
kestrel_add_library(framework
    SOURCES src/Clock.cpp src/PowerPlant.cpp src/Reactor.cpp
    PUBLIC Threads::Threads)

kestrel_add_test(framework_Clock SOURCES tests/Clock_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_PowerPlant SOURCES tests/PowerPlant_test.cpp DEPS kestrel::framework)
