//! Sets `cfg(dispatch_x86)` where `tvdyn::dispatch` has a choice to make: the `dispatch` feature is on, the
//! target is x86-64, the build does not already target AVX2 and FMA (then the plain code has them), and it
//! optimises for speed (opt-level 2 or 3). A debug build (opt-level 0 or 1) compiles each large function
//! once: there the second copy would triple the compile time of a large model (BENCHMARKS.md §3: the
//! 12-joint chain's dev build 91 s against 25 s) for speed nobody asked of it; a size-optimised build (s, z)
//! would double the code. It is this crate's opt-level that counts: a profile that optimises the
//! dependencies of a debug build (`[profile.dev.package."*"] opt-level = 3`) has the copies too.
//!
//! Sets `cfg(dispatch_avx512)` besides, with the `dispatch-avx512` feature, where the compiler takes
//! `#[target_feature(enable = "avx512f")]` (stable since Rust 1.89; the crate itself builds with 1.81):
//! asked by compiling a one-line probe, so that a nightly from before the stabilisation, or a compiler whose
//! version reads oddly, is answered by what it does. Then `tvdyn::dispatch` has a third copy for the CPUs
//! that have AVX-512.

use std::path::PathBuf;
use std::process::Command;

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rustc-check-cfg=cfg(dispatch_x86)");
    println!("cargo::rustc-check-cfg=cfg(dispatch_avx512)");
    let var = |name: &str| std::env::var(name).unwrap_or_default();
    let features = var("CARGO_CFG_TARGET_FEATURE");
    let has = |f: &str| features.split(',').any(|x| x == f);
    let feature = |name: &str| std::env::var_os(format!("CARGO_FEATURE_{name}")).is_some();
    let for_speed = matches!(var("OPT_LEVEL").as_str(), "2" | "3");
    if feature("DISPATCH")
        && for_speed
        && var("CARGO_CFG_TARGET_ARCH") == "x86_64"
        && !(has("avx2") && has("fma"))
    {
        println!("cargo::rustc-cfg=dispatch_x86");
        if feature("DISPATCH_AVX512") {
            match compiles_avx512() {
                Ok(()) => println!("cargo::rustc-cfg=dispatch_avx512"),
                // Said, not silent: a CPU with AVX-512 then runs the AVX2 copy (BENCHMARKS.md §1: 1.04 × the
                // time of the AVX-512 copy by the median, up to 1.7 on the one pass).
                Err(why) => println!(
                    "cargo::warning=no AVX-512 copy of `tvdyn::dispatch` in this build: the probe \
                     compiling `#[target_feature(enable = \"avx512f\")]` (Rust 1.89 or later) {why}"
                ),
            }
        }
    }
}

/// Whether the compiler cargo builds with takes an AVX-512 target feature: it compiles a probe to metadata
/// for the target (a few tens of milliseconds). An error, the build script's warning, if it cannot be run
/// or fails, and then no AVX-512 copy is compiled.
fn compiles_avx512() -> Result<(), String> {
    let (Some(rustc), Some(out_dir)) = (std::env::var_os("RUSTC"), std::env::var_os("OUT_DIR"))
    else {
        return Err("could not run: cargo set no RUSTC or OUT_DIR".into());
    };
    let dir = PathBuf::from(out_dir);
    let probe = dir.join("avx512_probe.rs");
    let source =
        "#[target_feature(enable = \"avx512f,avx512vl,avx512dq,avx512bw,avx512cd,avx2,fma\")]\n\
                  pub unsafe fn probe() {}\n";
    std::fs::write(&probe, source).map_err(|e| format!("could not be written: {e}"))?;
    let mut command = Command::new(rustc);
    command
        .args([
            "--edition",
            "2021",
            "--crate-type",
            "lib",
            "--crate-name",
            "avx512_probe",
        ])
        .args(["--emit", "metadata", "--out-dir"])
        .arg(&dir)
        .arg(&probe);
    if let Some(target) = std::env::var_os("TARGET") {
        command.arg("--target").arg(target);
    }
    let out = command
        .output()
        .map_err(|e| format!("could not run: {e}"))?;
    if out.status.success() {
        return Ok(());
    }
    // rustc's first error line says what it refused.
    let stderr = String::from_utf8_lossy(&out.stderr);
    let first = stderr
        .lines()
        .find(|l| l.starts_with("error"))
        .unwrap_or("(no message)");
    Err(format!("failed: {first}"))
}
