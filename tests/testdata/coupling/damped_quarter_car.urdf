<?xml version="1.0"?>
<!-- Yang & Yau's sprung mass (5750 kg on 1595 kN/m) with a 50 kN s/m
     damper (26% of critical) on a 1000 kg wheelset: what the suspension
     feels depends on the rail's velocity under the moving wheel, and the
     wheel's inertia loads the beam. -->
<robot name="damped_quarter_car">
  <link name="track"/>
  <link name="body">
    <inertial>
      <mass value="5750"/>
      <inertia ixx="100" iyy="100" izz="100" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="body_joint" type="floating">
    <parent link="track"/>
    <child link="body"/>
    <origin xyz="0 0 1.0"/>
    <dofs>z</dofs>
  </joint>
  <link name="wheelset">
    <inertial>
      <mass value="1000"/>
      <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset"/>
    <origin xyz="0 0 0.46"/>
    <dofs>z</dofs>
  </joint>
  <wheelset link="wheelset"/>
  <spring_damper name="suspension" stage="primary" parent="wheelset" child="body">
    <origin xyz="0 0 0.7"/>
    <stiffness z_N_m="1595e3"/>
    <damping z_Ns_m="50e3"/>
  </spring_damper>
</robot>
