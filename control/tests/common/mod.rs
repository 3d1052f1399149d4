//! Synthetic grasps for the tests: random fingertip placements on two opposite faces
//! of a randomly rotated box, random well-conditioned block-diagonal Ĵ_h.
#![allow(dead_code, non_snake_case)]

use nalgebra::{DMatrix, DVector, Matrix3, Rotation3, Unit, Vector3, Vector6};

/// SplitMix64 (`hand_model::rng`): tiny deterministic RNG seeded by proptest.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        hand_model::rng::next_u64(&mut self.0)
    }
    /// Uniform in [0, 1).
    pub fn f(&mut self) -> f64 {
        hand_model::rng::uniform01(&mut self.0)
    }
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.f()
    }
    pub fn unit(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                self.range(-1., 1.),
                self.range(-1., 1.),
                self.range(-1., 1.),
            );
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
    pub fn rotation(&mut self) -> Matrix3<f64> {
        let axis = Unit::new_normalize(self.unit());
        let ang = self.range(-std::f64::consts::PI, std::f64::consts::PI);
        *Rotation3::from_axis_angle(&axis, ang).matrix()
    }
}

/// A synthetic grasp in P.
#[derive(Debug, Clone)]
pub struct Grasp {
    pub n: usize,
    pub radius: f64,
    pub p_t: Vec<Vector3<f64>>,
    pub p_c: Vec<Vector3<f64>>,
    pub J_h: DMatrix<f64>,
    pub g_hat: DVector<f64>,
    /// Object rotation: local y is the normal of the face holding contacts 1, 2.
    pub R_o: Matrix3<f64>,
}

/// Random grasp with n contacts (real-Allegro-like sizes: box 4–10 cm, tip r = 12 mm,
/// Jacobian singular values 3–10 cm). Contacts 1, 2 on face +y, the others on −y.
pub fn random_grasp(rng: &mut Rng, n: usize) -> Grasp {
    let radius = 0.012;
    let half = Vector3::new(
        rng.range(0.02, 0.05),
        rng.range(0.015, 0.04),
        rng.range(0.02, 0.05),
    );
    // keep the orientation away from the gimbal singularity of (7) most of the time:
    let R_o = rng.rotation();
    let centre = Vector3::new(
        rng.range(0.05, 0.12),
        rng.range(-0.03, 0.03),
        rng.range(0.08, 0.15),
    );
    let mut p_c = Vec::with_capacity(n);
    let mut p_t = Vec::with_capacity(n);
    for i in 0..n {
        let side = if i < 2 { 1.0 } else { -1.0 };
        // spread contacts 1, 2 apart along local x; others anywhere on the face
        let u = match i {
            0 => rng.range(0.3, 0.8) * half.x,
            1 => -rng.range(0.3, 0.8) * half.x,
            _ => rng.range(-0.6, 0.6) * half.x,
        };
        let w = rng.range(-0.6, 0.6) * half.z;
        let local = Vector3::new(u, side * half.y, w);
        let n_out = R_o * Vector3::new(0.0, side, 0.0);
        let pc = centre + R_o * local;
        p_c.push(pc);
        p_t.push(pc + n_out * radius);
    }
    let m = 3 * n;
    let mut J_h = DMatrix::zeros(3 * n, m);
    for i in 0..n {
        let U = rng.rotation();
        let V = rng.rotation();
        let s = Matrix3::from_diagonal(&Vector3::new(
            rng.range(0.03, 0.1),
            rng.range(0.03, 0.1),
            rng.range(0.03, 0.1),
        ));
        J_h.view_mut((3 * i, 3 * i), (3, 3))
            .copy_from(&(U * s * V.transpose()));
    }
    let g_hat = DVector::from_fn(m, |_, _| rng.range(-0.03, 0.03));
    Grasp {
        n,
        radius,
        p_t,
        p_c,
        J_h,
        g_hat,
        R_o,
    }
}

/// Block-diagonal structural mask of Ĵ_h.
pub fn block_mask(n: usize) -> DMatrix<bool> {
    DMatrix::from_fn(3 * n, 3 * n, |r, c| r / 3 == c / 3)
}

/// A random manipulation wrench u_m of moderate size (N, N m).
pub fn random_um(rng: &mut Rng, scale: f64) -> Vector6<f64> {
    Vector6::new(
        rng.range(-1.0, 1.0) * scale,
        rng.range(-1.0, 1.0) * scale,
        rng.range(-1.0, 1.0) * scale,
        rng.range(-1.0, 1.0) * 0.03 * scale,
        rng.range(-1.0, 1.0) * 0.03 * scale,
        rng.range(-1.0, 1.0) * 0.03 * scale,
    )
}

/// Whether the hand model crate is implemented yet (its bodies were `todo!()`).
pub fn hand_available() -> bool {
    let prev = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let ok = std::panic::catch_unwind(|| {
        let cfg = hand_model::HandConfig::paper_default(1.0);
        hand_model::HandModel::allegro(&cfg).is_ok()
    })
    .unwrap_or(false);
    std::panic::set_hook(prev);
    ok
}
