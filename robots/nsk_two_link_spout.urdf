<?xml version="1.0"?>
<!--
  Variant `spout` of nsk_two_link.urdf, identical but for the vessel's annotation (tested): the water pours
  over the rim of the vessel (radius 0.0508 m) through a side spout 0.12 m up, at 1.5 m/s relative to the
  vessel, sideways to the forearm (flux="jet"): no F term for the vessel, and the thrust ṁ u at the spout.

  The NSK two-link direct-drive SCARA arm of the thesis (Tables 4.1-4.3) carrying the water vessel of
  Table 4.2 at the tip of link 2. SI units. Modelling choices (the errata are docs/errata.md):

  * The arm moves in the horizontal plane: both joints turn about z, and gravity (0, 0, -9.81) does not enter
    the dynamics (g = 0).
  * q2 is the elbow angle relative to link 1; q2 = 0 is the stretched arm along x.
  * l3 and l4 (printed "radius of gyration") are the joint-to-c.g. distances of arms 1 and 2 (erratum E19).
  * Motor 1 (m1 = 73 kg) sits on the base axis: its stator is fixed and its mass does not translate, so only
    its rotor inertia I1 enters, folded into link 1's inertia (a massless rotor on the axis has the same
    inertia about any parallel axis).
  * Motor 2's mass m3 and its stator inertia I3c (printed "motor 1 stator", E19) ride on link 1 at the elbow:
    the fixed link `motor2_stator`. Its rotor inertia I3 turns with link 2 and is folded into link 2's
    inertia in the same way as I1.
  * The vessel (m_p1 = 1.814 kg, I_p1 = 0.0023 kg m^2 as Table 4.2 prints it) sits on a fixed joint at
    l2 = 0.24 m from the elbow and is annotated time-varying: water is pumped in and out.
  * The thesis gives only the moments about z. The moments about x and y, which a planar arm never excites,
    are chosen so that each tensor is physical (positive, and obeying the triangle inequality).
-->
<robot name="nsk_two_link_spout">
  <link name="base"/>

  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="245" velocity="6.9"/>
  </joint>

  <!-- Arm 1: m2 = 10.6 kg at l3 = 0.139 m; I2 = 0.360 about its c.g., plus the motor-1 rotor I1 = 0.2675. -->
  <link name="link1">
    <inertial>
      <origin xyz="0.139 0 0" rpy="0 0 0"/>
      <mass value="10.6"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.6275" iyz="0" izz="0.6275"/>
    </inertial>
  </link>

  <!-- Motor 2: m3 = 12 kg at the elbow (l1 = 0.38 m) with its stator inertia I3c = 0.040. -->
  <joint name="motor2_mount" type="fixed">
    <parent link="link1"/>
    <child link="motor2_stator"/>
    <origin xyz="0.38 0 0" rpy="0 0 0"/>
  </joint>
  <link name="motor2_stator">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.040"/>
    </inertial>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.38 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="39.2" velocity="6.9"/>
  </joint>

  <!-- Arm 2: m4 = 4.85 kg at l4 = 0.099 m; I4 = 0.051 about its c.g., plus the motor-2 rotor I3 = 0.0077. -->
  <link name="link2">
    <inertial>
      <origin xyz="0.099 0 0" rpy="0 0 0"/>
      <mass value="4.85"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0587" iyz="0" izz="0.0587"/>
    </inertial>
  </link>

  <!-- The vessel at l2 = 0.24 m: nominal (empty) values; its mass and inertia change as water flows. -->
  <joint name="vessel_mount" type="fixed">
    <parent link="link2"/>
    <child link="vessel"/>
    <origin xyz="0.24 0 0" rpy="0 0 0"/>
  </joint>
  <link name="vessel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.814"/>
      <inertia ixx="0.026" ixy="0" ixz="0" iyy="0.026" iyz="0" izz="0.0023"/>
    </inertial>
    <time_varying mass="true" inertia="true" flux="jet" port="0 0.0508 0.12" velocity="0 1.5 0"/>
  </link>
</robot>
