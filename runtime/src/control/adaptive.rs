//! Adaptive control with polynomial-in-time parameters, Theorem 3.3.

use super::estimate::Estimates;
use super::{
    check_positive, check_positive_diagonal, check_torque, Controller, GainError, InnerLaw,
    Measurement, NominalModel, Reference, Torque,
};
use crate::{Model, Vector};

/// Adaptive control of Theorem 3.3 with `K = n + 1` polynomial coefficients.
///
/// The time-varying parameters are polynomials in time (3.32), as deviations from the nominal model:
/// `φ1 = φ̂1,nom + k0 + k1 t + … + kn tⁿ` and `φ2 = φ̇1 = k1 + 2 k2 t + … + n kn tⁿ⁻¹`, so that
/// `Y1φ1 + Y2φ2 = Y1φ̂1,nom + Y1 k0 + Σ_{j≥1} (Y1 t + j Y2) tʲ⁻¹ kj` (3.30, with E11, E23).
///
/// Control law (3.33): `τ = Y0φ̂0 + Y1φ̂1(t) + Y2φ̂2(t) − K_D e_v`, with φ̂1(t) = φ̂1,nom + Σ k̂j tʲ and
/// φ̂2(t) = φ̂2,nom + Σ j k̂j tʲ⁻¹. Adaptation (3.34), errata E11/E23 fixed:
/// `k̂0' = −Γ0 Y1ᵀ e_v`, `k̂j' = −Γj ((Y1 t + j Y2) tʲ⁻¹)ᵀ e_v`, integrated by explicit Euler at Ts, each Γj
/// diagonal. `K = 2` (order 1) is the constant-flow Case 4 of section 4.4, (4.20)–(4.23).
///
/// With [`PolynomialAdaptive::with_projection`] each k̂j is kept in a box after every update (the
/// projection modification, see the [module documentation](super)); with
/// [`PolynomialAdaptive::with_sigma_modification`] the update leaks toward k̂(0) (the σ-modification).
///
/// **The parametrisation needs φ̂2,nom = 0.** The truth of (3.32) has φ2 = φ̇1, while the estimates give
/// φ̂2 = φ̂2,nom + dφ̂1/dt: with nominal rates φ̂2,nom ≠ 0 no coefficients k make φ̃ ≡ 0, and
/// V̇ = −e_vᵀ(K_D + ½F)e_v of the proof keeps a term e_vᵀ Y2 φ̂2,nom that no adaptation removes. A nominal
/// model with rates (section 4.4's ṁ_p = 0.01, İ_p = 0.001) is therefore carried by k̂1(0) instead:
/// [`PolynomialAdaptive::with_nominal_rates_in_k1`].
///
/// **Sampled, the law has a horizon.** The regressor of k̂j grows like tʲ, so the effective adaptation gain
/// grows like t²ʲ, and past some time the explicit Euler step at Ts no longer keeps V from growing, which
/// the continuous-time proof forbids: on the NSK arm with the thesis' gains, ideal sensing and the true
/// payload constant, Case 4 (`K = 2`) diverges at 27 s at Ts = 2 ms and at 39 s at 1 ms
/// (`tests/simulation.rs`, `case_4_sampled_has_a_horizon_that_the_projection_removes`), where `K = 1` runs
/// on. A projection box (or a smaller Ts, or restarting the time origin) keeps a long run bounded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolynomialAdaptive<M, const N: usize, const P0: usize, const P1: usize, const K: usize> {
    law: InnerLaw<M, N, P0, P1>,
    /// The diagonals of Γ0 … Γn.
    gamma: [Vector<P1>; K],
    /// Sample period Ts.
    ts: f64,
    k: Estimates<P1, K>,
    /// σ ≥ 0 of the σ-modification (0: the gradient law (3.34) as printed).
    sigma: f64,
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, const K: usize>
    PolynomialAdaptive<M, N, P0, P1, K>
{
    /// Theorem 3.3 with k̂j(0) = 0, Γj = diag(`gamma[j]`) (entries > 0) and sample period `ts`. The nominal
    /// φ̂2 of `law` should be 0 (see the type's documentation and
    /// [`PolynomialAdaptive::with_nominal_rates_in_k1`]).
    pub fn new(
        law: InnerLaw<M, N, P0, P1>,
        gamma: [Vector<P1>; K],
        ts: f64,
    ) -> Result<Self, GainError> {
        if K == 0 {
            return Err(GainError::new(
                "gamma",
                "expected at least the coefficient k0 (K >= 1), got K = 0",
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
            sigma: 0.0,
        })
    }

    /// Moves the nominal rates φ̂2,nom of the law into k̂1(0) and sets φ̂2,nom = 0, so that
    /// φ̂2(t) = dφ̂1/dt for every k̂ and the true coefficients of (3.32) exist (see the type's
    /// documentation). The torque at t = 0 is unchanged (φ̂2(0) = k̂1(0)); later, φ̂1(t) grows with the
    /// nominal rates until the adaptation corrects them. Call it after
    /// [`PolynomialAdaptive::with_initial_coefficients`]: it adds the rates to k̂1(0). A no-op without
    /// nominal rates; refused for K = 1 with nominal rates (no k̂1 to carry them).
    pub fn with_nominal_rates_in_k1(mut self) -> Result<Self, GainError>
    where
        M: Clone,
    {
        let nominal = self.law.nominal();
        let rates = nominal.phi2;
        if rates.iter().all(|r| *r == 0.0) {
            return Ok(self);
        }
        if K < 2 {
            return Err(GainError::new(
                "nominal",
                format_args!(
                    "expected K >= 2 coefficients to carry the nominal rates φ̂2 in k̂1, got K = {K}"
                ),
            ));
        }
        let without_rates = NominalModel::new(
            nominal.model.clone(),
            nominal.phi0,
            nominal.phi1,
            Vector::zeros(),
        );
        self.law = InnerLaw::new(without_rates, *self.law.gains())?;
        let mut k = *self.k.initial();
        k[1] += rates;
        self.k.set_initial(k)?;
        Ok(self)
    }

    /// The σ-modification of the adaptation (3.34): `k̂j' = −Γj (Wjᵀ e_v + σ (k̂j − k̂j(0)))`, with
    /// W0 = Y1, Wj = (Y1 t + j Y2) tʲ⁻¹. Along the closed loop of Theorem 3.3,
    /// `V̇ = −e_vᵀ(K_D + ½F)e_v − σ Σ k̃jᵀ(k̂j − k̂j(0)) ≤ −e_vᵀ(K_D + ½F)e_v − ½σ‖k̃‖² + ½σ‖k − k̂(0)‖²`:
    /// the estimates stay bounded under a bounded disturbance (unmodelled friction, quantisation), at the
    /// price of a bias toward k̂(0), so that e no longer tends to 0 exactly. σ = 0 is the law as printed.
    /// Refused unless σ is finite and >= 0.
    pub fn with_sigma_modification(mut self, sigma: f64) -> Result<Self, GainError> {
        if !(sigma.is_finite() && sigma >= 0.0) {
            return Err(GainError::new(
                "sigma",
                format_args!("expected a finite value >= 0, got {sigma}"),
            ));
        }
        self.sigma = sigma;
        Ok(self)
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

    /// k̂j' of (3.34) for `w_ev` = Wjᵀ e_v, with the σ-modification: `−Γj (Wjᵀ e_v + σ (k̂j − k̂j(0)))`.
    fn rate(&self, j: usize, w_ev: Vector<P1>) -> Vector<P1> {
        let leak = (self.k.value()[j] - self.k.initial()[j]) * self.sigma;
        -self.gamma[j].component_mul(&(w_ev + leak))
    }
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, const K: usize>
    Controller<N> for PolynomialAdaptive<M, N, P0, P1, K>
{
    /// (3.33) with the adaptation (3.34) (σ-modified if set).
    fn step(&mut self, t: f64, m: &Measurement<N>, r: &Reference<N>) -> Torque<N> {
        let (s, y) = self.law.prepare(t, m, r)?;
        let (phi1, phi2) = self.parameters(t);
        let tau = check_torque(self.law.torque_with(&s, &y, &phi1, &phi2))?;
        let mut next = *self.k.value();
        // j = 0: W0 = Y1
        next[0] += self.rate(0, y.y1.transpose() * s.e_v) * self.ts;
        // j ≥ 1: Wj = (Y1 t + j Y2) t^(j−1)
        let mut tj1 = 1.0;
        for j in 1..K {
            let w = (y.y1 * t + y.y2 * j as f64) * tj1;
            next[j] += self.rate(j, w.transpose() * s.e_v) * self.ts;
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
