//! The unit tests of the FMI 3.0 instance (its mode table).

use super::*;

/// The bit set `require` tests is the table of allowed modes, for every
/// function group and mode.
#[test]
fn the_mode_masks_are_the_table() {
    let funcs = Func::ALL;
    for (i, f) in funcs.iter().enumerate() {
        assert_eq!(
            *f as usize, i,
            "Func::ALL out of declaration order at {f:?}"
        );
    }
    let mut allowed_somewhere = 0;
    for f in funcs {
        for m in 0..=u8::MAX {
            let Some(mode) = Mode::from_u8(m) else {
                assert!(m >= 7, "{m}");
                continue;
            };
            let bit = f.allowed_mask() & (1 << mode.to_u8()) != 0;
            assert_eq!(bit, f.allowed_modes().contains(&mode), "{f:?} in {mode:?}");
            allowed_somewhere += usize::from(bit);
        }
        assert_eq!(f.allowed_mask() >> 7, 0, "{f:?}");
    }
    assert!(allowed_somewhere > funcs.len());
}
