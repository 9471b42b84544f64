//! Five more real arms with fixed frames and rpy offsets against Pinocchio 4.1 (issue 14, point 1): the
//! Kinova Jaco2 j2s6s200 (three continuous joints, five fixed links on the hand), the Unitree Z1 (with its
//! jaw, on a fixed stator), the UR10, the KUKA LBR iiwa 14 and the Kinova Gen3 7-DoF (its rpy written
//! 1.5708 and 3.1416, so its joint axes are 4·10⁻⁶ rad from perpendicular: the general rotations), unmodified
//! but for visuals (tests/fixtures/reference/README.md).
//! Each agrees with Pinocchio on M, C, g, M q̈ + C q̇ + g, every standard regressor column and φ0, on every
//! frame's pose, Jacobian and J̇ q̇, the centre of mass, the energies and aba; its base parameters reproduce
//! Y0 φ0; and it passes the property checks of chapter 2.

/// The tests of one arm, in a module of its own: `$bodies` are its moving bodies, the child links of its
/// moving joints in chain order (the links on fixed joints are lumped into them).
macro_rules! arm {
    ($module:ident, $file:literal, $name:literal, $seed:literal, $bodies:expr) => {
        mod $module {
            #[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
            #[tvdyn(urdf = $file)]
            struct Arm;

            #[test]
            fn agrees_with_pinocchio() {
                let found = tvdyn_tests::reference::compare_with_pinocchio(
                    &Arm,
                    concat!($name, ".json"),
                    &$bodies,
                );
                println!("{}: {found:?}", $name);
            }

            #[test]
            fn base_parameters() {
                tvdyn_tests::reference::check_base(&Arm, $name);
            }

            #[test]
            fn kinematics_and_forward_dynamics_match_pinocchio() {
                tvdyn_tests::kinematics::check_against_pinocchio(&Arm, $name);
                tvdyn_tests::kinematics::check_bias_by_differences(&Arm, $seed);
            }

            #[test]
            fn properties() {
                tvdyn_tests::properties::check_model(&Arm, $seed, 500, std::f64::consts::PI);
            }
        }
    };
}

arm!(
    kinova,
    "fixtures/reference/kinova.urdf",
    "kinova",
    41,
    [
        "j2s6s200_link_1",
        "j2s6s200_link_2",
        "j2s6s200_link_3",
        "j2s6s200_link_4",
        "j2s6s200_link_5",
        "j2s6s200_link_6",
    ]
);

arm!(
    z1,
    "fixtures/reference/z1.urdf",
    "z1",
    42,
    [
        "link01",
        "link02",
        "link03",
        "link04",
        "link05",
        "link06",
        "gripperMover"
    ]
);

arm!(
    ur10,
    "fixtures/reference/ur10.urdf",
    "ur10",
    43,
    tvdyn_tests::reference::UR_BODIES
);

arm!(
    iiwa14,
    "fixtures/reference/iiwa14.urdf",
    "iiwa14",
    44,
    [
        "iiwa_link_1",
        "iiwa_link_2",
        "iiwa_link_3",
        "iiwa_link_4",
        "iiwa_link_5",
        "iiwa_link_6",
        "iiwa_link_7",
    ]
);

arm!(
    gen3,
    "fixtures/reference/gen3.urdf",
    "gen3",
    45,
    [
        "Shoulder_Link",
        "HalfArm1_Link",
        "HalfArm2_Link",
        "ForeArm_Link",
        "SphericalWrist1_Link",
        "SphericalWrist2_Link",
        "Bracelet_Link",
    ]
);
