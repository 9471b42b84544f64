//! `tvdyn eval` is as strict about a state as the generator is about the URDF: every class of bad value is
//! refused with `file: states[i].<path>: what is wrong` (messages pinned here), status 1 and nothing on
//! stdout; a byte-order mark is accepted and invalid UTF-8 is located.

mod common;
use common::{tvdyn, workspace};

/// The states file `body` written under a fresh name, relative to the workspace.
fn states_file(name: &str, body: &[u8]) -> String {
    let dir = workspace().join("target/tvdyn-strict-eval");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(name), body).unwrap();
    format!("target/tvdyn-strict-eval/{name}")
}

fn refused(name: &str, body: &str, want: &str) {
    let path = states_file(name, body.as_bytes());
    let out = tvdyn(&["eval", "robots/nsk_two_link.urdf", &path]);
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(1), "{name}: {err}");
    assert!(out.stdout.is_empty(), "{name}: printed something");
    assert_eq!(err.trim_end(), format!("{path}: {want}"), "{name}");
}

const Q: &str = r#""q": [0.1, 0.2], "qd": [0.3, 0.4]"#;

#[test]
fn non_physical_payloads_are_refused_by_field() {
    let cases = [
        (
            "negative_mass",
            r#""vessel": {"mass": -1.0}"#,
            "states[0].links.vessel.mass: -1 is negative; expected a mass ≥ 0",
        ),
        (
            "huge_mass",
            r#""vessel": {"mass": 1e9}"#,
            "states[0].links.vessel.mass: 1e9 is beyond 1e6 in magnitude; expected a value of a robot's size in SI units",
        ),
        (
            "not_psd",
            r#""vessel": {"inertia": [0.01, 0.02, 0, 0.01, 0, 0.001]}"#,
            "states[0].links.vessel.inertia: [0.01, 0.02, 0.0, 0.01, 0.0, 0.001] is not positive semi-definite: principal moments -1.000000e-2, 1.000000e-3, 3.000000e-2",
        ),
        (
            "triangle",
            r#""vessel": {"inertia": [0.01, 0, 0, 0.01, 0, 0.03]}"#,
            "states[0].links.vessel.inertia: [0.01, 0.0, 0.0, 0.01, 0.0, 0.03] violates the triangle inequality: principal moments 1.000000e-2 + 1.000000e-2 < 3.000000e-2",
        ),
        (
            "huge_inertia",
            r#""vessel": {"inertia": [1e7, 0, 0, 1e7, 0, 1e7]}"#,
            "states[0].links.vessel.inertia: [0] 1e7 is beyond 1e6 in magnitude; expected a value of a robot's size in SI units",
        ),
        (
            "massless_with_inertia",
            r#""vessel": {"mass": 0.0, "inertia": [0.01, 0, 0, 0.01, 0, 0.01]}"#,
            "states[0].links.vessel: zero mass but a non-zero inertia; a massless body has no inertia",
        ),
        (
            // The vessel's inertia is time-varying: a zero mass alone would keep the URDF's.
            "massless_with_nominal_inertia",
            r#""vessel": {"mass": 0.0}"#,
            "states[0].links.vessel: zero mass but the URDF's inertia [0.026, 0.0, 0.0, 0.026, 0.0, 0.0023], time-varying and not given; a massless body has no inertia: give \"inertia\" too",
        ),
        (
            // A map would keep the second and never check the first.
            "link_twice",
            r#""vessel": {"mass": -1.0}, "vessel": {"mass": 2.0}"#,
            "states[0]: link \"vessel\" is given twice in `links`; give each link once at line 1 column 108",
        ),
        (
            "huge_rate",
            r#""vessel": {"mass_rate": -3e6}"#,
            "states[0].links.vessel.mass_rate: -3e6 is beyond 1e6 in magnitude; expected a value of a robot's size in SI units",
        ),
        (
            "unknown_link",
            r#""tank": {"mass": 1.0}"#,
            "states[0].links.tank: robots/nsk_two_link.urdf has no link \"tank\"",
        ),
        (
            "link_slip",
            r#""vesel": {"mass": 1.0}"#,
            "states[0].links.vesel: robots/nsk_two_link.urdf has no link \"vesel\"; did you mean \"vessel\"?",
        ),
        (
            "not_annotated",
            r#""link2": {"mass": 1.0}"#,
            "states[0].links.link2: link \"link2\" is not annotated <time_varying> in robots/nsk_two_link.urdf",
        ),
    ];
    for (name, links, want) in cases {
        let body = format!(r#"{{"states": [{{{Q}, "links": {{{links}}}}}]}}"#);
        refused(&format!("{name}.json"), &body, want);
    }
}

#[test]
fn joint_states_beyond_a_robot_are_refused() {
    refused(
        "huge_qd.json",
        r#"{"states": [{"q": [0, 0], "qd": [0, 0]}, {"q": [0.1, 0.2], "qd": [0.3, 4e6]}]}"#,
        "states[1].qd[1]: 4e6 is beyond 1e6 in magnitude; expected a value of a robot's size in SI units",
    );
    refused(
        "short_a.json",
        r#"{"states": [{"q": [0.1, 0.2], "qd": [0.3, 0.4], "a": [1, 2, 3]}]}"#,
        "states[0].a: 3 values, expected 2 (one per joint: shoulder, elbow)",
    );
}

#[test]
fn a_byte_order_mark_is_accepted_and_invalid_utf8_located() {
    let mut body = b"\xEF\xBB\xBF".to_vec();
    body.extend_from_slice(br#"{"states": [{"q": [0.1, 0.2], "qd": [0.3, 0.4]}]}"#);
    let path = states_file("bom.json", &body);
    let out = tvdyn(&["eval", "robots/nsk_two_link.urdf", &path]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["results"].as_array().unwrap().len(), 1);

    let prefix = br#"{"states": [{"q": [0.1, 0.2], "qd": [0.3, 0.4], "links": {"ves"#;
    let mut body = prefix.to_vec();
    body.push(0xFF);
    body.extend_from_slice(br#"sel": {}}}]}"#);
    let path = states_file("latin1.json", &body);
    let out = tvdyn(&["eval", "robots/nsk_two_link.urdf", &path]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        String::from_utf8(out.stderr).unwrap().trim_end(),
        format!(
            "{path}: not valid UTF-8: byte 0xFF at offset {}; save the file as UTF-8",
            prefix.len()
        )
    );
}

/// An annotated URDF read back through `eval` never prints a non-finite number: what could overflow is
/// refused on the way in.
#[test]
fn the_largest_admissible_state_prints_finite_numbers() {
    let body = r#"{"states": [{"q": [1e6, -1e6], "qd": [1e6, 1e6], "v": [1e6, -1e6], "a": [1e6, 1e6],
        "links": {"vessel": {"mass": 1e6, "inertia": [1e6, 0, 0, 1e6, 0, 1e6], "mass_rate": 1e6, "inertia_rate": [1e6, 1e6, 1e6, 1e6, 1e6, 1e6]}}}]}"#;
    let path = states_file("largest.json", body.as_bytes());
    let out = tvdyn(&["eval", "robots/nsk_two_link.urdf", &path]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(!text.contains("null"), "a non-finite number was printed");
}

/// The states are read one at a time, so the file's shape is checked as it is walked: the object's keys in
/// any order, the gravity after the states included, and what is not the schema refused with its place.
#[test]
fn the_file_is_walked_in_any_key_order_and_its_schema_kept() {
    let run = |name: &str, body: &str| {
        let path = states_file(name, body.as_bytes());
        let out = tvdyn(&["eval", "robots/nsk_two_link.urdf", &path]);
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
    };
    let first = run(
        "gravity_first.json",
        &format!(r#"{{"gravity": [0, -1.62, 0], "states": [{{{Q}}}]}}"#),
    );
    let last = run(
        "gravity_last.json",
        &format!(r#"{{"states": [{{{Q}}}], "gravity": [0, -1.62, 0]}}"#),
    );
    let earth = run("earth.json", &format!(r#"{{"states": [{{{Q}}}]}}"#));
    assert_eq!(first, last);
    assert_ne!(
        first["results"][0]["g"], earth["results"][0]["g"],
        "the gravity was used"
    );
    refused(
        "no_states.json",
        r#"{"gravity": [0, 0, -9.81]}"#,
        "missing field `states` at line 1 column 26",
    );
    refused(
        "twice.json",
        r#"{"states": [], "states": []}"#,
        "duplicate field `states` at line 1 column 23",
    );
    refused(
        "unknown_key.json",
        r#"{"state": []}"#,
        "unknown field `state`, expected `gravity` or `states` at line 1 column 8",
    );
    refused(
        "unknown_state_key.json",
        &format!(r#"{{"states": [{{{Q}}}, {{{Q}, "qdd": [0, 0]}}]}}"#),
        "states[1]: unknown field `qdd`, expected one of `q`, `qd`, `v`, `a`, `tau`, `links` at line 1 column 90",
    );
    refused(
        "wrong_type.json",
        r#"{"states": [{"q": "x", "qd": [0, 0]}]}"#,
        "states[0]: invalid type: string \"x\", expected a sequence at line 1 column 21",
    );
    refused(
        "empty.json",
        " \n",
        "the file is empty; expected an object with `states` (an array of states) and optionally `gravity`",
    );
    refused(
        "trailing.json",
        r#"{"states": []} []"#,
        "trailing characters at line 1 column 16",
    );
}

/// A value for a quantity of an annotated link that its `<time_varying>` does not make time-varying (the
/// pouring arm's tank: its mass only; the lift's spinner: its inertia only) is refused, naming the key.
#[test]
fn values_of_quantities_not_annotated_are_refused() {
    let cases = [
        (
            "robots/pouring_arm.urdf",
            r#""q": [0.1, 0.2, 0.3, 0.4], "qd": [0, 0, 0, 0]"#,
            r#""tank": {"inertia": [0.001, 0, 0, 0.001, 0, 0.0008]}"#,
            "states[0].links.tank.inertia: the inertia of link \"tank\" is not annotated time-varying in robots/pouring_arm.urdf",
        ),
        (
            "robots/pouring_arm.urdf",
            r#""q": [0.1, 0.2, 0.3, 0.4], "qd": [0, 0, 0, 0]"#,
            r#""tank": {"inertia_rate": [0, 0, 0, 0, 0, 0]}"#,
            "states[0].links.tank.inertia_rate: the inertia of link \"tank\" is not annotated time-varying in robots/pouring_arm.urdf",
        ),
        (
            "robots/lift_leaker.urdf",
            r#""q": [0.1, 0.2, 0.3], "qd": [0, 0, 0]"#,
            r#""spinner": {"mass": 0.7}"#,
            "states[0].links.spinner.mass: the mass of link \"spinner\" is not annotated time-varying in robots/lift_leaker.urdf",
        ),
        (
            "robots/lift_leaker.urdf",
            r#""q": [0.1, 0.2, 0.3], "qd": [0, 0, 0]"#,
            r#""spinner": {"mass_rate": -0.1}"#,
            "states[0].links.spinner.mass_rate: the mass of link \"spinner\" is not annotated time-varying in robots/lift_leaker.urdf",
        ),
    ];
    for (k, (urdf, q, links, want)) in cases.into_iter().enumerate() {
        let body = format!(r#"{{"states": [{{{q}, "links": {{{links}}}}}]}}"#);
        let path = states_file(&format!("not_annotated_{k}.json"), body.as_bytes());
        let out = tvdyn(&["eval", urdf, &path]);
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(out.status.code(), Some(1), "{urdf}: {err}");
        assert!(out.stdout.is_empty(), "{urdf}: printed something");
        assert_eq!(err.trim_end(), format!("{path}: {want}"));
    }
}
