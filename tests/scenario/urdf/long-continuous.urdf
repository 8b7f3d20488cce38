<?xml version="1.0"?>
<!-- A long arm of ten continuous joints on a 50 kg base, 1.5 m links, its axes alternating z
     and y, ending in a tool link with a Gazebo-style 1e-5 kg mass (as exporters give frame
     links so that simulators keep them). -->
<robot name="long-continuous">
  <link name="base">
    <inertial>
      <mass value="50"/>
      <inertia ixx="5" ixy="0" ixz="0" iyy="5" iyz="0" izz="5"/>
    </inertial>
  </link>
  <joint name="roll_1" type="continuous">
    <parent link="base"/>
    <child link="segment_1"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_1">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_2" type="continuous">
    <parent link="segment_1"/>
    <child link="segment_2"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_2">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_3" type="continuous">
    <parent link="segment_2"/>
    <child link="segment_3"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_3">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_4" type="continuous">
    <parent link="segment_3"/>
    <child link="segment_4"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_4">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_5" type="continuous">
    <parent link="segment_4"/>
    <child link="segment_5"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_5">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_6" type="continuous">
    <parent link="segment_5"/>
    <child link="segment_6"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_6">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_7" type="continuous">
    <parent link="segment_6"/>
    <child link="segment_7"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_7">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_8" type="continuous">
    <parent link="segment_7"/>
    <child link="segment_8"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_8">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_9" type="continuous">
    <parent link="segment_8"/>
    <child link="segment_9"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_9">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="roll_10" type="continuous">
    <parent link="segment_9"/>
    <child link="segment_10"/>
    <origin xyz="1.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="40" velocity="1.0"/>
  </joint>
  <link name="segment_10">
    <inertial>
      <origin xyz="0.75 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.57" iyz="0" izz="0.57"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="segment_10"/>
    <child link="tool"/>
    <origin xyz="1.6 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool">
    <inertial>
      <mass value="1e-5"/>
      <inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/>
    </inertial>
  </link>
</robot>
