//! Scenario arrays are read exactly (hardening item 8): an array with extra
//! entries, or a string among its numbers, is refused naming the field, and a
//! huge gravity direction does not normalise to zero.

use hand_object_plant::ScenarioFile;

const PAPER_SIM: &str = include_str!("../../examples/scenarios/paper-sim.toml");

fn with(from: &str, to: &str) -> String {
    assert!(PAPER_SIM.contains(from), "paper-sim.toml has no `{from}`");
    PAPER_SIM.replacen(from, to, 1)
}

fn line_with(key: &str) -> String {
    PAPER_SIM
        .lines()
        .find(|l| l.trim_start().starts_with(key))
        .unwrap_or_else(|| panic!("no `{key}` line"))
        .to_owned()
}

#[test]
fn arrays_with_the_wrong_length_or_type_are_refused() {
    let dir = line_with("direction");
    for bad in [
        "direction = [0.0, 0.0, -1.0, 0.0]",
        "direction = [0.0, -1.0]",
        "direction = [0.0, \"x\", -1.0]",
    ] {
        let e = ScenarioFile::parse(&with(&dir, bad), "t")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("direction") || e.contains("expected exactly 3"),
            "{bad}: {e}"
        );
    }
    let e = ScenarioFile::parse(&with(&dir, "direction = [0.0, 0.0, -1.0, 0.0]"), "t")
        .unwrap_err()
        .to_string();
    assert!(e.contains("expected exactly 3 numbers, got 4"), "{e}");
    // the sensors' bias, with a string after three numbers
    let text = format!("{PAPER_SIM}\n");
    let text = if text.contains("[sensors]") {
        text.replacen(
            "[sensors]",
            "[sensors]\ntactile_bias_m = [0.0, 0.0, 0.0, \"x\"]",
            1,
        )
    } else {
        format!("{text}\n[sensors]\ntactile_bias_m = [0.0, 0.0, 0.0, \"x\"]\n")
    };
    assert!(ScenarioFile::parse(&text, "t").is_err());
    // the unchanged file still parses and validates
    ScenarioFile::parse(PAPER_SIM, "t")
        .unwrap()
        .plant_config("t")
        .unwrap();
}

#[test]
fn a_huge_gravity_direction_keeps_its_direction() {
    let dir = line_with("direction");
    let f = ScenarioFile::parse(&with(&dir, "direction = [1e300, 1e300, 1e300]"), "t").unwrap();
    let c = f.plant_config("t").unwrap();
    let g = c.gravity_P_m_per_s2;
    assert!(g.iter().all(|v| v.is_finite()), "{g:?}");
    assert!((g.norm() - f.gravity.acceleration_m_per_s2).abs() < 1e-9 * (1.0 + g.norm()));
}
