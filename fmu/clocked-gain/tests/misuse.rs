//! Misuse: every exported function in every mode with NULL pointers, wrong sizes,
//! unknown value references and non-finite values. The host survives every call,
//! each returns the status the spec requires (fmi3Error for a bad call, which
//! changes nothing; spec 2.3), and every NULL from fmi3Instantiate* is explained
//! in the log.

use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

extern crate ClockedGain as cg;
use cg::*;
use fmi_layer::abi::*;

type Log = Mutex<Vec<(fmi3Status, String, String)>>;

unsafe extern "C" fn log_cb(
    env: *mut c_void,
    status: fmi3Status,
    cat: fmi3String,
    msg: fmi3String,
) {
    // SAFETY: env is the &Log passed at instantiation; strings are NUL-terminated.
    unsafe {
        let log = &*(env as *const Log);
        let c = CStr::from_ptr(cat).to_string_lossy().into_owned();
        let m = CStr::from_ptr(msg).to_string_lossy().into_owned();
        log.lock().expect("log").push((status, c, m));
    }
}

fn env(log: &Log) -> *mut c_void {
    log as *const Log as *mut c_void
}

fn token() -> CString {
    CString::new(instantiation_token()).expect("token")
}

fn instantiate(log: &Log, event_mode: bool) -> fmi3Instance {
    let name = c"misuse";
    let tok = token();
    // SAFETY: valid strings and callback.
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            tok.as_ptr(),
            null(),
            false,
            true,
            event_mode,
            false,
            null(),
            0,
            env(log),
            Some(log_cb),
            None,
        )
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum State {
    Instantiated,
    Init,
    Event,
    Step,
    Terminated,
    Error,
}

const ALL: [State; 6] = [
    State::Instantiated,
    State::Init,
    State::Event,
    State::Step,
    State::Terminated,
    State::Error,
];

/// An instance driven into `state` by legal calls.
fn in_state(log: &Log, state: State) -> fmi3Instance {
    let i = instantiate(log, true);
    assert!(!i.is_null());
    // SAFETY: i is a live instance.
    unsafe {
        if state == State::Instantiated {
            return i;
        }
        assert_eq!(
            fmi3EnterInitializationMode(i, false, 0.0, 0.0, true, 1.0),
            fmi3OK
        );
        if state == State::Init {
            return i;
        }
        if state == State::Error {
            // test hook: the model returns an error at its next evaluation
            let s = c"error";
            assert_eq!(fmi3SetString(i, &vr::LABEL, 1, &s.as_ptr(), 1), fmi3OK);
            let mut x = 0.0;
            assert_eq!(fmi3GetFloat64(i, &vr::SAMPLE_RATE, 1, &mut x, 1), fmi3Error);
            return i;
        }
        assert_eq!(fmi3ExitInitializationMode(i), fmi3OK);
        if state == State::Event {
            return i;
        }
        assert_eq!(fmi3EnterStepMode(i), fmi3OK);
        if state == State::Step {
            return i;
        }
        assert_eq!(fmi3Terminate(i), fmi3OK);
        i
    }
}

/// Calls every exported function with bad arguments; all must fail with
/// fmi3Error (never crash, never fmi3OK).
unsafe fn bad_calls(i: fmi3Instance) -> Vec<(&'static str, fmi3Status)> {
    let mut r = Vec::new();
    let unknown: [u32; 1] = [9999];
    let mut f64s = [0.0f64; 8];
    let mut u64s = [0u64; 8];
    let mut quals = [0 as fmi3IntervalQualifier; 8];
    let mut bools = [false; 8];
    let mut sizes = [0usize; 8];
    let mut bins = [null::<u8>(); 8];
    let mut strs = [null::<c_char>(); 8];
    let nan = [f64::NAN; 3];
    macro_rules! call {
        ($name:literal, $e:expr) => {
            r.push(($name, $e));
        };
    }
    // SAFETY: every pointer is either NULL (with the length the test wants the
    // FMU to reject) or valid for the stated length.
    unsafe {
        call!(
            "fmi3GetFloat64 null vrs",
            fmi3GetFloat64(i, null(), 1, f64s.as_mut_ptr(), 1)
        );
        call!(
            "fmi3GetFloat64 null values",
            fmi3GetFloat64(i, &vr::Y_HELD, 1, null_mut(), 3)
        );
        call!(
            "fmi3GetFloat64 wrong size",
            fmi3GetFloat64(i, &vr::Y_HELD, 1, f64s.as_mut_ptr(), 2)
        );
        call!(
            "fmi3GetFloat64 unknown vr",
            fmi3GetFloat64(i, unknown.as_ptr(), 1, f64s.as_mut_ptr(), 1)
        );
        call!(
            "fmi3GetFloat64 wrong type",
            fmi3GetFloat64(i, &vr::TICK_COUNT, 1, f64s.as_mut_ptr(), 1)
        );
        call!(
            "fmi3SetFloat64 NaN",
            fmi3SetFloat64(i, &vr::GAIN, 1, nan.as_ptr(), 1)
        );
        call!(
            "fmi3SetFloat64 wrong size",
            fmi3SetFloat64(i, &vr::U, 1, f64s.as_ptr(), 2)
        );
        call!(
            "fmi3SetFloat64 output",
            fmi3SetFloat64(i, &vr::Y_HELD, 1, f64s.as_ptr(), 3)
        );
        call!(
            "fmi3SetFloat64 out of range",
            fmi3SetFloat64(i, &vr::SAMPLE_PERIOD, 1, [-1.0].as_ptr(), 1)
        );
        call!(
            "fmi3GetFloat32",
            fmi3GetFloat32(i, &vr::GAIN, 1, [0f32].as_mut_ptr(), 1)
        );
        call!(
            "fmi3SetFloat32",
            fmi3SetFloat32(i, &vr::GAIN, 1, [0f32].as_ptr(), 1)
        );
        call!(
            "fmi3GetInt8",
            fmi3GetInt8(i, unknown.as_ptr(), 1, [0i8].as_mut_ptr(), 1)
        );
        call!(
            "fmi3SetInt8",
            fmi3SetInt8(i, unknown.as_ptr(), 1, [0i8].as_ptr(), 1)
        );
        call!(
            "fmi3GetUInt8",
            fmi3GetUInt8(i, unknown.as_ptr(), 1, [0u8].as_mut_ptr(), 1)
        );
        call!(
            "fmi3SetUInt8",
            fmi3SetUInt8(i, unknown.as_ptr(), 1, [0u8].as_ptr(), 1)
        );
        call!(
            "fmi3GetInt16",
            fmi3GetInt16(i, unknown.as_ptr(), 1, [0i16].as_mut_ptr(), 1)
        );
        call!(
            "fmi3SetInt16",
            fmi3SetInt16(i, unknown.as_ptr(), 1, [0i16].as_ptr(), 1)
        );
        call!(
            "fmi3GetUInt16",
            fmi3GetUInt16(i, unknown.as_ptr(), 1, [0u16].as_mut_ptr(), 1)
        );
        call!(
            "fmi3SetUInt16",
            fmi3SetUInt16(i, unknown.as_ptr(), 1, [0u16].as_ptr(), 1)
        );
        call!(
            "fmi3GetInt32 unknown",
            fmi3GetInt32(i, unknown.as_ptr(), 1, [0i32].as_mut_ptr(), 1)
        );
        call!(
            "fmi3SetInt32 output",
            fmi3SetInt32(i, &vr::TRIGGER_COUNT, 1, [1i32].as_ptr(), 1)
        );
        call!(
            "fmi3GetUInt32",
            fmi3GetUInt32(i, unknown.as_ptr(), 1, [0u32].as_mut_ptr(), 1)
        );
        call!(
            "fmi3SetUInt32",
            fmi3SetUInt32(i, unknown.as_ptr(), 1, [0u32].as_ptr(), 1)
        );
        call!(
            "fmi3GetInt64 size",
            fmi3GetInt64(i, &vr::MODE, 1, [0i64; 2].as_mut_ptr(), 2)
        );
        call!(
            "fmi3SetInt64 not an item",
            fmi3SetInt64(i, &vr::MODE, 1, [99i64].as_ptr(), 1)
        );
        call!(
            "fmi3GetUInt64 null",
            fmi3GetUInt64(i, &vr::TICK_COUNT, 1, null_mut(), 1)
        );
        call!(
            "fmi3SetUInt64 output",
            fmi3SetUInt64(i, &vr::TICK_COUNT, 1, u64s.as_ptr(), 1)
        );
        call!(
            "fmi3GetBoolean unknown",
            fmi3GetBoolean(i, unknown.as_ptr(), 1, bools.as_mut_ptr(), 1)
        );
        let bad_bool = [7u8];
        call!(
            "fmi3SetBoolean invalid byte",
            fmi3SetBoolean(i, &vr::ENABLE, 1, bad_bool.as_ptr().cast(), 1)
        );
        call!(
            "fmi3GetString null",
            fmi3GetString(i, &vr::LABEL, 1, null_mut(), 1)
        );
        call!(
            "fmi3GetString size",
            fmi3GetString(i, &vr::LABEL, 1, strs.as_mut_ptr(), 2)
        );
        let null_str: [fmi3String; 1] = [null()];
        call!(
            "fmi3SetString null string",
            fmi3SetString(i, &vr::LABEL, 1, null_str.as_ptr(), 1)
        );
        call!(
            "fmi3GetBinary null sizes",
            fmi3GetBinary(i, &vr::FRAME_OUT, 1, null_mut(), bins.as_mut_ptr(), 1)
        );
        call!(
            "fmi3GetBinary unknown",
            fmi3GetBinary(
                i,
                unknown.as_ptr(),
                1,
                sizes.as_mut_ptr(),
                bins.as_mut_ptr(),
                1
            )
        );
        let big = [0u8; 9];
        let bp: [fmi3Binary; 1] = [big.as_ptr()];
        call!(
            "fmi3SetBinary too big",
            fmi3SetBinary(i, &vr::FRAME_IN, 1, [9usize].as_ptr(), bp.as_ptr(), 1)
        );
        call!(
            "fmi3SetBinary null data",
            fmi3SetBinary(
                i,
                &vr::FRAME_IN,
                1,
                [4usize].as_ptr(),
                [null::<u8>()].as_ptr(),
                1
            )
        );
        call!(
            "fmi3GetClock null",
            fmi3GetClock(i, &vr::THRESHOLD_CLOCK, 1, null_mut())
        );
        call!(
            "fmi3GetClock not a clock",
            fmi3GetClock(i, &vr::GAIN, 1, bools.as_mut_ptr())
        );
        call!(
            "fmi3SetClock output clock",
            fmi3SetClock(i, &vr::THRESHOLD_CLOCK, 1, [true].as_ptr())
        );
        call!(
            "fmi3SetClock invalid byte",
            fmi3SetClock(i, &vr::SAMPLE_CLOCK, 1, [3u8].as_ptr().cast())
        );
        call!(
            "fmi3GetNumberOfVariableDependencies",
            fmi3GetNumberOfVariableDependencies(i, vr::Y, sizes.as_mut_ptr())
        );
        call!(
            "fmi3GetVariableDependencies",
            fmi3GetVariableDependencies(
                i,
                vr::Y,
                sizes.as_mut_ptr(),
                null_mut(),
                null_mut(),
                null_mut(),
                0
            )
        );
        call!("fmi3GetFMUState null", fmi3GetFMUState(i, null_mut()));
        call!(
            "fmi3SetFMUState foreign",
            fmi3SetFMUState(i, 0x1000 as fmi3FMUState)
        );
        call!("fmi3SetFMUState null", fmi3SetFMUState(i, null_mut()));
        call!("fmi3FreeFMUState null", fmi3FreeFMUState(i, null_mut()));
        let mut foreign = 0x2000 as fmi3FMUState;
        call!(
            "fmi3FreeFMUState foreign",
            fmi3FreeFMUState(i, &mut foreign)
        );
        call!(
            "fmi3SerializedFMUStateSize foreign",
            fmi3SerializedFMUStateSize(i, 0x1000 as fmi3FMUState, sizes.as_mut_ptr())
        );
        call!(
            "fmi3SerializeFMUState foreign",
            fmi3SerializeFMUState(i, 0x1000 as fmi3FMUState, [0u8; 4].as_mut_ptr(), 4)
        );
        let mut st: fmi3FMUState = null_mut();
        call!(
            "fmi3DeserializeFMUState garbage",
            fmi3DeserializeFMUState(i, b"garbage!garbage!".as_ptr(), 16, &mut st)
        );
        call!(
            "fmi3DeserializeFMUState null",
            fmi3DeserializeFMUState(i, null(), 16, &mut st)
        );
        call!(
            "fmi3GetDirectionalDerivative",
            fmi3GetDirectionalDerivative(
                i,
                &vr::Y,
                1,
                &vr::U,
                1,
                f64s.as_ptr(),
                1,
                f64s.as_mut_ptr(),
                1
            )
        );
        call!(
            "fmi3GetAdjointDerivative",
            fmi3GetAdjointDerivative(
                i,
                &vr::Y,
                1,
                &vr::U,
                1,
                f64s.as_ptr(),
                1,
                f64s.as_mut_ptr(),
                1
            )
        );
        call!("fmi3EnterConfigurationMode", fmi3EnterConfigurationMode(i));
        call!("fmi3ExitConfigurationMode", fmi3ExitConfigurationMode(i));
        call!(
            "fmi3GetIntervalDecimal triggered",
            fmi3GetIntervalDecimal(
                i,
                &vr::TRIGGER_CLOCK,
                1,
                f64s.as_mut_ptr(),
                quals.as_mut_ptr()
            )
        );
        call!(
            "fmi3GetIntervalDecimal null",
            fmi3GetIntervalDecimal(i, &vr::SAMPLE_CLOCK, 1, null_mut(), quals.as_mut_ptr())
        );
        call!(
            "fmi3GetIntervalFraction triggered",
            fmi3GetIntervalFraction(
                i,
                &vr::TRIGGER_CLOCK,
                1,
                u64s.as_mut_ptr(),
                u64s.as_mut_ptr(),
                quals.as_mut_ptr()
            )
        );
        call!(
            "fmi3GetShiftDecimal not a clock",
            fmi3GetShiftDecimal(i, &vr::GAIN, 1, f64s.as_mut_ptr())
        );
        call!(
            "fmi3GetShiftFraction triggered",
            fmi3GetShiftFraction(
                i,
                &vr::TRIGGER_CLOCK,
                1,
                u64s.as_mut_ptr(),
                u64s.as_mut_ptr()
            )
        );
        call!(
            "fmi3SetIntervalDecimal NaN",
            fmi3SetIntervalDecimal(i, &vr::SAMPLE_CLOCK, 1, nan.as_ptr())
        );
        call!(
            "fmi3SetIntervalFraction resolution 0",
            fmi3SetIntervalFraction(i, &vr::SAMPLE_CLOCK, 1, [1u64].as_ptr(), [0u64].as_ptr())
        );
        call!(
            "fmi3SetShiftDecimal negative",
            fmi3SetShiftDecimal(i, &vr::SAMPLE_CLOCK, 1, [-1.0].as_ptr())
        );
        call!(
            "fmi3SetShiftFraction triggered",
            fmi3SetShiftFraction(i, &vr::TRIGGER_CLOCK, 1, [1u64].as_ptr(), [10u64].as_ptr())
        );
        call!("fmi3EvaluateDiscreteStates", fmi3EvaluateDiscreteStates(i));
        call!(
            "fmi3UpdateDiscreteStates null",
            fmi3UpdateDiscreteStates(
                i,
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut()
            )
        );
        call!(
            "fmi3EnterContinuousTimeMode",
            fmi3EnterContinuousTimeMode(i)
        );
        call!(
            "fmi3CompletedIntegratorStep",
            fmi3CompletedIntegratorStep(i, true, bools.as_mut_ptr(), bools.as_mut_ptr())
        );
        call!("fmi3SetTime", fmi3SetTime(i, 1.0));
        call!(
            "fmi3SetContinuousStates",
            fmi3SetContinuousStates(i, f64s.as_ptr(), 1)
        );
        call!(
            "fmi3GetContinuousStateDerivatives",
            fmi3GetContinuousStateDerivatives(i, f64s.as_mut_ptr(), 1)
        );
        call!(
            "fmi3GetEventIndicators",
            fmi3GetEventIndicators(i, f64s.as_mut_ptr(), 1)
        );
        call!(
            "fmi3GetContinuousStates",
            fmi3GetContinuousStates(i, f64s.as_mut_ptr(), 1)
        );
        call!(
            "fmi3GetNominalsOfContinuousStates",
            fmi3GetNominalsOfContinuousStates(i, f64s.as_mut_ptr(), 1)
        );
        call!(
            "fmi3GetNumberOfEventIndicators",
            fmi3GetNumberOfEventIndicators(i, sizes.as_mut_ptr())
        );
        call!(
            "fmi3GetNumberOfContinuousStates",
            fmi3GetNumberOfContinuousStates(i, sizes.as_mut_ptr())
        );
        call!(
            "fmi3GetOutputDerivatives",
            fmi3GetOutputDerivatives(i, &vr::Y_HELD, 1, [1i32].as_ptr(), f64s.as_mut_ptr(), 1)
        );
        let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
        call!(
            "fmi3DoStep NaN",
            fmi3DoStep(i, 0.0, f64::NAN, true, &mut a, &mut b, &mut c, &mut t)
        );
        call!(
            "fmi3DoStep negative",
            fmi3DoStep(i, 0.0, -0.1, true, &mut a, &mut b, &mut c, &mut t)
        );
        call!(
            "fmi3DoStep wrong time",
            fmi3DoStep(i, 5.0, 0.01, true, &mut a, &mut b, &mut c, &mut t)
        );
        call!(
            "fmi3DoStep null outs",
            fmi3DoStep(
                i,
                0.0,
                0.01,
                true,
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut()
            )
        );
        call!(
            "fmi3ActivateModelPartition",
            fmi3ActivateModelPartition(i, vr::SAMPLE_CLOCK, 0.0)
        );
        let unknown_cat = [c"noSuchCategory".as_ptr()];
        call!(
            "fmi3SetDebugLogging unknown category",
            fmi3SetDebugLogging(i, true, 1, unknown_cat.as_ptr())
        );
        call!(
            "fmi3SetDebugLogging null",
            fmi3SetDebugLogging(i, true, 2, null())
        );
    }
    r
}

/// The state-changing functions that are illegal in `state`, all of which must
/// fail with fmi3Error and leave the state as it was.
unsafe fn wrong_state_calls(i: fmi3Instance, state: State) -> Vec<(&'static str, fmi3Status)> {
    let mut r = Vec::new();
    let (mut a, mut b, mut c, mut d, mut e, mut t) = (false, false, false, false, false, 0.0);
    // SAFETY: valid pointers.
    unsafe {
        if state != State::Instantiated {
            r.push((
                "fmi3EnterInitializationMode",
                fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
            ));
        }
        if state != State::Init {
            r.push(("fmi3ExitInitializationMode", fmi3ExitInitializationMode(i)));
            r.push((
                "fmi3SetIntervalDecimal",
                fmi3SetIntervalDecimal(i, &vr::SAMPLE_CLOCK, 1, [0.5].as_ptr()),
            ));
        }
        if state != State::Step {
            r.push(("fmi3EnterEventMode", fmi3EnterEventMode(i)));
            r.push((
                "fmi3DoStep",
                fmi3DoStep(i, 0.0, 0.01, true, &mut a, &mut b, &mut c, &mut t),
            ));
        }
        if state != State::Event {
            r.push(("fmi3EnterStepMode", fmi3EnterStepMode(i)));
            r.push((
                "fmi3SetClock",
                fmi3SetClock(i, &vr::SAMPLE_CLOCK, 1, [true].as_ptr()),
            ));
            r.push((
                "fmi3GetClock",
                fmi3GetClock(i, &vr::THRESHOLD_CLOCK, 1, [false].as_mut_ptr()),
            ));
            r.push((
                "fmi3UpdateDiscreteStates",
                fmi3UpdateDiscreteStates(i, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t),
            ));
        }
        if !matches!(state, State::Init | State::Event) {
            r.push((
                "fmi3GetIntervalDecimal",
                fmi3GetIntervalDecimal(
                    i,
                    &vr::SAMPLE_CLOCK,
                    1,
                    [0.0].as_mut_ptr(),
                    [0].as_mut_ptr(),
                ),
            ));
        }
        if matches!(state, State::Instantiated | State::Init) {
            r.push(("fmi3Terminate", fmi3Terminate(i)));
        }
        if state == State::Instantiated {
            r.push((
                "fmi3GetFloat64",
                fmi3GetFloat64(i, &vr::GAIN, 1, [0.0].as_mut_ptr(), 1),
            ));
        }
        if matches!(
            state,
            State::Event | State::Step | State::Terminated | State::Error
        ) {
            r.push((
                "fmi3SetFloat64 fixed",
                fmi3SetFloat64(i, &vr::SAMPLE_PERIOD, 1, [0.5].as_ptr(), 1),
            ));
        }
        if matches!(state, State::Step) {
            r.push((
                "fmi3GetFloat64 clocked",
                fmi3GetFloat64(i, &vr::Y, 1, [0.0; 3].as_mut_ptr(), 3),
            ));
            r.push((
                "fmi3SetFloat64 clocked",
                fmi3SetFloat64(i, &vr::U, 1, [0.0; 3].as_ptr(), 3),
            ));
        }
        if matches!(state, State::Event) {
            // the clocks are not active
            r.push((
                "fmi3GetFloat64 inactive",
                fmi3GetFloat64(i, &vr::Y, 1, [0.0; 3].as_mut_ptr(), 3),
            ));
            r.push((
                "fmi3SetFloat64 inactive",
                fmi3SetFloat64(i, &vr::U, 1, [0.0; 3].as_ptr(), 3),
            ));
        }
    }
    r
}

/// A probe that only succeeds in `state` (and proves nothing changed).
unsafe fn probe(i: fmi3Instance, state: State) {
    let mut g = [0.0];
    // SAFETY: valid pointers.
    unsafe {
        match state {
            State::Instantiated => {
                assert_eq!(
                    fmi3GetFloat64(i, &vr::GAIN, 1, g.as_mut_ptr(), 1),
                    fmi3Error
                );
                assert_eq!(
                    fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
                    fmi3OK
                );
                assert_eq!(fmi3GetFloat64(i, &vr::GAIN, 1, g.as_mut_ptr(), 1), fmi3OK);
                assert_eq!(g[0], 2.0, "start value untouched");
            }
            State::Init => {
                let mut p = [0.0];
                assert_eq!(
                    fmi3GetFloat64(i, &vr::SAMPLE_PERIOD, 1, p.as_mut_ptr(), 1),
                    fmi3OK
                );
                assert_eq!(p[0], 0.01, "sample_period untouched");
                assert_eq!(fmi3ExitInitializationMode(i), fmi3OK);
            }
            State::Event => {
                assert_eq!(
                    fmi3SetClock(i, &vr::SAMPLE_CLOCK, 1, [true].as_ptr()),
                    fmi3OK
                );
                let u = [1.0, 2.0, 3.0];
                assert_eq!(fmi3SetFloat64(i, &vr::U, 1, u.as_ptr(), 3), fmi3OK);
                let mut y = [0.0; 3];
                assert_eq!(fmi3GetFloat64(i, &vr::Y, 1, y.as_mut_ptr(), 3), fmi3OK);
                assert_eq!(y, [2.0, 4.0, 6.0], "gain and offset untouched");
                assert_eq!(fmi3EnterStepMode(i), fmi3OK);
            }
            State::Step => {
                let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
                assert_eq!(
                    fmi3DoStep(i, 0.0, 0.01, true, &mut a, &mut b, &mut c, &mut t),
                    fmi3OK
                );
                assert_eq!(t, 0.01);
            }
            State::Terminated => {
                assert_eq!(fmi3GetFloat64(i, &vr::GAIN, 1, g.as_mut_ptr(), 1), fmi3OK);
                assert_eq!(fmi3EnterEventMode(i), fmi3Error);
                assert_eq!(fmi3Reset(i), fmi3OK);
            }
            State::Error => {
                assert_eq!(
                    fmi3DoStep(
                        i, 0.0, 0.01, true, &mut false, &mut false, &mut false, &mut 0.0
                    ),
                    fmi3Error
                );
                assert_eq!(fmi3Reset(i), fmi3OK);
                assert_eq!(
                    fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
                    fmi3OK
                );
            }
        }
    }
}

#[test]
fn every_function_in_every_state_with_bad_arguments() {
    for state in ALL {
        let log: Log = Mutex::new(Vec::new());
        let i = in_state(&log, state);
        log.lock().expect("log").clear();
        // SAFETY: i is live until freed below.
        unsafe {
            for (name, st) in bad_calls(i) {
                assert_eq!(st, fmi3Error, "{name} in {state:?}");
            }
            for (name, st) in wrong_state_calls(i, state) {
                assert_eq!(st, fmi3Error, "{name} in {state:?}");
            }
            let errors = log
                .lock()
                .expect("log")
                .iter()
                .filter(|(s, c, _)| *s == fmi3Error && c == "logStatusError")
                .count();
            let expected = bad_calls_count() + wrong_state_calls_count(state);
            assert!(
                errors >= expected,
                "{state:?}: {errors} error messages for {expected} bad calls"
            );
            probe(i, state);
            fmi3FreeInstance(i);
        }
    }
}

fn bad_calls_count() -> usize {
    let log: Log = Mutex::new(Vec::new());
    let i = in_state(&log, State::Instantiated);
    // SAFETY: live instance.
    let n = unsafe { bad_calls(i).len() };
    // SAFETY: live instance.
    unsafe { fmi3FreeInstance(i) };
    n
}

fn wrong_state_calls_count(state: State) -> usize {
    let log: Log = Mutex::new(Vec::new());
    let i = in_state(&log, state);
    // SAFETY: live instance.
    let n = unsafe { wrong_state_calls(i, state).len() };
    // SAFETY: live instance.
    unsafe { fmi3FreeInstance(i) };
    n
}

#[test]
fn null_instance_is_an_error_everywhere() {
    let n = null_mut();
    // SAFETY: NULL instances are rejected before anything is dereferenced.
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(n, false, 0.0, 0.0, false, 0.0),
            fmi3Error
        );
        assert_eq!(fmi3ExitInitializationMode(n), fmi3Error);
        assert_eq!(fmi3EnterEventMode(n), fmi3Error);
        assert_eq!(fmi3EnterStepMode(n), fmi3Error);
        assert_eq!(fmi3Terminate(n), fmi3Error);
        assert_eq!(fmi3Reset(n), fmi3Error);
        assert_eq!(fmi3SetDebugLogging(n, true, 0, null()), fmi3Error);
        for (name, st) in bad_calls(n) {
            assert_eq!(st, fmi3Error, "{name} with a NULL instance");
        }
        fmi3FreeInstance(n); // ignored
        let v = CStr::from_ptr(fmi3GetVersion());
        assert_eq!(v.to_str().expect("utf8"), "3.0");
    }
}

#[test]
fn instantiate_returns_null_with_a_reason() {
    let log: Log = Mutex::new(Vec::new());
    let tok = token();
    let bad_tok = c"{00000000-0000-0000-0000-000000000000}";
    let name = c"n";
    let vrs = [vr::Y];
    let cases: Vec<(&str, fmi3Instance)> = unsafe {
        // SAFETY: strings valid or NULL on purpose.
        vec![
            (
                "instantiationToken",
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    bad_tok.as_ptr(),
                    null(),
                    false,
                    false,
                    true,
                    false,
                    null(),
                    0,
                    env(&log),
                    Some(log_cb),
                    None,
                ),
            ),
            (
                "instantiationToken: NULL",
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    null(),
                    null(),
                    false,
                    false,
                    true,
                    false,
                    null(),
                    0,
                    env(&log),
                    Some(log_cb),
                    None,
                ),
            ),
            (
                "instanceName: NULL",
                fmi3InstantiateCoSimulation(
                    null(),
                    tok.as_ptr(),
                    null(),
                    false,
                    false,
                    true,
                    false,
                    null(),
                    0,
                    env(&log),
                    Some(log_cb),
                    None,
                ),
            ),
            (
                "instanceName is empty",
                fmi3InstantiateCoSimulation(
                    c"".as_ptr(),
                    tok.as_ptr(),
                    null(),
                    false,
                    false,
                    true,
                    false,
                    null(),
                    0,
                    env(&log),
                    Some(log_cb),
                    None,
                ),
            ),
            (
                "eventModeUsed",
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    tok.as_ptr(),
                    null(),
                    false,
                    false,
                    false,
                    false,
                    null(),
                    0,
                    env(&log),
                    Some(log_cb),
                    None,
                ),
            ),
            (
                "requiredIntermediateVariables",
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    tok.as_ptr(),
                    null(),
                    false,
                    false,
                    true,
                    false,
                    vrs.as_ptr(),
                    1,
                    env(&log),
                    Some(log_cb),
                    None,
                ),
            ),
            (
                "requiredIntermediateVariables is NULL",
                fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    tok.as_ptr(),
                    null(),
                    false,
                    false,
                    true,
                    false,
                    null(),
                    3,
                    env(&log),
                    Some(log_cb),
                    None,
                ),
            ),
            (
                "Model Exchange",
                fmi3InstantiateModelExchange(
                    name.as_ptr(),
                    tok.as_ptr(),
                    null(),
                    false,
                    false,
                    env(&log),
                    Some(log_cb),
                ),
            ),
            (
                "Scheduled Execution",
                fmi3InstantiateScheduledExecution(
                    name.as_ptr(),
                    tok.as_ptr(),
                    null(),
                    false,
                    false,
                    env(&log),
                    Some(log_cb),
                    None,
                    None,
                    None,
                ),
            ),
        ]
    };
    let msgs = log.lock().expect("log").clone();
    assert_eq!(
        msgs.len(),
        cases.len(),
        "one message per refusal: {msgs:#?}"
    );
    for ((why, inst), (status, _, msg)) in cases.iter().zip(&msgs) {
        assert!(inst.is_null(), "{why}");
        assert_eq!(*status, fmi3Error);
        assert!(msg.contains(why), "{why:?} not in {msg:?}");
    }
    // without a callback: still NULL, no crash
    // SAFETY: as above.
    let i = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            bad_tok.as_ptr(),
            null(),
            false,
            false,
            true,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(i.is_null());
}

#[test]
fn a_panic_in_model_code_becomes_fmi3_error() {
    let log: Log = Mutex::new(Vec::new());
    let i = in_state(&log, State::Init);
    let s = c"panic";
    // SAFETY: live instance, valid pointers.
    unsafe {
        assert_eq!(fmi3SetString(i, &vr::LABEL, 1, &s.as_ptr(), 1), fmi3OK);
        let mut x = 0.0;
        assert_eq!(fmi3GetFloat64(i, &vr::SAMPLE_RATE, 1, &mut x, 1), fmi3Error);
        assert!(
            log.lock()
                .expect("log")
                .iter()
                .any(|(st, _, m)| *st == fmi3Error && m.contains("panic")),
            "the panic is logged"
        );
        // error state: the mode machine refuses to go on, Reset recovers
        assert_eq!(fmi3ExitInitializationMode(i), fmi3Error);
        assert_eq!(fmi3Reset(i), fmi3OK);
        assert_eq!(
            fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        assert_eq!(fmi3GetFloat64(i, &vr::SAMPLE_RATE, 1, &mut x, 1), fmi3OK);
        assert_eq!(x, 100.0);
        fmi3FreeInstance(i);
    }
}

#[test]
fn logging_respects_set_debug_logging_and_environment() {
    let log: Log = Mutex::new(Vec::new());
    let i = instantiate(&log, true);
    // SAFETY: live instance, valid pointers.
    unsafe {
        let count = |cat: &str| {
            log.lock()
                .expect("log")
                .iter()
                .filter(|(_, c, _)| c == cat)
                .count()
        };
        assert!(
            count("logEvents") >= 1,
            "instantiation logged with loggingOn"
        );
        assert_eq!(fmi3SetDebugLogging(i, false, 0, null()), fmi3OK);
        let before = count("logEvents");
        assert_eq!(
            fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        assert_eq!(count("logEvents"), before, "debug logging off");
        let cats = [c"logEvents".as_ptr()];
        assert_eq!(fmi3SetDebugLogging(i, true, 1, cats.as_ptr()), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(i), fmi3OK);
        assert!(count("logEvents") > before, "logEvents back on");
        // errors are always reported
        assert_eq!(fmi3SetDebugLogging(i, false, 0, null()), fmi3OK);
        let errs = count("logStatusError");
        assert_eq!(
            fmi3DoStep(
                i, 0.0, 0.1, true, &mut false, &mut false, &mut false, &mut 0.0
            ),
            fmi3Error
        );
        assert_eq!(count("logStatusError"), errs + 1);
        fmi3FreeInstance(i);
    }
}
