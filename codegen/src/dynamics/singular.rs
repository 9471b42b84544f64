//! Motions that move no mass: a q̇ along which M(q) is singular at every configuration, where the joints
//! together move no body though each alone may (two revolute joints on one axis with a massless link
//! between them, q̇ ∝ (1, −1); a link whose mass is on its joint's axis with no inertia about it).
//!
//! [`crate::chain::Chain::joints_moving_no_mass`] names a joint whose bodies have no mass at all, from the
//! data. A combination of joints cannot be read off the data so simply: M = Σ_b J_bᵀ I_b J_b is singular
//! along q̇ exactly where every body's I_b J_b q̇ vanishes, which depends on the configuration. So M is
//! evaluated at configurations drawn (seeded, the generated code the same on every run), scaled to a unit
//! diagonal so that the test weighs each joint by its own load and not by the robot's heaviest
//! ([`RELATIVE`], [`ZERO_DIAGONAL`]), and its null directions are taken at every one of them. A structural
//! zero comes out exactly 0 or at the rounding of the sums, about 10⁻¹⁶; a light but real link (a 10⁻¹⁰
//! kg m² hand on an 800 kg gantry, a tool 0.1 mm off its wrist's axis) is many orders above it once scaled.
//! Where every draw has such a direction (with the time-varying elements full, [`with_matter`]), q̈ has no
//! solution at any state drawn, and forward dynamics is `None` as for a joint that moves no mass (the
//! pivots' signs would otherwise be left to the rounding).

use std::fmt;

use super::params::Parameter;
use crate::chain::{Chain, Motion};
use crate::sym::{Expr, Graph, Var};
use crate::SplitMix64;

/// An eigenvalue of M scaled to a unit diagonal at most this counts as zero: structural zeros come out near
/// 10⁻¹⁶, and two joints whose motions are alike to 10⁻¹⁰ at every configuration drawn move the same mass.
pub const RELATIVE: f64 = 1e-10;

/// A joint whose diagonal of M is at most this fraction of the largest moves nothing: a structural zero
/// comes out exactly 0 or near 10⁻³² (a point mass on an axis written askew), a placeholder inertia of
/// 10⁻¹² kg m² on a 1,000 kg gantry 10⁻¹⁵.
pub const ZERO_DIAGONAL: f64 = 1e-20;

/// The configurations M is evaluated at.
pub const DRAWS: usize = 6;

/// A component of a unit direction below this is taken as the joint not moving in it.
const COMPONENT: f64 = 1e-6;

/// A direction of q̇ that moves no mass at any configuration drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct MasslessMotion {
    /// The joints that move in it: (index in the chain, name, component), the largest component 1 in
    /// magnitude and the first positive; where the direction changes with q, its components at the first
    /// configuration drawn.
    pub joints: Vec<(usize, String, f64)>,
    /// Whether the direction is the same at every draw (a constant combination of the joints' rates).
    pub constant: bool,
}

impl MasslessMotion {
    /// What moves no mass: the joint, or the joints and (where constant) their rates' combination.
    pub fn what(&self) -> String {
        let names: Vec<String> = self
            .joints
            .iter()
            .map(|(_, name, _)| format!("{name:?}"))
            .collect();
        if let [one] = names.as_slice() {
            return format!(
                "joint {one} moves no mass (what it turns has no mass off its axis and no inertia about it)"
            );
        }
        let mut what = format!("joints {} together move no mass", names.join(", "));
        if self.constant {
            let rates: Vec<String> = self
                .joints
                .iter()
                .map(|(_, name, x)| format!("{name} {}", rounded(*x)))
                .collect();
            what += &format!(" along q̇ ∝ ({})", rates.join(", "));
        }
        what
    }
}

impl fmt::Display for MasslessMotion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: M is singular at each of {DRAWS} configurations drawn, `forward_dynamics` returns `None`",
            self.what()
        )
    }
}

/// A component to six digits, with the minus sign of the text.
fn rounded(x: f64) -> String {
    let r = (x * 1e6).round() / 1e6;
    let r = if r == 0.0 { 0.0 } else { r };
    r.to_string().replace('-', "−")
}

/// The directions of q̇ that move no mass at every configuration drawn, from M's expressions (row-major,
/// φ0 folded) in the variables `q` and those of `phi1`, each at [`with_matter`].
pub fn massless_motions(
    g: &Graph,
    chain: &Chain,
    mass_matrix: &[Expr],
    q: &[Var],
    phi1: &[Parameter],
) -> Vec<MasslessMotion> {
    let n = q.len();
    let tape = g.tape(mass_matrix);
    let mut vars = vec![0.0; g.var_count()];
    for p in phi1 {
        vars[p.var.0 as usize] = with_matter(p);
    }
    let mut rng = SplitMix64::new(0x7476_6479_6e00_0001);
    let mut null_spaces = Vec::with_capacity(DRAWS);
    for _ in 0..DRAWS {
        for (v, joint) in q.iter().zip(&chain.joints) {
            let span = match joint.motion {
                Motion::Prismatic => 1.0,
                _ => std::f64::consts::PI,
            };
            vars[v.0 as usize] = rng.uniform(-span, span);
        }
        let m = tape.eval(&vars);
        let null = null_space(&m, n);
        if null.is_empty() {
            return Vec::new();
        }
        null_spaces.push(null);
    }
    let first = &null_spaces[0];
    let constant = null_spaces[1..]
        .iter()
        .fold(first.clone(), |u, w| intersection(&u, w));
    let turning = complement(first, &constant);
    let alone = chain.joints_moving_no_mass();
    let named_already =
        |m: &MasslessMotion| matches!(m.joints.as_slice(), [(k, _, _)] if alone.contains(k));
    let constant = echelon(&constant, n).into_iter().map(|v| (v, true));
    let turning = echelon(&turning, n).into_iter().map(|v| (v, false));
    constant
        .chain(turning)
        .map(|(v, constant)| motion(chain, &v, constant))
        .filter(|m| !named_already(m))
        .collect()
}

/// A projection's squared length at least this of the vector's lies in the space, to the rounding.
const WITHIN: f64 = (1.0 - 1e-9) * (1.0 - 1e-9);

/// An orthonormal basis of the directions in both spans (each orthonormal): the eigenvectors of eigenvalue
/// 1 of U P_W Uᵀ, P_W the projection on W, taken back by U. The directions that stay null at every draw are
/// found so even where a draw's basis mixes them with one that turns with q (a wrist's twin pair (1, −1)
/// sharing a joint with an arm's redundancy), which a test of each basis vector would miss.
fn intersection(u: &[Vec<f64>], w: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let k = u.len();
    let gram: Vec<f64> = (0..k * k)
        .map(|x| {
            w.iter()
                .map(|b| dot(&u[x / k], b) * dot(&u[x % k], b))
                .sum()
        })
        .collect();
    let (values, vectors) = jacobi(&gram, k);
    let kept = (0..k).filter(|&c| values[c] >= WITHIN).map(|c| {
        let mut v = vec![0.0; u.first().map_or(0, Vec::len)];
        for (r, row) in u.iter().enumerate() {
            v.iter_mut()
                .zip(row)
                .for_each(|(x, y)| *x += vectors[r * k + c] * y);
        }
        v
    });
    orthonormal(kept.collect())
}

/// An orthonormal basis of the directions of the span `all` orthogonal to its subspace `part` (both
/// orthonormal): those that move no mass at the first draw but turn with q.
fn complement(all: &[Vec<f64>], part: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = part.to_vec();
    for v in all {
        let mut v = v.clone();
        for u in &out {
            let d = dot(&v, u);
            v.iter_mut().zip(u).for_each(|(x, y)| *x -= d * y);
        }
        let norm = dot(&v, &v).sqrt();
        if norm > 1e-6 {
            v.iter_mut().for_each(|x| *x /= norm);
            out.push(v);
        }
    }
    out.split_off(part.len())
}

/// The reduced row echelon form of a basis (its vectors as rows): the same space, written so that motions
/// on joints apart (a lift's two stages, a wrist elsewhere on the arm) are named apart however the
/// eigenvectors of a repeated zero mix them.
fn echelon(basis: &[Vec<f64>], n: usize) -> Vec<Vec<f64>> {
    let mut rows = basis.to_vec();
    let mut lead = 0;
    for col in 0..n {
        if lead == rows.len() {
            break;
        }
        let pivot = (lead..rows.len())
            .max_by(|&a, &b| rows[a][col].abs().total_cmp(&rows[b][col].abs()))
            .unwrap_or(lead);
        if rows[pivot][col].abs() < COMPONENT {
            continue;
        }
        rows.swap(lead, pivot);
        let p = rows[lead][col];
        rows[lead].iter_mut().for_each(|x| *x /= p);
        for r in 0..rows.len() {
            if r != lead {
                let k = rows[r][col];
                let lead_row = rows[lead].clone();
                rows[r]
                    .iter_mut()
                    .zip(&lead_row)
                    .for_each(|(x, l)| *x -= k * l);
            }
        }
        lead += 1;
    }
    rows
}

/// A time-varying parameter with matter in it: its nominal value, plus 1 kg for a mass and 1 kg m² for a
/// moment of inertia. A vessel may start empty, and M without its matter may be singular where M with it
/// is not; adding matter only adds J_eᵀ ΔI_e J_e ⪰ 0, so a direction that moves no mass with this much
/// moves none with any matter the elements can hold, and forward dynamics has no solution at any state.
pub fn with_matter(p: &Parameter) -> f64 {
    match p.field() {
        "m" | "ixx" | "iyy" | "izz" => p.value + 1.0,
        _ => p.value,
    }
}

/// The joints of direction `v`, scaled so that its largest component is 1 in magnitude and its first is
/// positive (a direction and its opposite are one motion).
fn motion(chain: &Chain, v: &[f64], constant: bool) -> MasslessMotion {
    let largest = v.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let first = v.iter().copied().find(|x| x.abs() >= COMPONENT * largest);
    let scale = largest * first.map_or(1.0, f64::signum);
    let joints = v
        .iter()
        .enumerate()
        .filter(|(_, x)| x.abs() >= COMPONENT * largest)
        .map(|(k, x)| (k, chain.joints[k].name.clone(), x / scale))
        .collect();
    MasslessMotion { joints, constant }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// An orthonormal basis of the null space of the symmetric positive semi-definite `m` (n×n, row-major):
/// each joint whose diagonal is at most [`ZERO_DIAGONAL`] of the largest (it moves nothing, and neither
/// does its row), and over the others the eigenvectors of M scaled to a unit diagonal, D^-½ M D^-½, whose
/// eigenvalue is at most [`RELATIVE`], taken back by D^-½. Scaled, the test has no units (kg for a
/// prismatic joint, kg m² for a revolute one) and no scale: a 10⁻¹⁰ kg m² hand on an 800 kg gantry has a
/// unit diagonal as every joint does. None where M is zero (no mass at all, refused before).
fn null_space(m: &[f64], n: usize) -> Vec<Vec<f64>> {
    let diagonal: Vec<f64> = (0..n).map(|i| m[i * n + i]).collect();
    let largest = diagonal.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return Vec::new();
    }
    let (zero, kept): (Vec<usize>, Vec<usize>) =
        (0..n).partition(|&i| diagonal[i] <= ZERO_DIAGONAL * largest);
    let mut basis: Vec<Vec<f64>> = zero
        .iter()
        .map(|&i| (0..n).map(|j| if j == i { 1.0 } else { 0.0 }).collect())
        .collect();
    let k = kept.len();
    let root: Vec<f64> = kept.iter().map(|&i| diagonal[i].sqrt()).collect();
    let scaled: Vec<f64> = (0..k * k)
        .map(|x| m[kept[x / k] * n + kept[x % k]] / (root[x / k] * root[x % k]))
        .collect();
    let (values, vectors) = jacobi(&scaled, k);
    for c in (0..k).filter(|&c| values[c] <= RELATIVE) {
        let mut v = vec![0.0; n];
        for (r, &i) in kept.iter().enumerate() {
            v[i] = vectors[r * k + c] / root[r];
        }
        basis.push(v);
    }
    orthonormal(basis)
}

/// `vectors` made orthonormal by Gram and Schmidt (they are independent: eigenvectors of distinct
/// columns, mapped by a diagonal).
fn orthonormal(vectors: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = Vec::with_capacity(vectors.len());
    for mut v in vectors {
        for u in &out {
            let d = dot(&v, u);
            v.iter_mut().zip(u).for_each(|(x, y)| *x -= d * y);
        }
        let norm = dot(&v, &v).sqrt();
        v.iter_mut().for_each(|x| *x /= norm);
        out.push(v);
    }
    out
}

/// The eigenvalues and eigenvectors (columns, row-major) of the symmetric `m` by cyclic Jacobi rotations:
/// accurate to the rounding for the small matrices of a chain (n ≤ 24).
fn jacobi(m: &[f64], n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut a = m.to_vec();
    let mut v = vec![0.0; n * n];
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i * n + j] * a[i * n + j])
            .sum();
        let diag: f64 = (0..n).map(|i| a[i * n + i] * a[i * n + i]).sum();
        if off <= 1e-30 * diag || off == 0.0 {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                rotate(&mut a, &mut v, n, p, q);
            }
        }
    }
    ((0..n).map(|i| a[i * n + i]).collect(), v)
}

/// One Jacobi rotation zeroing a_pq (Golub and Van Loan, algorithm 8.5.2).
fn rotate(a: &mut [f64], v: &mut [f64], n: usize, p: usize, q: usize) {
    let apq = a[p * n + q];
    if apq == 0.0 {
        return;
    }
    let tau = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
    let t = tau.signum() / (tau.abs() + (1.0 + tau * tau).sqrt());
    let t = if tau == 0.0 { 1.0 } else { t };
    let c = 1.0 / (1.0 + t * t).sqrt();
    let s = t * c;
    for k in 0..n {
        let (akp, akq) = (a[k * n + p], a[k * n + q]);
        a[k * n + p] = c * akp - s * akq;
        a[k * n + q] = s * akp + c * akq;
    }
    for k in 0..n {
        let (apk, aqk) = (a[p * n + k], a[q * n + k]);
        a[p * n + k] = c * apk - s * aqk;
        a[q * n + k] = s * apk + c * aqk;
    }
    for k in 0..n {
        let (vkp, vkq) = (v[k * n + p], v[k * n + q]);
        v[k * n + p] = c * vkp - s * vkq;
        v[k * n + q] = s * vkp + c * vkq;
    }
    // Zero by construction; what the products leave is rounding.
    a[p * n + q] = 0.0;
    a[q * n + p] = 0.0;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_finds_the_eigenvalues_and_a_null_direction() {
        // [[2, 2, 0], [2, 2, 0], [0, 0, 3]]: eigenvalues 0, 3, 4, null direction (1, −1, 0)/√2.
        let m = [2.0, 2.0, 0.0, 2.0, 2.0, 0.0, 0.0, 0.0, 3.0];
        let (mut values, _) = jacobi(&m, 3);
        values.sort_by(f64::total_cmp);
        for (got, want) in values.iter().zip([0.0, 3.0, 4.0]) {
            assert!((got - want).abs() < 1e-14, "{values:?}");
        }
        let null = null_space(&m, 3);
        assert_eq!(null.len(), 1);
        let v = &null[0];
        assert!((v[0] + v[1]).abs() < 1e-14 && v[2].abs() < 1e-14, "{v:?}");
        assert!((v[0].abs() - 0.5_f64.sqrt()).abs() < 1e-14, "{v:?}");
    }

    /// Scaled to a unit diagonal, light joints are weighed by their own load: a light hand on a heavy base,
    /// a placeholder inertia, a weak coupling are real; a zero diagonal, or two rows alike at any scale, are
    /// not.
    #[test]
    fn a_light_but_real_direction_is_not_null() {
        assert!(null_space(&[800.0, 0.0, 0.0, 1e-10], 2).is_empty());
        assert!(null_space(&[1000.0, 0.0, 0.0, 1e-12], 2).is_empty());
        assert!(null_space(&[800.0, 1e-6, 1e-6, 1e-10], 2).is_empty());
        assert_eq!(null_space(&[1000.0, 0.0, 0.0, 0.0], 2), [[0.0, 1.0]]);
        assert_eq!(null_space(&[1000.0, 0.0, 0.0, 1e-25], 2).len(), 1);
        // Rows alike at 10⁻¹⁰: (1, −2·10⁵) moves nothing.
        let twin = null_space(&[4.0, 2e-5, 2e-5, 1e-10], 2);
        assert_eq!(twin.len(), 1, "{twin:?}");
        assert!((twin[0][1] / twin[0][0] + 2e5).abs() < 1e-3, "{twin:?}");
    }

    /// A rotation matrix from URDF's rpy: Rz(yaw) Ry(pitch) Rx(roll).
    fn rpy(r: f64, p: f64, y: f64) -> [[f64; 3]; 3] {
        let (sr, cr, sp, cp, sy, cy) = (r.sin(), r.cos(), p.sin(), p.cos(), y.sin(), y.cos());
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    }

    /// A random chain of `n` joints, every body massive; with `twin` = Some(k), body k is massless and
    /// joint k + 1 is of joint k's kind on the same line (a revolute's axis through its origin, a prismatic's
    /// direction), so that q̇ ∝ (…, 1, −1, …) moves nothing.
    fn random_chain(rng: &mut SplitMix64, n: usize, twin: Option<usize>) -> String {
        let mut text = String::from("<robot name=\"random\">\n  <link name=\"l\"/>\n");
        let mut previous: Option<(bool, [f64; 3])> = None;
        for k in 0..n {
            let twin_of_previous = twin.is_some_and(|t| t + 1 == k);
            let (revolute, axis, xyz, angles) = match (twin_of_previous, previous) {
                (true, Some((revolute, axis))) => {
                    let angles = [0; 3].map(|_| rng.uniform(-3.0, 3.0));
                    let r = rpy(angles[0], angles[1], angles[2]);
                    // The axis in the new frame is Rᵀ times the previous one; a revolute's origin on its line.
                    let moved: [f64; 3] =
                        [0, 1, 2].map(|c| (0..3).map(|i| r[i][c] * axis[i]).sum());
                    let t = rng.uniform(-0.3, 0.3);
                    let xyz = if revolute {
                        axis.map(|a| t * a)
                    } else {
                        [0; 3].map(|_| rng.uniform(-0.3, 0.3))
                    };
                    (revolute, moved, xyz, angles)
                }
                _ => {
                    let raw = [0; 3].map(|_| rng.uniform(-1.0, 1.0));
                    let norm = raw.iter().map(|x| x * x).sum::<f64>().sqrt();
                    let revolute = rng.uniform(0.0, 1.0) < 0.7;
                    let xyz = [0; 3].map(|_| rng.uniform(-0.3, 0.3));
                    (
                        revolute,
                        raw.map(|x| x / norm),
                        xyz,
                        [0; 3].map(|_| rng.uniform(-3.0, 3.0)),
                    )
                }
            };
            let kind = if revolute { "revolute" } else { "prismatic" };
            let f = |v: [f64; 3]| format!("{} {} {}", v[0], v[1], v[2]);
            let parent = if k == 0 {
                "l".to_string()
            } else {
                format!("l{}", k - 1)
            };
            text += &format!(
                "  <joint name=\"j{k}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"l{k}\"/>\
                 <origin xyz=\"{}\" rpy=\"{}\"/><axis xyz=\"{}\"/>\
                 <limit effort=\"1\" velocity=\"1\" lower=\"-1\" upper=\"1\"/></joint>\n",
                f(xyz),
                f(angles),
                f(axis)
            );
            if twin == Some(k) {
                text += &format!("  <link name=\"l{k}\"/>\n");
            } else {
                let com = [0; 3].map(|_| rng.uniform(-0.2, 0.2));
                let moments = [0; 3].map(|_| rng.uniform(0.02, 0.04));
                let turned = [0; 3].map(|_| rng.uniform(-3.0, 3.0));
                text += &format!(
                    "  <link name=\"l{k}\"><inertial><origin xyz=\"{}\" rpy=\"{}\"/><mass value=\"{}\"/>\
                     <inertia ixx=\"{}\" ixy=\"0\" ixz=\"0\" iyy=\"{}\" iyz=\"0\" izz=\"{}\"/></inertial></link>\n",
                    f(com),
                    f(turned),
                    rng.uniform(0.5, 2.0),
                    moments[0],
                    moments[1],
                    moments[2]
                );
            }
            previous = Some((revolute, axis));
        }
        text + "</robot>\n"
    }

    /// Random chains of 2 to 6 joints: with every body massive, no motion is named; with a massless body
    /// between two joints on one line, exactly that pair is, as q̇ ∝ (1, −1), and forward dynamics is `None`.
    #[test]
    fn random_chains_name_exactly_the_twin_joints() {
        let mut rng = SplitMix64::new(2026);
        for case in 0..10 {
            let n = 2 + case % 5;
            let massive = random_chain(&mut rng, n, None);
            let model = crate::load("random.urdf", &massive, &Default::default())
                .unwrap_or_else(|e| panic!("{e}\n{massive}"));
            assert!(
                model.massless_motions.is_empty(),
                "{:?}\n{massive}",
                model.massless_motions
            );
            let k = (case * 3) % (n - 1);
            let twinned = random_chain(&mut rng, n, Some(k));
            let model = crate::load("random.urdf", &twinned, &Default::default())
                .unwrap_or_else(|e| panic!("{e}\n{twinned}"));
            let named: Vec<Vec<(usize, f64)>> = model
                .massless_motions
                .iter()
                .map(|m| m.joints.iter().map(|j| (j.0, j.2)).collect())
                .collect();
            assert_eq!(named.len(), 1, "{named:?}\n{twinned}");
            let pair = &named[0];
            assert_eq!(
                pair.iter().map(|j| j.0).collect::<Vec<_>>(),
                [k, k + 1],
                "{twinned}"
            );
            assert!(
                (pair[0].1 - 1.0).abs() < 1e-9 && (pair[1].1 + 1.0).abs() < 1e-9,
                "{pair:?}"
            );
            assert!(model.massless_motions[0].constant);
        }
    }

    /// A planar arm of four revolute joints moving one point mass (massless links, the first two on one
    /// axis) and a massless flange: the pair (1, −1) moves nothing at every configuration, and a direction
    /// through all four that turns with q (the arm's redundancy) nothing at each. A draw's basis mixes them
    /// and its echelon form has neither (rows (1, 0, …) and (0, 1, …)); the intersection of the draws finds
    /// the pair with its rates. The flange, named by [`Chain::joints_moving_no_mass`], is not named again.
    #[test]
    fn a_constant_pair_is_found_beside_a_direction_that_turns() {
        let joint = |name: &str, parent: &str, child: &str, x: f64| {
            format!(
                "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
                 <origin xyz=\"{x} 0 0\"/><axis xyz=\"0 0 1\"/>\
                 <limit effort=\"1\" velocity=\"1\" lower=\"-3\" upper=\"3\"/></joint>"
            )
        };
        let text = [
            "<robot name=\"planar\"><link name=\"base\"/><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>",
            &joint("j1", "base", "a", 0.0),
            &joint("j2", "a", "b", 0.0),
            &joint("j3", "b", "c", 0.4),
            &joint("j4", "c", "d", 0.3),
            "<link name=\"d\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"2\"/>\
             <inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>",
            &joint("flange", "d", "e", 0.1),
            "<link name=\"e\"/></robot>",
        ]
        .concat();
        let model = crate::load("planar.urdf", &text, &Default::default())
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(model.chain.joints_moving_no_mass(), [4]);
        let named: Vec<(Vec<(&str, f64)>, bool)> = model
            .massless_motions
            .iter()
            .map(|m| {
                (
                    m.joints.iter().map(|(_, n, x)| (n.as_str(), *x)).collect(),
                    m.constant,
                )
            })
            .collect();
        assert_eq!(named.len(), 2, "{named:?}");
        let (pair, turning) = (&named[0], &named[1]);
        assert!(pair.1 && !turning.1, "{named:?}");
        assert_eq!(pair.0.iter().map(|j| j.0).collect::<Vec<_>>(), ["j1", "j2"]);
        assert!(
            (pair.0[0].1 - 1.0).abs() < 1e-9 && (pair.0[1].1 + 1.0).abs() < 1e-9,
            "{pair:?}"
        );
        assert_eq!(
            turning.0.iter().map(|j| j.0).collect::<Vec<_>>(),
            ["j1", "j2", "j3", "j4"]
        );
        // Orthogonal to the pair: the turning direction moves j1 and j2 alike.
        assert!(
            (turning.0[0].1 - turning.0[1].1).abs() < 1e-9,
            "{turning:?}"
        );
        assert!(model.massless_motions[0]
            .to_string()
            .contains("along q̇ ∝ (j1 1, j2 −1)"));
    }

    #[test]
    fn components_are_written_to_six_digits() {
        assert_eq!(rounded(-1.0), "−1");
        assert_eq!(rounded(0.50000000001), "0.5");
        assert_eq!(rounded(-1e-9), "0");
    }
}
