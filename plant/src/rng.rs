//! A tiny deterministic generator (SplitMix64) and a Box–Muller normal sample, so that
//! the tactile noise is seeded, reproducible and dependency-free.

/// Next 64 random bits (SplitMix64).
pub fn next_u64(s: &mut u64) -> u64 {
    *s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *s;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Uniform in (0, 1].
pub fn uniform(s: &mut u64) -> f64 {
    ((next_u64(s) >> 11) as f64 + 1.0) * (1.0 / (1u64 << 53) as f64)
}

/// Standard normal sample (Box–Muller, one of the pair).
pub fn normal(s: &mut u64) -> f64 {
    let u1 = uniform(s);
    let u2 = uniform(s);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}
