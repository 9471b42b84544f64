//! The energies of (2.23)–(2.24): the potential energy V(q, φ) and gravity g = ∂V/∂q, and the kinetic energy
//! T = ½ q̇ᵀ M q̇.

use super::kinematics::Kinematics;
use super::spatial::{BodyParams, Builder, Vec3};
use crate::sym::{Expr, Var};

/// Potential energy V = −Σ_b g0ᵀ (m_b p_b + R_b h_b) (2.24), with `grav` = g0 in the root frame.
pub(super) fn potential(
    b: &mut Builder,
    params: &[BodyParams],
    kin: &Kinematics,
    grav: &Vec3,
) -> Expr {
    let mut potential = b.g.zero();
    for (body, (r, p)) in kin.world.iter().enumerate() {
        let bp = &params[body];
        let rh = b.mat_vec(r, &bp.h);
        let mp = p.map(|x| b.g.mul(bp.m, x));
        let pos = b.add3(&mp, &rh);
        let e = b.g.dot(grav, &pos);
        potential = b.g.sub(potential, e);
    }
    potential
}

/// g = ∂V/∂q, with the plus sign of erratum E21 in (2.33).
pub(super) fn gravity(b: &mut Builder, potential: Expr, q: &[Var]) -> Vec<Expr> {
    q.iter().map(|&qi| b.g.diff(potential, qi)).collect()
}

/// T = ½ q̇ᵀ M q̇ (2.23), from the entries of M (row-major n×n): Σ_i ½ M_ii q̇_i² + Σ_{i<j} M_ij q̇_i q̇_j.
pub(super) fn kinetic(b: &mut Builder, m: &[Expr], qd: &[Expr]) -> Expr {
    let n = qd.len();
    let mut t = b.g.zero();
    for i in 0..n {
        let qi2 = b.g.mul(qd[i], qd[i]);
        let d = b.g.mul(m[i * n + i], qi2);
        t = b.g.add_scaled(t, 0.5, d);
        for j in i + 1..n {
            let qij = b.g.mul(qd[i], qd[j]);
            let o = b.g.mul(m[i * n + j], qij);
            t = b.g.add(t, o);
        }
    }
    t
}
