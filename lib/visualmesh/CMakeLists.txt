# SPDX-License-Identifier: MIT
# The Visual Mesh: lens models (header-only, shared with the simulator), mesh geometry, on-screen lookup, inference
# engines and the model file format.
kestrel_add_library(visualmesh_lens INTERFACE)

kestrel_add_library(visualmesh
    SOURCES src/Shape.cpp src/Mesh.cpp src/MeshSet.cpp src/Lookup.cpp src/Image.cpp src/Model.cpp
            src/ReferenceEngine.cpp src/FastEngine.cpp src/KernelAvx2.cpp src/KernelAvx512.cpp
    PUBLIC kestrel::visualmesh_lens Eigen3::Eigen
    PRIVATE Threads::Threads)
# only the kernel files get wider instruction sets; the engine calls them after a run-time CPU check
set_source_files_properties(src/KernelAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
set_source_files_properties(src/KernelAvx512.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-mfma;-mavx2")

kestrel_add_test(visualmesh_lens SOURCES tests/Lens_test.cpp DEPS kestrel::visualmesh_lens)
kestrel_add_test(visualmesh
    SOURCES tests/Shape_test.cpp tests/Mesh_test.cpp tests/MeshSet_test.cpp tests/Lookup_test.cpp tests/Image_test.cpp tests/Model_test.cpp
            tests/ReferenceEngine_test.cpp tests/FastEngine_test.cpp
    DEPS kestrel::visualmesh)

kestrel_add_bench(visualmesh
    SOURCES bench/visualmesh_bench.cpp bench/FmaPeakAvx2.cpp bench/FmaPeakAvx512.cpp
    DEPS kestrel::visualmesh)
set_source_files_properties(bench/FmaPeakAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
set_source_files_properties(bench/FmaPeakAvx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma")

# the command-line tool: image + lens + pose + model -> PNG of the classified mesh points
find_package(PNG REQUIRED)
add_library(kestrel_visualmesh_drawtool STATIC tool/DrawTool.cpp)
target_include_directories(kestrel_visualmesh_drawtool PUBLIC tool)
target_link_libraries(kestrel_visualmesh_drawtool PUBLIC kestrel::visualmesh PRIVATE PNG::PNG kestrel::config)
kestrel_defaults(kestrel_visualmesh_drawtool)
kestrel_add_tool(visualmesh_draw SOURCES tool/visualmesh_draw.cpp DEPS kestrel_visualmesh_drawtool kestrel::cli)
kestrel_add_test(visualmesh_drawtool SOURCES tests/DrawTool_test.cpp DEPS kestrel_visualmesh_drawtool)
# the tool run as a program: hostile command lines (status 64), bad files (status 1), a drawing
kestrel_add_test(visualmesh_draw SOURCES tests/visualmesh_draw_test.cpp DEPS kestrel_visualmesh_drawtool kestrel::process)
target_compile_definitions(test_visualmesh_draw PRIVATE KESTREL_VISUALMESH_DRAW="$<TARGET_FILE:visualmesh_draw>")
add_dependencies(test_visualmesh_draw visualmesh_draw)
kestrel_add_test(visualmesh_slow SOURCES tests/Lookup_slow_test.cpp DEPS kestrel::visualmesh LABELS slow TIMEOUT 900)
