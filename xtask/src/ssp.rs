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

use std::fs;
use std::path::{Path, PathBuf};

use model_description::fmi2 as md2;
use model_description::format_f64;

use crate::Result;
use crate::fmuzip::{Entries, write_zip};

/// The friction margin ε of the `margin` set: the margin study of the paper job
/// (`grasp-runner paper`, its `--margin-study` default).
pub const MARGIN_EPSILON: f64 = 1.5;

/// File name of the package in `<target dir>/fmu/`.
pub const SSP_NAME: &str = "BlindGraspPaper.ssp";

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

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

fn ssv(set: &str, params: &[(String, Value)]) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssv:ParameterSet xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{}\">\n  <ssv:Parameters>\n",
        esc(set)
    ));
    for (name, v) in params {
        let inner = match v {
            Value::Real(x) => format!("<ssv:Real value=\"{}\"/>", format_f64(*x)),
            Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
            Value::String(t) => format!("<ssv:String value=\"{}\"/>", esc(t)),
        };
        s.push_str(&format!(
            "    <ssv:Parameter name=\"{}\">{inner}</ssv:Parameter>\n",
            esc(name)
        ));
    }
    s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    s
}

struct Component<'a> {
    name: &'static str,
    file: &'static str,
    md: &'a md2::ModelDescription,
    /// Parameter names bound by the sets (they get connectors of kind parameter).
    bound: Vec<String>,
}

fn connectors(c: &Component<'_>) -> String {
    let mut s = String::new();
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
        s.push_str(&format!(
            "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{t}/></ssd:Connector>\n",
            esc(&v.name)
        ));
    }
    s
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
) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str("<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"BlindGraspPaper\" generationTool=\"xtask (blind-grasp workspace)\">\n");
    s.push_str("  <ssd:System name=\"BlindGraspPaper\" description=\"Tactile blind-grasping controller (FMI 2.0, sampled internally at T_s) and the hand-object plant, the paper's scenario\">\n    <ssd:Elements>\n");
    for c in components {
        s.push_str(&format!(
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}\">\n        <ssd:Connectors>\n",
            c.name, c.file
        ));
        s.push_str(&connectors(c));
        s.push_str("        </ssd:Connectors>\n        <ssd:ParameterBindings>\n");
        for set in sets {
            s.push_str(&format!(
                "          <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"resources/{}_{set}.ssv\"/>\n",
                c.name
            ));
        }
        s.push_str("        </ssd:ParameterBindings>\n      </ssd:Component>\n");
    }
    s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (a, ac, b, bc) in conns {
        s.push_str(&format!(
            "      <ssd:Connection startElement=\"{a}\" startConnector=\"{}\" endElement=\"{b}\" endConnector=\"{}\"/>\n",
            esc(ac),
            esc(bc)
        ));
    }
    s.push_str("    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"15\"/>\n</ssd:SystemStructureDescription>\n");
    s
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
        ssd(&[controller, plant], &conns, &names),
    )?;
    e.add("resources/BlindGraspController.fmu", controller_fmu)?;
    e.add("resources/HandObjectPlant.fmu", plant_fmu)?;
    for (set, eps) in sets {
        e.add(
            format!("resources/controller_{set}.ssv"),
            ssv(set, &controller_set(&cmd, eps)),
        )?;
        e.add(format!("resources/plant_{set}.ssv"), ssv(set, &pset))?;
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
