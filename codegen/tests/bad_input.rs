//! Issue 5, point 1 (library half): every file of the corpus of bad or unsupported URDFs in
//! `tests/bad_urdf/` is refused by the same path the derive and the CLI take (`read_urdf`, then `load`),
//! with exactly the first line of its sidecar `.expected`, and every line of the error is
//! `file:line:col: message` naming the file as the user wrote it. `tests/bad_urdf/paths.tsv` holds the
//! path cases (no such file, an absolute path, a directory), which need no URDF.
//!
//! The CLI half is `cli/tests/bad_input.rs`, the derive half `runtime/tests/derive_compile_fail.rs`.
//! Run with `TVDYN_BLESS=1` to rewrite the `.expected` files after an intended change of message (and
//! review the diff: each message is part of the interface).

use std::path::PathBuf;

use tvdyn_codegen::{Diagnostics, Options};

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The corpus: `(path relative to the workspace, path of its .expected)`, sorted.
fn corpus() -> Vec<(String, PathBuf)> {
    let dir = workspace().join("tests/bad_urdf");
    let mut files: Vec<(String, PathBuf)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .map(|p| {
            let name = p.file_name().unwrap().to_str().unwrap().to_string();
            (
                format!("tests/bad_urdf/{name}"),
                p.with_extension("expected"),
            )
        })
        .collect();
    files.sort();
    files
}

/// The path cases: `(path as the user writes it, expected first line)`.
fn path_cases() -> Vec<(String, String)> {
    std::fs::read_to_string(workspace().join("tests/bad_urdf/paths.tsv"))
        .unwrap()
        .lines()
        .map(|l| {
            let (p, e) = l.split_once('\t').unwrap();
            (p.to_string(), e.to_string())
        })
        .collect()
}

/// What the derive and the CLI do with a path: read it relative to the crate (here the workspace), load it.
fn refuse(path: &str) -> Diagnostics {
    let (_, text) = match tvdyn_codegen::read_urdf(&workspace(), path) {
        Ok(read) => read,
        Err(e) => return e,
    };
    match tvdyn_codegen::load(path, &text, &Options::default()) {
        Ok(model) => panic!(
            "{path}: accepted ({} joints), but it is in the corpus of bad input",
            model.dof()
        ),
        Err(e) => e,
    }
}

/// Every line is `path:line:col: message` with line, col ≥ 1 and a non-empty message.
fn assert_positioned(path: &str, e: &Diagnostics) {
    assert!(!e.0.is_empty(), "{path}: an error without a diagnostic");
    for line in e.to_string().lines() {
        let rest = line
            .strip_prefix(&format!("{path}:"))
            .unwrap_or_else(|| panic!("{path}: {line:?} does not start with the file"));
        let mut parts = rest.splitn(3, ':');
        let (l, c, m) = (parts.next(), parts.next(), parts.next());
        let number = |s: Option<&str>| s.and_then(|s| s.parse::<u32>().ok()).filter(|&n| n >= 1);
        assert!(
            number(l).is_some() && number(c).is_some(),
            "{path}: {line:?} is not file:line:col:"
        );
        let m = m.unwrap_or("");
        assert!(
            m.starts_with(' ') && m.trim().len() > 10,
            "{path}: {line:?} has no message"
        );
    }
}

#[test]
fn every_corpus_file_is_refused_with_its_message() {
    let corpus = corpus();
    assert!(
        corpus.len() >= 30,
        "the corpus has {} files, expected at least 30",
        corpus.len()
    );
    let bless = std::env::var_os("TVDYN_BLESS").is_some();
    let mut wrong = Vec::new();
    for (path, expected) in &corpus {
        let e = refuse(path);
        assert_positioned(path, &e);
        let first = e.first().to_string();
        if bless {
            std::fs::write(expected, format!("{first}\n")).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(expected)
            .unwrap_or_else(|err| panic!("{}: {err}", expected.display()));
        if first != want.trim_end_matches('\n') {
            wrong.push(format!("{path}\n  got:      {first}\n  expected: {want}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn every_expected_file_has_its_urdf() {
    let dir = workspace().join("tests/bad_urdf");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "expected") {
            assert!(
                p.with_extension("urdf").is_file(),
                "{} has no .urdf",
                p.display()
            );
        }
    }
}

#[test]
fn unusable_paths_are_refused_with_their_message() {
    let cases = path_cases();
    assert_eq!(cases.len(), 3);
    for (path, want) in cases {
        let e = refuse(&path);
        assert_positioned(&path, &e);
        assert_eq!(e.first().to_string(), want);
        assert_eq!(e.0.len(), 1, "{e}");
    }
    // The absolute path names a file that exists, so it is refused for being absolute, not for missing.
    let abs = workspace().join("tests/bad_urdf/negative_mass.urdf");
    let e = refuse(abs.to_str().unwrap());
    assert!(e.to_string().contains("the URDF path is absolute"), "{e}");
}

/// Issue 5, point 3: a 200-joint chain is refused before any symbolic work, with the limit in the message.
#[test]
fn a_200_joint_chain_is_refused_with_the_limit() {
    let path = "tests/bad_urdf/too_many_joints.urdf";
    let e = refuse(path);
    assert_eq!(e.0.len(), 1, "{e}");
    let message = &e.first().message;
    assert!(message.contains("200 moving joints"), "{message}");
    assert!(
        message.contains(&format!("limit is {}", tvdyn_codegen::check::MAX_DOF)),
        "{message}"
    );
    // The same text built here, with one joint more than the limit: refused too, naming the count.
    let n = tvdyn_codegen::check::MAX_DOF + 1;
    let text = chain(n);
    let e = tvdyn_codegen::load("chain.urdf", &text, &Options::default()).unwrap_err();
    assert!(
        e.first()
            .message
            .contains(&format!("has {n} moving joints")),
        "{e}"
    );
}

/// A serial chain of `n` revolute joints.
fn chain(n: usize) -> String {
    let mut s = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for k in 1..=n {
        s += &format!(
            "<joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/>\
             <origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n\
             <link name=\"l{k}\"><inertial><mass value=\"1\"/>\
             <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n",
            k - 1
        );
    }
    s + "</robot>\n"
}
