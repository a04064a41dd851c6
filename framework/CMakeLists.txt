# SPDX-License-Identifier: MIT
# The reactive runtime (namespace kestrel): PowerPlant, Reactor, the DSL words, the clock, logging.
kestrel_add_library(framework
    SOURCES src/Clock.cpp src/PowerPlant.cpp src/Reactor.cpp src/ConsoleLogHandler.cpp src/Heap.cpp
    PUBLIC Threads::Threads ${CMAKE_DL_LIBS})

kestrel_add_test(framework_Clock SOURCES tests/Clock_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_PowerPlant SOURCES tests/PowerPlant_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_Reaction SOURCES tests/Reaction_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_Reactor SOURCES tests/Reactor_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_Heap SOURCES tests/Heap_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_ConsoleLogHandler SOURCES tests/ConsoleLogHandler_test.cpp DEPS kestrel::framework)

# the module test harness (links GoogleTest: only tests use it)
kestrel_add_library(framework_testing SOURCES src/Harness.cpp PUBLIC kestrel::framework GTest::gtest)
kestrel_add_test(framework_Harness SOURCES tests/Harness_test.cpp DEPS kestrel::framework_testing)

# the Configuration word (a word written with the extension hooks, on lib/config)
kestrel_add_library(framework_config SOURCES src/Configuration.cpp PUBLIC kestrel::framework kestrel::config)
kestrel_add_test(framework_Configuration SOURCES tests/Configuration_test.cpp DEPS kestrel::framework_config)

kestrel_add_bench(framework SOURCES bench/framework_bench.cpp DEPS kestrel::framework SYSTEM_HEAP_TWIN)
