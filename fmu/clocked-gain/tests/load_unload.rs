//! No leak per load (`fmu_testkit::load_unload_test!`): 10 000 dlopen /
//! instantiate / initialise / terminate / free / dlclose cycles of the built
//! library keep the resident set within 2 MB (it grew by 45-70 KB a cycle when the
//! tables built at first use were `static`s that an unload never freed).

extern crate ClockedGain as fmu;

fmu_testkit::load_unload_test! {
    id: "ClockedGain",
    package: "clocked-gain-fmu",
    api: Fmi3,
    token: fmu::instantiation_token(),
    xml: fmu::model_description_xml,
}
