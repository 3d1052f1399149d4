//! The CSV text of a row: every f64 in its shortest round-trip form, as std
//! writes it ([`push_f64`]).

/// Appends one CSV line (the values comma-separated, then a newline) to `out`.
///
/// Not inlined: inlined into the writer thread's loop (as the crate's code
/// generation units happen to split) it took 3 % more instructions a row.
#[inline(never)]
pub(super) fn push_row(out: &mut Vec<u8>, row: &[f64]) {
    for (k, x) in row.iter().enumerate() {
        if k > 0 {
            out.push(b',');
        }
        push_f64(out, *x);
    }
    out.push(b'\n');
}
/// Shortest round-trip text of an f64: plain decimal for moderate magnitudes,
/// exponent form (`1e-300`) otherwise, so tiny values stay short.
///
/// The digits come from `zmij` (already in the tree through serde_json), several times
/// faster than `core::fmt`, whose float formatting was about a seventh of a 15 s run.
/// The text is std's (`{x}` for 1e-5 ≤ |x| < 1e16, `{x:e}` otherwise; zmij's `1.0` and
/// `1e+16` are written `1` and `1e16`) except for the last digit where two shortest
/// texts are equally near x, both reading back as x; `float_text_is_std_text` compares
/// the two on random bit patterns. Whole numbers below 2⁵³ (flags, counts, statuses)
/// take a shorter path of their own, with the same text.
fn push_f64(out: &mut Vec<u8>, x: f64) {
    if !x.is_finite() {
        out.extend_from_slice(if x.is_nan() {
            b"NaN"
        } else if x > 0.0 {
            b"inf"
        } else {
            b"-inf"
        });
        return;
    }
    // whole numbers below 2^53 (flags, counts, statuses, 0): their decimal digits,
    // as std writes them (`-0` keeps its sign)
    // (the cast truncates toward zero; `f64::trunc` would be a libm call here)
    if x.abs() < 9.007_199_254_740_992e15 && (x as i64) as f64 == x {
        if x.is_sign_negative() {
            out.push(b'-');
        }
        let mut n = (x as i64).unsigned_abs();
        let mut digits = [0u8; 16];
        let mut i = digits.len();
        loop {
            i -= 1;
            digits[i] = b'0' + (n % 10) as u8;
            n /= 10;
            if n == 0 {
                break;
            }
        }
        out.extend_from_slice(&digits[i..]);
        return;
    }
    let mut buf = zmij::Buffer::new();
    let b = buf.format_finite(x).as_bytes();
    // '+' only ever follows the 'e' of a positive exponent
    if let Some(p) = b.iter().position(|&c| c == b'+') {
        out.extend_from_slice(&b[..p]);
        out.extend_from_slice(&b[p + 1..]);
    } else {
        out.extend_from_slice(b.strip_suffix(b".0").unwrap_or(b));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text of the former `core::fmt` implementation.
    fn std_text(x: f64) -> String {
        let a = x.abs();
        if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&a) {
            format!("{x}")
        } else {
            format!("{x:e}")
        }
    }

    #[test]
    fn float_text_is_std_text() {
        let mut edges = vec![
            0.0,
            -0.0,
            1.0,
            -3.0,
            0.1,
            1e-5,
            9.99e-6,
            1.0000000000000002e-5,
            1e-7,
            1e15,
            9.999e15,
            9999999999999998.0,
            1e16,
            1.234e20,
            1e22,
            5e-324,
            -2.5e-300,
            f64::MAX,
            f64::MIN_POSITIVE,
            f64::EPSILON,
            123456.789,
            42.0,
            -7.0,
            27.0,
            9007199254740991.0,
            -9007199254740991.0,
            9007199254740992.0,
            4503599627370495.5,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        // random bit patterns (all magnitudes) and random values of moderate size
        let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..200_000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            edges.push(f64::from_bits(s));
            edges.push((s >> 11) as f64 / (1u64 << 53) as f64 * 10f64.powi((s % 40) as i32 - 20));
            // whole numbers, small and up to 2^53
            edges.push((s % 2001) as f64 - 1000.0);
            edges.push(((s >> 11) as i64 - (1i64 << 52)) as f64);
        }
        let mut out = Vec::new();
        let mut differ = 0;
        let n = edges.len();
        for x in edges {
            out.clear();
            push_f64(&mut out, x);
            let text = String::from_utf8_lossy(&out);
            let std = std_text(x);
            if text == std {
                continue;
            }
            // the one allowed difference: the last digit where two shortest texts are
            // equally near x (both read back as x; std and zmij break the tie apart)
            differ += 1;
            let back: f64 = text.parse().expect("parses");
            assert_eq!(
                back.to_bits(),
                x.to_bits(),
                "{text} does not read back as {std}"
            );
            assert_eq!(text.len(), std.len(), "{text} vs {std}");
            assert_eq!(
                text[..text.len() - 1],
                std[..std.len() - 1],
                "{text} vs {std}"
            );
        }
        // about 0.2 % of random bit patterns are such ties
        assert!(differ * 100 < n, "{differ} of {n} texts differ from std's");
    }
}
