# SPDX-License-Identifier: MIT
# The hostile-input suite: a seeded mutation fuzzer over the real files (module configs, the NUgus robot folder,
# the world, field and script files, a Visual Mesh model) through their real loaders. Its own counting operator new
# bounds each case's allocations, so it runs on the system heap.
set(hostile_deps kestrel::config kestrel::robot kestrel::sim_config kestrel::field_config kestrel::script_config
    kestrel::kinematics kestrel::visualmesh kestrel_visualmesh_drawtool kestrel::nugus kestrel::module_skill_Walk
    kestrel::module_input_SensorFilter kestrel::module_strategy_WalkToBallAndKick kestrel::module_platform_Simulator
    kestrel::module_input_ServoHealth kestrel::module_strategy_SafetyMonitor)
kestrel_add_test(hostile_fuzz SOURCES Fuzz_test.cpp DEPS ${hostile_deps} SYSTEM_HEAP)
# the same fuzzer with 20 times the cases
kestrel_add_test(hostile_fuzz_slow SOURCES Fuzz_test.cpp DEPS ${hostile_deps} SYSTEM_HEAP LABELS slow TIMEOUT 900)
target_compile_definitions(test_hostile_fuzz_slow PRIVATE KESTREL_FUZZ_SCALE=20)
