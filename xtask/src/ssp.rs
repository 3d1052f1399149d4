//! The SSP 1.0 packages `BlindGraspPaper.ssp`, `BlindGraspPaper-paper.ssp` and
//! `BlindGraspPaper-margin.ssp`: the FMI 2.0 controller and plant as the
//! components `controller` and `plant` of one system, their connections, and
//! the parameter sets.
//!
//! Contents of each (a reproducible zip like the FMUs):
//! - `SystemStructure.ssd`: the system `BlindGraspPaper`, components `controller`
//!   (`resources/BlindGraspController.fmu`) and `plant`
//!   (`resources/HandObjectPlant.fmu`), one connector per FMI 2.0 input and
//!   output scalar (and per bound parameter), the connections plant → controller
//!   (`q[i]`, `n_g[i]`, `p_fc[i]`, `contact_valid[i]`) and controller → plant
//!   (`tau[i]`), derived from the model descriptions (an input of one component
//!   is connected to the output of the other with the same name), and the
//!   default experiment 0–15 s;
//! - `resources/{controller,plant}_<set>.ssv`: the parameter sets, one file per
//!   component and set, bound to the component by `<ssd:ParameterBinding>`.
//!
//! The sets ([`SETS`]): `paper` (the default) is Table I as the paper job runs
//! it: every Real, Integer and Boolean parameter of the controller at its start
//! value (the FMU's defaults are Table I) but `joint_limit_tolerance = -1` (the
//! paper's model has no joint limits), the plant on `paper-sim` with bonded
//! contacts (`friction_enforced = false`, the paper's method). `margin` is the
//! same with the margin-study friction margin ε = [`MARGIN_EPSILON`]. The
//! controller's enumerations are set through their FMI 2.0 Integer forms
//! (`law_code = 2` proposed, `friction_cone_code = 0` pyramid, `cost_code = 0`
//! torque; the same parameters as `law`, `friction_cone`, `cost`, see
//! `fmi_layer::fmi2::Scalar2::integer_form`), since libcosim ignores FMI 2.0
//! Enumerations; the Enumeration scalars are not in the sets.
//!
//! Which set an engine applies, by package ([`packages`]):
//!
//! | package | bindings of each component | selects by name (Ecos) | takes the first (libcosim) | applies all in order |
//! |---|---|---|---|---|
//! | `BlindGraspPaper.ssp` | `paper`, `margin` | the named set | `paper` | ends on `margin`: use a one-set package |
//! | `BlindGraspPaper-paper.ssp` | `paper` | `paper` | `paper` | `paper` |
//! | `BlindGraspPaper-margin.ssp` | `margin` | `margin` | `margin` | `margin` |
//!
//! A one-set package is the same system with only that set's two `.ssv` files
//! and bindings (the `.ssv` files byte-identical to the full package's), so an
//! engine without set selection is given the set the user wants by file.
//! Ecos selects by name (`EcosSimulation.init(parameter_set="margin")` on
//! `BlindGraspPaper.ssp`).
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
    Integer(i32),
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

/// The controller's set: Real, Integer and Boolean parameters at their start
/// values, with overrides.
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
            // the Integer forms of the enumerations (`law_code`, ...): the
            // enumerations themselves are not set (libcosim ignores FMI 2.0
            // Enumerations), their Integer forms are the same parameters
            md2::ScalarKind::Integer(i) => match i.start {
                Some(s) => Value::Integer(s),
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
            Value::Integer(i) => ("ssv:Integer", i.to_string()),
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

/// One parameter set: its name and the controller's friction margin ε (`None`:
/// the FMU's start value, Table I).
type Set = (&'static str, Option<f64>);

/// The parameter sets, the default first: an engine that applies the first
/// binding of a component (libcosim) gets `paper`.
pub const SETS: [Set; 2] = [("paper", None), ("margin", Some(MARGIN_EPSILON))];

/// File name of the package holding only the parameter set `set`:
/// `BlindGraspPaper-margin.ssp`.
pub fn single_set_name(set: &str) -> String {
    format!("{}-{set}.ssp", SSP_NAME.trim_end_matches(".ssp"))
}

/// The packages written by [`write`]: (file name, its sets in binding order).
/// [`SSP_NAME`] holds every set, the default `paper` first; one package per set
/// holds only that set, for an engine that cannot select a set by name.
pub fn packages() -> Vec<(String, Vec<Set>)> {
    let mut out = vec![(SSP_NAME.to_string(), SETS.to_vec())];
    for set in SETS {
        out.push((single_set_name(set.0), vec![set]));
    }
    out
}

/// The archive's entries from the two FMI 2.0 FMUs' bytes with the parameter
/// sets `sets`, bound in that order.
fn entries_with_sets(controller_fmu: &[u8], plant_fmu: &[u8], sets: &[Set]) -> Result<Entries> {
    if sets.is_empty() {
        return Err("an SSP package without a parameter set".into());
    }
    let cmd = model_description_of(controller_fmu)?;
    let pmd = model_description_of(plant_fmu)?;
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
    for &(set, eps) in sets {
        e.add(
            format!("resources/controller_{set}.ssv"),
            ssv(set, &controller_set(&cmd, eps))?,
        )?;
        e.add(format!("resources/plant_{set}.ssv"), ssv(set, &pset)?)?;
    }
    Ok(e)
}

/// Writes the packages of [`packages`] into `out_dir` from the FMI 2.0 FMUs in
/// `fmi2_dir`: `BlindGraspPaper.ssp` (every set, `paper` first; its path is
/// returned) and `BlindGraspPaper-<set>.ssp` for each set.
pub fn write(out_dir: &Path, fmi2_dir: &Path) -> Result<PathBuf> {
    let read = |n: &str| -> Result<Vec<u8>> {
        let p = fmi2_dir.join(n);
        fs::read(&p).map_err(|e| format!("{}: {e}", p.display()).into())
    };
    let controller = read("BlindGraspController.fmu")?;
    let plant = read("HandObjectPlant.fmu")?;
    let mut main = None;
    for (name, sets) in packages() {
        let bytes = write_zip(&entries_with_sets(&controller, &plant, &sets)?)?;
        let path = out_dir.join(&name);
        let tmp = path.with_extension("ssp.tmp");
        fs::write(&tmp, &bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
        fs::rename(&tmp, &path).map_err(|e| format!("{}: {e}", path.display()))?;
        if name == SSP_NAME {
            main = Some(path);
        }
    }
    main.ok_or_else(|| format!("{SSP_NAME} is not among the packages").into())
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

    /// The entries of the package of every set.
    fn entries(controller_fmu: &[u8], plant_fmu: &[u8]) -> Result<Entries> {
        entries_with_sets(controller_fmu, plant_fmu, &SETS)
    }

    /// An FMU zip holding only `modelDescription.xml` (what
    /// [`entries_with_sets`] reads).
    fn fmu_with(xml: String) -> Vec<u8> {
        let mut e = Entries::new();
        e.add("modelDescription.xml", xml).expect("entry");
        write_zip(&e).expect("zips")
    }

    fn pair() -> (Vec<u8>, Vec<u8>) {
        (
            fmu_with(blind_grasp_controller_model::model_description_xml_fmi2()),
            fmu_with(hand_object_plant_model::model_description_xml_fmi2()),
        )
    }

    /// (archive path, text) of every entry of a package, the FMUs left out.
    fn texts(e: &Entries) -> Vec<(String, String)> {
        let bytes = write_zip(e).expect("zips");
        let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).expect("a zip");
        let mut out = Vec::new();
        for i in 0..z.len() {
            let mut f = z.by_index(i).expect("entry");
            let name = f.name().to_string();
            if f.is_dir() || name.ends_with(".fmu") {
                continue;
            }
            let mut t = String::new();
            std::io::Read::read_to_string(&mut f, &mut t).expect("utf-8");
            out.push((name, t));
        }
        out
    }

    fn text<'a>(t: &'a [(String, String)], name: &str) -> &'a str {
        t.iter()
            .find(|(n, _)| n == name)
            .map(|(_, x)| x.as_str())
            .unwrap_or_else(|| {
                panic!(
                    "{name} not in {:?}",
                    t.iter().map(|(n, _)| n).collect::<Vec<_>>()
                )
            })
    }

    /// The `source` of every `<ssd:ParameterBinding>` in document order.
    fn bindings(ssd: &str) -> Vec<String> {
        attributes(ssd)
            .into_iter()
            .filter(|(e, k, _)| e == "ssd:ParameterBinding" && k == "source")
            .map(|(_, _, v)| v)
            .collect()
    }

    /// The (name, type element, value) of every parameter of a set.
    fn set_values(ssv: &str) -> Vec<(String, String, String)> {
        let a = attributes(ssv);
        let mut out = Vec::new();
        for w in a.windows(2) {
            if w[0].0 == "ssv:Parameter" && w[0].1 == "name" && w[1].1 == "value" {
                out.push((w[0].2.clone(), w[1].0.clone(), w[1].2.clone()));
            }
        }
        out
    }

    fn value_of(ssv: &str, name: &str) -> (String, String) {
        set_values(ssv)
            .into_iter()
            .find(|(n, _, _)| n == name)
            .map(|(_, t, v)| (t, v))
            .unwrap_or_else(|| panic!("{name} not in the set"))
    }

    #[test]
    fn the_default_package_binds_every_set_with_paper_first() {
        let (c, p) = pair();
        let t = texts(&entries(&c, &p).expect("entries"));
        assert_eq!(
            bindings(text(&t, "SystemStructure.ssd")),
            [
                "resources/controller_paper.ssv",
                "resources/controller_margin.ssv",
                "resources/plant_paper.ssv",
                "resources/plant_margin.ssv",
            ]
        );
        let paper = text(&t, "resources/controller_paper.ssv");
        let margin = text(&t, "resources/controller_margin.ssv");
        let start = md2::parse(&blind_grasp_controller_model::model_description_xml_fmi2())
            .expect("parses")
            .model_variables
            .variables
            .into_iter()
            .find_map(|v| match (v.name.as_str(), v.kind) {
                ("epsilon", md2::ScalarKind::Real(r)) => r.start.map(|s| s.0),
                _ => None,
            })
            .expect("epsilon has a start value");
        assert_ne!(start, MARGIN_EPSILON);
        assert_eq!(
            value_of(paper, "epsilon"),
            ("ssv:Real".to_string(), format_f64(start))
        );
        assert_eq!(
            value_of(margin, "epsilon"),
            ("ssv:Real".to_string(), format_f64(MARGIN_EPSILON))
        );
        for set in [paper, margin] {
            assert_eq!(value_of(set, "joint_limit_tolerance").1, "-1");
        }
    }

    #[test]
    fn one_package_per_set_holds_only_that_set() {
        let names: Vec<(String, Vec<&str>)> = packages()
            .into_iter()
            .map(|(n, s)| (n, s.iter().map(|(x, _)| *x).collect()))
            .collect();
        assert_eq!(
            names,
            [
                ("BlindGraspPaper.ssp".to_string(), vec!["paper", "margin"]),
                ("BlindGraspPaper-paper.ssp".to_string(), vec!["paper"]),
                ("BlindGraspPaper-margin.ssp".to_string(), vec!["margin"]),
            ]
        );
        let (c, p) = pair();
        for (set, other, epsilon) in [
            ("paper", "margin", None),
            ("margin", "paper", Some(MARGIN_EPSILON)),
        ] {
            let (_, sets) = packages()
                .into_iter()
                .find(|(n, _)| *n == single_set_name(set))
                .expect("a package of the set");
            let t = texts(&entries_with_sets(&c, &p, &sets).expect("entries"));
            assert_eq!(
                bindings(text(&t, "SystemStructure.ssd")),
                [
                    format!("resources/controller_{set}.ssv"),
                    format!("resources/plant_{set}.ssv"),
                ]
            );
            let files: Vec<&str> = t.iter().map(|(n, _)| n.as_str()).collect();
            assert!(!files.iter().any(|n| n.contains(other)), "{set}: {files:?}");
            let cset = text(&t, &format!("resources/controller_{set}.ssv"));
            assert!(has(&attributes(cset), "ssv:ParameterSet", "name", set));
            if let Some(e) = epsilon {
                assert_eq!(value_of(cset, "epsilon").1, format_f64(e));
            }
            // the same set in the package of all sets, byte for byte
            let all = texts(&entries(&c, &p).expect("entries"));
            for f in [
                format!("resources/controller_{set}.ssv"),
                format!("resources/plant_{set}.ssv"),
            ] {
                assert_eq!(text(&t, &f), text(&all, &f), "{f}");
            }
        }
        assert!(entries_with_sets(&c, &p, &[]).is_err());
    }

    /// The controller's enumerations are set through their FMI 2.0 Integer forms
    /// (`law_code` ...), which are parameter connectors of type Integer; the
    /// Enumeration scalars themselves are neither set nor connectors.
    #[test]
    fn the_sets_set_the_integer_forms_of_the_enumerations() {
        let (c, p) = pair();
        let t = texts(&entries(&c, &p).expect("entries"));
        let ssd = text(&t, "SystemStructure.ssd");
        let a = attributes(ssd);
        for set in ["paper", "margin"] {
            let cset = text(&t, &format!("resources/controller_{set}.ssv"));
            // start values: law proposed (2), pyramid (0), torque (0)
            for (name, value) in [
                ("law_code", "2"),
                ("friction_cone_code", "0"),
                ("cost_code", "0"),
            ] {
                assert_eq!(
                    value_of(cset, name),
                    ("ssv:Integer".to_string(), value.to_string()),
                    "{set} {name}"
                );
                assert!(has(&a, "ssd:Connector", "name", name), "{name}");
            }
            for name in ["law", "friction_cone", "cost"] {
                assert!(
                    !set_values(cset).iter().any(|(n, _, _)| n == name),
                    "{name}"
                );
                assert!(!has(&a, "ssd:Connector", "name", name), "{name}");
            }
        }
        // the connector of law_code is a parameter of type Integer
        let i = ssd.find("name=\"law_code\"").expect("law_code connector");
        let line = ssd[i..].lines().next().expect("a line");
        assert!(
            line.contains("kind=\"parameter\"") && line.contains("<ssc:Integer/>"),
            "{line}"
        );
    }
}
