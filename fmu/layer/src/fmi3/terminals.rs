//! The FMI-LS-BUS 1.0 files of an FMU with bus terminals (FMI 3.0 only).
//!
//! An FMU whose table declares [`BusTerminal`]s carries, beside its
//! `modelDescription.xml`:
//!
//! - `terminalsAndIcons/terminalsAndIcons.xml` (FMI 3.0 spec 2.4.9,
//!   `fmi3TerminalsAndIcons.xsd`): one network terminal per entry
//!   (`terminalKind="org.fmi-ls-bus.network-terminal"`,
//!   `matchingRule="org.fmi-ls-bus.transceiver"`, FMI-LS-BUS 1.0 §4.4.1 "Bus
//!   Terminal") with its four members `Rx_Clock`, `Rx_Data`, `Tx_Clock`,
//!   `Tx_Data` (`variableKind="signal"`) and, when the entry names a bus
//!   notification parameter, the nested configuration terminal
//!   (`name="Configuration"`,
//!   `terminalKind="org.fmi-ls-bus.network-terminal.configuration"`,
//!   `matchingRule="bus"`, §4.4.1.1) with that parameter as member
//!   `BusNotifications` (the CAN section's "Bus Notification Parameter":
//!   `memberName = "BusNotifications"`, Boolean, parameter, fixed, start
//!   false; the chapter-4 example file spells it `BusNotification`, the
//!   normative CAN text is followed);
//! - `extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml`: the layered
//!   standard's manifest (FMI 3.0 spec 2.5 `fmi3LayeredStandardManifest.xsd`,
//!   the LS-BUS root element `fmi3LayeredStandardBusManifest.xsd`): the three
//!   `fmi-ls:` attributes and `isBusSimulationFMU="false"` (these FMUs are
//!   network FMUs, not bus simulations).
//!
//! Both are written with quick-xml's `Writer` (every attribute value escaped
//! by the library), indented by two spaces, with an XML declaration and a
//! final newline; the same table gives the same bytes. The table checks
//! (members exist, types, causalities, clocks, MIME type) are in
//! [`crate::core::validate`]; [`ModelInfo::fmi3_bus_files`] renders the files
//! of a validated table.

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

use crate::core::table::{BusTerminal, ModelInfo};
use crate::core::validate::TableError;

pub use crate::core::table::{BUS_NOTIFICATION_MEMBER, CAN_MIME_TYPE};

/// Where the terminals file lies in the FMU archive (FMI 3.0 spec 2.4.9).
pub const TERMINALS_AND_ICONS_PATH: &str = "terminalsAndIcons/terminalsAndIcons.xml";
/// Where the FMI-LS-BUS manifest lies in the FMU archive (FMI 3.0 spec 2.5:
/// `extra/<fmi-ls-name>/fmi-ls-manifest.xml`).
pub const LS_BUS_MANIFEST_PATH: &str = "extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml";

/// `terminalKind` of a bus terminal.
pub const NETWORK_TERMINAL_KIND: &str = "org.fmi-ls-bus.network-terminal";
/// `matchingRule` of a bus terminal.
pub const TRANSCEIVER_MATCHING_RULE: &str = "org.fmi-ls-bus.transceiver";
/// `terminalKind` of the nested configuration terminal.
pub const CONFIGURATION_TERMINAL_KIND: &str = "org.fmi-ls-bus.network-terminal.configuration";
/// `name` of the nested configuration terminal.
pub const CONFIGURATION_TERMINAL_NAME: &str = "Configuration";
/// `matchingRule` of the nested configuration terminal.
pub const CONFIGURATION_MATCHING_RULE: &str = "bus";

/// `fmi-ls:fmi-ls-name` of the manifest.
pub const LS_BUS_NAME: &str = "org.fmi-standard.fmi-ls-bus";
/// `fmi-ls:fmi-ls-version` of the manifest: the version of FMI-LS-BUS the
/// terminals follow.
pub const LS_BUS_VERSION: &str = "1.0.0";
/// `fmi-ls:fmi-ls-description` of the manifest: the value the LS-BUS schema
/// fixes (`fmi3LayeredStandardBusManifest.xsd`, attribute `fixed`).
pub const LS_BUS_DESCRIPTION: &str = "Layered Standard for the simulation of bus communication on a Physical Signal Abstraction or Network Abstraction based level.";
/// The namespace of the `fmi-ls:` attributes (FMI 3.0 spec 2.5).
pub const FMI_LS_NAMESPACE: &str = "http://fmi-standard.org/fmi-ls-manifest";

/// The member names of a bus terminal, in the order they are written.
pub const MEMBER_NAMES: [&str; 4] = ["Rx_Clock", "Rx_Data", "Tx_Clock", "Tx_Data"];

impl BusTerminal {
    /// The four members as `(memberName, variableName)`, in
    /// [`MEMBER_NAMES`] order.
    pub fn members(&self) -> [(&'static str, &str); 4] {
        [
            (MEMBER_NAMES[0], self.rx_clock.as_str()),
            (MEMBER_NAMES[1], self.rx_data.as_str()),
            (MEMBER_NAMES[2], self.tx_clock.as_str()),
            (MEMBER_NAMES[3], self.tx_data.as_str()),
        ]
    }
}

impl ModelInfo {
    /// The FMI-LS-BUS files of the FMU as `(archive path, text)`:
    /// [`TERMINALS_AND_ICONS_PATH`] and [`LS_BUS_MANIFEST_PATH`] when the
    /// table declares bus terminals, none otherwise. Only FMI 3.0 FMUs carry
    /// them (an FMI 2.0 build has no Binary variables and no clocks).
    pub fn fmi3_bus_files(&self) -> Result<Vec<(&'static str, String)>, TableError> {
        let terminals = &self.description.bus_terminals;
        if terminals.is_empty() {
            return Ok(Vec::new());
        }
        Ok(vec![
            (
                TERMINALS_AND_ICONS_PATH,
                terminals_and_icons_xml(terminals)?,
            ),
            (LS_BUS_MANIFEST_PATH, ls_bus_manifest_xml()?),
        ])
    }
}

/// A document being written: two-space indentation, errors as
/// [`TableError::Render`] (writing into memory cannot fail, but the writer's
/// API says it could).
struct Doc {
    w: Writer<Vec<u8>>,
}

impl Doc {
    fn new() -> Result<Doc, TableError> {
        let mut d = Doc {
            w: Writer::new_with_indent(Vec::new(), b' ', 2),
        };
        d.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        Ok(d)
    }

    fn event(&mut self, e: Event<'_>) -> Result<(), TableError> {
        self.w
            .write_event(e)
            .map_err(|e| TableError::Render(e.to_string()))
    }

    fn element<'a>(name: &'a str, attrs: &[(&'a str, &'a str)]) -> BytesStart<'a> {
        let mut e = BytesStart::new(name);
        for &(k, v) in attrs {
            e.push_attribute((k, v));
        }
        e
    }

    fn start(&mut self, name: &str, attrs: &[(&str, &str)]) -> Result<(), TableError> {
        self.event(Event::Start(Self::element(name, attrs)))
    }

    fn end(&mut self, name: &str) -> Result<(), TableError> {
        self.event(Event::End(BytesEnd::new(name)))
    }

    fn empty(&mut self, name: &str, attrs: &[(&str, &str)]) -> Result<(), TableError> {
        self.event(Event::Empty(Self::element(name, attrs)))
    }

    fn member(&mut self, member: &str, variable: &str) -> Result<(), TableError> {
        self.empty(
            "TerminalMemberVariable",
            &[
                ("variableName", variable),
                ("memberName", member),
                ("variableKind", "signal"),
            ],
        )
    }

    fn finish(self) -> Result<String, TableError> {
        let mut bytes = self.w.into_inner();
        bytes.push(b'\n');
        String::from_utf8(bytes).map_err(|e| TableError::Render(e.to_string()))
    }
}

/// `terminalsAndIcons.xml` of the terminals (`fmiVersion="3.0"`, no
/// graphical representation).
pub fn terminals_and_icons_xml(terminals: &[BusTerminal]) -> Result<String, TableError> {
    let mut d = Doc::new()?;
    d.start("fmiTerminalsAndIcons", &[("fmiVersion", "3.0")])?;
    d.start("Terminals", &[])?;
    for t in terminals {
        let mut attrs = vec![
            ("terminalKind", NETWORK_TERMINAL_KIND),
            ("name", t.name.as_str()),
            ("matchingRule", TRANSCEIVER_MATCHING_RULE),
        ];
        if let Some(desc) = &t.description {
            attrs.push(("description", desc.as_str()));
        }
        d.start("Terminal", &attrs)?;
        for (member, variable) in t.members() {
            d.member(member, variable)?;
        }
        if let Some(notification) = &t.bus_notification {
            d.start(
                "Terminal",
                &[
                    ("terminalKind", CONFIGURATION_TERMINAL_KIND),
                    ("name", CONFIGURATION_TERMINAL_NAME),
                    ("matchingRule", CONFIGURATION_MATCHING_RULE),
                ],
            )?;
            d.member(BUS_NOTIFICATION_MEMBER, notification)?;
            d.end("Terminal")?;
        }
        d.end("Terminal")?;
    }
    d.end("Terminals")?;
    d.end("fmiTerminalsAndIcons")?;
    d.finish()
}

/// `fmi-ls-manifest.xml` of FMI-LS-BUS [`LS_BUS_VERSION`] for a network FMU
/// (`isBusSimulationFMU="false"`).
pub fn ls_bus_manifest_xml() -> Result<String, TableError> {
    let mut d = Doc::new()?;
    d.empty(
        "fmiLayeredStandardManifest",
        &[
            ("xmlns:fmi-ls", FMI_LS_NAMESPACE),
            ("fmi-ls:fmi-ls-name", LS_BUS_NAME),
            ("fmi-ls:fmi-ls-version", LS_BUS_VERSION),
            ("fmi-ls:fmi-ls-description", LS_BUS_DESCRIPTION),
            ("isBusSimulationFMU", "false"),
        ],
    )?;
    d.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn can(name: &str, notification: bool) -> BusTerminal {
        BusTerminal {
            name: name.into(),
            description: Some("a <CAN> bus & more".into()),
            rx_data: format!("{name}.Rx_Data"),
            rx_clock: format!("{name}.Rx_Clock"),
            tx_data: format!("{name}.Tx_Data"),
            tx_clock: format!("{name}.Tx_Clock"),
            bus_notification: notification.then(|| format!("{name}.BusNotification")),
        }
    }

    #[test]
    fn terminals_file_has_the_members_in_order_and_the_configuration_terminal() {
        let xml = terminals_and_icons_xml(&[can("CAN", true), can("Aux", false)]).expect("xml");
        let want = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal terminalKind="org.fmi-ls-bus.network-terminal" name="CAN" matchingRule="org.fmi-ls-bus.transceiver" description="a &lt;CAN&gt; bus &amp; more">
      <TerminalMemberVariable variableName="CAN.Rx_Clock" memberName="Rx_Clock" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Rx_Data" memberName="Rx_Data" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Tx_Clock" memberName="Tx_Clock" variableKind="signal"/>
      <TerminalMemberVariable variableName="CAN.Tx_Data" memberName="Tx_Data" variableKind="signal"/>
      <Terminal terminalKind="org.fmi-ls-bus.network-terminal.configuration" name="Configuration" matchingRule="bus">
        <TerminalMemberVariable variableName="CAN.BusNotification" memberName="BusNotifications" variableKind="signal"/>
      </Terminal>
    </Terminal>
    <Terminal terminalKind="org.fmi-ls-bus.network-terminal" name="Aux" matchingRule="org.fmi-ls-bus.transceiver" description="a &lt;CAN&gt; bus &amp; more">
      <TerminalMemberVariable variableName="Aux.Rx_Clock" memberName="Rx_Clock" variableKind="signal"/>
      <TerminalMemberVariable variableName="Aux.Rx_Data" memberName="Rx_Data" variableKind="signal"/>
      <TerminalMemberVariable variableName="Aux.Tx_Clock" memberName="Tx_Clock" variableKind="signal"/>
      <TerminalMemberVariable variableName="Aux.Tx_Data" memberName="Tx_Data" variableKind="signal"/>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
"#;
        assert_eq!(xml, want);
    }

    #[test]
    fn manifest_carries_the_fixed_ls_bus_attributes() {
        let xml = ls_bus_manifest_xml().expect("xml");
        assert_eq!(
            xml,
            format!(
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiLayeredStandardManifest \
                 xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\" \
                 fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-bus\" \
                 fmi-ls:fmi-ls-version=\"1.0.0\" fmi-ls:fmi-ls-description=\"{LS_BUS_DESCRIPTION}\" \
                 isBusSimulationFMU=\"false\"/>\n"
            )
        );
    }

    #[test]
    fn a_table_without_terminals_has_no_bus_files() {
        let mut d = crate::FmuDescription::new("NoBus", "NoBus");
        d.variables = vec![
            crate::Variable::float64("u", 2001)
                .input()
                .start_f64(&[0.0]),
        ];
        let info = ModelInfo::build(d).expect("valid");
        assert!(info.fmi3_bus_files().expect("files").is_empty());
    }
}
