//! `tvdyn::dispatch` checked where it acts (issue 14, point 3): built in release (`robots/tests/dispatch.rs`
//! builds and runs it), where the large generated functions run in a copy compiled for AVX2 and FMA, or for
//! AVX-512, when the CPU has them. Those copies evaluate each `acc + a · b` of the generated sums as one fused
//! multiply-add (`tvdyn::dispatch::Fused`), the baseline copy as a multiplication and an addition, so they
//! differ from it by rounding: every value of every dispatched method, in f64 and f32, at seeded states of
//! the pouring arm and the lift leaker, must equal the baseline copy's (`limit(Compiled)`) to within
//! [`F64_TOLERANCE`] and [`F32_TOLERANCE`] of the largest magnitude the method returns, and the AVX-512
//! copy's the AVX2 copy's to the bit (the same operations, fused alike); within each copy, `terms()` and
//! `control_step()` must equal the separate methods to the bit (the fusion contract), and the values in dual
//! numbers f64's to the bit. Prints the instruction set, the copies it ran, how many values were compared and
//! the largest difference found; exits 1 naming the first method outside the tolerance or the first value
//! that differs where it must not.

use tvdyn::dispatch::{self, InstructionSet};
use tvdyn::{Dual, Model, Real, Vector};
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

/// How far the copies may differ in f64, relative to the largest magnitude of the method's values: fusing
/// rounds each multiply-add once instead of twice, a change of at most half an ulp of a product at each of
/// the few hundred operations on a value's path (2⁻⁵³ ≈ 1.1e-16 each, some 3e-14 in all), relative to the
/// largest of the terms that cancel, not to the result. Measured: 5.4e-15.
const F64_TOLERANCE: f64 = 1e-13;
/// The same in f32 (2⁻²⁴ ≈ 6e-8 an operation, some 2e-5 in all). Measured: 9.9e-7.
const F32_TOLERANCE: f64 = 5e-5;

/// Every dispatched method's values at one state, by method name.
fn outputs<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>, T: Real>(
    m: &M,
    x: &[Vector<N, T>; 5],
    phi: &[Vector<P1, T>; 2],
) -> Vec<(&'static str, Vec<f64>)> {
    let ([q, qd, v, a, tau], [phi1, phi2]) = (x, phi);
    let b = |s: &[T]| s.iter().map(|&t| t.to_f64()).collect::<Vec<f64>>();
    let t = m.terms(q, qd, phi1, phi2);
    let y = m.regressor(q, qd, v, a);
    let yq = m.torque_regressor(q, qd, a);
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
            "torque_regressor",
            b(&[yq.y0.as_slice(), yq.y1.as_slice(), yq.y2.as_slice()].concat()),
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

/// The largest difference of `a` from `b` relative to the largest magnitude in `b` (0 where both are 0),
/// or `None` if they differ in length or one is not finite where the other is.
fn relative_difference(a: &[f64], b: &[f64]) -> Option<f64> {
    if a.len() != b.len() || a.iter().zip(b).any(|(x, y)| x.is_finite() != y.is_finite()) {
        return None;
    }
    let scale = b.iter().fold(0.0f64, |s, y| s.max(y.abs()));
    let diff = a
        .iter()
        .zip(b)
        .fold(0.0f64, |d, (x, y)| d.max((x - y).abs()));
    Some(if diff == 0.0 { 0.0 } else { diff / scale })
}

/// The copies this build has that this CPU runs, from the baseline.
fn copies() -> Vec<InstructionSet> {
    let selected = dispatch::instruction_set();
    let copies = dispatch::compiled_copies().iter().copied();
    copies.filter(|&c| c <= selected).collect()
}

/// `f`'s value in the copy `set` (and no wider one), the limit before restored after.
fn in_copy<R>(set: InstructionSet, f: impl FnOnce() -> R) -> R {
    let before = dispatch::limit(set);
    let out = f();
    dispatch::limit(before);
    out
}

/// The first value of two copies' `outputs` that is not the same to the bit, as an error.
fn same_bits(
    found: &[(&'static str, Vec<f64>)],
    expected: &[(&'static str, Vec<f64>)],
    what: impl Fn(&str) -> String,
) -> Result<usize, String> {
    let mut compared = 0;
    for ((name, a), (_, b)) in found.iter().zip(expected) {
        let same = a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        if !same {
            return Err(what(name));
        }
        compared += a.len();
    }
    Ok(compared)
}

/// The copies of `m` at 20 seeded states in f64 and f32, each fusing copy against the baseline: the number
/// of values compared and the largest relative difference in each, or the first method outside the
/// tolerance; and the AVX-512 copy against the AVX2 one, to the bit.
fn compare<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    m: &M,
    seed: u64,
) -> Result<(usize, [f64; 2]), String> {
    let mut rng = Rng(seed);
    let mut compared = 0;
    let mut worst = [0.0f64; 2];
    for state in 0..20 {
        let x = [3.0, 2.0, 2.0, 5.0, 10.0].map(|r| rng.vector::<N>(r));
        let scale = 1.25 + 0.75 * rng.uniform(1.0);
        let phi1 = m.phi1_nominal() * scale;
        let phi2 = Vector::<P1>::from_fn(|i, _| M::PHI1_NOMINAL[i] * rng.uniform(1.0));
        let (x32, phi32) = (
            x.map(|v| v.map(|e| e as f32)),
            [phi1, phi2].map(|v| v.map(|e| e as f32)),
        );
        let run = |set| {
            in_copy(set, || {
                (outputs(m, &x, &[phi1, phi2]), outputs(m, &x32, &phi32))
            })
        };
        let portable = run(InstructionSet::Compiled);
        let mut fused = Vec::new();
        for set in copies().into_iter().skip(1) {
            fused.push(run(set));
        }
        if let [avx2, avx512] = &fused[..] {
            for (scalar, a, b) in [("f64", &avx512.0, &avx2.0), ("f32", &avx512.1, &avx2.1)] {
                compared += same_bits(a, b, |name| {
                    format!(
                        "{} {name} in {scalar} at state {state}: the AVX-512 copy differs from the \
                         AVX2 copy",
                        std::any::type_name::<M>()
                    )
                })?;
            }
        }
        let dispatched = fused.last().unwrap_or(&portable);
        for (k, (scalar, d, p, tolerance)) in [
            ("f64", &dispatched.0, &portable.0, F64_TOLERANCE),
            ("f32", &dispatched.1, &portable.1, F32_TOLERANCE),
        ]
        .into_iter()
        .enumerate()
        {
            for ((name, a), (_, b)) in d.iter().zip(p) {
                match relative_difference(a, b) {
                    Some(r) if r <= tolerance => worst[k] = worst[k].max(r),
                    found => {
                        return Err(format!(
                            "{} {name} in {scalar} at state {state}: the copies differ by {found:?} of \
                             its largest value, more than {tolerance:e}",
                            std::any::type_name::<M>()
                        ))
                    }
                }
                compared += a.len();
            }
        }
    }
    Ok((compared, worst))
}

/// The fusion contract where it acts: in each copy (the dispatched one and the baseline), `terms()` and
/// `control_step()` equal the separate methods to the bit at 20 seeded states, in f64 and f32 — every
/// method under the contract runs in the same copy, so each sum is fused, or not, alike. The number of
/// values compared, or the first that differs.
fn one_pass_agrees<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    m: &M,
    seed: u64,
) -> Result<usize, String> {
    let mut rng = Rng(seed);
    let mut compared = 0;
    for state in 0..20 {
        let x = [3.0, 2.0, 2.0, 5.0, 10.0].map(|r| rng.vector::<N>(r));
        let phi1 = m.phi1_nominal() * (1.25 + 0.75 * rng.uniform(1.0));
        let phi2 = Vector::<P1>::from_fn(|i, _| M::PHI1_NOMINAL[i] * rng.uniform(1.0));
        let x32 = x.map(|v| v.map(|e| e as f32));
        let phi32 = [phi1, phi2].map(|v| v.map(|e| e as f32));
        for copy in copies() {
            let found = in_copy(copy, || {
                [
                    bundles_and_members(m, &x, &[phi1, phi2]),
                    bundles_and_members(m, &x32, &phi32),
                ]
            });
            for (scalar, pairs) in ["f64", "f32"].into_iter().zip(found) {
                for (name, bundle, member) in pairs {
                    let same = bundle.len() == member.len()
                        && bundle
                            .iter()
                            .zip(&member)
                            .all(|(a, b)| a.to_bits() == b.to_bits());
                    if !same {
                        return Err(format!(
                            "{} {name} in {scalar} at state {state} (copy {copy:?}): the one pass \
                             differs from the separate method",
                            std::any::type_name::<M>()
                        ));
                    }
                    compared += bundle.len();
                }
            }
        }
    }
    Ok(compared)
}

/// Each block of `terms()` and `control_step()` beside the separate method's, as f64 (exactly: f32 widens
/// without rounding).
fn bundles_and_members<
    const N: usize,
    const P0: usize,
    const P1: usize,
    M: Model<N, P0, P1>,
    T: Real,
>(
    m: &M,
    x: &[Vector<N, T>; 5],
    phi: &[Vector<P1, T>; 2],
) -> Vec<(&'static str, Vec<f64>, Vec<f64>)> {
    let ([q, qd, v, a, tau], [phi1, phi2]) = (x, phi);
    let b = |s: &[T]| s.iter().map(|&t| t.to_f64()).collect::<Vec<f64>>();
    let t = m.terms(q, qd, phi1, phi2);
    let s = m.control_step(q, qd, v, a, tau, phi1, phi2);
    let (mm, c, g) = (
        m.mass_matrix(q, phi1),
        m.coriolis(q, qd, phi1),
        m.gravity(q, phi1),
    );
    let (f, y) = (m.mass_rate_term(q, phi2), m.regressor(q, qd, v, a));
    let fd = m.forward_dynamics(q, qd, tau, phi1, phi2);
    let block = |v: Option<Vector<N, T>>| v.map(|v| b(v.as_slice())).unwrap_or_default();
    vec![
        (
            "terms.mass_matrix",
            b(t.mass_matrix.as_slice()),
            b(mm.as_slice()),
        ),
        ("terms.coriolis", b(t.coriolis.as_slice()), b(c.as_slice())),
        (
            "terms.mass_rate_term",
            b(t.mass_rate_term.as_slice()),
            b(f.as_slice()),
        ),
        ("terms.gravity", b(t.gravity.as_slice()), b(g.as_slice())),
        (
            "control_step.mass_matrix",
            b(s.mass_matrix.as_slice()),
            b(mm.as_slice()),
        ),
        (
            "control_step.coriolis",
            b(s.coriolis.as_slice()),
            b(c.as_slice()),
        ),
        (
            "control_step.mass_rate_term",
            b(s.mass_rate_term.as_slice()),
            b(f.as_slice()),
        ),
        (
            "control_step.gravity",
            b(s.gravity.as_slice()),
            b(g.as_slice()),
        ),
        (
            "control_step.flux_force",
            b(s.flux_force.as_slice()),
            b(m.flux_force(q, phi2).as_slice()),
        ),
        ("control_step.y0", b(s.y0.as_slice()), b(y.y0.as_slice())),
        ("control_step.y1", b(s.y1.as_slice()), b(y.y1.as_slice())),
        ("control_step.y2", b(s.y2.as_slice()), b(y.y2.as_slice())),
        ("control_step.qdd", block(s.qdd), block(fd)),
    ]
}

/// The dual numbers where the copies act: in each copy, every method's values in `Dual<1>` (q₀ the
/// variable) equal its values in f64 to the bit — the dispatched copy fuses the value's multiply-adds and
/// sines for the dual numbers as for f64 (`Real::fused_mul_add`, `Real::sin_cos_all_fused`). The number of
/// values compared, or the first that differs.
fn dual_agrees<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    m: &M,
    seed: u64,
) -> Result<usize, String> {
    let mut rng = Rng(seed);
    let mut compared = 0;
    for state in 0..10 {
        let x = [3.0, 2.0, 2.0, 5.0, 10.0].map(|r| rng.vector::<N>(r));
        let phi1 = m.phi1_nominal() * (1.25 + 0.75 * rng.uniform(1.0));
        let phi2 = Vector::<P1>::from_fn(|i, _| M::PHI1_NOMINAL[i] * rng.uniform(1.0));
        let mut xd = x.map(|v| v.map(Dual::<1>::constant));
        xd[0][0] = Dual::variable(x[0][0], 0);
        let phid = [phi1, phi2].map(|v| v.map(Dual::<1>::constant));
        for copy in copies() {
            let (plain, dual) = in_copy(copy, || {
                (outputs(m, &x, &[phi1, phi2]), outputs(m, &xd, &phid))
            });
            compared += same_bits(&dual, &plain, |name| {
                format!(
                    "{} {name} in Dual<1> at state {state} (copy {copy:?}): its values are not f64's \
                     to the bit",
                    std::any::type_name::<M>()
                )
            })?;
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
    let avx2 = in_copy(InstructionSet::Avx2Fma, dispatch::instruction_set);
    if avx2 != selected.min(InstructionSet::Avx2Fma) || dispatch::instruction_set() != selected {
        eprintln!("dispatch_check: limit(Avx2Fma) selects {avx2:?}, with {selected:?} the choice");
        std::process::exit(1);
    }
    let copies = copies();
    let both = compare(&PouringArm, 1).and_then(|(n, a)| {
        let (m, b) = compare(&LiftLeaker, 2)?;
        Ok((n + m, [a[0].max(b[0]), a[1].max(b[1])]))
    });
    let one_pass =
        one_pass_agrees(&PouringArm, 3).and_then(|n| Ok(n + one_pass_agrees(&LiftLeaker, 4)?));
    let dual = dual_agrees(&PouringArm, 5).and_then(|n| Ok(n + dual_agrees(&LiftLeaker, 6)?));
    match both.and_then(|b| Ok((b, one_pass?, dual?))) {
        Ok(((n, [f64_worst, f32_worst]), same, dual)) => println!(
            "instruction set {selected:?}: {n} values compared, the copies {copies:?} within \
             {f64_worst:.1e} (f64) and {f32_worst:.1e} (f32) of each method's largest value (AVX-512's \
             AVX2's to the bit); {same} values of terms() and control_step() equal to the bit to the \
             separate methods' in every copy; {dual} values in Dual<1> equal to f64's to the bit in every \
             copy"
        ),
        Err(e) => {
            eprintln!("dispatch_check: {e}");
            std::process::exit(1);
        }
    }
}
