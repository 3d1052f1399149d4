//! The right-hand side of the plant's ODE: the hand (2), the object (3) and the anchor
//! ODE of the compliant contacts ([`crate::contact`]), with the constraint forces of the
//! bonded contacts ([`crate::bond`]); one evaluation per integrator stage, in named
//! steps: read the object, the applied wrench, each contact (open, bonded or
//! compliant), the bond forces, then the accelerations of the hand and the object.
//! Also the per-contact reports that an end-of-step evaluation fills.

use nalgebra::{Isometry3, Matrix3, Quaternion, UnitQuaternion, Vector3, Vector6};

use super::{EvalScratch, PlantModel, PlantState};
use crate::PlantError;
use crate::bond::{self, Bond, ObjectFree};
use crate::contact::{ContactReport, Mode, contact_frame, required_friction};
use crate::contact_lin::ContactLin;
use crate::hand::{self, HandScratch};
use crate::object::{Proximity, Shape, proximity};

/// The object's pose and twist at one stage, read from the ODE vector x.
struct ObjectKinematics {
    p_o: Vector3<f64>,
    /// R_PO, from the stage quaternion normalised.
    R: Matrix3<f64>,
    v_o: Vector3<f64>,
    /// ω_o in P.
    w_o: Vector3<f64>,
}

/// One touching support-plane point before its friction decision.
struct SupportPoint {
    /// p − p_o in P.
    r: Vector3<f64>,
    /// Normal force f_n ≥ 0.
    f_n: f64,
    /// Tangential velocity of the plane relative to the object point, in P.
    v_t: Vector3<f64>,
}

impl ObjectKinematics {
    /// Reads the object block of x, which starts at `b` (= 2m).
    fn read(x: &[f64], b: usize) -> Self {
        let quat =
            UnitQuaternion::new_normalize(Quaternion::new(x[b + 3], x[b + 4], x[b + 5], x[b + 6]));
        Self {
            p_o: Vector3::new(x[b], x[b + 1], x[b + 2]),
            R: *quat.to_rotation_matrix().matrix(),
            v_o: Vector3::new(x[b + 7], x[b + 8], x[b + 9]),
            w_o: Vector3::new(x[b + 10], x[b + 11], x[b + 12]),
        }
    }
}

/// One evaluation in progress: the stage's state and outputs, the scratch it writes,
/// and what the contacts have summed so far.
struct Eval<'a> {
    model: &'a PlantModel,
    x: &'a mut [f64],
    dx: &'a mut [f64],
    hs: &'a mut HandScratch,
    /// u − τ_c: the joint torques less the contact torques summed so far.
    tau: &'a mut [f64],
    modes: &'a mut [Mode],
    /// The support plane's point modes.
    sup_modes: &'a mut [Mode],
    reports: Option<&'a mut [ContactReport]>,
    /// Decide the stick/slip modes (start of a substep).
    decide: bool,
    /// Record the contact geometry that the ROS2 integrator linearises.
    linearize: bool,
    ob: ObjectKinematics,
    /// Net force on the object in P so far (3): gravity, w_e, contact forces.
    F: Vector3<f64>,
    /// Net torque on the object about its centre of mass in P so far (3).
    T: Vector3<f64>,
    /// Some contact is bonded (the free accelerations q̈_free are computed).
    any_bond: bool,
    /// The joint damping b of τ_e = −b q̇ at this stage, times the onset scale.
    damping: f64,
}

impl PlantModel {
    /// Right-hand side of (2), (3) and the anchor ODE at time t for state x.
    ///
    /// With `decide`, the stick/slip modes are decided here (start of a substep): open
    /// contacts get their anchor reset, contacts whose trial force exceeds the cone are
    /// return-mapped (x is modified) and set to slip; otherwise modes are frozen.
    /// With `reports`, the per-contact reports are filled and `dx` is left partly
    /// unwritten (callers with reports never read it), except under the trapezoidal
    /// integrator, which reads it.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn eval(
        &self,
        t: f64,
        x: &mut [f64],
        w_extra: &Vector6<f64>,
        u: &[f64],
        es: &mut EvalScratch,
        dx: &mut [f64],
        decide: bool,
        reports: Option<&mut [ContactReport]>,
    ) -> Result<(), PlantError> {
        let EvalScratch {
            hs,
            tau,
            modes,
            sup_modes,
        } = es;
        let m = self.m;
        let ob = ObjectKinematics::read(x, 2 * m);
        hand::kinematics(&self.hand, &x[..m], hs)?;
        let (F, T) = self.applied_wrench(t, w_extra);
        let damping = if self.cfg.disturbance_rise_time_s > 0.0 {
            self.cfg.joint_damping_Nms_per_rad * self.disturbance_scale(t)
        } else {
            self.cfg.joint_damping_Nms_per_rad
        };
        tau.copy_from_slice(u);
        // the contact geometry the ROS2 integrator linearises, at the substep start
        // (`crate::rosenbrock`)
        let linearize = decide && self.cfg.integrator.linearises_contacts();
        let mut ev = Eval {
            model: self,
            x,
            dx,
            hs,
            tau,
            modes,
            sup_modes,
            reports,
            decide,
            linearize,
            ob,
            F,
            T,
            any_bond: false,
            damping,
        };
        for j in 0..self.sup_pts_O.len() {
            ev.support_contact(j);
        }
        for i in 0..self.n {
            ev.contact(i)?;
        }
        if ev.any_bond {
            ev.bond_forces()?;
        }
        if ev.reports.is_some()
            && !matches!(self.cfg.integrator, super::Integrator::Trapezoidal { .. })
        {
            // Report-only evaluation (end of a step, `refresh`): the derivative is never
            // read, so the dynamics are skipped; only their input checks are kept so that
            // the same errors surface. (The trapezoidal integrator's last right-hand
            // side of a step is also its error estimate's: it reads the derivative.)
            return hand::check_dynamics_inputs(&self.hand, &ev.x[m..2 * m], ev.tau);
        }
        ev.hand_accelerations()?;
        ev.object_accelerations();
        Ok(())
    }

    /// The wrench on the object before any contact, (3): gravity m_o g at the centre
    /// of mass plus w_e(t) and the input's extra wrench; (force, torque) in P. With a
    /// rise time T_r > 0 the weight and w_e are scaled by s(t/T_r) (not the input's
    /// extra wrench, which the master shapes itself).
    fn applied_wrench(&self, t: f64, w_extra: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let g_P = self.cfg.gravity_P_m_per_s2;
        let we = self.wrench_at(t) + w_extra;
        let weight = if self.cfg.disturbance_rise_time_s > 0.0 {
            g_P * (self.cfg.object.mass_kg * self.disturbance_scale(t))
        } else {
            g_P * self.cfg.object.mass_kg
        };
        let F = weight + we.fixed_rows::<3>(0);
        let T = we.fixed_rows::<3>(3).into_owned();
        (F, T)
    }

    /// Support-plane point j at the object pose and twist `ob`: `None` when it does
    /// not touch the plane, else its offset, normal force and tangential velocity
    /// ([`super::SupportPlane`]).
    fn support_point(&self, j: usize, ob: &ObjectKinematics) -> Option<SupportPoint> {
        let sp = self.cfg.support.as_ref()?;
        let n = sp.normal_P;
        let r = match self.cfg.object.shape {
            Shape::Box { .. } => ob.R * self.sup_pts_O[j],
            Shape::Sphere { radius_m } => -n * radius_m,
        };
        let gap = n.dot(&(ob.p_o + r)) - sp.offset_m;
        if gap >= 0.0 {
            return None;
        }
        let delta = -gap;
        // the plane's velocity relative to the object's material point at p; δ̇ = n·v_rel
        let v_rel = -(ob.v_o + ob.w_o.cross(&r));
        let delta_dot = n.dot(&v_rel);
        let cp = &self.cfg.contact;
        let el = if cp.exponent == 1.0 {
            cp.k_n * delta
        } else {
            cp.k_n * delta.powf(cp.exponent)
        };
        Some(SupportPoint {
            r,
            f_n: (el + self.sup_d_n * delta_dot).max(0.0),
            v_t: v_rel - n * delta_dot,
        })
    }

    /// The support plane's force on the object at `st` [N, in P] (zero without a
    /// plane): the sum over its touching points, each tangential force within its cone
    /// μ_s f_n.
    pub fn support_force(&self, st: &PlantState) -> Vector3<f64> {
        let mut F = Vector3::zeros();
        let Some(sp) = self.cfg.support.as_ref() else {
            return F;
        };
        let o = &st.object;
        let ob = ObjectKinematics {
            p_o: o.p_P_m,
            R: *o.q_PO.to_rotation_matrix().matrix(),
            v_o: o.v_P_m_per_s,
            w_o: o.w_P_rad_per_s,
        };
        let cp = &self.cfg.contact;
        for (j, c) in st.support.iter().enumerate() {
            if let Some(pt) = self.support_point(j, &ob) {
                let mut f_t = c.anchor_P_m * cp.k_t + pt.v_t * cp.d_t;
                let cap = sp.mu * pt.f_n;
                let nrm = f_t.norm();
                if nrm > cap && nrm > 0.0 {
                    f_t *= cap / nrm;
                }
                F += sp.normal_P * pt.f_n + f_t;
            }
        }
        F
    }

    /// The report of one touching contact with force `Fi` (finger on object, P).
    #[allow(clippy::too_many_arguments)]
    fn report(
        &self,
        i: usize,
        X_PF: &Isometry3<f64>,
        R: &Matrix3<f64>,
        p_o: &Vector3<f64>,
        p: &Vector3<f64>,
        n: &Vector3<f64>,
        Fi: &Vector3<f64>,
        delta: f64,
        pr: &Proximity,
        slipping: bool,
    ) -> ContactReport {
        let R_PC = contact_frame(&(-n), R);
        let f_C = R_PC.transpose() * Fi;
        let on_hemisphere = match self.hemi_F[i] {
            Some(a) => (X_PF.rotation * a).dot(&(-n)) >= 0.0,
            None => true,
        };
        ContactReport {
            active: true,
            f_C_N: f_C,
            f_P_N: *Fi,
            beta: required_friction(f_C.xy().norm(), f_C.z),
            slipping,
            slip_speed_m_per_s: 0.0,
            penetration_m: delta,
            gap_m: pr.gap,
            on_hemisphere,
            on_face: pr.on_face,
            p_c_P_m: *p,
            p_fc_F_m: X_PF.inverse_transform_point(&(*p).into()).coords,
            p_co_O_m: R.transpose() * (p - p_o),
            R_PC,
        }
    }
}

impl Eval<'_> {
    /// Index of contact i's anchor in x.
    fn anchor_index(&self, i: usize) -> usize {
        2 * self.model.m + 13 + 3 * i
    }

    /// Contact i's anchor s_i in O, read from x.
    fn anchor_O(&self, i: usize) -> Vector3<f64> {
        let ai = self.anchor_index(i);
        Vector3::new(self.x[ai], self.x[ai + 1], self.x[ai + 2])
    }

    /// Support-plane point j ([`super::SupportPlane`]): the penalty normal force, the
    /// stick anchor with the Coulomb cap μ_s f_n (decided and return-mapped at a
    /// substep's start, as the fingertip contacts), the anchor rate ṡ = v_t, the force
    /// on the object. An open point has no force and its anchor at rest (reset when
    /// deciding).
    fn support_contact(&mut self, j: usize) {
        let md = self.model;
        let ai = md.support_index() + 3 * j;
        let (Some(sp), Some(pt)) = (md.cfg.support.as_ref(), md.support_point(j, &self.ob)) else {
            self.dx[ai..ai + 3].fill(0.0);
            if self.decide {
                self.x[ai..ai + 3].fill(0.0);
                self.sup_modes[j] = Mode::Open;
            }
            return;
        };
        let cp = &md.cfg.contact;
        let s_P = Vector3::new(self.x[ai], self.x[ai + 1], self.x[ai + 2]);
        let mut f_t = s_P * cp.k_t + pt.v_t * cp.d_t;
        let cap = sp.mu * pt.f_n;
        let ft_norm = f_t.norm();
        if self.decide {
            // A point that slipped and was return-mapped onto the cap (at the end of
            // the last substep or step) sits on it up to rounding: it goes on slipping
            // unless its trial force fell below the cap by more than that. Without the
            // margin the next substep may decide "stick" at the same state and brake a
            // sliding object with the uncapped anchor spring for a whole substep.
            let slipping = self.sup_modes[j] == Mode::Slip;
            if ft_norm > cap || (slipping && cap > 0.0 && ft_norm >= cap * (1.0 - 1e-9)) {
                let f_cap = if ft_norm > 0.0 {
                    f_t * (cap / ft_norm)
                } else {
                    f_t
                };
                let s_new = (f_cap - pt.v_t * cp.d_t) / cp.k_t;
                self.x[ai..ai + 3].copy_from_slice(s_new.as_slice());
                f_t = f_cap;
                self.sup_modes[j] = Mode::Slip;
            } else {
                self.sup_modes[j] = Mode::Stick;
            }
        } else if self.sup_modes[j] == Mode::Slip && ft_norm > 0.0 {
            f_t *= cap / ft_norm;
        }
        let F = sp.normal_P * pt.f_n + f_t;
        self.F += F;
        self.T += pt.r.cross(&F);
        self.dx[ai..ai + 3].copy_from_slice(pt.v_t.as_slice());
    }

    /// Fingertip frame F_i, tip centre c_i and its proximity to the object.
    fn proximity(&self, i: usize) -> (Isometry3<f64>, Vector3<f64>, Proximity) {
        let md = self.model;
        let (X_PF, c) = hand::finger_frame(&md.hand, &self.x[..md.m], self.hs, i);
        let pr = proximity(&md.cfg.object.shape, &self.ob.p_o, &self.ob.R, &c, md.r_tip);
        (X_PF, c, pr)
    }

    /// v_rel = J_v,i q̇_i − (v_o + ω_o × (p − p_o)): the velocity of finger i's point p
    /// relative to the object's material point there, in P.
    fn relative_velocity(&self, i: usize, Jv: &Matrix3<f64>, p: &Vector3<f64>) -> Vector3<f64> {
        let (x, m) = (&*self.x, self.model.m);
        let qd_i = Vector3::new(x[m + 3 * i], x[m + 3 * i + 1], x[m + 3 * i + 2]);
        Jv * qd_i - (self.ob.v_o + self.ob.w_o.cross(&(p - self.ob.p_o)))
    }

    /// Contact i: open, bonded (the paper's method, `friction_enforced = false`) or
    /// compliant (Hunt–Crossley + stick anchor + Coulomb cap).
    fn contact(&mut self, i: usize) -> Result<(), PlantError> {
        let md = self.model;
        let (X_PF, c, pr) = self.proximity(i);
        // A bonded contact, once made, stays: its "penetration" may go negative.
        let bond =
            !md.cfg.contact.friction_enforced && (self.modes[i] != Mode::Open || pr.gap < 0.0);
        self.hs.bonds[i].on = false;
        if self.linearize {
            self.hs.lin[i].on = false;
        }
        let delta = if bond { -pr.gap } else { (-pr.gap).max(0.0) };
        if !bond && delta <= 0.0 {
            self.open_contact(i, &c, &pr);
            return Ok(());
        }
        let n = pr.n_P;
        let p = c - n * (md.r_tip - 0.5 * delta);
        let Jv = hand::point_jacobian(&md.hand, self.hs, i, &p);
        let v_rel = self.relative_velocity(i, &Jv, &p);
        if bond {
            return self.bond_contact(i, p, Jv, v_rel);
        }
        self.compliant_contact(i, &X_PF, &pr, delta, p, Jv, v_rel);
        Ok(())
    }

    /// An open contact: no force, anchor at rest (reset when deciding), an open
    /// report; its geometry is linearised too, for a contact that closes within the
    /// ROS2 substep.
    fn open_contact(&mut self, i: usize, c: &Vector3<f64>, pr: &Proximity) {
        if self.linearize {
            let n = pr.n_P;
            let p = c - n * self.model.r_tip;
            let Jv = hand::point_jacobian(&self.model.hand, self.hs, i, &p);
            let v_rel = self.relative_velocity(i, &Jv, &p);
            self.hs.lin[i] = ContactLin {
                on: true,
                touching: false,
                stick: true,
                delta: -pr.gap,
                v_n: n.dot(&v_rel),
                n,
                r: p - self.ob.p_o,
                Jv,
            };
        }
        self.mark_open(i);
        self.report_open(i, pr);
    }

    /// Contact i carries no force: its anchor rate is zero, and when deciding its anchor
    /// is reset and its mode set to open.
    fn mark_open(&mut self, i: usize) {
        let ai = self.anchor_index(i);
        self.dx[ai..ai + 3].fill(0.0);
        if self.decide {
            self.x[ai..ai + 3].fill(0.0);
            self.modes[i] = Mode::Open;
        }
    }

    /// The report of an open contact (gap and face only), if reports are asked for.
    fn report_open(&mut self, i: usize, pr: &Proximity) {
        if let Some(r) = self.reports.as_deref_mut() {
            r[i] = ContactReport {
                gap_m: pr.gap,
                on_face: pr.on_face,
                ..ContactReport::default()
            };
        }
    }

    /// A bonded contact at point p: the rows of its constraint for [`bond::solve`]
    /// (J_v,i, (M_h,i + aI)⁻¹ J_v,iᵀ, r_i, the relative velocity and the drift e_i of the
    /// Baumgarte term), and the anchor (drift) rate ė = v_rel.
    fn bond_contact(
        &mut self,
        i: usize,
        p: Vector3<f64>,
        Jv: Matrix3<f64>,
        v_rel: Vector3<f64>,
    ) -> Result<(), PlantError> {
        let md = self.model;
        if self.decide {
            self.modes[i] = Mode::Stick;
        }
        if !self.any_bond {
            self.free_hand_accelerations()?;
        }
        let MinvJt = hand::finger_mass_solve(
            &md.hand,
            self.hs,
            i,
            md.cfg.joint_armature_kgm2,
            &Jv.transpose(),
        )
        .ok_or(PlantError::Diverged("finger mass matrix singular"))?;
        let R = self.ob.R;
        let s_O = self.anchor_O(i);
        // field by field in place (a whole `Bond` built and then moved into
        // the array is a memcpy of about 400 bytes): the values of
        // `Bond { on: true, p, .., ..Bond::default() }`, every field named (a new
        // one does not compile until it is set here)
        let Bond {
            on: b_on,
            p: b_p,
            r: b_r,
            Jv: b_jv,
            MinvJt: b_minv,
            A: b_a,
            bias: b_bias,
            a_free: b_free,
            v_rel: b_v,
            e: b_e,
            f: b_f,
            Ir: b_ir,
            released: b_rel,
        } = &mut self.hs.bonds[i];
        *b_on = true;
        *b_p = p;
        *b_r = p - self.ob.p_o;
        *b_jv = Jv;
        *b_a = Jv * MinvJt;
        *b_minv = MinvJt;
        *b_bias = Vector3::zeros();
        *b_free = Vector3::zeros();
        *b_v = v_rel;
        *b_e = R * s_O;
        *b_f = Vector3::zeros();
        *b_ir = Matrix3::zeros();
        *b_rel = false;
        // ė = v_rel (stored in O)
        let sd = R.transpose() * v_rel;
        let ai = self.anchor_index(i);
        self.dx[ai..ai + 3].copy_from_slice(sd.as_slice());
        self.any_bond = true;
        Ok(())
    }

    /// The contact-free accelerations of the hand (2), q̈_free, once per evaluation at
    /// the first bond: with bonded contacts every touching contact is a bond, so `tau`
    /// still holds u here. They also leave the Cholesky factor of each finger's
    /// M_h,i + aI in the workspace, which gives the bond rows (M_h,i + aI)⁻¹ J_v,iᵀ
    /// without forming or inverting the block again.
    fn free_hand_accelerations(&mut self) -> Result<(), PlantError> {
        let md = self.model;
        let m = md.m;
        let hs = &mut *self.hs;
        hs.tau_free.copy_from_slice(self.tau);
        let mut tau_free = std::mem::take(&mut hs.tau_free);
        let mut qdd_free = std::mem::take(&mut hs.qdd_free);
        let res = hand::joint_accelerations(
            &md.hand,
            &self.x[m..2 * m],
            &md.cfg.gravity_P_m_per_s2,
            self.damping,
            md.cfg.joint_armature_kgm2,
            hs,
            &mut tau_free,
            &mut qdd_free,
        );
        hs.tau_free = tau_free;
        hs.qdd_free = qdd_free;
        res
    }

    /// A compliant contact at point p with penetration δ: the Hunt–Crossley normal force,
    /// the tangential anchor force with the stick/slip decision (Coulomb cap), the
    /// anchor rate ṡ = Rᵀ v_t, the force applied to hand and object, the report.
    #[allow(clippy::too_many_arguments)]
    fn compliant_contact(
        &mut self,
        i: usize,
        X_PF: &Isometry3<f64>,
        pr: &Proximity,
        delta: f64,
        p: Vector3<f64>,
        Jv: Matrix3<f64>,
        v_rel: Vector3<f64>,
    ) {
        let cp = &self.model.cfg.contact;
        let n = pr.n_P;
        let vn = n.dot(&v_rel);
        let v_t = v_rel - n * vn;
        let f_n = cp.normal_force(delta, -vn);
        let f_t = self.tangential_force(i, &n, &v_t, f_n);
        if self.linearize {
            self.hs.lin[i] = ContactLin {
                on: true,
                touching: true,
                stick: self.modes[i] == Mode::Stick,
                delta,
                v_n: vn,
                n,
                r: p - self.ob.p_o,
                Jv,
            };
        }
        let Fi = f_t - n * f_n;
        self.apply_force(i, &(p - self.ob.p_o), &Jv, &Fi);
        let sd = self.ob.R.transpose() * v_t;
        let ai = self.anchor_index(i);
        self.dx[ai..ai + 3].copy_from_slice(sd.as_slice());
        if let Some(r) = self.reports.as_deref_mut() {
            let slipping = self.modes[i] == Mode::Slip;
            let ob = &self.ob;
            r[i] = self
                .model
                .report(i, X_PF, &ob.R, &ob.p_o, &p, &n, &Fi, delta, pr, slipping);
            r[i].slip_speed_m_per_s = if slipping { v_t.norm() } else { 0.0 };
        }
    }

    /// The tangential force f_t = k_t s + d_t v_t of contact i (anchor s projected onto
    /// the tangent plane). When deciding: a trial force outside the cone μ f_n is
    /// return-mapped (the anchor in x is moved onto the cap) and the contact slips,
    /// otherwise it sticks; between decisions a slipping contact's force is capped.
    fn tangential_force(
        &mut self,
        i: usize,
        n: &Vector3<f64>,
        v_t: &Vector3<f64>,
        f_n: f64,
    ) -> Vector3<f64> {
        let cp = &self.model.cfg.contact;
        let R = self.ob.R;
        let mut s_P = R * self.anchor_O(i);
        s_P -= n * n.dot(&s_P);
        let mut f_t = s_P * cp.k_t + v_t * cp.d_t;
        let cap = cp.mu * f_n;
        if self.decide {
            let ft_norm = f_t.norm();
            if cp.friction_enforced && ft_norm > cap {
                let f_cap = if ft_norm > 0.0 {
                    f_t * (cap / ft_norm)
                } else {
                    f_t
                };
                s_P = (f_cap - v_t * cp.d_t) / cp.k_t;
                let s_new = R.transpose() * s_P;
                let ai = self.anchor_index(i);
                self.x[ai..ai + 3].copy_from_slice(s_new.as_slice());
                f_t = f_cap;
                self.modes[i] = Mode::Slip;
            } else {
                self.modes[i] = Mode::Stick;
            }
        } else if self.modes[i] == Mode::Slip && cp.friction_enforced {
            let ft_norm = f_t.norm();
            if ft_norm > 0.0 {
                f_t *= cap / ft_norm;
            }
        }
        f_t
    }

    /// Force `Fi` of finger i on the object at offset r = p − p_o: added to the object's
    /// wrench (3), and its reaction J_v,iᵀ F_i taken off the joint torques (2).
    fn apply_force(&mut self, i: usize, r: &Vector3<f64>, Jv: &Matrix3<f64>, Fi: &Vector3<f64>) {
        self.F += Fi;
        self.T += r.cross(Fi);
        let tq = Jv.transpose() * Fi;
        for k in 0..3 {
            self.tau[3 * i + k] -= tq[k];
        }
    }

    /// The object's contact-free motion for the bond solve: the accelerations of (3)
    /// under the wrench summed so far (gravity and w_e: every touching contact is a
    /// bond), or none for a fixed object.
    fn object_free(&self) -> Option<ObjectFree> {
        let obj = &self.model.cfg.object;
        if obj.fixed {
            return None;
        }
        let (R, w_o) = (&self.ob.R, &self.ob.w_o);
        let I_P: Matrix3<f64> = R * obj.inertia_O() * R.transpose();
        let I_P_inv = obj.inertia_inv_P(R);
        Some(ObjectFree {
            inv_mass: 1.0 / obj.mass_kg,
            a: self.F / obj.mass_kg,
            wd: I_P_inv * (self.T - w_o.cross(&(I_P * w_o))),
            w: *w_o,
            I_P_inv,
        })
    }

    /// The bonds' constraint forces ([`crate::bond`]): the contact-free accelerations of
    /// each bond point (hand (2), computed at the first bond, plus the bias term) and of
    /// the object (3), [`bond::solve`], then each force applied (a degenerate bond is
    /// released and its contact opened).
    fn bond_forces(&mut self) -> Result<(), PlantError> {
        let md = self.model;
        let m = md.m;
        hand::bond_bias_accelerations(&md.hand, &self.x[m..2 * m], self.hs);
        let hs = &mut *self.hs;
        let qdd_free = &hs.qdd_free;
        for (i, bd) in hs.bonds.iter_mut().enumerate() {
            if bd.on {
                let qdd_i = Vector3::new(qdd_free[3 * i], qdd_free[3 * i + 1], qdd_free[3 * i + 2]);
                bd.a_free = bd.Jv * qdd_i + bd.bias;
            }
        }
        let free = self.object_free();
        let hs = &mut *self.hs;
        bond::solve(
            &mut hs.bonds,
            free.as_ref(),
            &mut hs.bond_k,
            &mut hs.bond_rhs,
        )?;
        for i in 0..md.n {
            let bd = &self.hs.bonds[i];
            if bd.released {
                // A degenerate bond (`bond::solve`): released, no force; the
                // contact is open from here (it bonds again when it touches anew).
                self.mark_open(i);
                if self.reports.is_some() {
                    let (_, _, pr) = self.proximity(i);
                    self.report_open(i, &pr);
                }
                continue;
            }
            if !bd.on {
                continue;
            }
            let (Fi, r, Jv, p) = (bd.f, bd.r, bd.Jv, bd.p);
            self.apply_force(i, &r, &Jv, &Fi);
            if self.reports.is_some() {
                let (X_PF, _, pr) = self.proximity(i);
                let ob = &self.ob;
                let rep = md.report(
                    i, &X_PF, &ob.R, &ob.p_o, &p, &pr.n_P, &Fi, -pr.gap, &pr, false,
                );
                if let Some(r) = self.reports.as_deref_mut() {
                    r[i] = rep;
                }
            }
        }
        Ok(())
    }

    /// Hand (2): q̇ rows copy the velocities; q̈ = q̈_free − (M_h,i + aI)⁻¹ J_v,iᵀ f_i
    /// when every contact force is a bond force, else q̈ from (2) with u − τ_c.
    fn hand_accelerations(&mut self) -> Result<(), PlantError> {
        let md = self.model;
        let m = md.m;
        let (head, rest) = self.dx.split_at_mut(m);
        head.copy_from_slice(&self.x[m..2 * m]);
        if self.any_bond {
            rest[..m].copy_from_slice(&self.hs.qdd_free);
            for (i, bd) in self.hs.bonds.iter().enumerate() {
                if bd.on {
                    let d = bd.MinvJt * bd.f;
                    for k in 0..3 {
                        rest[3 * i + k] -= d[k];
                    }
                }
            }
            Ok(())
        } else {
            hand::joint_accelerations(
                &md.hand,
                &self.x[m..2 * m],
                &md.cfg.gravity_P_m_per_s2,
                self.damping,
                md.cfg.joint_armature_kgm2,
                self.hs,
                self.tau,
                &mut rest[..m],
            )
        }
    }

    /// Object (3): Newton–Euler with ω in P, and the quaternion rate; zero for a fixed
    /// object.
    fn object_accelerations(&mut self) {
        let obj = &self.model.cfg.object;
        let b = 2 * self.model.m;
        let o = &mut self.dx[b..b + 13];
        if obj.fixed {
            o.fill(0.0);
            return;
        }
        let (R, v_o, w_o) = (self.ob.R, self.ob.v_o, self.ob.w_o);
        let a = self.F / obj.mass_kg;
        // I_P = R I_O Rᵀ with I_O diagonal and positive (validated): ω̇ = R I_O⁻¹ Rᵀ
        // (T − ω × I_P ω), two rotations instead of a general factorisation
        let I_O = obj.inertia_diag_kgm2;
        let w_O = R.transpose() * w_o;
        let h = R * I_O.component_mul(&w_O);
        let wd = R * (R.transpose() * (self.T - w_o.cross(&h))).component_div(&I_O);
        o[..3].copy_from_slice(v_o.as_slice());
        // q̇ = ½ (0, ω) ⊗ q  (ω in P, quaternion R_PO) on the raw stage quaternion
        let x = &*self.x;
        let qr = Quaternion::new(x[b + 3], x[b + 4], x[b + 5], x[b + 6]);
        let qd = Quaternion::new(0.0, w_o.x, w_o.y, w_o.z) * qr * 0.5;
        o[3] = qd.w;
        o[4] = qd.i;
        o[5] = qd.j;
        o[6] = qd.k;
        o[7..10].copy_from_slice(a.as_slice());
        o[10..13].copy_from_slice(wd.as_slice());
    }
}
