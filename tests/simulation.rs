//! Must-show 2: the simulator's energy balance, and in simulation what the theorems of chapter 3 promise
//! (exact model structure, no sensor effects).

use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustGains, BoundingFunction, Compensator, ControlError, Controller,
    Gains, InnerLaw, IntegralSaturation, IntegralSaturationGains, Measurement, NominalModel,
    PolynomialAdaptive, Reference, RegressorNorm, Robust,
};
use tvdyn::sim::{Constant, FnSchedule, Plant, Schedule, SimError, Simulator};
use tvdyn::{Matrix, Model, Vector};
use tvdyn_examples::experiment::reference;
use tvdyn_robots::thesis::NskThesis;

const R: f64 = 0.0508;

fn diag(a: f64, b: f64) -> Matrix<2, 2> {
    Matrix::<2, 2>::new(a, 0.0, 0.0, b)
}

/// Linear-in-time payload, exactly the order-1 structure of Theorem 3.3: m_p = 1.814 + ṁ t, İ = ½ ṁ R².
fn linear_payload(rate: f64) -> impl Schedule<2> + Copy {
    FnSchedule(move |t: f64| {
        (
            Vector::<2>::new(1.814 + rate * t, 0.0023 + 0.5 * R * R * rate * t),
            Vector::<2>::new(rate, 0.5 * R * R * rate),
        )
    })
}

/// Per-cycle RMS of e_i and of ‖e_v‖-like quantities from a log.
struct Log {
    e: Vec<[f64; 2]>,
    est: Vec<[f64; 4]>,
}

fn run<C: Controller<2>, S: Schedule<2> + Copy>(
    schedule: S,
    controller: &mut C,
    ts: f64,
    cycles: usize,
) -> Result<Log, SimError> {
    let steps = (cycles as f64 * 2.0 / ts).round() as usize;
    let mut sim = Simulator::new(
        Plant::new(NskThesis, schedule),
        ts,
        if ts < 1e-4 { 1 } else { 2 },
        reference(0.0).q,
    );
    let mut log = Log {
        e: Vec::with_capacity(steps),
        est: Vec::with_capacity(steps),
    };
    sim.run(controller, reference, steps, |s, c| {
        let mut est = [0.0; 4];
        c.estimates(&mut est);
        log.e
            .push([s.q[0] - s.reference.q[0], s.q[1] - s.reference.q[1]]);
        log.est.push(est);
    })?;
    Ok(log)
}

fn cycle_rms(log: &Log, per_cycle: usize) -> Vec<f64> {
    log.e
        .chunks(per_cycle)
        .map(|c| (c.iter().map(|e| e[0] * e[0] + e[1] * e[1]).sum::<f64>() / c.len() as f64).sqrt())
        .collect()
}

fn cycle_max(log: &Log, per_cycle: usize) -> Vec<f64> {
    log.e
        .chunks(per_cycle)
        .map(|c| {
            c.iter()
                .map(|e| (e[0] * e[0] + e[1] * e[1]).sqrt())
                .fold(0.0, f64::max)
        })
        .collect()
}

/// Nominal model that does not know the vessel (m_p = I_p = 0, zero rates).
fn blind() -> NominalModel<NskThesis, 3, 2> {
    NominalModel::new(
        NskThesis,
        NskThesis.phi0(),
        Vector::zeros(),
        Vector::zeros(),
    )
}

/// The inner law on `nominal` with K_D = diag(kd), Λ = diag(lambda).
fn law(
    nominal: NominalModel<NskThesis, 3, 2>,
    kd: [f64; 2],
    lambda: [f64; 2],
) -> InnerLaw<NskThesis, 2, 3, 2> {
    InnerLaw::new(nominal, Gains::diagonal(kd, lambda)).unwrap()
}

/// Section 4.4's bound-estimate gains: k_r = 2, ε = 0.08, Γ = diag(2, 1), ρ2 over [Y1 Y2].
fn section_4_4_bound() -> AdaptiveRobustGains<2> {
    AdaptiveRobustGains {
        kr: 2.0,
        eps: 0.08,
        gamma: Vector::<2>::new(2.0, 1.0),
        norm: RegressorNorm::TimeVarying,
    }
}

/// A smooth open-loop torque (ignores the measurement).
#[derive(Debug)]
struct OpenLoop;

impl Controller<2> for OpenLoop {
    fn step(
        &mut self,
        t: f64,
        _m: &Measurement<2>,
        _r: &Reference<2>,
    ) -> Result<Vector<2>, ControlError> {
        Ok(Vector::<2>::new(
            6.0 * (3.0 * t).sin() + 2.0,
            1.5 * (2.0 * t).cos(),
        ))
    }
    fn reset(&mut self) {}
}

/// A controller that demands an absurd torque.
#[derive(Debug)]
struct Runaway;

impl Controller<2> for Runaway {
    fn step(
        &mut self,
        _t: f64,
        _m: &Measurement<2>,
        _r: &Reference<2>,
    ) -> Result<Vector<2>, ControlError> {
        Ok(Vector::<2>::new(1.0e6, -1.0e6))
    }
    fn reset(&mut self) {}
}

#[test]
fn energy_balance_of_the_thesis_model_with_time_varying_mass() {
    // d/dt(½ q̇ᵀMq̇) = q̇ᵀ(τ − g) − ½ q̇ᵀFq̇, integrated over a 2 s run with a fast mass change (2 kg/s, so that
    // the F term is far above the tolerance). Over a zero-order-hold interval τ is constant, so
    // ∫ q̇ᵀτ dt = τᵀ Δq exactly; the F (and g) terms are integrated by the trapezoidal rule.
    let rate = 2.0;
    let schedule = linear_payload(rate);
    let ts = 0.001;
    let plant = Plant::new(NskThesis, schedule);
    let mut sim = Simulator::new(plant, ts, 4, Vector::<2>::new(0.3, -0.4))
        .with_velocity(Vector::<2>::new(0.5, 1.0));
    let mut ctrl = OpenLoop;
    let (q0, qd0) = sim.state();
    let ke0 = plant.kinetic_energy(0.0, &q0, &qd0);
    let loss = |t: f64, q: &Vector<2>, qd: &Vector<2>| {
        let (phi1, phi2) = schedule.at(t);
        let f = NskThesis.mass_rate_term(q, &phi2);
        0.5 * (qd.transpose() * f * qd)[0] + (qd.transpose() * NskThesis.gravity(q, &phi1))[0]
    };
    let (mut work, mut dissipated) = (0.0, 0.0);
    for _ in 0..2000 {
        let t = sim.time();
        let (q, qd) = sim.state();
        let r = reference(t);
        let s = sim.step(&mut ctrl, &r).unwrap();
        let (q1, qd1) = sim.state();
        work += s.tau_applied.dot(&(q1 - q));
        dissipated += 0.5 * ts * (loss(t, &q, &qd) + loss(t + ts, &q1, &qd1));
    }
    let (q1, qd1) = sim.state();
    let ke1 = plant.kinetic_energy(sim.time(), &q1, &qd1);
    let lhs = ke1 - ke0;
    let rhs = work - dissipated;
    let scale = ke0.max(ke1).max(work.abs());
    assert!(
        dissipated.abs() > 1e-2 * scale,
        "the F term must matter in this test: {dissipated} vs {scale}"
    );
    assert!(
        (lhs - rhs).abs() < 1e-7 * scale,
        "energy balance: ΔKE = {lhs}, ∫q̇ᵀτ − ½q̇ᵀFq̇ = {rhs}"
    );
    // the balance without the F term is off by far more than the tolerance
    assert!((lhs - work).abs() > 1e3 * (lhs - rhs).abs());
}

#[test]
fn a_non_positive_definite_mass_matrix_is_an_error() {
    let negative = Constant(Vector::<2>::new(-200.0, 0.0));
    let mut sim = Simulator::new(Plant::new(NskThesis, negative), 0.002, 2, Vector::zeros());
    let err = sim.step(&mut OpenLoop, &reference(0.0)).unwrap_err();
    assert!(matches!(err, SimError::NotPositiveDefinite { .. }), "{err}");
}

#[test]
fn a_diverging_state_is_an_error() {
    let mut sim = Simulator::new(
        Plant::new(NskThesis, Constant(Vector::<2>::new(1.814, 0.0023))),
        0.002,
        2,
        Vector::zeros(),
    );
    let err = sim
        .run(&mut Runaway, reference, 1000, |_, _| {})
        .unwrap_err();
    assert!(matches!(err, SimError::Diverged { .. }), "{err}");
}

#[test]
fn a_controller_error_stops_the_run() {
    let mut c = PolynomialAdaptive::<_, 2, 3, 2, 1>::new(
        law(blind(), [1.0, 1.0], [1.0, 1.0]),
        [Vector::<2>::new(1.0, 1.0)],
        0.002,
    )
    .unwrap();
    let mut sim = Simulator::new(
        Plant::new(NskThesis, Constant(Vector::<2>::new(1.814, 0.0023))),
        0.002,
        2,
        Vector::zeros(),
    );
    let bad = |_t: f64| Reference {
        q: Vector::<2>::new(f64::NAN, 0.0),
        qd: Vector::zeros(),
        qdd: Vector::zeros(),
    };
    let err = sim.run(&mut c, bad, 10, |_, _| {}).unwrap_err();
    assert_eq!(
        err,
        SimError::Control {
            t: 0.0,
            error: ControlError::NonFiniteInput {
                input: "reference.q",
                index: 0
            }
        }
    );
}

#[test]
fn theorem_3_3_drives_the_error_to_zero_and_the_estimates_settle() {
    // Exact structure: φ1 = k0 + k1 t (linear payload over the whole run), φ0 known, nominal φ1 = φ2 = 0.
    let ts = 0.001;
    let per_cycle = 2000;
    let cycles = 10;
    let g = [Vector::<2>::new(0.2, 0.02), Vector::<2>::new(0.2, 0.02)];
    let mut c =
        PolynomialAdaptive::<_, 2, 3, 2, 2>::new(law(blind(), [15.0, 8.0], [50.0, 20.0]), g, ts)
            .unwrap();
    let log = run(linear_payload(0.206), &mut c, ts, cycles).unwrap();
    let rms = cycle_rms(&log, per_cycle);
    assert!(
        rms[cycles - 1] < 0.05 * rms[0],
        "last-cycle RMS {} vs first {}",
        rms[cycles - 1],
        rms[0]
    );
    // k̂ settle: over the last cycle each estimate moves by < 5% of its largest magnitude in the run.
    let end = log.est.len() - 1;
    for i in 0..4 {
        let largest = log.est.iter().map(|e| e[i].abs()).fold(0.0, f64::max);
        let drift = (log.est[end][i] - log.est[end - per_cycle][i]).abs();
        assert!(
            largest > 0.0 && drift < 0.05 * largest,
            "estimate {i}: drift {drift}, largest {largest}"
        );
    }
}

#[test]
fn saturation_compensator_ultimate_bound_shrinks_with_eps() {
    // Robust control (3.10) + (3.20) with a constant bound ρ = ς0 = 5 N·m ≥ ‖Yφ̃‖ (the nominal vessel is
    // 1.814 kg, the true payload 2.5 kg). Ts = 0.25 ms keeps the in-layer gain ρ/ε sampled finely enough.
    let ts = 0.00025;
    let per_cycle = 8000;
    let nom = NominalModel::new(
        NskThesis,
        NskThesis.phi0(),
        Vector::<2>::new(1.814, 0.0023),
        Vector::zeros(),
    );
    let truth = Constant(Vector::<2>::new(2.5, 0.0035));
    let mut bounds = Vec::new();
    for eps in [0.2, 0.05, 0.0125] {
        let bound = BoundingFunction::Polynomial {
            c0: 5.0,
            c1: 0.0,
            c2: 0.0,
        };
        let mut c = Robust::new(
            law(nom, [12.0, 1.0], [50.0, 20.0]),
            Compensator::Saturation { eps },
            bound,
        )
        .unwrap();
        let log = run(truth, &mut c, ts, 3).unwrap();
        bounds.push(*cycle_max(&log, per_cycle).last().unwrap());
    }
    assert!(
        bounds[0] > 2.0 * bounds[1] && bounds[1] > 2.0 * bounds[2],
        "ultimate bounds {bounds:?}"
    );
}

#[test]
fn smooth_compensator_error_decreases_with_time() {
    // (3.21) with a + bt growing: the radius γ0 of (3.22) shrinks like 1/(a + bt).
    let ts = 0.001;
    let nom = NominalModel::new(
        NskThesis,
        NskThesis.phi0(),
        Vector::<2>::new(1.814, 0.0023),
        Vector::zeros(),
    );
    let bound = BoundingFunction::Polynomial {
        c0: 5.0,
        c1: 0.0,
        c2: 0.0,
    };
    let mut c = Robust::new(
        law(nom, [12.0, 1.0], [50.0, 20.0]),
        Compensator::Smooth { a: 1.0, b: 2.0 },
        bound,
    )
    .unwrap();
    let log = run(Constant(Vector::<2>::new(2.5, 0.0035)), &mut c, ts, 8).unwrap();
    let rms = cycle_rms(&log, 2000);
    for w in rms.windows(2) {
        assert!(w[1] < w[0], "per-cycle RMS must decrease: {rms:?}");
    }
    assert!(rms[7] < 0.25 * rms[0], "{rms:?}");
}

/// Theorem 3.2 / 3.4 runs: bounded errors and bounded, settling estimates (ρ̂1 only grows outside the layer).
fn assert_bounded(log: &Log, per_cycle: usize, what: &str) {
    let max = cycle_max(log, per_cycle);
    for (k, m) in max.iter().enumerate() {
        assert!(
            m.is_finite() && *m < 0.05,
            "{what}: cycle {k} max |e| = {m}"
        );
    }
    let end = log.est.len() - 1;
    for i in 0..2 {
        let total = log.est[end][i];
        let last = total - log.est[end - per_cycle][i];
        assert!(
            total.is_finite() && total >= 0.0,
            "{what}: ρ̂1[{i}] = {total}"
        );
        let first = log.est[per_cycle][i];
        assert!(
            last <= first,
            "{what}: ρ̂1[{i}] grew {last} in the last cycle, {first} in the first"
        );
    }
}

#[test]
fn theorem_3_2_stays_bounded() {
    // Section 4.4's gains (K_D = diag(12, 1), Γ = diag(2, 1), k_r = 2, ε = 0.08, Λ = diag(150, 40)) with the
    // vessel unknown to the controller and the payload of the experiment. The (3.15) bound makes the law's
    // in-layer gain ρ2/ε grow with ‖Y‖²: sampled at 2 ms it diverges without actuator limits (see
    // the README's thesis-experiment section), so the theorem is checked closer to continuous time, at Ts = 0.1 ms.
    let ts = 0.0001;
    let per_cycle = 20000;
    let mut ar = AdaptiveRobust::new(
        law(blind(), [12.0, 1.0], [150.0, 40.0]),
        section_4_4_bound(),
        ts,
    )
    .unwrap();
    let log = run(linear_payload(0.206), &mut ar, ts, 3).unwrap();
    assert_bounded(&log, per_cycle, "theorem 3.2");
}

#[test]
fn theorem_3_4_stays_bounded() {
    // The same gains, K_I = diag(12, 1), t_ε = 2 s. After t_ε the law is linear in e_v with the gain
    // (ρ̂_f/k_r + ρ2)/ε, uncapped outside the layer: a sampled loop is stable only for
    // Ts ≲ 2 M ε / ρ2 ≈ 5e-5 s here (README: the thesis experiment), so this runs at Ts = 20 µs.
    let ts = 0.00002;
    let per_cycle = 100_000;
    let gains = IntegralSaturationGains {
        adaptive: section_4_4_bound(),
        ki: diag(12.0, 1.0),
        t_eps: 2.0,
    };
    let mut is =
        IntegralSaturation::new(law(blind(), [12.0, 1.0], [150.0, 40.0]), gains, ts).unwrap();
    let log = run(linear_payload(0.206), &mut is, ts, 2).unwrap();
    assert_bounded(&log, per_cycle, "theorem 3.4");
    // after t_ε the bound estimate is frozen at ρ̂_f
    let frozen = log.est[per_cycle + 10];
    assert_eq!(log.est.last().unwrap()[..2], frozen[..2]);
}

/// Case 4's law (Theorem 3.3, K = 2) sampled: its k̂1 regressor Y1 t + Y2 grows with t, so its effective
/// adaptation gain grows like t², and past a horizon the explicit Euler step of the update at Ts no longer
/// keeps V from growing. With ideal sensing, no friction and the true payload constant (the theorem's
/// hypotheses exactly), the thesis' gains diverge at about 27 s at Ts = 2 ms, later at a smaller Ts (about
/// √2 a halving), while the constant-parameter law (K = 1) and the same law inside a projection box stay
/// bounded: the thesis' 16 s run is inside the horizon.
#[test]
fn case_4_sampled_has_a_horizon_that_the_projection_removes() {
    use tvdyn_robots::NskTwoLink;
    let payload = Constant(Vector::<2>::new(1.814, 0.0023));
    let gamma = [
        Vector::<2>::new(0.045, 0.0014),
        Vector::<2>::new(0.045, 0.025),
    ];
    let nominal = NominalModel::new(
        NskTwoLink,
        NskTwoLink.phi0(),
        Vector::<2>::zeros(),
        Vector::<2>::zeros(),
    );
    let law = InnerLaw::new(nominal, Gains::diagonal([15.0, 8.0], [50.0, 20.0])).unwrap();
    // The time the loop diverges at, or None if it runs `horizon` seconds.
    let diverges = |c: &mut dyn Controller<2>, ts: f64, horizon: f64| {
        let mut sim = Simulator::new(Plant::new(NskTwoLink, payload), ts, 2, reference(0.0).q);
        let samples = (horizon / ts).round() as usize;
        match sim.run(c, reference, samples, |_, _| {}) {
            Ok(()) => None,
            Err(SimError::Diverged { t }) => Some(t),
            Err(e) => panic!("{e}"),
        }
    };
    let case_4 = |ts: f64| PolynomialAdaptive::<_, 2, 5, 2, 2>::new(law, gamma, ts).unwrap();
    let at_2ms = diverges(&mut case_4(0.002), 0.002, 60.0).expect("diverges within 60 s");
    let at_1ms = diverges(&mut case_4(0.001), 0.001, 60.0).expect("diverges within 60 s");
    eprintln!("case 4 diverges at {at_2ms} s at Ts = 2 ms, {at_1ms} s at 1 ms");
    assert!((20.0..35.0).contains(&at_2ms), "{at_2ms}");
    assert!(
        at_1ms > 1.2 * at_2ms && at_1ms < 1.8 * at_2ms,
        "{at_1ms} vs {at_2ms}"
    );
    let constant = PolynomialAdaptive::<_, 2, 5, 2, 1>::new(law, [gamma[0]], 0.002).unwrap();
    assert_eq!(diverges(&mut { constant }, 0.002, 60.0), None);
    let lower = [Vector::<2>::new(0.0, 0.0), Vector::<2>::new(-0.5, -0.005)];
    let upper = [Vector::<2>::new(6.0, 0.02), Vector::<2>::new(0.5, 0.005)];
    let mut boxed = case_4(0.002).with_projection(lower, upper).unwrap();
    assert_eq!(diverges(&mut boxed, 0.002, 60.0), None);
}
