<?xml version="1.0"?>
<!-- Yang & Yau's sprung mass (J. Eng. Mech. 1997): 5750 kg on a 1 kN/m spring (a moving force in effect),
     f_v = 0.066 Hz, on a 5 kg wheelset (nearly massless: the reference is a
     massless wheel) with its two wheels 1.5 m apart. -->
<robot name="quarter_car">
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
      <mass value="5"/>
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
    <stiffness z_N_m="1e3"/>
  </spring_damper>
</robot>
