<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- NUgus humanoid, Kestrel project model. Derived from the onshape-to-robot export in Tom0Brien/tinyrobotics
     data/urdfs/nugus.urdf (MIT); the edits are listed in robot/nugus/README.md. SI units, radians. -->
<robot name="nugus">
  <!-- read by MuJoCo only (other parsers ignore it): keep fixed-joint frames as bodies, use the inertials as
       given (massless frames stay massless) -->
  <mujoco>
    <compiler discardvisual="false" fusestatic="false" inertiafromgeom="false" angle="radian"/>
  </mujoco>

  <!-- torso (root; IMU frame imu at its origin) -->
  <link name="torso">
    <inertial>
      <origin xyz="-0.000971341 -7.63301e-05 0.0898493" rpy="0 0 0"/>
      <mass value="1.83264"/>
      <inertia ixx="0.0154924" ixy="9.19136e-05" ixz="-0.00117023" iyy="0.0131549" iyz="2.21205e-06" izz="0.00592676"/>
    </inertial>
    <collision>
      <origin xyz="-0.002001 -1e-05 0.108568" rpy="0 0 0"/>
      <geometry><box size="0.139509 0.189983 0.261804"/></geometry>
    </collision>
  </link>
  <joint name="imu" type="fixed">
    <parent link="torso"/>
    <child link="imu"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="imu"/>

  <!-- left leg -->
  <joint name="left_hip_yaw" type="revolute">
    <parent link="torso"/>
    <child link="left_hip_yaw"/>
    <origin xyz="0 0.055 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" effort="10.0" velocity="5.76"/>
  </joint>
  <link name="left_hip_yaw">
    <inertial>
      <origin xyz="-0.0021828 -0.00894798 -0.0247563" rpy="0 0 0"/>
      <mass value="0.0594023"/>
      <inertia ixx="0.000118627" ixy="-4.66981e-07" ixz="-1.50388e-06" iyy="5.24124e-05" iyz="1.01414e-07" izz="0.000103641"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.007237 -0.03675" rpy="0 0 0"/>
      <geometry><box size="0.1085 0.094026 0.0735"/></geometry>
    </collision>
  </link>
  <joint name="left_hip_roll" type="revolute">
    <parent link="left_hip_yaw"/>
    <child link="left_hip_roll"/>
    <origin xyz="0.0221332 0 -0.0545" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="1.0" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="left_hip_roll">
    <inertial>
      <origin xyz="0.015733 -0.000686158 -0.0217073" rpy="0 0 0"/>
      <mass value="0.395953"/>
      <inertia ixx="0.000314298" ixy="1.5275e-09" ixz="0" iyy="0.000375808" iyz="5.62038e-06" izz="0.000127785"/>
    </inertial>
    <collision>
      <origin xyz="0.021138 0.00135 -0.026825" rpy="0 0 0"/>
      <geometry><box size="0.072453 0.0553 0.09385"/></geometry>
    </collision>
  </link>
  <joint name="left_hip_pitch" type="revolute">
    <parent link="left_hip_roll"/>
    <child link="left_upper_leg"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.4" upper="1.4" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="left_upper_leg">
    <inertial>
      <origin xyz="0.144296 0.0401097 0.000258488" rpy="0 0 0"/>
      <mass value="0.313357"/>
      <inertia ixx="0.000224379" ixy="-0.00012767" ixz="-4.07576e-06" iyy="0.00166178" iyz="-8.94105e-07" izz="0.00160067"/>
    </inertial>
    <collision>
      <origin xyz="0.103064 0.030367 0" rpy="0 0 0"/>
      <geometry><box size="0.246269 0.093471 0.073"/></geometry>
    </collision>
  </link>
  <joint name="left_knee_pitch" type="revolute">
    <parent link="left_upper_leg"/>
    <child link="left_lower_leg"/>
    <origin xyz="0.206046 0.0569501 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="2.7" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="left_lower_leg">
    <inertial>
      <origin xyz="0.1001 0.00388186 -1.61259e-08" rpy="0 0 0"/>
      <mass value="0.0893011"/>
      <inertia ixx="9.01254e-05" ixy="1.57184e-09" ixz="0" iyy="0.000408951" iyz="0" izz="0.0003363"/>
    </inertial>
    <collision>
      <origin xyz="0.100101 0.001 0" rpy="0 0 0"/>
      <geometry><box size="0.229203 0.031 0.078"/></geometry>
    </collision>
  </link>
  <joint name="left_ankle_pitch" type="revolute">
    <parent link="left_lower_leg"/>
    <child link="left_ankle"/>
    <origin xyz="0.200203 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.0" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="left_ankle">
    <inertial>
      <origin xyz="-0.015733 0.0219762 0.000512596" rpy="0 0 0"/>
      <mass value="0.329993"/>
      <inertia ixx="0.000265762" ixy="1.27304e-09" ixz="0" iyy="0.000157847" iyz="3.6829e-06" izz="0.000265677"/>
    </inertial>
    <collision>
      <origin xyz="-0.01805 0.027094 -0.001668" rpy="0 0 0"/>
      <geometry><box size="0.066276 0.094388 0.0553"/></geometry>
    </collision>
  </link>
  <joint name="left_ankle_roll" type="revolute">
    <parent link="left_ankle"/>
    <child link="left_foot"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7" upper="0.7" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="left_foot">
    <inertial>
      <origin xyz="0.0248226 0.00798542 0.033284" rpy="0 0 0"/>
      <mass value="0.245581"/>
      <inertia ixx="0.00134722" ixy="-9.73697e-06" ixz="2.7382e-08" iyy="0.00108383" iyz="-1.34065e-05" izz="0.000332029"/>
    </inertial>
    <collision>
      <origin xyz="0.009503 0.010944 0.02116" rpy="0 0 0"/>
      <geometry><box size="0.056993 0.131581 0.215821"/></geometry>
    </collision>
  </link>
  <joint name="left_foot_base" type="fixed">
    <parent link="left_foot"/>
    <child link="left_foot_base"/>
    <origin xyz="0.038 0 0" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="left_foot_base">
  </link>

  <!-- right leg -->
  <joint name="right_hip_yaw" type="revolute">
    <parent link="torso"/>
    <child link="right_hip_yaw"/>
    <origin xyz="0 -0.055 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" effort="10.0" velocity="5.76"/>
  </joint>
  <link name="right_hip_yaw">
    <inertial>
      <origin xyz="-0.00218277 0.0089479 -0.0247564" rpy="0 0 0"/>
      <mass value="0.0594022"/>
      <inertia ixx="0.000118626" ixy="4.67166e-07" ixz="-1.50417e-06" iyy="5.24117e-05" iyz="-1.01073e-07" izz="0.000103641"/>
    </inertial>
    <collision>
      <origin xyz="0 0.007237 -0.03675" rpy="0 0 0"/>
      <geometry><box size="0.1085 0.094026 0.0735"/></geometry>
    </collision>
  </link>
  <joint name="right_hip_roll" type="revolute">
    <parent link="right_hip_yaw"/>
    <child link="right_hip_roll"/>
    <origin xyz="0.0221332 0 -0.0545" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="0.5" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="right_hip_roll">
    <inertial>
      <origin xyz="0.015733 -0.000232251 -0.0218286" rpy="0 0 0"/>
      <mass value="0.395953"/>
      <inertia ixx="0.000316367" ixy="-9.04561e-09" ixz="0" iyy="0.000378025" iyz="1.97787e-06" izz="0.000127637"/>
    </inertial>
    <collision>
      <origin xyz="0.01805 -0.00315 -0.02695" rpy="0 0 0"/>
      <geometry><box size="0.066276 0.0553 0.0941"/></geometry>
    </collision>
  </link>
  <joint name="right_hip_pitch" type="revolute">
    <parent link="right_hip_roll"/>
    <child link="right_upper_leg"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.4" upper="1.4" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="right_upper_leg">
    <inertial>
      <origin xyz="0.144343 0.0400917 -0.000278506" rpy="0 0 0"/>
      <mass value="0.313809"/>
      <inertia ixx="0.000224588" ixy="-0.000159275" ixz="4.71407e-06" iyy="0.0016624" iyz="8.15625e-07" izz="0.0016013"/>
    </inertial>
    <collision>
      <origin xyz="0.103064 0.030367 0" rpy="0 0 0"/>
      <geometry><box size="0.246269 0.093471 0.073"/></geometry>
    </collision>
  </link>
  <joint name="right_knee_pitch" type="revolute">
    <parent link="right_upper_leg"/>
    <child link="right_lower_leg"/>
    <origin xyz="0.206046 0.0569501 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="2.7" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="right_lower_leg">
    <inertial>
      <origin xyz="0.100103 0.00388186 1.61259e-08" rpy="0 0 0"/>
      <mass value="0.0893011"/>
      <inertia ixx="9.01254e-05" ixy="-1.57184e-09" ixz="0" iyy="0.000408951" iyz="0" izz="0.0003363"/>
    </inertial>
    <collision>
      <origin xyz="0.100101 0.001 0" rpy="0 0 0"/>
      <geometry><box size="0.229203 0.031 0.078"/></geometry>
    </collision>
  </link>
  <joint name="right_ankle_pitch" type="revolute">
    <parent link="right_lower_leg"/>
    <child link="right_ankle"/>
    <origin xyz="0.200203 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.0" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="right_ankle">
    <inertial>
      <origin xyz="-0.015733 0.0218226 0.000508968" rpy="0 0 0"/>
      <mass value="0.329993"/>
      <inertia ixx="0.000263648" ixy="7.53715e-09" ixz="0" iyy="0.000157848" iyz="3.69071e-06" izz="0.000263561"/>
    </inertial>
    <collision>
      <origin xyz="-0.017756 0.026944 -0.001668" rpy="0 0 0"/>
      <geometry><box size="0.065688 0.094088 0.0553"/></geometry>
    </collision>
  </link>
  <joint name="right_ankle_roll" type="revolute">
    <parent link="right_ankle"/>
    <child link="right_foot"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7" upper="0.7" effort="12.9" velocity="6.0"/>
  </joint>
  <link name="right_foot">
    <inertial>
      <origin xyz="0.024823 -0.00798676 0.0332808" rpy="0 0 0"/>
      <mass value="0.245567"/>
      <inertia ixx="0.00134712" ixy="9.73589e-06" ixz="2.22656e-08" iyy="0.00108376" iyz="1.34039e-05" izz="0.000331997"/>
    </inertial>
    <collision>
      <origin xyz="0.009507 -0.010945 0.02116" rpy="0 0 0"/>
      <geometry><box size="0.056987 0.131579 0.215821"/></geometry>
    </collision>
  </link>
  <joint name="right_foot_base" type="fixed">
    <parent link="right_foot"/>
    <child link="right_foot_base"/>
    <origin xyz="0.038 0 0" rpy="0 -1.5707963267948966 0"/>
  </joint>
  <link name="right_foot_base">
  </link>

  <!-- head and cameras -->
  <joint name="neck_yaw" type="revolute">
    <parent link="torso"/>
    <child link="neck"/>
    <origin xyz="-0.008 0 0.20825" rpy="0 0 -3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" effort="7.3" velocity="8.17"/>
  </joint>
  <link name="neck">
    <inertial>
      <origin xyz="-0.000244686 -0.000118134 0.0329091" rpy="0 0 0"/>
      <mass value="0.165011"/>
      <inertia ixx="6.78379e-05" ixy="0" ixz="0" iyy="5.66275e-05" iyz="2.05608e-06" izz="3.85117e-05"/>
    </inertial>
    <collision>
      <origin xyz="-0.000245 -0.002755 0.030682" rpy="0 0 0"/>
      <geometry><box size="0.0402 0.05 0.062835"/></geometry>
    </collision>
  </link>
  <joint name="head_pitch" type="revolute">
    <parent link="neck"/>
    <child link="head"/>
    <origin xyz="-0.00024471 -0.000255294 0.0481" rpy="1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="1.3" effort="7.3" velocity="8.17"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="-0.0665563 -0.0103216 -0.000100617" rpy="0 0 0"/>
      <mass value="0.473503"/>
      <inertia ixx="0.0019685" ixy="6.68987e-06" ixz="8.0299e-06" iyy="0.0014533" iyz="-1.73055e-07" izz="0.00107445"/>
    </inertial>
    <collision>
      <origin xyz="-0.065929 -0.004332 -0.000205" rpy="0 0 0"/>
      <geometry><box size="0.162238 0.155643 0.157797"/></geometry>
    </collision>
  </link>
  <joint name="left_camera" type="fixed">
    <parent link="head"/>
    <child link="left_camera"/>
    <origin xyz="-0.0648803 -0.0699522 0.033795" rpy="1.5707963267948966 0 -1.53588974175501"/>
  </joint>
  <link name="left_camera">
  </link>
  <joint name="right_camera" type="fixed">
    <parent link="head"/>
    <child link="right_camera"/>
    <origin xyz="-0.0648803 -0.0699522 -0.034205" rpy="1.5707963267948966 0 -1.53588974175501"/>
  </joint>
  <link name="right_camera">
  </link>

  <!-- arms -->
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="left_shoulder"/>
    <origin xyz="0 0.077 0.17725" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="3.14" effort="7.3" velocity="8.17"/>
  </joint>
  <link name="left_shoulder">
    <inertial>
      <origin xyz="-3.61374e-05 -0.00254925 0.0287427" rpy="0 0 0"/>
      <mass value="0.0845502"/>
      <inertia ixx="7.30295e-05" ixy="1.04146e-07" ixz="-7.55192e-08" iyy="9.74311e-05" iyz="-3.99116e-06" izz="9.33613e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.000721 0.039687" rpy="0 0 0"/>
      <geometry><box size="0.08 0.081442 0.079373"/></geometry>
    </collision>
  </link>
  <joint name="left_shoulder_roll" type="revolute">
    <parent link="left_shoulder"/>
    <child link="left_upper_arm"/>
    <origin xyz="0 -0.0100012 0.0479124" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="2.0" effort="7.3" velocity="8.17"/>
  </joint>
  <link name="left_upper_arm">
    <inertial>
      <origin xyz="0.045902 0.000372495 9.27204e-06" rpy="0 0 0"/>
      <mass value="0.29923"/>
      <inertia ixx="0.000626399" ixy="2.62861e-05" ixz="-3.50557e-05" iyy="0.000588449" iyz="6.36267e-06" izz="0.000985251"/>
    </inertial>
    <collision>
      <origin xyz="0.073032 -1.4e-05 0.010696" rpy="0 0 0"/>
      <geometry><box size="0.224838 0.079023 0.089595"/></geometry>
    </collision>
  </link>
  <joint name="left_elbow_pitch" type="revolute">
    <parent link="left_upper_arm"/>
    <child link="left_lower_arm"/>
    <origin xyz="0.1575 -5.57465e-05 0.02695" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="0.0" effort="7.3" velocity="8.17"/>
  </joint>
  <link name="left_lower_arm">
    <inertial>
      <origin xyz="-0.000605553 -0.0509966 6.9181e-05" rpy="0 0 0"/>
      <mass value="0.287325"/>
      <inertia ixx="0.000778471" ixy="-5.29345e-05" ixz="1.09973e-05" iyy="0.000543727" iyz="3.47398e-05" izz="0.0011506"/>
    </inertial>
    <collision>
      <origin xyz="-0.002479 -0.095649 -0.002522" rpy="0 0 0"/>
      <geometry><box size="0.082572 0.258298 0.050922"/></geometry>
    </collision>
  </link>
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="torso"/>
    <child link="right_shoulder"/>
    <origin xyz="0 -0.077 0.17725" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="3.14" effort="7.3" velocity="8.17"/>
  </joint>
  <link name="right_shoulder">
    <inertial>
      <origin xyz="-3.46247e-05 -0.00254925 -0.0287427" rpy="0 0 0"/>
      <mass value="0.0845501"/>
      <inertia ixx="7.30296e-05" ixy="1.04639e-07" ixz="7.5393e-08" iyy="9.74312e-05" iyz="3.99136e-06" izz="9.33615e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.000734 -0.039681" rpy="0 0 0"/>
      <geometry><box size="0.08 0.081467 0.079362"/></geometry>
    </collision>
  </link>
  <joint name="right_shoulder_roll" type="revolute">
    <parent link="right_shoulder"/>
    <child link="right_upper_arm"/>
    <origin xyz="0 -0.0100012 -0.0479124" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="0.5" effort="7.3" velocity="8.17"/>
  </joint>
  <link name="right_upper_arm">
    <inertial>
      <origin xyz="0.0458986 -0.000371241 0.000118834" rpy="0 0 0"/>
      <mass value="0.299218"/>
      <inertia ixx="0.000626351" ixy="3.14812e-05" ixz="-3.41719e-05" iyy="0.000588348" iyz="-6.3835e-06" izz="0.000985155"/>
    </inertial>
    <collision>
      <origin xyz="0.073028 1.4e-05 0.010696" rpy="0 0 0"/>
      <geometry><box size="0.22483 0.079023 0.089595"/></geometry>
    </collision>
  </link>
  <joint name="right_elbow_pitch" type="revolute">
    <parent link="right_upper_arm"/>
    <child link="right_lower_arm"/>
    <origin xyz="0.1575 5.57465e-05 0.02695" rpy="-1.5707963267948966 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="0.0" effort="7.3" velocity="8.17"/>
  </joint>
  <link name="right_lower_arm">
    <inertial>
      <origin xyz="-0.00060488 -0.0510002 -6.85101e-05" rpy="0 0 0"/>
      <mass value="0.28735"/>
      <inertia ixx="0.000778625" ixy="3.06735e-05" ixz="9.86034e-06" iyy="0.000543818" iyz="-3.47472e-05" izz="0.00115082"/>
    </inertial>
    <collision>
      <origin xyz="-0.002479 -0.095659 0.002539" rpy="0 0 0"/>
      <geometry><box size="0.082572 0.258318 0.050957"/></geometry>
    </collision>
  </link>
</robot>
