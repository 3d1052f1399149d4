//! The `solver_status` codes of the controller FMU (also in `fmu/INTERFACE.md` and
//! the FMU's documentation page).

use blind_grasp::{InputError, QpFailure, TickStatus};

/// No control tick has run yet.
pub const NO_TICK: i32 = -1;
/// Solved: law A computed; laws B/C: the QP (20) solved with (14), (17), (18).
pub const SOLVED: i32 = 0;
/// Law output from the fallback QP: (17), (18) hold, the wrench (14) is relaxed.
pub const WRENCH_RELAXED: i32 = 1;
/// Law output from the fallback QP: the friction margin ε was reduced as well.
pub const MARGIN_RELAXED: i32 = 2;
/// QP failed: the torque box cannot hold even with zero contact force.
pub const QP_TORQUE_BOX_INFEASIBLE: i32 = 10;
/// QP failed: the solver stopped without a solution (iterations, numerics).
pub const QP_SOLVER_STOPPED: i32 = 11;
/// QP failed: the solution failed the post-solve constraint check.
pub const QP_VERIFICATION: i32 = 12;
/// QP failed: internal size mismatch.
pub const QP_DIMENSIONS: i32 = 13;
/// Input rejected: q is not finite.
pub const Q_NON_FINITE: i32 = 20;
/// Input rejected: a joint angle is outside its limits.
pub const JOINT_OUT_OF_RANGE: i32 = 21;
/// Input rejected: a contact is not valid (contact_valid false, or no tactile sample
/// latched yet).
pub const CONTACT_INVALID: i32 = 22;
/// Input rejected: p_fc is not finite.
pub const P_FC_NON_FINITE: i32 = 23;
/// Input rejected: a contact point is not on the fingertip hemisphere.
pub const CONTACT_OFF_FINGERTIP: i32 = 24;
/// Input rejected: fingertips 1, 2, 3 are collinear (task frame (6) undefined).
pub const DEGENERATE_TASK_FRAME: i32 = 25;
/// Input rejected: task orientation at the singularity of (7).
pub const ORIENTATION_SINGULAR: i32 = 26;
/// Input rejected: n_g is zero or not finite.
pub const GRAVITY_DIRECTION: i32 = 27;
/// Input rejected: `reference` is not finite (with `hold_initial_pose` false).
pub const REFERENCE_NON_FINITE: i32 = 28;
/// Input rejected for another reason (sizes, Jacobian structure, hand model).
pub const OTHER_INPUT: i32 = 29;
/// The law produced a non-finite value; tau (and the diagnostics) set to zero.
pub const NON_FINITE_OUTPUT: i32 = 30;

/// All codes with their meaning, in order.
pub const CODES: &[(i32, &str)] = &[
    (NO_TICK, "no control tick has run yet"),
    (
        SOLVED,
        "solved (law A computed; laws B/C: QP (20) solved, (14), (17), (18) hold)",
    ),
    (
        WRENCH_RELAXED,
        "fallback QP: (17), (18) hold, the object wrench (14) is relaxed",
    ),
    (
        MARGIN_RELAXED,
        "fallback QP: the friction margin epsilon was reduced as well",
    ),
    (
        QP_TORQUE_BOX_INFEASIBLE,
        "QP unsolvable: the torque box cannot hold even with zero contact force",
    ),
    (
        QP_SOLVER_STOPPED,
        "QP unsolvable: the solver stopped without a solution",
    ),
    (
        QP_VERIFICATION,
        "QP unsolvable: the solution failed the constraint check",
    ),
    (QP_DIMENSIONS, "QP not run: internal size mismatch"),
    (Q_NON_FINITE, "input rejected: q is not finite"),
    (
        JOINT_OUT_OF_RANGE,
        "input rejected: a joint angle is outside its limits",
    ),
    (
        CONTACT_INVALID,
        "input rejected: a contact is not valid (contact_valid false or no contacts_clock sample yet)",
    ),
    (P_FC_NON_FINITE, "input rejected: p_fc is not finite"),
    (
        CONTACT_OFF_FINGERTIP,
        "input rejected: a contact point is not on the fingertip hemisphere",
    ),
    (
        DEGENERATE_TASK_FRAME,
        "input rejected: fingertips collinear, task frame (6) undefined",
    ),
    (
        ORIENTATION_SINGULAR,
        "input rejected: task orientation at the singularity of (7)",
    ),
    (
        GRAVITY_DIRECTION,
        "input rejected: n_g is zero or not finite",
    ),
    (
        REFERENCE_NON_FINITE,
        "input rejected: reference is not finite or out of range (|p_i| <= 100 m, |gamma_i| <= 2 pi rad)",
    ),
    (
        OTHER_INPUT,
        "input rejected: sizes, Jacobian structure or hand model",
    ),
    (
        NON_FINITE_OUTPUT,
        "the law produced a non-finite value: tau = 0",
    ),
];

/// The meaning of a code.
pub fn text(code: i32) -> &'static str {
    CODES
        .iter()
        .find(|(c, _)| *c == code)
        .map_or("unknown status", |(_, t)| t)
}

/// The code of a tick's status.
pub fn code_of(s: &TickStatus) -> i32 {
    match s {
        TickStatus::Solved => SOLVED,
        TickStatus::WrenchRelaxed => WRENCH_RELAXED,
        TickStatus::MarginRelaxed => MARGIN_RELAXED,
        TickStatus::SolverFailed(f) => match f {
            QpFailure::TorqueBoxInfeasible => QP_TORQUE_BOX_INFEASIBLE,
            QpFailure::Solver(_) => QP_SOLVER_STOPPED,
            QpFailure::Verification => QP_VERIFICATION,
            QpFailure::Dimensions => QP_DIMENSIONS,
        },
        TickStatus::InvalidInput(e) => match e {
            InputError::NonFinite("q") => Q_NON_FINITE,
            InputError::NonFinite("p_fc_F") => P_FC_NON_FINITE,
            InputError::NonFinite("reference") => REFERENCE_NON_FINITE,
            InputError::JointOutOfRange(_) => JOINT_OUT_OF_RANGE,
            InputError::ContactInvalid(_) => CONTACT_INVALID,
            InputError::ContactOffFingertip => CONTACT_OFF_FINGERTIP,
            InputError::DegenerateTaskFrame => DEGENERATE_TASK_FRAME,
            InputError::OrientationSingular => ORIENTATION_SINGULAR,
            InputError::GravityDirection => GRAVITY_DIRECTION,
            _ => OTHER_INPUT,
        },
    }
}

/// Whether tau comes from the control law (codes 0, 1, 2).
pub fn is_law_output(code: i32) -> bool {
    matches!(code, SOLVED | WRENCH_RELAXED | MARGIN_RELAXED)
}
