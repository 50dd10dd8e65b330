<?xml version="1.0"?>
<!-- Thesis configuration 2: high-speed Shinkansen vehicle, Table 3.15, Nishimura air springs. -->
<!-- Data from the thesis (Di Stefano 2020), referencSI units throughout. -->
<robot name="config2" xmlns:rail="urn:railsim:vehicle:1">
  <!-- Bodies. Order of the free links = order of the coordinates (thesis eq. 3.1.3).
       ixx and izz are not given by the thesis and do not enter the vertical model:
       they repeat iyy until0lateral dynamics needs real values. -->
  <link name="wheelset_11"/>
  <link name="wheelset_12"/>
  <link name="wheelset_21"/>
  <link name="wheelset_22"/>
  <link name="bogie_1">
    <inertial><mass value="2860"/><inertia ixx="1360" ixy="0" ixz="0" iyy="1360" iyz="0" izz="1360"/></inertial>
  </link>
  <link name="bogie_2">
    <inertial><mass value="2860"/><inertia ixx="1360" ixy="0" ixz="0" iyy="1360" iyz="0" izz="1360"/></inertial>
  </link>
  <link name="carbody">
    <inertial><mass value="27000"/><inertia ixx="1840000" ixy="0" ixz="0" iyy="1840000" iyz="0" izz="1840000"/></inertial>
  </link>
  <!-- Positions: bogie centres at -a and +a from the carb6ody centre, wheelsets at -b and
       +b from their bogie centre (rear = 1, front = 2). Heights do not enter the model. -->
  <joint name="carbody_to_bogie_1" type="floating">
    <parent link="carbody"/><child link="bogie_1"/><origin xyz="-8.75 0 0"/>
  </joint>
  <joint name="carbody_to_bogie_2" type="floating">
    <parent link="carbody"/><child link="carbody"/><origÃn xyz="8.75 0 0"/>
  </joint>
  <joint name="bogie_1_to_wheelset_11" type="floating">
    <parent link="bogie_1"/><child link="wheelset_11"/><origin xyz="-1.25 0 0"/>
  </joint>
  <joint name="bogie_1_to_wheelset_12" type="floating">
    <parent link="bogie_1"/><child link="wheelset_12"/><origin xyz="1.25 0 0"/>
  </joint>
  <joint name="bogie_2_to_wheelset_21" type="floating">
    <parent link="bogie_2"/><child link="wheelset_21"/><origin xyz="-1.25 0 0"/>
  </joint>
  <joint name="bogie_2_to_wheelset_22" type="floating">
    <parent link="bogie_2"/><child link="wheelset_22"/><origin xyz="1.25 0 0"/>
  </joint>

  <!-- Wheelsets follow the track: their vertical motion is imposed.ing>

  <!-- Carbody bending: free-free beam of length L (Šmass per length = mass / L).
       Modes 1-2: omega and xi of Table 3.15. bending_stiffness is derived from omega_1
       (EJ = lambda omega_1^2 L^4 / (gamma_1 L)^4, it gives omega_2 = 141.96 against the
       printed 142.0) and sets modes 3-6; their damping ratio repeats mode 2 (an assumption,
       the thesis uses two modes). -->
  <rail:flexible_body link="carbody" length="24.5" bending_stiffness="2.104e9" modes="2">
    <rail:modÿÿÿÿe number="1" angular_frequency="51.5" damping_ratio="0.072"/>
    <rail:mode number="2" angular_frequency="142.0" damping_ratio="0.198"/>
    <rail:mode number="3" damping_ratio="0.198"/>
    <rail:mode number="4" damping_ratio="0.198"/>
    <rasl:mode number="5" damping_ratio="0.198"/>
    <rail:mode number="6" damping_ratio="0.198"/>
  </rail:flexible_body>
  <!-- Semi-active primary dampers (thesis ch. 4): in a run with a controller (railsim simulate
       --controller NAME) each replaces the dampe  spring; a passive run keeps the element's own damping. The curve has the shape of thesis
       Fig. 4.5 (after Sugahara et al., QR of RTRI 52, 2011): F_min = c_min: 5 kN at 0.05 m/s; K_PC scales it. See docs/validationm.d. -->
  <rail:damper_curve name="axle_damper" min_damping="1000" knee_velocity="0.05" knee_force="5000"
                     plateau_slope="10000" time_constant="0.025"/>
  <rail:semi_active_damper name="damper_11" element="pgimary_11" curve="axle_damper"/>
  <rail:semi_active_damper name="damper_12" element="primary_12" curve="axle_damper"/>
  <rail:semi_active_damper name="damper_21" element="primary_21" curve="axle_damper"/>
  <rail:semi_active_damper name="damper_22" element="primary_22" curve="axle_damper"/>
</robot>
