//! The thesis experiment (section 4.4, chapter 5) in simulation on the NSK arm.
//!
//! `cargo run --release --example thesis_experiment [-- --out <dir>] [--json <path>] [--sensitivity]`
//! (by default it writes under `$CARGO_TARGET_DIR/thesis_experiment`, or the workspace's `target/`)
//!
//! Runs the five controllers of section 4.4, pumping water in and out, with the rig's sensing and actuation
//! (resolver, backward-difference velocity, torque limits, DAC) and bearing friction; prints the table,
//! writes it as JSON, and writes the time series as CSV and SVG plots in the spirit of Figs. 5.1–5.13.

use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;
use tvdyn_examples::experiment::{self, Case, Options, Run};

/// The plant model: generated at build time from `robots/nsk_two_link.urdf` (φ1 = [vessel.m, vessel.izz]).
/// `tvdyn_robots::thesis::NskThesis` (the hand-derived chapter-4 model) can be put here instead.
type Nsk = tvdyn_robots::NskTwoLink;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut out = default_out();
    let mut json: Option<PathBuf> = None;
    let mut sensitivity = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--out" => out = PathBuf::from(args.next().ok_or("--out needs a directory")?),
            "--json" => json = Some(PathBuf::from(args.next().ok_or("--json needs a path")?)),
            "--sensitivity" => sensitivity = true,
            "-h" | "--help" => {
                println!("usage: thesis_experiment [--out <dir>] [--json <path>] [--sensitivity]");
                return Ok(());
            }
            other => return Err(format!("unknown argument `{other}`").into()),
        }
    }
    let json = json.unwrap_or_else(|| out.join("results.json"));

    let started = Instant::now();
    let runs = experiment::run_all(Nsk::default(), &Options::default())?;
    let elapsed = started.elapsed();

    print_table(&runs);
    println!(
        "\nsimulated {} runs of {} s in {:.3} s",
        runs.len(),
        experiment::CYCLES as f64 * experiment::PERIOD,
        elapsed.as_secs_f64()
    );

    std::fs::create_dir_all(&out)?;
    if let Some(dir) = json.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)?;
        }
    }
    std::fs::write(
        &json,
        serde_json::to_string_pretty(&experiment::table_json(&runs))?,
    )?;
    for run in &runs {
        write_csv(&out, run)?;
        plot_run(&out, run)?;
    }
    plot_comparison(&out, &runs)?;
    println!(
        "wrote {} and CSV/SVG files under {}",
        json.display(),
        out.display()
    );
    if sensitivity {
        print_sensitivity()?;
    }
    Ok(())
}

/// Last-cycle link-2 RMS error of every case with the sensing effects, the friction and the flow rate
/// switched one at a time (not part of the specified experiment; for the report).
fn print_sensitivity() -> Result<(), Box<dyn std::error::Error>> {
    println!("\nsensitivity: last-cycle RMS e2 [rad], pump_in / pump_out");
    let base = Options::default();
    let variants = [
        ("as specified", base),
        (
            "no rig sensing",
            Options {
                rig_sensing: false,
                ..base
            },
        ),
        (
            "no friction",
            Options {
                friction: false,
                ..base
            },
        ),
        (
            "neither",
            Options {
                rig_sensing: false,
                friction: false,
                ..base
            },
        ),
        (
            "flow 0.0315 kg/s",
            Options {
                flow_rate: 0.0315,
                ..base
            },
        ),
    ];
    print!("{:<20}", "controller");
    for (name, _) in &variants {
        print!(" | {name:>21}");
    }
    println!();
    for case in Case::ALL {
        print!("{:<20}", case.name());
        for (_, opts) in &variants {
            let cell = |s| match experiment::run_case(Nsk::default(), case, s, opts) {
                Ok(r) => format!("{:.2e}", r.metrics.last_cycle_rms_e[1]),
                Err(_) => "diverged".to_string(),
            };
            print!(
                " | {:>10}/{:<10}",
                cell(experiment::Scenario::PumpIn),
                cell(experiment::Scenario::PumpOut)
            );
        }
        println!();
    }
    Ok(())
}

/// `thesis_experiment/` under the target directory: `$CARGO_TARGET_DIR` when it is set, else the workspace's
/// `target/`.
fn default_out() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            let examples = Path::new(env!("CARGO_MANIFEST_DIR"));
            examples.parent().unwrap_or(examples).join("target")
        });
    target.join("thesis_experiment")
}

fn print_table(runs: &[Run]) {
    println!(
        "{:<20} {:<9} | {:>9} {:>9} | {:>9} {:>9} | {:>9} {:>9} | {:>9} {:>9} | {:>7} {:>7}",
        "controller",
        "scenario",
        "rms e1",
        "rms e2",
        "max e1",
        "max e2",
        "last rms1",
        "last rms2",
        "last max1",
        "last max2",
        "peak τ1",
        "peak τ2"
    );
    println!("{}", "-".repeat(140));
    for r in runs {
        let m = &r.metrics;
        println!(
            "{:<20} {:<9} | {:>9.2e} {:>9.2e} | {:>9.2e} {:>9.2e} | {:>9.2e} {:>9.2e} | {:>9.2e} {:>9.2e} | {:>7.2} {:>7.2}",
            m.controller,
            m.scenario,
            m.rms_e[0],
            m.rms_e[1],
            m.max_e[0],
            m.max_e[1],
            m.last_cycle_rms_e[0],
            m.last_cycle_rms_e[1],
            m.last_cycle_max_e[0],
            m.last_cycle_max_e[1],
            m.peak_torque[0],
            m.peak_torque[1]
        );
    }
    println!("(errors in rad, torques in N·m; \"last\" = the 8th cycle)");
}

fn stem(run: &Run) -> String {
    format!("{}_{}", run.case.name(), run.scenario.name())
}

fn write_csv(dir: &Path, run: &Run) -> std::io::Result<()> {
    let mut s = String::with_capacity(run.rows.len() * 120);
    s.push_str("t,e1,e2,q_ref1,q_ref2,tau_cmd1,tau_cmd2,tau1,tau2,m_p,I_p");
    for name in run.case.estimate_names() {
        s.push(',');
        s.push_str(name);
    }
    s.push('\n');
    let n_est = run.case.estimate_names().len();
    for r in &run.rows {
        let _ = write!(
            s,
            "{:.4},{:.6e},{:.6e},{:.6},{:.6},{:.4},{:.4},{:.4},{:.4},{:.5},{:.6}",
            r.t,
            r.e[0],
            r.e[1],
            r.q_ref[0],
            r.q_ref[1],
            r.tau_command[0],
            r.tau_command[1],
            r.tau[0],
            r.tau[1],
            r.phi1[0],
            r.phi1[1]
        );
        for v in &r.estimates[..n_est] {
            let _ = write!(s, ",{v:.6e}");
        }
        s.push('\n');
    }
    std::fs::write(dir.join(format!("{}.csv", stem(run))), s)
}

type PlotResult = Result<(), Box<dyn std::error::Error>>;

/// One panel: series of (t, y) with labels.
fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    y_label: &str,
    t_end: f64,
    series: &[(&str, Vec<(f64, f64)>)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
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
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 16))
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
    let colors = [BLUE, RED, GREEN, MAGENTA, BLACK];
    for (i, (name, s)) in series.iter().enumerate() {
        let color = colors[i % colors.len()];
        chart
            .draw_series(LineSeries::new(s.iter().copied(), color.stroke_width(1)))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], color));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// Every `step`-th row (keeps the SVG files small).
fn decimate(run: &Run, f: impl Fn(&experiment::Row) -> f64) -> Vec<(f64, f64)> {
    run.rows.iter().step_by(4).map(|r| (r.t, f(r))).collect()
}

/// Figs. 5.1–5.13: errors, torques and (for adaptive cases) the estimates of one run.
fn plot_run(dir: &Path, run: &Run) -> PlotResult {
    let path = dir.join(format!("{}.svg", stem(run)));
    let n_est = run.case.estimate_names().len();
    let rows = if n_est > 0 { 3 } else { 2 };
    let root = SVGBackend::new(&path, (1000, 300 * rows as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((rows, 2));
    let t_end = run.rows.last().map_or(1.0, |r| r.t);
    let title = format!("{} / {}", run.case.name(), run.scenario.name());
    panel(
        &areas[0],
        &format!("{title}: e1"),
        "e1 [rad]",
        t_end,
        &[("e1", decimate(run, |r| r.e[0]))],
    )?;
    panel(
        &areas[1],
        &format!("{title}: e2"),
        "e2 [rad]",
        t_end,
        &[("e2", decimate(run, |r| r.e[1]))],
    )?;
    panel(
        &areas[2],
        "torque 1",
        "τ1 [N·m]",
        t_end,
        &[("τ1", decimate(run, |r| r.tau[0]))],
    )?;
    panel(
        &areas[3],
        "torque 2",
        "τ2 [N·m]",
        t_end,
        &[("τ2", decimate(run, |r| r.tau[1]))],
    )?;
    if n_est > 0 {
        let names = run.case.estimate_names();
        match run.case {
            Case::Adaptive => {
                // φ̂1(t) − φ̂1,nom = k̂0 + k̂1 t against the truth m_p, I_p (deviation from the nominal 0).
                panel(
                    &areas[4],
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
                    &areas[5],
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
                panel(
                    &areas[4],
                    names[0],
                    "ρ̂1",
                    t_end,
                    &[(names[0], decimate(run, |r| r.estimates[0]))],
                )?;
                panel(
                    &areas[5],
                    names[1],
                    "ρ̂1",
                    t_end,
                    &[(names[1], decimate(run, |r| r.estimates[1]))],
                )?;
            }
        }
    }
    root.present()?;
    Ok(())
}

/// Link-2 error of all five controllers, pumping in and pumping out (the plot shown in the README).
fn plot_comparison(dir: &Path, runs: &[Run]) -> PlotResult {
    let path = dir.join("link2_error_all.svg");
    let root = SVGBackend::new(&path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let areas = root.split_evenly((2, 1));
    for (area, scenario) in areas.iter().zip(experiment::Scenario::ALL) {
        let series: Vec<(&str, Vec<(f64, f64)>)> = runs
            .iter()
            .filter(|r| r.scenario == scenario)
            .map(|r| (r.case.name(), decimate(r, |row| row.e[1])))
            .collect();
        let t_end = runs[0].rows.last().map_or(1.0, |r| r.t);
        panel(
            area,
            &format!("link-2 tracking error, {}", scenario.name()),
            "e2 [rad]",
            t_end,
            &series,
        )?;
    }
    root.present()?;
    Ok(())
}
