# SPDX-License-Identifier: MIT
# Message types: plain value types, one header per area (include/kestrel/message/<area>.hpp). Timestamps use the
# runtime's clock and camera images carry the vision lens model, hence the two public dependencies.
kestrel_add_library(message INTERFACE PUBLIC Eigen3::Eigen kestrel::framework kestrel::visualmesh_lens)

# truth stays out of the robot: a scan of the modules' and roles' sources for readers of the simulator's truth
kestrel_add_test(message_TruthStaysOut SOURCES tests/TruthStaysOut_test.cpp)
