# SPDX-License-Identifier: MIT
# Rigid-body kinematics and dynamics on Eigen: URDF model, FK, Jacobians, CRBA/RNEA, LM and closed-form IK.
find_package(tinyxml2 REQUIRED)
kestrel_add_library(kinematics
    SOURCES src/RobotModel.cpp src/UrdfParser.cpp src/KinematicsData.cpp src/ForwardKinematics.cpp src/Dynamics.cpp
            src/InverseKinematics.cpp src/LegIk.cpp src/HeadIk.cpp src/ServoMap.cpp
    PUBLIC Eigen3::Eigen
    PRIVATE tinyxml2::tinyxml2)

# independent peers for tests and benchmarks only: KDL (tree built from urdfdom's parse) and MuJoCo
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
add_library(kestrel_kinematics_peers STATIC peers/KdlModel.cpp peers/MujocoModel.cpp)
target_include_directories(kestrel_kinematics_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/peers)
target_link_libraries(kestrel_kinematics_peers PUBLIC Eigen3::Eigen ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES}
                                                      mujoco::mujoco)
target_include_directories(kestrel_kinematics_peers SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
kestrel_defaults(kestrel_kinematics_peers)

set(KIN_TEST_DEPS kestrel::kinematics kestrel::nugus)
kestrel_add_test(kinematics_robot_model SOURCES tests/RobotModel_test.cpp DEPS ${KIN_TEST_DEPS})
kestrel_add_test(kinematics_urdf_parser SOURCES tests/UrdfParser_test.cpp DEPS ${KIN_TEST_DEPS})
kestrel_add_test(kinematics_forward_kinematics SOURCES tests/ForwardKinematics_test.cpp DEPS ${KIN_TEST_DEPS})
kestrel_add_test(kinematics_dynamics SOURCES tests/Dynamics_test.cpp DEPS ${KIN_TEST_DEPS})
kestrel_add_test(kinematics_inverse_kinematics SOURCES tests/InverseKinematics_test.cpp DEPS ${KIN_TEST_DEPS})
kestrel_add_test(kinematics_leg_ik SOURCES tests/LegIk_test.cpp DEPS ${KIN_TEST_DEPS})
kestrel_add_test(kinematics_head_ik SOURCES tests/HeadIk_test.cpp DEPS ${KIN_TEST_DEPS})
kestrel_add_test(kinematics_sin_cos SOURCES tests/SinCos_test.cpp DEPS ${KIN_TEST_DEPS})
kestrel_add_test(kinematics_servo_map SOURCES tests/ServoMap_test.cpp DEPS ${KIN_TEST_DEPS})
# it replaces malloc itself, so it runs on the system heap (tcmalloc's operator new would bypass its count)
kestrel_add_test(kinematics_no_allocation SOURCES tests/NoAllocation_test.cpp DEPS ${KIN_TEST_DEPS} SYSTEM_HEAP)
kestrel_add_test(kinematics_vs_mujoco SOURCES tests/MujocoModel_test.cpp DEPS ${KIN_TEST_DEPS} kestrel_kinematics_peers)
kestrel_add_test(kinematics_vs_kdl SOURCES tests/KdlModel_test.cpp DEPS ${KIN_TEST_DEPS} kestrel_kinematics_peers)

kestrel_add_bench(kinematics SOURCES bench/kinematics_bench.cpp DEPS ${KIN_TEST_DEPS} kestrel_kinematics_peers)
