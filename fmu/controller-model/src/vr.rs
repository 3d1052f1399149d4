//! The value references of the controller FMU's variables (`fmu/INTERFACE.md`),
//! grouped as the layer requires: 1xxx clocks, 2xxx inputs, 3xxx outputs,
//! 4xxx parameters.

pub const JOINTS_CLOCK: u32 = 1001;
pub const CONTACTS_CLOCK: u32 = 1002;
pub const Q: u32 = 2001;
pub const N_G: u32 = 2002;
pub const P_FC: u32 = 2003;
pub const CONTACT_VALID: u32 = 2004;
pub const REFERENCE: u32 = 2005;
pub const TAU: u32 = 3001;
pub const TAU_HOLD: u32 = 3002;
pub const TASK_STATE: u32 = 3003;
pub const TASK_ERROR: u32 = 3004;
pub const PLANNED_CONTACT_FORCES: u32 = 3005;
pub const SOLVER_STATUS: u32 = 3006;
pub const TICK_COUNT: u32 = 3007;
pub const CONTACT_SAMPLE_AGE: u32 = 3008;
pub const LAW: u32 = 4001;
pub const SAMPLE_PERIOD: u32 = 4002;
pub const KP: u32 = 4003;
pub const KI: u32 = 4004;
pub const KD: u32 = 4005;
pub const KF: u32 = 4006;
pub const MU_HAT: u32 = 4007;
pub const ROLLING_ANGLE: u32 = 4008;
pub const EPSILON: u32 = 4009;
pub const TAU_MIN: u32 = 4010;
pub const TAU_MAX: u32 = 4011;
pub const FRICTION_CONE: u32 = 4012;
pub const COST: u32 = 4013;
pub const ERROR_BOUND_POSITION: u32 = 4014;
pub const ERROR_BOUND_ORIENTATION: u32 = 4015;
pub const HOLD_INITIAL_POSE: u32 = 4016;
pub const LENGTH_SCALE: u32 = 4017;
pub const GRAVITY: u32 = 4018;
pub const MASS_SCALE: u32 = 4019;
pub const JOINT_LIMIT_TOLERANCE: u32 = 4020;
pub const TANGENT_ROTATION: u32 = 4021;
