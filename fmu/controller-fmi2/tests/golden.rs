//! The FMI 2.0 modelDescription.xml: strict round trip through
//! `model_description::fmi2` and no drift from `modelDescription/golden/fmi2/BlindGraspController.xml`
//! (`UPDATE_GOLDEN=1` rewrites it).

use model_description::fmi2 as md2;

#[test]
fn fmi2_model_description_parses_strictly_and_matches_golden() {
    let xml = BlindGraspController_fmi2::model::model_description_xml_fmi2();
    let md = md2::parse(&xml).expect("strict FMI 2.0 parse");
    assert_eq!(
        md2::render(&md).expect("render"),
        xml,
        "render(parse(xml)) differs"
    );
    assert_eq!(
        md.co_simulation
            .as_ref()
            .map(|c| c.model_identifier.as_str()),
        Some("BlindGraspController")
    );
    fmu_testkit::assert_xml_matches_golden(&xml, "fmi2/BlindGraspController.xml");
}
