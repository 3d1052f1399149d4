//! Generic in-house FMI 3.0 and FMI 2.0 Co-Simulation export layer: the C ABI
//! of every function in `fmi3Functions.h` and `fmi2Functions.h`, the state
//! machines (FMI 3.0 spec 2.3 and 4.2, FMI 2.0 spec 4.2.4), clocks (spec
//! 2.2.8), get/set of all variable types (spec 2.2.6), FMU state (spec
//! 2.2.7.1-2), logging (spec 2.3.1) and panic containment. It knows no physics.
//!
//! # Layout: one core, one boundary, two front ends
//!
//! - [`core`]: the version-neutral [`core::Core`] (time, variable values,
//!   clocks, the model and its state; `tick`, `step`, snapshot and restore)
//!   with the variable table, value storage, FMU-state snapshot and codec. It
//!   knows no mode and no FMI version.
//! - `boundary`: the C boundary written once: handle check, panic
//!   containment, array and C-string checks, the FMU-state registry and the
//!   six FMU-state functions.
//! - [`fmi3`] and [`fmi2`]: the two front ends, siblings over the core, each
//!   with its own table of allowed modes (states) per function and entry
//!   points of a few lines; [`fmi2`] also samples the clocks inside
//!   `fmi2DoStep`.
//! - [`model`]: what a model implements ([`FmuModel`]) and sees ([`Context`]).
//!
//! # How an FMU crate uses it
//!
//! 1. Declare the variables once, in a [`table::FmuDescription`] built from
//!    [`table::Variable`]s with explicit, grouped value references (1xxx clocks,
//!    2xxx inputs, 3xxx outputs, 4xxx parameters, 5xxx locals; `time` is added as
//!    VR 0).
//! 2. Implement [`FmuModel`] for the model type: `description()` returns that
//!    table; `evaluate`, `update_discrete_states` and `do_step` read and write the
//!    variables through [`Context::values`]; the model's own internal state is a
//!    plain-data [`FmuModel::State`] (serde) that the layer saves, restores and
//!    serialises generically (`get_state`/`set_state`).
//! 3. Invoke `fmi_layer::describe_fmu!(MyModel, "MyId");` once at the root of
//!    the *model crate* (an rlib: the model type, its variable table, no C
//!    symbols). It implements [`Exported`] and the packaging contract:
//!    `pub const MODEL_IDENTIFIER: &str`, `pub fn model_description_xml() ->
//!    String`, `pub fn instantiation_token() -> String`, `pub fn
//!    documentation_html() -> String` and `pub fn fmi3_bus_files() ->
//!    Vec<(String, String)>` (add [`impl_fmi2!`] for the FMI 2.0 view).
//! 4. The FMU binary is a separate *cdylib crate* of a few lines over the model
//!    crate, with the FMI model identifier as its lib name: it invokes
//!    `fmi_layer::export_fmi3_functions!(model_crate::MyModel);`, which emits all
//!    `fmi3*` symbols (delegating to [`fmi3::ffi`]). The FMI 2.0 binary is another such
//!    crate with [`export_fmi2_functions!`].
//!
//! `xtask` (packaging) links only the model crates, so no binary ever links two
//! sets of `fmi3*` symbols; tests that call the C functions in-process link the
//! cdylib crate (also built as an rlib for them), one per test binary.
//!
//! No global mutable state: the validated table and rendered XML are immutable,
//! built once per FMU type; every instance owns all its data.
#![deny(clippy::unwrap_used)]

pub mod abi;
mod boundary;
pub mod core;
pub mod docs;
pub mod error;
pub mod fmi2;
pub mod fmi3;
pub mod fnv;
pub mod logger;
pub mod model;
pub mod units;
pub mod unload;

pub use crate::core::table::{BusTerminal, ClockSpec, FmuDescription, ModelInfo, Start, Variable};
pub use crate::core::validate::TableError;
pub use crate::core::values::Values;
/// The variable table and the value storage (`fmi_layer::table::Start`, ...
/// in the model crates).
pub use crate::core::{table, values};
pub use error::{LayerError, ModelError, Res};
pub use model::{
    Context, DiscreteStatesUpdate, Exported, FmuModel, InstantiateContext, StepResult,
};
pub use model_description;

/// Renders the documentation page from the table when the model has none.
pub fn default_documentation_html(info: &ModelInfo) -> String {
    docs::html(info)
}

/// Describes a model type as an FMI 3.0 Co-Simulation FMU: the model-crate half
/// of an FMU (no C symbols, see [`export_fmi3_functions!`] for the binary).
///
/// Invoke once, at the root of the model crate:
/// `fmi_layer::describe_fmu!(MyModel, "MyId");`. It emits
/// - `impl Exported for MyModel` (the table, validated once),
/// - the packaging contract: `pub const MODEL_IDENTIFIER: &str`,
///   `pub fn model_description_xml() -> String` (panics if the table is invalid:
///   a packaging-time error), `pub fn instantiation_token() -> String`,
///   `pub fn documentation_html() -> String`, `pub fn fmi3_bus_files() ->
///   Vec<(String, String)>` (the FMI-LS-BUS terminal and manifest files,
///   empty without bus terminals).
///
/// The first argument is the model type; the second the model identifier literal
/// (it must equal `FmuDescription::model_identifier`, checked at instantiation and
/// by [`ModelInfo::build`]-based tests; the cdylib crate's lib name is the same
/// identifier, so that the binary is `lib<id>.so`).
#[macro_export]
macro_rules! describe_fmu {
    ($model:ty, $id:literal) => {
        const _: () = {
            /// Built on first use, freed when the library is unloaded (`fmi_layer::unload`).
            static INFO: $crate::unload::LoadCell<
                ::std::result::Result<$crate::ModelInfo, $crate::TableError>,
            > = $crate::unload::LoadCell::new();

            impl $crate::Exported for $model {
                #[inline]
                fn info()
                -> ::std::result::Result<&'static $crate::ModelInfo, &'static $crate::TableError>
                {
                    INFO.get_or_init(|| {
                        let d = <$model as $crate::FmuModel>::description();
                        if d.model_identifier != $id {
                            return Err($crate::TableError::Invalid {
                                name: d.model_identifier.clone(),
                                reason: ::std::format!(
                                    "modelIdentifier differs from describe_fmu! literal {:?}",
                                    $id
                                ),
                            });
                        }
                        $crate::ModelInfo::build(d)
                    })
                    .as_ref()
                }

                unsafe fn free_info() {
                    // SAFETY: forwarded contract (no reference to the table is used after).
                    unsafe { INFO.free() }
                }
            }
        };

        /// The model identifier (also the binary's file stem).
        pub const MODEL_IDENTIFIER: &str = $id;

        /// The `modelDescription.xml` to package with this binary.
        ///
        /// # Panics
        /// If the variable table is invalid (a build-time error of the FMU crate).
        pub fn model_description_xml() -> ::std::string::String {
            match <$model as $crate::Exported>::info() {
                Ok(i) => i.xml.clone(),
                Err(e) => panic!("invalid variable table: {e}"),
            }
        }

        /// The `instantiationToken` the binary checks.
        pub fn instantiation_token() -> ::std::string::String {
            match <$model as $crate::Exported>::info() {
                Ok(i) => i.instantiation_token.clone(),
                Err(e) => panic!("invalid variable table: {e}"),
            }
        }

        /// The FMI-LS-BUS files to package in the FMI 3.0 FMU beside
        /// `modelDescription.xml`, as `(archive path, text)`:
        /// `terminalsAndIcons/terminalsAndIcons.xml` and
        /// `extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml` when the
        /// table declares bus terminals, none otherwise
        /// (`fmi_layer::fmi3::terminals`).
        ///
        /// # Panics
        /// If the variable table is invalid (a build-time error of the FMU crate).
        pub fn fmi3_bus_files() -> ::std::vec::Vec<(::std::string::String, ::std::string::String)> {
            match <$model as $crate::Exported>::info() {
                Ok(i) => match i.fmi3_bus_files() {
                    Ok(files) => files
                        .into_iter()
                        .map(|(path, text)| (path.to_string(), text))
                        .collect(),
                    Err(e) => panic!("bus terminal files: {e}"),
                },
                Err(e) => panic!("invalid variable table: {e}"),
            }
        }

        /// `documentation/index.html` to package.
        pub fn documentation_html() -> ::std::string::String {
            match <$model as $crate::FmuModel>::documentation_html() {
                Some(h) => h,
                None => match <$model as $crate::Exported>::info() {
                    Ok(i) => $crate::default_documentation_html(i),
                    Err(e) => panic!("invalid variable table: {e}"),
                },
            }
        }
    };
}
