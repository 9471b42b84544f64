//! The compiled generated code equals the library's own evaluation of the symbolic model (issue 2,
//! must-show 4), and the annotated URDFs stay valid URDF for other tools.

use tvdyn_robots::{LiftLeaker, NskTwoLink, PouringArm};
use tvdyn_tests::evaluation::compare;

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
