//! No leak per load: the library loaded with `dlopen`, one instance
//! instantiated, initialised, terminated and freed, the library unloaded with
//! `dlclose` 10 000 times (`LOAD_CYCLES` overrides): the
//! resident set grows by less than 2 MB (it grew by about 70 KB a cycle when the
//! tables built at first use were `static`s that an unload never freed). Run
//! with `--nocapture` for the figure.

extern crate HandObjectPlant as fmu;

fn cycles() -> usize {
    std::env::var("LOAD_CYCLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000)
}

#[test]
fn load_unload_cycles_keep_memory_flat() {
    let so = fmu_testkit::cdylib_path(&fmu_testkit::Built {
        model_identifier: "HandObjectPlant",
        package: "hand-object-plant-fmu",
        model_description_xml: fmu::model_description_xml,
    });
    fmu_testkit::assert_no_leak_per_load(
        &so,
        fmu_testkit::load_cycles::Api::Fmi3,
        &fmu::instantiation_token(),
        cycles(),
    );
}
