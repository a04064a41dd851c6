# SPDX-License-Identifier: MIT
# State-estimation filters used by the sensor filter: Mahony attitude, yaw fusion, foot-down, anchor-point odometry,
# fall detection, the measured stance and a pose history. Pure: no runtime.
kestrel_add_library(filter SOURCES src/MahonyFilter.cpp src/YawFilter.cpp src/FootDown.cpp src/AnchorOdometry.cpp
                    src/FallDetector.cpp src/StabilityEstimator.cpp src/PoseHistory.cpp src/SensorFusion.cpp
                    PUBLIC kestrel::math Eigen3::Eigen)

foreach(name MahonyFilter YawFilter FootDown AnchorOdometry FallDetector StabilityEstimator PoseHistory SensorFusion)
    kestrel_add_test(filter_${name} SOURCES tests/${name}_test.cpp DEPS kestrel::filter kestrel::walk)
endforeach()

# the pipeline on the simulated NUgus against ground truth (walk harness from lib/walk/tests)
set(KESTREL_FILTER_SCENARIO_DEPS kestrel::filter kestrel::walk_ik kestrel::walk_config kestrel::config kestrel::kinematics kestrel::nugus
    kestrel::nugus_sim kestrel::sim)
kestrel_add_test(filter_scenario SOURCES tests/SensorFusionScenario_test.cpp DEPS ${KESTREL_FILTER_SCENARIO_DEPS})
target_include_directories(test_filter_scenario PRIVATE ${CMAKE_SOURCE_DIR}/lib/walk/tests)
kestrel_add_test(filter_scenario_slow SOURCES tests/SensorFusionScenario_test.cpp DEPS ${KESTREL_FILTER_SCENARIO_DEPS}
                 LABELS slow TIMEOUT 900)
target_include_directories(test_filter_scenario_slow PRIVATE ${CMAKE_SOURCE_DIR}/lib/walk/tests)
target_compile_definitions(test_filter_scenario_slow PRIVATE KESTREL_ODOMETRY_WALK=10.0)
