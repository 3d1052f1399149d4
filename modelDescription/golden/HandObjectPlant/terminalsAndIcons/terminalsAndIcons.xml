<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal terminalKind="org.fmi-ls-bus.network-terminal" name="CAN" matchingRule="org.fmi-ls-bus.transceiver" description="The Allegro hand&apos;s CAN bus (FMI-LS-BUS 1.0.0): the plant as the hand&apos;s node (coupling = bus)">
      <TerminalMemberVariable variableName="CAN.Rx_Clock" memberName="Rx_Clock" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Rx_Data" memberName="Rx_Data" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Tx_Clock" memberName="Tx_Clock" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Tx_Data" memberName="Tx_Data" variableKind="signal"/>
      <Terminal terminalKind="org.fmi-ls-bus.network-terminal.configuration" name="Configuration" matchingRule="bus">
        <TerminalMemberVariable variableName="CAN.BusNotifications" memberName="BusNotifications" variableKind="signal"/>
      </Terminal>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
