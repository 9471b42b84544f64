//! The rule a sampled loop's damping must keep, on a coupled arm (the UR5 with a 2 kg payload): the outside
//! review of a leaking UR5 followed the README's old per-joint rule (K_D,jj Ts / M_jj about 1) and its
//! computed torque diverged within 10 ms. `tvdyn::control::sampled_damping` is λ_max(Ts M⁻¹ K); these
//! tests run the loops on either side of the limit it states, for K_D alone and for K_D plus the scalar
//! gain a robust compensator adds inside its boundary layer.

use tvdyn::control::{
    sampled_damping, BoundingFunction, Compensator, ComputedTorque, Controller, Gains, InnerLaw,
    NominalModel, Reference, Robust,
};
use tvdyn::sim::{Constant, Plant, Sensing, SimError, Simulator};
use tvdyn::{Matrix, Model, Vector};

#[derive(Clone, Copy, Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/ur5_payload.urdf")]
struct Ur5Payload;

const TS: f64 = 1e-3;

fn q0() -> Vector<6> {
    Vector::<6>::new(0.3, -1.2, 1.4, -0.8, 1.1, 0.2)
}

/// q_d(t) = q0 + a sin(t + i) − a sin(i): the review's trajectory (a = 0.3 rad), through q0 at t = 0.
fn reference(a: f64) -> impl Fn(f64) -> Reference<6> {
    move |t| {
        let q = q0() + Vector::<6>::from_fn(|i, _| a * ((t + i as f64).sin() - (i as f64).sin()));
        let qd = Vector::<6>::from_fn(|i, _| a * (t + i as f64).cos());
        let qdd = Vector::<6>::from_fn(|i, _| -a * (t + i as f64).sin());
        Reference { q, qd, qdd }
    }
}

/// Near q0 (a = 0.01 rad), where the eigenvalues are taken: M changes along a larger motion, and with it
/// the limit.
const NEAR: f64 = 0.01;

fn nominal() -> NominalModel<Ur5Payload, 51, 7> {
    let phi1 = Vector::from(Ur5Payload::PHI1_NOMINAL);
    NominalModel::new(Ur5Payload, Ur5Payload.phi0(), phi1, Vector::zeros())
}

fn mass_matrix() -> Matrix<6, 6> {
    Ur5Payload.mass_matrix(&q0(), &Vector::from(Ur5Payload::PHI1_NOMINAL))
}

/// K_D = diag(r M_jj(q0) / Ts): the per-joint rule, with r chosen so that λ_max(Ts M⁻¹ K_D) = `lambda`.
fn per_joint_damping(lambda: f64) -> (Matrix<6, 6>, f64) {
    let unit = Matrix::<6, 6>::from_diagonal(&(mass_matrix().diagonal() / TS));
    let r = lambda / sampled_damping(&mass_matrix(), &unit, TS).unwrap();
    (unit * r, r)
}

/// 2 s of `controller` on the true model tracking [`reference`]`(a)` from 1 mrad off it on every joint:
/// the largest position and velocity errors over the last second, or the simulator's error.
fn run_along<C: Controller<6>>(
    mut controller: C,
    sensing: Sensing<6>,
    a: f64,
) -> Result<(f64, f64), SimError> {
    let plant = Plant::new(Ur5Payload, Constant(Vector::from(Ur5Payload::PHI1_NOMINAL)));
    let q_start = q0() + Vector::repeat(1e-3);
    let mut sim = Simulator::new(plant, TS, 2, q_start).with_sensing(sensing);
    let mut late = (0.0f64, 0.0f64);
    sim.run(&mut controller, reference(a), 2000, |s, _| {
        if s.t >= 1.0 {
            late.0 = late.0.max((s.q - s.reference.q).amax());
            late.1 = late.1.max((s.qd - s.reference.qd).amax());
        }
    })?;
    Ok(late)
}

/// [`run_along`] near q0.
fn run<C: Controller<6>>(controller: C, sensing: Sensing<6>) -> Result<(f64, f64), SimError> {
    run_along(controller, sensing, NEAR)
}

/// Tracked: the start's error gone, to what sampling leaves.
fn tracked(late: (f64, f64)) -> bool {
    late.0 < 1e-4 && late.1 < 1e-3
}

fn computed_torque(kd: Matrix<6, 6>) -> ComputedTorque<Ur5Payload, 6, 51, 7> {
    let gains = Gains {
        kd,
        lambda: Matrix::identity() * 5.0,
    };
    ComputedTorque::new(InnerLaw::new(nominal(), gains).unwrap())
}

#[test]
fn a_damping_proportional_to_m_puts_every_eigenvalue_at_its_ratio() {
    let m = mass_matrix();
    for r in [0.1, 1.0, 1.7] {
        let lambda = sampled_damping(&m, &(m * (r / TS)), TS).unwrap();
        assert!((lambda - r).abs() < 1e-12 * r, "{lambda} against {r}");
    }
    // the per-joint rule at 1 on every joint, which the README used to give: 4.4 on this arm
    let unit = Matrix::<6, 6>::from_diagonal(&(m.diagonal() / TS));
    let lambda = sampled_damping(&m, &unit, TS).unwrap();
    assert!(lambda > 4.0, "{lambda}");
    // what it refuses to measure
    assert_eq!(sampled_damping(&(m * -1.0), &unit, TS), None);
    assert_eq!(sampled_damping(&m, &(unit * f64::NAN), TS), None);
}

#[test]
fn computed_torque_diverges_where_the_sampled_damping_passes_two() {
    // within the limit: tracked, the start's 0.01 rad error gone
    let (kd, r) = per_joint_damping(1.5);
    let late = run(computed_torque(kd), Sensing::ideal()).unwrap();
    assert!(tracked(late), "{late:?}");
    // past it: the per-joint ratio still far below the 2 that the per-joint rule allows
    let (kd, r_past) = per_joint_damping(2.5);
    assert!(r_past < 1.0 && r < r_past, "{r}, {r_past}");
    let err = run(computed_torque(kd), Sensing::ideal()).unwrap_err();
    assert!(matches!(err, SimError::Diverged { .. }), "{err}");
    // K_D = r M(q0) / Ts, every eigenvalue at r: the same on either side of 2
    let m = mass_matrix();
    assert!(tracked(
        run(computed_torque(m * (1.5 / TS)), Sensing::ideal()).unwrap()
    ));
    assert!(run(computed_torque(m * (2.5 / TS)), Sensing::ideal()).is_err());
    // along the review's 0.3 rad motion the poses away from q0 take the limit below 1.5 at q0
    let along = |r: f64| run_along(computed_torque(m * (r / TS)), Sensing::ideal(), 0.3);
    assert!(tracked(along(1.0).unwrap()));
    let (position, _) = along(1.5).unwrap();
    assert!(position > 1e-2, "{position}");
}

#[test]
fn a_backward_difference_velocity_keeps_the_limit() {
    // q̇ from (q_k − q_{k−1}) / Ts, as the thesis' rig measures it: the loop still holds to 2
    let sensing = Sensing {
        backward_difference: true,
        ..Sensing::ideal()
    };
    let m = mass_matrix();
    let late = run(computed_torque(m * (1.9 / TS)), sensing).unwrap();
    assert!(tracked(late), "{late:?}");
    let err = run(computed_torque(m * (2.2 / TS)), sensing).unwrap_err();
    assert!(matches!(err, SimError::Diverged { .. }), "{err}");
}

#[test]
fn a_compensators_in_layer_gain_adds_to_the_damping() {
    // the saturation compensator (3.20) with a constant bound ρ: inside its layer τ1 = −(ρ/ε) e_v, a
    // scalar gain on every joint, which the wrist's small M_66 feels most
    let m = mass_matrix();
    let kd = m * (0.5 / TS);
    let robust = |in_layer: f64| {
        let gains = Gains {
            kd,
            lambda: Matrix::identity() * 5.0,
        };
        let law = InnerLaw::new(nominal(), gains).unwrap();
        let eps = 1.0;
        let bound = BoundingFunction::Polynomial {
            c0: in_layer * eps,
            c1: 0.0,
            c2: 0.0,
        };
        Robust::new(law, Compensator::Saturation { eps }, bound).unwrap()
    };
    // the gain that takes λ_max(Ts M⁻¹ (K_D + k I)) to 1.5 and to 2.5
    let total = |k: f64| sampled_damping(&m, &(kd + Matrix::identity() * k), TS).unwrap();
    let solve = |target: f64| {
        let (mut lo, mut hi) = (0.0, 1e6);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if total(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    };
    let (within, past) = (solve(1.5), solve(2.5));
    // within: the errors stay inside the layer (‖e_v‖ ≤ ε = 1), where the gain is ρ/ε
    assert!(tracked(run(robust(within), Sensing::ideal()).unwrap()));
    // past: e_v grows until it leaves the layer, where the compensator's gain ρ/‖e_v‖ falls back to the
    // limit: not a divergence but a chatter at the layer's edge, q̇ alternating each sample by about ε
    let (position, velocity) = run(robust(past), Sensing::ideal()).unwrap();
    assert!(velocity > 0.5, "{velocity}");
    assert!(position < 1e-3, "{position}");
    // K_D alone is at 0.5: the compensator's gain, not K_D, crossed the limit; the wrist sets it
    assert!((sampled_damping(&m, &kd, TS).unwrap() - 0.5).abs() < 1e-12);
    assert!(
        past < 2.0 * m[(5, 5)] / TS,
        "{past} against M_66 / Ts = {}",
        m[(5, 5)] / TS
    );
}
