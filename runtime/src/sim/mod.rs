//! Closed-loop simulation of a time-varying plant.
//!
//! The plant is a [`Model`] whose true φ1(t), φ2(t) follow a [`Schedule`] (φ0 is the model's own). Its
//! forward dynamics `q̈ = M⁻¹(τ − τ_f + Q − C q̇ − F q̇ − g)` (2.44, with the flux force Q of a jet) are the
//! model's [`Model::forward_dynamics`] (in closed form for a generated model) and are integrated with
//! classical RK4 on `substeps` sub-steps of each sample period Ts. The controller runs at Ts with a
//! zero-order hold. Sensing and actuation like the NSK rig (section 4.1) are optional ([`Sensing`]), and so is
//! Coulomb bearing friction τ_f (Table 4.1) as an unmodelled disturbance.
//!
//! Nothing allocates in a step: samples are handed to a callback.
//!
//! Faults are reported, never hidden ([`SimError`]): a non-finite state (an initial condition, or one the
//! integration produced), a non-finite φ1/φ2 from the schedule, a φ1 with a negative mass or moment of
//! inertia (a payload drained past empty) or an inertia tensor no body has, an M(q, φ1) that is not
//! positive definite, a joint speed beyond [`Simulator::max_speed`] (1000 rad/s unless set), a controller
//! error (including a non-finite torque from a user controller), unusable sensing limits, an unusable
//! sample period or sub-step count and unusable friction each stop the run with their own variant (and the
//! time).
//!
//! ```
//! # #[derive(Clone, Copy, Debug, Default, tvdyn::Model)]
//! # #[tvdyn(urdf = "../robots/nsk_two_link.urdf")]
//! # struct Arm;
//! use tvdyn::control::{ComputedTorque, Gains, InnerLaw, NominalModel, Reference};
//! use tvdyn::sim::{rate_mismatch, FnSchedule, Plant, SimError, Simulator};
//! use tvdyn::Vector;
//! // the vessel drains at 0.2 kg/s from 3 kg (its izz with it): φ1(t) and its rate φ2(t) = φ̇1(t)
//! let leak = FnSchedule(|t: f64| {
//!     let m = 3.0 - 0.2 * t;
//!     (Vector::<2>::new(m, 0.004 * m / 3.0), Vector::<2>::new(-0.2, -0.2 * 0.004 / 3.0))
//! });
//! // the simulator trusts φ2 = φ̇1; this checks it (here exact, to the central difference's rounding)
//! let worst = rate_mismatch(&leak, 0.0, 10.0, 101).unwrap();
//! assert!((worst.rate - worst.derivative).abs() < 1e-6);
//! let law = InnerLaw::new(NominalModel::from_model(Arm), Gains::diagonal([22.0, 14.0], [150.0, 40.0]))?;
//! let mut controller = ComputedTorque::new(law);
//! // sampled every 2 ms, RK4 on 2 sub-steps, from rest at q = 0
//! let mut sim = Simulator::new(Plant::new(Arm, leak), 0.002, 2, Vector::zeros());
//! let goal = Vector::<2>::new(0.5, -0.3);
//! let hold = |_t: f64| Reference { q: goal, qd: Vector::zeros(), qdd: Vector::zeros() };
//! sim.run(&mut controller, hold, 5000, |_, _| {})?; // 10 s: the vessel holds 1 kg
//! assert!((sim.state().0 - goal).norm() < 0.01);
//! // 6 s more would drain it past empty at 15 s: the simulator stops and says when
//! match sim.run(&mut controller, hold, 3000, |_, _| {}) {
//!     Err(SimError::UnphysicalSchedule { t, parameter: "vessel.m", .. }) => {
//!         assert!((t - 15.0).abs() < 0.003, "stopped at {t} s")
//!     }
//!     other => panic!("expected the drained vessel to stop the run, got {other:?}"),
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::control::{ControlError, Controller, Measurement, Reference};
use crate::model::{phi1_unphysical_inertia, unphysical_parameter};
use crate::{Model, Vector};
use core::fmt;
use nalgebra::Cholesky;

/// The true time-varying parameters of the plant.
pub trait Schedule<const P1: usize> {
    /// True φ1(t) and φ2(t) = φ̇1(t) (not checked by the simulator: [`rate_mismatch`] checks it).
    fn at(&self, t: f64) -> (Vector<P1>, Vector<P1>);
}

/// A [`Schedule`] from any closure `t ↦ (φ1, φ2)`.
#[derive(Clone, Copy, Debug)]
pub struct FnSchedule<F>(pub F);

impl<F: Fn(f64) -> (Vector<P1>, Vector<P1>), const P1: usize> Schedule<P1> for FnSchedule<F> {
    fn at(&self, t: f64) -> (Vector<P1>, Vector<P1>) {
        (self.0)(t)
    }
}

/// Constant parameters: φ1 fixed, φ2 = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constant<const P1: usize>(pub Vector<P1>);

impl<const P1: usize> Schedule<P1> for Constant<P1> {
    fn at(&self, _t: f64) -> (Vector<P1>, Vector<P1>) {
        (self.0, Vector::zeros())
    }
}

/// Where a schedule's rate φ2 parts most from the derivative of its φ1 ([`rate_mismatch`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateMismatch {
    /// The time.
    pub t: f64,
    /// The parameter's index in φ1 (`Model::PHI1_NAMES[index]`).
    pub index: usize,
    /// φ2 there, as the schedule gives it.
    pub rate: f64,
    /// dφ1/dt there, by a central difference of φ1.
    pub derivative: f64,
}

/// The sample of `samples` times spread evenly over [t0, t1] where φ2 differs most from dφ1/dt (by a
/// central difference over 10⁻⁶ of the interval), or `None` without samples or parameters, or where φ1
/// or φ2 is not finite. A schedule is trusted to give φ2 = φ̇1 ([`Schedule::at`]), and the simulator
/// cannot tell a rate of the wrong sign from a right one: this is the check to run on one (a kink, where
/// a valve closes, shows as half its jump).
pub fn rate_mismatch<S: Schedule<P1>, const P1: usize>(
    schedule: &S,
    t0: f64,
    t1: f64,
    samples: usize,
) -> Option<RateMismatch> {
    let h = 1e-6 * (t1 - t0).abs().max(1e-3);
    let mut worst: Option<RateMismatch> = None;
    for k in 0..samples {
        let t = t0 + (t1 - t0) * k as f64 / (samples - 1).max(1) as f64;
        let (_, rate) = schedule.at(t);
        let derivative = (schedule.at(t + h).0 - schedule.at(t - h).0) / (2.0 * h);
        for i in 0..P1 {
            let gap = (rate[i] - derivative[i]).abs();
            if !gap.is_finite() {
                return None;
            }
            let larger = match worst {
                Some(w) => gap > (w.rate - w.derivative).abs(),
                None => true,
            };
            if larger {
                worst = Some(RateMismatch {
                    t,
                    index: i,
                    rate: rate[i],
                    derivative: derivative[i],
                });
            }
        }
    }
    worst
}

/// Why a simulation stopped. Non-exhaustive: a check added later is a new variant, not a broken match.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SimError {
    /// The controller returned an error at time t.
    Control {
        /// Time of the sample.
        t: f64,
        /// The controller's error.
        error: ControlError,
    },
    /// M(q, φ1) was not positive definite (forward dynamics `None`) at time t: a joint that moves no mass,
    /// whose row and column of M are zero, or a φ1 that no body has in a way neither
    /// [`SimError::UnphysicalSchedule`] nor [`SimError::UnphysicalInertia`] reads (a point mass whose mass
    /// varies, the last body of the chain, drained to zero). A link whose mass varies and whose inertia is
    /// constant keeps that inertia at a mass of zero, where M stays positive definite and the run goes on:
    /// annotate its inertia too for a body that empties (README, "Annotating a URDF").
    NotPositiveDefinite {
        /// Time.
        t: f64,
    },
    /// The state or the acceleration became non-finite at time t.
    NonFinite {
        /// Time.
        t: f64,
    },
    /// |q̇| exceeded the simulator's speed limit at time t: the closed loop diverges.
    Diverged {
        /// Time.
        t: f64,
    },
    /// The schedule gave a non-finite φ1 or φ2 at time t.
    NonFiniteSchedule {
        /// Time.
        t: f64,
    },
    /// The schedule gave a φ1 that no body has at time t: a negative mass or moment of inertia
    /// ([`crate::model::unphysical_parameter`]), as a mass that drains past empty gives.
    UnphysicalSchedule {
        /// Time.
        t: f64,
        /// The parameter's name (`Model::PHI1_NAMES`).
        parameter: &'static str,
        /// Its value.
        value: f64,
    },
    /// The schedule gave a link a time-varying inertia tensor that no body has at time t
    /// ([`crate::model::unphysical_inertia`]): principal moments past the triangle inequality, or an
    /// inertia on a zero mass.
    UnphysicalInertia {
        /// Time.
        t: f64,
        /// The link.
        link: &'static str,
        /// Its mass, where the schedule gives it too.
        mass: Option<f64>,
        /// Its tensor about the centre of mass, `[ixx, ixy, ixz, iyy, iyz, izz]`.
        inertia: [f64; 6],
    },
    /// A torque limit or a DAC scale of the [`Sensing`] is NaN, a DAC scale is not positive, or the
    /// resolver's counts are not finite and positive.
    InvalidSensing,
    /// The sample period is not finite and positive or the RK4 sub-steps are zero
    /// ([`Simulator::ts`] and [`Simulator::substeps`] are public fields).
    InvalidTiming {
        /// The sample period, s.
        ts: f64,
        /// The sub-steps per sample.
        substeps: usize,
    },
    /// A Coulomb friction magnitude is negative or not finite, or friction is set with a velocity scale
    /// that is not finite and positive ([`Plant::with_coulomb`]: `tanh(q̇ / 0)` is NaN at rest).
    InvalidFriction,
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Control { t, error } => write!(f, "controller failed at t = {t} s: {error}"),
            SimError::NotPositiveDefinite { t } => {
                write!(
                    f,
                    "mass matrix not positive definite at t = {t} s: an unphysical φ1 (an inertia \
                     that is not positive semi-definite), or a joint that moves no mass (a last link without <inertial>; the \
                     generated model's header names it)"
                )
            }
            SimError::NonFinite { t } => write!(f, "non-finite plant state at t = {t} s"),
            SimError::Diverged { t } => {
                write!(f, "joint speed beyond the divergence limit at t = {t} s")
            }
            SimError::NonFiniteSchedule { t } => {
                write!(f, "the schedule gave a non-finite φ1 or φ2 at t = {t} s")
            }
            SimError::UnphysicalSchedule { t, parameter, value } => write!(
                f,
                "the schedule gave {parameter} = {value} at t = {t} s: expected a mass or moment of \
                 inertia >= 0 (does it drain past empty?)"
            ),
            SimError::UnphysicalInertia {
                t,
                link,
                mass,
                inertia,
            } => {
                let given = crate::model::UnphysicalInertia {
                    link,
                    mass: *mass,
                    inertia: *inertia,
                };
                write!(
                    f,
                    "the schedule gave {given} at t = {t} s: expected an inertia a body can have \
                     (principal moments each at most the sum of the other two, none on a zero mass)"
                )
            }
            SimError::InvalidSensing => write!(
                f,
                "invalid sensing: a torque limit or dac scale is nan, a dac scale is not positive, or \
                 the resolver counts are not finite and positive"
            ),
            SimError::InvalidTiming { ts, substeps } => write!(
                f,
                "invalid timing: expected a finite sample period > 0 and at least 1 sub-step, got ts = \
                 {ts} s and {substeps} sub-steps"
            ),
            SimError::InvalidFriction => write!(
                f,
                "invalid friction: expected finite magnitudes ≥ 0 and, with any friction, a finite \
                 velocity scale > 0"
            ),
        }
    }
}

impl std::error::Error for SimError {}

/// The plant: a model, the schedule of its true φ1, φ2, and optional Coulomb friction.
#[derive(Clone, Copy, Debug)]
pub struct Plant<M, S, const N: usize> {
    /// The dynamics (with its own φ0).
    pub model: M,
    /// True φ1(t), φ2(t).
    pub schedule: S,
    /// Coulomb friction levels f_c per joint (0 for none): τ_f = f_c tanh(q̇ / v_f).
    pub coulomb: Vector<N>,
    /// Velocity scale v_f of the smoothed Coulomb friction, rad/s.
    pub coulomb_velocity: f64,
}

impl<M, S, const N: usize> Plant<M, S, N> {
    /// A frictionless plant.
    pub fn new(model: M, schedule: S) -> Self {
        Self {
            model,
            schedule,
            coulomb: Vector::zeros(),
            coulomb_velocity: 0.01,
        }
    }

    /// Adds Coulomb friction `f_c tanh(q̇ / v_f)` (an unmodelled disturbance for the controllers):
    /// magnitudes `f_c ≥ 0` and a velocity scale `v_f > 0`, which [`Simulator::step`] checks
    /// ([`SimError::InvalidFriction`]).
    pub fn with_coulomb(mut self, fc: Vector<N>, velocity_scale: f64) -> Self {
        self.coulomb = fc;
        self.coulomb_velocity = velocity_scale;
        self
    }

    /// Forward dynamics (2.44) with friction: `q̈ = M⁻¹(τ − τ_f + Q − C q̇ − F q̇ − g)`, by the model's
    /// [`Model::forward_dynamics`] (in closed form for a generated model).
    pub fn acceleration<const P0: usize, const P1: usize>(
        &self,
        t: f64,
        q: &Vector<N>,
        qd: &Vector<N>,
        tau: &Vector<N>,
    ) -> Result<Vector<N>, SimError>
    where
        M: Model<N, P0, P1>,
        S: Schedule<P1>,
    {
        let (phi1, phi2) = self.schedule.at(t);
        if !(finite(&phi1) && finite(&phi2)) {
            return Err(SimError::NonFiniteSchedule { t });
        }
        if let Some((parameter, value)) = unphysical_parameter(&M::PHI1_NAMES, phi1.as_slice()) {
            return Err(SimError::UnphysicalSchedule {
                t,
                parameter,
                value,
            });
        }
        if let Some(u) = phi1_unphysical_inertia::<M, N, P0, P1, _>(&phi1) {
            return Err(SimError::UnphysicalInertia {
                t,
                link: u.link,
                mass: u.mass,
                inertia: u.inertia,
            });
        }
        let driving = tau - self.friction(qd);
        if let Some(qdd) = self.model.forward_dynamics(q, qd, &driving, &phi1, &phi2) {
            return Ok(qdd);
        }
        // Which it was, for the message: a mass matrix that is not positive definite, or a NaN.
        let m = self.model.mass_matrix(q, &phi1);
        if finite(&m) && finite(&driving) && Cholesky::new(m).is_none() {
            Err(SimError::NotPositiveDefinite { t })
        } else {
            Err(SimError::NonFinite { t })
        }
    }

    /// Whether the friction is usable: every magnitude finite and ≥ 0 (a negative one would drive the
    /// motion), and where any is not zero a finite velocity scale > 0.
    pub fn friction_is_valid(&self) -> bool {
        let magnitudes = self.coulomb.iter().all(|f| f.is_finite() && *f >= 0.0);
        let none = self.coulomb.iter().all(|f| *f == 0.0);
        let v = self.coulomb_velocity;
        magnitudes && (none || (v.is_finite() && v > 0.0))
    }

    /// Coulomb friction torque `f_c tanh(q̇ / v_f)` (opposes the motion).
    pub fn friction(&self, qd: &Vector<N>) -> Vector<N> {
        let v = self.coulomb_velocity;
        self.coulomb.zip_map(
            qd,
            |fc, w| if fc == 0.0 { 0.0 } else { fc * (w / v).tanh() },
        )
    }

    /// Kinetic energy ½ q̇ᵀ M(q, φ1(t)) q̇.
    pub fn kinetic_energy<const P0: usize, const P1: usize>(
        &self,
        t: f64,
        q: &Vector<N>,
        qd: &Vector<N>,
    ) -> f64
    where
        M: Model<N, P0, P1>,
        S: Schedule<P1>,
    {
        let (phi1, _) = self.schedule.at(t);
        0.5 * (qd.transpose() * self.model.mass_matrix(q, &phi1) * qd)[0]
    }
}

/// DAC of the torque output: `u = (int)(τ · counts_per_unit)` (truncation toward zero, as C's cast), clamped
/// to ±`max_counts`; the applied torque is `u / counts_per_unit`.
///
/// Truncation keeps the thesis' servo code's rounding, and with it its top count: a command at a limit `l`
/// reaches `max_counts` only where `l · (max_counts / l)` rounds to `max_counts` itself. With
/// [`Sensing::rig`]'s scales it does at 245 N·m, and at 39.2 N·m it is 2046.9999999999998, so the elbow's
/// largest applied torque is 2046 counts, 39.18 N·m (the thesis' `t2c_1 = 8.3551` stops at 2046 too).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dac<const N: usize> {
    /// Counts per N·m, per joint (NSK: 2047/245 and 2047/39.2).
    pub counts_per_unit: Vector<N>,
    /// Largest count magnitude (NSK: 2047).
    pub max_counts: f64,
}

/// Sensing and actuation effects, each optional.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensing<const N: usize> {
    /// Resolver counts per revolution (NSK: 153,600): q is measured as ⌊q / Δ⌋ Δ with Δ = 2π / counts.
    pub resolver_counts: Option<f64>,
    /// Velocity by first-order backward difference of the measured position, `(q_k − q_{k−1}) / Ts`
    /// (zero at the first sample, the arm being held before the run); otherwise the true q̇.
    pub backward_difference: bool,
    /// Per-joint torque limits |τ_i| ≤ limit_i (NSK: 245, 39.2 N·m).
    pub torque_limit: Option<Vector<N>>,
    /// DAC quantisation.
    pub dac: Option<Dac<N>>,
}

impl<const N: usize> Sensing<N> {
    /// Perfect sensing and actuation.
    pub fn ideal() -> Self {
        Self {
            resolver_counts: None,
            backward_difference: false,
            torque_limit: None,
            dac: None,
        }
    }

    /// The rig of section 4.1 with the given torque limits: 153,600-count resolver, backward-difference
    /// velocity, torque limits and a ±2047-count DAC scaled to the limits.
    pub fn rig(torque_limit: Vector<N>) -> Self {
        Self {
            resolver_counts: Some(153_600.0),
            backward_difference: true,
            torque_limit: Some(torque_limit),
            dac: Some(Dac {
                counts_per_unit: torque_limit.map(|l| 2047.0 / l),
                max_counts: 2047.0,
            }),
        }
    }

    /// Measured position.
    pub fn measure_position(&self, q: &Vector<N>) -> Vector<N> {
        match self.resolver_counts {
            Some(counts) => {
                let step = core::f64::consts::TAU / counts;
                q.map(|x| (x / step).floor() * step)
            }
            None => *q,
        }
    }

    /// Whether the limits, DAC scales and resolver are usable: no NaN limit, positive finite DAC scales, a
    /// non-negative count range and finite positive resolver counts (0 would make the step Δ infinite and
    /// the measured q NaN). [`Simulator::step`] refuses a run with [`SimError::InvalidSensing`] otherwise.
    pub fn is_valid(&self) -> bool {
        // `Option::iter().all`: true without limits or DAC (rust-version 1.80 predates `is_none_or`)
        let limit_ok = self
            .torque_limit
            .iter()
            .all(|l| l.iter().all(|x| !x.is_nan()));
        let dac_ok = self.dac.iter().all(|d| {
            d.max_counts >= 0.0 && d.counts_per_unit.iter().all(|c| c.is_finite() && *c > 0.0)
        });
        let resolver_ok = self
            .resolver_counts
            .iter()
            .all(|c| c.is_finite() && *c > 0.0);
        limit_ok && dac_ok && resolver_ok
    }

    /// Torque applied for a commanded torque: limited, quantised by the DAC, and limited again, so that
    /// the applied torque never exceeds the configured limit (the DAC's `counts / counts_per_unit` can round
    /// one ulp beyond it).
    pub fn actuate(&self, tau: &Vector<N>) -> Vector<N> {
        let mut u = *tau;
        if let Some(limit) = self.torque_limit {
            u = u.zip_map(&limit, clamp_symmetric);
        }
        if let Some(dac) = self.dac {
            u = u.zip_map(&dac.counts_per_unit, |x, c| {
                let counts = clamp_symmetric((x * c).trunc(), dac.max_counts);
                counts / c
            });
        }
        if let Some(limit) = self.torque_limit {
            u = u.zip_map(&limit, clamp_symmetric);
        }
        u
    }
}

/// One sample of a run, handed to the log callback (state at t, before the hold interval [t, t + Ts)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<const N: usize, const P1: usize> {
    /// Sample index k.
    pub k: usize,
    /// t_k.
    pub t: f64,
    /// True q(t_k).
    pub q: Vector<N>,
    /// True q̇(t_k).
    pub qd: Vector<N>,
    /// What the controller saw.
    pub measurement: Measurement<N>,
    /// The reference at t_k.
    pub reference: Reference<N>,
    /// The controller's torque.
    pub tau_command: Vector<N>,
    /// The torque held on [t_k, t_k + Ts) after limits and DAC.
    pub tau_applied: Vector<N>,
    /// True φ1(t_k).
    pub phi1: Vector<P1>,
    /// True φ2(t_k).
    pub phi2: Vector<P1>,
}

/// Whether every entry is finite.
fn finite<const R: usize, const C: usize>(x: &crate::Matrix<R, C>) -> bool {
    x.iter().all(|v| v.is_finite())
}

/// `x` clamped to `[−|l|, |l|]` without panicking: a NaN `l` leaves `x` (such sensing is refused by
/// [`Sensing::is_valid`] before a step), an infinite one means no limit.
fn clamp_symmetric(x: f64, l: f64) -> f64 {
    let l = l.abs();
    if x > l {
        l
    } else if x < -l {
        -l
    } else {
        x
    }
}

/// Closed-loop simulator: plant, sample period, sub-steps, sensing; owns the plant state.
#[derive(Clone, Copy, Debug)]
pub struct Simulator<M, S, const N: usize> {
    /// The plant.
    pub plant: Plant<M, S, N>,
    /// Sample period Ts of the controller.
    pub ts: f64,
    /// RK4 sub-steps per sample.
    pub substeps: usize,
    /// Sensing and actuation.
    pub sensing: Sensing<N>,
    /// A joint speed beyond which the run is reported as diverged (rad/s; 1000 from [`Simulator::new`]).
    pub max_speed: f64,
    k: usize,
    t0: f64,
    q: Vector<N>,
    qd: Vector<N>,
    q_meas_prev: Option<Vector<N>>,
}

impl<M, S, const N: usize> Simulator<M, S, N> {
    /// A simulator starting at rest at q0, t = 0, ideal sensing, [`Simulator::max_speed`] 1000 rad/s: sample
    /// period `ts` > 0 with `substeps` ≥ 1 RK4 sub-steps, which [`Simulator::step`] and
    /// [`Simulator::advance`] check ([`SimError::InvalidTiming`]), as the fields are public. An adaptive
    /// controller integrates its estimates with the period it was built with, which the simulator cannot
    /// read ([`Controller`] does not expose it): give both the same `ts`.
    pub fn new(plant: Plant<M, S, N>, ts: f64, substeps: usize, q0: Vector<N>) -> Self {
        Self {
            plant,
            ts,
            substeps,
            sensing: Sensing::ideal(),
            max_speed: 1.0e3,
            k: 0,
            t0: 0.0,
            q: q0,
            qd: Vector::zeros(),
            q_meas_prev: None,
        }
    }

    /// Sets the sensing and actuation effects.
    pub fn with_sensing(mut self, sensing: Sensing<N>) -> Self {
        self.sensing = sensing;
        self
    }

    /// Sets the initial velocity.
    pub fn with_velocity(mut self, qd0: Vector<N>) -> Self {
        self.qd = qd0;
        self
    }

    /// Current time.
    pub fn time(&self) -> f64 {
        self.t0 + self.k as f64 * self.ts
    }

    /// Current true state (q, q̇).
    pub fn state(&self) -> (Vector<N>, Vector<N>) {
        (self.q, self.qd)
    }

    /// One sample: measure, call the controller, hold its (limited, quantised) torque for Ts while RK4
    /// integrates the plant. Returns the sample (state at the start of the interval).
    ///
    /// An error from the plant's integration over the interval ([`SimError::NonFinite`],
    /// [`SimError::Diverged`], [`SimError::UnphysicalSchedule`], [`SimError::NotPositiveDefinite`]) comes
    /// after the controller stepped: the simulator's state stays at the start of the interval while the
    /// controller's estimates and integrals have taken the sample. Such a run is over; another starts from
    /// a new `Simulator` and a controller that was [`Controller::reset`].
    pub fn step<C, const P0: usize, const P1: usize>(
        &mut self,
        controller: &mut C,
        reference: &Reference<N>,
    ) -> Result<Sample<N, P1>, SimError>
    where
        M: Model<N, P0, P1>,
        S: Schedule<P1>,
        C: Controller<N> + ?Sized,
    {
        self.check_timing()?;
        let t = self.time();
        if !self.sensing.is_valid() {
            return Err(SimError::InvalidSensing);
        }
        if !self.plant.friction_is_valid() {
            return Err(SimError::InvalidFriction);
        }
        // a non-finite state (e.g. a NaN initial condition) is the plant's fault, not the controller's
        if !(finite(&self.q) && finite(&self.qd)) {
            return Err(SimError::NonFinite { t });
        }
        let q_meas = self.sensing.measure_position(&self.q);
        let qd_meas = if self.sensing.backward_difference {
            match self.q_meas_prev {
                Some(prev) => (q_meas - prev) / self.ts,
                None => Vector::zeros(),
            }
        } else {
            self.qd
        };
        let measurement = Measurement {
            q: q_meas,
            qd: qd_meas,
        };
        let tau_command = controller
            .step(t, &measurement, reference)
            .map_err(|error| SimError::Control { t, error })?;
        // the built-in controllers never return a non-finite torque; any other implementation is held to it
        if !finite(&tau_command) {
            return Err(SimError::Control {
                t,
                error: ControlError::NonFiniteTorque,
            });
        }
        let tau_applied = self.sensing.actuate(&tau_command);
        let (phi1, phi2) = self.plant.schedule.at(t);
        let sample = Sample {
            k: self.k,
            t,
            q: self.q,
            qd: self.qd,
            measurement,
            reference: *reference,
            tau_command,
            tau_applied,
            phi1,
            phi2,
        };
        self.advance(&tau_applied)?;
        self.q_meas_prev = Some(q_meas);
        Ok(sample)
    }

    /// A finite sample period > 0 and at least one sub-step: zero sub-steps would leave the plant where it
    /// is while the time advances, a negative period integrate backwards.
    fn check_timing(&self) -> Result<(), SimError> {
        if self.ts.is_finite() && self.ts > 0.0 && self.substeps >= 1 {
            Ok(())
        } else {
            Err(SimError::InvalidTiming {
                ts: self.ts,
                substeps: self.substeps,
            })
        }
    }

    /// Integrates the plant over one sample period with a constant torque (RK4 on the sub-steps).
    pub fn advance<const P0: usize, const P1: usize>(
        &mut self,
        tau: &Vector<N>,
    ) -> Result<(), SimError>
    where
        M: Model<N, P0, P1>,
        S: Schedule<P1>,
    {
        self.check_timing()?;
        let h = self.ts / self.substeps as f64;
        let t_start = self.time();
        let (mut q, mut qd) = (self.q, self.qd);
        for i in 0..self.substeps {
            let t = t_start + i as f64 * h;
            let p = &self.plant;
            let a1 = p.acceleration(t, &q, &qd, tau)?;
            let (q2, v2) = (q + qd * (0.5 * h), qd + a1 * (0.5 * h));
            let a2 = p.acceleration(t + 0.5 * h, &q2, &v2, tau)?;
            let (q3, v3) = (q + v2 * (0.5 * h), qd + a2 * (0.5 * h));
            let a3 = p.acceleration(t + 0.5 * h, &q3, &v3, tau)?;
            let (q4, v4) = (q + v3 * h, qd + a3 * h);
            let a4 = p.acceleration(t + h, &q4, &v4, tau)?;
            q += (qd + v2 * 2.0 + v3 * 2.0 + v4) * (h / 6.0);
            qd += (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (h / 6.0);
            let t_end = t + h;
            if !(finite(&q) && finite(&qd)) {
                return Err(SimError::NonFinite { t: t_end });
            }
            if qd.amax() > self.max_speed {
                return Err(SimError::Diverged { t: t_end });
            }
        }
        self.q = q;
        self.qd = qd;
        self.k += 1;
        Ok(())
    }

    /// Runs `steps` samples with the reference `reference(t)`, calling `log(sample, controller)` after each
    /// controller step (e.g. to record into a preallocated buffer).
    pub fn run<C, R, L, const P0: usize, const P1: usize>(
        &mut self,
        controller: &mut C,
        reference: R,
        steps: usize,
        mut log: L,
    ) -> Result<(), SimError>
    where
        M: Model<N, P0, P1>,
        S: Schedule<P1>,
        C: Controller<N> + ?Sized,
        R: Fn(f64) -> Reference<N>,
        L: FnMut(&Sample<N, P1>, &C),
    {
        for _ in 0..steps {
            let r = reference(self.time());
            let sample = self.step(controller, &r)?;
            log(&sample, controller);
        }
        Ok(())
    }
}
