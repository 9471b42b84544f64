//! The trait that generated models implement.
//!
//! The model is the thesis' (2.44): `M(q, m, I) q̈ + C(q, q̇, m, I) q̇ + F(q, ṁ, İ) q̇ + g(q, m) = τ`,
//! with its parameters split as in (3.7): φ0 the constant inertial parameters (folded into the generated
//! code from the URDF), φ1 the time-varying masses and inertias of the annotated links, and φ2 = φ̇1.

use crate::{Matrix, Vector};

/// The split Slotine–Li regressor (3.7), (4.14):
/// `M a + C(q, q̇) v + F v + g = y0 φ0 + y1 φ1 + y2 φ2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Regressor<const N: usize, const P0: usize, const P1: usize> {
    /// Columns of the constant parameters φ0.
    pub y0: Matrix<N, P0>,
    /// Columns of the time-varying parameters φ1.
    pub y1: Matrix<N, P1>,
    /// Columns of their rates φ2 = φ̇1.
    pub y2: Matrix<N, P1>,
}

impl<const N: usize, const P0: usize, const P1: usize> Regressor<N, P0, P1> {
    /// `y0 φ0 + y1 φ1 + y2 φ2`.
    pub fn torque(&self, phi0: &Vector<P0>, phi1: &Vector<P1>, phi2: &Vector<P1>) -> Vector<N> {
        self.y0 * phi0 + self.y1 * phi1 + self.y2 * phi2
    }
}

/// All terms of (2.44) at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terms<const N: usize> {
    /// Inertia matrix M(q, φ1) (2.22).
    pub mass_matrix: Matrix<N, N>,
    /// Christoffel-symbol Coriolis matrix C(q, q̇, φ1) (2.35).
    pub coriolis: Matrix<N, N>,
    /// Mass-rate term F(q, φ2) = Σ ∂M/∂φ1ᵢ φ2ᵢ (2.43).
    pub mass_rate_term: Matrix<N, N>,
    /// Gravity g(q, φ1) = ∂V/∂q.
    pub gravity: Vector<N>,
}

/// Dynamics of a serial manipulator with `N` joints, `P0` constant and `P1` time-varying parameters.
///
/// Implemented by `#[derive(tvdyn::Model)]`. All methods are straight-line code on static sizes: they
/// allocate nothing and may be called from a control loop.
pub trait Model<const N: usize, const P0: usize, const P1: usize> {
    /// `<robot name>` of the URDF.
    const ROBOT: &'static str;
    /// Names of the joints, in chain order from the root (the order of q).
    const JOINT_NAMES: [&'static str; N];
    /// Names of the constant parameters φ0.
    const PHI0_NAMES: [&'static str; P0];
    /// Names of the time-varying parameters φ1.
    const PHI1_NAMES: [&'static str; P1];
    /// Names of their rates φ2.
    const PHI2_NAMES: [&'static str; P1];
    /// Values of φ0 from the URDF (those folded into the generated code).
    const PHI0: [f64; P0];
    /// Nominal values of φ1 from the URDF.
    const PHI1_NOMINAL: [f64; P1];
    /// Gravity in the root frame, m/s².
    const GRAVITY: [f64; 3];

    /// Inertia matrix M(q, φ1) (2.22): symmetric positive definite.
    fn mass_matrix(&self, q: &Vector<N>, phi1: &Vector<P1>) -> Matrix<N, N>;

    /// Coriolis matrix C(q, q̇, φ1) from Christoffel symbols of the first kind (2.35), with ∂M/∂q taken at
    /// fixed mass; Ṁ − 2C − F is skew-symmetric (2.47).
    fn coriolis(&self, q: &Vector<N>, qd: &Vector<N>, phi1: &Vector<P1>) -> Matrix<N, N>;

    /// Mass-rate term F(q, φ2) = Σ ∂M/∂φ1ᵢ · φ2ᵢ (2.43) over the parameters of the links whose matter joins
    /// and leaves at rest in the world (`flux="at_rest"`, the default and the thesis' case). M is linear in
    /// φ1, so F is M's φ1-part evaluated at the rates. Matter that moves with its link (`comoving`, `jet`)
    /// carries its momentum away, which cancels that link's part of F.
    fn mass_rate_term(&self, q: &Vector<N>, phi2: &Vector<P1>) -> Matrix<N, N>;

    /// Gravity g(q, φ1) = ∂V/∂q (2.24).
    fn gravity(&self, q: &Vector<N>, phi1: &Vector<P1>) -> Vector<N>;

    /// Flux force Q(q, φ2) = Σ ṁ J_portᵀ R u: the thrust of the jets, links annotated
    /// `flux="jet" port=".." velocity=".."` whose matter crosses the boundary at a port with a velocity u
    /// relative to the link (the generalised Meshchersky equation). It enters the dynamics as
    /// `M q̈ + C q̇ + F q̇ + g = τ + Q`. Generated for robots with a jet; zero (this default, free) otherwise.
    fn flux_force(&self, _q: &Vector<N>, _phi2: &Vector<P1>) -> Vector<N> {
        Vector::zeros()
    }

    /// Split Slotine–Li regressor (3.7): `M a + C(q, q̇) v + F v + g − Q = Y0 φ0 + Y1 φ1 + Y2 φ2` for any
    /// q, q̇ and reference velocity v and acceleration a (with v = ζ̇, a = ζ̈ these are the a_ij of (4.14)).
    fn regressor(
        &self,
        q: &Vector<N>,
        qd: &Vector<N>,
        v: &Vector<N>,
        a: &Vector<N>,
    ) -> Regressor<N, P0, P1>;

    /// Kinetic energy T(q, q̇, φ1) = ½ q̇ᵀ M(q, φ1) q̇ (2.23). Generated models compute it in whichever exact
    /// form is cheapest (often from the body twists, without forming M); this default forms M.
    fn kinetic_energy(&self, q: &Vector<N>, qd: &Vector<N>, phi1: &Vector<P1>) -> f64 {
        0.5 * qd.dot(&(self.mass_matrix(q, phi1) * qd))
    }

    /// φ0 as a vector.
    fn phi0(&self) -> Vector<P0> {
        Vector::from(Self::PHI0)
    }

    /// Nominal φ1 as a vector.
    fn phi1_nominal(&self) -> Vector<P1> {
        Vector::from(Self::PHI1_NOMINAL)
    }

    /// All terms at one state.
    fn terms(
        &self,
        q: &Vector<N>,
        qd: &Vector<N>,
        phi1: &Vector<P1>,
        phi2: &Vector<P1>,
    ) -> Terms<N> {
        Terms {
            mass_matrix: self.mass_matrix(q, phi1),
            coriolis: self.coriolis(q, qd, phi1),
            mass_rate_term: self.mass_rate_term(q, phi2),
            gravity: self.gravity(q, phi1),
        }
    }

    /// Inverse dynamics (2.44) generalised as in the regressor: `M a + C(q, q̇) v + F v + g − Q`.
    fn inverse_dynamics(
        &self,
        q: &Vector<N>,
        qd: &Vector<N>,
        v: &Vector<N>,
        a: &Vector<N>,
        phi1: &Vector<P1>,
        phi2: &Vector<P1>,
    ) -> Vector<N> {
        let t = self.terms(q, qd, phi1, phi2);
        t.mass_matrix * a + t.coriolis * v + t.mass_rate_term * v + t.gravity
            - self.flux_force(q, phi2)
    }
}

/// Base parameters: the identifiable linear combinations of the constant parameters,
/// `φ0_base = BASE_MAP · φ0`, with `Y0 φ0 = Y0_base φ0_base` for every state. `Y0_base` is the set of
/// independent columns of Y0 (`BASE_COLUMNS`), so identification can estimate φ0_base without the
/// rank-deficiency of the standard parameters. Implemented by `#[derive(tvdyn::Model)]`.
pub trait BaseParameters<const N: usize, const P0: usize, const PB: usize> {
    /// The combination of standard parameters each base parameter stands for.
    const BASE_NAMES: [&'static str; PB];
    /// The columns of Y0 that form Y0_base.
    const BASE_COLUMNS: [usize; PB];
    /// `φ0_base = BASE_MAP · φ0`.
    const BASE_MAP: [[f64; P0]; PB];
    /// φ0_base of the URDF's values.
    const PHI0_BASE: [f64; PB];

    /// Y0_base(q, q̇, v, a).
    fn base_regressor(
        &self,
        q: &Vector<N>,
        qd: &Vector<N>,
        v: &Vector<N>,
        a: &Vector<N>,
    ) -> Matrix<N, PB>;

    /// BASE_MAP as a matrix.
    fn base_map(&self) -> Matrix<PB, P0> {
        Matrix::<PB, P0>::from_fn(|r, c| Self::BASE_MAP[r][c])
    }
}
