//! Link flags of the FMU binary: see `fmu/build_link_args.rs`.
include!("../build_link_args.rs");

fn main() {
    fmu_link_args("HandObjectPlant");
}
