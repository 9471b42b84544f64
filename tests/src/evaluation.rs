//! The compiled generated code against the library's own evaluation of the symbolic model (issue 2,
//! must-show 4): every term and every frame's kinematics at seeded states.

use tvdyn::{Kinematics, Matrix, Model, Vector};
use tvdyn_codegen::eval::{Evaluation, Evaluator, State};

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
    compare_text_with(
        model,
        urdf,
        text,
        tvdyn_codegen::Options::default(),
        seed,
        samples,
    );
}

/// [`compare_text`] with the model derived under `options` (their gravity replaced by `model`'s): the
/// opt-ins a derive states.
pub fn compare_text_with<const N: usize, const P0: usize, const P1: usize, const NF: usize, M>(
    model: &M,
    urdf: &str,
    text: &str,
    options: tvdyn_codegen::Options,
    seed: u64,
    samples: usize,
) where
    M: Model<N, P0, P1> + Kinematics<N, P1, NF>,
{
    let options = options.with_gravity(M::GRAVITY);
    let symbolic = tvdyn_codegen::load(urdf, text, &options).unwrap();
    let names = |ps: &[tvdyn_codegen::dynamics::Parameter]| {
        ps.iter().map(|p| p.name.clone()).collect::<Vec<_>>()
    };
    assert_eq!(names(&symbolic.phi0), M::PHI0_NAMES.to_vec());
    assert_eq!(names(&symbolic.phi1), M::PHI1_NAMES.to_vec());
    assert_eq!(symbolic.joints, M::JOINT_NAMES.to_vec());
    let evaluator = Evaluator::new(&symbolic);
    let mut rng = Rng::new(seed);
    let same = Same { urdf };
    for _ in 0..samples {
        let s = Sample::<N, P1>::draw(&mut rng, &M::PHI1_NOMINAL);
        let e = evaluator.eval(&s.state()).unwrap();
        compare_dynamics(model, &s, &e, &same);
        compare_regressors(model, &s, &e, &same);
        compare_kinematics(model, &s, &e, &same);
    }
}

/// A seeded state: q, q̇, v within ±2, a within ±5, φ1 a multiple of the nominal in [0.5, 2], φ2 within
/// ±1, τ within ±10.
struct Sample<const N: usize, const P1: usize> {
    q: Vector<N>,
    qd: Vector<N>,
    v: Vector<N>,
    a: Vector<N>,
    phi1: Vector<P1>,
    phi2: Vector<P1>,
    tau: Vector<N>,
}

impl<const N: usize, const P1: usize> Sample<N, P1> {
    fn draw(rng: &mut Rng, nominal: &[f64; P1]) -> Self {
        let (q, qd, v, a) = (
            rng.vector(2.0),
            rng.vector(2.0),
            rng.vector(2.0),
            rng.vector(5.0),
        );
        let phi1 = Vector::from(*nominal) * rng.uniform(0.5, 2.0);
        let phi2 = rng.vector(1.0);
        let tau = rng.vector(10.0);
        Sample {
            q,
            qd,
            v,
            a,
            phi1,
            phi2,
            tau,
        }
    }

    /// The state as the evaluator takes it.
    fn state(&self) -> State {
        let list = |x: &[f64]| x.to_vec();
        State {
            q: list(self.q.as_slice()),
            qd: list(self.qd.as_slice()),
            v: list(self.v.as_slice()),
            a: list(self.a.as_slice()),
            tau: list(self.tau.as_slice()),
            phi1: list(self.phi1.as_slice()),
            phi2: list(self.phi2.as_slice()),
        }
    }
}

/// The assertion: compiled against evaluated, within 1e-12 of the evaluated block's largest entry (or 1).
struct Same<'a> {
    urdf: &'a str,
}

impl Same<'_> {
    fn check<const R: usize, const C: usize>(&self, got: &Matrix<R, C>, want: &[f64], what: &str) {
        let got = row_major(got);
        assert_eq!(got.len(), want.len(), "{} {what}: entries", self.urdf);
        let scale = want.iter().fold(1.0f64, |s, x| s.max(x.abs()));
        for (k, (g, w)) in got.iter().zip(want).enumerate() {
            assert!(
                (g - w).abs() <= 1e-12 * scale,
                "{} {what}[{k}]: compiled {g} vs evaluated {w}",
                self.urdf
            );
        }
    }

    fn scalar(&self, got: f64, want: &[f64], what: &str) {
        self.check(&Matrix::<1, 1>::new(got), want, what);
    }
}

/// A matrix's entries row by row, as the evaluator lists them.
fn row_major<const R: usize, const C: usize>(m: &Matrix<R, C>) -> Vec<f64> {
    (0..R)
        .flat_map(|i| (0..C).map(move |j| m[(i, j)]))
        .collect()
}

/// M, C, F, g, τ, T, Q and q̈.
fn compare_dynamics<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    s: &Sample<N, P1>,
    e: &Evaluation,
    same: &Same<'_>,
) {
    let (q, qd, phi1, phi2) = (&s.q, &s.qd, &s.phi1, &s.phi2);
    same.check(&model.mass_matrix(q, phi1), &e["M"], "M");
    same.check(&model.coriolis(q, qd, phi1), &e["C"], "C");
    same.check(&model.mass_rate_term(q, phi2), &e["F"], "F");
    same.check(&model.gravity(q, phi1), &e["g"], "g");
    let tau = model.inverse_dynamics(q, qd, &s.v, &s.a, phi1, phi2);
    same.check(&tau, &e["tau"], "tau");
    let torques = model.joint_torques(q, qd, &s.a, phi1, phi2);
    same.check(&torques, &e["tau_motion"], "tau_motion");
    same.scalar(model.kinetic_energy(q, qd, phi1), &e["kinetic_energy"], "T");
    same.check(&model.flux_force(q, phi2), &e["Q"], "Q");
    let qdd = model
        .forward_dynamics(q, qd, &s.tau, phi1, phi2)
        .expect("M is positive definite at a physical φ1");
    same.check(&qdd, &e["qdd"], "qdd");
}

/// Y0, Y1, Y2 at (q, q̇, v, a) and the torque regressor's at v = q̇.
fn compare_regressors<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    s: &Sample<N, P1>,
    e: &Evaluation,
    same: &Same<'_>,
) {
    let y = model.regressor(&s.q, &s.qd, &s.v, &s.a);
    same.check(&y.y0, &e["Y0"], "Y0");
    same.check(&y.y1, &e["Y1"], "Y1");
    same.check(&y.y2, &e["Y2"], "Y2");
    let yt = model.torque_regressor(&s.q, &s.qd, &s.a);
    same.check(&yt.y0, &e["Y0_torque"], "Y0_torque");
    same.check(&yt.y1, &e["Y1_torque"], "Y1_torque");
    same.check(&yt.y2, &e["Y2_torque"], "Y2_torque");
}

/// V, the centre of mass and its Jacobian, and every frame's pose, Jacobian and J̇ q̇, each by the method
/// for one frame and in the method for all.
fn compare_kinematics<
    const N: usize,
    const P1: usize,
    const NF: usize,
    M: Kinematics<N, P1, NF>,
>(
    model: &M,
    s: &Sample<N, P1>,
    e: &Evaluation,
    same: &Same<'_>,
) {
    let (q, qd) = (&s.q, &s.qd);
    same.scalar(
        model.potential_energy(q, &s.phi1),
        &e["potential_energy"],
        "V",
    );
    let com = model.center_of_mass(q, &s.phi1);
    same.check(&com.position, &e["com"], "com");
    same.check(&com.jacobian, &e["com_jacobian"], "com J");
    let poses = model.frame_poses(q);
    let jacobians = model.frame_jacobians(q);
    let biases = model.frame_biases(q, qd);
    let frames = e.frames();
    assert_eq!(
        frames.len(),
        NF,
        "the evaluator's frames against the compiled code's"
    );
    for (k, f) in frames.iter().enumerate() {
        assert_eq!(M::FRAME_NAMES[k], f.link);
        let pose = model.frame_pose_at(q, k).unwrap();
        assert_eq!(pose, poses[k], "{} pose: one frame or all", f.link);
        same.check(&pose.position, &f.position, "position");
        same.check(&pose.rotation, &f.rotation, "rotation");
        let jac = model.frame_jacobian_at(q, k).unwrap();
        assert_eq!(jac, jacobians[k], "{} Jacobian: one frame or all", f.link);
        same.check(&jac, &f.jacobian, "jacobian");
        let bias = model.frame_bias_at(q, qd, k).unwrap();
        assert_eq!(bias, biases[k], "{} J̇ q̇: one frame or all", f.link);
        same.check(&bias, &f.bias, "bias");
    }
    assert!(model.frame_pose_at(q, NF).is_none());
}
