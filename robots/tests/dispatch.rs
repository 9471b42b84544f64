//! `tvdyn::dispatch` in the build a user gets (issue 14, point 3): `cargo build --release` with no
//! RUSTFLAGS of the `dispatch_check` binary (`src/bin/dispatch_check.rs`), which compares every dispatched
//! method's values in the AVX2+FMA copy (fused multiply-adds) against the baseline copy, in f64 and f32, on two
//! arms, to within the tolerances it states, and the AVX-512 copy's (with Rust 1.89 or later, on a CPU with
//! it) against the AVX2 copy's, to the bit.
//! In release because the copy exists only in builds optimised for speed (a debug build compiles one copy).

use std::path::{Path, PathBuf};
use std::process::Command;

/// A target directory of its own under the workspace's, so that the nested cargo does not wait on the
/// lock of the one running the tests; shared by the suite's two nested release builds (the no_std check and
/// the dispatch check), which then build the derive and the generator they both use once.
fn target_dir() -> PathBuf {
    let base = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"));
    base.join("nested")
}

/// The minor version of the compiler the nested cargo runs (`rustc 1.95.0 (…)` → 95): from 89 the runtime's
/// build script compiles the AVX-512 copy.
#[cfg(target_arch = "x86_64")]
fn rustc_minor() -> u32 {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let out = Command::new(rustc)
        .arg("--version")
        .output()
        .expect("rustc runs");
    let text = String::from_utf8_lossy(&out.stdout);
    text.split_whitespace()
        .nth(1)
        .and_then(|v| v.split('.').nth(1))
        .and_then(|minor| minor.parse().ok())
        .unwrap_or_else(|| panic!("no version in {text:?}"))
}

#[test]
fn the_default_release_build_dispatches_and_its_copies_agree_to_rounding() {
    let out = Command::new(env!("CARGO"))
        .args([
            "run",
            "--release",
            "-q",
            "-p",
            "tvdyn-robots",
            "--bin",
            "dispatch_check",
        ])
        .env("CARGO_TARGET_DIR", target_dir())
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "dispatch_check failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    eprintln!("{stdout}");
    #[cfg(target_arch = "x86_64")]
    {
        let cpu = std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
        let avx512 = cpu
            && std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512vl")
            && std::is_x86_feature_detected!("avx512dq")
            && std::is_x86_feature_detected!("avx512bw")
            && std::is_x86_feature_detected!("avx512cd");
        let copy_built = rustc_minor() >= 89;
        let (expected, copies) = match (cpu, avx512 && copy_built) {
            (true, true) => ("Avx512", "[Compiled, Avx2Fma, Avx512]"),
            (true, false) => ("Avx2Fma", "[Compiled, Avx2Fma]"),
            _ => ("Compiled", "[Compiled]"),
        };
        assert!(
            stdout.starts_with(&format!("instruction set {expected}:"))
                && stdout.contains(&format!("the copies {copies} within")),
            "expected {expected} and the copies {copies} on this CPU (avx2 and fma: {cpu}, avx-512: \
             {avx512}) with this compiler (the AVX-512 copy built: {copy_built}), found {stdout}"
        );
        if !cpu {
            eprintln!("note: this CPU has no AVX2+FMA: one copy ran, compared with itself");
        }
    }
    let n: usize = stdout
        .split(": ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no count in {stdout:?}"));
    assert!(n > 10_000, "only {n} values compared");
}
