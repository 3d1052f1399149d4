//! `ClockedGain`: a small FMI 3.0 Co-Simulation FMU that exercises the FMI layer.
//!
//! Clocks (spec 2.2.8):
//! - `sample_clock` (VR 1001): periodic input clock, `intervalVariability="fixed"`,
//!   interval = parameter `sample_period`, answered by `fmi3GetIntervalDecimal` /
//!   `Fraction` (resolution 1 µs) in Initialization Mode.
//! - `trigger_clock` (VR 1002): triggered input clock; its inputs are latched and
//!   used at the next `sample_clock` tick.
//! - `threshold_clock` (VR 1003): triggered output clock; ticks at a sample tick
//!   whose output sum exceeds `threshold`.
//!
//! Difference equations, at a `sample_clock` tick k (before the latch of a
//! simultaneous trigger tick):
//!
//! ```text
//! y_k        = s · gain · u_k + offset_latched      (s = +1 for Gain, −1 for Negate; y = 0 when !enable)
//! y_held     ← y_k;  tick_count ← tick_count + 1;  acc ← acc + y_k[0]
//! threshold_clock ticks iff Σ y_k > threshold, with y_sum = Σ y_k
//! ```
//! and at a `trigger_clock` tick: `offset_latched ← offset_in`,
//! `frame_out ← frame_in`, `trigger_count ← trigger_count + 1`.
//!
//! Test hooks (fixture only): `label = "panic"` makes the model panic and
//! `label = "error"` makes it return an error at its next evaluation.
//!
//! This crate is the fixture's model library (no C symbols); the binary
//! `libClockedGain.so` is the thin cdylib crate `clocked-gain-fmu`.

use fmi_layer::model_description as md;
use fmi_layer::table::{Initial, Start};
use fmi_layer::{
    ClockSpec, Context, DiscreteStatesUpdate, FmuDescription, FmuModel, InstantiateContext,
    ModelError, StepResult, Variable,
};

/// Value references, grouped by role (1xxx clocks, 2xxx inputs, 3xxx outputs,
/// 4xxx parameters, 5xxx locals).
pub mod vr {
    pub const SAMPLE_CLOCK: u32 = 1001;
    pub const TRIGGER_CLOCK: u32 = 1002;
    pub const THRESHOLD_CLOCK: u32 = 1003;
    pub const U: u32 = 2001;
    pub const OFFSET_IN: u32 = 2002;
    pub const ENABLE: u32 = 2003;
    pub const FRAME_IN: u32 = 2004;
    pub const Y: u32 = 3001;
    pub const Y_HELD: u32 = 3002;
    pub const TICK_COUNT: u32 = 3003;
    pub const Y_SUM: u32 = 3004;
    pub const FRAME_OUT: u32 = 3005;
    pub const TRIGGER_COUNT: u32 = 3006;
    pub const SAMPLE_PERIOD: u32 = 4001;
    pub const GAIN: u32 = 4002;
    pub const LABEL: u32 = 4003;
    pub const MODE: u32 = 4004;
    pub const THRESHOLD: u32 = 4005;
    pub const SAMPLE_RATE: u32 = 4006;
    pub const OFFSET_LATCHED: u32 = 5001;
    pub const ACC: u32 = 5002;
}

/// Number of elements of the array input `u` and output `y`.
pub const N: usize = 3;

/// Items of the `Mode` enumeration.
pub mod mode {
    pub const GAIN: i64 = 1;
    pub const NEGATE: i64 = 2;
}

/// The fixture model. All variables live in the layer's value store; the model
/// itself only counts its evaluations (to show that FMU state covers model-owned
/// state too).
#[derive(Debug, Default)]
pub struct ClockedGain {
    evaluations: u64,
}

fn units() -> Vec<md::Unit> {
    vec![
        md::Unit {
            name: "s".into(),
            base_unit: Some(md::BaseUnit {
                s: Some(1),
                ..Default::default()
            }),
            display_units: vec![],
        },
        md::Unit {
            name: "Hz".into(),
            base_unit: Some(md::BaseUnit {
                s: Some(-1),
                ..Default::default()
            }),
            display_units: vec![],
        },
    ]
}

fn mode_type() -> md::TypeDefinition {
    let item = |name: &str, value, d: &str| md::EnumerationItem {
        name: name.into(),
        value,
        description: Some(d.into()),
    };
    md::TypeDefinition::EnumerationType(md::EnumerationType {
        name: "Mode".into(),
        description: Some("Sign of the gain".into()),
        quantity: None,
        items: vec![
            item("Gain", mode::GAIN, "y = gain*u + offset"),
            item("Negate", mode::NEGATE, "y = -gain*u + offset"),
        ],
    })
}

impl FmuModel for ClockedGain {
    fn description() -> FmuDescription {
        use vr::*;
        let mut d = FmuDescription::new("ClockedGain", "ClockedGain");
        d.description = Some("Clocked gain: test fixture of the FMI layer".into());
        d.version = Some(env!("CARGO_PKG_VERSION").into());
        d.default_experiment = Some((0.0, 1.0, 0.01));
        d.units = units();
        d.type_definitions = vec![mode_type()];
        d.variables = vec![
            Variable::clock(
                "sample_clock",
                SAMPLE_CLOCK,
                ClockSpec::fixed_from_parameter(SAMPLE_PERIOD).with_resolution(1_000_000),
            )
            .description("Periodic sample clock, interval = sample_period"),
            Variable::clock("trigger_clock", TRIGGER_CLOCK, ClockSpec::triggered())
                .description("Triggered clock: latch offset_in and frame_in"),
            Variable::clock("threshold_clock", THRESHOLD_CLOCK, ClockSpec::triggered())
                .output()
                .description("Ticks at a sample tick whose sum(y) exceeds threshold"),
            Variable::float64("u", U)
                .input()
                .discrete()
                .clocked_by(&[SAMPLE_CLOCK])
                .dims(&[N])
                .start_f64(&[0.0; N])
                .description("Sampled input"),
            Variable::float64("offset_in", OFFSET_IN)
                .input()
                .discrete()
                .clocked_by(&[TRIGGER_CLOCK])
                .start_f64(&[0.0])
                .description("Offset, latched at trigger_clock ticks"),
            Variable::boolean("enable", ENABLE)
                .input()
                .discrete()
                .start(Start::Boolean(vec![true]))
                .description("y = 0 when false"),
            Variable::binary("frame_in", FRAME_IN, None, Some(8))
                .input()
                .discrete()
                .clocked_by(&[TRIGGER_CLOCK])
                .start(Start::Binary(vec![vec![]]))
                .description("Up to 8 bytes, latched at trigger_clock ticks"),
            Variable::float64("y", Y)
                .output()
                .discrete()
                .clocked_by(&[SAMPLE_CLOCK])
                .dims(&[N])
                .description("y = s*gain*u + offset_latched"),
            Variable::float64("y_held", Y_HELD)
                .output()
                .discrete()
                .dims(&[N])
                .description("Zero-order hold of y, readable in Step Mode"),
            Variable::uint64("tick_count", TICK_COUNT)
                .output()
                .discrete()
                .description("Number of sample_clock ticks"),
            Variable::float64("y_sum", Y_SUM)
                .output()
                .discrete()
                .clocked_by(&[THRESHOLD_CLOCK])
                .description("sum(y) at a threshold_clock tick"),
            Variable::binary("frame_out", FRAME_OUT, None, Some(8))
                .output()
                .discrete()
                .description("The last latched frame_in"),
            Variable::int32("trigger_count", TRIGGER_COUNT)
                .output()
                .discrete()
                .description("Number of trigger_clock ticks"),
            Variable::float64("sample_period", SAMPLE_PERIOD)
                .parameter()
                .unit("s")
                .range(1e-6, 1e6)
                .start_f64(&[0.01])
                .description("Interval of sample_clock"),
            Variable::float64("gain", GAIN)
                .tunable_parameter()
                .start_f64(&[2.0])
                .description("Gain"),
            Variable::string("label", LABEL)
                .parameter()
                .start(Start::String(vec!["clocked-gain".into()]))
                .description("Free text (\"panic\"/\"error\" are test hooks)"),
            Variable::enumeration("mode", MODE, "Mode")
                .parameter()
                .start(Start::Int64(vec![mode::GAIN]))
                .description("Sign of the gain"),
            Variable::float64("threshold", THRESHOLD)
                .parameter()
                .start_f64(&[10.0])
                .description("threshold_clock ticks when sum(y) exceeds this"),
            Variable::float64("sample_rate", SAMPLE_RATE)
                .calculated_parameter()
                .unit("Hz")
                .description("1 / sample_period"),
            Variable::float64("offset_latched", OFFSET_LATCHED)
                .local()
                .discrete()
                .initial(Initial::Exact)
                .start_f64(&[0.0])
                .description("offset_in as of the last trigger_clock tick"),
            Variable::float64("acc", ACC)
                .local()
                .discrete()
                .clocked_by(&[SAMPLE_CLOCK])
                .previous(ACC)
                .initial(Initial::Exact)
                .start_f64(&[0.0])
                .description("Clocked state: running sum of y[0]"),
        ];
        d
    }

    fn instantiate(_cx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(ClockedGain::default())
    }

    fn evaluate(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        use vr::*;
        self.evaluations += 1;
        let v = &mut *cx.values;
        match v.string(LABEL, 0)? {
            "panic" => panic!("test hook: label = \"panic\""),
            "error" => return Err(ModelError::new("test hook: label = \"error\"")),
            _ => {}
        }
        let period = v.f64(SAMPLE_PERIOD)?;
        v.set_f64s(SAMPLE_RATE, &[1.0 / period])?;
        if v.clock_active(SAMPLE_CLOCK)? {
            let s = if v.i64(MODE)? == mode::NEGATE {
                -1.0
            } else {
                1.0
            };
            let gain = v.f64(GAIN)?;
            let offset = v.f64(OFFSET_LATCHED)?;
            let enable = v.bool(ENABLE)?;
            let mut y = [0.0; N];
            let u = v.f64s(U)?;
            for (yi, ui) in y.iter_mut().zip(u) {
                // y = s·gain·u + offset_latched
                *yi = if enable { s * gain * ui + offset } else { 0.0 };
            }
            v.set_f64s(Y, &y)?;
            let sum: f64 = y.iter().sum();
            let exceeded = sum > v.f64(THRESHOLD)?;
            v.set_output_clock(THRESHOLD_CLOCK, exceeded)?;
            if exceeded {
                v.set_f64s(Y_SUM, &[sum])?;
            }
        }
        Ok(())
    }

    fn update_discrete_states(
        &mut self,
        cx: &mut Context<'_>,
    ) -> Result<DiscreteStatesUpdate, ModelError> {
        use vr::*;
        let v = &mut *cx.values;
        if v.clock_active(SAMPLE_CLOCK)? {
            let mut y = [0.0; N];
            y.copy_from_slice(v.f64s(Y)?);
            v.set_f64s(Y_HELD, &y)?;
            let n = v.u64(TICK_COUNT)?;
            v.set_u64s(TICK_COUNT, &[n + 1])?;
            let acc = v.f64(ACC)?;
            v.set_f64s(ACC, &[acc + y[0]])?;
        }
        if v.clock_active(TRIGGER_CLOCK)? {
            let off = v.f64(OFFSET_IN)?;
            v.set_f64s(OFFSET_LATCHED, &[off])?;
            let mut frame = [0u8; 8];
            let b = v.binary(FRAME_IN, 0)?;
            let len = b.len().min(8);
            frame[..len].copy_from_slice(&b[..len]);
            v.set_binary(FRAME_OUT, 0, &frame[..len])?;
            let c = v.i32(TRIGGER_COUNT)?;
            v.set_i32s(TRIGGER_COUNT, &[c.saturating_add(1)])?;
        }
        cx.log_event("discrete states updated");
        Ok(DiscreteStatesUpdate::default())
    }

    fn do_step(&mut self, _cx: &mut Context<'_>, _h: f64) -> Result<StepResult, ModelError> {
        // Purely discrete: nothing happens between ticks.
        Ok(StepResult::default())
    }

    /// The model-owned state: the evaluation counter.
    type State = u64;

    fn get_state(&self) -> u64 {
        self.evaluations
    }

    fn set_state(&mut self, state: &u64) -> Result<(), ModelError> {
        self.evaluations = *state;
        Ok(())
    }
}

impl ClockedGain {
    /// How often `evaluate` ran (model-owned state, part of the FMU state).
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }
}

fmi_layer::describe_fmu!(ClockedGain, "ClockedGain");
