//! `tvdyn::dispatch` checked where it acts (issue 14, point 3): built in release (`robots/tests/dispatch.rs`
//! builds and runs it), where the large generated functions run in a copy compiled for AVX2 and FMA when the
//! CPU has them. Rust contracts no `a * b + c` into a fused multiply-add, so that copy computes the same
//! operations in the same order as the baseline one: every value of every dispatched method, in f64 and
//! f32, at seeded states of the pouring arm and the lift leaker, must equal the baseline copy's
//! (`force_portable(true)`) to the bit. Prints the instruction set and how many values were compared; exits
//! 1 naming the first method that differs.

use tvdyn::dispatch::{self, InstructionSet};
use tvdyn::{Model, Real, Vector};
use tvdyn_robots::{LiftLeaker, PouringArm};

/// SplitMix64, for seeded states.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, r: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        r * (2.0 * (z >> 11) as f64 / (1u64 << 53) as f64 - 1.0)
    }

    fn vector<const K: usize>(&mut self, r: f64) -> Vector<K> {
        Vector::from_fn(|_, _| self.uniform(r))
    }
}

/// Every dispatched method's values at one state, by method name, as bits.
fn outputs<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>, T: Real>(
    m: &M,
    x: &[Vector<N, T>; 5],
    phi: &[Vector<P1, T>; 2],
    bits: impl Fn(T) -> u64,
) -> Vec<(&'static str, Vec<u64>)> {
    let ([q, qd, v, a, tau], [phi1, phi2]) = (x, phi);
    let b = |s: &[T]| s.iter().map(|&t| bits(t)).collect::<Vec<u64>>();
    let t = m.terms(q, qd, phi1, phi2);
    let y = m.regressor(q, qd, v, a);
    let s = m.control_step(q, qd, v, a, tau, phi1, phi2);
    let fd = m.forward_dynamics(q, qd, tau, phi1, phi2);
    vec![
        ("mass_matrix", b(m.mass_matrix(q, phi1).as_slice())),
        ("coriolis", b(m.coriolis(q, qd, phi1).as_slice())),
        ("mass_rate_term", b(m.mass_rate_term(q, phi2).as_slice())),
        ("gravity", b(m.gravity(q, phi1).as_slice())),
        ("flux_force", b(m.flux_force(q, phi2).as_slice())),
        ("kinetic_energy", b(&[m.kinetic_energy(q, qd, phi1)])),
        (
            "terms",
            b(&[
                t.mass_matrix.as_slice(),
                t.coriolis.as_slice(),
                t.mass_rate_term.as_slice(),
                t.gravity.as_slice(),
            ]
            .concat()),
        ),
        (
            "regressor",
            b(&[y.y0.as_slice(), y.y1.as_slice(), y.y2.as_slice()].concat()),
        ),
        (
            "control_step",
            b(&[
                s.y0.as_slice(),
                s.y1.as_slice(),
                s.y2.as_slice(),
                s.mass_matrix.as_slice(),
                s.coriolis.as_slice(),
                s.gravity.as_slice(),
                s.flux_force.as_slice(),
            ]
            .concat()),
        ),
        (
            "control_step.qdd",
            s.qdd.map(|x| b(x.as_slice())).unwrap_or_default(),
        ),
        (
            "forward_dynamics",
            fd.map(|x| b(x.as_slice())).unwrap_or_default(),
        ),
    ]
}

/// The two copies of `m` at 20 seeded states in f64 and f32: the number of values compared, or the first
/// method that differs.
fn compare<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    m: &M,
    seed: u64,
) -> Result<usize, String> {
    let mut rng = Rng(seed);
    let mut compared = 0;
    for state in 0..20 {
        let x = [3.0, 2.0, 2.0, 5.0, 10.0].map(|r| rng.vector::<N>(r));
        let scale = 1.25 + 0.75 * rng.uniform(1.0);
        let phi1 = m.phi1_nominal() * scale;
        let phi2 = Vector::<P1>::from_fn(|i, _| M::PHI1_NOMINAL[i] * rng.uniform(1.0));
        let (x32, phi32) = (
            x.map(|v| v.map(|e| e as f32)),
            [phi1, phi2].map(|v| v.map(|e| e as f32)),
        );
        let run = |portable| {
            dispatch::force_portable(portable);
            let out = (
                outputs(m, &x, &[phi1, phi2], f64::to_bits),
                outputs(m, &x32, &phi32, |t: f32| u64::from(t.to_bits())),
            );
            dispatch::force_portable(false);
            out
        };
        let (dispatched, portable) = (run(false), run(true));
        for (scalar, d, p) in [
            ("f64", &dispatched.0, &portable.0),
            ("f32", &dispatched.1, &portable.1),
        ] {
            for ((name, a), (_, b)) in d.iter().zip(p) {
                if a != b {
                    return Err(format!(
                        "{} {name} in {scalar} at state {state}: the copies differ",
                        std::any::type_name::<M>()
                    ));
                }
                compared += a.len();
            }
        }
    }
    Ok(compared)
}

fn main() {
    let selected = dispatch::instruction_set();
    dispatch::force_portable(true);
    let forced = dispatch::instruction_set();
    dispatch::force_portable(false);
    if forced != InstructionSet::Compiled || dispatch::instruction_set() != selected {
        eprintln!("dispatch_check: force_portable does not select the compiled copy");
        std::process::exit(1);
    }
    match compare(&PouringArm, 1).and_then(|a| Ok(a + compare(&LiftLeaker, 2)?)) {
        Ok(n) => println!("instruction set {selected:?}: {n} values equal to the bit"),
        Err(e) => {
            eprintln!("dispatch_check: {e}");
            std::process::exit(1);
        }
    }
}
