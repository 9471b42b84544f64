//! Controllers around controllers, for the experiment's variants (issue 16): a friction feed-forward added to
//! any law, and the error rate ė as the appendix code pau8.c computes it. Each checks its own inputs, as the
//! controllers of `tvdyn::control` do: a non-finite input is [`ControlError::NonFiniteInput`], a non-finite
//! torque [`ControlError::NonFiniteTorque`], and on an error the wrapper's state is left as it was. A step
//! allocates nothing.

use tvdyn::control::{
    check_inputs, ControlError, Controller, GainError, Measurement, Reference, Torque,
};
use tvdyn::{Matrix, Vector};

/// `Ok(tau)` if every entry is finite.
fn finite_torque<const N: usize>(tau: Vector<N>) -> Torque<N> {
    if all_finite(&tau) {
        Ok(tau)
    } else {
        Err(ControlError::NonFiniteTorque)
    }
}

fn all_finite<const R: usize, const C: usize>(x: &Matrix<R, C>) -> bool {
    x.iter().all(|v| v.is_finite())
}

/// A refusal of `gain`, saying what was expected and what was given.
fn refuse(gain: &'static str, expected: &str, got: impl std::fmt::Display) -> GainError {
    GainError::new(gain, format_args!("expected {expected}, got {got}"))
}

/// Any controller plus the feed-forward of a known Coulomb friction along the reference:
/// `τ = τ_inner + f_c tanh(q̇_d / v_f)`, the plant's friction model evaluated at q̇_d instead of the unknown
/// q̇. The thesis' controllers leave the bearing friction (Table 4.1) unmodelled; this is what compensating
/// it would add.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionFeedforward<C, const N: usize> {
    inner: C,
    level: Vector<N>,
    velocity: f64,
}

impl<C, const N: usize> FrictionFeedforward<C, N> {
    /// `inner` plus `level` tanh(q̇_d / `velocity`); refused unless every level is finite and >= 0 and the
    /// velocity scale finite and > 0.
    pub fn new(inner: C, level: Vector<N>, velocity: f64) -> Result<Self, GainError> {
        if let Some(bad) = level.iter().find(|f| !(f.is_finite() && **f >= 0.0)) {
            return Err(refuse("friction_level", "finite friction levels >= 0", bad));
        }
        if !(velocity.is_finite() && velocity > 0.0) {
            return Err(refuse(
                "friction_velocity",
                "a finite velocity scale > 0",
                velocity,
            ));
        }
        Ok(Self {
            inner,
            level,
            velocity,
        })
    }

    /// f_c tanh(q̇_d / v_f).
    pub fn feedforward(&self, r: &Reference<N>) -> Vector<N> {
        self.level
            .zip_map(&r.qd, |fc, v| fc * (v / self.velocity).tanh())
    }
}

impl<C: Controller<N>, const N: usize> Controller<N> for FrictionFeedforward<C, N> {
    fn step(&mut self, t: f64, m: &Measurement<N>, r: &Reference<N>) -> Torque<N> {
        check_inputs(t, m, r)?;
        let tau = self.inner.step(t, m, r)?;
        finite_torque(tau + self.feedforward(r))
    }

    fn reset(&mut self) {
        self.inner.reset();
    }

    fn estimates(&self, out: &mut [f64]) -> usize {
        self.inner.estimates(out)
    }
}

/// Any controller fed the error rate pau8.c computes, `ė_k = (e_k − e_{k−1}) / Ts` (0 at the first sample,
/// as the arm starts on the reference at rest), instead of the measured velocity minus the analytic
/// q̇_d(t_k). The inner law sees the velocity `q̇_d(t_k) + ė_k`, so its ė, ζ̈ = q̈_d − Λė and e_v = ė + Λe
/// are pau8.c's exactly. With the backward-difference velocity of the rig, the two rates differ by
/// `q̇_d(t_k) − (q_d(t_k) − q_d(t_{k−1}))/Ts ≈ q̈_d Ts / 2`: at perfect tracking pau8.c's rate is 0, the
/// measured one ≈ −q̈_d Ts/2. The same shift reaches the q̇ of Ĉ(q, q̇), where pau8.c uses the differenced
/// position: at most |q̈_d| Ts / 2 = 0.015 rad/s on the experiment's trajectory, below the velocity's
/// quantisation step of 0.02 rad/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DifferencedError<C, const N: usize> {
    inner: C,
    ts: f64,
    previous: Option<Vector<N>>,
}

impl<C, const N: usize> DifferencedError<C, N> {
    /// `inner` stepped every `ts` (> 0, finite) with the differenced error rate.
    pub fn new(inner: C, ts: f64) -> Result<Self, GainError> {
        if !(ts.is_finite() && ts > 0.0) {
            return Err(refuse("ts", "a finite sample period > 0", ts));
        }
        Ok(Self {
            inner,
            ts,
            previous: None,
        })
    }
}

impl<C: Controller<N>, const N: usize> Controller<N> for DifferencedError<C, N> {
    fn step(&mut self, t: f64, m: &Measurement<N>, r: &Reference<N>) -> Torque<N> {
        check_inputs(t, m, r)?;
        let e = m.q - r.q;
        let e_dot = self
            .previous
            .map_or_else(Vector::zeros, |p| (e - p) / self.ts);
        let seen = Measurement {
            q: m.q,
            qd: r.qd + e_dot,
        };
        let tau = self.inner.step(t, &seen, r)?;
        self.previous = Some(e);
        Ok(tau)
    }

    fn reset(&mut self) {
        self.inner.reset();
        self.previous = None;
    }

    fn estimates(&self, out: &mut [f64]) -> usize {
        self.inner.estimates(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tvdyn::control::{Gains, Pd};

    fn pd() -> Pd<2> {
        Pd::new(Gains::diagonal([10.0, 5.0], [2.0, 4.0])).unwrap()
    }

    fn reference(t: f64) -> Reference<2> {
        Reference {
            q: Vector::<2>::new(t * t, -t),
            qd: Vector::<2>::new(2.0 * t, -1.0),
            qdd: Vector::<2>::new(2.0, 0.0),
        }
    }

    #[test]
    fn friction_feedforward_adds_fc_tanh_of_the_reference_velocity() {
        let mut c = FrictionFeedforward::new(pd(), Vector::<2>::new(7.84, 2.94), 0.01).unwrap();
        let r = reference(0.003);
        let m = Measurement { q: r.q, qd: r.qd };
        // on the reference PD gives 0: the torque is the feed-forward alone
        let tau = c.step(0.003, &m, &r).unwrap();
        let want = [7.84 * 0.6f64.tanh(), -2.94 * 100.0f64.tanh()];
        assert!((tau[0] - want[0]).abs() < 1e-12 && (tau[1] - want[1]).abs() < 1e-12);
    }

    #[test]
    fn differenced_error_feeds_pau8_error_rate() {
        // PD sees ė_k = (e_k − e_{k−1}) / Ts: τ = −K_D (ė + Λ e)
        let ts = 0.5;
        let mut c = DifferencedError::new(pd(), ts).unwrap();
        let q = [Vector::<2>::new(0.1, 0.2), Vector::<2>::new(0.5, -0.2)];
        let e: Vec<Vector<2>> = (0..2).map(|k| q[k] - reference(k as f64 * ts).q).collect();
        // the measured velocity is ignored (an absurd one changes nothing)
        let m = |k: usize| Measurement {
            q: q[k],
            qd: Vector::<2>::repeat(1e3),
        };
        let kd = Vector::<2>::new(10.0, 5.0);
        let lambda = Vector::<2>::new(2.0, 4.0);
        let tau0 = c.step(0.0, &m(0), &reference(0.0)).unwrap();
        assert!((tau0 + kd.component_mul(&lambda.component_mul(&e[0]))).norm() < 1e-12);
        let tau1 = c.step(ts, &m(1), &reference(ts)).unwrap();
        let e_v = (e[1] - e[0]) / ts + lambda.component_mul(&e[1]);
        assert!((tau1 + kd.component_mul(&e_v)).norm() < 1e-12, "{tau1}");
        // after a reset the first sample's rate is 0 again
        c.reset();
        assert_eq!(c.step(0.0, &m(0), &reference(0.0)).unwrap(), tau0);
    }

    #[test]
    fn the_wrappers_refuse_non_finite_inputs_and_bad_gains() {
        let mut ff = FrictionFeedforward::new(pd(), Vector::<2>::new(1.0, 1.0), 0.01).unwrap();
        let mut de = DifferencedError::new(pd(), 0.002).unwrap();
        let r = reference(1.0);
        let good = Measurement { q: r.q, qd: r.qd };
        de.step(0.0, &good, &r).unwrap();
        let before = de;
        for bad in [f64::NAN, f64::INFINITY] {
            let mut m = good;
            m.qd[1] = bad;
            let non_finite = |input, index| Err(ControlError::NonFiniteInput { input, index });
            assert_eq!(ff.step(1.0, &m, &r), non_finite("measurement.qd", 1));
            // pau8.c's rate ignores q̇, but a NaN q̇ is still refused, and the stored error is kept
            assert_eq!(de.step(1.0, &m, &r), non_finite("measurement.qd", 1));
            assert_eq!(de, before);
            let mut rr = r;
            rr.qd[0] = bad;
            assert_eq!(ff.step(1.0, &good, &rr), non_finite("reference.qd", 0));
            assert_eq!(de.step(bad, &good, &r), non_finite("t", 0));
        }
        let e = FrictionFeedforward::new(pd(), Vector::<2>::new(1.0, -1.0), 0.01).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid gain friction_level: expected finite friction levels >= 0, got -1"
        );
        let e = FrictionFeedforward::new(pd(), Vector::<2>::new(1.0, 1.0), 0.0).unwrap_err();
        assert_eq!(e.gain, "friction_velocity");
        let e = DifferencedError::<_, 2>::new(pd(), f64::NAN).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid gain ts: expected a finite sample period > 0, got NaN"
        );
    }
}
