//! Allocation counting of the per-tick path (ARCHITECTURE.md: "the per-tick
//! path neither panics nor allocates").
//!
//! A test binary installs [`Counting`] as its global allocator and drives a
//! model's FMI 3.0 or FMI 2.0 entry points (the layer's generic bodies in
//! `fmi_layer::fmi3::ffi` / `fmi_layer::fmi2::ffi`, over the model library:
//! the cdylib crates bring their own global allocator, `LoadAllocator`, which
//! a test binary cannot replace) through warm-up ticks, then counts the
//! allocations of the calling thread over further ticks: every get and set of
//! the variables the table has, the clock ticks, the step.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::CString;
use std::ptr::{null, null_mut};

use fmi_layer::abi::{fmi3Instance, fmi3OK};
use fmi_layer::fmi2::Exported2;
use fmi_layer::fmi2::abi::{fmi2CallbackFunctions, fmi2CoSimulation, fmi2Component, fmi2OK};
use fmi_layer::fmi2::ffi as f2;
use fmi_layer::fmi3::ffi as f3;
use fmi_layer::model_description::{Causality, Variability};
use fmi_layer::table::VarType;
use fmi_layer::{Exported, ModelInfo};

thread_local! {
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

/// The system allocator, counting the allocations (and reallocations) of
/// each thread. Install with `#[global_allocator]`.
#[derive(Debug)]
pub struct Counting;

// SAFETY: forwards to the system allocator; the counter is a const-initialised
// thread-local (no allocation of its own).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        // SAFETY: forwarded.
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded.
        unsafe { System.realloc(p, l, n) }
    }
}

/// The allocations of this thread so far.
pub fn allocations() -> u64 {
    COUNT.with(Cell::get)
}

/// Asserts that every FMU of `counts` made no allocation over its ticks.
///
/// # Panics
/// If one did, naming each count.
pub fn assert_none(version: &str, ticks: usize, counts: &[(&str, u64)]) {
    println!("{version}: allocations over {ticks} ticks: {counts:?}");
    assert!(
        counts.iter().all(|(_, n)| *n == 0),
        "{version}: allocations over {ticks} ticks: {counts:?}"
    );
}

/// The period of the first periodic input clock (its `intervalDecimal`, else
/// its interval parameter's start value), or `fallback` without one.
fn period(info: &ModelInfo, fallback: f64) -> f64 {
    for &i in &info.clock_indices {
        let v = &info.variables[i];
        if let VarType::Clock(c) = &v.ty
            && v.causality == Causality::Input
            && c.is_periodic()
        {
            if let Some(x) = c.interval_decimal {
                return x;
            }
            if let Some(p) = c.interval_parameter
                && let Some(Some(fmi_layer::Start::Float64(x))) =
                    info.variable(p).map(|v| v.start.clone())
            {
                return x[0];
            }
        }
    }
    fallback
}

/// The value references of the table's Float64 variables of `causality`
/// that can be read and set with every input clock active (unclocked, or
/// clocked by input clocks), and their number of elements.
fn float64s(info: &ModelInfo, causality: Causality) -> (Vec<u32>, usize) {
    let input_clock = |vr: &u32| {
        info.variable(*vr)
            .is_some_and(|c| c.causality == Causality::Input)
    };
    let vars = info.variables.iter().filter(|v| {
        v.causality == causality
            && v.ty == VarType::Float64
            && v.variability != Variability::Constant
            && v.clocks.iter().all(input_clock)
    });
    let vrs: Vec<u32> = vars.clone().map(|v| v.value_reference).collect();
    let n = vars.map(fmi_layer::Variable::element_count).sum();
    (vrs, n)
}

/// The allocations of `ticks` ticks of `M`'s FMI 3.0 path after `warmup`
/// ticks: per tick (with Event Mode, if the table has clocks)
/// `fmi3EnterEventMode`, `fmi3SetClock` of every input clock,
/// `fmi3SetFloat64` of every Float64 input (its current value),
/// `fmi3GetFloat64` of every Float64 output, `fmi3UpdateDiscreteStates`,
/// `fmi3EnterStepMode`, `fmi3DoStep` by the clock's period.
///
/// # Panics
/// If a call does not return `fmi3OK`.
pub fn fmi3_tick_allocations<M: Exported>(warmup: usize, ticks: usize) -> u64 {
    let info = M::info().expect("valid table");
    let token = CString::new(info.instantiation_token.clone()).expect("token");
    let events = info.needs_event_mode;
    let h = period(info, 1e-3);
    let clocks: Vec<u32> = (info.clock_indices.iter().map(|&i| &info.variables[i]))
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.value_reference)
        .collect();
    let on = vec![true; clocks.len()];
    let (inputs, n_in) = float64s(info, Causality::Input);
    let (outputs, n_out) = float64s(info, Causality::Output);
    let (mut u, mut y) = (vec![0.0; n_in], vec![0.0; n_out]);
    let (mut b, mut t) = ([false; 5], 0.0);
    // SAFETY: valid arguments throughout; the instance is freed at the end.
    unsafe {
        let i: fmi3Instance = f3::instantiate_co_simulation::<M>(
            c"alloc".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            events,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(!i.is_null(), "instantiate");
        assert_eq!(
            f3::enter_initialization_mode::<M>(i, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        let f = f3::get_numeric::<M, f64>;
        assert_eq!(
            f(
                i,
                "fmi3GetFloat64",
                inputs.as_ptr(),
                inputs.len(),
                u.as_mut_ptr(),
                n_in
            ),
            fmi3OK
        );
        assert_eq!(f3::exit_initialization_mode::<M>(i), fmi3OK);
        let (set, get) = (f3::set_numeric::<M, f64>, f3::get_numeric::<M, f64>);
        let mut count = 0;
        for k in 0..warmup + ticks {
            if k == warmup {
                count = allocations();
            }
            #[allow(clippy::cast_precision_loss)]
            let time = k as f64 * h;
            let mut calls = [fmi3OK; 7];
            if events {
                if k > 0 {
                    calls[0] = f3::enter_event_mode::<M>(i);
                }
                calls[1] = f3::set_clock::<M>(i, clocks.as_ptr(), clocks.len(), on.as_ptr());
            }
            calls[2] = set(
                i,
                "fmi3SetFloat64",
                inputs.as_ptr(),
                inputs.len(),
                u.as_ptr(),
                n_in,
            );
            calls[3] = get(
                i,
                "fmi3GetFloat64",
                outputs.as_ptr(),
                outputs.len(),
                y.as_mut_ptr(),
                n_out,
            );
            if events {
                let [b0, b1, b2, b3, b4] = &mut b;
                calls[4] = f3::update_discrete_states::<M>(i, b0, b1, b2, b3, b4, &mut t);
                calls[5] = f3::enter_step_mode::<M>(i);
            }
            let [b0, b1, b2, ..] = &mut b;
            calls[6] = f3::do_step::<M>(i, time, h, true, b0, b1, b2, &mut t);
            assert_eq!(calls, [fmi3OK; 7], "tick {k} at t = {time}");
        }
        let n = allocations() - count;
        f3::free_instance::<M>(i);
        n
    }
}

/// The allocations of `ticks` ticks of `M`'s FMI 2.0 path after `warmup`
/// ticks: per tick `fmi2SetReal` of every Real input scalar (its current
/// value), `fmi2SetInteger` and `fmi2SetBoolean` of the first Integer and
/// Boolean input or parameter scalar that can be set (their current value),
/// `fmi2GetReal` / `fmi2GetInteger` / `fmi2GetBoolean` of every output scalar,
/// and `fmi2DoStep` by the clock's period, each step with a tick inside.
///
/// # Panics
/// If a call does not return `fmi2OK`.
pub fn fmi2_tick_allocations<M: Exported2>(warmup: usize, ticks: usize) -> u64 {
    use fmi_layer::fmi2::Kind;
    let info2 = M::info2().expect("valid FMI 2.0 view");
    let info = info2.info;
    let guid = CString::new(info2.guid.clone()).expect("guid");
    let h = period(info, 1e-3);
    let of = |c: Causality, k: Kind| -> Vec<u32> {
        (info2.scalars.iter())
            .filter(|s| info.variables[s.var].causality == c && s.kind == k)
            .map(|s| s.value_reference)
            .collect()
    };
    let (r_in, r_out) = (
        of(Causality::Input, Kind::Real),
        of(Causality::Output, Kind::Real),
    );
    let (i_out, b_out) = (
        of(Causality::Output, Kind::Integer),
        of(Causality::Output, Kind::Boolean),
    );
    let settable = |k: Kind| -> Vec<u32> {
        let mut v = of(Causality::Input, k);
        v.extend(
            (info2.scalars.iter())
                .filter(|s| {
                    s.kind == k && info.variables[s.var].variability == Variability::Tunable
                })
                .map(|s| s.value_reference),
        );
        v.truncate(1);
        v
    };
    let (i_in, b_in) = (settable(Kind::Integer), settable(Kind::Boolean));
    let mut u = vec![0.0; r_in.len()];
    let mut y = vec![0.0; r_out.len()];
    let (mut iu, mut bu) = (vec![0; i_in.len()], vec![0; b_in.len()]);
    let (mut iy, mut by) = (vec![0; i_out.len()], vec![0; b_out.len()]);
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    // SAFETY: valid arguments throughout; the instance is freed at the end.
    unsafe {
        let c: fmi2Component = f2::instantiate::<M>(
            c"alloc".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &functions,
            0,
            0,
        );
        assert!(!c.is_null(), "instantiate");
        assert_eq!(f2::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(f2::enter_initialization_mode::<M>(c), fmi2OK);
        let get = [
            f2::get_real::<M>(c, r_in.as_ptr(), r_in.len(), u.as_mut_ptr()),
            f2::get_integer::<M>(c, i_in.as_ptr(), i_in.len(), iu.as_mut_ptr()),
            f2::get_boolean::<M>(c, b_in.as_ptr(), b_in.len(), bu.as_mut_ptr()),
        ];
        assert_eq!(get, [fmi2OK; 3], "the inputs' start values");
        assert_eq!(f2::exit_initialization_mode::<M>(c), fmi2OK);
        let mut count = 0;
        for k in 0..warmup + ticks {
            if k == warmup {
                count = allocations();
            }
            let calls = [
                f2::set_real::<M>(c, r_in.as_ptr(), r_in.len(), u.as_ptr()),
                f2::set_integer::<M>(c, i_in.as_ptr(), i_in.len(), iu.as_ptr()),
                f2::set_boolean::<M>(c, b_in.as_ptr(), b_in.len(), bu.as_ptr()),
                f2::get_real::<M>(c, r_out.as_ptr(), r_out.len(), y.as_mut_ptr()),
                f2::get_integer::<M>(c, i_out.as_ptr(), i_out.len(), iy.as_mut_ptr()),
                f2::get_boolean::<M>(c, b_out.as_ptr(), b_out.len(), by.as_mut_ptr()),
            ];
            assert_eq!(calls, [fmi2OK; 6], "set/get at tick {k}");
            #[allow(clippy::cast_precision_loss)]
            let t = k as f64 * h;
            assert_eq!(f2::do_step::<M>(c, t, h, 1), fmi2OK, "fmi2DoStep at {t}");
        }
        let n = allocations() - count;
        f2::free_instance::<M>(c);
        n
    }
}
