//! Sets `cfg(dispatch_x86)` where `tvdyn::dispatch` has a choice to make: the `dispatch` feature is on, the
//! target is x86-64, the build does not already target AVX2 and FMA (then the plain code has them), and it
//! optimises for speed (opt-level 2 or 3). A debug build (opt-level 0 or 1) compiles each large function
//! once: there the second copy would triple the compile time of a large model (BENCHMARKS.md §3: the
//! 12-joint chain's dev build 91 s against 25 s) for speed nobody asked of it; a size-optimised build (s, z)
//! would double the code.

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rustc-check-cfg=cfg(dispatch_x86)");
    let var = |name: &str| std::env::var(name).unwrap_or_default();
    let features = var("CARGO_CFG_TARGET_FEATURE");
    let has = |f: &str| features.split(',').any(|x| x == f);
    let dispatch = std::env::var_os("CARGO_FEATURE_DISPATCH").is_some();
    let for_speed = matches!(var("OPT_LEVEL").as_str(), "2" | "3");
    if dispatch
        && for_speed
        && var("CARGO_CFG_TARGET_ARCH") == "x86_64"
        && !(has("avx2") && has("fma"))
    {
        println!("cargo::rustc-cfg=dispatch_x86");
    }
}
