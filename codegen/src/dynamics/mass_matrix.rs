//! The inertia matrix M(q, φ) (2.22) in its exact forms: by the body Jacobians, and by the composite-rigid-body
//! recursion, plain or with its intermediates sealed. They are equal as functions (tested); which is cheapest
//! depends on the arm.

use super::kinematics::Kinematics;
use super::params::Parameter;
use super::recursive::Link;
use super::spatial::{BodyParams, Builder, Twist};
use crate::sym::Expr;

/// M = Σ_b [m J_oᵀJ_o + (first-moment cross terms) + J_ωᵀ I J_ω] (2.22) from the body-frame Jacobians, upper
/// triangle, then mirrored.
pub(super) fn jacobians(b: &mut Builder, params: &[BodyParams], kin: &Kinematics) -> Vec<Expr> {
    let n = kin.jw.len();
    let (jw, jo) = (&kin.jw, &kin.jo);
    let mut m_full = vec![b.g.zero(); n * n];
    for i in 0..n {
        for j in i..n {
            let mut acc = b.g.zero();
            for body in j..n {
                let p = &params[body];
                let (oi, oj) = (jo[body][i], jo[body][j]);
                let (wi, wj) = (jw[body][i], jw[body][j]);
                let oo = b.g.dot(&oi, &oj);
                let t1 = b.g.mul(p.m, oo);
                let c1 = b.cross(&oi, &wj);
                let c2 = b.cross(&oj, &wi);
                let cs = b.add3(&c1, &c2);
                let t2 = b.g.dot(&p.h, &cs);
                let iw = b.mat_vec(&p.i, &wj);
                let t3 = b.g.dot(&wi, &iw);
                let s = b.g.add(t1, t2);
                let s = b.g.add(s, t3);
                acc = b.g.add(acc, s);
            }
            m_full[i * n + j] = acc;
            m_full[j * n + i] = acc;
        }
    }
    m_full
}

/// M by the composite-rigid-body algorithm in body frames: the composite inertia of bodies k…n−1 in frame k,
/// I^c_k = I_k + X(I^c_{k+1}), gives M_kk = S_kᵀ I^c_k S_k, and the force I^c_k S_k carried down the chain
/// gives M_jk = S_jᵀ F for j < k.
pub(super) fn composite(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    seal: bool,
) -> Vec<Expr> {
    let n = links.len();
    let zero = b.g.zero();
    let axis: Vec<Twist> = links.iter().map(|l| l.axis).collect();
    let mut m = vec![zero; n * n];
    let mut composite: Option<BodyParams> = None;
    for k in (0..n).rev() {
        // I^c_k = I_k + (I^c_{k+1} expressed in frame k).
        let own = &params[k];
        let c = match composite.take() {
            None => *own,
            Some(child) => {
                let link = &links[k + 1];
                let moved = if seal {
                    link.inertia_to_parent(b, &child).sealed(b)
                } else {
                    // Unsealed, only the entries M asks for are computed: in one rotation.
                    let r = link.rotation_in_parent(b);
                    child.transformed(b, &r, link.offset())
                };
                own.add(b, &moved)
            }
        };
        let mut force = c.apply(b, &axis[k]);
        m[k * n + k] = axis[k].dot(b, &force);
        for j in (0..k).rev() {
            // The force in frame j + 1 expressed in frame j.
            let link = &links[j + 1];
            force = if seal {
                link.force_to_parent(b, &force).sealed(b)
            } else {
                let r = link.rotation_in_parent(b);
                force.force_to_parent(b, &r, link.offset())
            };
            let e = axis[j].dot(b, &force);
            m[j * n + k] = e;
            m[k * n + j] = e;
        }
        composite = Some(c);
    }
    m
}

/// F = Σ ∂M/∂φ1ᵢ φ2ᵢ (2.43) from a form of M: M is linear in φ1, so each ∂M/∂φ1ᵢ is exact and free of φ.
pub(super) fn mass_rate_term(
    b: &mut Builder,
    m: &[Expr],
    phi1: &[Parameter],
    phi2: &[Parameter],
) -> Vec<Expr> {
    let mut f = vec![b.g.zero(); m.len()];
    for (p1, p2) in phi1.iter().zip(phi2) {
        let rate = b.g.var_expr(p2.var);
        for (idx, &e) in m.iter().enumerate() {
            let d = b.g.diff(e, p1.var);
            let t = b.g.mul(d, rate);
            f[idx] = b.g.add(f[idx], t);
        }
    }
    f
}
