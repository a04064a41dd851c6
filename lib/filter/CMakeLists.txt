# SPDX-License-Identifier: MIT
# State-estimation filters used by the sensor filter: Mahony attitude, yaw fusion, foot-down, anchor-point odometry,
# fall detection and a pose history. Pure: no runtime.
kestrel_add_library(filter SOURCES src/MahonyFilter.cpp src/YawFilter.cpp src/FootDown.cpp src/AnchorOdometry.cpp
                    src/FallDetector.cpp src/PoseHistory.cpp src/SensorFusion.cpp PUBLIC kestrel::math Eigen3::Eigen)

foreach(name MahonyFilter YawFilter FootDown AnchorOdometry FallDetector PoseHistory SensorFusion)
    kestrel_add_test(filter_${name} SOURCES tests/${name}_test.cpp DEPS kestrel::filter kestrel::walk)
endforeach()
