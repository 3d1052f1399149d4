//! One complete position set ([`Cycle`]) → the controller's inputs, and the
//! controller's torques → the duty of the four SET_TORQUE frames, through a
//! [`JointMap`]. Written once for the two places a cycle is answered: the HIL
//! runner's loop (a real hand on a transport) and the controller FMU's CAN bus
//! terminal (frames in FMI-LS-BUS operations). No I/O.
//!
//! Per cycle: q of the controller's m joints ([`JointMap::fmu_q`]); the
//! contacts only when the tactile sample is new (a sequence number and arrival
//! time not seen before), p_fc scaled by the map's length scale; q̇ of the 16
//! hand joints by a backward difference over the receive times (the nominal
//! period when two sets arrive less than a quarter period apart), for the
//! locked joints' PD; then the torques ([`JointMap::hand_torques`]) clamped
//! into duty ([`crate::scaling::TorqueMap::to_duty`]).

use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::joint_map::{HAND_JOINTS, JointMap};
use crate::scaling::{DutyCommand, TorqueError};
use crate::session::Cycle;

/// What answering a cycle remembers from the previous one (plain data).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CycleMemory {
    /// The previous set's angles [rad] and completion time.
    q_prev: Option<([f64; HAND_JOINTS], Duration)>,
    /// Joint velocities of the 16 hand joints [rad/s], bus order.
    qd16: [f64; HAND_JOINTS],
    /// The last tactile sample used: sequence number and arrival time.
    last_tactile: Option<(u8, Duration)>,
}

impl CycleMemory {
    /// Writes the controller's inputs of cycle `c`: `q` (m entries) always,
    /// `p_fc` (3n, m) and `valid` (n) only when the cycle carries a tactile
    /// sample not used before; returns whether it did (the contacts are fresh).
    /// Updates q̇ for [`CycleMemory::duty`]. `period_s` is the hand's period.
    pub fn inputs(
        &mut self,
        map: &JointMap,
        period_s: f64,
        c: &Cycle,
        q: &mut [f64],
        p_fc: &mut [f64],
        valid: &mut [bool],
    ) -> bool {
        map.fmu_q(&c.q_rad, q);
        let mut fresh = false;
        if let Some(t) = &c.tactile
            && self.last_tactile != Some((t.seq, t.at))
        {
            self.last_tactile = Some((t.seq, t.at));
            fresh = true;
            for (i, &finger) in map.fmu_contacts.iter().enumerate() {
                let s = &t.fingers[finger];
                let p = s.p_fc_m();
                for (dst, x) in p_fc[3 * i..3 * i + 3].iter_mut().zip(p) {
                    *dst = x * map.length_scale;
                }
                valid[i] = s.valid;
            }
        }
        match self.q_prev {
            Some((qp, tp)) => {
                let dt = c.completed_at.saturating_sub(tp).as_secs_f64();
                let dt = if dt > 0.25 * period_s { dt } else { period_s };
                for ((v, q), p) in self.qd16.iter_mut().zip(c.q_rad).zip(qp) {
                    *v = (q - p) / dt;
                }
            }
            None => self.qd16 = [0.0; HAND_JOINTS],
        }
        self.q_prev = Some((c.q_rad, c.completed_at));
        fresh
    }

    /// The duty answering cycle `c` for the controller's torques `tau` (m
    /// entries, FMU units): `tau16` receives the 16 bus torques [N m] before
    /// clamping. Call after [`CycleMemory::inputs`] of the same cycle.
    pub fn duty(
        &self,
        map: &JointMap,
        tau: &[f64],
        c: &Cycle,
        tau16: &mut [f64; HAND_JOINTS],
    ) -> Result<DutyCommand, TorqueError> {
        map.hand_torques(tau, &c.q_rad, &self.qd16, tau16);
        map.torque.to_duty(tau16)
    }
}
