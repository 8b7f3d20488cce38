<?xml version="1.0"?>
<!--
  Table 4 of Kharabian (2014) as a URDF: the built-in default system (model::table4()).
  The base (the paper's link 1): 4 kg, I = 0.4 kg m^2 (isotropic), its frame at its centre of
  mass; links 2 and 3: 1 kg, I = 0.1 kg m^2, 1 m long with the centre of mass halfway; joints
  J2 and J3 about z, J2 0.5 m along x from the base's centre of mass; the end effector at the
  far end of link 3. Each link's frame is at its joint, as URDF arms usually are.
-->
<robot name="table4">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.4" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4"/>
    </inertial>
  </link>

  <joint name="J2" type="continuous">
    <parent link="base"/>
    <child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>

  <joint name="J3" type="continuous">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>

  <joint name="end_effector_mount" type="fixed">
    <parent link="link3"/>
    <child link="end_effector"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="end_effector"/>
</robot>
