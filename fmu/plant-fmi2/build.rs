//! Link flags of the FMU binary that keep it free of build-machine facts.
//! Windows (GNU ld): no link time in the PE headers, so that two builds are
//! byte-identical. macOS: a dylib records its install name, and the linker's
//! default is the build path; set it to the name the library has in the FMU,
//! `@rpath/HandObjectPlant.dylib`, so that no build-machine path is in the binary.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS");
    let env = std::env::var("CARGO_CFG_TARGET_ENV");
    if os.as_deref() == Ok("windows") && env.as_deref() == Ok("gnu") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--no-insert-timestamp");
    }
    if os.as_deref() == Ok("macos") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-install_name,@rpath/HandObjectPlant.dylib");
    }
}
