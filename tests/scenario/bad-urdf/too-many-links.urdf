<?xml version="1.0"?>
<robot name="long">
  <link name="base">
    <inertial>
      <mass value="4"/>
      <inertia ixx="0.4" ixy="0" ixz="0" iyy="0.4" iyz="0" izz="0.4"/>
    </inertial>
  </link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><origin xyz="0.1 0 0"/></joint>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/></joint>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/><origin xyz="0.1 0 0"/></joint>
  <link name="l3"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j4" type="continuous"><parent link="l3"/><child link="l4"/><origin xyz="0.1 0 0"/></joint>
  <link name="l4"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j5" type="continuous"><parent link="l4"/><child link="l5"/><origin xyz="0.1 0 0"/></joint>
  <link name="l5"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/><origin xyz="0.1 0 0"/></joint>
  <link name="l6"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j7" type="continuous"><parent link="l6"/><child link="l7"/><origin xyz="0.1 0 0"/></joint>
  <link name="l7"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j8" type="continuous"><parent link="l7"/><child link="l8"/><origin xyz="0.1 0 0"/></joint>
  <link name="l8"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j9" type="continuous"><parent link="l8"/><child link="l9"/><origin xyz="0.1 0 0"/></joint>
  <link name="l9"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j10" type="continuous"><parent link="l9"/><child link="l10"/><origin xyz="0.1 0 0"/></joint>
  <link name="l10"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j11" type="continuous"><parent link="l10"/><child link="l11"/><origin xyz="0.1 0 0"/></joint>
  <link name="l11"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j12" type="continuous"><parent link="l11"/><child link="l12"/><origin xyz="0.1 0 0"/></joint>
  <link name="l12"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j13" type="continuous"><parent link="l12"/><child link="l13"/><origin xyz="0.1 0 0"/></joint>
  <link name="l13"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j14" type="continuous"><parent link="l13"/><child link="l14"/><origin xyz="0.1 0 0"/></joint>
  <link name="l14"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j15" type="continuous"><parent link="l14"/><child link="l15"/><origin xyz="0.1 0 0"/></joint>
  <link name="l15"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j16" type="continuous"><parent link="l15"/><child link="l16"/><origin xyz="0.1 0 0"/></joint>
  <link name="l16"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j17" type="continuous"><parent link="l16"/><child link="l17"/><origin xyz="0.1 0 0"/></joint>
  <link name="l17"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j18" type="continuous"><parent link="l17"/><child link="l18"/><origin xyz="0.1 0 0"/></joint>
  <link name="l18"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j19" type="continuous"><parent link="l18"/><child link="l19"/><origin xyz="0.1 0 0"/></joint>
  <link name="l19"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j20" type="continuous"><parent link="l19"/><child link="l20"/><origin xyz="0.1 0 0"/></joint>
  <link name="l20"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j21" type="continuous"><parent link="l20"/><child link="l21"/><origin xyz="0.1 0 0"/></joint>
  <link name="l21"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j22" type="continuous"><parent link="l21"/><child link="l22"/><origin xyz="0.1 0 0"/></joint>
  <link name="l22"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j23" type="continuous"><parent link="l22"/><child link="l23"/><origin xyz="0.1 0 0"/></joint>
  <link name="l23"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j24" type="continuous"><parent link="l23"/><child link="l24"/><origin xyz="0.1 0 0"/></joint>
  <link name="l24"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j25" type="continuous"><parent link="l24"/><child link="l25"/><origin xyz="0.1 0 0"/></joint>
  <link name="l25"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j26" type="continuous"><parent link="l25"/><child link="l26"/><origin xyz="0.1 0 0"/></joint>
  <link name="l26"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j27" type="continuous"><parent link="l26"/><child link="l27"/><origin xyz="0.1 0 0"/></joint>
  <link name="l27"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j28" type="continuous"><parent link="l27"/><child link="l28"/><origin xyz="0.1 0 0"/></joint>
  <link name="l28"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j29" type="continuous"><parent link="l28"/><child link="l29"/><origin xyz="0.1 0 0"/></joint>
  <link name="l29"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j30" type="continuous"><parent link="l29"/><child link="l30"/><origin xyz="0.1 0 0"/></joint>
  <link name="l30"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j31" type="continuous"><parent link="l30"/><child link="l31"/><origin xyz="0.1 0 0"/></joint>
  <link name="l31"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j32" type="continuous"><parent link="l31"/><child link="l32"/><origin xyz="0.1 0 0"/></joint>
  <link name="l32"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="j33" type="continuous"><parent link="l32"/><child link="l33"/><origin xyz="0.1 0 0"/></joint>
  <link name="l33"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
</robot>
