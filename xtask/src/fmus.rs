//! THE list of FMUs in the workspace. Adding an FMU is one line here (plus
//! its model crate's dependency line in `xtask/Cargo.toml`).
//!
//! Each line names two crates: the cdylib package that `cargo build --release
//! -p` builds into the FMU binary, and the model crate (an rlib without C
//! symbols) that xtask links for the XML. xtask never links a cdylib crate, so
//! no two sets of `fmi3*` symbols meet in one binary.
//!
//! Contract with each model crate, at its root (`fmi_layer::describe_fmu!`
//! and `fmi_layer::impl_fmi2!` emit it):
//! - `pub const MODEL_IDENTIFIER: &str`
//! - `pub fn model_description_xml() -> String` (or `-> Result<String, E>`,
//!   `E: Display`), and for an FMI 2.0 build `pub fn
//!   model_description_xml_fmi2()` of the same form (the `fmi2` form of
//!   [`fmu!`])
//! - optionally `pub fn documentation_html() -> String` (or a `Result`): use
//!   the `documentation` form of [`fmu!`]; without it an index.html is
//!   generated from the modelDescription.
//! - for an FMI 3.0 build, `pub fn fmi3_bus_files() -> Vec<(String, String)>`:
//!   the FMI-LS-BUS files packaged beside modelDescription.xml (`(archive
//!   path, text)`, empty without bus terminals).

/// One FMU: its cdylib package and what its model crate renders.
#[derive(Debug, Clone, Copy)]
pub struct Fmu {
    /// Cargo package name of the cdylib (`cargo build -p <package>`).
    pub package: &'static str,
    pub model_identifier: &'static str,
    pub model_description: fn() -> Result<String, String>,
    pub documentation: Option<fn() -> Result<String, String>>,
    /// Further files of the archive, `(path, text)`: the FMI-LS-BUS terminal
    /// and manifest files of an FMI 3.0 FMU with bus terminals (none for FMI 2.0).
    pub extra_files: fn() -> Result<Files, String>,
    /// FMI 2.0 build: packaged as `fmi2/<id>.fmu` with `binaries/linux64/`.
    pub fmi2: bool,
}

/// Files of an archive as `(path inside the archive, text)`.
pub type Files = Vec<(String, String)>;

/// Accepts both `String` and `Result<String, E>` from the model crates.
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

/// Calls a model crate's function; a panic (the layer's
/// `model_description_xml()` panics on an invalid variable table) becomes an
/// error instead of aborting the task.
pub fn guarded<T>(f: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|p| {
        let msg = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "non-string panic payload".into());
        Err(format!("panicked: {msg}"))
    })
}

/// `fmu!("cdylib-package", model_crate)`, `fmu!("cdylib-package", model_crate,
/// documentation)`, or either with `fmi2` first (`fmu!(fmi2 "cdylib-package",
/// model_crate, documentation)`): an FMI 2.0 build, whose XML is the model
/// crate's `model_description_xml_fmi2()`.
macro_rules! fmu {
    ($package:literal, $krate:path) => {
        fmu!(@xml model_description_xml, false, $package, $krate, || {
            guarded(|| {
                use $krate as k;
                Ok(k::fmi3_bus_files())
            })
        })
    };
    ($package:literal, $krate:path, documentation) => {
        fmu!(@docs fmu!($package, $krate), $krate)
    };
    (fmi2 $package:literal, $krate:path) => {
        fmu!(@xml model_description_xml_fmi2, true, $package, $krate, || Ok(Vec::new()))
    };
    (fmi2 $package:literal, $krate:path, documentation) => {
        fmu!(@docs fmu!(fmi2 $package, $krate), $krate)
    };
    (@xml $xml:ident, $fmi2:literal, $package:literal, $krate:path, $files:expr) => {
        Fmu {
            package: $package,
            model_identifier: {
                use $krate as k;
                k::MODEL_IDENTIFIER
            },
            model_description: || {
                guarded(|| {
                    use $krate as k;
                    IntoText::into_text(k::$xml())
                })
            },
            documentation: None,
            extra_files: $files,
            fmi2: $fmi2,
        }
    };
    (@docs $base:expr, $krate:path) => {
        Fmu {
            documentation: Some(|| {
                guarded(|| {
                    use $krate as k;
                    IntoText::into_text(k::documentation_html())
                })
            }),
            ..$base
        }
    };
}

pub const FMUS: &[Fmu] = &[
    fmu!("clocked-gain-fmu", clocked_gain_model, documentation),
    fmu!(
        "blind-grasp-controller-fmu",
        blind_grasp_controller_model,
        documentation
    ),
    fmu!(
        "hand-object-plant-fmu",
        hand_object_plant_model,
        documentation
    ),
    fmu!(
        fmi2 "blind-grasp-controller-fmi2",
        blind_grasp_controller_model,
        documentation
    ),
    fmu!(
        fmi2 "hand-object-plant-fmi2",
        hand_object_plant_model,
        documentation
    ),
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
        pub fn model_description_xml_fmi2() -> String {
            "<fmiModelDescription fmiVersion=\"2.0\"/>".into()
        }
        pub fn documentation_html() -> String {
            "<html>docs</html>".into()
        }
        pub fn fmi3_bus_files() -> Vec<(String, String)> {
            vec![("extra/x/y.xml".into(), "<y/>".into())]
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
        const FMI2: Fmu = fmu!(fmi2 "with-docs-fmi2", self::with_docs, documentation);
        const { assert!(FMI2.fmi2 && !DOCS.fmi2) };
        assert_eq!(
            (FMI2.model_description)(),
            Ok("<fmiModelDescription fmiVersion=\"2.0\"/>".into())
        );
        assert!(FMI2.documentation.is_some());
        assert_eq!(
            (DOCS.extra_files)(),
            Ok(vec![("extra/x/y.xml".into(), "<y/>".into())])
        );
        // FMI 2.0 builds carry no FMI 3.0 layered-standard files
        assert_eq!((FMI2.extra_files)(), Ok(vec![]));
    }

    #[test]
    fn panics_become_errors() {
        let e = guarded(|| -> Result<String, String> { panic!("invalid variable table: x") })
            .expect_err("error");
        assert!(e.contains("invalid variable table: x"), "{e}");
        let e = guarded(|| -> Result<Vec<(String, String)>, String> {
            panic!("bus terminal files: y")
        })
        .expect_err("error");
        assert!(e.contains("bus terminal files: y"), "{e}");
    }

    #[test]
    fn adapter_accepts_string_and_result() {
        assert_eq!(String::from("x").into_text(), Ok("x".into()));
        let r: Result<String, std::fmt::Error> = Err(std::fmt::Error);
        assert!(r.into_text().is_err());
    }
}
