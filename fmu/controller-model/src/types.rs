//! The units and enumeration types of the controller FMU's variable table: the
//! SI units its variables use, and the five enumerations (`Law`,
//! `FrictionCone`, `Coupling`, `Cost`, `TangentReference`) with their item values
//! and `EnumerationType`s.

use fmi_layer::model_description as md;

/// Items of the `Law` enumeration.
pub mod law {
    pub const CONVENTIONAL_CENTROID: i64 = 0;
    pub const CONVENTIONAL_GFO: i64 = 1;
    pub const PROPOSED: i64 = 2;
}

/// Items of the `FrictionCone` enumeration.
pub mod friction_cone {
    pub const PYRAMID: i64 = 0;
    pub const EXACT: i64 = 1;
}

/// Items of the `Coupling` enumeration (the parameter `coupling`).
pub mod coupling {
    /// The clocked arrays feed a tick (the default).
    pub const ARRAYS: i64 = 1;
    /// The CAN bus terminal feeds a tick.
    pub const BUS: i64 = 2;
}

/// Items of the `Cost` enumeration.
pub mod cost {
    pub const TORQUE: i64 = 0;
    pub const INTERNAL_FORCE: i64 = 1;
}

/// Items of the `TangentReference` enumeration (the parameter `tangent_reference`):
/// where the contact frames' tangent axes come from (`blind_grasp::geometry::TangentReference`).
/// Numbered from 0 like the law's other option enumerations (`FrictionCone`, `Cost`).
pub mod tangent_reference {
    /// Palm-fixed: the primary axis is the palm's z, the secondary the palm's y (the default).
    pub const PALM: i64 = 0;
    /// Grasp-fixed: the primary axis is the task frame's ρ_z (6), the secondary ρ_y.
    pub const TASK_NORMAL: i64 = 1;
}

/// The units of the table's variables (SI, `fmi_layer::units`).
pub(crate) fn units() -> Vec<md::Unit> {
    fmi_layer::units::si(&["s", "rad", "m", "1", "N", "N.m", "m/s2"])
}

fn enum_type(name: &str, desc: &str, items: &[(&str, i64, &str)]) -> md::TypeDefinition {
    md::TypeDefinition::EnumerationType(md::EnumerationType {
        name: name.into(),
        description: Some(desc.into()),
        quantity: None,
        items: items
            .iter()
            .map(|(n, v, d)| md::EnumerationItem {
                name: (*n).into(),
                value: *v,
                description: Some((*d).into()),
            })
            .collect(),
    })
}

/// The `EnumerationType`s of the parameters `law`, `friction_cone`, `coupling`,
/// `cost` and `tangent_reference`.
pub(crate) fn type_definitions() -> Vec<md::TypeDefinition> {
    vec![
        enum_type(
            "Law",
            "Control law",
            &[
                (
                    "conventional_centroid",
                    law::CONVENTIONAL_CENTROID,
                    "A: pseudo-inverse (11) with the centroid squeeze (13)",
                ),
                (
                    "conventional_gfo",
                    law::CONVENTIONAL_GFO,
                    "B: grasp-force optimisation (19), (20) with epsilon = 0, alpha = 0",
                ),
                (
                    "proposed",
                    law::PROPOSED,
                    "C: (19), (20) with the margin epsilon and the rolling angle alpha",
                ),
            ],
        ),
        enum_type(
            "FrictionCone",
            "Friction constraint of (20)",
            &[
                (
                    "pyramid",
                    friction_cone::PYRAMID,
                    "the paper's inscribed 4-sided pyramid (17)",
                ),
                (
                    "exact",
                    friction_cone::EXACT,
                    "second-order cone with margin sqrt(2) epsilon",
                ),
            ],
        ),
        enum_type(
            "Coupling",
            "Which interface feeds a control tick",
            &[
                (
                    "arrays",
                    coupling::ARRAYS,
                    "the clocked arrays: joints_clock with q and n_g, contacts_clock with p_fc and contact_valid",
                ),
                (
                    "bus",
                    coupling::BUS,
                    "the CAN bus terminal (FMI-LS-BUS 1.0): Allegro v4 frames in CAN.Rx_Data, SET_TORQUE frames out in CAN.Tx_Data",
                ),
            ],
        ),
        enum_type(
            "Cost",
            "Cost of (20)",
            &[
                (
                    "torque",
                    cost::TORQUE,
                    "minimise actuator torque (the paper's)",
                ),
                (
                    "internal_force",
                    cost::INTERNAL_FORCE,
                    "minimise contact force",
                ),
            ],
        ),
        enum_type(
            "TangentReference",
            "Reference axes of the contact frames' tangent axes (the friction pyramid (17) has its edges along t_x +- t_y)",
            &[
                (
                    "palm",
                    tangent_reference::PALM,
                    "fixed to the palm: t_x is the palm's z projected on the tangent plane (the palm's y when the normal is within acos(0.9) of z)",
                ),
                (
                    "task_normal",
                    tangent_reference::TASK_NORMAL,
                    "fixed to the grasp: t_x is the task frame's rho_z of (6), (7) (the fingertip triangle's normal) projected on the tangent plane (rho_y when the normal is within acos(0.9) of rho_z)",
                ),
            ],
        ),
    ]
}
