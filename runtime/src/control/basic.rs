//! Cases 1 and 2 of section 4.4, a torque-limit wrapper, and a controller in another scalar in an f64 loop.

use super::{
    check_inputs, check_torque, clamp_symmetric, ControlError, Controller, GainError, Gains,
    InnerLaw, Measurement, Reference, SlidingVariables, Torque,
};
use crate::{Model, Real, Vector};

/// Case 1, PD control (4.15) with the sign of erratum E26: `τ = −K_D e_v = −K_D (ė + Λe)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pd<const N: usize, T = f64> {
    gains: Gains<N, T>,
}

impl<const N: usize, T: Real> Pd<N, T> {
    /// PD with gains K_D and Λ, both positive definite.
    pub fn new(gains: Gains<N, T>) -> Result<Self, GainError> {
        gains.check()?;
        Ok(Self { gains })
    }

    /// K_D and Λ.
    pub fn gains(&self) -> &Gains<N, T> {
        &self.gains
    }
}

impl<const N: usize, T: Real> Controller<N, T> for Pd<N, T> {
    /// (4.15): `τ = −K_D e_v`.
    fn step(&mut self, t: T, m: &Measurement<N, T>, r: &Reference<N, T>) -> Torque<N, T> {
        check_inputs(t, m, r)?;
        let s = SlidingVariables::new(&self.gains.lambda, m, r);
        check_torque(-(self.gains.kd * s.e_v))
    }

    fn reset(&mut self) {}
}

/// Case 2, the "computed torque" law as the thesis uses it (4.16), i.e. the Slotine–Li passivity law without
/// the mass-rate term (E27): `τ = M̂ζ̈ + Ĉζ̇ + ĝ − K_D e_v`, on the nominal model.
///
/// M̂ζ̈ + Ĉζ̇ + ĝ is computed as `Y0φ̂0 + Y1φ̂1` with `Y = regressor(q, q̇, ζ̇, ζ̈)`: the Y2 columns give
/// F̂ζ̇ − Q̂, the mass-rate term and a jet's thrust ([`Model::flux_force`]), which (4.16) leaves out — so on
/// an arm with a jet the default does not compensate its thrust either. With
/// [`ComputedTorque::with_mass_rate`] it becomes the full inner law (3.10) (with τ1 = 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComputedTorque<M, const N: usize, const P0: usize, const P1: usize, T = f64> {
    law: InnerLaw<M, N, P0, P1, T>,
    mass_rate: bool,
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, T: Real>
    ComputedTorque<M, N, P0, P1, T>
{
    /// (4.16) with `law`'s nominal model and gains, without F̂ and Q̂.
    pub fn new(law: InnerLaw<M, N, P0, P1, T>) -> Self {
        Self {
            law,
            mass_rate: false,
        }
    }

    /// Includes Y2 φ̂2 = F̂ζ̇ − Q̂ (the inner law (3.10) with τ1 = 0): the mass-rate term, and the thrust of a
    /// jet at the nominal rates φ̂2.
    pub fn with_mass_rate(mut self, on: bool) -> Self {
        self.mass_rate = on;
        self
    }

    /// The inner law.
    pub fn law(&self) -> &InnerLaw<M, N, P0, P1, T> {
        &self.law
    }
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, T: Real>
    Controller<N, T> for ComputedTorque<M, N, P0, P1, T>
{
    /// (4.16): `τ = Y0φ̂0 + Y1φ̂1 (+ Y2φ̂2) − K_D e_v`.
    fn step(&mut self, t: T, m: &Measurement<N, T>, r: &Reference<N, T>) -> Torque<N, T> {
        let (s, y) = self.law.prepare(t, m, r)?;
        let nominal = self.law.nominal();
        let phi2 = if self.mass_rate {
            nominal.phi2
        } else {
            Vector::zeros()
        };
        check_torque(self.law.torque_with(&s, &y, &nominal.phi1, &phi2))
    }

    fn reset(&mut self) {}
}

/// Per-joint torque limits around any controller: each joint's torque is clipped to `[−|limit_i|, |limit_i|]`
/// (an infinite limit leaves the joint free). A NaN limit is refused with [`ControlError::InvalidLimit`], and
/// a non-finite torque of the inner controller (a user's, which the built-in ones never return) with
/// [`ControlError::NonFiniteTorque`]: a clamp would pass a NaN on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Saturate<C, const N: usize, T = f64> {
    /// The controller.
    pub inner: C,
    /// Per-joint limits (positive).
    pub limit: Vector<N, T>,
}

impl<C, const N: usize, T> Saturate<C, N, T> {
    /// Wraps `inner` with per-joint limits.
    pub fn new(inner: C, limit: Vector<N, T>) -> Self {
        Self { inner, limit }
    }
}

impl<C: Controller<N, T>, const N: usize, T: Real> Controller<N, T> for Saturate<C, N, T> {
    fn step(&mut self, t: T, m: &Measurement<N, T>, r: &Reference<N, T>) -> Torque<N, T> {
        #[allow(clippy::eq_op)]
        if self.limit.iter().any(|l| l != l) {
            return Err(ControlError::InvalidLimit);
        }
        let mut out = check_torque(self.inner.step(t, m, r)?)?;
        for (u, l) in out.iter_mut().zip(self.limit.iter()) {
            *u = clamp_symmetric(*u, *l).ok_or(ControlError::InvalidLimit)?;
        }
        Ok(out)
    }

    fn reset(&mut self) {
        self.inner.reset();
    }

    fn estimates(&self, out: &mut [T]) -> usize {
        self.inner.estimates(out)
    }
}

/// A controller computing in the scalar `T` (an MCU's `f32`) run by an `f64` loop, as the
/// [`crate::sim::Simulator`]'s: each sample's time, measurement and reference rounded to `T` (what the
/// MCU's sensors and trajectory generator hand it), its torque widened back to `f64`. So a simulation
/// closes the loop through the rounding the controller will see on the target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InScalar<C, T> {
    /// The controller in `T`.
    pub inner: C,
    scalar: core::marker::PhantomData<T>,
}

impl<C, T> InScalar<C, T> {
    /// Wraps `inner`, a controller in `T`.
    pub fn new(inner: C) -> Self {
        Self {
            inner,
            scalar: core::marker::PhantomData,
        }
    }
}

impl<C: Controller<N, T>, const N: usize, T: Real> Controller<N> for InScalar<C, T> {
    fn step(&mut self, t: f64, m: &Measurement<N>, r: &Reference<N>) -> Torque<N> {
        let round = |x: &Vector<N>| x.map(T::from_f64);
        let m = Measurement {
            q: round(&m.q),
            qd: round(&m.qd),
        };
        let r = Reference {
            q: round(&r.q),
            qd: round(&r.qd),
            qdd: round(&r.qdd),
        };
        let tau = self.inner.step(T::from_f64(t), &m, &r)?;
        Ok(tau.map(T::to_f64))
    }

    fn reset(&mut self) {
        self.inner.reset();
    }

    /// The first [`IN_SCALAR_ESTIMATES`] estimates, widened to `f64` (through a buffer on the stack:
    /// nothing allocates).
    fn estimates(&self, out: &mut [f64]) -> usize {
        let mut buffer = [T::zero(); IN_SCALAR_ESTIMATES];
        let n = self.inner.estimates(&mut buffer).min(out.len());
        for (o, b) in out.iter_mut().zip(&buffer[..n]) {
            *o = b.to_f64();
        }
        n
    }
}

/// The most estimates [`InScalar`]'s [`Controller::estimates`] passes on.
pub const IN_SCALAR_ESTIMATES: usize = 256;
