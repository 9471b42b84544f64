//! `tvdyn::dispatch` (issue 14, point 3): the default build runs the large generated functions in a copy
//! compiled for AVX2 and FMA when the CPU has them. Rust contracts no `a * b + c` into a fused multiply-add,
//! so the copy computes the same operations in the same order: every result must equal the baseline copy's
//! (`force_portable(true)`) to the bit, in f64 and in f32, on arms whose large functions are dispatched.
//!
//! One test in its own binary: `force_portable` is process-wide.

use tvdyn::dispatch::{self, InstructionSet};
use tvdyn::{Model, Real, Vector};
use tvdyn_robots::{LiftLeaker, PouringArm};
use tvdyn_tests::properties::{plausible_phi1, plausible_phi2, Rng};

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/panda_payload.urdf")]
struct PandaPayload;

/// Every value of every dispatched method at one state, as bits.
fn outputs<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>, T: Real>(
    m: &M,
    x: &[Vector<N, T>; 5],
    phi1: &Vector<P1, T>,
    phi2: &Vector<P1, T>,
    bits: impl Fn(T) -> u64,
) -> Vec<u64> {
    let [q, qd, v, a, tau] = x;
    let step = m.control_step(q, qd, v, a, tau, phi1, phi2);
    let terms = m.terms(q, qd, phi1, phi2);
    let y = m.regressor(q, qd, v, a);
    let mut out = Vec::new();
    let mut put = |s: &[T]| out.extend(s.iter().map(|&t| bits(t)));
    put(m.mass_matrix(q, phi1).as_slice());
    put(m.coriolis(q, qd, phi1).as_slice());
    put(m.mass_rate_term(q, phi2).as_slice());
    put(m.gravity(q, phi1).as_slice());
    put(m.flux_force(q, phi2).as_slice());
    put(&[m.kinetic_energy(q, qd, phi1)]);
    for t in [&terms.mass_matrix, &terms.coriolis, &terms.mass_rate_term] {
        put(t.as_slice());
    }
    put(terms.gravity.as_slice());
    put(y.y0.as_slice());
    put(y.y1.as_slice());
    put(y.y2.as_slice());
    put(step.y0.as_slice());
    put(step.y1.as_slice());
    put(step.y2.as_slice());
    put(step.mass_matrix.as_slice());
    put(step.coriolis.as_slice());
    put(step.gravity.as_slice());
    put(step
        .qdd
        .expect("a plausible state has a forward dynamics")
        .as_slice());
    put(m
        .forward_dynamics(q, qd, tau, phi1, phi2)
        .expect("a plausible state has a forward dynamics")
        .as_slice());
    out
}

/// The dispatched and the baseline copies of `m` at 20 seeded states, in f64 and f32; returns how many
/// values were compared.
fn same_bits<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    m: &M,
    seed: u64,
) -> usize {
    let mut rng = Rng::new(seed);
    let mut compared = 0;
    for _ in 0..20 {
        let x: [Vector<N>; 5] = [
            rng.vector::<N>(std::f64::consts::PI),
            rng.vector::<N>(2.0),
            rng.vector::<N>(2.0),
            rng.vector::<N>(5.0),
            rng.vector::<N>(10.0),
        ];
        let (phi1, phi2) = (
            plausible_phi1::<N, P0, P1, M>(&mut rng),
            plausible_phi2::<N, P0, P1, M>(&mut rng),
        );
        let x32 = x.map(|v| v.map(|e| e as f32));
        let (p1, p2) = (phi1.map(|e| e as f32), phi2.map(|e| e as f32));
        let run = |portable| {
            dispatch::force_portable(portable);
            let out = (
                outputs(m, &x, &phi1, &phi2, f64::to_bits),
                outputs(m, &x32, &p1, &p2, |t: f32| u64::from(t.to_bits())),
            );
            dispatch::force_portable(false);
            out
        };
        let (dispatched, portable) = (run(false), run(true));
        assert_eq!(
            dispatched.0, portable.0,
            "f64 results differ between the copies"
        );
        assert_eq!(
            dispatched.1, portable.1,
            "f32 results differ between the copies"
        );
        compared += portable.0.len() + portable.1.len();
    }
    compared
}

#[test]
fn the_dispatched_copy_gives_the_baseline_results_to_the_bit() {
    let selected = dispatch::instruction_set();
    #[cfg(target_arch = "x86_64")]
    {
        let cpu = std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
        let compiled = cfg!(all(target_feature = "avx2", target_feature = "fma"));
        let expected = if cpu && !compiled {
            InstructionSet::Avx2Fma
        } else {
            InstructionSet::Compiled
        };
        assert_eq!(
            selected, expected,
            "cpu avx2+fma {cpu}, compiled with them {compiled}"
        );
    }
    dispatch::force_portable(true);
    assert_eq!(dispatch::instruction_set(), InstructionSet::Compiled);
    dispatch::force_portable(false);
    assert_eq!(dispatch::instruction_set(), selected);
    if selected == InstructionSet::Compiled {
        eprintln!("note: this CPU or build has no second copy to select; the comparison below is of one copy");
    }
    let n = same_bits(&PandaPayload, 1) + same_bits(&PouringArm, 2) + same_bits(&LiftLeaker, 3);
    eprintln!("{n} values equal to the bit, {selected:?} against the baseline copy");
    assert!(n > 10_000);
}
