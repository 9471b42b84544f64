//! What the CLI's integration tests share: the workspace they run in and the binary under test.

use std::path::PathBuf;
use std::process::{Command, Output};

/// The workspace root: URDF paths in the tests are relative to it, as a user's would be to their crate.
pub fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs the `tvdyn` binary of this build with `args`, in the workspace root.
pub fn tvdyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tvdyn"))
        .args(args)
        .current_dir(workspace())
        .output()
        .unwrap()
}
