//! The trait that generated models implement.
//!
//! The model is the thesis' (2.44): `M(q, m, I) q̈ + C(q, q̇, m, I) q̇ + F(q, ṁ, İ) q̇ + g(q, m) = τ`,
//! plus a jet's thrust Q(q, ṁ) on its right-hand side where a link sheds matter through a port
//! ([`Model::flux_force`]), with its parameters split as in (3.7): φ0 the constant inertial parameters
//! (folded into the generated code from the URDF), φ1 the time-varying masses and inertias of the
//! annotated links, and φ2 = φ̇1.

use crate::{Matrix, Real, Vector};

/// The split Slotine–Li regressor (3.7), (4.14):
/// `M a + C(q, q̇) v + F v + g − Q = y0 φ0 + y1 φ1 + y2 φ2`, Q the jets' thrust ([`Model::flux_force`],
/// linear in the rates: its columns are in y2; zero without a jet).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Regressor<const N: usize, const P0: usize, const P1: usize, T = f64> {
    /// Columns of the constant parameters φ0.
    pub y0: Matrix<N, P0, T>,
    /// Columns of the time-varying parameters φ1.
    pub y1: Matrix<N, P1, T>,
    /// Columns of their rates φ2 = φ̇1.
    pub y2: Matrix<N, P1, T>,
}

impl<const N: usize, const P0: usize, const P1: usize, T: Real> Regressor<N, P0, P1, T> {
    /// `y0 φ0 + y1 φ1 + y2 φ2`.
    pub fn torque(
        &self,
        phi0: &Vector<P0, T>,
        phi1: &Vector<P1, T>,
        phi2: &Vector<P1, T>,
    ) -> Vector<N, T> {
        self.y0 * phi0 + self.y1 * phi1 + self.y2 * phi2
    }
}

/// All terms of (2.44) at one state (a jet's thrust Q is [`Model::flux_force`], not among them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terms<const N: usize, T = f64> {
    /// Inertia matrix M(q, φ1) (2.22).
    pub mass_matrix: Matrix<N, N, T>,
    /// Christoffel-symbol Coriolis matrix C(q, q̇, φ1) (2.35).
    pub coriolis: Matrix<N, N, T>,
    /// Mass-rate term F(q, φ2) (2.43): Σ ∂M/∂φ1ᵢ φ2ᵢ over the parameters of the links whose matter joins
    /// at rest ([`Model::mass_rate_term`]; a comoving or jet link's rates are not in it).
    pub mass_rate_term: Matrix<N, N, T>,
    /// Gravity g(q, φ1) = ∂V/∂q.
    pub gravity: Vector<N, T>,
}

/// Everything a control step and a simulation step need, from one pass over the arm
/// ([`Model::control_step`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlStep<const N: usize, const P0: usize, const P1: usize, T = f64> {
    /// M(q, φ1).
    pub mass_matrix: Matrix<N, N, T>,
    /// C(q, q̇, φ1).
    pub coriolis: Matrix<N, N, T>,
    /// F(q, φ2).
    pub mass_rate_term: Matrix<N, N, T>,
    /// g(q, φ1).
    pub gravity: Vector<N, T>,
    /// Q(q, φ2).
    pub flux_force: Vector<N, T>,
    /// Y0 at (q, q̇, v, a).
    pub y0: Matrix<N, P0, T>,
    /// Y1.
    pub y1: Matrix<N, P1, T>,
    /// Y2.
    pub y2: Matrix<N, P1, T>,
    /// q̈ at τ, `None` where M is not positive definite.
    pub qdd: Option<Vector<N, T>>,
}

impl<const N: usize, const P0: usize, const P1: usize, T: Real> ControlStep<N, P0, P1, T> {
    /// The regressor part.
    pub fn regressor(&self) -> Regressor<N, P0, P1, T> {
        Regressor {
            y0: self.y0,
            y1: self.y1,
            y2: self.y2,
        }
    }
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
    /// The joints' `<limit>`s from the URDF, in the order of q: no term reads them; for a controller's
    /// torque limits ([`crate::control::Saturate`]), a planner's travel and speed. Unlimited unless given.
    const JOINT_LIMITS: [JointLimit; N] = [JointLimit::NONE; N];

    /// Inertia matrix M(q, φ1) (2.22): symmetric positive definite.
    fn mass_matrix<T: Real>(&self, q: &Vector<N, T>, phi1: &Vector<P1, T>) -> Matrix<N, N, T>;

    /// Coriolis matrix C(q, q̇, φ1) from Christoffel symbols of the first kind (2.35), with ∂M/∂q taken at
    /// fixed mass; Ṁ − 2C − F_all is skew-symmetric (2.47), F_all = Σ ∂M/∂φ1ᵢ φ2ᵢ over every time-varying
    /// parameter: [`Model::mass_rate_term`] where all matter joins at rest (a comoving or jet link's rates
    /// are in F_all and not in F).
    fn coriolis<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        phi1: &Vector<P1, T>,
    ) -> Matrix<N, N, T>;

    /// Mass-rate term F(q, φ2) = Σ ∂M/∂φ1ᵢ · φ2ᵢ (2.43) over the parameters of the links whose matter joins
    /// and leaves at rest in the world (`flux="at_rest"`, the default and the thesis' case). M is linear in
    /// φ1, so F is M's φ1-part evaluated at the rates. Matter that moves with its link (`comoving`, `jet`)
    /// carries its momentum away, which cancels that link's part of F.
    fn mass_rate_term<T: Real>(&self, q: &Vector<N, T>, phi2: &Vector<P1, T>) -> Matrix<N, N, T>;

    /// Gravity g(q, φ1) = ∂V/∂q (2.24).
    fn gravity<T: Real>(&self, q: &Vector<N, T>, phi1: &Vector<P1, T>) -> Vector<N, T>;

    /// Flux force Q(q, φ2) = Σ ṁ J_portᵀ R u: the thrust of the jets, links annotated
    /// `flux="jet" port=".." velocity=".."` whose matter crosses the boundary at a port with a velocity u
    /// relative to the link (the generalised Meshchersky equation). It enters the dynamics as
    /// `M q̈ + C q̇ + F q̇ + g = τ + Q`. Generated for robots with a jet; zero (this default, free) otherwise.
    fn flux_force<T: Real>(&self, _q: &Vector<N, T>, _phi2: &Vector<P1, T>) -> Vector<N, T> {
        Vector::zeros()
    }

    /// Split Slotine–Li regressor (3.7): `M a + C(q, q̇) v + F v + g − Q = Y0 φ0 + Y1 φ1 + Y2 φ2` for any
    /// q, q̇ and reference velocity v and acceleration a (with v = ζ̇, a = ζ̈ these are the a_ij of (4.14)).
    fn regressor<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        v: &Vector<N, T>,
        a: &Vector<N, T>,
    ) -> Regressor<N, P0, P1, T>;

    /// The regressor of the joint torques of a motion (q, q̇, a = q̈): `M q̈ + C q̇ + F q̇ + g − Q = Y0 φ0 +
    /// Y1 φ1 + Y2 φ2`, the regressor (3.7) at v = q̇ — what identification fits, and what Pinocchio's
    /// `computeJointTorqueRegressor` computes. Generated models derive it on its own, with one velocity
    /// recursion where the regressor's polar form needs two (about a fifth fewer operations on six- and
    /// seven-joint arms); this default calls the regressor.
    fn torque_regressor<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        a: &Vector<N, T>,
    ) -> Regressor<N, P0, P1, T> {
        self.regressor(q, qd, qd, a)
    }

    /// The joint torques of a motion (q, q̇, q̈): `M q̈ + C q̇ + F q̇ + g − Q`, the inverse dynamics at v = q̇
    /// (what Pinocchio's `rnea` computes). Generated models derive it on their own, one velocity recursion
    /// where [`Model::inverse_dynamics`]' v ≠ q̇ takes two (the Panda's 940 operations against 1499); this
    /// default, what chains past 12 joints use, is the inverse dynamics at v = q̇.
    fn joint_torques<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        qdd: &Vector<N, T>,
        phi1: &Vector<P1, T>,
        phi2: &Vector<P1, T>,
    ) -> Vector<N, T> {
        self.inverse_dynamics(q, qd, qd, qdd, phi1, phi2)
    }

    /// Kinetic energy T(q, q̇, φ1) = ½ q̇ᵀ M(q, φ1) q̇ (2.23). Generated models compute it in whichever exact
    /// form is cheapest (often from the body twists, without forming M); this default forms M.
    fn kinetic_energy<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        phi1: &Vector<P1, T>,
    ) -> T {
        T::from_f64(0.5) * qd.dot(&(self.mass_matrix(q, phi1) * qd))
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
    fn terms<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        phi1: &Vector<P1, T>,
        phi2: &Vector<P1, T>,
    ) -> Terms<N, T> {
        Terms {
            mass_matrix: self.mass_matrix(q, phi1),
            coriolis: self.coriolis(q, qd, phi1),
            mass_rate_term: self.mass_rate_term(q, phi2),
            gravity: self.gravity(q, phi1),
        }
    }

    /// Forward dynamics (2.44): `q̈ = M⁻¹ (τ + Q − C q̇ − F q̇ − g)`, or `None` where M(q, φ1) is not positive
    /// definite (an unphysical φ1: a mass far below zero, where a slightly negative one can leave M positive
    /// definite, see [`unphysical_parameter`]) or the result is not finite. Generated models solve it in
    /// closed form (an LDLᵀ factorisation of M written out for the arm); this default forms the terms and
    /// solves by an LDLᵀ factorisation.
    fn forward_dynamics<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        tau: &Vector<N, T>,
        phi1: &Vector<P1, T>,
        phi2: &Vector<P1, T>,
    ) -> Option<Vector<N, T>> {
        let t = self.terms(q, qd, phi1, phi2);
        let rhs =
            tau + self.flux_force(q, phi2) - t.coriolis * qd - t.mass_rate_term * qd - t.gravity;
        let qdd = crate::linalg::solve_positive_definite(&t.mass_matrix, &rhs)?;
        qdd.iter().all(|x| x.is_finite()).then_some(qdd)
    }

    /// One pass for a control step: M, C, F, g, Q, the regressor at (q, q̇, v, a) and q̈ at τ. Generated
    /// models compute them in one function, sharing the trigonometry and the link transforms that the
    /// separate methods each recompute; this default makes the separate calls, and serves the models whose
    /// one function would be too long to gain from the sharing (the generator leaves it out where it would
    /// be cut into segments, as the Kinova Gen3's, or past a bundle's operation limit).
    #[allow(clippy::too_many_arguments)]
    fn control_step<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        v: &Vector<N, T>,
        a: &Vector<N, T>,
        tau: &Vector<N, T>,
        phi1: &Vector<P1, T>,
        phi2: &Vector<P1, T>,
    ) -> ControlStep<N, P0, P1, T> {
        let t = self.terms(q, qd, phi1, phi2);
        let y = self.regressor(q, qd, v, a);
        ControlStep {
            mass_matrix: t.mass_matrix,
            coriolis: t.coriolis,
            mass_rate_term: t.mass_rate_term,
            gravity: t.gravity,
            flux_force: self.flux_force(q, phi2),
            y0: y.y0,
            y1: y.y1,
            y2: y.y2,
            qdd: self.forward_dynamics(q, qd, tau, phi1, phi2),
        }
    }

    /// Inverse dynamics (2.44) generalised as in the regressor: `M a + C(q, q̇) v + F v + g − Q`. The
    /// generated code implements it in one pass, by the recursive Newton–Euler algorithm or from the terms,
    /// whichever has fewer operations (its header names the form); this default forms M, C, F, g and Q
    /// and multiplies them (BENCHMARKS.md §2: the Panda's generated method takes 0.6–0.7 × its time).
    fn inverse_dynamics<T: Real>(
        &self,
        q: &Vector<N, T>,
        qd: &Vector<N, T>,
        v: &Vector<N, T>,
        a: &Vector<N, T>,
        phi1: &Vector<P1, T>,
        phi2: &Vector<P1, T>,
    ) -> Vector<N, T> {
        let t = self.terms(q, qd, phi1, phi2);
        t.mass_matrix * a + t.coriolis * v + t.mass_rate_term * v + t.gravity
            - self.flux_force(q, phi2)
    }
}

/// The first of `values` that no body can have, with its name from `names` (φ0's or φ1's, `link.m`,
/// `link.ixx`, …): a mass below zero, or a moment of inertia about an axis (`ixx`, `iyy`, `izz`: the
/// diagonal of a tensor that is positive semi-definite about any point) below zero. A mass schedule that
/// runs past empty is the mistake this catches; a small negative mass leaves M positive definite (the rest
/// of the arm outweighs it), so forward dynamics alone would not.
pub fn unphysical_parameter<T: Real>(
    names: &[&'static str],
    values: &[T],
) -> Option<(&'static str, f64)> {
    // By suffix: a name's `body.` may hold dots of its own.
    const BOUNDED: [&str; 4] = [".m", ".ixx", ".iyy", ".izz"];
    names.iter().zip(values).find_map(|(&name, &value)| {
        let x = value.to_f64();
        // The sign first: a physical φ1, the simulator's every evaluation, compares no names.
        (x < 0.0 && BOUNDED.iter().any(|field| name.ends_with(field))).then_some((name, x))
    })
}

/// A link's time-varying inertia that no body has ([`unphysical_inertia`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnphysicalInertia {
    /// The link: its parameters' names without the field (`container` of `container.ixx`).
    pub link: &'static str,
    /// Its mass, where φ1 holds it too.
    pub mass: Option<f64>,
    /// The tensor about the centre of mass, `[ixx, ixy, ixz, iyy, iyz, izz]`.
    pub inertia: [f64; 6],
}

impl core::fmt::Display for UnphysicalInertia {
    /// `container.inertia = [..] with mass 0`: what was given, for a message that says what was expected.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        // Each entry by Display, as the other refusals write numbers: Debug's float formatting would be
        // code of its own on a microcontroller.
        write!(f, "{}.inertia = [", self.link)?;
        for (k, x) in self.inertia.iter().enumerate() {
            let sep = if k == 0 { "" } else { ", " };
            write!(f, "{sep}{x}")?;
        }
        f.write_str("]")?;
        match self.mass {
            Some(m) => write!(f, " with mass {m}"),
            None => Ok(()),
        }
    }
}

/// The first link of `names` (φ1's, `link.m`, `link.ixx`, …) whose time-varying inertia tensor in `values`
/// no body has: principal moments past the triangle inequality (one larger than the sum of the other two,
/// which a tensor with a negative moment is too), or a non-zero tensor on a mass that is zero. The same
/// rules as the generator's for the URDF and `tvdyn eval`'s for a state, to 1e-9 of the tensor's largest
/// entry (16 of T's epsilons where that is more: an f32's rounding of a thin plate's moments). Such a
/// tensor can leave M positive definite (the rest of the arm outweighs it), so forward
/// dynamics alone would not see it. Links whose inertia is constant (in φ0) are not read; nor a mass
/// below zero, which [`unphysical_parameter`] names.
pub fn unphysical_inertia<T: Real>(
    names: &[&'static str],
    values: &[T],
) -> Option<UnphysicalInertia> {
    (0..names.len()).find_map(|i| check_tensor(tensor_at(names, i)?, names, values))
}

/// Whether `names` hold a link's whole tensor, so that [`unphysical_inertia`] has one to read: a `const
/// fn`, so that [`phi1_unphysical_inertia`] of a model without one is nothing (on a microcontroller, no
/// f64 arithmetic is linked for it).
const fn has_tensor(names: &[&'static str]) -> bool {
    let mut i = 0;
    while i < names.len() {
        if tensor_at(names, i).is_some() {
            return true;
        }
        i += 1;
    }
    false
}

/// [`unphysical_inertia`] of a model's φ1, with the places of its tensors found at compile time (`const`
/// blocks on `M::PHI1_NAMES`): what the simulator checks at every evaluation and the inner law at its
/// construction compares no names, and for a model without a time-varying tensor is nothing at all.
// Inlined, so that the constant places fold: the loop becomes the few tensors' checks.
#[inline(always)]
pub(crate) fn phi1_unphysical_inertia<
    M,
    const N: usize,
    const P0: usize,
    const P1: usize,
    T: Real,
>(
    phi1: &Vector<P1, T>,
) -> Option<UnphysicalInertia>
where
    M: Model<N, P0, P1>,
{
    if !const { has_tensor(&M::PHI1_NAMES) } {
        return None;
    }
    let at = const { tensors(&M::PHI1_NAMES) };
    for &t in at.iter().flatten() {
        if let Some(found) = check_tensor(t, &M::PHI1_NAMES, phi1.as_slice()) {
            return Some(found);
        }
    }
    None
}

/// For each name, the tensor whose `ixx` it is ([`tensor_at`]): a `const fn`, for a model's names.
const fn tensors<const P: usize>(names: &[&'static str; P]) -> [Option<TensorAt>; P] {
    let mut out = [None; P];
    let mut i = 0;
    while i < P {
        out[i] = tensor_at(names, i);
        i += 1;
    }
    out
}

/// Where a link's six inertia entries are in φ1, and its mass where φ1 holds it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct TensorAt {
    ixx: usize,
    mass: Option<usize>,
}

/// The tensor whose `link.ixx` is `names[i]`, where the five names after it are the same link's `ixy`,
/// `ixz`, `iyy`, `iyz`, `izz` (the generator's order), with the mass where the name before it is
/// `link.m`. By suffix: a link's name may hold dots of its own.
const fn tensor_at(names: &[&'static str], i: usize) -> Option<TensorAt> {
    const TENSOR: [&str; 6] = [".ixx", ".ixy", ".ixz", ".iyy", ".iyz", ".izz"];
    if i + 6 > names.len() {
        return None;
    }
    let Some(link) = without_suffix(names[i], TENSOR[0]) else {
        return None;
    };
    let mut k = 1;
    while k < 6 {
        if !is_field(names[i + k], link, TENSOR[k]) {
            return None;
        }
        k += 1;
    }
    let mass = if i > 0 && is_field(names[i - 1], link, ".m") {
        Some(i - 1)
    } else {
        None
    };
    Some(TensorAt { ixx: i, mass })
}

/// `name`'s bytes before `suffix`, where it ends with it.
const fn without_suffix<'a>(name: &'a str, suffix: &str) -> Option<&'a [u8]> {
    let (n, f) = (name.as_bytes(), suffix.as_bytes());
    if n.len() < f.len() {
        return None;
    }
    let start = n.len() - f.len();
    let mut k = 0;
    while k < f.len() {
        if n[start + k] != f[k] {
            return None;
        }
        k += 1;
    }
    Some(n.split_at(start).0)
}

/// Whether `name` is `link` followed by `field`.
const fn is_field(name: &str, link: &[u8], field: &str) -> bool {
    let (n, f) = (name.as_bytes(), field.as_bytes());
    if n.len() != link.len() + f.len() {
        return false;
    }
    let mut k = 0;
    while k < n.len() {
        let expected = if k < link.len() {
            link[k]
        } else {
            f[k - link.len()]
        };
        if n[k] != expected {
            return false;
        }
        k += 1;
    }
    true
}

/// The tensor at `at` in `values`, if no body has it.
#[inline(always)]
fn check_tensor<T: Real>(
    at: TensorAt,
    names: &[&'static str],
    values: &[T],
) -> Option<UnphysicalInertia> {
    let inertia: [f64; 6] = core::array::from_fn(|k| values[at.ixx + k].to_f64());
    let mass = at.mass.map(|k| values[k].to_f64());
    // A tensor on the triangle's edge (a thin plate, izz = ixx + iyy) rounded to T can pass it by a few
    // of T's ulps (f32: 8e-8 of izz): allow for that, and 1e-9 in f64.
    let tolerance = (16.0 * T::EPSILON).max(1e-9);
    if physical_inertia(mass, &inertia, tolerance) {
        return None;
    }
    let name = names[at.ixx];
    Some(UnphysicalInertia {
        link: name.strip_suffix(".ixx").unwrap_or(name),
        mass,
        inertia,
    })
}

/// Whether a body of `mass` (where known) can have the tensor `[xx, xy, xz, yy, yz, zz]` about its centre
/// of mass: none on a zero mass, and Σ = ½ tr(J) I − J (the second moment of the mass distribution)
/// positive semi-definite to `tolerance` of the largest entry, whose eigenvalues ½ (λj + λk − λi) are the
/// triangle inequalities of J's principal moments (two of them summed give each λ ≥ 0). Σ + tolerance I
/// is tested positive definite by its leading principal minors (Sylvester), in a few dozen operations:
/// the simulator asks at every evaluation of the plant.
fn physical_inertia(mass: Option<f64>, j: &[f64; 6], tolerance: f64) -> bool {
    let scale = j.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if scale == 0.0 {
        return true;
    }
    if mass == Some(0.0) {
        return false;
    }
    let unit = 1.0 / scale;
    let [xx, xy, xz, yy, yz, zz] = j.map(|x| x * unit);
    let h = 0.5 * (xx + yy + zz) + tolerance;
    let (a, b, c) = (h - xx, -xy, -xz);
    let (d, e, f) = (h - yy, -yz, h - zz);
    let minor2 = a * d - b * b;
    let minor3 = a * (d * f - e * e) - b * (b * f - e * c) + c * (b * e - d * c);
    a > 0.0 && minor2 > 0.0 && minor3 > 0.0
}

/// Base parameters: the identifiable linear combinations of the constant parameters,
/// `φ0_base = BASE_MAP · φ0`, with `Y0 φ0 = Y0_base φ0_base` for every state. `Y0_base` is the set of
/// independent columns of Y0 (`BASE_COLUMNS`), so identification can estimate φ0_base without the
/// rank-deficiency of the standard parameters. Implemented by `#[derive(tvdyn::Model)]`.
///
/// Identifying a heavier arm from its torques, then handing the result to a controller:
///
/// ```
/// # #[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
/// # #[tvdyn(urdf = "../robots/nsk_two_link.urdf")]
/// # struct Arm;
/// use tvdyn::nalgebra::{DMatrix, DVector};
/// use tvdyn::{BaseParameters, Model, Vector};
/// let truth = Vector::from(Arm::PHI0) * 1.3; // the arm as built: 30 % heavier than its URDF
/// let states = 12;
/// let (mut y, mut tau) = (DMatrix::zeros(2 * states, Arm::PB), DVector::zeros(2 * states));
/// for k in 0..states {
///     let s = k as f64;
///     let (q, qd, qdd) = (
///         Vector::<2>::new(s.sin(), (1.7 * s).cos()),
///         Vector::<2>::new((0.3 * s).cos(), s.sin()),
///         Vector::<2>::new(1.0 - 0.2 * s, (2.3 * s).sin()),
///     );
///     // measured torques, less the vessel's known part Y1 φ1 + Y2 φ2 (here φ1 nominal, φ2 = 0)
///     let measured = Arm.regressor(&q, &qd, &qd, &qdd).y0 * truth;
///     y.view_mut((2 * k, 0), (2, Arm::PB)).copy_from(&Arm.base_regressor(&q, &qd, &qd, &qdd));
///     tau.rows_mut(2 * k, 2).copy_from(&measured);
/// }
/// let fit = y.svd(true, true).solve(&tau, 1e-12).unwrap();
/// let base = Vector::<{ Arm::PB }>::from_iterator(fit.iter().copied());
/// assert!((base - Arm.base_map() * truth).norm() < 1e-9 * base.norm());
/// // a φ0 with those base combinations, nearest the URDF's, is one a controller takes
/// let phi0 = Arm.phi0_nearest(&Vector::from(Arm::PHI0), &base).unwrap();
/// let (q, qd, qdd) = (Vector::<2>::new(0.4, -1.0), Vector::<2>::new(0.2, 0.9), Vector::<2>::new(-1.0, 0.5));
/// let y0 = Arm.regressor(&q, &qd, &qd, &qdd).y0;
/// assert!((y0 * phi0 - y0 * truth).norm() < 1e-9 * (y0 * truth).norm());
/// let nominal = tvdyn::control::NominalModel::new(Arm, phi0, Arm.phi1_nominal(), Vector::zeros());
/// let gains = tvdyn::control::Gains::diagonal([22.0, 14.0], [150.0, 40.0]);
/// assert!(tvdyn::control::InnerLaw::new(nominal, gains).is_ok());
/// ```
pub trait BaseParameters<const N: usize, const P0: usize, const PB: usize> {
    /// The combination of standard parameters each base parameter stands for.
    const BASE_NAMES: [&'static str; PB];
    /// The columns of Y0 that form Y0_base.
    const BASE_COLUMNS: [usize; PB];
    /// `φ0_base = BASE_MAP · φ0`.
    const BASE_MAP: [[f64; P0]; PB];
    /// φ0_base of the URDF's values.
    const PHI0_BASE: [f64; PB];

    /// Y0_base(q, q̇, v, a): the `BASE_COLUMNS` of [`Model::regressor`]'s y0 at the same arguments, in the
    /// same order. For identification from measured torques pass q̇ as v too (the regressor of
    /// M q̈ + C q̇ + g): another v is a Slotine–Li reference velocity, and the product is not the motion's
    /// torque.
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

    /// The standard parameters nearest `reference` (the least change in the Euclidean norm) whose base
    /// combinations are `base`: `BASE_MAP φ0 = base`, so `Y0 φ0 = Y0_base base` at every state. What an
    /// identification hands a controller: a least-squares fit estimates φ0_base, while a
    /// [`crate::control::NominalModel`] takes a φ0, and the controllers refuse a negative mass or moment,
    /// which the fit's values placed on `BASE_COLUMNS` with zeros elsewhere can be though their Y0 φ0 is
    /// the same. From the URDF's φ0 (`Model::PHI0`) the change is spread over the parameters each
    /// combination holds, in proportion to its coefficients; a fit far from the URDF can still give a φ0
    /// no body has, which the controllers then refuse. `None` if an input is not finite.
    fn phi0_nearest(&self, reference: &Vector<P0>, base: &Vector<PB>) -> Option<Vector<P0>> {
        // φ0 = reference + MAPᵀ x with (MAP MAPᵀ) x = base − MAP reference: MAP has full row rank (the
        // identity on BASE_COLUMNS), so MAP MAPᵀ is positive definite
        let map = self.base_map();
        let residual = base - map * reference;
        let x = crate::linalg::solve_positive_definite(&(map * map.transpose()), &residual)?;
        let phi0 = reference + map.transpose() * x;
        phi0.iter().all(|v| v.is_finite()).then_some(phi0)
    }
}

/// A joint's `<limit>` as the URDF writes it: travel, speed and effort. Where the URDF leaves a value out
/// it reads as the URDF's default, as urdfdom (and so Pinocchio) reads it: a travel of 0 to 0 for a
/// `lower` or `upper` left out of a revolute or prismatic joint's `<limit>`; a continuous joint's travel, or
/// that of a joint without `<limit>`, −∞ to ∞; a speed or an effort left out ∞. Published files often write
/// an effort or a speed of 0 for "not given" (561 revolute joints in the 417 URDFs of three public
/// collections write an effort of 0): read them before handing them to a controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimit {
    /// Lower end of the travel, rad or m.
    pub lower: f64,
    /// Upper end of the travel, rad or m.
    pub upper: f64,
    /// Largest speed, rad/s or m/s.
    pub velocity: f64,
    /// Largest torque or force, N·m or N.
    pub effort: f64,
}

impl JointLimit {
    /// No limit at all.
    pub const NONE: JointLimit = JointLimit {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
        velocity: f64::INFINITY,
        effort: f64::INFINITY,
    };

    /// Whether `q` is within the travel (the ends included).
    pub fn contains(&self, q: f64) -> bool {
        self.lower <= q && q <= self.upper
    }
}

/// Where a link is: its frame in the world (the URDF root link's frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// The frame's origin.
    pub position: Vector<3>,
    /// World ← link: the link's axes as columns, in world coordinates.
    pub rotation: Matrix<3, 3>,
}

impl Pose {
    /// The rotation as a unit quaternion (nalgebra's, from the matrix in closed form).
    pub fn quaternion(&self) -> nalgebra::UnitQuaternion<f64> {
        let rotation = nalgebra::Rotation3::from_matrix_unchecked(self.rotation);
        nalgebra::UnitQuaternion::from_rotation_matrix(&rotation)
    }

    /// The rotation that takes this frame's axes to `desired`'s, as a rotation vector in world axes
    /// (axis × angle, the angle in [0, π]): `log(R_d Rᵀ)`, the orientation error a task-space law drives to
    /// zero with the angular rows of [`Kinematics::frame_jacobian`] (`ω = e / dt` turns the frame onto
    /// `desired` in `dt`). Through the quaternion, so that it is exact and finite near zero, where the
    /// matrix's `acos((tr − 1) / 2)` (`nalgebra::Rotation3::scaled_axis`) can leave [−1, 1] by rounding.
    pub fn orientation_error(&self, desired: &Pose) -> Vector<3> {
        let error = Pose {
            position: Vector::zeros(),
            rotation: desired.rotation * self.rotation.transpose(),
        };
        let e = error.quaternion();
        // q and −q are the same rotation: take the one whose angle is at most π
        let e = if e.w < 0.0 {
            nalgebra::UnitQuaternion::new_unchecked(-e.into_inner())
        } else {
            e
        };
        let (sin_half, cos_half) = (e.imag().norm(), e.w);
        if sin_half == 0.0 {
            return Vector::zeros();
        }
        e.imag() * (2.0 * libm::atan2(sin_half, cos_half) / sin_half)
    }
}

/// The centre of mass of the moving links, and how it moves with the joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CenterOfMass<const N: usize> {
    /// In the world.
    pub position: Vector<3>,
    /// ∂c/∂q: ċ = J q̇.
    pub jacobian: Matrix<3, N>,
}

/// Kinematics of a serial manipulator with `N` joints and `P1` time-varying parameters, and `NF` frames:
/// one for every link of the URDF, including links on fixed joints (tool tips, flanges, sensors), which the
/// dynamics lump into the body they hang from but the kinematics never do.
///
/// Implemented by `#[derive(tvdyn::Model)]`. A frame is chosen by a constant index — `frame_pose::<K>` pays
/// for frame K alone, at run time and in compile time, and a K past the frames does not build (an error of
/// a `const` block, which `cargo build` evaluates and `cargo check` does not) — or at run
/// time (`frame_pose_at`, which computes every frame, as `frame_poses`, and returns one). The
/// generated type names its frames: `Arm::frame("tool0")` is the index of the frame of link `tool0`, usable
/// as `K` (a name not in the URDF is an error of `cargo check` already, naming the closest link).
///
/// ```
/// # #[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
/// # #[tvdyn(urdf = "../robots/nsk_two_link.urdf")]
/// # struct Arm;
/// use tvdyn::{Kinematics, Vector};
/// const TIP: usize = Arm::frame("vessel"); // a link on a fixed joint is a frame too
/// let (q, qd, qdd) = (Vector::<2>::new(0.3, 1.1), Vector::<2>::new(0.5, -0.7), Vector::<2>::new(1.0, 2.0));
/// let tip = Arm.frame_pose::<TIP>(&q);
/// let j = Arm.frame_jacobian::<TIP>(&q); // [v; ω] = J q̇, rows vx vy vz ωx ωy ωz
/// let bias = Arm.frame_bias::<TIP>(&q, &qd); // [a; α] = J q̈ + J̇ q̇
/// // one step of 1 µs along q̇ moves the frame by J q̇ dt, to first order
/// let dt = 1e-6;
/// let moved = Arm.frame_pose::<TIP>(&(q + qd * dt));
/// let v = (j * qd).fixed_rows::<3>(0).into_owned();
/// assert!(((moved.position - tip.position) / dt - v).norm() < 1e-5);
/// // and the velocity's change over that step is J q̈ dt + J̇ q̇ dt
/// let later = Arm.frame_jacobian::<TIP>(&(q + qd * dt)) * (qd + qdd * dt);
/// assert!(((later - j * qd) / dt - (j * qdd + bias)).norm() < 1e-4);
/// // the same frame, chosen at run time
/// assert_eq!(Arm.frame_pose_at(&q, TIP), Some(tip));
/// ```
pub trait Kinematics<const N: usize, const P1: usize, const NF: usize> {
    /// The links, in the URDF's order: frame k is link `FRAME_NAMES[k]`.
    const FRAME_NAMES: [&'static str; NF];

    /// Frame `K` in the world.
    fn frame_pose<const K: usize>(&self, q: &Vector<N>) -> Pose;

    /// The geometric Jacobian of frame `K`'s origin in world axes: `[v; ω] = J q̇`, rows vx, vy, vz, ωx, ωy,
    /// ωz (Pinocchio's `LOCAL_WORLD_ALIGNED`).
    fn frame_jacobian<const K: usize>(&self, q: &Vector<N>) -> Matrix<6, N>;

    /// The bias `J̇ q̇` of frame `K`: the acceleration of its origin (linear, then angular, world axes) at
    /// q̈ = 0, so that `[a; α] = J q̈ + J̇ q̇` — what task-space control needs.
    fn frame_bias<const K: usize>(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<6>;

    /// Frame `frame` in the world, or `None` past the frames: from every frame's (`frame_poses`); for one
    /// frame known at build time, `frame_pose::<K>` computes it alone.
    fn frame_pose_at(&self, q: &Vector<N>, frame: usize) -> Option<Pose>;

    /// The Jacobian of frame `frame`, or `None` past the frames.
    fn frame_jacobian_at(&self, q: &Vector<N>, frame: usize) -> Option<Matrix<6, N>>;

    /// The bias J̇ q̇ of frame `frame`, or `None` past the frames.
    fn frame_bias_at(&self, q: &Vector<N>, qd: &Vector<N>, frame: usize) -> Option<Vector<6>>;

    /// Every frame in the world, sharing the chain's transforms.
    fn frame_poses(&self, q: &Vector<N>) -> [Pose; NF];

    /// Every frame's Jacobian, sharing the chain's transforms.
    fn frame_jacobians(&self, q: &Vector<N>) -> [Matrix<6, N>; NF];

    /// Every frame's bias J̇ q̇, sharing the chain's motion.
    fn frame_biases(&self, q: &Vector<N>, qd: &Vector<N>) -> [Vector<6>; NF];

    /// Potential energy V(q, φ1) = −Σ m gᵀ c (2.24), zero with every centre of mass at the root's origin:
    /// g = ∂V/∂q.
    fn potential_energy(&self, q: &Vector<N>, phi1: &Vector<P1>) -> f64;

    /// The centre of mass of the moving links and its Jacobian; not finite where they have no mass (a URDF
    /// without `<inertial>`, or its only mass time-varying and zero), which have no centre.
    fn center_of_mass(&self, q: &Vector<N>, phi1: &Vector<P1>) -> CenterOfMass<N>;

    /// The index of the frame of link `name`, or `None` where the URDF has no such link: the run-time
    /// lookup, for a name read from a file or the command line (the generated `Arm::frame(name)` resolves
    /// one at compile time, and panics on a name it does not know when called at run time).
    fn frame_index(name: &str) -> Option<usize> {
        Self::FRAME_NAMES.iter().position(|n| *n == name)
    }
}

/// The index of link `name` in `frames`, in const context: what a generated model's `Arm::frame(name)`
/// calls, so that `frame_pose::<{ Arm::frame("tool0") }>` resolves the name at compile time. A name that
/// is not there stops the compilation (or panics, at run time) with a message that names it and the
/// closest link ([`Kinematics::frame_index`] is the lookup that returns `None` instead).
#[doc(hidden)]
pub const fn frame_of(frames: &[&str], name: &str) -> usize {
    let mut k = 0;
    while k < frames.len() {
        if same_bytes(frames[k].as_bytes(), name.as_bytes()) {
            return k;
        }
        k += 1;
    }
    let mut message = Message::new();
    message.push("no link named `");
    message.push(name);
    message.push("` in the URDF");
    if let Some(closest) = closest_name(frames, name) {
        message.push(": did you mean `");
        message.push(frames[closest]);
        message.push("`?");
    }
    message.push(" (see FRAME_NAMES)");
    match message.text() {
        Some(text) => panic!("{}", text),
        None => panic!("no link of this name in the URDF: see FRAME_NAMES"),
    }
}

const fn same_bytes(a: &[u8], b: &[u8]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The longest name [`closest_name`] compares: past it no link is suggested.
const NAME_CAPACITY: usize = 64;

/// The frame nearest `name`, read as the generator's "did you mean" reads a name
/// (`tvdyn_codegen::urdf::near_miss`): `name` lower-cased with `-` as `_`, then a link of at least 4 bytes
/// within 1 edit of it (2 from 8 bytes), the nearest first.
const fn closest_name(frames: &[&str], name: &str) -> Option<usize> {
    let (mut best, mut best_distance) = (None, usize::MAX);
    let mut k = 0;
    while k < frames.len() {
        let link = frames[k].as_bytes();
        let budget = if link.len() >= 8 { 2 } else { 1 };
        let d = edit_distance(name.as_bytes(), link);
        if link.len() >= 4 && d <= budget && d < best_distance {
            best = Some(k);
            best_distance = d;
        }
        k += 1;
    }
    best
}

/// A byte of a name as [`closest_name`] compares it.
const fn normalised(byte: u8) -> u8 {
    match byte {
        b'-' => b'_',
        _ => byte.to_ascii_lowercase(),
    }
}

/// Levenshtein distance of `query`, normalised, to `known`, `usize::MAX` past [`NAME_CAPACITY`] bytes.
const fn edit_distance(query: &[u8], known: &[u8]) -> usize {
    if query.len() > NAME_CAPACITY || known.len() > NAME_CAPACITY {
        return usize::MAX;
    }
    // row[j]: the distance of the query's first i bytes to the known name's first j
    let mut row = [0usize; NAME_CAPACITY + 1];
    let mut j = 0;
    while j <= known.len() {
        row[j] = j;
        j += 1;
    }
    let mut i = 0;
    while i < query.len() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        let mut j = 0;
        while j < known.len() {
            let substitute = diagonal + (normalised(query[i]) != known[j]) as usize;
            let (delete, insert) = (row[j + 1] + 1, row[j] + 1);
            diagonal = row[j + 1];
            let fewer = if delete < insert { delete } else { insert };
            row[j + 1] = if substitute < fewer {
                substitute
            } else {
                fewer
            };
            j += 1;
        }
        i += 1;
    }
    row[known.len()]
}

/// A message built in const context, cut where it is full.
struct Message {
    bytes: [u8; 256],
    len: usize,
}

impl Message {
    const fn new() -> Self {
        Message {
            bytes: [0; 256],
            len: 0,
        }
    }

    const fn push(&mut self, text: &str) {
        let text = text.as_bytes();
        let mut i = 0;
        while i < text.len() && self.len < self.bytes.len() {
            self.bytes[self.len] = text[i];
            self.len += 1;
            i += 1;
        }
    }

    /// The text, or `None` where the cut split a character.
    const fn text(&self) -> Option<&str> {
        match core::str::from_utf8(self.bytes.split_at(self.len).0) {
            Ok(text) => Some(text),
            Err(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{
        check_tensor, closest_name, edit_distance, frame_of, has_tensor, tensors,
        unphysical_inertia, Pose, UnphysicalInertia,
    };
    use crate::{Matrix, Vector};

    const CUP: [&str; 8] = [
        "tank.m", "cup.m", "cup.ixx", "cup.ixy", "cup.ixz", "cup.iyy", "cup.iyz", "cup.izz",
    ];

    /// exp([w]×) by Rodrigues' formula.
    fn rotation_of(w: Vector<3>) -> Matrix<3, 3> {
        let angle = w.norm();
        if angle == 0.0 {
            return Matrix::identity();
        }
        let k = w.cross_matrix() / angle;
        Matrix::identity() + k * angle.sin() + k * k * (1.0 - angle.cos())
    }

    #[test]
    fn an_orientation_error_is_the_rotation_vector_between_the_frames() {
        let base = Pose {
            position: Vector::zeros(),
            rotation: rotation_of(Vector::<3>::new(0.3, -1.2, 0.7)),
        };
        let mut worst = 0.0f64;
        let mut s = 0.1f64;
        for k in 0..2000 {
            // angles from 1e-17 to 3 rad, in every direction
            s = (s * 7.31 + 0.17).fract();
            let axis = Vector::<3>::new((3.0 * s).sin(), (5.0 * s).cos(), s - 0.5).normalize();
            let angle = [1e-17, 1e-12, 1e-8, 1e-4, 0.5, 3.0][k % 6] * (0.5 + s);
            let w = axis * angle.min(3.1);
            let desired = Pose {
                position: Vector::zeros(),
                rotation: rotation_of(w) * base.rotation,
            };
            let e = base.orientation_error(&desired);
            assert!(e.iter().all(|x| x.is_finite()), "{w}");
            // to rounding: the frames' own rotations are orthonormal to about 1e-16
            let allowed = 1e-9 * w.norm() + 1e-15;
            worst = worst.max((e - w).norm() / allowed);
        }
        assert!(worst < 1.0, "{worst} × (1e-9 of the angle + 1e-15)");
        assert_eq!(base.orientation_error(&base), Vector::<3>::zeros());
        // a half turn less a little is reached the short way, not by the angle 2π − θ
        let w = Vector::<3>::new(0.0, 0.0, core::f64::consts::PI - 0.002);
        let turned = Pose {
            position: Vector::zeros(),
            rotation: rotation_of(w) * base.rotation,
        };
        assert!((base.orientation_error(&turned) - w).norm() < 1e-12);
        assert!((turned.orientation_error(&base) + w).norm() < 1e-12);
    }

    const FRAMES: [&str; 4] = ["base", "link1", "vessel", "iiwa_link_ee"];

    #[test]
    fn a_frame_is_found_by_its_name_in_const_context() {
        const VESSEL: usize = frame_of(&FRAMES, "vessel");
        assert_eq!(VESSEL, 2);
        assert_eq!(frame_of(&FRAMES, "iiwa_link_ee"), 3);
    }

    #[test]
    fn an_unknown_frame_names_itself_and_the_closest_link() {
        let message = |name: &'static str| {
            let panic = std::panic::catch_unwind(|| frame_of(&FRAMES, name)).unwrap_err();
            match panic.downcast_ref::<&str>() {
                Some(text) => text.to_string(),
                None => panic.downcast_ref::<String>().cloned().unwrap_or_default(),
            }
        };
        assert_eq!(
            message("vesel"),
            "no link named `vesel` in the URDF: did you mean `vessel`? (see FRAME_NAMES)"
        );
        assert_eq!(
            message("IIWA-link-EE"),
            "no link named `IIWA-link-EE` in the URDF: did you mean `iiwa_link_ee`? (see FRAME_NAMES)"
        );
        assert_eq!(
            message("tool0"),
            "no link named `tool0` in the URDF (see FRAME_NAMES)"
        );
        // a name too long for the message is cut, never split inside a character
        let long: &'static str = "é".repeat(200).leak();
        assert_eq!(
            message(long),
            "no link of this name in the URDF: see FRAME_NAMES"
        );
    }

    #[test]
    fn edit_distances_follow_the_generators_rule() {
        assert_eq!(edit_distance(b"vesel", b"vessel"), 1);
        assert_eq!(edit_distance(b"Link-1", b"link_1"), 0);
        assert_eq!(edit_distance(b"", b"abc"), 3);
        assert_eq!(edit_distance(&[b'a'; 65], b"a"), usize::MAX);
        // a short link needs the name within one edit, and none under 4 bytes is offered
        assert_eq!(closest_name(&FRAMES, "bsae"), None);
        assert_eq!(closest_name(&FRAMES, "bas"), Some(0));
        assert_eq!(closest_name(&["ab"], "a"), None);
    }

    fn cup(mass: f64, inertia: [f64; 6]) -> Option<UnphysicalInertia> {
        let mut values = [0.8, mass, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        values[2..].copy_from_slice(&inertia);
        unphysical_inertia(&CUP, &values)
    }

    /// A thin plate is on the triangle's edge (izz = ixx + iyy): in f32 its rounded moments can pass it by
    /// 8e-8 of izz, which the f64 check's 1e-9 would refuse (the outside review's f32 computed torque refused
    /// the URDF's own nominal plate, 332 of 1000 scaled plates); a tensor past it by more is still refused.
    #[test]
    fn an_f32_plate_on_the_triangles_edge_is_a_body() {
        let names = [
            "plate.m",
            "plate.ixx",
            "plate.ixy",
            "plate.ixz",
            "plate.iyy",
            "plate.iyz",
            "plate.izz",
        ];
        let (mut refused_f64, mut refused_f32) = (0, 0);
        for k in 0..1000 {
            let scale = 0.5 + k as f64 / 700.0;
            let (xx, yy) = (0.0032 * scale, 0.0053 * scale * (1.0 + k as f64 / 3000.0));
            let plate = [1.2, xx, 0.0, 0.0, yy, 0.0, xx + yy];
            refused_f64 += usize::from(unphysical_inertia(&names, &plate).is_some());
            let rounded = plate.map(|x| x as f32);
            refused_f32 += usize::from(unphysical_inertia(&names, &rounded).is_some());
        }
        assert_eq!((refused_f64, refused_f32), (0, 0));
        let past = [1.2f32, 0.0032, 0.0, 0.0, 0.0053, 0.0, 0.0085 * (1.0 + 1e-5)];
        assert!(unphysical_inertia(&names, &past).is_some());
        let past = [1.2f64, 0.0032, 0.0, 0.0, 0.0053, 0.0, 0.0085 * (1.0 + 1e-8)];
        assert!(unphysical_inertia(&names, &past).is_some());
    }

    #[test]
    fn a_tensor_no_body_has_is_named_by_its_link() {
        // a box, a thin rod (izz = 0, ixx = iyy: the triangle's edge), a point mass, an empty cup
        assert_eq!(cup(0.6, [0.0009, 5e-5, 0.0, 0.0009, 0.0, 0.0006]), None);
        assert_eq!(cup(0.6, [0.002, 0.0, 0.0, 0.002, 0.0, 0.0]), None);
        assert_eq!(cup(0.6, [0.0; 6]), None);
        assert_eq!(cup(0.0, [0.0; 6]), None);
        // the edge to rounding: izz past ixx + iyy by 1e-12 of the largest moment
        assert_eq!(
            cup(0.6, [0.001, 0.0, 0.0, 0.001, 0.0, 0.002 * (1.0 + 1e-12)]),
            None
        );
        let refused = [
            // izz > ixx + iyy: every moment positive, no body
            (0.6, [0.001, 0.0, 0.0, 0.001, 0.0, 0.0021]),
            // diagonal positive, the tensor indefinite (principal moments −0.0146, …)
            (0.6, [0.0054, 0.02, 0.0, 0.0054, 0.0, 0.0033]),
            // an inertia on an empty cup
            (0.0, [0.0009, 0.0, 0.0, 0.0009, 0.0, 0.0006]),
            (0.0, [0.0, 1e-30, 0.0, 0.0, 0.0, 0.0]),
        ];
        for (mass, inertia) in refused {
            assert_eq!(
                cup(mass, inertia),
                Some(UnphysicalInertia {
                    link: "cup",
                    mass: Some(mass),
                    inertia
                }),
                "{mass} {inertia:?}"
            );
        }
        let shown = cup(0.0, [0.0009, 0.0, 0.0, 0.0009, 0.0, 0.0006]).unwrap();
        assert_eq!(
            shown.to_string(),
            "cup.inertia = [0.0009, 0, 0, 0.0009, 0, 0.0006] with mass 0"
        );
    }

    #[test]
    fn only_a_whole_tensor_in_order_is_read() {
        // a link whose mass alone varies, a link named with dots, a tensor without its mass
        let names = [
            "arm.v1.ixx",
            "arm.v1.ixy",
            "arm.v1.ixz",
            "arm.v1.iyy",
            "arm.v1.iyz",
            "arm.v1.izz",
        ];
        let rod = [0.001, 0.0, 0.0, 0.001, 0.0, 0.0021];
        assert_eq!(
            unphysical_inertia(&names, &rod),
            Some(UnphysicalInertia {
                link: "arm.v1",
                mass: None,
                inertia: rod
            })
        );
        // five of the six, or another link's field among them: not a tensor, not read
        assert_eq!(unphysical_inertia(&names[..5], &rod[..5]), None);
        let mixed = ["a.ixx", "a.ixy", "a.ixz", "b.iyy", "a.iyz", "a.izz"];
        assert_eq!(unphysical_inertia(&mixed, &rod), None);
        // what the simulator and the inner law decide at compile time
        const NSK: [&str; 2] = ["vessel.m", "vessel.izz"];
        const { assert!(has_tensor(&CUP) && !has_tensor(&NSK)) };
        assert!(has_tensor(&names) && !has_tensor(&names[..5]) && !has_tensor(&mixed));
        // and where: the cup's tensor at 2, its mass at 1, found as the names find it
        let at = const { tensors(&CUP) };
        let found: Vec<_> = at.iter().flatten().collect();
        assert_eq!(format!("{found:?}"), "[TensorAt { ixx: 2, mass: Some(1) }]");
        for (mass, inertia) in [(0.0, [0.0009, 0.0, 0.0, 0.0009, 0.0, 0.0006]), (0.6, rod)] {
            let mut values = [0.8, mass, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
            values[2..].copy_from_slice(&inertia);
            let by_places = at
                .iter()
                .flatten()
                .find_map(|&t| check_tensor(t, &CUP, &values));
            assert_eq!(by_places, unphysical_inertia(&CUP, &values));
            assert!(unphysical_inertia(&CUP, &values).is_some());
        }
        // another link's mass before it is not its mass
        let names = [
            "tank.m", "cup.ixx", "cup.ixy", "cup.ixz", "cup.iyy", "cup.iyz", "cup.izz",
        ];
        let values = [0.0, 0.0009, 0.0, 0.0, 0.0009, 0.0, 0.0006];
        assert_eq!(unphysical_inertia(&names, &values), None);
    }
}
