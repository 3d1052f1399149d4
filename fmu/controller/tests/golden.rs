//! The rendered modelDescription.xml against the committed golden copy, and two
//! independent strict parses of it: the `model-description` crate (serde +
//! quick-xml, `deny_unknown_fields`) and the `fmi` crate's fmi-schema (hard-xml).
//!
//! To accept an intended change: `UPDATE_GOLDEN=1 cargo test -p blind-grasp-controller-fmu --test golden`.

mod common;

#[test]
fn rendered_xml_matches_golden_copy() {
    fmu_testkit::assert_matches_golden(&common::BUILT);
}

#[test]
fn rendered_xml_parses_strictly_and_round_trips() {
    let xml = BlindGraspController::model_description_xml();
    let md = model_description::parse(&xml).expect("strict parse");
    assert_eq!(
        md.instantiation_token,
        BlindGraspController::instantiation_token()
    );
    assert_eq!(model_description::render(&md).expect("render"), xml);
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.model_identifier, BlindGraspController::MODEL_IDENTIFIER);
    assert!(cs.has_event_mode && cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
    let outs: Vec<u32> = md
        .model_structure
        .outputs
        .iter()
        .map(|u| u.value_reference)
        .collect();
    // the CAN terminal's Tx clock (1004) is an output too
    let mut want = vec![1004];
    want.extend(3001..=3013);
    assert_eq!(outs, want);
    // clocked tau is not an InitialUnknown; the held outputs are
    let iu: Vec<u32> = md
        .model_structure
        .initial_unknowns
        .iter()
        .map(|u| u.value_reference)
        .collect();
    let mut want = vec![1004];
    want.extend((3002..=3008).chain(3010..=3013));
    assert_eq!(iu, want);
}

#[test]
fn rendered_xml_parses_with_the_fmi_crate() {
    let xml = BlindGraspController::model_description_xml();
    let md: fmi::fmi3::schema::Fmi3ModelDescription =
        fmi::schema::deserialize(&xml).expect("fmi-schema parse");
    assert_eq!(md.model_name, "BlindGraspController");
    assert_eq!(
        md.instantiation_token,
        BlindGraspController::instantiation_token()
    );
}

#[test]
fn documentation_lists_every_status_code() {
    let h = BlindGraspController::documentation_html();
    for (c, t) in BlindGraspController::status::CODES {
        assert!(h.contains(&format!("<td>{c}</td><td>{t}</td>")), "{c}");
    }
}

#[test]
fn lsbus_files_match_golden_copies() {
    let files = BlindGraspController::fmi3_bus_files();
    let paths: Vec<&str> = files.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(
        paths,
        [
            "terminalsAndIcons/terminalsAndIcons.xml",
            "extra/org.fmi-standard.fmi-ls-bus/fmi-ls-manifest.xml"
        ]
    );
    fmu_testkit::assert_fmi3_files_match_golden("BlindGraspController", &files);
}
