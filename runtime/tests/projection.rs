//! Issue 5, point 4: an adaptive estimate can be kept in a user-given box (the projection modification), and
//! it stays there under sensor noise over 1,000 s simulated, while without the box the same run leaves it.
//!
//! Set-up: the NSK arm generated from `robots/nsk_two_link.urdf`, the pump-in payload of section 4.4
//! (0.206 kg/s until the vessel is full at 16 s, then constant), bearing friction, the rig's sensing
//! (153,600-count resolver, backward-difference velocity, torque limits, DAC), the repeating 2 s reference of
//! the experiment, Ts = 2 ms, RK4 with 2 sub-steps, 500,000 samples (1,000 s). On top of the resolver's
//! quantisation the position reading carries white Gaussian noise of σ = 2 resolver counts from a seeded
//! generator; the velocity is the backward difference of the noisy reading, as on the rig.
//!
//! These runs live in the runtime crate's tests (compiled at opt-level 1): each 1,000 s run takes about half
//! a second there.

use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustGains, ControlError, Controller, Gains, InnerLaw,
    IntegralSaturation, IntegralSaturationGains, Measurement, NominalModel, PolynomialAdaptive,
    Reference, RegressorNorm,
};
use tvdyn::sim::{Plant, Schedule, Sensing, SimError, Simulator};
use tvdyn::{Model, Vector};

/// The NSK two-link arm with its vessel (φ1 = [m_p, I_p]).
#[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
#[tvdyn(urdf = "../robots/nsk_two_link.urdf")]
struct Nsk;

const TS: f64 = 0.002;
/// 1,000 s at Ts = 2 ms.
const STEPS: usize = 500_000;
/// One resolver count, rad.
const COUNT: f64 = core::f64::consts::TAU / 153_600.0;
const TORQUE_LIMIT: [f64; 2] = [245.0, 39.2];

/// The reference of the experiment: `q_d = A (1 − cos ωt)² / 4`, ω = 2π / 2 s, A = (1, 1.5) rad.
fn reference(t: f64) -> Reference<2> {
    let w = core::f64::consts::TAU / 2.0;
    let (s, c) = (w * t).sin_cos();
    let c2 = (2.0 * w * t).cos();
    let a = Vector::<2>::new(1.0, 1.5);
    Reference {
        q: a * ((1.0 - c) * (1.0 - c) / 4.0),
        qd: a * (w * (1.0 - c) * s / 2.0),
        qdd: a * (w * w * (c - c2) / 2.0),
    }
}

/// Pumping water in (section 4.4): m_p = 1.814 + m_w, I_p = 0.0023 + ½ m_w R², m_w rising at 0.206 kg/s
/// until 3.289 kg.
#[derive(Clone, Copy, Debug)]
struct PumpIn;

impl Schedule<2> for PumpIn {
    fn at(&self, t: f64) -> (Vector<2>, Vector<2>) {
        let r2 = 0.0508_f64 * 0.0508;
        let (mw, mwd) = if 0.206 * t < 3.289 {
            (0.206 * t.max(0.0), 0.206)
        } else {
            (3.289, 0.0)
        };
        (
            Vector::<2>::new(1.814 + mw, 0.0023 + 0.5 * mw * r2),
            Vector::<2>::new(mwd, 0.5 * mwd * r2),
        )
    }
}

/// SplitMix64: a small seeded generator (no dependency).
#[derive(Debug)]
struct SplitMix(u64);

impl SplitMix {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform on [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal (Box–Muller).
    fn gauss(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (core::f64::consts::TAU * u2).cos()
    }
}

/// Adds white position noise n_k to what the controller sees, and (n_k − n_{k−1}) / Ts to the
/// backward-difference velocity: exactly a noisy position reading differentiated as on the rig.
#[derive(Debug)]
struct Noisy<C> {
    inner: C,
    rng: SplitMix,
    sigma: f64,
    prev: Option<Vector<2>>,
}

impl<C> Noisy<C> {
    fn new(inner: C, seed: u64, sigma: f64) -> Self {
        Self {
            inner,
            rng: SplitMix(seed),
            sigma,
            prev: None,
        }
    }
}

impl<C: Controller<2>> Controller<2> for Noisy<C> {
    fn step(
        &mut self,
        t: f64,
        m: &Measurement<2>,
        r: &Reference<2>,
    ) -> Result<Vector<2>, ControlError> {
        let n = Vector::<2>::new(self.rng.gauss(), self.rng.gauss()) * self.sigma;
        // the first sample's velocity is zero (the arm is held before the run), noise or not
        let prev = self.prev.unwrap_or(n);
        self.prev = Some(n);
        let noisy = Measurement {
            q: m.q + n,
            qd: m.qd + (n - prev) / TS,
        };
        self.inner.step(t, &noisy, r)
    }

    fn reset(&mut self) {
        self.inner.reset();
        self.prev = None;
    }

    fn estimates(&self, out: &mut [f64]) -> usize {
        self.inner.estimates(out)
    }
}

/// The nominal model of Cases 2–5 (pau8.c): φ0 of the model, m_p = I_p = 0, ṁ_p = 0.01, İ_p = 0.001.
fn nominal() -> NominalModel<Nsk, 5, 2> {
    NominalModel::new(
        Nsk,
        Nsk.phi0(),
        Vector::<2>::zeros(),
        Vector::<2>::new(0.01, 0.001),
    )
}

/// Case 4 (4.20)–(4.23): Theorem 3.3 with K = 2, the gains of section 4.4 / pau8.c.
fn case_4() -> PolynomialAdaptive<Nsk, 2, 5, 2, 2> {
    PolynomialAdaptive::new(
        InnerLaw::new(nominal(), Gains::diagonal([15.0, 8.0], [50.0, 20.0])).unwrap(),
        [
            Vector::<2>::new(0.045, 0.0014),
            Vector::<2>::new(0.045, 0.025),
        ],
        TS,
    )
    .unwrap()
}

/// The inner law and bound-estimate gains of Cases 3 and 5 (section 4.4).
fn case_3_law() -> (InnerLaw<Nsk, 2, 5, 2>, AdaptiveRobustGains<2>) {
    let law = InnerLaw::new(nominal(), Gains::diagonal([12.0, 1.0], [150.0, 40.0])).unwrap();
    let bound = AdaptiveRobustGains {
        kr: 2.0,
        eps: 0.08,
        gamma: Vector::<2>::new(2.0, 1.0),
        norm: RegressorNorm::TimeVarying,
    };
    (law, bound)
}

/// Case 3: Theorem 3.2 with the gains of section 4.4.
fn case_3() -> AdaptiveRobust<Nsk, 2, 5, 2> {
    let (law, bound) = case_3_law();
    AdaptiveRobust::new(law, bound, TS).unwrap()
}

/// Case 5: Theorem 3.4 with the gains of section 4.4, t_ε = 10 s.
fn case_5() -> IntegralSaturation<Nsk, 2, 5, 2> {
    let (law, adaptive) = case_3_law();
    let gains = IntegralSaturationGains {
        adaptive,
        ki: law.gains().kd,
        t_eps: 10.0,
    };
    IntegralSaturation::new(law, gains, TS).unwrap()
}

/// What a run saw: per estimate, its smallest and largest value over every sample, and the largest
/// |e_2| over the last 100 s.
#[derive(Debug)]
struct Outcome {
    lo: Vec<f64>,
    hi: Vec<f64>,
    late_max_e2: f64,
}

/// The noisy 1,000 s run of `controller` (seed 7, σ = 2 counts).
fn run<C: Controller<2>>(controller: C, n_estimates: usize) -> Result<Outcome, SimError> {
    let mut c = Noisy::new(controller, 7, 2.0 * COUNT);
    let plant = Plant::new(Nsk, PumpIn).with_coulomb(Vector::<2>::new(7.84, 2.94), 0.01);
    let mut sim = Simulator::new(plant, TS, 2, reference(0.0).q)
        .with_sensing(Sensing::rig(Vector::<2>::from(TORQUE_LIMIT)));
    let mut out = Outcome {
        lo: vec![f64::INFINITY; n_estimates],
        hi: vec![f64::NEG_INFINITY; n_estimates],
        late_max_e2: 0.0,
    };
    let mut est = [0.0; 4];
    sim.run(&mut c, reference, STEPS, |s, c| {
        assert_eq!(c.estimates(&mut est), n_estimates);
        for ((lo, hi), v) in out.lo.iter_mut().zip(out.hi.iter_mut()).zip(est) {
            *lo = lo.min(v);
            *hi = hi.max(v);
        }
        if s.t >= 900.0 {
            out.late_max_e2 = out.late_max_e2.max((s.q[1] - s.reference.q[1]).abs());
        }
    })?;
    assert!(sim.time() > 999.99, "the run covers 1,000 s");
    Ok(out)
}

/// Whether every estimate's range lies in [lower, upper].
fn inside(o: &Outcome, lower: &[f64], upper: &[f64]) -> bool {
    o.lo.iter().zip(lower).all(|(v, l)| v >= l) && o.hi.iter().zip(upper).all(|(v, u)| v <= u)
}

#[test]
fn case_4_coefficients_stay_in_their_box_under_noise_for_1000_s_and_leave_it_without_projection() {
    // k̂0 (φ1 at t = 0 above the nominal 0): m_p ∈ [0, 6] kg, I_p ∈ [0, 0.02] kg·m²;
    // k̂1 (the flow): ṁ_p ∈ [−0.5, 0.5] kg/s, İ_p ∈ [−0.005, 0.005] kg·m²/s. The true k0 = (1.814, 0.0023),
    // k1 = (0.206, 0.00027) during pumping lie inside.
    let lower = [Vector::<2>::new(0.0, 0.0), Vector::<2>::new(-0.5, -0.005)];
    let upper = [Vector::<2>::new(6.0, 0.02), Vector::<2>::new(0.5, 0.005)];
    let flat = |b: &[Vector<2>; 2]| vec![b[0][0], b[0][1], b[1][0], b[1][1]];
    let (lo, hi) = (flat(&lower), flat(&upper));

    let projected = run(case_4().with_projection(lower, upper).unwrap(), 4).unwrap();
    eprintln!("case 4, projected: {projected:?}");
    assert!(
        inside(&projected, &lo, &hi),
        "the estimates left the box: {projected:?}"
    );
    // the box is active: some coefficient reaches a face
    assert!(projected
        .lo
        .iter()
        .zip(&lo)
        .chain(projected.hi.iter().zip(&hi))
        .any(|(v, b)| v == b));

    let free = run(case_4(), 4).unwrap();
    eprintln!("case 4, without projection: {free:?}");
    assert!(
        !inside(&free, &lo, &hi),
        "without the box the run stays in it"
    );
    // ṁ_p's coefficient drifts far beyond any physical flow: > 100 × the face of the box
    assert!(free.hi[2] > 100.0 * hi[2], "{free:?}");
    // and the drift costs tracking: joint 2's late error is larger without the box
    assert!(
        free.late_max_e2 > 2.0 * projected.late_max_e2,
        "late |e_2|: {} without, {} with the box",
        free.late_max_e2,
        projected.late_max_e2
    );
}

#[test]
fn case_3_bound_estimate_stays_in_its_box_under_noise_for_1000_s_and_grows_without_it() {
    // ρ̂1 only grows (3.24); the noise keeps ‖e_v‖ above ε, so without a box it grows for ever.
    let lower = Vector::<2>::zeros();
    let upper = Vector::<2>::new(50.0, 25.0);
    let projected = run(case_3().with_projection(lower, upper).unwrap(), 2).unwrap();
    eprintln!("case 3, projected: {projected:?}");
    assert!(inside(&projected, lower.as_slice(), upper.as_slice()));
    assert_eq!(projected.hi, vec![50.0, 25.0], "the box is active");

    let free = run(case_3(), 2).unwrap();
    eprintln!("case 3, without projection: {free:?}");
    assert!(!inside(&free, lower.as_slice(), upper.as_slice()));
    assert!(free.hi[0] > 4.0 * upper[0], "{free:?}");
}

#[test]
fn case_5_bound_estimate_stays_in_its_box_under_noise_for_1000_s() {
    // ρ̂1 adapts until t_ε = 10 s and is then frozen (3.35): the box caps the frozen value too.
    let lower = Vector::<2>::zeros();
    let upper = Vector::<2>::new(2.0, 1.0);
    let projected = run(case_5().with_projection(lower, upper).unwrap(), 2).unwrap();
    eprintln!("case 5, projected: {projected:?}");
    assert!(inside(&projected, lower.as_slice(), upper.as_slice()));
    assert_eq!(projected.hi, vec![2.0, 1.0], "the box is active");

    let free = run(case_5(), 2).unwrap();
    eprintln!("case 5, without projection: {free:?}");
    assert!(!inside(&free, lower.as_slice(), upper.as_slice()));
}

#[test]
fn projection_clips_the_initial_estimates_and_reset_returns_to_them() {
    let lower = [Vector::<2>::new(0.5, 0.0), Vector::<2>::new(-0.1, -0.1)];
    let upper = [Vector::<2>::new(1.0, 0.01), Vector::<2>::new(0.1, 0.1)];
    let mut c = case_4().with_projection(lower, upper).unwrap();
    // k̂0(0) = 0 is below the box: it starts on the face
    assert_eq!(c.coefficients()[0], Vector::<2>::new(0.5, 0.0));
    let c2 = case_4()
        .with_projection(lower, upper)
        .unwrap()
        .with_initial_coefficients([Vector::<2>::new(9.0, 9.0), Vector::<2>::new(-9.0, 0.05)])
        .unwrap();
    assert_eq!(
        *c2.coefficients(),
        [Vector::<2>::new(1.0, 0.01), Vector::<2>::new(-0.1, 0.05)]
    );
    let m = Measurement {
        q: Vector::<2>::new(0.3, -0.2),
        qd: Vector::<2>::new(1.0, -2.0),
    };
    for k in 0..200 {
        c.step(k as f64 * TS, &m, &reference(0.5)).unwrap();
        for (j, kj) in c.coefficients().iter().enumerate() {
            for i in 0..2 {
                assert!(lower[j][i] <= kj[i] && kj[i] <= upper[j][i]);
            }
        }
    }
    c.reset();
    assert_eq!(c.coefficients()[0], Vector::<2>::new(0.5, 0.0));

    let mut r = case_3()
        .with_initial_bound(Vector::<2>::new(3.0, 3.0))
        .unwrap()
        .with_projection(Vector::<2>::new(0.0, 0.0), Vector::<2>::new(1.0, 2.0))
        .unwrap();
    assert_eq!(r.rho1(), Vector::<2>::new(1.0, 2.0));
    r.step(0.0, &m, &reference(0.5)).unwrap();
    assert_eq!(r.rho1(), Vector::<2>::new(1.0, 2.0));
    r.reset();
    assert_eq!(r.rho1(), Vector::<2>::new(1.0, 2.0));

    let mut s = case_5()
        .with_projection(Vector::<2>::new(0.25, 0.5), Vector::<2>::new(1.0, 1.0))
        .unwrap();
    assert_eq!(s.rho1(), Vector::<2>::new(0.25, 0.5));
    s.step(0.0, &m, &reference(0.5)).unwrap();
    s.reset();
    assert_eq!(s.rho1(), Vector::<2>::new(0.25, 0.5));
}

#[test]
fn projection_does_not_hide_a_non_finite_update() {
    // clipping a NaN with f64::max/min would turn it into a face; the law must still refuse it
    let huge = NominalModel::new(Nsk, Nsk.phi0(), Vector::<2>::zeros(), Vector::<2>::zeros());
    let mut c = PolynomialAdaptive::<_, 2, 5, 2, 2>::new(
        InnerLaw::new(huge, Gains::diagonal([15.0, 8.0], [50.0, 20.0])).unwrap(),
        [Vector::<2>::repeat(f64::MAX); 2],
        TS,
    )
    .unwrap()
    .with_projection(
        [Vector::<2>::repeat(-1.0), Vector::<2>::repeat(-1.0)],
        [Vector::<2>::repeat(1.0), Vector::<2>::repeat(1.0)],
    )
    .unwrap();
    let m = Measurement {
        q: Vector::<2>::new(0.3, -0.2),
        qd: Vector::<2>::new(10.0, -20.0),
    };
    assert_eq!(
        c.step(0.0, &m, &reference(0.5)),
        Err(ControlError::NonFiniteTorque)
    );
    assert_eq!(*c.coefficients(), [Vector::<2>::zeros(); 2]);
}

#[test]
fn an_empty_box_is_refused() {
    let e = case_3()
        .with_projection(Vector::<2>::new(2.0, 0.0), Vector::<2>::new(1.0, 1.0))
        .unwrap_err();
    assert_eq!(e.gain, "projection");
    assert!(e.reason.starts_with("the box needs lower <= upper"), "{e}");
}

#[test]
fn a_nan_face_is_refused() {
    let e = case_4()
        .with_projection(
            [Vector::<2>::new(f64::NAN, 0.0), Vector::<2>::zeros()],
            [Vector::<2>::repeat(1.0); 2],
        )
        .unwrap_err();
    assert!(
        e.reason
            .starts_with("the box needs lower <= upper and no nan"),
        "{e}"
    );
}

/// A lower face at +∞ or an upper one at −∞ holds no finite estimate: the clip would put ρ̂1 or φ̂ there
/// and every later torque would be infinite. A one-sided box (0 to +∞) is a box.
#[test]
fn a_face_at_infinity_on_the_wrong_side_is_refused() {
    let inf = Vector::<2>::repeat(f64::INFINITY);
    let e = case_3().with_projection(inf, inf).unwrap_err();
    assert_eq!(e.gain, "projection");
    assert!(
        e.reason
            .starts_with("the box needs a finite estimate in it"),
        "{e}"
    );
    let e = case_4()
        .with_projection([-inf; 2], [Vector::<2>::new(1.0, f64::NEG_INFINITY), inf])
        .unwrap_err();
    assert!(
        e.reason
            .starts_with("the box needs a finite estimate in it"),
        "{e}"
    );
    let one_sided = case_3().with_projection(Vector::<2>::zeros(), inf).unwrap();
    assert_eq!(one_sided.rho1(), Vector::<2>::zeros());
}
