//! Issue 6, point 3: control steps allocate nothing. A counting global allocator wraps the system one;
//! 10,000 steps of every controller, 10,000 closed-loop samples of the simulator with the rig's sensing
//! on, and 10,000 evaluations of the kinematics and forward dynamics, run while it counts, after everything
//! was constructed.
//!
//! The counter only counts on the thread that switched it on (a thread-local flag), so the test harness's
//! own threads do not disturb it; this binary holds a single test.

// A `#[global_allocator]` must implement the `unsafe trait GlobalAlloc`; the workspace denies unsafe code,
// and this test binary is the one place that needs it. The impl only forwards to `System` and counts.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustForm, AdaptiveRobustGains, BoundingFunction, Compensator,
    ComputedTorque, Controller, Gains, InnerLaw, IntegralSaturation, IntegralSaturationGains,
    Measurement, NominalModel, Pd, PolynomialAdaptive, Reference, RegressorNorm, Robust, Saturate,
};
use tvdyn::sim::{FnSchedule, Plant, Sample, Sensing, Simulator};
use tvdyn::{Kinematics, Model, Vector};

/// Counts allocations (alloc, alloc_zeroed, realloc) made on a thread whose flag is on.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn note() {
    // `try_with`: the flag may already be gone while the thread is being torn down
    if COUNTING.try_with(Cell::get).unwrap_or(false) {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    }
}

// SAFETY: every method forwards to `System` with the caller's arguments unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made on this thread while `f` runs.
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

/// The NSK two-link arm with its vessel.
#[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
#[tvdyn(urdf = "../robots/nsk_two_link.urdf")]
struct Nsk;

const TS: f64 = 0.002;
const STEPS: usize = 10_000;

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

/// 10,000 steps of `c` on a measurement that changes every step (off the reference, so every law and
/// every update is active); returns the allocations and a checksum of the torques.
fn steps<C: Controller<2>>(c: &mut C) -> (usize, f64) {
    let mut sum = 0.0;
    let n = allocations_in(|| {
        for k in 0..STEPS {
            let t = k as f64 * TS;
            let r = reference(t);
            let m = Measurement {
                q: r.q + Vector::<2>::new(0.01 * (3.0 * t).sin(), -0.02 * (5.0 * t).cos()),
                qd: r.qd + Vector::<2>::new(0.3 * (7.0 * t).cos(), 0.2 * (2.0 * t).sin()),
            };
            let tau = c.step(t, &m, &r).unwrap();
            sum += tau[0] + tau[1];
        }
    });
    (n, sum)
}

/// What a case reports: its name, the allocations counted and a checksum of what it computed.
type Row = (&'static str, usize, f64);

/// The rig's torque limits, N m.
const LIMIT: Vector<2> = Vector::<2>::new(245.0, 39.2);

type Law = InnerLaw<Nsk, 2, 5, 2>;

fn law(kd: [f64; 2], lambda: [f64; 2]) -> Law {
    let nominal = NominalModel::new(
        Nsk,
        Nsk.phi0(),
        Vector::<2>::zeros(),
        Vector::<2>::new(0.01, 0.001),
    );
    InnerLaw::new(nominal, Gains::diagonal(kd, lambda)).unwrap()
}

/// Section 4.4's inner law of Case 3, the base of several cases.
fn case3_law() -> Law {
    law([12.0, 1.0], [150.0, 40.0])
}

fn bound() -> AdaptiveRobustGains<2> {
    AdaptiveRobustGains {
        kr: 2.0,
        eps: 0.08,
        gamma: Vector::<2>::new(2.0, 1.0),
        norm: RegressorNorm::TimeVarying,
    }
}

/// Section 4.4's adaptive robust law (Case 3).
fn case3() -> AdaptiveRobust<Nsk, 2, 5, 2> {
    AdaptiveRobust::new(case3_law(), bound(), TS).unwrap()
}

/// Section 4.4's polynomial-in-time adaptive law (Case 4), with its projection.
fn case4() -> PolynomialAdaptive<Nsk, 2, 5, 2, 2> {
    PolynomialAdaptive::<_, 2, 5, 2, 2>::new(
        law([15.0, 8.0], [50.0, 20.0]),
        [
            Vector::<2>::new(0.045, 0.0014),
            Vector::<2>::new(0.045, 0.025),
        ],
        TS,
    )
    .unwrap()
    .with_projection(
        [Vector::<2>::new(0.0, 0.0), Vector::<2>::new(-0.5, -0.005)],
        [Vector::<2>::new(6.0, 0.02), Vector::<2>::new(0.5, 0.005)],
    )
    .unwrap()
}

/// [`steps`] of `c`, as a row named `name`.
fn row<C: Controller<2>>(name: &'static str, mut c: C) -> Row {
    let (n, s) = steps(&mut c);
    (name, n, s)
}

/// Every controller of chapter 3 and its variants.
fn controllers() -> Vec<Row> {
    let pd = Pd::new(Gains::diagonal([15.0, 8.0], [150.0, 40.0])).unwrap();
    let ct = ComputedTorque::new(law([22.0, 14.0], [150.0, 40.0])).with_mass_rate(true);
    let mut rows = vec![row("pd", pd), row("computed torque", ct)];
    for (name, compensator) in [
        ("robust discontinuous", Compensator::Discontinuous),
        ("robust saturation", Compensator::Saturation { eps: 0.08 }),
        ("robust smooth", Compensator::Smooth { a: 10.0, b: 1.0 }),
    ] {
        let bound = BoundingFunction::Regressor {
            kr: 2.0,
            norm: RegressorNorm::Full,
        };
        rows.push(row(
            name,
            Robust::new(case3_law(), compensator, bound).unwrap(),
        ));
    }
    let polynomial = BoundingFunction::Polynomial {
        c0: 1.0,
        c1: 2.0,
        c2: 0.5,
    };
    let saturation = Compensator::Saturation { eps: 0.08 };
    let poly_bound = Robust::new(case3_law(), saturation, polynomial).unwrap();
    rows.push(row("robust polynomial bound", poly_bound));
    for (name, form) in [
        ("adaptive robust thm 3.2", AdaptiveRobustForm::Theorem32),
        ("adaptive robust sec 4.4", AdaptiveRobustForm::Section44),
    ] {
        let c = case3()
            .with_form(form)
            .with_projection(Vector::zeros(), Vector::<2>::new(50.0, 25.0))
            .unwrap();
        rows.push(row(name, c));
    }
    rows.push(integral_saturation());
    rows.push(row("polynomial adaptive (case 4)", case4()));
    let order3 = PolynomialAdaptive::<_, 2, 5, 2, 4>::new(
        law([15.0, 8.0], [50.0, 20.0]),
        [Vector::<2>::new(0.01, 0.001); 4],
        TS,
    )
    .unwrap();
    rows.push(row("polynomial adaptive K=4", order3));
    rows.push(row(
        "saturated adaptive robust",
        Saturate::new(case3(), LIMIT),
    ));
    let boxed: Box<dyn Controller<2>> = Box::new(ComputedTorque::new(case3_law()));
    rows.push(row("boxed computed torque", boxed));
    rows
}

/// Theorem 3.4's law with t_ε = 10 s: both its phases within the 20 s of steps.
fn integral_saturation() -> Row {
    let gains = IntegralSaturationGains {
        adaptive: bound(),
        ki: case3_law().gains().kd,
        t_eps: 10.0,
    };
    let mut is = IntegralSaturation::new(case3_law(), gains, TS)
        .unwrap()
        .with_projection(Vector::zeros(), Vector::<2>::new(50.0, 25.0))
        .unwrap();
    let (n, s) = steps(&mut is);
    assert!(is.integral().norm() > 0.0, "the integral phase ran");
    ("integral saturation", n, s)
}

/// The simulator: rig sensing (resolver, backward difference, limits, DAC), friction, a time-varying
/// schedule, RK4 sub-steps; each sample written into a buffer allocated beforehand. Run whole, then step by
/// step.
fn simulators() -> [Row; 2] {
    let r2 = 0.0508_f64 * 0.0508;
    let schedule = FnSchedule(move |t: f64| {
        let mw = (0.206 * t).min(3.289);
        let rate = if mw < 3.289 { 0.206 } else { 0.0 };
        (
            Vector::<2>::new(1.814 + mw, 0.0023 + 0.5 * mw * r2),
            Vector::<2>::new(rate, 0.5 * rate * r2),
        )
    });
    let plant = Plant::new(Nsk, schedule).with_coulomb(Vector::<2>::new(7.84, 2.94), 0.01);
    let mut sim = Simulator::new(plant, TS, 2, reference(0.0).q).with_sensing(Sensing::rig(LIMIT));
    let mut case3 = case3();
    let mut log: Vec<Sample<2, 2>> = Vec::with_capacity(STEPS);
    let mut est = [0.0; 4];
    let whole = allocations_in(|| {
        sim.run(&mut case3, reference, STEPS, |s, c| {
            c.estimates(&mut est);
            log.push(*s);
        })
        .unwrap();
    });
    assert_eq!(log.len(), STEPS);
    let worst = log
        .iter()
        .map(|s| s.q[1] - s.reference.q[1])
        .fold(0.0f64, |a, e| a.max(e.abs()));
    // Step by step, with a controller wrapped in the rig's limits.
    let mut sim = Simulator::new(plant, TS, 2, reference(0.0).q).with_sensing(Sensing::rig(LIMIT));
    let mut case4 = Saturate::new(case4(), LIMIT);
    let by_step = allocations_in(|| {
        for _ in 0..STEPS {
            let r = reference(sim.time());
            sim.step(&mut case4, &r).unwrap();
        }
    });
    [
        ("simulator with rig sensing (case 3)", whole, worst),
        ("simulator step by step (case 4)", by_step, sim.state().0[1]),
    ]
}

/// The kinematics and forward dynamics (issue 13): every frame, one frame by constant index and at run
/// time, the centre of mass, both energies, q̈.
fn kinematics() -> Row {
    let mut check = 0.0;
    let n = allocations_in(|| {
        for k in 0..STEPS {
            let t = k as f64 * TS;
            let (q, qd) = (reference(t).q, reference(t).qd);
            let (phi1, phi2) = (Nsk.phi1_nominal(), Vector::<2>::new(0.206, 0.0003));
            let poses = Nsk.frame_poses(&q);
            let jacobians = Nsk.frame_jacobians(&q);
            let vessel = Nsk.frame_pose::<{ Nsk::frame("vessel") }>(&q);
            let bias = Nsk.frame_bias_at(&q, &qd, k % Nsk::NF).unwrap();
            let com = Nsk.center_of_mass(&q, &phi1);
            let v = Nsk.potential_energy(&q, &phi1) + Nsk.kinetic_energy(&q, &qd, &phi1);
            let qdd = Nsk
                .forward_dynamics(&q, &qd, &Vector::<2>::new(5.0, 1.0), &phi1, &phi2)
                .unwrap();
            check += poses[4].position[0]
                + jacobians[4][(0, 0)]
                + vessel.position[1]
                + bias[0]
                + com.position[0]
                + v
                + qdd[0];
        }
    });
    ("kinematics and forward dynamics", n, check)
}

#[test]
fn control_steps_and_simulator_steps_allocate_nothing() {
    // the counter sees an allocation when there is one
    let seen = allocations_in(|| drop(std::hint::black_box(Vec::<f64>::with_capacity(3))));
    assert_eq!(seen, 1, "the counting allocator must count");
    let mut results = controllers();
    results.extend(simulators());
    results.push(kinematics());
    for (name, n, check) in &results {
        eprintln!("{name}: {n} allocations in {STEPS} steps (checksum {check:.6e})");
    }
    for (name, n, check) in &results {
        assert!(check.is_finite(), "{name}");
        assert_eq!(*n, 0, "{name} allocated {n} times in {STEPS} steps");
    }
    assert!(results.len() >= 15);
}
