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
    let mut flux = FluxSeen::new();
    for _ in 0..samples {
        let s = Sample::draw(model, &mut rng, q_range);
        check_positive_definite(&s.m, still, &format!("q = {}, φ1 = {}", s.q, s.phi1));
        let x: Vector<N> = rng.vector(1.0);
        assert!(
            (x.transpose() * s.m * x)[0] > 0.0,
            "xᵀ M x ≤ 0 at q = {}",
            s.q
        );
        let f_all = check_mass_rate_term(model, &s, &mut flux);
        let c = model.coriolis(&s.q, &s.qd, &s.phi1);
        check_skew(model, &s, &c, &f_all);
        check_coriolis_against_lagrangian(model, &s, &c);
        // Property 4 holds for any φ, physical or not.
        let phi1_any: Vector<P1> =
            Vector::<P1>::from_fn(|i, _| M::PHI1_NOMINAL[i] + rng.uniform(-1.0, 1.0));
        let (y, t) = check_regressor(model, &s, &phi1_any);
        let tau_in: Vector<N> = rng.vector(10.0);
        let qdd = check_forward_dynamics(model, &s, &tau_in, still);
        check_kinetic_energy(model, &s);
        check_one_pass(model, &s, &phi1_any, &tau_in, (&t, &y, qdd));
    }
    flux.found()
}

/// One seeded random state: q within ±`q_range`, q̇ and v within ±2, a within ±5, a plausible φ1 and φ2,
/// and M there.
struct Sample<const N: usize, const P1: usize> {
    q: Vector<N>,
    qd: Vector<N>,
    v: Vector<N>,
    a: Vector<N>,
    phi1: Vector<P1>,
    phi2: Vector<P1>,
    m: Matrix<N, N>,
}

impl<const N: usize, const P1: usize> Sample<N, P1> {
    fn draw<const P0: usize, M: Model<N, P0, P1>>(model: &M, rng: &mut Rng, q_range: f64) -> Self {
        let q: Vector<N> = rng.vector(q_range);
        let qd: Vector<N> = rng.vector(2.0);
        let v: Vector<N> = rng.vector(2.0);
        let a: Vector<N> = rng.vector(5.0);
        let phi1 = plausible_phi1::<N, P0, P1, M>(rng);
        let phi2 = plausible_phi2::<N, P0, P1, M>(rng);
        let m = model.mass_matrix(&q, &phi1);
        Sample {
            q,
            qd,
            v,
            a,
            phi1,
            phi2,
            m,
        }
    }
}

/// What the samples showed of each parameter's flux so far, and the largest F_all.
struct FluxSeen<const P1: usize> {
    found: FluxFound<P1>,
    /// Whether φ1ᵢ moved M at a state where F(eᵢ) was zero.
    out_of_f: [bool; P1],
    f_seen: f64,
}

impl<const P1: usize> FluxSeen<P1> {
    fn new() -> Self {
        FluxSeen {
            found: FluxFound {
                in_f: [false; P1],
                in_q: [false; P1],
            },
            out_of_f: [false; P1],
            f_seen: 0.0,
        }
    }

    /// The flux found, once every sample agreed: the time-varying parameters moved M somewhere, and each
    /// entered F at every state or at none.
    fn found(self) -> FluxFound<P1> {
        assert!(
            P1 == 0 || self.f_seen > 0.0,
            "F_all never differed from zero: the time-varying parameters have no effect"
        );
        for i in 0..P1 {
            assert!(
                !(self.found.in_f[i] && self.out_of_f[i]),
                "φ2[{i}] entered F at some states and not at others"
            );
        }
        self.found
    }
}

/// F and Q are linear in φ2, and per parameter F(eᵢ) is either ∂M/∂φ1ᵢ or 0; F_all = M(q, φ2) − M(q, 0)
/// is linear too (M is affine in φ1). Returns F_all.
fn check_mass_rate_term<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    s: &Sample<N, P1>,
    seen: &mut FluxSeen<P1>,
) -> Matrix<N, N> {
    let (q, phi2) = (&s.q, &s.phi2);
    let zero = Vector::<P1>::zeros();
    let m0 = model.mass_matrix(q, &zero);
    let f_all = model.mass_matrix(q, phi2) - m0;
    seen.f_seen = seen.f_seen.max(max_abs(&f_all));
    let f = model.mass_rate_term(q, phi2);
    let mut f_sum = Matrix::<N, N>::zeros();
    let mut q_sum = Vector::<N>::zeros();
    for i in 0..P1 {
        // The i-th rate alone, at a unit value (F, Q are linear) and at its value in φ2.
        let unit = Vector::<P1>::from_fn(|r, _| if r == i { 1.0 } else { 0.0 });
        let (fi, di) = (
            model.mass_rate_term(q, &unit),
            model.mass_matrix(q, &unit) - m0,
        );
        if max_abs(&fi) > 0.0 {
            let scale = max_abs(&s.m).max(max_abs(&di));
            assert_close(&fi, &di, 1e-12, scale, "F(eᵢ) vs ∂M/∂φ1ᵢ");
            seen.found.in_f[i] = true;
        } else if max_abs(&di) > 1e-9 * max_abs(&s.m) {
            seen.out_of_f[i] = true;
        }
        seen.found.in_q[i] |= model.flux_force(q, &unit).amax() > 0.0;
        f_sum += fi * phi2[i];
        q_sum += model.flux_force(q, &unit) * phi2[i];
    }
    assert_close(&f, &f_sum, 1e-12, max_abs(&s.m), "F vs Σ F(eᵢ)");
    let flux = model.flux_force(q, phi2);
    assert_close(&flux, &q_sum, 1e-12, flux.amax().max(1e-12), "Q vs Σ Q(eᵢ)");
    f_all
}

/// Property 3 (2.47): Ṁ − 2C − F_all skew, with Ṁ differentiated along q(t) = q + q̇ t + ½ a t²,
/// φ1(t) = φ1 + φ2 t; and with the masses changing, the classical Ṁ − 2C is not skew: its symmetric part
/// is F_all.
fn check_skew<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    s: &Sample<N, P1>,
    c: &Matrix<N, N>,
    f_all: &Matrix<N, N>,
) {
    let h = 1e-3;
    let m_at = |t: f64| {
        let q = s.q + s.qd * t + s.a * (0.5 * t * t);
        model.mass_matrix(&q, &(s.phi1 + s.phi2 * t))
    };
    let m_dot = (m_at(-2.0 * h) - m_at(2.0 * h) + (m_at(h) - m_at(-h)) * 8.0) / (12.0 * h);
    let n = m_dot - c * 2.0 - f_all;
    let scale = max_abs(&m_dot).max(max_abs(c)).max(1e-3);
    let zero = Matrix::<N, N>::zeros();
    assert_close(
        &(n + n.transpose()),
        &zero,
        1e-7,
        scale,
        "Ṁ − 2C − F_all + (·)ᵀ",
    );
    let classical = m_dot - c * 2.0;
    let symmetric = (classical + classical.transpose()) * 0.5;
    assert_close(&symmetric, f_all, 1e-7, scale, "sym(Ṁ − 2C) vs F_all");
}

/// C q̇ against the Lagrangian by finite differences of M at fixed mass:
/// (C q̇)_k = Σ_ij ∂M_kj/∂q_i q̇_i q̇_j − ½ Σ_ij ∂M_ij/∂q_k q̇_i q̇_j.
fn check_coriolis_against_lagrangian<
    const N: usize,
    const P0: usize,
    const P1: usize,
    M: Model<N, P0, P1>,
>(
    model: &M,
    s: &Sample<N, P1>,
    c: &Matrix<N, N>,
) {
    let qd = &s.qd;
    let dms: Vec<Matrix<N, N>> = (0..N).map(|i| dm_dq(model, &s.q, &s.phi1, i)).collect();
    let mut cqd = Vector::<N>::zeros();
    for k in 0..N {
        let mut sum = 0.0;
        for i in 0..N {
            for j in 0..N {
                sum += dms[i][(k, j)] * qd[i] * qd[j] - 0.5 * dms[k][(i, j)] * qd[i] * qd[j];
            }
        }
        cqd[k] = sum;
    }
    let scale = max_abs(&s.m) * qd.norm_squared();
    assert_close(
        &(c * qd),
        &cqd,
        1e-7,
        scale,
        "C q̇ vs finite-difference Lagrangian",
    );
}

/// Property 4 (3.7): the regressor identity at `phi1_any`; the torque regressor is the regressor at v = q̇,
/// derived on its own; inverse dynamics is M a + C v + F v + g − Q. Returns the regressor and the terms
/// there.
fn check_regressor<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    s: &Sample<N, P1>,
    phi1_any: &Vector<P1>,
) -> (tvdyn::Regressor<N, P0, P1>, tvdyn::Terms<N>) {
    let (q, qd, v, a, phi2) = (&s.q, &s.qd, &s.v, &s.a, &s.phi2);
    let y = model.regressor(q, qd, v, a);
    let lhs = y.torque(&model.phi0(), phi1_any, phi2);
    let t = model.terms(q, qd, phi1_any, phi2);
    let flux = model.flux_force(q, phi2);
    let rhs = t.mass_matrix * a + t.coriolis * v + t.mass_rate_term * v + t.gravity - flux;
    let scale = torque_scale(&t, a, v, &flux);
    let what = "Y0 φ0 + Y1 φ1 + Y2 φ2 vs M a + C v + F v + g − Q";
    assert_close(&lhs, &rhs, 1e-12, scale, what);
    let y_at_qd = model.regressor(q, qd, qd, a);
    let y_tau = model.torque_regressor(q, qd, a);
    let scale_y = max_abs(&y_at_qd.y0)
        .max(max_abs(&y_at_qd.y1))
        .max(max_abs(&y_at_qd.y2))
        .max(1.0);
    let what = "torque_regressor vs regressor(q, q̇, q̇, a)";
    assert_close(&y_tau.y0, &y_at_qd.y0, 1e-12, scale_y, what);
    assert_close(&y_tau.y1, &y_at_qd.y1, 1e-12, scale_y, what);
    assert_close(&y_tau.y2, &y_at_qd.y2, 1e-12, scale_y, what);
    let rhs_qd = t.mass_matrix * a + (t.coriolis + t.mass_rate_term) * qd + t.gravity - flux;
    let what = "torque_regressor φ vs M q̈ + C q̇ + F q̇ + g − Q";
    let lhs_qd = y_tau.torque(&model.phi0(), phi1_any, phi2);
    assert_close(
        &lhs_qd,
        &rhs_qd,
        1e-12,
        torque_scale(&t, a, qd, &flux),
        what,
    );
    let tau = model.inverse_dynamics(q, qd, v, a, phi1_any, phi2);
    let what = "inverse_dynamics vs M a + C v + F v + g − Q";
    assert_close(&tau, &rhs, 1e-12, scale, what);
    let torques = model.joint_torques(q, qd, a, phi1_any, phi2);
    let what = "joint_torques vs M a + C q̇ + F q̇ + g − Q";
    assert_close(
        &torques,
        &rhs_qd,
        1e-12,
        torque_scale(&t, a, qd, &flux),
        what,
    );
    (y, t)
}

/// The size of M a + C v + F v + g − Q's terms: what its rounding is relative to.
fn torque_scale<const N: usize>(
    t: &tvdyn::Terms<N>,
    a: &Vector<N>,
    v: &Vector<N>,
    flux: &Vector<N>,
) -> f64 {
    max_abs(&t.mass_matrix) * a.amax()
        + (max_abs(&t.coriolis) + max_abs(&t.mass_rate_term)) * v.amax()
        + t.gravity.amax()
        + flux.amax()
}

/// Forward dynamics inverts the dynamics, τ = M q̈ + C q̇ + F q̇ + g − Q at q̈ = forward_dynamics(τ), where M
/// is positive definite, is `None` where joints move no mass, and says so where M is not positive definite
/// (φ1 a large negative multiple of the nominal). Returns its q̈.
fn check_forward_dynamics<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    s: &Sample<N, P1>,
    tau_in: &Vector<N>,
    still: &[usize],
) -> Option<Vector<N>> {
    let (q, qd, phi1, phi2) = (&s.q, &s.qd, &s.phi1, &s.phi2);
    let qdd = model.forward_dynamics(q, qd, tau_in, phi1, phi2);
    if still.is_empty() {
        let qdd = qdd.expect("M is positive definite at a plausible φ1");
        let tau_back = model.inverse_dynamics(q, qd, qd, &qdd, phi1, phi2);
        let scale = tau_in.amax() + max_abs(&s.m) * qdd.amax();
        let what = "inverse_dynamics(forward_dynamics(τ)) vs τ";
        assert_close(&tau_back, tau_in, 1e-10, scale, what);
    } else {
        assert_eq!(qdd, None, "q̈ where joints {still:?} move no mass");
    }
    let negative = -Vector::from(M::PHI1_NOMINAL) * 1e6;
    if P1 > 0 && model.mass_matrix(q, &negative).cholesky().is_none() {
        assert!(model
            .forward_dynamics(q, qd, tau_in, &negative, phi2)
            .is_none());
    }
    qdd
}

/// (2.23): the generated kinetic energy, in whatever form it was derived, is ½ q̇ᵀ M q̇, and positive.
fn check_kinetic_energy<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    s: &Sample<N, P1>,
) {
    let (q, qd) = (&s.q, &s.qd);
    let t_want = 0.5 * (qd.transpose() * s.m * qd)[0];
    let t_got = model.kinetic_energy(q, qd, &s.phi1);
    assert!(
        (t_got - t_want).abs() <= 1e-12 * t_want.abs().max(1e-12),
        "T = {t_got} vs ½ q̇ᵀ M q̇ = {t_want} at q = {q}, q̇ = {qd}"
    );
    assert!(t_got > 0.0, "T ≤ 0 at q̇ = {qd} ≠ 0");
}

/// `terms` and `control_step` agree with the separate methods, to the bit: one pass evaluates each shared
/// subexpression once, in the same order. `at_any` are the terms and the regressor at `phi1_any`, and the
/// forward dynamics at τ = `tau_in`.
fn check_one_pass<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    s: &Sample<N, P1>,
    phi1_any: &Vector<P1>,
    tau_in: &Vector<N>,
    at_any: (
        &tvdyn::Terms<N>,
        &tvdyn::Regressor<N, P0, P1>,
        Option<Vector<N>>,
    ),
) {
    let (t, y, qdd) = at_any;
    let (q, qd, phi1, phi2) = (&s.q, &s.qd, &s.phi1, &s.phi2);
    assert_eq!(t.mass_matrix, model.mass_matrix(q, phi1_any));
    assert_eq!(t.coriolis, model.coriolis(q, qd, phi1_any));
    assert_eq!(t.gravity, model.gravity(q, phi1_any));
    let step = model.control_step(q, qd, &s.v, &s.a, tau_in, phi1, phi2);
    assert_eq!(step.mass_matrix, model.mass_matrix(q, phi1));
    assert_eq!(step.coriolis, model.coriolis(q, qd, phi1));
    assert_eq!(step.mass_rate_term, model.mass_rate_term(q, phi2));
    assert_eq!(step.gravity, model.gravity(q, phi1));
    assert_eq!(step.flux_force, model.flux_force(q, phi2));
    assert_eq!(step.regressor(), *y);
    assert_eq!(step.qdd, qdd);
}
