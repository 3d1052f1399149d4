<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BlindGraspController" guid="{36842006-bc40-0242-dc17-d49c454a22b1}" description="Tactile blind-grasping controller (Shaw-Cortez et al., RA-L 2018): task frame (6, 7), PID (12), laws A (11, 13) and B/C (19, 20)" version="0.1.0" generationTool="fmi-layer 0.1.0 (FMI 2.0 front end)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="BlindGraspController" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
    <SimpleType name="Law" description="Control law">
      <Enumeration>
        <Item name="conventional_centroid" value="0" description="A: pseudo-inverse (11) with the centroid squeeze (13)"/>
        <Item name="conventional_gfo" value="1" description="B: grasp-force optimisation (19), (20) with epsilon = 0, alpha = 0"/>
        <Item name="proposed" value="2" description="C: (19), (20) with the margin epsilon and the rolling angle alpha"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FrictionCone" description="Friction constraint of (20)">
      <Enumeration>
        <Item name="pyramid" value="0" description="the paper's inscribed 4-sided pyramid (17)"/>
        <Item name="exact" value="1" description="second-order cone with margin sqrt(2) epsilon"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Cost" description="Cost of (20)">
      <Enumeration>
        <Item name="torque" value="0" description="minimise actuator torque (the paper's)"/>
        <Item name="internal_force" value="1" description="minimise contact force"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TangentReference" description="Reference axes of the contact frames' tangent axes (the friction pyramid (17) has its edges along t_x +- t_y)">
      <Enumeration>
        <Item name="palm" value="0" description="fixed to the palm: t_x is the palm's z projected on the tangent plane (the palm's y when the normal is within acos(0.9) of z)"/>
        <Item name="task_normal" value="1" description="fixed to the grasp: t_x is the task frame's rho_z of (6), (7) (the fingertip triangle's normal) projected on the tangent plane (rho_y when the normal is within acos(0.9) of rho_z)"/>
      </Enumeration>
    </SimpleType>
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
    <ScalarVariable name="q[1]" valueReference="2001000" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="2001001" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2001002" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="2001003" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="2001004" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="2001005" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="2001006" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[8]" valueReference="2001007" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[9]" valueReference="2001008" description="Joint angles" causality="input" variability="discrete">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="n_g[1]" valueReference="2002000" description="Unit gravity direction in the palm frame P" causality="input" variability="discrete">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="n_g[2]" valueReference="2002001" description="Unit gravity direction in the palm frame P" causality="input" variability="discrete">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="n_g[3]" valueReference="2002002" description="Unit gravity direction in the palm frame P" causality="input" variability="discrete">
      <Real unit="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[1]" valueReference="2003000" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[2]" valueReference="2003001" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[3]" valueReference="2003002" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[4]" valueReference="2003003" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[5]" valueReference="2003004" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[6]" valueReference="2003005" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[7]" valueReference="2003006" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[8]" valueReference="2003007" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_fc[9]" valueReference="2003008" description="Contact points in the fingertip base frames F_i (x, y, z per contact)" causality="input" variability="discrete">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contact_valid[1]" valueReference="2004000" description="Contact i's tactile sensor reports a contact" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="contact_valid[2]" valueReference="2004001" description="Contact i's tactile sensor reports a contact" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="contact_valid[3]" valueReference="2004002" description="Contact i's tactile sensor reports a contact" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="reference[1]" valueReference="2005000" description="Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[2]" valueReference="2005001" description="Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[3]" valueReference="2005002" description="Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[4]" valueReference="2005003" description="Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[5]" valueReference="2005004" description="Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="reference[6]" valueReference="2005005" description="Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="3001000" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="3001001" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="3001002" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="3001003" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="3001004" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="3001005" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[7]" valueReference="3001006" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[8]" valueReference="3001007" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[9]" valueReference="3001008" description="Joint torques of this control tick" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[1]" valueReference="3002000" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[2]" valueReference="3002001" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[3]" valueReference="3002002" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[4]" valueReference="3002003" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[5]" valueReference="3002004" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[6]" valueReference="3002005" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[7]" valueReference="3002006" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[8]" valueReference="3002007" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hold[9]" valueReference="3002008" description="Zero-order hold of tau (the last tick's), readable in Step Mode" causality="output" variability="discrete">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="task_state[1]" valueReference="3003000" description="Task state x = (p_a [m], gamma_a [rad]) of the last tick" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="task_state[2]" valueReference="3003001" description="Task state x = (p_a [m], gamma_a [rad]) of the last tick" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="task_state[3]" valueReference="3003002" description="Task state x = (p_a [m], gamma_a [rad]) of the last tick" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="task_state[4]" valueReference="3003003" description="Task state x = (p_a [m], gamma_a [rad]) of the last tick" causality="output" variability="discrete">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="task_state[5]" valueReference="3003004" description="Task state x = (p_a [m], gamma_a [rad]) of the last tick" causality="output" variability="discrete">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="task_state[6]" valueReference="3003005" description="Task state x = (p_a [m], gamma_a [rad]) of the last tick" causality="output" variability="discrete">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="task_error[1]" valueReference="3004000" description="Task error e = x - r of the last tick [m, rad]" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="task_error[2]" valueReference="3004001" description="Task error e = x - r of the last tick [m, rad]" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="task_error[3]" valueReference="3004002" description="Task error e = x - r of the last tick [m, rad]" causality="output" variability="discrete">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="task_error[4]" valueReference="3004003" description="Task error e = x - r of the last tick [m, rad]" causality="output" variability="discrete">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="task_error[5]" valueReference="3004004" description="Task error e = x - r of the last tick [m, rad]" causality="output" variability="discrete">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="task_error[6]" valueReference="3004005" description="Task error e = x - r of the last tick [m, rad]" causality="output" variability="discrete">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[1]" valueReference="3005000" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[2]" valueReference="3005001" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[3]" valueReference="3005002" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[4]" valueReference="3005003" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[5]" valueReference="3005004" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[6]" valueReference="3005005" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[7]" valueReference="3005006" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[8]" valueReference="3005007" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="planned_contact_forces[9]" valueReference="3005008" description="Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output" causality="output" variability="discrete">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="solver_status" valueReference="3006000" description="Status of the last tick: -1 no tick, 0 solved, 1-2 relaxed fallback, 10-13 QP unsolvable, 20-29 input rejected, 30 non-finite law output (see the documentation)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="tick_count" valueReference="3007000" description="Number of control ticks (including the current one while joints_clock is active)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contact_sample_age" valueReference="3008000" description="Time from the latched tactile sample to the last control tick; -1 = no sample yet" causality="output" variability="discrete">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="4001000" description="Control law" causality="parameter" variability="fixed">
      <Enumeration declaredType="Law" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="4002000" description="T_s: interval of joints_clock (&gt;= 1e-5 s)" causality="parameter" variability="fixed">
      <Real unit="s" min="1E-5" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[1]" valueReference="4003000" description="Diagonal of K_p (12)" causality="parameter" variability="fixed">
      <Real start="10.02"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[2]" valueReference="4003001" description="Diagonal of K_p (12)" causality="parameter" variability="fixed">
      <Real start="10.02"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[3]" valueReference="4003002" description="Diagonal of K_p (12)" causality="parameter" variability="fixed">
      <Real start="10.02"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[4]" valueReference="4003003" description="Diagonal of K_p (12)" causality="parameter" variability="fixed">
      <Real start="10.02"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[5]" valueReference="4003004" description="Diagonal of K_p (12)" causality="parameter" variability="fixed">
      <Real start="10.02"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[6]" valueReference="4003005" description="Diagonal of K_p (12)" causality="parameter" variability="fixed">
      <Real start="10.02"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[1]" valueReference="4004000" description="Diagonal of K_i (12)" causality="parameter" variability="fixed">
      <Real start="4"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[2]" valueReference="4004001" description="Diagonal of K_i (12)" causality="parameter" variability="fixed">
      <Real start="4"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[3]" valueReference="4004002" description="Diagonal of K_i (12)" causality="parameter" variability="fixed">
      <Real start="4"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[4]" valueReference="4004003" description="Diagonal of K_i (12)" causality="parameter" variability="fixed">
      <Real start="4"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[5]" valueReference="4004004" description="Diagonal of K_i (12)" causality="parameter" variability="fixed">
      <Real start="4"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[6]" valueReference="4004005" description="Diagonal of K_i (12)" causality="parameter" variability="fixed">
      <Real start="4"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[1]" valueReference="4005000" description="Diagonal of K_d (12)" causality="parameter" variability="fixed">
      <Real start="4.05"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[2]" valueReference="4005001" description="Diagonal of K_d (12)" causality="parameter" variability="fixed">
      <Real start="4.05"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[3]" valueReference="4005002" description="Diagonal of K_d (12)" causality="parameter" variability="fixed">
      <Real start="4.05"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[4]" valueReference="4005003" description="Diagonal of K_d (12)" causality="parameter" variability="fixed">
      <Real start="4.05"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[5]" valueReference="4005004" description="Diagonal of K_d (12)" causality="parameter" variability="fixed">
      <Real start="4.05"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[6]" valueReference="4005005" description="Diagonal of K_d (12)" causality="parameter" variability="fixed">
      <Real start="4.05"/>
    </ScalarVariable>
    <ScalarVariable name="Kf" valueReference="4006000" description="Squeeze gain K_f of (13) (law conventional_centroid)" causality="parameter" variability="fixed">
      <Real start="10"/>
    </ScalarVariable>
    <ScalarVariable name="mu_hat" valueReference="4007000" description="Friction coefficient lower bound (Assumption 9)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="rolling_angle" valueReference="4008000" description="alpha: rolling angle between samples (law proposed): mu_tilde = tan(atan(mu_hat) - alpha)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon" valueReference="4009000" description="Friction margin epsilon of (17) (law proposed)" causality="parameter" variability="fixed">
      <Real unit="N" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[1]" valueReference="4010000" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[2]" valueReference="4010001" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[3]" valueReference="4010002" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[4]" valueReference="4010003" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[5]" valueReference="4010004" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[6]" valueReference="4010005" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[7]" valueReference="4010006" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[8]" valueReference="4010007" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min[9]" valueReference="4010008" description="Lower torque bounds (18); &lt;= -1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="-10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="4011000" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="4011001" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="4011002" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="4011003" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="4011004" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="4011005" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[7]" valueReference="4011006" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[8]" valueReference="4011007" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[9]" valueReference="4011008" description="Upper torque bounds (18); &gt;= 1e10 = no bound" causality="parameter" variability="fixed">
      <Real unit="N.m" start="10000000000"/>
    </ScalarVariable>
    <ScalarVariable name="friction_cone" valueReference="4012000" description="Friction constraint of (20)" causality="parameter" variability="fixed">
      <Enumeration declaredType="FrictionCone" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="cost" valueReference="4013000" description="Cost of (20)" causality="parameter" variability="fixed">
      <Enumeration declaredType="Cost" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="error_bound_position" valueReference="4014000" description="v_p: the integral sum stops while |e_p| &lt;= v_p and |e_o| &lt;= v_o (both 0 = never stop)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="error_bound_orientation" valueReference="4015000" description="v_o: see error_bound_position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hold_initial_pose" valueReference="4016000" description="true: r = the task state of the first valid tick; false: r = the reference input" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="length_scale" valueReference="4017000" description="Length scale of the controller's Allegro hand model (10 the paper's simulation, 1 the real hand)" causality="parameter" variability="fixed">
      <Real unit="1" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="mass_scale" valueReference="4019000" description="Link-mass scale of the controller's hand model (10 the paper's simulation, 1 the real hand); inertias scale by mass_scale * length_scale^2" causality="parameter" variability="fixed">
      <Real unit="1" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="4018000" description="Gravity magnitude used with n_g for the gravity compensation g_hat" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="joint_limit_tolerance" valueReference="4020000" description="q outside the Allegro joint limits by more than this is rejected (status 21); &lt; 0: no joint-range check (the paper's simulation has no joint limits)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="tangent_rotation" valueReference="4021000" description="Rotation of each contact frame's tangent axes about the contact normal, |value| &lt;= pi; 0 = the axes of tangent_reference unturned (palm: primary tangent axis along the palm's z; the paper does not specify the tangent axes; the friction pyramid of (17) turns with them)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tangent_reference" valueReference="4029000" description="Reference of each contact frame's tangent axes, before tangent_rotation: palm (the palm's z, fixed to the hand) or task_normal (the task frame's rho_z of (6), fixed to the grasp: the friction pyramids of (17) do not turn with the hand's pose relative to the grasp)" causality="parameter" variability="fixed">
      <Enumeration declaredType="TangentReference" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="law_code" valueReference="4001500" description="Control law (Integer form of the Enumeration law: 0 = conventional_centroid, 1 = conventional_gfo, 2 = proposed; the same parameter as law, the last write of either is its value)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="friction_cone_code" valueReference="4012500" description="Friction constraint of (20) (Integer form of the Enumeration friction_cone: 0 = pyramid, 1 = exact; the same parameter as friction_cone, the last write of either is its value)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="cost_code" valueReference="4013500" description="Cost of (20) (Integer form of the Enumeration cost: 0 = torque, 1 = internal_force; the same parameter as cost, the last write of either is its value)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tangent_reference_code" valueReference="4029500" description="Reference of each contact frame's tangent axes, before tangent_rotation: palm (the palm's z, fixed to the hand) or task_normal (the task frame's rho_z of (6), fixed to the grasp: the friction pyramids of (17) do not turn with the hand's pose relative to the grasp) (Integer form of the Enumeration tangent_reference: 0 = palm, 1 = task_normal; the same parameter as tangent_reference, the last write of either is its value)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
