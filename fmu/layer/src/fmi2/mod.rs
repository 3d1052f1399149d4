//! The FMI 2.0 Co-Simulation front end of the layer: every function of
//! `fmi2Functions.h`, over the same [`FmuModel`](crate::FmuModel), variable
//! table and version-neutral [`Core`](crate::core::Core) as the FMI 3.0 front
//! end, its sibling.
//!
//! # How it maps onto the core
//!
//! An FMI 2.0 instance ([`instance::Instance2`]) holds one core and the FMI 2.0
//! state machine (spec 4.2.4, one table of allowed states per function,
//! [`instance::Func2::allowed_states`]): `fmi2SetupExperiment` +
//! `fmi2EnterInitializationMode` start the core's experiment,
//! `fmi2ExitInitializationMode` ends its initialization, `fmi2DoStep` is one or
//! more steps and clock ticks of the core (`Core::step`, `Core::tick`). Get/set
//! address the core's value slots through the scalar view of [`table::Info2`]
//! (structured names, `1000 · vr + element` value references). The C boundary
//! (handle check, panic containment, argument checks, the FMU-state
//! functions) is the one of `crate::boundary`.
//!
//! # Clocks: the FMU samples internally
//!
//! FMI 2.0 has no clocks. An FMU whose table has periodic input clocks runs their
//! ticks inside `fmi2DoStep(t, h)`: every tick `t_k = t_0 + shift + k · T` with
//! `t ≤ t_k < t + h` is one tick of the core (all periodic input clocks due at
//! `t_k`, and every triggered input clock, are activated, the model's
//! `update_discrete_states` commits the tick), between the ticks the model steps to the next tick, and
//! after the last tick to `t + h`. The inputs a tick reads are the values set
//! before `fmi2DoStep`; clocked outputs hold the value of the last tick. So:
//! - step size `h = T`: one tick per step, at its start (`t_k = t`);
//! - `h = n · T`: `n` ticks with the same inputs (the master cannot update them
//!   between the ticks), outputs of the last one;
//! - `h = T / n`: a tick every `n`-th step, outputs held in between;
//! - any other `h`: the ticks inside each step, at their exact times.
//!
//! The outputs after `fmi2ExitInitializationMode` preview the tick at `t_0`,
//! computed from the inputs set in Initialization Mode and then taken back (the
//! state is restored; `fmi2DoStep(t_0)` runs the tick again and commits it), so
//! that a Jacobi master's first plant step gets a real output instead of the
//! start values.
//!
//! # Everything else
//!
//! The state machine of FMI 2.0 Co-Simulation (spec 4.2.4: instantiated,
//! initializationMode, slaveInitialized, terminated, error, fatal); get/set checks
//! (NULL arrays, unknown value references, type, causality/variability per state,
//! NaN and ranges through the same checks as FMI 3, Booleans other than
//! `fmi2True`/`fmi2False`); FMU state (get/set/free/serialize) over the core's
//! snapshot with the FMI 2 front end's own header; logging through the variadic
//! `fmi2CallbackLogger` (the message passed as a `%s` argument, never as the
//! format); panics caught at every entry point (`fmi2Error`, instance in the error
//! state). Model Exchange functions exist and return `fmi2Error`.

pub mod abi;
pub mod ffi;
pub mod instance;
mod sampler;
pub mod table;

pub use table::{Exported2, Info2, Kind, Scalar2, build_info2};

/// Declares the FMI 2.0 view of a model type: `impl Exported2` (the scalar
/// table, built once) and `pub fn model_description_xml_fmi2() -> String`.
/// Invoke in the model crate (beside [`crate::describe_fmu!`]).
#[macro_export]
macro_rules! impl_fmi2 {
    ($model:ty) => {
        const _: () = {
            /// Built on first use, freed when the library is unloaded (`fmi_layer::unload`).
            static INFO2: $crate::unload::LoadCell<
                ::std::result::Result<$crate::fmi2::Info2, ::std::string::String>,
            > = $crate::unload::LoadCell::new();

            impl $crate::fmi2::Exported2 for $model {
                fn info2() -> ::std::result::Result<
                    &'static $crate::fmi2::Info2,
                    &'static ::std::string::String,
                > {
                    INFO2
                        .get_or_init(|| $crate::fmi2::build_info2::<$model>())
                        .as_ref()
                }

                unsafe fn free_info2() {
                    // SAFETY: forwarded contract. The scalar view refers to the
                    // FMI 3 table: it goes first.
                    unsafe {
                        INFO2.free();
                        <$model as $crate::Exported>::free_info();
                    }
                }
            }
        };

        /// The FMI 2.0 `modelDescription.xml` of the FMI 2.0 build.
        ///
        /// # Panics
        /// If the variable table has no FMI 2.0 view (a build-time error).
        pub fn model_description_xml_fmi2() -> ::std::string::String {
            match <$model as $crate::fmi2::Exported2>::info2() {
                Ok(i) => i.xml.clone(),
                Err(e) => panic!("no FMI 2.0 view of the variable table: {e}"),
            }
        }
    };
}

/// Emits every function of `fmi2Functions.h` for a model type that has
/// [`Exported2`] (see [`crate::impl_fmi2!`]); invoke once in the FMI 2.0 cdylib crate (a few lines over the model crate).
#[macro_export]
macro_rules! export_fmi2_functions {
    ($m:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            use super::*;
            use $crate::fmi2::abi::*;
            use $crate::fmi2::ffi;
            type M = $m;

            /// The library's destructor: frees the tables of this load
            /// (`fmi_layer::unload`) when no instance is alive.
            extern "C" fn unload_tables() {
                // SAFETY: at_unload runs it only with no instance alive, and
                // the library's code does not run after its unload.
                $crate::unload::at_unload(|| unsafe {
                    <M as $crate::fmi2::Exported2>::free_info2()
                });
            }
            $crate::__register_unload!(unload_tables);

            /// Every block on a list, returned to the system at the library's
            /// unload (`fmi_layer::unload::LoadAllocator`).
            #[global_allocator]
            static GLOBAL: $crate::unload::LoadAllocator = $crate::unload::LoadAllocator;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                ffi::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                ffi::get_version()
            }
            $crate::__fmi2_symbols! {
                fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status = set_debug_logging;
                fmi2Instantiate(instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String, fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, loggingOn: fmi2Boolean) -> fmi2Component = instantiate;
                fmi2FreeInstance(c: fmi2Component) = free_instance;
                fmi2SetupExperiment(c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real, startTime: fmi2Real, stopTimeDefined: fmi2Boolean, stopTime: fmi2Real) -> fmi2Status = setup_experiment;
                fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status = enter_initialization_mode;
                fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status = exit_initialization_mode;
                fmi2Terminate(c: fmi2Component) -> fmi2Status = terminate;
                fmi2Reset(c: fmi2Component) -> fmi2Status = reset;
                fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status = get_real;
                fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status = get_integer;
                fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) -> fmi2Status = get_boolean;
                fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status = get_string;
                fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status = set_real;
                fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status = set_integer;
                fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) -> fmi2Status = set_boolean;
                fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status = set_string;
                fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status = get_fmu_state;
                fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status = set_fmu_state;
                fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status = free_fmu_state;
                fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status = serialized_fmu_state_size;
                fmi2SerializeFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize) -> fmi2Status = serialize_fmu_state;
                fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) -> fmi2Status = deserialize_fmu_state;
                fmi2DoStep(c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real, noSetFMUStatePriorToCurrentPoint: fmi2Boolean) -> fmi2Status = do_step;
                fmi2CancelStep(c: fmi2Component) -> fmi2Status = cancel_step;
                fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status = get_status;
                fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status = get_real_status;
                fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status = get_boolean_status;
            }
            $crate::__fmi2_unsupported! {
                fmi2GetDirectionalDerivative(c: fmi2Component, vUnknown_ref: *const fmi2ValueReference, nUnknown: usize, vKnown_ref: *const fmi2ValueReference, nKnown: usize, dvKnown: *const fmi2Real, dvUnknown: *mut fmi2Real) => "providesDirectionalDerivative is false";
                fmi2EnterEventMode(c: fmi2Component) => "Model Exchange is not supported";
                fmi2NewDiscreteStates(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) => "Model Exchange is not supported";
                fmi2EnterContinuousTimeMode(c: fmi2Component) => "Model Exchange is not supported";
                fmi2CompletedIntegratorStep(c: fmi2Component, noSetFMUStatePriorToCurrentPoint: fmi2Boolean, enterEventMode: *mut fmi2Boolean, terminateSimulation: *mut fmi2Boolean) => "Model Exchange is not supported";
                fmi2SetTime(c: fmi2Component, time: fmi2Real) => "Model Exchange is not supported";
                fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) => "Model Exchange is not supported";
                fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) => "Model Exchange is not supported";
                fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) => "Model Exchange is not supported";
                fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) => "Model Exchange is not supported";
                fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) => "Model Exchange is not supported";
                fmi2SetRealInputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *const fmi2Real) => "canInterpolateInputs is false";
                fmi2GetRealOutputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, order: *const fmi2Integer, value: *mut fmi2Real) => "maxOutputDerivativeOrder is 0";
                fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) => "no Integer status is defined";
                fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) => "fmi2PendingStatus: steps are never pending";
            }
        }
        pub use __fmi2_exports::*;
    };
}

/// Emits `fmi2*` symbols that call the function of the same name in
/// `fmi_layer::fmi2::ffi`; used by [`export_fmi2_functions!`].
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_symbols {
    ($($name:ident($($a:ident: $t:ty),*) $(-> $r:ty)? = $body:ident;)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($a: $t),*) $(-> $r)? {
            unsafe { ffi::$body::<M>($($a),*) }
        }
    )*};
}

/// Emits `fmi2*` symbols of functions this FMU does not provide: `fmi2Error`
/// with a log line saying why; used by [`export_fmi2_functions!`].
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_unsupported {
    ($($name:ident(c: fmi2Component $(, $a:ident: $t:ty)*) => $why:literal;)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component $(, $a: $t)*) -> fmi2Status {
            let _ = ($($a,)*);
            unsafe { ffi::unsupported::<M>(c, stringify!($name), $why) }
        }
    )*};
}
