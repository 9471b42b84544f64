//! Sets `cfg(dispatch_x86)` where `tvdyn::dispatch` has a choice to make: the `dispatch` feature is on, the
//! target is x86-64, the build does not already target AVX2 and FMA (then the plain code has them), and it
//! optimises for speed (opt-level 2 or 3). A debug build (opt-level 0 or 1) compiles each large function
//! once: there the second copy would triple the compile time of a large model (BENCHMARKS.md §3: the
//! 12-joint chain's dev build 91 s against 25 s) for speed nobody asked of it; a size-optimised build (s, z)
//! would double the code.
//!
//! Sets `cfg(dispatch_avx512)` besides where the compiler can compile a function for AVX-512 (Rust 1.89,
//! which stabilised those target features; the crate itself builds with 1.81): then `tvdyn::dispatch` has
//! a third copy for the CPUs that have it.

use std::process::Command;

/// The first Rust whose `#[target_feature]` takes `avx512f` on stable.
const AVX512_SINCE_MINOR: u32 = 89;

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rustc-check-cfg=cfg(dispatch_x86)");
    println!("cargo::rustc-check-cfg=cfg(dispatch_avx512)");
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
        if rustc_minor().is_some_and(|minor| minor >= AVX512_SINCE_MINOR) {
            println!("cargo::rustc-cfg=dispatch_avx512");
        }
    }
}

/// The minor version of the compiler cargo builds with (`rustc 1.95.0 (…)` → 95); `None` if it cannot be
/// asked, and then no AVX-512 copy is compiled.
fn rustc_minor() -> Option<u32> {
    let rustc = std::env::var_os("RUSTC")?;
    let out = Command::new(rustc).arg("--version").output().ok()?;
    let text = String::from_utf8(out.stdout).ok()?;
    let version = text.split_whitespace().nth(1)?;
    let mut parts = version.split('.');
    (parts.next()? == "1").then_some(())?;
    parts.next()?.parse().ok()
}
