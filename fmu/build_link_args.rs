// Included by the build scripts of the five FMU cdylib crates
// (`include!("../build_link_args.rs")`): the link flags that keep an FMU
// binary free of build-machine facts.
//
// - Windows (GNU ld): no link time in the PE headers, so that two builds are
//   byte-identical.
// - macOS: a dylib records its install name, and the linker's default is the
//   build path; it is set to the name the library has in the FMU,
//   `@rpath/<model identifier>.dylib`.

/// Prints the cargo directives for the cdylib of `model_identifier`.
fn fmu_link_args(model_identifier: &str) {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=../build_link_args.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS");
    let env = std::env::var("CARGO_CFG_TARGET_ENV");
    if os.as_deref() == Ok("windows") && env.as_deref() == Ok("gnu") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--no-insert-timestamp");
    }
    if os.as_deref() == Ok("macos") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-install_name,@rpath/{model_identifier}.dylib");
    }
}
