<?xml version="1.0"?>
<robot name="only_wheelset">
  <link name="track"/>
  <link name="wheelset">
    <inertial><mass value="1500"/><inertia ixx="800" iyy="100" izz="800" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="wheelset_joint" type="floating">
    <parent link="track"/><child link="wheelset"/><origin xyz="0 0 0.46"/><dofs>z</dofs>
  </joint>
  <wheelset link="wheelset"/>
</robot>
