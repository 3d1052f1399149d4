//! The rendered modelDescription.xml against the committed golden copy, and two
//! independent strict parses of it (spec 2.4): the `model-description` crate
//! (serde + quick-xml, `deny_unknown_fields`) and the `fmi` crate's fmi-schema
//! (hard-xml).
//!
//! To accept an intended change: `UPDATE_GOLDEN=1 cargo test -p clocked-gain-fmu --test golden`.

#[test]
fn rendered_xml_matches_golden_copy() {
    fmu_testkit::assert_matches_golden(&fmu_testkit::Built {
        model_identifier: "ClockedGain",
        package: "clocked-gain-fmu",
        model_description_xml: ClockedGain::model_description_xml,
    });
}

#[test]
fn rendered_xml_parses_strictly_and_round_trips() {
    let xml = ClockedGain::model_description_xml();
    let md = model_description::parse(&xml).expect("strict parse");
    assert_eq!(md.instantiation_token, ClockedGain::instantiation_token());
    assert_eq!(model_description::render(&md).expect("render"), xml);
    let cs = md.co_simulation.as_ref().expect("CoSimulation");
    assert_eq!(cs.model_identifier, ClockedGain::MODEL_IDENTIFIER);
    assert!(cs.has_event_mode && cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
    // ModelStructure derived from the table
    let outs: Vec<u32> = md
        .model_structure
        .outputs
        .iter()
        .map(|u| u.value_reference)
        .collect();
    // ... then the CAN terminal's Tx_Clock and Tx_Data (declared last)
    assert_eq!(
        outs,
        vec![1003, 3001, 3002, 3003, 3004, 3005, 3006, 1005, 3007]
    );
    let iu: Vec<u32> = md
        .model_structure
        .initial_unknowns
        .iter()
        .map(|u| u.value_reference)
        .collect();
    // output clock, unclocked outputs, calculated parameter; not the clocked y / y_sum
    // (and the CAN terminal's output clock Tx_Clock, not its clocked Tx_Data)
    assert_eq!(iu, vec![1003, 3002, 3003, 3005, 3006, 4006, 1005]);
    let cs_: Vec<u32> = md
        .model_structure
        .clocked_states
        .iter()
        .map(|u| u.value_reference)
        .collect();
    assert_eq!(cs_, vec![5002]);
}

#[test]
fn rendered_xml_parses_with_the_fmi_crate() {
    let xml = ClockedGain::model_description_xml();
    let md: fmi::fmi3::schema::Fmi3ModelDescription =
        fmi::schema::deserialize(&xml).expect("fmi-schema parse");
    assert_eq!(md.model_name, "ClockedGain");
    assert_eq!(md.instantiation_token, ClockedGain::instantiation_token());
}

#[test]
fn token_changes_when_the_table_changes() {
    use fmi_layer::FmuModel;
    let mut d = <ClockedGain::ClockedGain as FmuModel>::description();
    let a = fmi_layer::ModelInfo::build(d.clone()).expect("valid");
    assert_eq!(a.instantiation_token, ClockedGain::instantiation_token());
    d.variables[3].description = Some("changed".into());
    let b = fmi_layer::ModelInfo::build(d).expect("valid");
    assert_ne!(a.instantiation_token, b.instantiation_token);
}

#[test]
fn duplicate_and_misgrouped_value_references_are_rejected() {
    use fmi_layer::{FmuModel, TableError, Variable};
    let mut d = <ClockedGain::ClockedGain as FmuModel>::description();
    d.variables
        .push(Variable::float64("dup", 2001).input().start_f64(&[0.0]));
    assert!(matches!(
        fmi_layer::ModelInfo::build(d),
        Err(TableError::DuplicateValueReference { vr: 2001, .. })
    ));
    let mut d = <ClockedGain::ClockedGain as FmuModel>::description();
    d.variables.push(
        Variable::float64("misplaced", 3999)
            .input()
            .start_f64(&[0.0]),
    );
    assert!(matches!(
        fmi_layer::ModelInfo::build(d),
        Err(TableError::WrongGroup { .. })
    ));
    let mut d = <ClockedGain::ClockedGain as FmuModel>::description();
    d.variables.push(
        Variable::float64("same_name", 5999)
            .local()
            .initial(fmi_layer::table::Initial::Exact)
            .start_f64(&[0.0]),
    );
    d.variables.push(
        Variable::float64("same_name", 5998)
            .local()
            .initial(fmi_layer::table::Initial::Exact)
            .start_f64(&[0.0]),
    );
    assert!(matches!(
        fmi_layer::ModelInfo::build(d),
        Err(TableError::DuplicateName(_))
    ));
    let mut d = <ClockedGain::ClockedGain as FmuModel>::description();
    d.variables.push(
        Variable::float64("bad_clock_ref", 2999)
            .input()
            .discrete()
            .clocked_by(&[2001])
            .start_f64(&[0.0]),
    );
    assert!(matches!(
        fmi_layer::ModelInfo::build(d),
        Err(TableError::Invalid { .. })
    ));
    let mut d = <ClockedGain::ClockedGain as FmuModel>::description();
    d.variables.push(
        Variable::float64("short_start", 2998)
            .input()
            .dims(&[2])
            .start_f64(&[0.0]),
    );
    assert!(matches!(
        fmi_layer::ModelInfo::build(d),
        Err(TableError::Invalid { .. })
    ));
}
