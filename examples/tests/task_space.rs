//! The task-space example (issue 13): computed torque in task space through the generated kinematics keeps
//! the pouring arm's tool tip on its circle to a micrometre while the payload drains, when it knows the
//! draining; keeping the nominal payload costs it a hundred times that. Its plot keeps its text off the data.

mod common;

use tvdyn_examples::task_space::{self, DURATION, TS};

#[test]
fn the_tool_tip_tracks_its_circle_and_the_pour_matters() {
    let knowing = task_space::run(true).unwrap();
    let ignoring = task_space::run(false).unwrap();
    assert_eq!(knowing.len(), (DURATION / TS).round() as usize);
    // The tip goes round: its target's angle covers the circle (more than a turn in 8 s, after the ramp).
    let xs: Vec<f64> = knowing.iter().map(|r| r.x[0]).collect();
    let span = xs.iter().fold(f64::NEG_INFINITY, |m, x| m.max(*x))
        - xs.iter().fold(f64::INFINITY, |m, x| m.min(*x));
    assert!(
        (span - 0.1).abs() < 1e-3,
        "the tip spans {span} m in x, the circle's diameter is 0.1 m"
    );
    // The payload drains: the cup loses 0.05 kg/s.
    let cup = (knowing[0].cup, knowing.last().unwrap().cup);
    assert!(
        (cup.0 - cup.1 - 0.05 * (DURATION - TS)).abs() < 1e-9,
        "{cup:?}"
    );
    let (rms_k, max_k) = task_space::errors(&knowing, 1.0);
    let (rms_i, max_i) = task_space::errors(&ignoring, 1.0);
    assert!(max_k < 2e-6, "knowing the pour: max error {max_k} m");
    assert!(
        rms_i > 100.0 * rms_k && max_i > 1e-4,
        "ignoring it: {rms_i} m RMS, {max_i} m max"
    );
    let dir = std::env::temp_dir().join(format!("tvdyn-task-space-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("tool_tip_error.svg");
    tvdyn_examples::plot::plot_task_space(&svg, &knowing, &ignoring).unwrap();
    common::assert_no_text_covers_data(&svg);
    std::fs::remove_dir_all(&dir).unwrap();
}
