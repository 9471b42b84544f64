//! The no_std check (issue 15, point 1), inside the test suite so that `cargo test --workspace` (what
//! `.ci/run` runs) fails when anything in the runtime or the generated code needs std: this crate and its
//! `firmware` binary built for `thumbv7em-none-eabihf` (Cortex-M4F), a target that has no std at all.
//!
//! The target's core library is installed with `rustup target add` when it is missing (`.ci/run` installs
//! it up front). Where it cannot be installed (no rustup, no network), the test says so on stderr and builds
//! the crate for the host without std instead: that still refuses `std::` paths in the runtime, but not an
//! accidental link against the host's libm.

use std::path::{Path, PathBuf};
use std::process::Command;

const TARGET: &str = "thumbv7em-none-eabihf";

/// A target directory of its own under the workspace's, so that the nested cargo does not wait on the
/// lock of the one running the tests; shared by the suite's two nested release builds (the no_std check and
/// the dispatch check), which then build the derive and the generator they both use once.
fn target_dir() -> PathBuf {
    let base = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../target"));
    base.join("nested")
}

/// Whether rustc has the target's core library, installing it if it can.
fn target_installed() -> bool {
    let has = || {
        Command::new("rustc")
            .args(["--print", "target-libdir", "--target", TARGET])
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()))
            .is_some_and(|dir| {
                std::fs::read_dir(dir).is_ok_and(|entries| {
                    entries
                        .flatten()
                        .any(|e| e.file_name().to_string_lossy().starts_with("libcore-"))
                })
            })
    };
    if has() {
        return true;
    }
    let added = Command::new("rustup")
        .args(["target", "add", TARGET])
        .status()
        .is_ok_and(|s| s.success());
    added && has()
}

/// `cargo build` of this crate with `args`, without the caller's RUSTFLAGS (a `-C target-cpu=native`
/// meant for the host would break a cross build).
fn cargo_build(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO"))
        .args(["build", "--release", "-p", "tvdyn-embedded"])
        .args(args)
        .env("CARGO_TARGET_DIR", target_dir())
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs")
}

/// The ELF header's machine field: 40 is ARM.
fn elf_machine(path: &Path) -> u16 {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(
        &bytes[..4],
        b"\x7fELF",
        "{} is not an ELF file",
        path.display()
    );
    u16::from_le_bytes([bytes[18], bytes[19]])
}

#[test]
fn the_runtime_and_a_derived_model_build_without_std_for_a_cortex_m4f() {
    if !target_installed() {
        eprintln!(
            "note: the target {TARGET} is not installed and `rustup target add {TARGET}` failed: \
             building the no_std crate for the host instead (this checks no_std, not the embedded link)"
        );
        let out = cargo_build(&[]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        return;
    }
    let out = cargo_build(&["--target", TARGET, "--features", "firmware"]);
    assert!(
        out.status.success(),
        "the no_std build for {TARGET} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let elf = target_dir().join(TARGET).join("release/firmware");
    assert_eq!(
        elf_machine(&elf),
        40,
        "{} is not an ARM image",
        elf.display()
    );
}
