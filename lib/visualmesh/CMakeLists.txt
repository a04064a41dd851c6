# SPDX-License-Identifier: MIT
# The Visual Mesh: lens models (header-only, shared with the simulator), mesh geometry, on-screen lookup, inference
# engines and the model file format.
kestrel_add_library(visualmesh_lens INTERFACE)

kestrel_add_library(visualmesh
    SOURCES src/Shape.cpp src/Mesh.cpp src/MeshSet.cpp src/Lookup.cpp
    PUBLIC kestrel::visualmesh_lens Eigen3::Eigen)

kestrel_add_test(visualmesh_lens SOURCES tests/Lens_test.cpp DEPS kestrel::visualmesh_lens)
kestrel_add_test(visualmesh
    SOURCES tests/Shape_test.cpp tests/Mesh_test.cpp tests/MeshSet_test.cpp tests/Lookup_test.cpp
    DEPS kestrel::visualmesh)
