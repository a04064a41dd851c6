# SPDX-License-Identifier: MIT
# Pure maths helpers: piecewise quintic splines, pose trajectories and Euler-angle conversions.
kestrel_add_library(math SOURCES src/QuinticSpline.cpp src/Trajectory.cpp src/Rotation.cpp PUBLIC Eigen3::Eigen)

kestrel_add_test(math_QuinticSpline SOURCES tests/QuinticSpline_test.cpp DEPS kestrel::math)
kestrel_add_test(math_Trajectory SOURCES tests/Trajectory_test.cpp DEPS kestrel::math)
kestrel_add_test(math_Rotation SOURCES tests/Rotation_test.cpp DEPS kestrel::math)
