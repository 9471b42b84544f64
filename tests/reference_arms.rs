//! Real arms against Pinocchio 4.1 (reference data in tests/fixtures/reference): the UR5 and the Panda,
//! unmodified, generate, compile, and agree on M, C, g, M q̈ + C q̇ + g and the standard regressor.

use serde_json::Value;
use tvdyn::{BaseParameters, Matrix, Model, Vector};
use tvdyn_tests::properties::Rng;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/ur5.urdf")]
struct Ur5;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/panda_arm.urdf")]
struct Panda;

fn reference(name: &str) -> Value {
    let path = format!("{}/fixtures/reference/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn vector<const N: usize>(v: &Value) -> Vector<N> {
    Vector::<N>::from_fn(|i, _| v[i].as_f64().unwrap())
}

fn matrix<const R: usize, const C: usize>(v: &Value) -> Matrix<R, C> {
    Matrix::<R, C>::from_fn(|i, j| v[i][j].as_f64().unwrap())
}

fn rel_err<const R: usize, const C: usize>(a: &Matrix<R, C>, b: &Matrix<R, C>) -> f64 {
    let scale = b.iter().fold(1e-12f64, |s, x| s.max(x.abs()));
    (a - b).iter().fold(0.0f64, |s, x| s.max(x.abs())) / scale
}

const FIELDS: [&str; 10] = [
    "m", "mx", "my", "mz", "ixx", "ixy", "iyy", "ixz", "iyz", "izz",
];

fn compare<const N: usize, const P0: usize, M: Model<N, P0, 0>>(
    model: &M,
    json: &str,
    bodies: &[&str],
) {
    let r = reference(json);
    assert_eq!(r["joint_names"].as_array().unwrap().len(), N);
    for (k, name) in M::JOINT_NAMES.iter().enumerate() {
        assert_eq!(r["joint_names"][k].as_str().unwrap(), *name, "joint order");
    }
    let pi = r["pi"].as_array().unwrap();
    // Our φ0 keeps the columns that are not identically zero, named body.field in Pinocchio's order.
    let column_of = |name: &str| -> usize {
        let (body, field) = name.rsplit_once('.').unwrap();
        let b = bodies
            .iter()
            .position(|x| *x == body)
            .unwrap_or_else(|| panic!("unknown body {body}"));
        10 * b + FIELDS.iter().position(|f| *f == field).unwrap()
    };
    for (k, name) in M::PHI0_NAMES.iter().enumerate() {
        let want = pi[column_of(name)].as_f64().unwrap();
        assert!(
            (M::PHI0[k] - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{json} {name}: {} vs {want}",
            M::PHI0[k]
        );
    }
    let none = Vector::<0>::zeros();
    let mut worst = [0.0f64; 5];
    for s in r["states"].as_array().unwrap() {
        let (q, qd, qdd) = (
            vector::<N>(&s["q"]),
            vector::<N>(&s["qd"]),
            vector::<N>(&s["qdd"]),
        );
        let t = model.terms(&q, &qd, &none, &none);
        let errs = [
            rel_err(&t.mass_matrix, &matrix::<N, N>(&s["M"])),
            rel_err(&t.coriolis, &matrix::<N, N>(&s["C"])),
            rel_err(&t.gravity, &vector::<N>(&s["g"])),
            rel_err(
                &(t.mass_matrix * qdd + t.coriolis * qd + t.gravity),
                &vector::<N>(&s["tau"]),
            ),
            {
                // Each kept regressor column equals Pinocchio's; every dropped one is zero there too.
                let y = model.regressor(&q, &qd, &qd, &qdd).y0;
                let yref = &s["Y"];
                let mut e = 0.0f64;
                let kept: Vec<usize> = M::PHI0_NAMES.iter().map(|n| column_of(n)).collect();
                let scale = (0..N)
                    .flat_map(|i| (0..10 * N).map(move |c| (i, c)))
                    .fold(1.0f64, |m, (i, c)| {
                        m.max(yref[i][c].as_f64().unwrap().abs())
                    });
                for c in 0..10 * N {
                    for i in 0..N {
                        let want = yref[i][c].as_f64().unwrap();
                        let got = kept.iter().position(|&k| k == c).map_or(0.0, |k| y[(i, k)]);
                        e = e.max((got - want).abs() / scale);
                    }
                }
                e
            },
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
    }
    for (what, e) in ["M", "C", "g", "M q̈ + C q̇ + g", "Y"].iter().zip(worst) {
        assert!(
            e <= 1e-9,
            "{json}: {what} differs from Pinocchio by {e:.2e} (relative)"
        );
    }
}

#[test]
fn ur5_agrees_with_pinocchio() {
    compare(
        &Ur5,
        "ur5.json",
        &[
            "shoulder_link",
            "upper_arm_link",
            "forearm_link",
            "wrist_1_link",
            "wrist_2_link",
            "wrist_3_link",
        ],
    );
}

#[test]
fn panda_agrees_with_pinocchio() {
    compare(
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

/// Base parameters (issue 4, must-show 3): Y0 φ0 = Y0_base φ0_base for any φ0, and Y0_base stacked over
/// random states has full column rank.
fn check_base<
    const N: usize,
    const P0: usize,
    const PB: usize,
    M: Model<N, P0, 0> + BaseParameters<N, P0, PB>,
>(
    model: &M,
    what: &str,
) {
    let mut rng = Rng::new(31);
    let map = model.base_map();
    let samples = 30;
    let mut stacked = nalgebra::DMatrix::<f64>::zeros(samples * N, PB);
    for s in 0..samples {
        let (q, qd, v, a): (Vector<N>, Vector<N>, Vector<N>, Vector<N>) = (
            rng.vector(3.0),
            rng.vector(2.0),
            rng.vector(2.0),
            rng.vector(5.0),
        );
        let y0 = model.regressor(&q, &qd, &v, &a).y0;
        let yb = model.base_regressor(&q, &qd, &v, &a);
        let phi: Vector<P0> = rng.vector(1.0);
        let (lhs, rhs) = (y0 * phi, yb * (map * phi));
        assert!(
            (lhs - rhs).amax() <= 1e-10 * lhs.amax().max(1.0),
            "{what}: Y0 φ0 {lhs} vs Y0_base φ0_base {rhs}"
        );
        stacked.view_mut((s * N, 0), (N, PB)).copy_from(&yb);
    }
    let sv = stacked.singular_values();
    let (max, min) = (sv.max(), sv.min());
    assert!(
        min > 1e-8 * max,
        "{what}: Y0_base is rank-deficient (σ_min/σ_max = {:e})",
        min / max
    );
    // And the standard Y0 is not: the base set is minimal.
    assert!(PB < P0, "{what}: {PB} base parameters of {P0}");
}

#[test]
fn ur5_base_parameters() {
    check_base(&Ur5, "ur5");
}

#[test]
fn panda_base_parameters() {
    check_base(&Panda, "panda");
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
    for (s, e) in r["states"]
        .as_array()
        .unwrap()
        .iter()
        .zip(out["results"].as_array().unwrap())
    {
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
