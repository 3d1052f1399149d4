//! The plant's calculated parameters `length_scale`, `mass_scale`, `contact_mu`,
//! `sample_period` and `gravity` (VR 4101-4105, fmu/INTERFACE.md): the values of the scenario the plant built,
//! readable in Initialization Mode after the parameters are set and after it, for
//! the built-in scenarios and a scenario file with other scales; a scenario that
//! cannot be built makes the read an error naming the reason.

mod common;

use HandObjectPlant::{M, vr};
use common::raw::Raw;
use fmi_layer::abi::{fmi3Error, fmi3OK};
use hand_object_plant::{Scenario, ScenarioFile};

const T_S: f64 = 0.003;

/// (length_scale, mass_scale, contact.mu) of a scenario's text, as the plant
/// library parses it.
fn file_values(text: &str) -> (f64, f64, f64) {
    let f = ScenarioFile::parse(text, "expected").expect("parses");
    (f.hand.length_scale, f.hand.mass_scale, f.contact.mu)
}

/// The three calculated parameters now (each read on its own, status checked).
fn published(r: &Raw) -> (f64, f64, f64) {
    let one = |v: u32| {
        let (st, x) = r.get_f64(v, 1);
        assert_eq!(st, fmi3OK, "value reference {v}: {:?}", r.messages());
        x[0]
    };
    (
        one(vr::LENGTH_SCALE),
        one(vr::MASS_SCALE),
        one(vr::CONTACT_MU),
    )
}

fn errors(r: &Raw) -> String {
    r.messages()
        .into_iter()
        .filter(|(s, _)| *s == fmi3Error)
        .map(|(_, m)| m)
        .collect::<Vec<_>>()
        .join("\n")
}

/// Reads the values in Initialization Mode, after `fmi3ExitInitializationMode`
/// and after a step: the same every time.
fn check_through_the_run(r: &Raw, want: (f64, f64, f64), what: &str) {
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(published(r), want, "{what}: Initialization Mode");
    assert_eq!(r.exit_init_to_step(), fmi3OK, "{what}: {:?}", r.messages());
    assert_eq!(published(r), want, "{what}: after initialization");
    assert_eq!(r.set_f64(vr::TAU, &[0.0; M]), fmi3OK);
    assert_eq!(r.do_step(0.0, T_S), fmi3OK, "{what}: {:?}", r.messages());
    assert_eq!(published(r), want, "{what}: after a step");
}

#[test]
fn built_in_scenarios_publish_their_scales_and_friction() {
    let mut seen = Vec::new();
    for name in Scenario::names() {
        let want = file_values(ScenarioFile::embedded(name).expect("embedded"));
        let r = Raw::new(true);
        assert_eq!(r.set_string(vr::SCENARIO, name), fmi3OK);
        check_through_the_run(&r, want, name);
        seen.push(want);
    }
    // the start value `scenario` = "paper-sim": the paper's 10x hand
    let r = Raw::new(true);
    check_through_the_run(&r, (10.0, 10.0, 0.9), "default scenario");
    // the real-size hand is among the built-ins: the values are per scenario
    assert!(seen.contains(&(10.0, 10.0, 0.9)), "{seen:?}");
    assert!(seen.iter().any(|s| s.0 == 1.0 && s.1 == 1.0), "{seen:?}");
}

#[test]
fn built_in_scenarios_publish_their_sample_period_and_gravity() {
    for name in Scenario::names() {
        let f = ScenarioFile::parse(ScenarioFile::embedded(name).expect("embedded"), name)
            .expect("parses");
        let want = [f.sample_period_s, f.gravity.acceleration_m_per_s2];
        let r = Raw::new(true);
        assert_eq!(r.set_string(vr::SCENARIO, name), fmi3OK);
        assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
        assert_eq!(r.exit_init_to_step(), fmi3OK, "{name}: {:?}", r.messages());
        for (v, w) in [vr::SAMPLE_PERIOD, vr::GRAVITY].into_iter().zip(want) {
            let (st, x) = r.get_f64(v, 1);
            assert_eq!(st, fmi3OK, "{name}: value reference {v}");
            assert_eq!(x[0], w, "{name}: value reference {v}");
        }
    }
    // a scenario without gravity publishes 0, not the default's 9.81
    let dir = common::temp_dir("no-gravity");
    let path = dir.join("no-gravity.toml");
    let text = ScenarioFile::embedded("paper-sim").expect("embedded");
    let f = ScenarioFile::parse(text, "paper-sim").expect("parses");
    let g = format!(
        "acceleration_m_per_s2 = {:?}",
        f.gravity.acceleration_m_per_s2
    );
    assert!(text.contains(&g), "paper-sim states |g| as {g}");
    std::fs::write(&path, text.replace(&g, "acceleration_m_per_s2 = 0.0")).expect("write");
    let r = Raw::new(true);
    assert_eq!(
        r.set_string(vr::SCENARIO, path.to_str().expect("utf-8")),
        fmi3OK
    );
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    let (st, x) = r.get_f64(vr::GRAVITY, 1);
    assert_eq!((st, x[0]), (fmi3OK, 0.0), "{:?}", r.messages());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn contact_mu_is_the_override_when_set() {
    let r = Raw::new(true);
    assert_eq!(r.set_f64(vr::MU, &[0.35]), fmi3OK);
    check_through_the_run(&r, (10.0, 10.0, 0.35), "mu = 0.35");
    // < 0: the scenario's
    let r = Raw::new(true);
    assert_eq!(r.set_string(vr::SCENARIO, "experiment-box"), fmi3OK);
    assert_eq!(r.set_f64(vr::MU, &[-1.0]), fmi3OK);
    let (_, _, box_mu) = file_values(ScenarioFile::embedded("experiment-box").expect("embedded"));
    check_through_the_run(&r, (1.0, 1.0, box_mu), "experiment-box, mu = -1");
}

#[test]
fn a_scenario_file_with_other_scales_publishes_them() {
    let dir = common::temp_dir("scales");
    let path = dir.join("other-scales.toml");
    let text = ScenarioFile::embedded("paper-sim")
        .expect("embedded")
        .replace("length_scale = 10.0", "length_scale = 9.5")
        .replace("mass_scale = 10.0", "mass_scale = 3.0")
        .replace("mu = 0.9", "mu = 0.75");
    let want = file_values(&text);
    assert_eq!(want, (9.5, 3.0, 0.75), "the edits apply");
    std::fs::write(&path, &text).expect("write");
    let r = Raw::new(true);
    assert_eq!(
        r.set_string(vr::SCENARIO, path.to_str().expect("utf-8")),
        fmi3OK
    );
    check_through_the_run(&r, want, "other-scales.toml");

    // set in Initialization Mode after a read of the default: rebuilt at the next read
    let r = Raw::new(true);
    assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(published(&r), (10.0, 10.0, 0.9));
    assert_eq!(
        r.set_string(vr::SCENARIO, path.to_str().expect("utf-8")),
        fmi3OK
    );
    assert_eq!(published(&r), want, "rebuilt in Initialization Mode");
    assert_eq!(r.exit_init_to_step(), fmi3OK, "{:?}", r.messages());
    assert_eq!(published(&r), want);

    // an FMU state carries them: restored into an instance built on paper-sim
    let bytes = r.serialized_state();
    let r2 = Raw::new(true);
    assert_eq!(r2.enter_init(0.0, 1.0), fmi3OK);
    assert_eq!(r2.exit_init_to_step(), fmi3OK);
    assert_eq!(published(&r2), (10.0, 10.0, 0.9));
    let (st, s) = r2.deserialize(&bytes);
    assert_eq!(st, fmi3OK);
    assert_eq!(r2.set_state(s), fmi3OK, "{:?}", r2.messages());
    r2.free_state(s);
    assert_eq!(published(&r2), want, "after fmi3SetFMUState");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_scenario_that_cannot_be_built_makes_the_read_an_error() {
    let dir = common::temp_dir("scales-bad");
    let broken = dir.join("broken.toml");
    std::fs::write(
        &broken,
        ScenarioFile::embedded("paper-sim")
            .expect("embedded")
            .replace("length_scale = 10.0", "length_scale = -2.0"),
    )
    .expect("write");
    let broken = broken.to_str().expect("utf-8").to_string();
    for (scenario, reason) in [
        ("no-such-scenario", "no-such-scenario"),
        (broken.as_str(), "length_scale"),
    ] {
        let r = Raw::new(true);
        assert_eq!(r.enter_init(0.0, 1.0), fmi3OK);
        // first the default scenario, built and read
        assert_eq!(published(&r), (10.0, 10.0, 0.9));
        assert_eq!(r.set_string(vr::SCENARIO, scenario), fmi3OK);
        for v in [
            vr::LENGTH_SCALE,
            vr::MASS_SCALE,
            vr::CONTACT_MU,
            vr::SAMPLE_PERIOD,
            vr::GRAVITY,
        ] {
            let (st, x) = r.get_f64(v, 1);
            let log = errors(&r);
            if v == vr::LENGTH_SCALE {
                // the read that builds: fmi3Error with the plant's reason
                assert_eq!(st, fmi3Error, "{scenario}: read gave {x:?}");
                assert!(
                    log.contains("scenario") && log.contains(reason),
                    "{scenario}: {log}"
                );
            }
            // and never the previous build's numbers (paper-sim's): the instance
            // is in the error state, where a read is diagnostic only
            assert!(
                st == fmi3Error || x[0].is_nan(),
                "{scenario}: value reference {v} read {x:?} with status {st}"
            );
        }
        assert_ne!(r.exit_init_to_step(), fmi3OK);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
