//! `tvdyn::dispatch` in the build a user gets (issue 14, point 3): `cargo build --release` with no
//! RUSTFLAGS of the `dispatch_check` binary (`src/bin/dispatch_check.rs`), which compares every dispatched
//! method's values in the AVX2+FMA copy (fused multiply-adds) against the baseline copy, in f64 and f32, on two
//! arms, to within the tolerances it states.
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
        let expected = if cpu { "Avx2Fma" } else { "Compiled" };
        assert!(
            stdout.starts_with(&format!("instruction set {expected}:")),
            "expected {expected} on this CPU (avx2 and fma: {cpu}), found {stdout}"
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
