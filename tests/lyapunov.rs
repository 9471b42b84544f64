//! Issue 16, point 3: the Lyapunov bookkeeping of Theorems 3.2–3.4 in simulation, as identities.
//!
//! Exact model structure (the hand-derived NSK arm carries a payload whose φ1 is exactly linear in time, its
//! φ2 = φ̇1, so the order-1 parametrisation (3.32) holds), ideal sensing, no friction, no torque limits.
//! Along the closed loop, with e_v = ė + Λe, the inner law (3.10) gives the error equation (3.11)
//! `M ė_v = −(C + F + K_D) e_v + Yφ̃ + τ1`, φ̃ = φ̂ − φ, and with Ṁ − 2C − F skew (2.47)
//!
//! ```text
//! d/dt ½ e_vᵀ M e_v = −e_vᵀ (K_D + ½F) e_v + e_vᵀ (Yφ̃ + τ1)                                   (3.17)
//! ```
//!
//! Each theorem adds its estimates' part to V, and V̇ becomes an identity in quantities a simulation can
//! evaluate at every sample. The tests integrate the right-hand side over a run (trapezoidal rule) and
//! compare it with ΔV: the sampled loop (zero-order hold, Euler updates at Ts) satisfies the identity up to
//! O(Ts), so the mismatch, relative to ∫ e_vᵀ(K_D + ½F)e_v dt, must halve with Ts.
//!
//! * Theorem 3.3: `V = ½ e_vᵀMe_v + ½ Σ k̃jᵀ Γj⁻¹ k̃j`, k̃ = k̂ − k; (3.34) makes Σ k̃jᵀ Γj⁻¹ k̂j' = −e_vᵀYφ̃,
//!   so `V̇ = −e_vᵀ(K_D + ½F)e_v` exactly (not ≤ −e_vᵀK_D e_v: pumping out, F ⪯ 0, erratum E24). With
//!   nominal rates φ̂2,nom ≠ 0 left in the nominal model, no k makes φ̃ ≡ 0 and V̇ keeps e_vᵀY2φ̂2,nom; with
//!   the σ-modification it gains −σ Σ k̃jᵀ(k̂j − k̂j(0)).
//! * Theorem 3.2 (scalar Γ = γ): `V = ½ e_vᵀMe_v + ½ ρ̃1²/γ`, ρ̃1 = ρ1 − ρ̂1 for a constant ρ1, so
//!   `V̇ = −e_vᵀ(K_D + ½F)e_v + R`, `R = e_vᵀ(Yφ̃ + τ1) − ρ̃1 ρ̂1'/γ`; and if ρ1 ≥ ‖φ̃‖², R ≤ 0 outside the
//!   layer and R ≤ ε(ρ1/k_r + ρ2) inside it, at every sample: the proof's inequalities.
//! * Theorem 3.4, for t > t_ε (ρ̂ frozen): `V = ½ e_vᵀMe_v + ½ ρ̃ᵀΓ⁻¹ρ̃ + ½ ψᵀK_Iψ` (3.37),
//!   ψ = K_I⁻¹Yφ̃ − ∫e_v, and `V̇ = −e_vᵀ(K_D + ½F)e_v − Σ (e_v,i²/ε)(ρ̂f,i/k_r + ρ2) + ψᵀ d(Yφ̃)/dt`.
//!   The last term is missing from (3.38)–(3.39), where ψ̇ = −e_v is taken for granted: it holds only for
//!   a constant Yφ̃. Before t_ε the law is Theorem 3.2's without a layer and its bookkeeping is the same.

use tvdyn::control::{
    AdaptiveRobust, AdaptiveRobustGains, Controller, Gains, InnerLaw, IntegralSaturation,
    IntegralSaturationGains, Measurement, NominalModel, PolynomialAdaptive, RegressorNorm,
    SlidingVariables,
};
use tvdyn::sim::{Plant, Schedule, Simulator};
use tvdyn::{Matrix, Model, Vector};
use tvdyn_examples::experiment::reference;
use tvdyn_robots::thesis::NskThesis;

const R: f64 = 0.0508;
/// Flow rate, kg/s: ten times the thesis', so that ½F is several per cent of K_D and the tests can tell
/// V̇ = −e_vᵀ(K_D + ½F)e_v from V̇ = −e_vᵀK_D e_v.
const RATE: f64 = 2.0;

/// φ1 = a + b t exactly: from the empty vessel filling at `rate` (> 0), or from the full one emptying
/// (`rate` < 0); φ2 = b.
#[derive(Clone, Copy, Debug)]
struct Linear {
    start: [f64; 2],
    rate: [f64; 2],
}

impl Linear {
    fn pumping(rate: f64) -> Self {
        let mass = if rate > 0.0 { 1.814 } else { 1.814 + 3.289 };
        Linear {
            start: [mass, 0.0023 + 0.5 * (mass - 1.814) * R * R],
            rate: [rate, 0.5 * rate * R * R],
        }
    }

    /// The true coefficients k0, k1 of (3.32), as deviations from the nominal φ̂1,nom = 0.
    fn coefficients(&self) -> [Vector<2>; 2] {
        [Vector::from(self.start), Vector::from(self.rate)]
    }
}

impl Schedule<2> for Linear {
    fn at(&self, t: f64) -> (Vector<2>, Vector<2>) {
        let [k0, k1] = self.coefficients();
        (k0 + k1 * t, k1)
    }
}

/// The closed loop at one sample t_k, before the controller's step: what V and V̇ are functions of.
struct At {
    t: f64,
    /// The error variables (3.9) from the true state (ideal sensing: what the controller sees).
    s: SlidingVariables<2>,
    /// M(q, φ1(t)), F(q, φ2(t)).
    m: Matrix<2, 2>,
    f: Matrix<2, 2>,
    /// Yφ̃ = Y1 φ̃1 + Y2 φ̃2 with Y at (q, q̇, ζ̇, ζ̈) and φ̃ = φ̂nom − φ(t).
    y_phi: Vector<2>,
    /// ‖[Y1 Y2]‖²_F.
    y_norm2: f64,
    /// Y2 at (q, q̇, ζ̇, ζ̈).
    y2: Matrix<2, 2>,
}

/// V at a sample, the rates that `B` bookings of its identity predict (the first is the theorem's; the
/// others are wrong on purpose, to show that the test tells them apart), and (ψ, w) for a Stieltjes term
/// ∫ ψᵀ dw in every booking (zero if none).
struct Terms<const B: usize> {
    v: f64,
    rates: [f64; B],
    psi: [Vector<2>; B],
    w: Vector<2>,
}

impl<const B: usize> Terms<B> {
    fn new(v: f64, rates: [f64; B]) -> Self {
        Terms {
            v,
            rates,
            psi: [Vector::zeros(); B],
            w: Vector::zeros(),
        }
    }
}

/// ΔV over a stretch of run, what each booking predicts for it, and ∫ e_vᵀ(K_D + ½F)e_v dt.
#[derive(Clone, Copy, Debug)]
struct Balance<const B: usize> {
    delta_v: f64,
    predicted: [f64; B],
    dissipated: f64,
}

impl<const B: usize> Balance<B> {
    /// ΔV − predicted of each booking, relative to the dissipation.
    fn mismatch(&self) -> [f64; B] {
        self.predicted.map(|p| (self.delta_v - p) / self.dissipated)
    }
}

/// The loop under test: the plant with its payload, the controller's gains K_D and Λ, the nominal φ̂.
struct Loop<C> {
    sim: Simulator<NskThesis, Linear, 2>,
    controller: C,
    gains: Gains<2>,
    nominal: NominalModel<NskThesis, 3, 2>,
}

impl<C: Controller<2>> Loop<C> {
    fn new(payload: Linear, ts: f64, controller: C, law: &InnerLaw<NskThesis, 2, 3, 2>) -> Self {
        let substeps = if ts < 1e-4 { 1 } else { 2 };
        Loop {
            sim: Simulator::new(
                Plant::new(NskThesis, payload),
                ts,
                substeps,
                reference(0.0).q,
            ),
            controller,
            gains: *law.gains(),
            nominal: *law.nominal(),
        }
    }

    /// The closed loop now.
    fn at(&self) -> At {
        let t = self.sim.time();
        let (q, qd) = self.sim.state();
        let r = reference(t);
        let s = SlidingVariables::new(&self.gains.lambda, &Measurement { q, qd }, &r);
        let (phi1, phi2) = self.sim.plant.schedule.at(t);
        let y = NskThesis.regressor(&q, &qd, &s.zeta_d, &s.zeta_dd);
        let y_phi = y.y1 * (self.nominal.phi1 - phi1) + y.y2 * (self.nominal.phi2 - phi2);
        At {
            t,
            s,
            m: NskThesis.mass_matrix(&q, &phi1),
            f: NskThesis.mass_rate_term(&q, &phi2),
            y_phi,
            y_norm2: y.y1.norm_squared() + y.y2.norm_squared(),
            y2: y.y2,
        }
    }

    /// ½ e_vᵀ M e_v and e_vᵀ (K_D + ½F) e_v.
    fn kinetic(&self, a: &At) -> (f64, f64) {
        let e_v = a.s.e_v;
        let d = e_v.dot(&((self.gains.kd + a.f * 0.5) * e_v));
        (0.5 * e_v.dot(&(a.m * e_v)), d)
    }

    /// Runs `steps` samples and balances `terms` (V and its predicted rates at each sample, given the
    /// controller before its step) over them: ΔV against the trapezoidal ∫ rate dt plus Σ ψ̄ᵀ Δw.
    fn balance<const B: usize>(
        &mut self,
        steps: usize,
        terms: impl Fn(&Self, &At) -> Terms<B>,
    ) -> Balance<B> {
        let ts = self.sim.ts;
        let first = self.at();
        let mut before = terms(self, &first);
        let mut d_before = self.kinetic(&first).1;
        let v0 = before.v;
        let mut b = Balance {
            delta_v: 0.0,
            predicted: [0.0; B],
            dissipated: 0.0,
        };
        for _ in 0..steps {
            let r = reference(self.sim.time());
            self.sim.step(&mut self.controller, &r).unwrap();
            let a = self.at();
            let after = terms(self, &a);
            let d_after = self.kinetic(&a).1;
            let dw = after.w - before.w;
            for (i, p) in b.predicted.iter_mut().enumerate() {
                let stieltjes = 0.5 * (before.psi[i] + after.psi[i]).dot(&dw);
                *p += 0.5 * ts * (before.rates[i] + after.rates[i]) + stieltjes;
            }
            b.dissipated += 0.5 * ts * (d_before + d_after);
            (before, d_before) = (after, d_after);
        }
        b.delta_v = before.v - v0;
        b
    }
}

/// Samples in `duration` at `ts`.
fn samples(duration: f64, ts: f64) -> usize {
    (duration / ts).round() as usize
}

/// The Richardson extrapolation to Ts → 0 of mismatches at Ts, Ts/2, …: 2 m(Ts_min) − m(2 Ts_min).
fn extrapolated(m: &[f64]) -> f64 {
    2.0 * m[m.len() - 1] - m[m.len() - 2]
}

/// An identity that holds up to O(Ts): its mismatch halves with each halving of Ts (ratios between 1.6 and
/// 2.5), so that its extrapolation to Ts → 0 is under a tenth of the finest mismatch.
fn assert_first_order(what: &str, m: &[f64]) {
    for w in m.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (1.6..2.5).contains(&ratio),
            "{what}: mismatches {m:?} at Ts, Ts/2, … are not O(Ts) (ratio {ratio})"
        );
    }
    let finest = m[m.len() - 1].abs();
    assert!(
        extrapolated(m).abs() < 0.1 * finest,
        "{what}: mismatches {m:?} extrapolate to {}",
        extrapolated(m)
    );
}

/// A booking that leaves a term out: its mismatch does not vanish with Ts, but extrapolates to the term
/// left out, more than `floor` of the dissipation.
fn assert_off(what: &str, m: &[f64], floor: f64) {
    assert!(
        extrapolated(m).abs() > floor,
        "{what}: mismatches {m:?} extrapolate to {}, within {floor} of the identity",
        extrapolated(m)
    );
}

/// Column `i` of the bookings of runs at successive Ts.
fn column<const B: usize>(runs: &[[f64; B]], i: usize) -> Vec<f64> {
    runs.iter().map(|r| r[i]).collect()
}

/// Booking 0 of `runs` (the identity) holds to first order in Ts; booking `wrong`, which leaves a term out,
/// stays off by more than `floor` of the dissipation.
fn assert_tells_apart<const B: usize>(what: &str, runs: &[[f64; B]], wrong: usize, floor: f64) {
    eprintln!("{what}: {runs:?}");
    assert_first_order(what, &column(runs, 0));
    assert_off(
        &format!("{what}, booking {wrong}"),
        &column(runs, wrong),
        floor,
    );
}

// ---------------------------------------------------------------------------------------------------------
// Theorem 3.3

/// The inner law of every run: K_D = diag(15, 8), Λ = diag(50, 20) (Case 4's), φ0 exact, the vessel
/// unknown (φ̂1,nom = 0) and the nominal rates `rates`.
fn case_4_law(rates: Vector<2>) -> InnerLaw<NskThesis, 2, 3, 2> {
    let nominal = NominalModel::new(NskThesis, NskThesis.phi0(), Vector::zeros(), rates);
    InnerLaw::new(nominal, Gains::diagonal([15.0, 8.0], [50.0, 20.0])).unwrap()
}

type Case4 = PolynomialAdaptive<NskThesis, 2, 3, 2, 2>;

/// Γ0 = Γ1 = diag(0.2, 0.02) of the Theorem 3.3 runs.
const GAMMA_3_3: [f64; 2] = [0.2, 0.02];

/// Theorem 3.3 of order 1 (K = 2, Case 4's structure) on `law`.
fn case_4(law: InnerLaw<NskThesis, 2, 3, 2>, ts: f64) -> Case4 {
    PolynomialAdaptive::new(law, [Vector::from(GAMMA_3_3); 2], ts).unwrap()
}

/// ½ Σ k̃jᵀ Γj⁻¹ k̃j with k̃ = k̂ − k, and Σ k̃jᵀ (k̂j − k̂j(0)).
fn coefficient_terms(c: &Case4, truth: &[Vector<2>; 2], start: &[Vector<2>; 2]) -> (f64, f64) {
    let gamma = Vector::from(GAMMA_3_3);
    let mut v = 0.0;
    let mut leak = 0.0;
    for j in 0..2 {
        let k_tilde = c.coefficients()[j] - truth[j];
        v += 0.5 * k_tilde.component_div(&gamma).dot(&k_tilde);
        leak += k_tilde.dot(&(c.coefficients()[j] - start[j]));
    }
    (v, leak)
}

/// A Theorem 3.3 run pumping at `rate`, sampled at `ts`: the nominal rates `rates` carried in k̂1(0) or
/// left in φ̂2,nom, the σ-modification `sigma`. Booked three ways: the identity
/// `V̇ = −e_vᵀ(K_D + ½F)e_v − σ Σ k̃ᵀ(k̂ − k̂(0)) + e_vᵀY2φ̂2,nom` (the last term where the rates are left in
/// φ̂2,nom), the same without ½F, and without the σ and φ̂2,nom terms.
fn theorem_3_3(rate: f64, ts: f64, rates: [f64; 2], carried: bool, sigma: f64) -> [f64; 3] {
    let payload = Linear::pumping(rate);
    let rates = Vector::from(rates);
    let law = case_4_law(rates);
    let mut c = case_4(law, ts).with_sigma_modification(sigma).unwrap();
    if carried {
        c = c.with_nominal_rates_in_k1().unwrap();
    }
    let start = *c.coefficients();
    let truth = payload.coefficients();
    let left = if carried { Vector::zeros() } else { rates };
    let mut lp = Loop::new(payload, ts, c, &law);
    let b = lp.balance(samples(2.0, ts), |lp, a| {
        let (kinetic, d) = lp.kinetic(a);
        let (v_k, leak) = coefficient_terms(&lp.controller, &truth, &start);
        let half_f = 0.5 * a.s.e_v.dot(&(a.f * a.s.e_v));
        let extra = a.s.e_v.dot(&(a.y2 * left)) - sigma * leak;
        Terms::new(kinetic + v_k, [-d + extra, -d + half_f + extra, -d])
    });
    b.mismatch()
}

/// Ts, Ts/2, Ts/4 of the runs.
const TS: [f64; 3] = [1e-3, 5e-4, 2.5e-4];

/// `run` at each of `ts`.
fn at_each<T>(ts: &[f64], run: impl Fn(f64) -> T) -> Vec<T> {
    ts.iter().map(|&t| run(t)).collect()
}

#[test]
fn theorem_3_3_v_dot_is_minus_ev_kd_plus_half_f_ev_pumping_in_and_out() {
    for rate in [RATE, -RATE] {
        let runs = at_each(&TS, |ts| theorem_3_3(rate, ts, [0.0; 2], true, 0.0));
        // V̇ ≤ −e_vᵀK_D e_v is not the identity: ½F is several per cent of the dissipation
        assert_tells_apart(&format!("3.3, ṁ = {rate}, without ½F"), &runs, 1, 0.01);
    }
}

/// With nominal rates φ̂2,nom = (0.5, 0.005) left in the nominal model, V̇ keeps e_vᵀY2φ̂2,nom; carried in
/// k̂1(0) (`with_nominal_rates_in_k1`), the identity of the theorem holds again.
#[test]
fn theorem_3_3_needs_the_nominal_rates_in_k1() {
    let rates = [0.5, 0.005];
    for rate in [RATE, -RATE] {
        let carried = at_each(&TS[..2], |ts| theorem_3_3(rate, ts, rates, true, 0.0));
        assert_first_order(&format!("carried, ṁ = {rate}"), &column(&carried, 0));
        let left = at_each(&TS[..2], |ts| theorem_3_3(rate, ts, rates, false, 0.0));
        assert_tells_apart(
            &format!("3.3, ṁ = {rate}, rates left in φ̂2,nom"),
            &left,
            2,
            0.01,
        );
    }
}

/// The σ-modification adds −σ Σ k̃jᵀ(k̂j − k̂j(0)) to V̇, from the nominal rates in k̂1(0).
#[test]
fn theorem_3_3_with_the_sigma_modification() {
    let runs = at_each(&TS[..2], |ts| {
        theorem_3_3(RATE, ts, [0.01, 0.001], true, 5.0)
    });
    assert_tells_apart("3.3, σ = 5, σ unbooked", &runs, 2, 0.01);
}

// ---------------------------------------------------------------------------------------------------------
// Theorems 3.2 and 3.4

/// k_r, ε and the scalar Γ = γ of the 3.2 / 3.4 runs: gentler than section 4.4's (whose sampled loop
/// needs Ts ≲ 0.1 ms), so that Ts = 1 ms … 0.25 ms are all well inside the sampled loop's stability.
const KR: f64 = 0.05;
const EPS: f64 = 0.05;
const GAMMA: f64 = 0.01;

/// The bound-estimate gains of the 3.2 / 3.4 runs: Γ = γ on both joints, so that both entries of ρ̂1 are
/// equal and the law is the theorem's scalar one; ρ2 over [Y1 Y2].
fn bound_gains() -> AdaptiveRobustGains<2> {
    AdaptiveRobustGains {
        kr: KR,
        eps: EPS,
        gamma: Vector::repeat(GAMMA),
        norm: RegressorNorm::TimeVarying,
    }
}

/// The scalar ρ̂1 of a per-joint estimate whose entries must be equal.
fn scalar(rho: Vector<2>) -> f64 {
    assert_eq!(rho[0], rho[1], "Γ = γ I keeps the entries of ρ̂1 equal");
    rho[0]
}

/// The inner law of the 3.2 / 3.4 runs: the vessel unknown, no nominal rates.
fn blind_law() -> InnerLaw<NskThesis, 2, 3, 2> {
    case_4_law(Vector::zeros())
}

/// ρ1 = max ‖φ̃‖² over the run (φ̃ = −φ, the vessel being unknown).
fn rho1(payload: &Linear, duration: f64) -> f64 {
    let norm2 = |t: f64| {
        let (p1, p2) = payload.at(t);
        p1.norm_squared() + p2.norm_squared()
    };
    norm2(0.0).max(norm2(duration))
}

/// e_vᵀτ1 of (3.23) and ρ̂1' of (3.24) for the bound estimate ρ̂1, with the layer (Theorem 3.2) or without
/// it (Theorem 3.4 before t_ε, where ρ̂1 still freezes inside ‖e_v‖ ≤ ε).
fn outer(a: &At, rho1_hat: f64, layer: bool) -> (f64, f64) {
    let n = a.s.e_v.norm();
    let rho = rho1_hat / KR + 0.25 * KR * a.y_norm2;
    let ev_tau1 = if n > EPS || !layer {
        -n * rho
    } else {
        -n * n / EPS * rho
    };
    let rate = if n > EPS { GAMMA / KR * n } else { 0.0 };
    (ev_tau1, rate)
}

/// e_vᵀτ1 and ρ̂1' of the controller at this sample: a copy of it stepped on the loop's state, its τ less
/// the inner law's τ0 (3.10), and its estimate's change over the step divided by Ts.
fn controllers_outer(
    lp: &Loop<AdaptiveRobust<NskThesis, 2, 3, 2>>,
    law: &InnerLaw<NskThesis, 2, 3, 2>,
    a: &At,
    ts: f64,
) -> (f64, f64) {
    let (q, qd) = lp.sim.state();
    let (m, r) = (Measurement { q, qd }, reference(a.t));
    let mut probe = lp.controller;
    let tau = probe.step(a.t, &m, &r).unwrap();
    let (s, y) = law.prepare(a.t, &m, &r).unwrap();
    let tau1 = tau - law.torque(&s, &y);
    let rate = (scalar(probe.rho1()) - scalar(lp.controller.rho1())) / ts;
    (a.s.e_v.dot(&tau1), rate)
}

/// A Theorem 3.2 run pumping at `rate`, sampled at `ts`, booked as `V̇ = −e_vᵀ(K_D + ½F)e_v + R` and
/// without ½F; at every sample R is held to the proof's bounds.
fn theorem_3_2(rate: f64, ts: f64) -> [f64; 2] {
    let payload = Linear::pumping(rate);
    let law = blind_law();
    let c = AdaptiveRobust::new(law, bound_gains(), ts).unwrap();
    let rho1 = rho1(&payload, 2.0);
    let mut lp = Loop::new(payload, ts, c, &law);
    let b = lp.balance(samples(2.0, ts), |lp, a| {
        let (kinetic, d) = lp.kinetic(a);
        let rho1_hat = scalar(lp.controller.rho1());
        // The controller's own τ1 and ρ̂1' (a copy stepped at this sample), held to (3.23)–(3.24) as
        // `outer` writes them; R is booked with the controller's, so that its bounds test the controller.
        let (ev_tau1, rho_rate) = controllers_outer(lp, &law, a, ts);
        let (want_tau1, want_rate) = outer(a, rho1_hat, true);
        let scale = want_tau1.abs().max(1.0);
        assert!(
            (ev_tau1 - want_tau1).abs() <= 1e-9 * scale && (rho_rate - want_rate).abs() <= 1e-9 * want_rate.max(1.0),
            "t = {}: the controller's e_vᵀτ1, ρ̂1' = {ev_tau1}, {rho_rate}; (3.23)–(3.24): {want_tau1}, {want_rate}",
            a.t
        );
        let r = a.s.e_v.dot(&a.y_phi) + ev_tau1 - (rho1 - rho1_hat) * rho_rate / GAMMA;
        let n = a.s.e_v.norm();
        let bound = if n > EPS {
            0.0
        } else {
            EPS * (rho1 / KR + 0.25 * KR * a.y_norm2)
        };
        assert!(
            r <= bound + 1e-9 * bound.max(1.0),
            "t = {}: R = {r} > {bound}",
            a.t
        );
        let v = kinetic + 0.5 * (rho1 - rho1_hat).powi(2) / GAMMA;
        let half_f = 0.5 * a.s.e_v.dot(&(a.f * a.s.e_v));
        Terms::new(v, [-d + r, -d + half_f + r])
    });
    b.mismatch()
}

/// Theorem 3.2 with the layer: the identity, and at every sample R ≤ 0 outside the layer and
/// R ≤ ε(ρ1/k_r + ρ2) inside (asserted inside [`theorem_3_2`]).
#[test]
fn theorem_3_2_v_dot_balances_pumping_in_and_out() {
    for rate in [RATE, -RATE] {
        let runs = at_each(&TS, |ts| theorem_3_2(rate, ts));
        assert_tells_apart(&format!("3.2, ṁ = {rate}, without ½F"), &runs, 1, 0.01);
    }
}

/// A Theorem 3.4 run pumping at `rate`, sampled at `ts`, t_ε = 1 s, K_I = diag(12, 1): booked up to the
/// first sample after t_ε as Theorem 3.2 without the layer, then with V of (3.37), with and without
/// ∫ ψᵀ d(Yφ̃).
fn theorem_3_4(rate: f64, ts: f64) -> ([f64; 1], [f64; 2]) {
    let payload = Linear::pumping(rate);
    let law = blind_law();
    let ki = Matrix::<2, 2>::from_diagonal(&Vector::<2>::new(12.0, 1.0));
    let t_eps = 1.0;
    let gains = IntegralSaturationGains {
        adaptive: bound_gains(),
        ki,
        t_eps,
    };
    let c = IntegralSaturation::new(law, gains, ts).unwrap();
    let rho1 = rho1(&payload, 2.0);
    let mut lp = Loop::new(payload, ts, c, &law);
    let before = (0..).take_while(|&k| k as f64 * ts <= t_eps).count();
    let first = lp.balance(before, |lp, a| {
        let (kinetic, d) = lp.kinetic(a);
        let rho1_hat = scalar(lp.controller.rho1());
        let (ev_tau1, rho_rate) = outer(a, rho1_hat, false);
        let r = a.s.e_v.dot(&a.y_phi) + ev_tau1 - (rho1 - rho1_hat) * rho_rate / GAMMA;
        Terms::new(kinetic + 0.5 * (rho1 - rho1_hat).powi(2) / GAMMA, [-d + r])
    });
    let ki_inv = ki.try_inverse().unwrap();
    let after = lp.balance(samples(2.0, ts) - before, |lp, a| {
        let (kinetic, d) = lp.kinetic(a);
        let rho_f = scalar(lp.controller.rho1());
        let psi = ki_inv * a.y_phi - lp.controller.integral();
        let v = kinetic + 0.5 * (rho1 - rho_f).powi(2) / GAMMA + 0.5 * psi.dot(&(ki * psi));
        let layer = a.s.e_v.norm_squared() / EPS * (rho_f / KR + 0.25 * KR * a.y_norm2);
        Terms {
            v,
            rates: [-d - layer; 2],
            psi: [psi, Vector::zeros()],
            w: a.y_phi,
        }
    });
    (first.mismatch(), after.mismatch())
}

/// Theorem 3.4: before t_ε the bookkeeping of Theorem 3.2 without a layer; after it, V of (3.37) with
/// ψᵀ d(Yφ̃)/dt, without which (3.39) is off by far more than the dissipation itself.
#[test]
fn theorem_3_4_v_dot_balances_before_and_after_t_eps() {
    for rate in [RATE, -RATE] {
        let runs = at_each(&TS, |ts| theorem_3_4(rate, ts));
        let before: Vec<f64> = runs.iter().map(|r| r.0[0]).collect();
        let after: Vec<[f64; 2]> = runs.iter().map(|r| r.1).collect();
        eprintln!("3.4 before t_ε, ṁ = {rate}: {before:?}");
        assert_first_order(&format!("3.4 before t_ε, ṁ = {rate}"), &before);
        assert_tells_apart(
            &format!("3.4 after t_ε, ṁ = {rate}, as (3.39)"),
            &after,
            1,
            1.0,
        );
    }
}
