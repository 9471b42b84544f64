//! The generated dynamics against Pinocchio 4.1's (fixtures `tests/fixtures/reference/<arm>.json`, written by
//! the shared `ref_data.py`; the README beside them has the command): M, C, g, M q̈ + C q̇ + g and every column
//! of the standard regressor to 1e-9 relative, φ0 against Pinocchio's π; and the base parameters.

use serde_json::Value;
use tvdyn::{BaseParameters, Matrix, Model, Vector};

use crate::properties::Rng;

/// The fixture `tests/fixtures/reference/<name>` (e.g. `ur5.json`).
pub fn reference(name: &str) -> Value {
    let path = format!("{}/fixtures/reference/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap()
}

/// A JSON array of numbers.
pub fn vector<const N: usize>(v: &Value) -> Vector<N> {
    Vector::<N>::from_fn(|i, _| v[i].as_f64().unwrap())
}

/// A JSON array of rows.
pub fn matrix<const R: usize, const C: usize>(v: &Value) -> Matrix<R, C> {
    Matrix::<R, C>::from_fn(|i, j| v[i][j].as_f64().unwrap())
}

/// max |a − b| / max |b| (entrywise).
pub fn rel_err<const R: usize, const C: usize>(a: &Matrix<R, C>, b: &Matrix<R, C>) -> f64 {
    let scale = b.iter().fold(1e-12f64, |s, x| s.max(x.abs()));
    (a - b).iter().fold(0.0f64, |s, x| s.max(x.abs())) / scale
}

/// Pinocchio's 10 parameters of a body, in its order, under tvdyn's φ0 names (`body.field`).
const FIELDS: [&str; 10] = [
    "m", "mx", "my", "mz", "ixx", "ixy", "iyy", "ixz", "iyz", "izz",
];

/// The moving bodies of the Universal Robots arms (UR5, UR10), for [`compare_with_pinocchio`].
pub const UR_BODIES: [&str; 6] = [
    "shoulder_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_1_link",
    "wrist_2_link",
    "wrist_3_link",
];

/// The largest relative differences from Pinocchio over the fixture's states.
#[derive(Clone, Copy, Debug)]
pub struct Agreement {
    /// M, relative to max |M|.
    pub mass_matrix: f64,
    /// C, relative to max |C|.
    pub coriolis: f64,
    /// g, relative to max |g|.
    pub gravity: f64,
    /// M q̈ + C q̇ + g against rnea's τ, relative to max |τ|.
    pub torque: f64,
    /// Every standard regressor column (the dropped ones are zero in Pinocchio's too), relative to
    /// max(1, max |Y|).
    pub regressor: f64,
    /// The same of `torque_regressor(q, q̇, q̈)`, which is what Pinocchio's regressor computes.
    pub torque_regressor: f64,
    /// The generated `inverse_dynamics(q, q̇, q̇, q̈)` against Pinocchio's rnea, relative as M's.
    pub inverse_dynamics: f64,
    /// The generated `joint_torques(q, q̇, q̈)` against the same.
    pub joint_torques: f64,
    /// φ0 against Pinocchio's π, relative to max(1, |π_k|).
    pub phi0: f64,
}

/// `model` against the Pinocchio fixture `json`, asserting every figure of [`Agreement`] ≤ 1e-9 (φ0 ≤
/// 1e-12). `bodies` are Pinocchio's moving bodies in chain order, by the URDF child link of their joint (links
/// on fixed joints are lumped into them, in tvdyn as in Pinocchio): the φ0 name `body.field` is π's column
/// 10·(index of body) + (index of field).
pub fn compare_with_pinocchio<const N: usize, const P0: usize, M: Model<N, P0, 0>>(
    model: &M,
    json: &str,
    bodies: &[&str],
) -> Agreement {
    let r = reference(json);
    assert_eq!(r["joint_names"].as_array().unwrap().len(), N);
    for (k, name) in M::JOINT_NAMES.iter().enumerate() {
        assert_eq!(r["joint_names"][k].as_str().unwrap(), *name, "joint order");
    }
    assert_eq!(bodies.len(), N, "{json}: one body a joint");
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
    let mut phi0 = 0.0f64;
    for (k, name) in M::PHI0_NAMES.iter().enumerate() {
        let want = pi[column_of(name)].as_f64().unwrap();
        let e = (M::PHI0[k] - want).abs() / want.abs().max(1.0);
        assert!(e <= 1e-12, "{json} {name}: {} vs {want}", M::PHI0[k]);
        phi0 = phi0.max(e);
    }
    let kept: Vec<usize> = M::PHI0_NAMES.iter().map(|n| column_of(n)).collect();
    let none = Vector::<0>::zeros();
    let mut worst = [0.0f64; 8];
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
            regressor_err(&model.regressor(&q, &qd, &qd, &qdd).y0, &s["Y"], &kept),
            regressor_err(&model.torque_regressor(&q, &qd, &qdd).y0, &s["Y"], &kept),
            rel_err(
                &model.inverse_dynamics(&q, &qd, &qd, &qdd, &none, &none),
                &vector::<N>(&s["tau"]),
            ),
            rel_err(
                &model.joint_torques(&q, &qd, &qdd, &none, &none),
                &vector::<N>(&s["tau"]),
            ),
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
    }
    let what = [
        "M",
        "C",
        "g",
        "M q̈ + C q̇ + g",
        "Y",
        "torque_regressor's Y",
        "inverse_dynamics",
        "joint_torques",
    ];
    for (what, e) in what.iter().zip(worst) {
        assert!(
            e <= 1e-9,
            "{json}: {what} differs from Pinocchio by {e:.2e} (relative)"
        );
    }
    Agreement {
        mass_matrix: worst[0],
        coriolis: worst[1],
        gravity: worst[2],
        torque: worst[3],
        regressor: worst[4],
        torque_regressor: worst[5],
        inverse_dynamics: worst[6],
        joint_torques: worst[7],
        phi0,
    }
}

/// Each kept column of `y` against Pinocchio's regressor `yref` (n × 10n), every dropped one against zero,
/// relative to max(1, max |Y|).
fn regressor_err<const N: usize, const P0: usize>(
    y: &Matrix<N, P0>,
    yref: &Value,
    kept: &[usize],
) -> f64 {
    let scale = (0..N)
        .flat_map(|i| (0..10 * N).map(move |c| (i, c)))
        .fold(1.0f64, |m, (i, c)| {
            m.max(yref[i][c].as_f64().unwrap().abs())
        });
    let mut e = 0.0f64;
    for c in 0..10 * N {
        for i in 0..N {
            let want = yref[i][c].as_f64().unwrap();
            let got = kept.iter().position(|&k| k == c).map_or(0.0, |k| y[(i, k)]);
            e = e.max((got - want).abs() / scale);
        }
    }
    e
}

/// Base parameters (issue 4, must-show 3): Y0 φ0 = Y0_base φ0_base for any φ0 to 1e-10 relative, and
/// Y0_base stacked over random states has full column rank.
pub fn check_base<
    const N: usize,
    const P0: usize,
    const PB: usize,
    M: Model<N, P0, 0> + BaseParameters<N, P0, PB>,
>(
    model: &M,
    what: &str,
) {
    check_base_within(model, what, 1e-10);
}

/// [`check_base`] with Y0 φ0 = Y0_base φ0_base to `tolerance` relative: for a robot whose columns of Y0
/// are dependent but for effects below the generator's rank tolerance (1e-9 of the largest pivot), which
/// it counts as dependences (`tvdyn_codegen::base`), so that the identity holds to about that tolerance
/// and not to rounding.
pub fn check_base_within<
    const N: usize,
    const P0: usize,
    const PB: usize,
    M: Model<N, P0, 0> + BaseParameters<N, P0, PB>,
>(
    model: &M,
    what: &str,
    tolerance: f64,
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
            (lhs - rhs).amax() <= tolerance * lhs.amax().max(1.0),
            "{what}: Y0 φ0 {lhs} vs Y0_base φ0_base {rhs}"
        );
        stacked.view_mut((s * N, 0), (N, PB)).copy_from(&yb);
    }
    // back from base parameters: every standard parameter 1.2 times the URDF's (a body 1.2 times as dense)
    // has the base parameters BASE_MAP φ_true; the φ0 nearest the URDF's with them holds them, moves less
    // than φ_true did, and gives the same Y0 φ0
    let urdf = Vector::<P0>::from(M::PHI0);
    let phi_true = urdf * 1.2;
    let base = map * phi_true;
    let phi = model.phi0_nearest(&urdf, &base).expect("finite");
    assert!(
        (map * phi - base).amax() <= 1e-12 * base.amax(),
        "{what}: BASE_MAP φ0"
    );
    assert!(
        (phi - urdf).norm() <= (phi_true - urdf).norm() * (1.0 + 1e-12),
        "{what}: nearest"
    );
    let (q, qd, a): (Vector<N>, Vector<N>, Vector<N>) =
        (rng.vector(3.0), rng.vector(2.0), rng.vector(5.0));
    let y0 = model.regressor(&q, &qd, &qd, &a).y0;
    let (lhs, rhs) = (y0 * phi, y0 * phi_true);
    assert!(
        (lhs - rhs).amax() <= tolerance * rhs.amax().max(1.0),
        "{what}: Y0 φ0 {lhs} vs {rhs}"
    );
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
