//! The FMI 2.0 modelDescription.xml: strict round trip through
//! `model_description::fmi2` and no drift from `modelDescription/golden/fmi2/HandObjectPlant.xml`
//! (`UPDATE_GOLDEN=1` rewrites it).

use model_description::fmi2 as md2;

#[test]
fn fmi2_model_description_parses_strictly_and_matches_golden() {
    let xml = HandObjectPlant_fmi2::model::model_description_xml_fmi2();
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
        Some("HandObjectPlant")
    );
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../modelDescription/golden/fmi2/HandObjectPlant.xml");
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().expect("dir")).expect("mkdir");
        std::fs::write(&path, &xml).expect("write golden");
    }
    let golden = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (run with UPDATE_GOLDEN=1 once)", path.display()));
    if golden != xml {
        let line = golden
            .lines()
            .zip(xml.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(0);
        panic!(
            "FMI 2 modelDescription.xml drifted from {} at line {}:\n golden:   {:?}\n rendered: {:?}\n(run with UPDATE_GOLDEN=1 if intended)",
            path.display(),
            line + 1,
            golden.lines().nth(line),
            xml.lines().nth(line)
        );
    }
}
