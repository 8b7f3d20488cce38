<?xml version="1.0"?>
<!--
  A 12-joint hyper-redundant arm of 3 m on a 300 kg bus (a snake arm of the kind studied for
  inspection in cluttered spaces): 12 links of 0.25 m and 3 kg, solid cylinders of radius
  0.04 m, joints alternating pitch (y) and yaw (x) along the arm's z. The bus: a 1.2 m cube of
  300 kg. Efforts 40 N m, +-120 deg.
-->
<robot name="snake-12">
  <link name="bus">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="300"/>
      <inertia ixx="72" ixy="0" ixz="0" iyy="72" iyz="0" izz="72"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.2 1.2 1.2"/></geometry>
    </visual>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="bus"/>
    <child link="segment_1"/>
    <origin xyz="0 0 0.6" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_1">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="segment_1"/>
    <child link="segment_2"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_2">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_3" type="revolute">
    <parent link="segment_2"/>
    <child link="segment_3"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_3">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_4" type="revolute">
    <parent link="segment_3"/>
    <child link="segment_4"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_4">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_5" type="revolute">
    <parent link="segment_4"/>
    <child link="segment_5"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_5">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_6" type="revolute">
    <parent link="segment_5"/>
    <child link="segment_6"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_6">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_7" type="revolute">
    <parent link="segment_6"/>
    <child link="segment_7"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_7">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_8" type="revolute">
    <parent link="segment_7"/>
    <child link="segment_8"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_8">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_9" type="revolute">
    <parent link="segment_8"/>
    <child link="segment_9"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_9">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_10" type="revolute">
    <parent link="segment_9"/>
    <child link="segment_10"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_10">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_11" type="revolute">
    <parent link="segment_10"/>
    <child link="segment_11"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_11">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="joint_12" type="revolute">
    <parent link="segment_11"/>
    <child link="segment_12"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="1"/>
  </joint>
  <link name="segment_12">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.016825" ixy="0" ixz="0" iyy="0.016825" iyz="0" izz="0.0024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.25"/></geometry>
    </visual>
  </link>
  <joint name="tip_mount" type="fixed">
    <parent link="segment_12"/>
    <child link="tip"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
  </joint>
  <link name="tip">
  </link>
</robot>
