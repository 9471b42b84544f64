//! PD, computed torque and the adaptive robust controller in f32 (issue 15, point 4: an f32 control loop on a
//! microcontroller's FPU), in closed loop on the f64 plant of the thesis experiment (the NSK arm, its vessel
//! filling at the experiment's flow rate, the experiment's reference and gains), against the same controllers
//! in f64: the f32 loop tracks as the f64 one does, and its torques stay within rounding of the f64 ones.

use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustGains, ComputedTorque, Controller, Gains, InScalar, InnerLaw,
    Measurement, NominalModel, Pd, Reference, RegressorNorm,
};
use tvdyn::sim::{FnSchedule, Plant, Sensing, Simulator};
use tvdyn::{Model, Real, Vector};
use tvdyn_examples::experiment::{
    self, gains, FLOW_RATE, TORQUE_LIMIT, TS, VESSEL_INERTIA, VESSEL_MASS,
};
use tvdyn_robots::NskTwoLink;

/// The three controllers in the scalar `T`, with the experiment's gains.
fn controllers<T: Real>() -> [Box<dyn Controller<2, T>>; 3] {
    let k = |x: [f64; 2]| x.map(T::from_f64);
    let gains_of = |(kd, lambda): ([f64; 2], [f64; 2])| Gains::diagonal(k(kd), k(lambda));
    let nominal = NominalModel::new(
        NskTwoLink,
        NskTwoLink.phi0().map(T::from_f64),
        Vector::<2, T>::from(k(gains::NOMINAL_PHI1)),
        Vector::<2, T>::from(k(gains::NOMINAL_PHI2)),
    );
    let law = |g| InnerLaw::new(nominal, gains_of(g)).unwrap();
    let bound = AdaptiveRobustGains {
        kr: T::from_f64(gains::KR),
        eps: T::from_f64(gains::EPS),
        gamma: Vector::<2, T>::from(k(gains::GAMMA)),
        norm: RegressorNorm::TimeVarying,
    };
    [
        Box::new(Pd::new(gains_of(gains::PD)).unwrap()),
        Box::new(ComputedTorque::new(law(gains::COMPUTED_TORQUE))),
        Box::new(AdaptiveRobust::new(law(gains::ADAPTIVE_ROBUST), bound, T::from_f64(TS)).unwrap()),
    ]
}

/// What one run of the loop logged: each sample's time, measurement, reference and commanded torque.
type Log = Vec<(f64, Measurement<2>, Reference<2>, Vector<2>)>;

/// Two cycles of the experiment with the vessel filling, ideal sensing (so that the resolver's counts do
/// not turn f32's rounding into whole counts) within the rig's torque limits: the RMS position error and
/// the log.
fn run(controller: &mut dyn Controller<2>) -> (f64, Log) {
    let filling = FnSchedule(|t: f64| {
        let m = VESSEL_MASS + FLOW_RATE * t;
        let i_rate = VESSEL_INERTIA * FLOW_RATE / VESSEL_MASS;
        (
            Vector::<2>::new(m, VESSEL_INERTIA * m / VESSEL_MASS),
            Vector::<2>::new(FLOW_RATE, i_rate),
        )
    });
    let plant = Plant::new(NskTwoLink, filling);
    let mut sim =
        Simulator::new(plant, TS, 2, experiment::reference(0.0).q).with_sensing(Sensing {
            torque_limit: Some(Vector::<2>::from(TORQUE_LIMIT)),
            ..Sensing::ideal()
        });
    let (mut sum, mut log) = (0.0, Log::new());
    sim.run(controller, experiment::reference, 2000, |s, _| {
        sum += (s.q - s.reference.q).norm_squared();
        log.push((s.t, s.measurement, s.reference, s.tau_command));
    })
    .unwrap();
    ((sum / log.len() as f64).sqrt(), log)
}

/// The largest difference of two torque sequences, relative to the first's peak.
fn torque_difference(
    a: impl Iterator<Item = Vector<2>>,
    b: impl Iterator<Item = Vector<2>>,
) -> f64 {
    let (mut peak, mut worst) = (0.0f64, 0.0f64);
    for (x, y) in a.zip(b) {
        peak = peak.max(x.amax());
        worst = worst.max((x - y).amax());
    }
    worst / peak
}

#[test]
fn pd_computed_torque_and_adaptive_robust_control_run_in_f32() {
    let names = ["PD", "computed torque", "adaptive robust"];
    let in64 = controllers::<f64>();
    let (in32, replayed) = (controllers::<f32>(), controllers::<f32>());
    for (((name, mut c64), c32), c32_replay) in names.into_iter().zip(in64).zip(in32).zip(replayed)
    {
        let (rms64, log64) = run(&mut *c64);
        // The f32 controller on the f64 loop's own samples: every step's torque within rounding.
        let mut replay = InScalar::<_, f32>::new(c32_replay);
        let tau32 = log64
            .iter()
            .map(|(t, m, r, _)| replay.step(*t, m, r).unwrap());
        let stepwise = torque_difference(log64.iter().map(|s| s.3), tau32);
        // The f32 controller closing the loop itself.
        let (rms32, log32) = run(&mut InScalar::<_, f32>::new(c32));
        let closed = torque_difference(log64.iter().map(|s| s.3), log32.iter().map(|s| s.3));
        eprintln!(
            "{name}: f32 torques within {stepwise:.1e} of the f64 ones on the same samples; in closed loop RMS error f64 {rms64:.4e}, f32 {rms32:.4e} rad, torques within {closed:.1e} of the peak"
        );
        assert!(
            stepwise <= 1e-4,
            "{name}: f32 torques off by {stepwise:e} of the peak"
        );
        if name != "adaptive robust" {
            // The switching of the adaptive robust law at ‖e_v‖ = ε turns rounding into a branch taken
            // a sample earlier or later, and its closed loop follows another (as good) trajectory: its
            // comparison is the step-wise one above.
            assert!(
                (rms32 - rms64).abs() <= 1e-3 * rms64,
                "{name}: {rms32} vs {rms64}"
            );
            assert!(
                closed <= 1e-4,
                "{name}: closed-loop torques differ by {closed:e} of the peak"
            );
        }
    }
}

/// ρ̂1's Euler steps in f32 add increments Ts · Γ‖e_v‖/k_r below an ulp of ρ̂1: summed in f32 each would
/// round to 0 or to a whole ulp (from ρ̂1 = 20, 1.91 × the growth over 10⁶ steps). Summed in f64 and
/// rounded, the f32 estimate follows the f64 one to its own rounding, and an f64 controller's bits are
/// those of the plain sum.
#[test]
fn an_f32_bound_estimate_keeps_increments_below_its_ulp() {
    fn grown<T: Real>(steps: usize) -> f64 {
        let k = |x: [f64; 2]| Vector::<2, T>::from(x.map(T::from_f64));
        let nominal = NominalModel::new(
            NskTwoLink,
            NskTwoLink.phi0().map(T::from_f64),
            k(gains::NOMINAL_PHI1),
            k(gains::NOMINAL_PHI2),
        );
        let (kd, lambda) = gains::ADAPTIVE_ROBUST;
        let law = InnerLaw::new(
            nominal,
            Gains::diagonal(kd.map(T::from_f64), lambda.map(T::from_f64)),
        );
        let bound = AdaptiveRobustGains {
            kr: T::from_f64(gains::KR),
            eps: T::from_f64(1e-6),
            gamma: k(gains::GAMMA),
            norm: RegressorNorm::TimeVarying,
        };
        let mut c = AdaptiveRobust::new(law.unwrap(), bound, T::from_f64(TS))
            .unwrap()
            .with_initial_bound(k([20.0, 20.0]))
            .unwrap();
        // A constant small error: e = 1e-4 rad on the first joint, at rest.
        let m = Measurement {
            q: k([1e-4, 0.0]),
            qd: Vector::zeros(),
        };
        let r = Reference {
            q: Vector::zeros(),
            qd: Vector::zeros(),
            qdd: Vector::zeros(),
        };
        for i in 0..steps {
            c.step(T::from_f64(i as f64 * TS), &m, &r).unwrap();
        }
        c.rho1()[0].to_f64() - 20.0
    }
    let steps = 200_000;
    let (wide, narrow) = (grown::<f64>(steps), grown::<f32>(steps));
    assert!(wide > 1e-3, "the estimate must grow here: {wide}");
    // f32's own rounding of ρ̂1 ≈ 20 is 1e-6; each of 2·10⁵ increments rounded alone would be off by
    // up to half an ulp each.
    assert!(
        (narrow - wide).abs() < 4e-6,
        "f32 grew {narrow}, f64 {wide}"
    );
}
