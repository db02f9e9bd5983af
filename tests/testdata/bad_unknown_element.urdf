<?xml version="1.0"?>
<!-- The mass on a spring with its stiffness a joint limit this reader does not model: refused, not ignored. -->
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
    <limit lower="0" upper="1"/>
  </joint>
  <spring_damper name="spring" parent="track" child="mass">
    <origin xyz="0 0 0.5"/>
    <stiffness z_N_m="1e5"/>
    <damping z_Ns_m="200"/>
  </spring_damper>
</robot>
