//! Eight more real arms with fixed frames and rpy offsets against Pinocchio 4.1 (issue 14, point 1): the
//! Kinova Jaco2 j2s6s200 (three continuous joints, five fixed links on the hand), the Unitree Z1 (with its
//! jaw, on a fixed stator), the UR10, the KUKA LBR iiwa 14, the Kinova Gen3 7-DoF (its rpy written
//! 1.5708 and 3.1416, so its joint axes are 4·10⁻⁶ rad from perpendicular: the general rotations) and the
//! Kinova Jaco2 j2s7s300 7-DoF (Drake's, without its hand; added after the generator's tuning, its first
//! check an arm it had never seen) and the Kinova Gen3 lite (6 joints, its last link without `<inertial>`,
//! so joint J5 moves no mass and M is singular: aba has no solution, and forward dynamics says so),
//! unmodified but for visuals (tests/fixtures/reference/README.md); the UFACTORY xArm 7 (its rpy written
//! 1.5708, as the Gen3's; from an outside check of six arms the project had not seen); and a six-joint arm
//! written for these tests whose half and quarter turns are written to 10 digits (`ten_digit_arm`).
//! Each agrees with Pinocchio on M, C, g, M q̈ + C q̇ + g, every standard regressor column and φ0, on every
//! frame's pose, Jacobian and J̇ q̇, the centre of mass, the energies and aba; its base parameters reproduce
//! Y0 φ0; and it passes the property checks of chapter 2.

/// The tests of one arm, in a module of its own: `$bodies` are its moving bodies, the child links of its
/// moving joints in chain order (the links on fixed joints are lumped into them); `still` the index of a
/// joint that moves no mass, if one does; `base_within` the tolerance of Y0 φ0 = Y0_base φ0_base where it
/// is not rounding (`tvdyn_tests::reference::check_base_within`).
macro_rules! arm {
    ($module:ident, $file:literal, $name:literal, $seed:literal, $bodies:expr $(, still = $still:expr)?
     $(, base_within = $base:expr)?) => {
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
                let tolerance: f64 = 1e-10;
                $(let tolerance = tolerance.max($base);)?
                tvdyn_tests::reference::check_base_within(&Arm, $name, tolerance);
            }

            #[test]
            fn kinematics_and_forward_dynamics_match_pinocchio() {
                tvdyn_tests::kinematics::check_against_pinocchio(&Arm, $name);
                tvdyn_tests::kinematics::check_bias_by_differences(&Arm, $seed);
            }

            #[test]
            fn properties() {
                tvdyn_tests::properties::check_model_with_joints_moving_no_mass(
                    &Arm,
                    $seed,
                    500,
                    std::f64::consts::PI,
                    &[$($still)?],
                );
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

arm!(
    jaco7,
    "fixtures/reference/jaco7.urdf",
    "jaco7",
    46,
    [
        "j2s7s300_link_1",
        "j2s7s300_link_2",
        "j2s7s300_link_3",
        "j2s7s300_link_4",
        "j2s7s300_link_5",
        "j2s7s300_link_6",
        "j2s7s300_link_7",
    ]
);

arm!(
    gen3_lite,
    "fixtures/reference/gen3_lite.urdf",
    "gen3_lite",
    47,
    [
        "SHOULDER",
        "ARM",
        "FOREARM",
        "LOWER_WRIST",
        "UPPER_WRIST",
        "END_EFFECTOR",
    ],
    still = 5
);

// From an outside check of arms the project had not seen (2026-12-25): rpy written `1.5708`, as the Gen3's.
arm!(
    xarm7,
    "fixtures/reference/xarm7.urdf",
    "xarm7",
    50,
    ["link1", "link2", "link3", "link4", "link5", "link6", "link7"]
);

// Written for these tests: π and π/2 to 10 significant digits, kept as written (`ten_digit_angles` below).
// Its geometry is 4.1·10⁻¹⁰ rad from one whose columns of Y0 are dependent, which the generator's rank
// tolerance (1e-9) counts as dependences: Y0 φ0 = Y0_base φ0_base to about that, 3·10⁻¹⁰ relative measured,
// where the arm taken as exact turns holds it to rounding (`ten_digit_angles`).
arm!(
    ten_digit_arm,
    "fixtures/reference/ten_digit_arm.urdf",
    "ten_digit_arm",
    49,
    ["link1", "link2", "link3", "link4", "link5", "link6"],
    base_within = 1e-9
);

/// `ten_digit_arm.urdf` writes π and π/2 to 10 significant digits (`3.141592654`, 4.1·10⁻¹⁰ rad off, on six
/// joints and four inertials; `1.570796327`, 2.1·10⁻¹⁰ off, on the tool), as some real descriptions do. The
/// generator keeps them as written, so `ten_digit_arm` agrees with Pinocchio to 1e-9 (to 2·10⁻¹⁵ measured).
/// Taken as the exact turns, as every angle within 1e-9 rad was until 2026-12-24 (what `snap_angles = 1e-9`
/// does now), the arm parts from Pinocchio's by more than the 1e-9 of the reference tests: why only angles
/// within 1e-11 are snapped without the option (`tvdyn_codegen::snap::DEFAULT`).
mod ten_digit_angles {
    use tvdyn::Model;
    use tvdyn_tests::reference::{matrix, reference, rel_err, vector};

    #[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
    #[tvdyn(urdf = "fixtures/reference/ten_digit_arm.urdf", snap_angles = 1e-9)]
    struct TakenAsExactTurns;

    #[test]
    fn taken_as_exact_turns_they_part_from_pinocchio_past_1e_9() {
        let r = reference("ten_digit_arm.json");
        let none = tvdyn::Vector::<0>::zeros();
        let mut worst = [0.0f64; 3];
        for s in r["states"].as_array().unwrap() {
            let (q, qd) = (vector::<6>(&s["q"]), vector::<6>(&s["qd"]));
            let t = TakenAsExactTurns.terms(&q, &qd, &none, &none);
            let errs = [
                rel_err(&t.mass_matrix, &matrix::<6, 6>(&s["M"])),
                rel_err(&t.coriolis, &matrix::<6, 6>(&s["C"])),
                rel_err(&t.gravity, &vector::<6>(&s["g"])),
            ];
            for (w, e) in worst.iter_mut().zip(errs) {
                *w = w.max(e);
            }
        }
        println!("ten_digit_arm taken as exact turns against Pinocchio (M, C, g): {worst:?}");
        let largest = worst.iter().fold(0.0f64, |m, &e| m.max(e));
        assert!(largest > 1e-9, "within {largest:.1e} of Pinocchio's");
        // The angles moved 4.1e-10 rad each (ten of them) and 2.1e-10 (two): the terms move as much, times
        // the levers, no more.
        assert!(largest < 1e-8, "{largest:.1e} from Pinocchio's");
    }

    /// With its dependences exact, the base parameters reproduce Y0 φ0 to rounding: what parts the arm as
    /// written from it, to 3·10⁻¹⁰, is its geometry's distance from them.
    #[test]
    fn taken_as_exact_turns_the_base_parameters_are_exact() {
        tvdyn_tests::reference::check_base(&TakenAsExactTurns, "ten_digit_arm as exact turns");
    }
}

/// The Gen3 with `snap_angles = 1e-4`: its seven joints' rpy `1.5708`, `-1.5708` and `3.1416` taken as the
/// quarter turns they round (3.7·10⁻⁶ and 7.3·10⁻⁶ rad off), which is the user's statement that the file's
/// four decimals meant them. The snapped model is exactly the one of the file with the quarter turns written
/// to full precision, a valid robot (the properties of chapter 2), and as near Pinocchio's model of the file
/// as written as the angles moved.
mod gen3_snapped {
    use tvdyn::Model;
    use tvdyn_tests::reference::{matrix, reference, rel_err, vector};

    #[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
    #[tvdyn(urdf = "fixtures/reference/gen3.urdf", snap_angles = 1e-4)]
    struct Snapped;

    /// The fixture's text with the quarter turns written to full precision (f64's π/2 and π).
    fn exact_text() -> String {
        let path = format!(
            "{}/fixtures/reference/gen3.urdf",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(path).unwrap();
        let (half, whole) = (std::f64::consts::FRAC_PI_2, std::f64::consts::PI);
        text.replace("\"3.1416 ", &format!("\"{whole} "))
            .replace("\"1.5708 ", &format!("\"{half} "))
            .replace("\"-1.5708 ", &format!("\"-{half} "))
    }

    #[test]
    fn equals_the_quarter_turns_written_exactly() {
        let text = exact_text();
        assert_eq!(
            text.matches(std::f64::consts::FRAC_PI_2.to_string().as_str())
                .count(),
            6
        );
        tvdyn_tests::evaluation::compare_text(&Snapped, "gen3 (quarter turns exact)", &text, 46, 8);
    }

    #[test]
    fn properties() {
        tvdyn_tests::properties::check_model(&Snapped, 47, 200, std::f64::consts::PI);
    }

    #[test]
    #[allow(clippy::approx_constant)] // the file's approximations of π/2 and π
    fn near_pinocchio_as_far_as_the_angles_moved() {
        let r = reference("gen3.json");
        let none = tvdyn::Vector::<0>::zeros();
        let mut worst = [0.0f64; 4];
        for s in r["states"].as_array().unwrap() {
            let (q, qd, qdd) = (
                vector::<7>(&s["q"]),
                vector::<7>(&s["qd"]),
                vector::<7>(&s["qdd"]),
            );
            let t = Snapped.terms(&q, &qd, &none, &none);
            let errs = [
                rel_err(&t.mass_matrix, &matrix::<7, 7>(&s["M"])),
                rel_err(&t.coriolis, &matrix::<7, 7>(&s["C"])),
                rel_err(&t.gravity, &vector::<7>(&s["g"])),
                rel_err(
                    &(t.mass_matrix * qdd + t.coriolis * qd + t.gravity),
                    &vector::<7>(&s["tau"]),
                ),
            ];
            for (w, e) in worst.iter_mut().zip(errs) {
                *w = w.max(e);
            }
        }
        // Each angle δ moved turns the arm beyond it by δ: to first order a term changes by δ times a
        // derivative of the size of the term's derivative in its joint angle, itself of the size of the term.
        let (half, whole) = (std::f64::consts::FRAC_PI_2, std::f64::consts::PI);
        let moved = 6.0 * (1.5708 - half).abs() + (3.1416 - whole).abs();
        println!(
            "gen3 snapped against Pinocchio (M, C, g, τ): {worst:?}; angles moved {moved:.1e} rad"
        );
        for (what, e) in ["M", "C", "g", "M q̈ + C q̇ + g"].iter().zip(worst) {
            assert!(
                e <= 2.0 * moved,
                "{what}: {e:.2e} from Pinocchio, angles moved {moved:.2e}"
            );
        }
        // And the snap took effect: the file as written agrees with Pinocchio to 1e-14 (`gen3` above).
        assert!(
            worst[0] > 1e-7,
            "M within {:.1e} of the written robot's",
            worst[0]
        );
    }
}
