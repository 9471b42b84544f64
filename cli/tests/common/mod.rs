//! What the CLI's integration tests share: the workspace they run in and the binary under test.
// Each test binary uses a part of it.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root: URDF paths in the tests are relative to it, as a user's would be to their crate.
pub fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The codegen crate, whose `tests/bad_urdf/` holds the corpus of bad input: the CLI runs there on it, so
/// that it names the files as the library's tests do.
pub fn corpus_crate() -> PathBuf {
    workspace().join("codegen")
}

/// Runs the `tvdyn` binary of this build with `args`, in the workspace root.
pub fn tvdyn(args: &[&str]) -> Output {
    tvdyn_in(&workspace(), args)
}

/// Runs the `tvdyn` binary of this build with `args`, in `dir`.
pub fn tvdyn_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tvdyn"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

/// Writes `text` to `name` in this test process's scratch directory `tvdyn-<tag>-<pid>` under the system's
/// temporary directory, and returns its path.
pub fn scratch_file(tag: &str, name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tvdyn-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}
