<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="BlindGraspController" instantiationToken="{073d0922-95f4-cddf-f6b4-b3a98498fdfa}" description="Tactile blind-grasping controller (Shaw-Cortez et al., RA-L 2018): task frame (6, 7), PID (12), laws A (11, 13) and B/C (19, 20)" version="0.1.0" generationTool="fmi-layer 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="BlindGraspController" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Law" description="Control law">
      <Item name="conventional_centroid" value="0" description="A: pseudo-inverse (11) with the centroid squeeze (13)"/>
      <Item name="conventional_gfo" value="1" description="B: grasp-force optimisation (19), (20) with epsilon = 0, alpha = 0"/>
      <Item name="proposed" value="2" description="C: (19), (20) with the margin epsilon and the rolling angle alpha"/>
    </EnumerationType>
    <EnumerationType name="FrictionCone" description="Friction constraint of (20)">
      <Item name="pyramid" value="0" description="the paper's inscribed 4-sided pyramid (17)"/>
      <Item name="exact" value="1" description="second-order cone with margin sqrt(2) epsilon"/>
    </EnumerationType>
    <EnumerationType name="Coupling" description="Which interface feeds a control tick">
      <Item name="arrays" value="1" description="the clocked arrays: joints_clock with q and n_g, contacts_clock with p_fc and contact_valid"/>
      <Item name="bus" value="2" description="the CAN bus terminal (FMI-LS-BUS 1.0): Allegro v4 frames in CAN.Rx_Data, SET_TORQUE frames out in CAN.Tx_Data"/>
    </EnumerationType>
    <EnumerationType name="Cost" description="Cost of (20)">
      <Item name="torque" value="0" description="minimise actuator torque (the paper's)"/>
      <Item name="internal_force" value="1" description="minimise contact force"/>
    </EnumerationType>
    <EnumerationType name="TangentReference" description="Reference axes of the contact frames' tangent axes (the friction pyramid (17) has its edges along t_x +- t_y)">
      <Item name="palm" value="0" description="fixed to the palm: t_x is the palm's z projected on the tangent plane (the palm's y when the normal is within acos(0.9) of z)"/>
      <Item name="task_normal" value="1" description="fixed to the grasp: t_x is the task frame's rho_z of (6), (7) (the fingertip triangle's normal) projected on the tangent plane (rho_y when the normal is within acos(0.9) of rho_z)"/>
    </EnumerationType>
    <Float64Type name="Float64.s" unit="s"/>
    <Float64Type name="Float64.rad" unit="rad"/>
    <Float64Type name="Float64.1" unit="1"/>
    <Float64Type name="Float64.m" unit="m"/>
    <Float64Type name="Float64.N.m" unit="N.m"/>
    <Float64Type name="Float64.N" unit="N"/>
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
    <Clock name="joints_clock" valueReference="1001" description="Control tick: the law runs once per tick; interval = sample_period" causality="input" variability="discrete" intervalVariability="fixed" supportsFraction="true" resolution="1000000"/>
    <Clock name="contacts_clock" valueReference="1002" description="A tactile sample arrives: p_fc and contact_valid are latched for the next control ticks" causality="input" variability="discrete" intervalVariability="triggered"/>
    <Clock name="CAN.Rx_Clock" valueReference="1003" description="CAN bus terminal (coupling = bus): CAN.Rx_Data carries bus operations" causality="input" variability="discrete" intervalVariability="triggered"/>
    <Clock name="CAN.Tx_Clock" valueReference="1004" description="CAN bus terminal: CAN.Tx_Data carries this FMU's frames (SET_TORQUE answering a position set, the safe stop)" causality="output" variability="discrete" intervalVariability="triggered"/>
    <Float64 name="q" valueReference="2001" description="Joint angles" causality="input" variability="discrete" clocks="1001" declaredType="Float64.rad" start="0 0 0 0 0 0 0 0 0">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="n_g" valueReference="2002" description="Unit gravity direction in the palm frame P" causality="input" variability="discrete" clocks="1001" declaredType="Float64.1" start="0 0 -1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="p_fc" valueReference="2003" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete" clocks="1002" declaredType="Float64.m" start="0 0 0 0 0 0 0 0 0">
      <Dimension start="9"/>
    </Float64>
    <Boolean name="contact_valid" valueReference="2004" description="Contact i's tactile sensor reports a contact" causality="input" variability="discrete" clocks="1002" start="false false false">
      <Dimension start="3"/>
    </Boolean>
    <Float64 name="reference" valueReference="2005" description="Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false" causality="input" variability="continuous" start="0 0 0 0 0 0">
      <Dimension start="6"/>
    </Float64>
    <Binary name="CAN.Rx_Data" valueReference="2006" description="FMI-LS-BUS CAN bus operations received: the hand's POSITION, TACTILE, STATUS frames as CAN Transmit (coupling = bus)" causality="input" variability="discrete" clocks="1003" mimeType="application/org.fmi-standard.fmi-ls-bus.can; version=&quot;1.0.0&quot;" maxSize="98304">
      <Start value=""/>
    </Binary>
    <Float64 name="tau" valueReference="3001" description="Joint torques of this control tick" causality="output" variability="discrete" clocks="1001" declaredType="Float64.N.m">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="tau_hold" valueReference="3002" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete" declaredType="Float64.N.m">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="task_state" valueReference="3003" description="Task state x = (p_a [m], gamma_a [rad]) of the last tick" causality="output" variability="discrete">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="task_error" valueReference="3004" description="Task error e = x - r of the last tick [m, rad]" causality="output" variability="discrete">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="planned_contact_forces" valueReference="3005" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete" declaredType="Float64.N">
      <Dimension start="9"/>
    </Float64>
    <Int32 name="solver_status" valueReference="3006" description="Status of the last tick: -1 no tick, 0 solved, 1-2 relaxed fallback, 10-13 QP unsolvable, 20-29 input rejected, 30 non-finite law output (see the documentation)" causality="output" variability="discrete"/>
    <UInt64 name="tick_count" valueReference="3007" description="Number of control ticks (including the current one while joints_clock is active)" causality="output" variability="discrete"/>
    <Float64 name="contact_sample_age" valueReference="3008" description="Time from the latched tactile sample to the last control tick; -1 = no sample yet" causality="output" variability="discrete" declaredType="Float64.s"/>
    <Binary name="CAN.Tx_Data" valueReference="3009" description="FMI-LS-BUS CAN bus operations sent: SET_PERIOD and SERVO_ON before the first answer, SET_TORQUE x 4 per answered position set, the safe stop" causality="output" variability="discrete" clocks="1004" mimeType="application/org.fmi-standard.fmi-ls-bus.can; version=&quot;1.0.0&quot;"/>
    <Int32 name="bus_duty" valueReference="3010" description="Duty of the last SET_TORQUE frames sent, 16 joints in bus order (index 0-3, middle 4-7, ring 8-11, thumb 12-15); 0 before the first and after the safe stop" causality="output" variability="discrete">
      <Dimension start="16"/>
    </Int32>
    <UInt64 name="bus_counters" valueReference="3011" description="CAN bus terminal counters, in this order: rx_values, rx_operations, can_frames, format_errors, unusable_frames, notifications, cycles, superseded_cycles, ignored_after_stop, tx_values, tx_frames, clamped_cycles, corrupt_frames, foreign_frames" causality="output" variability="discrete">
      <Dimension start="14"/>
    </UInt64>
    <Int32 name="bus_state" valueReference="3012" description="CAN bus terminal: 0 not used (coupling = arrays), 1 waiting for the first position set, 2 answering, 3 stopped (safe stop sent)" causality="output" variability="discrete"/>
    <Int32 name="bus_stop_reason" valueReference="3013" description="Why the terminal stopped: 0 running, 1 watchdog (no complete position set for bus_watchdog_periods periods), 2 CAN error frame or LS-BUS bus-off / error-passive, 3 hand STATUS fault, 4 CONFIG seen, 5 controller failure (torque not mappable), 6 position sets faster than the period" causality="output" variability="discrete"/>
    <Enumeration name="law" valueReference="4001" description="Control law" causality="parameter" variability="fixed" declaredType="Law" start="2"/>
    <Float64 name="sample_period" valueReference="4002" description="T_s: interval of joints_clock (&gt;= 1e-5 s)" causality="parameter" variability="fixed" declaredType="Float64.s" min="1E-5" start="0.003"/>
    <Float64 name="Kp" valueReference="4003" description="Diagonal of K_p (12)" causality="parameter" variability="fixed" start="10.02 10.02 10.02 10.02 10.02 10.02">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="Ki" valueReference="4004" description="Diagonal of K_i (12)" causality="parameter" variability="fixed" start="4 4 4 4 4 4">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="Kd" valueReference="4005" description="Diagonal of K_d (12)" causality="parameter" variability="fixed" start="4.05 4.05 4.05 4.05 4.05 4.05">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="Kf" valueReference="4006" description="Squeeze gain K_f of (13) (law conventional_centroid)" causality="parameter" variability="fixed" start="10"/>
    <Float64 name="mu_hat" valueReference="4007" description="Friction coefficient lower bound (Assumption 9)" causality="parameter" variability="fixed" declaredType="Float64.1" start="0.9"/>
    <Float64 name="rolling_angle" valueReference="4008" description="alpha: rolling angle between samples (law proposed): mu_tilde = tan(atan(mu_hat) - alpha)" causality="parameter" variability="fixed" declaredType="Float64.rad" start="0"/>
    <Float64 name="epsilon" valueReference="4009" description="Friction margin epsilon of (17) (law proposed)" causality="parameter" variability="fixed" declaredType="Float64.N" start="0.3"/>
    <Float64 name="tau_min" valueReference="4010" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed" declaredType="Float64.N.m" start="-10000000000 -10000000000 -10000000000 -10000000000 -10000000000 -10000000000 -10000000000 -10000000000 -10000000000">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="tau_max" valueReference="4011" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed" declaredType="Float64.N.m" start="10000000000 10000000000 10000000000 10000000000 10000000000 10000000000 10000000000 10000000000 10000000000">
      <Dimension start="9"/>
    </Float64>
    <Enumeration name="friction_cone" valueReference="4012" description="Friction constraint of (20)" causality="parameter" variability="fixed" declaredType="FrictionCone" start="0"/>
    <Enumeration name="cost" valueReference="4013" description="Cost of (20)" causality="parameter" variability="fixed" declaredType="Cost" start="0"/>
    <Float64 name="error_bound_position" valueReference="4014" description="v_p: the integral sum stops while |e_p| &lt;= v_p and |e_o| &lt;= v_o (both 0 = never stop)" causality="parameter" variability="fixed" declaredType="Float64.m" start="0"/>
    <Float64 name="error_bound_orientation" valueReference="4015" description="v_o: see error_bound_position" causality="parameter" variability="fixed" declaredType="Float64.rad" start="0"/>
    <Boolean name="hold_initial_pose" valueReference="4016" description="true: r = the task state of the first valid tick; false: r = the reference input" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="length_scale" valueReference="4017" description="Length scale of the controller's Allegro hand model (10 the paper's simulation, 1 the real hand)" causality="parameter" variability="fixed" declaredType="Float64.1" start="10"/>
    <Float64 name="mass_scale" valueReference="4019" description="Link-mass scale of the controller's hand model (10 the paper's simulation, 1 the real hand); inertias scale by mass_scale * length_scale^2" causality="parameter" variability="fixed" declaredType="Float64.1" start="10"/>
    <Float64 name="gravity" valueReference="4018" description="Gravity magnitude used with n_g for the gravity compensation g_hat" causality="parameter" variability="fixed" declaredType="Float64.m/s2" start="9.81"/>
    <Float64 name="joint_limit_tolerance" valueReference="4020" description="q outside the Allegro joint limits by more than this is rejected (status 21); &lt; 0: no joint-range check (the paper's simulation has no joint limits)" causality="parameter" variability="fixed" declaredType="Float64.rad" start="0.05"/>
    <Float64 name="tangent_rotation" valueReference="4021" description="Rotation of each contact frame's tangent axes about the contact normal, |value| &lt;= pi; 0 = the axes of tangent_reference unturned (palm: primary tangent axis along the palm's z; the paper does not specify the tangent axes; the friction pyramid of (17) turns with them)" causality="parameter" variability="fixed" declaredType="Float64.rad" start="0"/>
    <Enumeration name="coupling" valueReference="4022" description="Which interface feeds a control tick: arrays (joints_clock, contacts_clock) or bus (the CAN terminal CAN.*)" causality="parameter" variability="fixed" declaredType="Coupling" start="1"/>
    <String name="bus_joint_map" valueReference="4023" description="coupling = bus: the joint-mapping file's TOML text (the HIL runner's --joint-map format): FMU joints and contacts on the hand's 16 joints and 4 tactile fingers, locked joints, torque scale and duty table; empty (the start value) = the emulated 10x paper hand's map, examples/hil/paper_sim_joint_map.toml" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Int32 name="bus_device_id" valueReference="4024" description="coupling = bus: the Allegro hand's CAN device id" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="bus_tactile_id" valueReference="4025" description="coupling = bus: the tactile sensor's device id" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="bus_watchdog_periods" valueReference="4026" description="coupling = bus: the safe stop follows when no complete position set arrived for this many sample periods (FMU time)" causality="parameter" variability="fixed" start="5"/>
    <Float64 name="bus_gravity_direction" valueReference="4027" description="coupling = bus: unit gravity direction in the palm frame P, every tick's n_g (a fixed mount; the bus carries no gravity)" causality="parameter" variability="fixed" declaredType="Float64.1" start="0 0 -1">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="CAN.BusNotifications" valueReference="4028" description="FMI-LS-BUS configuration terminal: bus notifications (Confirm, Bus Error per transmit) requested; must be false (the FMU neither needs nor produces them)" causality="parameter" variability="fixed" start="false"/>
    <Enumeration name="tangent_reference" valueReference="4029" description="Reference of each contact frame's tangent axes, before tangent_rotation: palm (the palm's z, fixed to the hand) or task_normal (the task frame's rho_z of (6), fixed to the grasp: the friction pyramids of (17) do not turn with the hand's pose relative to the grasp)" causality="parameter" variability="fixed" declaredType="TangentReference" start="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1004"/>
    <Output valueReference="3001" dependencies="2001 2002 2003 2004 2005"/>
    <Output valueReference="3002" dependencies="2001 2002 2003 2004 2005"/>
    <Output valueReference="3003" dependencies="2001 2002 2003 2004 2005"/>
    <Output valueReference="3004" dependencies="2001 2002 2003 2004 2005"/>
    <Output valueReference="3005" dependencies="2001 2002 2003 2004 2005"/>
    <Output valueReference="3006" dependencies="2001 2002 2003 2004 2005"/>
    <Output valueReference="3007" dependencies="2001 2002 2003 2004 2005"/>
    <Output valueReference="3008" dependencies="2001 2002 2003 2004 2005"/>
    <Output valueReference="3009"/>
    <Output valueReference="3010"/>
    <Output valueReference="3011"/>
    <Output valueReference="3012"/>
    <Output valueReference="3013"/>
    <InitialUnknown valueReference="1004"/>
    <InitialUnknown valueReference="3002"/>
    <InitialUnknown valueReference="3003"/>
    <InitialUnknown valueReference="3004"/>
    <InitialUnknown valueReference="3005"/>
    <InitialUnknown valueReference="3006"/>
    <InitialUnknown valueReference="3007"/>
    <InitialUnknown valueReference="3008"/>
    <InitialUnknown valueReference="3010"/>
    <InitialUnknown valueReference="3011"/>
    <InitialUnknown valueReference="3012"/>
    <InitialUnknown valueReference="3013"/>
  </ModelStructure>
</fmiModelDescription>
