//! Timing of the generated code in the format of `bench_native`, the Pinocchio harness of the shared
//! anchor tools that `tools/bench_anchor.sh` builds and runs, so that the script can alternate the two in
//! one run and compare like with like.
//!
//! `cargo run --release -p tvdyn-benches --bin anchor_timing -- [--robot nsk|ur5|panda|kinova|z1|ur10|iiwa14|gen3|gen3_snapped|jaco7|gen3_lite|xarm7|all] [--set dynamics|kinematics|f32|pairs]
//! [--calls N] [--batch B] [--warmup W]`
//!
//! Method (the harness's): 256 random states (θ = π·U(−1, 1), q̇ = 2·U, q̈ = 5·U, and for the NSK arm's
//! time-varying parameters φ1 = nominal·(1 + 0.5·U), φ2 = U), cycled through in the timed loop; every input
//! passes through `black_box` and every output is consumed by `black_box` by reference, as the harness hands
//! its outputs' data to `do_not_optimize` by pointer. (Here LLVM had elided the copy of a result passed by
//! value too, the same instructions either way; a caller where it did not paid 60 ns of 730 for the Gen3's
//! 3.5 kB regressor, BENCHMARKS.md §1.) Batches of B calls are timed; each
//! prints `RESULT label=.. fn=.. dof=.. median_ns=.. min_ns=.. p90_ns=.. calls=..` with ns per call over the
//! batches. Functions: `M` (full symmetric matrix; Pinocchio's crba fills only the upper triangle), `C`, `F`,
//! `g`, `Y` (the split regressor Y0, Y1, Y2 with q̇ = v), `Y_torque` (`torque_regressor`, the regressor at
//! v = q̇ derived on its own: what Pinocchio's regressor computes), `M+C+g+Y` (four separate calls, as the harness
//! does; `M+C+g+Y_torque` the same with `torque_regressor`), `tau_rnea` (`joint_torques`, the inverse dynamics at
//! v = q̇: what Pinocchio's rnea computes; `tau_polar` `inverse_dynamics` with v passed apart, `tau_terms`
//! the trait's default formula, M, C, F, g and Q formed and multiplied), `M+C+F+g+Y` (`terms()` + `regressor()`, what a controller step evaluates), `step_separate` and
//! `step_one_pass` (M, C, F, g, Q, Y and q̈ by the separate calls, and by `control_step`) and, as a yardstick for
//! the NSK arm, `sin_cos` (one `f64::sin_cos` on the same cycling inputs). With `--set kinematics` (the UR5, the Panda, the Kinova, the iiwa 14), the
//! functions of `tools/pin_kinematics_bench.cpp` under its names: `fk_frames` (every frame's pose),
//! `jacobians` (every frame's Jacobian), `bias` (every frame's J̇ q̇), `com` (the centre of mass and its
//! Jacobian) and `aba` (forward dynamics, τ = 4 q̈ of the state), and `tip_pose`, `tip_jacobian`, `tip_bias`
//! (the last link's, by `frame_pose::<K>` and its kin: one frame chosen at build time). With `--set f32`, `M+C+F+g+Y` and
//! `step_one_pass` on the same states rounded to f32. With `--set pairs` (the UR5, the Panda, the iiwa 14), M, C, g,
//! Y, `Y_torque` alone and called in turn two or three in one loop (`C+C`, `M+g`, `C+g`, `M+C`, `M+C+g`,
//! `Y+Y_torque`): what calling different functions in one loop costs beside the sum of their separate timings;
//! for the iiwa 14 also the Kinova's M, C and Y (`M_other`, `C_other`, `Y_other`: functions of about the
//! same size) alone and after the iiwa's (`M+M_other`, `C+C_other`, `Y+Y_other`), beside `M+M`, `C+C` and
//! `Y+Y`: twice the code once each against one copy of it run twice.

use std::hint::black_box;
use std::time::Instant;
use tvdyn::{Kinematics, Model};
use tvdyn_benches::{
    states, Gen3, Gen3Lite, Gen3Snapped, Iiwa14, Jaco7, Kinova, Panda, State, Ur10, Ur5, Xarm7, K,
    Z1,
};
use tvdyn_tests::properties::Rng;

struct Opts {
    calls: usize,
    batch: usize,
    warmup: usize,
    /// `--only NAME`: run that function alone (to count one function's instructions by callgrind, where the
    /// closures of every function have the same name).
    only: Option<String>,
}

fn bench<S, F: FnMut(&S)>(label: &str, name: &str, dof: usize, o: &Opts, st: &[S], mut f: F) {
    if o.only.as_deref().is_some_and(|only| only != name) {
        return;
    }
    for i in 0..o.warmup {
        f(black_box(&st[i % K]));
    }
    let nb = (o.calls / o.batch).max(1);
    let mut per = Vec::with_capacity(nb);
    let mut k = 0;
    for _ in 0..nb {
        let t0 = Instant::now();
        for _ in 0..o.batch {
            f(black_box(&st[k % K]));
            k += 1;
        }
        per.push(t0.elapsed().as_nanos() as f64 / o.batch as f64);
    }
    per.sort_by(f64::total_cmp);
    println!(
        "RESULT label={label} fn={name} dof={dof} median_ns={:.1} min_ns={:.1} p90_ns={:.1} calls={}",
        per[nb / 2],
        per[0],
        per[nb * 9 / 10],
        nb * o.batch
    );
}

/// `bench` of the functions `f…` called in turn, each on the same state: what a loop calling them pays.
macro_rules! in_turn {
    ($label:expr, $name:expr, $n:expr, $o:expr, $st:expr, $($f:ident),+) => {
        bench($label, $name, $n, $o, $st, |s| {
            $($f(s);)+
        })
    };
}

fn run<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    label: &str,
    o: &Opts,
    rng: &mut Rng,
) {
    let st = states::<N, P0, P1, M>(rng);
    let m = black_box(model);
    bench(label, "M", N, o, &st, |s| {
        black_box(&m.mass_matrix(&s.q, &s.phi1));
    });
    bench(label, "C", N, o, &st, |s| {
        black_box(&m.coriolis(&s.q, &s.qd, &s.phi1));
    });
    bench(label, "F", N, o, &st, |s| {
        black_box(&m.mass_rate_term(&s.q, &s.phi2));
    });
    bench(label, "g", N, o, &st, |s| {
        black_box(&m.gravity(&s.q, &s.phi1));
    });
    bench(label, "Y", N, o, &st, |s| {
        black_box(&m.regressor(&s.q, &s.qd, &s.qd, &s.qdd));
    });
    bench(label, "Y_torque", N, o, &st, |s| {
        black_box(&m.torque_regressor(&s.q, &s.qd, &s.qdd));
    });
    // Pinocchio's rnea(q, v, a): the generated joint torques, the inverse dynamics at v = q̇.
    bench(label, "tau_rnea", N, o, &st, |s| {
        black_box(&m.joint_torques(&s.q, &s.qd, &s.qdd, &s.phi1, &s.phi2));
    });
    // The inverse dynamics with v apart from q̇ (here equal to it): two velocity recursions.
    bench(label, "tau_polar", N, o, &st, |s| {
        black_box(&m.inverse_dynamics(&s.q, &s.qd, &s.qd, &s.qdd, &s.phi1, &s.phi2));
    });
    // The trait's default formula, which the generated method replaces.
    bench(label, "tau_terms", N, o, &st, |s| {
        let t = m.terms(&s.q, &s.qd, &s.phi1, &s.phi2);
        let tau = t.mass_matrix * s.qdd + t.coriolis * s.qd + t.mass_rate_term * s.qd + t.gravity
            - m.flux_force(&s.q, &s.phi2);
        black_box(&tau);
    });
    bench(label, "M+C+g+Y", N, o, &st, |s| {
        black_box(&m.mass_matrix(&s.q, &s.phi1));
        black_box(&m.coriolis(&s.q, &s.qd, &s.phi1));
        black_box(&m.gravity(&s.q, &s.phi1));
        black_box(&m.regressor(&s.q, &s.qd, &s.qd, &s.qdd));
    });
    bench(label, "M+C+g+Y_torque", N, o, &st, |s| {
        black_box(&m.mass_matrix(&s.q, &s.phi1));
        black_box(&m.coriolis(&s.q, &s.qd, &s.phi1));
        black_box(&m.gravity(&s.q, &s.phi1));
        black_box(&m.torque_regressor(&s.q, &s.qd, &s.qdd));
    });
    bench(label, "M+C+F+g+Y", N, o, &st, |s| {
        black_box(&m.terms(&s.q, &s.qd, &s.phi1, &s.phi2));
        black_box(&m.regressor(&s.q, &s.qd, &s.qd, &s.qdd));
    });
    // One control step: what `control_step` returns, by the separate calls and in one pass.
    bench(label, "step_separate", N, o, &st, |s| {
        black_box(&m.terms(&s.q, &s.qd, &s.phi1, &s.phi2));
        black_box(&m.flux_force(&s.q, &s.phi2));
        black_box(&m.regressor(&s.q, &s.qd, &s.qd, &s.qdd));
        black_box(&m.forward_dynamics(&s.q, &s.qd, &(s.qdd * 4.0), &s.phi1, &s.phi2));
    });
    bench(label, "step_one_pass", N, o, &st, |s| {
        black_box(&m.control_step(&s.q, &s.qd, &s.qd, &s.qdd, &(s.qdd * 4.0), &s.phi1, &s.phi2));
    });
    if N == 2 {
        // The yardstick of the NSK target: one sin_cos on the same cycling joint angles.
        bench(label, "sin_cos", N, o, &st, |s| {
            black_box(s.q[N - 1].sin_cos());
        });
    }
}

/// Two or three of the functions called in turn in one timed loop (`--set pairs`), each with the functions
/// it pairs alone beside it, to tell what a loop pays for calling different functions (BENCHMARKS.md §1):
/// `C+C` calls the same code twice, `M+g` two small functions, the others mix large and small.
fn run_pairs<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    label: &str,
    o: &Opts,
    rng: &mut Rng,
) {
    let st = states::<N, P0, P1, M>(rng);
    let m = black_box(model);
    let mass = |s: &State<N, P1>| {
        black_box(&m.mass_matrix(&s.q, &s.phi1));
    };
    let coriolis = |s: &State<N, P1>| {
        black_box(&m.coriolis(&s.q, &s.qd, &s.phi1));
    };
    let gravity = |s: &State<N, P1>| {
        black_box(&m.gravity(&s.q, &s.phi1));
    };
    let regressor = |s: &State<N, P1>| {
        black_box(&m.regressor(&s.q, &s.qd, &s.qd, &s.qdd));
    };
    let torque = |s: &State<N, P1>| {
        black_box(&m.torque_regressor(&s.q, &s.qd, &s.qdd));
    };
    bench(label, "M", N, o, &st, mass);
    bench(label, "C", N, o, &st, coriolis);
    bench(label, "g", N, o, &st, gravity);
    bench(label, "Y", N, o, &st, regressor);
    bench(label, "Y_torque", N, o, &st, torque);
    in_turn!(label, "C+C", N, o, &st, coriolis, coriolis);
    in_turn!(label, "M+g", N, o, &st, mass, gravity);
    in_turn!(label, "C+g", N, o, &st, coriolis, gravity);
    in_turn!(label, "M+C", N, o, &st, mass, coriolis);
    in_turn!(label, "M+C+g", N, o, &st, mass, coriolis, gravity);
    in_turn!(label, "Y+Y_torque", N, o, &st, regressor, torque);
}

/// M, C and Y of `model` alone, twice in turn, and in turn with those of `other`, an arm whose functions
/// are about as large (the iiwa 14 and the Kinova: C 1750 and 1761 instructions): `C+C` runs one copy of
/// the code twice a loop, `C+C_other` two copies of about the same size once each. Where a loop's speed
/// follows how much code it runs rather than how many instructions, `C+C_other` pays more than the sum of
/// its members' timings and `C+C` does not (BENCHMARKS.md §1, "eleventh session").
fn run_two_arms<
    const N: usize,
    const P0: usize,
    const P1: usize,
    const NO: usize,
    const P0O: usize,
    const P1O: usize,
    M: Model<N, P0, P1>,
    O: Model<NO, P0O, P1O>,
>(
    model: &M,
    other: &O,
    label: &str,
    o: &Opts,
    rng: &mut Rng,
) {
    let st = states::<N, P0, P1, M>(rng);
    let so = states::<NO, P0O, P1O, O>(rng);
    let both: Vec<(State<N, P1>, State<NO, P1O>)> = st.into_iter().zip(so).collect();
    let (m, t) = (black_box(model), black_box(other));
    let mass = |(s, _): &(State<N, P1>, State<NO, P1O>)| {
        black_box(&m.mass_matrix(&s.q, &s.phi1));
    };
    let mass_other = |(_, s): &(State<N, P1>, State<NO, P1O>)| {
        black_box(&t.mass_matrix(&s.q, &s.phi1));
    };
    let coriolis = |(s, _): &(State<N, P1>, State<NO, P1O>)| {
        black_box(&m.coriolis(&s.q, &s.qd, &s.phi1));
    };
    let coriolis_other = |(_, s): &(State<N, P1>, State<NO, P1O>)| {
        black_box(&t.coriolis(&s.q, &s.qd, &s.phi1));
    };
    let regressor = |(s, _): &(State<N, P1>, State<NO, P1O>)| {
        black_box(&m.regressor(&s.q, &s.qd, &s.qd, &s.qdd));
    };
    let regressor_other = |(_, s): &(State<N, P1>, State<NO, P1O>)| {
        black_box(&t.regressor(&s.q, &s.qd, &s.qd, &s.qdd));
    };
    bench(label, "M_other", N, o, &both, mass_other);
    bench(label, "C_other", N, o, &both, coriolis_other);
    bench(label, "Y_other", N, o, &both, regressor_other);
    in_turn!(label, "M+M", N, o, &both, mass, mass);
    in_turn!(label, "M+M_other", N, o, &both, mass, mass_other);
    in_turn!(label, "C+C_other", N, o, &both, coriolis, coriolis_other);
    in_turn!(label, "Y+Y", N, o, &both, regressor, regressor);
    in_turn!(label, "Y+Y_other", N, o, &both, regressor, regressor_other);
}

/// The dynamics in f32 (issue 15): the same states rounded, the terms, the regressor and one control step.
fn run_f32<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    model: &M,
    label: &str,
    o: &Opts,
    rng: &mut Rng,
) {
    let st: Vec<_> = states::<N, P0, P1, M>(rng)
        .iter()
        .map(|s| {
            let f = |x: &tvdyn::Vector<N>| x.map(|v| v as f32);
            let g = |x: &tvdyn::Vector<P1>| x.map(|v| v as f32);
            (f(&s.q), f(&s.qd), f(&s.qdd), g(&s.phi1), g(&s.phi2))
        })
        .collect();
    let m = black_box(model);
    bench(label, "M+C+F+g+Y", N, o, &st, |s| {
        black_box(&m.terms(&s.0, &s.1, &s.3, &s.4));
        black_box(&m.regressor(&s.0, &s.1, &s.1, &s.2));
    });
    bench(label, "step_one_pass", N, o, &st, |s| {
        black_box(&m.control_step(&s.0, &s.1, &s.1, &s.2, &(s.2 * 4.0), &s.3, &s.4));
    });
}

/// The kinematics under the names of Pinocchio's harness.
fn run_kinematics<
    const N: usize,
    const P0: usize,
    const P1: usize,
    const NF: usize,
    const TIP: usize,
    M,
>(
    model: &M,
    label: &str,
    o: &Opts,
    rng: &mut Rng,
) where
    M: Model<N, P0, P1> + Kinematics<N, P1, NF>,
{
    let st = states::<N, P0, P1, M>(rng);
    let m = black_box(model);
    bench(label, "fk_frames", N, o, &st, |s| {
        black_box(&m.frame_poses(&s.q));
    });
    bench(label, "jacobians", N, o, &st, |s| {
        black_box(&m.frame_jacobians(&s.q));
    });
    bench(label, "bias", N, o, &st, |s| {
        black_box(&m.frame_biases(&s.q, &s.qd));
    });
    // One frame chosen by a constant index (the last link), which a task-space controller calls.
    bench(label, "tip_pose", N, o, &st, |s| {
        black_box(&m.frame_pose::<TIP>(&s.q));
    });
    bench(label, "tip_jacobian", N, o, &st, |s| {
        black_box(&m.frame_jacobian::<TIP>(&s.q));
    });
    bench(label, "tip_bias", N, o, &st, |s| {
        black_box(&m.frame_bias::<TIP>(&s.q, &s.qd));
    });
    bench(label, "com", N, o, &st, |s| {
        black_box(&m.center_of_mass(&s.q, &s.phi1));
    });
    bench(label, "aba", N, o, &st, |s| {
        black_box(&m.forward_dynamics(&s.q, &s.qd, &(s.qdd * 4.0), &s.phi1, &s.phi2));
    });
}

/// Reads the command line into `robot`, `set` and `o`; `--portable` makes `tvdyn::dispatch` run the compiled
/// (baseline) copy of the large functions, to measure what the run-time choice of AVX2 gives, and `--avx2`
/// no copy wider than AVX2's, to measure what AVX-512 gives in the same binary.
fn parse_args(robot: &mut String, set: &mut String, o: &mut Opts) -> Result<(), String> {
    use tvdyn::dispatch::{limit, InstructionSet};
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let widest = match a.as_str() {
            "--portable" => Some(InstructionSet::Compiled),
            "--avx2" => Some(InstructionSet::Avx2Fma),
            _ => None,
        };
        if let Some(widest) = widest {
            let _ = limit(widest);
            continue;
        }
        let value = args.next().ok_or(format!("{a}: missing value"))?;
        let number = |v: &str| {
            v.parse::<usize>()
                .map_err(|_| format!("{a}: expected a number, found {v:?}"))
        };
        match a.as_str() {
            "--robot" => *robot = value,
            "--set" => *set = value,
            "--calls" => o.calls = number(&value)?,
            "--batch" => o.batch = number(&value)?,
            "--warmup" => o.warmup = number(&value)?,
            "--only" => o.only = Some(value),
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok(())
}

fn main() {
    let mut robot = String::from("all");
    let mut set = String::from("dynamics");
    let mut o = Opts {
        calls: 100_000,
        batch: 1000,
        warmup: 20_000,
        only: None,
    };
    if let Err(e) = parse_args(&mut robot, &mut set, &mut o) {
        eprintln!("anchor_timing: {e}\nusage: anchor_timing [--robot NAME|all] [--set dynamics|kinematics|f32|pairs] [--calls N] [--batch B] [--warmup W] [--only FN] [--portable] [--avx2]");
        std::process::exit(2);
    }
    eprintln!(
        "anchor_timing: large functions run as {:?}",
        tvdyn::dispatch::instruction_set()
    );
    let mut rng = Rng::new(12345);
    let wants = |name: &str| robot == name || robot == "all";
    match set.as_str() {
        "dynamics" => {
            if wants("nsk") {
                run(&tvdyn_robots::NskTwoLink, "nsk", &o, &mut rng);
            }
            if wants("ur5") {
                run(&Ur5, "ur5", &o, &mut rng);
            }
            if wants("panda") {
                run(&Panda, "panda", &o, &mut rng);
            }
            if wants("kinova") {
                run(&Kinova, "kinova", &o, &mut rng);
            }
            if wants("z1") {
                run(&Z1, "z1", &o, &mut rng);
            }
            if wants("ur10") {
                run(&Ur10, "ur10", &o, &mut rng);
            }
            if wants("iiwa14") {
                run(&Iiwa14, "iiwa14", &o, &mut rng);
            }
            if wants("gen3") {
                run(&Gen3, "gen3", &o, &mut rng);
            }
            if wants("gen3_snapped") {
                run(&Gen3Snapped, "gen3_snapped", &o, &mut rng);
            }
            if wants("jaco7") {
                run(&Jaco7, "jaco7", &o, &mut rng);
            }
            if wants("gen3_lite") {
                run(&Gen3Lite, "gen3_lite", &o, &mut rng);
            }
            if wants("xarm7") {
                run(&Xarm7, "xarm7", &o, &mut rng);
            }
        }
        "kinematics" => {
            // The last link's frame is `tip_*`'s.
            macro_rules! kinematics {
                ($model:ident, $label:literal) => {
                    if wants($label) {
                        run_kinematics::<
                            { $model::N },
                            { $model::P0 },
                            { $model::P1 },
                            { $model::NF },
                            { $model::NF - 1 },
                            _,
                        >(&$model, $label, &o, &mut rng);
                    }
                };
            }
            kinematics!(Ur5, "ur5");
            kinematics!(Panda, "panda");
            kinematics!(Kinova, "kinova");
            kinematics!(Iiwa14, "iiwa14");
        }
        "f32" => {
            if wants("nsk") {
                run_f32(&tvdyn_robots::NskTwoLink, "nsk", &o, &mut rng);
            }
            if wants("ur5") {
                run_f32(&Ur5, "ur5", &o, &mut rng);
            }
            if wants("panda") {
                run_f32(&Panda, "panda", &o, &mut rng);
            }
        }
        "pairs" => {
            if wants("ur5") {
                run_pairs(&Ur5, "ur5", &o, &mut rng);
            }
            if wants("panda") {
                run_pairs(&Panda, "panda", &o, &mut rng);
            }
            if wants("iiwa14") {
                run_pairs(&Iiwa14, "iiwa14", &o, &mut rng);
                run_two_arms(&Iiwa14, &Kinova, "iiwa14", &o, &mut rng);
            }
        }
        other => {
            eprintln!("anchor_timing: --set {other}: expected dynamics, kinematics, f32 or pairs");
            std::process::exit(2);
        }
    }
}
