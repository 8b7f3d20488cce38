<?xml version="1.0"?>
<robot name="b">
  <link name="base">
    <inertial>
      <mass value="4"/>
      <inertia ixx="0.4" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4"/>
    </inertial>
  </link>
</robot>
