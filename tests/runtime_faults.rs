//! Issue 5, point 4: runtime faults. Non-finite inputs give an error value (never a NaN torque) from every
//! controller and from the simulator; torques stay within the configured limits; the simulator reports a
//! mass matrix that is not positive definite, a diverging state and a non-finite state instead of hiding
//! them. (The projection of adaptive estimates is shown in `runtime/tests/projection.rs`, where the 1,000 s
//! runs are fast.)

use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustForm, AdaptiveRobustGains, BoundingFunction, Compensator,
    ComputedTorque, ControlError, Controller, Gains, InnerLaw, IntegralSaturation,
    IntegralSaturationGains, Measurement, NominalModel, Pd, PolynomialAdaptive, Reference,
    RegressorNorm, Robust, Saturate,
};
use tvdyn::sim::{rate_mismatch, Constant, FnSchedule, Plant, Sensing, SimError, Simulator};
use tvdyn::{Matrix, Model, Vector};
use tvdyn_examples::experiment::{reference, Payload, Scenario};
use tvdyn_robots::{NskTwoLink, PouringArm};

const TS: f64 = 0.002;

fn diag(a: f64, b: f64) -> Matrix<2, 2> {
    Matrix::<2, 2>::new(a, 0.0, 0.0, b)
}

/// The nominal model of Cases 2–5 (pau8.c): the vessel unknown.
fn nominal() -> NominalModel<NskTwoLink, 5, 2> {
    NominalModel::new(
        NskTwoLink,
        NskTwoLink.phi0(),
        Vector::<2>::zeros(),
        Vector::<2>::new(0.01, 0.001),
    )
}

/// The inner law on the nominal model of Cases 2–5 with K_D = diag(kd), Λ = diag(lambda).
fn law(kd: [f64; 2], lambda: [f64; 2]) -> InnerLaw<NskTwoLink, 2, 5, 2> {
    InnerLaw::new(nominal(), Gains::diagonal(kd, lambda)).unwrap()
}

/// Section 4.4's bound-estimate gains.
fn bound() -> AdaptiveRobustGains<2> {
    AdaptiveRobustGains {
        kr: 2.0,
        eps: 0.08,
        gamma: Vector::<2>::new(2.0, 1.0),
        norm: RegressorNorm::TimeVarying,
    }
}

/// Case 4: Theorem 3.3 with K = 2 and the gains of section 4.4.
fn case_4() -> PolynomialAdaptive<NskTwoLink, 2, 5, 2, 2> {
    PolynomialAdaptive::new(
        law([15.0, 8.0], [50.0, 20.0]),
        [
            Vector::<2>::new(0.045, 0.0014),
            Vector::<2>::new(0.045, 0.025),
        ],
        TS,
    )
    .unwrap()
}

/// Every controller type and variant, each with a name, with the gains of section 4.4 where it has them.
fn every_controller() -> Vec<(String, Box<dyn Controller<2>>)> {
    let (case3, case4) = (
        law([12.0, 1.0], [150.0, 40.0]),
        law([15.0, 8.0], [50.0, 20.0]),
    );
    let pd = Gains::diagonal([15.0, 8.0], [150.0, 40.0]);
    let mut v: Vec<(String, Box<dyn Controller<2>>)> = vec![
        ("pd".into(), Box::new(Pd::new(pd).unwrap())),
        (
            "computed torque".into(),
            Box::new(ComputedTorque::new(law([22.0, 14.0], [150.0, 40.0]))),
        ),
        (
            "computed torque with F".into(),
            Box::new(ComputedTorque::new(law([22.0, 14.0], [150.0, 40.0])).with_mass_rate(true)),
        ),
    ];
    let compensators = [
        Compensator::Discontinuous,
        Compensator::Saturation { eps: 0.08 },
        Compensator::Smooth { a: 10.0, b: 1.0 },
    ];
    let bounds = [
        BoundingFunction::Polynomial {
            c0: 1.0,
            c1: 2.0,
            c2: 0.5,
        },
        BoundingFunction::Regressor {
            kr: 2.0,
            norm: RegressorNorm::Full,
        },
    ];
    for c in compensators {
        for b in bounds {
            v.push((
                format!("robust {c:?} {b:?}"),
                Box::new(Robust::new(case3, c, b).unwrap()),
            ));
        }
    }
    for form in [AdaptiveRobustForm::Theorem32, AdaptiveRobustForm::Section44] {
        v.push((
            format!("adaptive robust {form:?}"),
            Box::new(
                AdaptiveRobust::new(case3, bound(), TS)
                    .unwrap()
                    .with_form(form)
                    .with_projection(Vector::zeros(), Vector::<2>::new(50.0, 25.0))
                    .unwrap(),
            ),
        ));
    }
    // t_ε = 0.01 s: the fault steps below fall on both sides of the switch
    let gains = IntegralSaturationGains {
        adaptive: bound(),
        ki: diag(12.0, 1.0),
        t_eps: 0.01,
    };
    v.push((
        "integral saturation".into(),
        Box::new(IntegralSaturation::new(case3, gains, TS).unwrap()),
    ));
    v.push((
        "polynomial adaptive K=1".into(),
        Box::new(
            PolynomialAdaptive::<_, 2, 5, 2, 1>::new(case4, [Vector::<2>::new(0.045, 0.0014)], TS)
                .unwrap(),
        ),
    ));
    v.push((
        "polynomial adaptive K=2 (case 4)".into(),
        Box::new(case_4()),
    ));
    v.push((
        "polynomial adaptive K=3 projected".into(),
        Box::new(
            PolynomialAdaptive::<_, 2, 5, 2, 3>::new(
                case4,
                [
                    Vector::<2>::new(0.045, 0.0014),
                    Vector::<2>::new(0.045, 0.025),
                    Vector::<2>::new(0.01, 0.01),
                ],
                TS,
            )
            .unwrap()
            .with_projection([Vector::repeat(-10.0); 3], [Vector::repeat(10.0); 3])
            .unwrap(),
        ),
    ));
    v.push((
        "saturated case 4".into(),
        Box::new(Saturate::new(case_4(), Vector::<2>::new(245.0, 39.2))),
    ));
    v
}

fn measurement(t: f64) -> Measurement<2> {
    let r = reference(t);
    Measurement {
        q: r.q + Vector::<2>::new(0.02, -0.03),
        qd: r.qd + Vector::<2>::new(-0.4, 0.5),
    }
}

fn estimates(c: &dyn Controller<2>) -> Vec<f64> {
    let mut out = [0.0; 8];
    let n = c.estimates(&mut out);
    out[..n].to_vec()
}

/// The 16 scalar inputs of a step (t, q, q̇, q_d, q̇_d, q̈_d) with entry `which` replaced by `bad`.
fn poisoned(t: f64, which: usize, bad: f64) -> (f64, Measurement<2>, Reference<2>) {
    let (mut t, mut m, mut r) = (t, measurement(t), reference(t));
    match which {
        0 => t = bad,
        1 | 2 => m.q[which - 1] = bad,
        3 | 4 => m.qd[which - 3] = bad,
        5 | 6 => r.q[which - 5] = bad,
        7 | 8 => r.qd[which - 7] = bad,
        9 | 10 => r.qdd[which - 9] = bad,
        _ => unreachable!(),
    }
    (t, m, r)
}

#[test]
fn every_controller_refuses_a_nan_or_infinity_in_time_measurement_or_reference_and_keeps_its_state()
{
    let names: Vec<String> = every_controller().into_iter().map(|(n, _)| n).collect();
    assert!(names.len() >= 16, "{names:?}");
    for ((name, mut c), (_, mut twin)) in every_controller().into_iter().zip(every_controller()) {
        // `twin` sees only the good samples: after every refused step `c` must still agree with it exactly
        let mut k = 0usize;
        for which in 0..11 {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let t = k as f64 * TS;
                let good = c.step(t, &measurement(t), &reference(t)).unwrap();
                let good_twin = twin.step(t, &measurement(t), &reference(t)).unwrap();
                assert_eq!(good, good_twin, "{name}");
                assert!(good.iter().all(|v| v.is_finite()), "{name}");
                k += 1;
                let before = estimates(c.as_ref());
                let (tb, m, r) = poisoned(k as f64 * TS, which, bad);
                let (input, index) = match which {
                    0 => ("t", 0),
                    1 | 2 => ("measurement.q", which - 1),
                    3 | 4 => ("measurement.qd", which - 3),
                    5 | 6 => ("reference.q", which - 5),
                    7 | 8 => ("reference.qd", which - 7),
                    _ => ("reference.qdd", which - 9),
                };
                assert_eq!(
                    c.step(tb, &m, &r),
                    Err(ControlError::NonFiniteInput { input, index }),
                    "{name}: input {which} = {bad}"
                );
                assert_eq!(estimates(c.as_ref()), before, "{name}: state changed");
            }
        }
        assert!(
            k as f64 * TS > 0.01,
            "the run crosses t_ε of the integral law"
        );
        // the adaptive ones did adapt on the good samples (so 'state unchanged' is not vacuous)
        if !estimates(c.as_ref()).is_empty() {
            assert!(
                estimates(c.as_ref()).iter().any(|v| *v != 0.0),
                "{name} never adapted"
            );
        }
    }
}

#[test]
fn a_nan_torque_limit_is_refused_and_leaves_the_inner_controller_untouched() {
    let inner = case_4();
    let mut c = Saturate::new(inner, Vector::<2>::new(245.0, f64::NAN));
    assert_eq!(
        c.step(0.0, &measurement(0.0), &reference(0.0)),
        Err(ControlError::InvalidLimit)
    );
    assert_eq!(*c.inner.coefficients(), [Vector::<2>::zeros(); 2]);
    assert_eq!(
        ControlError::InvalidLimit.to_string(),
        "a torque limit is nan"
    );
    // a NaN torque of the inner controller is refused, not clamped through
    let mut wrapped = Saturate::new(Broken, Vector::<2>::new(245.0, 39.2));
    assert_eq!(
        wrapped.step(0.0, &measurement(0.0), &reference(0.0)),
        Err(ControlError::NonFiniteTorque)
    );
    // an infinite limit is no limit
    let mut free = Saturate::new(inner, Vector::<2>::repeat(f64::INFINITY));
    let mut bare = inner;
    assert_eq!(
        free.step(0.0, &measurement(0.0), &reference(0.0)),
        bare.step(0.0, &measurement(0.0), &reference(0.0))
    );
}

/// A run of `steps` samples of the rig with the pump-in payload.
fn rig_sim(sensing: Sensing<2>) -> Simulator<NskTwoLink, Payload, 2> {
    let payload = Payload {
        scenario: Scenario::PumpIn,
        rate: 0.206,
    };
    let plant = Plant::new(NskTwoLink, payload).with_coulomb(Vector::<2>::new(7.84, 2.94), 0.01);
    Simulator::new(plant, TS, 2, reference(0.0).q).with_sensing(sensing)
}

#[test]
fn the_simulator_refuses_a_non_finite_initial_state_with_every_sensing() {
    for sensing in [
        Sensing::ideal(),
        Sensing::rig(Vector::<2>::new(245.0, 39.2)),
    ] {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for joint in 0..2 {
                let mut q0 = reference(0.0).q;
                q0[joint] = bad;
                let mut sim = rig_sim(sensing);
                sim = Simulator::new(sim.plant, TS, 2, q0).with_sensing(sensing);
                for (_, mut c) in every_controller() {
                    let err = sim.step(&mut *c, &reference(0.0)).unwrap_err();
                    assert_eq!(err, SimError::NonFinite { t: 0.0 });
                    assert!(estimates(c.as_ref()).iter().all(|v| *v == 0.0));
                }
                // a non-finite initial velocity: the rig measures q̇ by differences (zero at the first
                // sample), so the controller would not see it; the simulator does
                let mut qd0 = Vector::<2>::zeros();
                qd0[joint] = bad;
                let mut sim = rig_sim(sensing).with_velocity(qd0);
                let mut pd = Pd::new(Gains::diagonal([15.0, 8.0], [150.0, 40.0])).unwrap();
                assert_eq!(
                    sim.step(&mut pd, &reference(0.0)).unwrap_err(),
                    SimError::NonFinite { t: 0.0 }
                );
            }
        }
    }
}

#[test]
fn a_nan_from_the_schedule_is_reported_at_its_time() {
    // the vessel's mass becomes NaN at t = 0.5 s (a broken flow sensor, say)
    let schedule = FnSchedule(|t: f64| {
        let m = if t < 0.5 { 1.814 + 0.206 * t } else { f64::NAN };
        (Vector::<2>::new(m, 0.0023), Vector::<2>::new(0.206, 0.0))
    });
    for (name, mut c) in every_controller() {
        // with the rig's torque limits: unlimited, the discontinuous robust law chatters the arm away
        let mut sim = Simulator::new(Plant::new(NskTwoLink, schedule), TS, 2, reference(0.0).q)
            .with_sensing(Sensing::rig(Vector::<2>::new(245.0, 39.2)));
        let mut last = f64::NAN;
        let err = sim
            .run(&mut *c, reference, 1000, |s, _| last = s.t)
            .unwrap_err();
        let SimError::NonFiniteSchedule { t } = err else {
            panic!("{name}: {err}");
        };
        assert!((0.5..0.5 + TS).contains(&t), "{name}: t = {t}");
        assert!(
            last < 0.5 && last > 0.5 - 2.5 * TS,
            "{name}: last sample {last}"
        );
        assert!(err
            .to_string()
            .starts_with("the schedule gave a non-finite"));
    }
    // an infinite rate is reported too
    let schedule = FnSchedule(|_t: f64| {
        (
            Vector::<2>::new(1.814, 0.0023),
            Vector::<2>::new(f64::INFINITY, 0.0),
        )
    });
    let mut sim = Simulator::new(Plant::new(NskTwoLink, schedule), TS, 2, reference(0.0).q);
    let mut pd = Pd::new(Gains::diagonal([15.0, 8.0], [150.0, 40.0])).unwrap();
    assert_eq!(
        sim.step(&mut pd, &reference(0.0)).unwrap_err(),
        SimError::NonFiniteSchedule { t: 0.0 }
    );
}

#[test]
fn a_non_finite_reference_mid_run_stops_the_simulation_with_the_controllers_error() {
    for (name, mut c) in every_controller() {
        let mut sim = rig_sim(Sensing::rig(Vector::<2>::new(245.0, 39.2)));
        let bad = |t: f64| {
            let mut r = reference(t);
            if t > 0.1 {
                r.qdd[1] = f64::INFINITY;
            }
            r
        };
        let mut max_tau = 0.0f64;
        let err = sim
            .run(&mut *c, bad, 1000, |s, _| {
                max_tau = max_tau.max(s.tau_applied.amax())
            })
            .unwrap_err();
        let SimError::Control { t, error } = err else {
            panic!("{name}: {err}");
        };
        assert_eq!(
            error,
            ControlError::NonFiniteInput {
                input: "reference.qdd",
                index: 1
            },
            "{name}"
        );
        assert!(t > 0.1 && t <= 0.1 + TS + 1e-12, "{name}: {t}");
        assert!(max_tau.is_finite());
    }
}

/// A user controller that returns a NaN torque (the built-in ones never do).
#[derive(Debug)]
struct Broken;

impl Controller<2> for Broken {
    fn step(
        &mut self,
        _t: f64,
        _m: &Measurement<2>,
        _r: &Reference<2>,
    ) -> Result<Vector<2>, ControlError> {
        Ok(Vector::<2>::new(0.0, f64::NAN))
    }

    fn reset(&mut self) {}
}

#[test]
fn the_simulator_refuses_a_nan_torque_and_unusable_sensing() {
    for sensing in [
        Sensing::ideal(),
        Sensing::rig(Vector::<2>::new(245.0, 39.2)),
    ] {
        let mut sim = rig_sim(sensing);
        let before = sim.state();
        assert_eq!(
            sim.step(&mut Broken, &reference(0.0)).unwrap_err(),
            SimError::Control {
                t: 0.0,
                error: ControlError::NonFiniteTorque
            }
        );
        assert_eq!(sim.state(), before, "the plant did not move");
    }
    let mut nan_limit = Sensing::rig(Vector::<2>::new(245.0, 39.2));
    nan_limit.torque_limit = Some(Vector::<2>::new(f64::NAN, 39.2));
    let mut zero_dac = Sensing::rig(Vector::<2>::new(245.0, 39.2));
    zero_dac.dac.as_mut().unwrap().counts_per_unit[1] = 0.0;
    // Resolver counts of 0 make the step Δ = 2π/0 infinite and the reading NaN; ∞ and −1 are no resolver.
    let resolver = |counts: f64| {
        let mut s = Sensing::rig(Vector::<2>::new(245.0, 39.2));
        s.resolver_counts = Some(counts);
        s
    };
    assert!(resolver(153_600.0).is_valid());
    for sensing in [
        nan_limit,
        zero_dac,
        resolver(0.0),
        resolver(f64::INFINITY),
        resolver(-1.0),
        resolver(f64::NAN),
    ] {
        assert!(!sensing.is_valid());
        let mut sim = rig_sim(sensing);
        let mut pd = Pd::new(Gains::diagonal([15.0, 8.0], [150.0, 40.0])).unwrap();
        let err = sim.step(&mut pd, &reference(0.0)).unwrap_err();
        assert_eq!(err, SimError::InvalidSensing);
        assert!(err.to_string().starts_with("invalid sensing"));
    }
}

/// The simulator's public fields are checked when it runs, not only where it is built: a sample period that
/// is not finite and positive, or zero RK4 sub-steps (which would hold the plant still while time passes),
/// stop the run before anything moves; so does friction with a negative or non-finite magnitude or, with
/// any friction, a velocity scale that is not finite and positive (`tanh(0/0)` at rest).
#[test]
fn the_simulator_refuses_unusable_timing_and_friction_before_it_moves() {
    let pd = || Pd::new(Gains::diagonal([15.0, 8.0], [150.0, 40.0])).unwrap();
    for (ts, substeps) in [
        (TS, 0),
        (0.0, 2),
        (-TS, 2),
        (f64::NAN, 2),
        (f64::INFINITY, 2),
    ] {
        let mut sim = rig_sim(Sensing::ideal());
        (sim.ts, sim.substeps) = (ts, substeps);
        let before = sim.state();
        let err = sim.step(&mut pd(), &reference(0.0)).unwrap_err();
        assert!(
            matches!(err, SimError::InvalidTiming { substeps: s, .. } if s == substeps),
            "{err}"
        );
        assert!(err.to_string().starts_with("invalid timing"), "{err}");
        assert_eq!(
            sim.advance(&Vector::<2>::zeros()).unwrap_err().to_string(),
            err.to_string()
        );
        assert_eq!(sim.state(), before, "the plant did not move");
    }
    let payload = Payload {
        scenario: Scenario::PumpIn,
        rate: 0.206,
    };
    let friction = |fc: [f64; 2], scale: f64| {
        let plant = Plant::new(NskTwoLink, payload).with_coulomb(Vector::<2>::from(fc), scale);
        Simulator::new(plant, TS, 2, reference(0.0).q)
    };
    for (fc, scale) in [
        ([7.84, 2.94], 0.0),
        ([7.84, 2.94], -0.01),
        ([7.84, 2.94], f64::NAN),
        ([-7.84, 2.94], 0.01),
        ([f64::INFINITY, 2.94], 0.01),
    ] {
        let mut sim = friction(fc, scale);
        assert!(!sim.plant.friction_is_valid(), "{fc:?} {scale}");
        let err = sim.step(&mut pd(), &reference(0.0)).unwrap_err();
        assert_eq!(err, SimError::InvalidFriction);
        assert!(err.to_string().starts_with("invalid friction"));
    }
    // Without friction the scale is not read; with it, a positive one runs.
    for (fc, scale) in [([0.0, 0.0], 0.0), ([7.84, 2.94], 0.01)] {
        let mut sim = friction(fc, scale);
        assert!(
            sim.step(&mut pd(), &reference(0.0)).is_ok(),
            "{fc:?} {scale}"
        );
    }
}

/// A demanding reference: the experiment's path at twice the speed (1 s cycles) and 1.5 × the amplitude,
/// so every controller asks for more torque than the limits below allow.
fn demanding(t: f64) -> Reference<2> {
    let r = reference(2.0 * t);
    Reference {
        q: r.q * 1.5,
        qd: r.qd * 3.0,
        qdd: r.qdd * 6.0,
    }
}

#[test]
fn every_controller_keeps_its_torques_within_the_configured_limits_over_a_demanding_run() {
    // controller-side limits (Saturate) below the rig's; the rig's ±2047-count DAC truncates toward zero,
    // so the applied torque gets to within one count of its limit and, limited again after the DAC, never
    // past it
    let ctrl_limit = Vector::<2>::new(120.0, 20.0);
    let rig_limit = Vector::<2>::new(90.0, 7.3);
    let steps = 1500; // 3 s, three cycles of the demanding path
    for (name, c) in every_controller() {
        // 1. with Saturate: every command is within its limits, and the limits are reached
        let mut sat = Saturate::new(c, ctrl_limit);
        let mut sim = rig_sim(Sensing::ideal());
        let mut reached = [false; 2];
        let res = sim.run(&mut sat, demanding, steps, |s, _| {
            for i in 0..2 {
                assert!(
                    s.tau_command[i].abs() <= ctrl_limit[i],
                    "{name}: commanded {} beyond {}",
                    s.tau_command[i],
                    ctrl_limit[i]
                );
                assert_eq!(s.tau_applied[i], s.tau_command[i], "ideal actuation");
                reached[i] |= s.tau_command[i].abs() == ctrl_limit[i];
            }
        });
        res.unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            reached.iter().any(|r| *r),
            "{name}: the limits were never reached"
        );
    }
    for (name, mut c) in every_controller() {
        // 2. in the simulator: whatever the controller commands, the applied torque (limits and DAC) stays
        // within the rig's limits, and the commands did go beyond them
        let mut sim = rig_sim(Sensing::rig(rig_limit));
        let mut beyond = [false; 2];
        let mut at_limit = [false; 2];
        let res = sim.run(&mut *c, demanding, steps, |s, _| {
            for i in 0..2 {
                assert!(
                    s.tau_applied[i].abs() <= rig_limit[i],
                    "{name}: applied {} beyond {}",
                    s.tau_applied[i],
                    rig_limit[i]
                );
                beyond[i] |= s.tau_command[i].abs() > rig_limit[i];
                at_limit[i] |= s.tau_applied[i].abs() >= rig_limit[i] * (1.0 - 1.0 / 2047.0);
            }
        });
        res.unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(
            beyond,
            [true, true],
            "{name}: the run is not demanding enough"
        );
        assert_eq!(
            at_limit,
            [true, true],
            "{name}: a joint never reached its limit"
        );
    }
}

#[test]
fn a_vessel_mass_going_negative_is_reported_when_it_does_though_m_stays_positive_definite() {
    // "pumping out" past empty: m_p = 1.814 + 3.289 − 40 t kg goes negative at t ≈ 0.128 s; the arm's
    // own links outweigh a small negative vessel, so M(q, φ1) stays positive definite for a while and
    // forward dynamics alone would go on simulating it: the schedule is checked at every evaluation
    let rate = 40.0;
    let m_p = move |t: f64| 1.814 + 3.289 - rate * t;
    // the inertia in proportion, so that both reach zero together and the mass, first in φ1, is named
    let izz_per_kg = 0.0023 / 1.814;
    let schedule = FnSchedule(move |t: f64| {
        let m = m_p(t);
        (
            Vector::<2>::new(m, izz_per_kg * m),
            Vector::<2>::new(-rate, -izz_per_kg * rate),
        )
    });
    let plant = Plant::new(NskTwoLink, schedule);
    let mut sim = Simulator::new(plant, TS, 2, reference(0.0).q);
    let mut pd = Pd::new(Gains::diagonal([15.0, 8.0], [150.0, 40.0])).unwrap();
    let mut last_q = reference(0.0).q;
    let err = sim
        .run(&mut pd, reference, 5000, |s, _| last_q = s.q)
        .unwrap_err();
    let SimError::UnphysicalSchedule {
        t,
        parameter,
        value,
    } = err
    else {
        panic!("{err}");
    };
    assert_eq!(parameter, "vessel.m");
    assert_eq!(value, m_p(t));
    // RK4 on two sub-steps evaluates the schedule every quarter of a sample: the first evaluation past
    // the crossing is reported
    assert!(
        m_p(t) < 0.0 && m_p(t - TS / 4.0 - 1e-12) >= 0.0,
        "reported at t = {t}, m = {}",
        m_p(t)
    );
    let (phi1, _) = plant.schedule.0(t);
    let eig = NskTwoLink
        .mass_matrix(&last_q, &phi1)
        .symmetric_eigenvalues();
    assert!(eig.min() > 0.0, "M is still positive definite: {eig:?}");
    assert!(err
        .to_string()
        .starts_with("the schedule gave vessel.m = -"));

    // a constant negative vessel mass: refused at the first step, however large
    for m in [-1e-9, -50.0] {
        let mut sim = Simulator::new(
            Plant::new(NskTwoLink, Constant(Vector::<2>::new(m, 0.0023))),
            TS,
            2,
            reference(0.0).q,
        );
        assert_eq!(
            sim.step(&mut pd, &reference(0.0)).unwrap_err(),
            SimError::UnphysicalSchedule {
                t: 0.0,
                parameter: "vessel.m",
                value: m
            }
        );
    }
    // a negative moment of inertia too; an empty vessel (zero mass and inertia) is simulated
    let mut sim = Simulator::new(
        Plant::new(NskTwoLink, Constant(Vector::<2>::new(1.0, -1e-6))),
        TS,
        2,
        reference(0.0).q,
    );
    assert!(matches!(
        sim.step(&mut pd, &reference(0.0)).unwrap_err(),
        SimError::UnphysicalSchedule {
            parameter: "vessel.izz",
            ..
        }
    ));
    let mut sim = Simulator::new(
        Plant::new(NskTwoLink, Constant(Vector::<2>::zeros())),
        TS,
        2,
        reference(0.0).q,
    );
    sim.run(&mut pd, reference, 100, |_, _| {}).unwrap();
}

#[test]
fn a_nominal_model_with_a_negative_mass_or_moment_is_refused() {
    let phi0 = NskTwoLink.phi0();
    for (phi1, named) in [
        (Vector::<2>::new(-0.5, 0.0023), "vessel.m = -0.5"),
        (Vector::<2>::new(1.0, -1e-3), "vessel.izz = -0.001"),
    ] {
        let nominal = NominalModel::new(NskTwoLink, phi0, phi1, Vector::zeros());
        let err = InnerLaw::new(nominal, Gains::diagonal([15.0, 8.0], [150.0, 40.0])).unwrap_err();
        assert!(err.to_string().contains(named), "{err}");
    }
    let mut phi0 = NskTwoLink.phi0();
    let m = NskTwoLink::PHI0_NAMES
        .iter()
        .position(|n| n.ends_with(".m"))
        .unwrap();
    phi0[m] = -1.0;
    let nominal = NominalModel::new(NskTwoLink, phi0, NskTwoLink.phi1_nominal(), Vector::zeros());
    let err = InnerLaw::new(nominal, Gains::diagonal([15.0, 8.0], [150.0, 40.0])).unwrap_err();
    assert!(err.to_string().contains(NskTwoLink::PHI0_NAMES[m]), "{err}");
}

#[test]
fn a_time_varying_inertia_no_body_has_is_reported_though_m_stays_positive_definite() {
    // the pouring arm's cup (φ1 = tank.m, cup.m, cup.ixx … cup.izz): the tensors of the outside review
    // of a leaking UR5, which the simulator ran to the end before; `tvdyn eval` refuses each
    let nominal = Vector::<8>::from(PouringArm::PHI1_NOMINAL);
    let with_cup = |m: f64, inertia: [f64; 6]| {
        let mut phi1 = nominal;
        phi1[1] = m;
        phi1.as_mut_slice()[2..].copy_from_slice(&inertia);
        phi1
    };
    let q = Vector::<4>::new(0.3, -0.4, 0.5, 0.2);
    let refused = [
        // an empty cup keeping its inertia
        (0.0, [0.0009, 5e-5, 0.0, 0.0009, 0.0, 0.0006]),
        // izz = 0.0019 > ixx + iyy
        (0.6, [0.0009, 0.0, 0.0, 0.0009, 0.0, 0.0019]),
        // every moment positive, the tensor indefinite
        (0.6, [0.0009, 0.002, 0.0, 0.0009, 0.0, 0.0006]),
    ];
    for (m, inertia) in refused {
        let phi1 = with_cup(m, inertia);
        // the rest of the arm outweighs the cup: forward dynamics has nothing to refuse
        let eig = PouringArm.mass_matrix(&q, &phi1).symmetric_eigenvalues();
        assert!(eig.min() > 0.0, "{eig:?}");
        let plant = Plant::new(PouringArm, Constant(phi1));
        let err = plant
            .acceleration(0.25, &q, &Vector::zeros(), &Vector::zeros())
            .unwrap_err();
        assert_eq!(
            err,
            SimError::UnphysicalInertia {
                t: 0.25,
                link: "cup",
                mass: Some(m),
                inertia
            }
        );
        let [xx, xy, xz, yy, yz, zz] = inertia;
        let shown = format!("cup.inertia = [{xx}, {xy}, {xz}, {yy}, {yz}, {zz}] with mass {m}");
        assert!(err.to_string().starts_with(&format!(
            "the schedule gave {shown} at t = 0.25 s: expected"
        )));
        // nor is it taken as a nominal model
        let model = NominalModel::new(PouringArm, PouringArm.phi0(), phi1, Vector::zeros());
        let gains = Gains::diagonal([5.0; 4], [20.0; 4]);
        let err = InnerLaw::new(model, gains).unwrap_err();
        let shown = err.to_string();
        assert!(
            shown.starts_with("invalid nominal model: expected inertias"),
            "{shown}"
        );
        assert!(shown.contains("got cup.inertia = "), "{shown}");
    }
    // the cup emptied, its inertia in proportion to its mass down to zero: every state a body has
    for m in [0.6, 0.3, 1e-9, 0.0] {
        let inertia = [0.0009, 5e-5, 0.0, 0.0009, 0.0, 0.0006].map(|x| x * m / 0.6);
        let plant = Plant::new(PouringArm, Constant(with_cup(m, inertia)));
        assert!(plant
            .acceleration(0.0, &q, &Vector::zeros(), &Vector::zeros())
            .is_ok());
    }
}

#[test]
fn a_schedule_whose_rate_is_not_its_derivative_is_found() {
    // the review's leak, 2 kg draining at 0.1 kg/s to 0.5 kg, with the inertia in proportion
    let leak = |sign: f64| {
        FnSchedule(move |t: f64| {
            let m = (2.0 - 0.1 * t).max(0.5);
            let rate = if m > 0.5 { sign * -0.1 } else { 0.0 };
            let k = 0.0054 / 2.0;
            (Vector::<2>::new(m, k * m), Vector::<2>::new(rate, k * rate))
        })
    };
    // right: within the central difference's rounding everywhere off the kink at 15 s
    let right = rate_mismatch(&leak(1.0), 0.0, 10.0, 101).unwrap();
    assert!((right.rate - right.derivative).abs() < 1e-8, "{right:?}");
    // a rate of the wrong sign: found at the mass, 0.2 kg/s off
    let wrong = rate_mismatch(&leak(-1.0), 0.0, 10.0, 101).unwrap();
    assert_eq!((wrong.index, wrong.rate), (0, 0.1));
    assert!((wrong.derivative + 0.1).abs() < 1e-8, "{wrong:?}");
    // the kink where the leak stops shows as half the jump
    let kink = rate_mismatch(&leak(1.0), 14.0, 16.0, 3).unwrap();
    assert_eq!((kink.t, kink.index), (15.0, 0));
    assert!((kink.derivative + 0.05).abs() < 1e-6, "{kink:?}");
    // a constant schedule has none; nothing to compare without samples or where φ1 is NaN
    let none = rate_mismatch(&Constant(Vector::<2>::new(1.0, 0.002)), 0.0, 1.0, 11).unwrap();
    assert_eq!((none.rate, none.derivative), (0.0, 0.0));
    assert_eq!(rate_mismatch(&leak(1.0), 0.0, 1.0, 0), None);
    let nan = FnSchedule(|_t: f64| (Vector::<2>::repeat(f64::NAN), Vector::<2>::zeros()));
    assert_eq!(rate_mismatch(&nan, 0.0, 1.0, 5), None);
}

/// `τ = K e_v` with K = diag(2000, 500), Λ = diag(150, 40): the sign that makes a loop diverge.
#[derive(Debug)]
struct PositiveFeedback;

impl Controller<2> for PositiveFeedback {
    fn step(
        &mut self,
        _t: f64,
        m: &Measurement<2>,
        r: &Reference<2>,
    ) -> Result<Vector<2>, ControlError> {
        let lambda = diag(150.0, 40.0);
        let e_v = (m.qd - r.qd) + lambda * (m.q - r.q);
        let tau = diag(2000.0, 500.0) * e_v;
        if tau.iter().all(|x| x.is_finite()) {
            Ok(tau)
        } else {
            Err(ControlError::NonFiniteTorque)
        }
    }

    fn reset(&mut self) {}
}

#[test]
fn a_diverging_loop_is_reported_at_the_speed_limit_and_a_non_finite_one_without_it() {
    // positive feedback pushes the arm away from the reference (PD refuses such gains: this is PD's law
    // with K_D = −diag(2000, 500) written out)
    let mut runaway = PositiveFeedback;
    let mut sim = rig_sim(Sensing::ideal());
    sim.max_speed = 50.0;
    let mut top = 0.0f64;
    let err = sim
        .run(&mut runaway, reference, 100_000, |s, _| {
            top = top.max(s.qd.amax())
        })
        .unwrap_err();
    let SimError::Diverged { t } = err else {
        panic!("{err}");
    };
    assert!(t > 0.0 && top <= 50.0, "t = {t}, fastest sample {top}");
    assert!(err
        .to_string()
        .starts_with("joint speed beyond the divergence limit"));
    // with no speed limit the same loop runs until the state overflows, and that is reported too
    let mut sim = rig_sim(Sensing::ideal());
    sim.max_speed = f64::INFINITY;
    let err = sim
        .run(&mut runaway, reference, 100_000, |_, _| {})
        .unwrap_err();
    // (the integration overflows within a sample, before the controller sees a state it cannot use)
    assert!(matches!(err, SimError::NonFinite { t } if t > 0.0), "{err}");
    assert!(err.to_string().starts_with("non-finite plant state"));
}

/// A three-joint `arm` whose M is singular at every state: at 20 seeded states `m_there` checks M and
/// forward dynamics is `None`; the simulator reports the mass matrix rather than integrating a NaN.
fn no_forward_dynamics<const P0: usize, A: Model<3, P0, 0>>(
    arm: A,
    seed: u64,
    m_there: impl Fn(&Matrix<3, 3>, &Vector<3>),
) {
    let mut rng = tvdyn_tests::properties::Rng::new(seed);
    let none = Vector::<0>::zeros();
    for _ in 0..20 {
        let q = Vector::<3>::from_fn(|_, _| rng.uniform(-3.0, 3.0));
        let qd = Vector::<3>::from_fn(|_, _| rng.uniform(-2.0, 2.0));
        let tau = Vector::<3>::from_fn(|_, _| rng.uniform(-5.0, 5.0));
        m_there(&arm.mass_matrix(&q, &none), &q);
        assert_eq!(
            arm.forward_dynamics(&q, &qd, &tau, &none, &none),
            None,
            "q = {q}"
        );
    }
    let plant = Plant::new(arm, Constant(Vector::<0>::zeros()));
    let q0 = Vector::<3>::new(0.2, -0.4, 0.1);
    let mut sim = Simulator::new(plant, TS, 2, q0);
    let mut pd = Pd::new(Gains::diagonal([5.0; 3], [1.0; 3])).unwrap();
    let hold = Reference {
        q: q0,
        qd: Vector::zeros(),
        qdd: Vector::zeros(),
    };
    assert!(matches!(
        sim.step(&mut pd, &hold).unwrap_err(),
        SimError::NotPositiveDefinite { .. }
    ));
}

/// Two revolute joints on one axis with a massless link between them: each joint moves mass, but
/// q̇ ∝ (1, −1, 0) turns that link alone, so M is singular along it at every configuration while positive
/// definite across it; forward dynamics says so (`None`) rather than leave q̈ to the rounding of a zero
/// pivot, and the simulator reports the mass matrix. The header and rustdoc name the two joints
/// (`codegen/src/dynamics/singular.rs`).
mod coaxial_massless {
    use super::*;

    #[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
    #[tvdyn(urdf = "fixtures/coaxial_massless.urdf")]
    struct Arm;

    #[test]
    fn m_is_singular_along_the_motion_and_forward_dynamics_says_so() {
        let null = Vector::<3>::new(1.0, -1.0, 0.0);
        let across = [
            Vector::<3>::new(1.0, 1.0, 0.0),
            Vector::<3>::new(0.0, 0.0, 1.0),
        ];
        no_forward_dynamics(Arm, 11, |m, q| {
            assert!(
                (m * null).amax() <= 1e-14 * m.amax(),
                "M (1, −1, 0) at q = {q}:\n{m}"
            );
            let m_across =
                Matrix::<2, 2>::from_fn(|i, j| (across[i].transpose() * m * across[j])[0]);
            assert!(
                m_across.cholesky().is_some(),
                "M across the motion at q = {q}:\n{m}"
            );
        });
    }
}

/// A last joint that moves no mass (a last link without `<inertial>`, as Kinova's Gen3 lite writes): the
/// model is the file's, M's row and column of that joint are zero and the rest positive definite, forward
/// dynamics has no solution and says so (`None`), and the simulator reports the mass matrix rather than
/// integrating a NaN. The generated header and rustdoc name the joint (`codegen/src/chain.rs`).
mod massless_tip {
    use super::*;

    #[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
    #[tvdyn(urdf = "fixtures/massless_tip.urdf")]
    struct Arm;

    #[test]
    fn m_is_singular_there_and_forward_dynamics_says_so() {
        no_forward_dynamics(Arm, 7, |m, q| {
            for k in 0..3 {
                assert_eq!(
                    (m[(2, k)], m[(k, 2)]),
                    (0.0, 0.0),
                    "M's wrist row at q = {q}:\n{m}"
                );
            }
            let moving = m.fixed_view::<2, 2>(0, 0).into_owned();
            assert!(
                moving.cholesky().is_some(),
                "the moving joints' M at q = {q}:\n{m}"
            );
        });
    }

    /// Every property of chapter 2 but forward dynamics holds with a joint that moves no mass.
    #[test]
    fn properties() {
        tvdyn_tests::properties::check_model_with_joints_moving_no_mass(
            &Arm,
            8,
            200,
            std::f64::consts::PI,
            &[2],
        );
    }
}
