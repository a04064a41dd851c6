<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- "Stilts", a made-up test robot (robot/common/tests/data/stilts/robot.yaml): boxes with box inertias. -->
<robot name="stilts">
  <link name="pelvis">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.0"/><inertia ixx="0.00593333333" ixy="0" ixz="0" iyy="0.00406666667" iyz="0" izz="0.00666666667"/></inertial>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><box size="0.12 0.16 0.1"/></geometry></collision>
  </link>
  <link name="head">
    <inertial><origin xyz="0 0 0.04" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.000213333333" ixy="0" ixz="0" iyy="0.000213333333" iyz="0" izz="0.000213333333"/></inertial>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.08 0.08 0.08"/></geometry></collision>
  </link>
  <link name="l_thigh">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.00104" ixy="0" ixz="0" iyy="0.00104" iyz="0" izz="8e-05"/></inertial>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.2"/></geometry></collision>
  </link>
  <link name="l_shank">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.00104" ixy="0" ixz="0" iyy="0.00104" iyz="0" izz="8e-05"/></inertial>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.2"/></geometry></collision>
  </link>
  <link name="l_foot">
    <inertial><origin xyz="0.02 0 -0.01" rpy="0 0 0"/><mass value="0.1"/><inertia ixx="5.66666667e-05" ixy="0" ixz="0" iyy="0.000216666667" iyz="0" izz="0.000266666667"/></inertial>
    <collision><origin xyz="0.02 0 -0.01" rpy="0 0 0"/><geometry><box size="0.16 0.08 0.02"/></geometry></collision>
  </link>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.00104" ixy="0" ixz="0" iyy="0.00104" iyz="0" izz="8e-05"/></inertial>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.2"/></geometry></collision>
  </link>
  <link name="r_shank">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.00104" ixy="0" ixz="0" iyy="0.00104" iyz="0" izz="8e-05"/></inertial>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><box size="0.04 0.04 0.2"/></geometry></collision>
  </link>
  <link name="r_foot">
    <inertial><origin xyz="0.02 0 -0.01" rpy="0 0 0"/><mass value="0.1"/><inertia ixx="5.66666667e-05" ixy="0" ixz="0" iyy="0.000216666667" iyz="0" izz="0.000266666667"/></inertial>
    <collision><origin xyz="0.02 0 -0.01" rpy="0 0 0"/><geometry><box size="0.16 0.08 0.02"/></geometry></collision>
  </link>
  <link name="imu_board"/>
  <link name="eye"/>
  <link name="l_sole"/>
  <link name="r_sole"/>
  <joint name="imu_mount" type="fixed"><parent link="pelvis"/><child link="imu_board"/><origin xyz="0 0 0.05" rpy="0 0 0"/></joint>
  <joint name="neck_pan" type="revolute"><parent link="pelvis"/><child link="head"/><origin xyz="0 0 0.12" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1.2" upper="1.2" effort="6.0" velocity="6.0"/></joint>
  <joint name="eye_mount" type="fixed"><parent link="head"/><child link="eye"/><origin xyz="0.04 0 0.05" rpy="0 0.3 0"/></joint>
  <joint name="l_hip" type="revolute"><parent link="pelvis"/><child link="l_thigh"/><origin xyz="0 0.06 -0.02" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.0" effort="6.0" velocity="6.0"/></joint>
  <joint name="l_knee" type="revolute"><parent link="l_thigh"/><child link="l_shank"/><origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0.0" upper="2.0" effort="6.0" velocity="6.0"/></joint>
  <joint name="l_ankle" type="revolute"><parent link="l_shank"/><child link="l_foot"/><origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.0" upper="1.0" effort="6.0" velocity="6.0"/></joint>
  <joint name="l_sole_mount" type="fixed"><parent link="l_foot"/><child link="l_sole"/><origin xyz="0 0 -0.02" rpy="0 0 0"/></joint>
  <joint name="r_hip" type="revolute"><parent link="pelvis"/><child link="r_thigh"/><origin xyz="0 -0.06 -0.02" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.0" effort="6.0" velocity="6.0"/></joint>
  <joint name="r_knee" type="revolute"><parent link="r_thigh"/><child link="r_shank"/><origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0.0" upper="2.0" effort="6.0" velocity="6.0"/></joint>
  <joint name="r_ankle" type="revolute"><parent link="r_shank"/><child link="r_foot"/><origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.0" upper="1.0" effort="6.0" velocity="6.0"/></joint>
  <joint name="r_sole_mount" type="fixed"><parent link="r_foot"/><child link="r_sole"/><origin xyz="0 0 -0.02" rpy="0 0 0"/></joint>
</robot>
