//! C and the regressor's τ in the body-frame Newton–Euler form with expanded body Jacobians, O(n³).

use super::kinematics::Kinematics;
use super::spatial::{BodyParams, Builder, Twist, Vec3};
use crate::sym::Expr;

/// C and the regressor's τ from the body-frame Newton–Euler terms. With body twists V_b = J_b q̇ and
/// body spatial inertias I_b, M = Σ_b J_bᵀ I_b J_b, and the Coriolis torque is
/// h(q̇) = Σ_b J_bᵀ (I_b J̇_b q̇ + V_b ×* I_b V_b). The Christoffel C of (2.35) is the unique C(q, x) y
/// that is bilinear and symmetric in (x, y) (Γ_ijk = Γ_jik) with C(q, q̇) q̇ = h(q̇): the polar form
/// Q(x, y) = Σ_b J_bᵀ [½ I_b (J̇_b(x) y + J̇_b(y) x) + ½ (V_b(x) ×* I_b V_b(y) + V_b(y) ×* I_b V_b(x))].
/// J̇_b(x) has columns J_{b,j} × Σ_{j<k≤b} J_{b,k} x_k, so column j of C = Q(q̇, e_j) is
/// Σ_b J_bᵀ ½ [I_b (J_{b,j} × (V_b − 2 P_{b,j})) + V_b ×* I_b J_{b,j} + J_{b,j} ×* I_b V_b],
/// P_{b,j} = Σ_{i<j} J_{b,i} q̇_i. This costs O(n³) where differentiating M costs O(n⁵).
///
/// Returns C (row-major n×n) and τ = M a + C(q, q̇) v + F v + g, linear in the parameters held by `params`
/// (and `rates`, their rates).
#[allow(clippy::too_many_arguments)]
pub(super) fn coriolis_and_torque(
    b: &mut Builder,
    params: &[BodyParams],
    rates: &[BodyParams],
    kin: &Kinematics,
    qd: &[Expr],
    v: &[Expr],
    a: &[Expr],
    grav: &Vec3,
) -> (Vec<Expr>, Vec<Expr>) {
    let n = params.len();
    let mut coriolis = vec![b.g.zero(); n * n];
    let mut tau: Vec<Expr> = vec![b.g.zero(); n];
    for body in 0..n {
        let cols: Vec<Twist> = (0..=body)
            .map(|j| Twist {
                w: kin.jw[body][j],
                v: kin.jo[body][j],
            })
            .collect();
        let p = &params[body];
        let vq = BodyTwist::new(b, &cols, qd);
        let vv = BodyTwist::new(b, &cols, v);
        let ivq = p.apply(b, &vq.total);
        let ivv = p.apply(b, &vv.total);
        add_coriolis_of_body(b, p, &cols, &vq, &ivq, n, &mut coriolis);
        let alpha = polar_acceleration(b, &cols, &vq, &vv, qd, v, a);
        let (rw, _) = &kin.world[body];
        let g_body = b.mat_t_vec(rw, grav);
        let zero3 = [b.g.zero(); 3];
        let minus_g = Twist {
            w: zero3,
            v: g_body.map(|e| b.g.neg(e)),
        };
        let acc = alpha.add(b, &minus_g);
        let f_inertial = p.apply(b, &acc);
        let c1 = vq.total.cross_force(b, &ivv);
        let c2 = vv.total.cross_force(b, &ivq);
        let cc = c1.add(b, &c2).scale_const(b, 0.5);
        let f_rate = rates[body].apply(b, &vv.total);
        let force = f_inertial.add(b, &cc).add(b, &f_rate);
        for (i, ci) in cols.iter().enumerate() {
            let proj = ci.dot(b, &force);
            tau[i] = b.g.add(tau[i], proj);
        }
    }
    (coriolis, tau)
}

/// A body's twist V_b(x) = J_b x and its prefix sums P_{b,j}(x) = Σ_{i<j} J_{b,i} x_i.
struct BodyTwist {
    total: Twist,
    prefix: Vec<Twist>,
}

impl BodyTwist {
    fn new(b: &mut Builder, cols: &[Twist], x: &[Expr]) -> BodyTwist {
        let mut acc = Twist::zero(b);
        let mut prefix = Vec::with_capacity(cols.len());
        for (j, c) in cols.iter().enumerate() {
            prefix.push(acc);
            let s = c.scale(b, x[j]);
            acc = acc.add(b, &s);
        }
        BodyTwist { total: acc, prefix }
    }
}

/// Adds one body's share of C, column j being
/// J_bᵀ ½ [I_b (J_{b,j} × (V_b − 2 P_{b,j})) + V_b ×* I_b J_{b,j} + J_{b,j} ×* I_b V_b], to `c` (n×n,
/// row-major).
fn add_coriolis_of_body(
    b: &mut Builder,
    p: &BodyParams,
    cols: &[Twist],
    vq: &BodyTwist,
    ivq: &Twist,
    n: usize,
    c: &mut [Expr],
) {
    for (j, cj) in cols.iter().enumerate() {
        let two_p = vq.prefix[j].scale_const(b, 2.0);
        let d = vq.total.sub(b, &two_p);
        let gamma = cj.cross(b, &d);
        let ig = p.apply(b, &gamma);
        let ij = p.apply(b, cj);
        let t1 = vq.total.cross_force(b, &ij);
        let t2 = cj.cross_force(b, ivq);
        let sum = ig.add(b, &t1).add(b, &t2);
        for (i, ci) in cols.iter().enumerate() {
            let proj = ci.dot(b, &sum);
            c[i * n + j] = b.g.add_scaled(c[i * n + j], 0.5, proj);
        }
    }
}

/// J_b a + ½ (J̇_b(q̇) v + J̇_b(v) q̇): the body's acceleration in the polar (symmetric bilinear) form, whose
/// body force F_b = I_b (α − (0, R_bᵀ g0)) + ½ (V(q̇) ×* I_b V(v) + V(v) ×* I_b V(q̇)) + İ_b V(v), mapped to the
/// joints by J_bᵀ, is τ = M a + C(q, q̇) v + F v + g.
fn polar_acceleration(
    b: &mut Builder,
    cols: &[Twist],
    vq: &BodyTwist,
    vv: &BodyTwist,
    qd: &[Expr],
    v: &[Expr],
    a: &[Expr],
) -> Twist {
    let mut alpha = Twist::zero(b);
    for (j, cj) in cols.iter().enumerate() {
        let s = cj.scale(b, a[j]);
        alpha = alpha.add(b, &s);
        // J_j × ((V(q̇) − P_j(q̇)) v_j + (V(v) − P_j(v)) q̇_j), halved.
        let dq = vq.total.sub(b, &vq.prefix[j]).scale(b, v[j]);
        let dv = vv.total.sub(b, &vv.prefix[j]).scale(b, qd[j]);
        let both = dq.add(b, &dv);
        let cr = cj.cross(b, &both).scale_const(b, 0.5);
        alpha = alpha.add(b, &cr);
    }
    alpha
}
