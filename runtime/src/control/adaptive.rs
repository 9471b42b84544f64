//! Adaptive control with polynomial-in-time parameters, Theorem 3.3.

use super::estimate::Estimates;
use super::{
    check_positive, check_positive_diagonal, check_torque, Controller, GainError, InnerLaw,
    Measurement, Reference, Torque,
};
use crate::{Model, Vector};

/// Adaptive control of Theorem 3.3 with `K = n + 1` polynomial coefficients.
///
/// The time-varying parameters are modelled as deviations from the nominal model (3.32):
/// `φ1 = φ̂1,nom + k0 + k1 t + … + kn tⁿ`, `φ2 = φ̂2,nom + k1 + 2 k2 t + … + n kn tⁿ⁻¹`, so that
/// `Y1φ1 + Y2φ2 = Y1φ̂1,nom + Y2φ̂2,nom + Y1 k0 + Σ_{j≥1} (Y1 t + j Y2) tʲ⁻¹ kj` (3.30, with E11, E23).
///
/// Control law (3.33): `τ = Y0φ̂0 + Y1φ̂1(t) + Y2φ̂2(t) − K_D e_v`, with φ̂1(t) = φ̂1,nom + Σ k̂j tʲ and
/// φ̂2(t) = φ̂2,nom + Σ j k̂j tʲ⁻¹. Adaptation (3.34), errata E11/E23 fixed:
/// `k̂0' = −Γ0 Y1ᵀ e_v`, `k̂j' = −Γj ((Y1 t + j Y2) tʲ⁻¹)ᵀ e_v`, integrated by explicit Euler at Ts, each Γj
/// diagonal. `K = 2` (order 1) is the constant-flow Case 4 of section 4.4, (4.20)–(4.23).
///
/// With [`PolynomialAdaptive::with_projection`] each k̂j is kept in a box after every update (the
/// projection modification, see the [module documentation](super)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolynomialAdaptive<M, const N: usize, const P0: usize, const P1: usize, const K: usize> {
    law: InnerLaw<M, N, P0, P1>,
    /// The diagonals of Γ0 … Γn.
    gamma: [Vector<P1>; K],
    /// Sample period Ts.
    ts: f64,
    k: Estimates<P1, K>,
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, const K: usize>
    PolynomialAdaptive<M, N, P0, P1, K>
{
    /// Theorem 3.3 with k̂j(0) = 0, Γj = diag(`gamma[j]`) (entries > 0) and sample period `ts`.
    pub fn new(
        law: InnerLaw<M, N, P0, P1>,
        gamma: [Vector<P1>; K],
        ts: f64,
    ) -> Result<Self, GainError> {
        if K == 0 {
            return Err(GainError::new(
                "gamma",
                "at least the coefficient k0 is needed (K ≥ 1)",
            ));
        }
        for g in &gamma {
            check_positive_diagonal("gamma", g)?;
        }
        check_positive("ts", ts)?;
        Ok(Self {
            law,
            gamma,
            ts,
            k: Estimates::zero(),
        })
    }

    /// Keeps each coefficient k̂j in the box `[lower[j], upper[j]]` (entry-wise; infinite faces allowed):
    /// the projection modification of the adaptation (3.34). After each Euler step every k̂j is clipped into
    /// its box, and so are k̂j(0). With Γj diagonal the clip is the projection in the metric
    /// ½ Σ k̃jᵀ Γj⁻¹ k̃j of the Lyapunov function of Theorem 3.3, so if the true coefficients lie in the boxes
    /// the decrease of V is kept (see the [module documentation](super)). Refused if a face is NaN or
    /// `lower > upper`.
    pub fn with_projection(
        mut self,
        lower: [Vector<P1>; K],
        upper: [Vector<P1>; K],
    ) -> Result<Self, GainError> {
        self.k.set_projection(lower, upper, false)?;
        Ok(self)
    }

    /// Sets k̂j(0) (and the current estimates), projected into the boxes if they are set.
    pub fn with_initial_coefficients(mut self, k: [Vector<P1>; K]) -> Result<Self, GainError> {
        self.k.set_initial(k)?;
        Ok(self)
    }

    /// Current estimates k̂0 … k̂n.
    pub fn coefficients(&self) -> &[Vector<P1>; K] {
        self.k.value()
    }

    /// φ̂1(t) and φ̂2(t) from the current k̂.
    pub fn parameters(&self, t: f64) -> (Vector<P1>, Vector<P1>) {
        let nominal = self.law.nominal();
        let mut phi1 = nominal.phi1;
        let mut phi2 = nominal.phi2;
        let mut tj = 1.0; // t^j
        let mut tj1 = 0.0; // t^(j−1)
        for (j, kj) in self.k.value().iter().enumerate() {
            phi1 += kj * tj;
            phi2 += kj * (j as f64 * tj1);
            tj1 = tj;
            tj *= t;
        }
        (phi1, phi2)
    }
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, const K: usize>
    Controller<N> for PolynomialAdaptive<M, N, P0, P1, K>
{
    /// (3.33) with the adaptation (3.34).
    fn step(&mut self, t: f64, m: &Measurement<N>, r: &Reference<N>) -> Torque<N> {
        let (s, y) = self.law.prepare(t, m, r)?;
        let (phi1, phi2) = self.parameters(t);
        let tau = check_torque(self.law.torque_with(&s, &y, &phi1, &phi2))?;
        let mut next = *self.k.value();
        // j = 0: k̂0' = −Γ0 Y1ᵀ e_v
        next[0] -= self.gamma[0].component_mul(&(y.y1.transpose() * s.e_v)) * self.ts;
        // j ≥ 1: k̂j' = −Γj ((Y1 t + j Y2) t^(j−1))ᵀ e_v
        let mut tj1 = 1.0;
        for (j, (kj, gj)) in next.iter_mut().zip(&self.gamma).enumerate().skip(1) {
            let w = (y.y1 * t + y.y2 * j as f64) * tj1;
            *kj -= gj.component_mul(&(w.transpose() * s.e_v)) * self.ts;
            tj1 *= t;
        }
        // the projection modification: clip after the Euler step (a no-op without a box)
        self.k.advance(next)?;
        Ok(tau)
    }

    fn reset(&mut self) {
        self.k.reset();
    }

    /// k̂0 entries, then k̂1, … (P1 each).
    fn estimates(&self, out: &mut [f64]) -> usize {
        self.k.write(out)
    }
}
