//! Round trip and strictness of the schema types (spec 2.4).

use model_description::*;

fn sample() -> ModelDescription {
    ModelDescription {
        fmi_version: "3.0".into(),
        model_name: "Sample".into(),
        instantiation_token: "{00000000-0000-0000-0000-000000000000}".into(),
        description: Some("a <sample> & \"quotes\"".into()),
        author: None,
        version: Some("0.1.0".into()),
        copyright: None,
        license: None,
        generation_tool: Some("test".into()),
        generation_date_and_time: None,
        variable_naming_convention: Some(VariableNamingConvention::Structured),
        co_simulation: Some(CoSimulation {
            model_identifier: "Sample".into(),
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            has_event_mode: true,
            can_handle_variable_communication_step_size: true,
            ..Default::default()
        }),
        unit_definitions: Some(UnitDefinitions {
            units: vec![Unit {
                name: "rad".into(),
                base_unit: Some(BaseUnit {
                    rad: Some(1),
                    ..Default::default()
                }),
                display_units: vec![DisplayUnit {
                    name: "deg".into(),
                    factor: Some(Double(57.29577951308232)),
                    ..Default::default()
                }],
            }],
        }),
        type_definitions: Some(TypeDefinitions {
            types: vec![TypeDefinition::EnumerationType(EnumerationType {
                name: "Mode".into(),
                items: vec![
                    EnumerationItem {
                        name: "a".into(),
                        value: 1,
                        description: None,
                    },
                    EnumerationItem {
                        name: "b".into(),
                        value: 2,
                        description: None,
                    },
                ],
                ..Default::default()
            })],
        }),
        log_categories: Some(LogCategories {
            categories: vec![Category {
                name: "logEvents".into(),
                description: None,
            }],
        }),
        default_experiment: Some(DefaultExperiment {
            start_time: Some(Double(0.0)),
            stop_time: Some(Double(1.0)),
            step_size: Some(Double(1e-3)),
            tolerance: None,
        }),
        model_variables: ModelVariables {
            variables: vec![
                ModelVariable::Float64(FloatVariable {
                    name: "time".into(),
                    value_reference: 0,
                    description: None,
                    causality: Some(Causality::Independent),
                    variability: Some(Variability::Continuous),
                    can_handle_multiple_set_per_time_instant: None,
                    clocks: None,
                    declared_type: None,
                    intermediate_update: None,
                    previous: None,
                    initial: None,
                    quantity: None,
                    unit: None,
                    display_unit: None,
                    relative_quantity: None,
                    unbounded: None,
                    min: None,
                    max: None,
                    nominal: None,
                    start: None,
                    derivative: None,
                    reinit: None,
                    dimensions: vec![],
                }),
                ModelVariable::Clock(ClockVariable {
                    name: "c".into(),
                    value_reference: 1000,
                    description: None,
                    causality: Some(Causality::Input),
                    variability: Some(Variability::Discrete),
                    can_handle_multiple_set_per_time_instant: None,
                    clocks: None,
                    declared_type: None,
                    can_be_deactivated: None,
                    priority: None,
                    interval_variability: IntervalVariability::Fixed,
                    interval_decimal: None,
                    shift_decimal: Some(Double(0.0)),
                    supports_fraction: None,
                    resolution: None,
                    interval_counter: None,
                    shift_counter: None,
                }),
                ModelVariable::Float64(FloatVariable {
                    name: "u".into(),
                    value_reference: 2000,
                    description: Some("input".into()),
                    causality: Some(Causality::Input),
                    variability: Some(Variability::Discrete),
                    can_handle_multiple_set_per_time_instant: None,
                    clocks: Some(List(vec![1000])),
                    declared_type: None,
                    intermediate_update: None,
                    previous: None,
                    initial: None,
                    quantity: None,
                    unit: Some("rad".into()),
                    display_unit: None,
                    relative_quantity: None,
                    unbounded: None,
                    min: None,
                    max: None,
                    nominal: None,
                    start: Some(List(vec![0.1, -2.5, 1e-12])),
                    derivative: None,
                    reinit: None,
                    dimensions: vec![Dimension {
                        start: Some(3),
                        value_reference: None,
                    }],
                }),
                ModelVariable::String(StringVariable {
                    name: "s".into(),
                    value_reference: 4000,
                    description: None,
                    causality: Some(Causality::Parameter),
                    variability: Some(Variability::Fixed),
                    can_handle_multiple_set_per_time_instant: None,
                    clocks: None,
                    declared_type: None,
                    intermediate_update: None,
                    previous: None,
                    initial: None,
                    dimensions: vec![],
                    start: vec![StartValue {
                        value: "x&y".into(),
                    }],
                }),
                ModelVariable::Enumeration(EnumerationVariable {
                    name: "m".into(),
                    value_reference: 4001,
                    description: None,
                    causality: Some(Causality::Parameter),
                    variability: Some(Variability::Fixed),
                    can_handle_multiple_set_per_time_instant: None,
                    clocks: None,
                    declared_type: Some("Mode".into()),
                    intermediate_update: None,
                    previous: None,
                    initial: None,
                    quantity: None,
                    min: None,
                    max: None,
                    start: Some(List(vec![2])),
                    dimensions: vec![],
                }),
                ModelVariable::Float64(FloatVariable {
                    name: "y".into(),
                    value_reference: 3000,
                    description: None,
                    causality: Some(Causality::Output),
                    variability: Some(Variability::Discrete),
                    can_handle_multiple_set_per_time_instant: None,
                    clocks: None,
                    declared_type: None,
                    intermediate_update: None,
                    previous: None,
                    initial: None,
                    quantity: None,
                    unit: None,
                    display_unit: None,
                    relative_quantity: None,
                    unbounded: None,
                    min: None,
                    max: None,
                    nominal: None,
                    start: None,
                    derivative: None,
                    reinit: None,
                    dimensions: vec![],
                }),
            ],
        },
        model_structure: ModelStructure {
            outputs: vec![Unknown::new(3000)],
            initial_unknowns: vec![Unknown {
                value_reference: 3000,
                dependencies: Some(List(vec![2000])),
                dependencies_kind: Some(List(vec![DependencyKind::Dependent])),
            }],
            ..Default::default()
        },
    }
}

#[test]
fn render_then_parse_round_trips() {
    let md = sample();
    let xml = render(&md).expect("render");
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription"));
    assert!(xml.contains(r#"start="0.1 -2.5 1E-12""#), "{xml}");
    assert!(xml.contains(r#"clocks="1000""#));
    let back = parse(&xml).expect("parse");
    assert_eq!(back, md);
    // rendering is deterministic
    assert_eq!(render(&back).expect("render"), xml);
}

#[test]
fn unknown_attribute_is_an_error() {
    let xml = render(&sample()).expect("render");
    let bad = xml.replacen("<Float64 name=\"u\"", "<Float64 bogus=\"1\" name=\"u\"", 1);
    assert_ne!(bad, xml);
    assert!(parse(&bad).is_err());
    let bad_root = xml.replacen(
        "<fmiModelDescription ",
        "<fmiModelDescription foo=\"x\" ",
        1,
    );
    assert!(parse(&bad_root).is_err());
}

#[test]
fn unknown_element_is_an_error() {
    let xml = render(&sample()).expect("render");
    let bad = xml.replacen("<ModelStructure>", "<Bogus/>\n  <ModelStructure>", 1);
    assert!(parse(&bad).is_err());
    let bad_var = xml.replacen(
        "<ModelVariables>",
        "<ModelVariables>\n<Float128 name=\"q\" valueReference=\"9\"/>",
        1,
    );
    assert!(parse(&bad_var).is_err());
}

#[test]
fn bad_values_are_errors() {
    let xml = render(&sample()).expect("render");
    assert!(parse(&xml.replacen("causality=\"input\"", "causality=\"inptu\"", 1)).is_err());
    assert!(parse(&xml.replacen("start=\"0.1 ", "start=\"zero ", 1)).is_err());
    assert!(parse(&xml.replacen("intervalVariability=\"fixed\"", "", 1)).is_err());
}

#[test]
fn check_rejects_duplicate_value_references_and_missing_outputs() {
    let mut md = sample();
    if let ModelVariable::Float64(v) = &mut md.model_variables.variables[5] {
        v.value_reference = 2000;
    }
    assert!(matches!(render(&md), Err(Error::Invalid(_))));
    let mut md = sample();
    md.model_structure.outputs.clear();
    assert!(matches!(render(&md), Err(Error::Invalid(_))));
    let mut md = sample();
    md.model_structure.outputs.push(Unknown::new(777));
    assert!(render(&md).is_err());
}

#[test]
fn hex_round_trip() {
    let b = vec![0u8, 1, 0xab, 0xff];
    assert_eq!(to_hex(&b), "0001ABFF");
    assert_eq!(from_hex("0001abFF").expect("hex"), b);
    assert!(from_hex("0g").is_err());
    assert!(from_hex("abc").is_err());
}

#[test]
fn doubles_render_as_xml_literals() {
    assert_eq!(format_f64(1.0), "1");
    assert_eq!(format_f64(0.001), "0.001");
    assert_eq!(format_f64(f64::INFINITY), "INF");
    assert_eq!(format_f64(-1e300), "-1E300");
}
