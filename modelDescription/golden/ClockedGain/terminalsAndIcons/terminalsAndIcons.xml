<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal terminalKind="org.fmi-ls-bus.network-terminal" name="CAN" matchingRule="org.fmi-ls-bus.transceiver" description="CAN echo: every CAN Transmit received is sent back with the identifier + 1">
      <TerminalMemberVariable variableName="CAN.Rx_Clock" memberName="Rx_Clock" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Rx_Data" memberName="Rx_Data" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Tx_Clock" memberName="Tx_Clock" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Tx_Data" memberName="Tx_Data" variableKind="signal"/>
      <Terminal terminalKind="org.fmi-ls-bus.network-terminal.configuration" name="Configuration" matchingRule="bus">
        <TerminalMemberVariable variableName="CAN.BusNotification" memberName="BusNotifications" variableKind="signal"/>
      </Terminal>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
