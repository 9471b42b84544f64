//! The Christoffel C(q, q̇) of (2.35) by composite bodies, O(n²): the form that keeps long chains cheap
//! (the recursion of [`super::recursive::coriolis`] is O(n³)).
//!
//! With the joint twists S_k and their rates Ṡ_k = V_k × S_k in the world frame and, for each body,
//! B_b = ½ [İ_b + (I_b V_b)×̄] ((h×̄) x := x ×* h, so that B_b + B_bᵀ = İ_b = V_b ×* I_b − I_b V_b ×),
//! C = Σ_b J_bᵀ (I_b J̇_b + B_b J_b) is the Christoffel C: Ṁ = C + Cᵀ, and C(x) y = C(y) x because
//! J̇_b(x) y − J̇_b(y) x = V_b(x) × V_b(y) cancels B_b(V_b(x)) V_b(y) − B_b(V_b(y)) V_b(x) (Echeandia and
//! Wensing 2021). Summing over the bodies a joint carries, with I^C_k = Σ_{b ≥ k} I_b, İ^C_k = Σ İ_b and
//! the composite momentum h^C_k = Σ I_b V_b,
//!
//! - C_ij = S_i · (I^C_i Ṡ_j + B^C_i S_j) for j ≤ i, and C_ij = S_i · (I^C_j Ṡ_j + B^C_j S_j) for j > i.
//!
//! In body frames S_j and Ṡ_j are carried to frame i by the links' transforms (J_{i,j}, D_{i,j}); İ_b has
//! the structure of a rigid body's inertia with zero mass, so İ^C is carried like I^C; a C entry then costs
//! one pairing of two twists with two forces, where the recursion sums a projection over every body.

use super::recursive::Link;
use super::spatial::{BodyParams, Builder, Twist, Vec3};
use crate::sym::Expr;

/// The Christoffel C(q, q̇) by composite bodies, row-major n×n.
pub(super) fn coriolis(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    qd: &[Expr],
) -> Vec<Expr> {
    let n = links.len();
    let axis: Vec<Twist> = links.iter().map(|l| l.axis).collect();
    let Carried { twists, jac, rate } = carried(b, links, qd);
    // Backward: the composites of the bodies each joint carries, in its own frame.
    let composites = composites(b, params, &twists, links);
    let mut c = vec![b.g.zero(); n * n];
    for (i, comp) in composites.iter().enumerate() {
        let s = axis[i];
        // C_ij, j ≤ i: J_{i,j} · ½ (İ^C_i S_i − S_i ×* h^C_i) + D_{i,j} · I^C_i S_i.
        let inertial = comp.inertia.apply(b, &s);
        let rate_part = comp.rate.apply(b, &s);
        let gyro = s.cross_force(b, &comp.momentum);
        let pairs_j = rate_part.sub(b, &gyro).scale_const(b, 0.5).sealed(b);
        for j in 0..=i {
            let x = jac[i][j].dot(b, &pairs_j);
            let y = rate[i][j].dot(b, &inertial);
            c[i * n + j] = b.g.add(x, y);
        }
        // C_ki, k < i: J_{i,k} · (I^C_i D_{i,i} + ½ (İ^C_i S_i + S_i ×* h^C_i)).
        let own = comp.inertia.apply(b, &rate[i][i]);
        let half = rate_part.add(b, &gyro).scale_const(b, 0.5);
        let w = own.add(b, &half).sealed(b);
        for k in 0..i {
            c[k * n + i] = jac[i][k].dot(b, &w);
        }
    }
    c
}

/// What the forward pass carries to each body k, in frame k.
struct Carried {
    /// The body twists V_k.
    twists: Vec<Twist>,
    /// `jac[k][j]`: joint j's twist S_j, j ≤ k (J_{k,j}).
    jac: Vec<Vec<Twist>>,
    /// `rate[k][j]`: its rate Ṡ_j = V_j × S_j (D_{k,j}).
    rate: Vec<Vec<Twist>>,
}

/// Forward: body twists, and for j ≤ k the joint twists J_{k,j} and their rates D_{k,j} in frame k, each
/// moved from body k−1 by the link's transform.
fn carried(b: &mut Builder, links: &[Link], qd: &[Expr]) -> Carried {
    let n = links.len();
    let mut out = Carried {
        twists: Vec::with_capacity(n),
        jac: Vec::with_capacity(n),
        rate: Vec::with_capacity(n),
    };
    let mut v = Twist::zero(b);
    for (k, link) in links.iter().enumerate() {
        let axis = link.axis;
        let moved = link.to_child(b, &v);
        let s = axis.scale(b, qd[k]);
        v = moved.add(b, &s).sealed(b);
        let mut jk: Vec<Twist> = match out.jac.last() {
            Some(prev) => prev.iter().map(|c| link.to_child(b, c)).collect(),
            None => Vec::new(),
        };
        let mut dk: Vec<Twist> = match out.rate.last() {
            Some(prev) => prev.iter().map(|d| link.to_child(b, d)).collect(),
            None => Vec::new(),
        };
        jk.push(axis);
        dk.push(v.cross(b, &axis).sealed(b));
        out.twists.push(v);
        out.jac.push(jk);
        out.rate.push(dk);
    }
    out
}

/// The bodies k … n−1 in frame k.
struct Composite {
    /// I^C_k.
    inertia: BodyParams,
    /// İ^C_k: a rigid body's inertia of zero mass.
    rate: BodyParams,
    /// h^C_k = Σ I_b V_b, a force.
    momentum: Twist,
}

/// The composites of every joint, from the last body back.
fn composites(
    b: &mut Builder,
    params: &[BodyParams],
    twists: &[Twist],
    links: &[Link],
) -> Vec<Composite> {
    let n = params.len();
    let mut out: Vec<Composite> = Vec::with_capacity(n);
    for k in (0..n).rev() {
        let own = &params[k];
        let own_rate = inertia_rate(b, own, &twists[k]);
        let own_momentum = own.apply(b, &twists[k]);
        let c = match out.last() {
            None => Composite {
                inertia: *own,
                rate: own_rate,
                momentum: own_momentum.sealed(b),
            },
            Some(child) => {
                let link = &links[k + 1];
                let inertia = link.inertia_to_parent(b, &child.inertia).sealed(b);
                let rate = link.inertia_to_parent(b, &child.rate).sealed(b);
                let momentum = link.force_to_parent(b, &child.momentum);
                Composite {
                    inertia: own.add(b, &inertia),
                    rate: own_rate.add(b, &rate),
                    momentum: own_momentum.add(b, &momentum).sealed(b),
                }
            }
        };
        out.push(c);
    }
    out.reverse();
    out
}

/// İ = V ×* I − I V × of a body moving with twist V = (ω, v): zero mass, ḣ = m v + ω × h and
/// İ_o = 2 (h·v) 1 − v hᵀ − h vᵀ + [ω×] I_o − I_o [ω×] (the rate of Σ m (|r|² 1 − r rᵀ) at ṙ = v + ω × r).
fn inertia_rate(b: &mut Builder, p: &BodyParams, t: &Twist) -> BodyParams {
    let (w, v) = (&t.w, &t.v);
    let mv = v.map(|e| b.g.mul(p.m, e));
    let wh = b.cross(w, &p.h);
    let h = b.add3(&mv, &wh);
    let hv = b.g.dot(&p.h, v);
    // [ω×] I_o, whose sum with its transpose is [ω×] I_o − I_o [ω×].
    let cols: [Vec3; 3] = [0, 1, 2].map(|c| [p.i[0][c], p.i[1][c], p.i[2][c]]);
    let wi: [Vec3; 3] = cols.map(|col| b.cross(w, &col));
    let mut i = [[b.g.zero(); 3]; 3];
    for x in 0..3 {
        for y in x..3 {
            // wi[c][r] is entry (r, c) of [ω×] I_o.
            let mut e = b.g.add(wi[y][x], wi[x][y]);
            let a1 = b.g.mul(v[x], p.h[y]);
            let a2 = b.g.mul(p.h[x], v[y]);
            e = b.g.sub(e, a1);
            e = b.g.sub(e, a2);
            if x == y {
                e = b.g.add_scaled(e, 2.0, hv);
            }
            let e = b.g.seal(e);
            i[x][y] = e;
            i[y][x] = e;
        }
    }
    BodyParams {
        m: b.g.zero(),
        h: h.map(|e| b.g.seal(e)),
        i,
    }
}
