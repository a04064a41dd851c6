# SPDX-License-Identifier: MIT
# The simulated world on MuJoCo 2.2.2 (Debian libmujoco-dev, C API): MJCF world builder, stepping, ground truth,
# and headless rendering through OSMesa.
find_package(mujoco REQUIRED)
# Debian's mujoco config names /usr/include/libqhull_r/ (from libqhull-dev, which it does not depend on) among its
# include directories; CMake refuses a missing one, and the C API never includes qhull, so drop missing entries.
# The target is made global so every consumer of kestrel::sim (modules, roles, benchmarks) resolves it.
if(TARGET mujoco::mujoco)
    get_target_property(kestrel_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
    set(kestrel_mujoco_existing "")
    foreach(dir ${kestrel_mujoco_includes})
        if(EXISTS "${dir}")
            list(APPEND kestrel_mujoco_existing "${dir}")
        endif()
    endforeach()
    set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${kestrel_mujoco_existing}")
    get_target_property(kestrel_mujoco_global mujoco::mujoco IMPORTED_GLOBAL)
    if(NOT kestrel_mujoco_global)
        set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
endif()

kestrel_add_library(sim
    SOURCES src/RobotSpec.cpp src/Mjcf.cpp src/World.cpp
    PUBLIC kestrel::field kestrel::visualmesh_lens kestrel::kinematics Eigen3::Eigen
    PRIVATE mujoco::mujoco kestrel::nugus)

find_library(KESTREL_OSMESA OSMesa REQUIRED)
find_package(PNG REQUIRED)
kestrel_add_library(sim_render
    SOURCES src/Renderer.cpp src/Png.cpp
    PUBLIC kestrel::sim
    PRIVATE mujoco::mujoco ${KESTREL_OSMESA} PNG::PNG)

kestrel_add_test(sim_mjcf SOURCES tests/Mjcf_test.cpp DEPS kestrel::sim mujoco::mujoco)
kestrel_add_test(sim_world SOURCES tests/World_test.cpp DEPS kestrel::sim)
kestrel_add_test(sim_renderer SOURCES tests/Renderer_test.cpp DEPS kestrel::sim_render)
kestrel_add_test(sim_png SOURCES tests/Png_test.cpp DEPS kestrel::sim_render PNG::PNG)

kestrel_add_bench(sim SOURCES bench/Sim_bench.cpp DEPS kestrel::sim_render mujoco::mujoco)

# reading world descriptions from YAML (lib/config)
kestrel_add_library(sim_config SOURCES src/WorldDescription_config.cpp
    PUBLIC kestrel::sim PRIVATE kestrel::config kestrel::field_config)
kestrel_add_test(sim_world_config SOURCES tests/WorldDescription_config_test.cpp DEPS kestrel::sim_config kestrel::config)

# tests that create OpenGL contexts: libOSMesa's own small per-context leak is suppressed for LeakSanitizer
set(KESTREL_SIM_LSAN "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tests/lsan.supp" CACHE INTERNAL "")
set_tests_properties(sim_renderer PROPERTIES ENVIRONMENT "${KESTREL_SIM_LSAN}")
