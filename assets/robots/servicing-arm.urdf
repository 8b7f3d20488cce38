<?xml version="1.0"?>
<!--
  A 6-joint spatial arm on a servicing-satellite bus, for spacearm ([system] urdf = ...).

  Not a copy of a flown arm: plausible numbers from scaled reasoning. ESA's European Robotic Arm
  (ERA) is about 11.3 m long and 630 kg with 7 joints, some 56 kg per metre of arm, joints and
  electronics included; arms studied for servicing small satellites are 2-3 m long and a few
  tens of kg. This one reaches 2.4 m from the shoulder pitch joint and weighs 52 kg (about
  22 kg/m, ERA's figure scaled down for a lighter payload class), on a 500 kg bus.

  - bus: a solid box 1.2 x 1.0 x 1.4 m (x, y, z) of 500 kg, I = m (b^2 + c^2) / 12 about each
    axis; its centre of mass a few cm off the geometric centre (the root frame), as equipment
    leaves it; a 3 kg mounting bracket (fixed, merged into the base) on the +z face.
  - each arm link: a solid cylinder of mass m, radius r, length l along the link,
    I = m r^2 / 2 about its axis and m (3 r^2 + l^2) / 12 across it, its mass taken to include
    the drive at its proximal joint:
      shoulder yaw housing   8 kg  r 0.08 m  l 0.20 m  (joint 1: yaw, about the bus's z)
      upper arm             16 kg  r 0.06 m  l 1.00 m  (joint 2: shoulder pitch, about y)
      forearm               12 kg  r 0.05 m  l 0.90 m  (joint 3: elbow pitch, about y)
      wrist roll link        5 kg  r 0.05 m  l 0.15 m  (joint 4: roll, along the forearm)
      wrist pitch link       5 kg  r 0.05 m  l 0.15 m  (joint 5: pitch, about y)
      tool flange            6 kg  r 0.06 m  l 0.12 m  (joint 6: roll; tool changer included)
  - the end effector: the massless tool frame 0.2 m past joint 6.
  At zero angles the arm stands on the bus's top face and points along +x. The wrist's frames
  are turned (rpy) so that their z is the roll axis, as URDF arms usually are: spacearm composes
  the rotations into the bus's orientation. The joint limits are a slow space arm's (0.1-0.2
  rad/s, 40-150 N m): spacearm clips the controller's torque to the efforts and reports the
  angles and rates past their limits; the step case asks more of them than they give.
-->
<robot name="servicing-arm">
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
    <limit lower="-4.71" upper="4.71" effort="150" velocity="0.1"/>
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
    <limit lower="-3.14" upper="3.14" effort="150" velocity="0.1"/>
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
    <limit lower="-3.14" upper="3.14" effort="100" velocity="0.1"/>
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
    <limit lower="-4.71" upper="4.71" effort="40" velocity="0.2"/>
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
    <limit lower="-2.0" upper="2.0" effort="40" velocity="0.2"/>
  </joint>
  <link name="wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.0125" ixy="0" ixz="0" iyy="0.0125" iyz="0" izz="0.00625"/>
    </inertial>
  </link>

  <joint name="tool_roll" type="revolute">
    <parent link="wrist_pitch_link"/>
    <child link="tool_flange"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.71" upper="4.71" effort="40" velocity="0.2"/>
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
