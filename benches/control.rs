//! One step of each controller on the NSK arm (`cargo bench --bench control`), built as in
//! `tvdyn_examples::experiment` with the gains of section 4.4: PD, computed torque, robust with each compensator
//! (discontinuous, saturation, smooth), adaptive robust, polynomial adaptive, integral saturation.
//!
//! Inputs change every step: t = kTs, the reference of the experiment at t, and a measurement that is the
//! reference plus a random error (256 precomputed errors cycled through, `black_box`ed). The adaptive
//! controllers integrate their update laws as they would in a loop; every 4096 steps (8.2 s of simulated time,
//! before the integral-saturation controller's t_ε = 10 s) t wraps to 0 and the controller is reset, so the
//! measured step stays the same law throughout. The reset is amortised over 4096 steps. `plant/…`: what the
//! simulator's checks of the schedule add to an evaluation of the plant.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustGains, BoundingFunction, Compensator, ComputedTorque, Controller,
    Gains, InnerLaw, IntegralSaturation, IntegralSaturationGains, Measurement, NominalModel, Pd,
    PolynomialAdaptive, Reference, RegressorNorm, Robust,
};
use tvdyn::{Matrix, Model, Vector};
use tvdyn_examples::experiment::{gains, reference, TS};
use tvdyn_robots::NskTwoLink;
use tvdyn_tests::properties::Rng;

const WRAP: usize = 4096;

struct Inputs {
    t: Vec<f64>,
    r: Vec<Reference<2>>,
    m: Vec<Measurement<2>>,
}

fn inputs() -> Inputs {
    let mut rng = Rng::new(7);
    let t: Vec<f64> = (0..WRAP).map(|k| k as f64 * TS).collect();
    let r: Vec<Reference<2>> = t.iter().map(|&t| reference(t)).collect();
    let m = r
        .iter()
        .map(|r| Measurement {
            q: r.q + Vector::<2>::from_fn(|_, _| 0.05 * rng.uniform(-1.0, 1.0)),
            qd: r.qd + Vector::<2>::from_fn(|_, _| 0.2 * rng.uniform(-1.0, 1.0)),
        })
        .collect();
    Inputs { t, r, m }
}

fn step<C: Controller<2>>(c: &mut Criterion, name: &str, mut ctrl: C, inp: &Inputs) {
    let mut k = 0usize;
    c.bench_function(name, |b| {
        b.iter(|| {
            if k == WRAP {
                k = 0;
                ctrl.reset();
            }
            let out = ctrl.step(
                black_box(inp.t[k]),
                black_box(&inp.m[k]),
                black_box(&inp.r[k]),
            );
            k += 1;
            out
        })
    });
}

fn control(c: &mut Criterion) {
    let model = NskTwoLink;
    let nominal = NominalModel::new(
        model,
        model.phi0(),
        Vector::<2>::from(gains::NOMINAL_PHI1),
        Vector::<2>::from(gains::NOMINAL_PHI2),
    );
    let law = |(kd, lambda): ([f64; 2], [f64; 2])| {
        InnerLaw::new(nominal, Gains::diagonal(kd, lambda)).unwrap()
    };
    let adaptive = AdaptiveRobustGains {
        kr: gains::KR,
        eps: gains::EPS,
        gamma: Vector::<2>::from(gains::GAMMA),
        norm: RegressorNorm::TimeVarying,
    };
    let inp = inputs();
    let (kd, lambda) = gains::PD;
    step(
        c,
        "control/pd",
        Pd::new(Gains::diagonal(kd, lambda)).unwrap(),
        &inp,
    );
    let ct = ComputedTorque::new(law(gains::COMPUTED_TORQUE));
    step(c, "control/computed_torque", ct, &inp);
    let case3 = law(gains::ADAPTIVE_ROBUST);
    let bound = BoundingFunction::Regressor {
        kr: gains::KR,
        norm: RegressorNorm::TimeVarying,
    };
    for (name, comp) in [
        ("control/robust_discontinuous", Compensator::Discontinuous),
        (
            "control/robust_saturation",
            Compensator::Saturation { eps: gains::EPS },
        ),
        (
            "control/robust_smooth",
            Compensator::Smooth { a: 10.0, b: 1.0 },
        ),
    ] {
        step(c, name, Robust::new(case3, comp, bound).unwrap(), &inp);
    }
    let ar = AdaptiveRobust::new(case3, adaptive, TS).unwrap();
    step(c, "control/adaptive_robust", ar, &inp);
    let (g0, g1) = gains::ADAPTIVE_GAMMA;
    let gamma = [Vector::<2>::from(g0), Vector::<2>::from(g1)];
    let pa = PolynomialAdaptive::<_, 2, 5, 2, 2>::new(law(gains::ADAPTIVE), gamma, TS).unwrap();
    step(c, "control/polynomial_adaptive", pa, &inp);
    let is_gains = IntegralSaturationGains {
        adaptive,
        ki: Matrix::from_diagonal(&Vector::<2>::from(gains::KI)),
        t_eps: gains::T_EPS,
    };
    let is = IntegralSaturation::new(case3, is_gains, TS).unwrap();
    step(c, "control/integral_saturation", is, &inp);
}

/// The simulator's checks of the schedule at each evaluation of the plant (`Plant::acceleration`: finite
/// φ1 and φ2, no negative mass or moment, no inertia tensor a body cannot have, then the model's forward
/// dynamics) against the forward dynamics alone, on the pouring arm, whose cup has a time-varying tensor.
fn plant_checks(c: &mut Criterion) {
    use tvdyn::sim::{Constant, Plant};
    use tvdyn_robots::PouringArm;
    let phi1 = Vector::<8>::from(PouringArm::PHI1_NOMINAL);
    let plant = Plant::new(PouringArm, Constant(phi1));
    let mut rng = Rng::new(11);
    let states: Vec<(Vector<4>, Vector<4>, Vector<4>)> = (0..256)
        .map(|_| {
            let mut v = || Vector::<4>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            (v(), v(), v() * 5.0)
        })
        .collect();
    let mut k = 0usize;
    c.bench_function("plant/pouring_arm_forward_dynamics", |b| {
        b.iter(|| {
            let (q, qd, tau) = &states[k % 256];
            k += 1;
            let zero = Vector::<8>::zeros();
            PouringArm.forward_dynamics(
                black_box(q),
                black_box(qd),
                black_box(tau),
                black_box(&phi1),
                &zero,
            )
        })
    });
    c.bench_function("plant/pouring_arm_acceleration_checked", |b| {
        b.iter(|| {
            let (q, qd, tau) = &states[k % 256];
            k += 1;
            black_box(&plant).acceleration(0.0, black_box(q), black_box(qd), black_box(tau))
        })
    });
}

criterion_group!(benches, control, plant_checks);
criterion_main!(benches);
