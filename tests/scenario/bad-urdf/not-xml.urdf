<?xml version="1.0"?>
<robot name="x">
  <link name="base">
    <inertial>
  </link>
</robot>
