//! The inner law (3.10) that every model-based controller shares, and its gains.

use super::{
    all_finite, check_inputs, check_positive_definite, ControlError, GainError, Measurement,
    NominalModel, Reference, SlidingVariables,
};
use crate::model::{phi1_unphysical_inertia, unphysical_parameter};
use crate::{Matrix, Model, Real, Regressor, Vector};

/// The gains of the inner law (3.10) and of PD (4.15): K_D and the Λ of the error variables (3.9), both
/// positive definite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains<const N: usize, T = f64> {
    /// K_D.
    pub kd: Matrix<N, N, T>,
    /// Λ of (3.9).
    pub lambda: Matrix<N, N, T>,
}

impl<const N: usize, T: Real> Gains<N, T> {
    /// K_D = diag(kd), Λ = diag(lambda).
    pub fn diagonal(kd: [T; N], lambda: [T; N]) -> Self {
        Gains {
            kd: Matrix::from_diagonal(&Vector::from(kd)),
            lambda: Matrix::from_diagonal(&Vector::from(lambda)),
        }
    }

    /// K_D and Λ positive definite (3.9), (3.10): with either indefinite, e_v → 0 no longer drives e to 0,
    /// or V no longer decreases.
    pub(crate) fn check(&self) -> Result<(), GainError> {
        check_positive_definite("kd", &self.kd)?;
        check_positive_definite("lambda", &self.lambda)
    }
}

/// The inner law (3.10) on a nominal model:
/// `τ0 = M̂ζ̈ + Ĉζ̇ + F̂ζ̇ + ĝ − Q̂ − K_D e_v = Y0φ̂0 + Y1φ̂1 + Y2φ̂2 − K_D e_v`, with
/// `Y = regressor(q, q̇, ζ̇, ζ̈)` (the jets' thrust Q̂ is in Y2's columns).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InnerLaw<M, const N: usize, const P0: usize, const P1: usize, T = f64> {
    nominal: NominalModel<M, P0, P1, T>,
    gains: Gains<N, T>,
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, T: Real>
    InnerLaw<M, N, P0, P1, T>
{
    /// The law on `nominal` with `gains`; refused if a gain is not positive definite, a nominal
    /// parameter is not finite, a nominal mass or moment of inertia is negative
    /// ([`crate::model::unphysical_parameter`]) or a nominal time-varying inertia is one no body has
    /// ([`crate::model::unphysical_inertia`]).
    pub fn new(nominal: NominalModel<M, P0, P1, T>, gains: Gains<N, T>) -> Result<Self, GainError> {
        gains.check()?;
        let finite =
            all_finite(&nominal.phi0) && all_finite(&nominal.phi1) && all_finite(&nominal.phi2);
        if !finite {
            return Err(GainError::new(
                "nominal",
                "expected finite nominal parameters φ̂0, φ̂1, φ̂2",
            ));
        }
        let unphysical = unphysical_parameter(&M::PHI0_NAMES, nominal.phi0.as_slice())
            .or_else(|| unphysical_parameter(&M::PHI1_NAMES, nominal.phi1.as_slice()));
        if let Some((parameter, value)) = unphysical {
            return Err(GainError::new(
                "nominal",
                format_args!(
                    "expected masses and moments of inertia >= 0, got {parameter} = {value}"
                ),
            ));
        }
        if let Some(u) = phi1_unphysical_inertia::<M, N, P0, P1, _>(&nominal.phi1) {
            return Err(GainError::new(
                "nominal",
                format_args!(
                    "expected inertias a body can have (principal moments each at most the sum of the \
                     other two, none on a zero mass), got {u}"
                ),
            ));
        }
        Ok(InnerLaw { nominal, gains })
    }

    /// The nominal model.
    pub fn nominal(&self) -> &NominalModel<M, P0, P1, T> {
        &self.nominal
    }

    /// K_D and Λ.
    pub fn gains(&self) -> &Gains<N, T> {
        &self.gains
    }

    /// The start of every step: the inputs checked, the error variables (3.9), and the regressor at
    /// (q, q̇, ζ̇, ζ̈).
    #[allow(clippy::type_complexity)]
    pub fn prepare(
        &self,
        t: T,
        m: &Measurement<N, T>,
        r: &Reference<N, T>,
    ) -> Result<(SlidingVariables<N, T>, Regressor<N, P0, P1, T>), ControlError> {
        check_inputs(t, m, r)?;
        let s = SlidingVariables::new(&self.gains.lambda, m, r);
        let y = self
            .nominal
            .model
            .regressor(&m.q, &m.qd, &s.zeta_d, &s.zeta_dd);
        Ok((s, y))
    }

    /// (3.10) with the time-varying parameters `phi1`, `phi2` (an adaptive estimate, or the nominal ones):
    /// `Y0φ̂0 + Y1φ1 + Y2φ2 − K_D e_v`.
    pub fn torque_with(
        &self,
        s: &SlidingVariables<N, T>,
        y: &Regressor<N, P0, P1, T>,
        phi1: &Vector<P1, T>,
        phi2: &Vector<P1, T>,
    ) -> Vector<N, T> {
        y.torque(&self.nominal.phi0, phi1, phi2) - self.gains.kd * s.e_v
    }

    /// (3.10) on the nominal model.
    pub fn torque(&self, s: &SlidingVariables<N, T>, y: &Regressor<N, P0, P1, T>) -> Vector<N, T> {
        self.torque_with(s, y, &self.nominal.phi1, &self.nominal.phi2)
    }
}
