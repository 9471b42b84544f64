//! The experiment's SVG plots (in the spirit of Figs. 5.1–5.13), written with plotters.
//!
//! Each panel has its title and legend in a band of its own above the chart ([`legend_layout`]), so that a
//! legend never covers the data (`tests/plots.rs` checks the written SVG).

use std::path::Path;

use plotters::prelude::*;

use crate::experiment::{self, Case, Run, Variant};

/// A plot written, or why not.
pub type PlotResult = Result<(), Box<dyn std::error::Error>>;

/// Colours of a panel's series, in order.
const COLORS: [RGBColor; 5] = [BLUE, RED, GREEN, MAGENTA, BLACK];

/// Where a panel's legend entries go: one row after another in a band above the chart, wrapping at
/// `width`; returns each entry's top-left corner and the band's height. The legend never covers the data
/// because it is not drawn on the chart at all.
pub fn legend_layout(names: &[&str], width: i32) -> (Vec<(i32, i32)>, u32) {
    const LEFT: i32 = 60;
    const TITLE: i32 = 24;
    const ROW: i32 = 18;
    let (mut x, mut y) = (LEFT, TITLE);
    let mut at = Vec::with_capacity(names.len());
    for name in names {
        // a 15-px line, a gap, the label (≈ 7 px a character at 13 px) and a gap before the next entry
        let w = 15 + 5 + 7 * name.chars().count() as i32 + 20;
        if x + w > width && x > LEFT {
            (x, y) = (LEFT, y + ROW);
        }
        at.push((x, y));
        x += w;
    }
    (at, (y + ROW + 4) as u32)
}

/// One panel: its title and legend in a band on top, the series of (t, y) below.
fn panel<DB: DrawingBackend, S: AsRef<str>>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    y_label: &str,
    t_end: f64,
    series: &[(S, Vec<(f64, f64)>)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let names: Vec<&str> = series.iter().map(|(name, _)| name.as_ref()).collect();
    let (entries, band) = legend_layout(&names, area.dim_in_pixel().0 as i32);
    let (header, body) = area.split_vertically(band);
    header.draw(&Text::new(title, (60, 4), ("sans-serif", 16)))?;
    for (i, (&(x, y), name)) in entries.iter().zip(&names).enumerate() {
        let color = COLORS[i % COLORS.len()];
        header.draw(&PathElement::new(
            vec![(x, y + 7), (x + 15, y + 7)],
            color.stroke_width(2),
        ))?;
        header.draw(&Text::new(*name, (x + 20, y), ("sans-serif", 13)))?;
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (_, s) in series {
        for &(_, y) in s {
            lo = lo.min(y);
            hi = hi.max(y);
        }
    }
    if !(lo.is_finite() && hi.is_finite()) {
        lo = -1.0;
        hi = 1.0;
    }
    let pad = ((hi - lo) * 0.05).max(1e-9);
    let mut chart = ChartBuilder::on(&body)
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))?;
    chart
        .configure_mesh()
        .x_desc("t [s]")
        .y_desc(y_label)
        .light_line_style(WHITE)
        .draw()?;
    for (i, (_, s)) in series.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        chart.draw_series(LineSeries::new(s.iter().copied(), color.stroke_width(1)))?;
    }
    Ok(())
}

/// Every `step`-th row (keeps the SVG files small).
fn decimate(run: &Run, f: impl Fn(&experiment::Row) -> f64) -> Vec<(f64, f64)> {
    run.rows.iter().step_by(4).map(|r| (r.t, f(r))).collect()
}

/// A tracking panel of [`plot_run`]: caption, y axis, series label, joint, and the joint's value in a row.
type Tracking<'a> = (
    &'a str,
    &'a str,
    &'a str,
    usize,
    fn(&experiment::Row, usize) -> f64,
);

/// Figs. 5.1–5.13: errors, torques and (for adaptive cases) the estimates of one run.
pub fn plot_run(dir: &Path, run: &Run) -> PlotResult {
    let path = dir.join(format!("{}.svg", run.stem()));
    let n_est = run.case.estimate_names().len();
    let rows = if n_est > 0 { 3 } else { 2 };
    let root = SVGBackend::new(&path, (1000, 300 * rows as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((rows, 2));
    let t_end = run.rows.last().map_or(1.0, |r| r.t);
    let title = match run.variant {
        Variant::AsSpecified => format!("{} / {}", run.case.name(), run.scenario.name()),
        v => format!(
            "{} / {} / {}",
            run.case.name(),
            run.scenario.name(),
            v.name()
        ),
    };
    let e1 = format!("{title}: e1");
    let e2 = format!("{title}: e2");
    let tracking: [Tracking<'_>; 4] = [
        (&e1, "e1 [rad]", "e1", 0, |r, j| r.e[j]),
        (&e2, "e2 [rad]", "e2", 1, |r, j| r.e[j]),
        ("torque 1", "τ1 [N·m]", "τ1", 0, |r, j| r.tau[j]),
        ("torque 2", "τ2 [N·m]", "τ2", 1, |r, j| r.tau[j]),
    ];
    for (area, (caption, unit, label, j, value)) in areas.iter().zip(tracking) {
        panel(
            area,
            caption,
            unit,
            t_end,
            &[(label, decimate(run, |r| value(r, j)))],
        )?;
    }
    if n_est > 0 {
        plot_estimates(&areas[4..6], run, t_end)?;
    }
    root.present()?;
    Ok(())
}

/// The last row of [`plot_run`]: the adaptive controller's polynomial estimates against the truth, or
/// the bound estimates of the others.
fn plot_estimates(
    areas: &[DrawingArea<SVGBackend<'_>, plotters::coord::Shift>],
    run: &Run,
    t_end: f64,
) -> PlotResult {
    let names = run.case.estimate_names();
    match run.case {
        Case::Adaptive => {
            // φ̂1(t) − φ̂1,nom = k̂0 + k̂1 t against the truth m_p, I_p (deviation from the nominal 0).
            panel(
                &areas[0],
                "m_p: true and estimated (k̂0 + k̂1 t)",
                "kg",
                t_end,
                &[
                    ("m_p true", decimate(run, |r| r.phi1[0])),
                    (
                        "m̂_p",
                        decimate(run, |r| r.estimates[0] + r.estimates[2] * r.t),
                    ),
                    ("k̂1 (m)", decimate(run, |r| r.estimates[2])),
                ],
            )?;
            panel(
                &areas[1],
                "I_p: true and estimated (k̂0 + k̂1 t)",
                "kg·m²",
                t_end,
                &[
                    ("I_p true", decimate(run, |r| r.phi1[1])),
                    (
                        "Î_p",
                        decimate(run, |r| r.estimates[1] + r.estimates[3] * r.t),
                    ),
                ],
            )?;
        }
        _ => {
            for (k, area) in areas.iter().enumerate() {
                let series = [(names[k], decimate(run, |r| r.estimates[k]))];
                panel(area, names[k], "ρ̂1", t_end, &series)?;
            }
        }
    }
    Ok(())
}

/// The link-2 error of each variant's runs, pumping in and pumping out: `link2_error_all.svg` for the runs
/// as specified (the plot shown in the README), `link2_error_<variant>.svg` for every other variant in
/// `runs`. A variant of fewer than all controllers is shown beside the as-specified runs of its controllers.
pub fn plot_comparison(dir: &Path, runs: &[Run]) -> PlotResult {
    for variant in Variant::ALL {
        let cases = variant.setup().cases;
        let beside = cases.len() < Case::ALL.len();
        let shown: Vec<&Run> = runs
            .iter()
            .filter(|r| {
                r.variant == variant
                    || (beside && r.variant == Variant::AsSpecified && cases.contains(&r.case))
            })
            .collect();
        if !shown.iter().any(|r| r.variant == variant) {
            continue;
        }
        let file = match variant {
            Variant::AsSpecified => "all",
            v => v.name(),
        };
        let path = dir.join(format!("link2_error_{file}.svg"));
        plot_link2_error(&path, &shown, beside)?;
    }
    Ok(())
}

/// One figure of the link-2 errors of `runs`, a panel per scenario; `by_variant` names each series by
/// controller and variant.
fn plot_link2_error(path: &Path, runs: &[&Run], by_variant: bool) -> PlotResult {
    let scenarios: Vec<experiment::Scenario> = experiment::Scenario::ALL
        .into_iter()
        .filter(|s| runs.iter().any(|r| r.scenario == *s))
        .collect();
    let height = 350 * scenarios.len() as u32;
    let root = SVGBackend::new(path, (1000, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((scenarios.len(), 1));
    let variant = runs
        .iter()
        .map(|r| r.variant)
        .find(|v| *v != Variant::AsSpecified);
    for (area, &scenario) in areas.iter().zip(&scenarios) {
        let series: Vec<(String, Vec<(f64, f64)>)> = runs
            .iter()
            .filter(|r| r.scenario == scenario)
            .map(|r| {
                let name = if by_variant {
                    format!("{} ({})", r.case.name(), r.variant.name())
                } else {
                    r.case.name().to_string()
                };
                (name, decimate(r, |row| row.e[1]))
            })
            .collect();
        let t_end = runs[0].rows.last().map_or(1.0, |r| r.t);
        let title = match variant {
            Some(v) => format!("link-2 tracking error, {}, {}", scenario.name(), v.name()),
            None => format!("link-2 tracking error, {}", scenario.name()),
        };
        panel(area, &title, "e2 [rad]", t_end, &series)?;
    }
    root.present()?;
    Ok(())
}

/// The task-space example's figure: the tool tip's tracking error with and without knowing the pour, and
/// the cup's mass.
pub fn plot_task_space(
    path: &Path,
    knowing: &[crate::task_space::Row],
    ignoring: &[crate::task_space::Row],
) -> PlotResult {
    let root = SVGBackend::new(path, (1000, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((2, 1));
    let t_end = knowing.last().map_or(1.0, |r| r.t);
    let every = |rows: &[crate::task_space::Row], f: fn(&crate::task_space::Row) -> f64| {
        rows.iter()
            .step_by(8)
            .map(|r| (r.t, f(r)))
            .collect::<Vec<_>>()
    };
    panel(
        &areas[0],
        "pouring arm: tool-tip error on a 5 cm circle while the cup pours",
        "‖x_d − x‖ [mm]",
        t_end,
        &[
            (
                "controller knows the pour",
                every(knowing, |r| 1e3 * r.error()),
            ),
            (
                "controller keeps the nominal payload",
                every(ignoring, |r| 1e3 * r.error()),
            ),
        ],
    )?;
    panel(
        &areas[1],
        "the cup's mass",
        "kg",
        t_end,
        &[("cup.m", every(knowing, |r| r.cup))],
    )?;
    root.present()?;
    Ok(())
}
