//! Everything URDF allows for a serial arm is modelled exactly or refused by name (issue 4, must-show 2).
//! Each case is a fixture in tests/fixtures/urdf_cases, compared with an equivalent plain URDF.

use tvdyn_codegen::eval::{Evaluation, Evaluator, State};
use tvdyn_codegen::lock::{Lock, Why};
use tvdyn_codegen::SplitMix64;
use tvdyn_codegen::{Options, SymbolicModel};

fn fixture(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/tests/fixtures/urdf_cases/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

fn load(label: &str, text: &str) -> SymbolicModel {
    tvdyn_codegen::load(label, text, &Options::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn code(label: &str, text: &str) -> String {
    tvdyn_codegen::emit_code(label, &load(label, text), "Case").unwrap()
}

/// The generated code without its `JOINT_LIMITS` constants: the one place a joint's `<limit>` (and whether
/// it is continuous) shows.
fn without_limits(code: &str) -> String {
    let mut out = String::new();
    let mut rest = code;
    while let Some(at) = rest.find("const JOINT_LIMITS") {
        let end = at + rest[at..].find(";\n").unwrap() + 2;
        out.push_str(&rest[..at]);
        rest = &rest[end..];
    }
    out + rest
}

/// `text` with each of `joints` written `type="fixed"`.
fn written_fixed(text: &str, joints: &[&str]) -> String {
    joints.iter().fold(text.to_string(), |t, j| {
        let at = t.find(&format!("<joint name=\"{j}\" type=")).unwrap();
        let end = at + t[at..].find("type=\"").unwrap() + 6;
        let close = end + t[end..].find('"').unwrap();
        format!("{}fixed{}", &t[..end], &t[close..])
    })
}

/// A state with every input within ±2 and no φ1.
fn random_state(rng: &mut SplitMix64, n: usize) -> State {
    let mut v = || (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect::<Vec<f64>>();
    State {
        q: v(),
        qd: v(),
        v: v(),
        a: v(),
        tau: v(),
        phi1: vec![],
        phi2: vec![],
    }
}

/// Every term of two models at the same random states, to 1e-12 relative.
fn same_numbers(a: &SymbolicModel, b: &SymbolicModel, what: &str) {
    assert_eq!(a.dof(), b.dof());
    assert_eq!(a.phi1.len(), b.phi1.len());
    let (ea, eb) = (Evaluator::new(a), Evaluator::new(b));
    let mut rng = SplitMix64::new(42);
    let n = a.dof();
    for _ in 0..50 {
        let state = random_state(&mut rng, n);
        let x: Evaluation = ea.eval(&state).unwrap();
        let y: Evaluation = eb.eval(&state).unwrap();
        for term in ["M", "C", "g", "tau", "kinetic_energy"] {
            let (p, r) = (&x[term], &y[term]);
            let scale = r.iter().fold(1e-9f64, |s, z| s.max(z.abs()));
            for (u, w) in p.iter().zip(r) {
                assert!((u - w).abs() <= 1e-12 * scale, "{what}: {term} {u} vs {w}");
            }
        }
    }
}

#[test]
fn continuous_joint_is_one_angle_like_revolute() {
    // Pinocchio stores a continuous joint as (cos, sin); the dynamics in one angle is that of a revolute.
    assert_eq!(
        without_limits(&code("a", &fixture("continuous.urdf"))),
        without_limits(&code("a", &fixture("revolute.urdf")))
    );
}

#[test]
fn joint_limits_and_dynamics_tags_do_not_enter_the_model() {
    assert_eq!(
        without_limits(&code("a", &fixture("other_limits.urdf"))),
        without_limits(&code("a", &fixture("revolute.urdf")))
    );
}

/// What the generated model carries as each moving joint's limits (`JOINT_LIMITS`): the `<limit>` as
/// written, the URDF's defaults where it leaves a value out (a travel of 0 to 0, as urdfdom reads it), no
/// travel limit on a continuous joint, none at all without `<limit>`; a held or fixed joint has none.
#[test]
fn joint_limits_are_carried_as_the_urdf_writes_them() {
    let text = r#"<robot name="limits">
  <link name="base"/>
  <joint name="full" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-2.5" upper="1.5" effort="80" velocity="2"/></joint>
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="no_travel" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/><limit effort="30" velocity="1"/></joint>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="held" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
  <link name="c"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="spin" type="continuous"><parent link="c"/><child link="d"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="12" velocity="inf"/></joint>
  <link name="d"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="lift" type="prismatic"><parent link="d"/><child link="e"/><axis xyz="0 0 1"/><limit lower="0" upper="0.4" velocity="0.5"/></joint>
  <link name="e"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="free" type="revolute"><parent link="e"/><child link="f"/><axis xyz="0 0 1"/></joint>
  <link name="f"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="flange" type="fixed"><parent link="f"/><child link="g"/><limit lower="-9" upper="9" effort="9" velocity="9"/></joint>
  <link name="g"/>
</robot>"#;
    let options = Options::default().with_lock(vec!["held".to_string()]);
    let m = tvdyn_codegen::load("limits.urdf", text, &options).unwrap_or_else(|e| panic!("{e}"));
    let inf = f64::INFINITY;
    let limits: Vec<[f64; 4]> = m
        .joint_limits
        .iter()
        .map(|l| [l.lower, l.upper, l.velocity, l.effort])
        .collect();
    assert_eq!(m.joints, ["full", "no_travel", "spin", "lift", "free"]);
    assert_eq!(
        limits,
        [
            [-2.5, 1.5, 2.0, 80.0],
            [0.0, 0.0, 1.0, 30.0],
            [-inf, inf, inf, 12.0],
            [0.0, 0.4, 0.5, inf],
            [-inf, inf, inf, inf],
        ]
    );
}

#[test]
fn axis_is_normalised() {
    assert_eq!(
        code("a", &fixture("axis_not_unit.urdf")),
        code("a", &fixture("revolute.urdf"))
    );
}

/// R = Rz(y) Ry(p) Rx(r), written out here independently of the generator.
fn rpy(r: f64, p: f64, y: f64) -> [[f64; 3]; 3] {
    let rx = [
        [1.0, 0.0, 0.0],
        [0.0, r.cos(), -r.sin()],
        [0.0, r.sin(), r.cos()],
    ];
    let ry = [
        [p.cos(), 0.0, p.sin()],
        [0.0, 1.0, 0.0],
        [-p.sin(), 0.0, p.cos()],
    ];
    let rz = [
        [y.cos(), -y.sin(), 0.0],
        [y.sin(), y.cos(), 0.0],
        [0.0, 0.0, 1.0],
    ];
    mul(&rz, &mul(&ry, &rx))
}

fn mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut o = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            o[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    o
}

fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut o = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            o[i][j] = a[j][i];
        }
    }
    o
}

fn inertia_attrs(i: &[[f64; 3]; 3]) -> String {
    format!(
        "ixx=\"{:e}\" ixy=\"{:e}\" ixz=\"{:e}\" iyy=\"{:e}\" iyz=\"{:e}\" izz=\"{:e}\"",
        i[0][0], i[0][1], i[0][2], i[1][1], i[1][2], i[2][2]
    )
}

#[test]
fn inertial_rpy_rotates_the_tensor() {
    let text = fixture("inertial_rpy.urdf");
    let r = rpy(0.4, -0.3, 0.8);
    let diag = [[0.01, 0.0, 0.0], [0.0, 0.02, 0.0], [0.0, 0.0, 0.025]];
    let rotated = mul(&mul(&r, &diag), &transpose(&r));
    let plain = text.replace("rpy=\"0.4 -0.3 0.8\"", "rpy=\"0 0 0\"").replace(
        "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.025\"/></inertial>\n</link>",
        "X",
    );
    let plain = plain.replacen(
        "<inertial><origin xyz=\"0.1 0 0\" rpy=\"0 0 0\"/><mass value=\"2\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.025\"/>",
        &format!("<inertial><origin xyz=\"0.1 0 0\" rpy=\"0 0 0\"/><mass value=\"2\"/><inertia {}/>", inertia_attrs(&rotated)),
        1,
    );
    assert_ne!(plain, text);
    same_numbers(&load("rpy", &text), &load("plain", &plain), "inertial rpy");
}

#[test]
fn links_without_inertial_and_zero_mass_links_contribute_nothing() {
    let text = fixture("no_inertial_zero_mass.urdf");
    let model = load("z", &text);
    assert_eq!(model.dof(), 3);
    let start = text.find("  <joint name=\"tcp_joint\"").unwrap();
    let end = text.find("</robot>").unwrap();
    let without = format!("{}{}", &text[..start], &text[end..]);
    // The same dynamics; the kinematics have a frame for every link, the massless ones too.
    let dynamics = |code: String| code[..code.find("/// Frames:").unwrap()].to_string();
    assert_eq!(dynamics(code("z", &text)), dynamics(code("z", &without)));
    assert!(code("z", &text).contains("\"tcp\""));
}

#[test]
fn fixed_chains_are_lumped() {
    let text = fixture("fixed_chain.urdf");
    // The lumped equivalent, computed here: each element's mass, centre and inertia in link b's frame,
    // combined with the parallel-axis theorem into one <inertial> about the common centre.
    let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let r_flange = rpy(0.0, 0.0, 0.5);
    let r_sensor = mul(&r_flange, &rpy(0.7, 0.0, 0.0));
    let p_flange = [0.2, 0.0, 0.0];
    let add = |a: [f64; 3], b: [f64; 3]| [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
    let rot = |r: &[[f64; 3]; 3], v: [f64; 3]| {
        [0, 1, 2].map(|i| (0..3).map(|k| r[i][k] * v[k]).sum::<f64>())
    };
    let p_sensor = add(p_flange, rot(&r_flange, [0.02, 0.0, 0.0]));
    let p_tool = add(p_sensor, rot(&r_sensor, [0.05, 0.0, 0.01]));
    let d = |a, b, c| [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]];
    // (mass, centre in b, rotation of the inertia frame in b, inertia about the centre)
    let ixy = [[0.01, 0.001, 0.0], [0.001, 0.02, 0.0], [0.0, 0.0, 0.025]];
    let elements = [
        (1.5, [0.1, 0.02, 0.03], identity, ixy),
        (
            0.4,
            add(p_flange, rot(&r_flange, [0.01, 0.0, 0.0])),
            r_flange,
            d(0.001, 0.001, 0.0015),
        ),
        (
            0.3,
            add(p_sensor, rot(&r_sensor, [0.0, 0.01, 0.0])),
            mul(&r_sensor, &rpy(0.0, 0.2, 0.0)),
            d(0.0004, 0.0005, 0.0006),
        ),
        (
            0.8,
            add(p_tool, rot(&r_sensor, [0.03, 0.0, 0.0])),
            r_sensor,
            d(0.002, 0.003, 0.003),
        ),
    ];
    let mass: f64 = elements.iter().map(|e| e.0).sum();
    let com = [0, 1, 2].map(|k| elements.iter().map(|e| e.0 * e.1[k]).sum::<f64>() / mass);
    let mut total = [[0.0; 3]; 3];
    for (m, c, r, i) in elements {
        let ib = mul(&mul(&r, &i), &transpose(&r));
        let dv = [c[0] - com[0], c[1] - com[1], c[2] - com[2]];
        let dd = dv.iter().map(|x| x * x).sum::<f64>();
        for a in 0..3 {
            for b in 0..3 {
                total[a][b] += ib[a][b] + m * (if a == b { dd } else { 0.0 } - dv[a] * dv[b]);
            }
        }
    }
    let start = text.find("  <link name=\"b\">").unwrap();
    let end = text.find("</robot>").unwrap();
    let lumped = format!(
        "{}  <link name=\"b\"><inertial><origin xyz=\"{:e} {:e} {:e}\"/><mass value=\"{mass:e}\"/><inertia {}/></inertial></link>\n{}",
        &text[..start],
        com[0],
        com[1],
        com[2],
        inertia_attrs(&total),
        &text[end..]
    );
    same_numbers(
        &load("chain", &text),
        &load("lumped", &lumped),
        "fixed chain",
    );
}

#[test]
fn mimic_joints_are_refused_at_their_line() {
    let e =
        tvdyn_codegen::load("mimic.urdf", &fixture("mimic.urdf"), &Options::default()).unwrap_err();
    let e = e.to_string();
    assert!(
        e.starts_with("mimic.urdf:7:5: joint \"j2\" has <mimic>"),
        "{e}"
    );
    // The way out a gripper needs, and the joint followed.
    assert!(e.contains("(it follows joint \"j1\")"), "{e}");
    assert!(
        e.contains("`lock` the joint it follows, and its <mimic> holds it too"),
        "{e}"
    );
}

#[test]
fn moving_branches_are_refused_at_their_line() {
    let e = tvdyn_codegen::load(
        "moving_branch.urdf",
        &fixture("moving_branch.urdf"),
        &Options::default(),
    )
    .unwrap_err();
    assert!(
        e.to_string()
            .starts_with("moving_branch.urdf:8:3: moving branch at link \"a\": joint \"right\""),
        "{e}"
    );
}

/// Elements of other XML namespaces (`<sim:link>`, `<drake:joint>`, `<sim:origin>`, `<sim:mass>`,
/// `<sim:time_varying>`) are tool extensions, not URDF: ignored, the model is the plain one.
#[test]
fn elements_of_other_namespaces_are_ignored() {
    assert_eq!(
        code("a", &fixture("namespaced.urdf")),
        code("a", &fixture("revolute.urdf"))
    );
}

/// `lock` holds joints still at q = 0: the gripper, refused as written (two moving fingers on the hand,
/// one a `<mimic>`), is with both fingers locked the same robot as the file with them written fixed; with
/// the mimicking finger alone locked, the other still moves; a name that is no joint is refused.
#[test]
fn locked_joints_are_fixed_joints() {
    let text = fixture("gripper.urdf");
    let locked = |names: &[&str]| {
        let options = Options::default().with_lock(names.iter().map(|s| s.to_string()).collect());
        tvdyn_codegen::load("gripper.urdf", &text, &options)
    };
    let refused = tvdyn_codegen::load("gripper.urdf", &text, &Options::default()).unwrap_err();
    assert!(refused.to_string().contains("has <mimic>"), "{refused}");
    let both = locked(&["finger_left", "finger_right"]).unwrap();
    let fixed = text.replace(r#"type="prismatic""#, r#"type="fixed""#);
    let written = load("gripper_fixed.urdf", &fixed);
    assert_eq!(both.joints, ["shoulder", "elbow"]);
    assert_eq!(both.joints, written.joints);
    same_numbers(&both, &written, "locked fingers");
    let names = |m: &SymbolicModel| {
        m.chain
            .locked
            .iter()
            .map(|l| l.joint.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(names(&both), ["finger_left", "finger_right"]);
    let header = tvdyn_codegen::header("gripper.urdf", &both, "Case");
    assert!(
        header.contains("//   joint \"finger_right\" (line 13) held at 0"),
        "{header}"
    );
    let one = locked(&["finger_right"]).unwrap();
    assert_eq!(one.joints, ["shoulder", "elbow", "finger_left"]);
    let e = locked(&["finger_middle"]).unwrap_err().to_string();
    assert!(
        e.starts_with(
            "gripper.urdf:1:1: lock: robot \"gripper_arm\" has no joint \"finger_middle\""
        ),
        "{e}"
    );
}

/// `tip` picks a chain out of a tree: the torso with two arms and a head, refused as written (moving
/// branches, and the message says how out), is with `tip = "left_tool"` the same robot as the file with the
/// head and the right arm written fixed, and those joints are listed as off the chain; a tip inside the arm
/// holds the joints beyond it still too; `tip` and `lock` add up; a link that is not in the file is refused
/// with the one meant.
#[test]
fn a_tip_is_the_chain_to_it_with_every_other_joint_fixed() {
    let text = fixture("two_arms.urdf");
    let with = |tip: &str, lock: &[&str]| {
        let options = Options::default()
            .with_tip(Some(tip.to_string()))
            .with_lock(lock.iter().map(|s| s.to_string()).collect());
        tvdyn_codegen::load("two_arms.urdf", &text, &options)
    };
    let refused = tvdyn_codegen::load("two_arms.urdf", &text, &Options::default()).unwrap_err();
    assert!(
        refused.to_string().contains(
            "only serial chains are supported: end the chain at a link (`tip`) or hold the other branch still (`lock`)"
        ),
        "{refused}"
    );
    let fix = written_fixed;
    let left = with("left_tool", &[]).unwrap();
    let written = load(
        "left.urdf",
        &fix(&text, &["head_pan", "right_shoulder", "right_elbow"]),
    );
    assert_eq!(
        left.joints,
        ["torso", "left_shoulder", "left_elbow", "left_wrist"]
    );
    assert_eq!(left.joints, written.joints);
    same_numbers(&left, &written, "the left arm");
    let header = tvdyn_codegen::header("two_arms.urdf", &left, "Case");
    assert!(
        header.contains(
            "//   joint \"right_elbow\" (line 20) held at 0, off the chain to link \"left_tool\" (`tip`)"
        ),
        "{header}"
    );
    let short = with("left_fore", &["torso"]).unwrap();
    assert_eq!(short.joints, ["left_shoulder", "left_elbow"]);
    let written = load(
        "short.urdf",
        &fix(
            &text,
            &[
                "torso",
                "head_pan",
                "left_wrist",
                "right_shoulder",
                "right_elbow",
            ],
        ),
    );
    same_numbers(
        &short,
        &written,
        "the left arm to its forearm, the torso locked",
    );
    let locked: Vec<(&str, bool)> = short
        .chain
        .locked
        .iter()
        .map(|l| (l.joint.as_str(), matches!(l.why, Why::OffChain(_))))
        .collect();
    assert_eq!(
        locked,
        [
            ("torso", false),
            ("head_pan", true),
            ("left_wrist", true),
            ("right_shoulder", true),
            ("right_elbow", true)
        ]
    );
    let e = with("left_tol", &[]).unwrap_err().to_string();
    assert_eq!(
        e.trim_end(),
        "two_arms.urdf:1:1: tip: robot \"two_arms\" has no link \"left_tol\"; did you mean \"left_tool\"?"
    );
}

/// A `<time_varying>` link that `tip` and `lock` leave fixed to the root is refused as one written fixed
/// is, and the message names the joints held that would have moved it (the file moves it: without them
/// the user cannot see why): the right forearm's vessel with the left arm picked and the torso locked.
#[test]
fn an_annotated_link_held_still_names_the_joints_that_hold_it() {
    let text = fixture("two_arms.urdf").replace(
        r#"<mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/></inertial></link>
</robot>"#,
        r#"<mass value="1.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/></inertial><time_varying mass="true"/></link>
</robot>"#,
    );
    assert!(text.contains("<time_varying"));
    let options = Options::default()
        .with_tip(Some("left_tool".to_string()))
        .with_lock(vec!["torso".to_string()]);
    let e = tvdyn_codegen::load("two_arms.urdf", &text, &options)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e.trim_end(),
        "two_arms.urdf:21:159: link \"right_fore\" is annotated <time_varying> but is fixed to the root link once joints \"right_elbow\", \"right_shoulder\", \"torso\" are held still (lock or tip): it never moves, so its mass does not enter the dynamics"
    );
    // With the torso moving, the vessel moves with it and the chain to the left tool is generated.
    let moving = Options::default().with_tip(Some("left_tool".to_string()));
    assert!(tvdyn_codegen::load("two_arms.urdf", &text, &moving).is_ok());
}

/// A `root` starts the chain at its link: with a tip, the two-armed torso's left arm from the chest to the
/// forearm is the file with the torso (above the chest) and every joint off the path written fixed; without
/// one, the left arm below its upper link is the file with every joint above it and outside its subtree
/// fixed.
#[test]
fn a_root_starts_the_chain_with_every_joint_above_it_fixed() {
    let text = fixture("two_arms.urdf");
    let with = |root: &str, tip: Option<&str>| {
        let options = Options::default()
            .with_root(Some(root.to_string()))
            .with_tip(tip.map(str::to_string));
        tvdyn_codegen::load("two_arms.urdf", &text, &options).unwrap_or_else(|e| panic!("{e}"))
    };
    let fix = |joints: &[&str]| written_fixed(&text, joints);
    let arm = with("chest", Some("left_fore"));
    assert_eq!(arm.joints, ["left_shoulder", "left_elbow"]);
    let written = load(
        "arm.urdf",
        &fix(&[
            "torso",
            "head_pan",
            "left_wrist",
            "right_shoulder",
            "right_elbow",
        ]),
    );
    same_numbers(&arm, &written, "the left arm from the chest to its forearm");
    let why: Vec<(&str, &Why)> = arm
        .chain
        .locked
        .iter()
        .map(|l| (l.joint.as_str(), &l.why))
        .collect();
    assert_eq!(why[0], ("torso", &Why::AboveRoot("chest".into())));
    assert_eq!(why[1], ("head_pan", &Why::OffChain("left_fore".into())));
    let lower = with("left_upper", None);
    assert_eq!(lower.joints, ["left_elbow", "left_wrist"]);
    let written = load(
        "lower.urdf",
        &fix(&[
            "torso",
            "head_pan",
            "left_shoulder",
            "right_shoulder",
            "right_elbow",
        ]),
    );
    same_numbers(&lower, &written, "the left arm below its upper link");
    let outside: Vec<&str> = lower
        .chain
        .locked
        .iter()
        .filter(|l| l.why == Why::OutsideRoot("left_upper".into()))
        .map(|l| l.joint.as_str())
        .collect();
    assert_eq!(outside, ["head_pan", "right_shoulder", "right_elbow"]);
    let header = tvdyn_codegen::header("two_arms.urdf", &lower, "Case");
    assert!(
        header.contains("//   joint \"left_shoulder\" (line 10) held at 0, above the chain's root link \"left_upper\" (`root`)"),
        "{header}"
    );
}

/// `lock` at a coordinate moves the child by the joint's motion: the gripper's fingers held 2 cm open are
/// the file with the fingers fixed 2 cm out along their axes (±y), and the two-armed torso's left elbow held
/// at 0.5 rad, the arm picked by `tip`, is the file with the elbow fixed at `rpy="0 0.9 0"` for `"0 0.4 0"`
/// (its axis is y).
#[test]
fn a_joint_locked_at_a_coordinate_is_fixed_there() {
    let at = |joint: &str, at: f64| Lock {
        joint: joint.into(),
        at,
    };
    let text = fixture("gripper.urdf");
    let options =
        Options::default().with_locks(vec![at("finger_left", 0.02), at("finger_right", 0.02)]);
    let open = tvdyn_codegen::load("gripper.urdf", &text, &options).unwrap();
    let fixed = text
        .replace(r#"type="prismatic""#, r#"type="fixed""#)
        .replace(r#"xyz="0.1 0.02 0""#, r#"xyz="0.1 0.04 0""#)
        .replace(r#"xyz="0.1 -0.02 0""#, r#"xyz="0.1 -0.04 0""#);
    same_numbers(&open, &load("open.urdf", &fixed), "fingers held open");
    let header = tvdyn_codegen::header("gripper.urdf", &open, "Case");
    assert!(
        header.contains("//   joint \"finger_left\" (line 11) held at 0.02"),
        "{header}"
    );
    let text = fixture("two_arms.urdf");
    let options = Options::default()
        .with_locks(vec![at("left_elbow", 0.5)])
        .with_tip(Some("left_tool".into()));
    let turned = tvdyn_codegen::load("two_arms.urdf", &text, &options).unwrap();
    let mut fixed = text.clone();
    for (joint, kind) in [
        ("left_elbow", "revolute"),
        ("head_pan", "continuous"),
        ("right_shoulder", "revolute"),
        ("right_elbow", "revolute"),
    ] {
        let was = format!(r#"<joint name="{joint}" type="{kind}">"#);
        assert!(fixed.contains(&was), "{was}");
        fixed = fixed.replace(&was, &format!(r#"<joint name="{joint}" type="fixed">"#));
    }
    let fixed = fixed.replace(
        r#"<origin xyz="0 0.01 0.28" rpy="0 0.4 0"/>"#,
        r#"<origin xyz="0 0.01 0.28" rpy="0 0.9 0"/>"#,
    );
    let written = load("turned.urdf", &fixed);
    assert_eq!(turned.joints, ["torso", "left_shoulder", "left_wrist"]);
    same_numbers(&turned, &written, "the elbow held at 0.5 rad");
}

/// Holding the joint a `<mimic>` follows holds the follower where the coupling puts it: the gripper with its
/// driving finger alone held 2 cm open is the gripper with both held there (the follower's multiplier 1,
/// offset 0), listed as following; with multiplier 2 and offset -0.01 written in, the follower is held at
/// 0.03; a follower named in `lock` keeps its user's coordinate; a multiplier that is not a number is
/// refused where it is read.
#[test]
fn a_mimic_follows_the_joint_it_mimics_when_that_is_held() {
    let at = |joint: &str, at: f64| Lock {
        joint: joint.into(),
        at,
    };
    let text = fixture("gripper.urdf");
    let load_with = |text: &str, locks: Vec<Lock>| {
        tvdyn_codegen::load("gripper.urdf", text, &Options::default().with_locks(locks))
    };
    let leader = load_with(&text, vec![at("finger_left", 0.02)]).unwrap();
    let both = load_with(
        &text,
        vec![at("finger_left", 0.02), at("finger_right", 0.02)],
    )
    .unwrap();
    assert_eq!(leader.joints, ["shoulder", "elbow"]);
    same_numbers(&leader, &both, "the follower held by its <mimic>");
    let follower = leader
        .chain
        .locked
        .iter()
        .find(|l| l.joint == "finger_right")
        .unwrap();
    assert_eq!(follower.why, Why::Following("finger_left".into()));
    assert_eq!(
        follower.to_string(),
        "joint \"finger_right\" (line 13) held at 0.02, following joint \"finger_left\" by its <mimic>"
    );
    let coupled = text.replace(
        r#"multiplier="1" offset="0""#,
        r#"multiplier="2" offset="-0.01""#,
    );
    assert_ne!(coupled, text);
    let leader = load_with(&coupled, vec![at("finger_left", 0.02)]).unwrap();
    let both = load_with(
        &coupled,
        vec![at("finger_left", 0.02), at("finger_right", 0.03)],
    )
    .unwrap();
    same_numbers(&leader, &both, "multiplier 2, offset -0.01");
    let named = load_with(
        &coupled,
        vec![at("finger_left", 0.02), at("finger_right", 0.0)],
    )
    .unwrap();
    let fixed = load_with(
        &coupled,
        vec![at("finger_left", 0.02), at("finger_right", 0.03)],
    )
    .unwrap();
    let (e_named, e_fixed) = (Evaluator::new(&named), Evaluator::new(&fixed));
    let state = State {
        q: vec![0.3, 0.5],
        qd: vec![0.0; 2],
        v: vec![0.0; 2],
        a: vec![0.0; 2],
        tau: vec![0.0; 2],
        phi1: vec![],
        phi2: vec![],
    };
    let m = |e: &Evaluator<'_>| e.eval(&state).unwrap()["M"].to_vec();
    assert_ne!(
        m(&e_named),
        m(&e_fixed),
        "the follower named at 0 is not at 0.03"
    );
    let broken = coupled.replace(r#"multiplier="2""#, r#"multiplier="two""#);
    let e = load_with(&broken, vec![at("finger_left", 0.02)])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("lock: joint \"finger_right\" follows joint \"finger_left\" by its <mimic> (line 14), whose multiplier and offset must be numbers"),
        "{e}"
    );
    // A follower off the chain to a tip whose leader moves on it is held, as Pinocchio's reduced model
    // holds it, and the header says that the robot moves it; a leader held leaves nothing to say.
    let to_left = |locks: Vec<Lock>| {
        let options = Options::default()
            .with_tip(Some("left".into()))
            .with_locks(locks);
        tvdyn_codegen::load("gripper.urdf", &text, &options).unwrap()
    };
    let moving = to_left(vec![]);
    assert_eq!(moving.joints, ["shoulder", "elbow", "finger_left"]);
    assert_eq!(
        moving.chain.locked[0].to_string(),
        "joint \"finger_right\" (line 13) held at 0, off the chain to link \"left\" (`tip`); its <mimic> \
         follows joint \"finger_left\", which moves: the robot moves this joint with it, this model holds it"
    );
    let held = to_left(vec![at("finger_left", 0.02)]);
    assert!(
        held.chain.locked.iter().all(|l| l.leader_moves.is_none()),
        "{:?}",
        held.chain.locked
    );
}

/// `accept_inertia` takes as written what no body has, though it cannot make M indefinite: a planar arm whose
/// first link's tensor is past the triangle inequality (izz 0.05 > 0.01 + 0.02) and whose second is either
/// past it too or massless with an inertia has the closed-form M, C and g of the planar two-link arm with
/// those moments about the joint axes; without the statement the file is refused.
#[test]
fn inertia_no_body_has_is_the_closed_form_when_accepted() {
    let (m1, lc1, l1, lc2, c1) = (2.0, 0.3, 0.7, 0.25, 0.05);
    for (m2, tensor2, c2) in [
        (1.5, r#"ixx="0.001" iyy="0.002" izz="0.004""#, 0.004),
        (0.0, r#"ixx="0.003" iyy="0.003" izz="0.004""#, 0.004),
    ] {
        let text = format!(
            r#"<robot name="planar">
  <link name="base"/>
  <link name="upper"><inertial><origin xyz="{lc1} 0 0"/><mass value="{m1}"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="{c1}"/></inertial></link>
  <link name="fore"><inertial><origin xyz="{lc2} 0 0"/><mass value="{m2}"/><inertia {tensor2} ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/></joint>
  <joint name="elbow" type="revolute"><origin xyz="{l1} 0 0"/><parent link="upper"/><child link="fore"/><axis xyz="0 0 1"/></joint>
</robot>"#
        );
        let options = Options::default().with_gravity([0.0, -9.81, 0.0]);
        let refused = tvdyn_codegen::load("p", &text, &options)
            .unwrap_err()
            .to_string();
        assert!(
            refused.contains("accept_inertia = [\"upper\"]"),
            "{refused}"
        );
        let accept = vec!["upper".to_string(), "fore".to_string()];
        let model = tvdyn_codegen::load("p", &text, &options.with_accept_inertia(accept))
            .unwrap_or_else(|e| panic!("{e}"));
        let taken: Vec<String> = model
            .chain
            .accepted_inertia
            .iter()
            .map(|a| a.to_string())
            .collect();
        assert!(
            taken[0].starts_with("link \"upper\" (line 3): principal moments"),
            "{taken:?}"
        );
        let second = if m2 == 0.0 {
            "zero mass"
        } else {
            "past the triangle inequality"
        };
        assert!(taken[1].contains(second), "{taken:?}");
        let evaluator = Evaluator::new(&model);
        let mut rng = SplitMix64::new(7);
        for _ in 0..20 {
            let mut v = || vec![rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
            let (q, qd) = (v(), v());
            let state = State {
                q: q.clone(),
                qd: qd.clone(),
                v: v(),
                a: v(),
                tau: v(),
                phi1: vec![],
                phi2: vec![],
            };
            let x = evaluator.eval(&state).unwrap();
            let (c, s) = (q[1].cos(), q[1].sin());
            let m12 = c2 + m2 * (lc2 * lc2 + l1 * lc2 * c);
            let m = [
                c1 + m1 * lc1 * lc1 + c2 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c),
                m12,
                m12,
                c2 + m2 * lc2 * lc2,
            ];
            let h = -m2 * l1 * lc2 * s;
            let cor = [h * qd[1], h * (qd[0] + qd[1]), -h * qd[0], 0.0];
            let q12 = (q[0] + q[1]).cos();
            let g = [
                9.81 * ((m1 * lc1 + m2 * l1) * q[0].cos() + m2 * lc2 * q12),
                9.81 * m2 * lc2 * q12,
            ];
            for (term, want) in [("M", &m[..]), ("C", &cor[..]), ("g", &g[..])] {
                for (got, want) in x[term].iter().zip(want) {
                    assert!(
                        (got - want).abs() < 1e-12,
                        "m2 {m2}: {term} {got} against {want}"
                    );
                }
            }
        }
    }
}

/// Joints that together move no mass, though each alone moves some (a lift's two stages along one axis
/// with a massless stage between them, a wrist turning a point mass on its axis): M is singular along
/// those directions at every state, the header names them, and forward dynamics has no solution
/// (`None`, its pivots zero); with mass where the motions had none, nothing is named and q̈ is M⁻¹'s.
#[test]
fn combinations_of_joints_that_move_no_mass_are_named() {
    let text = fixture("massless_motions.urdf");
    let model = load("massless_motions.urdf", &text);
    let named: Vec<(Vec<(&str, f64)>, bool)> = model
        .massless_motions
        .iter()
        .map(|m| {
            let joints = m.joints.iter().map(|(_, n, x)| (n.as_str(), *x)).collect();
            (joints, m.constant)
        })
        .collect();
    assert_eq!(named.len(), 2, "{named:?}");
    let ((lift, lift_constant), (wrist, _)) = (&named[0], &named[1]);
    assert!(*lift_constant);
    assert_eq!(
        lift.iter().map(|j| j.0).collect::<Vec<_>>(),
        ["lift_low", "lift_high"]
    );
    assert!(
        (lift[0].1 - 1.0).abs() < 1e-12 && (lift[1].1 + 1.0).abs() < 1e-12,
        "{lift:?}"
    );
    assert_eq!(wrist.iter().map(|j| j.0).collect::<Vec<_>>(), ["wrist"]);
    let generated = tvdyn_codegen::header("massless_motions.urdf", &model, "Case");
    assert!(generated.contains(
        "// The joints \"lift_low\", \"lift_high\" together move no mass along q̇ ∝ (lift_low 1, lift_high −1): \
         M is singular at each of 6 configurations drawn, `forward_dynamics` returns `None`."
    ), "{generated}");
    assert!(generated
        .contains("// The joint \"wrist\" moves no mass (what it turns has no mass off its axis"));
    assert!(generated.contains("FD: none, M being singular"));
    let rustdoc = code("massless_motions.urdf", &text);
    assert!(
        rustdoc.contains("#[doc = \" The joint \\\"wrist\\\" moves no mass"),
        "{rustdoc}"
    );
    let evaluator = Evaluator::new(&model);
    let mut rng = SplitMix64::new(5);
    for _ in 0..20 {
        let state = random_state(&mut rng, 4);
        let e = evaluator.eval(&state).unwrap();
        let m = &e["M"];
        let scale = m.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        for null in [[1.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]] {
            for i in 0..4 {
                let mv: f64 = (0..4).map(|j| m[i * 4 + j] * null[j]).sum();
                assert!(
                    mv.abs() <= 1e-14 * scale,
                    "M·{null:?} at {:?}: {m:?}",
                    state.q
                );
            }
        }
        assert!(e["pivots"].iter().all(|&d| d == 0.0), "{:?}", &e["pivots"]);
    }
    // The hand's inertia time-varying, nominally zero (a tank filled as it turns): its joint moves mass
    // once it holds some, so only the lift is named.
    let filling = text.replace(
        "izz=\"0\"/></inertial>",
        "izz=\"0\"/></inertial><time_varying mass=\"false\" inertia=\"true\"/>",
    );
    let model = load("filling.urdf", &filling);
    assert_eq!(model.phi1.len(), 1, "{:?}", model.phi1);
    let named: Vec<Vec<&str>> = model
        .massless_motions
        .iter()
        .map(|m| m.joints.iter().map(|j| j.1.as_str()).collect())
        .collect();
    assert_eq!(named, [["lift_low", "lift_high"]]);
    // Light but real: a 10⁻¹⁰ kg m² hand centred on its wrist, or a point-mass tool 0.1 mm off it, on a
    // gantry of 800 kg: weighed by its own load, the wrist moves mass.
    let gantry = |carriage: f64, hand: &str| {
        format!(
            r#"<robot name="gantry"><link name="base"/>
  <joint name="rail" type="prismatic"><parent link="base"/><child link="carriage"/><axis xyz="1 0 0"/><limit effort="1" velocity="1" lower="-1" upper="1"/></joint>
  <link name="carriage"><inertial><mass value="{carriage}"/><inertia ixx="50" ixy="0" ixz="0" iyy="60" iyz="0" izz="70"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="carriage"/><child link="arm"/><origin xyz="0 0 0.5"/><axis xyz="0 0 1"/><limit effort="1" velocity="1" lower="-3" upper="3"/></joint>
  <link name="arm"><inertial><origin xyz="0.3 0 0"/><mass value="5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="wrist" type="revolute"><parent link="arm"/><child link="hand"/><origin xyz="0.6 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="1" lower="-3" upper="3"/></joint>
  <link name="hand">{hand}</link></robot>"#
        )
    };
    for (carriage, hand) in [
        (
            800.0,
            r#"<inertial><mass value="0.05"/><inertia ixx="1e-10" ixy="0" ixz="0" iyy="1e-10" iyz="0" izz="1e-10"/></inertial>"#,
        ),
        (
            2000.0,
            r#"<inertial><origin xyz="0.0001 0 0"/><mass value="0.1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>"#,
        ),
    ] {
        let model = load("gantry.urdf", &gantry(carriage, hand));
        assert!(
            model.massless_motions.is_empty(),
            "{carriage} kg: {:?}",
            model.massless_motions
        );
    }
    // A gram on the stage and the hand's mass off its axis: every motion moves mass.
    let massive = text
        .replace("<link name=\"stage\"/>", "<link name=\"stage\"><inertial><mass value=\"0.001\"/><inertia ixx=\"1e-7\" ixy=\"0\" ixz=\"0\" iyy=\"1e-7\" iyz=\"0\" izz=\"1e-7\"/></inertial></link>")
        .replace("<origin xyz=\"0 0 0.04\"/><mass value=\"0.4\"/>", "<origin xyz=\"0.01 0 0.04\"/><mass value=\"0.4\"/>");
    let model = load("massive.urdf", &massive);
    assert!(
        model.massless_motions.is_empty(),
        "{:?}",
        model.massless_motions
    );
    assert!(!tvdyn_codegen::header("massive.urdf", &model, "Case").contains("no mass"));
    assert!(!code("massive.urdf", &massive).contains("no mass"));
    let e = Evaluator::new(&model)
        .eval(&State {
            q: vec![0.1, 0.2, 0.3, 0.4],
            qd: vec![0.0; 4],
            v: vec![0.0; 4],
            a: vec![0.0; 4],
            tau: vec![1.0; 4],
            phi1: vec![],
            phi2: vec![],
        })
        .unwrap();
    assert!(e["pivots"].iter().all(|&d| d > 0.0), "{:?}", &e["pivots"]);
    // At rest, M q̈ = τ − g: q̈ solved apart, by Gaussian elimination with partial pivoting.
    let rhs: Vec<f64> = e["g"].iter().map(|g| 1.0 - g).collect();
    let want = solve(&e["M"], &rhs);
    let scale = want.iter().fold(1.0f64, |s, x| s.max(x.abs()));
    for (got, want) in e["qdd"].iter().zip(&want) {
        assert!(
            (got - want).abs() <= 1e-9 * scale,
            "q̈ {:?} against M⁻¹(τ − g) {want:?}",
            &e["qdd"]
        );
    }
}

/// x with A x = b (A n×n, row-major), by Gaussian elimination with partial pivoting.
fn solve(a: &[f64], b: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut m: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            a[i * n..(i + 1) * n]
                .iter()
                .copied()
                .chain([b[i]])
                .collect()
        })
        .collect();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs()))
            .unwrap();
        m.swap(c, p);
        for r in c + 1..n {
            let k = m[r][c] / m[c][c];
            let pivot_row = m[c].clone();
            m[r].iter_mut()
                .zip(&pivot_row)
                .for_each(|(x, y)| *x -= k * y);
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|c| m[r][c] * x[c]).sum();
        x[r] = (m[r][n] - s) / m[r][r];
    }
    x
}

/// A vessel filled on a turret: its mass sits on the axis of a joint that turns about gravity, so its
/// regressor column is zero (it moves neither M nor g), yet the centre of mass and V read it. It is kept as
/// an input (before, the emitter stopped with "variable turret.m has no binding in potential_energy").
#[test]
fn a_time_varying_mass_that_moves_neither_m_nor_g_is_still_an_input_of_the_centre_of_mass() {
    let text = fixture("vessel_on_turret.urdf");
    let model = load("vessel_on_turret.urdf", &text);
    let names: Vec<&str> = model.phi1.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["turret.m"]);
    code("vessel_on_turret.urdf", &text);
    let evaluator = Evaluator::new(&model);
    let at = |m: f64| {
        let state = State {
            phi1: vec![m],
            phi2: vec![0.0],
            ..random_state(&mut SplitMix64::new(3), 2)
        };
        evaluator.eval(&state).unwrap()
    };
    let (light, heavy) = (at(1.0), at(3.0));
    for key in ["M", "g", "C", "tau"] {
        assert_eq!(
            light[key], heavy[key],
            "{key} does not read the turret's mass"
        );
    }
    assert!(heavy["Y1"].iter().all(|&y| y == 0.0), "{:?}", &heavy["Y1"]);
    // The turret's centre is at (0, 0, 0.1), the arm's elsewhere: the centre of mass moves toward it.
    let toward = |e: &Evaluation| (e["com"][0].powi(2) + e["com"][1].powi(2)).sqrt();
    assert!(
        toward(&heavy) < toward(&light),
        "{:?} {:?}",
        &light["com"],
        &heavy["com"]
    );
    // V = −Σ m gᵀc: 2 kg more at 0.1 m height.
    let dv = heavy["potential_energy"][0] - light["potential_energy"][0];
    assert!((dv - 2.0 * 9.81 * 0.1).abs() < 1e-12, "{dv}");
}

/// urdfdom reads `<axis>` only for a joint that moves along one: on a fixed joint an `<axis/>` without xyz,
/// or with two numbers, is valid URDF (exporters write them) and is not read; on a moving joint it is an
/// error as before.
#[test]
fn a_fixed_joints_axis_is_not_read() {
    let arm = |flange_axis: &str, elbow_axis: &str| {
        format!(
            r#"<robot name="r"><link name="base"/>
  <link name="arm"><inertial><origin xyz="0.3 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="tool"><inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="elbow" type="continuous"><parent link="base"/><child link="arm"/>{elbow_axis}</joint>
  <joint name="flange" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="0.6 0 0"/>{flange_axis}</joint>
</robot>"#
        )
    };
    let good = r#"<axis xyz="0 0 1"/>"#;
    let plain = load("plain.urdf", &arm("", good));
    for written in [
        r#"<axis/>"#,
        r#"<axis xyz="0 0"/>"#,
        r#"<axis xyz="nan 0 0"/>"#,
    ] {
        let model = load("fixed_axis.urdf", &arm(written, good));
        same_numbers(&plain, &model, written);
    }
    for written in [r#"<axis/>"#, r#"<axis xyz="0 0"/>"#] {
        let e = tvdyn_codegen::load("moving_axis.urdf", &arm("", written), &Options::default())
            .map(|_| ())
            .unwrap_err()
            .to_string();
        assert!(e.contains("<axis> of joint \"elbow\""), "{written}: {e}");
    }
}

/// Gravity is held to the CLI's rule wherever it comes from (a `build.rs` calling [`tvdyn_codegen::load`]
/// too): a NaN, an infinity or 1e300 would reach the regressor's zero-column test as NaNs and infinities
/// and drop parameters, or stop the emitter with an internal error.
#[test]
fn gravity_that_no_robot_feels_is_refused_by_the_library() {
    let text = fixture("vessel_on_turret.urdf");
    for (g, shown) in [
        ([f64::NAN, 0.0, -9.81], "[NaN, 0.0, -9.81]"),
        ([0.0, f64::INFINITY, 0.0], "[0.0, inf, 0.0]"),
        ([0.0, 1e300, 0.0], "[0.0, 1e300, 0.0]"),
        ([0.0, 0.0, -1.0001e4], "[0.0, 0.0, -10001.0]"),
    ] {
        let options = Options::default().with_gravity(g);
        let e = tvdyn_codegen::load("turret.urdf", &text, &options)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e.trim_end(),
            format!("turret.urdf:1:1: gravity {shown}: expected three finite components of at most 1e4 m/s²")
        );
    }
    let at_the_bound = Options::default().with_gravity([0.0, 0.0, -1e4]);
    assert!(tvdyn_codegen::load("turret.urdf", &text, &at_the_bound).is_ok());
}

/// A time-varying inertia whose regressor column is below rounding but not structurally zero — the NSK
/// arm's elbow axis as xacro prints `${cos(pi/2)} 0 1`, or its vessel's inertial frame rolled by 1e-7 rad —
/// is dropped from φ1 as before, and the terms no longer read its variable, which nothing would bind
/// (the emitter stopped with "internal error: variable `vessel.ixz` has no binding in the generated
/// `mass_matrix`"): the code generates, and the model is the exact one's to rounding.
#[test]
fn a_time_varying_inertia_below_rounding_is_dropped_from_every_term() {
    let nsk = std::fs::read_to_string(format!(
        "{}/../robots/nsk_two_link.urdf",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let exact = load("nsk.urdf", &nsk);
    let second_axis = nsk
        .match_indices(r#"<axis xyz="0 0 1"/>"#)
        .nth(1)
        .unwrap()
        .0;
    let tilted_axis = format!(
        "{}<axis xyz=\"6.123233995736766e-17 0 1\"/>{}",
        &nsk[..second_axis],
        &nsk[second_axis + r#"<axis xyz="0 0 1"/>"#.len()..]
    );
    let vessel = nsk.find(r#"<link name="vessel">"#).unwrap();
    let at = vessel + nsk[vessel..].find(r#"rpy="0 0 0""#).unwrap();
    let rolled = format!("{}rpy=\"1e-7 0 0\"{}", &nsk[..at], &nsk[at + 11..]);
    for (what, text) in [
        ("the tilted axis", tilted_axis),
        ("the rolled vessel", rolled),
    ] {
        assert_ne!(text, nsk);
        let code = tvdyn_codegen::generate("nsk.urdf", &text, "Arm", &Options::default());
        assert!(code.is_ok(), "{what}: {}", code.unwrap_err());
        let model = load("nsk.urdf", &text);
        let names = |m: &SymbolicModel| m.phi1.iter().map(|p| p.name.clone()).collect::<Vec<_>>();
        // The roll keeps `vessel.iyz`, whose column it makes 1e-7 of the others (above rounding), and
        // drops `vessel.iyy`'s, 1e-14: φ1 holds every one of the exact model's.
        assert!(
            names(&exact).iter().all(|n| names(&model).contains(n)),
            "{what}: {:?}",
            names(&model)
        );
        let same_phi = names(&model) == names(&exact);
        assert_eq!(same_phi, what == "the tilted axis");
        // The tilt is real: it moves the horizontal arm's g, exactly 0 as written, by m g l · 6e-17, about
        // 5e-16 N·m; so the floor of the relative comparison is 1 in SI units, not same_numbers' 1e-9.
        let (ea, eb) = (Evaluator::new(&model), Evaluator::new(&exact));
        let mut rng = SplitMix64::new(7);
        for _ in 0..50 {
            let mut state = random_state(&mut rng, 2);
            let scale = rng.uniform(0.5, 2.0);
            state.phi1 = exact.phi1.iter().map(|p| p.value * scale).collect();
            state.phi2 = exact.phi1.iter().map(|_| rng.uniform(-1.0, 1.0)).collect();
            let y = eb.eval(&state).unwrap();
            // The model's own φ: the exact one's entries, and the kept iyz at its nominal 0, rate 0.
            let pick = |values: &[f64]| -> Vec<f64> {
                model
                    .phi1
                    .iter()
                    .map(|p| {
                        exact
                            .phi1
                            .iter()
                            .position(|e| e.name == p.name)
                            .map_or(0.0, |k| values[k])
                    })
                    .collect()
            };
            state.phi1 = pick(&state.phi1);
            state.phi2 = pick(&state.phi2);
            let x = ea.eval(&state).unwrap();
            let blocks: &[&str] = if same_phi {
                &["M", "C", "F", "g", "tau", "Y1", "Y2"]
            } else {
                &["M", "C", "F", "g", "tau"]
            };
            for &term in blocks {
                let scale = y[term].iter().fold(1.0f64, |s, z| s.max(z.abs()));
                for (u, w) in x[term].iter().zip(&y[term]) {
                    assert!((u - w).abs() <= 1e-12 * scale, "{what}: {term} {u} vs {w}");
                }
            }
        }
    }
}

/// A link may start empty (a vessel before it is filled, a gripper before it picks up a part): an
/// annotated link's nominal mass and inertia may be 0. They are defaults, nothing else: at the same φ1
/// and φ2 every term equals the full vessel's model.
#[test]
fn an_annotated_link_may_start_empty() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/nsk_two_link.urdf");
    let full_text = std::fs::read_to_string(path).unwrap();
    let empty_text = full_text
        .replace("<mass value=\"1.814\"/>", "<mass value=\"0\"/>")
        .replace(
            "<inertia ixx=\"0.026\" ixy=\"0\" ixz=\"0\" iyy=\"0.026\" iyz=\"0\" izz=\"0.0023\"/>",
            "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>",
        );
    assert_ne!(empty_text, full_text);
    let (full, empty) = (
        load("full.urdf", &full_text),
        load("empty.urdf", &empty_text),
    );
    let names = |m: &SymbolicModel| m.phi1.iter().map(|p| p.name.clone()).collect::<Vec<_>>();
    assert_eq!(names(&empty), names(&full));
    assert!(
        empty.phi1.iter().all(|p| p.value == 0.0),
        "{:?}",
        empty.phi1
    );
    assert!(full.phi1.iter().all(|p| p.value > 0.0), "{:?}", full.phi1);
    let (ef, ee) = (Evaluator::new(&full), Evaluator::new(&empty));
    let mut rng = SplitMix64::new(7);
    for _ in 0..50 {
        let mut state = random_state(&mut rng, full.dof());
        state.phi1 = full.phi1.iter().map(|_| rng.uniform(0.0, 3.0)).collect();
        state.phi2 = full.phi1.iter().map(|_| rng.uniform(-1.0, 1.0)).collect();
        let (x, y) = (ef.eval(&state).unwrap(), ee.eval(&state).unwrap());
        for term in ["M", "C", "F", "g", "tau", "Y0", "Y1", "Y2", "qdd"] {
            assert_eq!(x[term], y[term], "{term}");
        }
    }
    // Empty as well at run time: M is that of the arm alone, still positive definite.
    let mut state = random_state(&mut rng, full.dof());
    state.phi1 = vec![0.0; full.phi1.len()];
    state.phi2 = vec![0.0; full.phi1.len()];
    assert!(ee.eval(&state).unwrap()["qdd"]
        .iter()
        .all(|x| x.is_finite()));
}
