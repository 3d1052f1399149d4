//! Repeated instantiate/free and parallel instances: no crash, no growth in
//! memory. Memory is measured as the resident set size from `/proc/self/statm`
//! (pages × page size) after a warm-up, so allocator caches are already primed.
//! Run with `--nocapture` to see the figures.

extern crate ClockedGain as cg;
use cg::*;
use fmi_layer::abi::*;
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// Both tests take this lock so the RSS figures are not disturbed by the other.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

use fmu_testkit::rss_bytes;

/// One full life cycle: instantiate, initialise, tick the clocks, take and
/// serialise an FMU state, step, free.
fn life_cycle(token: &CString) {
    let name = c"mem";
    // SAFETY: valid arguments; the instance is freed at the end.
    unsafe {
        let i = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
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
        );
        assert!(!i.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(i), fmi3OK);
        assert_eq!(
            fmi3SetClock(
                i,
                [vr::SAMPLE_CLOCK, vr::TRIGGER_CLOCK].as_ptr(),
                2,
                [true, true].as_ptr()
            ),
            fmi3OK
        );
        assert_eq!(
            fmi3SetFloat64(i, &vr::U, 1, [1.0, 2.0, 3.0].as_ptr(), 3),
            fmi3OK
        );
        let frame = [1u8, 2, 3];
        assert_eq!(
            fmi3SetBinary(i, &vr::FRAME_IN, 1, &3usize, &frame.as_ptr(), 1),
            fmi3OK
        );
        let mut y = [0.0; 3];
        assert_eq!(fmi3GetFloat64(i, &vr::Y, 1, y.as_mut_ptr(), 3), fmi3OK);
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (false, false, false, false, false, 0.0);
        assert_eq!(
            fmi3UpdateDiscreteStates(i, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t),
            fmi3OK
        );
        let mut st: fmi3FMUState = null_mut();
        assert_eq!(fmi3GetFMUState(i, &mut st), fmi3OK);
        let mut size = 0usize;
        assert_eq!(fmi3SerializedFMUStateSize(i, st, &mut size), fmi3OK);
        let mut buf = vec![0u8; size];
        assert_eq!(fmi3SerializeFMUState(i, st, buf.as_mut_ptr(), size), fmi3OK);
        let mut st2: fmi3FMUState = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(i, buf.as_ptr(), size, &mut st2),
            fmi3OK
        );
        assert_eq!(fmi3FreeFMUState(i, &mut st), fmi3OK);
        // st2 is left for fmi3FreeInstance to free
        assert_eq!(fmi3EnterStepMode(i), fmi3OK);
        assert_eq!(
            fmi3DoStep(i, 0.0, 0.01, true, &mut a, &mut b, &mut c, &mut t),
            fmi3OK
        );
        fmi3FreeInstance(i);
    }
}

#[test]
fn instantiate_free_1000_times_and_8_threads_without_growth() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let token = CString::new(instantiation_token()).expect("token");
    for _ in 0..100 {
        life_cycle(&token); // warm-up
    }
    let before = rss_bytes();
    for _ in 0..1000 {
        life_cycle(&token);
    }
    let after_serial = rss_bytes();
    for _ in 0..1000 {
        life_cycle(&token);
    }
    let after_serial2 = rss_bytes();
    std::thread::scope(|s| {
        for _ in 0..8 {
            s.spawn(|| {
                for _ in 0..250 {
                    life_cycle(&token);
                }
            });
        }
    });
    // a second parallel round: thread arenas exist now, growth must stop
    let after_first_parallel = rss_bytes();
    std::thread::scope(|s| {
        for _ in 0..8 {
            s.spawn(|| {
                for _ in 0..250 {
                    life_cycle(&token);
                }
            });
        }
    });
    let after_parallel = rss_bytes();
    println!(
        "RSS: before {} KiB, after 1000 serial {} KiB (+{} KiB), after 1000 more {} KiB (+{} KiB), after 8x250 parallel {} KiB, after another 8x250 {} KiB (+{} KiB)",
        before / 1024,
        after_serial / 1024,
        after_serial.saturating_sub(before) / 1024,
        after_serial2 / 1024,
        after_serial2.saturating_sub(after_serial) / 1024,
        after_first_parallel / 1024,
        after_parallel / 1024,
        after_parallel.saturating_sub(after_first_parallel) / 1024,
    );
    // one instance with its states is a few KiB: a leak of 1000 would show as MiBs
    assert!(
        after_serial.saturating_sub(before) < 512 * 1024,
        "serial growth"
    );
    assert!(
        after_serial2.saturating_sub(after_serial) < 128 * 1024,
        "serial growth, second round"
    );
    assert!(
        after_parallel.saturating_sub(after_first_parallel) < 2 * 1024 * 1024,
        "parallel growth"
    );
}

#[test]
fn instances_in_parallel_threads_are_independent() {
    let _g = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let token = CString::new(instantiation_token()).expect("token");
    std::thread::scope(|s| {
        for k in 0..8u32 {
            let token = &token;
            s.spawn(move || {
                // SAFETY: each thread owns its instance.
                unsafe {
                    let i = fmi3InstantiateCoSimulation(
                        c"par".as_ptr(),
                        token.as_ptr(),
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
                    );
                    assert!(!i.is_null());
                    let g = f64::from(k) + 1.0;
                    assert_eq!(fmi3SetFloat64(i, &vr::GAIN, 1, &g, 1), fmi3OK);
                    assert_eq!(
                        fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0),
                        fmi3OK
                    );
                    assert_eq!(fmi3ExitInitializationMode(i), fmi3OK);
                    for n in 0..200u64 {
                        if n > 0 {
                            assert_eq!(fmi3EnterEventMode(i), fmi3OK);
                        }
                        assert_eq!(fmi3SetClock(i, &vr::SAMPLE_CLOCK, 1, &true), fmi3OK);
                        let u = [n as f64, 1.0, 0.0];
                        assert_eq!(fmi3SetFloat64(i, &vr::U, 1, u.as_ptr(), 3), fmi3OK);
                        let mut y = [0.0; 3];
                        assert_eq!(fmi3GetFloat64(i, &vr::Y, 1, y.as_mut_ptr(), 3), fmi3OK);
                        assert_eq!(y, [g * n as f64, g, 0.0]);
                        let (mut a, mut b, mut c, mut d, mut e, mut t) =
                            (false, false, false, false, false, 0.0);
                        assert_eq!(
                            fmi3UpdateDiscreteStates(
                                i, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t
                            ),
                            fmi3OK
                        );
                        assert_eq!(fmi3EnterStepMode(i), fmi3OK);
                        let t0 = n as f64 * 0.01;
                        assert_eq!(
                            fmi3DoStep(i, t0, 0.01, true, &mut a, &mut b, &mut c, &mut t),
                            fmi3OK
                        );
                    }
                    let mut count = 0u64;
                    assert_eq!(fmi3GetUInt64(i, &vr::TICK_COUNT, 1, &mut count, 1), fmi3OK);
                    assert_eq!(count, 200);
                    fmi3FreeInstance(i);
                }
            });
        }
    });
}
