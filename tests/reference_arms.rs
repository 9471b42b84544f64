//! Real arms against Pinocchio 4.1 (reference data in tests/fixtures/reference): the UR5 and the Panda,
//! unmodified, generate, compile, and agree on M, C, g, M q̈ + C q̇ + g and the standard regressor.

use serde_json::Value;
use tvdyn::{Model, Vector};
use tvdyn_tests::reference::{
    check_base, compare_with_pinocchio, matrix, reference, rel_err, vector, UR_BODIES,
};

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/ur5.urdf")]
struct Ur5;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/panda_arm.urdf")]
struct Panda;

#[test]
fn ur5_agrees_with_pinocchio() {
    compare_with_pinocchio(&Ur5, "ur5.json", &UR_BODIES);
}

#[test]
fn panda_agrees_with_pinocchio() {
    compare_with_pinocchio(
        &Panda,
        "panda_arm.json",
        &[
            "panda_link1",
            "panda_link2",
            "panda_link3",
            "panda_link4",
            "panda_link5",
            "panda_link6",
            "panda_link7",
        ],
    );
}

#[test]
fn ur5_base_parameters() {
    check_base(&Ur5, "ur5");
}

#[test]
fn panda_base_parameters() {
    check_base(&Panda, "panda");
}

/// Identified base parameters to a controller (an outside review's workflow): the Panda's last link 1.5
/// times as dense, its base parameters found exactly from torques; the fit's values on `BASE_COLUMNS` with
/// zeros elsewhere give the torques but are refused as a nominal model (a negative moment), and
/// `phi0_nearest` from the URDF's φ0 is taken, with the torques of the true φ0.
#[test]
fn identified_base_parameters_make_a_nominal_model() {
    use tvdyn::control::{ComputedTorque, Controller, Gains, InnerLaw, Measurement, NominalModel};
    use tvdyn::BaseParameters;
    let urdf = Vector::<59>::from(Panda::PHI0);
    let mut phi_true = urdf;
    for (k, name) in Panda::PHI0_NAMES.iter().enumerate() {
        if name.starts_with("panda_link7.") {
            phi_true[k] *= 1.5;
        }
    }
    let map = Panda.base_map();
    let base = map * phi_true;
    let mut on_columns = Vector::<59>::zeros();
    for (i, &c) in Panda::BASE_COLUMNS.iter().enumerate() {
        on_columns[c] = base[i];
    }
    let nearest = Panda.phi0_nearest(&urdf, &base).unwrap();
    let gains = Gains::diagonal([20.0; 7], [10.0; 7]);
    let law = |phi0: Vector<59>| {
        InnerLaw::new(
            NominalModel::new(Panda, phi0, Vector::zeros(), Vector::zeros()),
            gains,
        )
    };
    assert!(law(on_columns).is_err());
    let m = Measurement {
        q: Vector::<7>::from([0.1, -0.4, 0.3, -1.9, 0.2, 1.6, 0.5]),
        qd: Vector::<7>::from([0.3, -0.2, 0.4, 0.1, -0.5, 0.2, 0.6]),
    };
    let r = tvdyn::control::Reference {
        q: m.q * 0.9,
        qd: m.qd * 1.1,
        qdd: Vector::<7>::repeat(0.7),
    };
    let torque = |phi0: Vector<59>| {
        ComputedTorque::new(law(phi0).unwrap())
            .step(0.0, &m, &r)
            .unwrap()
    };
    let (got, want) = (torque(nearest), torque(phi_true));
    assert!(
        (got - want).amax() <= 1e-12 * want.amax(),
        "{got} vs {want}"
    );
    // and the URDF's own φ0 is off by the heavier link
    assert!((torque(urdf) - want).amax() > 1e-3 * want.amax());
}

/// `tvdyn eval` agrees with the compiled code (issue 4, must-show 5): the CLI's own entry point, on the
/// reference states.
fn check_eval<const N: usize, const P0: usize, M: Model<N, P0, 0>>(
    model: &M,
    urdf: &str,
    json: &str,
) {
    let r = reference(json);
    let states: Vec<Value> = r["states"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| serde_json::json!({"q": s["q"], "qd": s["qd"], "v": s["qd"], "a": s["qdd"]}))
        .collect();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    std::fs::create_dir_all(dir).unwrap();
    let path = dir.join(json);
    std::fs::write(&path, serde_json::json!({ "states": states }).to_string()).unwrap();
    let args: Vec<String> = ["eval", urdf, path.to_str().unwrap()]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let out: Value = serde_json::from_str(&tvdyn_cli::run_to_string(&args).unwrap()).unwrap();
    assert_eq!(out["dof"], N);
    assert_eq!(out["phi0_names"].as_array().unwrap().len(), P0);
    let none = Vector::<0>::zeros();
    let (states, results) = (
        r["states"].as_array().unwrap(),
        out["results"].as_array().unwrap(),
    );
    assert_eq!(results.len(), states.len(), "one result per state");
    for (s, e) in states.iter().zip(results) {
        let (q, qd, qdd) = (
            vector::<N>(&s["q"]),
            vector::<N>(&s["qd"]),
            vector::<N>(&s["qdd"]),
        );
        let t = model.terms(&q, &qd, &none, &none);
        let y0 = model.regressor(&q, &qd, &qd, &qdd).y0;
        let tau = model.inverse_dynamics(&q, &qd, &qd, &qdd, &none, &none);
        for (what, err) in [
            ("M", rel_err(&matrix::<N, N>(&e["M"]), &t.mass_matrix)),
            ("C", rel_err(&matrix::<N, N>(&e["C"]), &t.coriolis)),
            ("g", rel_err(&vector::<N>(&e["g"]), &t.gravity)),
            ("tau", rel_err(&vector::<N>(&e["tau"]), &tau)),
            ("Y0", rel_err(&matrix::<N, P0>(&e["Y0"]), &y0)),
        ] {
            assert!(
                err <= 1e-12,
                "{urdf}: tvdyn eval {what} differs from the compiled code by {err:.2e}"
            );
        }
    }
}

#[test]
fn ur5_eval_agrees_with_compiled_code() {
    check_eval(&Ur5, "fixtures/reference/ur5.urdf", "ur5.json");
}

#[test]
fn panda_eval_agrees_with_compiled_code() {
    check_eval(
        &Panda,
        "fixtures/reference/panda_arm.urdf",
        "panda_arm.json",
    );
}

/// Kinematics, energies and forward dynamics against Pinocchio (issue 13).
#[test]
fn ur5_kinematics_and_forward_dynamics_match_pinocchio() {
    tvdyn_tests::kinematics::check_against_pinocchio(&Ur5, "ur5");
    tvdyn_tests::kinematics::check_bias_by_differences(&Ur5, 31);
}

#[test]
fn panda_kinematics_and_forward_dynamics_match_pinocchio() {
    tvdyn_tests::kinematics::check_against_pinocchio(&Panda, "panda_arm");
    tvdyn_tests::kinematics::check_bias_by_differences(&Panda, 32);
}

/// Each frame by its constant index is that frame of every frame's, to the bit: the UR5 mixes frames whose
/// `::<K>` methods go through `tvdyn::dispatch` with frames near the root whose do not.
#[test]
fn frames_by_constant_index_are_those_of_every_frame() {
    use tvdyn::Kinematics;
    tvdyn_tests::check_frame_by_constant!(Ur5, 41; 0 1 2 3 4 5 6 7 8 9 10);
    tvdyn_tests::check_frame_by_constant!(Panda, 42; 0 1 2 3 4 5 6 7 8 9 10 11 12);
}

/// Each compiled model carries its joints' `<limit>`s as urdf-rs reads them from the file: the limits a
/// controller's torque clip (`Saturate`) and a planner take (the trait's constant, in the order of q).
fn check_joint_limits<const N: usize, const P0: usize, M: Model<N, P0, 0>>(file: &str) {
    let path = format!("{}/fixtures/reference/{file}", env!("CARGO_MANIFEST_DIR"));
    let robot = urdf_rs::read_file(&path).unwrap();
    for (k, name) in M::JOINT_NAMES.iter().enumerate() {
        let joint = robot.joints.iter().find(|j| j.name == *name).unwrap();
        let (l, written) = (M::JOINT_LIMITS[k], &joint.limit);
        assert_eq!(
            [l.lower, l.upper, l.velocity, l.effort],
            [
                written.lower,
                written.upper,
                written.velocity,
                written.effort
            ],
            "{file}: {name}"
        );
        assert!(
            written.effort > 0.0 && written.upper > written.lower,
            "{name}"
        );
    }
}

#[test]
fn joint_limits_are_the_urdfs() {
    check_joint_limits::<6, _, Ur5>("ur5.urdf");
    check_joint_limits::<7, _, Panda>("panda_arm.urdf");
    // a torque clip from them
    let limit = Vector::<7>::from_fn(|k, _| Panda::JOINT_LIMITS[k].effort);
    assert_eq!((limit[0], limit[6]), (87.0, 12.0));
    let travel = Panda::JOINT_LIMITS[3]; // -3.0718 to -0.0698 rad: the elbow never straightens
    assert!(travel.contains(-1.5) && travel.contains(travel.upper) && !travel.contains(0.0));
}
