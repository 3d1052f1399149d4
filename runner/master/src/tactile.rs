//! A precomputed tactile measurement perturbation between the hand's `p_fc` /
//! `contact_valid` and the controller's inputs: the Rust master's counterpart of the
//! fmpy master's `tactile_hook` with the campaign's tactile model
//! (`python/blindgrasp_campaign/tactile.py`, `TactileModel.table`).
//!
//! The model's random draws do not depend on the simulation, so Python draws them
//! once per run into a [`TactileTable`]; the master applies it at every tick k,
//! between `hand.read_sensors` and `controller.tick`, per contact i:
//!
//! ```text
//! meas_i = valid_i ? (p_fc_i + bias_i) + e_k,i : p_fc_i     (in this order of f64 operations)
//! k >= 1 and s_k,i = 1:  meas_i = last_i                     (stale: the last delivered value)
//! last = meas
//! ```
//!
//! `contact_valid` passes unchanged; the recording keeps the hand's own values.
//!
//! # Layout
//!
//! Little-endian IEEE 754 f64 values, no header, for n contacts and N ticks
//! (8 · (3n + 4nN) bytes):
//!
//! 1. the bias, 3n values: contact 0's x, y, z [m], contact 1's, ...;
//! 2. then for each tick k = 0 .. N−1: the additive term e_k, 3n values in the same
//!    order [m], followed by the stale mask s_k, n values (0.0 = delivered, 1.0 =
//!    stale). s_0 is all 0 (before tick 0 nothing was delivered).
//!
//! Every value is finite. A run of the tick grid t_0 .. t_M needs N ≥ M + 1 ticks
//! (the last tick t_M is computed too); extra ticks are not used.

use std::sync::Arc;

use crate::error::{Result, RunnerError};
use crate::hand::SensorSample;

/// Largest tactile table file read (`--tactile-table`) [bytes]: ≈ 11·10⁶ ticks of
/// three contacts.
pub const MAX_TACTILE_TABLE_BYTES: u64 = 1 << 30;

/// The per-run tactile perturbation (layout: the module's documentation). Cheap to
/// clone (shared storage).
#[derive(Clone, PartialEq)]
pub struct TactileTable {
    n_contacts: usize,
    n_ticks: usize,
    /// 3n bias values, then per tick 3n values of e_k.
    offsets: Arc<[f64]>,
    /// n per tick.
    stale: Arc<[bool]>,
}

impl std::fmt::Debug for TactileTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "TactileTable {{ n_contacts: {}, n_ticks: {}, stale samples: {} }}",
            self.n_contacts,
            self.n_ticks,
            self.stale.iter().filter(|&&s| s).count()
        )
    }
}

fn table_err(why: String) -> RunnerError {
    RunnerError::Config(format!("tactile table: {why}"))
}

impl TactileTable {
    /// The table in `bytes` (the layout above) for `n_contacts` contacts and
    /// `n_ticks` ticks; refused with a message saying why: a length other than
    /// 8 · (3n + 4nN), a value that is not finite, a mask value other than 0 or 1, a
    /// stale sample at tick 0, n or N zero.
    pub fn from_bytes(bytes: &[u8], n_contacts: usize, n_ticks: usize) -> Result<Self> {
        let n = n_contacts;
        if n == 0 || n_ticks == 0 {
            return Err(table_err(format!(
                "{n} contact(s) and {n_ticks} tick(s): both must be at least 1"
            )));
        }
        let values = n
            .checked_mul(4)
            .and_then(|p| p.checked_mul(n_ticks))
            .and_then(|v| v.checked_add(n.checked_mul(3)?));
        let expected = values.and_then(|v| v.checked_mul(8));
        if expected != Some(bytes.len()) {
            return Err(table_err(format!(
                "{} bytes, expected 8 * (3n + 4nN) = {} for n = {n} contacts and N = {n_ticks} ticks",
                bytes.len(),
                expected.map_or("more than memory holds".to_owned(), |e| e.to_string())
            )));
        }
        let mut offsets = Vec::with_capacity(3 * n * (n_ticks + 1));
        let mut stale = Vec::with_capacity(n * n_ticks);
        for (j, chunk) in bytes.chunks_exact(8).enumerate() {
            let mut b = [0u8; 8];
            b.copy_from_slice(chunk);
            let v = f64::from_le_bytes(b);
            let where_ = || describe(j, n);
            if !v.is_finite() {
                return Err(table_err(format!("{} is {v}, not finite", where_())));
            }
            let in_mask = j >= 3 * n && (j - 3 * n) % (4 * n) >= 3 * n;
            if !in_mask {
                offsets.push(v);
                continue;
            }
            if v != 0.0 && v != 1.0 {
                return Err(table_err(format!("{} is {v}, not 0 or 1", where_())));
            }
            if v == 1.0 && j < 7 * n {
                return Err(table_err(format!(
                    "{} is 1: tick 0 cannot be stale (nothing was delivered before it)",
                    where_()
                )));
            }
            stale.push(v == 1.0);
        }
        Ok(Self {
            n_contacts: n,
            n_ticks,
            offsets: offsets.into(),
            stale: stale.into(),
        })
    }

    /// As [`Self::from_bytes`], the number of ticks taken from the length (a file:
    /// `grasp-runner run --tactile-table`).
    pub fn from_bytes_for_contacts(bytes: &[u8], n_contacts: usize) -> Result<Self> {
        let n = n_contacts.max(1);
        let words = bytes.len() / 8;
        let fits = n <= words && bytes.len().is_multiple_of(8) && words >= 7 * n;
        let ticks = if fits { (words - 3 * n) / (4 * n) } else { 0 };
        if !fits || !(words - 3 * n).is_multiple_of(4 * n) {
            return Err(table_err(format!(
                "{} bytes: not 8 * (3n + 4nN) for n = {n_contacts} contacts and any N >= 1",
                bytes.len()
            )));
        }
        Self::from_bytes(bytes, n_contacts, ticks)
    }

    pub fn n_contacts(&self) -> usize {
        self.n_contacts
    }

    pub fn n_ticks(&self) -> usize {
        self.n_ticks
    }

    /// The bias of contact i (3 values).
    pub fn bias(&self, i: usize) -> &[f64] {
        &self.offsets[3 * i..3 * i + 3]
    }

    /// The number of stale samples over ticks 0 .. `ticks` (counted whether the
    /// contact is valid or not, as the Python model's `dropped`).
    pub fn stale_samples(&self, ticks: usize) -> usize {
        let end = ticks.min(self.n_ticks) * self.n_contacts;
        self.stale[..end].iter().filter(|&&s| s).count()
    }

    /// Checks the table against a run of `n_contacts` contacts over `n_ticks` ticks
    /// (from tick 0): an error before the run starts if it does not fit.
    pub fn check_run(&self, n_contacts: usize, n_ticks: u64) -> Result<()> {
        if n_contacts != self.n_contacts {
            return Err(table_err(format!(
                "made for {} contact(s), the hand has {n_contacts}",
                self.n_contacts
            )));
        }
        if (self.n_ticks as u64) < n_ticks {
            return Err(table_err(format!(
                "{} tick(s), shorter than the run's {n_ticks} (ticks 0 .. {})",
                self.n_ticks,
                n_ticks.saturating_sub(1)
            )));
        }
        Ok(())
    }

    /// The perturbation's state over one run from tick 0.
    pub fn start(&self) -> TactileState<'_> {
        TactileState {
            table: self,
            last: None,
            dropped: 0,
        }
    }
}

/// "bias[3]" / "tick 5, e[2]" / "tick 5, stale[1]": where value j of the layout is.
fn describe(j: usize, n: usize) -> String {
    if j < 3 * n {
        return format!("value {j} (bias of contact {}, axis {})", j / 3, j % 3);
    }
    let (k, r) = ((j - 3 * n) / (4 * n), (j - 3 * n) % (4 * n));
    if r < 3 * n {
        format!(
            "value {j} (tick {k}, e of contact {}, axis {})",
            r / 3,
            r % 3
        )
    } else {
        format!("value {j} (tick {k}, stale mask of contact {})", r - 3 * n)
    }
}

/// A [`TactileTable`] applied tick by tick (the last delivered values).
#[derive(Debug)]
pub struct TactileState<'a> {
    table: &'a TactileTable,
    last: Option<Vec<f64>>,
    dropped: u64,
}

impl TactileState<'_> {
    /// Perturbs `s.p_fc` at tick `k` (the table's row k; the ticks of a run in
    /// order from 0). `s.contact_valid` is read, not changed.
    pub fn apply(&mut self, k: u64, s: &mut SensorSample) -> Result<()> {
        let t = self.table;
        let n = t.n_contacts;
        if s.p_fc.len() != 3 * n || s.contact_valid.len() != n {
            return Err(table_err(format!(
                "made for {n} contact(s), the sample has {} p_fc values and {} flags",
                s.p_fc.len(),
                s.contact_valid.len()
            )));
        }
        let ki = usize::try_from(k)
            .ok()
            .filter(|&ki| ki < t.n_ticks)
            .ok_or_else(|| table_err(format!("no row for tick {k} ({} ticks)", t.n_ticks)))?;
        let bias = &t.offsets[..3 * n];
        let e = &t.offsets[3 * n * (ki + 1)..3 * n * (ki + 2)];
        for (j, p) in s.p_fc.iter_mut().enumerate() {
            if s.contact_valid[j / 3] {
                *p = (*p + bias[j]) + e[j];
            }
        }
        match self.last.as_mut() {
            None => self.last = Some(s.p_fc.clone()),
            Some(last) => {
                for (i, &stale) in t.stale[n * ki..n * (ki + 1)].iter().enumerate() {
                    if stale {
                        s.p_fc[3 * i..3 * i + 3].copy_from_slice(&last[3 * i..3 * i + 3]);
                        self.dropped += 1;
                    }
                }
                last.copy_from_slice(&s.p_fc);
            }
        }
        Ok(())
    }

    /// The stale samples delivered so far (valid or not).
    pub fn dropped(&self) -> u64 {
        self.dropped
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::hand::HandDims;

    fn bytes(values: &[f64]) -> Vec<u8> {
        values.iter().flat_map(|v| v.to_le_bytes()).collect()
    }

    /// One contact, 3 ticks: bias (0.2, 2, 3), e_k = 0.3, 0.25, 0.5 on each axis,
    /// tick 2 stale.
    fn one_contact() -> Vec<f64> {
        let mut v = vec![0.2, 2.0, 3.0];
        for (e, s) in [(0.3, 0.0), (0.25, 0.0), (0.5, 1.0)] {
            v.extend([e, e, e, s]);
        }
        v
    }

    fn sample(p: [f64; 3], valid: bool) -> SensorSample {
        let mut s = SensorSample::zeros(HandDims {
            n_joints: 1,
            n_contacts: 1,
        });
        s.p_fc.copy_from_slice(&p);
        s.contact_valid[0] = valid;
        s
    }

    #[test]
    fn parses_the_layout_and_refuses_bad_tables() {
        let v = one_contact();
        let t = TactileTable::from_bytes(&bytes(&v), 1, 3).unwrap();
        assert_eq!((t.n_contacts(), t.n_ticks()), (1, 3));
        assert_eq!(t.bias(0), &[0.2, 2.0, 3.0]);
        assert_eq!(t.stale_samples(3), 1);
        assert_eq!(t.stale_samples(2), 0);
        assert_eq!(
            TactileTable::from_bytes_for_contacts(&bytes(&v), 1).unwrap(),
            t
        );

        let e = TactileTable::from_bytes(&bytes(&v), 1, 4)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("120 bytes, expected") && e.contains("= 152"),
            "{e}"
        );
        let e = TactileTable::from_bytes(&bytes(&v[..14]), 1, 3).unwrap_err();
        assert!(e.to_string().contains("112 bytes"), "{e}");
        let e = TactileTable::from_bytes_for_contacts(&bytes(&v[..14]), 1).unwrap_err();
        assert!(e.to_string().contains("any N"), "{e}");
        let e = TactileTable::from_bytes_for_contacts(&bytes(&v)[..119], 1).unwrap_err();
        assert!(e.to_string().contains("119 bytes"), "{e}");
        let e = TactileTable::from_bytes_for_contacts(&bytes(&v[..3]), 1).unwrap_err();
        assert!(e.to_string().contains("any N"), "{e}");
        let e = TactileTable::from_bytes(&bytes(&v), usize::MAX, 3).unwrap_err();
        assert!(e.to_string().contains("more than memory holds"), "{e}");
        let e = TactileTable::from_bytes(&bytes(&v), 0, 3).unwrap_err();
        assert!(e.to_string().contains("at least 1"), "{e}");

        let mut bad = v.clone();
        bad[5] = f64::NAN;
        let e = TactileTable::from_bytes(&bytes(&bad), 1, 3).unwrap_err();
        assert!(
            e.to_string()
                .contains("tick 0, e of contact 0, axis 2) is NaN"),
            "{e}"
        );
        let mut bad = v.clone();
        bad[1] = f64::INFINITY;
        let e = TactileTable::from_bytes(&bytes(&bad), 1, 3).unwrap_err();
        assert!(
            e.to_string().contains("bias of contact 0, axis 1) is inf"),
            "{e}"
        );
        let mut bad = v.clone();
        bad[10] = 0.5;
        let e = TactileTable::from_bytes(&bytes(&bad), 1, 3).unwrap_err();
        assert!(
            e.to_string()
                .contains("(tick 1, stale mask of contact 0) is 0.5, not 0 or 1")
        );
        let mut bad = v.clone();
        bad[6] = 1.0;
        let e = TactileTable::from_bytes(&bytes(&bad), 1, 3).unwrap_err();
        assert!(e.to_string().contains("tick 0 cannot be stale"), "{e}");
    }

    #[test]
    fn a_table_must_cover_the_run_and_the_hand() {
        let t = TactileTable::from_bytes(&bytes(&one_contact()), 1, 3).unwrap();
        t.check_run(1, 3).unwrap();
        t.check_run(1, 2).unwrap();
        let e = t.check_run(1, 4).unwrap_err().to_string();
        assert!(e.contains("3 tick(s), shorter than the run's 4"), "{e}");
        let e = t.check_run(3, 3).unwrap_err().to_string();
        assert!(e.contains("made for 1 contact(s), the hand has 3"), "{e}");
        let mut st = t.start();
        let mut s = sample([0.0; 3], true);
        let e = st.apply(3, &mut s).unwrap_err().to_string();
        assert!(e.contains("no row for tick 3"), "{e}");
    }

    #[test]
    fn applies_bias_noise_and_stale_samples_in_the_pythons_order() {
        let t = TactileTable::from_bytes(&bytes(&one_contact()), 1, 3).unwrap();
        let mut st = t.start();
        // tick 0: valid, (p + b) + e
        let p0 = [0.1, 0.2, 0.3];
        let mut s = sample(p0, true);
        st.apply(0, &mut s).unwrap();
        let want: Vec<f64> = (0..3).map(|j| (p0[j] + t.bias(0)[j]) + 0.3).collect();
        assert_eq!(s.p_fc, want);
        // (0.1 + 0.2) + 0.3 differs from 0.1 + (0.2 + 0.3) in the last bit: the order
        // of the additions is the Python hook's
        assert_ne!(want[0], p0[0] + (0.2 + 0.3));
        // tick 1: invalid, passes through unchanged; becomes the last value
        let p1 = [5.0, 6.0, 7.0];
        let mut s = sample(p1, false);
        st.apply(1, &mut s).unwrap();
        assert_eq!(s.p_fc, p1);
        assert!(!s.contact_valid[0]);
        // tick 2: stale, valid: the last delivered value (tick 1's pass-through)
        let mut s = sample([9.0, 9.0, 9.0], true);
        st.apply(2, &mut s).unwrap();
        assert_eq!(s.p_fc, p1);
        assert!(s.contact_valid[0]);
        assert_eq!(st.dropped(), 1);
    }

    #[test]
    fn stale_at_an_invalid_contact_counts_and_the_first_tick_is_delivered() {
        // two contacts, 3 ticks; contact 1 stale at ticks 1 and 2, bias and e -0.0
        let mut v = vec![-0.0; 6];
        for k in 0..3 {
            v.extend([-0.0; 6]);
            v.extend([0.0, if k > 0 { 1.0 } else { 0.0 }]);
        }
        let t = TactileTable::from_bytes(&bytes(&v), 2, 3).unwrap();
        let dims = HandDims {
            n_joints: 1,
            n_contacts: 2,
        };
        let mut st = t.start();
        let mut last1 = [0.0; 3];
        for k in 0..3u64 {
            let mut s = SensorSample::zeros(dims);
            let kf = k as f64;
            s.p_fc
                .copy_from_slice(&[kf, -0.0, 1.0, 10.0 + kf, 11.0 + kf, 12.0 + kf]);
            s.contact_valid = vec![true, k == 1];
            let raw = s.p_fc.clone();
            st.apply(k, &mut s).unwrap();
            // contact 0: + -0.0 + -0.0 leaves every value, -0.0's sign too
            assert_eq!(s.p_fc[1].to_bits(), (-0.0f64).to_bits());
            assert_eq!(&s.p_fc[..3], &raw[..3]);
            if k == 0 {
                assert_eq!(&s.p_fc[3..], &raw[3..]); // the first tick is never stale
                last1.copy_from_slice(&raw[3..]);
            } else {
                assert_eq!(&s.p_fc[3..], &last1); // tick 0's value, valid or not
            }
        }
        assert_eq!(st.dropped(), 2);
        assert_eq!(t.stale_samples(3), 2);
    }
}
