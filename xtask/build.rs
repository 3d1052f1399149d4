//! Every FMU crate exports the same `#[unsafe(no_mangle)]` `fmi3*` C symbols.
//! Linking several of them as rlibs into this one binary (to call their
//! `model_description_xml()`) fails with "duplicate symbol: fmi3...".
//! The xtask never calls those C functions, so letting the linker keep the
//! first definition is harmless here. The real FMU `.so` files are built by
//! `cargo build --release -p <fmu crate>` and are not affected by this flag.
fn main() {
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-link-arg=-Wl,--allow-multiple-definition");
    }
}
