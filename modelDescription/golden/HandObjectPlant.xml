<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HandObjectPlant" instantiationToken="{37870d8f-8b8b-1412-b841-1f0c834a65fb}" description="Hand-object plant of the tactile blind-grasping paper: Allegro hand (2), object (3), compliant contacts with a Coulomb cap, sensors" version="0.1.0" generationTool="fmi-layer 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HandObjectPlant" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="true"/>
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
    <EnumerationType name="Coupling" description="How the plant is coupled to its controller">
      <Item name="arrays" value="1" description="tau in, sensor arrays out; the CAN terminal is inert"/>
      <Item name="bus" value="2" description="the hand's CAN bus node: torques from SET_TORQUE frames, TACTILE and POSITION frames out"/>
    </EnumerationType>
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
    <Int32 name="substeps" valueReference="4006" description="RK4 substeps per sample period T_s (maximum substep T_s/substeps for any step size; friction-enforced contacts then leave the scenario's trapezoidal method for fixed RK4 substeps); &lt;= 0 = the scenario's integrator" causality="parameter" variability="fixed" start="0"/>
    <Boolean name="disturbance_override" valueReference="4007" description="true: `disturbance` replaces the scenario's step wrench at t = 0; false: the scenario's wrench schedule" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="implicit_contacts" valueReference="4008" description="true: friction-enforced contacts are integrated by the linearly implicit ROS2 (contact modes damped, impacts inelastic), substeps of at most T_s/substeps if substeps &gt; 0, else 1 ms; false: the scenario's integrator (the shipped scenarios: the adaptive trapezoidal Rosenbrock-W method, which keeps the contact modes and the restitution)" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="support_plane" valueReference="4009" description="true: a support plane (table) under the object, fixed in the world, normal against gravity, support_depth below the object's lowest point at t = 0; its contacts (the box's 8 corners, the sphere) are compliant with Coulomb friction support_mu and act in both contact models; the compliant RK4 substeps are used then (also with bonded contacts); not with implicit_contacts. false: no plane" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="support_depth" valueReference="4010" description="Gap along gravity between the object's lowest point at t = 0 and the support plane; &lt; 0 = 0.02 m x the hand's length scale (paper-sim 0.2 m, the experiment scenarios 0.02 m); used when support_plane is true" causality="parameter" variability="fixed" declaredType="Float64.m" start="-1"/>
    <Float64 name="support_mu" valueReference="4011" description="Object-plane friction coefficient of the support plane (&gt;= 0); used when support_plane is true" causality="parameter" variability="fixed" declaredType="Float64.1" start="0.5"/>
    <Float64 name="disturbance_rise_time" valueReference="4012" description="Rise time T_r of the disturbances (Assumption 6: continuously differentiable): for T_r &gt; 0 the external wrench w_e, the joint disturbance tau_e = -b qd and the object's weight are scaled by s(t/T_r), s(u) = 3u^2 - 2u^3 on [0, 1], 1 after; 0 = the scenario's (a step at t = 0 in every shipped one); &lt; 0 is refused" causality="parameter" variability="fixed" declaredType="Float64.s" start="0"/>
    <Float64 name="length_scale" valueReference="4101" description="Length scale of the hand the plant built (the scenario's hand.length_scale: 10 for paper-sim, 1 for the real Allegro hand); the controller's length_scale must equal it" causality="calculatedParameter" variability="fixed" declaredType="Float64.1"/>
    <Float64 name="mass_scale" valueReference="4102" description="Mass scale of the hand's links the plant built (the scenario's hand.mass_scale); the controller's mass_scale must equal it" causality="calculatedParameter" variability="fixed" declaredType="Float64.1"/>
    <Float64 name="contact_mu" valueReference="4103" description="Friction coefficient of the plant's contacts: the mu override if &gt;= 0, else the scenario's contact.mu" causality="calculatedParameter" variability="fixed" declaredType="Float64.1"/>
    <Float64 name="sample_period" valueReference="4104" description="The scenario's sample period T_s (sample_period_s): the controller's sample_period for this scenario, and the period the plant's substeps divide" causality="calculatedParameter" variability="fixed" declaredType="Float64.s"/>
    <Float64 name="gravity" valueReference="4105" description="The scenario's gravitational acceleration |g| (gravity.acceleration_m_per_s2; 0 = no gravity): the controller's gravity for this scenario" causality="calculatedParameter" variability="fixed" declaredType="Float64.m/s2"/>
    <Clock name="CAN.Rx_Clock" valueReference="1001" description="Ticks when the host's bus operations arrive in CAN.Rx_Data" causality="input" variability="discrete" intervalVariability="triggered"/>
    <Clock name="CAN.Tx_Clock" valueReference="1002" description="Ticks when CAN.Tx_Data holds the hand's frames: at t = 0 and at the end of each fmi3DoStep that reaches a sample instant k T_s (coupling = bus)" causality="output" variability="discrete" intervalVariability="triggered"/>
    <Binary name="CAN.Rx_Data" valueReference="2101" description="The host's frames: zero or more FMI-LS-BUS CAN operations (SERVO_ON, SERVO_OFF, SET_TORQUE, SET_PERIOD, RTR INFORMATION/SERIAL are acted on)" causality="input" variability="discrete" clocks="1001" mimeType="application/org.fmi-standard.fmi-ls-bus.can; version=&quot;1.0.0&quot;">
      <Start value=""/>
    </Binary>
    <Binary name="CAN.Tx_Data" valueReference="3101" description="The hand's frames of one sample: 4 TACTILE, then 4 POSITION CAN Transmit operations (and pending RTR replies)" causality="output" variability="discrete" clocks="1002" mimeType="application/org.fmi-standard.fmi-ls-bus.can; version=&quot;1.0.0&quot;"/>
    <UInt64 name="bus_counters" valueReference="3102" description="The bus node's counters: rx_values, rx_ignored, operations, format_errors, ops_ignored, can_frames, bad_frames, foreign_frames, config_frames, set_torque, commands, rtr_requests, hand_frames, tx_values, tx_frames (fmu/INTERFACE.md)" causality="output" variability="discrete">
      <Dimension start="15"/>
    </UInt64>
    <Boolean name="CAN.BusNotifications" valueReference="4201" description="FMI-LS-BUS bus notifications (Confirm operations): not supported, must stay false (true is refused at fmi3ExitInitializationMode)" causality="parameter" variability="fixed" start="false"/>
    <Enumeration name="coupling" valueReference="4202" description="arrays: tau in, sensor arrays out (the CAN terminal inert); bus: the hand's CAN bus node (tau ignored)" causality="parameter" variability="fixed" declaredType="Coupling" start="1"/>
    <String name="bus_joint_map" valueReference="4203" description="Text of the HIL joint-mapping file (TOML, as examples/hil/*.toml): FMU joints and contacts on the hand's 16 joints and 4 tactile fingers, locked joints, torque and length scales; checked at fmi3ExitInitializationMode" causality="parameter" variability="fixed">
      <Start value="# Joint-mapping file for the EMULATED paper hand: `grasp-runner hil` against
# tests/hil/emulator.py --model plant-fmu (HandObjectPlant, scenario paper-sim:
# the Allegro scaled 10x in length and in link mass). The emulator reads this file too.
#
# The bus always carries real-Allegro ranges. Angles do not scale with length,
# so positions are the same on both sides; torques and contact locations do:
#   bus torque [N m]  = FMU tau / scale.torque   (10x lengths and masses: the hand's
#                       own torques, m g L and m L^2 qdd, are 100x the real hand's)
#   tactile p_fc [m]  = FMU p_fc / scale.length  (fits the +-0.327 m tactile frame)
# The runner divides/multiplies, the emulator multiplies/divides back.
description = &quot;emulated 10x paper hand (index, middle, thumb; j3, j7, ring, j15 locked)&quot;

fmu_joints = [0, 1, 2, 4, 5, 6, 12, 13, 14]
fmu_contacts = [0, 1, 3]

[scale]
length = 10.0
mass = 10.0
torque = 100.0

[torque]
# 0.7 N m on the bus = 70 N m on the 10x hand. The duty limits are the 1200 cap,
# not the driver's per-joint table (which is for the real motors).
duty_per_nm = 1200.0
max_nm = [0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7]
duty_limit = [1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200, 1200]

[locked]
kp_nm_per_rad = 0.6
kd_nms_per_rad = 0.02
joints = [
    { joint = 3, angle_deg = 45.0 },
    { joint = 7, angle_deg = 45.0 },
    { joint = 8, angle_deg = 0.0 },
    { joint = 9, angle_deg = -10.0 },
    { joint = 10, angle_deg = 45.0 },
    { joint = 11, angle_deg = 45.0 },
    { joint = 15, angle_deg = 45.0 },
]

# No [gravity]: n_g comes from the scenario (--scenario paper-sim).

[session]
max_step_rad = 0.2
require_tactile = true
"/>
    </String>
    <Int32 name="bus_device_id" valueReference="4204" description="The hand's Allegro device id 0..3 (the low two bits of its CAN ids)" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="bus_tactile_id" valueReference="4205" description="The tactile sensors' id 0..3 (the low two bits of the TACTILE ids 0x540..0x54F)" causality="parameter" variability="fixed" start="0"/>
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
    <Output valueReference="1002"/>
    <Output valueReference="3101" dependencies=""/>
    <Output valueReference="3102" dependencies=""/>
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
    <InitialUnknown valueReference="1002"/>
    <InitialUnknown valueReference="3102"/>
  </ModelStructure>
</fmiModelDescription>
