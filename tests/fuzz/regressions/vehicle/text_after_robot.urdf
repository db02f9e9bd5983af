<?xml version="1.0"?>
<!-- One 100 kg body on a vertical spring-damper to the track:
     f = sqrt(k/m)/2pi = 5.0329 Hz, zeta = c/(2 sqrt(k m)) = 0.031623. -->
<robot name="mass_on_spring">
  <link name="track"/>
  <link name="mass">
    <inertial>
      <mass value="100"/>
      <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="mass_joint" type="floating">
    <parent link="track"/>
    <child link="mass"/>
    <origin xyz="0 0 1"/>
    <dofs>z</dofs>
  </joint>
  <spring_damper name="spring" parent="track" child="mass">
    <origin xyz="0 0 0.5"/>
    <stiffness z_N_m="1e5"/>
    <damping z_Ns_m="200"/>
  </spring_damper>
</robot>

<robot name="second"/>
