//! Generic in-house FMI 3.0 Co-Simulation export layer: the C ABI of every
//! function in `fmi3Functions.h`, the instance state machine (spec 2.3 and 4.2),
//! clocks (spec 2.2.8), get/set of all variable types (spec 2.2.6), FMU state
//! (spec 2.2.7.1-2), logging (spec 2.3.1) and panic containment. It knows no
//! physics.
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
//!    String`, `pub fn instantiation_token() -> String` and `pub fn
//!    documentation_html() -> String` (add [`impl_fmi2!`] for the FMI 2.0 view).
//! 4. The FMU binary is a separate *cdylib crate* of a few lines over the model
//!    crate, with the FMI model identifier as its lib name: it invokes
//!    `fmi_layer::export_fmi3_functions!(model_crate::MyModel);`, which emits all
//!    `fmi3*` symbols (delegating to [`ffi`]). The FMI 2.0 binary is another such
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
pub mod codec;
pub mod docs;
pub mod error;
pub mod ffi;
pub mod fmi2;
pub mod hash;
pub mod instance;
pub mod logger;
pub mod snapshot;
pub mod table;
pub mod units;
pub mod unload;
pub mod values;

pub use error::{LayerError, Res};
pub use model_description;
pub use table::{ClockSpec, FmuDescription, ModelInfo, Start, TableError, Variable};
pub use values::Values;

use logger::Logger;

/// An error of model code; becomes `fmi3Error` at the C boundary, with the
/// message logged, and puts the instance into the error state (spec 2.3).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ModelError(pub String);

impl ModelError {
    /// A new error with a message.
    pub fn new(msg: impl Into<String>) -> Self {
        ModelError(msg.into())
    }
}

impl From<String> for ModelError {
    fn from(s: String) -> Self {
        ModelError(s)
    }
}

impl From<&str> for ModelError {
    fn from(s: &str) -> Self {
        ModelError(s.to_string())
    }
}

/// What `fmi3InstantiateCoSimulation` hands the model (spec 4.2.1).
#[derive(Debug)]
pub struct InstantiateContext<'a> {
    pub instance_name: &'a str,
    /// The `resources/` folder of the unpacked FMU, if the importer gave one.
    pub resource_path: Option<&'a std::path::Path>,
    pub values: &'a Values,
}

/// What the model sees during a call: the variables, the time and the logger.
#[derive(Debug)]
pub struct Context<'a> {
    /// All variables of the instance (read inputs, write outputs).
    pub values: &'a mut Values,
    /// The instance's current time.
    pub time: f64,
    pub(crate) logger: &'a Logger,
}

impl Context<'_> {
    /// Whether a clock is active now.
    pub fn clock_active(&self, vr: u32) -> Result<bool, ModelError> {
        self.values.clock_active(vr)
    }
    /// Activates an output clock (the importer will see it with `fmi3GetClock`).
    pub fn activate_output_clock(&mut self, vr: u32) -> Result<(), ModelError> {
        self.values.activate_output_clock(vr)
    }
    /// A debug message of category `logEvents`.
    pub fn log_event(&self, message: &str) {
        self.logger.event(message);
    }
    /// A debug message of a model category (declared in the description).
    pub fn log(&self, category: &str, message: &str) {
        self.logger.log(abi::fmi3OK, category, message);
    }
    /// A warning.
    pub fn warn(&self, message: &str) {
        self.logger.warning(message);
    }
}

/// Result of [`FmuModel::update_discrete_states`] (spec 2.3.5,
/// `fmi3UpdateDiscreteStates`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DiscreteStatesUpdate {
    /// Another super-dense time step is needed.
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    /// The next time event, if known.
    pub next_event_time: Option<f64>,
}

/// Result of [`FmuModel::do_step`] (spec 4.2.4, `fmi3DoStep`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepResult {
    /// The FMU wants Event Mode (set automatically when an output clock ticked).
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    /// The model could not complete the step and left its state as it was at the
    /// step's start: the call returns `fmi3Discard` (`fmi2Discard`) with the last
    /// successful time = the step's start, and the instance stays usable (the
    /// importer may retry with a shorter step, read the outputs, or terminate).
    /// The model logs why (a warning) before it returns this.
    pub discard: bool,
}

/// A model behind the FMI layer. The layer calls it only in states where the
/// spec allows the corresponding FMI call, and always with validated values.
pub trait FmuModel: Sized + 'static {
    /// The variable table and metadata (called once per process).
    fn description() -> FmuDescription;

    /// Creates the model in `fmi3InstantiateCoSimulation` (spec 4.2.1); `values`
    /// holds the start values.
    fn instantiate(cx: &InstantiateContext<'_>) -> Result<Self, ModelError>;

    /// Computes outputs (and calculated parameters) from the current inputs,
    /// parameters and states, for the clocks active now. Called lazily before a
    /// `fmi3Get*`/`fmi3GetClock` after inputs changed. Must not change states.
    fn evaluate(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError>;

    /// Commits the discrete (clocked) states at the end of a super-dense time
    /// instant in Event Mode (spec 2.3.5). The layer then deactivates all clocks.
    fn update_discrete_states(
        &mut self,
        _cx: &mut Context<'_>,
    ) -> Result<DiscreteStatesUpdate, ModelError> {
        Ok(DiscreteStatesUpdate::default())
    }

    /// Called by `fmi3ExitInitializationMode` after a final `evaluate`.
    fn exit_initialization_mode(&mut self, _cx: &mut Context<'_>) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advances continuous-time behaviour from `cx.time` by `step_size`
    /// (spec 4.2.4). May activate output clocks.
    fn do_step(&mut self, cx: &mut Context<'_>, step_size: f64) -> Result<StepResult, ModelError>;

    /// The model's internal state as plain data: everything the model's future
    /// behaviour depends on beyond the table's variables (which the layer saves
    /// itself), of constant size, without scratch buffers. The layer copies it for
    /// `fmi3GetFMUState` and serialises it (MessagePack inside the layer's
    /// versioned, checksummed envelope, see [`snapshot`]) for
    /// `fmi3SerializeFMUState` (spec 2.2.7).
    type State: serde::Serialize + serde::de::DeserializeOwned + Clone + std::fmt::Debug + 'static;

    /// A copy of the model's state.
    fn get_state(&self) -> Self::State;

    /// Restores a state from [`FmuModel::get_state`] (possibly of another instance
    /// of the same FMU, after a serialise/de-serialise round trip). Validate what
    /// the type does not guarantee; on error the instance goes to the error state.
    fn set_state(&mut self, state: &Self::State) -> Result<(), ModelError>;

    /// Optional HTML page for the FMU's `documentation/index.html`.
    fn documentation_html() -> Option<String> {
        None
    }
}

/// Implemented by [`describe_fmu!`]: gives the layer the validated table of the
/// model type, built once per process (immutable).
pub trait Exported: FmuModel {
    /// The validated table, or why it is invalid (built on first use).
    fn info() -> Result<&'static ModelInfo, &'static TableError>;

    /// Frees the table built by [`Exported::info`] (the library's unload,
    /// [`unload`]); the next `info()` builds it again.
    ///
    /// # Safety
    /// No reference returned by `info()` may be used after this call.
    unsafe fn free_info();
}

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
///   `pub fn documentation_html() -> String`.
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

/// Emits every function of `fmi3Functions.h` as `#[unsafe(no_mangle)] extern
/// "C"` with the exact C signature, each delegating to [`ffi`] (which catches
/// panics), for a model type that has [`Exported`] (see [`describe_fmu!`]).
///
/// Invoke once, in the FMU's cdylib crate (whose lib name is the model
/// identifier): `fmi_layer::export_fmi3_functions!(model_crate::MyModel);`. Never
/// in a crate that another FMU's binary links: the symbols would collide.
#[macro_export]
macro_rules! export_fmi3_functions {
    ($m:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi3_exports {
            use super::*;
            use $crate::abi::*;
            use $crate::ffi;
            type M = $m;

            /// The library's destructor: frees the tables of this load
            /// (`fmi_layer::unload`) when no instance is alive.
            extern "C" fn unload_tables() {
                // SAFETY: at_unload runs it only with no instance alive, and
                // the library's code does not run after its unload.
                $crate::unload::at_unload(|| unsafe { <M as $crate::Exported>::free_info() });
            }
            $crate::__register_unload!(unload_tables);

            /// Every block on a list, returned to the system at the library's
            /// unload (`fmi_layer::unload::LoadAllocator`).
            #[global_allocator]
            static GLOBAL: $crate::unload::LoadAllocator = $crate::unload::LoadAllocator;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
                ffi::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                loggingOn: fmi3Boolean,
                nCategories: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                unsafe { ffi::set_debug_logging::<M>(instance, loggingOn, nCategories, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                let _ = (instanceName, instantiationToken, resourcePath, visible, loggingOn);
                ffi::refuse_instantiation(instanceEnvironment, logMessage, "Model Exchange")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                eventModeUsed: fmi3Boolean,
                earlyReturnAllowed: fmi3Boolean,
                requiredIntermediateVariables: *const fmi3ValueReference,
                nRequiredIntermediateVariables: usize,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                intermediateUpdate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                unsafe {
                    ffi::instantiate_co_simulation::<M>(
                        instanceName,
                        instantiationToken,
                        resourcePath,
                        visible,
                        loggingOn,
                        eventModeUsed,
                        earlyReturnAllowed,
                        requiredIntermediateVariables,
                        nRequiredIntermediateVariables,
                        instanceEnvironment,
                        logMessage,
                        intermediateUpdate,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                instanceName: fmi3String,
                instantiationToken: fmi3String,
                resourcePath: fmi3String,
                visible: fmi3Boolean,
                loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback,
                clockUpdate: fmi3ClockUpdateCallback,
                lockPreemption: fmi3LockPreemptionCallback,
                unlockPreemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                let _ = (
                    instanceName,
                    instantiationToken,
                    resourcePath,
                    visible,
                    loggingOn,
                    clockUpdate,
                    lockPreemption,
                    unlockPreemption,
                );
                ffi::refuse_instantiation(instanceEnvironment, logMessage, "Scheduled Execution")
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                unsafe { ffi::free_instance::<M>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                toleranceDefined: fmi3Boolean,
                tolerance: fmi3Float64,
                startTime: fmi3Float64,
                stopTimeDefined: fmi3Boolean,
                stopTime: fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    ffi::enter_initialization_mode::<M>(
                        instance,
                        toleranceDefined,
                        tolerance,
                        startTime,
                        stopTimeDefined,
                        stopTime,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::exit_initialization_mode::<M>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::enter_event_mode::<M>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::terminate::<M>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::reset::<M>(instance) }
            }

            $crate::__export_get_set!(
                fmi3GetFloat32, fmi3SetFloat32, fmi3Float32;
                fmi3GetFloat64, fmi3SetFloat64, fmi3Float64;
                fmi3GetInt8, fmi3SetInt8, fmi3Int8;
                fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8;
                fmi3GetInt16, fmi3SetInt16, fmi3Int16;
                fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16;
                fmi3GetInt32, fmi3SetInt32, fmi3Int32;
                fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32;
                fmi3GetInt64, fmi3SetInt64, fmi3Int64;
                fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64;
                fmi3GetBoolean, fmi3SetBoolean, fmi3Boolean
            );

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetString(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3String,
                nValues: usize,
            ) -> fmi3Status {
                unsafe { ffi::get_string::<M>(instance, valueReferences, nValueReferences, values, nValues) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                valueSizes: *mut usize,
                values: *mut fmi3Binary,
                nValues: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi::get_binary::<M>(instance, valueReferences, nValueReferences, valueSizes, values, nValues)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *mut fmi3Clock,
            ) -> fmi3Status {
                unsafe { ffi::get_clock::<M>(instance, valueReferences, nValueReferences, values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetString(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3String,
                nValues: usize,
            ) -> fmi3Status {
                unsafe { ffi::set_string::<M>(instance, valueReferences, nValueReferences, values, nValues) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                valueSizes: *const usize,
                values: *const fmi3Binary,
                nValues: usize,
            ) -> fmi3Status {
                unsafe {
                    ffi::set_binary::<M>(instance, valueReferences, nValueReferences, valueSizes, values, nValues)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                values: *const fmi3Clock,
            ) -> fmi3Status {
                unsafe { ffi::set_clock::<M>(instance, valueReferences, nValueReferences, values) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                instance: fmi3Instance,
                valueReference: fmi3ValueReference,
                nDependencies: *mut usize,
            ) -> fmi3Status {
                let _ = (valueReference, nDependencies);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies is false") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                instance: fmi3Instance,
                dependent: fmi3ValueReference,
                elementIndicesOfDependent: *mut usize,
                independents: *mut fmi3ValueReference,
                elementIndicesOfIndependents: *mut usize,
                dependencyKinds: *mut fmi3DependencyKind,
                nDependencies: usize,
            ) -> fmi3Status {
                let _ = (dependent, elementIndicesOfDependent, independents, elementIndicesOfIndependents, dependencyKinds, nDependencies);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetVariableDependencies", "providesPerElementDependencies is false") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { ffi::get_fmu_state::<M>(instance, FMUState) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
                unsafe { ffi::set_fmu_state::<M>(instance, FMUState) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
                unsafe { ffi::free_fmu_state::<M>(instance, FMUState) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                unsafe { ffi::serialized_fmu_state_size::<M>(instance, FMUState, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                FMUState: fmi3FMUState,
                serializedState: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                unsafe { ffi::serialize_fmu_state::<M>(instance, FMUState, serializedState, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                serializedState: *const fmi3Byte,
                size: usize,
                FMUState: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { ffi::deserialize_fmu_state::<M>(instance, serializedState, size, FMUState) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: usize,
                knowns: *const fmi3ValueReference,
                nKnowns: usize,
                seed: *const fmi3Float64,
                nSeed: usize,
                sensitivity: *mut fmi3Float64,
                nSensitivity: usize,
            ) -> fmi3Status {
                let _ = (unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                instance: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                nUnknowns: usize,
                knowns: *const fmi3ValueReference,
                nKnowns: usize,
                seed: *const fmi3Float64,
                nSeed: usize,
                sensitivity: *mut fmi3Float64,
                nSensitivity: usize,
            ) -> fmi3Status {
                let _ = (unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity, nSensitivity);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::unsupported::<M>(instance, "fmi3EnterConfigurationMode", "the FMU has no structural parameters") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::unsupported::<M>(instance, "fmi3ExitConfigurationMode", "the FMU has no structural parameters") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                intervals: *mut fmi3Float64,
                qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { ffi::get_interval_decimal::<M>(instance, valueReferences, nValueReferences, intervals, qualifiers) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                counters: *mut fmi3UInt64,
                resolutions: *mut fmi3UInt64,
                qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe {
                    ffi::get_interval_fraction::<M>(instance, valueReferences, nValueReferences, counters, resolutions, qualifiers)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { ffi::get_shift_decimal::<M>(instance, valueReferences, nValueReferences, shifts) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                counters: *mut fmi3UInt64,
                resolutions: *mut fmi3UInt64,
            ) -> fmi3Status {
                unsafe { ffi::get_shift_fraction::<M>(instance, valueReferences, nValueReferences, counters, resolutions) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                intervals: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { ffi::set_interval_decimal::<M>(instance, valueReferences, nValueReferences, intervals) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                counters: *const fmi3UInt64,
                resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { ffi::set_interval_fraction::<M>(instance, valueReferences, nValueReferences, counters, resolutions) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                shifts: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { ffi::set_shift_decimal::<M>(instance, valueReferences, nValueReferences, shifts) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                counters: *const fmi3UInt64,
                resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { ffi::set_shift_fraction::<M>(instance, valueReferences, nValueReferences, counters, resolutions) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::unsupported::<M>(instance, "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates is false") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                discreteStatesNeedUpdate: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                nextEventTimeDefined: *mut fmi3Boolean,
                nextEventTime: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    ffi::update_discrete_states::<M>(
                        instance,
                        discreteStatesNeedUpdate,
                        terminateSimulation,
                        nominalsOfContinuousStatesChanged,
                        valuesOfContinuousStatesChanged,
                        nextEventTimeDefined,
                        nextEventTime,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::unsupported::<M>(instance, "fmi3EnterContinuousTimeMode", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                enterEventMode: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                let _ = (noSetFMUStatePriorToCurrentPoint, enterEventMode, terminateSimulation);
                unsafe { ffi::unsupported::<M>(instance, "fmi3CompletedIntegratorStep", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
                let _ = time;
                unsafe { ffi::unsupported::<M>(instance, "fmi3SetTime", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                continuousStates: *const fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                let _ = (continuousStates, nContinuousStates);
                unsafe { ffi::unsupported::<M>(instance, "fmi3SetContinuousStates", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                instance: fmi3Instance,
                derivatives: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                let _ = (derivatives, nContinuousStates);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetContinuousStateDerivatives", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                instance: fmi3Instance,
                eventIndicators: *mut fmi3Float64,
                nEventIndicators: usize,
            ) -> fmi3Status {
                let _ = (eventIndicators, nEventIndicators);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetEventIndicators", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                instance: fmi3Instance,
                continuousStates: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                let _ = (continuousStates, nContinuousStates);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetContinuousStates", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                instance: fmi3Instance,
                nominals: *mut fmi3Float64,
                nContinuousStates: usize,
            ) -> fmi3Status {
                let _ = (nominals, nContinuousStates);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetNominalsOfContinuousStates", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: fmi3Instance,
                nEventIndicators: *mut usize,
            ) -> fmi3Status {
                let _ = nEventIndicators;
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetNumberOfEventIndicators", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: fmi3Instance,
                nContinuousStates: *mut usize,
            ) -> fmi3Status {
                let _ = nContinuousStates;
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetNumberOfContinuousStates", "Model Exchange is not supported") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { ffi::enter_step_mode::<M>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference,
                nValueReferences: usize,
                orders: *const fmi3Int32,
                values: *mut fmi3Float64,
                nValues: usize,
            ) -> fmi3Status {
                let _ = (valueReferences, nValueReferences, orders, values, nValues);
                unsafe { ffi::unsupported::<M>(instance, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0") }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                currentCommunicationPoint: fmi3Float64,
                communicationStepSize: fmi3Float64,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                eventHandlingNeeded: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                earlyReturn: *mut fmi3Boolean,
                lastSuccessfulTime: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    ffi::do_step::<M>(
                        instance,
                        currentCommunicationPoint,
                        communicationStepSize,
                        noSetFMUStatePriorToCurrentPoint,
                        eventHandlingNeeded,
                        terminateSimulation,
                        earlyReturn,
                        lastSuccessfulTime,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                instance: fmi3Instance,
                clockReference: fmi3ValueReference,
                activationTime: fmi3Float64,
            ) -> fmi3Status {
                let _ = (clockReference, activationTime);
                unsafe { ffi::unsupported::<M>(instance, "fmi3ActivateModelPartition", "Scheduled Execution is not supported") }
            }
        }
        pub use __fmi3_exports::*;
    };
}

/// Emits numeric get/set pairs; used by [`export_fmi3_functions!`].
#[doc(hidden)]
#[macro_export]
macro_rules! __export_get_set {
    ($($get:ident, $set:ident, $t:ty);*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            unsafe { ffi::get_numeric::<M, $t>(instance, stringify!($get), valueReferences, nValueReferences, values, nValues) }
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            unsafe { ffi::set_numeric::<M, $t>(instance, stringify!($set), valueReferences, nValueReferences, values, nValues) }
        }
    )*};
}
