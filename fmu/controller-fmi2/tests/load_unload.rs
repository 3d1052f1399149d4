//! No leak per load (`fmu_testkit::load_unload_test!`): 10 000 dlopen /
//! instantiate / initialise / terminate / free / dlclose cycles of the built
//! library keep the resident set within 2 MB (it grew by 45-70 KB a cycle when the
//! tables built at first use were `static`s that an unload never freed).

extern crate BlindGraspController_fmi2 as fmu;

fmu_testkit::load_unload_test! {
    id: "BlindGraspController_fmi2",
    package: "blind-grasp-controller-fmi2",
    api: Fmi2,
    token: fmu_testkit::fmi2_guid(&blind_grasp_controller_model::model_description_xml_fmi2()),
    xml: blind_grasp_controller_model::model_description_xml_fmi2,
}
