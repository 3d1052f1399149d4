//! The FMU imported although `fmi-schema` 0.8.0 rejects attributes it does not
//! model ([`import_tolerant`]): the rejected attributes stripped from the XML
//! ([`strip_attribute`]) and the FMU re-zipped in memory.

use std::path::Path;

use fmi::fmi3::import::Fmi3Import;
use grasp_master::{Result, RunnerError};

use crate::import::Import;

/// The error of an FMU at `path` that the `fmi` crate could not import.
pub(super) fn load_error(path: &Path) -> impl Fn(fmi::Error) -> RunnerError + '_ {
    |source: fmi::Error| RunnerError::Load {
        path: path.to_path_buf(),
        source: Box::new(source),
    }
}

/// The error of reading or writing the FMU's zip archive at `path`.
fn zip_error(path: &Path) -> impl Fn(zip::result::ZipError) -> RunnerError + '_ {
    |e: zip::result::ZipError| RunnerError::Protocol {
        fmu: path.display().to_string(),
        what: format!("re-zipping the FMU: {e}"),
    }
}

/// `fmi::import::from_path` (through [`crate::fmu_cache`] when it is on), and if
/// fmi-schema 0.8.0 rejects an attribute it does
/// not model (its `FmiFloat64` has no `unit`, `displayUnit`, `quantity`,
/// `nominal`, `unbounded`, `relativeQuantity`, all valid FMI 3.0), the same FMU
/// re-zipped in memory with those attributes removed from the XML, one rejected
/// attribute at a time. Everything else is parsed as shipped; the removed
/// attributes are returned (and reported by
/// [`Fmu3Cs::schema_workarounds`](super::Fmu3Cs::schema_workarounds)).
pub(super) fn import_tolerant(path: &Path) -> Result<(Import, Vec<String>)> {
    match import_as_shipped(path) {
        Ok(i) => return Ok((i, Vec::new())),
        Err(e) if unknown_field(&format!("{e:?}")).is_some() => {}
        Err(e) => return Err(load_error(path)(e)),
    }
    let bytes = std::fs::read(path)?;
    let zip_err = zip_error(path);
    let mut archive = zip::ZipArchive::new(std::io::Cursor::new(&bytes)).map_err(&zip_err)?;
    let mut xml = String::new();
    {
        use std::io::Read;
        archive
            .by_name("modelDescription.xml")
            .map_err(&zip_err)?
            .read_to_string(&mut xml)?;
    }
    let (xml, removed) = strip_rejected_attributes(xml, path)?;
    let zipped = rezip(&mut archive, &xml, path)?;
    let import = fmi::import::new::<_, Fmi3Import>(std::io::Cursor::new(zipped))
        .map_err(load_error(path))?;
    Ok((import.into(), removed))
}

/// `fmi::import::from_path`, through [`crate::fmu_cache`] when it is on (a cache
/// that fails is warned about and bypassed).
fn import_as_shipped(path: &Path) -> std::result::Result<Import, fmi::Error> {
    match crate::fmu_cache::dir_from_env() {
        Some(root) => match crate::fmu_cache::import(path, &root) {
            Ok(i) => Ok(i),
            Err(crate::fmu_cache::Error::Import(e)) => Err(e),
            Err(crate::fmu_cache::Error::Cache(why)) => {
                log::warn!(
                    "FMU cache {} ({}): {why}; importing without it",
                    root.display(),
                    crate::fmu_cache::ENV
                );
                fmi::import::from_path::<Fmi3Import>(path).map(Import::from)
            }
        },
        None => fmi::import::from_path::<Fmi3Import>(path).map(Import::from),
    }
}

/// Removes what fmi-schema rejects from `xml`, one rejected attribute at a time
/// (at most 32), until it parses; returns the XML and what was removed. An error
/// that is not an unknown attribute, or one that no tag name of the struct
/// carries, is the load's error.
fn strip_rejected_attributes(mut xml: String, path: &Path) -> Result<(String, Vec<String>)> {
    use fmi::schema::traits::FmiModelDescription;
    let mut removed = Vec::new();
    for _ in 0..32 {
        let err = match fmi::fmi3::schema::Fmi3ModelDescription::deserialize(&xml) {
            Ok(_) => break,
            Err(e) => e,
        };
        let dbg = format!("{err:?}");
        let Some((name, field)) = unknown_field(&dbg) else {
            return Err(load_error(path)(fmi::Error::Schema(err)));
        };
        let tags = [
            name.clone(),
            name.trim_start_matches("Fmi3").to_owned(),
            name.trim_start_matches("Fmi").to_owned(),
            format!("fmi{}", name.trim_start_matches("Fmi3")),
        ];
        let mut n = 0;
        for tag in &tags {
            let (stripped, k) = strip_attribute(&xml, tag, &field);
            if k > 0 {
                xml = stripped;
                n = k;
                removed.push(format!("{tag}/@{field} ({k} element(s))"));
                break;
            }
        }
        if n == 0 {
            return Err(load_error(path)(fmi::Error::Schema(err)));
        }
    }
    Ok((xml, removed))
}

/// The archive re-zipped in memory: every entry as is, the XML replaced.
fn rezip<R: std::io::Read + std::io::Seek>(
    archive: &mut zip::ZipArchive<R>,
    xml: &str,
    path: &Path,
) -> Result<Vec<u8>> {
    let zip_err = zip_error(path);
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for i in 0..archive.len() {
        let f = archive.by_index_raw(i).map_err(&zip_err)?;
        if f.name() == "modelDescription.xml" {
            continue;
        }
        out.raw_copy_file(f).map_err(&zip_err)?;
    }
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    out.start_file("modelDescription.xml", opts)
        .map_err(&zip_err)?;
    {
        use std::io::Write;
        out.write_all(xml.as_bytes())?;
    }
    let cursor = out.finish().map_err(&zip_err)?;
    Ok(cursor.into_inner())
}

/// `(struct name, field)` of a hard-xml `UnknownField { name: "..", field: ".." }`
/// in an error's Debug text.
fn unknown_field(dbg: &str) -> Option<(String, String)> {
    let i = dbg.find("UnknownField")?;
    let rest = &dbg[i..];
    let q = |key: &str| -> Option<String> {
        let j = rest.find(key)? + key.len();
        let r = &rest[j..];
        let a = r.find('"')? + 1;
        let b = a + r[a..].find('"')?;
        Some(r[a..b].to_owned())
    };
    Some((q("name:")?, q("field:")?))
}

/// Remove attribute `attr` from every start tag `<tag ...>`; returns the new
/// text and how many tags changed.
pub fn strip_attribute(xml: &str, tag: &str, attr: &str) -> (String, usize) {
    let open = format!("<{tag}");
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    let mut count = 0;
    while let Some(i) = rest.find(&open) {
        let after = &rest[i + open.len()..];
        if !after.starts_with(|c: char| c.is_whitespace() || c == '/' || c == '>') {
            out.push_str(&rest[..i + open.len()]);
            rest = after;
            continue;
        }
        out.push_str(&rest[..i + open.len()]);
        let end = after.find('>').unwrap_or(after.len());
        let (head, tail) = after.split_at(end);
        let (new_head, changed) = remove_attr(head, attr);
        if changed {
            count += 1;
        }
        out.push_str(&new_head);
        rest = tail;
    }
    out.push_str(rest);
    (out, count)
}

fn remove_attr(head: &str, attr: &str) -> (String, bool) {
    let mut search = 0;
    while let Some(j) = head[search..].find(attr) {
        let start = search + j;
        let before_ok = head[..start].ends_with(|c: char| c.is_whitespace());
        let after = &head[start + attr.len()..];
        let after_t = after.trim_start();
        if before_ok && after_t.starts_with('=') {
            let v = after_t[1..].trim_start();
            if let Some(q) = v.chars().next().filter(|c| *c == '"' || *c == '\'')
                && let Some(close) = v[1..].find(q)
            {
                let consumed = head.len() - v.len() + 1 + close + 1;
                let ws_start = head[..start].trim_end().len();
                let mut s = String::with_capacity(head.len());
                s.push_str(&head[..ws_start]);
                s.push_str(&head[consumed..]);
                return (s, true);
            }
        }
        search = start + attr.len();
    }
    (head.to_owned(), false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_one_attribute_from_one_tag_only() {
        let xml = r#"<a><Float64 name="x" unit="m" start="1"/><Float64Type unit="s"/><Float64
 unit='N' name="y"></Float64><Int32 unit="m"/></a>"#;
        let (s, n) = strip_attribute(xml, "Float64", "unit");
        assert_eq!(n, 2);
        assert_eq!(
            s,
            r#"<a><Float64 name="x" start="1"/><Float64Type unit="s"/><Float64 name="y"></Float64><Int32 unit="m"/></a>"#
        );
        let dbg = r#"Schema(XmlParse(UnknownField { name: "FmiFloat64", field: "unit" }))"#;
        assert_eq!(
            unknown_field(dbg),
            Some(("FmiFloat64".into(), "unit".into()))
        );
        assert_eq!(unknown_field("Io(..)"), None);
    }
}
