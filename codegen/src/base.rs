//! Base parameters: the identifiable linear combinations of the constant parameters φ0.
//!
//! Some columns of Y0 are linear combinations of others for every state (e.g. the mass of a body whose
//! origin moves on a circle about a vertical axis acts only through m l², like an inertia). The numerical
//! method: stack Y0 at random states, find its rank and a set of independent columns B by QR with column
//! pivoting, and express the dependent columns D as Y0_D = Y0_B K (least squares, exact up to rounding).
//! Then Y0 φ0 = Y0_B (φ0_B + K φ0_D): φ0_base = [1 | K] φ0 (columns reordered), Y0_base = Y0_B.
//!
//! A column independent of the others only by less than `RANK_TOL` (1e-9) of the largest pivot counts as
//! dependent, so that Y0_base stays well conditioned: an effect that small cannot be identified. A robot
//! whose geometry is that near one with exact dependences then has its identity to about that tolerance
//! rather than to rounding (`tests/fixtures/reference/ten_digit_arm.urdf`, its half turns written
//! 4.1e-10 rad off: 3e-10 relative).

use crate::dynamics::Parameter;
use crate::sym::{Expr, Graph, Var};

/// The base parameters of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct BaseParameters {
    /// Indices into φ0 of the independent columns, ascending: Y0_base = Y0[:, columns].
    pub columns: Vec<usize>,
    /// φ0_base = map · φ0, one row per base parameter (length P0 each).
    pub map: Vec<Vec<f64>>,
    /// Names: the combination each base parameter stands for, e.g. `link1.izz + 0.1444 link2.m`.
    pub names: Vec<String>,
    /// Values from the URDF.
    pub values: Vec<f64>,
}

/// Random states stacked.
const SAMPLES: usize = 40;

/// Relative tolerance on the pivots of R for a column to count as independent.
const RANK_TOL: f64 = 1e-9;

/// The base parameters of a regressor: `y0` is Y0 (n×P0, row-major) on `graph`, a function of the state
/// variables `[q, q̇, v, a]`; `phi0` names its columns and holds their values.
pub fn base_parameters(
    graph: &Graph,
    state: [&[Var]; 4],
    y0: &[Expr],
    phi0: &[Parameter],
) -> BaseParameters {
    let p0 = phi0.len();
    let rows = SAMPLES * state[0].len();
    let mut w = stacked(graph, state, y0, p0);
    let (perm, rank) = pivoted_qr(&mut w, rows, p0);
    let map = dependences(&w, rows, &perm, rank);
    // Base parameters in the order of their leading standard parameter.
    let mut order: Vec<usize> = (0..rank).collect();
    order.sort_by_key(|&r| perm[r]);
    let map: Vec<Vec<f64>> = order.iter().map(|&r| map[r].clone()).collect();
    let independent: Vec<usize> = order.iter().map(|&r| perm[r]).collect();
    let names = map.iter().map(|row| combination(row, phi0)).collect();
    let values = map
        .iter()
        .map(|row| row.iter().zip(phi0).map(|(x, p)| x * p.value).sum())
        .collect();
    BaseParameters {
        columns: independent,
        map,
        names,
        values,
    }
}

/// W: Y0 at [`SAMPLES`] random states stacked, (SAMPLES·n) × P0, column-major.
fn stacked(graph: &Graph, state: [&[Var]; 4], y0: &[Expr], p0: usize) -> Vec<f64> {
    let n = state[0].len();
    let rows = SAMPLES * n;
    let mut w = vec![0.0; rows * p0];
    let tape = graph.tape(y0);
    let mut vars = vec![0.0; graph.var_count()];
    let mut rng = crate::SplitMix64::new(0xba5e);
    for s in 0..SAMPLES {
        // q, q̇, v, a within ±3, ±2, ±2, ±5.
        for (vs, r) in state.iter().zip([3.0, 2.0, 2.0, 5.0]) {
            for v in vs.iter() {
                vars[v.0 as usize] = rng.uniform(-r, r);
            }
        }
        let y = tape.eval(&vars);
        for i in 0..n {
            for c in 0..p0 {
                w[c * rows + s * n + i] = y[i * p0 + c];
            }
        }
    }
    w
}

/// Householder QR of `w` (rows × p0, column-major) with column pivoting, in place: W P = Q R, R in the upper
/// triangle of `w`. The permutation and the rank, the pivots below [`RANK_TOL`] of the first counting as
/// zero.
fn pivoted_qr(w: &mut [f64], rows: usize, p0: usize) -> (Vec<usize>, usize) {
    let mut perm: Vec<usize> = (0..p0).collect();
    let mut norms: Vec<f64> = (0..p0).map(|c| col_norm2(w, rows, c, 0)).collect();
    let mut rank = 0;
    let mut first_pivot = 0.0;
    for k in 0..p0.min(rows) {
        let (best, &best_norm) = norms
            .iter()
            .enumerate()
            .skip(k)
            .max_by(|a, b| a.1.total_cmp(b.1))
            .expect("non-empty");
        if k == 0 {
            first_pivot = best_norm.sqrt();
        }
        if best_norm.sqrt() <= RANK_TOL * first_pivot || best_norm == 0.0 {
            break;
        }
        swap_cols(w, rows, k, best);
        perm.swap(k, best);
        norms.swap(k, best);
        reflect(w, rows, p0, k);
        for c in k + 1..p0 {
            norms[c] = col_norm2(w, rows, c, k + 1);
        }
        rank += 1;
    }
    (perm, rank)
}

/// The Householder reflector that zeroes column k below row k, applied to columns k … p0−1.
fn reflect(w: &mut [f64], rows: usize, p0: usize, k: usize) {
    let alpha = col_norm2(w, rows, k, k).sqrt();
    let x0 = w[k * rows + k];
    let alpha = if x0 > 0.0 { -alpha } else { alpha };
    let mut v: Vec<f64> = (k..rows).map(|r| w[k * rows + r]).collect();
    v[0] -= alpha;
    let vnorm2: f64 = v.iter().map(|x| x * x).sum();
    if vnorm2 > 0.0 {
        for c in k..p0 {
            let dot: f64 = (k..rows).map(|r| v[r - k] * w[c * rows + r]).sum();
            let f = 2.0 * dot / vnorm2;
            for r in k..rows {
                w[c * rows + r] -= f * v[r - k];
            }
        }
    }
}

/// φ0_base = map · φ0, one row per independent column of the factored `w` (in pivot order): W P = Q [R11
/// R12; 0 0], so the dependent columns are W_D = W_B K with K = R11⁻¹ R12 (back substitution on the
/// triangular factor, which keeps the accuracy of the QR rather than squaring its condition).
fn dependences(w: &[f64], rows: usize, perm: &[usize], rank: usize) -> Vec<Vec<f64>> {
    let p0 = perm.len();
    let r_at = |i: usize, j: usize| w[j * rows + i];
    let mut map = vec![vec![0.0; p0]; rank];
    for (r, row) in map.iter_mut().enumerate() {
        row[perm[r]] = 1.0;
    }
    for d in rank..p0 {
        let mut k = vec![0.0; rank];
        for i in (0..rank).rev() {
            let s: f64 = (i + 1..rank).map(|j| r_at(i, j) * k[j]).sum();
            k[i] = (r_at(i, d) - s) / r_at(i, i);
        }
        for (r, x) in k.into_iter().enumerate() {
            // Coefficients are physical constants (lengths squared, ...); drop rounding noise.
            map[r][perm[d]] = if x.abs() < 1e-11 { 0.0 } else { x };
        }
    }
    map
}

/// The name of a base parameter: its row of the map as a sum of named standard parameters, e.g.
/// `link1.izz + 0.1444 link2.m`.
fn combination(row: &[f64], phi0: &[Parameter]) -> String {
    let mut s = String::new();
    for (c, &x) in row.iter().enumerate() {
        if x == 0.0 {
            continue;
        }
        let name = &phi0[c].name;
        // A coefficient of 1 to rounding (the QR's 1.000000000000001) is written as the exact 1 is.
        let unit = short(x) == "1";
        if s.is_empty() {
            s = if unit {
                name.clone()
            } else {
                format!("{} {name}", short(x))
            };
        } else if unit {
            s += &format!(" + {name}");
        } else if x < 0.0 {
            s += &format!(" - {} {name}", short(-x));
        } else {
            s += &format!(" + {} {name}", short(x));
        }
    }
    s
}

fn short(x: f64) -> String {
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

fn col_norm2(w: &[f64], rows: usize, c: usize, from: usize) -> f64 {
    (from..rows).map(|r| w[c * rows + r].powi(2)).sum()
}

fn swap_cols(w: &mut [f64], rows: usize, a: usize, b: usize) {
    if a != b {
        for r in 0..rows {
            w.swap(a * rows + r, b * rows + r);
        }
    }
}
