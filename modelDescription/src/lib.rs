//! FMI 3.0 `modelDescription.xml` schema as serde types over quick-xml.
//!
//! The types follow the XML schema of FMI 3.0.2 (`fmi3ModelDescription.xsd`,
//! `fmi3Variable.xsd`, `fmi3Type.xsd`, `fmi3Unit.xsd`, `fmi3InterfaceType.xsd`,
//! `fmi3VariableDependency.xsd`); section numbers in the doc comments are those of
//! the FMI 3.0.2 specification (chapter 2.4, "FMU Description Schema").
//!
//! Writing: [`render`]. Reading: [`parse`], which is strict: every struct carries
//! `#[serde(deny_unknown_fields)]`, so an attribute or element the schema does not
//! know is an error, and so is a malformed value (a number that does not parse, an
//! enumeration literal outside the schema's list).
//!
//! The FMI 2.0 schema (scalar variables, index-based ModelStructure) is in
//! [`fmi2`], with its own strict [`fmi2::parse`] and [`fmi2::render`].
//!
//! Files, by section of the spec: `root.rs` (the root element, Co-Simulation, log
//! categories, default experiment), `units.rs`, `type_definitions.rs`, `variables.rs`,
//! `model_structure.rs`; `literal.rs` (attribute literals: lists, doubles, hex),
//! `check.rs` (the rules beyond the types, [`check`]); render and parse here.
//!
//! Only the parts of the schema this project uses are modelled; `Annotations`,
//! `Alias`, `Terminals` and the like are not, and reading them is an error (strict by
//! design: nothing is silently dropped).

pub mod fmi2;

mod check;
mod literal;
mod model_structure;
mod root;
mod type_definitions;
mod units;
mod variables;

pub use check::check;
pub use literal::*;
pub use model_structure::*;
pub use root::*;
pub use type_definitions::*;
pub use units::*;
pub use variables::*;

use serde::Serialize;

/// Errors of rendering or parsing a model description.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// quick-xml could not serialise the types (should not happen for valid data).
    #[error("rendering modelDescription.xml failed: {0}")]
    Render(#[from] quick_xml::SeError),
    /// The XML is not a valid FMI 3.0 model description for these types.
    #[error("parsing modelDescription.xml failed: {0}")]
    Parse(#[from] quick_xml::DeError),
    /// The document parsed but breaks a rule of the schema or the spec.
    #[error("invalid modelDescription.xml: {0}")]
    Invalid(String),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Renders the model description as an indented UTF-8 XML document with an XML
/// declaration.
pub fn render(md: &ModelDescription) -> Result<String> {
    check(md)?;
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut body, Some("fmiModelDescription"))?;
    ser.indent(' ', 2);
    md.serialize(ser)?;
    let mut out = String::with_capacity(body.len() + 64);
    out.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&body);
    out.push('\n');
    Ok(out)
}

/// Parses a model description strictly (unknown attributes and elements are
/// errors) and then runs [`check`].
pub fn parse(xml: &str) -> Result<ModelDescription> {
    let trimmed = xml.trim_start();
    let root_ok = {
        let mut reader = quick_xml::Reader::from_str(trimmed);
        let mut root = None;
        loop {
            match reader.read_event() {
                Ok(quick_xml::events::Event::Start(e)) | Ok(quick_xml::events::Event::Empty(e)) => {
                    root = Some(String::from_utf8_lossy(e.name().as_ref()).into_owned());
                    break;
                }
                Ok(quick_xml::events::Event::Eof) | Err(_) => break,
                _ => {}
            }
        }
        root
    };
    if root_ok.as_deref() != Some("fmiModelDescription") {
        return Err(Error::Invalid(format!(
            "root element must be <fmiModelDescription>, found {root_ok:?}"
        )));
    }
    let md: ModelDescription = quick_xml::de::from_str(trimmed)?;
    check(&md)?;
    Ok(md)
}
