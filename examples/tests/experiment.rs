//! Must-show 3: the simulated experiment (section 4.4 gains, rig sensing and actuation, bearing friction,
//! on the NSK model generated from its URDF) against chapter 5's qualitative findings, as specified and in
//! each labelled variant of issue 16. Each finding the README's section on the thesis experiment claims for
//! a variant is a test here; a chapter-5 finding that does not reproduce in a variant is kept as an
//! `#[ignore]`d test with the reason. No figure is hard-coded: every test compares runs with runs.

mod common;

use std::sync::OnceLock;
use tvdyn::sim::Schedule;
use tvdyn_examples::experiment::{
    self, Case, Error, Label, Options, Run, Scenario, Variant, SAMPLES_PER_CYCLE,
};
use tvdyn_robots::NskTwoLink;

fn runs() -> &'static [Run] {
    static RUNS: OnceLock<Vec<Run>> = OnceLock::new();
    RUNS.get_or_init(|| experiment::run_all(NskTwoLink, &Options::default()).unwrap())
}

fn get(variant: Variant, case: Case, scenario: Scenario) -> &'static Run {
    runs()
        .iter()
        .find(|r| r.variant == variant && r.case == case && r.scenario == scenario)
        .unwrap()
}

fn spec(case: Case, scenario: Scenario) -> &'static Run {
    get(Variant::AsSpecified, case, scenario)
}

/// Case 4 as specified but with `opts` (the sensitivity runs).
fn case_4_with(scenario: Scenario, opts: &Options) -> Result<Run, Error> {
    case_4_setup(scenario, &Variant::AsSpecified.setup(), opts)
}

/// Case 4 as `setup` builds it (labelled as specified: a sensitivity run, not a variant of the table).
fn case_4_setup(
    scenario: Scenario,
    setup: &experiment::Setup,
    opts: &Options,
) -> Result<Run, Error> {
    let label = Label {
        case: Case::Adaptive,
        scenario,
        variant: Variant::AsSpecified,
    };
    experiment::run_setup(NskTwoLink, label, setup, opts)
}

/// RMS of e2 over the last two cycles.
fn last_cycles_e2(run: &Run) -> f64 {
    let c = &run.metrics.cycle_rms_e;
    let n = c.len();
    ((c[n - 1][1].powi(2) + c[n - 2][1].powi(2)) / 2.0).sqrt()
}

/// RMS of e2 over the last cycle.
fn last_e2(run: &Run) -> f64 {
    run.metrics.last_cycle_rms_e[1]
}

/// The variants that run every controller, so that controllers compare within them.
fn every_controller_variants() -> impl Iterator<Item = Variant> {
    Variant::ALL.into_iter().filter(|v| {
        let setup = v.setup();
        setup.cases == Case::ALL && Scenario::THESIS.iter().all(|s| setup.scenarios.contains(s))
    })
}

#[test]
fn table_has_every_run_in_the_json_form() {
    let v = experiment::table_json(runs());
    let list = v["runs"].as_array().unwrap();
    let expected: usize = Variant::ALL
        .iter()
        .map(|v| v.setup().cases.len() * v.setup().scenarios.len())
        .sum();
    assert_eq!(list.len(), expected);
    assert_eq!(runs().len(), expected);
    // the runs as specified come first, in the order they always had
    let mut first = list.iter();
    for case in Case::ALL {
        for scenario in Scenario::THESIS {
            let r = first.next().unwrap();
            assert_eq!(r["controller"], case.name());
            assert_eq!(r["scenario"], scenario.name());
            assert_eq!(r["variant"], "as_specified");
        }
    }
    // an external interface: the keys it always had, plus "variant", and no other
    let mut keys = vec![
        "controller",
        "cycle_rms_e",
        "final_estimates",
        "last_cycle_max_e",
        "last_cycle_rms_e",
        "max_e",
        "peak_torque",
        "rms_e",
        "saturated_fraction",
        "scenario",
        "variant",
    ];
    keys.sort_unstable();
    for (r, run) in list.iter().zip(runs()) {
        let mut got: Vec<&str> = r.as_object().unwrap().keys().map(String::as_str).collect();
        got.sort_unstable();
        assert_eq!(got, keys);
        assert_eq!(r["variant"], run.variant.name());
        for key in [
            "rms_e",
            "max_e",
            "last_cycle_rms_e",
            "last_cycle_max_e",
            "peak_torque",
        ] {
            let a = r[key].as_array().unwrap();
            assert_eq!(a.len(), 2, "{key}");
            assert!(a
                .iter()
                .all(|x| x.as_f64().unwrap().is_finite() && x.as_f64().unwrap() >= 0.0));
        }
        assert_eq!(
            r["cycle_rms_e"].as_array().unwrap().len(),
            experiment::CYCLES
        );
        // every run tracks (no divergence), and the torque applied (after the actuator's clamp, end to end
        // through the metrics) stays within the motor limits
        let m = &run.metrics;
        assert!(m.max_e[0] < 0.5 && m.max_e[1] < 0.5, "{m:?}");
        assert!(
            m.peak_torque[0] <= 245.0 && m.peak_torque[1] <= 39.2,
            "{m:?}"
        );
        assert_eq!(run.rows.len(), experiment::CYCLES * SAMPLES_PER_CYCLE);
    }
}

#[test]
fn computed_torque_beats_pd_on_link_2() {
    for v in every_controller_variants() {
        for s in Scenario::THESIS {
            let pd = &get(v, Case::Pd, s).metrics;
            let ct = &get(v, Case::ComputedTorque, s).metrics;
            assert!(
                ct.rms_e[1] < pd.rms_e[1],
                "{v:?} {s:?}: ct {} pd {}",
                ct.rms_e[1],
                pd.rms_e[1]
            );
            assert!(
                ct.last_cycle_rms_e[1] < pd.last_cycle_rms_e[1],
                "{v:?} {s:?}"
            );
        }
    }
}

#[test]
fn pumping_in_degrades_pd_and_computed_torque_on_link_2_more_than_pumping_out() {
    for v in every_controller_variants() {
        for case in [Case::Pd, Case::ComputedTorque] {
            let inn = last_e2(get(v, case, Scenario::PumpIn));
            let out = last_e2(get(v, case, Scenario::PumpOut));
            assert!(
                inn > out,
                "{v:?} {case:?}: last-cycle e2 RMS pumping in {inn}, out {out}"
            );
        }
    }
}

/// Chapter 5's "pumping in degrades every controller more than pumping out" is not a finding here: over the
/// whole run (Case 3's link-2 error scatters by ±15% from cycle to cycle, so a last cycle can say either),
/// Cases 3 and 5 as specified, and Case 4 with the friction feed-forward, are not worse pumping in, to 2%.
#[test]
fn pumping_in_does_not_degrade_every_controller_more() {
    let exceptions = [
        (Variant::AsSpecified, Case::AdaptiveRobust),
        (Variant::AsSpecified, Case::IntegralSaturation),
        (Variant::FrictionFeedforward, Case::Adaptive),
    ];
    for (v, case) in exceptions {
        let inn = get(v, case, Scenario::PumpIn).metrics.rms_e[1];
        let out = get(v, case, Scenario::PumpOut).metrics.rms_e[1];
        eprintln!("{v:?} {case:?}: whole-run RMS e2 pumping in {inn:.3e}, out {out:.3e}");
        assert!(
            inn < 1.02 * out,
            "{v:?} {case:?}: pumping in {inn}, out {out}"
        );
    }
}

/// At the pump's rated 0.0315 kg/s the pump-out vessel stays the heavier one all run, and the PD and
/// computed-torque finding reverses: pumping out degrades them more.
#[test]
fn at_the_rated_flow_pumping_out_degrades_pd_and_computed_torque_more() {
    let rated = Options {
        flow_rate: 0.0315,
        ..Options::default()
    };
    for case in [Case::Pd, Case::ComputedTorque] {
        let [inn, out] = Scenario::THESIS.map(|scenario| {
            let label = Label {
                case,
                scenario,
                variant: Variant::AsSpecified,
            };
            last_e2(&experiment::run_case(NskTwoLink, label, &rated).unwrap())
        });
        assert!(inn < out, "{case:?}: pumping in {inn}, out {out}");
    }
}

/// The RMS of e1 in each cycle of `run`.
fn cycle_e1(run: &Run) -> Vec<f64> {
    run.metrics.cycle_rms_e.iter().map(|c| c[0]).collect()
}

/// Chapter 5 (Figs. 5.1, 5.2): "the tracking error of the first link is the same for each cycle" under PD:
/// here, every cycle's RMS e1 within 10% of the first's, in every variant and both scenarios. (The run's
/// whole RMS is the same pumping in and out, 1.38e-2 rad, but by symmetry: the pump-out mass at t is the
/// pump-in mass at 16 s − t, and each reference cycle is symmetric about its middle.)
#[test]
#[ignore = "does not reproduce: PD's link-1 error follows the payload, cycle by cycle, by 30% over the run \
            in every variant (pd_link_1_error_follows_the_payload_cycle_by_cycle)"]
fn pd_link_1_error_is_the_same_every_cycle() {
    for r in runs()
        .iter()
        .filter(|r| r.case == Case::Pd && Scenario::THESIS.contains(&r.scenario))
    {
        let e1 = cycle_e1(r);
        assert!(
            e1.iter().all(|e| (e - e1[0]).abs() <= 0.1 * e1[0]),
            "{}: {e1:?}",
            r.stem()
        );
    }
}

/// What PD's link-1 error does instead: it follows the payload that link 1 carries, rising in every cycle
/// pumping in and falling in every cycle pumping out, in every variant (the heavier the vessel, the larger
/// the error of a fixed-gain law).
#[test]
fn pd_link_1_error_follows_the_payload_cycle_by_cycle() {
    for r in runs()
        .iter()
        .filter(|r| r.case == Case::Pd && Scenario::THESIS.contains(&r.scenario))
    {
        let e1 = cycle_e1(r);
        let rising = e1.windows(2).all(|w| w[1] > w[0]);
        let falling = e1.windows(2).all(|w| w[1] < w[0]);
        let follows = match r.scenario {
            Scenario::PumpIn => rising,
            _ => falling,
        };
        assert!(follows, "{}: {e1:?}", r.stem());
        assert!(
            e1.iter().fold(0.0f64, |a, &e| a.max(e))
                > 1.2 * e1.iter().fold(f64::INFINITY, |a, &e| a.min(e))
        );
    }
}

/// `case` beats PD and computed torque on link 2 over the last two cycles of `variant`, in both scenarios.
fn assert_beats_pd_and_computed_torque(case: Case, variant: Variant) {
    for s in Scenario::THESIS {
        let [c, pd, ct] =
            [case, Case::Pd, Case::ComputedTorque].map(|c| last_cycles_e2(get(variant, c, s)));
        assert!(
            c < pd && c < ct,
            "{variant:?} {s:?}: {case:?} {c}, pd {pd}, computed torque {ct}"
        );
    }
}

#[test]
fn adaptive_robust_beats_pd_and_computed_torque_on_link_2_over_the_last_cycles() {
    for v in every_controller_variants() {
        assert_beats_pd_and_computed_torque(Case::AdaptiveRobust, v);
    }
}

/// Cases 3 and 5 hold the link-2 motor at its limit for more than half of the samples (bang-bang
/// chatter), with or without the friction feed-forward; no other run pumping in or out does for more than
/// 5% (Case 4 leaking: 5.6%).
#[test]
fn adaptive_robust_and_integral_saturation_chatter_on_link_2() {
    for r in runs()
        .iter()
        .filter(|r| Scenario::THESIS.contains(&r.scenario))
    {
        let sat = r.metrics.saturated_fraction[1];
        if matches!(r.case, Case::AdaptiveRobust | Case::IntegralSaturation) {
            assert!(sat > 0.5, "{}: {sat}", r.stem());
        } else {
            assert!(sat < 0.05, "{}: {sat}", r.stem());
        }
    }
}

/// With ideal sensing and no torque limits, Cases 3 and 5 diverge at Ts = 2 ms: on the rig, its sensing and
/// actuator limits together (switched off at once here) are what keep them bounded.
#[test]
fn adaptive_robust_and_integral_saturation_diverge_without_the_rig_limits() {
    let ideal = Options {
        rig_sensing: false,
        ..Options::default()
    };
    for case in [Case::AdaptiveRobust, Case::IntegralSaturation] {
        let label = Label {
            case,
            scenario: Scenario::PumpIn,
            variant: Variant::AsSpecified,
        };
        let err = experiment::run_case(NskTwoLink, label, &ideal).unwrap_err();
        assert!(
            matches!(err, Error::Simulation(tvdyn::sim::SimError::Diverged { t }) if t < 0.5),
            "{case:?}: {err}"
        );
    }
}

#[test]
#[ignore = "does not reproduce as specified: with the section-4.4 Γ, unmodelled friction and rig sensing, \
            Case 4's estimates drift late in the run and its last-cycle link-2 error exceeds PD's (README: \
            the thesis experiment)"]
fn adaptive_beats_pd_and_computed_torque_on_link_2_over_the_last_cycles() {
    assert_beats_pd_and_computed_torque(Case::Adaptive, Variant::AsSpecified);
}

#[test]
fn with_the_friction_feedforward_adaptive_beats_pd_and_computed_torque_on_link_2() {
    assert_beats_pd_and_computed_torque(Case::Adaptive, Variant::FrictionFeedforward);
}

/// Chapter 5's conclusion, "adaptive robust and pure adaptive are the best": with the friction compensated
/// for every controller, Cases 4 and 3 have the two smallest last-cycle link-2 errors, in that order.
#[test]
fn with_the_friction_feedforward_adaptive_and_adaptive_robust_are_the_best_on_link_2() {
    let v = Variant::FrictionFeedforward;
    for s in Scenario::THESIS {
        let mut ranked: Vec<(f64, Case)> = Case::ALL
            .iter()
            .map(|&c| (last_e2(get(v, c, s)), c))
            .collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(
            [ranked[0].1, ranked[1].1],
            [Case::Adaptive, Case::AdaptiveRobust],
            "{s:?}: {ranked:?}"
        );
    }
}

/// Friction, not sampling, separates the simulation from the thesis: without the rig's sensing but with
/// the friction, Case 4's last-cycle e2 stays 3× above what it is without the friction; the friction
/// feed-forward, with the rig's sensing on, brings it within 10% of the frictionless figure.
#[test]
fn friction_not_sensing_is_what_makes_case_4_drift() {
    let no_sensing = Options {
        rig_sensing: false,
        ..Options::default()
    };
    let no_friction = Options {
        friction: false,
        ..Options::default()
    };
    for s in Scenario::THESIS {
        let with_friction = last_e2(&case_4_with(s, &no_sensing).unwrap());
        let frictionless = last_e2(&case_4_with(s, &no_friction).unwrap());
        let compensated = last_e2(get(Variant::FrictionFeedforward, Case::Adaptive, s));
        assert!(
            with_friction > 3.0 * frictionless,
            "{s:?}: ideal sensing {with_friction}, no friction {frictionless}"
        );
        assert!(
            (compensated - frictionless).abs() < 0.1 * frictionless,
            "{s:?}: feed-forward {compensated}, no friction {frictionless}"
        );
    }
}

/// Over the last cycle each k̂ moves by less than 10% of its largest magnitude in the run.
fn assert_estimates_settle(run: &Run) {
    let rows = &run.rows;
    let end = rows.len() - 1;
    for i in 0..4 {
        let largest = rows
            .iter()
            .map(|r| r.estimates[i].abs())
            .fold(0.0, f64::max);
        let drift = (rows[end].estimates[i] - rows[end - SAMPLES_PER_CYCLE].estimates[i]).abs();
        assert!(
            drift < 0.1 * largest,
            "{}: estimate {} drifts {drift} over the last cycle (largest {largest})",
            run.stem(),
            run.case.estimate_names()[i]
        );
    }
}

#[test]
#[ignore = "does not reproduce as specified: with rig sensing and bearing friction the Case-4 estimates \
            still move by more than 10% of their size in the last cycle (README: the thesis experiment)"]
fn adaptive_estimates_converge_to_fixed_values() {
    for s in Scenario::THESIS {
        assert_estimates_settle(spec(Case::Adaptive, s));
    }
}

#[test]
fn with_pau8_gains_or_the_sigma_modification_the_adaptive_estimates_converge() {
    for v in [Variant::Pau8Gains, Variant::SigmaModification] {
        for s in Scenario::THESIS {
            assert_estimates_settle(get(v, Case::Adaptive, s));
        }
    }
}

/// Case 4 as specified but without the friction, and with the friction feed-forward, each in `scenario`.
fn frictionless_case_4(scenario: Scenario) -> [Run; 2] {
    let no_friction = Options {
        friction: false,
        ..Options::default()
    };
    let compensated = get(Variant::FrictionFeedforward, Case::Adaptive, scenario);
    [
        case_4_with(scenario, &no_friction).unwrap(),
        compensated.clone(),
    ]
}

#[test]
fn without_friction_or_with_its_feedforward_pumping_in_the_adaptive_estimates_converge() {
    for run in frictionless_case_4(Scenario::PumpIn) {
        assert_estimates_settle(&run);
    }
}

#[test]
#[ignore = "does not reproduce pumping out: without the friction, or with its feed-forward, k̂1 of m_p still \
            moves by about 20% of its size in the last cycle (README: the thesis experiment)"]
fn without_friction_or_with_its_feedforward_pumping_out_the_adaptive_estimates_converge() {
    for run in frictionless_case_4(Scenario::PumpOut) {
        assert_estimates_settle(&run);
    }
}

/// The true coefficients of (3.32), φ1 = k0 + k1 t (m_p part), while the vessel fills or empties.
fn true_mass_coefficients(scenario: Scenario) -> (f64, f64) {
    let payload = experiment::Payload {
        scenario,
        rate: experiment::FLOW_RATE,
    };
    let (phi1, phi2) = payload.at(0.0);
    (phi1[0], phi2[0])
}

/// "We do not know if these are the true values": they are not. Where the estimates settle, k̂0 of m_p
/// ends below a tenth of the true k0: [Y1, Y1 t + Y2] is nearly collinear over 16 s, so the data do not
/// separate k0 from k1. With the friction compensated, pumping in, the estimated mass itself,
/// φ̂1(t) = k̂0 + k̂1 t, still ends within 10% of m_p: the sum is identified, not the split.
#[test]
fn the_settled_adaptive_coefficients_are_not_the_true_ones() {
    let mut settled: Vec<Run> = frictionless_case_4(Scenario::PumpIn).into();
    for v in [Variant::Pau8Gains, Variant::SigmaModification] {
        settled.extend(Scenario::THESIS.map(|s| get(v, Case::Adaptive, s).clone()));
    }
    for run in &settled {
        let (k0, _) = true_mass_coefficients(run.scenario);
        let k0_hat = run.rows.last().unwrap().estimates[0];
        assert!(
            k0_hat.abs() < 0.1 * k0,
            "{}: k̂0 = {k0_hat}, k0 = {k0}",
            run.stem()
        );
    }
    let run = get(
        Variant::FrictionFeedforward,
        Case::Adaptive,
        Scenario::PumpIn,
    );
    let end = run.rows.last().unwrap();
    let m_hat = end.estimates[0] + end.estimates[2] * end.t;
    assert!(
        (m_hat - end.phi1[0]).abs() < 0.1 * end.phi1[0],
        "m̂_p = {m_hat}, m_p = {}",
        end.phi1[0]
    );
}

/// Over the last two cycles, `run` beats PD as specified but trails computed torque as specified, on link 2.
fn assert_between_pd_and_computed_torque(run: &Run) {
    let last = last_cycles_e2(run);
    let [pd, ct] = [Case::Pd, Case::ComputedTorque].map(|c| last_cycles_e2(spec(c, run.scenario)));
    assert!(
        ct < last && last < pd,
        "{}: {last}, pd {pd}, computed torque {ct}",
        run.stem()
    );
}

/// pau8.c's gains remove the late blow-up of Case 4 (its link-2 error falls from the first cycle to the
/// last, and the last cycle is under a third of the as-specified one), and it beats PD, but it still trails
/// computed torque.
#[test]
fn with_pau8_gains_adaptive_improves_every_cycle_but_trails_computed_torque() {
    for s in Scenario::THESIS {
        let run = get(Variant::Pau8Gains, Case::Adaptive, s);
        let c = &run.metrics.cycle_rms_e;
        assert!(
            c.windows(2).all(|w| w[1][1] <= w[0][1]),
            "{s:?}: per-cycle RMS e2 {c:?}"
        );
        assert!(
            3.0 * last_e2(run) < last_e2(spec(Case::Adaptive, s)),
            "{s:?}"
        );
        assert_between_pd_and_computed_torque(run);
    }
}

/// The cycle-8 blow-up is the text's Γ2 = 0.025 on k̂1 of I_p: with either gain set, 0.025 there makes the
/// last cycle's link-2 error more than 3× the 6th cycle's, and pau8.c's 0.003 there keeps the last cycle
/// below the 6th.
#[test]
fn the_late_blow_up_is_the_text_gain_on_k1_of_i_p() {
    let (text, pau8) = (
        experiment::gains::ADAPTIVE_GAMMA,
        experiment::gains::PAU8_GAMMA,
    );
    let with_k1_i = |(g0, g1): ([f64; 2], [f64; 2]), k1_i: f64| (g0, [g1[0], k1_i]);
    for (gamma, blows_up) in [
        (with_k1_i(text, 0.003), false),
        (with_k1_i(pau8, 0.025), true),
    ] {
        for scenario in Scenario::THESIS {
            let setup = experiment::Setup {
                adaptive_gamma: gamma,
                ..Variant::AsSpecified.setup()
            };
            let run = case_4_setup(scenario, &setup, &Options::default()).unwrap();
            let c = &run.metrics.cycle_rms_e;
            let (sixth, last) = (c[5][1], c[7][1]);
            assert_eq!(
                last > 3.0 * sixth,
                blows_up,
                "{gamma:?} {scenario:?}: {c:?}"
            );
            assert_eq!(last < sixth, !blows_up, "{gamma:?} {scenario:?}: {c:?}");
        }
    }
}

/// Differencing the error as pau8.c does changes Case 4's last-cycle link-2 error by less than 20%: the
/// error rate is not why Case 4 drifts, and with it Case 4 still trails PD.
#[test]
fn pau8_error_rate_does_not_change_the_adaptive_finding() {
    for s in Scenario::THESIS {
        let differenced = last_e2(get(Variant::Pau8ErrorRate, Case::Adaptive, s));
        let measured = last_e2(spec(Case::Adaptive, s));
        assert!(
            (differenced - measured).abs() < 0.2 * measured,
            "{s:?}: differenced {differenced}, measured {measured}"
        );
        assert!(differenced > last_e2(spec(Case::Pd, s)), "{s:?}");
    }
}

/// The σ-modification keeps the estimates near k̂(0) and removes the late blow-up (the last cycle's max e2
/// under half of the as-specified one); Case 4 then beats PD but trails computed torque.
#[test]
fn with_the_sigma_modification_adaptive_stays_bounded_but_trails_computed_torque() {
    for s in Scenario::THESIS {
        let run = get(Variant::SigmaModification, Case::Adaptive, s);
        let max = run.metrics.last_cycle_max_e[1];
        assert!(
            2.0 * max < spec(Case::Adaptive, s).metrics.last_cycle_max_e[1],
            "{s:?}"
        );
        assert_between_pd_and_computed_torque(run);
    }
}

/// σ = 300 is the smallest of the sweep 30, 100, 300, 1000 with which Case 4's last-cycle max e2 is within
/// twice computed torque's in both scenarios.
#[test]
fn sigma_is_the_smallest_of_the_sweep_that_stops_the_blow_up() {
    let within = |sigma: f64| {
        Scenario::THESIS.iter().all(|&scenario| {
            let setup = experiment::Setup {
                sigma,
                ..Variant::SigmaModification.setup()
            };
            let run = case_4_setup(scenario, &setup, &Options::default()).unwrap();
            let ct = spec(Case::ComputedTorque, scenario)
                .metrics
                .last_cycle_max_e[1];
            run.metrics.last_cycle_max_e[1] < 2.0 * ct
        })
    };
    assert_eq!(experiment::gains::SIGMA, 300.0);
    assert_eq!([30.0, 100.0, 300.0].map(within), [false, false, true]);
}

/// ρ̂1 of Cases 3 and 5 never decreases (its rate (Γ_i/k_r)‖e_v‖ is zero or positive) and its two entries
/// keep the ratio Γ = diag(2, 1) gives them (each integrates the same ‖e_v‖ with its own γ_i, per joint);
/// Case 5's is frozen after t_ε = 10 s. (Case 3's does not settle: on the rig e_v stays outside the layer,
/// and ρ̂1 grows about linearly to 3.4 at 16 s.)
#[test]
fn adaptive_robust_bound_estimates_grow_per_joint_and_case_5_freezes_them() {
    for r in runs() {
        if !matches!(r.case, Case::AdaptiveRobust | Case::IntegralSaturation) {
            continue;
        }
        let rho = |row: &experiment::Row| [row.estimates[0], row.estimates[1]];
        assert!(
            r.rows.windows(2).all(|w| {
                let (a, b) = (rho(&w[0]), rho(&w[1]));
                b[0] >= a[0] && b[1] >= a[1]
            }),
            "{}",
            r.stem()
        );
        let last = rho(r.rows.last().unwrap());
        assert!(
            last[1] > 0.0 && (last[0] / last[1] - 2.0).abs() < 1e-9,
            "{}: {last:?}",
            r.stem()
        );
        if r.case == Case::IntegralSaturation {
            let mut after = r
                .rows
                .iter()
                .filter(|row| row.t > experiment::gains::T_EPS + 0.01);
            let first = after.next().unwrap().estimates;
            assert!(after.all(|row| row.estimates[..2] == first[..2]));
        }
    }
}

/// Every text of the written SVG plots (titles, legends, tick labels) lies off the data: no point of a
/// series falls inside a text's box. Before the legends had a band of their own, the comparison plot's
/// legend sat on the link-2 errors.
#[test]
fn no_text_of_a_plot_covers_its_data() {
    let dir = std::env::temp_dir().join(format!("tvdyn-plots-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    tvdyn_examples::plot::plot_comparison(&dir, runs()).unwrap();
    for run in runs() {
        tvdyn_examples::plot::plot_run(&dir, run).unwrap();
    }
    let mut plots = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        common::assert_no_text_covers_data(&entry.unwrap().path());
        plots += 1;
    }
    assert_eq!(plots, runs().len() + Variant::ALL.len());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Issue 12, the leak and spout scenarios: the same draining as pumping out, the water leaving with the
/// vessel or through its spout. At the thesis' 0.206 kg/s the vessel's F term is a fraction of a newton-metre
/// beside link 2's 14 N·m, so PD and computed torque (neither uses F) end within 2% of pumping out on link 2.
#[test]
fn how_the_water_leaves_barely_moves_pd_and_computed_torque() {
    for case in [Case::Pd, Case::ComputedTorque] {
        let out = last_e2(spec(case, Scenario::PumpOut));
        for s in Scenario::FLUX {
            let e2 = last_e2(spec(case, s));
            assert!(
                (e2 / out - 1.0).abs() < 0.02,
                "{case:?} {s:?}: {e2} vs pumping out {out}"
            );
            // ... and whether their model knows the flux does not matter to them at all.
            let thesis = get(Variant::AtRestModel, case, s);
            assert_eq!(
                thesis.metrics.rms_e,
                spec(case, s).metrics.rms_e,
                "{case:?} {s:?}"
            );
        }
    }
}

/// The laws whose regressor carries F (Cases 3 and 5) track link 2 better on the plant's own flux model than
/// on the thesis' at-rest model, leaking and spouting: what the mismatch costs them. Over the whole run, as
/// their link-2 errors scatter by ±15% from cycle to cycle (Case 3 spouting: the last cycle favours its
/// own model, the last two the at-rest one).
#[test]
fn the_at_rest_model_costs_the_adaptive_robust_laws_on_a_leak_and_a_spout() {
    for case in [Case::AdaptiveRobust, Case::IntegralSaturation] {
        for s in Scenario::FLUX {
            let (own, thesis) = (
                spec(case, s).metrics.rms_e[1],
                get(Variant::AtRestModel, case, s).metrics.rms_e[1],
            );
            eprintln!("{case:?} {s:?}: own flux model {own:.3e}, at-rest model {thesis:.3e}");
            assert!(
                own < thesis,
                "{case:?} {s:?}: own flux model {own}, at-rest model {thesis}"
            );
        }
    }
}

/// Case 4, whose estimates drift in every scenario (above), moves by more than a fifth either way with the
/// model's flux: the mismatch is not what limits it.
#[test]
fn case_4_moves_with_the_flux_model_either_way() {
    for s in Scenario::FLUX {
        let own = last_e2(spec(Case::Adaptive, s));
        let thesis = last_e2(get(Variant::AtRestModel, Case::Adaptive, s));
        eprintln!("Case 4 {s:?}: own flux model {own:.3e}, at-rest model {thesis:.3e}");
        assert!((thesis / own - 1.0).abs() > 0.2, "{s:?}: {own} vs {thesis}");
    }
}
