//! The large inputs of issue 11 point 3 and 4, written for `tools/large_inputs.sh` to time the CLI on.
//!
//! `cargo run --release -p tvdyn-benches --bin large_inputs -- DIR` writes
//! * `DIR/lumped.urdf`: a valid URDF of at least 4 MB — a two-joint arm with an annotated vessel whose
//!   forearm carries a chain of small fixed links, every one of which the generator lumps into the forearm
//!   (the shape of a URDF exported from CAD with one link per part);
//! * `DIR/states.json`: 100,000 states of the NSK arm (`robots/nsk_two_link.urdf`) with every field given,
//!   seeded, about 11 MB: what `tvdyn eval` must run in bounded memory.

use std::fmt::Write as _;
use tvdyn_codegen::SplitMix64;

/// At least this many bytes of URDF: 4 MB.
const URDF_BYTES: usize = 4_000_000;
/// States for `tvdyn eval`.
const STATES: usize = 100_000;

const INERTIAL: &str = r#"<inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>"#;

/// The arm, then fixed links until the file has `URDF_BYTES`; returns the text and the number of fixed links.
fn lumped_urdf() -> (String, usize) {
    let mut s = String::with_capacity(URDF_BYTES + 4096);
    s += "<?xml version=\"1.0\"?>\n<robot name=\"lumped\">\n  <link name=\"base\"/>\n";
    let _ = writeln!(
        s,
        r#"  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="upper">{INERTIAL}</link>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.3 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <link name="fore">{INERTIAL}</link>
  <joint name="vessel_mount" type="fixed"><parent link="fore"/><child link="vessel"/><origin xyz="0.25 0 0" rpy="0 0 0"/></joint>
  <link name="vessel">{INERTIAL}<time_varying mass="true" inertia="true"/></link>"#
    );
    let mut parent = "fore".to_string();
    let mut k = 0;
    while s.len() < URDF_BYTES {
        let child = format!("part{k}");
        let _ = writeln!(
            s,
            r#"  <joint name="part{k}_mount" type="fixed"><parent link="{parent}"/><child link="{child}"/><origin xyz="0.0001 0 0" rpy="0 0 0.001"/></joint>
  <link name="{child}"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>"#
        );
        parent = child;
        k += 1;
    }
    s += "</robot>\n";
    (s, k)
}

/// `STATES` seeded states of the NSK arm, every field given.
fn states_json() -> String {
    let mut rng = SplitMix64::new(0x0011_0004);
    let mut x = |scale: f64| rng.uniform(-scale, scale);
    let mut s = String::with_capacity(STATES * 240);
    s += "{\"gravity\": [0, 0, -9.81], \"states\": [\n";
    for i in 0..STATES {
        let mass = 1.75 + x(1.25);
        let _ = writeln!(
            s,
            "{{\"q\": [{:.6}, {:.6}], \"qd\": [{:.6}, {:.6}], \"v\": [{:.6}, {:.6}], \"a\": [{:.6}, {:.6}], \
             \"links\": {{\"vessel\": {{\"mass\": {mass:.6}, \"mass_rate\": {:.6}}}}}}}{}",
            x(3.0),
            x(3.0),
            x(2.0),
            x(2.0),
            x(2.0),
            x(2.0),
            x(5.0),
            x(5.0),
            x(0.3),
            if i + 1 < STATES { "," } else { "" }
        );
    }
    s += "]}\n";
    s
}

fn main() {
    let Some(dir) = std::env::args().nth(1) else {
        eprintln!("usage: large_inputs DIR");
        std::process::exit(2);
    };
    let dir = std::path::Path::new(&dir);
    if let Err(e) = std::fs::create_dir_all(dir) {
        eprintln!("large_inputs: cannot create {}: {e}", dir.display());
        std::process::exit(1);
    }
    let (urdf, parts) = lumped_urdf();
    let states = states_json();
    for (name, text) in [("lumped.urdf", &urdf), ("states.json", &states)] {
        if let Err(e) = std::fs::write(dir.join(name), text) {
            eprintln!(
                "large_inputs: cannot write {}: {e}",
                dir.join(name).display()
            );
            std::process::exit(1);
        }
    }
    println!(
        "lumped.urdf: {} bytes, {parts} fixed links to lump; states.json: {} bytes, {STATES} states",
        urdf.len(),
        states.len()
    );
}
