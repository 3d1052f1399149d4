//! A summary of a modelDescription.xml, used to check it against the crate's
//! `MODEL_IDENTIFIER` and to generate `documentation/index.html` for FMUs
//! whose crate has no `documentation_html()`.

use std::fmt::Write as _;

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use crate::Result;

/// Attributes of an element, in document order.
pub type Attrs = Vec<(String, String)>;

#[derive(Debug, Default, Clone)]
pub struct Summary {
    /// `<fmiModelDescription ...>`.
    pub root: Attrs,
    /// `<CoSimulation ...>` (empty if the FMU is not Co-Simulation).
    pub co_simulation: Attrs,
    pub default_experiment: Attrs,
    /// Element name (`Float64`, `Clock`, ...) and attributes of each variable,
    /// with `Dimension` children folded into a `dimensions` attribute.
    pub variables: Vec<(String, Attrs)>,
}

fn get<'a>(attrs: &'a Attrs, key: &str) -> Option<&'a str> {
    attrs
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
}

impl Summary {
    pub fn parse(xml: &str) -> Result<Self> {
        let mut reader = Reader::from_str(xml);
        let mut summary = Summary::default();
        let mut stack: Vec<String> = Vec::new();
        loop {
            let (element, is_empty) = match reader.read_event()? {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(_) => {
                    stack.pop();
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = String::from_utf8_lossy(element.local_name().as_ref()).into_owned();
            let attrs = attributes(&element)?;
            let parent = stack.last().map(String::as_str);
            match (stack.len(), parent, name.as_str()) {
                (0, _, "fmiModelDescription") => summary.root = attrs,
                (0, _, other) => {
                    return Err(
                        format!("root element is <{other}>, not <fmiModelDescription>").into(),
                    );
                }
                (1, _, "CoSimulation") => summary.co_simulation = attrs,
                (1, _, "DefaultExperiment") => summary.default_experiment = attrs,
                (2, Some("ModelVariables"), _) => summary.variables.push((name.clone(), attrs)),
                (3, _, "Dimension") if stack.get(1).is_some_and(|s| s == "ModelVariables") => {
                    if let Some((_, vattrs)) = summary.variables.last_mut() {
                        let dim = get(&attrs, "start").map_or_else(
                            || format!("vr {}", get(&attrs, "valueReference").unwrap_or("?")),
                            str::to_string,
                        );
                        match vattrs.iter_mut().find(|(k, _)| k == "dimensions") {
                            Some((_, v)) => {
                                v.push('×');
                                v.push_str(&dim);
                            }
                            None => vattrs.push(("dimensions".into(), dim)),
                        }
                    }
                }
                _ => {}
            }
            if !is_empty {
                stack.push(name);
            }
        }
        if summary.root.is_empty() {
            return Err("no <fmiModelDescription> element".into());
        }
        Ok(summary)
    }

    pub fn model_name(&self) -> Option<&str> {
        get(&self.root, "modelName")
    }

    /// `fmiVersion` of the root element.
    pub fn fmi_version(&self) -> Option<&str> {
        get(&self.root, "fmiVersion")
    }

    /// `modelIdentifier` of the `<CoSimulation>` element.
    pub fn co_simulation_identifier(&self) -> Option<&str> {
        get(&self.co_simulation, "modelIdentifier")
    }

    /// A self-contained HTML page describing the FMU.
    /// `binaries`: the archive's binary files (`binaries/<platform>/<id>.<ext>`).
    pub fn to_html(&self, model_identifier: &str, binaries: &[&str]) -> String {
        let title = self.model_name().unwrap_or(model_identifier);
        let mut h = String::new();
        let _ = write!(
            h,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <title>{t}</title>\n<style>body{{font-family:sans-serif;margin:2em}}\
             table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px;\
             text-align:left;vertical-align:top}}</style>\n</head>\n<body>\n<h1>{t}</h1>\n",
            t = esc(title)
        );
        if let Some(d) = get(&self.root, "description") {
            let _ = writeln!(h, "<p>{}</p>", esc(d));
        }
        let _ = writeln!(
            h,
            "<p>FMI {} Co-Simulation FMU <code>{}</code>; binaries: {}.</p>",
            esc(self.fmi_version().unwrap_or("3.0")),
            esc(model_identifier),
            binaries
                .iter()
                .map(|b| format!("<code>{}</code>", esc(b)))
                .collect::<Vec<_>>()
                .join(", ")
        );
        section(&mut h, "Model", &self.root);
        section(&mut h, "Co-Simulation capabilities", &self.co_simulation);
        section(&mut h, "Default experiment", &self.default_experiment);
        let cols = [
            "name",
            "valueReference",
            "causality",
            "variability",
            "initial",
            "unit",
            "dimensions",
            "clocks",
            "start",
            "description",
        ];
        let _ = writeln!(h, "<h2>Variables</h2>\n<table>\n<tr><th>type</th>");
        for c in cols {
            let _ = write!(h, "<th>{c}</th>");
        }
        h.push_str("</tr>\n");
        for (ty, attrs) in &self.variables {
            let _ = write!(h, "<tr><td>{}</td>", esc(ty));
            for c in cols {
                let _ = write!(h, "<td>{}</td>", esc(get(attrs, c).unwrap_or("")));
            }
            h.push_str("</tr>\n");
        }
        h.push_str("</table>\n<p>Generated by <code>cargo xtask fmu</code> from modelDescription.xml.</p>\n</body>\n</html>\n");
        h
    }
}

fn section(h: &mut String, title: &str, attrs: &Attrs) {
    if attrs.is_empty() {
        return;
    }
    let _ = writeln!(h, "<h2>{}</h2>\n<table>", esc(title));
    for (k, v) in attrs {
        if k.starts_with("xmlns") {
            continue;
        }
        let _ = writeln!(h, "<tr><th>{}</th><td>{}</td></tr>", esc(k), esc(v));
    }
    h.push_str("</table>\n");
}

fn attributes(e: &BytesStart<'_>) -> Result<Attrs> {
    let mut out = Vec::new();
    for a in e.attributes() {
        let a = a?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a.unescape_value()?.into_owned();
        out.push((key, value));
    }
    Ok(out)
}

/// HTML-escapes text and attribute values (the layer's one implementation).
pub use fmi_layer::docs::escape as esc;

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Gain &amp; co" instantiationToken="{x}" description="a &lt;test&gt;">
  <CoSimulation modelIdentifier="Gain" hasEventMode="true"/>
  <DefaultExperiment startTime="0" stopTime="1"/>
  <ModelVariables>
    <Clock name="c" valueReference="1001" causality="input" intervalVariability="triggered"/>
    <Float64 name="u" valueReference="2001" causality="input" variability="discrete" clocks="1001" start="0 0">
      <Dimension start="2"/>
    </Float64>
    <String name="s" valueReference="4001" causality="parameter" variability="fixed"><Start value="hi"/></String>
  </ModelVariables>
  <ModelStructure><Output valueReference="3001"/></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_the_parts_it_needs() {
        let s = Summary::parse(XML).expect("parse");
        assert_eq!(s.model_name(), Some("Gain & co"));
        assert_eq!(s.co_simulation_identifier(), Some("Gain"));
        assert_eq!(s.variables.len(), 3);
        assert_eq!(s.variables[1].0, "Float64");
        assert_eq!(get(&s.variables[1].1, "dimensions"), Some("2"));
        assert_eq!(get(&s.variables[1].1, "clocks"), Some("1001"));
    }

    #[test]
    fn html_is_escaped_and_lists_variables() {
        let html = Summary::parse(XML).expect("parse").to_html(
            "Gain",
            &[
                "binaries/x86_64-linux/Gain.so",
                "binaries/x86_64-windows/Gain.dll",
            ],
        );
        assert!(html.contains("<title>Gain &amp; co</title>"));
        assert!(html.contains("a &lt;test&gt;"));
        assert!(html.contains("<td>Clock</td><td>c</td><td>1001</td>"));
        assert!(html.contains("<code>binaries/x86_64-linux/Gain.so</code>"));
        assert!(html.contains("<code>binaries/x86_64-windows/Gain.dll</code>"));
    }

    #[test]
    fn rejects_other_documents() {
        assert!(Summary::parse("<foo/>").is_err());
        assert!(Summary::parse("").is_err());
        assert!(Summary::parse("<fmiModelDescription><a></b></fmiModelDescription>").is_err());
    }
}
