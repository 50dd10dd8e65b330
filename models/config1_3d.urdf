<?xml version="1.0"?>
<!-- Thesis configuration 1 in three dimensions (issue 20): the coach of models/config1.urdf, whose
     vertical data (thesis Table 3.5) it keeps value for value, with the lateral data the thesis
     does not give and the primary suspension placed left and right, each side with its own
     semi-active damper (8 on the vehicle). SI units. Where each value comes from:
       [T]  thesis Table 3.5, as in config1.urdf (the pair's totals there; each side half here);
       [M]  the Manchester benchmark vehicle 1, as models/manchester_benchmark_1.urdf gives it
            (with its own [I]/[R]/[C] marks: a vehicle of the same class and size);
       [C]  our choice.
     In the vertical plane (railsim's default) this file gives config1.urdf's results: the two
     sides of an axle stand at the same point of the side view, with half its values each, and a
     side damper's curve is half the axle's (tests/run/side_dampers_test.cpp). -->
<robot name="config1_3d" xmlns:rail="urn:railsim:vehicle:1">
  <!-- Link frames at rail level below each body's centre; centres of mass at the heights [M]:
       carbody 2.0 m, bogie frames 0.6 m, wheelsets at the rolling radius 0.46 m. -->
  <link name="wheelset_11">
    <!-- 1813 kg, ixx 1120, iyy 112, izz 1120 kg m^2 [M] (imposed in the vertical plane) -->
    <inertial><origin xyz="0 0 0.46"/><mass value="1813"/><inertia ixx="1120" ixy="0" ixz="0" iyy="112" iyz="0" izz="1120"/></inertial>
  </link>
  <link name="wheelset_12">
    <!-- 1813 kg, ixx 1120, iyy 112, izz 1120 kg m^2 [M] (imposed in the vertical plane) -->
    <inertial><origin xyz="0 0 0.46"/><mass value="1813"/><inertia ixx="1120" ixy="0" ixz="0" iyy="112" iyz="0" izz="1120"/></inertial>
  </link>
  <link name="wheelset_21">
    <!-- 1813 kg, ixx 1120, iyy 112, izz 1120 kg m^2 [M] (imposed in the vertical plane) -->
    <inertial><origin xyz="0 0 0.46"/><mass value="1813"/><inertia ixx="1120" ixy="0" ixz="0" iyy="112" iyz="0" izz="1120"/></inertial>
  </link>
  <link name="wheelset_22">
    <!-- 1813 kg, ixx 1120, iyy 112, izz 1120 kg m^2 [M] (imposed in the vertical plane) -->
    <inertial><origin xyz="0 0 0.46"/><mass value="1813"/><inertia ixx="1120" ixy="0" ixz="0" iyy="112" iyz="0" izz="1120"/></inertial>
  </link>
  <link name="bogie_1">
    <!-- 3000 kg, iyy 2200 kg m^2 [T]; ixx 1722, izz 3067 kg m^2 [M] -->
    <inertial><origin xyz="0 0 0.6"/><mass value="3000"/><inertia ixx="1722" ixy="0" ixz="0" iyy="2200" iyz="0" izz="3067"/></inertial>
  </link>
  <link name="bogie_2">
    <!-- 3000 kg, iyy 2200 kg m^2 [T]; ixx 1722, izz 3067 kg m^2 [M] -->
    <inertial><origin xyz="0 0 0.6"/><mass value="3000"/><inertia ixx="1722" ixy="0" ixz="0" iyy="2200" iyz="0" izz="3067"/></inertial>
  </link>
  <link name="carbody">
    <!-- 34250 kg, iyy 2.0e6 kg m^2 [T]; ixx 56800, izz 1.97e6 kg m^2 [M] -->
    <inertial><origin xyz="0 0 2.0"/><mass value="34250"/><inertia ixx="56800" ixy="0" ixz="0" iyy="2000000" iyz="0" izz="1970000"/></inertial>
  </link>
  <!-- Bogie centres at -a and +a, wheelsets at -b and +b from their bogie's [T]. -->
  <joint name="carbody_to_bogie_1" type="floating">
    <parent link="carbody"/><child link="bogie_1"/><origin xyz="-9.5 0 0"/>
  </joint>
  <joint name="carbody_to_bogie_2" type="floating">
    <parent link="carbody"/><child link="bogie_2"/><origin xyz="9.5 0 0"/>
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

  <!-- Contact, linear [M]: rolling radius 0.46 m, contact points 0.75 m either side, equivalent
       conicity 0.15, Kalker's coefficients from the Hertz ellipse of the static wheel load, spin
       on, Poisson's ratio 0.28. -->
  <rail:wheelset link="wheelset_11" rolling_radius="0.46" contact_half_distance="0.75" conicity="0.15" spin="true" poisson_ratio="0.28"/>
  <rail:wheelset link="wheelset_12" rolling_radius="0.46" contact_half_distance="0.75" conicity="0.15" spin="true" poisson_ratio="0.28"/>
  <rail:wheelset link="wheelset_21" rolling_radius="0.46" contact_half_distance="0.75" conicity="0.15" spin="true" poisson_ratio="0.28"/>
  <rail:wheelset link="wheelset_22" rolling_radius="0.46" contact_half_distance="0.75" conicity="0.15" spin="true" poisson_ratio="0.28"/>

  <!-- Primary suspension, one element per axlebox, 1.0 m either side of the centre plane [M], at
       axle height [M]: kz 1.2 MN/m and cz 2.5 kN s/m, half the axle's [T]; ky 3.884 MN/m and
       kx 31.391 MN/m per axlebox [M]. -->
  <rail:spring_damper name="primary_11_left" stiffness="1200000" damping="2500" lateral_stiffness="3884000" longitudinal_stiffness="31391000">
    <rail:upper link="bogie_1" xyz="-1.25 1.0 0.46"/><rail:lower link="wheelset_11" xyz="0 1.0 0.46"/>
  </rail:spring_damper>
  <rail:spring_damper name="primary_11_right" stiffness="1200000" damping="2500" lateral_stiffness="3884000" longitudinal_stiffness="31391000">
    <rail:upper link="bogie_1" xyz="-1.25 -1.0 0.46"/><rail:lower link="wheelset_11" xyz="0 -1.0 0.46"/>
  </rail:spring_damper>
  <rail:spring_damper name="primary_12_left" stiffness="1200000" damping="2500" lateral_stiffness="3884000" longitudinal_stiffness="31391000">
    <rail:upper link="bogie_1" xyz="1.25 1.0 0.46"/><rail:lower link="wheelset_12" xyz="0 1.0 0.46"/>
  </rail:spring_damper>
  <rail:spring_damper name="primary_12_right" stiffness="1200000" damping="2500" lateral_stiffness="3884000" longitudinal_stiffness="31391000">
    <rail:upper link="bogie_1" xyz="1.25 -1.0 0.46"/><rail:lower link="wheelset_12" xyz="0 -1.0 0.46"/>
  </rail:spring_damper>
  <rail:spring_damper name="primary_21_left" stiffness="1200000" damping="2500" lateral_stiffness="3884000" longitudinal_stiffness="31391000">
    <rail:upper link="bogie_2" xyz="-1.25 1.0 0.46"/><rail:lower link="wheelset_21" xyz="0 1.0 0.46"/>
  </rail:spring_damper>
  <rail:spring_damper name="primary_21_right" stiffness="1200000" damping="2500" lateral_stiffness="3884000" longitudinal_stiffness="31391000">
    <rail:upper link="bogie_2" xyz="-1.25 -1.0 0.46"/><rail:lower link="wheelset_21" xyz="0 -1.0 0.46"/>
  </rail:spring_damper>
  <rail:spring_damper name="primary_22_left" stiffness="1200000" damping="2500" lateral_stiffness="3884000" longitudinal_stiffness="31391000">
    <rail:upper link="bogie_2" xyz="1.25 1.0 0.46"/><rail:lower link="wheelset_22" xyz="0 1.0 0.46"/>
  </rail:spring_damper>
  <rail:spring_damper name="primary_22_right" stiffness="1200000" damping="2500" lateral_stiffness="3884000" longitudinal_stiffness="31391000">
    <rail:upper link="bogie_2" xyz="1.25 -1.0 0.46"/><rail:lower link="wheelset_22" xyz="0 -1.0 0.46"/>
  </rail:spring_damper>

  <!-- Secondary suspension, the pair of one bogie: kz 500 kN/m and cz 40 kN s/m [T]; kx = ky
       320 kN/m and a lateral damper of 32 kN s/m per bogie [M]; the sides 1.0 m either side of
       the centre plane [M], at 1.0 m above rail [M]. -->
  <rail:spring_damper name="secondary_1" stiffness="500000" damping="40000" lateral_stiffness="320000" lateral_damping="32000" longitudinal_stiffness="320000" half_spacing="1.0">
    <rail:upper link="carbody" xyz="-9.5 0 1.0"/><rail:lower link="bogie_1" xyz="0 0 1.0"/>
  </rail:spring_damper>
  <rail:spring_damper name="secondary_2" stiffness="500000" damping="40000" lateral_stiffness="320000" lateral_damping="32000" longitudinal_stiffness="320000" half_spacing="1.0">
    <rail:upper link="carbody" xyz="9.5 0 1.0"/><rail:lower link="bogie_2" xyz="0 0 1.0"/>
  </rail:spring_damper>

  <!-- Carbody bending as in config1.urdf [T]. -->
  <rail:flexible_body link="carbody" length="24.5" bending_stiffness="2.848e9" modes="2">
    <rail:mode number="1" angular_frequency="53.2" damping_ratio="0.0181"/>
    <rail:mode number="2" angular_frequency="146.6" damping_ratio="0.0498"/>
    <rail:mode number="3" damping_ratio="0.0498"/>
    <rail:mode number="4" damping_ratio="0.0498"/>
    <rail:mode number="5" damping_ratio="0.0498"/>
    <rail:mode number="6" damping_ratio="0.0498"/>
  </rail:flexible_body>
  <!-- Semi-active primary dampers, one per axlebox: config1.urdf's axle_damper curve halved
       (each side gives half the axle's force at the same current), the same current lag. -->
  <rail:damper_curve name="axlebox_damper" min_damping="500" knee_velocity="0.05" knee_force="2500"
                     plateau_slope="5000" time_constant="0.025"/>
  <rail:semi_active_damper name="damper_11_left" element="primary_11_left" curve="axlebox_damper"/>
  <rail:semi_active_damper name="damper_11_right" element="primary_11_right" curve="axlebox_damper"/>
  <rail:semi_active_damper name="damper_12_left" element="primary_12_left" curve="axlebox_damper"/>
  <rail:semi_active_damper name="damper_12_right" element="primary_12_right" curve="axlebox_damper"/>
  <rail:semi_active_damper name="damper_21_left" element="primary_21_left" curve="axlebox_damper"/>
  <rail:semi_active_damper name="damper_21_right" element="primary_21_right" curve="axlebox_damper"/>
  <rail:semi_active_damper name="damper_22_left" element="primary_22_left" curve="axlebox_damper"/>
  <rail:semi_active_damper name="damper_22_right" element="primary_22_right" curve="axlebox_damper"/>
  <!-- Semi-active secondary lateral dampers, one per bogie (direction="lateral": they replace the
       secondary's lateral damper in runs with the lateral plane; the vertical plane has none).
       The curve is our choice, sized on the passive damper's 32 kN s/m: F_k = 3.2 kN at 0.1 m/s
       (its force there), c_min a tenth of it. -->
  <rail:damper_curve name="lateral_damper" min_damping="3200" knee_velocity="0.1" knee_force="3200"
                     plateau_slope="8000" time_constant="0.025"/>
  <rail:semi_active_damper name="lateral_damper_1" element="secondary_1" direction="lateral" curve="lateral_damper"/>
  <rail:semi_active_damper name="lateral_damper_2" element="secondary_2" direction="lateral" curve="lateral_damper"/>
</robot>
