//! Sets `cfg(dispatch_x86)` where `tvdyn::dispatch` has a choice to make: the `dispatch` feature is on, the
//! target is x86-64, and the build does not already target AVX2 and FMA (then the plain code has them).

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rustc-check-cfg=cfg(dispatch_x86)");
    let arch = std::env::var("CARGO_CFG_TARGET_ARCH").unwrap_or_default();
    let features = std::env::var("CARGO_CFG_TARGET_FEATURE").unwrap_or_default();
    let has = |f: &str| features.split(',').any(|x| x == f);
    let dispatch = std::env::var_os("CARGO_FEATURE_DISPATCH").is_some();
    if dispatch && arch == "x86_64" && !(has("avx2") && has("fma")) {
        println!("cargo::rustc-cfg=dispatch_x86");
    }
}
