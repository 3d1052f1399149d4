//! The runner's generic FMI machinery against the fixture FMU `ClockedGain`
//! (fmu/clocked-gain): name resolution (including the Enumeration the schema
//! crate skips), the clock-tick call sequence, integer ticks, clocked access in
//! Step Mode / without the clock → error status (not a crash), triggered and
//! output clocks.
#![allow(clippy::unwrap_used)]

#[path = "../../cli/tests/common/mod.rs"]
mod common;

use grasp_fmi::fmu3::{Fmu3Cs, LoadOptions, VarType};
use grasp_master::{FmiStatus, RunnerError, TickGrid};

fn load() -> Option<Fmu3Cs> {
    let path = common::fmu("ClockedGain")?;
    Some(
        Fmu3Cs::load(
            &path,
            "clocked-gain",
            &LoadOptions {
                logging_on: true,
                event_mode_used: Some(true),
            },
        )
        .unwrap(),
    )
}

fn is_error_status(r: Result<(), RunnerError>) -> bool {
    matches!(
        r,
        Err(RunnerError::Status {
            status: FmiStatus::Error,
            ..
        })
    )
}

#[test]
fn resolves_names_sizes_types_and_the_enumeration() {
    let Some(f) = load() else { return };
    let u = f.var("u").unwrap();
    assert_eq!((u.vr, u.ty, u.size), (2001, VarType::Float64, 3));
    assert_eq!(f.var("sample_clock").unwrap().ty, VarType::Clock);
    assert_eq!(f.var("tick_count").unwrap().ty, VarType::UInt64);
    // fmi-schema 0.8.0 skips <Enumeration>; the runner's scan recovers it
    let mode = f.var("mode").unwrap();
    assert_eq!((mode.vr, mode.ty), (4004, VarType::Enumeration));
    assert_eq!(f.info(f.var("y").unwrap()).clocks, vec![1001]);
    assert!(matches!(
        f.var("nope"),
        Err(RunnerError::UnknownVariable { .. })
    ));
    assert!(f.var_typed("u", VarType::Boolean).is_err());
    assert!(f.event_mode_used());
    // fmi-schema 0.8.0 rejects valid FMI 3.0 attributes it does not model (e.g.
    // Float64/@unit); the runner strips only those, and says so.
    const VALID_FMI3: [&str; 6] = [
        "unit",
        "displayUnit",
        "quantity",
        "nominal",
        "unbounded",
        "relativeQuantity",
    ];
    for w in f.schema_workarounds() {
        eprintln!("schema workaround: {w}");
        assert!(
            VALID_FMI3.iter().any(|a| w.contains(&format!("@{a} "))),
            "{w}"
        );
    }
}

#[test]
fn tick_sequence_follows_the_difference_equation() {
    let Some(mut f) = load() else { return };
    let (clock, u, y, y_held, ticks, mode) = (
        f.var("sample_clock").unwrap(),
        f.var("u").unwrap(),
        f.var("y").unwrap(),
        f.var("y_held").unwrap(),
        f.var("tick_count").unwrap(),
        f.var("mode").unwrap(),
    );
    f.set_from_str("sample_period", "0.003").unwrap();
    f.set_from_str("gain", "1.5").unwrap();
    f.set_i64(mode, &[2]).unwrap(); // Negate: y = -gain*u
    // wrong buffer sizes are caught before any FFI call
    assert!(matches!(
        f.set_f64(u, &[1.0]),
        Err(RunnerError::SizeMismatch { .. })
    ));
    f.enter_initialization_mode(0.0, Some(0.03)).unwrap();
    let mut ts = [0.0];
    f.get_f64(f.var("sample_period").unwrap(), &mut ts).unwrap();
    assert_eq!(ts[0], 0.003);
    f.exit_initialization_mode().unwrap();

    let grid = TickGrid::new(0.0, ts[0], 0.03).unwrap();
    assert_eq!(grid.n_steps(), 10);
    let mut in_event_mode = true;
    for k in 0..=grid.n_steps() {
        let t = grid.time(k);
        let input = [k as f64, 2.0 * k as f64, -1.0];
        let mut out = [0.0; 3];
        f.clock_tick(in_event_mode, &[clock], |f| {
            f.set_f64(u, &input)?;
            f.get_f64(y, &mut out)
        })
        .unwrap();
        in_event_mode = false;
        for i in 0..3 {
            assert_eq!(out[i], -1.5 * input[i], "tick {k}");
        }
        // Step Mode: the held copy and the counter are readable
        let mut held = [0.0; 3];
        f.get_f64(y_held, &mut held).unwrap();
        assert_eq!(held, out);
        let mut n = [0u64];
        f.get_u64(ticks, &mut n).unwrap();
        assert_eq!(n[0], k + 1);
        if k < grid.n_steps() {
            let s = f.do_step(t, grid.step(k)).unwrap();
            assert!(!s.terminate_simulation && !s.early_return);
        }
    }
    f.terminate().unwrap();
}

#[test]
fn clocked_access_out_of_its_clock_is_an_error_status_not_a_crash() {
    let Some(mut f) = load() else { return };
    let (clock, u, y, offset_in) = (
        f.var("sample_clock").unwrap(),
        f.var("u").unwrap(),
        f.var("y").unwrap(),
        f.var("offset_in").unwrap(),
    );
    f.enter_initialization_mode(0.0, None).unwrap();
    f.exit_initialization_mode().unwrap();
    f.clock_tick(true, &[clock], |f| f.set_f64(u, &[1.0, 2.0, 3.0]))
        .unwrap();
    // Step Mode: reading or writing a clocked variable is an error status
    let mut out = [0.0; 3];
    assert!(
        is_error_status(f.get_f64(y, &mut out)),
        "get y in Step Mode"
    );
    assert!(
        is_error_status(f.set_f64(u, &[0.0; 3])),
        "set u in Step Mode"
    );
    // Event Mode, clock not active: setting its variables is an error too
    f.do_step(0.0, 0.01).unwrap();
    f.enter_event_mode().unwrap();
    assert!(
        is_error_status(f.set_f64(u, &[0.0; 3])),
        "set u without sample_clock"
    );
    // only sample_clock active: offset_in (trigger_clock) cannot be set
    f.activate_clocks(&[clock]).unwrap();
    assert!(
        is_error_status(f.set_f64(offset_in, &[1.0])),
        "set offset_in without trigger_clock"
    );
    // ... and the instance is still usable afterwards
    f.set_f64(u, &[1.0, 1.0, 1.0]).unwrap();
    f.get_f64(y, &mut out).unwrap();
    assert_eq!(out, [2.0, 2.0, 2.0]);
    f.update_discrete_states_until_settled(10).unwrap();
    f.enter_step_mode().unwrap();
    f.terminate().unwrap();
}

#[test]
fn triggered_clock_latches_and_output_clock_ticks() {
    let Some(mut f) = load() else { return };
    let [clock, trigger, thr] =
        ["sample_clock", "trigger_clock", "threshold_clock"].map(|n| f.var(n).unwrap());
    let (u, y, offset_in, y_sum) = (
        f.var("u").unwrap(),
        f.var("y").unwrap(),
        f.var("offset_in").unwrap(),
        f.var("y_sum").unwrap(),
    );
    f.set_from_str("threshold", "10").unwrap();
    f.enter_initialization_mode(0.0, None).unwrap();
    f.exit_initialization_mode().unwrap();
    // tick 0: both clocks; the offset is latched for the *next* sample tick
    let mut out = [0.0; 3];
    f.clock_tick(true, &[clock, trigger], |f| {
        f.set_f64(u, &[1.0, 1.0, 1.0])?;
        f.set_f64(offset_in, &[0.5])?;
        f.get_f64(y, &mut out)
    })
    .unwrap();
    assert_eq!(out, [2.0, 2.0, 2.0]);
    f.do_step(0.0, 0.01).unwrap();
    // tick 1: sum = 3*(2*2 + 0.5) = 13.5 > 10: threshold_clock ticks
    let mut ticked = false;
    let mut sum = [0.0];
    f.clock_tick(false, &[clock], |f| {
        f.set_f64(u, &[2.0, 2.0, 2.0])?;
        f.get_f64(y, &mut out)?;
        ticked = f.get_clock(thr)?;
        if ticked {
            f.get_f64(y_sum, &mut sum)?;
        }
        Ok(())
    })
    .unwrap();
    assert_eq!(out, [4.5, 4.5, 4.5]);
    assert!(ticked);
    assert_eq!(sum[0], 13.5);
    f.terminate().unwrap();
}

#[test]
fn instantiate_and_free_repeatedly() {
    for _ in 0..3 {
        let Some(mut f) = load() else { return };
        f.enter_initialization_mode(0.0, None).unwrap();
        f.exit_initialization_mode().unwrap();
        f.terminate().unwrap();
    }
    // two live instances at once
    let (Some(a), Some(b)) = (load(), load()) else {
        return;
    };
    drop(a);
    drop(b);
}
