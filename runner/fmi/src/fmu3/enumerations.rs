//! [`scan_enumerations`]: `fmi-schema` 0.8.0 has no `<Enumeration>` variable type
//! and skips those elements; a small scan of the same `modelDescription.xml`
//! recovers them (accessed as Int64, as the standard says), and
//! [`enumeration_items`] the items of their declared type, so that a user may set
//! one by an item's name.

use super::{VarCausality, VarInfo, VarType};

/// The `<Enumeration>` variables of a modelDescription.xml (a minimal scan:
/// name, valueReference, causality, variability, `<Dimension start=..>`).
pub fn scan_enumerations(xml: &str) -> Vec<VarInfo> {
    let mut out = Vec::new();
    let Some(mv_start) = xml.find("<ModelVariables") else {
        return out;
    };
    let body = &xml[mv_start..];
    let body = &body[..body.find("</ModelVariables>").unwrap_or(body.len())];
    for (tag, after) in elements(body, "Enumeration") {
        let self_closing = tag.ends_with('/');
        let (name, vr) = match (
            attr(tag, "name"),
            attr(tag, "valueReference").and_then(|s| s.parse().ok()),
        ) {
            (Some(n), Some(vr)) => (n, vr),
            _ => continue,
        };
        let causality = match attr(tag, "causality").as_deref() {
            Some("parameter") => VarCausality::Parameter,
            Some("calculatedParameter") => VarCausality::CalculatedParameter,
            Some("structuralParameter") => VarCausality::StructuralParameter,
            Some("input") => VarCausality::Input,
            Some("output") => VarCausality::Output,
            Some("independent") => VarCausality::Independent,
            _ => VarCausality::Local,
        };
        let variability = attr(tag, "variability");
        let is_parameter_like = matches!(
            variability.as_deref(),
            Some("constant" | "fixed" | "tunable")
        );
        let clocks = attr(tag, "clocks")
            .map(|s| {
                s.split_whitespace()
                    .filter_map(|x| x.parse().ok())
                    .collect()
            })
            .unwrap_or_default();
        let mut size = 1usize;
        let mut is_array = false;
        if !self_closing {
            let mut inner = &after[..after.find("</Enumeration>").unwrap_or(after.len())];
            while let Some(j) = inner.find("<Dimension") {
                inner = &inner[j + "<Dimension".len()..];
                let dend = inner.find('>').unwrap_or(inner.len());
                if let Some(s) = attr(&inner[..dend], "start").and_then(|s| s.parse::<usize>().ok())
                {
                    size *= s;
                    is_array = true;
                }
            }
        }
        out.push(VarInfo {
            name,
            vr,
            ty: VarType::Enumeration,
            causality,
            is_parameter_like,
            size,
            is_array,
            clocks,
        });
    }
    out
}

/// The declared type's name and its items (name, value), in XML order, of the
/// `<Enumeration>` variable `var` of a modelDescription.xml; `None` if there is no
/// such variable, it declares no type, or `<TypeDefinitions>` has no
/// `<EnumerationType>` of that name.
pub fn enumeration_items(xml: &str, var: &str) -> Option<(String, Vec<(String, i64)>)> {
    let variables = &xml[xml.find("<ModelVariables")?..];
    let declared = elements(variables, "Enumeration")
        .find(|(t, _)| attr(t, "name").as_deref() == Some(var))
        .and_then(|(t, _)| attr(t, "declaredType"))?;
    let types = &xml[..xml.find("<ModelVariables").unwrap_or(xml.len())];
    let types = &types[types.find("<TypeDefinitions")?..];
    let (_, after) = elements(types, "EnumerationType")
        .find(|(t, _)| attr(t, "name").as_deref() == Some(declared.as_str()))?;
    let body = &after[..after.find("</EnumerationType>").unwrap_or(after.len())];
    let items = elements(body, "Item")
        .filter_map(|(t, _)| Some((attr(t, "name")?, attr(t, "value")?.trim().parse().ok()?)))
        .collect();
    Some((declared, items))
}

/// Every `<{element} ...>` start tag in `text` (not those of a longer element name
/// that begins the same): its attribute text (up to `>`, a closing `/` included)
/// and the text after it.
fn elements<'a>(text: &'a str, element: &str) -> impl Iterator<Item = (&'a str, &'a str)> {
    let open = format!("<{element}");
    let mut rest = text;
    std::iter::from_fn(move || {
        loop {
            let i = rest.find(&open)?;
            rest = &rest[i + open.len()..];
            if rest.starts_with(|c: char| c.is_whitespace()) {
                let end = rest.find('>').unwrap_or(rest.len());
                let tag = &rest[..end];
                rest = &rest[(end + 1).min(rest.len())..];
                return Some((tag, rest));
            }
        }
    })
}

fn attr(tag: &str, key: &str) -> Option<String> {
    let mut rest = tag;
    while let Some(i) = rest.find(key) {
        let before_ok = i == 0 || rest[..i].ends_with(|c: char| c.is_whitespace());
        let after = &rest[i + key.len()..];
        let after_trim = after.trim_start();
        if before_ok && after_trim.starts_with('=') {
            let v = after_trim[1..].trim_start();
            let q = v.chars().next()?;
            if q == '"' || q == '\'' {
                let v = &v[1..];
                let end = v.find(q)?;
                return Some(xml_unescape(&v[..end]));
            }
        }
        rest = after;
    }
    None
}

/// An attribute value's text: quick-xml's unescape (the five predefined entities and
/// character references); a value with a malformed reference is kept as written.
fn xml_unescape(s: &str) -> String {
    quick_xml::escape::unescape(s).map_or_else(|_| s.to_owned(), |c| c.into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attribute_values_are_unescaped_once() {
        let tag = r##"<Float64 name="a&lt;/script&gt;&lt;!--&quot;q&quot; &apos;s&apos; &amp;amp; &#x41;&#1;" valueReference="7""##;
        assert_eq!(
            attr(tag, "name").as_deref(),
            Some("a</script><!--\"q\" 's' &amp; A\u{1}")
        );
        assert_eq!(attr(tag, "valueReference").as_deref(), Some("7"));
        // a malformed reference is kept as written
        assert_eq!(xml_unescape("a &bogus; b"), "a &bogus; b");
    }

    #[test]
    fn an_enumerations_items_are_found_by_its_declared_type() {
        let xml = r#"<fmiModelDescription><TypeDefinitions>
            <EnumerationTypeX name="Side"><Item name="no" value="9"/></EnumerationTypeX>
            <EnumerationType name="Law"><Item name="centroid" value="0"/></EnumerationType>
            <EnumerationType name="Side" quantity="q">
              <Item name="palm" value="0" description="a &gt; b"/>
              <Item name="task_normal" value=" 1 "/>
              <ItemX name="no" value="5"/>
            </EnumerationType>
          </TypeDefinitions><ModelVariables>
            <Enumeration name="law" valueReference="1" declaredType="Law"/>
            <EnumerationX name="side" valueReference="2" declaredType="Law"/>
            <Enumeration name="side" valueReference="3" declaredType="Side" start="0"/>
            <Enumeration name="bare" valueReference="4"/>
            <Enumeration name="lost" valueReference="5" declaredType="Missing"/>
        </ModelVariables></fmiModelDescription>"#;
        let (ty, items) = enumeration_items(xml, "side").expect("side's items");
        assert_eq!(ty, "Side");
        assert_eq!(
            items,
            [("palm".to_owned(), 0), ("task_normal".to_owned(), 1)]
        );
        assert_eq!(enumeration_items(xml, "law").map(|(_, i)| i.len()), Some(1));
        assert_eq!(enumeration_items(xml, "bare"), None);
        assert_eq!(enumeration_items(xml, "lost"), None);
        assert_eq!(enumeration_items(xml, "none"), None);
    }

    #[test]
    fn scans_enumerations_the_schema_crate_skips() {
        let xml = r#"<fmiModelDescription><ModelVariables>
            <Float64 name="x" valueReference="1"/>
            <Enumeration name="law" valueReference="4001" causality="parameter" variability="fixed" declaredType="Law" start="2"/>
            <Enumeration name="modes" valueReference="7" causality="output">
              <Dimension start="3"/>
            </Enumeration>
            <EnumerationX name="no" valueReference="9"/>
        </ModelVariables></fmiModelDescription>"#;
        let e = scan_enumerations(xml);
        assert_eq!(e.len(), 2);
        assert_eq!(e[0].name, "law");
        assert_eq!(e[0].vr, 4001);
        assert_eq!(e[0].causality, VarCausality::Parameter);
        assert!(e[0].is_parameter_like);
        assert_eq!((e[0].size, e[0].is_array), (1, false));
        assert_eq!(e[1].name, "modes");
        assert_eq!((e[1].size, e[1].is_array), (3, true));
        assert_eq!(e[1].causality, VarCausality::Output);
    }
}
