//! THE list of FMUs in the workspace. Adding an FMU is one line here (plus
//! its dependency line in `xtask/Cargo.toml`).
//!
//! Contract with each FMU crate, at its root:
//! - `pub const MODEL_IDENTIFIER: &str`
//! - `pub fn model_description_xml() -> String` (or `-> Result<String, E>`,
//!   `E: Display`)
//! - optionally `pub fn documentation_html() -> String` (or a `Result`): use
//!   the `documentation` form of [`fmu!`]; without it an index.html is
//!   generated from the modelDescription.

/// One FMU crate.
#[derive(Debug, Clone, Copy)]
pub struct Fmu {
    /// Cargo package name (`cargo build -p <package>`).
    pub package: &'static str,
    pub model_identifier: &'static str,
    pub model_description: fn() -> Result<String, String>,
    pub documentation: Option<fn() -> Result<String, String>>,
    /// FMI 2.0 build: packaged as `fmi2/<id>.fmu` with `binaries/linux64/`.
    pub fmi2: bool,
}

/// Accepts both `String` and `Result<String, E>` from the FMU crates.
pub trait IntoText {
    fn into_text(self) -> Result<String, String>;
}

impl IntoText for String {
    fn into_text(self) -> Result<String, String> {
        Ok(self)
    }
}

impl<E: std::fmt::Display> IntoText for Result<String, E> {
    fn into_text(self) -> Result<String, String> {
        self.map_err(|e| e.to_string())
    }
}

/// Calls an FMU crate's function; a panic (the layer's
/// `model_description_xml()` panics on an invalid variable table) becomes an
/// error instead of aborting the task.
pub fn guarded(f: impl FnOnce() -> Result<String, String>) -> Result<String, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|p| {
        let msg = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "non-string panic payload".into());
        Err(format!("panicked: {msg}"))
    })
}

/// `fmu!("package-name", crate_path)` or
/// `fmu!("package-name", crate_path, documentation)`.
macro_rules! fmu {
    ($package:literal, $krate:path) => {
        Fmu {
            package: $package,
            model_identifier: {
                use $krate as k;
                k::MODEL_IDENTIFIER
            },
            model_description: || {
                guarded(|| {
                    use $krate as k;
                    IntoText::into_text(k::model_description_xml())
                })
            },
            documentation: None,
            fmi2: false,
        }
    };
    ($package:literal, $krate:path, documentation) => {
        Fmu {
            documentation: Some(|| {
                guarded(|| {
                    use $krate as k;
                    IntoText::into_text(k::documentation_html())
                })
            }),
            ..fmu!($package, $krate)
        }
    };
}

pub const FMUS: &[Fmu] = &[
    fmu!("clocked-gain-fmu", ClockedGain, documentation),
    fmu!(
        "blind-grasp-controller-fmu",
        BlindGraspController,
        documentation
    ),
    fmu!("hand-object-plant-fmu", HandObjectPlant, documentation),
    Fmu {
        fmi2: true,
        ..fmu!(
            "blind-grasp-controller-fmi2",
            BlindGraspController_fmi2,
            documentation
        )
    },
    Fmu {
        fmi2: true,
        ..fmu!(
            "hand-object-plant-fmi2",
            HandObjectPlant_fmi2,
            documentation
        )
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn list_is_consistent() {
        let mut ids: Vec<(bool, &str)> =
            FMUS.iter().map(|f| (f.fmi2, f.model_identifier)).collect();
        let mut packages: Vec<&str> = FMUS.iter().map(|f| f.package).collect();
        ids.sort_unstable();
        ids.dedup();
        packages.sort_unstable();
        packages.dedup();
        assert_eq!(ids.len(), FMUS.len(), "duplicate model identifier");
        assert_eq!(packages.len(), FMUS.len(), "duplicate package");
        for f in FMUS {
            let xml = (f.model_description)().expect("model description renders");
            let summary = crate::docs::Summary::parse(&xml).expect("parses");
            assert_eq!(summary.co_simulation_identifier(), Some(f.model_identifier));
        }
    }

    mod with_docs {
        pub const MODEL_IDENTIFIER: &str = "WithDocs";
        pub fn model_description_xml() -> Result<String, std::fmt::Error> {
            Ok("<fmiModelDescription/>".into())
        }
        pub fn documentation_html() -> String {
            "<html>docs</html>".into()
        }
    }

    #[test]
    fn both_macro_forms() {
        const PLAIN: Fmu = fmu!("with-docs", self::with_docs);
        const DOCS: Fmu = fmu!("with-docs", self::with_docs, documentation);
        assert!(PLAIN.documentation.is_none());
        assert_eq!(DOCS.model_identifier, "WithDocs");
        assert_eq!(
            (DOCS.model_description)(),
            Ok("<fmiModelDescription/>".into())
        );
        let docs = DOCS.documentation.expect("documentation fn");
        assert_eq!(docs(), Ok("<html>docs</html>".into()));
    }

    #[test]
    fn panics_become_errors() {
        let e = guarded(|| panic!("invalid variable table: x")).expect_err("error");
        assert!(e.contains("invalid variable table: x"), "{e}");
    }

    #[test]
    fn adapter_accepts_string_and_result() {
        assert_eq!(String::from("x").into_text(), Ok("x".into()));
        let r: Result<String, std::fmt::Error> = Err(std::fmt::Error);
        assert!(r.into_text().is_err());
    }
}
