//! FNV-1a (64 bit), the layer's one hash: the instantiation token of a variable
//! table and the checksum of a serialised FMU state.

/// The FNV-1a 64-bit offset basis.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;
/// The offset of the token's second hash.
const TOKEN_OFFSET_B: u64 = 0x6c62_272e_07bb_0142;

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

/// FNV-1a over the bytes with two offsets, printed as a GUID-like token.
pub(crate) fn token_of(xml: &str) -> String {
    // both hashes in one pass over the bytes (the values of two `fnv1a64`)
    let (mut a, mut b) = (FNV_OFFSET, TOKEN_OFFSET_B);
    for &x in xml.as_bytes() {
        a = (a ^ u64::from(x)).wrapping_mul(FNV_PRIME);
        b = (b ^ u64::from(x)).wrapping_mul(FNV_PRIME);
    }
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_token_is_the_two_hashes_of_the_text() {
        let xml = "<fmiModelDescription instantiationToken=\"\"/>";
        let a = fnv1a64(xml.as_bytes(), FNV_OFFSET);
        let b = fnv1a64(xml.as_bytes(), TOKEN_OFFSET_B);
        let want = format!(
            "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
            a >> 32,
            (a >> 16) & 0xffff,
            a & 0xffff,
            b >> 48,
            b & 0xffff_ffff_ffff
        );
        assert_eq!(token_of(xml), want);
        assert_ne!(token_of(xml), token_of("<fmiModelDescription/>"));
    }

    #[test]
    fn fnv_known_value() {
        // FNV-1a 64 of "a" (published test vector)
        assert_eq!(fnv1a64(b"a", FNV_OFFSET), 0xaf63_dc4c_8601_ec8c);
        assert_ne!(fnv1a64(b"b", FNV_OFFSET), fnv1a64(b"a", FNV_OFFSET));
    }
}
