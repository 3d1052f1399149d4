//! `grasp-law`: the paper's three laws ([`LawKind`]) as the runner's command lines,
//! file names and tables name them, and as the controller FMU's `law` parameter
//! (`fmu/INTERFACE.md`: 0 conventional-centroid, 1 conventional-gfo, 2 proposed).
//!
//! The master and the importer take the FMU's `law` value as a plain parameter;
//! everything above them (the jobs, the replay page, the command line) holds a
//! [`LawKind`] and converts at that boundary with [`fmu_value`].
#![deny(clippy::unwrap_used)]

pub use blind_grasp::LawKind;
use grasp_master::{Result, RunnerError};

/// The laws in the order of their `law` value.
pub const LAWS: [LawKind; 3] = [
    LawKind::ConventionalCentroid,
    LawKind::ConventionalGfo,
    LawKind::Proposed,
];

/// Law names by `law` value (INTERFACE.md).
pub const LAW_NAMES: [&str; 3] = ["conventional-centroid", "conventional-gfo", "proposed"];

/// The controller FMU's `law` value of `law`.
pub fn fmu_value(law: LawKind) -> i64 {
    match law {
        LawKind::ConventionalCentroid => 0,
        LawKind::ConventionalGfo => 1,
        LawKind::Proposed => 2,
    }
}

/// The law of a `law` value, if it is one (0, 1, 2).
pub fn from_fmu_value(v: i64) -> Option<LawKind> {
    usize::try_from(v).ok().and_then(|i| LAWS.get(i)).copied()
}

/// The law's name (`conventional-centroid`, `conventional-gfo`, `proposed`).
pub fn name(law: LawKind) -> &'static str {
    LAW_NAMES[fmu_value(law) as usize]
}

/// A law from its `law` value (`0`, `1`, `2`) or its name (also `centroid`, `gfo`;
/// any case).
pub fn parse(s: &str) -> Result<LawKind> {
    if let Ok(n) = s.trim().parse::<i64>() {
        return from_fmu_value(n).ok_or_else(|| {
            RunnerError::Config(format!("law must be 0, 1 or 2 (or a name), got {s}"))
        });
    }
    let key = s.trim().to_ascii_lowercase();
    let alias = match key.as_str() {
        "centroid" => "conventional-centroid",
        "gfo" => "conventional-gfo",
        other => other,
    };
    LAW_NAMES
        .iter()
        .position(|n| *n == alias)
        .map(|i| LAWS[i])
        .ok_or_else(|| RunnerError::Config(format!("unknown law `{s}` (0/1/2 or {LAW_NAMES:?})")))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn values_names_and_parse_agree() {
        for (i, law) in LAWS.iter().enumerate() {
            assert_eq!(fmu_value(*law), i as i64);
            assert_eq!(from_fmu_value(i as i64), Some(*law));
            assert_eq!(parse(&i.to_string()).unwrap(), *law);
            assert_eq!(parse(name(*law)).unwrap(), *law);
            assert_eq!(parse(&name(*law).to_uppercase()).unwrap(), *law);
        }
        assert_eq!(parse(" centroid ").unwrap(), LawKind::ConventionalCentroid);
        assert_eq!(parse("gfo").unwrap(), LawKind::ConventionalGfo);
        assert_eq!(from_fmu_value(3), None);
        assert_eq!(from_fmu_value(-1), None);
        let e = parse("7").unwrap_err().to_string();
        assert!(e.contains("0, 1 or 2") && e.contains("got 7"), "{e}");
        let e = parse("fast").unwrap_err().to_string();
        assert!(e.contains("unknown law `fast`"), "{e}");
    }
}
