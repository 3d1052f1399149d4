//! The equality-constrained problem on a set of rows, solved directly: the Cholesky
//! factor H = L Lᵀ (step 1 of a solve), its triangular solves, and the Schur complement
//! M = (L⁻¹N)ᵀ(L⁻¹N) on the set (the warm start, step 2, and the fault injection).

use super::ActiveSetQp;

impl ActiveSetQp {
    /// H = L Lᵀ into `l` (lower, column-major); false if a pivot is ≤ 1e-14 · max H_ii
    /// or not finite.
    pub(super) fn cholesky(&mut self) -> bool {
        // the laws' sizes with a constant dimension (inner loops unrolled)
        match self.nv {
            9 => self.cholesky_n(9),
            12 => self.cholesky_n(12),
            n => self.cholesky_n(n),
        }
    }

    #[inline(always)]
    fn cholesky_n(&mut self, n: usize) -> bool {
        let mut dmax: f64 = 0.0;
        for i in 0..n {
            dmax = max_from_zero(dmax, self.h[i + i * n]);
        }
        if !(dmax > 0.0 && dmax.is_finite()) {
            return false;
        }
        let tiny = 1e-14 * dmax;
        // H block diagonal in 3 × 3 blocks (the grasp QP's Q̂ when Ĵ_h is, one block
        // per contact): so is L, its off-block entries are exact zeros, and the
        // loops visit the blocks only. The dense loops would subtract exact zero
        // products there, which changes no sum: the same L, bit for bit.
        debug_assert!(!self.h_block3_known || block3_diagonal(&self.h, n));
        self.block3 = self.h_block3_known || (n.is_multiple_of(3) && block3_diagonal(&self.h, n));
        let block = self.block3;
        let l = &mut self.l;
        if block {
            // the blocks one by one, the dense loops' operations within each (k from
            // the block's first column); the off-block entries stay exact zeros
            if !self.l_off_blocks_zero {
                l.fill(0.0);
                self.l_off_blocks_zero = true;
            }
            let h = &self.h;
            for r0 in (0..n).step_by(3) {
                let at = |r: usize, c: usize| r + c * n;
                let s = h[at(r0, r0)];
                if !(s > tiny && s.is_finite()) {
                    return false;
                }
                let p0 = s.sqrt();
                let l10 = h[at(r0 + 1, r0)] / p0;
                let l20 = h[at(r0 + 2, r0)] / p0;
                let s = h[at(r0 + 1, r0 + 1)] - l10 * l10;
                if !(s > tiny && s.is_finite()) {
                    return false;
                }
                let p1 = s.sqrt();
                let l21 = (h[at(r0 + 2, r0 + 1)] - l20 * l10) / p1;
                let s = h[at(r0 + 2, r0 + 2)] - l20 * l20 - l21 * l21;
                if !(s > tiny && s.is_finite()) {
                    return false;
                }
                let p2 = s.sqrt();
                l[at(r0, r0)] = p0;
                l[at(r0 + 1, r0)] = l10;
                l[at(r0 + 2, r0)] = l20;
                l[at(r0 + 1, r0 + 1)] = p1;
                l[at(r0 + 2, r0 + 1)] = l21;
                l[at(r0 + 2, r0 + 2)] = p2;
            }
            return true;
        }
        l.fill(0.0);
        self.l_off_blocks_zero = false;
        for c in 0..n {
            let mut s = self.h[c + c * n];
            for k in 0..c {
                s -= l[c + k * n] * l[c + k * n];
            }
            if !(s > tiny && s.is_finite()) {
                return false;
            }
            let piv = s.sqrt();
            l[c + c * n] = piv;
            for rr in c + 1..n {
                let mut s = self.h[rr + c * n];
                for k in 0..c {
                    s -= l[rr + k * n] * l[c + k * n];
                }
                l[rr + c * n] = s / piv;
            }
        }
        true
    }

    /// Forward substitution L y = v in place with the factor of H ([`Self::cholesky`]):
    /// within the 3 × 3 blocks only when L is block diagonal.
    #[inline(always)]
    pub(super) fn l_solve_h(l: &[f64], block3: bool, n: usize, v: &mut [f64]) {
        if block3 {
            for i in 0..n {
                let mut s = v[i];
                for k in 3 * (i / 3)..i {
                    s -= l[i + k * n] * v[k];
                }
                v[i] = s / l[i + i * n];
            }
        } else {
            Self::l_solve(l, n, v);
        }
    }

    /// Back substitution Lᵀ y = v in place with the factor of H, blocks only when L is
    /// block diagonal (see [`Self::l_solve_h`]).
    #[inline(always)]
    pub(super) fn lt_solve_h(l: &[f64], block3: bool, n: usize, v: &mut [f64]) {
        if block3 {
            for i in (0..n).rev() {
                let mut s = v[i];
                for k in i + 1..3 * (i / 3) + 3 {
                    s -= l[k + i * n] * v[k];
                }
                v[i] = s / l[i + i * n];
            }
        } else {
            Self::lt_solve(l, n, v);
        }
    }

    /// Forward substitution L y = v in place.
    #[inline(always)]
    pub(super) fn l_solve(l: &[f64], n: usize, v: &mut [f64]) {
        for i in 0..n {
            let mut s = v[i];
            for k in 0..i {
                s -= l[i + k * n] * v[k];
            }
            v[i] = s / l[i + i * n];
        }
    }

    /// Back substitution Lᵀ y = v in place.
    #[inline(always)]
    pub(super) fn lt_solve(l: &[f64], n: usize, v: &mut [f64]) {
        for i in (0..n).rev() {
            let mut s = v[i];
            for k in i + 1..n {
                s -= l[k + i * n] * v[k];
            }
            v[i] = s / l[i + i * n];
        }
    }

    /// Solves the equality-constrained problem on rows `set[..k]` (all as equalities)
    /// by the Schur complement; writes x and λ (λ = 0 off the set). False if the rows
    /// are (numerically) dependent.
    pub(super) fn solve_on_set(&mut self, k: usize) -> bool {
        // the laws' sizes (nv = 9, 12 with the six wrench rows and up to nv − 6 active
        // rows) with constant dimensions: loops unrolled, no bounds checks
        match (self.nv, k) {
            (9, 6) => self.solve_on_set_c::<9, 6>(),
            (9, 7) => self.solve_on_set_c::<9, 7>(),
            (9, 8) => self.solve_on_set_c::<9, 8>(),
            (9, 9) => self.solve_on_set_c::<9, 9>(),
            (12, 6) => self.solve_on_set_c::<12, 6>(),
            (12, 7) => self.solve_on_set_c::<12, 7>(),
            (12, 8) => self.solve_on_set_c::<12, 8>(),
            (12, 9) => self.solve_on_set_c::<12, 9>(),
            (12, 10) => self.solve_on_set_c::<12, 10>(),
            (12, 11) => self.solve_on_set_c::<12, 11>(),
            (12, 12) => self.solve_on_set_c::<12, 12>(),
            (n, k) => self.solve_on_set_n(k, n),
        }
    }

    /// [`Self::solve_on_set`] for `nv = N` and `k = K` rows on the set. When L is
    /// block diagonal and the rows are declared zero off their 3 × 3 block
    /// ([`Self::set_rows_block3`]), the column L⁻¹n_i of such a row is zero off the
    /// same block: it is formed, and enters M = VᵀV and x = L⁻ᵀVy, by its block only.
    /// Every sum keeps the order of [`Self::solve_on_set_n`] and the skipped terms
    /// are exact zeros (a sum that starts at +0 never becomes −0, so adding ±0
    /// changes nothing): the same x and λ, bit for bit.
    fn solve_on_set_c<const N: usize, const K: usize>(&mut self) -> bool {
        debug_assert!(K <= N && self.nv == N);
        let sparse = self.block3 && self.rows_block3;
        let (v, _) = self.v.as_chunks_mut::<N>();
        let (a, _) = self.a.as_chunks::<N>();
        let (l, _) = self.l.as_chunks::<N>();
        let block3 = self.block3;
        let mut set = [0usize; K];
        set.copy_from_slice(&self.set[..K]);
        // V = L⁻¹ N, column t = L⁻¹ n_{set[t]}; sup[t] its block, or DENSE
        let mut sup = [DENSE; K];
        for t in 0..K {
            let i = set[t];
            let b = if sparse { self.row_block[i] } else { DENSE };
            sup[t] = b;
            let col = &mut v[t];
            let row = &a[i];
            if b == DENSE {
                *col = *row;
                l_solve_c::<N>(l, block3, col);
            } else {
                // L y = n_i within block b (L block diagonal, n_i zero off it)
                let r0 = 3 * b;
                let (n3, _) = row.as_chunks::<3>();
                let nb = &n3[b];
                let (l0, l1, l2) = (&l[r0], &l[r0 + 1], &l[r0 + 2]);
                let y0 = nb[0] / l0[r0];
                let y1 = (nb[1] - l0[r0 + 1] * y0) / l1[r0 + 1];
                let y2 = (nb[2] - l0[r0 + 2] * y0 - l1[r0 + 2] * y1) / l2[r0 + 2];
                col[r0] = y0;
                col[r0 + 1] = y1;
                col[r0 + 2] = y2;
            }
        }
        let v = &v[..K];
        // M = Vᵀ V (K × K, its lower triangle, by rows) and its Cholesky factor L_M
        // in place, in the textbook order
        let mut m = [[0.0; K]; K];
        let mut mmax: f64 = 0.0;
        for c in 0..K {
            let vc = &v[c];
            let bc = sup[c];
            for rr in c..K {
                let vr = &v[rr];
                let br = sup[rr];
                m[rr][c] = if bc == DENSE && br == DENSE {
                    let mut s = 0.0;
                    for p in 0..N {
                        s += vr[p] * vc[p];
                    }
                    s
                } else if bc == DENSE || br == DENSE || bc == br {
                    let b = if bc == DENSE { br } else { bc };
                    let (r3, _) = vr.as_chunks::<3>();
                    let (c3, _) = vc.as_chunks::<3>();
                    let (r, cc) = (&r3[b], &c3[b]);
                    0.0 + r[0] * cc[0] + r[1] * cc[1] + r[2] * cc[2]
                } else {
                    0.0
                };
            }
            mmax = max_from_zero(mmax, m[c][c]);
        }
        if !(mmax > 0.0 && mmax.is_finite()) {
            return K == 0 && self.zero_solution();
        }
        let tiny = (self.tol.dependence * self.tol.dependence) * mmax;
        for c in 0..K {
            let mut s = m[c][c];
            for v in &m[c][..c] {
                s -= v * v;
            }
            if !(s > tiny && s.is_finite()) {
                return false;
            }
            let piv = s.sqrt();
            m[c][c] = piv;
            for rr in c + 1..K {
                let mut s = m[rr][c];
                for (a, b) in m[rr][..c].iter().zip(&m[c][..c]) {
                    s -= a * b;
                }
                m[rr][c] = s / piv;
            }
        }
        // y = M⁻¹ b_set: L_M w = b, then L_Mᵀ y = w
        let mut y = [0.0; K];
        for t in 0..K {
            y[t] = self.b[set[t]];
        }
        for i in 0..K {
            let mut s = y[i];
            for j in 0..i {
                s -= m[i][j] * y[j];
            }
            y[i] = s / m[i][i];
        }
        for i in (0..K).rev() {
            let mut s = y[i];
            for j in i + 1..K {
                s -= m[j][i] * y[j];
            }
            y[i] = s / m[i][i];
        }
        // x = L⁻ᵀ V y
        let mut w = [0.0; N];
        for t in 0..K {
            let yt = y[t];
            let vt = &v[t];
            if sup[t] == DENSE {
                for p in 0..N {
                    w[p] += vt[p] * yt;
                }
            } else {
                let b = sup[t];
                let (v3, _) = vt.as_chunks::<3>();
                let (w3, _) = w.as_chunks_mut::<3>();
                let (vb, wb) = (&v3[b], &mut w3[b]);
                wb[0] += vb[0] * yt;
                wb[1] += vb[1] * yt;
                wb[2] += vb[2] * yt;
            }
        }
        lt_solve_c::<N>(l, block3, &mut w);
        self.x.copy_from_slice(&w);
        self.y[..K].copy_from_slice(&y);
        self.lam.fill(0.0);
        for t in 0..K {
            self.lam[set[t]] = y[t];
        }
        w.iter().all(|v| v.is_finite()) && y.iter().all(|v| v.is_finite())
    }

    /// [`Self::solve_on_set`] for any `nv` (dense columns).
    #[inline(always)]
    fn solve_on_set_n(&mut self, k: usize, n: usize) -> bool {
        // V = L⁻¹ N, column t = L⁻¹ n_{set[t]}
        for t in 0..k {
            let i = self.set[t];
            let (vcol, _) = self.v[t * n..].split_at_mut(n);
            vcol.copy_from_slice(&self.a[i * n..(i + 1) * n]);
            Self::l_solve_h(&self.l, self.block3, n, vcol);
        }
        // M = Vᵀ V (k × k) and its Cholesky factor L_M in place, stored by rows (the
        // lower triangle's row r at r·k..r·k + r + 1): the factor's and the forward
        // substitution's sums run along contiguous rows, in the textbook order
        // (columns of V as contiguous slices likewise)
        let mut mmax: f64 = 0.0;
        for c in 0..k {
            let vc = &self.v[c * n..(c + 1) * n];
            for rr in c..k {
                let vr = &self.v[rr * n..(rr + 1) * n];
                let mut s = 0.0;
                for (a, b) in vr.iter().zip(vc) {
                    s += a * b;
                }
                self.m[c + rr * k] = s;
            }
            mmax = mmax.max(self.m[c + c * k]);
        }
        if !(mmax > 0.0 && mmax.is_finite()) {
            return k == 0 && self.zero_solution();
        }
        let tiny = (self.tol.dependence * self.tol.dependence) * mmax;
        for c in 0..k {
            let (_, from_c) = self.m.split_at_mut(c * k);
            let (row_c, below) = from_c.split_at_mut(k);
            let mut s = row_c[c];
            for v in &row_c[..c] {
                s -= v * v;
            }
            if !(s > tiny && s.is_finite()) {
                return false;
            }
            let piv = s.sqrt();
            row_c[c] = piv;
            let lc = &row_c[..c];
            for rr in c + 1..k {
                let row_r = &mut below[(rr - c - 1) * k..(rr - c) * k];
                let mut s = row_r[c];
                for (a, b) in row_r[..c].iter().zip(lc) {
                    s -= a * b;
                }
                row_r[c] = s / piv;
            }
        }
        // y = M⁻¹ b_set: L_M w = b, then L_Mᵀ y = w
        for t in 0..k {
            self.y[t] = self.b[self.set[t]];
        }
        let y = &mut self.y[..k];
        for i in 0..k {
            let row = &self.m[i * k..i * k + i + 1];
            let mut s = y[i];
            for (a, b) in row[..i].iter().zip(&y[..i]) {
                s -= a * b;
            }
            y[i] = s / row[i];
        }
        for i in (0..k).rev() {
            let mut s = y[i];
            for (j, yj) in y.iter().enumerate().skip(i + 1) {
                s -= self.m[i + j * k] * yj;
            }
            y[i] = s / self.m[i + i * k];
        }
        // x = L⁻ᵀ V y
        self.work.fill(0.0);
        for t in 0..k {
            let yt = self.y[t];
            let vt = &self.v[t * n..(t + 1) * n];
            for (w, a) in self.work[..n].iter_mut().zip(vt) {
                *w += a * yt;
            }
        }
        Self::lt_solve_h(&self.l, self.block3, n, &mut self.work);
        self.x.copy_from_slice(&self.work);
        self.lam.fill(0.0);
        for t in 0..k {
            self.lam[self.set[t]] = self.y[t];
        }
        self.x.iter().all(|v| v.is_finite()) && self.y[..k].iter().all(|v| v.is_finite())
    }

    fn zero_solution(&mut self) -> bool {
        self.x.fill(0.0);
        self.lam.fill(0.0);
        true
    }
}

/// Whether the column-major n × n `h` is exactly zero off its 3 × 3 diagonal blocks.
fn block3_diagonal(h: &[f64], n: usize) -> bool {
    (0..n).all(|c| {
        let b = 3 * (c / 3);
        let col = &h[c * n..(c + 1) * n];
        col[..b].iter().chain(&col[b + 3..]).all(|&v| v == 0.0)
    })
}

/// `acc.max(v)` for an accumulator `acc` ≥ +0 (not NaN), as one comparison: a NaN
/// `v` is skipped as by `f64::max`, and −0 never replaces +0 (nor does `f64::max`,
/// which orders −0 below +0), so the result is the same, bit for bit.
#[inline(always)]
pub(super) fn max_from_zero(acc: f64, v: f64) -> f64 {
    if v > acc { v } else { acc }
}

/// The column block of a dense row (see [`ActiveSetQp::set_rows_block3`]).
pub(super) const DENSE: usize = usize::MAX;

/// Forward substitution L y = v in place with the factor of H (column-major, column
/// c at `l[c]`), within the 3 × 3 blocks only when L is block diagonal: the
/// operations of [`ActiveSetQp::l_solve_h`].
#[inline(always)]
fn l_solve_c<const N: usize>(l: &[[f64; N]], block3: bool, v: &mut [f64; N]) {
    for i in 0..N {
        let k0 = if block3 { 3 * (i / 3) } else { 0 };
        let mut s = v[i];
        for k in k0..i {
            s -= l[k][i] * v[k];
        }
        v[i] = s / l[i][i];
    }
}

/// Back substitution Lᵀ y = v in place, blocks only when L is block diagonal: the
/// operations of [`ActiveSetQp::lt_solve_h`].
#[inline(always)]
fn lt_solve_c<const N: usize>(l: &[[f64; N]], block3: bool, v: &mut [f64; N]) {
    for i in (0..N).rev() {
        let k1 = if block3 { 3 * (i / 3) + 3 } else { N };
        let mut s = v[i];
        for k in i + 1..k1 {
            s -= l[i][k] * v[k];
        }
        v[i] = s / l[i][i];
    }
}
