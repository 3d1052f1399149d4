//! `documentation/index.html` from the variable table: one row per variable with
//! the XML literals (causality, variability), clock names, size, unit, start
//! values and description, then every enumeration type with its items, and the
//! FMI 2.0 names and value references of the scalar view.

use crate::core::table::{ModelInfo, Start, VarType};
use model_description as md;

/// Escapes text and attribute values for the page (`& < > " '`), with
/// quick-xml's escaper: an `&amp;` already in the text is escaped again (the
/// page shows the text as written), control characters pass unchanged (the
/// table's names and descriptions are validated where they are declared).
pub fn escape(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

use escape as esc;

fn causality(c: md::Causality) -> &'static str {
    match c {
        md::Causality::Parameter => "parameter",
        md::Causality::CalculatedParameter => "calculatedParameter",
        md::Causality::StructuralParameter => "structuralParameter",
        md::Causality::Input => "input",
        md::Causality::Output => "output",
        md::Causality::Local => "local",
        md::Causality::Independent => "independent",
    }
}

fn variability(v: md::Variability) -> &'static str {
    match v {
        md::Variability::Constant => "constant",
        md::Variability::Fixed => "fixed",
        md::Variability::Tunable => "tunable",
        md::Variability::Discrete => "discrete",
        md::Variability::Continuous => "continuous",
    }
}

fn join<T>(xs: &[T], f: impl Fn(&T) -> String) -> String {
    xs.iter().map(f).collect::<Vec<_>>().join(" ")
}

fn start_text(info: &ModelInfo, ty: &VarType, s: &Start) -> String {
    let items = |t: &str, v: i64| -> String {
        info.description
            .type_definitions
            .iter()
            .find_map(|d| match d {
                md::TypeDefinition::EnumerationType(e) if e.name == t => e
                    .items
                    .iter()
                    .find(|i| i.value == v)
                    .map(|i| format!("{v} ({})", i.name)),
                _ => None,
            })
            .unwrap_or_else(|| v.to_string())
    };
    match (s, ty) {
        (Start::Float64(v), _) => join(v, |x| md::format_f64(*x)),
        (Start::Int32(v), _) => join(v, ToString::to_string),
        (Start::Int64(v), VarType::Enumeration(t)) => join(v, |x| items(t, *x)),
        (Start::Int64(v), _) => join(v, ToString::to_string),
        (Start::UInt64(v), _) => join(v, ToString::to_string),
        (Start::Boolean(v), _) => join(v, ToString::to_string),
        (Start::String(v), _) => join(v, |x| format!("\"{x}\"")),
        (Start::Binary(v), _) => join(v, |x| md::to_hex(x)),
    }
}

/// The documentation page of an FMU from its table.
pub fn html(info: &ModelInfo) -> String {
    let d = &info.description;
    let mut h = String::new();
    h.push_str("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>");
    h.push_str(&esc(&d.model_name));
    h.push_str("</title></head><body>\n<h1>");
    h.push_str(&esc(&d.model_name));
    h.push_str("</h1>\n");
    if let Some(desc) = &d.description {
        h.push_str(&format!("<p>{}</p>\n", esc(desc)));
    }
    if let Some(v) = &d.version {
        h.push_str(&format!(
            "<p>Version {}. Licence: see <code>documentation/licenses/</code>.</p>\n",
            esc(v)
        ));
    }
    h.push_str("<h2>Variables</h2>\n<p>FMI 2.0 build: each array element is a scalar <code>name[i]</code> (1-based) with value reference 1000 &times; VR + i &minus; 1.</p>\n");
    h.push_str("<table border=\"1\"><tr><th>name</th><th>VR</th><th>type</th><th>causality</th><th>variability</th><th>clocks</th><th>size</th><th>unit</th><th>start</th><th>description</th></tr>\n");
    for v in &info.variables {
        let clocks = join(&v.clocks, |c| {
            info.variable(*c)
                .map_or(c.to_string(), |cv| cv.name.clone())
        });
        let size = if v.dimensions.is_empty() {
            "1".to_string()
        } else {
            v.dimensions
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(" &times; ")
        };
        let unit = match (&v.unit, &v.element_units) {
            (Some(u), _) => esc(u),
            (None, Some(eu)) => esc(&eu.join(", ")),
            _ => String::new(),
        };
        let ty = match &v.ty {
            VarType::Enumeration(t) => format!("Enumeration {}", esc(t)),
            other => other.name().to_string(),
        };
        let start = v
            .start
            .as_ref()
            .map(|s| esc(&start_text(info, &v.ty, s)))
            .unwrap_or_default();
        h.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{ty}</td><td>{}</td><td>{}</td><td>{}</td><td>{size}</td><td>{unit}</td><td>{start}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.value_reference,
            causality(v.causality),
            variability(v.variability),
            esc(&clocks),
            esc(v.description.as_deref().unwrap_or("")),
        ));
    }
    h.push_str("</table>\n");
    for t in &d.type_definitions {
        if let md::TypeDefinition::EnumerationType(e) = t {
            h.push_str(&format!(
                "<h3>Enumeration <code>{}</code></h3>\n",
                esc(&e.name)
            ));
            if let Some(desc) = &e.description {
                h.push_str(&format!("<p>{}</p>\n", esc(desc)));
            }
            h.push_str(
                "<table border=\"1\"><tr><th>value</th><th>item</th><th>description</th></tr>\n",
            );
            for i in &e.items {
                h.push_str(&format!(
                    "<tr><td>{}</td><td><code>{}</code></td><td>{}</td></tr>\n",
                    i.value,
                    esc(&i.name),
                    esc(i.description.as_deref().unwrap_or(""))
                ));
            }
            h.push_str("</table>\n");
        }
    }
    h.push_str("</body></html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::escape;

    #[test]
    fn hostile_strings_are_escaped() {
        assert_eq!(
            escape("<script>alert('x')</script>"),
            "&lt;script&gt;alert(&apos;x&apos;)&lt;/script&gt;"
        );
        assert_eq!(escape("\" onmouseover=\"x"), "&quot; onmouseover=&quot;x");
        // an entity in the text is shown as written, not interpreted
        assert_eq!(escape("a &amp; b & c"), "a &amp;amp; b &amp; c");
        // control characters pass unchanged and never form markup
        let ctl = "a\u{1}b\u{7f}\tc\n";
        assert_eq!(escape(ctl), ctl);
        for hostile in ["<img src=x onerror=y>", "'\"<>&", "\u{0}<\u{1b}>"] {
            let e = escape(hostile);
            assert!(!e.contains(['<', '>', '"', '\'']), "{hostile:?} -> {e:?}");
            assert_eq!(
                e.matches('&').count(),
                e.matches("&lt;").count()
                    + e.matches("&gt;").count()
                    + e.matches("&amp;").count()
                    + e.matches("&quot;").count()
                    + e.matches("&apos;").count(),
                "every & starts an entity: {e:?}"
            );
        }
    }
}
