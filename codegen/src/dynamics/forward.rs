//! Forward dynamics q̈ = M⁻¹ (τ + Q − C q̇ − F q̇ − g) (2.44) in closed form for one arm.
//!
//! The bias h = C q̇ + F q̇ + g is the regressor's τ at v = q̇, a = 0 (the cheapest recursion,
//! [`super::recursive`]); M⁻¹ is applied by an LDLᵀ factorisation of M generated for the arm: each entry of
//! L and D and each intermediate of the two triangular solves sealed, so that the factorisation costs
//! n³/6 multiplications and n divisions instead of expanding into M's entries. The pivots D_j are returned
//! too: M is positive definite exactly when every one is positive, which the caller checks.

use super::spatial::Builder;
use crate::sym::Expr;

/// `M⁻¹ rhs` for the n × n symmetric `m` (row-major), and the pivots of its LDLᵀ factorisation.
pub(super) fn ldlt_solve(b: &mut Builder, m: &[Expr], rhs: &[Expr]) -> (Vec<Expr>, Vec<Expr>) {
    let n = rhs.len();
    let g = &mut b.g;
    let mut l = vec![g.zero(); n * n];
    let mut d = vec![g.zero(); n];
    let mut inv = vec![g.zero(); n];
    for j in 0..n {
        // D_j = M_jj − Σ_k L_jk² D_k.
        let mut dj = m[j * n + j];
        for k in 0..j {
            let ljk_dk = g.mul(l[j * n + k], d[k]);
            let t = g.mul(ljk_dk, l[j * n + k]);
            dj = g.sub(dj, t);
        }
        d[j] = g.seal(dj);
        inv[j] = g.recip(d[j]);
        // L_ij = (M_ij − Σ_k L_ik L_jk D_k) / D_j.
        for i in j + 1..n {
            let mut s = m[i * n + j];
            for k in 0..j {
                let ljk_dk = g.mul(l[j * n + k], d[k]);
                let t = g.mul(l[i * n + k], ljk_dk);
                s = g.sub(s, t);
            }
            let lij = g.mul(s, inv[j]);
            l[i * n + j] = g.seal(lij);
        }
    }
    // L y = rhs, D z = y, Lᵀ x = z.
    let mut y = vec![g.zero(); n];
    for i in 0..n {
        let mut s = rhs[i];
        for k in 0..i {
            let t = g.mul(l[i * n + k], y[k]);
            s = g.sub(s, t);
        }
        y[i] = g.seal(s);
    }
    let mut x = vec![g.zero(); n];
    for i in (0..n).rev() {
        let mut s = g.mul(y[i], inv[i]);
        for k in i + 1..n {
            let t = g.mul(l[k * n + i], x[k]);
            s = g.sub(s, t);
        }
        x[i] = g.seal(s);
    }
    (x, d)
}
