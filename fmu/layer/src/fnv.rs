//! FNV-1a (64 bit), the layer's one hash: the instantiation token of a variable
//! table and the checksum of a serialised FMU state.

/// The FNV-1a 64-bit offset basis.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a over `bytes`, starting from `offset` (usually [`FNV_OFFSET`]). Any change of
/// a single byte changes the hash (each step is a bijection of the running value).
pub fn fnv1a64(bytes: &[u8], offset: u64) -> u64 {
    let mut h = offset;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(FNV_PRIME);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv_known_value() {
        // FNV-1a 64 of "a" (published test vector)
        assert_eq!(fnv1a64(b"a", FNV_OFFSET), 0xaf63_dc4c_8601_ec8c);
        assert_ne!(fnv1a64(b"b", FNV_OFFSET), fnv1a64(b"a", FNV_OFFSET));
    }
}
