//! Exact first derivatives of the time-varying dynamics, for linearisation (model-predictive control, an
//! extended Kalman filter, identification): ∂τ/∂q by the generated code evaluated on [`Dual`] numbers
//! seeded on q (forward-mode automatic differentiation), the rest in closed form from the f64 terms, so the
//! partials are exact to rounding, not finite differences. Allocation-free. Exact, not cheap: one pass
//! on `Dual<N>` of the generated joint torques costs about as much as 2N evaluations in f64 (`cargo
//! bench --bench derivatives`: the UR5's inverse-dynamics partials 1.3 µs, 12 × its f64 inverse
//! dynamics, the forward dynamics' 2.4 µs, 14 × its f64 forward dynamics; the Panda's 2.7 µs, 14 ×, and
//! 3.7 µs, 13 ×), and the dual-number code takes minutes to compile in release.
//!
//! ```
//! # #[derive(tvdyn::Model)]
//! # #[tvdyn(urdf = "../robots/nsk_two_link.urdf")]
//! # struct Arm;
//! use tvdyn::{derivatives, Model, Vector};
//! let arm = Arm;
//! let (q, qd, qdd) = (Vector::<2>::new(0.3, -0.8), Vector::<2>::new(0.5, 1.0), Vector::<2>::new(0.1, 0.2));
//! let (phi1, phi2) = (arm.phi1_nominal(), Vector::<2>::new(-0.1, -1e-4)); // draining
//! let d = derivatives::inverse_dynamics(&arm, &q, &qd, &qdd, &phi1, &phi2);
//! // τ(q + δq) ≈ τ + ∂τ/∂q δq
//! let dq = Vector::<2>::new(1e-6, -2e-6);
//! let moved = arm.inverse_dynamics(&(q + dq), &qd, &qd, &qdd, &phi1, &phi2);
//! assert!((moved - (d.tau + d.dtau_dq * dq)).norm() < 1e-10);
//! // and q̈ = FD(q, q̇, τ): its Jacobians (∂q̈/∂τ = M⁻¹)
//! let f = derivatives::forward_dynamics(&arm, &q, &qd, &d.tau, &phi1, &phi2).unwrap();
//! assert!((f.qdd - qdd).norm() < 1e-12);
//! assert!((f.dqdd_dtau * arm.mass_matrix(&q, &phi1) - tvdyn::Matrix::<2, 2>::identity()).norm() < 1e-12);
//! ```
//!
//! With respect to the time-varying parameters no differentiation is needed: the dynamics are linear in
//! them, ∂τ/∂φ1 = Y1 and ∂τ/∂φ2 = Y2 of [`Model::regressor`] (with v = q̇, a = q̈).

use crate::{Dual, Matrix, Model, Vector};

/// The inverse dynamics τ = M q̈ + C q̇ + F q̇ + g − Q (2.44) at one state and its partials.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InverseDynamicsPartials<const N: usize> {
    /// τ.
    pub tau: Vector<N>,
    /// ∂τ/∂q.
    pub dtau_dq: Matrix<N, N>,
    /// ∂τ/∂q̇ (through C q̇, and through the Coriolis matrix's own q̇).
    pub dtau_dqd: Matrix<N, N>,
    /// ∂τ/∂q̈ = M(q, φ1).
    pub dtau_dqdd: Matrix<N, N>,
}

/// The forward dynamics q̈ = M⁻¹ (τ + Q − C q̇ − F q̇ − g) at one state and its partials.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForwardDynamicsPartials<const N: usize> {
    /// q̈.
    pub qdd: Vector<N>,
    /// ∂q̈/∂q.
    pub dqdd_dq: Matrix<N, N>,
    /// ∂q̈/∂q̇.
    pub dqdd_dqd: Matrix<N, N>,
    /// ∂q̈/∂τ = M⁻¹.
    pub dqdd_dtau: Matrix<N, N>,
}

/// `x` as constants.
fn constant<const N: usize, const K: usize>(x: &Vector<N>) -> Vector<N, Dual<K>> {
    x.map(Dual::constant)
}

/// `x` as the seeded variables: entry i is direction i.
fn seeded<const N: usize>(x: &Vector<N>) -> Vector<N, Dual<N>> {
    Vector::<N, Dual<N>>::from_fn(|i, _| Dual::variable(x[i], i))
}

/// The values and the Jacobian (column k the derivative along direction k) of a dual vector.
fn split<const N: usize>(y: &Vector<N, Dual<N>>) -> (Vector<N>, Matrix<N, N>) {
    (y.map(|d| d.re), Matrix::<N, N>::from_fn(|i, k| y[i].du[k]))
}

/// τ and ∂τ/∂q, ∂τ/∂q̇, ∂τ/∂q̈ of the inverse dynamics at (q, q̇, q̈, φ1, φ2): ∂τ/∂q by one pass of the
/// generated joint torques (the inverse dynamics at v = q̇) on dual numbers (q seeded); the rest in closed form from the f64 terms, ∂τ/∂q̈ = M and
/// ∂τ/∂q̇ = 2C + F, since C q̇ = Σ Γ_ijk q̇_j q̇_k with Christoffel symbols symmetric in j, k (2.35), whose
/// derivative in q̇_j is 2 Σ_k Γ_ijk q̇_k = 2 C_ij (F and the jets' Q do not depend on q̇).
pub fn inverse_dynamics<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    q: &Vector<N>,
    qd: &Vector<N>,
    qdd: &Vector<N>,
    phi1: &Vector<P1>,
    phi2: &Vector<P1>,
) -> InverseDynamicsPartials<N> {
    let (p1, p2) = (constant::<P1, N>(phi1), constant::<P1, N>(phi2));
    let (qd_c, qdd_c) = (constant::<N, N>(qd), constant::<N, N>(qdd));
    let by_q = model.joint_torques(&seeded(q), &qd_c, &qdd_c, &p1, &p2);
    let (tau, dtau_dq) = split(&by_q);
    let terms = model.terms(q, qd, phi1, phi2);
    InverseDynamicsPartials {
        tau,
        dtau_dq,
        dtau_dqd: terms.coriolis * 2.0 + terms.mass_rate_term,
        dtau_dqdd: terms.mass_matrix,
    }
}

/// q̈ and ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ of the forward dynamics at (q, q̇, τ, φ1, φ2); `None` where M is not
/// positive definite. q̈ is the generated forward dynamics'; its partials are the inverse dynamics'
/// at that q̈ through M⁻¹ (τ = ID(q, q̇, q̈) held fixed: ∂q̈/∂q = −M⁻¹ ∂τ/∂q, ∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇,
/// ∂q̈/∂τ = M⁻¹), so one pass on dual numbers, not one per input.
pub fn forward_dynamics<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    q: &Vector<N>,
    qd: &Vector<N>,
    tau: &Vector<N>,
    phi1: &Vector<P1>,
    phi2: &Vector<P1>,
) -> Option<ForwardDynamicsPartials<N>> {
    let qdd = model.forward_dynamics(q, qd, tau, phi1, phi2)?;
    let id = inverse_dynamics(model, q, qd, &qdd, phi1, phi2);
    let m_inverse = nalgebra::Cholesky::new(id.dtau_dqdd)?.inverse();
    let partials = ForwardDynamicsPartials {
        qdd,
        dqdd_dq: -(m_inverse * id.dtau_dq),
        dqdd_dqd: -(m_inverse * id.dtau_dqd),
        dqdd_dtau: m_inverse,
    };
    let finite = partials
        .dqdd_dq
        .iter()
        .chain(partials.dqdd_dqd.iter())
        .all(|x| x.is_finite());
    finite.then_some(partials)
}
