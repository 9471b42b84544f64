//! Issue 5, point 2: no input makes the generator panic. Seeded property tests feed
//! [`tvdyn_codegen::generate`] (parse → check → chain → dynamics → emit) with
//!
//! * mutations of the robots in `robots/`: byte flips, deletions, truncation, attribute values replaced by
//!   NaN, ∞, −1, huge, tiny or garbage values, elements duplicated, removed or inserted;
//! * URDFs written from scratch: random trees of random joint kinds, numbers and annotations.
//!
//! Every input either generates code, with no NaN or infinite constant in it (but in the centre of mass of
//! links without mass, which have none: `Model::center_of_mass` is NaN there by its definition), or is
//! refused with diagnostics that each read `file:line:col: message` with a position inside the file; and a
//! share of each campaign's inputs generates code, so that those checks run.
//!
//! The case count is seeded and small enough for the test suite; `TVDYN_FUZZ_CASES=N` runs a larger
//! campaign (the seed stays fixed; `TVDYN_FUZZ_SEED=K` changes it). Inputs that once failed are kept in
//! `tests/fuzz_regressions/` and replayed by `regressions_neither_panic_nor_mislead`.

use std::panic::{catch_unwind, AssertUnwindSafe};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};
use tvdyn_codegen::Options;

const FILE: &str = "fuzz.urdf";

const ROBOTS: [&str; 3] = [
    include_str!("../../robots/nsk_two_link.urdf"),
    include_str!("../../robots/pouring_arm.urdf"),
    include_str!("../../robots/lift_leaker.urdf"),
];

/// Attribute values a mutation puts in place of another.
const VALUES: &[&str] = &[
    "NaN",
    "nan",
    "-NaN",
    "inf",
    "-inf",
    "infinity",
    "-1",
    "0",
    "-0",
    "1e308",
    "-1e308",
    "1e400",
    "1e-320",
    "1e160",
    "1e200 0 0",
    "1e-200 0 0",
    "1e160 1e160 1e160",
    "garbage",
    "",
    " ",
    "1 2",
    "1 2 3",
    "1 2 3 4",
    "0 0 0",
    "NaN 0 0",
    "0 inf 0",
    "true",
    "false",
    "yes",
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
    "base",
    "link1",
    "link2",
    "vessel",
    "0x10",
    "1_000",
    "+5",
    "3.14159 3.14159 3.14159",
    "1e-12",
    "é",
    "&amp;",
];

/// Fragments a mutation inserts.
const SNIPPETS: &[&str] = &[
    r#"<time_varying mass="true" inertia="true"/>"#,
    r#"<time_varying link="link1" mass="true"/>"#,
    r#"<time_varying link="base" inertia="true"/>"#,
    r#"<mimic joint="shoulder"/>"#,
    r#"<link name="base"/>"#,
    r#"<link name="extra"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#,
    r#"<joint name="extra_j" type="revolute"><parent link="base"/><child link="extra"/><axis xyz="0 0 1"/></joint>"#,
    r#"<joint name="loop" type="revolute"><parent link="vessel"/><child link="base"/></joint>"#,
    r#"<joint name="f" type="floating"><parent link="base"/><child link="link1"/></joint>"#,
    r#"<inertial><mass value="2"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>"#,
    r#"<origin xyz="1e300 0 0" rpy="0 0 0"/>"#,
    r#"<axis xyz="0 0 0"/>"#,
    r#"<mass value="3"/>"#,
    r#"<robot name="inner"/>"#,
    "<!DOCTYPE robot>",
    "<!-- comment -->",
    "<![CDATA[ <link name=\"x\"/> ]]>",
    "<?pi data?>",
    "]]>",
    "</link>",
    "</robot>",
    "<",
    "&",
    "\"",
    "\u{0}",
    "\u{feff}",
];

#[derive(Clone, Debug)]
enum Mutation {
    /// Replace the byte at `at` (modulo the length) by `byte`.
    FlipByte { at: usize, byte: u8 },
    /// Delete `len` bytes from `at`.
    Delete { at: usize, len: usize },
    /// Cut the file at `at`.
    Truncate { at: usize },
    /// Replace the value of attribute number `which` by `VALUES[value]`.
    ReplaceValue { which: usize, value: usize },
    /// Duplicate element number `which` (after itself).
    DuplicateElement { which: usize },
    /// Remove element number `which`.
    RemoveElement { which: usize },
    /// Insert `SNIPPETS[snippet]` at `at`.
    Insert { at: usize, snippet: usize },
    /// Replace each number of the value of attribute number `which` by one of `numbers`, keeping the count
    /// (a plausible but different robot, so that more inputs reach the derivation and the emitter).
    Perturb { which: usize, numbers: [f64; 3] },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let n = usize::MAX / 2;
    prop_oneof![
        1 => (0..n, any::<u8>()).prop_map(|(at, byte)| Mutation::FlipByte { at, byte }),
        1 => (0..n, 1..80usize).prop_map(|(at, len)| Mutation::Delete { at, len }),
        1 => (0..n).prop_map(|at| Mutation::Truncate { at }),
        4 => (0..n, 0..VALUES.len()).prop_map(|(which, value)| Mutation::ReplaceValue { which, value }),
        2 => (0..n).prop_map(|which| Mutation::DuplicateElement { which }),
        2 => (0..n).prop_map(|which| Mutation::RemoveElement { which }),
        2 => (0..n, 0..SNIPPETS.len()).prop_map(|(at, snippet)| Mutation::Insert { at, snippet }),
        4 => (0..n, prop::array::uniform3(-3.0..3.0f64)).prop_map(|(which, numbers)| Mutation::Perturb { which, numbers }),
    ]
}

/// Byte ranges of the attribute values of `text` (a scan that also works on malformed text).
fn attribute_values(text: &str) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    while i + 1 < b.len() {
        if b[i] == b'=' && (b[i + 1] == b'"' || b[i + 1] == b'\'') {
            let q = b[i + 1];
            if let Some(len) = b[i + 2..].iter().position(|&c| c == q) {
                out.push(i + 2..i + 2 + len);
                i += 2 + len;
            }
        }
        i += 1;
    }
    out
}

/// Byte ranges of the elements below the root, if `text` parses.
fn elements(text: &str) -> Vec<std::ops::Range<usize>> {
    match roxmltree::Document::parse(text) {
        Ok(doc) => doc
            .root_element()
            .descendants()
            .skip(1)
            .filter(|n| n.is_element())
            .map(|n| n.range())
            .collect(),
        Err(_) => Vec::new(),
    }
}

fn floor_boundary(text: &str, mut at: usize) -> usize {
    at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}

fn apply(text: &str, m: &Mutation) -> String {
    let len = text.len().max(1);
    match *m {
        Mutation::FlipByte { at, byte } => {
            let mut bytes = text.as_bytes().to_vec();
            if !bytes.is_empty() {
                bytes[at % len] = byte;
            }
            String::from_utf8_lossy(&bytes).into_owned()
        }
        Mutation::Delete { at, len: n } => {
            let a = floor_boundary(text, at % len);
            let b = floor_boundary(text, a + n);
            format!("{}{}", &text[..a], &text[b..])
        }
        Mutation::Truncate { at } => text[..floor_boundary(text, at % len)].to_string(),
        Mutation::ReplaceValue { which, value } => {
            let values = attribute_values(text);
            match values.get(which % values.len().max(1)) {
                Some(r) => format!("{}{}{}", &text[..r.start], VALUES[value], &text[r.end..]),
                None => text.to_string(),
            }
        }
        Mutation::DuplicateElement { which } => {
            let els = elements(text);
            match els.get(which % els.len().max(1)) {
                Some(r) => format!("{}{}{}", &text[..r.end], &text[r.clone()], &text[r.end..]),
                None => text.to_string(),
            }
        }
        Mutation::RemoveElement { which } => {
            let els = elements(text);
            match els.get(which % els.len().max(1)) {
                Some(r) => format!("{}{}", &text[..r.start], &text[r.end..]),
                None => text.to_string(),
            }
        }
        Mutation::Perturb { which, numbers } => {
            let values = attribute_values(text);
            match values.get(which % values.len().max(1)) {
                Some(r)
                    if text[r.clone()]
                        .split_whitespace()
                        .all(|w| w.parse::<f64>().is_ok()) =>
                {
                    let count = text[r.clone()].split_whitespace().count();
                    let new: Vec<String> = numbers
                        .iter()
                        .cycle()
                        .take(count)
                        .map(|x| x.to_string())
                        .collect();
                    format!("{}{}{}", &text[..r.start], new.join(" "), &text[r.end..])
                }
                _ => text.to_string(),
            }
        }
        Mutation::Insert { at, snippet } => {
            let a = floor_boundary(text, at % len);
            format!("{}{}{}", &text[..a], SNIPPETS[snippet], &text[a..])
        }
    }
}

/// A link written from scratch: its inertial numbers, if any, and its annotation's (mass, inertia) flags.
type ScratchLink = (Option<[Num; 11]>, Option<(u8, u8)>);

/// A URDF written from scratch: `links` links and joints between random (mostly earlier) links.
#[derive(Clone, Debug)]
struct Scratch {
    links: Vec<ScratchLink>,
    joints: Vec<(usize, usize, u8, [Num; 9])>,
}

/// A number: mostly ordinary, sometimes special.
#[derive(Clone, Copy, Debug)]
enum Num {
    Plain(f64),
    Special(usize),
}

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Num::Plain(x) => write!(f, "{x}"),
            Num::Special(k) => {
                f.write_str(["NaN", "inf", "-1", "0", "1e308", "1e-320", "1e160"][*k])
            }
        }
    }
}

fn num() -> impl Strategy<Value = Num> {
    prop_oneof![
        80 => (-2.0..2.0f64).prop_map(Num::Plain),
        20 => prop::sample::select(vec![0.0, 1.0, -1.0, 0.5]).prop_map(Num::Plain),
        1 => (0..7usize).prop_map(Num::Special),
    ]
}

fn scratch() -> impl Strategy<Value = Scratch> {
    let link = || {
        (
            prop::option::weighted(0.85, prop::array::uniform11(num())),
            prop::option::weighted(0.3, (0..8u8, 0..8u8)),
        )
    };
    (1..6usize)
        .prop_flat_map(move |n| {
            (
                prop::collection::vec(link(), n),
                prop::collection::vec(
                    (0..n + 1, 0..n + 1, 0..16u8, prop::array::uniform9(num())),
                    n.saturating_sub(1)..n + 1,
                ),
            )
        })
        .prop_map(|(links, joints)| Scratch { links, joints })
}

impl Scratch {
    fn text(&self) -> String {
        let mut s = String::from("<robot name=\"scratch\">\n");
        for (k, (inertial, annotation)) in self.links.iter().enumerate() {
            s += &format!("<link name=\"l{k}\">");
            if let Some(v) = inertial {
                // A physical inertia most of the time: diagonal in [1, 1.2], off-diagonal ≤ 0.02.
                let d = |x: Num| match x {
                    Num::Plain(x) => Num::Plain(1.0 + x.abs() / 10.0),
                    other => other,
                };
                let o = |x: Num| match x {
                    Num::Plain(x) => Num::Plain(x / 100.0),
                    other => other,
                };
                let m = match v[6] {
                    Num::Plain(x) => Num::Plain(x.abs()),
                    other => other,
                };
                s += &format!(
                    "<inertial><origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/><mass value=\"{m}\"/>\
                     <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"0\" iyy=\"{}\" iyz=\"0\" izz=\"{}\"/></inertial>",
                    v[0],
                    v[1],
                    v[2],
                    v[3],
                    v[4],
                    v[5],
                    d(v[7]),
                    o(v[8]),
                    d(v[9]),
                    d(v[10])
                );
            }
            // The root is annotated rarely (it is refused).
            if let (Some((m, i)), true) = (annotation, k > 0 || m_is_rare(annotation)) {
                let flag = |x: u8| {
                    [
                        "true", "false", "true", "false", "true", "true", "false", "maybe",
                    ][x as usize % 8]
                };
                s += &format!(
                    "<time_varying mass=\"{}\" inertia=\"{}\"/>",
                    flag(*m),
                    flag(*i)
                );
            }
            s += "</link>\n";
        }
        for (k, (parent, child, kind, v)) in self.joints.iter().enumerate() {
            let kind = [
                "revolute",
                "revolute",
                "continuous",
                "prismatic",
                "fixed",
                "revolute",
                "prismatic",
                "revolute",
                "fixed",
                "continuous",
                "revolute",
                "prismatic",
                "revolute",
                "floating",
                "planar",
                "screw",
            ][*kind as usize];
            // Mostly a chain: joint k from link k to link k + 1; otherwise the random links.
            let n = self.links.len();
            let (p, c) = if (parent + child) % 4 != 0 && k + 1 < n {
                (k, k + 1)
            } else {
                (*parent, *child)
            };
            s += &format!(
                "<joint name=\"j{k}\" type=\"{kind}\"><parent link=\"l{p}\"/><child link=\"l{c}\"/>\
                 <origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/><axis xyz=\"{} {} {}\"/></joint>\n",
                v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]
            );
        }
        s + "</robot>\n"
    }
}

fn m_is_rare(annotation: &Option<(u8, u8)>) -> bool {
    matches!(annotation, Some((0, 0)))
}

/// How the emitter prints a non-finite constant (`f64::NAN`, `f64::INFINITY`, `f64::NEG_INFINITY`:
/// `tvdyn_codegen::emit::rust::literal`), and how `{:?}` would (`NaN`, `inf`).
const NON_FINITE: [&str; 5] = ["NAN", "INFINITY", "NEG_INFINITY", "NaN", "inf"];

/// The tokens without the body of `fn center_of_mass`, and that body.
fn center_of_mass_apart(
    tokens: proc_macro2::TokenStream,
) -> (proc_macro2::TokenStream, Option<proc_macro2::TokenStream>) {
    use proc_macro2::{Delimiter, Group, TokenTree};
    let (mut kept, mut body, mut after_fn, mut in_signature) = (Vec::new(), None, false, false);
    for t in tokens {
        match t {
            TokenTree::Ident(ref i) if after_fn && i == "center_of_mass" => in_signature = true,
            TokenTree::Group(ref g) if in_signature && g.delimiter() == Delimiter::Brace => {
                body = Some(g.stream());
                in_signature = false;
                continue;
            }
            TokenTree::Group(g) if !in_signature => {
                let (inner, found) = center_of_mass_apart(g.stream());
                body = body.or(found);
                kept.push(TokenTree::Group(Group::new(g.delimiter(), inner)));
                after_fn = false;
                continue;
            }
            _ => {}
        }
        after_fn = matches!(&t, TokenTree::Ident(i) if i == "fn");
        kept.push(t);
    }
    (kept.into_iter().collect(), body)
}

/// The tokens without the constants `JOINT_LIMITS` (`... JOINT_LIMITS: ... = [...];`), and those
/// constants' values: a joint without a limit has an infinite one there, and nowhere else in the code.
fn joint_limits_apart(
    tokens: proc_macro2::TokenStream,
) -> (proc_macro2::TokenStream, Vec<proc_macro2::TokenTree>) {
    use proc_macro2::{Group, TokenTree};
    let (mut kept, mut limits, mut inside) = (Vec::new(), Vec::new(), false);
    for t in tokens {
        match t {
            TokenTree::Ident(ref i) if i == "JOINT_LIMITS" && !inside => inside = true,
            TokenTree::Punct(ref p) if inside && p.as_char() == ';' => inside = false,
            _ if inside => limits.push(t),
            TokenTree::Group(g) => {
                let (inner, found) = joint_limits_apart(g.stream());
                limits.extend(found);
                kept.push(TokenTree::Group(Group::new(g.delimiter(), inner)));
            }
            _ => kept.push(t),
        }
    }
    (kept.into_iter().collect(), limits)
}

/// Whether the robot's moving links have no mass at its nominal values.
fn has_no_mass(text: &str) -> bool {
    tvdyn_codegen::load(FILE, text, &Options::default()).is_ok_and(|m| {
        let nominal: Vec<f64> = m.phi1.iter().map(|p| p.value).collect();
        m.total_mass(&nominal) == 0.0
    })
}

/// Whether the token stream has an identifier of [`NON_FINITE`] anywhere.
fn has_non_finite_literal(tokens: proc_macro2::TokenStream) -> bool {
    has_ident(tokens, &NON_FINITE)
}

/// Whether the token stream has one of the identifiers `names` anywhere (literals and comments aside).
fn has_ident(tokens: proc_macro2::TokenStream, names: &[&str]) -> bool {
    tokens.into_iter().any(|t| match t {
        proc_macro2::TokenTree::Ident(i) => names.iter().any(|n| i == n),
        proc_macro2::TokenTree::Group(g) => has_ident(g.stream(), names),
        _ => false,
    })
}

thread_local! {
    /// Inputs run, and those that generated code, by the campaign on this thread (proptest runs the cases
    /// on the calling thread; each test is one campaign).
    static COUNTS: std::cell::Cell<(usize, usize)> = const { std::cell::Cell::new((0, 0)) };
}

/// The property: no panic; code without non-finite constants, or positioned diagnostics.
fn property(text: &str) -> Result<(), String> {
    IN_PROPERTY.with(|q| q.set(true));
    let result = catch_unwind(AssertUnwindSafe(|| {
        tvdyn_codegen::generate(FILE, text, "Fuzzed", &Options::default())
    }));
    IN_PROPERTY.with(|q| q.set(false));
    let result = result.map_err(|panic| {
        let what = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        format!("panicked: {what}")
    })?;
    let generated = usize::from(result.is_ok());
    COUNTS.with(|c| c.set((c.get().0 + 1, c.get().1 + generated)));
    match result {
        Ok(code) => {
            if !code.starts_with("// @generated by tvdyn-codegen") {
                return Err("generated code without its header".into());
            }
            let tokens: proc_macro2::TokenStream = code
                .parse()
                .map_err(|e| format!("generated code does not lex: {e}"))?;
            let (tokens, limits) = joint_limits_apart(tokens);
            if has_ident(limits.into_iter().collect(), &["NAN", "NaN"]) {
                return Err("a joint's limit is NaN".into());
            }
            let (outside, center) = center_of_mass_apart(tokens);
            if has_non_finite_literal(outside) {
                return Err("generated code has a NaN or infinite constant".into());
            }
            // The one place a NaN is the answer: the centre of mass of links with no mass, which have
            // none (`Model::center_of_mass`'s doc; `tvdyn eval` prints null).
            if center.is_some_and(has_non_finite_literal) && !has_no_mass(text) {
                return Err("the centre of mass has a NaN or infinite constant with mass".into());
            }
            Ok(())
        }
        Err(e) => {
            if std::env::var_os("TVDYN_FUZZ_VERBOSE").is_some() {
                eprintln!(
                    "refused: {}",
                    e.0.first().map_or("", |d| d.message.as_str())
                );
            }
            if e.0.is_empty() {
                return Err("an error without diagnostics".into());
            }
            let lines = text.matches('\n').count() as u32 + 1;
            for d in &e.0 {
                let shown = d.to_string();
                let prefix = format!("{FILE}:{}:{}: ", d.pos.line, d.pos.col);
                if d.file != FILE
                    || d.pos.line < 1
                    || d.pos.col < 1
                    || d.pos.line > lines
                    || !shown.starts_with(&prefix)
                    || d.message.trim().is_empty()
                    || d.message.contains('\n')
                {
                    return Err(format!("badly positioned diagnostic: {shown:?}"));
                }
                if d.message.contains("internal error") {
                    return Err(format!("internal error: {shown}"));
                }
            }
            Ok(())
        }
    }
}

thread_local! {
    /// Whether this thread is inside [`property`], which reports a panic itself, with its input.
    static IN_PROPERTY: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Installs (once, for every thread) a panic hook that is silent inside [`property`].
fn quiet_panics_in_properties() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !IN_PROPERTY.with(|q| q.get()) {
                default(info);
            }
        }));
    });
}

fn runner(default_cases: u32, salt: u8) -> TestRunner {
    let cases = std::env::var("TVDYN_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default_cases);
    let seed: u8 = std::env::var("TVDYN_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..Config::default()
    };
    let mut key = [0x5Au8; 32];
    key[0] = salt;
    key[1] = seed;
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &key))
}

/// Runs a campaign: every input must hold [`property`], and at least `min_generated` of them must generate
/// code, so that the checks on the code (its header, that it lexes, no non-finite constant) run on a share
/// of the inputs and not on none (a campaign whose every input is refused would pass them vacuously).
fn run<S: Strategy>(
    mut runner: TestRunner,
    strategy: S,
    min_generated: f64,
    text: impl Fn(&S::Value) -> String,
) where
    S::Value: std::fmt::Debug,
{
    quiet_panics_in_properties();
    COUNTS.with(|c| c.set((0, 0)));
    let result = runner.run(&strategy, |value| {
        let t = text(&value);
        property(&t).map_err(|e| TestCaseError::fail(format!("{e}\n--- input ---\n{t}\n---")))
    });
    let (ran, generated) = COUNTS.with(|c| c.get());
    eprintln!("fuzz: {ran} inputs, {generated} generated code, no panic");
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(
        generated as f64 >= min_generated * ran as f64,
        "only {generated} of {ran} inputs generated code: the campaign checks too little generated code"
    );
}

#[test]
fn mutated_robots_neither_panic_nor_mislead() {
    let strategy = (0..ROBOTS.len(), prop::collection::vec(mutation(), 1..5));
    run(runner(500, 1), strategy, 0.08, |(robot, mutations)| {
        mutations
            .iter()
            .fold(ROBOTS[*robot].to_string(), |t, m| apply(&t, m))
    });
}

#[test]
fn urdfs_from_scratch_neither_panic_nor_mislead() {
    run(runner(500, 2), scratch(), 0.04, Scratch::text);
}

#[test]
fn regressions_neither_panic_nor_mislead() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    files.sort();
    assert!(
        !files.is_empty(),
        "no regression inputs in {}",
        dir.display()
    );
    for f in files {
        let bytes = std::fs::read(&f).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        if let Err(e) = property(&text) {
            panic!("{}: {e}", f.display());
        }
        // Each file says whether it is a robot (its comment says it must generate code) or bad input.
        let generated = tvdyn_codegen::generate(FILE, &text, "R", &Options::default());
        let must_generate = text.contains("must generate code");
        assert_eq!(
            generated.is_ok(),
            must_generate,
            "{}: {:?}",
            f.display(),
            generated.err()
        );
    }
}

/// The mutations do what they say (else the campaign would test less than it claims).
#[test]
fn mutations_change_the_text() {
    let base = ROBOTS[0];
    let values = attribute_values(base);
    assert!(values.len() > 30, "{}", values.len());
    let replaced = apply(base, &Mutation::ReplaceValue { which: 3, value: 0 });
    assert!(replaced.contains("=\"NaN\""), "{replaced}");
    let els = elements(base).len();
    assert!(els > 20, "{els}");
    let removed = apply(base, &Mutation::RemoveElement { which: 5 });
    assert!(elements(&removed).len() < els);
    let duplicated = apply(base, &Mutation::DuplicateElement { which: 5 });
    assert!(elements(&duplicated).len() > els);
    assert!(tvdyn_codegen::generate(FILE, base, "R", &Options::default()).is_ok());
}

/// Characters of hostile names: what could end a comment or a string, break a line, or look like code.
const NAME_CHARS: &[char] = &[
    'a', 'Z', '0', '_', '-', ' ', '.', '/', '\\', '"', '\'', '*', '{', '}', '(', ')', ';', '#',
    '!', '\n', '\r', '\t', '\u{2028}', '\u{2029}', '\u{85}', 'é', '中', '\u{feff}', '&', '<', '>',
    '=',
];

/// A name from `NAME_CHARS`, or code to inject.
fn hostile_name() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => prop::collection::vec(prop::sample::select(NAME_CHARS), 1..24)
            .prop_map(|cs| cs.into_iter().collect::<String>()),
        1 => prop::sample::select(vec![
            "self".to_string(),
            "Self".to_string(),
            "fn".to_string(),
            "\nfn injected() {}\n".to_string(),
            "*/ fn injected() {} /*".to_string(),
            "\"; fn injected() {} //".to_string(),
            "x\r\nuse std::process::exit;".to_string(),
        ]),
    ]
}

/// `s` escaped for an XML attribute value (every character XML allows there).
fn xml_escaped(s: &str) -> String {
    s.chars()
        .map(|c| match c {
            '&' => "&amp;".to_string(),
            '<' => "&lt;".to_string(),
            '>' => "&gt;".to_string(),
            '"' => "&quot;".to_string(),
            '\n' | '\r' | '\t' => format!("&#{};", c as u32),
            c => c.to_string(),
        })
        .collect()
}

/// A two-joint arm with an annotated payload whose robot, link and joint names are `names`
/// (robot, base, upper, fore, tool, shoulder, elbow, mount).
fn named_robot(names: &[String]) -> String {
    let n: Vec<String> = names.iter().map(|s| xml_escaped(s)).collect();
    let inertial = r#"<inertial><origin xyz="0.1 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>"#;
    format!(
        r#"<robot name="{}">
<link name="{}"/>
<link name="{}">{inertial}</link>
<link name="{}">{inertial}</link>
<link name="{}">{inertial}<time_varying mass="true" inertia="true"/></link>
<joint name="{}" type="revolute"><parent link="{1}"/><child link="{2}"/><axis xyz="0 0 1"/></joint>
<joint name="{}" type="revolute"><parent link="{2}"/><child link="{3}"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/></joint>
<joint name="{}" type="fixed"><parent link="{3}"/><child link="{4}"/><origin xyz="0.2 0 0"/></joint>
</robot>
"#,
        n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7]
    )
}

/// Names reach the generated code escaped or as validated identifiers: whatever the names, the output
/// parses as Rust, none of its lines is a line of a name, and nothing injected appears; the same property
/// as the other campaigns holds too. (`tests/hostile_names.rs` of the tests crate compiles a sample.)
#[test]
fn hostile_names_never_reach_the_code_raw() {
    quiet_panics_in_properties();
    let mut runner = runner(200, 3);
    let strategy = prop::collection::vec(hostile_name(), 8);
    let result = runner.run(&strategy, |names| {
        let text = named_robot(&names);
        property(&text).map_err(TestCaseError::fail)?;
        let Ok(code) = tvdyn_codegen::generate(FILE, &text, "Named", &Options::default()) else {
            return Ok(()); // refused (duplicate names, a name XML does not allow): positioned, as checked
        };
        syn::parse_file(&code)
            .map_err(|e| TestCaseError::fail(format!("does not parse: {e}\n{code}")))?;
        // Injected code would show as identifiers (in names it only reaches string literals and comments).
        let tokens: proc_macro2::TokenStream = code
            .parse()
            .map_err(|e| TestCaseError::fail(format!("{e}")))?;
        if has_ident(tokens, &["injected", "exit"]) {
            return Err(TestCaseError::fail(format!(
                "injected code in the output:\n{code}"
            )));
        }
        for name in &names {
            for line in name.lines().map(str::trim).filter(|l| l.len() >= 3) {
                if code.lines().any(|l| l.trim() == line) {
                    return Err(TestCaseError::fail(format!(
                        "the name line {line:?} is a line of the output"
                    )));
                }
            }
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// The check for non-finite constants fires on what the emitter would print for one (else the campaigns'
/// "no NaN or infinite constant" would hold vacuously), and not on the finite ones.
#[test]
fn the_non_finite_check_sees_what_the_emitter_prints() {
    let code = |x: f64| -> proc_macro2::TokenStream {
        let literal = tvdyn_codegen::emit::rust::literal(x);
        format!("fn f() -> f64 {{ 2.0 * {literal} }}")
            .parse()
            .unwrap()
    };
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(has_non_finite_literal(code(x)), "{x}");
    }
    for x in [0.0, -1.5, 1e300, f64::MIN_POSITIVE] {
        assert!(!has_non_finite_literal(code(x)), "{x}");
    }
    // Links without mass have no centre: NaN there and nowhere else; with mass, nowhere.
    let massless = "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>\
        <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint></robot>";
    let apart = |text: &str| {
        let code = tvdyn_codegen::generate(FILE, text, "R", &Options::default()).unwrap();
        center_of_mass_apart(code.parse().unwrap())
    };
    let (outside, center) = apart(massless);
    // its continuous joint has no limit: ∞ in JOINT_LIMITS, which the property sets apart
    assert!(has_non_finite_literal(outside.clone()));
    let (outside, limits) = joint_limits_apart(outside);
    assert!(has_no_mass(massless) && !has_non_finite_literal(outside));
    assert!(has_ident(limits.into_iter().collect(), &["INFINITY"]));
    assert!(center.is_some_and(has_non_finite_literal));
    assert_eq!(property(massless), Ok(()));
    let (_, center) = apart(ROBOTS[0]);
    assert!(!has_no_mass(ROBOTS[0]) && !center.is_some_and(has_non_finite_literal));
}
