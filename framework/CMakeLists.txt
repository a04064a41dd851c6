# SPDX-License-Identifier: MIT
# The reactive runtime (namespace kestrel): PowerPlant, Reactor, the DSL words, the clock, logging.
kestrel_add_library(framework
    SOURCES src/Clock.cpp src/PowerPlant.cpp src/Scheduler.cpp src/Reaction.cpp src/DataStore.cpp src/TaskQueue.cpp
            src/ParkedTasks.cpp src/TimerQueue.cpp src/WakeSignal.cpp src/Reactor.cpp src/ConsoleLogHandler.cpp
            src/Heap.cpp
    PUBLIC Threads::Threads ${CMAKE_DL_LIBS})

kestrel_add_test(framework_Clock SOURCES tests/Clock_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_PowerPlant SOURCES tests/PowerPlant_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_Reaction SOURCES tests/Reaction_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_Reactor SOURCES tests/Reactor_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_Heap SOURCES tests/Heap_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_ConsoleLogHandler SOURCES tests/ConsoleLogHandler_test.cpp DEPS kestrel::framework)

# the runtime's private parts (their headers are in src/)
kestrel_add_test(framework_BriefLock SOURCES tests/BriefLock_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_WakeSignal SOURCES tests/WakeSignal_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_TaskQueue SOURCES tests/TaskQueue_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_ParkedTasks SOURCES tests/ParkedTasks_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_TimerQueue SOURCES tests/TimerQueue_test.cpp DEPS kestrel::framework)
kestrel_add_test(framework_DataStore SOURCES tests/DataStore_test.cpp DEPS kestrel::framework)
foreach(part BriefLock WakeSignal TaskQueue ParkedTasks TimerQueue DataStore)
    target_include_directories(test_framework_${part} PRIVATE src)
endforeach()

# the module test harness (links GoogleTest: only tests use it)
kestrel_add_library(framework_testing SOURCES src/Harness.cpp PUBLIC kestrel::framework GTest::gtest)
kestrel_add_test(framework_Harness SOURCES tests/Harness_test.cpp DEPS kestrel::framework_testing)

# the Configuration word (a word written with the extension hooks, on lib/config)
kestrel_add_library(framework_config SOURCES src/Configuration.cpp PUBLIC kestrel::framework kestrel::config)
kestrel_add_test(framework_Configuration SOURCES tests/Configuration_test.cpp DEPS kestrel::framework_config)

kestrel_add_bench(framework SOURCES bench/framework_bench.cpp DEPS kestrel::framework SYSTEM_HEAP_TWIN)
