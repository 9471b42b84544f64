//! Controllers of chapter 3 and section 4.4 of the thesis, generic over any [`Model`].
//!
//! Every controller owns its state (estimates, integrals), is stepped once per sample period `Ts` with the
//! measured q, q̇, the time t and the reference (q_d, q̇_d, q̈_d), and returns a torque. A step allocates
//! nothing: all sizes are static. Update laws are integrated at `Ts` by explicit (forward) Euler: the torque
//! of step k uses the estimates at t_k, and the estimates are then advanced to t_k + Ts with the rates
//! evaluated at t_k.
//!
//! Common definitions (3.9): `e = q − q_d`, `ζ̇ = q̇_d − Λe`, `ζ̈ = q̈_d − Λė`, `e_v = q̇ − ζ̇ = ė + Λe`, with
//! ė = q̇ − q̇_d from the measured velocity. Every model-based controller is built on one [`InnerLaw`]: the
//! nominal model and the [`Gains`] K_D and Λ of
//! `τ0 = M̂ζ̈ + Ĉζ̇ + F̂ζ̇ + ĝ − Q̂ − K_D e_v = Y0φ̂0 + Y1φ̂1 + Y2φ̂2 − K_D e_v` (3.10), computed with the
//! model's regressor `Y = regressor(q, q̇, ζ̇, ζ̈)` (Q̂ a jet's thrust at the nominal rates, zero without one).
//!
//! Gains are named, not positional, and checked when a controller is built: a gain that breaks a
//! precondition of its theorem (K_D or Λ not positive definite, ε ≤ 0, a non-positive adaptation gain, a
//! sample period that is not positive, anything non-finite) is a [`GainError`] naming it. Adaptation gains
//! Γ follow one convention throughout: Γ is diagonal and given by its diagonal, a vector, so that the
//! projection below is the projection in the metric of the theorems' Lyapunov functions.
//!
//! A controller fed a non-finite input returns [`ControlError::NonFiniteInput`]; if its law produces a
//! non-finite torque or state it returns [`ControlError::NonFiniteTorque`] and leaves its state untouched.
//! It never returns a NaN torque.
//!
//! Every adaptive controller ([`AdaptiveRobust`], [`IntegralSaturation`], [`PolynomialAdaptive`]) takes its
//! initial estimates (`with_initial_*`) and an optional box for them (`with_projection(lower, upper)`): the
//! standard projection modification of adaptive control. After each Euler step of the update law the
//! estimate is clipped into the box, i.e. replaced by its projection onto it. For a box and a diagonal Γ
//! that clip is the projection in the metric ½ θ̃ᵀΓ⁻¹θ̃ of the Lyapunov function of the theorem;
//! projecting onto a convex set that holds the true value never moves the estimate away from it
//! (‖P(θ̂) − θ‖_Γ⁻¹ ≤ ‖θ̂ − θ‖_Γ⁻¹), so the decrease of V shown in the proofs of Theorems 3.2–3.4 is kept
//! wherever the law is the theorem's (the bound estimates with unequal γ_i per joint are a variant the
//! proof of Theorem 3.2 does not cover: [`AdaptiveRobust`]), while noise and unmodelled effects can no
//! longer make the estimates drift without bound.
//!
//! ```
//! # #[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
//! # #[tvdyn(urdf = "../robots/nsk_two_link.urdf")]
//! # struct Arm;
//! use tvdyn::control::{
//!     sampled_damping, ComputedTorque, ControlError, Controller, Gains, InnerLaw, Measurement,
//!     NominalModel, Reference,
//! };
//! use tvdyn::{Model, Vector};
//! let gains = Gains::diagonal([22.0, 14.0], [150.0, 40.0]); // K_D, Λ
//! // a loop sampled every 2 ms holds while Ts M⁻¹ K_D keeps its eigenvalues below 2
//! let m0 = Arm.mass_matrix(&Vector::zeros(), &Arm.phi1_nominal());
//! assert!(sampled_damping(&m0, &gains.kd, 0.002).unwrap() < 2.0);
//! let mut controller = ComputedTorque::new(InnerLaw::new(NominalModel::from_model(Arm), gains)?);
//! let reference = Reference { q: Vector::<2>::new(0.5, -0.3), qd: Vector::zeros(), qdd: Vector::zeros() };
//! let at_rest = Measurement { q: Vector::<2>::zeros(), qd: Vector::zeros() };
//! let tau = controller.step(0.0, &at_rest, &reference)?;
//! assert!(tau.iter().all(|x| x.is_finite()));
//! // a sensor's NaN is named, never turned into torque
//! let glitch = Measurement { q: Vector::<2>::new(0.0, f64::NAN), qd: Vector::zeros() };
//! let refused = controller.step(0.002, &glitch, &reference).unwrap_err();
//! assert_eq!(refused, ControlError::NonFiniteInput { input: "measurement.q", index: 1 });
//! assert_eq!(refused.to_string(), "non-finite controller input: measurement.q[1]");
//! // and a gain that breaks its theorem's precondition is refused when the controller is built
//! let bad = InnerLaw::new(NominalModel::from_model(Arm), Gains::diagonal([22.0, -1.0], [150.0, 40.0]));
//! assert_eq!(bad.unwrap_err().gain, "kd");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod adaptive;
mod basic;
mod estimate;
mod law;
mod robust;

pub use adaptive::PolynomialAdaptive;
pub use basic::{ComputedTorque, InScalar, Pd, Saturate, IN_SCALAR_ESTIMATES};
pub use law::{Gains, InnerLaw};
pub use robust::{
    AdaptiveRobust, AdaptiveRobustForm, AdaptiveRobustGains, BoundingFunction, Compensator,
    IntegralSaturation, IntegralSaturationGains, RegressorNorm, Robust,
};

use crate::{Matrix, Model, Real, Vector};
use core::fmt;

/// Reference trajectory at one instant: q_d, q̇_d, q̈_d (in f64, or the f32 of an embedded loop).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference<const N: usize, T = f64> {
    /// Desired position q_d.
    pub q: Vector<N, T>,
    /// Desired velocity q̇_d.
    pub qd: Vector<N, T>,
    /// Desired acceleration q̈_d.
    pub qdd: Vector<N, T>,
}

/// Measured joint state at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement<const N: usize, T = f64> {
    /// Measured position q.
    pub q: Vector<N, T>,
    /// Measured (or estimated) velocity q̇.
    pub qd: Vector<N, T>,
}

/// Why a controller refused to produce a torque. Non-exhaustive: a check added later is a new variant, not a
/// broken match.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ControlError {
    /// The time, the measurement or the reference holds a NaN or an infinity: the first such entry,
    /// `input` of `"t"`, `"measurement.q"`, `"measurement.qd"`, `"reference.q"`, `"reference.qd"` or
    /// `"reference.qdd"` and `index` its joint (0 for the time); see [`check_inputs`].
    NonFiniteInput {
        /// Which input.
        input: &'static str,
        /// Which entry of it (the joint, from 0).
        index: usize,
    },
    /// The law produced a non-finite torque or a non-finite update of its state.
    NonFiniteTorque,
    /// A torque limit of [`Saturate`] is NaN.
    InvalidLimit,
    /// The time is before the smooth compensator's start: (3.21)'s gain a + b t is not positive (t ≤ −a/b),
    /// where tanh((a + b t) e_v) would push along the error instead of against it.
    BeforeStart,
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::NonFiniteInput { input: "t", .. } => {
                write!(f, "non-finite controller input: the time t")
            }
            ControlError::NonFiniteInput { input, index } => {
                write!(f, "non-finite controller input: {input}[{index}]")
            }
            ControlError::NonFiniteTorque => {
                write!(f, "controller law produced a non-finite torque or state")
            }
            ControlError::InvalidLimit => write!(f, "a torque limit is nan"),
            ControlError::BeforeStart => write!(
                f,
                "time before the smooth compensator's start: (3.21) needs a + b t > 0"
            ),
        }
    }
}

impl core::error::Error for ControlError {}

/// A gain that breaks a precondition of its law, refused when the controller is built.
#[derive(Clone, Debug, PartialEq)]
pub struct GainError {
    /// The gain, as the gain structs name it (`kd`, `eps`, `gamma[1]`, …), or `nominal` for the nominal
    /// model's parameters φ̂0, φ̂1, φ̂2 (shown as "invalid nominal model").
    pub gain: &'static str,
    /// What is required and what was given.
    pub reason: Reason,
}

impl GainError {
    /// The refusal of `gain`, for `reason` (what is required and what was given).
    pub fn new(gain: &'static str, reason: impl fmt::Display) -> Self {
        GainError {
            gain,
            reason: Reason::of(reason),
        }
    }
}

/// The text of a [`GainError`]'s reason; reads as a `&str`. With `std` it is a `String`; without, it is held
/// inline (the first [`Reason::CAPACITY`] bytes, cut at a character boundary), so that refusing a gain
/// allocates nothing on a microcontroller.
#[derive(Clone, PartialEq, Eq)]
pub struct Reason {
    #[cfg(feature = "std")]
    text: String,
    #[cfg(not(feature = "std"))]
    bytes: [u8; Reason::CAPACITY],
    #[cfg(not(feature = "std"))]
    len: u8,
}

impl Reason {
    /// The longest reason kept without `std`.
    pub const CAPACITY: usize = 96;

    fn of(text: impl fmt::Display) -> Self {
        #[cfg(feature = "std")]
        return Reason {
            text: text.to_string(),
        };
        #[cfg(not(feature = "std"))]
        {
            let mut r = Reason {
                bytes: [0; Reason::CAPACITY],
                len: 0,
            };
            let _ = fmt::write(&mut r, format_args!("{text}"));
            r
        }
    }

    /// The text.
    pub fn as_str(&self) -> &str {
        #[cfg(feature = "std")]
        return &self.text;
        // Only whole characters are ever copied in, so the bytes are UTF-8.
        #[cfg(not(feature = "std"))]
        core::str::from_utf8(&self.bytes[..self.len as usize]).unwrap_or("")
    }
}

#[cfg(not(feature = "std"))]
impl fmt::Write for Reason {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for c in s.chars() {
            let (at, n) = (self.len as usize, c.len_utf8());
            if at + n > Reason::CAPACITY {
                return Err(fmt::Error);
            }
            c.encode_utf8(&mut self.bytes[at..at + n]);
            self.len += n as u8;
        }
        Ok(())
    }
}

impl core::ops::Deref for Reason {
    type Target = str;
    fn deref(&self) -> &str {
        self.as_str()
    }
}

impl fmt::Debug for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl fmt::Display for GainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // The nominal parameters φ̂ are refused through the same error, but they are not a gain.
        match self.gain {
            "nominal" => write!(f, "invalid nominal model: {}", self.reason),
            gain => write!(f, "invalid gain {gain}: {}", self.reason),
        }
    }
}

impl core::error::Error for GainError {}

/// `x > 0` and finite, or an error naming `gain`.
pub(crate) fn check_positive<T: Real>(gain: &'static str, x: T) -> Result<(), GainError> {
    if x.is_finite() && x > T::zero() {
        Ok(())
    } else {
        Err(GainError::new(
            gain,
            format_args!("expected a finite value > 0, got {}", x.to_f64()),
        ))
    }
}

/// Every entry of `x` finite and > 0 (a diagonal positive definite gain), or an error naming `gain`.
pub(crate) fn check_positive_diagonal<const R: usize, T: Real>(
    gain: &'static str,
    x: &Vector<R, T>,
) -> Result<(), GainError> {
    match x.iter().position(|v| !(v.is_finite() && *v > T::zero())) {
        None => Ok(()),
        Some(i) => Err(GainError::new(
            gain,
            format_args!(
                "expected every diagonal entry finite and > 0 (Γ positive definite), got {} at {i}",
                x[i].to_f64()
            ),
        )),
    }
}

/// A matrix on one line, row by row (`[[1, 0], [0, -2]]`), for a message: nalgebra's `Display` draws a box
/// over several lines.
struct Rows<const R: usize, const C: usize>(Matrix<R, C>);

impl<const R: usize, const C: usize> fmt::Display for Rows<R, C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[")?;
        for i in 0..R {
            f.write_str(if i == 0 { "[" } else { ", [" })?;
            for j in 0..C {
                if j > 0 {
                    f.write_str(", ")?;
                }
                write!(f, "{}", self.0[(i, j)])?;
            }
            f.write_str("]")?;
        }
        f.write_str("]")
    }
}

/// `m` finite with a positive definite symmetric part (xᵀ M x > 0 for every x ≠ 0), or an error naming
/// `gain`.
pub(crate) fn check_positive_definite<const R: usize, T: Real>(
    gain: &'static str,
    m: &Matrix<R, R, T>,
) -> Result<(), GainError> {
    let shown = Rows(m.map(T::to_f64));
    if !all_finite(m) {
        return Err(GainError::new(
            gain,
            format_args!("expected finite entries, got {shown}"),
        ));
    }
    // Positive definite iff every pivot of the symmetric part's LDLᵀ factorisation is positive.
    let symmetric = (m + m.transpose()) * T::from_f64(0.5);
    if crate::linalg::solve_positive_definite(&symmetric, &Vector::<R, T>::zeros()).is_none() {
        return Err(GainError::new(
            gain,
            format_args!("expected a positive definite matrix, got {shown}"),
        ));
    }
    Ok(())
}

/// What a controller step returns: the torque, or why there is none.
pub type Torque<const N: usize, T = f64> = Result<Vector<N, T>, ControlError>;

/// A discrete-time controller stepped once per sample period, in the scalar `T` (f64 unless named; PD,
/// computed torque and the adaptive robust controller also run in f32, for a microcontroller's FPU).
pub trait Controller<const N: usize, T = f64> {
    /// One sample: the torque to hold until the next sample.
    fn step(&mut self, t: T, m: &Measurement<N, T>, r: &Reference<N, T>) -> Torque<N, T>;

    /// Back to the initial state (estimates and integrals).
    fn reset(&mut self);

    /// Writes the current estimates (adaptive parameters, bound estimates) into `out`, returns how many it
    /// wrote (at most `out.len()`). Controllers without estimates write none.
    fn estimates(&self, out: &mut [T]) -> usize {
        let _ = out;
        0
    }
}

/// A boxed controller (e.g. `Box<dyn Controller<N>>`) is a controller: so it can be wrapped ([`Saturate`]).
#[cfg(feature = "std")]
impl<C: Controller<N, T> + ?Sized, const N: usize, T> Controller<N, T> for Box<C> {
    fn step(&mut self, t: T, m: &Measurement<N, T>, r: &Reference<N, T>) -> Torque<N, T> {
        (**self).step(t, m, r)
    }

    fn reset(&mut self) {
        (**self).reset();
    }

    fn estimates(&self, out: &mut [T]) -> usize {
        (**self).estimates(out)
    }
}

/// The nominal model the controller uses: the structure of `model` with the parameters φ̂0, φ̂1, φ̂2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NominalModel<M, const P0: usize, const P1: usize, T = f64> {
    /// The model structure (its regressor is used).
    pub model: M,
    /// Nominal constant parameters φ̂0.
    pub phi0: Vector<P0, T>,
    /// Nominal time-varying parameters φ̂1.
    pub phi1: Vector<P1, T>,
    /// Nominal rates φ̂2.
    pub phi2: Vector<P1, T>,
}

impl<M, const P0: usize, const P1: usize, T: Real> NominalModel<M, P0, P1, T> {
    /// A nominal model with explicit parameters.
    pub fn new(model: M, phi0: Vector<P0, T>, phi1: Vector<P1, T>, phi2: Vector<P1, T>) -> Self {
        Self {
            model,
            phi0,
            phi1,
            phi2,
        }
    }

    /// The model's own φ0 and nominal φ1, with zero rates.
    pub fn from_model<const N: usize>(model: M) -> Self
    where
        M: Model<N, P0, P1>,
    {
        let phi0 = model.phi0().map(T::from_f64);
        let phi1 = model.phi1_nominal().map(T::from_f64);
        Self {
            model,
            phi0,
            phi1,
            phi2: Vector::zeros(),
        }
    }
}

/// The error variables of (3.9) at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlidingVariables<const N: usize, T = f64> {
    /// e = q − q_d.
    pub e: Vector<N, T>,
    /// ė = q̇ − q̇_d.
    pub e_dot: Vector<N, T>,
    /// ζ̇ = q̇_d − Λe (3.9).
    pub zeta_d: Vector<N, T>,
    /// ζ̈ = q̈_d − Λė.
    pub zeta_dd: Vector<N, T>,
    /// e_v = q̇ − ζ̇ = ė + Λe (3.9).
    pub e_v: Vector<N, T>,
}

impl<const N: usize, T: Real> SlidingVariables<N, T> {
    /// (3.9) from the measurement and the reference.
    pub fn new(lambda: &Matrix<N, N, T>, m: &Measurement<N, T>, r: &Reference<N, T>) -> Self {
        let e = m.q - r.q;
        let e_dot = m.qd - r.qd;
        let zeta_d = r.qd - lambda * e;
        let zeta_dd = r.qdd - lambda * e_dot;
        let e_v = e_dot + lambda * e;
        Self {
            e,
            e_dot,
            zeta_d,
            zeta_dd,
            e_v,
        }
    }
}

/// How far one sample of damping goes: λ_max(Ts M⁻¹ K), the largest eigenvalue of Ts M⁻¹ times the
/// symmetric part of `damping` (K_D, plus for the robust laws inside their boundary layer the scalar gain
/// their compensator adds on every joint: ρ/ε (3.20), (ρ̂1/k_r + ρ2)/ε (3.23)), at `mass_matrix` M(q, φ1).
///
/// Why: with the model known, (3.10) leaves `M ė_v = −(C + F + K_D) e_v`, and a torque held over a sample
/// integrates it by explicit Euler, `e_v ← (I − Ts M⁻¹ K_D) e_v`, which grows once an eigenvalue of
/// Ts M⁻¹ K_D passes 2. On an arm whose joints are coupled that eigenvalue is not any K_D,jj Ts / M_jj: a
/// UR5 with a payload is at 2 with K_D,jj Ts / M_jj = 0.45 on every joint (`tests/gain_rules.rs`; 1.9 at
/// 0.18 in another pose). Keep it below 2 at every pose the task reaches, with margin: M changes along a
/// motion (on that UR5, moving 0.3 rad per joint, 1.5 at the start pose no longer tracks), and a
/// backward-difference velocity ([`crate::sim::Sensing::rig`]) keeps the limit at 2. A damping
/// `K_D = r M(q0) / Ts` puts every eigenvalue at `r` at q0. Past the limit, a saturation compensator
/// chatters at its layer's edge rather than diverging (its gain ρ/‖e_v‖ falls back as e_v grows).
///
/// `None` where M is not positive definite or an input is not finite. Allocates nothing.
pub fn sampled_damping<const N: usize>(
    mass_matrix: &Matrix<N, N>,
    damping: &Matrix<N, N>,
    ts: f64,
) -> Option<f64> {
    if !(ts.is_finite() && all_finite(mass_matrix) && all_finite(damping)) {
        return None;
    }
    // M⁻¹ K is similar to L⁻¹ K L⁻ᵀ (M = L Lᵀ), which is symmetric: its eigenvalues are real
    let l = nalgebra::Cholesky::new(*mass_matrix)?.unpack();
    let k = (damping + damping.transpose()) * 0.5;
    let x = l.solve_lower_triangular(&k)?;
    let a = l.solve_lower_triangular(&x.transpose())?;
    let a = (a + a.transpose()) * 0.5;
    Some(ts * crate::linalg::symmetric_eigenvalues(&a).max())
}

/// The inputs of a step, checked as every controller of this module checks them before anything else:
/// `Ok` if the time, the measurement and the reference are finite, else
/// [`ControlError::NonFiniteInput`] naming the first entry that is not. A controller of one's own can
/// start with it too.
pub fn check_inputs<const N: usize, T: Real>(
    t: T,
    m: &Measurement<N, T>,
    r: &Reference<N, T>,
) -> Result<(), ControlError> {
    check_measurement(t, m)?;
    first_non_finite(&[
        ("reference.q", &r.q),
        ("reference.qd", &r.qd),
        ("reference.qdd", &r.qdd),
    ])
}

/// [`check_inputs`] for a controller that does not read the joint-space reference (a task-space one).
pub fn check_measurement<const N: usize, T: Real>(
    t: T,
    m: &Measurement<N, T>,
) -> Result<(), ControlError> {
    if !t.is_finite() {
        return Err(ControlError::NonFiniteInput {
            input: "t",
            index: 0,
        });
    }
    first_non_finite(&[("measurement.q", &m.q), ("measurement.qd", &m.qd)])
}

/// The first entry of `inputs` that is not finite, as a [`ControlError::NonFiniteInput`].
fn first_non_finite<const N: usize, T: Real>(
    inputs: &[(&'static str, &Vector<N, T>)],
) -> Result<(), ControlError> {
    for &(input, x) in inputs {
        if let Some(index) = x.iter().position(|v| !v.is_finite()) {
            return Err(ControlError::NonFiniteInput { input, index });
        }
    }
    Ok(())
}

/// `Ok(tau)` if every entry is finite.
pub(crate) fn check_torque<const N: usize, T: Real>(
    tau: Vector<N, T>,
) -> Result<Vector<N, T>, ControlError> {
    if all_finite(&tau) {
        Ok(tau)
    } else {
        Err(ControlError::NonFiniteTorque)
    }
}

/// `x` clamped to `[−|l|, |l|]`; `None` if `l` is NaN.
pub(crate) fn clamp_symmetric<T: Real>(x: T, l: T) -> Option<T> {
    let l = l.abs();
    // NaN is the one value not equal to itself.
    #[allow(clippy::eq_op)]
    if l != l {
        None
    } else if x > l {
        Some(l)
    } else if x < -l {
        Some(-l)
    } else {
        Some(x)
    }
}

pub(crate) fn all_finite<const R: usize, const C: usize, T: Real>(x: &Matrix<R, C, T>) -> bool {
    x.iter().all(|v| v.is_finite())
}

/// ‖x‖²_F, summed in storage order (nalgebra's own order for the small sizes here).
pub(crate) fn norm_squared<const R: usize, const C: usize, T: Real>(x: &Matrix<R, C, T>) -> T {
    x.iter().fold(T::zero(), |s, v| s + *v * *v)
}

/// ‖x‖_F.
pub(crate) fn norm<const R: usize, const C: usize, T: Real>(x: &Matrix<R, C, T>) -> T {
    norm_squared(x).sqrt()
}

/// b if b > a, else a (the inputs are finite where it is used).
pub(crate) fn max<T: Real>(a: T, b: T) -> T {
    if b > a {
        b
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A refused matrix gain is shown on the message's one line, row by row.
    #[test]
    fn a_refused_matrix_is_shown_on_one_line() {
        let indefinite = Matrix::<2, 2>::new(1.0, 0.0, 0.0, -2.5);
        let e = check_positive_definite("kd", &indefinite).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid gain kd: expected a positive definite matrix, got [[1, 0], [0, -2.5]]"
        );
    }

    #[test]
    fn sliding_variables_match_3_9_by_hand() {
        let lambda = Matrix::<2, 2>::new(2.0, 0.0, 0.0, 3.0);
        let m = Measurement {
            q: Vector::<2>::new(0.5, -0.2),
            qd: Vector::<2>::new(1.0, 0.4),
        };
        let r = Reference {
            q: Vector::<2>::new(0.4, 0.0),
            qd: Vector::<2>::new(0.8, 0.5),
            qdd: Vector::<2>::new(-1.0, 2.0),
        };
        let s = SlidingVariables::new(&lambda, &m, &r);
        // e = (0.1, -0.2), ė = (0.2, -0.1)
        assert!((s.e - Vector::<2>::new(0.1, -0.2)).norm() < 1e-15);
        assert!((s.e_dot - Vector::<2>::new(0.2, -0.1)).norm() < 1e-15);
        // ζ̇ = (0.8 − 0.2, 0.5 + 0.6) = (0.6, 1.1); ζ̈ = (−1 − 0.4, 2 + 0.3) = (−1.4, 2.3)
        assert!((s.zeta_d - Vector::<2>::new(0.6, 1.1)).norm() < 1e-15);
        assert!((s.zeta_dd - Vector::<2>::new(-1.4, 2.3)).norm() < 1e-15);
        // e_v = ė + Λe = (0.2 + 0.2, −0.1 − 0.6) = (0.4, −0.7) = q̇ − ζ̇
        assert!((s.e_v - Vector::<2>::new(0.4, -0.7)).norm() < 1e-15);
        assert!((s.e_v - (m.qd - s.zeta_d)).norm() < 1e-15);
    }

    #[test]
    fn gain_checks_name_the_gain() {
        assert!(check_positive("eps", 0.08).is_ok());
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = check_positive("eps", bad).unwrap_err();
            assert_eq!(e.gain, "eps");
            assert!(e
                .to_string()
                .starts_with("invalid gain eps: expected a finite value > 0"));
        }
        let e = check_positive_diagonal("gamma", &Vector::<2>::new(1.0, 0.0)).unwrap_err();
        assert!(e.reason.contains("got 0 at 1"), "{e}");
        let indefinite = Matrix::<2, 2>::new(1.0, 0.0, 0.0, -1.0);
        assert!(check_positive_definite("kd", &indefinite).is_err());
        // Only the symmetric part matters for xᵀ K x > 0.
        let skewed = Matrix::<2, 2>::new(1.0, 5.0, -5.0, 1.0);
        assert!(check_positive_definite("kd", &skewed).is_ok());
    }
}
