//! Issue 5, point 1 (derive half): `#[derive(tvdyn::Model)]` on a bad URDF is a `compile_error!` pointing at
//! the `urdf = "..."` literal, whose message is the library's `file:line:col: message`. The cases of
//! `tests/compile_fail/` are a representative few of the corpus in `tests/bad_urdf/` (each compile is slow);
//! the library and CLI tests cover all of it. Run with `TRYBUILD=overwrite` to rewrite the `.stderr` files
//! after an intended change, and review the diff.
//!
//! The test lives in the runtime crate `tvdyn`, which has the fewest dependencies of the crates that
//! re-export the derive: trybuild checks all of them again for its generated crate.
//!
//! trybuild compiles the cases as bins of a crate it generates in `<target>/tests/trybuild/tvdyn/`,
//! so the derive resolves `tests/bad_urdf/x.urdf` against that directory (its `CARGO_MANIFEST_DIR`).
//! The test links `tests/bad_urdf` there before compiling, so that the cases use the same relative paths,
//! and so print the same messages, as a crate at the workspace root.

use std::path::{Path, PathBuf};

/// This package (runtime/).
fn package() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The workspace root.
fn workspace() -> PathBuf {
    package().join("..")
}

/// The codegen crate, whose `tests/bad_urdf/` is the corpus (paths in it are relative to that crate).
fn corpus_crate() -> PathBuf {
    workspace().join("codegen")
}

/// The target directory, as cargo (and so trybuild) sees it.
fn target_dir() -> PathBuf {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = std::process::Command::new(cargo)
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .current_dir(workspace())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "cargo metadata: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    PathBuf::from(json["target_directory"].as_str().unwrap())
}

/// Makes `tests/bad_urdf` of trybuild's generated crate the corpus, and `tests/robots` the robots of
/// `robots/` (for the cases whose URDF is good and whose use of the model is not).
fn link_corpus() {
    link_dir(&corpus_crate().join("tests/bad_urdf"), "bad_urdf");
    link_dir(&workspace().join("robots"), "robots");
}

fn link_dir(to: &Path, name: &str) {
    let project = target_dir().join("tests/trybuild/tvdyn");
    let tests = project.join("tests");
    std::fs::create_dir_all(&tests).unwrap();
    let link = tests.join(name);
    let corpus = to.canonicalize().unwrap();
    if std::fs::read_link(&link).is_ok_and(|t| t == corpus) {
        return;
    }
    if std::fs::symlink_metadata(&link).is_ok() {
        if link.is_dir() && !link.is_symlink() {
            std::fs::remove_dir_all(&link).unwrap();
        } else {
            std::fs::remove_file(&link).unwrap();
        }
    }
    make_link(&corpus, &link);
}

#[cfg(unix)]
fn make_link(from: &Path, to: &Path) {
    std::os::unix::fs::symlink(from, to).unwrap();
}

#[cfg(not(unix))]
fn make_link(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
    }
}

#[test]
fn derive_errors_point_at_the_attribute() {
    link_corpus();
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/compile_fail/*.rs");
}

/// The derive's message is the library's: the first line of each `.stderr` is `error: ` and the corpus
/// file's `.expected` (or the path case's message in `paths.tsv`).
#[test]
fn derive_messages_are_the_library_messages() {
    let dir = package().join("tests/compile_fail");
    let paths = std::fs::read_to_string(corpus_crate().join("tests/bad_urdf/paths.tsv")).unwrap();
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let rs = entry.unwrap().path();
        if rs.extension() != Some(std::ffi::OsStr::new("rs")) {
            continue;
        }
        let source = std::fs::read_to_string(&rs).unwrap();
        let urdf = source
            .split("urdf = \"")
            .nth(1)
            .and_then(|s| s.split('"').next())
            .unwrap_or_else(|| panic!("{}: no urdf = \"...\"", rs.display()));
        if urdf.starts_with("tests/robots/") {
            continue; // a good URDF: the case's error is in its use of the model
        }
        let expected =
            match std::fs::read_to_string(corpus_crate().join(urdf).with_extension("expected")) {
                Ok(e) if urdf.ends_with(".urdf") && !urdf.starts_with('/') => {
                    e.trim_end().to_string()
                }
                _ => paths
                    .lines()
                    .find_map(|l| {
                        l.split_once('\t')
                            .filter(|(p, _)| *p == urdf)
                            .map(|(_, e)| e.to_string())
                    })
                    .unwrap_or_else(|| {
                        panic!(
                            "{}: {urdf} is neither in the corpus nor in paths.tsv",
                            rs.display()
                        )
                    }),
            };
        let stderr = std::fs::read_to_string(rs.with_extension("stderr")).unwrap();
        assert_eq!(
            stderr.lines().next().unwrap(),
            format!("error: {expected}"),
            "{}",
            rs.display()
        );
        // It points at the literal, on the attribute's line.
        assert!(
            stderr.contains(&format!(
                " --> {}:2:16",
                rs.strip_prefix(package()).unwrap().display()
            )),
            "{}: {stderr}",
            rs.display()
        );
        n += 1;
    }
    assert!(n >= 6, "{n} compile-fail cases");
}
