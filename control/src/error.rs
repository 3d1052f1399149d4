//! Error types: construction-time parameter errors and per-tick input errors.

/// A parameter is invalid; reported by `ControllerParams::validate` and the
/// constructors. The string names the field and the violated condition.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// A field of [`crate::ControllerParams`] (or a derived quantity) is invalid.
    #[error("invalid controller parameter `{field}`: {reason}")]
    Invalid {
        /// Field name, e.g. `kp[3]`.
        field: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// Sizes of the hand (n fingers, m joints) are not supported.
    #[error("unsupported grasp size: {0}")]
    Size(String),
    /// clarabel refused to build the QP (should not happen for validated sizes).
    #[error("QP setup failed: {0}")]
    Qp(String),
}

impl ParamError {
    pub(crate) fn invalid(field: &'static str, reason: impl Into<String>) -> Self {
        Self::Invalid {
            field,
            reason: reason.into(),
        }
    }
}

/// Why a tick's inputs were rejected. The tick then returns the safe output with
/// `TickStatus::InvalidInput(_)` and leaves the controller state (PID sum, previous
/// error, reference) unchanged.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum InputError {
    /// A sensor vector has the wrong length.
    #[error("{what}: expected length {expected}, got {got}")]
    Length {
        /// Which input.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Actual length.
        got: usize,
    },
    /// An input contains NaN or ±∞.
    #[error("{0} is not finite")]
    NonFinite(&'static str),
    /// A joint angle is outside the model's joint limits (by more than the tolerance).
    #[error("joint {0} angle is outside its limits")]
    JointOutOfRange(usize),
    /// The tactile sensor of this finger reports no contact.
    #[error("finger {0} reports no contact")]
    ContactInvalid(usize),
    /// The measured contact point is not on the hemispherical fingertip.
    #[error("a measured contact point is not on the fingertip hemisphere")]
    ContactOffFingertip,
    /// Fewer than three contacts (Assumption 2).
    #[error("{0} contacts: at least 3 are needed")]
    TooFewContacts(usize),
    /// Fingertips 1, 2, 3 coincide or are collinear: the task frame (6) is undefined.
    #[error("fingertips 1, 2, 3 are collinear: the task frame (6) is undefined")]
    DegenerateTaskFrame,
    /// cos γ2 ≈ 0: the parameterisation (7) is singular and P(x) is not invertible.
    #[error("task orientation at the singularity of the X-Y-Z parameterisation (7)")]
    OrientationSingular,
    /// The gravity direction is zero or not finite.
    #[error("gravity direction n_g is zero or not finite")]
    GravityDirection,
    /// The Jacobian has entries outside the declared structural pattern.
    #[error("hand Jacobian has entries outside its structural pattern")]
    JacobianStructure,
    /// The hand model rejected the input.
    #[error("hand model error")]
    HandModel,
}
