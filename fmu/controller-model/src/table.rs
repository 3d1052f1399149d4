//! The controller FMU's variable table: every variable with its value
//! reference, causality, variability, unit, range and start value (the
//! parameters' starts are [`RawParams::default`]). The layer renders both
//! model descriptions and the documentation page from it.

use allegro_can::joint_map::HAND_JOINTS;
use allegro_can::lsbus::MIME_TYPE;
use fmi_layer::table::Start;
use fmi_layer::{BusTerminal, ClockSpec, FmuDescription, Variable};

use crate::bus::COUNTER_NAMES;
use crate::params::{M, MIN_SAMPLE_PERIOD, N, RawParams};
use crate::{types, vr};

/// Largest `CAN.Rx_Data` value accepted [bytes]: 4096 CAN Transmit operations
/// of 8 data bytes, about 400 periods of the hand's 10 frames.
pub const RX_MAX_BYTES: usize = 4096 * 24;

/// The variable table ([`fmi_layer::FmuModel::description`]).
pub(crate) fn description() -> FmuDescription {
    use vr::*;
    let d0 = RawParams::default();
    let mut d = FmuDescription::new("BlindGraspController", "BlindGraspController");
    d.description = Some(
        "Tactile blind-grasping controller (Shaw-Cortez et al., RA-L 2018): task frame (6, 7), PID (12), laws A (11, 13) and B/C (19, 20)"
            .into(),
    );
    d.version = Some(env!("CARGO_PKG_VERSION").into());
    d.default_experiment = Some((0.0, 15.0, d0.sample_period));
    d.units = types::units();
    d.type_definitions = types::type_definitions();
    d.log_categories = vec![];
    d.bus_terminals = vec![BusTerminal {
        name: "CAN".into(),
        description: Some("The Allegro Hand v4's CAN bus (coupling = bus)".into()),
        rx_data: "CAN.Rx_Data".into(),
        rx_clock: "CAN.Rx_Clock".into(),
        tx_data: "CAN.Tx_Data".into(),
        tx_clock: "CAN.Tx_Clock".into(),
        bus_notification: Some("CAN.BusNotifications".into()),
    }];
    d.variables = vec![
        Variable::clock(
            "joints_clock",
            JOINTS_CLOCK,
            ClockSpec::fixed_from_parameter(SAMPLE_PERIOD).with_resolution(1_000_000),
        )
        .description("Control tick: the law runs once per tick; interval = sample_period"),
        Variable::clock("contacts_clock", CONTACTS_CLOCK, ClockSpec::triggered())
            .description("A tactile sample arrives: p_fc and contact_valid are latched for the next control ticks"),
        Variable::clock("CAN.Rx_Clock", RX_CLOCK, ClockSpec::triggered())
            .description("CAN bus terminal (coupling = bus): CAN.Rx_Data carries bus operations"),
        Variable::clock("CAN.Tx_Clock", TX_CLOCK, ClockSpec::triggered())
            .output()
            .description("CAN bus terminal: CAN.Tx_Data carries this FMU's frames (SET_TORQUE answering a position set, the safe stop)"),
        Variable::float64("q", Q)
            .input()
            .discrete()
            .clocked_by(&[JOINTS_CLOCK])
            .accept_non_finite()
            .dims(&[M])
            .unit("rad")
            .start_f64(&[0.0; M])
            .description("Joint angles"),
        Variable::float64("n_g", N_G)
            .input()
            .discrete()
            .clocked_by(&[JOINTS_CLOCK])
            .accept_non_finite()
            .dims(&[3])
            .unit("1")
            .start_f64(&[0.0, 0.0, -1.0])
            .description("Unit gravity direction in the palm frame P"),
        Variable::float64("p_fc", P_FC)
            .input()
            .discrete()
            .clocked_by(&[CONTACTS_CLOCK])
            .accept_non_finite()
            .dims(&[3 * N])
            .unit("m")
            .start_f64(&[0.0; 3 * N])
            .description("Contact points in the fingertip base frames F_i (x, y, z per contact)"),
        Variable::boolean("contact_valid", CONTACT_VALID)
            .input()
            .discrete()
            .clocked_by(&[CONTACTS_CLOCK])
            .dims(&[N])
            .start(Start::Boolean(vec![false; N]))
            .description("Contact i's tactile sensor reports a contact"),
        Variable::float64("reference", REFERENCE)
            .input()
            .continuous()
            .accept_non_finite()
            .dims(&[6])
            .element_units(&["m", "m", "m", "rad", "rad", "rad"])
            .start_f64(&d0.reference)
            .description("Task set-point r = (p_a [m], gamma_a [rad]) in P; used when hold_initial_pose is false"),
        Variable::binary("CAN.Rx_Data", RX_DATA, Some(MIME_TYPE), Some(RX_MAX_BYTES))
            .input()
            .discrete()
            .clocked_by(&[RX_CLOCK])
            .start(Start::Binary(vec![vec![]]))
            .description("FMI-LS-BUS CAN bus operations received: the hand's POSITION, TACTILE, STATUS frames as CAN Transmit (coupling = bus)"),
        Variable::float64("tau", TAU)
            .output()
            .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
            .discrete()
            .clocked_by(&[JOINTS_CLOCK])
            .dims(&[M])
            .unit("N.m")
            .description("Joint torques of this control tick"),
        Variable::float64("tau_hold", TAU_HOLD)
            .output()
            .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
            .discrete()
            .dims(&[M])
            .unit("N.m")
            .description("Zero-order hold of tau (the last tick's), readable in Step Mode"),
        Variable::float64("task_state", TASK_STATE)
            .output()
            .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
            .discrete()
            .dims(&[6])
            .element_units(&["m", "m", "m", "rad", "rad", "rad"])
            .description("Task state x = (p_a [m], gamma_a [rad]) of the last tick"),
        Variable::float64("task_error", TASK_ERROR)
            .output()
            .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
            .discrete()
            .dims(&[6])
            .element_units(&["m", "m", "m", "rad", "rad", "rad"])
            .description("Task error e = x - r of the last tick [m, rad]"),
        Variable::float64("planned_contact_forces", PLANNED_CONTACT_FORCES)
            .output()
            .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
            .discrete()
            .dims(&[3 * N])
            .unit("N")
            .description("Planned contact forces z in the contact frames (f_x, f_y, f_n per contact) of the last tick; 0 on a safe output"),
        Variable::int32("solver_status", SOLVER_STATUS)
            .output()
            .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
            .discrete()
            .description("Status of the last tick: -1 no tick, 0 solved, 1-2 relaxed fallback, 10-13 QP unsolvable, 20-29 input rejected, 30 non-finite law output (see the documentation)"),
        Variable::uint64("tick_count", TICK_COUNT)
            .output()
            .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
            .discrete()
            .description("Number of control ticks (including the current one while joints_clock is active)"),
        Variable::float64("contact_sample_age", CONTACT_SAMPLE_AGE)
            .output()
            .depends_on(&[Q, N_G, P_FC, CONTACT_VALID, REFERENCE])
            .discrete()
            .unit("s")
            .description("Time from the latched tactile sample to the last control tick; -1 = no sample yet"),
        Variable::binary("CAN.Tx_Data", TX_DATA, Some(MIME_TYPE), None)
            .output()
            .discrete()
            .clocked_by(&[TX_CLOCK])
            .description("FMI-LS-BUS CAN bus operations sent: SET_PERIOD and SERVO_ON before the first answer, SET_TORQUE x 4 per answered position set, the safe stop"),
        Variable::int32("bus_duty", BUS_DUTY)
            .output()
            .discrete()
            .dims(&[HAND_JOINTS])
            .description("Duty of the last SET_TORQUE frames sent, 16 joints in bus order (index 0-3, middle 4-7, ring 8-11, thumb 12-15); 0 before the first and after the safe stop")
            .fmi3_only(),
        Variable::uint64("bus_counters", BUS_COUNTERS)
            .output()
            .discrete()
            .dims(&[COUNTER_NAMES.len()])
            .description(&format!(
                "CAN bus terminal counters, in this order: {}",
                COUNTER_NAMES.join(", ")
            ))
            .fmi3_only(),
        Variable::int32("bus_state", BUS_STATE)
            .output()
            .discrete()
            .description("CAN bus terminal: 0 not used (coupling = arrays), 1 waiting for the first position set, 2 answering, 3 stopped (safe stop sent)")
            .fmi3_only(),
        Variable::int32("bus_stop_reason", BUS_STOP_REASON)
            .output()
            .discrete()
            .description("Why the terminal stopped: 0 running, 1 watchdog (no complete position set for bus_watchdog_periods periods), 2 CAN error frame or LS-BUS bus-off / error-passive, 3 hand STATUS fault, 4 CONFIG seen, 5 controller failure (torque not mappable), 6 position sets faster than the period")
            .fmi3_only(),
        Variable::enumeration("law", LAW, "Law")
            .parameter()
            .start(Start::Int64(vec![d0.law]))
            .description("Control law"),
        Variable::float64("sample_period", SAMPLE_PERIOD)
            .parameter()
            .unit("s")
            .min(MIN_SAMPLE_PERIOD)
            .start_f64(&[d0.sample_period])
            .description("T_s: interval of joints_clock (>= 1e-5 s)"),
        Variable::float64("Kp", KP)
            .parameter()
            .dims(&[6])
            .start_f64(&d0.kp)
            .description("Diagonal of K_p (12)"),
        Variable::float64("Ki", KI)
            .parameter()
            .dims(&[6])
            .start_f64(&d0.ki)
            .description("Diagonal of K_i (12)"),
        Variable::float64("Kd", KD)
            .parameter()
            .dims(&[6])
            .start_f64(&d0.kd)
            .description("Diagonal of K_d (12)"),
        Variable::float64("Kf", KF)
            .parameter()
            .start_f64(&[d0.kf])
            .description("Squeeze gain K_f of (13) (law conventional_centroid)"),
        Variable::float64("mu_hat", MU_HAT)
            .parameter()
            .unit("1")
            .start_f64(&[d0.mu_hat])
            .description("Friction coefficient lower bound (Assumption 9)"),
        Variable::float64("rolling_angle", ROLLING_ANGLE)
            .parameter()
            .unit("rad")
            .start_f64(&[d0.rolling_angle])
            .description("alpha: rolling angle between samples (law proposed): mu_tilde = tan(atan(mu_hat) - alpha)"),
        Variable::float64("epsilon", EPSILON)
            .parameter()
            .unit("N")
            .start_f64(&[d0.epsilon])
            .description("Friction margin epsilon of (17) (law proposed)"),
        Variable::float64("tau_min", TAU_MIN)
            .parameter()
            .dims(&[M])
            .unit("N.m")
            .start_f64(&d0.tau_min)
            .description("Lower torque bounds (18); <= -1e10 = no bound"),
        Variable::float64("tau_max", TAU_MAX)
            .parameter()
            .dims(&[M])
            .unit("N.m")
            .start_f64(&d0.tau_max)
            .description("Upper torque bounds (18); >= 1e10 = no bound"),
        Variable::enumeration("friction_cone", FRICTION_CONE, "FrictionCone")
            .parameter()
            .start(Start::Int64(vec![d0.friction_cone]))
            .description("Friction constraint of (20)"),
        Variable::enumeration("cost", COST, "Cost")
            .parameter()
            .start(Start::Int64(vec![d0.cost]))
            .description("Cost of (20)"),
        Variable::float64("error_bound_position", ERROR_BOUND_POSITION)
            .parameter()
            .unit("m")
            .start_f64(&[d0.error_bound_position])
            .description("v_p: the integral sum stops while |e_p| <= v_p and |e_o| <= v_o (both 0 = never stop)"),
        Variable::float64("error_bound_orientation", ERROR_BOUND_ORIENTATION)
            .parameter()
            .unit("rad")
            .start_f64(&[d0.error_bound_orientation])
            .description("v_o: see error_bound_position"),
        Variable::boolean("hold_initial_pose", HOLD_INITIAL_POSE)
            .parameter()
            .start(Start::Boolean(vec![d0.hold_initial_pose]))
            .description("true: r = the task state of the first valid tick; false: r = the reference input"),
        Variable::float64("length_scale", LENGTH_SCALE)
            .parameter()
            .unit("1")
            .start_f64(&[d0.length_scale])
            .description("Length scale of the controller's Allegro hand model (10 the paper's simulation, 1 the real hand)"),
        Variable::float64("mass_scale", MASS_SCALE)
            .parameter()
            .unit("1")
            .start_f64(&[d0.mass_scale])
            .description("Link-mass scale of the controller's hand model (10 the paper's simulation, 1 the real hand); inertias scale by mass_scale * length_scale^2"),
        Variable::float64("gravity", GRAVITY)
            .parameter()
            .unit("m/s2")
            .start_f64(&[d0.gravity])
            .description("Gravity magnitude used with n_g for the gravity compensation g_hat"),
        Variable::float64("joint_limit_tolerance", JOINT_LIMIT_TOLERANCE)
            .parameter()
            .unit("rad")
            .start_f64(&[d0.joint_limit_tolerance])
            .description("q outside the Allegro joint limits by more than this is rejected (status 21); < 0: no joint-range check (the paper's simulation has no joint limits)"),
        Variable::float64("tangent_rotation", TANGENT_ROTATION)
            .parameter()
            .unit("rad")
            .start_f64(&[d0.tangent_rotation])
            .description("Rotation of each contact frame's tangent axes about the contact normal, |value| <= pi; 0 = the axes of tangent_reference unturned (palm: primary tangent axis along the palm's z; the paper does not specify the tangent axes; the friction pyramid of (17) turns with them)"),
        Variable::enumeration("coupling", COUPLING, "Coupling")
            .parameter()
            .start(Start::Int64(vec![d0.bus.coupling]))
            .description("Which interface feeds a control tick: arrays (joints_clock, contacts_clock) or bus (the CAN terminal CAN.*)")
            .fmi3_only(),
        Variable::string("bus_joint_map", BUS_JOINT_MAP)
            .parameter()
            .start(Start::String(vec![d0.bus.joint_map.clone()]))
            .description("coupling = bus: the joint-mapping file's TOML text (the HIL runner's --joint-map format): FMU joints and contacts on the hand's 16 joints and 4 tactile fingers, locked joints, torque scale and duty table; empty (the start value) = the emulated 10x paper hand's map, examples/hil/paper_sim_joint_map.toml")
            .fmi3_only(),
        Variable::int32("bus_device_id", BUS_DEVICE_ID)
            .parameter()
            .range(0.0, 3.0)
            .start(Start::Int32(vec![d0.bus.device_id]))
            .description("coupling = bus: the Allegro hand's CAN device id")
            .fmi3_only(),
        Variable::int32("bus_tactile_id", BUS_TACTILE_ID)
            .parameter()
            .range(0.0, 3.0)
            .start(Start::Int32(vec![d0.bus.tactile_id]))
            .description("coupling = bus: the tactile sensor's device id")
            .fmi3_only(),
        Variable::int32("bus_watchdog_periods", BUS_WATCHDOG_PERIODS)
            .parameter()
            .range(1.0, 1000.0)
            .start(Start::Int32(vec![d0.bus.watchdog_periods]))
            .description("coupling = bus: the safe stop follows when no complete position set arrived for this many sample periods (FMU time)")
            .fmi3_only(),
        Variable::float64("bus_gravity_direction", BUS_GRAVITY_DIRECTION)
            .parameter()
            .dims(&[3])
            .unit("1")
            .start_f64(&d0.bus.gravity_direction)
            .description("coupling = bus: unit gravity direction in the palm frame P, every tick's n_g (a fixed mount; the bus carries no gravity)")
            .fmi3_only(),
        Variable::boolean("CAN.BusNotifications", BUS_NOTIFICATION)
            .parameter()
            .start(Start::Boolean(vec![d0.bus.bus_notification]))
            .description("FMI-LS-BUS configuration terminal: bus notifications (Confirm, Bus Error per transmit) requested; must be false (the FMU neither needs nor produces them)")
            .fmi3_only(),
        Variable::enumeration("tangent_reference", TANGENT_REFERENCE, "TangentReference")
            .parameter()
            .start(Start::Int64(vec![d0.tangent_reference]))
            .description("Reference of each contact frame's tangent axes, before tangent_rotation: palm (the palm's z, fixed to the hand) or task_normal (the task frame's rho_z of (6), fixed to the grasp: the friction pyramids of (17) do not turn with the hand's pose relative to the grasp)"),
    ];
    d
}
