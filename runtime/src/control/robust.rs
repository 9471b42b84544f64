//! Robust (3.3.1–3.3.2), adaptive robust (Theorem 3.2, and (4.17)–(4.19)) and integral-saturation adaptive
//! robust (Theorem 3.4) control.

use super::estimate::Estimates;
use super::{
    check_positive, check_positive_definite, check_positive_diagonal, check_torque, max, norm,
    norm_squared, ControlError, Controller, GainError, InnerLaw, Measurement, Reference,
    SlidingVariables, Torque,
};
use crate::{Matrix, Model, Real, Regressor, Vector};

/// Which regressor columns the norm ‖Y‖ of the bounding function (3.15) is taken over (Frobenius norm).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RegressorNorm {
    /// ‖[Y1 Y2]‖_F: only the time-varying parameters are uncertain (φ0 known, as in section 4.4).
    TimeVarying,
    /// ‖[Y0 Y1 Y2]‖_F: all parameters uncertain.
    Full,
}

impl RegressorNorm {
    /// ‖Y‖²_F over the selected columns.
    pub fn squared<const N: usize, const P0: usize, const P1: usize, T: Real>(
        &self,
        y: &Regressor<N, P0, P1, T>,
    ) -> T {
        let tv = norm_squared(&y.y1) + norm_squared(&y.y2);
        match self {
            RegressorNorm::TimeVarying => tv,
            RegressorNorm::Full => tv + norm_squared(&y.y0),
        }
    }
}

/// The bounding function ρ(·) ≥ ‖Yφ̃‖ of the robust compensators.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BoundingFunction {
    /// (3.14): `ρ = ς0 + ς1‖x‖ + ς2‖x‖²`, x = [e; ė].
    Polynomial {
        /// ς0.
        c0: f64,
        /// ς1.
        c1: f64,
        /// ς2.
        c2: f64,
    },
    /// (3.15) with a known bound on φ̃ dropped: `ρ = (k_r/4)‖Y‖²_F`.
    Regressor {
        /// k_r > 0.
        kr: f64,
        /// Columns of Y in the norm.
        norm: RegressorNorm,
    },
}

impl BoundingFunction {
    /// Coefficients that make ρ a bound: k_r > 0, ς0, ς1, ς2 ≥ 0, all finite.
    fn check(&self) -> Result<(), GainError> {
        match *self {
            BoundingFunction::Polynomial { c0, c1, c2 } => {
                for (name, c) in [("c0", c0), ("c1", c1), ("c2", c2)] {
                    if !(c.is_finite() && c >= 0.0) {
                        return Err(GainError::new(
                            name,
                            format_args!("expected a finite coefficient >= 0 of the bounding function, got {c}"),
                        ));
                    }
                }
                Ok(())
            }
            BoundingFunction::Regressor { kr, .. } => check_positive("kr", kr),
        }
    }

    /// ρ at one sample.
    pub fn evaluate<const N: usize, const P0: usize, const P1: usize>(
        &self,
        s: &SlidingVariables<N>,
        y: &Regressor<N, P0, P1>,
    ) -> f64 {
        match *self {
            BoundingFunction::Polynomial { c0, c1, c2 } => {
                let x2 = s.e.norm_squared() + s.e_dot.norm_squared();
                let x = crate::Real::sqrt(x2);
                c0 + c1 * x + c2 * x2
            }
            BoundingFunction::Regressor { kr, norm } => 0.25 * kr * norm.squared(y),
        }
    }
}

/// The nonlinear compensators τ1 of 3.3.2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Compensator {
    /// (3.19): `τ1 = −(e_v/‖e_v‖) ρ` for e_v ≠ 0, else 0.
    Discontinuous,
    /// (3.20): `τ1 = −(e_v/‖e_v‖) ρ` if ‖e_v‖ > ε, `−(e_v/ε) ρ` if ‖e_v‖ ≤ ε.
    Saturation {
        /// Boundary-layer thickness ε > 0.
        eps: f64,
    },
    /// (3.21): `τ1 = −ρ tanh((a + b t) e_v)`, element-wise.
    Smooth {
        /// a > 0.
        a: f64,
        /// b > 0.
        b: f64,
    },
}

impl Compensator {
    /// A boundary layer ε > 0 (ε = 0 would divide 0 by 0 at e_v = 0) and a, b > 0, as (3.20)–(3.21) ask.
    fn check(&self) -> Result<(), GainError> {
        match *self {
            Compensator::Discontinuous => Ok(()),
            Compensator::Saturation { eps } => check_positive("eps", eps),
            Compensator::Smooth { a, b } => {
                check_positive("a", a)?;
                check_positive("b", b)
            }
        }
    }

    /// Whether the law holds at time t: the smooth compensator's gain a + b t must be positive (it is from
    /// t = 0 on, as the thesis runs it; a caller's earlier time may not be).
    pub fn admits(&self, t: f64) -> Result<(), ControlError> {
        match *self {
            Compensator::Smooth { a, b } if a + b * t <= 0.0 => Err(ControlError::BeforeStart),
            _ => Ok(()),
        }
    }

    /// τ1 for the bound ρ at time t (at a t that [`Compensator::admits`]).
    pub fn torque<const N: usize>(&self, t: f64, e_v: &Vector<N>, rho: f64) -> Vector<N> {
        match *self {
            Compensator::Discontinuous => unit_or_zero(e_v) * (-rho),
            Compensator::Saturation { eps } => e_v * (-rho / scaled_norm(e_v).max(eps)),
            Compensator::Smooth { a, b } => e_v.map(|x| -rho * crate::Real::tanh((a + b * t) * x)),
        }
    }
}

/// ‖x‖ without the underflow or overflow of its squares: the plain norm where it is safe (the same bits),
/// else the norm of x scaled by its largest entry, so that (3.19)'s unit vector has length 1 at
/// ‖e_v‖ = 1e-170 and 1e160 too (the plain norm gives 0 and ∞ there, and τ1 = 0).
fn scaled_norm<const N: usize>(x: &Vector<N>) -> f64 {
    let n = x.norm();
    if n > 1e-150 && n < 1e150 {
        return n;
    }
    let largest = x.amax();
    if largest == 0.0 || !largest.is_finite() {
        return n;
    }
    largest * (x / largest).norm()
}

/// e_v/‖e_v‖, or 0 at e_v = 0.
fn unit_or_zero<const N: usize>(x: &Vector<N>) -> Vector<N> {
    let n = scaled_norm(x);
    if n > 0.0 {
        x / n
    } else {
        Vector::zeros()
    }
}

/// Robust control (3.3.1–3.3.2): the inner law (3.10) `τ0 = Y0φ̂0 + Y1φ̂1 + Y2φ̂2 − K_D e_v` on the nominal
/// model, plus the outer law τ1 of a [`Compensator`] with a [`BoundingFunction`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Robust<M, const N: usize, const P0: usize, const P1: usize> {
    law: InnerLaw<M, N, P0, P1>,
    compensator: Compensator,
    bound: BoundingFunction,
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize> Robust<M, N, P0, P1> {
    /// Robust controller `τ = τ0 + τ1` (3.10), (3.19)–(3.21); refused if the compensator's or the bound's
    /// coefficients are not admissible.
    pub fn new(
        law: InnerLaw<M, N, P0, P1>,
        compensator: Compensator,
        bound: BoundingFunction,
    ) -> Result<Self, GainError> {
        compensator.check()?;
        bound.check()?;
        Ok(Self {
            law,
            compensator,
            bound,
        })
    }
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize> Controller<N>
    for Robust<M, N, P0, P1>
{
    /// (3.10) + (3.19) / (3.20) / (3.21).
    fn step(&mut self, t: f64, m: &Measurement<N>, r: &Reference<N>) -> Torque<N> {
        let (s, y) = self.law.prepare(t, m, r)?;
        self.compensator.admits(t)?;
        let rho = self.bound.evaluate(&s, &y);
        let tau0 = self.law.torque(&s, &y);
        check_torque(tau0 + self.compensator.torque(t, &s.e_v, rho))
    }

    fn reset(&mut self) {}
}

/// Which adaptive robust law [`AdaptiveRobust`] implements.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AdaptiveRobustForm {
    /// Theorem 3.2, (3.23)–(3.24): in e_v; ρ2 = (k_r/4)‖Y‖²; ρ̂1 in both branches;
    /// ρ̂1' = (Γ/k_r)‖e_v‖ outside the layer ‖e_v‖ > ε, 0 inside.
    Theorem32,
    /// Section 4.4, Case 3, (4.18)–(4.19) as printed (erratum E28): in e; the layer is ‖e‖ < ε and drops ρ̂1;
    /// ρ2 = ‖Y‖²; ρ̂1 = (Γ/k_r²)∫‖e_v‖dt, always updated.
    Section44,
}

/// The gains of the bound estimate of Theorem 3.2 (and of the first phase of Theorem 3.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveRobustGains<const N: usize, T = f64> {
    /// k_r > 0 of (3.15).
    pub kr: T,
    /// Boundary layer ε > 0.
    pub eps: T,
    /// Adaptation gains γ_i > 0, Γ = diag(γ): one bound estimate per joint.
    pub gamma: Vector<N, T>,
    /// Columns of Y in ρ2.
    pub norm: RegressorNorm,
}

impl<const N: usize, T: Real> AdaptiveRobustGains<N, T> {
    fn check(&self) -> Result<(), GainError> {
        check_positive("kr", self.kr)?;
        check_positive("eps", self.eps)?;
        check_positive_diagonal("gamma", &self.gamma)
    }
}

/// Adaptive robust control, Theorem 3.2: inner law (3.10) plus the outer law (3.23) with the bound estimate
/// (3.24); or, as an option, the variant (4.17)–(4.19) section 4.4 ran ([`AdaptiveRobustForm::Section44`]).
///
/// Γ = diag(γ_i): ρ̂1 has one entry per joint, and joint i's compensator uses ρ̂1,i
/// (`τ1,i = −(e_v,i/‖e_v‖)(ρ̂1,i/k_r + ρ2)`). With all γ_i equal (and the ρ̂1,i(0) equal, as ρ̂1(0) = 0
/// makes them) the entries stay equal and this is exactly the scalar law of the theorem, whose proof's
/// decrease of V holds. With unequal γ_i (section 4.4's (2, 1)) it is the per-joint variant the
/// experiment's notes allow, which the theorem does not cover: in V = ½ e_vᵀ M e_v + Σ_i ρ̃_i²/(2γ_i),
/// ρ̃_i = ρ1 − ρ̂1,i, its V̇ keeps Σ_i ρ̃_i (e_v,i²/‖e_v‖² − 1) ‖e_v‖/k_r, which is ≤ 0 while every ρ̂1,i ≤ ρ1
/// and may be positive once one exceeds ρ1 (the rate γ_i e_v,i²/(k_r ‖e_v‖) would cancel it, but is not the
/// theorem's law at equal gains; the estimates only grow either way). ρ2 uses the Frobenius norm of the
/// columns chosen by [`RegressorNorm`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveRobust<M, const N: usize, const P0: usize, const P1: usize, T = f64> {
    law: InnerLaw<M, N, P0, P1, T>,
    gains: AdaptiveRobustGains<N, T>,
    form: AdaptiveRobustForm,
    bound: BoundEstimate<N, T>,
}

/// What the bound-estimating laws of Theorems 3.2 and 3.4 keep: the estimate ρ̂1 (with its initial value and
/// box) and the sample period Ts of its Euler steps.
#[derive(Clone, Copy, Debug, PartialEq)]
struct BoundEstimate<const N: usize, T = f64> {
    rho1: Estimates<N, 1, T>,
    ts: T,
    /// In a scalar coarser than f64 (f32), the sum of the Euler steps in f64, of which ρ̂1 is the rounding:
    /// an increment Ts · rate below an ulp of ρ̂1 would round to 0 or to a whole ulp at each step (over 10⁶
    /// steps from ρ̂1 = 20, 1.91 × the growth). Unused in f64, where the sum is ρ̂1 itself, bit for bit.
    wide: Vector<N, f64>,
}

impl<const N: usize, T: Real> BoundEstimate<N, T> {
    /// ρ̂1(0) = 0, stepped every `ts` > 0.
    fn new(ts: T) -> Result<Self, GainError> {
        check_positive("ts", ts)?;
        Ok(BoundEstimate {
            rho1: Estimates::zero(),
            ts,
            wide: Vector::zeros(),
        })
    }

    /// ρ̂1 kept in `[lower, upper]`, `0 ≤ lower` (it bounds a norm).
    fn project(&mut self, lower: Vector<N, T>, upper: Vector<N, T>) -> Result<(), GainError> {
        self.rho1.set_projection([lower], [upper], true)
    }

    /// ρ̂1(0).
    fn start_at(&mut self, rho1: Vector<N, T>) -> Result<(), GainError> {
        self.rho1.set_initial([rho1])
    }

    fn value(&self) -> Vector<N, T> {
        self.rho1.value()[0]
    }

    /// One Euler step of ρ̂1' = `rate`.
    fn advance(&mut self, rate: Vector<N, T>) -> Result<(), ControlError> {
        let coarse = T::from_f64(1.0 + f64::EPSILON) == T::one();
        if !coarse {
            return self.rho1.advance([self.value() + rate * self.ts]);
        }
        // The wide sum where ρ̂1 is its rounding; after a reset, a new start or a clip, ρ̂1 itself.
        let value = self.value();
        let base = match self.wide.map(T::from_f64) == value {
            true => self.wide,
            false => value.map(T::to_f64),
        };
        let next = base + (rate * self.ts).map(T::to_f64);
        self.rho1.advance([next.map(T::from_f64)])?;
        self.wide = next;
        Ok(())
    }
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, T: Real>
    AdaptiveRobust<M, N, P0, P1, T>
{
    /// Theorem 3.2 with ρ̂1(0) = 0 and sample period `ts`.
    pub fn new(
        law: InnerLaw<M, N, P0, P1, T>,
        gains: AdaptiveRobustGains<N, T>,
        ts: T,
    ) -> Result<Self, GainError> {
        gains.check()?;
        Ok(Self {
            law,
            gains,
            form: AdaptiveRobustForm::Theorem32,
            bound: BoundEstimate::new(ts)?,
        })
    }

    /// Keeps ρ̂1 in the box `[lower, upper]` (entry-wise, `0 ≤ lower ≤ upper`; an infinite upper face is
    /// allowed): the projection modification of (3.24) / (4.19). After each Euler step ρ̂1 is clipped into
    /// the box (also ρ̂1(0)). With Γ diagonal this is the projection in the metric of the ρ̃ part of the
    /// Lyapunov function of Theorem 3.2, so as long as the true bound ρ1 lies in the box the projection
    /// takes nothing from the decrease of V the law has (see the [module documentation](super), and above
    /// for unequal γ_i). Refused if a face is NaN, `lower > upper`, `lower` +∞ or `lower < 0` (ρ̂1 bounds
    /// a norm).
    pub fn with_projection(
        mut self,
        lower: Vector<N, T>,
        upper: Vector<N, T>,
    ) -> Result<Self, GainError> {
        self.bound.project(lower, upper)?;
        Ok(self)
    }

    /// Selects the law.
    pub fn with_form(mut self, form: AdaptiveRobustForm) -> Self {
        self.form = form;
        self
    }

    /// Sets ρ̂1(0) (and the current estimate), projected into the box if one is set.
    pub fn with_initial_bound(mut self, rho1: Vector<N, T>) -> Result<Self, GainError> {
        self.bound.start_at(rho1)?;
        Ok(self)
    }

    /// Current ρ̂1.
    pub fn rho1(&self) -> Vector<N, T> {
        self.bound.value()
    }

    /// τ1 and the rate of ρ̂1 of the selected law.
    fn outer(
        &self,
        s: &SlidingVariables<N, T>,
        y: &Regressor<N, P0, P1, T>,
    ) -> (Vector<N, T>, Vector<N, T>) {
        let g = &self.gains;
        let rho1 = self.rho1();
        let ev_norm = norm(&s.e_v);
        let quarter = T::from_f64(0.25);
        match self.form {
            AdaptiveRobustForm::Theorem32 => {
                // (3.23), (3.24)
                let rho2 = quarter * g.kr * g.norm.squared(y);
                let scale = max(ev_norm, g.eps);
                let tau1 =
                    Vector::<N, T>::from_fn(|i, _| -(s.e_v[i] / scale) * (rho1[i] / g.kr + rho2));
                let rate = if ev_norm > g.eps {
                    g.gamma * (ev_norm / g.kr)
                } else {
                    Vector::zeros()
                };
                (tau1, rate)
            }
            AdaptiveRobustForm::Section44 => {
                // (4.18), (4.19)
                let rho2 = g.norm.squared(y);
                let e_norm = norm(&s.e);
                let tau1 = if e_norm >= g.eps {
                    Vector::<N, T>::from_fn(|i, _| -(s.e[i] / e_norm) * (rho1[i] / g.kr + rho2))
                } else {
                    s.e * (-rho2 / g.eps)
                };
                (tau1, g.gamma * (ev_norm / (g.kr * g.kr)))
            }
        }
    }
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize, T: Real>
    Controller<N, T> for AdaptiveRobust<M, N, P0, P1, T>
{
    /// (3.10) + (3.23), update (3.24); or (4.17) + (4.18), update (4.19).
    fn step(&mut self, t: T, m: &Measurement<N, T>, r: &Reference<N, T>) -> Torque<N, T> {
        let (s, y) = self.law.prepare(t, m, r)?;
        let tau0 = self.law.torque(&s, &y);
        let (tau1, rate) = self.outer(&s, &y);
        let tau = check_torque(tau0 + tau1)?;
        self.bound.advance(rate)?;
        Ok(tau)
    }

    fn reset(&mut self) {
        self.bound.rho1.reset();
    }

    fn estimates(&self, out: &mut [T]) -> usize {
        self.bound.rho1.write(out)
    }
}

/// The gains of Theorem 3.4: those of the bound estimate before t_ε, the integral gain after.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntegralSaturationGains<const N: usize> {
    /// k_r, ε, Γ and the norm of ρ2, as in [`AdaptiveRobust`].
    pub adaptive: AdaptiveRobustGains<N>,
    /// K_I, integral gain after t_ε, positive definite.
    pub ki: Matrix<N, N>,
    /// Switching time t_ε ≥ 0.
    pub t_eps: f64,
}

impl<const N: usize> IntegralSaturationGains<N> {
    fn check(&self) -> Result<(), GainError> {
        self.adaptive.check()?;
        check_positive_definite("ki", &self.ki)?;
        if !(self.t_eps.is_finite() && self.t_eps >= 0.0) {
            return Err(GainError::new(
                "t_eps",
                format_args!("expected a finite switching time >= 0, got {}", self.t_eps),
            ));
        }
        Ok(())
    }
}

/// Integral-saturation adaptive robust control, Theorem 3.4 (3.35)–(3.36), in the split-bound form that
/// section 4.4 ran (4.24), written in e_v as chapter 3 does:
///
/// * t ≤ t_ε: `τ1 = −(e_v/‖e_v‖)(ρ̂1/k_r + ρ2)` (0 at e_v = 0), with ρ̂1' = (Γ/k_r)‖e_v‖ outside the layer
///   ‖e_v‖ > ε and 0 inside (3.36);
/// * t > t_ε: ρ̂_f = ρ̂1(t_ε) is frozen and `τ1 = −(e_v/ε)(ρ̂_f/k_r + ρ2) − K_I ∫_{t_ε}^t e_v dt`.
///
/// Inner law (3.10); ρ2 = (k_r/4)‖Y‖²_F; Γ = diag(γ_i) per joint as in [`AdaptiveRobust`] (the theorem's
/// scalar law with equal γ_i, the per-joint variant described there with unequal ones). The integral is
/// advanced by explicit Euler after the torque of the step is computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntegralSaturation<M, const N: usize, const P0: usize, const P1: usize> {
    law: InnerLaw<M, N, P0, P1>,
    gains: IntegralSaturationGains<N>,
    bound: BoundEstimate<N>,
    rho_f: Option<Vector<N>>,
    integral: Vector<N>,
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize>
    IntegralSaturation<M, N, P0, P1>
{
    /// Theorem 3.4 with ρ̂1(0) = 0 and sample period `ts`.
    pub fn new(
        law: InnerLaw<M, N, P0, P1>,
        gains: IntegralSaturationGains<N>,
        ts: f64,
    ) -> Result<Self, GainError> {
        gains.check()?;
        Ok(Self {
            law,
            gains,
            bound: BoundEstimate::new(ts)?,
            rho_f: None,
            integral: Vector::zeros(),
        })
    }

    /// Keeps ρ̂1 in the box `[lower, upper]` (entry-wise, `0 ≤ lower ≤ upper`; an infinite upper face is
    /// allowed): the projection modification of (3.36). After each Euler step before t_ε, ρ̂1 is clipped
    /// into the box, so the frozen ρ̂_f = ρ̂1(t_ε) is in it too. With Γ diagonal this is the projection in
    /// the metric of the Lyapunov function of Theorem 3.4 (see the [module documentation](super)). Refused
    /// if a face is NaN, `lower > upper` or `lower < 0`.
    pub fn with_projection(
        mut self,
        lower: Vector<N>,
        upper: Vector<N>,
    ) -> Result<Self, GainError> {
        self.bound.project(lower, upper)?;
        Ok(self)
    }

    /// Sets ρ̂1(0) (and the current estimate), projected into the box if one is set.
    pub fn with_initial_bound(mut self, rho1: Vector<N>) -> Result<Self, GainError> {
        self.bound.start_at(rho1)?;
        Ok(self)
    }

    /// Current bound estimate (ρ̂1 before t_ε, ρ̂_f after).
    pub fn rho1(&self) -> Vector<N> {
        self.rho_f.unwrap_or(self.bound.value())
    }

    /// ∫_{t_ε}^t e_v dt.
    pub fn integral(&self) -> Vector<N> {
        self.integral
    }
}

impl<M: Model<N, P0, P1>, const N: usize, const P0: usize, const P1: usize> Controller<N>
    for IntegralSaturation<M, N, P0, P1>
{
    /// (3.10) + (3.35), update (3.36).
    fn step(&mut self, t: f64, m: &Measurement<N>, r: &Reference<N>) -> Torque<N> {
        let (s, y) = self.law.prepare(t, m, r)?;
        let tau0 = self.law.torque(&s, &y);
        let g = &self.gains.adaptive;
        let rho2 = 0.25 * g.kr * g.norm.squared(&y);
        let ev_norm = s.e_v.norm();
        if t <= self.gains.t_eps {
            let rho1 = self.bound.value();
            let u = unit_or_zero(&s.e_v);
            let tau1 = Vector::<N>::from_fn(|i, _| -u[i] * (rho1[i] / g.kr + rho2));
            let tau = check_torque(tau0 + tau1)?;
            if ev_norm > g.eps {
                self.bound.advance(g.gamma * (ev_norm / g.kr))?;
            }
            Ok(tau)
        } else {
            let rho_f = self.rho_f.unwrap_or(self.bound.value());
            let tau1 = Vector::<N>::from_fn(|i, _| -(s.e_v[i] / g.eps) * (rho_f[i] / g.kr + rho2))
                - self.gains.ki * self.integral;
            let tau = check_torque(tau0 + tau1)?;
            let next = self.integral + s.e_v * self.bound.ts;
            if !super::all_finite(&next) {
                return Err(ControlError::NonFiniteTorque);
            }
            self.rho_f = Some(rho_f);
            self.integral = next;
            Ok(tau)
        }
    }

    fn reset(&mut self) {
        self.bound.rho1.reset();
        self.rho_f = None;
        self.integral = Vector::zeros();
    }

    fn estimates(&self, out: &mut [f64]) -> usize {
        let rho = self.rho1();
        let k = N.min(out.len());
        out[..k].copy_from_slice(&rho.as_slice()[..k]);
        k
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (3.19) and (3.20) give |τ1| = ρ for every e_v outside the boundary layer, however small or large
    /// its norm: the squares of 1e-170 underflow and those of 1e160 overflow.
    #[test]
    fn the_compensators_keep_their_magnitude_at_extreme_errors() {
        let rho = 3.0;
        for x in [1e-170, 1e-160, 1e-3, 1.0, 1e160, 1e300] {
            let e_v = Vector::<2>::new(x, -x);
            let unit = Vector::<2>::new(-1.0, 1.0) / 2f64.sqrt();
            let tau = Compensator::Discontinuous.torque(0.0, &e_v, rho);
            assert!((tau - unit * rho).amax() < 1e-15, "{x}: {tau}");
            if x > 1e-3 {
                let tau = Compensator::Saturation { eps: 1e-3 }.torque(0.0, &e_v, rho);
                assert!((tau - unit * rho).amax() < 1e-15, "{x}: {tau}");
            }
        }
        assert_eq!(
            Compensator::Discontinuous.torque(0.0, &Vector::<2>::zeros(), rho),
            Vector::<2>::zeros()
        );
    }
}
