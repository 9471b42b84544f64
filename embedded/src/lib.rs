//! The no_std check of tvdyn (issue 15): this crate is `#![no_std]`, depends on `tvdyn` without its `std`
//! feature, derives the NSK arm's model from its annotated URDF and steps controllers on it, in f64 and in
//! f32 (the scalar of a Cortex-M4F's FPU). The suite (`tests/thumbv7em.rs`) builds it for `thumbv7em-none-eabihf`, a target with no
//! std at all, so that anything in the runtime or the generated code that needs std fails CI.

#![no_std]

use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustGains, ComputedTorque, ControlError, Controller, GainError,
    Gains, InnerLaw, Measurement, NominalModel, Pd, Reference, RegressorNorm,
};
use tvdyn::{Model, Real, Vector};

/// The NSK two-link arm with its water vessel, derived here as a user's firmware would.
#[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
#[tvdyn(urdf = "../robots/nsk_two_link.urdf")]
pub struct Nsk;

/// The thesis' gains (Table 4.6): K_D = diag(40, 10), Λ = diag(10, 10).
fn gains<T: Real>() -> Gains<2, T> {
    Gains::diagonal(
        [T::from_f64(40.0), T::from_f64(10.0)],
        [T::from_f64(10.0), T::from_f64(10.0)],
    )
}

/// The nominal model: the URDF's parameters, the empty vessel.
fn nominal<T: Real>() -> NominalModel<Nsk, 5, 2, T> {
    NominalModel::new(
        Nsk,
        Nsk.phi0().map(T::from_f64),
        Nsk.phi1_nominal().map(T::from_f64),
        Vector::<2, T>::zeros(),
    )
}

/// One sample of the reference q_d = (0.5, −0.5) rad at rest, measured at the origin.
fn sample<T: Real>() -> (Measurement<2, T>, Reference<2, T>) {
    let zero = Vector::<2, T>::zeros();
    (
        Measurement { q: zero, qd: zero },
        Reference {
            q: Vector::<2, T>::new(T::from_f64(0.5), T::from_f64(-0.5)),
            qd: zero,
            qdd: zero,
        },
    )
}

/// Why [`step_once`] has no torque: a gain refused, or a step refused.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// A controller refused its gains.
    Gain(GainError),
    /// A step refused its inputs or produced a non-finite torque.
    Control(ControlError),
}

/// PD, computed torque and the adaptive robust controller of Theorem 3.2 (the thesis' Case 3 gains, Ts = 1
/// ms), each built and stepped once at time `t`: their torques.
pub fn step_once<T: Real>(t: T) -> Result<[Vector<2, T>; 3], StepError> {
    let (m, r) = sample::<T>();
    let mut pd = Pd::new(gains::<T>()).map_err(StepError::Gain)?;
    let law = InnerLaw::new(nominal::<T>(), gains::<T>()).map_err(StepError::Gain)?;
    let mut ct = ComputedTorque::new(law);
    let adaptive = AdaptiveRobustGains {
        kr: T::from_f64(1.0),
        eps: T::from_f64(0.08),
        gamma: Vector::<2, T>::new(T::from_f64(0.1), T::from_f64(0.1)),
        norm: RegressorNorm::TimeVarying,
    };
    let mut arc = AdaptiveRobust::new(law, adaptive, T::from_f64(1e-3)).map_err(StepError::Gain)?;
    let step = |c: &mut dyn Controller<2, T>| c.step(t, &m, &r).map_err(StepError::Control);
    Ok([step(&mut pd)?, step(&mut ct)?, step(&mut arc)?])
}

/// The generated terms of one control step in f32: M, C, F, g, the regressor and q̈.
pub fn model_step_f32(
    q: &Vector<2, f32>,
    qd: &Vector<2, f32>,
    tau: &Vector<2, f32>,
) -> tvdyn::ControlStep<2, 5, 2, f32> {
    let phi1 = Nsk.phi1_nominal().map(|x| x as f32);
    let phi2 = Vector::<2, f32>::new(0.1, 1e-4);
    Nsk.control_step(q, qd, qd, qd, tau, &phi1, &phi2)
}
