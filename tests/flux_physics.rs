//! The physics of the flux models (issue 12), checked without reusing their formulas.
//!
//! **Energy.** With M q̈ + C q̇ + F q̇ + g = τ + Q, Ṁ = Σ ∂M/∂q_k q̇_k + F_all (F_all = Σ over every
//! parameter of ∂M/∂φ1ᵢ φ2ᵢ) and q̇ᵀ(½ Σ ∂M/∂q_k q̇_k − C) q̇ = 0 (Property 3):
//!
//! d/dt (½ q̇ᵀ M q̇) = q̇ᵀ M q̈ + ½ q̇ᵀ Ṁ q̇ = q̇ᵀ(τ − g + Q) − q̇ᵀ F q̇ + ½ q̇ᵀ F_all q̇
//!                 = q̇ᵀ(τ − g + Q) − ½ q̇ᵀ F q̇ + ½ q̇ᵀ F_moving q̇,    F_moving = F_all − F,
//!
//! the part of F_all of the comoving and jet links. Matter leaving at rest takes no kinetic energy with it
//! (the arm loses ½ q̇ᵀ F q̇ to stopping it); comoving matter takes its own, ½ q̇ᵀ F_moving q̇ < 0 when
//! draining; a jet's thrust works at q̇ᵀ Q. Checked in simulation for each mode, by the simulator's own
//! integration of the arm, with F and Q in the balance as the mode defines them (not the model's), so that
//! a model whose F or Q were wrong would not balance: the balance with another mode's F and Q does not.
//!
//! **Particles.** The vessel as a rigid body plus pairs of particles at ±r from its centre (so that its
//! centre of mass stays put and its inertia drops by 2 δm r² a pair), on the thesis' hand-derived model of
//! chapter 4 (`NskThesis`, not the generator): between releases an ordinary constant-mass arm; at a release
//! the pair leaves with the absolute velocity w of the flux (at rest: 0; comoving: its own; jet: the port's
//! plus R u) and the arm takes the reaction of each particle's momentum change,
//! M⁺ (q̇⁺ − q̇⁻) = Σ δm J_iᵀ (v_i − w_i), J_i the Jacobian of the point where the particle leaves (for a jet,
//! the port). As the pairs get finer the trajectory converges to the flux model's — second order in the
//! release interval at rest and comoving, first order for a jet, whose push the arm takes without the pair
//! — and against another flux model it does not.

use tvdyn::sim::{FnSchedule, Plant, Schedule, Simulator};
use tvdyn::{Matrix, Model, Vector};
use tvdyn_robots::thesis::table_4_3::{L1, L2};
use tvdyn_robots::thesis::NskThesis;
use tvdyn_robots::{NskTwoLink, NskTwoLinkLeak, NskTwoLinkSpout};

/// Half the distance between the two particles of a pair: the vessel's radius.
const R: f64 = 0.0508;
/// The spout of `nsk_two_link_spout.urdf` in the vessel frame (its height does not matter in the plane),
/// and the water's velocity relative to the vessel there.
const SPOUT: [f64; 2] = [0.0, 0.0508];
const U: [f64; 2] = [0.0, 1.5];
/// The vessel's mass and inertia at t = 0, and the pump's rate: fast, so that every term matters.
#[derive(Clone, Copy, Debug)]
struct Pump {
    m0: f64,
    i0: f64,
    rate: f64,
}

/// From the full vessel at 1.5 kg/s for 2 s, its 3.289 kg of water held as the pairs hold it, at the
/// radius R (m_w R²): the thesis' ½ m_w R² of a solid cylinder, drained at the pairs' R² a kilogram, would
/// reach a negative inertia at 1.69 s, which the simulator refuses.
const DRAIN: Pump = Pump {
    m0: 5.103,
    i0: 0.0023 + 3.289 * R * R,
    rate: -1.5,
};
/// Into the empty vessel at 1.5 kg/s for 2 s.
const FILL: Pump = Pump {
    m0: 1.814,
    i0: 0.0023,
    rate: 1.5,
};
const T_END: f64 = 2.0;

/// m(t), I(t) as the particle pairs give them: each pair takes (or brings) 2 δm and 2 δm r².
fn schedule(pump: Pump) -> impl Schedule<2> + Copy {
    FnSchedule(move |t: f64| {
        (
            Vector::<2>::new(pump.m0 + pump.rate * t, pump.i0 + R * R * pump.rate * t),
            Vector::<2>::new(pump.rate, R * R * pump.rate),
        )
    })
}

/// An open-loop torque that moves both joints through a wide range.
fn torque(t: f64) -> Vector<2> {
    Vector::<2>::new(6.0 * (3.0 * t).sin() + 2.0, 1.5 * (2.0 * t).cos())
}

/// How the matter leaves.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Flux {
    AtRest,
    Comoving,
    Jet,
}

const MODES: [Flux; 3] = [Flux::AtRest, Flux::Comoving, Flux::Jet];

struct OpenLoop;

impl tvdyn::control::Controller<2> for OpenLoop {
    fn step(
        &mut self,
        t: f64,
        _m: &tvdyn::control::Measurement<2>,
        _r: &tvdyn::control::Reference<2>,
    ) -> Result<Vector<2>, tvdyn::control::ControlError> {
        Ok(torque(t))
    }

    fn reset(&mut self) {}
}

/// ΔT and the integral of the balance's right-hand side over a simulated run of `model` draining, the
/// right-hand side with F and Q as `mode` defines them, not as the model computes them: at rest F = F_all
/// and Q = 0; comoving F = 0 and Q = 0; a jet F = 0 and Q = ṁ J_portᵀ R u (the particles' push, below).
fn energy_balance<M: Model<2, 5, 2> + Copy>(model: M, mode: Flux) -> (f64, f64, f64) {
    let ts = 0.001;
    let plant = Plant::new(model, schedule(DRAIN));
    let mut sim = Simulator::new(plant, ts, 4, Vector::<2>::new(0.3, -0.4))
        .with_velocity(Vector::<2>::new(0.5, 1.0));
    let reference = tvdyn::control::Reference {
        q: Vector::zeros(),
        qd: Vector::zeros(),
        qdd: Vector::zeros(),
    };
    // Over a zero-order-hold interval τ is constant, so ∫ q̇ᵀτ dt = τᵀ Δq exactly; the rest by trapezoids.
    let power = |t: f64, q: &Vector<2>, qd: &Vector<2>| {
        let (phi1, phi2) = schedule(DRAIN).at(t);
        let f_all = model.mass_matrix(q, &phi2) - model.mass_matrix(q, &Vector::zeros());
        let (f, thrust) = match mode {
            Flux::AtRest => (f_all, Vector::zeros()),
            Flux::Comoving => (Matrix::zeros(), Vector::zeros()),
            Flux::Jet => {
                let port = jacobian(q, L2 + SPOUT[0], SPOUT[1]);
                (
                    Matrix::zeros(),
                    port.transpose() * jet_velocity(q) * DRAIN.rate,
                )
            }
        };
        let quad = |m: Matrix<2, 2>| (qd.transpose() * m * qd)[0];
        qd.dot(&(thrust - model.gravity(q, &phi1))) - 0.5 * quad(f) + 0.5 * quad(f_all - f)
    };
    let (q0, qd0) = sim.state();
    let t0 = plant.kinetic_energy(0.0, &q0, &qd0);
    let (mut work, mut rest) = (0.0, 0.0);
    for _ in 0..(T_END / ts).round() as usize {
        let (t, (q, qd)) = (sim.time(), sim.state());
        let s = sim.step(&mut OpenLoop, &reference).unwrap();
        let (q1, qd1) = sim.state();
        work += s.tau_applied.dot(&(q1 - q));
        rest += 0.5 * ts * (power(t, &q, &qd) + power(t + ts, &q1, &qd1));
    }
    let (q1, qd1) = sim.state();
    let t1 = plant.kinetic_energy(sim.time(), &q1, &qd1);
    (t1 - t0, work + rest, rest)
}

#[test]
fn kinetic_energy_balances_in_every_mode() {
    let runs = [
        (Flux::AtRest, energy_balance(NskTwoLink, Flux::AtRest)),
        (
            Flux::Comoving,
            energy_balance(NskTwoLinkLeak, Flux::Comoving),
        ),
        (Flux::Jet, energy_balance(NskTwoLinkSpout, Flux::Jet)),
    ];
    for (mode, (delta, balance, flux_terms)) in runs {
        let scale = delta.abs().max(balance.abs());
        assert!(
            flux_terms.abs() > 1e-2 * scale,
            "{mode:?}: the flux terms must matter here ({flux_terms} vs {scale})"
        );
        assert!(
            (delta - balance).abs() < 1e-7 * scale,
            "{mode:?}: ΔT = {delta}, the balance gives {balance}"
        );
    }
    // And with another mode's F and Q a model does not balance: the check tells the modes apart.
    let crossed = [
        (
            "at rest with comoving's",
            energy_balance(NskTwoLink, Flux::Comoving),
        ),
        (
            "comoving with a jet's",
            energy_balance(NskTwoLinkLeak, Flux::Jet),
        ),
        (
            "a jet with at rest's",
            energy_balance(NskTwoLinkSpout, Flux::AtRest),
        ),
    ];
    for (what, (delta, balance, _)) in crossed {
        assert!(
            (delta - balance).abs() > 1e-3 * delta.abs().max(balance.abs()),
            "{what} F and Q balances: ΔT = {delta}, {balance}"
        );
    }
    // The modes are different physics: the three kinetic energies part by far more than the tolerance.
    let deltas: Vec<f64> = runs.iter().map(|(_, (d, _, _))| *d).collect();
    assert!((deltas[0] - deltas[1]).abs() > 1e-3 * deltas[0].abs());
    assert!((deltas[1] - deltas[2]).abs() > 1e-3 * deltas[1].abs());
}

/// The Jacobian (planar, 2 × 2) of the point at `d` along link 2 and `h` across it from the elbow.
fn jacobian(q: &Vector<2>, d: f64, h: f64) -> Matrix<2, 2> {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let col2 = [-d * s12 - h * c12, d * c12 - h * s12];
    Matrix::<2, 2>::new(-L1 * s1 + col2[0], col2[0], L1 * c1 + col2[1], col2[1])
}

/// R(q1 + q2) u: the jet's velocity relative to the vessel, in the world.
fn jet_velocity(q: &Vector<2>) -> Vector<2> {
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    Vector::<2>::new(U[0] * c12 - U[1] * s12, U[0] * s12 + U[1] * c12)
}

/// q̈ of the constant-mass arm with the vessel's current (m_p, I_p), by the hand-derived model.
fn constant_mass(q: &Vector<2>, qd: &Vector<2>, t: f64, vessel: &Vector<2>) -> Vector<2> {
    let m = NskThesis.mass_matrix(q, vessel);
    let c = NskThesis.coriolis(q, qd, vessel);
    m.cholesky().unwrap().solve(&(torque(t) - c * qd))
}

/// One RK4 step of (q, q̇) over [t, t + h] with `accel`.
fn rk4(
    q: &mut Vector<2>,
    qd: &mut Vector<2>,
    t: f64,
    h: f64,
    accel: impl Fn(&Vector<2>, &Vector<2>, f64) -> Vector<2>,
) {
    let a1 = accel(q, qd, t);
    let (q2, v2) = (*q + *qd * (0.5 * h), *qd + a1 * (0.5 * h));
    let a2 = accel(&q2, &v2, t + 0.5 * h);
    let (q3, v3) = (*q + v2 * (0.5 * h), *qd + a2 * (0.5 * h));
    let a3 = accel(&q3, &v3, t + 0.5 * h);
    let (q4, v4) = (*q + v3 * h, *qd + a3 * h);
    let a4 = accel(&q4, &v4, t + h);
    *q += (*qd + v2 * 2.0 + v3 * 2.0 + v4) * (h / 6.0);
    *qd += (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (h / 6.0);
}

const Q0: [f64; 2] = [0.3, -0.4];
const QD0: [f64; 2] = [0.5, 1.0];
/// RK4 steps per release interval (an even number: the releases fall mid-interval, on a step).
const STEPS_PER_RELEASE: usize = 64;

/// The vessel drained (or filled) by `pairs` releases (or arrivals) of two particles, each mid-way through
/// its interval; (q, q̇) at the end.
fn particles(mode: Flux, pump: Pump, pairs: usize) -> Vector<4> {
    let (mut q, mut qd) = (Vector::<2>::from(Q0), Vector::<2>::from(QD0));
    let dt = T_END / pairs as f64;
    let dm = pump.rate * T_END / (2 * pairs) as f64;
    let h = dt / STEPS_PER_RELEASE as f64;
    let mut vessel = Vector::<2>::new(pump.m0, pump.i0);
    for k in 0..pairs {
        for s in 0..STEPS_PER_RELEASE {
            let t = k as f64 * dt + s as f64 * h;
            rk4(&mut q, &mut qd, t, h, |q, qd, t| {
                constant_mass(q, qd, t, &vessel)
            });
            if s + 1 == STEPS_PER_RELEASE / 2 {
                vessel += Vector::<2>::new(2.0 * dm, 2.0 * dm * R * R);
                qd = exchange(mode, &q, &qd, &vessel, dm);
            }
        }
    }
    Vector::<4>::new(q[0], q[1], qd[0], qd[1])
}

/// q̇ just after a pair of mass |dm| each left (dm < 0) or joined (dm > 0) the vessel, now `after`. The arm
/// takes the reaction of each particle's momentum change: leaving with absolute velocity w,
/// M⁺ (q̇⁺ − q̇⁻) = |dm| J_iᵀ (v_i − w); joining with w, M⁺ (q̇⁺ − q̇⁻) = |dm| J_iᵀ (w − v_i).
fn exchange(mode: Flux, q: &Vector<2>, qd: &Vector<2>, after: &Vector<2>, dm: f64) -> Vector<2> {
    let mut impulse = Vector::<2>::zeros();
    for side in [-1.0, 1.0] {
        let j = jacobian(q, L2 + side * R, 0.0);
        let v = j * qd;
        impulse += match mode {
            // At rest in the world: the arm gives (or takes) the particle's whole momentum, −dm J v in
            // both directions.
            Flux::AtRest => -(j.transpose() * v) * dm,
            // With the particle's own velocity: nothing changes hands.
            Flux::Comoving => Vector::zeros(),
            // Carried to the spout with the vessel and pushed out at u (or drawn in at −u): the arm takes
            // the push's reaction at the spout, dm Jᵀ R u.
            Flux::Jet => {
                let port = jacobian(q, L2 + SPOUT[0], SPOUT[1]);
                (port.transpose() * jet_velocity(q)) * dm
            }
        };
    }
    let m = NskThesis.mass_matrix(q, after);
    qd + m.cholesky().unwrap().solve(&impulse)
}

/// The flux model of `model` (the generated code, with F and Q), integrated finely: (q, q̇) at the end.
fn flux_model<M: Model<2, 5, 2>>(model: &M, pump: Pump) -> Vector<4> {
    let (mut q, mut qd) = (Vector::<2>::from(Q0), Vector::<2>::from(QD0));
    let steps = 8192;
    let h = T_END / steps as f64;
    for k in 0..steps {
        rk4(&mut q, &mut qd, k as f64 * h, h, |q, qd, t| {
            let (phi1, phi2) = schedule(pump).at(t);
            let terms = model.terms(q, qd, &phi1, &phi2);
            let rhs = torque(t) + model.flux_force(q, &phi2)
                - terms.coriolis * qd
                - terms.mass_rate_term * qd
                - terms.gravity;
            terms.mass_matrix.cholesky().unwrap().solve(&rhs)
        });
    }
    Vector::<4>::new(q[0], q[1], qd[0], qd[1])
}

#[test]
fn particles_converge_to_the_flux_model_of_their_own_mode_only() {
    let models = [
        flux_model(&NskTwoLink, DRAIN),
        flux_model(&NskTwoLinkLeak, DRAIN),
        flux_model(&NskTwoLinkSpout, DRAIN),
    ];
    for (m, mode) in MODES.iter().enumerate() {
        let errors: Vec<f64> = [8, 16, 32, 64, 128]
            .iter()
            .map(|&pairs| (particles(*mode, DRAIN, pairs) - models[m]).amax())
            .collect();
        // At rest and comoving, a release conserves the generalised momentum exactly (M⁺q̇⁺ = M⁻q̇⁻, or
        // q̇⁺ = q̇⁻): second order in the release interval, each halving divides the error by about four. A
        // jet's push acts on the arm without the pair, whose mass the continuum still holds at mid-interval:
        // first order, each halving halves it.
        let (ratio, finest) = match mode {
            Flux::AtRest | Flux::Comoving => (3.0, 1e-5),
            Flux::Jet => (1.9, 5e-3),
        };
        let scale = models[m].amax();
        eprintln!("{mode:?}: errors {errors:?} of a state of {scale}");
        for w in errors.windows(2) {
            assert!(w[1] < w[0] / ratio, "{mode:?}: errors {errors:?}");
        }
        assert!(
            errors[4] < finest * scale,
            "{mode:?}: errors {errors:?} of a state of {scale}"
        );
        // Against the other modes' flux models the finest particles stay as far off as the coarsest.
        for (other, model) in models.iter().enumerate().filter(|(o, _)| *o != m) {
            let off = (particles(*mode, DRAIN, 128) - model).amax();
            eprintln!("{mode:?} particles vs the {:?} model: {off}", MODES[other]);
            assert!(
                off > 100.0 * errors[4] && off > 0.5 * errors[0],
                "{mode:?} particles vs the {:?} model: {off} (own model: {})",
                MODES[other],
                errors[4]
            );
        }
    }
}

/// Filling from a hose at rest (the thesis' pump-in): arriving particles at rest converge to the at-rest
/// flux model, second order, and not to the comoving one.
#[test]
fn particles_joining_at_rest_converge_to_the_thesis_model() {
    let model = flux_model(&NskTwoLink, FILL);
    let errors: Vec<f64> = [8, 16, 32, 64, 128]
        .iter()
        .map(|&pairs| (particles(Flux::AtRest, FILL, pairs) - model).amax())
        .collect();
    eprintln!(
        "filling at rest: errors {errors:?} of a state of {}",
        model.amax()
    );
    for w in errors.windows(2) {
        assert!(w[1] < w[0] / 3.0, "errors {errors:?}");
    }
    assert!(errors[4] < 1e-5 * model.amax(), "errors {errors:?}");
    let comoving = (particles(Flux::AtRest, FILL, 128) - flux_model(&NskTwoLinkLeak, FILL)).amax();
    assert!(comoving > 100.0 * errors[4], "{comoving} vs {errors:?}");
}
