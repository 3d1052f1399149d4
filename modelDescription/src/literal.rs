//! Attribute literals of the schema: lists of values in one attribute (`xs:list`, e.g.
//! `start="1 2 3"`), `xs:double` (`INF`, `-INF`, `NaN`, shortest round trip) and
//! `xs:hexBinary`.
use std::str::FromStr;

use serde::de::{self, Deserializer};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};

use crate::{Error, Result};

/// A value that can appear in a space-separated attribute list.
pub trait ListItem: Sized {
    /// Writes the XML literal.
    fn write_literal(&self, out: &mut String);
    /// Reads one XML literal.
    fn read_literal(s: &str) -> std::result::Result<Self, String>;
}

macro_rules! int_list_item {
    ($($t:ty),*) => {$(
        impl ListItem for $t {
            fn write_literal(&self, out: &mut String) {
                out.push_str(&self.to_string());
            }
            fn read_literal(s: &str) -> std::result::Result<Self, String> {
                <$t>::from_str(s).map_err(|e| format!("{s:?}: {e}"))
            }
        }
    )*};
}
int_list_item!(i8, u8, i16, u16, i32, u32, i64, u64);

/// Formats an `f64` as an `xs:double` literal (`INF`, `-INF`, `NaN`; shortest
/// round-trip decimal otherwise).
pub fn format_f64(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v == f64::INFINITY {
        "INF".into()
    } else if v == f64::NEG_INFINITY {
        "-INF".into()
    } else {
        format!("{v:?}")
            .trim_end_matches(".0")
            .to_string()
            .replace("e", "E")
    }
}

fn parse_f64(s: &str) -> std::result::Result<f64, String> {
    match s {
        "INF" | "+INF" => Ok(f64::INFINITY),
        "-INF" => Ok(f64::NEG_INFINITY),
        "NaN" => Ok(f64::NAN),
        _ => f64::from_str(s).map_err(|e| format!("{s:?}: {e}")),
    }
}

impl ListItem for f64 {
    fn write_literal(&self, out: &mut String) {
        out.push_str(&format_f64(*self));
    }
    fn read_literal(s: &str) -> std::result::Result<Self, String> {
        parse_f64(s)
    }
}

impl ListItem for f32 {
    fn write_literal(&self, out: &mut String) {
        out.push_str(&format_f64(f64::from(*self)));
    }
    fn read_literal(s: &str) -> std::result::Result<Self, String> {
        #[allow(clippy::cast_possible_truncation)]
        parse_f64(s).map(|v| v as f32)
    }
}

impl ListItem for bool {
    fn write_literal(&self, out: &mut String) {
        out.push_str(if *self { "true" } else { "false" });
    }
    fn read_literal(s: &str) -> std::result::Result<Self, String> {
        match s {
            "true" | "1" => Ok(true),
            "false" | "0" => Ok(false),
            _ => Err(format!("{s:?} is not an xs:boolean")),
        }
    }
}

/// A space-separated list attribute (`xs:list`), used for `start` values of
/// arrays (spec 2.4.7.5), `clocks` (2.4.7.4) and `dependencies` (2.4.8).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct List<T>(pub Vec<T>);

impl<T: ListItem> Serialize for List<T> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let mut out = String::new();
        for (i, v) in self.0.iter().enumerate() {
            if i > 0 {
                out.push(' ');
            }
            v.write_literal(&mut out);
        }
        s.serialize_str(&out)
    }
}

impl<'de, T: ListItem> Deserialize<'de> for List<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.split_ascii_whitespace()
            .map(T::read_literal)
            .collect::<std::result::Result<Vec<_>, _>>()
            .map(List)
            .map_err(de::Error::custom)
    }
}

impl<T> From<Vec<T>> for List<T> {
    fn from(v: Vec<T>) -> Self {
        List(v)
    }
}

/// An `xs:double` attribute that renders `INF`/`NaN` the XML way.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Double(pub f64);

impl Serialize for Double {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(&format_f64(self.0))
    }
}

impl<'de> Deserialize<'de> for Double {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        parse_f64(s.trim()).map(Double).map_err(de::Error::custom)
    }
}

impl From<f64> for Double {
    fn from(v: f64) -> Self {
        Double(v)
    }
}

/// Hex encoding of binary start values (`xs:hexBinary`, spec 2.4.7.5).
pub fn to_hex(bytes: &[u8]) -> String {
    use std::fmt::Write;
    let mut s = String::with_capacity(bytes.len() * 2);
    for b in bytes {
        let _ = write!(s, "{b:02X}");
    }
    s
}

/// Decodes `xs:hexBinary`.
pub fn from_hex(s: &str) -> Result<Vec<u8>> {
    let s = s.trim();
    if !s.len().is_multiple_of(2) || !s.bytes().all(|c| c.is_ascii_hexdigit()) {
        return Err(Error::Invalid(format!("{s:?} is not xs:hexBinary")));
    }
    (0..s.len())
        .step_by(2)
        .map(|i| u8::from_str_radix(&s[i..i + 2], 16).map_err(|e| Error::Invalid(e.to_string())))
        .collect()
}

/// `skip_serializing_if` of the optional boolean attributes (written only when true).
pub(crate) fn is_false(b: &bool) -> bool {
    !*b
}
