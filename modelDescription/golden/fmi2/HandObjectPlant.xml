<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HandObjectPlant" guid="{899d5e6f-d4d9-2129-ccf2-949ae14a0fcc}" description="Hand-object plant of the tactile blind-grasping paper: Allegro hand (2), object (3), compliant contacts with a Coulomb cap, sensors" version="0.1.0" generationTool="fmi-layer 0.1.0 (FMI 2.0 front end)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HandObjectPlant" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, clock ticks and other events"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="15" stepSize="0.003"/>
  <ModelVariables>
    <ScalarVariable name="tau[1]" valueReference="2001000" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="2001001" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="2001002" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="2001003" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="2001004" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="2001005" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[7]" valueReference="2001006" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[8]" valueReference="2001007" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[9]" valueReference="2001008" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="3001000" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="3001001" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="3001002" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3001003" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="3001004" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="3001005" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="3001006" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[8]" valueReference="3001007" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q[9]" valueReference="3001008" description="Joint angles" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="3002000" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="3002001" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="3002002" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="3002003" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="3002004" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="3002005" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[7]" valueReference="3002006" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[8]" valueReference="3002007" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[9]" valueReference="3002008" description="Joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[1]" valueReference="3003000" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[2]" valueReference="3003001" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[3]" valueReference="3003002" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[4]" valueReference="3003003" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[5]" valueReference="3003004" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[6]" valueReference="3003005" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[7]" valueReference="3003006" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[8]" valueReference="3003007" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[9]" valueReference="3003008" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="contact_valid[1]" valueReference="3004000" description="Contact i touches and lies on the fingertip hemisphere (tactile sensor)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="contact_valid[2]" valueReference="3004001" description="Contact i touches and lies on the fingertip hemisphere (tactile sensor)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="contact_valid[3]" valueReference="3004002" description="Contact i touches and lies on the fingertip hemisphere (tactile sensor)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="n_g[1]" valueReference="3005000" description="Unit gravity direction in the palm frame P" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="n_g[2]" valueReference="3005001" description="Unit gravity direction in the palm frame P" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="n_g[3]" valueReference="3005002" description="Unit gravity direction in the palm frame P" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object_position[1]" valueReference="3006000" description="Object centre of mass in P" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object_position[2]" valueReference="3006001" description="Object centre of mass in P" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object_position[3]" valueReference="3006002" description="Object centre of mass in P" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object_orientation[1]" valueReference="3007000" description="Object orientation R_PO as a unit quaternion (w, x, y, z)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object_orientation[2]" valueReference="3007001" description="Object orientation R_PO as a unit quaternion (w, x, y, z)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object_orientation[3]" valueReference="3007002" description="Object orientation R_PO as a unit quaternion (w, x, y, z)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object_orientation[4]" valueReference="3007003" description="Object orientation R_PO as a unit quaternion (w, x, y, z)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[1]" valueReference="3008000" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[2]" valueReference="3008001" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[3]" valueReference="3008002" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[4]" valueReference="3008003" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[5]" valueReference="3008004" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[6]" valueReference="3008005" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[7]" valueReference="3008006" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[8]" valueReference="3008007" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force[9]" valueReference="3008008" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="required_friction[1]" valueReference="3009000" description="Required friction beta = |f_t| / f_n per contact (0 without contact; +inf if f_n = 0 &lt; |f_t|)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="required_friction[2]" valueReference="3009001" description="Required friction beta = |f_t| / f_n per contact (0 without contact; +inf if f_n = 0 &lt; |f_t|)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="required_friction[3]" valueReference="3009002" description="Required friction beta = |f_t| / f_n per contact (0 without contact; +inf if f_n = 0 &lt; |f_t|)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slipping[1]" valueReference="3010000" description="Contact i slipped in the last substep (Coulomb cap active)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="slipping[2]" valueReference="3010001" description="Contact i slipped in the last substep (Coulomb cap active)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="slipping[3]" valueReference="3010002" description="Contact i slipped in the last substep (Coulomb cap active)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="scenario" valueReference="4001000" description="Built-in scenario name (paper-sim, experiment-sphere, experiment-box) or a scenario TOML file path" causality="parameter" variability="fixed">
      <String start="paper-sim"/>
    </ScalarVariable>
    <ScalarVariable name="friction_enforced" valueReference="4002000" description="true: compliant unilateral contacts with the Coulomb cap (contacts slip and open); false: the paper's method, touching contacts stay bonded (rigid rolling, no slip or separation; beta from the constraint forces). Overrides contact.friction_enforced" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="4003000" description="Friction coefficient override (contact.mu); &lt; 0 = the scenario's" causality="parameter" variability="fixed">
      <Real unit="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[1]" valueReference="4004000" description="Step wrench at t = 0 on the object (f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N.m], scenario's paper frame); used when disturbance_override is true" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[2]" valueReference="4004001" description="Step wrench at t = 0 on the object (f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N.m], scenario's paper frame); used when disturbance_override is true" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[3]" valueReference="4004002" description="Step wrench at t = 0 on the object (f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N.m], scenario's paper frame); used when disturbance_override is true" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[4]" valueReference="4004003" description="Step wrench at t = 0 on the object (f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N.m], scenario's paper frame); used when disturbance_override is true" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[5]" valueReference="4004004" description="Step wrench at t = 0 on the object (f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N.m], scenario's paper frame); used when disturbance_override is true" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[6]" valueReference="4004005" description="Step wrench at t = 0 on the object (f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N.m], scenario's paper frame); used when disturbance_override is true" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact_stiffness" valueReference="4005000" description="Normal contact stiffness override (contact.k_n_N_per_m); &lt;= 0 = the scenario's" causality="parameter" variability="fixed">
      <Real unit="N/m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="substeps" valueReference="4006000" description="RK4 substeps per sample period T_s (maximum substep T_s/substeps for any step size; friction-enforced contacts then leave the scenario's trapezoidal method for fixed RK4 substeps); &lt;= 0 = the scenario's integrator" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_override" valueReference="4007000" description="true: `disturbance` replaces the scenario's step wrench at t = 0; false: the scenario's wrench schedule" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="implicit_contacts" valueReference="4008000" description="true: friction-enforced contacts are integrated by the linearly implicit ROS2 (contact modes damped, impacts inelastic), substeps of at most T_s/substeps if substeps &gt; 0, else 1 ms; false: the scenario's integrator (the shipped scenarios: the adaptive trapezoidal Rosenbrock-W method, which keeps the contact modes and the restitution)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="support_plane" valueReference="4009000" description="true: a support plane (table) under the object, fixed in the world, normal against gravity, support_depth below the object's lowest point at t = 0; its contacts (the box's 8 corners, the sphere) are compliant with Coulomb friction support_mu and act in both contact models; the compliant RK4 substeps are used then (also with bonded contacts); not with implicit_contacts. false: no plane" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="support_depth" valueReference="4010000" description="Gap along gravity between the object's lowest point at t = 0 and the support plane; &lt; 0 = 0.02 m x the hand's length scale (paper-sim 0.2 m, the experiment scenarios 0.02 m); used when support_plane is true" causality="parameter" variability="fixed">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="support_mu" valueReference="4011000" description="Object-plane friction coefficient of the support plane (&gt;= 0); used when support_plane is true" causality="parameter" variability="fixed">
      <Real unit="1" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_rise_time" valueReference="4012000" description="Rise time T_r of the disturbances (Assumption 6: continuously differentiable): for T_r &gt; 0 the external wrench w_e, the joint disturbance tau_e = -b qd and the object's weight are scaled by s(t/T_r), s(u) = 3u^2 - 2u^3 on [0, 1], 1 after; 0 = the scenario's (a step at t = 0 in every shipped one); &lt; 0 is refused" causality="parameter" variability="fixed">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="length_scale" valueReference="4101000" description="Length scale of the hand the plant built (the scenario's hand.length_scale: 10 for paper-sim, 1 for the real Allegro hand); the controller's length_scale must equal it" causality="calculatedParameter" variability="fixed">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="mass_scale" valueReference="4102000" description="Mass scale of the hand's links the plant built (the scenario's hand.mass_scale); the controller's mass_scale must equal it" causality="calculatedParameter" variability="fixed">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="contact_mu" valueReference="4103000" description="Friction coefficient of the plant's contacts: the mu override if &gt;= 0, else the scenario's contact.mu" causality="calculatedParameter" variability="fixed">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="4104000" description="The scenario's sample period T_s (sample_period_s): the controller's sample_period for this scenario, and the period the plant's substeps divide" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="4105000" description="The scenario's gravitational acceleration |g| (gravity.acceleration_m_per_s2; 0 = no gravity): the controller's gravity for this scenario" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
