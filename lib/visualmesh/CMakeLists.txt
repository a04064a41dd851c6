# SPDX-License-Identifier: MIT
# The Visual Mesh: lens models (header-only, shared with the simulator), mesh geometry, on-screen lookup, inference
# engines and the model file format.
kestrel_add_library(visualmesh_lens INTERFACE)

kestrel_add_test(visualmesh_lens SOURCES tests/Lens_test.cpp DEPS kestrel::visualmesh_lens)
