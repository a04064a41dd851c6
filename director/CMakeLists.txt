# SPDX-License-Identifier: MIT
# The Director: the behaviour solver (plain, single-threaded, no runtime) and its DSL words and runtime adapter.
kestrel_add_library(director_solver SOURCES src/Solver.cpp src/Priority.cpp src/DirectorState.cpp)
kestrel_add_library(director SOURCES src/Director.cpp PUBLIC kestrel::director_solver kestrel::framework)

kestrel_add_test(director_priority SOURCES tests/Priority_test.cpp DEPS kestrel::director_solver)
kestrel_add_test(director_solver SOURCES tests/Solver_test.cpp DEPS kestrel::director_solver kestrel::framework_testing)
kestrel_add_test(director_solver_property SOURCES tests/SolverProperty_test.cpp DEPS kestrel::director_solver kestrel::framework_testing)
kestrel_add_test(director_state SOURCES tests/DirectorState_test.cpp DEPS kestrel::director_solver kestrel::framework_testing)
kestrel_add_test(director_director SOURCES tests/Director_test.cpp DEPS kestrel::director kestrel::framework_testing)

kestrel_add_bench(director SOURCES bench/director_bench.cpp DEPS kestrel::director)
kestrel_add_test(director_stress SOURCES tests/DirectorStress_test.cpp DEPS kestrel::director TIMEOUT 120)
