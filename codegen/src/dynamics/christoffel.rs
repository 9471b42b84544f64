//! The literal Christoffel form (2.35): C by exact differentiation of M at fixed parameters, and the
//! regressor's τ = M a + C v + F v + g with it. Compact for short chains (the NSK arm's C is the thesis' four
//! terms of (4.3)), but its cost grows like n⁵.

use crate::sym::{Expr, Graph, Var};

/// C from Christoffel symbols of the first kind (2.35), by exact differentiation of M at fixed parameters:
/// c_kj = Σ_i ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k) q̇_i, each ∂M/∂q entry sealed so that the three-term
/// combinations do not re-add its terms.
pub fn coriolis(g: &mut Graph, m: &[Expr], q: &[Var], qd: &[Var]) -> Vec<Expr> {
    let n = q.len();
    let dm: Vec<Vec<Expr>> = q
        .iter()
        .map(|&qi| {
            m.iter()
                .map(|&e| {
                    let d = g.diff(e, qi);
                    g.seal(d)
                })
                .collect()
        })
        .collect();
    let mut c = vec![g.zero(); n * n];
    for k in 0..n {
        for j in 0..n {
            let mut acc = g.zero();
            for i in 0..n {
                let s = g.add(dm[i][k * n + j], dm[j][k * n + i]);
                let s = g.sub(s, dm[k][i * n + j]);
                let qdi = g.var_expr(qd[i]);
                let t = g.mul(s, qdi);
                acc = g.add_scaled(acc, 0.5, t);
            }
            c[k * n + j] = acc;
        }
    }
    c
}

/// τ = M a + C v + F v + g (row-major n×n M, C, F; g of n entries), with `a`, `v` the regressor's reference
/// acceleration and velocity.
pub(super) fn torque(
    g: &mut Graph,
    m: &[Expr],
    c: &[Expr],
    f: &[Expr],
    gravity: &[Expr],
    a: &[Expr],
    v: &[Expr],
) -> Vec<Expr> {
    let n = gravity.len();
    let mut tau = Vec::with_capacity(n);
    for i in 0..n {
        let mut acc = gravity[i];
        for j in 0..n {
            let ma = g.mul(m[i * n + j], a[j]);
            let cf = g.add(c[i * n + j], f[i * n + j]);
            let cv = g.mul(cf, v[j]);
            acc = g.add(acc, ma);
            acc = g.add(acc, cv);
        }
        tau.push(acc);
    }
    tau
}
