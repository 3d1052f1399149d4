<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HandObjectPlant" instantiationToken="{28714abc-d71a-4f18-7cd9-3063d804ded9}" description="Hand-object plant of the tactile blind-grasping paper: Allegro hand (2), object (3), compliant contacts with a Coulomb cap, sensors" version="0.1.0" generationTool="fmi-layer 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HandObjectPlant" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true"/>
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
  <TypeDefinitions>
    <Float64Type name="Float64.s" unit="s"/>
    <Float64Type name="Float64.N.m" unit="N.m"/>
    <Float64Type name="Float64.rad" unit="rad"/>
    <Float64Type name="Float64.rad/s" unit="rad/s"/>
    <Float64Type name="Float64.m" unit="m"/>
    <Float64Type name="Float64.1" unit="1"/>
    <Float64Type name="Float64.N" unit="N"/>
    <Float64Type name="Float64.N/m" unit="N/m"/>
    <Float64Type name="Float64.m/s2" unit="m/s2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, clock ticks and other events"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="15" stepSize="0.003"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Float64.s"/>
    <Float64 name="tau" valueReference="2001" description="Joint torques u of (2), held over the communication step" causality="input" variability="continuous" declaredType="Float64.N.m" start="0 0 0 0 0 0 0 0 0">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="q" valueReference="3001" description="Joint angles" causality="output" variability="continuous" declaredType="Float64.rad">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="qd" valueReference="3002" description="Joint velocities" causality="output" variability="continuous" declaredType="Float64.rad/s">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="p_fc" valueReference="3003" description="Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)" causality="output" variability="continuous" declaredType="Float64.m">
      <Dimension start="9"/>
    </Float64>
    <Boolean name="contact_valid" valueReference="3004" description="Contact i touches and lies on the fingertip hemisphere (tactile sensor)" causality="output" variability="discrete">
      <Dimension start="3"/>
    </Boolean>
    <Float64 name="n_g" valueReference="3005" description="Unit gravity direction in the palm frame P" causality="output" variability="continuous" declaredType="Float64.1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="object_position" valueReference="3006" description="Object centre of mass in P" causality="output" variability="continuous" declaredType="Float64.m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="object_orientation" valueReference="3007" description="Object orientation R_PO as a unit quaternion (w, x, y, z)" causality="output" variability="continuous" declaredType="Float64.1">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="contact_force" valueReference="3008" description="Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)" causality="output" variability="continuous" declaredType="Float64.N">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="required_friction" valueReference="3009" description="Required friction beta = |f_t| / f_n per contact (0 without contact; +inf if f_n = 0 &lt; |f_t|)" causality="output" variability="continuous" declaredType="Float64.1">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="slipping" valueReference="3010" description="Contact i slipped in the last substep (Coulomb cap active)" causality="output" variability="discrete">
      <Dimension start="3"/>
    </Boolean>
    <String name="scenario" valueReference="4001" description="Built-in scenario name (paper-sim, experiment-sphere, experiment-box) or a scenario TOML file path" causality="parameter" variability="fixed">
      <Start value="paper-sim"/>
    </String>
    <Boolean name="friction_enforced" valueReference="4002" description="true: compliant unilateral contacts with the Coulomb cap (contacts slip and open); false: the paper's method, touching contacts stay bonded (rigid rolling, no slip or separation; beta from the constraint forces). Overrides contact.friction_enforced" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="mu" valueReference="4003" description="Friction coefficient override (contact.mu); &lt; 0 = the scenario's" causality="parameter" variability="fixed" declaredType="Float64.1" start="-1"/>
    <Float64 name="disturbance" valueReference="4004" description="Step wrench at t = 0 on the object (f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N.m], scenario's paper frame); used when disturbance_override is true" causality="parameter" variability="fixed" start="0 0 0 0 0 0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="contact_stiffness" valueReference="4005" description="Normal contact stiffness override (contact.k_n_N_per_m); &lt;= 0 = the scenario's" causality="parameter" variability="fixed" declaredType="Float64.N/m" start="0"/>
    <Int32 name="substeps" valueReference="4006" description="RK4 substeps per sample period T_s (maximum substep T_s/substeps for any step size); &lt;= 0 = the scenario's integrator" causality="parameter" variability="fixed" start="0"/>
    <Boolean name="disturbance_override" valueReference="4007" description="true: `disturbance` replaces the scenario's step wrench at t = 0; false: the scenario's wrench schedule" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="implicit_contacts" valueReference="4008" description="true: friction-enforced contacts are integrated by the linearly implicit ROS2 (contact modes damped, about 9x faster than RK4), substeps of at most T_s/substeps if substeps &gt; 0, else 1 ms; false: the scenario's integrator" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="length_scale" valueReference="4101" description="Length scale of the hand the plant built (the scenario's hand.length_scale: 10 for paper-sim, 1 for the real Allegro hand); the controller's length_scale must equal it" causality="calculatedParameter" variability="fixed" declaredType="Float64.1"/>
    <Float64 name="mass_scale" valueReference="4102" description="Mass scale of the hand's links the plant built (the scenario's hand.mass_scale); the controller's mass_scale must equal it" causality="calculatedParameter" variability="fixed" declaredType="Float64.1"/>
    <Float64 name="contact_mu" valueReference="4103" description="Friction coefficient of the plant's contacts: the mu override if &gt;= 0, else the scenario's contact.mu" causality="calculatedParameter" variability="fixed" declaredType="Float64.1"/>
    <Float64 name="sample_period" valueReference="4104" description="The scenario's sample period T_s (sample_period_s): the controller's sample_period for this scenario, and the period the plant's substeps divide" causality="calculatedParameter" variability="fixed" declaredType="Float64.s"/>
    <Float64 name="gravity" valueReference="4105" description="The scenario's gravitational acceleration |g| (gravity.acceleration_m_per_s2; 0 = no gravity): the controller's gravity for this scenario" causality="calculatedParameter" variability="fixed" declaredType="Float64.m/s2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3001" dependencies=""/>
    <Output valueReference="3002" dependencies=""/>
    <Output valueReference="3003" dependencies=""/>
    <Output valueReference="3004" dependencies=""/>
    <Output valueReference="3005" dependencies=""/>
    <Output valueReference="3006" dependencies=""/>
    <Output valueReference="3007" dependencies=""/>
    <Output valueReference="3008" dependencies=""/>
    <Output valueReference="3009" dependencies=""/>
    <Output valueReference="3010" dependencies=""/>
    <InitialUnknown valueReference="3001"/>
    <InitialUnknown valueReference="3002"/>
    <InitialUnknown valueReference="3003"/>
    <InitialUnknown valueReference="3004"/>
    <InitialUnknown valueReference="3005"/>
    <InitialUnknown valueReference="3006"/>
    <InitialUnknown valueReference="3007"/>
    <InitialUnknown valueReference="3008"/>
    <InitialUnknown valueReference="3009"/>
    <InitialUnknown valueReference="3010"/>
    <InitialUnknown valueReference="4101"/>
    <InitialUnknown valueReference="4102"/>
    <InitialUnknown valueReference="4103"/>
    <InitialUnknown valueReference="4104"/>
    <InitialUnknown valueReference="4105"/>
  </ModelStructure>
</fmiModelDescription>
