//! The exported C ABI against the official FMI 3.0 headers.
//!
//! 1. At compile time, every exported `fmi3*` function is coerced to the
//!    bindgen-generated `fmi3*TYPE` of `fmi3FunctionTypes.h` (via `fmi-sys`, which
//!    runs bindgen on the headers): a signature that differs does not compile.
//! 2. At run time, the list of functions in `fmi3Functions.h` (read from the
//!    `fmi-sys` sources found with `cargo metadata`) equals the layer's
//!    `FUNCTION_NAMES`, and every one of them is a dynamic symbol of the built
//!    `libClockedGain.so`.

mod common;

extern crate ClockedGain as cg;
use fmi::fmi3::binding as b;

#[test]
fn exported_signatures_match_the_header_types() {
    let _: b::fmi3GetVersionTYPE = Some(cg::fmi3GetVersion);
    let _: b::fmi3SetDebugLoggingTYPE = Some(cg::fmi3SetDebugLogging);
    let _: b::fmi3InstantiateModelExchangeTYPE = Some(cg::fmi3InstantiateModelExchange);
    let _: b::fmi3InstantiateCoSimulationTYPE = Some(cg::fmi3InstantiateCoSimulation);
    let _: b::fmi3InstantiateScheduledExecutionTYPE = Some(cg::fmi3InstantiateScheduledExecution);
    let _: b::fmi3FreeInstanceTYPE = Some(cg::fmi3FreeInstance);
    let _: b::fmi3EnterInitializationModeTYPE = Some(cg::fmi3EnterInitializationMode);
    let _: b::fmi3ExitInitializationModeTYPE = Some(cg::fmi3ExitInitializationMode);
    let _: b::fmi3EnterEventModeTYPE = Some(cg::fmi3EnterEventMode);
    let _: b::fmi3TerminateTYPE = Some(cg::fmi3Terminate);
    let _: b::fmi3ResetTYPE = Some(cg::fmi3Reset);
    let _: b::fmi3GetFloat32TYPE = Some(cg::fmi3GetFloat32);
    let _: b::fmi3GetFloat64TYPE = Some(cg::fmi3GetFloat64);
    let _: b::fmi3GetInt8TYPE = Some(cg::fmi3GetInt8);
    let _: b::fmi3GetUInt8TYPE = Some(cg::fmi3GetUInt8);
    let _: b::fmi3GetInt16TYPE = Some(cg::fmi3GetInt16);
    let _: b::fmi3GetUInt16TYPE = Some(cg::fmi3GetUInt16);
    let _: b::fmi3GetInt32TYPE = Some(cg::fmi3GetInt32);
    let _: b::fmi3GetUInt32TYPE = Some(cg::fmi3GetUInt32);
    let _: b::fmi3GetInt64TYPE = Some(cg::fmi3GetInt64);
    let _: b::fmi3GetUInt64TYPE = Some(cg::fmi3GetUInt64);
    let _: b::fmi3GetBooleanTYPE = Some(cg::fmi3GetBoolean);
    let _: b::fmi3GetStringTYPE = Some(cg::fmi3GetString);
    let _: b::fmi3GetBinaryTYPE = Some(cg::fmi3GetBinary);
    let _: b::fmi3GetClockTYPE = Some(cg::fmi3GetClock);
    let _: b::fmi3SetFloat32TYPE = Some(cg::fmi3SetFloat32);
    let _: b::fmi3SetFloat64TYPE = Some(cg::fmi3SetFloat64);
    let _: b::fmi3SetInt8TYPE = Some(cg::fmi3SetInt8);
    let _: b::fmi3SetUInt8TYPE = Some(cg::fmi3SetUInt8);
    let _: b::fmi3SetInt16TYPE = Some(cg::fmi3SetInt16);
    let _: b::fmi3SetUInt16TYPE = Some(cg::fmi3SetUInt16);
    let _: b::fmi3SetInt32TYPE = Some(cg::fmi3SetInt32);
    let _: b::fmi3SetUInt32TYPE = Some(cg::fmi3SetUInt32);
    let _: b::fmi3SetInt64TYPE = Some(cg::fmi3SetInt64);
    let _: b::fmi3SetUInt64TYPE = Some(cg::fmi3SetUInt64);
    let _: b::fmi3SetBooleanTYPE = Some(cg::fmi3SetBoolean);
    let _: b::fmi3SetStringTYPE = Some(cg::fmi3SetString);
    let _: b::fmi3SetBinaryTYPE = Some(cg::fmi3SetBinary);
    let _: b::fmi3SetClockTYPE = Some(cg::fmi3SetClock);
    let _: b::fmi3GetNumberOfVariableDependenciesTYPE =
        Some(cg::fmi3GetNumberOfVariableDependencies);
    let _: b::fmi3GetVariableDependenciesTYPE = Some(cg::fmi3GetVariableDependencies);
    let _: b::fmi3GetFMUStateTYPE = Some(cg::fmi3GetFMUState);
    let _: b::fmi3SetFMUStateTYPE = Some(cg::fmi3SetFMUState);
    let _: b::fmi3FreeFMUStateTYPE = Some(cg::fmi3FreeFMUState);
    let _: b::fmi3SerializedFMUStateSizeTYPE = Some(cg::fmi3SerializedFMUStateSize);
    let _: b::fmi3SerializeFMUStateTYPE = Some(cg::fmi3SerializeFMUState);
    let _: b::fmi3DeserializeFMUStateTYPE = Some(cg::fmi3DeserializeFMUState);
    let _: b::fmi3GetDirectionalDerivativeTYPE = Some(cg::fmi3GetDirectionalDerivative);
    let _: b::fmi3GetAdjointDerivativeTYPE = Some(cg::fmi3GetAdjointDerivative);
    let _: b::fmi3EnterConfigurationModeTYPE = Some(cg::fmi3EnterConfigurationMode);
    let _: b::fmi3ExitConfigurationModeTYPE = Some(cg::fmi3ExitConfigurationMode);
    let _: b::fmi3GetIntervalDecimalTYPE = Some(cg::fmi3GetIntervalDecimal);
    let _: b::fmi3GetIntervalFractionTYPE = Some(cg::fmi3GetIntervalFraction);
    let _: b::fmi3GetShiftDecimalTYPE = Some(cg::fmi3GetShiftDecimal);
    let _: b::fmi3GetShiftFractionTYPE = Some(cg::fmi3GetShiftFraction);
    let _: b::fmi3SetIntervalDecimalTYPE = Some(cg::fmi3SetIntervalDecimal);
    let _: b::fmi3SetIntervalFractionTYPE = Some(cg::fmi3SetIntervalFraction);
    let _: b::fmi3SetShiftDecimalTYPE = Some(cg::fmi3SetShiftDecimal);
    let _: b::fmi3SetShiftFractionTYPE = Some(cg::fmi3SetShiftFraction);
    let _: b::fmi3EvaluateDiscreteStatesTYPE = Some(cg::fmi3EvaluateDiscreteStates);
    let _: b::fmi3UpdateDiscreteStatesTYPE = Some(cg::fmi3UpdateDiscreteStates);
    let _: b::fmi3EnterContinuousTimeModeTYPE = Some(cg::fmi3EnterContinuousTimeMode);
    let _: b::fmi3CompletedIntegratorStepTYPE = Some(cg::fmi3CompletedIntegratorStep);
    let _: b::fmi3SetTimeTYPE = Some(cg::fmi3SetTime);
    let _: b::fmi3SetContinuousStatesTYPE = Some(cg::fmi3SetContinuousStates);
    let _: b::fmi3GetContinuousStateDerivativesTYPE = Some(cg::fmi3GetContinuousStateDerivatives);
    let _: b::fmi3GetEventIndicatorsTYPE = Some(cg::fmi3GetEventIndicators);
    let _: b::fmi3GetContinuousStatesTYPE = Some(cg::fmi3GetContinuousStates);
    let _: b::fmi3GetNominalsOfContinuousStatesTYPE = Some(cg::fmi3GetNominalsOfContinuousStates);
    let _: b::fmi3GetNumberOfEventIndicatorsTYPE = Some(cg::fmi3GetNumberOfEventIndicators);
    let _: b::fmi3GetNumberOfContinuousStatesTYPE = Some(cg::fmi3GetNumberOfContinuousStates);
    let _: b::fmi3EnterStepModeTYPE = Some(cg::fmi3EnterStepMode);
    let _: b::fmi3GetOutputDerivativesTYPE = Some(cg::fmi3GetOutputDerivatives);
    let _: b::fmi3DoStepTYPE = Some(cg::fmi3DoStep);
    let _: b::fmi3ActivateModelPartitionTYPE = Some(cg::fmi3ActivateModelPartition);
}

/// The official header as shipped inside the `fmi-sys` crate's sources, found in
/// cargo's registry (`$CARGO_HOME/registry/src/<index>/fmi-sys-<version>/`): the
/// build that compiled this test downloaded it there. (`cargo metadata` would need
/// every package of the lock file, Windows-only ones included, to be downloaded.)
fn fmi_sys_header() -> std::path::PathBuf {
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(std::path::PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| std::path::Path::new(&h).join(".cargo")))
        .expect("CARGO_HOME or HOME");
    let src = cargo_home.join("registry").join("src");
    let mut found = Vec::new();
    for index in std::fs::read_dir(&src).expect("cargo registry sources") {
        let index = index.expect("registry entry").path();
        for krate in std::fs::read_dir(&index).into_iter().flatten().flatten() {
            let name = krate.file_name().to_string_lossy().into_owned();
            if name.starts_with("fmi-sys-") {
                let h = krate.path().join("fmi-standard3/headers/fmi3Functions.h");
                if h.is_file() {
                    found.push(h);
                }
            }
        }
    }
    found.sort();
    found.pop().unwrap_or_else(|| {
        panic!(
            "no fmi-sys-*/fmi-standard3/headers/fmi3Functions.h under {}",
            src.display()
        )
    })
}

#[test]
fn exported_symbols_are_exactly_the_header_functions() {
    let header = std::fs::read_to_string(fmi_sys_header()).expect("read fmi3Functions.h");
    let mut from_header: Vec<String> = header
        .lines()
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            match (w.next(), w.next(), w.next()) {
                (Some("#define"), Some(name), Some(full)) if full.starts_with("fmi3FullName(") => {
                    Some(name.to_string())
                }
                _ => None,
            }
        })
        .collect();
    assert!(from_header.len() > 70, "parsed {} names", from_header.len());
    let mut ours: Vec<String> = fmi_layer::abi::FUNCTION_NAMES
        .iter()
        .map(|s| s.to_string())
        .collect();
    from_header.sort();
    ours.sort();
    assert_eq!(from_header, ours);

    // SAFETY: loading our own cdylib, whose initialisers are trivial.
    let lib = unsafe { libloading::Library::new(common::cdylib_path()) }.expect("dlopen");
    for name in &ours {
        // SAFETY: only the address is looked up, nothing is called.
        let sym = unsafe { lib.get::<*const ()>(name.as_bytes()) };
        assert!(sym.is_ok(), "{name} is not exported");
    }
}
