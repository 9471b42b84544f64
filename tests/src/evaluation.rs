//! The compiled generated code against the library's own evaluation of the symbolic model (issue 2,
//! must-show 4): every term and every frame's kinematics at seeded states.

use tvdyn::{Kinematics, Model, Vector};
use tvdyn_codegen::eval::{Evaluator, State};

use crate::properties::Rng;

/// Every term of `model` at `samples` seeded states equals, within 1e-12 of each block's largest entry,
/// the evaluation of the model derived again from `urdf` (a path from the workspace's root).
pub fn compare<const N: usize, const P0: usize, const P1: usize, const NF: usize, M>(
    model: &M,
    urdf: &str,
    seed: u64,
    samples: usize,
) where
    M: Model<N, P0, P1> + Kinematics<N, P1, NF>,
{
    let path = format!("{}/../{urdf}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    compare_text(model, urdf, &text, seed, samples);
}

/// [`compare`] against the model derived from the URDF `text` (named `urdf` in messages), with the default
/// options but `model`'s gravity.
pub fn compare_text<const N: usize, const P0: usize, const P1: usize, const NF: usize, M>(
    model: &M,
    urdf: &str,
    text: &str,
    seed: u64,
    samples: usize,
) where
    M: Model<N, P0, P1> + Kinematics<N, P1, NF>,
{
    let options = tvdyn_codegen::Options::default().with_gravity(M::GRAVITY);
    let symbolic = tvdyn_codegen::load(urdf, text, &options).unwrap();
    let names = |ps: &[tvdyn_codegen::dynamics::Parameter]| {
        ps.iter().map(|p| p.name.clone()).collect::<Vec<_>>()
    };
    assert_eq!(names(&symbolic.phi0), M::PHI0_NAMES.to_vec());
    assert_eq!(names(&symbolic.phi1), M::PHI1_NAMES.to_vec());
    assert_eq!(symbolic.joints, M::JOINT_NAMES.to_vec());
    let evaluator = Evaluator::new(&symbolic);
    let mut rng = Rng::new(seed);
    for _ in 0..samples {
        let (q, qd, v, a): (Vector<N>, Vector<N>, Vector<N>, Vector<N>) = (
            rng.vector(2.0),
            rng.vector(2.0),
            rng.vector(2.0),
            rng.vector(5.0),
        );
        let phi1: Vector<P1> = Vector::from(M::PHI1_NOMINAL) * rng.uniform(0.5, 2.0);
        let phi2: Vector<P1> = rng.vector(1.0);
        let tau: Vector<N> = rng.vector(10.0);
        let e = evaluator
            .eval(&State {
                q: q.iter().copied().collect(),
                qd: qd.iter().copied().collect(),
                v: v.iter().copied().collect(),
                a: a.iter().copied().collect(),
                tau: tau.iter().copied().collect(),
                phi1: phi1.iter().copied().collect(),
                phi2: phi2.iter().copied().collect(),
            })
            .unwrap();
        let row_major = |m: &dyn Fn(usize, usize) -> f64, r: usize, c: usize| -> Vec<f64> {
            (0..r)
                .flat_map(|i| (0..c).map(move |j| (i, j)))
                .map(|(i, j)| m(i, j))
                .collect()
        };
        let same = |got: Vec<f64>, want: &[f64], what: &str| {
            let scale = want.iter().fold(1.0f64, |s, x| s.max(x.abs()));
            for (k, (g, w)) in got.iter().zip(want).enumerate() {
                assert!(
                    (g - w).abs() <= 1e-12 * scale,
                    "{urdf} {what}[{k}]: compiled {g} vs evaluated {w}"
                );
            }
        };
        let m = model.mass_matrix(&q, &phi1);
        same(row_major(&|i, j| m[(i, j)], N, N), &e["M"], "M");
        let c = model.coriolis(&q, &qd, &phi1);
        same(row_major(&|i, j| c[(i, j)], N, N), &e["C"], "C");
        let f = model.mass_rate_term(&q, &phi2);
        same(row_major(&|i, j| f[(i, j)], N, N), &e["F"], "F");
        same(
            model.gravity(&q, &phi1).iter().copied().collect(),
            &e["g"],
            "g",
        );
        let y = model.regressor(&q, &qd, &v, &a);
        same(row_major(&|i, j| y.y0[(i, j)], N, P0), &e["Y0"], "Y0");
        same(row_major(&|i, j| y.y1[(i, j)], N, P1), &e["Y1"], "Y1");
        same(row_major(&|i, j| y.y2[(i, j)], N, P1), &e["Y2"], "Y2");
        let yt = model.torque_regressor(&q, &qd, &a);
        same(
            row_major(&|i, j| yt.y0[(i, j)], N, P0),
            &e["Y0_torque"],
            "Y0_torque",
        );
        same(
            row_major(&|i, j| yt.y1[(i, j)], N, P1),
            &e["Y1_torque"],
            "Y1_torque",
        );
        same(
            row_major(&|i, j| yt.y2[(i, j)], N, P1),
            &e["Y2_torque"],
            "Y2_torque",
        );
        same(
            model
                .inverse_dynamics(&q, &qd, &v, &a, &phi1, &phi2)
                .iter()
                .copied()
                .collect(),
            &e["tau"],
            "tau",
        );
        same(
            vec![model.kinetic_energy(&q, &qd, &phi1)],
            &e["kinetic_energy"],
            "T",
        );
        let flux = model.flux_force(&q, &phi2);
        same(flux.iter().copied().collect(), &e["Q"], "Q");
        let qdd = model
            .forward_dynamics(&q, &qd, &tau, &phi1, &phi2)
            .expect("M is positive definite at a physical φ1");
        same(qdd.iter().copied().collect(), &e["qdd"], "qdd");
        same(
            vec![model.potential_energy(&q, &phi1)],
            &e["potential_energy"],
            "V",
        );
        let com = model.center_of_mass(&q, &phi1);
        same(com.position.iter().copied().collect(), &e["com"], "com");
        let cj = com.jacobian;
        same(
            row_major(&|i, j| cj[(i, j)], 3, N),
            &e["com_jacobian"],
            "com J",
        );
        let poses = model.frame_poses(&q);
        let jacobians = model.frame_jacobians(&q);
        let biases = model.frame_biases(&q, &qd);
        for (k, f) in e.frames().iter().enumerate() {
            assert_eq!(M::FRAME_NAMES[k], f.link);
            let pose = model.frame_pose_at(&q, k).unwrap();
            assert_eq!(pose, poses[k], "{} pose: one frame or all", f.link);
            same(
                pose.position.iter().copied().collect(),
                &f.position,
                "position",
            );
            let r = pose.rotation;
            same(row_major(&|i, j| r[(i, j)], 3, 3), &f.rotation, "rotation");
            let jac = model.frame_jacobian_at(&q, k).unwrap();
            assert_eq!(jac, jacobians[k], "{} Jacobian: one frame or all", f.link);
            same(
                row_major(&|i, j| jac[(i, j)], 6, N),
                &f.jacobian,
                "jacobian",
            );
            let bias = model.frame_bias_at(&q, &qd, k).unwrap();
            assert_eq!(bias, biases[k], "{} J̇ q̇: one frame or all", f.link);
            same(bias.iter().copied().collect(), &f.bias, "bias");
        }
        assert!(model.frame_pose_at(&q, NF).is_none());
    }
}
