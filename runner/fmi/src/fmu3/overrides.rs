//! A user's settings from text (`--set`, `--plant-set`, config files): which
//! variables may be set ([`Fmu3Cs::set_override`]) and the text parsed by the
//! variable's type ([`Fmu3Cs::set_from_str`], [`parse_bool_text`]).

use grasp_master::{Result, RunnerError};

use super::{Fmu3Cs, VarCausality, VarType};

impl Fmu3Cs {
    /// A user's setting `name = text` (`--set`, `--plant-set`, config file):
    /// only parameters and the inputs no master drives (not clocked, not in
    /// `driven`) may be set; anything else is refused naming it.
    pub fn set_override(&mut self, name: &str, text: &str, driven: &[&str]) -> Result<()> {
        let v = self.var(name)?;
        let info = &self.vars[v.index];
        let why = match info.causality {
            VarCausality::Parameter | VarCausality::StructuralParameter => None,
            VarCausality::Input if info.clocks.is_empty() && !driven.contains(&name) => None,
            VarCausality::Input => Some("an input the master sets every tick"),
            VarCausality::CalculatedParameter => Some("a calculated parameter"),
            VarCausality::Output => Some("an output"),
            VarCausality::Local => Some("a local variable"),
            VarCausality::Independent => Some("the independent variable"),
        };
        if let Some(why) = why {
            return Err(RunnerError::Config(format!(
                "{}: `{name}` is not a parameter ({why}); see the FMU's documentation for its parameters",
                self.label
            )));
        }
        self.set_from_str(name, text)
    }

    /// Set a variable from text, parsed by its type: numbers (arrays as
    /// comma/space-separated lists; a single value is broadcast to the whole
    /// array), `true`/`false`/`1`/`0`, strings verbatim. For CLI and config files.
    pub fn set_from_str(&mut self, name: &str, text: &str) -> Result<()> {
        let v = self.var(name)?;
        let bad = |what: &str| {
            RunnerError::Config(format!("{}: `{name}` = `{text}`: {what}", self.label))
        };
        let items = list_items(text);
        macro_rules! num {
            ($t:ty, $set:ident) => {{
                let xs: Vec<$t> = items
                    .iter()
                    .map(|s| parse_num::<$t>(s))
                    .collect::<Option<_>>()
                    .ok_or_else(|| bad(concat!("not a list of ", stringify!($t))))?;
                let xs = broadcast(xs, v.size)
                    .ok_or_else(|| bad(&format!("expected {} value(s)", v.size)))?;
                self.$set(v, &xs)
            }};
        }
        match v.ty {
            VarType::Float64 => num!(f64, set_f64),
            VarType::Float32 => num!(f32, set_f32),
            VarType::Int8 => num!(i8, set_i8),
            VarType::UInt8 => num!(u8, set_u8),
            VarType::Int16 => num!(i16, set_i16),
            VarType::UInt16 => num!(u16, set_u16),
            VarType::Int32 => num!(i32, set_i32),
            VarType::UInt32 => num!(u32, set_u32),
            VarType::Int64 => num!(i64, set_i64),
            VarType::Enumeration => {
                let xs = self.enumeration_values(name, &items, &bad)?;
                let xs = broadcast(xs, v.size)
                    .ok_or_else(|| bad(&format!("expected {} value(s)", v.size)))?;
                self.set_i64(v, &xs)
            }
            VarType::UInt64 => num!(u64, set_u64),
            VarType::Boolean => {
                let xs: Vec<bool> = items
                    .iter()
                    .map(|s| parse_bool(s))
                    .collect::<Option<_>>()
                    .ok_or_else(|| bad("not a list of booleans"))?;
                let xs = broadcast(xs, v.size)
                    .ok_or_else(|| bad(&format!("expected {} value(s)", v.size)))?;
                self.set_bool(v, &xs)
            }
            VarType::String => self.set_string(v, text.trim().trim_matches('"')),
            VarType::Binary | VarType::Clock => Err(bad("cannot be set from text")),
        }
    }
}

impl Fmu3Cs {
    /// An Enumeration's values from text: each item an integer or the name of an
    /// item of the variable's declared type (`tangent_reference=task_normal`).
    fn enumeration_values(
        &self,
        name: &str,
        items: &[&str],
        bad: &dyn Fn(&str) -> RunnerError,
    ) -> Result<Vec<i64>> {
        if let Some(xs) = items.iter().map(|s| parse_num::<i64>(s)).collect() {
            return Ok(xs);
        }
        let declared = self
            .import
            .model_description_xml()
            .ok()
            .and_then(|xml| super::enumerations::enumeration_items(&xml, name));
        let Some((ty, known)) = declared else {
            return Err(bad(
                "not a list of integers, and the description lists no items for it",
            ));
        };
        items
            .iter()
            .map(|s| {
                parse_num::<i64>(s)
                    .or_else(|| known.iter().find(|(n, _)| n == s).map(|(_, x)| *x))
                    .ok_or_else(|| {
                        let names: Vec<String> =
                            known.iter().map(|(n, x)| format!("{n} = {x}")).collect();
                        bad(&format!(
                            "`{s}` is neither an integer nor an item of {ty} ({})",
                            names.join(", ")
                        ))
                    })
            })
            .collect()
    }
}

/// The items of a list written as text: `[1, 2, 3]`, `1,2,3` or `1 2 3` (brackets
/// optional, commas and whitespace separate).
fn list_items(text: &str) -> Vec<&str> {
    text.trim()
        .trim_start_matches('[')
        .trim_end_matches(']')
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|s| !s.is_empty())
        .collect()
}

/// `xs` as the `n` values of a variable: one value is repeated `n` times, `n`
/// values are kept, any other count is `None`.
fn broadcast<T: Clone>(mut xs: Vec<T>, n: usize) -> Option<Vec<T>> {
    if xs.len() == 1 && n > 1 {
        let x = xs.pop()?;
        Some(vec![x; n])
    } else if xs.len() == n {
        Some(xs)
    } else {
        None
    }
}

fn parse_num<T: std::str::FromStr>(s: &str) -> Option<T> {
    s.parse().ok()
}

fn parse_bool(s: &str) -> Option<bool> {
    match s.to_ascii_lowercase().as_str() {
        "true" | "1" | "yes" | "on" => Some(true),
        "false" | "0" | "no" | "off" => Some(false),
        _ => None,
    }
}

/// Parse `true/false/1/0/yes/no/on/off`.
pub fn parse_bool_text(s: &str) -> Option<bool> {
    parse_bool(s.trim())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_are_split_and_broadcast_to_the_variable_size() {
        assert_eq!(list_items(" [1, 2 3,,4] "), ["1", "2", "3", "4"]);
        assert_eq!(list_items("  "), Vec::<&str>::new());
        assert_eq!(broadcast(vec![7], 3), Some(vec![7, 7, 7]));
        assert_eq!(broadcast(vec![1, 2, 3], 3), Some(vec![1, 2, 3]));
        assert_eq!(broadcast(vec![1, 2], 3), None);
        assert_eq!(broadcast(Vec::<i32>::new(), 1), None);
        assert_eq!(parse_bool_text(" On "), Some(true));
        assert_eq!(parse_bool_text("0"), Some(false));
        assert_eq!(parse_bool_text("maybe"), None);
    }
}
