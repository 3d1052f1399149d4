//! The SI units the FMUs declare (spec 2.4.3, `<UnitDefinitions>`): one catalogue
//! of names and base-unit exponents, so every FMU spells a unit the same way.

use model_description as md;

/// Base-unit exponents (kg, m, s, rad) of each unit name this project uses.
const CATALOGUE: &[(&str, [i32; 4])] = &[
    ("1", [0, 0, 0, 0]),
    ("s", [0, 0, 1, 0]),
    ("m", [0, 1, 0, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("m/s2", [0, 1, -2, 0]),
    ("N", [1, 1, -2, 0]),
    ("N.m", [1, 2, -2, 0]),
    ("N/m", [1, 0, -2, 0]),
];

/// The `<Unit>` definitions of `names`, in that order.
///
/// # Panics
/// On a name not in the catalogue: a programming error of the FMU's table, caught
/// by its golden-XML test.
pub fn si(names: &[&str]) -> Vec<md::Unit> {
    names
        .iter()
        .map(|&name| {
            let Some((_, [kg, m, s, rad])) = CATALOGUE.iter().find(|(n, _)| *n == name) else {
                panic!("unit {name:?} is not in fmi_layer::units (add it there)");
            };
            let e = |x: i32| (x != 0).then_some(x);
            md::Unit {
                name: name.into(),
                base_unit: Some(md::BaseUnit {
                    kg: e(*kg),
                    m: e(*m),
                    s: e(*s),
                    rad: e(*rad),
                    ..md::BaseUnit::default()
                }),
                display_units: vec![],
            }
        })
        .collect()
}
