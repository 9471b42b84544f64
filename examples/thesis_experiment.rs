//! The thesis experiment (section 4.4, chapter 5) in simulation on the NSK arm.
//!
//! `cargo run --release --example thesis_experiment [-- --out <dir>] [--json <path>] [--sensitivity]`
//! (by default it writes under `$CARGO_TARGET_DIR/thesis_experiment`, or the workspace's `target/`)
//!
//! Runs the five controllers of section 4.4, pumping water in and out, with the rig's sensing and actuation
//! (resolver, backward-difference velocity, torque limits, DAC) and bearing friction, and then the labelled
//! variants of issue 16 (`experiment::Variant`); prints the table, writes it as JSON, and writes the time
//! series as CSV and SVG plots in the spirit of Figs. 5.1–5.13.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;
use tvdyn_examples::experiment::{self, Case, Label, Options, Run, Scenario, Variant};
use tvdyn_examples::plot;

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
    write_runs(&out, &runs)?;
    plot::plot_comparison(&out, &runs)?;
    println!(
        "wrote {} and CSV/SVG files under {}",
        json.display(),
        out.display()
    );
    if sensitivity {
        print_sensitivity()?;
        print_sigma_sweep()?;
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
            let cell = |scenario| {
                let label = Label {
                    case,
                    scenario,
                    variant: Variant::AsSpecified,
                };
                match experiment::run_case(Nsk::default(), label, opts) {
                    Ok(r) => format!("{:.2e}", r.metrics.last_cycle_rms_e[1]),
                    Err(_) => "diverged".to_string(),
                }
            };
            print!(
                " | {:>10}/{:<10}",
                cell(Scenario::PumpIn),
                cell(Scenario::PumpOut)
            );
        }
        println!();
    }
    Ok(())
}

/// Case 4 with the σ-modification over a half-decade sweep of σ: last-cycle RMS and max e2 per scenario
/// (how [`experiment::gains::SIGMA`] was chosen).
fn print_sigma_sweep() -> Result<(), Box<dyn std::error::Error>> {
    println!("\nCase 4, σ-modification: last-cycle RMS e2 / max e2 [rad], pump_in | pump_out");
    let setup = Variant::SigmaModification.setup();
    for sigma in [0.0, 30.0, 100.0, 300.0, 1000.0] {
        print!("σ = {sigma:<6}");
        for scenario in Scenario::THESIS {
            let label = Label {
                case: Case::Adaptive,
                scenario,
                variant: Variant::SigmaModification,
            };
            let sweep = experiment::Setup { sigma, ..setup };
            let m =
                experiment::run_setup(Nsk::default(), label, &sweep, &Options::default())?.metrics;
            print!(
                " | {:.2e} / {:.2e}",
                m.last_cycle_rms_e[1], m.last_cycle_max_e[1]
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
        "{:<20} {:<9} {:<20} | {:>9} {:>9} | {:>9} {:>9} | {:>9} {:>9} | {:>9} {:>9} | {:>7} {:>7} | {:>5}",
        "controller",
        "scenario",
        "variant",
        "rms e1",
        "rms e2",
        "max e1",
        "max e2",
        "last rms1",
        "last rms2",
        "last max1",
        "last max2",
        "peak τ1",
        "peak τ2",
        "sat.2"
    );
    println!("{}", "-".repeat(170));
    for r in runs {
        let m = &r.metrics;
        println!(
            "{:<20} {:<9} {:<20} | {:>9.2e} {:>9.2e} | {:>9.2e} {:>9.2e} | {:>9.2e} {:>9.2e} | {:>9.2e} {:>9.2e} | {:>7.2} {:>7.2} | {:>5.2}",
            m.controller,
            m.scenario,
            m.variant,
            m.rms_e[0],
            m.rms_e[1],
            m.max_e[0],
            m.max_e[1],
            m.last_cycle_rms_e[0],
            m.last_cycle_rms_e[1],
            m.last_cycle_max_e[0],
            m.last_cycle_max_e[1],
            m.peak_torque[0],
            m.peak_torque[1],
            m.saturated_fraction[1]
        );
    }
    println!(
        "(errors in rad, torques in N·m; \"last\" = the 8th cycle; \"sat.2\" = fraction of samples with τ2 at its limit)"
    );
}

/// Each run's CSV and SVG files, on two threads (formatting the numbers is most of the example's time).
fn write_runs(dir: &Path, runs: &[Run]) -> Result<(), String> {
    let half = runs.len().div_ceil(2).max(1);
    std::thread::scope(|scope| {
        let writers: Vec<_> = runs
            .chunks(half)
            .map(|chunk| {
                scope.spawn(move || -> Result<(), String> {
                    for run in chunk {
                        write_csv(dir, run).map_err(|e| format!("{}.csv: {e}", run.stem()))?;
                        plot::plot_run(dir, run).map_err(|e| format!("{}.svg: {e}", run.stem()))?;
                    }
                    Ok(())
                })
            })
            .collect();
        writers.into_iter().try_for_each(|w| {
            w.join()
                .unwrap_or_else(|_| Err("a writer thread panicked".to_string()))
        })
    })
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
    std::fs::write(dir.join(format!("{}.csv", run.stem())), s)
}
