//! On macOS a dylib records its install name; the linker's default is the
//! build path. Set it to the name the library has in the FMU,
//! `@rpath/ClockedGain.dylib`, so that no build-machine path is in the binary.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("macos") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-install_name,@rpath/ClockedGain.dylib");
    }
}
