//! Issue 5, point 5: generating the same URDF in separate processes gives byte-identical code (each process
//! has its own hash seeds and allocation addresses, so any dependence on them shows), and that code is the
//! pinned snapshot of `codegen/tests/snapshots/`.

mod common;
use common::{tvdyn, workspace};

fn generate(urdf: &str) -> Vec<u8> {
    let out = tvdyn(&["generate", urdf]);
    assert!(
        out.status.success(),
        "{urdf}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

#[test]
fn two_processes_generate_byte_identical_code_for_every_robot() {
    let mut robots: Vec<String> = std::fs::read_dir(workspace().join("robots"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".urdf"))
        .collect();
    robots.sort();
    assert!(robots.len() >= 3, "{robots:?}");
    for name in robots {
        let urdf = format!("robots/{name}");
        let first = generate(&urdf);
        let second = generate(&urdf);
        assert!(!first.is_empty(), "{urdf}");
        if first != second {
            let at = first.iter().zip(&second).position(|(a, b)| a != b);
            panic!(
                "{urdf}: two runs differ (lengths {} and {}, first difference at byte {at:?})",
                first.len(),
                second.len()
            );
        }
        let snap = workspace()
            .join("codegen/tests/snapshots")
            .join(name.replace(".urdf", ".rs.snap"));
        let pinned = std::fs::read(&snap).unwrap();
        assert!(
            first == pinned,
            "{urdf}: the CLI's output is not the snapshot {}",
            snap.display()
        );
    }
}
