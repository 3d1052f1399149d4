//! The rendered modelDescription.xml against the committed golden copy, and two
//! independent strict parses of it: the `model-description` crate (serde +
//! quick-xml, `deny_unknown_fields`) and the `fmi` crate's fmi-schema (hard-xml).
//!
//! To accept an intended change: `UPDATE_GOLDEN=1 cargo test -p hand-object-plant-fmu --test golden`.

mod common;

#[test]
fn rendered_xml_matches_golden_copy() {
    fmu_testkit::assert_matches_golden(&common::BUILT);
}

#[test]
fn rendered_xml_parses_strictly_and_round_trips() {
    let xml = HandObjectPlant::model_description_xml();
    let md = model_description::parse(&xml).expect("strict parse");
    assert_eq!(
        md.instantiation_token,
        HandObjectPlant::instantiation_token()
    );
    assert_eq!(model_description::render(&md).expect("render"), xml);
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.model_identifier, HandObjectPlant::MODEL_IDENTIFIER);
    assert!(cs.has_event_mode, "the CAN terminal's clocks: Event Mode");
    assert!(cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
    assert!(cs.can_handle_variable_communication_step_size);
    let outs: Vec<u32> = md
        .model_structure
        .outputs
        .iter()
        .map(|u| u.value_reference)
        .collect();
    // the sensor outputs, then the CAN terminal's Tx clock, Tx data and counters
    let want: Vec<u32> = (3001..=3010).chain([1002, 3101, 3102]).collect();
    assert_eq!(outs, want);
    let iu: Vec<u32> = md
        .model_structure
        .initial_unknowns
        .iter()
        .map(|u| u.value_reference)
        .collect();
    // the outputs and the calculated parameters (length_scale, mass_scale, contact_mu,
    // sample_period, gravity), the Tx clock and the bus counters (CAN.Tx_Data is
    // clocked: no initial value)
    let want: Vec<u32> = (3001..=3010)
        .chain(4101..=4105)
        .chain([1002, 3102])
        .collect();
    assert_eq!(iu, want);
    let de = md.default_experiment.as_ref().expect("DefaultExperiment");
    assert_eq!(de.stop_time.map(|d| d.0), Some(15.0));
    assert_eq!(de.step_size.map(|d| d.0), Some(0.003));
}

#[test]
fn rendered_xml_parses_with_the_fmi_crate() {
    let xml = HandObjectPlant::model_description_xml();
    let md: fmi::fmi3::schema::Fmi3ModelDescription =
        fmi::schema::deserialize(&xml).expect("fmi-schema parse");
    assert_eq!(md.model_name, "HandObjectPlant");
    assert_eq!(
        md.instantiation_token,
        HandObjectPlant::instantiation_token()
    );
}

#[test]
fn documentation_names_the_overrides() {
    let h = HandObjectPlant::documentation_html();
    for s in [
        "scenario",
        "friction_enforced",
        "disturbance_override",
        "substeps",
        "implicit_contacts",
        "support_plane",
        "support_depth",
        "support_mu",
        "disturbance_rise_time",
    ] {
        assert!(h.contains(s), "{s}");
    }
}

#[test]
fn lsbus_files_match_golden_copies() {
    let files = HandObjectPlant::fmi3_bus_files();
    let paths: Vec<&str> = files.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(
        paths,
        [
            "terminalsAndIcons/terminalsAndIcons.xml",
            "extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml"
        ]
    );
    fmu_testkit::assert_fmi3_files_match_golden("HandObjectPlant", &files);
}
