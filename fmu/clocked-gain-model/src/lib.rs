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
//! FMI-LS-BUS 1.0 CAN network terminal `CAN` (FMI 3.0, the masters' LS-BUS
//! peer): `CAN.Rx_Clock` (VR 1004, triggered input clock) with `CAN.Rx_Data`
//! (VR 2005, Binary input, CAN 1.0.0 MIME type), `CAN.Tx_Clock` (VR 1005,
//! triggered output clock) with `CAN.Tx_Data` (VR 3007, Binary output) and the
//! configuration parameter `CAN.BusNotification` (VR 4007, fixed, false; true
//! is refused at `fmi3ExitInitializationMode`: the fixture neither sends nor
//! expects Confirm operations). In an Event Mode in which `CAN.Rx_Clock` is
//! active, every CAN Transmit operation (op code 0x10) of `CAN.Rx_Data` is sent
//! back on `CAN.Tx_Data` with the identifier + 1 (wrapped within its 11 or 29
//! bits; Ide, Rtr and Data unchanged), in order, and `CAN.Tx_Clock` ticks in the
//! same Event Mode, so the master can read the echo at once. Other operations
//! are ignored; malformed ones (a bad length, a CAN Transmit with an invalid
//! field) are skipped with a warning (a framing error ends the value). No
//! operation arrives: no tick.
//!
//! Test hooks (fixture only): `label = "panic"` makes the model panic and
//! `label = "error"` makes it return an error at its next evaluation.
//!
//! This crate is the fixture's model library (no C symbols); the binary
//! `libClockedGain.so` is the thin cdylib crate `clocked-gain-fmu`.

use fmi_layer::model_description as md;
use fmi_layer::table::{Initial, Start};
use fmi_layer::{
    BusTerminal, ClockSpec, Context, DiscreteStatesUpdate, FmuDescription, FmuModel,
    InstantiateContext, ModelError, StepResult, Variable,
};

/// Value references, grouped by role (1xxx clocks, 2xxx inputs, 3xxx outputs,
/// 4xxx parameters, 5xxx locals).
pub mod vr {
    pub const SAMPLE_CLOCK: u32 = 1001;
    pub const TRIGGER_CLOCK: u32 = 1002;
    pub const THRESHOLD_CLOCK: u32 = 1003;
    pub const CAN_RX_CLOCK: u32 = 1004;
    pub const CAN_TX_CLOCK: u32 = 1005;
    pub const U: u32 = 2001;
    pub const OFFSET_IN: u32 = 2002;
    pub const ENABLE: u32 = 2003;
    pub const FRAME_IN: u32 = 2004;
    pub const CAN_RX_DATA: u32 = 2005;
    pub const Y: u32 = 3001;
    pub const Y_HELD: u32 = 3002;
    pub const TICK_COUNT: u32 = 3003;
    pub const Y_SUM: u32 = 3004;
    pub const FRAME_OUT: u32 = 3005;
    pub const TRIGGER_COUNT: u32 = 3006;
    pub const CAN_TX_DATA: u32 = 3007;
    pub const SAMPLE_PERIOD: u32 = 4001;
    pub const GAIN: u32 = 4002;
    pub const LABEL: u32 = 4003;
    pub const MODE: u32 = 4004;
    pub const THRESHOLD: u32 = 4005;
    pub const SAMPLE_RATE: u32 = 4006;
    pub const CAN_BUS_NOTIFICATION: u32 = 4007;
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

/// The MIME type of `CAN.Rx_Data` and `CAN.Tx_Data` (FMI-LS-BUS 1.0 CAN).
pub use fmi_layer::fmi3::terminals::CAN_MIME_TYPE;

/// The fixture model. All variables live in the layer's value store; the model
/// itself only counts its evaluations (to show that FMU state covers model-owned
/// state too).
#[derive(Debug, Default)]
pub struct ClockedGain {
    evaluations: u64,
    /// Scratch: the `CAN.Tx_Data` being built (not state: rebuilt from
    /// `CAN.Rx_Data` at every evaluation; kept to reuse its allocation).
    tx: Vec<u8>,
}

/// What [`echo_can_transmits`] did with one `Rx_Data` value.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Echo {
    /// CAN Transmit operations sent back.
    pub echoed: usize,
    /// Well-framed operations of other kinds, ignored.
    pub ignored: usize,
    /// Malformed operations skipped (a framing error counts once and ends the
    /// value).
    pub malformed: usize,
}

/// FMI-LS-BUS op code of CAN Transmit (FMI-LS-BUS 1.0, CAN operations).
const CAN_TRANSMIT: u32 = 0x10;
/// Fixed part of a CAN Transmit: OP code, Length, ID, Ide, Rtr, Data Length.
const CAN_TRANSMIT_FIXED: usize = 16;

fn le_u32(b: &[u8], at: usize) -> Option<u32> {
    b.get(at..at + 4)
        .and_then(|x| x.try_into().ok())
        .map(u32::from_le_bytes)
}

/// Appends to `tx` every CAN Transmit of the bus operations in `rx`, with the
/// identifier + 1 (wrapped within 11 bits, or 29 bits when Ide is set) and
/// Ide, Rtr and Data as received; other operations are ignored, malformed
/// ones skipped by their Length (a framing error ends the walk).
pub fn echo_can_transmits(rx: &[u8], tx: &mut Vec<u8>) -> Echo {
    let mut n = Echo::default();
    let mut pos = 0;
    while pos < rx.len() {
        let op = &rx[pos..];
        let (Some(code), Some(len)) = (le_u32(op, 0), le_u32(op, 4)) else {
            n.malformed += 1;
            break;
        };
        let len = len as usize;
        if len < 8 || len > op.len() {
            n.malformed += 1;
            break;
        }
        pos += len;
        if code != CAN_TRANSMIT {
            n.ignored += 1;
            continue;
        }
        let op = &op[..len];
        let (Some(id), Some(&ide), Some(&rtr), Some(dl)) = (
            le_u32(op, 8),
            op.get(12),
            op.get(13),
            op.get(14..16).map(|d| u16::from_le_bytes([d[0], d[1]])),
        ) else {
            n.malformed += 1;
            continue;
        };
        let width = if ide == 1 { 0x1FFF_FFFF } else { 0x7FF };
        let dl = usize::from(dl);
        if ide > 1 || rtr > 1 || id > width || dl > 8 || CAN_TRANSMIT_FIXED + dl != len {
            n.malformed += 1;
            continue;
        }
        let echo_id = if id == width { 0 } else { id + 1 };
        tx.extend_from_slice(&CAN_TRANSMIT.to_le_bytes());
        tx.extend_from_slice(&(len as u32).to_le_bytes());
        tx.extend_from_slice(&echo_id.to_le_bytes());
        tx.extend_from_slice(&op[12..]);
        n.echoed += 1;
    }
    n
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
        d.variables.extend(can_terminal_variables());
        d.bus_terminals = vec![BusTerminal {
            name: "CAN".into(),
            description: Some(
                "CAN echo: every CAN Transmit received is sent back with the identifier + 1".into(),
            ),
            rx_data: "CAN.Rx_Data".into(),
            rx_clock: "CAN.Rx_Clock".into(),
            tx_data: "CAN.Tx_Data".into(),
            tx_clock: "CAN.Tx_Clock".into(),
            bus_notification: Some("CAN.BusNotification".into()),
        }];
        d
    }

    fn exit_initialization_mode(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        if cx.values.bool(vr::CAN_BUS_NOTIFICATION)? {
            return Err(ModelError::new(
                "CAN.BusNotification = true is not supported: this FMU neither sends nor expects \
                 Confirm operations (set it false)",
            ));
        }
        Ok(())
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
        let echo = v.clock_active(CAN_RX_CLOCK)? && {
            self.tx.clear();
            let n = echo_can_transmits(v.binary(CAN_RX_DATA, 0)?, &mut self.tx);
            if n.malformed > 0 {
                cx.warn(&format!(
                    "CAN.Rx_Data: {} malformed bus operation(s) skipped ({} echoed, {} ignored)",
                    n.malformed, n.echoed, n.ignored
                ));
            }
            n.echoed > 0
        };
        if echo {
            cx.values.set_binary(CAN_TX_DATA, 0, &self.tx)?;
        }
        cx.values.set_output_clock(CAN_TX_CLOCK, echo)?;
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

/// The variables of the `CAN` bus terminal (FMI 3.0 only).
fn can_terminal_variables() -> Vec<Variable> {
    use vr::*;
    vec![
        Variable::clock("CAN.Rx_Clock", CAN_RX_CLOCK, ClockSpec::triggered())
            .description("FMI-LS-BUS: ticks when CAN.Rx_Data carries bus operations"),
        Variable::clock("CAN.Tx_Clock", CAN_TX_CLOCK, ClockSpec::triggered())
            .output()
            .description("FMI-LS-BUS: ticks when CAN.Tx_Data carries the echo"),
        Variable::binary("CAN.Rx_Data", CAN_RX_DATA, Some(CAN_MIME_TYPE), None)
            .input()
            .discrete()
            .clocked_by(&[CAN_RX_CLOCK])
            .start(Start::Binary(vec![vec![]]))
            .description("FMI-LS-BUS CAN bus operations received"),
        Variable::binary("CAN.Tx_Data", CAN_TX_DATA, Some(CAN_MIME_TYPE), None)
            .output()
            .discrete()
            .clocked_by(&[CAN_TX_CLOCK])
            .description("The CAN Transmit operations received, identifier + 1"),
        Variable::boolean("CAN.BusNotification", CAN_BUS_NOTIFICATION)
            .parameter()
            .start(Start::Boolean(vec![false]))
            .description("FMI-LS-BUS bus notifications (Confirm): not supported, must be false"),
    ]
}

impl ClockedGain {
    /// How often `evaluate` ran (model-owned state, part of the FMU state).
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }
}

fmi_layer::describe_fmu!(ClockedGain, "ClockedGain");
