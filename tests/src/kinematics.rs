//! The generated kinematics, energies and forward dynamics against Pinocchio 4.1's (fixtures in
//! `tests/fixtures/reference/kinematics`, written by `tools/kinematics_reference.py`): every link's frame
//! (forwardKinematics + updateFramePlacements), its Jacobian (getFrameJacobian, LOCAL_WORLD_ALIGNED) and bias
//! J̇ q̇ (getFrameClassicalAcceleration at q̈ = 0), the centre of mass and its Jacobian, both energies and aba,
//! to 1e-9 relative; and J̇ q̇ against finite differences of J q̇ along the motion.

use serde_json::Value;
use tvdyn::{Kinematics, Matrix, Model, Vector};

/// The fixture of `name` (e.g. `ur5`).
pub fn fixture(name: &str) -> Value {
    let path = format!(
        "{}/fixtures/reference/kinematics/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap()
}

fn vector<const K: usize>(v: &Value) -> Vector<K> {
    Vector::<K>::from_fn(|i, _| v[i].as_f64().unwrap())
}

fn matrix<const R: usize, const C: usize>(v: &Value) -> Matrix<R, C> {
    Matrix::<R, C>::from_fn(|i, j| v[i][j].as_f64().unwrap())
}

/// Asserts `|got − want| ≤ 1e-9 · max(1, |want|)` entrywise.
fn close<const R: usize, const C: usize>(got: &Matrix<R, C>, want: &Matrix<R, C>, what: &str) {
    let scale = want.iter().fold(1.0f64, |s, x| s.max(x.abs()));
    let err = (got - want).amax();
    assert!(
        err <= 1e-9 * scale,
        "{what}: error {err:.3e} (scale {scale:.3e})\n got {got}\n want {want}"
    );
}

/// The strings of a fixture's list (its links, its joints).
fn names(list: &Value) -> Vec<&str> {
    list.as_array()
        .unwrap()
        .iter()
        .map(|l| l.as_str().unwrap())
        .collect()
}

/// Every state of fixture `name` against `model` at its nominal φ1 (what Pinocchio reads from the URDF)
/// with zero rates.
pub fn check_against_pinocchio<
    const N: usize,
    const P0: usize,
    const P1: usize,
    const NF: usize,
    M,
>(
    model: &M,
    name: &str,
) where
    M: Model<N, P0, P1> + Kinematics<N, P1, NF>,
{
    let r = fixture(name);
    let links = names(&r["links"]);
    assert_eq!(
        links,
        M::FRAME_NAMES.to_vec(),
        "{name}: a frame for every link, in file order"
    );
    assert_eq!(names(&r["joints"]), M::JOINT_NAMES.to_vec());
    let states = r["states"].as_array().unwrap();
    assert!(states.len() >= 20);
    for (s, state) in states.iter().enumerate() {
        let at = |what: &str| format!("{name} state {s}: {what}");
        let q = vector::<N>(&state["q"]);
        let qd = vector::<N>(&state["qd"]);
        for (k, link) in links.iter().enumerate() {
            check_frame(model, (&q, &qd), k, &state["frames"][link], &|w| {
                at(&format!("{link} {w}"))
            });
        }
        check_mass_terms(model, state, &at);
    }
}

/// Frame `k`'s pose, Jacobian and J̇ q̇ at (q, q̇) against the fixture's `want`.
fn check_frame<const N: usize, const P1: usize, const NF: usize, M: Kinematics<N, P1, NF>>(
    model: &M,
    (q, qd): (&Vector<N>, &Vector<N>),
    k: usize,
    want: &Value,
    at: &dyn Fn(&str) -> String,
) {
    let pose = model.frame_pose_at(q, k).unwrap();
    close(
        &pose.position,
        &vector::<3>(&want["position"]),
        &at("position"),
    );
    close(
        &pose.rotation,
        &matrix::<3, 3>(&want["rotation"]),
        &at("rotation"),
    );
    let jac = model.frame_jacobian_at(q, k).unwrap();
    close(&jac, &matrix::<6, N>(&want["jacobian"]), &at("Jacobian"));
    let bias = model.frame_bias_at(q, qd, k).unwrap();
    close(&bias, &vector::<6>(&want["bias"]), &at("J̇ q̇"));
}

/// The centre of mass and its Jacobian, T, V and q̈ (aba) of one fixture state, at the nominal φ1 and
/// zero rates.
fn check_mass_terms<const N: usize, const P0: usize, const P1: usize, const NF: usize, M>(
    model: &M,
    state: &Value,
    at: &dyn Fn(&str) -> String,
) where
    M: Model<N, P0, P1> + Kinematics<N, P1, NF>,
{
    let (q, qd, tau) = (
        vector::<N>(&state["q"]),
        vector::<N>(&state["qd"]),
        vector::<N>(&state["tau"]),
    );
    let (phi1, phi2) = (model.phi1_nominal(), Vector::<P1>::zeros());
    let com = model.center_of_mass(&q, &phi1);
    close(
        &com.position,
        &vector::<3>(&state["com"]),
        &at("centre of mass"),
    );
    let com_jacobian = matrix::<3, N>(&state["com_jacobian"]);
    close(&com.jacobian, &com_jacobian, &at("its Jacobian"));
    let scalar = |x: f64| Vector::<1>::new(x);
    let want_t = state["kinetic_energy"].as_f64().unwrap();
    let t = model.kinetic_energy(&q, &qd, &phi1);
    close(&scalar(t), &scalar(want_t), &at("T"));
    let want_v = state["potential_energy"].as_f64().unwrap();
    let v = model.potential_energy(&q, &phi1);
    close(&scalar(v), &scalar(want_v), &at("V"));
    // Where a joint moves no mass M is singular: Pinocchio's aba has no solution (the fixture's q̈ is
    // null), and forward dynamics must say so rather than return one.
    let qdd = model.forward_dynamics(&q, &qd, &tau, &phi1, &phi2);
    if state["qdd"].is_null() {
        assert_eq!(qdd, None, "{}", at("q̈ where M is singular"));
    } else {
        let qdd = qdd.expect("M is positive definite");
        close(&qdd, &vector::<N>(&state["qdd"]), &at("q̈ (aba)"));
    }
}

/// J̇ q̇ of every frame against a central difference of J(q) q̇ along q + q̇ h, at seeded states.
pub fn check_bias_by_differences<const N: usize, const P1: usize, const NF: usize, M>(
    model: &M,
    seed: u64,
) where
    M: Kinematics<N, P1, NF>,
{
    let mut rng = crate::properties::Rng::new(seed);
    for _ in 0..20 {
        let (q, qd): (Vector<N>, Vector<N>) = (rng.vector(3.0), rng.vector(2.0));
        let h = 1e-5;
        let (plus, minus) = (
            model.frame_jacobians(&(q + qd * h)),
            model.frame_jacobians(&(q - qd * h)),
        );
        for k in 0..NF {
            let fd = (plus[k] * qd - minus[k] * qd) / (2.0 * h);
            let bias = model.frame_bias_at(&q, &qd, k).unwrap();
            let scale = fd.amax().max(1.0);
            assert!(
                (bias - fd).amax() <= 1e-7 * scale,
                "frame {} J̇ q̇ {bias} vs differences {fd}",
                M::FRAME_NAMES[k]
            );
        }
    }
}

/// Frame `K` by constant index, `frame_pose::<K>`, `frame_jacobian::<K>` and `frame_bias::<K>`, is frame K of
/// `frame_poses`, `frame_jacobians` and `frame_biases` to the bit, on 20 seeded states: the generated code
/// has one body per quantity, and the `::<K>` methods keep frame K's part of it (in a kernel of their own,
/// through `tvdyn::dispatch` or not, frame by frame). The caller names every `K` of the model, in order:
/// `frames` is checked to be `0..NF`.
pub fn check_frame_by_constant<const N: usize, const P1: usize, const NF: usize, M>(
    model: &M,
    seed: u64,
    frames: &[usize],
    by_constant: impl Fn(&M, &Vector<N>, &Vector<N>, usize) -> (tvdyn::Pose, Matrix<6, N>, Vector<6>),
) where
    M: Kinematics<N, P1, NF>,
{
    assert_eq!(frames, (0..NF).collect::<Vec<_>>(), "every frame, in order");
    let mut rng = crate::properties::Rng::new(seed);
    for _ in 0..20 {
        let (q, qd): (Vector<N>, Vector<N>) = (rng.vector(3.0), rng.vector(2.0));
        let (poses, jacobians, biases) = (
            model.frame_poses(&q),
            model.frame_jacobians(&q),
            model.frame_biases(&q, &qd),
        );
        for &k in frames {
            let (pose, jacobian, bias) = by_constant(model, &q, &qd, k);
            let name = M::FRAME_NAMES[k];
            assert_eq!(pose, poses[k], "frame {name}: frame_pose::<{k}>");
            assert_eq!(
                jacobian, jacobians[k],
                "frame {name}: frame_jacobian::<{k}>"
            );
            assert_eq!(bias, biases[k], "frame {name}: frame_bias::<{k}>");
            assert_eq!(model.frame_pose_at(&q, k), Some(pose));
        }
        assert_eq!(model.frame_pose_at(&q, NF), None);
    }
}

/// `check_frame_by_constant(&model, seed, 0 1 2 …)`: the closure calling the `::<K>` methods for each
/// literal K listed.
#[macro_export]
macro_rules! check_frame_by_constant {
    ($model:expr, $seed:expr; $($k:literal)*) => {
        $crate::kinematics::check_frame_by_constant(&$model, $seed, &[$($k),*], |m, q, qd, k| match k {
            $($k => (m.frame_pose::<$k>(q), m.frame_jacobian::<$k>(q), m.frame_bias::<$k>(q, qd)),)*
            _ => unreachable!("frame {k} is not listed"),
        })
    };
}
