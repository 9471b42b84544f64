//! The generated code of every robot in `robots/` is deterministic and pinned: any change of output is a
//! reviewed diff. Run with `TVDYN_BLESS=1` to rewrite the snapshots after an intended change.

use std::path::Path;

fn generate(urdf: &str) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("../robots").join(urdf)).unwrap();
    let label = format!("robots/{urdf}");
    let robot = tvdyn_codegen::urdf::parse(&label, &text).unwrap().robot;
    tvdyn_codegen::generate(
        &label,
        &text,
        &tvdyn_codegen::type_name(&robot),
        &Default::default(),
    )
    .unwrap()
}

fn check(urdf: &str) {
    let code = generate(urdf);
    assert_eq!(code, generate(urdf), "{urdf}: two generations differ");
    let snap = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(urdf.replace(".urdf", ".rs.snap"));
    if std::env::var_os("TVDYN_BLESS").is_some() {
        std::fs::write(&snap, &code).unwrap();
        return;
    }
    let pinned = std::fs::read_to_string(&snap).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; run with TVDYN_BLESS=1 to create it",
            snap.display()
        )
    });
    if code != pinned {
        let line = code
            .lines()
            .zip(pinned.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(0);
        panic!(
            "{urdf}: generated code differs from {} at line {}:\n  now:    {}\n  pinned: {}\nreview the change, then run with TVDYN_BLESS=1",
            snap.display(),
            line + 1,
            code.lines().nth(line).unwrap_or(""),
            pinned.lines().nth(line).unwrap_or("")
        );
    }
}

#[test]
fn nsk_two_link_snapshot() {
    check("nsk_two_link.urdf");
}

#[test]
fn pouring_arm_snapshot() {
    check("pouring_arm.urdf");
}

#[test]
fn lift_leaker_snapshot() {
    check("lift_leaker.urdf");
}

#[test]
fn nsk_two_link_leak_snapshot() {
    check("nsk_two_link_leak.urdf");
}

#[test]
fn nsk_two_link_spout_snapshot() {
    check("nsk_two_link_spout.urdf");
}
