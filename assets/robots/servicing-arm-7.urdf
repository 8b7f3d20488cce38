<?xml version="1.0"?>
<!--
  A 7-joint spatial arm on a servicing-satellite bus, for spacearm ([system] urdf = ...): the
  6-joint servicing arm (servicing-arm.urdf: the same bus, bracket, shoulder, booms and tool)
  with a wrist yaw joint between its wrist pitch and its tool roll, as ESA's European Robotic
  Arm has (7 joints: roll-yaw-pitch at each end, an elbow pitch between). Seven joints leave
  four for a 3-D end-effector task in the reaction null space (docs/tasks.md).

  Not a copy of a flown arm. The numbers of servicing-arm.urdf, plus:
      wrist yaw link         5 kg  r 0.05 m  l 0.15 m  (the 6th arm joint: yaw, about the wrist's x)
  a solid cylinder as the other wrist links (I = m r^2 / 2 about its axis, m (3 r^2 + l^2) / 12
  across). It reaches 2.55 m from the shoulder pitch joint and weighs 57 kg on a 500 kg bus.
  The joints are rated faster than the 6-joint arm's (shoulder and elbow 0.6 rad/s, the wrist
  1.0 rad/s; 40-150 N m), so that a reach
  of a few seconds stays inside their limits.
-->
<robot name="servicing-arm-7">
  <link name="bus">
    <inertial>
      <origin xyz="0.02 -0.01 0.05" rpy="0 0 0"/>
      <mass value="500"/>
      <inertia ixx="123.333" ixy="0" ixz="0" iyy="141.667" iyz="0" izz="101.667"/>
    </inertial>
  </link>

  <joint name="bracket_mount" type="fixed">
    <parent link="bus"/>
    <child link="shoulder_bracket"/>
    <origin xyz="0.3 0 0.7" rpy="0 0 0"/>
  </joint>
  <link name="shoulder_bracket">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.015"/>
    </inertial>
  </link>

  <joint name="shoulder_yaw" type="revolute">
    <parent link="shoulder_bracket"/>
    <child link="shoulder_housing"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71" upper="4.71" effort="150" velocity="0.6"/>
  </joint>
  <link name="shoulder_housing">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.03947" ixy="0" ixz="0" iyy="0.03947" iyz="0" izz="0.0256"/>
    </inertial>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_housing"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="150" velocity="0.6"/>
  </joint>
  <!-- The cylinders of the upper arm and forearm lie along x: their inertial frames are turned
       by pitch pi/2 so that the tensor's z (the cylinder's axis) is the link's x. -->
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="16"/>
      <inertia ixx="1.3477" ixy="0" ixz="0" iyy="1.3477" iyz="0" izz="0.0288"/>
    </inertial>
  </link>

  <joint name="elbow_pitch" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="1.0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="100" velocity="0.6"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.45 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="12"/>
      <inertia ixx="0.8175" ixy="0" ixz="0" iyy="0.8175" iyz="0" izz="0.015"/>
    </inertial>
  </link>

  <!-- From here each frame's z is the roll axis, the forearm's x. -->
  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_roll_link"/>
    <origin xyz="0.9 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71" upper="4.71" effort="40" velocity="1.0"/>
  </joint>
  <link name="wrist_roll_link">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.0125" ixy="0" ixz="0" iyy="0.0125" iyz="0" izz="0.00625"/>
    </inertial>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_roll_link"/>
    <child link="wrist_pitch_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="1.0"/>
  </joint>
  <link name="wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.0125" ixy="0" ixz="0" iyy="0.0125" iyz="0" izz="0.00625"/>
    </inertial>
  </link>

  <joint name="wrist_yaw" type="revolute">
    <parent link="wrist_pitch_link"/>
    <child link="wrist_yaw_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="1.0"/>
  </joint>
  <link name="wrist_yaw_link">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.0125" ixy="0" ixz="0" iyy="0.0125" iyz="0" izz="0.00625"/>
    </inertial>
  </link>

  <joint name="tool_roll" type="revolute">
    <parent link="wrist_yaw_link"/>
    <child link="tool_flange"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71" upper="4.71" effort="40" velocity="1.0"/>
  </joint>
  <link name="tool_flange">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.0126" ixy="0" ixz="0" iyy="0.0126" iyz="0" izz="0.0108"/>
    </inertial>
  </link>

  <joint name="tool_frame_mount" type="fixed">
    <parent link="tool_flange"/>
    <child link="tool_frame"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
  <link name="tool_frame"/>
</robot>
