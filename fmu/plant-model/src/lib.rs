#![deny(clippy::unwrap_used)]
//! `HandObjectPlant`: the hand-object plant of the `hand-object-plant` crate as an
//! FMI 3.0 Co-Simulation FMU whose only clocks are those of its CAN bus terminal
//! (so it needs `eventModeUsed`; the public interface is
//! `fmu/INTERFACE.md`).
//!
//! This crate is the FMU's model library (no C symbols): the model type, its
//! variable table, the modelDescription (FMI 3.0 and 2.0) and the documentation
//! page. The binaries are the thin cdylib crates `hand-object-plant-fmu`
//! (`fmi3*`, `libHandObjectPlant.so`) and `hand-object-plant-fmi2`.
//!
//! - Joint torques `tau` in, held over each communication step; any step size
//!   (`canHandleVariableCommunicationStepSize`): the scenario's RK4 integrator is
//!   mapped to a maximum substep of T_s / substeps, so a step of any length uses
//!   substeps no longer than the scenario's (a step of T_s uses exactly `substeps`).
//! - The scenario (parameter `scenario`: a built-in name or a TOML file path) is
//!   built at instantiation with the start values ("paper-sim") and rebuilt when a
//!   parameter differs at the next evaluation in Initialization Mode or at
//!   `fmi3ExitInitializationMode`. A bad scenario or override is an `fmi3Error`
//!   whose log names the file and the field.
//! - The calculated parameters `length_scale`, `mass_scale` (the built hand's scales),
//!   `contact_mu` (the contacts' friction coefficient), `sample_period` and `gravity`
//!   (the scenario's T_s and |g|) are written at each build:
//!   readable in Initialization Mode after the parameters are set, and after it. A
//!   scenario that cannot be built makes the read an error naming the reason (and
//!   leaves them NaN, not the previous build's values).
//! - Outputs are sensed once per build (Initialization Mode) and once after each
//!   `fmi3DoStep` (the sensor noise generator, when on, advances once per sample).
//! - FMU state ([`PlantFmuState`]): the plain-data `PlantState` (bit-exact, no
//!   scratch), the parameters it was built from and the bus node's state; the
//!   layer serialises it.
//! - FMI 3.0 only: the FMI-LS-BUS CAN terminal `CAN` (the hand's bus node,
//!   [`bus`]), active with `coupling = bus`: torques from the host's SET_TORQUE
//!   frames instead of `tau`, TACTILE and POSITION frames on `CAN.Tx_Data` at
//!   t = 0 and at the end of each `fmi3DoStep` that reaches a sample instant
//!   (`eventHandlingNeeded`). With `coupling = arrays` (the default) the terminal
//!   is inert: Rx values are counted and ignored, `CAN.Tx_Clock` never ticks.
//!   The FMI 2.0 build has none of these variables.

pub mod bus;

use allegro_can::Codec;
use allegro_can::joint_map::JointMap;
use bus::{BusConfig, BusNode};
use fmi_layer::model_description as md;
use fmi_layer::table::Start;
use fmi_layer::{
    BusTerminal, ClockSpec, Context, DiscreteStatesUpdate, FmuDescription, FmuModel,
    InstantiateContext, ModelError, StepResult, Values, Variable,
};
use hand_model::HandSensors;
use hand_object_plant::scenario::{
    CompliantIntegrator, IntegratorSection, SupportSection, WrenchSection,
};
use hand_object_plant::{HandKind, PlantInput, PlantState, PlantWorkspace, Scenario, ScenarioFile};
use serde::{Deserialize, Serialize};

/// Number of contacts (fingers) the FMU is built for.
pub const N: usize = 3;
/// Number of actuated joints the FMU is built for.
pub const M: usize = 9;

/// Value references (`fmu/INTERFACE.md`).
pub mod vr {
    pub const TAU: u32 = 2001;
    pub const Q: u32 = 3001;
    pub const QD: u32 = 3002;
    pub const P_FC: u32 = 3003;
    pub const CONTACT_VALID: u32 = 3004;
    pub const N_G: u32 = 3005;
    pub const OBJECT_POSITION: u32 = 3006;
    pub const OBJECT_ORIENTATION: u32 = 3007;
    pub const CONTACT_FORCE: u32 = 3008;
    pub const REQUIRED_FRICTION: u32 = 3009;
    pub const SLIPPING: u32 = 3010;
    pub const SCENARIO: u32 = 4001;
    pub const FRICTION_ENFORCED: u32 = 4002;
    pub const MU: u32 = 4003;
    pub const DISTURBANCE: u32 = 4004;
    pub const CONTACT_STIFFNESS: u32 = 4005;
    pub const SUBSTEPS: u32 = 4006;
    pub const DISTURBANCE_OVERRIDE: u32 = 4007;
    pub const IMPLICIT_CONTACTS: u32 = 4008;
    pub const SUPPORT_PLANE: u32 = 4009;
    pub const SUPPORT_DEPTH: u32 = 4010;
    pub const SUPPORT_MU: u32 = 4011;
    pub const DISTURBANCE_RISE_TIME: u32 = 4012;
    /// Calculated parameters: what the plant built from its scenario and overrides.
    pub const LENGTH_SCALE: u32 = 4101;
    pub const MASS_SCALE: u32 = 4102;
    pub const CONTACT_MU: u32 = 4103;
    pub const SAMPLE_PERIOD: u32 = 4104;
    pub const GRAVITY: u32 = 4105;
    /// The CAN bus terminal (FMI 3.0 only).
    pub const CAN_RX_CLOCK: u32 = 1001;
    pub const CAN_TX_CLOCK: u32 = 1002;
    pub const CAN_RX_DATA: u32 = 2101;
    pub const CAN_TX_DATA: u32 = 3101;
    pub const BUS_COUNTERS: u32 = 3102;
    pub const CAN_BUS_NOTIFICATION: u32 = 4201;
    pub const COUPLING: u32 = 4202;
    pub const BUS_JOINT_MAP: u32 = 4203;
    pub const BUS_DEVICE_ID: u32 = 4204;
    pub const BUS_TACTILE_ID: u32 = 4205;
}

/// Items of the `Coupling` enumeration (parameter `coupling`).
pub mod coupling {
    /// `tau` in, the sensor arrays out (the default); the bus terminal is inert.
    pub const ARRAYS: i64 = 1;
    /// The hand's CAN bus node: torques from SET_TORQUE, frames out on `CAN.Tx_Data`.
    pub const BUS: i64 = 2;
}

/// The start value of `bus_joint_map`: the joint-mapping file of the emulated
/// paper hand (`examples/hil/paper_sim_joint_map.toml`).
pub const DEFAULT_BUS_JOINT_MAP: &str =
    include_str!("../../../examples/hil/paper_sim_joint_map.toml");

/// The scenario built when `scenario` keeps its start value.
pub const DEFAULT_SCENARIO: &str = "paper-sim";

/// The parameters a scenario is built from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Key {
    scenario: String,
    friction_enforced: bool,
    mu: f64,
    disturbance_override: bool,
    disturbance: [f64; 6],
    contact_stiffness: f64,
    substeps: i32,
    implicit_contacts: bool,
    support_plane: bool,
    support_depth: f64,
    support_mu: f64,
    disturbance_rise_time: f64,
}

impl Key {
    fn from_values(v: &Values) -> Result<Key, ModelError> {
        let mut disturbance = [0.0; 6];
        disturbance.copy_from_slice(v.f64s(vr::DISTURBANCE)?);
        Ok(Key {
            scenario: v.string(vr::SCENARIO, 0)?.to_string(),
            friction_enforced: v.bool(vr::FRICTION_ENFORCED)?,
            mu: v.f64(vr::MU)?,
            disturbance_override: v.bool(vr::DISTURBANCE_OVERRIDE)?,
            disturbance,
            contact_stiffness: v.f64(vr::CONTACT_STIFFNESS)?,
            substeps: v.i32(vr::SUBSTEPS)?,
            implicit_contacts: v.bool(vr::IMPLICIT_CONTACTS)?,
            support_plane: v.bool(vr::SUPPORT_PLANE)?,
            support_depth: v.f64(vr::SUPPORT_DEPTH)?,
            support_mu: v.f64(vr::SUPPORT_MU)?,
            disturbance_rise_time: v.f64(vr::DISTURBANCE_RISE_TIME)?,
        })
    }

    /// Names the active overrides (appended to scenario errors).
    fn overrides(&self) -> String {
        let mut o = vec![format!(
            "friction_enforced = {} (contact.friction_enforced)",
            self.friction_enforced
        )];
        if self.mu >= 0.0 {
            o.push(format!("mu = {} (contact.mu)", self.mu));
        }
        if self.disturbance_override {
            o.push(format!(
                "disturbance = {:?} (the step wrench at t_s = 0)",
                self.disturbance
            ));
        }
        if self.contact_stiffness > 0.0 {
            o.push(format!(
                "contact_stiffness = {} (contact.k_n_N_per_m)",
                self.contact_stiffness
            ));
        }
        if self.substeps > 0 {
            o.push(format!("substeps = {} (integrator)", self.substeps));
        }
        if self.implicit_contacts {
            o.push("implicit_contacts = true (integrator.compliant = \"ros2\")".into());
        }
        if self.support_plane {
            o.push(format!(
                "support_plane = true, support_depth = {}, support_mu = {} ([support])",
                self.support_depth, self.support_mu
            ));
        }
        if self.disturbance_rise_time != 0.0 {
            o.push(format!(
                "disturbance_rise_time = {} (disturbance_rise_time_s)",
                self.disturbance_rise_time
            ));
        }
        o.join(", ")
    }
}

/// The parameters of the bus terminal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BusKey {
    coupling: i64,
    joint_map: String,
    device_id: i32,
    tactile_id: i32,
    bus_notification: bool,
}

impl BusKey {
    fn from_values(v: &Values) -> Result<BusKey, ModelError> {
        Ok(BusKey {
            coupling: v.i64(vr::COUPLING)?,
            joint_map: v.string(vr::BUS_JOINT_MAP, 0)?.to_string(),
            device_id: v.i32(vr::BUS_DEVICE_ID)?,
            tactile_id: v.i32(vr::BUS_TACTILE_ID)?,
            bus_notification: v.bool(vr::CAN_BUS_NOTIFICATION)?,
        })
    }

    /// The start values (arrays coupling, the paper map, ids 0).
    fn start() -> BusKey {
        BusKey {
            coupling: coupling::ARRAYS,
            joint_map: DEFAULT_BUS_JOINT_MAP.to_string(),
            device_id: 0,
            tactile_id: 0,
            bus_notification: false,
        }
    }
}

/// Checks the bus parameters (in either coupling) and builds the bus node's
/// configuration for `coupling = bus`.
fn build_bus(
    k: &BusKey,
    sample_period_s: f64,
) -> Result<Option<(BusConfig, JointMap)>, ModelError> {
    if k.bus_notification {
        return Err(ModelError::new(
            "parameter `CAN.BusNotifications` = true: this plant neither produces nor expects bus notifications (CAN Confirm operations); leave it false",
        ));
    }
    let map = JointMap::from_toml(&k.joint_map)
        .map_err(|e| ModelError::new(format!("parameter `bus_joint_map`: {e}")))?;
    map.check_sizes(M, N)
        .map_err(|e| ModelError::new(format!("parameter `bus_joint_map`: {e}")))?;
    let codec = Codec {
        device: bus::device_id("bus_device_id", k.device_id).map_err(ModelError::new)?,
        tactile_device: bus::device_id("bus_tactile_id", k.tactile_id).map_err(ModelError::new)?,
    };
    Ok((k.coupling == coupling::BUS).then(|| (BusConfig::new(&map, codec, sample_period_s), map)))
}

/// Reads, overrides and builds the scenario of `key`.
fn build(key: &Key) -> Result<Scenario, ModelError> {
    let (text, label) = match ScenarioFile::embedded(&key.scenario) {
        Some(t) => (t.to_string(), format!("{}.toml", key.scenario)),
        None => match hand_object_plant::scenario::read_scenario_text(std::path::Path::new(
            &key.scenario,
        )) {
            Ok(t) => (t, key.scenario.clone()),
            Err(e) => {
                return Err(ModelError::new(format!(
                    "parameter `scenario` = {:?}: neither a built-in scenario ({}) nor a readable file: {e}",
                    key.scenario,
                    Scenario::names().collect::<Vec<_>>().join(", ")
                )));
            }
        },
    };
    let mut file = ScenarioFile::parse(&text, &label)
        .map_err(|e| ModelError::new(format!("parameter `scenario`: {e}")))?;
    apply_overrides(&mut file, key);
    let sc = Scenario::build(file, &label).map_err(|e| {
        ModelError::new(format!(
            "parameter `scenario`: {e} (with the overrides {})",
            key.overrides()
        ))
    })?;
    let (n, m) = (sc.model.n_fingers(), sc.model.n_joints());
    if n != N || m != M {
        return Err(ModelError::new(format!(
            "parameter `scenario`: {label}: hand.fingers gives n = {n} contacts and m = {m} joints; this FMU is built for n = {N}, m = {M}"
        )));
    }
    Ok(sc)
}

/// Applies the FMU's parameter overrides to the scenario file (validated by the
/// plant when it is built).
fn apply_overrides(file: &mut ScenarioFile, key: &Key) {
    file.contact.friction_enforced = key.friction_enforced;
    if key.mu >= 0.0 {
        file.contact.mu = key.mu;
    }
    if key.contact_stiffness > 0.0 {
        file.contact.k_n_N_per_m = key.contact_stiffness;
    }
    // the parameter decides, like friction_enforced: false = no plane
    file.support = key.support_plane.then(|| SupportSection {
        depth_m: (key.support_depth >= 0.0).then_some(key.support_depth),
        mu: key.support_mu,
    });
    if key.disturbance_rise_time != 0.0 {
        file.disturbance_rise_time_s = key.disturbance_rise_time;
    }
    if key.disturbance_override {
        file.wrench
            .retain(|w| !matches!(w, WrenchSection::Step { t_s, .. } if *t_s == 0.0));
        file.wrench.push(WrenchSection::Step {
            t_s: 0.0,
            w_N_Nm: key.disturbance,
        });
    }
    // Substeps are per sample period T_s: express them as a maximum substep so that
    // any communication step size is integrated with substeps no longer than that.
    // A file that gives both bonded keys is left as it is: the plant refuses it,
    // naming the field. `implicit_contacts` puts the compliant contacts on ROS2
    // (bonded ones keep RK4): with T_s / `substeps` if that is set, else
    // IMPLICIT_CONTACTS_MAX_SUBSTEP_S (not the scenario's RK4 substep, which is sized
    // for RK4); a scenario already on ROS2 keeps its own substep.
    let fe = key.friction_enforced;
    // bonded contacts' coarse substeps only without the support plane (its compliant
    // contacts need the compliant substeps, as `ScenarioFile::plant_config`)
    let bonded = !fe && !key.support_plane;
    let file_ros2 = matches!(
        file.integrator,
        IntegratorSection::Rk4 {
            compliant: CompliantIntegrator::Ros2,
            ..
        }
    );
    let file_trapezoidal = matches!(
        file.integrator,
        IntegratorSection::Rk4 {
            compliant: CompliantIntegrator::Trapezoidal,
            ..
        }
    );
    let switch = fe && key.implicit_contacts && !file_ros2;
    let ts = file.sample_period_s;
    let per_period = |n: usize| (n >= 1 && ts.is_finite() && ts > 0.0).then(|| ts / n as f64);
    let max_substep = match file.integrator {
        IntegratorSection::Rk4 {
            bonded_substeps: Some(_),
            bonded_max_substep_s: Some(_),
            ..
        } => None,
        _ if key.substeps > 0 => per_period(key.substeps as usize),
        _ if switch => Some(IMPLICIT_CONTACTS_MAX_SUBSTEP_S),
        // already a maximum substep: any step size keeps it
        IntegratorSection::Rk4 {
            bonded_max_substep_s: Some(h),
            ..
        } if bonded => Some(h),
        IntegratorSection::Rk4 {
            bonded_substeps: Some(n),
            ..
        } if bonded => per_period(n),
        IntegratorSection::Rk4 {
            substeps: Some(n),
            max_substep_s: None,
            ..
        } => per_period(n),
        _ => None,
    };
    if let Some(h) = max_substep {
        // the contact model is decided by now: the compliant integrator only matters
        // with friction enforced. A scenario on the trapezoidal method keeps it (and
        // its keys) unless `substeps` or `implicit_contacts` asks for fixed substeps.
        let keep_trapezoidal = fe && file_trapezoidal && key.substeps <= 0 && !switch;
        let (tol_m, tol_rad, trapezoidal_max_substep_s) = match file.integrator {
            IntegratorSection::Rk4 {
                tol_m,
                tol_rad,
                trapezoidal_max_substep_s,
                ..
            } if keep_trapezoidal => (tol_m, tol_rad, trapezoidal_max_substep_s),
            _ => (None, None, None),
        };
        file.integrator = IntegratorSection::Rk4 {
            substeps: None,
            max_substep_s: Some(h),
            bonded_substeps: None,
            bonded_max_substep_s: None,
            compliant: if fe && (file_ros2 || key.implicit_contacts) {
                CompliantIntegrator::Ros2
            } else if keep_trapezoidal {
                CompliantIntegrator::Trapezoidal
            } else {
                CompliantIntegrator::Rk4
            },
            tol_m,
            tol_rad,
            trapezoidal_max_substep_s,
        };
    }
}

/// ROS2's maximum substep when `implicit_contacts` switches a scenario's compliant
/// contacts from RK4 (the substep validated on the paper scenario and at scale 1).
pub const IMPLICIT_CONTACTS_MAX_SUBSTEP_S: f64 = 1e-3;

/// The plant model behind the FMU.
pub struct HandObjectPlant {
    key: Key,
    scenario: Scenario,
    state: PlantState,
    /// The step's buffers (not part of the FMU state).
    ws: PlantWorkspace,
    sensors: HandSensors,
    input: PlantInput,
    started: bool,
    /// The outputs show the current state (false right after instantiation).
    outputs_written: bool,
    /// The bus parameters of the last `fmi3ExitInitializationMode`.
    bus_key: BusKey,
    /// The bus node's configuration (`coupling = bus` after initialization).
    bus_cfg: Option<BusConfig>,
    bus: BusNode,
    /// Index of the next sample instant with a report (t0 + k T_s).
    next_report: u64,
    /// The start time (the sample instants count from it).
    start_time_s: f64,
    /// The Tx value's buffer (not part of the FMU state).
    tx: Vec<u8>,
    /// An Rx value in `coupling = arrays` was logged (once per instance).
    rx_ignored_logged: bool,
}

impl std::fmt::Debug for HandObjectPlant {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HandObjectPlant")
            .field("scenario", &self.key.scenario)
            .field("t_s", &self.state.t_s)
            .finish_non_exhaustive()
    }
}

/// The `Coupling` enumeration type (parameter `coupling`).
fn coupling_type() -> md::TypeDefinition {
    let item = |name: &str, value, d: &str| md::EnumerationItem {
        name: name.into(),
        value,
        description: Some(d.into()),
    };
    md::TypeDefinition::EnumerationType(md::EnumerationType {
        name: "Coupling".into(),
        description: Some("How the plant is coupled to its controller".into()),
        quantity: None,
        items: vec![
            item(
                "arrays",
                coupling::ARRAYS,
                "tau in, sensor arrays out; the CAN terminal is inert",
            ),
            item(
                "bus",
                coupling::BUS,
                "the hand's CAN bus node: torques from SET_TORQUE frames, TACTILE and POSITION frames out",
            ),
        ],
    })
}

/// The CAN bus terminal's variables and parameters (FMI 3.0 only).
fn bus_variables() -> Vec<Variable> {
    use vr::*;
    let mime = Some(allegro_can::lsbus::MIME_TYPE);
    vec![
        Variable::clock("CAN.Rx_Clock", CAN_RX_CLOCK, ClockSpec::triggered())
            .description("Ticks when the host's bus operations arrive in CAN.Rx_Data"),
        Variable::clock("CAN.Tx_Clock", CAN_TX_CLOCK, ClockSpec::triggered())
            .output()
            .description("Ticks when CAN.Tx_Data holds the hand's frames: at t = 0 and at the end of each fmi3DoStep that reaches a sample instant k T_s (coupling = bus)"),
        Variable::binary("CAN.Rx_Data", CAN_RX_DATA, mime, None)
            .input()
            .discrete()
            .clocked_by(&[CAN_RX_CLOCK])
            .start(Start::Binary(vec![vec![]]))
            .description("The host's frames: zero or more FMI-LS-BUS CAN operations (SERVO_ON, SERVO_OFF, SET_TORQUE, SET_PERIOD, RTR INFORMATION/SERIAL are acted on)"),
        Variable::binary("CAN.Tx_Data", CAN_TX_DATA, mime, None)
            .output()
            .discrete()
            .clocked_by(&[CAN_TX_CLOCK])
            .depends_on(&[])
            .description("The hand's frames of one sample: 4 TACTILE, then 4 POSITION CAN Transmit operations (and pending RTR replies)"),
        Variable::uint64("bus_counters", BUS_COUNTERS)
            .output()
            .discrete()
            .dims(&[bus::N_COUNTERS])
            .depends_on(&[])
            .description("The bus node's counters: rx_values, rx_ignored, operations, format_errors, ops_ignored, can_frames, bad_frames, foreign_frames, config_frames, set_torque, commands, rtr_requests, hand_frames, tx_values, tx_frames (fmu/INTERFACE.md)"),
        Variable::boolean("CAN.BusNotifications", CAN_BUS_NOTIFICATION)
            .parameter()
            .start(Start::Boolean(vec![false]))
            .description("FMI-LS-BUS bus notifications (Confirm operations): not supported, must stay false (true is refused at fmi3ExitInitializationMode)"),
        Variable::enumeration("coupling", COUPLING, "Coupling")
            .parameter()
            .start(Start::Int64(vec![coupling::ARRAYS]))
            .description("arrays: tau in, sensor arrays out (the CAN terminal inert); bus: the hand's CAN bus node (tau ignored)"),
        Variable::string("bus_joint_map", BUS_JOINT_MAP)
            .parameter()
            .start(Start::String(vec![DEFAULT_BUS_JOINT_MAP.into()]))
            .description("Text of the HIL joint-mapping file (TOML, as examples/hil/*.toml): FMU joints and contacts on the hand's 16 joints and 4 tactile fingers, locked joints, torque and length scales; checked at fmi3ExitInitializationMode"),
        Variable::int32("bus_device_id", BUS_DEVICE_ID)
            .parameter()
            .range(0.0, 3.0)
            .start(Start::Int32(vec![0]))
            .description("The hand's Allegro device id 0..3 (the low two bits of its CAN ids)"),
        Variable::int32("bus_tactile_id", BUS_TACTILE_ID)
            .parameter()
            .range(0.0, 3.0)
            .start(Start::Int32(vec![0]))
            .description("The tactile sensors' id 0..3 (the low two bits of the TACTILE ids 0x540..0x54F)"),
    ]
    .into_iter()
    .map(Variable::fmi3_only)
    .collect()
}

fn units() -> Vec<md::Unit> {
    fmi_layer::units::si(&["s", "rad", "rad/s", "m", "1", "N", "N.m", "N/m", "m/s2"])
}

/// DefaultExperiment of the default scenario: (0, duration, T_s).
fn default_experiment() -> (f64, f64, f64) {
    ScenarioFile::embedded(DEFAULT_SCENARIO)
        .and_then(|t| ScenarioFile::parse(t, DEFAULT_SCENARIO).ok())
        .map_or((0.0, 15.0, 0.003), |f| {
            (0.0, f.duration_s, f.sample_period_s)
        })
}

impl HandObjectPlant {
    fn new(key: Key) -> Result<Self, ModelError> {
        let scenario = build(&key)?;
        let state = scenario.initial.clone();
        let ws = scenario.model.workspace();
        let sensors = scenario.model.sensors_buffer();
        Ok(HandObjectPlant {
            key,
            state,
            ws,
            sensors,
            input: PlantInput::zeros(M),
            scenario,
            started: false,
            outputs_written: false,
            bus_key: BusKey::start(),
            bus_cfg: None,
            bus: BusNode::default(),
            next_report: 0,
            start_time_s: 0.0,
            tx: Vec::with_capacity(512),
            rx_ignored_logged: false,
        })
    }

    /// Rebuilds the scenario if the parameters changed; outputs are re-sensed then.
    fn ensure_loaded(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        let key = Key::from_values(cx.values)?;
        if key != self.key {
            let scenario = match build(&key) {
                Ok(s) => s,
                Err(e) => {
                    // the calculated parameters describe no scenario now: never the
                    // previous build's values (the instance goes to the error state)
                    for r in [
                        vr::LENGTH_SCALE,
                        vr::MASS_SCALE,
                        vr::CONTACT_MU,
                        vr::SAMPLE_PERIOD,
                        vr::GRAVITY,
                    ] {
                        cx.values.set_f64s(r, &[f64::NAN])?;
                    }
                    return Err(e);
                }
            };
            cx.log_event(&format!(
                "scenario {:?} built ({})",
                key.scenario,
                key.overrides()
            ));
            self.state = scenario.initial.clone();
            self.ws = scenario.model.workspace();
            self.sensors = scenario.model.sensors_buffer();
            self.scenario = scenario;
            self.key = key;
            self.outputs_written = false;
        }
        if !self.outputs_written {
            self.write_calculated_parameters(cx.values)?;
            self.write_outputs(cx.values)?;
            self.outputs_written = true;
        }
        Ok(())
    }

    /// Publishes what the plant built (once per build): the hand's length and mass
    /// scales and the friction coefficient of its contacts (`mu` if that override
    /// is >= 0, else the scenario's `contact.mu`).
    fn write_calculated_parameters(&self, v: &mut Values) -> Result<(), ModelError> {
        let hand = match self.scenario.model.hand() {
            HandKind::Allegro(h) => h.config(),
            HandKind::PointFingers(_) => {
                return Err(ModelError::new(
                    "the plant's hand is not the Allegro model: it has no length or mass scale",
                ));
            }
        };
        v.set_f64s(vr::LENGTH_SCALE, &[hand.length_scale])?;
        v.set_f64s(vr::MASS_SCALE, &[hand.mass_scale])?;
        v.set_f64s(vr::CONTACT_MU, &[self.scenario.model.config().contact.mu])?;
        v.set_f64s(vr::SAMPLE_PERIOD, &[self.scenario.file.sample_period_s])?;
        v.set_f64s(
            vr::GRAVITY,
            &[self.scenario.file.gravity.acceleration_m_per_s2],
        )?;
        Ok(())
    }

    /// Senses the current state (once per sample) and writes every output.
    fn write_outputs(&mut self, v: &mut Values) -> Result<(), ModelError> {
        self.scenario
            .model
            .sense(&mut self.state, &mut self.sensors);
        let s = &self.sensors;
        let st = &self.state;
        v.set_f64s(vr::Q, s.q.as_slice())?;
        v.set_f64s(vr::QD, s.qd.as_slice())?;
        // the per-contact outputs written in place, element by element
        let reports = &st.reports[..N];
        fill(v.f64s_mut(vr::P_FC)?, "p_fc", 3, |i| s.p_fc_F[i / 3][i % 3])?;
        v.set_bools(vr::CONTACT_VALID, &s.contact_valid)?;
        v.set_f64s(vr::N_G, s.n_g_P.as_slice())?;
        v.set_f64s(vr::OBJECT_POSITION, st.object.p_P_m.as_slice())?;
        let q = st.object.q_PO.quaternion();
        v.set_f64s(vr::OBJECT_ORIENTATION, &[q.w, q.i, q.j, q.k])?;
        fill(v.f64s_mut(vr::CONTACT_FORCE)?, "contact_force", 3, |i| {
            reports[i / 3].f_C_N[i % 3]
        })?;
        fill(
            v.f64s_mut(vr::REQUIRED_FRICTION)?,
            "required_friction",
            1,
            |i| reports[i].beta,
        )?;
        fill(v.bools_mut(vr::SLIPPING)?, "slipping", 1, |i| {
            reports[i].slipping
        })?;
        Ok(())
    }

    /// The plant state (tests).
    pub fn state(&self) -> &PlantState {
        &self.state
    }

    /// The bus node (tests).
    pub fn bus_node(&self) -> &BusNode {
        &self.bus
    }

    /// Writes one report (and pending replies) to `CAN.Tx_Data` and ticks
    /// `CAN.Tx_Clock`, from the outputs as they are now.
    fn send_report(&mut self, v: &mut Values) -> Result<(), ModelError> {
        let Some(cfg) = &self.bus_cfg else {
            return Ok(());
        };
        if !self.bus.has_report() {
            return Ok(());
        }
        self.tx.clear();
        self.bus.encode_report(
            cfg,
            v.f64s(vr::Q)?,
            v.f64s(vr::P_FC)?,
            v.bools(vr::CONTACT_VALID)?,
            &mut self.tx,
        );
        v.set_binary(vr::CAN_TX_DATA, 0, &self.tx)?;
        v.activate_output_clock(vr::CAN_TX_CLOCK)?;
        v.set_u64s(vr::BUS_COUNTERS, &self.bus.counters)
    }

    /// At the end of a step to `t_end`: the report of the sample instant it
    /// reached (none if it ends before the next one).
    fn report_if_due(&mut self, cx: &mut Context<'_>, t_end: f64) -> Result<(), ModelError> {
        let Some(cfg) = &self.bus_cfg else {
            return Ok(());
        };
        let ts = cfg.sample_period_s;
        #[allow(clippy::cast_precision_loss)]
        let due = self.start_time_s + self.next_report as f64 * ts;
        let tol = 1e-6 * ts;
        if t_end < due - tol {
            return Ok(());
        }
        if t_end > due + tol {
            cx.warn(&format!(
                "fmi3DoStep to t = {t_end} stepped over the sample instant t = {due}: the report of that instant is sent at t = {t_end} (step to the sample instants k T_s, T_s = {ts} s)"
            ));
        }
        let k = ((t_end - self.start_time_s) / ts + 1e-6).floor();
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        {
            self.next_report = k.max(0.0) as u64 + 1;
        }
        self.send_report(cx.values)
    }
}

/// The plant FMU's model state (the [`FmuModel::State`]): plain data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlantFmuState {
    /// The parameters the scenario was built from.
    pub key: Key,
    /// `fmi3ExitInitializationMode` was called.
    pub started: bool,
    /// The plant state (bit-exact).
    pub plant: PlantState,
    /// The bus parameters the bus node was built from.
    pub bus_key: BusKey,
    /// The bus node (servo, duty, reports, counters).
    pub bus: BusNode,
    /// Index of the next sample instant with a report.
    pub next_report: u64,
    /// The start time the sample instants count from.
    pub start_time_s: f64,
}

/// Writes `x(i)` into every element of an output of `per_contact` elements per
/// contact (N contacts); a variable of another size is an error.
fn fill<T>(
    dst: &mut [T],
    name: &str,
    per_contact: usize,
    x: impl Fn(usize) -> T,
) -> Result<(), ModelError> {
    if dst.len() != per_contact * N {
        return Err(ModelError::new(format!(
            "{name}: {} elements, not {}",
            dst.len(),
            per_contact * N
        )));
    }
    for (i, d) in dst.iter_mut().enumerate() {
        *d = x(i);
    }
    Ok(())
}

impl FmuModel for HandObjectPlant {
    fn description() -> FmuDescription {
        use vr::*;
        let mut d = FmuDescription::new("HandObjectPlant", "HandObjectPlant");
        d.description = Some(
            "Hand-object plant of the tactile blind-grasping paper: Allegro hand (2), object (3), compliant contacts with a Coulomb cap, sensors"
                .into(),
        );
        d.version = Some(env!("CARGO_PKG_VERSION").into());
        d.default_experiment = Some(default_experiment());
        d.units = units();
        d.type_definitions = vec![coupling_type()];
        d.variables = vec![
            Variable::float64("tau", TAU)
                .input()
                .continuous()
                .dims(&[M])
                .unit("N.m")
                .start_f64(&[0.0; M])
                .description("Joint torques u of (2), held over the communication step"),
            Variable::float64("q", Q)
                .output()
                .depends_on(&[])
                .dims(&[M])
                .unit("rad")
                .description("Joint angles"),
            Variable::float64("qd", QD)
                .output()
                .depends_on(&[])
                .dims(&[M])
                .unit("rad/s")
                .description("Joint velocities"),
            Variable::float64("p_fc", P_FC)
                .output()
                .depends_on(&[])
                .dims(&[3 * N])
                .unit("m")
                .description("Contact points in the fingertip base frames F_i (x, y, z per contact; tactile sensor)"),
            Variable::boolean("contact_valid", CONTACT_VALID)
                .output()
                .depends_on(&[])
                .discrete()
                .dims(&[N])
                .description("Contact i touches and lies on the fingertip hemisphere (tactile sensor)"),
            Variable::float64("n_g", N_G)
                .output()
                .depends_on(&[])
                .dims(&[3])
                .unit("1")
                .description("Unit gravity direction in the palm frame P"),
            Variable::float64("object_position", OBJECT_POSITION)
                .output()
                .depends_on(&[])
                .dims(&[3])
                .unit("m")
                .description("Object centre of mass in P"),
            Variable::float64("object_orientation", OBJECT_ORIENTATION)
                .output()
                .depends_on(&[])
                .dims(&[4])
                .unit("1")
                .description("Object orientation R_PO as a unit quaternion (w, x, y, z)"),
            Variable::float64("contact_force", CONTACT_FORCE)
                .output()
                .depends_on(&[])
                .dims(&[3 * N])
                .unit("N")
                .description("Force of finger i on the object in its contact frame (f_x, f_y, f_n per contact)"),
            Variable::float64("required_friction", REQUIRED_FRICTION)
                .output()
                .depends_on(&[])
                .dims(&[N])
                .unit("1")
                .description("Required friction beta = |f_t| / f_n per contact (0 without contact; +inf if f_n = 0 < |f_t|)"),
            Variable::boolean("slipping", SLIPPING)
                .output()
                .depends_on(&[])
                .discrete()
                .dims(&[N])
                .description("Contact i slipped in the last substep (Coulomb cap active)"),
            Variable::string("scenario", SCENARIO)
                .parameter()
                .start(Start::String(vec![DEFAULT_SCENARIO.into()]))
                .description("Built-in scenario name (paper-sim, experiment-sphere, experiment-box) or a scenario TOML file path"),
            Variable::boolean("friction_enforced", FRICTION_ENFORCED)
                .parameter()
                .start(Start::Boolean(vec![false]))
                .description("true: compliant unilateral contacts with the Coulomb cap (contacts slip and open); false: the paper's method, touching contacts stay bonded (rigid rolling, no slip or separation; beta from the constraint forces). Overrides contact.friction_enforced"),
            Variable::float64("mu", MU)
                .parameter()
                .unit("1")
                .start_f64(&[-1.0])
                .description("Friction coefficient override (contact.mu); < 0 = the scenario's"),
            Variable::float64("disturbance", DISTURBANCE)
                .parameter()
                .dims(&[6])
                .start_f64(&[0.0; 6])
                .description("Step wrench at t = 0 on the object (f_x, f_y, f_z [N], tau_x, tau_y, tau_z [N.m], scenario's paper frame); used when disturbance_override is true"),
            Variable::float64("contact_stiffness", CONTACT_STIFFNESS)
                .parameter()
                .unit("N/m")
                .start_f64(&[0.0])
                .description("Normal contact stiffness override (contact.k_n_N_per_m); <= 0 = the scenario's"),
            Variable::int32("substeps", SUBSTEPS)
                .parameter()
                .start(Start::Int32(vec![0]))
                .description("RK4 substeps per sample period T_s (maximum substep T_s/substeps for any step size; friction-enforced contacts then leave the scenario's trapezoidal method for fixed RK4 substeps); <= 0 = the scenario's integrator"),
            Variable::boolean("disturbance_override", DISTURBANCE_OVERRIDE)
                .parameter()
                .start(Start::Boolean(vec![false]))
                .description("true: `disturbance` replaces the scenario's step wrench at t = 0; false: the scenario's wrench schedule"),
            Variable::boolean("implicit_contacts", IMPLICIT_CONTACTS)
                .parameter()
                .start(Start::Boolean(vec![false]))
                .description("true: friction-enforced contacts are integrated by the linearly implicit ROS2 (contact modes damped, impacts inelastic), substeps of at most T_s/substeps if substeps > 0, else 1 ms; false: the scenario's integrator (the shipped scenarios: the adaptive trapezoidal Rosenbrock-W method, which keeps the contact modes and the restitution)"),
            Variable::boolean("support_plane", SUPPORT_PLANE)
                .parameter()
                .start(Start::Boolean(vec![false]))
                .description("true: a support plane (table) under the object, fixed in the world, normal against gravity, support_depth below the object's lowest point at t = 0; its contacts (the box's 8 corners, the sphere) are compliant with Coulomb friction support_mu and act in both contact models; the compliant RK4 substeps are used then (also with bonded contacts); not with implicit_contacts. false: no plane"),
            Variable::float64("support_depth", SUPPORT_DEPTH)
                .parameter()
                .unit("m")
                .start_f64(&[-1.0])
                .description("Gap along gravity between the object's lowest point at t = 0 and the support plane; < 0 = 0.02 m x the hand's length scale (paper-sim 0.2 m, the experiment scenarios 0.02 m); used when support_plane is true"),
            Variable::float64("support_mu", SUPPORT_MU)
                .parameter()
                .unit("1")
                .start_f64(&[0.5])
                .description("Object-plane friction coefficient of the support plane (>= 0); used when support_plane is true"),
            Variable::float64("disturbance_rise_time", DISTURBANCE_RISE_TIME)
                .parameter()
                .unit("s")
                .start_f64(&[0.0])
                .description("Rise time T_r of the disturbances (Assumption 6: continuously differentiable): for T_r > 0 the external wrench w_e, the joint disturbance tau_e = -b qd and the object's weight are scaled by s(t/T_r), s(u) = 3u^2 - 2u^3 on [0, 1], 1 after; 0 = the scenario's (a step at t = 0 in every shipped one); < 0 is refused"),
            Variable::float64("length_scale", LENGTH_SCALE)
                .calculated_parameter()
                .unit("1")
                .description("Length scale of the hand the plant built (the scenario's hand.length_scale: 10 for paper-sim, 1 for the real Allegro hand); the controller's length_scale must equal it"),
            Variable::float64("mass_scale", MASS_SCALE)
                .calculated_parameter()
                .unit("1")
                .description("Mass scale of the hand's links the plant built (the scenario's hand.mass_scale); the controller's mass_scale must equal it"),
            Variable::float64("contact_mu", CONTACT_MU)
                .calculated_parameter()
                .unit("1")
                .description("Friction coefficient of the plant's contacts: the mu override if >= 0, else the scenario's contact.mu"),
            Variable::float64("sample_period", SAMPLE_PERIOD)
                .calculated_parameter()
                .unit("s")
                .description("The scenario's sample period T_s (sample_period_s): the controller's sample_period for this scenario, and the period the plant's substeps divide"),
            Variable::float64("gravity", GRAVITY)
                .calculated_parameter()
                .unit("m/s2")
                .description("The scenario's gravitational acceleration |g| (gravity.acceleration_m_per_s2; 0 = no gravity): the controller's gravity for this scenario"),
        ];
        d.variables.extend(bus_variables());
        d.bus_terminals.push(BusTerminal {
            name: "CAN".into(),
            description: Some(
                "The Allegro hand's CAN bus (FMI-LS-BUS 1.0.0): the plant as the hand's node (coupling = bus)"
                    .into(),
            ),
            rx_data: "CAN.Rx_Data".into(),
            rx_clock: "CAN.Rx_Clock".into(),
            tx_data: "CAN.Tx_Data".into(),
            tx_clock: "CAN.Tx_Clock".into(),
            bus_notification: Some("CAN.BusNotifications".into()),
        });
        d
    }

    fn instantiate(cx: &InstantiateContext<'_>) -> Result<Self, ModelError> {
        let key = Key::from_values(cx.values)?;
        HandObjectPlant::new(key)
    }

    fn evaluate(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        if !self.started {
            self.ensure_loaded(cx)?;
        }
        Ok(())
    }

    fn exit_initialization_mode(&mut self, cx: &mut Context<'_>) -> Result<(), ModelError> {
        self.ensure_loaded(cx)?;
        let key = BusKey::from_values(cx.values)?;
        let ts = self.scenario.file.sample_period_s;
        let built = build_bus(&key, ts)?;
        if let Some((_, map)) = &built {
            if let HandKind::Allegro(h) = self.scenario.model.hand() {
                let c = h.config();
                if map.length_scale != c.length_scale || map.mass_scale != c.mass_scale {
                    cx.warn(&format!(
                        "parameter `bus_joint_map`: scale.length = {}, scale.mass = {} but the plant's hand has length_scale = {}, mass_scale = {}: the tactile frames and torques are scaled by the map's values",
                        map.length_scale, map.mass_scale, c.length_scale, c.mass_scale
                    ));
                }
            }
            cx.log_event(&format!(
                "coupling = bus: the plant is the hand's CAN node (device {}, tactile {}), reports every T_s = {ts} s",
                key.device_id, key.tactile_id
            ));
        }
        self.bus_cfg = built.map(|(c, _)| c);
        self.bus_key = key;
        self.bus = BusNode::default();
        self.state.t_s = cx.time;
        self.start_time_s = cx.time;
        self.next_report = 1;
        self.started = true;
        // the report of t = 0 (coupling = bus), seen in the first Event Mode
        self.send_report(cx.values)?;
        cx.values.set_u64s(vr::BUS_COUNTERS, &self.bus.counters)
    }

    fn update_discrete_states(
        &mut self,
        cx: &mut Context<'_>,
    ) -> Result<DiscreteStatesUpdate, ModelError> {
        if !cx.values.clock_active(vr::CAN_RX_CLOCK)? {
            return Ok(DiscreteStatesUpdate::default());
        }
        match &self.bus_cfg {
            Some(cfg) => {
                let value = cx.values.binary(vr::CAN_RX_DATA, 0)?;
                let logger = &*cx;
                self.bus.receive(cfg, value, &mut |l| logger.warn(l));
            }
            None => {
                self.bus.counters[bus::counter::RX_IGNORED] += 1;
                if !self.rx_ignored_logged {
                    self.rx_ignored_logged = true;
                    cx.warn(
                        "CAN.Rx_Data ignored: coupling = arrays (set the parameter `coupling` to bus to drive the plant over the CAN terminal); counted in bus_counters (rx_ignored)",
                    );
                }
            }
        }
        cx.values.set_u64s(vr::BUS_COUNTERS, &self.bus.counters)?;
        Ok(DiscreteStatesUpdate::default())
    }

    fn do_step(&mut self, cx: &mut Context<'_>, step_size: f64) -> Result<StepResult, ModelError> {
        match &self.bus_cfg {
            // coupling = bus: the torques of the last SET_TORQUE frames (tau ignored)
            Some(cfg) => self.bus.torques(cfg, self.input.u_Nm.as_mut_slice()),
            None => self.input.u_Nm.copy_from_slice(cx.values.f64s(vr::TAU)?),
        }
        // A step the plant cannot integrate (even with the finer substeps it tries
        // itself, hand_object_plant::DIVERGENCE_REFINEMENTS) leaves its state as it
        // was: fmi3Discard, the instance alive, the reason logged. Never a dead
        // instance on a legal input.
        if let Err(e) =
            self.scenario
                .model
                .step(&mut self.state, &mut self.ws, &self.input, step_size)
        {
            cx.warn(&format!(
                "fmi3DoStep: plant step from t = {} by {step_size} discarded, the state is that of t = {}: {e}",
                cx.time, cx.time
            ));
            return Ok(StepResult {
                discard: true,
                ..StepResult::default()
            });
        }
        self.write_outputs(cx.values)?;
        // coupling = bus: the hand's frames at a sample instant (Tx_Clock ticks,
        // so the layer returns eventHandlingNeeded)
        self.report_if_due(cx, cx.time + step_size)?;
        Ok(StepResult::default())
    }

    type State = PlantFmuState;

    fn get_state(&self) -> PlantFmuState {
        PlantFmuState {
            key: self.key.clone(),
            started: self.started,
            plant: self.state.clone(),
            bus_key: self.bus_key.clone(),
            bus: self.bus.clone(),
            next_report: self.next_report,
            start_time_s: self.start_time_s,
        }
    }

    fn set_state(&mut self, s: &PlantFmuState) -> Result<(), ModelError> {
        if s.key != self.key {
            let scenario = build(&s.key)?;
            self.ws = scenario.model.workspace();
            self.sensors = scenario.model.sensors_buffer();
            self.scenario = scenario;
            self.key = s.key.clone();
        }
        self.scenario
            .model
            .check_state(&s.plant)
            .map_err(|e| ModelError::new(format!("FMU state: plant state: {e}")))?;
        if !s.start_time_s.is_finite() {
            return Err(ModelError::new(format!(
                "FMU state: start time {} is not finite",
                s.start_time_s
            )));
        }
        let bus_cfg = if s.started {
            build_bus(&s.bus_key, self.scenario.file.sample_period_s)
                .map_err(|e| ModelError::new(format!("FMU state: {e}")))?
                .map(|(c, _)| c)
        } else {
            None
        };
        self.state.clone_from(&s.plant);
        self.started = s.started;
        self.bus_cfg = bus_cfg;
        self.bus_key = s.bus_key.clone();
        self.bus.clone_from(&s.bus);
        self.next_report = s.next_report;
        self.start_time_s = s.start_time_s;
        // the layer restores the output values with the state
        self.outputs_written = true;
        Ok(())
    }

    fn documentation_html() -> Option<String> {
        Some(documentation())
    }
}

fn documentation() -> String {
    let table = match <HandObjectPlant as fmi_layer::Exported>::info() {
        Ok(i) => fmi_layer::default_documentation_html(i),
        Err(e) => format!("<p>invalid variable table: {e}</p>"),
    };
    let notes = "<h2>Notes</h2>\n<ul>\n\
<li>Co-Simulation with Event Mode (the CAN terminal's triggered clocks, so instantiate with eventModeUsed = true; after fmi3ExitInitializationMode the plant is in Event Mode); any communication step size. The scenario's RK4 substeps per sample period T_s become a maximum substep T_s/substeps.</li>\n\
<li><code>scenario</code>: a built-in name (paper-sim, experiment-sphere, experiment-box) or a TOML file path. Built at instantiation with the start values and rebuilt in Initialization Mode / at fmi3ExitInitializationMode when a parameter changed; errors are fmi3Error with a log naming the file and field.</li>\n\
<li>Overrides: <code>friction_enforced</code> (always applied; false = the paper's method, bonded contacts), <code>mu</code> (&lt; 0 = scenario's), <code>disturbance</code> with <code>disturbance_override</code>, <code>contact_stiffness</code> (normal k_n; &lt;= 0 = scenario's), <code>substeps</code> (RK4 substeps per T_s; &lt;= 0 = scenario's: friction-enforced contacts on the adaptive trapezoidal Rosenbrock-W method, which keeps the contact modes and the restitution), <code>implicit_contacts</code> (true: friction-enforced contacts on the linearly implicit ROS2, 1 ms or T_s/substeps substeps; the contact modes are damped).</li>\n\
<li>Support plane: <code>support_plane</code> (true: a table under the object, fixed in the world, normal against gravity, <code>support_depth</code> below the object's lowest point at t = 0, &lt; 0 = 0.02 m times the hand's length scale; compliant contacts of the box's corners or the sphere with Coulomb friction <code>support_mu</code>, in both contact models, on the compliant RK4 substeps). Smooth onset: <code>disturbance_rise_time</code> T_r &gt; 0 scales w_e, tau_e and the object's weight by s(t/T_r) = 3u^2 - 2u^3 (0 = the step at t = 0).</li>\n\
<li>Calculated parameters: <code>length_scale</code> and <code>mass_scale</code> of the hand the plant built, <code>contact_mu</code>, the friction coefficient its contacts use, and the scenario's <code>sample_period</code> and <code>gravity</code>; readable in Initialization Mode (after the parameters are set) and after it, so that a master checks the controller's scales against the plant's without reading the scenario file. A scenario that cannot be built makes the read an fmi3Error naming the reason.</li>\n\
<li>Frames: q, p_fc (fingertip base frames F_i) and n_g (palm frame P) are what the controller needs; the scenario's paper frame only positions the grasp, gravity and the wrench.</li>\n\
<li>FMU state: the full plant state, bit-exact, and the CAN bus node's state.</li>\n\
<li>CAN bus terminal (FMI 3.0, FMI-LS-BUS 1.0.0, network <code>CAN</code>): with <code>coupling</code> = bus the plant is the Allegro hand's bus node: the torques come from the SET_TORQUE frames on <code>CAN.Rx_Data</code> (while SERVO_ON; <code>tau</code> is ignored), and <code>CAN.Tx_Data</code> carries 4 TACTILE and 4 POSITION frames at t = 0 and at each sample instant (the end of fmi3DoStep, eventHandlingNeeded). <code>bus_joint_map</code> maps the FMU's joints and contacts onto the hand's; <code>bus_counters</code> count what arrived and what was ignored.</li>\n</ul>\n";
    table.replacen("</body>", &format!("{notes}</body>"), 1)
}

fmi_layer::describe_fmu!(HandObjectPlant, "HandObjectPlant");
fmi_layer::impl_fmi2!(HandObjectPlant);

#[cfg(test)]
mod tests {
    use super::*;

    fn key(friction_enforced: bool, substeps: i32) -> Key {
        Key {
            scenario: DEFAULT_SCENARIO.into(),
            friction_enforced,
            mu: -1.0,
            disturbance_override: false,
            disturbance: [0.0; 6],
            contact_stiffness: -1.0,
            substeps,
            implicit_contacts: false,
            support_plane: false,
            support_depth: -1.0,
            support_mu: 0.5,
            disturbance_rise_time: 0.0,
        }
    }

    /// The plant's integrator for the default scenario's text with `edit` applied,
    /// under `k`.
    fn integrator_of(edit: &dyn Fn(&str) -> String, k: &Key) -> hand_object_plant::Integrator {
        let text = edit(ScenarioFile::embedded(DEFAULT_SCENARIO).expect("paper-sim"));
        let mut file = ScenarioFile::parse(&text, "edited").expect("parses");
        apply_overrides(&mut file, k);
        Scenario::build(file, "edited")
            .expect("builds")
            .model
            .config()
            .integrator
    }

    /// The integrator each override leaves: a maximum substep, so any step size keeps it.
    fn max_substep(k: &Key) -> Option<f64> {
        let mut file = ScenarioFile::parse(
            ScenarioFile::embedded(DEFAULT_SCENARIO).expect("paper-sim"),
            "paper-sim",
        )
        .expect("parses");
        apply_overrides(&mut file, k);
        match file.integrator {
            IntegratorSection::Rk4 {
                substeps: None,
                max_substep_s,
                bonded_substeps: None,
                bonded_max_substep_s: None,
                ..
            } => max_substep_s,
            _ => None,
        }
    }

    #[test]
    fn substep_overrides_become_a_maximum_substep() {
        // bonded: the scenario's bonded_max_substep_s as it is
        assert_eq!(max_substep(&key(false, 0)), Some(0.003));
        // compliant: 24 per 3 ms period
        assert_eq!(max_substep(&key(true, 0)), Some(0.003 / 24.0));
        // `substeps` wins for either contact model
        assert_eq!(max_substep(&key(false, 4)), Some(0.003 / 4.0));
        assert_eq!(max_substep(&key(true, 4)), Some(0.003 / 4.0));
    }

    /// The compliant integrator each override leaves. A scenario on ROS2 keeps it (and
    /// its substep) under `substeps` and `implicit_contacts`; `implicit_contacts` puts
    /// the shipped scenario's compliant contacts (the trapezoidal method) on ROS2 with
    /// 1 ms substeps (not the 0.125 ms sized for RK4), or T_s / `substeps`, and
    /// `substeps` alone on RK4; bonded contacts stay on RK4.
    #[test]
    fn overrides_choose_the_compliant_integrator() {
        use hand_object_plant::Integrator::{Rk4MaxSubstep, Ros2MaxSubstep, Trapezoidal};
        let ros2 = |t: &str| {
            t.replace("compliant = \"trapezoidal\"\n", "").replace(
                "substeps = 24",
                "compliant = \"ros2\"\nmax_substep_s = 0.0005",
            )
        };
        // the shipped scenario's default: the trapezoidal method, tol 1e-9 m, tol_rad
        // 1e-9 m / (0.1 m x length scale 10), substeps of at most T_s / 2
        let trapezoidal = Trapezoidal {
            tol_m: 1e-9,
            tol_rad: 1e-9 / (0.1 * 10.0),
            h_max_s: 0.0015,
        };
        let same = |t: &str| t.to_owned();
        let edits: [&dyn Fn(&str) -> String; 2] = [&same, &ros2];
        // (scenario on ROS2, friction enforced, substeps, implicit_contacts, integrator)
        let cases = [
            (true, true, 0, false, Ros2MaxSubstep(0.0005)),
            (true, true, 4, false, Ros2MaxSubstep(0.003 / 4.0)),
            (true, true, 0, true, Ros2MaxSubstep(0.0005)),
            (true, false, 0, false, Rk4MaxSubstep(0.003)),
            (true, false, 4, true, Rk4MaxSubstep(0.003 / 4.0)),
            (false, true, 0, false, trapezoidal),
            (false, true, 4, false, Rk4MaxSubstep(0.003 / 4.0)),
            (false, true, 0, true, Ros2MaxSubstep(1e-3)),
            (false, true, 6, true, Ros2MaxSubstep(0.003 / 6.0)),
            (false, false, 0, true, Rk4MaxSubstep(0.003)),
            (false, false, 6, true, Rk4MaxSubstep(0.003 / 6.0)),
        ];
        for (on_ros2, fe, substeps, implicit, want) in cases {
            let mut k = key(fe, substeps);
            k.implicit_contacts = implicit;
            let got = integrator_of(edits[usize::from(on_ros2)], &k);
            assert_eq!(got, want, "ros2 scenario {on_ros2}, {k:?}");
        }
    }

    /// The support plane's compliant contacts: bonded runs get the compliant RK4
    /// substeps (T_s/24, not the bonded 3 ms), the plane sits support_depth (< 0:
    /// 0.02 m x length scale 10) below the box's lowest corner, ROS2 is refused.
    #[test]
    fn support_plane_takes_the_compliant_substeps() {
        let mut k = key(false, 0);
        k.support_plane = true;
        assert_eq!(max_substep(&k), Some(0.003 / 24.0));
        let sc = build(&k).expect("builds");
        let sp = sc.model.config().support.expect("a plane");
        let o = &sc.initial.object;
        let low = SupportPlaneLow::of(&sc);
        assert!((sp.offset_m - (low - 0.2)).abs() < 1e-12, "{sp:?} {low}");
        assert_eq!(sc.initial.support.len(), 8);
        assert!(o.p_P_m.iter().all(|v| v.is_finite()));
        k.support_depth = 0.05;
        let sp = build(&k)
            .expect("builds")
            .model
            .config()
            .support
            .expect("plane");
        assert!((sp.offset_m - (low - 0.05)).abs() < 1e-12);
        k.friction_enforced = true;
        k.implicit_contacts = true;
        let e = build(&k).expect_err("ROS2 with the plane");
        assert!(format!("{e:?}").contains("ROS2"), "{e:?}");
    }

    /// n·p of the box's lowest corner at t = 0, n against gravity.
    struct SupportPlaneLow;
    impl SupportPlaneLow {
        fn of(sc: &Scenario) -> f64 {
            let n = -sc.model.config().gravity_P_m_per_s2.normalize();
            let o = &sc.initial.object;
            let h = nalgebra::Vector3::new(1.0, 0.165, 0.165);
            (0..8)
                .map(|k| {
                    let c =
                        nalgebra::Vector3::from_fn(
                            |a, _| {
                                if k & (1 << a) != 0 { h[a] } else { -h[a] }
                            },
                        );
                    n.dot(&(o.p_P_m + o.q_PO * c))
                })
                .fold(f64::INFINITY, f64::min)
        }
    }

    /// Both bonded keys at once: left for the plant to refuse (not resolved here).
    #[test]
    fn conflicting_bonded_keys_reach_the_plant() {
        let text = ScenarioFile::embedded(DEFAULT_SCENARIO)
            .expect("paper-sim")
            .replace(
                "bonded_max_substep_s = 0.003",
                "bonded_max_substep_s = 0.003\nbonded_substeps = 2",
            );
        for k in [key(false, 0), key(true, 0), key(false, 4)] {
            let mut file = ScenarioFile::parse(&text, "both").expect("parses");
            apply_overrides(&mut file, &k);
            let Err(e) = Scenario::build(file, "both") else {
                panic!("{k:?}: a scenario with both bonded keys was built");
            };
            let e = e.to_string();
            assert!(e.contains("bonded_max_substep_s"), "{e}");
        }
    }
}
