//! The SSP 1.0 package `BlindGraspPaper.ssp`: the FMI 2.0 controller and plant
//! as the components `controller` and `plant` of one system, their connections,
//! and two parameter sets.
//!
//! Contents (a reproducible zip like the FMUs):
//! - `SystemStructure.ssd`: the system `BlindGraspPaper`, components `controller`
//!   (`resources/BlindGraspController.fmu`) and `plant`
//!   (`resources/HandObjectPlant.fmu`), one connector per FMI 2.0 input and
//!   output scalar (and per bound parameter), the connections plant → controller
//!   (`q[i]`, `n_g[i]`, `p_fc[i]`, `contact_valid[i]`) and controller → plant
//!   (`tau[i]`), derived from the model descriptions (an input of one component
//!   is connected to the output of the other with the same name), and the
//!   default experiment 0–15 s;
//! - `resources/{controller,plant}_{paper,margin}.ssv`: the parameter sets, one
//!   file per component and set, bound to the component by
//!   `<ssd:ParameterBinding>`.
//!
//! The sets: `paper` is Table I as the paper job runs it: every Real and Boolean
//! parameter of the controller at its start value (the FMU's defaults are Table I)
//! but `joint_limit_tolerance = -1` (the paper's model has no joint limits), the
//! plant on `paper-sim` with bonded contacts (`friction_enforced = false`, the
//! paper's method). `margin` is the same with the margin-study friction margin
//! ε = [`MARGIN_EPSILON`]. The enumerations keep their start values (law
//! `proposed`, `pyramid` cone, `torque` cost).
//!
//! Ecos selects one set by name (`EcosSimulation.init(parameter_set="margin")`).
//! A tool that applies every binding of a component in document order ends
//! with `paper` (it is listed last).
//!
//! The XML is written with quick-xml's [`Writer`] (events and its
//! `create_element` builder), which escapes every attribute value (`<`, `>`, `&`,
//! `'`, `"`): the names come from the model descriptions, the values from the
//! sets, and neither is pasted into markup by hand.

use std::fs;
use std::path::{Path, PathBuf};

use model_description::fmi2 as md2;
use model_description::format_f64;
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};

use crate::Result;
use crate::fmuzip::{Entries, write_zip};

/// The friction margin ε of the `margin` set: the margin study of the paper job
/// (`grasp-runner paper`, its `--margin-study` default).
pub const MARGIN_EPSILON: f64 = 1.5;

/// File name of the package in `<target dir>/fmu/`.
pub const SSP_NAME: &str = "BlindGraspPaper.ssp";

/// One value of a parameter set.
#[derive(Debug, Clone, PartialEq)]
enum Value {
    Real(f64),
    Boolean(bool),
    String(String),
}

fn type_name(k: &md2::ScalarKind) -> Option<&'static str> {
    match k {
        md2::ScalarKind::Real(_) => Some("Real"),
        md2::ScalarKind::Integer(_) => Some("Integer"),
        md2::ScalarKind::Boolean(_) => Some("Boolean"),
        md2::ScalarKind::String(_) => Some("String"),
        md2::ScalarKind::Enumeration(_) => None,
    }
}

/// The controller's set: Real and Boolean parameters at their start values,
/// with overrides.
fn controller_set(md: &md2::ModelDescription, epsilon: Option<f64>) -> Vec<(String, Value)> {
    let mut out = Vec::new();
    for v in &md.model_variables.variables {
        if v.causality() != md2::Causality::Parameter {
            continue;
        }
        let value = match &v.kind {
            md2::ScalarKind::Real(r) => match (v.name.as_str(), r.start) {
                ("joint_limit_tolerance", _) => Value::Real(-1.0),
                ("epsilon", Some(s)) => Value::Real(epsilon.unwrap_or(s.0)),
                (_, Some(s)) => Value::Real(s.0),
                (_, None) => continue,
            },
            md2::ScalarKind::Boolean(b) => match b.start {
                Some(s) => Value::Boolean(s),
                None => continue,
            },
            _ => continue,
        };
        out.push((v.name.clone(), value));
    }
    out
}

fn plant_set() -> Vec<(String, Value)> {
    vec![
        ("scenario".into(), Value::String("paper-sim".into())),
        ("friction_enforced".into(), Value::Boolean(false)),
    ]
}

const SSC_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSD_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSV_NS: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// An XML document written with quick-xml's [`Writer`]: every attribute value is
/// escaped by the library (`<`, `>`, `&`, `'`, `"`), and the layout is the
/// package's: the declaration, then one element a line, indented by two spaces
/// a level (the whitespace is written as text events).
struct Doc {
    w: Writer<Vec<u8>>,
}

/// Attributes as (name, unescaped value).
type Attrs<'a> = [(&'a str, &'a str)];

impl Doc {
    fn new() -> Result<Doc> {
        let mut d = Doc {
            w: Writer::new(Vec::new()),
        };
        d.w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        d.newline()?;
        Ok(d)
    }

    fn indent(&mut self, depth: usize) -> Result<()> {
        self.w
            .write_event(Event::Text(BytesText::new(&"  ".repeat(depth))))?;
        Ok(())
    }

    fn newline(&mut self) -> Result<()> {
        self.w.write_event(Event::Text(BytesText::new("\n")))?;
        Ok(())
    }

    /// `<name attrs>` on a line of its own.
    fn open(&mut self, depth: usize, name: &str, attrs: &Attrs<'_>) -> Result<()> {
        self.indent(depth)?;
        self.w.write_event(Event::Start(
            BytesStart::new(name).with_attributes(attrs.iter().copied()),
        ))?;
        self.newline()
    }

    /// `</name>` on a line of its own.
    fn close(&mut self, depth: usize, name: &str) -> Result<()> {
        self.indent(depth)?;
        self.w.write_event(Event::End(BytesEnd::new(name)))?;
        self.newline()
    }

    /// `<name attrs/>` on a line of its own.
    fn empty(&mut self, depth: usize, name: &str, attrs: &Attrs<'_>) -> Result<()> {
        self.indent(depth)?;
        self.w
            .create_element(name)
            .with_attributes(attrs.iter().copied())
            .write_empty()?;
        self.newline()
    }

    /// `<outer attrs><inner inner_attrs/></outer>` on one line.
    fn wrapped(
        &mut self,
        depth: usize,
        (outer, attrs): (&str, &Attrs<'_>),
        (inner, inner_attrs): (&str, &Attrs<'_>),
    ) -> Result<()> {
        self.indent(depth)?;
        self.w
            .create_element(outer)
            .with_attributes(attrs.iter().copied())
            .write_inner_content(|w| {
                w.create_element(inner)
                    .with_attributes(inner_attrs.iter().copied())
                    .write_empty()
                    .map(|_| ())
            })?;
        self.newline()
    }

    fn finish(self) -> Result<String> {
        Ok(String::from_utf8(self.w.into_inner())?)
    }
}

fn ssv(set: &str, params: &[(String, Value)]) -> Result<String> {
    let mut d = Doc::new()?;
    d.open(
        0,
        "ssv:ParameterSet",
        &[
            ("xmlns:ssc", SSC_NS),
            ("xmlns:ssv", SSV_NS),
            ("version", "1.0"),
            ("name", set),
        ],
    )?;
    d.open(1, "ssv:Parameters", &[])?;
    for (name, v) in params {
        let (tag, value) = match v {
            Value::Real(x) => ("ssv:Real", format_f64(*x)),
            Value::Boolean(b) => ("ssv:Boolean", b.to_string()),
            Value::String(t) => ("ssv:String", t.clone()),
        };
        d.wrapped(
            2,
            ("ssv:Parameter", &[("name", name)]),
            (tag, &[("value", &value)]),
        )?;
    }
    d.close(1, "ssv:Parameters")?;
    d.close(0, "ssv:ParameterSet")?;
    d.finish()
}

struct Component<'a> {
    name: &'static str,
    file: &'static str,
    md: &'a md2::ModelDescription,
    /// Parameter names bound by the sets (they get connectors of kind parameter).
    bound: Vec<String>,
}

fn connectors(d: &mut Doc, depth: usize, c: &Component<'_>) -> Result<()> {
    for v in &c.md.model_variables.variables {
        let kind = match v.causality() {
            md2::Causality::Input => "input",
            md2::Causality::Output => "output",
            md2::Causality::Parameter if c.bound.contains(&v.name) => "parameter",
            _ => continue,
        };
        let Some(t) = type_name(&v.kind) else {
            continue;
        };
        d.wrapped(
            depth,
            ("ssd:Connector", &[("name", &v.name), ("kind", kind)]),
            (&format!("ssc:{t}"), &[]),
        )?;
    }
    Ok(())
}

/// Connections: every input of `to` fed by the output of `from` with its name.
fn connections(
    from: &Component<'_>,
    to: &Component<'_>,
    out: &mut Vec<(String, String, String, String)>,
) {
    for v in &to.md.model_variables.variables {
        if v.causality() != md2::Causality::Input {
            continue;
        }
        let feeds = from.md.model_variables.variables.iter().any(|o| {
            o.name == v.name
                && o.causality() == md2::Causality::Output
                && std::mem::discriminant(&o.kind) == std::mem::discriminant(&v.kind)
        });
        if feeds {
            out.push((
                from.name.to_string(),
                v.name.clone(),
                to.name.to_string(),
                v.name.clone(),
            ));
        }
    }
}

fn ssd(
    components: &[Component<'_>],
    conns: &[(String, String, String, String)],
    sets: &[&str],
) -> Result<String> {
    let mut d = Doc::new()?;
    d.open(
        0,
        "ssd:SystemStructureDescription",
        &[
            ("xmlns:ssc", SSC_NS),
            ("xmlns:ssd", SSD_NS),
            ("xmlns:ssv", SSV_NS),
            ("version", "1.0"),
            ("name", "BlindGraspPaper"),
            ("generationTool", "xtask (blind-grasp workspace)"),
        ],
    )?;
    d.open(
        1,
        "ssd:System",
        &[
            ("name", "BlindGraspPaper"),
            (
                "description",
                "Tactile blind-grasping controller (FMI 2.0, sampled internally at T_s) and the hand-object plant, the paper's scenario",
            ),
        ],
    )?;
    d.open(2, "ssd:Elements", &[])?;
    for c in components {
        d.open(
            3,
            "ssd:Component",
            &[
                ("name", c.name),
                ("type", "application/x-fmu-sharedlibrary"),
                ("source", &format!("resources/{}", c.file)),
            ],
        )?;
        d.open(4, "ssd:Connectors", &[])?;
        connectors(&mut d, 5, c)?;
        d.close(4, "ssd:Connectors")?;
        d.open(4, "ssd:ParameterBindings", &[])?;
        for set in sets {
            d.empty(
                5,
                "ssd:ParameterBinding",
                &[
                    ("type", "application/x-ssp-parameter-set"),
                    ("source", &format!("resources/{}_{set}.ssv", c.name)),
                ],
            )?;
        }
        d.close(4, "ssd:ParameterBindings")?;
        d.close(3, "ssd:Component")?;
    }
    d.close(2, "ssd:Elements")?;
    d.open(2, "ssd:Connections", &[])?;
    for (a, ac, b, bc) in conns {
        d.empty(
            3,
            "ssd:Connection",
            &[
                ("startElement", a),
                ("startConnector", ac),
                ("endElement", b),
                ("endConnector", bc),
            ],
        )?;
    }
    d.close(2, "ssd:Connections")?;
    d.close(1, "ssd:System")?;
    d.empty(
        1,
        "ssd:DefaultExperiment",
        &[("startTime", "0"), ("stopTime", "15")],
    )?;
    d.close(0, "ssd:SystemStructureDescription")?;
    d.finish()
}

fn model_description_of(fmu: &[u8]) -> Result<md2::ModelDescription> {
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(fmu))?;
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut z.by_name("modelDescription.xml")?, &mut xml)?;
    Ok(md2::parse(&xml)?)
}

/// The archive's entries from the two FMI 2.0 FMUs' bytes.
pub fn entries(controller_fmu: &[u8], plant_fmu: &[u8]) -> Result<Entries> {
    let cmd = model_description_of(controller_fmu)?;
    let pmd = model_description_of(plant_fmu)?;
    // listed first to last; a tool applying all bindings in order ends on `paper`
    let sets: [(&str, Option<f64>); 2] = [("margin", Some(MARGIN_EPSILON)), ("paper", None)];
    let cset = controller_set(&cmd, None);
    let pset = plant_set();
    let controller = Component {
        name: "controller",
        file: "BlindGraspController.fmu",
        md: &cmd,
        bound: cset.iter().map(|(n, _)| n.clone()).collect(),
    };
    let plant = Component {
        name: "plant",
        file: "HandObjectPlant.fmu",
        md: &pmd,
        bound: pset.iter().map(|(n, _)| n.clone()).collect(),
    };
    for (n, _) in &pset {
        if !pmd.model_variables.variables.iter().any(|v| &v.name == n) {
            return Err(format!(
                "plant parameter {n:?} is not in HandObjectPlant's model description"
            )
            .into());
        }
    }
    let mut conns = Vec::new();
    connections(&plant, &controller, &mut conns);
    connections(&controller, &plant, &mut conns);
    if conns.is_empty() {
        return Err("no connections between controller and plant".into());
    }
    let names: Vec<&str> = sets.iter().map(|(n, _)| *n).collect();
    let mut e = Entries::new();
    e.add(
        "SystemStructure.ssd",
        ssd(&[controller, plant], &conns, &names)?,
    )?;
    e.add("resources/BlindGraspController.fmu", controller_fmu)?;
    e.add("resources/HandObjectPlant.fmu", plant_fmu)?;
    for (set, eps) in sets {
        e.add(
            format!("resources/controller_{set}.ssv"),
            ssv(set, &controller_set(&cmd, eps))?,
        )?;
        e.add(format!("resources/plant_{set}.ssv"), ssv(set, &pset)?)?;
    }
    Ok(e)
}

/// Writes `<out_dir>/BlindGraspPaper.ssp` from the FMI 2.0 FMUs in `fmi2_dir`.
pub fn write(out_dir: &Path, fmi2_dir: &Path) -> Result<PathBuf> {
    let read = |n: &str| -> Result<Vec<u8>> {
        let p = fmi2_dir.join(n);
        fs::read(&p).map_err(|e| format!("{}: {e}", p.display()).into())
    };
    let bytes = write_zip(&entries(
        &read("BlindGraspController.fmu")?,
        &read("HandObjectPlant.fmu")?,
    )?)?;
    let path = out_dir.join(SSP_NAME);
    let tmp = path.with_extension("ssp.tmp");
    fs::write(&tmp, &bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    fs::rename(&tmp, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use quick_xml::Reader;

    /// Every markup character of XML and the end of a CDATA section.
    const HOSTILE: &str = "a<b&c\"d'e]]>f>g";

    /// (element, attribute, value) of every attribute in document order, the value
    /// unescaped by quick-xml's reader; fails on anything not well-formed.
    fn attributes(xml: &str) -> Vec<(String, String, String)> {
        let mut reader = Reader::from_str(xml);
        reader.config_mut().check_end_names = true;
        let mut out = Vec::new();
        loop {
            let e = match reader.read_event().expect("well-formed XML") {
                Event::Start(e) | Event::Empty(e) => e,
                Event::Eof => break,
                _ => continue,
            };
            let element = String::from_utf8(e.name().as_ref().to_vec()).expect("utf-8");
            for a in e.attributes() {
                let a = a.expect("attribute");
                out.push((
                    element.clone(),
                    String::from_utf8(a.key.as_ref().to_vec()).expect("utf-8"),
                    a.unescape_value().expect("unescapes").into_owned(),
                ));
            }
        }
        out
    }

    fn has(attrs: &[(String, String, String)], element: &str, key: &str, value: &str) -> bool {
        attrs
            .iter()
            .any(|(e, k, v)| e == element && k == key && v == value)
    }

    #[test]
    fn hostile_names_and_values_are_escaped_and_read_back_exactly() {
        let mut md = md2::parse(&hand_object_plant_model::model_description_xml_fmi2())
            .expect("the plant's FMI 2.0 XML parses");
        let out = md
            .model_variables
            .variables
            .iter_mut()
            .find(|v| v.causality() == md2::Causality::Output)
            .expect("an output");
        out.name = format!("{HOSTILE}.out");
        let component = Component {
            name: HOSTILE,
            file: "x&y'.fmu",
            md: &md,
            bound: Vec::new(),
        };
        let conns = vec![(
            HOSTILE.to_string(),
            format!("{HOSTILE}.out"),
            "plant".to_string(),
            HOSTILE.to_string(),
        )];
        let xml = ssd(&[component], &conns, &[HOSTILE]).expect("writes");
        assert!(!xml.contains(HOSTILE), "unescaped in the SSD");
        let a = attributes(&xml);
        for (element, key, value) in [
            ("ssd:Component", "name", HOSTILE.to_string()),
            ("ssd:Component", "source", "resources/x&y'.fmu".to_string()),
            ("ssd:Connector", "name", format!("{HOSTILE}.out")),
            (
                "ssd:ParameterBinding",
                "source",
                format!("resources/{HOSTILE}_{HOSTILE}.ssv"),
            ),
            ("ssd:Connection", "startElement", HOSTILE.to_string()),
            ("ssd:Connection", "startConnector", format!("{HOSTILE}.out")),
            ("ssd:Connection", "endConnector", HOSTILE.to_string()),
        ] {
            assert!(
                has(&a, element, key, &value),
                "{element} {key}={value:?} in {a:?}"
            );
        }

        let params = [
            (HOSTILE.to_string(), Value::String(HOSTILE.to_string())),
            ("x".to_string(), Value::Real(0.1)),
            ("b".to_string(), Value::Boolean(true)),
        ];
        let xml = ssv(HOSTILE, &params).expect("writes");
        assert!(!xml.contains(HOSTILE), "unescaped in the SSV");
        let a = attributes(&xml);
        assert!(has(&a, "ssv:ParameterSet", "name", HOSTILE), "{a:?}");
        assert!(has(&a, "ssv:Parameter", "name", HOSTILE), "{a:?}");
        assert!(has(&a, "ssv:String", "value", HOSTILE), "{a:?}");
        assert!(has(&a, "ssv:Real", "value", "0.1"), "{a:?}");
        assert!(has(&a, "ssv:Boolean", "value", "true"), "{a:?}");
    }

    /// The layout of a parameter set: the declaration, one element a line, two
    /// spaces a level, a parameter and its value on one line.
    #[test]
    fn parameter_set_layout() {
        let xml = ssv(
            "paper",
            &[
                ("epsilon".to_string(), Value::Real(1.5)),
                (
                    "scenario".to_string(),
                    Value::String("paper-sim".to_string()),
                ),
            ],
        )
        .expect("writes");
        assert_eq!(
            xml,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <ssv:ParameterSet xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"paper\">\n\
             \x20 <ssv:Parameters>\n\
             \x20   <ssv:Parameter name=\"epsilon\"><ssv:Real value=\"1.5\"/></ssv:Parameter>\n\
             \x20   <ssv:Parameter name=\"scenario\"><ssv:String value=\"paper-sim\"/></ssv:Parameter>\n\
             \x20 </ssv:Parameters>\n\
             </ssv:ParameterSet>\n"
        );
    }
}
