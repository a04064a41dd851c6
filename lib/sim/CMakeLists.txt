# SPDX-License-Identifier: MIT
# The simulated world on MuJoCo 2.2.2 (Debian libmujoco-dev, C API): MJCF world builder, stepping, ground truth,
# and headless rendering through OSMesa.
# It knows no particular robot: a sim::RobotSpec is data, read from a robot folder by robot/common (kestrel::robot).
kestrel_add_library(sim
    SOURCES src/Mjcf.cpp src/Mujoco.cpp src/World.cpp
    PUBLIC kestrel::field kestrel::visualmesh_lens kestrel::kinematics Eigen3::Eigen
    PRIVATE mujoco::mujoco)

find_library(KESTREL_OSMESA OSMesa REQUIRED)
find_package(PNG REQUIRED)
kestrel_add_library(sim_render
    SOURCES src/Renderer.cpp src/Png.cpp
    PUBLIC kestrel::sim
    PRIVATE mujoco::mujoco ${KESTREL_OSMESA} PNG::PNG)

# the tests simulate the NUgus, read from robot/nugus by robot/common's loader (tests/TestRobot.hpp)
kestrel_add_test(sim_mjcf SOURCES tests/Mjcf_test.cpp DEPS kestrel::sim kestrel::nugus_sim kestrel::robot mujoco::mujoco)
kestrel_add_test(sim_mujoco SOURCES tests/Mujoco_test.cpp DEPS kestrel::sim mujoco::mujoco)
kestrel_add_test(sim_world SOURCES tests/World_test.cpp DEPS kestrel::sim kestrel::nugus_sim kestrel::robot)
kestrel_add_test(sim_renderer SOURCES tests/Renderer_test.cpp DEPS kestrel::sim_render kestrel::nugus_sim kestrel::robot)
kestrel_add_test(sim_png SOURCES tests/Png_test.cpp DEPS kestrel::sim_render PNG::PNG)

kestrel_add_bench(sim SOURCES bench/Sim_bench.cpp DEPS kestrel::sim_render kestrel::nugus_sim mujoco::mujoco)

# reading world descriptions from YAML (lib/config)
kestrel_add_library(sim_config SOURCES src/WorldDescription_config.cpp
    PUBLIC kestrel::sim PRIVATE kestrel::config kestrel::field_config)
kestrel_add_test(sim_world_config SOURCES tests/WorldDescription_config_test.cpp DEPS kestrel::sim_config kestrel::config)

# tests that create OpenGL contexts: libOSMesa's own small per-context leak is suppressed for LeakSanitizer
set(KESTREL_SIM_LSAN "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tests/lsan.supp" CACHE INTERNAL "")
set_tests_properties(sim_renderer PROPERTIES ENVIRONMENT "${KESTREL_SIM_LSAN}")
