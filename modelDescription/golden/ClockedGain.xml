<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ClockedGain" instantiationToken="{d6eb6f3b-fe2e-213f-1e68-deba070cf9ce}" description="Clocked gain: test fixture of the FMI layer" version="0.1.0" generationTool="fmi-layer 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ClockedGain" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Mode" description="Sign of the gain">
      <Item name="Gain" value="1" description="y = gain*u + offset"/>
      <Item name="Negate" value="2" description="y = -gain*u + offset"/>
    </EnumerationType>
    <Float64Type name="Float64.s" unit="s"/>
    <Float64Type name="Float64.Hz" unit="Hz"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, clock ticks and other events"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Float64.s"/>
    <Clock name="sample_clock" valueReference="1001" description="Periodic sample clock, interval = sample_period" causality="input" variability="discrete" intervalVariability="fixed" supportsFraction="true" resolution="1000000"/>
    <Clock name="trigger_clock" valueReference="1002" description="Triggered clock: latch offset_in and frame_in" causality="input" variability="discrete" intervalVariability="triggered"/>
    <Clock name="threshold_clock" valueReference="1003" description="Ticks at a sample tick whose sum(y) exceeds threshold" causality="output" variability="discrete" intervalVariability="triggered"/>
    <Float64 name="u" valueReference="2001" description="Sampled input" causality="input" variability="discrete" clocks="1001" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="offset_in" valueReference="2002" description="Offset, latched at trigger_clock ticks" causality="input" variability="discrete" clocks="1002" start="0"/>
    <Boolean name="enable" valueReference="2003" description="y = 0 when false" causality="input" variability="discrete" start="true"/>
    <Binary name="frame_in" valueReference="2004" description="Up to 8 bytes, latched at trigger_clock ticks" causality="input" variability="discrete" clocks="1002" maxSize="8">
      <Start value=""/>
    </Binary>
    <Float64 name="y" valueReference="3001" description="y = s*gain*u + offset_latched" causality="output" variability="discrete" clocks="1001">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="y_held" valueReference="3002" description="Zero-order hold of y, readable in Step Mode" causality="output" variability="discrete">
      <Dimension start="3"/>
    </Float64>
    <UInt64 name="tick_count" valueReference="3003" description="Number of sample_clock ticks" causality="output" variability="discrete"/>
    <Float64 name="y_sum" valueReference="3004" description="sum(y) at a threshold_clock tick" causality="output" variability="discrete" clocks="1003"/>
    <Binary name="frame_out" valueReference="3005" description="The last latched frame_in" causality="output" variability="discrete" maxSize="8"/>
    <Int32 name="trigger_count" valueReference="3006" description="Number of trigger_clock ticks" causality="output" variability="discrete"/>
    <Float64 name="sample_period" valueReference="4001" description="Interval of sample_clock" causality="parameter" variability="fixed" declaredType="Float64.s" min="1E-6" max="1000000" start="0.01"/>
    <Float64 name="gain" valueReference="4002" description="Gain" causality="parameter" variability="tunable" start="2"/>
    <String name="label" valueReference="4003" description="Free text (&quot;panic&quot;/&quot;error&quot; are test hooks)" causality="parameter" variability="fixed">
      <Start value="clocked-gain"/>
    </String>
    <Enumeration name="mode" valueReference="4004" description="Sign of the gain" causality="parameter" variability="fixed" declaredType="Mode" start="1"/>
    <Float64 name="threshold" valueReference="4005" description="threshold_clock ticks when sum(y) exceeds this" causality="parameter" variability="fixed" start="10"/>
    <Float64 name="sample_rate" valueReference="4006" description="1 / sample_period" causality="calculatedParameter" variability="fixed" declaredType="Float64.Hz"/>
    <Float64 name="offset_latched" valueReference="5001" description="offset_in as of the last trigger_clock tick" causality="local" variability="discrete" initial="exact" start="0"/>
    <Float64 name="acc" valueReference="5002" description="Clocked state: running sum of y[0]" causality="local" variability="discrete" clocks="1001" previous="5002" initial="exact" start="0"/>
    <Clock name="CAN.Rx_Clock" valueReference="1004" description="FMI-LS-BUS: ticks when CAN.Rx_Data carries bus operations" causality="input" variability="discrete" intervalVariability="triggered"/>
    <Clock name="CAN.Tx_Clock" valueReference="1005" description="FMI-LS-BUS: ticks when CAN.Tx_Data carries the echo" causality="output" variability="discrete" intervalVariability="triggered"/>
    <Binary name="CAN.Rx_Data" valueReference="2005" description="FMI-LS-BUS CAN bus operations received" causality="input" variability="discrete" clocks="1004" mimeType="application/org.fmi-standard.fmi-ls-bus.can; version=&quot;1.0.0&quot;">
      <Start value=""/>
    </Binary>
    <Binary name="CAN.Tx_Data" valueReference="3007" description="The CAN Transmit operations received, identifier + 1" causality="output" variability="discrete" clocks="1005" mimeType="application/org.fmi-standard.fmi-ls-bus.can; version=&quot;1.0.0&quot;"/>
    <Boolean name="CAN.BusNotification" valueReference="4007" description="FMI-LS-BUS bus notifications (Confirm): not supported, must be false" causality="parameter" variability="fixed" start="false"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1003"/>
    <Output valueReference="3001"/>
    <Output valueReference="3002"/>
    <Output valueReference="3003"/>
    <Output valueReference="3004"/>
    <Output valueReference="3005"/>
    <Output valueReference="3006"/>
    <Output valueReference="1005"/>
    <Output valueReference="3007"/>
    <ClockedState valueReference="5002"/>
    <InitialUnknown valueReference="1003"/>
    <InitialUnknown valueReference="3002"/>
    <InitialUnknown valueReference="3003"/>
    <InitialUnknown valueReference="3005"/>
    <InitialUnknown valueReference="3006"/>
    <InitialUnknown valueReference="4006"/>
    <InitialUnknown valueReference="1005"/>
  </ModelStructure>
</fmiModelDescription>
