//! Property tests, seeded, on every robot in `robots/` (issue 2, must-show 3).

use tvdyn_robots::{LiftLeaker, NskTwoLink, PouringArm};
use tvdyn_tests::properties::check_model;

#[test]
fn nsk_two_link_properties() {
    check_model(&NskTwoLink, 1, 500, std::f64::consts::PI);
}

#[test]
fn pouring_arm_properties() {
    check_model(&PouringArm, 2, 500, 1.5);
}

#[test]
fn lift_leaker_properties() {
    check_model(&LiftLeaker, 3, 500, 1.5);
}
