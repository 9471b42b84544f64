//! Task-space control (issue 13): the tool tip (frame `tcp`) of `robots/pouring_arm.urdf` tracks a circle
//! in space while the cup pours out and the tank leaks, by computed torque in task space through the
//! generated kinematics and dynamics:
//!
//! a_x = ẍ_d + K_d (ẋ_d − J q̇) + K_p (x_d − x),   q̈* = J⁺ (a_x − J̇ q̇) − (1 − J⁺ J) k_n q̇,
//! τ = M q̈* + C q̇ + F q̇ + g − Q  (the model's `joint_torques` at q̈*: the inverse dynamics at v = q̇),
//!
//! with J the position rows of the tool tip's Jacobian and J⁺ = Jᵀ (J Jᵀ)⁻¹: the arm has four joints for a
//! three-dimensional task, and the fourth direction (the null space of J) is damped. The controller either
//! knows how the payload drains (a flow sensor: the schedule the plant follows) or keeps the URDF's nominal
//! masses; the difference is what the draining costs a controller that ignores it.

use tvdyn::control::{check_measurement, ControlError, Controller, Measurement, Reference, Torque};
use tvdyn::sim::{FnSchedule, Plant, Schedule, SimError, Simulator};
use tvdyn::{Kinematics, Matrix, Model, Vector};
use tvdyn_robots::PouringArm;

/// The tool tip's frame.
pub const TCP: usize = PouringArm::frame("tcp");
/// Joints.
const N: usize = PouringArm::N;
/// Time-varying parameters.
const P1: usize = PouringArm::P1;

/// Sample period, s, and duration of a run.
pub const TS: f64 = 0.001;
/// Duration of a run, s.
pub const DURATION: f64 = 8.0;
/// The start: waist, shoulder, slide (m), wrist.
pub const Q0: [f64; N] = [0.3, 0.6, 0.1, -0.7];

/// The payload: the tank leaks at 0.04 kg/s, the cup pours at 0.05 kg/s, each inertia in proportion to its
/// mass, from the URDF's nominal values (the full state).
pub fn draining() -> impl Schedule<P1> + Copy {
    FnSchedule(|t: f64| {
        let nominal = Vector::<P1>::from(PouringArm::PHI1_NOMINAL);
        // φ1 = [tank.m, cup.m, cup's six inertia entries].
        let (tank, cup) = (nominal[0], nominal[1]);
        let (rate_tank, rate_cup) = (-0.04, -0.05);
        let fraction = (cup + rate_cup * t) / cup;
        let mut phi1 = nominal * fraction;
        phi1[0] = tank + rate_tank * t;
        let mut phi2 = nominal * (rate_cup / cup);
        phi2[0] = rate_tank;
        (phi1, phi2)
    })
}

/// The URDF's nominal payload, constant.
pub fn nominal() -> impl Schedule<P1> + Copy {
    FnSchedule(|_| (Vector::from(PouringArm::PHI1_NOMINAL), Vector::zeros()))
}

/// A horizontal circle through the tool tip's start: radius 5 cm, one turn in 4 s, reached smoothly
/// (θ(t) = ω (t − T (1 − e^{−t/T})), so that the tip starts at rest).
#[derive(Clone, Copy, Debug)]
pub struct Circle {
    center: Vector<3>,
    radius: f64,
    omega: f64,
    ramp: f64,
}

impl Circle {
    /// The circle starting at `start` (its point at θ = 0).
    pub fn through(start: Vector<3>) -> Self {
        let radius = 0.05;
        Circle {
            center: start - Vector::<3>::new(radius, 0.0, 0.0),
            radius,
            omega: std::f64::consts::TAU / 4.0,
            ramp: 0.5,
        }
    }

    /// x_d, ẋ_d, ẍ_d at time t.
    pub fn at(&self, t: f64) -> (Vector<3>, Vector<3>, Vector<3>) {
        let e = (-t / self.ramp).exp();
        let theta = self.omega * (t - self.ramp * (1.0 - e));
        let theta_d = self.omega * (1.0 - e);
        let theta_dd = self.omega * e / self.ramp;
        let (s, c) = theta.sin_cos();
        let r = self.radius;
        let x = self.center + Vector::<3>::new(r * c, r * s, 0.0);
        let v = Vector::<3>::new(-r * s, r * c, 0.0) * theta_d;
        let a = Vector::<3>::new(-r * s, r * c, 0.0) * theta_dd
            - Vector::<3>::new(r * c, r * s, 0.0) * (theta_d * theta_d);
        (x, v, a)
    }
}

/// Computed torque in task space on a model of the arm whose payload follows `belief`.
#[derive(Clone, Copy, Debug)]
pub struct TaskSpaceComputedTorque<S> {
    path: Circle,
    belief: S,
    kp: f64,
    kd: f64,
    null_damping: f64,
}

impl<S: Schedule<P1>> TaskSpaceComputedTorque<S> {
    /// Critically damped at 8 Hz: K_p = ω², K_d = 2ω, ω = 2π·8; the null space damped at 5 s⁻¹.
    pub fn new(path: Circle, belief: S) -> Self {
        let w = std::f64::consts::TAU * 8.0;
        TaskSpaceComputedTorque {
            path,
            belief,
            kp: w * w,
            kd: 2.0 * w,
            null_damping: 5.0,
        }
    }
}

impl<S: Schedule<P1>> Controller<N> for TaskSpaceComputedTorque<S> {
    fn step(&mut self, t: f64, m: &Measurement<N>, _r: &Reference<N>) -> Torque<N> {
        check_measurement(t, m)?;
        let arm = PouringArm;
        let (phi1, phi2) = self.belief.at(t);
        let x = arm.frame_pose::<TCP>(&m.q).position;
        let j: Matrix<3, N> = arm
            .frame_jacobian::<TCP>(&m.q)
            .fixed_rows::<3>(0)
            .into_owned();
        let jdqd: Vector<3> = arm
            .frame_bias::<TCP>(&m.q, &m.qd)
            .fixed_rows::<3>(0)
            .into_owned();
        let (xd, vd, ad) = self.path.at(t);
        let a = ad + (vd - j * m.qd) * self.kd + (xd - x) * self.kp;
        // J Jᵀ is singular only where the tip cannot move in some direction: the law has no torque there.
        let inverse = (j * j.transpose())
            .try_inverse()
            .ok_or(ControlError::NonFiniteTorque)?;
        let pinv = j.transpose() * inverse;
        let null = Matrix::<N, N>::identity() - pinv * j;
        let qdd = pinv * (a - jdqd) - null * m.qd * self.null_damping;
        let tau = arm.joint_torques(&m.q, &m.qd, &qdd, &phi1, &phi2);
        if tau.iter().all(|x| x.is_finite()) {
            Ok(tau)
        } else {
            Err(ControlError::NonFiniteTorque)
        }
    }

    fn reset(&mut self) {}
}

/// One sample of a run: time, the tip's position and its target.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    /// Time, s.
    pub t: f64,
    /// The tool tip.
    pub x: Vector<3>,
    /// Where it should be.
    pub x_d: Vector<3>,
    /// The cup's mass.
    pub cup: f64,
}

impl Row {
    /// ‖x_d − x‖, m.
    pub fn error(&self) -> f64 {
        (self.x_d - self.x).norm()
    }
}

/// The tool tip's circle tracked for [`DURATION`] while the payload drains; the controller knows the
/// draining (`knows_the_pour`) or keeps the nominal payload.
pub fn run(knows_the_pour: bool) -> Result<Vec<Row>, SimError> {
    let q0 = Vector::from(Q0);
    let path = Circle::through(PouringArm.frame_pose::<TCP>(&q0).position);
    let plant = Plant::new(PouringArm, draining());
    let mut sim = Simulator::new(plant, TS, 2, q0);
    let steps = (DURATION / TS).round() as usize;
    let mut rows = Vec::with_capacity(steps);
    let hold = |_: f64| Reference {
        q: q0,
        qd: Vector::zeros(),
        qdd: Vector::zeros(),
    };
    let mut log = |s: &tvdyn::sim::Sample<N, P1>| {
        rows.push(Row {
            t: s.t,
            x: PouringArm.frame_pose::<TCP>(&s.q).position,
            x_d: path.at(s.t).0,
            cup: s.phi1[1],
        });
    };
    if knows_the_pour {
        let mut c = TaskSpaceComputedTorque::new(path, draining());
        sim.run(&mut c, hold, steps, |s, _| log(s))?;
    } else {
        let mut c = TaskSpaceComputedTorque::new(path, nominal());
        sim.run(&mut c, hold, steps, |s, _| log(s))?;
    }
    Ok(rows)
}

/// RMS and largest tracking error after `from` seconds, m.
pub fn errors(rows: &[Row], from: f64) -> (f64, f64) {
    let after: Vec<f64> = rows
        .iter()
        .filter(|r| r.t >= from)
        .map(Row::error)
        .collect();
    let rms = (after.iter().map(|e| e * e).sum::<f64>() / after.len() as f64).sqrt();
    (rms, after.iter().fold(0.0, |m: f64, e| m.max(*e)))
}
