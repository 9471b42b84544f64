//! Seeded property checks that any generated model must pass: the identities of chapter 2 (Properties 1,
//! 3, 4), each checked against something computed independently of the code under test.

use tvdyn::{Matrix, Model, Vector};
use tvdyn_codegen::SplitMix64;

/// A seeded generator of test inputs.
#[derive(Debug)]
pub struct Rng(SplitMix64);

impl Rng {
    /// Seeded.
    pub fn new(seed: u64) -> Self {
        Rng(SplitMix64::new(seed))
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0.uniform(lo, hi)
    }
    /// A vector uniform in [−r, r)ᴺ.
    pub fn vector<const K: usize>(&mut self, r: f64) -> Vector<K> {
        Vector::<K>::from_fn(|_, _| self.uniform(-r, r))
    }
}

/// Largest |entry|.
pub fn max_abs<const R: usize, const C: usize>(m: &Matrix<R, C>) -> f64 {
    m.iter().fold(0.0, |a, x| a.max(x.abs()))
}

/// Asserts `|a − b| ≤ tol · max(scale, 1e-300)` entrywise, with a message naming `what`.
pub fn assert_close<const R: usize, const C: usize>(
    a: &Matrix<R, C>,
    b: &Matrix<R, C>,
    tol: f64,
    scale: f64,
    what: &str,
) {
    let err = max_abs(&(a - b));
    assert!(
        err <= tol * scale.max(1e-300),
        "{what}: max error {err:.3e} > {tol:.0e} × {scale:.3e}\n got {a}\n want {b}"
    );
}

/// A physically plausible φ1: every time-varying parameter scaled from its nominal value by one factor in
/// [0.5, 2] (a positive multiple of a physical body is physical).
pub fn plausible_phi1<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    rng: &mut Rng,
) -> Vector<P1> {
    let s = rng.uniform(0.5, 2.0);
    Vector::from(M::PHI1_NOMINAL) * s
}

/// Rates of φ1 of the size of the nominal values per second.
pub fn plausible_phi2<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    rng: &mut Rng,
) -> Vector<P1> {
    Vector::<P1>::from_fn(|i, _| M::PHI1_NOMINAL[i] * rng.uniform(-1.0, 1.0))
}

/// Property 1: M symmetric and positive definite; where the joints `still` move no mass, their rows and
/// columns exactly zero (nothing they move has inertia) and M positive definite on the others.
fn check_positive_definite<const N: usize>(m: &Matrix<N, N>, still: &[usize], at: &str) {
    assert_eq!(*m, m.transpose(), "M is not symmetric at {at}");
    let mut moving = Vec::new();
    for j in 0..N {
        if still.contains(&j) {
            assert!(
                m.row(j).iter().chain(m.column(j).iter()).all(|x| *x == 0.0),
                "joint {j} moves no mass, but its row or column of M is not zero at {at}:\n{m}"
            );
        } else {
            moving.push(j);
        }
    }
    let k = moving.len();
    let reduced = tvdyn::nalgebra::DMatrix::from_fn(k, k, |r, c| m[(moving[r], moving[c])]);
    assert!(
        reduced.cholesky().is_some(),
        "M is not positive definite on the joints {moving:?} at {at}:\n{m}"
    );
}

/// ∂M/∂q_i at fixed φ1 by a fourth-order central difference.
fn dm_dq<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    q: &Vector<N>,
    phi1: &Vector<P1>,
    i: usize,
) -> Matrix<N, N> {
    let h = 1e-3;
    let at = |d: f64| {
        let mut qq = *q;
        qq[i] += d;
        model.mass_matrix(&qq, phi1)
    };
    (at(-2.0 * h) - at(2.0 * h) + (at(h) - at(-h)) * 8.0) / (12.0 * h)
}

/// What [`check_model`] found out about the flux of each time-varying parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluxFound<const P1: usize> {
    /// Whether φ2ᵢ enters F: `F(eᵢ) = ∂M/∂φ1ᵢ` (matter at rest in the world), else `F(eᵢ) = 0` (comoving or
    /// jet: the matter carries its momentum).
    pub in_f: [bool; P1],
    /// Whether φ2ᵢ pushes: `Q(eᵢ) ≠ 0` (the mass rate of a jet).
    pub in_q: [bool; P1],
}

/// Runs every property on `samples` seeded random states. `q_range` bounds |q| (radians or metres).
///
/// F_all = Σ ∂M/∂φ1ᵢ φ2ᵢ over every parameter is M(q, φ2) − M(q, 0) (M is affine in φ1): the identities of
/// Ṁ hold with it, whatever the flux; the model's F is its part over the parameters whose matter joins and
/// leaves at rest, which this finds out parameter by parameter (and returns, with the jets).
pub fn check_model<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    seed: u64,
    samples: usize,
    q_range: f64,
) -> FluxFound<P1> {
    check_model_with_joints_moving_no_mass(model, seed, samples, q_range, &[])
}

/// [`check_model`] for an arm on which the joints `still` move no mass (a last link without `<inertial>`,
/// as on Kinova's Gen3 lite): their rows and columns of M are exactly zero and the rest of M is positive
/// definite (Property 1 on the joints that move mass), and forward dynamics returns `None`, since M q̈ = …
/// has no unique solution. Every other property holds as stated.
pub fn check_model_with_joints_moving_no_mass<
    const N: usize,
    const P0: usize,
    const P1: usize,
    M: Model<N, P0, P1>,
>(
    model: &M,
    seed: u64,
    samples: usize,
    q_range: f64,
    still: &[usize],
) -> FluxFound<P1> {
    let mut rng = Rng::new(seed);
    let mut f_seen = 0.0f64;
    let mut found = FluxFound {
        in_f: [false; P1],
        in_q: [false; P1],
    };
    let mut out_of_f = [false; P1];
    for _ in 0..samples {
        let q: Vector<N> = rng.vector(q_range);
        let qd: Vector<N> = rng.vector(2.0);
        let v: Vector<N> = rng.vector(2.0);
        let a: Vector<N> = rng.vector(5.0);
        let phi1 = plausible_phi1::<N, P0, P1, M>(&mut rng);
        let phi2 = plausible_phi2::<N, P0, P1, M>(&mut rng);

        let m = model.mass_matrix(&q, &phi1);
        check_positive_definite(&m, still, &format!("q = {q}, φ1 = {phi1}"));
        let x: Vector<N> = rng.vector(1.0);
        assert!((x.transpose() * m * x)[0] > 0.0, "xᵀ M x ≤ 0 at q = {q}");

        // F_all is linear: M(q, φ2) − M(q, 0). F is linear too, and per parameter either ∂M/∂φ1ᵢ or 0.
        let zero = Vector::<P1>::zeros();
        let m0 = model.mass_matrix(&q, &zero);
        let f_all = model.mass_matrix(&q, &phi2) - m0;
        f_seen = f_seen.max(max_abs(&f_all));
        let f = model.mass_rate_term(&q, &phi2);
        let mut f_sum = Matrix::<N, N>::zeros();
        let mut q_sum = Vector::<N>::zeros();
        for i in 0..P1 {
            // The i-th rate alone, at a unit value (F, Q are linear) and at its value in φ2.
            let unit = Vector::<P1>::from_fn(|r, _| if r == i { 1.0 } else { 0.0 });
            let (fi, di) = (
                model.mass_rate_term(&q, &unit),
                model.mass_matrix(&q, &unit) - m0,
            );
            if max_abs(&fi) > 0.0 {
                assert_close(
                    &fi,
                    &di,
                    1e-12,
                    max_abs(&m).max(max_abs(&di)),
                    "F(eᵢ) vs ∂M/∂φ1ᵢ",
                );
                found.in_f[i] = true;
            } else if max_abs(&di) > 1e-9 * max_abs(&m) {
                out_of_f[i] = true;
            }
            found.in_q[i] |= model.flux_force(&q, &unit).amax() > 0.0;
            f_sum += fi * phi2[i];
            q_sum += model.flux_force(&q, &unit) * phi2[i];
        }
        assert_close(&f, &f_sum, 1e-12, max_abs(&m), "F vs Σ F(eᵢ)");
        let flux = model.flux_force(&q, &phi2);
        assert_close(&flux, &q_sum, 1e-12, flux.amax().max(1e-12), "Q vs Σ Q(eᵢ)");

        // Property 3 (2.47): Ṁ − 2C − F_all skew, with Ṁ differentiated along q(t) = q + q̇ t + ½ a t²,
        // φ1(t) = φ1 + φ2 t.
        let c = model.coriolis(&q, &qd, &phi1);
        let h = 1e-3;
        let m_at =
            |t: f64| model.mass_matrix(&(q + qd * t + a * (0.5 * t * t)), &(phi1 + phi2 * t));
        let m_dot = (m_at(-2.0 * h) - m_at(2.0 * h) + (m_at(h) - m_at(-h)) * 8.0) / (12.0 * h);
        let n = m_dot - c * 2.0 - f_all;
        let scale = max_abs(&m_dot).max(max_abs(&c)).max(1e-3);
        assert_close(
            &(n + n.transpose()),
            &Matrix::<N, N>::zeros(),
            1e-7,
            scale,
            "Ṁ − 2C − F_all + (·)ᵀ",
        );
        // ... and with the masses changing, the classical Ṁ − 2C is not skew: its symmetric part is F_all.
        let classical = m_dot - c * 2.0;
        assert_close(
            &((classical + classical.transpose()) * 0.5),
            &f_all,
            1e-7,
            scale,
            "sym(Ṁ − 2C) vs F_all",
        );

        // C q̇ against the Lagrangian by finite differences of M at fixed mass:
        // (C q̇)_k = Σ_ij ∂M_kj/∂q_i q̇_i q̇_j − ½ Σ_ij ∂M_ij/∂q_k q̇_i q̇_j.
        let dms: Vec<Matrix<N, N>> = (0..N).map(|i| dm_dq(model, &q, &phi1, i)).collect();
        let mut cqd = Vector::<N>::zeros();
        for k in 0..N {
            let mut s = 0.0;
            for i in 0..N {
                for j in 0..N {
                    s += dms[i][(k, j)] * qd[i] * qd[j] - 0.5 * dms[k][(i, j)] * qd[i] * qd[j];
                }
            }
            cqd[k] = s;
        }
        let got = c * qd;
        assert_close(
            &got,
            &cqd,
            1e-7,
            max_abs(&m) * qd.norm_squared(),
            "C q̇ vs finite-difference Lagrangian",
        );

        // Property 4 (3.7): the regressor identity for random (also unphysical) φ.
        let phi1_any: Vector<P1> =
            Vector::<P1>::from_fn(|i, _| M::PHI1_NOMINAL[i] + rng.uniform(-1.0, 1.0));
        let y = model.regressor(&q, &qd, &v, &a);
        let lhs = y.torque(&model.phi0(), &phi1_any, &phi2);
        let t = model.terms(&q, &qd, &phi1_any, &phi2);
        let flux = model.flux_force(&q, &phi2);
        let rhs = t.mass_matrix * a + t.coriolis * v + t.mass_rate_term * v + t.gravity - flux;
        let scale = max_abs(&t.mass_matrix) * a.amax()
            + (max_abs(&t.coriolis) + max_abs(&t.mass_rate_term)) * v.amax()
            + t.gravity.amax()
            + flux.amax();
        assert_close(
            &lhs,
            &rhs,
            1e-12,
            scale,
            "Y0 φ0 + Y1 φ1 + Y2 φ2 vs M a + C v + F v + g − Q",
        );
        // The regressor of the joint torques is the regressor at v = q̇, derived on its own.
        let y_at_qd = model.regressor(&q, &qd, &qd, &a);
        let y_tau = model.torque_regressor(&q, &qd, &a);
        let scale_y = max_abs(&y_at_qd.y0)
            .max(max_abs(&y_at_qd.y1))
            .max(max_abs(&y_at_qd.y2))
            .max(1.0);
        let what = "torque_regressor vs regressor(q, q̇, q̇, a)";
        assert_close(&y_tau.y0, &y_at_qd.y0, 1e-12, scale_y, what);
        assert_close(&y_tau.y1, &y_at_qd.y1, 1e-12, scale_y, what);
        assert_close(&y_tau.y2, &y_at_qd.y2, 1e-12, scale_y, what);
        let rhs_qd = t.mass_matrix * a + (t.coriolis + t.mass_rate_term) * qd + t.gravity - flux;
        let scale_qd = max_abs(&t.mass_matrix) * a.amax()
            + (max_abs(&t.coriolis) + max_abs(&t.mass_rate_term)) * qd.amax()
            + t.gravity.amax()
            + flux.amax();
        assert_close(
            &y_tau.torque(&model.phi0(), &phi1_any, &phi2),
            &rhs_qd,
            1e-12,
            scale_qd,
            "torque_regressor φ vs M q̈ + C q̇ + F q̇ + g − Q",
        );
        let tau = model.inverse_dynamics(&q, &qd, &v, &a, &phi1_any, &phi2);
        assert_close(
            &tau,
            &rhs,
            1e-12,
            scale,
            "inverse_dynamics vs M a + C v + F v + g − Q",
        );
        // Forward dynamics inverts the dynamics: τ = M q̈ + C q̇ + F q̇ + g − Q at q̈ = forward_dynamics(τ).
        let tau_in: Vector<N> = rng.vector(10.0);
        let qdd = model.forward_dynamics(&q, &qd, &tau_in, &phi1, &phi2);
        if still.is_empty() {
            let qdd = qdd.expect("M is positive definite at a plausible φ1");
            let tau_back = model.inverse_dynamics(&q, &qd, &qd, &qdd, &phi1, &phi2);
            let scale = tau_in.amax() + max_abs(&m) * qdd.amax();
            assert_close(
                &tau_back,
                &tau_in,
                1e-10,
                scale,
                "inverse_dynamics(forward_dynamics(τ)) vs τ",
            );
        } else {
            assert_eq!(qdd, None, "q̈ where joints {still:?} move no mass");
        }
        // ... and says so where M is not positive definite.
        let negative = -Vector::from(M::PHI1_NOMINAL) * 1e6;
        if P1 > 0 && model.mass_matrix(&q, &negative).cholesky().is_none() {
            assert!(model
                .forward_dynamics(&q, &qd, &tau_in, &negative, &phi2)
                .is_none());
        }

        // (2.23): the generated kinetic energy, in whatever form it was derived, is ½ q̇ᵀ M q̇.
        let t_want = 0.5 * (qd.transpose() * m * qd)[0];
        let t_got = model.kinetic_energy(&q, &qd, &phi1);
        assert!(
            (t_got - t_want).abs() <= 1e-12 * t_want.abs().max(1e-12),
            "T = {t_got} vs ½ q̇ᵀ M q̇ = {t_want} at q = {q}, q̇ = {qd}"
        );
        assert!(t_got > 0.0, "T ≤ 0 at q̇ = {qd} ≠ 0");

        // `terms` and `control_step` agree with the separate methods, to the bit: one pass evaluates each
        // shared subexpression once, in the same order.
        assert_eq!(t.mass_matrix, model.mass_matrix(&q, &phi1_any));
        assert_eq!(t.coriolis, model.coriolis(&q, &qd, &phi1_any));
        assert_eq!(t.gravity, model.gravity(&q, &phi1_any));
        let step = model.control_step(&q, &qd, &v, &a, &tau_in, &phi1, &phi2);
        assert_eq!(step.mass_matrix, model.mass_matrix(&q, &phi1));
        assert_eq!(step.coriolis, model.coriolis(&q, &qd, &phi1));
        assert_eq!(step.mass_rate_term, model.mass_rate_term(&q, &phi2));
        assert_eq!(step.gravity, model.gravity(&q, &phi1));
        assert_eq!(step.flux_force, model.flux_force(&q, &phi2));
        assert_eq!(step.regressor(), y);
        assert_eq!(step.qdd, qdd);
    }
    assert!(
        P1 == 0 || f_seen > 0.0,
        "F_all never differed from zero: the time-varying parameters have no effect"
    );
    for i in 0..P1 {
        assert!(
            !(found.in_f[i] && out_of_f[i]),
            "φ2[{i}] entered F at some states and not at others"
        );
    }
    found
}
