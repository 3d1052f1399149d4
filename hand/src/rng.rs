//! SplitMix64, the workspace's one tiny deterministic generator (seeded,
//! reproducible, dependency-free): the perturbed estimate models here, the
//! plant's tactile noise (`hand_object_plant::rng`, a re-export of this module)
//! and the synthetic grasps of the control tests. The state is a plain `u64`, so
//! it can live in serialisable plain-data state.

/// Next 64 random bits (SplitMix64).
pub fn next_u64(s: &mut u64) -> u64 {
    *s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *s;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Uniform in [0, 1) (53 bits).
pub fn uniform01(s: &mut u64) -> f64 {
    (next_u64(s) >> 11) as f64 / (1u64 << 53) as f64
}

/// Uniform in (0, 1] (53 bits; never 0, for logarithms).
pub fn uniform(s: &mut u64) -> f64 {
    ((next_u64(s) >> 11) as f64 + 1.0) * (1.0 / (1u64 << 53) as f64)
}

/// Uniform in [−1, 1).
pub fn symmetric(s: &mut u64) -> f64 {
    uniform01(s) * 2.0 - 1.0
}

/// Standard normal sample (Box–Muller, one of the pair).
pub fn normal(s: &mut u64) -> f64 {
    let u1 = uniform(s);
    let u2 = uniform(s);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_values() {
        // SplitMix64 from seed 0: the published first outputs.
        let mut s = 0u64;
        assert_eq!(next_u64(&mut s), 0xE220_A839_7B1D_CDAF);
        assert_eq!(next_u64(&mut s), 0x6E78_9E6A_A1B9_65F4);
        let mut s = 7u64;
        let x = symmetric(&mut s);
        assert!((-1.0..1.0).contains(&x));
        let mut s = 7u64;
        assert!((0.0..1.0).contains(&uniform01(&mut s)));
    }
}
