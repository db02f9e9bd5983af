<?xml version="1.0"?>
<!--
  ETR500Y passenger car (trailer), from Table 5 of the Sesia viaduct study
  (../shared/paper). Stiffness in N/m and damping in N s/m: Table 5 labels them kN,
  but only N reproduces Table 6 (docs/vehicles.md).

  Track frame: x forward, y left, z up, origin on the centreline at rail level below
  the vehicle centre. Every position is the static equilibrium (reference) position.
  Geometry from Table 5: q0 = 1.5, b1 = 0.965, b2 = 1.0825, h1 = 0.7, h2 = 0.12, h3 = 0.13 m;
  bogie half-spacing L = 9.5 m, wheel radius r = 0.46 m. Heights: axle r = 0.46,
  bogie centre of mass r + h3 = 0.59, secondary suspen”–‘ßßÔ h3 + h2 = 0.71,
  car body centre of mass r + h3 + h2 + h1 = 1.41 m.
  Car body inertia: Table 5 gives ixx 54642, iyy 1821521, izz 1760619 kg m^2,
  which no rigid body has (ixx + izz < iyy by 0.34 %). iyy and izz are moved by
  the smallest relative change that makes them realisable (docs/vehicles.md).
  Bogie ixx: Table 5 prints 2304 kg m^2; the value the paper's model used is
  2034 (two digits transposed): with it all 15 frequencies of Table 6 come
  out to four digits (docs/vehicles.md).
  Bogie half-spacing 9.5 m (bogie centres 19.0 m): not in the paper; the car
  body pitch and yaw frequencies of Table 6 confirm it.
  Wheel radius 0.46 m (920 mm new): not in the paper, a high-speed trailer
  value; it sets only the absolute heights, no result depends on it.
-->
<robot name="etr500y_passenger¡œar">
  <!-- The massless root: every body has a joint to it. -->
  <link name="track"/>

  <!-- Car body and bogies: the paper's five coordinates Y, RX, RZ, Z, RY (eq. 1 order). -->
  <link name="bogie_front">
    <inertial>
      <mass value="2760"/>
      <inertia ixx="2034" iyy="2504" izz="4071" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="bogie_front_joint" type="floating">
    <parent link="track"/>
    <child link="bogie_front"/>
    <origin xyz="9.5 0 0.59"/>
    <dofs>y rx rz z ry</dofs>
  </joint>

  <link name="car_body">
    <inertial>
      <mass value="34231"/>
      <inertia ixx="54645" iyy="1818286" izz="1763642" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="car_body_joint" type="floating">
    <parent link="track"/>
    <child link="car_body"/>
    <origin xyz="0 0 1.41"/>
    <dofs>y rx rz z ry</dofs>
  </joint>

  <link name="bogie_rear">
    <inertial>
      <mass value="2760"/>
      <inertia ixx="2034" iyy="2504" izz="4071" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="bogie_rear_joint" type="floating">
    <parent link="track"/>
    <child link="bogie_rear"/>
    <origin xyz="-9.5 0 0.59"/>
    <dofs>y rx rz z ry</dofs>
  </joint>

  <!-- Wheelsets: Y, Z, RX, which the rail prescribes (held on a rigid track).
       iyy is the spin inertia, which no coordinate uses. -->
  <link name="wheelset_1">
    <inertial>
      <mass value="1583"/>
      <inertia ixx="753" iyy="150" izz="753" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_1_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_1"/>
    <origin xyz="11 0 0.46"/>
    <dofs>y z rx</dofs>
  </joint>

  <link name="wheelset_2">
    <inertial>
      <mass value="1583"/>
      <inertia ixx="753" iyy="150" izz="753" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_2_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_2"/>
    <origin xyz="8 0 0.46"/>
    <dofs>y z rx</dofs>
  </joint>

  <link name="wheelset_3">
    <inertial>
      <mass value="1583"/>
      <inertia ixx="753" iyy="150" izz="753" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_3_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_3"/>
    <origin xyz="-8 0 0.46"/>
    <dofs>y z rx</dofs>
  </joint>

  <link name="wheelset_4">
    <inertial>
      <mass value="1583"/>
      <inertia ixx="754" iyy="150" izz="753" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="wheelset_4_joint" type="floating">
    <parent link="track"/>
    <child link="wheelset_4"/>
    <origin xyz="-11 0 0.46"/>
    <dofs>y z rx</dofs>
  </joint>

  <wheelset link="wheelset_1"/>
  <wheelset link="wheelset_2"/>
  <wheelset link="wheelset_3"/>
  <wheelset link="wheelset_4"/>

  <!-- Primary suspension: K_H, K_V, C_H, C_V at each side of each wheelset, at the
       axle (h3 below the bogie centre of mass), b1 from the centreline. -->
  <spring_damper name="primary_1_left" stage="primary" parent="bogie_front" child="wheelset_1">
    <origin xyz="11 0.965 0.46"/>
    <stiffness y_N_m="266785" z_N_m="404370"/>
    <damping y_Ns_m="0" z_Ns_m="3750"/>
  </spring_damper>
  <spring_damper name="primary_1_right" stage="primary" parent="bogie_front" child="wheelset_1">
    <origin xyz="11 -0.965 0.46"/>
    <stiffness y_N_m="266785" z_N_m="404370"/>
    <damping y_Ns_m="0" z_Ns_m="3750"/>
  </spring_damper>
  <spring_damper name="primary_2_left" stage="primary" parent="bogie_front" child="wheelset_2">
    <origin xyz="8 0.965 0.46"/>
    <stiffness y_N_m="266785" z_N_m="404370"/>
    <damping y_Ns_m="0" z_Ns_m="3750"/>
  </spring_damper>
  <spring_damper name="primary_2_right" stage="primary" parent="bogie_front" child="wheelset_2">
    <origin xyz="8 -0.965 0.46"/>
    <stiffness y_N_m="266785" z_N_m="404370"/>
    <damping y_Ns_m="0" z_Ns_m="3750"/>
  </spring_damper>
  <spring_damper name="primary_3_left" stage="primary" parent="bogie_rear" child="wheelset_3">
    <origin xyz="-8 0.964 0.46"/>
    <stiffness y_N_m="266785" z_N_m="404370"/>
    <damping y_Ns_m="0" z_Ns_m="3750"/>
  </spring_damper>
  <spring_damper name="primary_3_right" stage="primary" parent="bogie_rear" child="wheelset_3">
    <origin xyz="-8 -0.965 0.46"/>
    <stiffness y_N_m="266785" z_N_m="404370"/>
    <damping y_Ns_m="0" z_Ns_m="3750"/>
  </spring_damper>
  <spring_damper name="primary_4_left" stage="primary" parent="bogie_rear" child="wheelset_4">
    <origin xyz="-11 0.965 0.46"/>
    <stiffness y_N_m="266785" z_N_m="404370"/>
    <damping y_Ns_m="0" z_Ns_m="3750"/>
  </spring_damper>
  <spring_damper name="primary_4_right" stage="primary" parent="bogie_rear" child="wheelset_4">
    <origin xyz="-11 -0.965 0.46"/>
    <stiffness y_N_m="266785" z_N_m="404370"/>
    <damping y_Ns_m="0" z_Ns_m="3750"/>
  </spring_damper>

  <!-- Secondary suspension: K_HH, K_VV, C_HH, C_VV at each side of each bogie,
       h2 above the bogie and h1 below the car body centres of mass, b2 from the centreline. -->
  <spring_damper name="secondary_front_left" stage="secondary" parent="car_body" child="bogie_front">
    <origin xyz="9.5 1.0825 0.71"/>
    <stiffness y_N_m="32054" z_N_m="90277"/>
    <damping y_Ns_m="5000" z_Ns_m="8125"/>
  </spring_damper>
  <spring_damper name="secondary_front_right" stage="secondary" parent="car_body" child="bogie_front">
    <origin xyz="8.5 -1.0825 0.71"/>
    <stiffness y_N_m="32054" z_N_m="90277"/>
    <damping y_Ns_m="5000" z_Ns_m="8125"/>
  </spring_damper>
  <spring_damper name="secondary_rear_left" stage="secondary" parent="car_body" child="bogie_rear">
    <origin xyz="-9.5 1.0825 0.71"/>
    <stiffness y_N_m="32054" z_N_m="90277"/>
    <damping y_Ns_m="5000" z_Ns_m="8125"/>
  </spring_damper>
  <spring_damper name="secondary_rear_right" stage="secondary" parent="car_body" child="bogie_rear">
    <origin xyz="-9.5 -1.0825 0.71"/>
    <stiffness y_N_m="32054" z_N_m="90277"/>
    <damping y_Ns_m="5000" z_Ns_m="8125"/>
  </spring_damper>
</robot>
