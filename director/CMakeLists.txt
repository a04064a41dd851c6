# SPDX-License-Identifier: MIT
# The Director: task/provider behaviour solver (plain, single-threaded) and its introspection.
kestrel_add_library(director SOURCES src/Solver.cpp src/Priority.cpp src/DirectorState.cpp)

kestrel_add_test(director_priority SOURCES tests/Priority_test.cpp DEPS kestrel::director)
kestrel_add_test(director_solver SOURCES tests/Solver_test.cpp DEPS kestrel::director)
kestrel_add_test(director_state SOURCES tests/DirectorState_test.cpp DEPS kestrel::director)
