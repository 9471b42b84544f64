//! The compiled generated code equals the library's own evaluation of the symbolic model (issue 2,
//! must-show 4), and the annotated URDFs stay valid URDF for other tools.

use tvdyn_robots::{LiftLeaker, NskTwoLink, PouringArm};
use tvdyn_tests::evaluation::{compare, compare_text, compare_text_with};
use tvdyn_tests::properties::check_model;

#[test]
fn compiled_nsk_equals_symbolic_evaluation() {
    compare(&NskTwoLink, "robots/nsk_two_link.urdf", 11, 300);
}

#[test]
fn compiled_pouring_arm_equals_symbolic_evaluation() {
    compare(&PouringArm, "robots/pouring_arm.urdf", 12, 300);
}

#[test]
fn compiled_lift_leaker_equals_symbolic_evaluation() {
    compare(&LiftLeaker, "robots/lift_leaker.urdf", 13, 300);
}

/// A gripper arm with its fingers held still by the derive's `lock` (refused as written: a `<mimic>`
/// finger, two moving fingers on the hand).
#[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
#[tvdyn(
    urdf = "../codegen/tests/fixtures/urdf_cases/gripper.urdf",
    lock = ["finger_left", "finger_right"]
)]
struct LockedGripper;

/// Compiled, the locked model equals the evaluation of the file with the fingers written fixed, and passes
/// the properties of every model.
#[test]
fn compiled_locked_joints_equal_the_file_with_them_fixed() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../codegen/tests/fixtures/urdf_cases/gripper.urdf"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let fixed = text.replace(r#"type="prismatic""#, r#"type="fixed""#);
    assert_eq!(LockedGripper::JOINT_NAMES, ["shoulder", "elbow"]);
    compare_text(
        &LockedGripper,
        "gripper.urdf, fingers fixed",
        &fixed,
        14,
        300,
    );
    check_model(&LockedGripper, 15, 200, 3.0);
}

/// The left arm of a torso with two arms and a head, picked out of the tree by the derive's `tip` (refused
/// as written: three moving branches on the torso).
#[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
#[tvdyn(
    urdf = "../codegen/tests/fixtures/urdf_cases/two_arms.urdf",
    tip = "left_tool"
)]
struct LeftArm;

/// Compiled, the chain to the tip equals the evaluation of the file with the head and the right arm written
/// fixed, and passes the properties of every model.
#[test]
fn compiled_chain_to_a_tip_equals_the_file_with_the_rest_fixed() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../codegen/tests/fixtures/urdf_cases/two_arms.urdf"
    );
    let mut text = std::fs::read_to_string(path).unwrap();
    for joint in ["head_pan", "right_shoulder", "right_elbow"] {
        let at = text.find(&format!("<joint name=\"{joint}\"")).unwrap();
        let line = at + text[at..].find('\n').unwrap();
        let fixed = text[at..line].replace(r#"type="revolute""#, r#"type="fixed""#);
        let fixed = fixed.replace(r#"type="continuous""#, r#"type="fixed""#);
        text.replace_range(at..line, &fixed);
    }
    let joints = ["torso", "left_shoulder", "left_elbow", "left_wrist"];
    assert_eq!(LeftArm::JOINT_NAMES, joints);
    compare_text(
        &LeftArm,
        "two_arms.urdf, off the chain fixed",
        &text,
        16,
        300,
    );
    check_model(&LeftArm, 17, 200, 3.0);
}

/// A planar arm whose upper link's tensor is past the triangle inequality and whose hand is massless with an
/// inertia, both taken as written by the derive's `accept_inertia` (refused without it).
#[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
#[tvdyn(
    urdf = "../codegen/tests/fixtures/urdf_cases/no_body_inertia.urdf",
    accept_inertia = ["upper", "hand"]
)]
struct NoBodyInertia;

/// Compiled, the inertias taken as written equal the evaluation under the same statement (itself the closed
/// form of the planar arm: `codegen/tests/urdf_cases.rs`), and the model passes the properties of every
/// model: M positive definite, Ṁ − 2C − F skew, Y·φ = τ, for the annotated link's φ1 drawn about its
/// nominal past the triangle inequality too.
#[test]
fn compiled_inertias_no_body_has_pass_the_properties() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../codegen/tests/fixtures/urdf_cases/no_body_inertia.urdf"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let accept = vec!["upper".to_string(), "hand".to_string()];
    compare_text_with(
        &NoBodyInertia,
        "no_body_inertia.urdf",
        &text,
        tvdyn_codegen::Options::default().with_accept_inertia(accept),
        18,
        300,
    );
    check_model(&NoBodyInertia, 19, 200, 3.0);
}

/// The annotation keeps each file a valid URDF for other tools: urdf-rs parses every robot.
#[test]
fn annotated_urdfs_parse_with_urdf_rs() {
    let dir = format!("{}/../robots", env!("CARGO_MANIFEST_DIR"));
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "urdf") {
            let robot =
                urdf_rs::read_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(!robot.links.is_empty() && !robot.joints.is_empty());
            seen += 1;
        }
    }
    assert!(seen >= 3, "expected the robots of robots/, found {seen}");
}
