//! The FMI 3.0 export macro: every symbol of `fmi3Functions.h` for one model
//! type, each a call of the function of the same name in [`super::ffi`].

/// Emits every function of `fmi3Functions.h` as `#[unsafe(no_mangle)] extern
/// "C"` with the exact C signature, each delegating to [`super::ffi`] (which catches
/// panics), for a model type that has [`crate::Exported`] (see [`crate::describe_fmu!`]).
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
            use $crate::fmi3::ffi;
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

/// Emits numeric get/set pairs; used by [`crate::export_fmi3_functions!`].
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
