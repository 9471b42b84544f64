//! The thesis experiment of section 4.4 and chapter 5, re-created in simulation.
//!
//! Plant: the NSK two-link arm (any [`Model<2, P0, 2>`] with φ1 = [m_p, I_p], φ2 = [ṁ_p, İ_p]) carrying the
//! vessel of section 4.1 while water is pumped in or out. Five controllers with the gains of section 4.4;
//! what the thesis leaves out is chosen as documented on each item (the README's section on the thesis
//! experiment has the set-up table and the results). Besides the runs as specified, labelled [`Variant`]s
//! each change one thing (issue 16): a row of the table [`Variant::setup`] says what.

use crate::wrappers::{DifferencedError, FrictionFeedforward};
use core::fmt;
use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustGains, ComputedTorque, Controller, GainError, Gains, InnerLaw,
    IntegralSaturation, IntegralSaturationGains, NominalModel, Pd, PolynomialAdaptive, Reference,
    RegressorNorm,
};
use tvdyn::sim::{Plant, Schedule, Sensing, SimError, Simulator};
use tvdyn::{Matrix, Model, Vector};
use tvdyn_robots::{NskTwoLinkLeak, NskTwoLinkSpout};

/// Sample period Ts = 2 ms (chapter 5).
pub const TS: f64 = 0.002;
/// Trajectory period, 2 s (chapter 5).
pub const PERIOD: f64 = 2.0;
/// Cycles per run (chapter 5: eight).
pub const CYCLES: usize = 8;
/// Samples per trajectory period (pau8.c: TRAJPT = 1000).
pub const SAMPLES_PER_CYCLE: usize = 1000;
/// RK4 sub-steps per sample.
pub const SUBSTEPS: usize = 2;

/// Vessel (caps, mount) mass m_p1, kg (Table 4.2).
pub const VESSEL_MASS: f64 = 1.814;
/// Vessel inertia I_p1, kg·m² (Table 4.2 as printed).
pub const VESSEL_INERTIA: f64 = 0.0023;
/// Water in a full vessel, kg (16-inch column, 4-inch ID).
pub const WATER_FULL: f64 = 3.289;
/// Water radius R, m.
pub const WATER_RADIUS: f64 = 0.0508;
/// Flow rate stated by the thesis, kg/s.
pub const FLOW_RATE: f64 = 0.206;
/// Motor torque limits, N·m (Table 4.1).
pub const TORQUE_LIMIT: [f64; 2] = [245.0, 39.2];
/// Bearing friction, N·m (Table 4.1).
pub const BEARING_FRICTION: [f64; 2] = [7.84, 2.94];
/// Velocity scale of the smoothed Coulomb friction f_c tanh(q̇ / v_f), rad/s.
pub const FRICTION_VELOCITY: f64 = 0.01;

/// Trajectory amplitudes A, rad (proposal of the notes; the thesis' Fig. 4.2 is lost).
pub const AMPLITUDE: [f64; 2] = [1.0, 1.5];

/// The reference (proposal): `q_d = q0 + A (1 − cos ωt)² / 4`, ω = 2π / 2 s, q0 = 0. Starts and ends each
/// cycle at rest with zero acceleration.
pub fn reference(t: f64) -> Reference<2> {
    let w = core::f64::consts::TAU / PERIOD;
    let (s, c) = (w * t).sin_cos();
    let c2 = (2.0 * w * t).cos();
    let a = Vector::<2>::from(AMPLITUDE);
    Reference {
        q: a * ((1.0 - c) * (1.0 - c) / 4.0),
        qd: a * (w * (1.0 - c) * s / 2.0),
        qdd: a * (w * w * (c - c2) / 2.0),
    }
}

/// How the vessel's water changes: pumped in or out through fixed pipes (at rest in the world, as the thesis
/// assumes), or drained through a hole in its bottom or over its rim (issue 12).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scenario {
    /// 0 → 3.289 kg, from a fixed hose (`robots/nsk_two_link.urdf`, at rest).
    PumpIn,
    /// 3.289 → 0 kg, into a fixed tank (at rest).
    PumpOut,
    /// 3.289 → 0 kg through a hole in the vessel's bottom: the water leaves moving with the vessel
    /// (`robots/nsk_two_link_leak.urdf`, comoving).
    Leak,
    /// 3.289 → 0 kg over the rim through a side spout at 1.5 m/s relative to the vessel
    /// (`robots/nsk_two_link_spout.urdf`, jet).
    Spout,
}

impl Scenario {
    /// Every scenario, in the order of the table.
    pub const ALL: [Scenario; 4] = [
        Scenario::PumpIn,
        Scenario::PumpOut,
        Scenario::Leak,
        Scenario::Spout,
    ];
    /// The thesis' two, with the water at rest as it crosses.
    pub const THESIS: [Scenario; 2] = [Scenario::PumpIn, Scenario::PumpOut];
    /// The two whose water moves as it leaves.
    pub const FLUX: [Scenario; 2] = [Scenario::Leak, Scenario::Spout];

    /// Name in the JSON table.
    pub fn name(self) -> &'static str {
        match self {
            Scenario::PumpIn => "pump_in",
            Scenario::PumpOut => "pump_out",
            Scenario::Leak => "leak",
            Scenario::Spout => "spout",
        }
    }
}

/// The payload schedule: `m_p = 1.814 + m_w`, `I_p = 0.0023 + ½ m_w R²`, `İ_p = ½ ṁ_p R²`, with m_w(t)
/// rising from 0 (pump in) or falling from 3.289 kg (pump out) at the flow rate until full or empty.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload {
    /// Direction.
    pub scenario: Scenario,
    /// Flow rate, kg/s.
    pub rate: f64,
}

impl Payload {
    /// Water mass and its rate at t.
    pub fn water(&self, t: f64) -> (f64, f64) {
        let t = t.max(0.0);
        match self.scenario {
            Scenario::PumpIn => {
                let m = self.rate * t;
                if m < WATER_FULL {
                    (m, self.rate)
                } else {
                    (WATER_FULL, 0.0)
                }
            }
            Scenario::PumpOut | Scenario::Leak | Scenario::Spout => {
                let m = WATER_FULL - self.rate * t;
                if m > 0.0 {
                    (m, -self.rate)
                } else {
                    (0.0, 0.0)
                }
            }
        }
    }
}

impl Schedule<2> for Payload {
    fn at(&self, t: f64) -> (Vector<2>, Vector<2>) {
        let (mw, mwd) = self.water(t);
        let r2 = WATER_RADIUS * WATER_RADIUS;
        (
            Vector::<2>::new(VESSEL_MASS + mw, VESSEL_INERTIA + 0.5 * mw * r2),
            Vector::<2>::new(mwd, 0.5 * mwd * r2),
        )
    }
}

/// The five cases of section 4.4.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Case {
    /// Case 1: PD (4.15).
    Pd,
    /// Case 2: "computed torque" (4.16).
    ComputedTorque,
    /// Case 3: adaptive robust (Theorem 3.2 form).
    AdaptiveRobust,
    /// Case 4: adaptive with constant flow rate (4.20)–(4.23).
    Adaptive,
    /// Case 5: integral-saturation adaptive robust (Theorem 3.4 / (4.24)).
    IntegralSaturation,
}

impl Case {
    /// All five, in the thesis' order.
    pub const ALL: [Case; 5] = [
        Case::Pd,
        Case::ComputedTorque,
        Case::AdaptiveRobust,
        Case::Adaptive,
        Case::IntegralSaturation,
    ];

    /// Name in the JSON table.
    pub fn name(self) -> &'static str {
        match self {
            Case::Pd => "pd",
            Case::ComputedTorque => "computed_torque",
            Case::AdaptiveRobust => "adaptive_robust",
            Case::Adaptive => "adaptive",
            Case::IntegralSaturation => "integral_saturation",
        }
    }

    /// Names of the logged estimates.
    pub fn estimate_names(self) -> &'static [&'static str] {
        match self {
            Case::Pd | Case::ComputedTorque => &[],
            Case::AdaptiveRobust | Case::IntegralSaturation => &["rho1_1", "rho1_2"],
            Case::Adaptive => &["k0_m", "k0_I", "k1_m", "k1_I"],
        }
    }
}

/// A labelled variant of the experiment (issue 16). Each changes one thing from the runs as specified,
/// which come first in the table; [`Variant::setup`] is the table of what.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// Section 4.4 as specified (with Case 4's parametrisation of Theorem 3.3).
    AsSpecified,
    /// Case 4 with the adaptation gains of pau8.c ([`gains::PAU8_GAMMA`]) instead of the text's.
    Pau8Gains,
    /// Every controller plus the friction feed-forward f_c tanh(q̇_d / v_f) ([`FrictionFeedforward`]).
    FrictionFeedforward,
    /// Case 4 with ė by differencing the error, as pau8.c computes it ([`DifferencedError`]).
    Pau8ErrorRate,
    /// Case 4 with the σ-modification of its adaptation ([`gains::SIGMA`]).
    SigmaModification,
    /// In the leak and spout scenarios, every controller on the thesis' model of the arm (the water at rest
    /// as it leaves), where the runs as specified give it the plant's own flux model (issue 12).
    AtRestModel,
}

/// Which model of the arm a controller is built on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerModel {
    /// The plant's own: the flux of the scenario.
    Plant,
    /// The thesis': the water at rest as it crosses, whatever the scenario.
    AtRest,
}

/// What a [`Variant`] runs and changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// The controllers it runs (each in every [`Scenario`]).
    pub cases: &'static [Case],
    /// Case 4's Γ0 (k̂0) and Γ1 (k̂1) diagonals.
    pub adaptive_gamma: ([f64; 2], [f64; 2]),
    /// σ of Case 4's σ-modification (0: the gradient law as printed).
    pub sigma: f64,
    /// Adds f_c tanh(q̇_d / v_f) with the plant's friction levels and velocity scale to every torque.
    pub friction_feedforward: bool,
    /// Feeds ė = (e_k − e_{k−1}) / Ts instead of the measured q̇ − q̇_d(t_k).
    pub differenced_error: bool,
    /// The scenarios it runs in.
    pub scenarios: &'static [Scenario],
    /// The model the controllers are built on.
    pub model: ControllerModel,
}

/// The runs as specified: every controller, section 4.4's gains, nothing added.
const AS_SPECIFIED: Setup = Setup {
    cases: &Case::ALL,
    adaptive_gamma: gains::ADAPTIVE_GAMMA,
    sigma: 0.0,
    friction_feedforward: false,
    differenced_error: false,
    scenarios: &Scenario::ALL,
    model: ControllerModel::Plant,
};

impl Variant {
    /// All of them, in the order of the table (the runs as specified first).
    pub const ALL: [Variant; 6] = [
        Variant::AsSpecified,
        Variant::Pau8Gains,
        Variant::FrictionFeedforward,
        Variant::Pau8ErrorRate,
        Variant::SigmaModification,
        Variant::AtRestModel,
    ];

    /// Name in the JSON table.
    pub fn name(self) -> &'static str {
        match self {
            Variant::AsSpecified => "as_specified",
            Variant::Pau8Gains => "pau8_gains",
            Variant::FrictionFeedforward => "friction_feedforward",
            Variant::Pau8ErrorRate => "pau8_error_rate",
            Variant::SigmaModification => "sigma_modification",
            Variant::AtRestModel => "at_rest_model",
        }
    }

    /// The table of variants: what each one runs and changes.
    pub fn setup(self) -> Setup {
        let case_4 = &[Case::Adaptive];
        // The variants of issue 16 change a controller of the thesis' experiment: its two scenarios.
        let thesis = Setup {
            scenarios: &Scenario::THESIS,
            ..AS_SPECIFIED
        };
        match self {
            Variant::AsSpecified => AS_SPECIFIED,
            Variant::Pau8Gains => Setup {
                cases: case_4,
                adaptive_gamma: gains::PAU8_GAMMA,
                ..thesis
            },
            Variant::FrictionFeedforward => Setup {
                friction_feedforward: true,
                ..thesis
            },
            Variant::Pau8ErrorRate => Setup {
                cases: case_4,
                differenced_error: true,
                ..thesis
            },
            Variant::SigmaModification => Setup {
                cases: case_4,
                sigma: gains::SIGMA,
                ..thesis
            },
            Variant::AtRestModel => Setup {
                scenarios: &Scenario::FLUX,
                model: ControllerModel::AtRest,
                ..AS_SPECIFIED
            },
        }
    }
}

fn diag(a: f64, b: f64) -> Matrix<2, 2> {
    Matrix::<2, 2>::new(a, 0.0, 0.0, b)
}

/// Why a run did not finish.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A controller refused its gains.
    Gain(GainError),
    /// The simulation stopped.
    Simulation(SimError),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Gain(e) => write!(f, "{e}"),
            Error::Simulation(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<GainError> for Error {
    fn from(e: GainError) -> Self {
        Error::Gain(e)
    }
}

impl From<SimError> for Error {
    fn from(e: SimError) -> Self {
        Error::Simulation(e)
    }
}

/// The gains (section 4.4, and the documented choices for what it leaves out).
pub mod gains {
    /// Case 1: K_D = diag(15, 8), Λ = diag(150, 40) (section 4.4).
    pub const PD: ([f64; 2], [f64; 2]) = ([15.0, 8.0], [150.0, 40.0]);
    /// Case 2: K_D = diag(22, 14), Λ = diag(150, 40) (section 4.4).
    pub const COMPUTED_TORQUE: ([f64; 2], [f64; 2]) = ([22.0, 14.0], [150.0, 40.0]);
    /// Case 3: K_D = diag(12, 1) (section 4.4); Λ is not stated: **choice** Λ = diag(150, 40), the Λ of
    /// Cases 1–2.
    pub const ADAPTIVE_ROBUST: ([f64; 2], [f64; 2]) = ([12.0, 1.0], [150.0, 40.0]);
    /// Cases 3 and 5: Γ = diag(2, 1) (per joint), k_r = 2, ε = 0.08 (section 4.4; ε assumed for Case 5).
    pub const GAMMA: [f64; 2] = [2.0, 1.0];
    /// k_r of Cases 3 and 5.
    pub const KR: f64 = 2.0;
    /// Boundary layer ε of Cases 3 and 5.
    pub const EPS: f64 = 0.08;
    /// Case 4: K_D and Λ are not in the text: pau8.c's K_D = diag(15, 8), Λ = diag(50, 20).
    pub const ADAPTIVE: ([f64; 2], [f64; 2]) = ([15.0, 8.0], [50.0, 20.0]);
    /// Case 4: Γ1 (for k̂0) = diag(0.045, 0.0014), Γ2 (for k̂1) = diag(0.045, 0.025) (section 4.4).
    pub const ADAPTIVE_GAMMA: ([f64; 2], [f64; 2]) = ([0.045, 0.0014], [0.045, 0.025]);
    /// Case 4 as pau8.c runs it (E30): `k3_adp = 0.05`, `k4_adp = 0.003` for k̂0 (m, I) and
    /// `k1_adp = 0.05`, `k2_adp = 0.003` for k̂1 (m, I).
    pub const PAU8_GAMMA: ([f64; 2], [f64; 2]) = ([0.05, 0.003], [0.05, 0.003]);
    /// σ of the σ-modification variant of Case 4, `k̂j' = −Γj (Wjᵀ e_v + σ (k̂j − k̂j(0)))`: a **choice**
    /// (the thesis has no robustness modification), from the half-decade sweep 30, 100, 300, 1000 that
    /// `thesis_experiment --sensitivity` prints: the smallest σ with which the last cycle's max e2 is
    /// within twice computed torque's in both scenarios.
    pub const SIGMA: f64 = 300.0;
    /// Case 5: t_ε = 10 s (section 4.4).
    pub const T_EPS: f64 = 10.0;
    /// Case 5: K_I is not given: **choice** K_I = K_D of the inner law, diag(12, 1).
    pub const KI: [f64; 2] = [12.0, 1.0];
    /// Nominal model of Cases 2–5 (pau8.c): m_p = I_p = 0, ṁ_p = 0.01, İ_p = 0.001 — the vessel is unknown.
    pub const NOMINAL_PHI1: [f64; 2] = [0.0, 0.0];
    /// Nominal rates of Cases 2–5 (pau8.c). Case 4 carries them in k̂1(0), with φ̂2,nom = 0, so that
    /// φ̂2 = dφ̂1/dt as Theorem 3.3's parametrisation needs
    /// (`PolynomialAdaptive::with_nominal_rates_in_k1`).
    pub const NOMINAL_PHI2: [f64; 2] = [0.01, 0.001];
}

/// Options of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Resolver, backward-difference velocity, torque limits, DAC (section 4.1).
    pub rig_sensing: bool,
    /// Coulomb bearing friction (Table 4.1) as an unmodelled disturbance.
    pub friction: bool,
    /// Flow rate, kg/s.
    pub flow_rate: f64,
    /// Number of trajectory cycles.
    pub cycles: usize,
    /// RK4 sub-steps per sample.
    pub substeps: usize,
}

impl Default for Options {
    /// The experiment as specified: rig sensing and friction on, 0.206 kg/s, 8 cycles.
    fn default() -> Self {
        Self {
            rig_sensing: true,
            friction: true,
            flow_rate: FLOW_RATE,
            cycles: CYCLES,
            substeps: SUBSTEPS,
        }
    }
}

/// One logged sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// Time, s.
    pub t: f64,
    /// True tracking error e = q − q_d, rad.
    pub e: [f64; 2],
    /// Reference q_d, rad.
    pub q_ref: [f64; 2],
    /// Commanded torque, N·m.
    pub tau_command: [f64; 2],
    /// Applied torque (after limits and DAC), N·m.
    pub tau: [f64; 2],
    /// True m_p, I_p.
    pub phi1: [f64; 2],
    /// Controller estimates (see [`Case::estimate_names`]), unused entries 0.
    pub estimates: [f64; 4],
}

/// Summary of a run, as in the JSON table.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    /// Controller name.
    pub controller: &'static str,
    /// Scenario name.
    pub scenario: &'static str,
    /// Variant name ([`Variant::name`]).
    pub variant: &'static str,
    /// RMS of e_i over the run, rad.
    pub rms_e: [f64; 2],
    /// max |e_i| over the run, rad.
    pub max_e: [f64; 2],
    /// RMS of e_i over the last cycle, rad.
    pub last_cycle_rms_e: [f64; 2],
    /// max |e_i| over the last cycle, rad.
    pub last_cycle_max_e: [f64; 2],
    /// max |τ_i| applied over the run, N·m.
    pub peak_torque: [f64; 2],
    /// Fraction of the samples at which the commanded |τ_i| reached the motor limit.
    pub saturated_fraction: [f64; 2],
    /// RMS of e_i in each cycle, rad.
    pub cycle_rms_e: Vec<[f64; 2]>,
    /// Estimates at the end of the run.
    pub final_estimates: Vec<f64>,
}

/// A finished run: its log and its metrics.
#[derive(Clone, Debug)]
pub struct Run {
    /// Controller.
    pub case: Case,
    /// Scenario.
    pub scenario: Scenario,
    /// Variant.
    pub variant: Variant,
    /// One row per sample.
    pub rows: Vec<Row>,
    /// Summary.
    pub metrics: Metrics,
}

impl Run {
    /// The name of the run's files: `controller_scenario` as specified, `controller_scenario_variant` for a
    /// variant.
    pub fn stem(&self) -> String {
        match self.variant {
            Variant::AsSpecified => format!("{}_{}", self.case.name(), self.scenario.name()),
            v => format!("{}_{}_{}", self.case.name(), self.scenario.name(), v.name()),
        }
    }
}

/// Which run: controller, scenario, variant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Label {
    /// Controller.
    pub case: Case,
    /// Scenario.
    pub scenario: Scenario,
    /// Variant.
    pub variant: Variant,
}

/// Runs `controller` on the plant `model` in `label`'s scenario with the options' sensing, friction and
/// flow rate.
fn simulate<M, C, const P0: usize>(
    model: M,
    mut controller: C,
    label: Label,
    opts: &Options,
) -> Result<Run, Error>
where
    M: Model<2, P0, 2> + Copy,
    C: Controller<2>,
{
    let payload = Payload {
        scenario: label.scenario,
        rate: opts.flow_rate,
    };
    let mut plant = Plant::new(model, payload);
    if opts.friction {
        plant = plant.with_coulomb(Vector::<2>::from(BEARING_FRICTION), FRICTION_VELOCITY);
    }
    let sensing = if opts.rig_sensing {
        Sensing::rig(Vector::<2>::from(TORQUE_LIMIT))
    } else {
        Sensing::ideal()
    };
    let q0 = reference(0.0).q;
    let mut sim = Simulator::new(plant, TS, opts.substeps, q0).with_sensing(sensing);
    let steps = opts.cycles * SAMPLES_PER_CYCLE;
    let mut rows = Vec::with_capacity(steps);
    sim.run(&mut controller, reference, steps, |s, c| {
        let mut est = [0.0; 4];
        c.estimates(&mut est);
        let e = s.q - s.reference.q;
        rows.push(Row {
            t: s.t,
            e: [e[0], e[1]],
            q_ref: [s.reference.q[0], s.reference.q[1]],
            tau_command: [s.tau_command[0], s.tau_command[1]],
            tau: [s.tau_applied[0], s.tau_applied[1]],
            phi1: [s.phi1[0], s.phi1[1]],
            estimates: est,
        });
    })?;
    let mut est = [0.0; 4];
    let n_est = controller.estimates(&mut est);
    let metrics = metrics(label, &rows, &est[..n_est]);
    Ok(Run {
        case: label.case,
        scenario: label.scenario,
        variant: label.variant,
        rows,
        metrics,
    })
}

/// RMS and max of |e_i| over rows.
fn error_stats(rows: &[Row]) -> ([f64; 2], [f64; 2]) {
    let mut sq = [0.0; 2];
    let mut mx = [0.0f64; 2];
    for r in rows {
        for i in 0..2 {
            sq[i] += r.e[i] * r.e[i];
            mx[i] = mx[i].max(r.e[i].abs());
        }
    }
    let n = rows.len().max(1) as f64;
    ([(sq[0] / n).sqrt(), (sq[1] / n).sqrt()], mx)
}

/// The summary of a log.
pub fn metrics(label: Label, rows: &[Row], estimates: &[f64]) -> Metrics {
    let (rms_e, max_e) = error_stats(rows);
    let last = &rows[rows.len().saturating_sub(SAMPLES_PER_CYCLE)..];
    let (last_cycle_rms_e, last_cycle_max_e) = error_stats(last);
    let mut peak_torque = [0.0f64; 2];
    for r in rows {
        for (peak, tau) in peak_torque.iter_mut().zip(r.tau) {
            *peak = peak.max(tau.abs());
        }
    }
    let mut saturated = [0usize; 2];
    for r in rows {
        for i in 0..2 {
            if r.tau_command[i].abs() >= TORQUE_LIMIT[i] {
                saturated[i] += 1;
            }
        }
    }
    let n = rows.len().max(1) as f64;
    let saturated_fraction = [saturated[0] as f64 / n, saturated[1] as f64 / n];
    let cycle_rms_e = rows
        .chunks(SAMPLES_PER_CYCLE)
        .map(|c| error_stats(c).0)
        .collect();
    Metrics {
        controller: label.case.name(),
        scenario: label.scenario.name(),
        variant: label.variant.name(),
        rms_e,
        max_e,
        last_cycle_rms_e,
        last_cycle_max_e,
        peak_torque,
        saturated_fraction,
        cycle_rms_e,
        final_estimates: estimates.to_vec(),
    }
}

/// The controller of `case` as `setup` builds it, on the nominal model of Cases 2–5 (φ0 of the model, φ1
/// and φ2 of pau8.c; Case 4 carries the rates in k̂1(0)).
fn controller<M, const P0: usize>(
    model: M,
    case: Case,
    setup: &Setup,
) -> Result<Box<dyn Controller<2>>, Error>
where
    M: Model<2, P0, 2> + Copy + 'static,
{
    let nominal = NominalModel::new(
        model,
        model.phi0(),
        Vector::<2>::from(gains::NOMINAL_PHI1),
        Vector::<2>::from(gains::NOMINAL_PHI2),
    );
    let law =
        |(kd, lambda): ([f64; 2], [f64; 2])| InnerLaw::new(nominal, Gains::diagonal(kd, lambda));
    let bound = AdaptiveRobustGains {
        kr: gains::KR,
        eps: gains::EPS,
        gamma: Vector::<2>::from(gains::GAMMA),
        norm: RegressorNorm::TimeVarying,
    };
    Ok(match case {
        Case::Pd => {
            let (kd, lambda) = gains::PD;
            Box::new(Pd::new(Gains::diagonal(kd, lambda))?)
        }
        Case::ComputedTorque => Box::new(ComputedTorque::new(law(gains::COMPUTED_TORQUE)?)),
        Case::AdaptiveRobust => Box::new(AdaptiveRobust::new(
            law(gains::ADAPTIVE_ROBUST)?,
            bound,
            TS,
        )?),
        Case::Adaptive => Box::new(case_4(law(gains::ADAPTIVE)?, setup)?),
        Case::IntegralSaturation => {
            let g = IntegralSaturationGains {
                adaptive: bound,
                ki: diag(gains::KI[0], gains::KI[1]),
                t_eps: gains::T_EPS,
            };
            Box::new(IntegralSaturation::new(
                law(gains::ADAPTIVE_ROBUST)?,
                g,
                TS,
            )?)
        }
    })
}

/// Case 4, (4.20)–(4.23): Theorem 3.3 with K = 2 and the setup's Γ and σ; the nominal rates are carried in
/// k̂1(0) with φ̂2,nom = 0, so that φ̂2 = dφ̂1/dt and true coefficients exist.
fn case_4<M, const P0: usize>(
    law: InnerLaw<M, 2, P0, 2>,
    setup: &Setup,
) -> Result<PolynomialAdaptive<M, 2, P0, 2, 2>, GainError>
where
    M: Model<2, P0, 2> + Copy,
{
    let (g0, g1) = setup.adaptive_gamma;
    let gamma = [Vector::<2>::from(g0), Vector::<2>::from(g1)];
    PolynomialAdaptive::new(law, gamma, TS)?
        .with_nominal_rates_in_k1()?
        .with_sigma_modification(setup.sigma)
}

/// `base` with what `setup` adds around it.
fn wrapped(base: Box<dyn Controller<2>>, setup: &Setup) -> Result<Box<dyn Controller<2>>, Error> {
    let c = if setup.differenced_error {
        Box::new(DifferencedError::new(base, TS)?)
    } else {
        base
    };
    Ok(if setup.friction_feedforward {
        let level = Vector::<2>::from(BEARING_FRICTION);
        Box::new(FrictionFeedforward::new(c, level, FRICTION_VELOCITY)?)
    } else {
        c
    })
}

/// Runs one controller in one scenario, as one variant has it, on `model`.
pub fn run_case<M, const P0: usize>(model: M, label: Label, opts: &Options) -> Result<Run, Error>
where
    M: Model<2, P0, 2> + Copy + 'static,
{
    run_setup(model, label, &label.variant.setup(), opts)
}

/// Runs one controller in one scenario as `setup` builds it (a row of the variants' table, or one made up
/// for a sensitivity study; `setup.cases` is not consulted), labelled `label`.
pub fn run_setup<M, const P0: usize>(
    model: M,
    label: Label,
    setup: &Setup,
    opts: &Options,
) -> Result<Run, Error>
where
    M: Model<2, P0, 2> + Copy + 'static,
{
    // `model` is the thesis' arm (the water at rest as it crosses); in the leak and spout scenarios the
    // plant is the arm of that flux, and the controller is built on it or, as the setup says, on `model`.
    match label.scenario {
        Scenario::PumpIn | Scenario::PumpOut => run_on(model, model, label, setup, opts),
        Scenario::Leak => run_on_flux(NskTwoLinkLeak, model, label, setup, opts),
        Scenario::Spout => run_on_flux(NskTwoLinkSpout, model, label, setup, opts),
    }
}

/// On the plant `plant` of a flux scenario, the controller on the plant's model or on the at-rest `model`.
fn run_on_flux<P, M, const Q0: usize, const P0: usize>(
    plant: P,
    model: M,
    label: Label,
    setup: &Setup,
    opts: &Options,
) -> Result<Run, Error>
where
    P: Model<2, Q0, 2> + Copy + 'static,
    M: Model<2, P0, 2> + Copy + 'static,
{
    match setup.model {
        ControllerModel::Plant => run_on(plant, plant, label, setup, opts),
        ControllerModel::AtRest => run_on(plant, model, label, setup, opts),
    }
}

/// The controller of `label` and `setup` on `model`, run on the plant `plant`.
fn run_on<P, M, const Q0: usize, const P0: usize>(
    plant: P,
    model: M,
    label: Label,
    setup: &Setup,
    opts: &Options,
) -> Result<Run, Error>
where
    P: Model<2, Q0, 2> + Copy + 'static,
    M: Model<2, P0, 2> + Copy + 'static,
{
    let c = wrapped(controller(model, label.case, setup)?, setup)?;
    simulate(plant, c, label, opts)
}

/// Every run of one variant: its controllers, each in every scenario, in table order.
pub fn run_variant<M, const P0: usize>(
    model: M,
    variant: Variant,
    opts: &Options,
) -> Result<Vec<Run>, Error>
where
    M: Model<2, P0, 2> + Copy + 'static,
{
    let mut runs = Vec::new();
    let setup = variant.setup();
    // The thesis' scenarios first, in the order the table always had; then the flux scenarios.
    let groups: [&[Scenario]; 2] = [&Scenario::THESIS, &Scenario::FLUX];
    for group in groups {
        let ran = group.iter().filter(|s| setup.scenarios.contains(s));
        let scenarios: Vec<Scenario> = ran.copied().collect();
        runs.extend(run_group(model, variant, setup.cases, &scenarios, opts)?);
    }
    Ok(runs)
}

/// The runs of `variant` for `cases` in `scenarios`, case by case.
fn run_group<M, const P0: usize>(
    model: M,
    variant: Variant,
    cases: &[Case],
    scenarios: &[Scenario],
    opts: &Options,
) -> Result<Vec<Run>, Error>
where
    M: Model<2, P0, 2> + Copy + 'static,
{
    let mut runs = Vec::new();
    for &case in cases {
        for &scenario in scenarios {
            let label = Label {
                case,
                scenario,
                variant,
            };
            runs.push(run_case(model, label, opts)?);
        }
    }
    Ok(runs)
}

/// Every run of every variant, in table order: the runs as specified first.
pub fn run_all<M, const P0: usize>(model: M, opts: &Options) -> Result<Vec<Run>, Error>
where
    M: Model<2, P0, 2> + Copy + 'static,
{
    let mut runs = Vec::new();
    for variant in Variant::ALL {
        runs.extend(run_variant(model, variant, opts)?);
    }
    Ok(runs)
}

/// The JSON table `{"runs": [...]}`.
pub fn table_json(runs: &[Run]) -> serde_json::Value {
    let list: Vec<serde_json::Value> = runs.iter().map(|r| r.metrics.to_json()).collect();
    serde_json::json!({ "runs": list })
}

impl Metrics {
    /// One run of the JSON table: every field under its own name.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "controller": self.controller,
            "scenario": self.scenario,
            "variant": self.variant,
            "rms_e": self.rms_e,
            "max_e": self.max_e,
            "last_cycle_rms_e": self.last_cycle_rms_e,
            "last_cycle_max_e": self.last_cycle_max_e,
            "peak_torque": self.peak_torque,
            "saturated_fraction": self.saturated_fraction,
            "cycle_rms_e": self.cycle_rms_e,
            "final_estimates": self.final_estimates,
        })
    }
}
