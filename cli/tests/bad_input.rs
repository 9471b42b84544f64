//! Issue 5, points 1 and 3 (CLI half): for every file of the corpus in `tests/bad_urdf/` and every path case
//! of `tests/bad_urdf/paths.tsv`, `tvdyn generate` and `tvdyn eval` print exactly the first line of the
//! sidecar `.expected` (the same message as the library and the derive), print nothing on stdout, and exit
//! with status 1. The corpus is the codegen crate's, and the CLI runs in that crate's directory on it; the
//! library half is `codegen/tests/bad_input.rs`.

use std::path::Path;
use std::process::Output;

mod common;
use common::{corpus_crate, scratch_file, tvdyn_in};

/// A path to `p` relative to the corpus crate, as the derive takes it (the CLI reads absolute paths too).
fn relative(p: &Path) -> String {
    let ws = corpus_crate().canonicalize().unwrap();
    let up = "../".repeat(ws.components().count() - 1);
    let abs = p.canonicalize().unwrap();
    format!("{up}{}", abs.strip_prefix("/").unwrap().display())
}

/// Every case: `(URDF path as given to the CLI, expected first line of stderr)`.
fn cases() -> Vec<(String, String)> {
    let dir = corpus_crate().join("tests/bad_urdf");
    let mut cases: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .map(|p| {
            let name = p.file_name().unwrap().to_str().unwrap().to_string();
            let expected = std::fs::read_to_string(p.with_extension("expected"))
                .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            (
                format!("tests/bad_urdf/{name}"),
                expected.trim_end_matches('\n').to_string(),
            )
        })
        .collect();
    cases.sort();
    assert!(cases.len() >= 30, "{} corpus files", cases.len());
    let paths = std::fs::read_to_string(dir.join("paths.tsv")).unwrap();
    for line in paths.lines() {
        let (p, e) = line.split_once('\t').unwrap();
        // An absolute path is refused by the derive only (its paths are relative to the crate); the CLI
        // reads it (cli/tests/cli.rs).
        if !std::path::Path::new(p).is_absolute() {
            cases.push((p.to_string(), e.to_string()));
        }
    }
    cases
}

fn check_refusal(command: &str, path: &str, out: &Output, want: &str) -> Option<String> {
    let err = String::from_utf8_lossy(&out.stderr);
    let first = err.lines().next().unwrap_or("");
    if out.status.code() != Some(1) || !out.stdout.is_empty() || first != want {
        Some(format!(
            "tvdyn {command} {path}: status {:?}, {} bytes on stdout\n  got:      {first}\n  expected: {want}",
            out.status.code(),
            out.stdout.len()
        ))
    } else {
        None
    }
}

#[test]
fn generate_and_eval_refuse_every_bad_input_with_its_message() {
    // A valid states file, so that eval fails on the URDF and on nothing else.
    let states = scratch_file(
        "bad-input",
        "states.json",
        r#"{"states": [{"q": [0.1, 0.2], "qd": [0.0, 0.0]}]}"#,
    );
    let states_dir = states.parent().unwrap().to_path_buf();
    let states = relative(&states);
    // The states file is usable: eval of a good robot succeeds with it.
    let good = tvdyn_in(
        &corpus_crate(),
        &["eval", "../robots/nsk_two_link.urdf", &states],
    );
    assert!(
        good.status.success(),
        "{}",
        String::from_utf8_lossy(&good.stderr)
    );

    let mut wrong = Vec::new();
    for (path, want) in cases() {
        let generate = tvdyn_in(&corpus_crate(), &["generate", &path]);
        wrong.extend(check_refusal("generate", &path, &generate, &want));
        let eval = tvdyn_in(&corpus_crate(), &["eval", &path, &states]);
        wrong.extend(check_refusal("eval", &path, &eval, &want));
        // Both print the whole error, the same lines.
        assert_eq!(generate.stderr, eval.stderr, "{path}");
    }
    std::fs::remove_dir_all(states_dir).unwrap();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Issue 5, point 3: the 200-joint chain is refused up front, with the limit, through the CLI too.
#[test]
fn a_200_joint_chain_is_refused_with_the_limit() {
    let out = tvdyn_in(
        &corpus_crate(),
        &["generate", "tests/bad_urdf/too_many_joints.urdf"],
    );
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with(
            "tests/bad_urdf/too_many_joints.urdf:4:1: robot \"snake200\" has 200 moving joints; the generator's limit is 24"
        ),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
}
