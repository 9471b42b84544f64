//! Task-space control of the pouring arm (`robots/pouring_arm.urdf`): its tool tip tracks a 5 cm circle while
//! the cup pours out and the tank leaks, by computed torque in task space through the generated kinematics
//! (the tool tip's pose, Jacobian and J̇ q̇) and dynamics; once with a controller that knows how the payload
//! drains and once with one that keeps the URDF's nominal payload.
//!
//! `cargo run --release --example task_space [-- --out <dir>]` (default `$CARGO_TARGET_DIR/task_space`, or
//! the workspace's `target/task_space`): prints the errors, writes `tool_tip_error.svg` and a CSV per run.

use std::fmt::Write as _;
use std::path::PathBuf;

use tvdyn_examples::task_space::{self, Row};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut out = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
            root.canonicalize().unwrap_or(root).join("target")
        })
        .join("task_space");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--out" => out = PathBuf::from(args.next().ok_or("--out needs a directory")?),
            "-h" | "--help" => {
                println!("usage: task_space [--out <dir>]");
                return Ok(());
            }
            other => {
                return Err(
                    format!("unknown argument `{other}`; usage: task_space [--out <dir>]").into(),
                )
            }
        }
    }
    let knowing = task_space::run(true)?;
    let ignoring = task_space::run(false)?;
    println!("tool tip on a 5 cm circle, {} s, while the cup pours 0.05 kg/s and the tank leaks 0.04 kg/s", task_space::DURATION);
    println!("| controller | RMS error after 1 s | max error after 1 s |");
    println!("|---|---|---|");
    for (name, rows) in [
        ("knows the pour", &knowing),
        ("keeps the nominal payload", &ignoring),
    ] {
        let (rms, max) = task_space::errors(rows, 1.0);
        println!("| {name} | {:.2} µm | {:.2} µm |", rms * 1e6, max * 1e6);
    }
    std::fs::create_dir_all(&out)?;
    for (name, rows) in [("knows_the_pour", &knowing), ("nominal_payload", &ignoring)] {
        std::fs::write(out.join(format!("{name}.csv")), csv(rows))?;
    }
    tvdyn_examples::plot::plot_task_space(&out.join("tool_tip_error.svg"), &knowing, &ignoring)?;
    println!("wrote CSV and tool_tip_error.svg under {}", out.display());
    Ok(())
}

fn csv(rows: &[Row]) -> String {
    let mut s = String::from("t,x,y,z,x_d,y_d,z_d,error,cup_m\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{:.4},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6e},{:.5}",
            r.t,
            r.x[0],
            r.x[1],
            r.x[2],
            r.x_d[0],
            r.x_d[1],
            r.x_d[2],
            r.error(),
            r.cup
        );
    }
    s
}
