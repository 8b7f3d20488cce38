<?xml version="1.0"?>
<!--
  A 7-joint arm of 17.2 m on a 6 t bus, shaped after the published figures of the Space
  Station Remote Manipulator System (17.6 m, about 1800 kg, 7 joints: shoulder roll, yaw and
  pitch, elbow pitch, wrist pitch, yaw and roll; two booms of about 7.1 m and 0.35 m across).
  Not a copy of the flown arm: each joint housing 0.5 m long, 150 kg (motor, gearbox,
  electronics), a solid cylinder of radius 0.25 m; each boom a thin-walled tube of 375 kg,
  7.1 m long, radius 0.175 m (I = m r^2 about its axis, m (6 r^2 + l^2)/12 across). Efforts of
  1.5 kN m per joint, +-270 deg. The bus: a 3 x 3 x 4 m box of 6000 kg.
-->
<robot name="ssrms-like">
  <link name="bus">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="6000"/>
      <inertia ixx="12500" ixy="0" ixz="0" iyy="12500" iyz="0" izz="9000"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="3 3 4"/></geometry>
    </visual>
  </link>
  <joint name="bus_mount" type="fixed">
    <parent link="bus"/>
    <child link="shoulder_base"/>
    <origin xyz="0 0 2" rpy="0 0 0"/>
  </joint>
  <link name="shoulder_base">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="50"/>
      <inertia ixx="1.29167" ixy="0" ixz="0" iyy="1.29167" iyz="0" izz="2.25"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.3" length="0.2"/></geometry>
    </visual>
  </link>
  <joint name="shoulder_roll" type="revolute">
    <parent link="shoulder_base"/>
    <child link="shoulder_roll_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71239" upper="4.71239" effort="1500" velocity="0.07"/>
  </joint>
  <link name="shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="150"/>
      <inertia ixx="5.46875" ixy="0" ixz="0" iyy="5.46875" iyz="0" izz="4.6875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.5"/></geometry>
    </visual>
  </link>
  <joint name="shoulder_yaw" type="revolute">
    <parent link="shoulder_roll_link"/>
    <child link="shoulder_yaw_link"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-4.71239" upper="4.71239" effort="1500" velocity="0.07"/>
  </joint>
  <link name="shoulder_yaw_link">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="150"/>
      <inertia ixx="5.46875" ixy="0" ixz="0" iyy="5.46875" iyz="0" izz="4.6875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.5"/></geometry>
    </visual>
  </link>
  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_yaw_link"/>
    <child link="upper_boom"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.71239" upper="4.71239" effort="1500" velocity="0.07"/>
  </joint>
  <link name="upper_boom">
    <inertial>
      <origin xyz="0 0 3.55" rpy="0 0 0"/>
      <mass value="375"/>
      <inertia ixx="1581.05" ixy="0" ixz="0" iyy="1581.05" iyz="0" izz="11.4844"/>
    </inertial>
    <visual>
      <origin xyz="0 0 3.55" rpy="0 0 0"/>
      <geometry><cylinder radius="0.175" length="7.1"/></geometry>
    </visual>
  </link>
  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_boom"/>
    <child link="lower_boom"/>
    <origin xyz="0 0 7.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.71239" upper="4.71239" effort="1500" velocity="0.07"/>
  </joint>
  <link name="lower_boom">
    <inertial>
      <origin xyz="0 0 3.55" rpy="0 0 0"/>
      <mass value="375"/>
      <inertia ixx="1581.05" ixy="0" ixz="0" iyy="1581.05" iyz="0" izz="11.4844"/>
    </inertial>
    <visual>
      <origin xyz="0 0 3.55" rpy="0 0 0"/>
      <geometry><cylinder radius="0.175" length="7.1"/></geometry>
    </visual>
  </link>
  <joint name="wrist_pitch" type="revolute">
    <parent link="lower_boom"/>
    <child link="wrist_pitch_link"/>
    <origin xyz="0 0 7.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.71239" upper="4.71239" effort="1500" velocity="0.07"/>
  </joint>
  <link name="wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="150"/>
      <inertia ixx="5.46875" ixy="0" ixz="0" iyy="5.46875" iyz="0" izz="4.6875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.5"/></geometry>
    </visual>
  </link>
  <joint name="wrist_yaw" type="revolute">
    <parent link="wrist_pitch_link"/>
    <child link="wrist_yaw_link"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-4.71239" upper="4.71239" effort="1500" velocity="0.07"/>
  </joint>
  <link name="wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="150"/>
      <inertia ixx="5.46875" ixy="0" ixz="0" iyy="5.46875" iyz="0" izz="4.6875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.5"/></geometry>
    </visual>
  </link>
  <joint name="wrist_roll" type="revolute">
    <parent link="wrist_yaw_link"/>
    <child link="end_effector_link"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71239" upper="4.71239" effort="1500" velocity="0.07"/>
  </joint>
  <link name="end_effector_link">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="150"/>
      <inertia ixx="5.46875" ixy="0" ixz="0" iyy="5.46875" iyz="0" izz="4.6875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.5"/></geometry>
    </visual>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="end_effector_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <link name="tool0">
  </link>
</robot>
