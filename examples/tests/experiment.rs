//! Must-show 3: the simulated experiment (section 4.4 gains, rig sensing and actuation, bearing friction,
//! on the NSK model generated from its URDF) against chapter 5's qualitative findings. Findings that do not
//! reproduce are kept as `#[ignore]`d tests with the reason; the numbers are in the README's section on the thesis experiment.

use std::sync::OnceLock;
use tvdyn_examples::experiment::{self, Case, Options, Run, Scenario, SAMPLES_PER_CYCLE};
use tvdyn_robots::NskTwoLink;

fn runs() -> &'static [Run] {
    static RUNS: OnceLock<Vec<Run>> = OnceLock::new();
    RUNS.get_or_init(|| experiment::run_all(NskTwoLink, &Options::default()).unwrap())
}

fn get(case: Case, scenario: Scenario) -> &'static Run {
    runs()
        .iter()
        .find(|r| r.case == case && r.scenario == scenario)
        .unwrap()
}

/// RMS of e2 over the last two cycles.
fn last_cycles_e2(run: &Run) -> f64 {
    let c = &run.metrics.cycle_rms_e;
    let n = c.len();
    ((c[n - 1][1].powi(2) + c[n - 2][1].powi(2)) / 2.0).sqrt()
}

#[test]
fn table_has_every_run_in_the_json_form() {
    let v = experiment::table_json(runs());
    let list = v["runs"].as_array().unwrap();
    assert_eq!(list.len(), 10);
    for case in Case::ALL {
        for scenario in Scenario::ALL {
            let r = list
                .iter()
                .find(|r| r["controller"] == case.name() && r["scenario"] == scenario.name())
                .unwrap();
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
            // every run tracks (no divergence) and respects the motor limits
            let m = &get(case, scenario).metrics;
            assert!(m.max_e[0] < 0.5 && m.max_e[1] < 0.5, "{m:?}");
            assert!(
                m.peak_torque[0] <= 245.0 && m.peak_torque[1] <= 39.2,
                "{m:?}"
            );
        }
    }
    assert_eq!(runs()[0].rows.len(), experiment::CYCLES * SAMPLES_PER_CYCLE);
}

#[test]
fn computed_torque_beats_pd_on_link_2() {
    for s in Scenario::ALL {
        let (pd, ct) = (
            &get(Case::Pd, s).metrics,
            &get(Case::ComputedTorque, s).metrics,
        );
        assert!(
            ct.rms_e[1] < pd.rms_e[1],
            "{s:?}: ct {} pd {}",
            ct.rms_e[1],
            pd.rms_e[1]
        );
        assert!(ct.last_cycle_rms_e[1] < pd.last_cycle_rms_e[1], "{s:?}");
    }
}

#[test]
fn adaptive_robust_beats_pd_and_computed_torque_on_link_2_over_the_last_cycles() {
    for s in Scenario::ALL {
        let ar = last_cycles_e2(get(Case::AdaptiveRobust, s));
        let pd = last_cycles_e2(get(Case::Pd, s));
        let ct = last_cycles_e2(get(Case::ComputedTorque, s));
        assert!(
            ar < pd && ar < ct,
            "{s:?}: adaptive robust {ar}, pd {pd}, computed torque {ct}"
        );
    }
}

#[test]
#[ignore = "does not reproduce: with the section-4.4 Γ and rig sensing, Case 4's estimates drift late in the \
            run and its last-cycle link-2 error exceeds PD's (README: the thesis experiment)"]
fn adaptive_beats_pd_and_computed_torque_on_link_2_over_the_last_cycles() {
    for s in Scenario::ALL {
        let ad = last_cycles_e2(get(Case::Adaptive, s));
        let pd = last_cycles_e2(get(Case::Pd, s));
        let ct = last_cycles_e2(get(Case::ComputedTorque, s));
        assert!(
            ad < pd && ad < ct,
            "{s:?}: adaptive {ad}, pd {pd}, computed torque {ct}"
        );
    }
}

#[test]
fn pumping_in_degrades_pd_and_computed_torque_on_link_2_more_than_pumping_out() {
    for case in [Case::Pd, Case::ComputedTorque] {
        let inn = get(case, Scenario::PumpIn).metrics.last_cycle_rms_e[1];
        let out = get(case, Scenario::PumpOut).metrics.last_cycle_rms_e[1];
        assert!(
            inn > out,
            "{case:?}: last-cycle e2 RMS pumping in {inn}, out {out}"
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
            "{:?} {:?}: estimate {} drifts {drift} over the last cycle (largest {largest})",
            run.case,
            run.scenario,
            run.case.estimate_names()[i]
        );
    }
}

#[test]
#[ignore = "does not reproduce: with rig sensing and bearing friction the Case-4 estimates still move by more \
            than 10% of their size in the last cycle (README: the thesis experiment)"]
fn adaptive_estimates_converge_to_fixed_values() {
    for s in Scenario::ALL {
        assert_estimates_settle(get(Case::Adaptive, s));
    }
}

#[test]
fn adaptive_robust_bound_estimates_stay_bounded() {
    // ρ̂1 of Cases 3 and 5 is finite and non-negative; Case 5's is frozen after t_ε = 10 s.
    for s in Scenario::ALL {
        for case in [Case::AdaptiveRobust, Case::IntegralSaturation] {
            let run = get(case, s);
            assert!(run
                .rows
                .iter()
                .all(|r| r.estimates[..2].iter().all(|v| v.is_finite() && *v >= 0.0)));
        }
        let rows = &get(Case::IntegralSaturation, s).rows;
        let after = rows
            .iter()
            .filter(|r| r.t > experiment::gains::T_EPS + 0.01);
        let first = rows
            .iter()
            .find(|r| r.t > experiment::gains::T_EPS + 0.01)
            .unwrap()
            .estimates;
        assert!(after.into_iter().all(|r| r.estimates[..2] == first[..2]));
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
        let path = entry.unwrap().path();
        let svg = std::fs::read_to_string(&path).unwrap();
        let boxes = svg_text_boxes(&svg);
        let series = svg_series(&svg);
        assert!(
            !boxes.is_empty() && !series.is_empty(),
            "{}",
            path.display()
        );
        for (text, [x0, y0, x1, y1]) in &boxes {
            let covered = series
                .iter()
                .flatten()
                .find(|&&(x, y)| x > *x0 && x < *x1 && y > *y0 && y < *y1);
            assert!(
                covered.is_none(),
                "{}: the text {text:?} at [{x0}, {y0}]–[{x1}, {y1}] covers the data point {covered:?}",
                path.display()
            );
        }
        plots += 1;
    }
    assert_eq!(plots, runs().len() + 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The value of attribute `name` in the tag `tag`.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    tag[at..].split('"').next()
}

/// The unrotated texts of an SVG with their boxes [x0, y0, x1, y1]: the glyphs are at most a font size
/// high and 0.6 of it wide (sans-serif averages about 0.5), below the `y` that `dy="0.76em"` anchors.
fn svg_text_boxes(svg: &str) -> Vec<(String, [f64; 4])> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let (tag, rest) = t.split_once('>')?;
            if tag.contains("transform") {
                return None; // the rotated y-axis descriptions, left of the charts
            }
            let text = rest.split("</text>").next()?.trim().to_string();
            let num = |name| attribute(tag, name)?.parse::<f64>().ok();
            let (x, y, size) = (num("x")?, num("y")?, num("font-size")?);
            let width = 0.6 * size * text.chars().count() as f64;
            let x0 = match attribute(tag, "text-anchor") {
                Some("middle") => x - width / 2.0,
                Some("end") => x - width,
                _ => x,
            };
            Some((text, [x0, y, x0 + width, y + size]))
        })
        .collect()
}

/// The data series of an SVG: the polylines of more than a few points (grid lines have two).
fn svg_series(svg: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| {
            let points = attribute(p.split('>').next()?, "points")?;
            let xy: Vec<(f64, f64)> = points
                .split_whitespace()
                .filter_map(|pt| {
                    let (x, y) = pt.split_once(',')?;
                    Some((x.parse().ok()?, y.parse().ok()?))
                })
                .collect();
            (xy.len() > 10).then_some(xy)
        })
        .collect()
}
