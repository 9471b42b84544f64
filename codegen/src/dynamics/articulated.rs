//! Forward dynamics by the articulated-body algorithm (Featherstone), unrolled for one arm: the other exact
//! form of q̈ beside the LDLᵀ of [`super::forward`], kept when it has fewer operations.
//!
//! In body frames, with V_i the body twists, S_i the joint axes and c_i = V_i × S_i q̇_i:
//!
//! - from the tip: U_i = I^A_i S_i, D_i = S_iᵀ U_i, u_i = τ_i + Q_i − S_iᵀ p^A_i;
//!   I^a_i = I^A_i − U_i U_iᵀ / D_i, p^a_i = p^A_i + I^a_i c_i + U_i u_i / D_i, added to the parent's
//!   I^A, p^A (which start as the body's spatial inertia I_i and bias force V_i ×* I_i V_i + İ_i V_i, the
//!   last the F q̇ of time-varying masses);
//! - from the root, a_{−1} = (0, −g): a'_i = X_i a_{i−1} + c_i, q̈_i = (u_i − U_iᵀ a'_i) / D_i,
//!   a_i = a'_i + S_i q̈_i.
//!
//! The articulated inertias are symmetric 6 × 6, held as three 3 × 3 blocks [[A, B], [Bᵀ, C]] (f = I (ω, v):
//! n = A ω + B v, f = Bᵀ ω + C v) and carried to the parent frame by the joint's rotation, then the
//! constant origin's, then its offset p: A' = A + \[p\] Bᵀ − B \[p\] − \[p\] C \[p\], B' = B + \[p\] C, C' = C.
//! Every intermediate is sealed, so that a step costs a fixed number of operations.

use super::recursive::Link;
use super::spatial::{BodyParams, Builder, Mat3, Twist, Vec3};
use crate::sym::Expr;

/// A symmetric spatial inertia [[A, B], [Bᵀ, C]] (A, C symmetric).
#[derive(Clone, Copy)]
struct Inertia6 {
    a: Mat3,
    b: Mat3,
    c: Mat3,
}

impl Inertia6 {
    /// The rigid body's: A = I_o, B = \[h\], C = m 1.
    fn of(g: &mut Builder, p: &BodyParams) -> Inertia6 {
        let zero = g.g.zero();
        let mut c = [[zero; 3]; 3];
        for (k, row) in c.iter_mut().enumerate() {
            row[k] = p.m;
        }
        Inertia6 {
            a: p.i,
            b: skew(g, &p.h),
            c,
        }
    }

    /// I x for a motion vector x: a force.
    fn apply(&self, g: &mut Builder, x: &Twist) -> Twist {
        let aw = g.mat_vec(&self.a, &x.w);
        let bv = g.mat_vec(&self.b, &x.v);
        let btw = g.mat_t_vec(&self.b, &x.w);
        let cv = g.mat_vec(&self.c, &x.v);
        Twist {
            w: g.add3(&aw, &bv),
            v: g.add3(&btw, &cv),
        }
    }

    fn add(&self, g: &mut Builder, o: &Inertia6) -> Inertia6 {
        let sum = |g: &mut Builder, x: &Mat3, y: &Mat3| {
            [0, 1, 2].map(|r| [0, 1, 2].map(|c| g.g.add(x[r][c], y[r][c])))
        };
        Inertia6 {
            a: sum(g, &self.a, &o.a),
            b: sum(g, &self.b, &o.b),
            c: sum(g, &self.c, &o.c),
        }
    }

    /// I − U Uᵀ / D, with `inv` = 1 / D.
    fn downdate(&self, g: &mut Builder, u: &Twist, inv: Expr) -> Inertia6 {
        let outer = |g: &mut Builder, m: &Mat3, x: &Vec3, y: &Vec3, symmetric: bool| -> Mat3 {
            let mut out = *m;
            for r in 0..3 {
                for c in 0..3 {
                    if symmetric && c < r {
                        out[r][c] = out[c][r];
                        continue;
                    }
                    let xy = g.g.mul(x[r], y[c]);
                    let t = g.g.mul(xy, inv);
                    out[r][c] = g.g.sub(m[r][c], t);
                }
            }
            out
        };
        Inertia6 {
            a: outer(g, &self.a, &u.w, &u.w, true),
            b: outer(g, &self.b, &u.w, &u.v, false),
            c: outer(g, &self.c, &u.v, &u.v, true),
        }
    }

    fn sealed(&self, g: &mut Builder) -> Inertia6 {
        let seal = |g: &mut Builder, m: &Mat3| m.map(|r| r.map(|e| g.g.seal(e)));
        Inertia6 {
            a: seal(g, &self.a),
            b: seal(g, &self.b),
            c: seal(g, &self.c),
        }
    }

    /// R I Rᵀ block by block: the same inertia in axes rotated by R.
    fn rotated(&self, g: &mut Builder, r: &Mat3) -> Inertia6 {
        let congruence = |g: &mut Builder, m: &Mat3, symmetric: bool| -> Mat3 {
            let rm = g.mat_mul(r, m);
            let mut out = [[g.g.zero(); 3]; 3];
            for x in 0..3 {
                for y in 0..3 {
                    if symmetric && y < x {
                        out[x][y] = out[y][x];
                        continue;
                    }
                    out[x][y] = g.g.dot(&rm[x], &r[y]);
                }
            }
            out
        };
        Inertia6 {
            a: congruence(g, &self.a, true),
            b: congruence(g, &self.b, false),
            c: congruence(g, &self.c, true),
        }
    }

    /// The inertia about a parent origin from which this frame's origin is at `p` (same axes).
    fn shifted(&self, g: &mut Builder, p: &Vec3) -> Inertia6 {
        let px = skew(g, p);
        let pb_t = mat_mul_t(g, &px, &self.b); // [p] Bᵀ
        let bp = g.mat_mul(&self.b, &px);
        let pc = g.mat_mul(&px, &self.c);
        let pcp = g.mat_mul(&pc, &px);
        let mut a = self.a;
        for x in 0..3 {
            for y in x..3 {
                let e = g.g.add(self.a[x][y], pb_t[x][y]);
                let e = g.g.sub(e, bp[x][y]);
                a[x][y] = g.g.sub(e, pcp[x][y]);
                a[y][x] = a[x][y];
            }
        }
        let b = [0, 1, 2].map(|x| [0, 1, 2].map(|y| g.g.add(self.b[x][y], pc[x][y])));
        Inertia6 { a, b, c: self.c }
    }
}

/// \[x\]×.
fn skew(g: &mut Builder, x: &Vec3) -> Mat3 {
    let zero = g.g.zero();
    let neg = x.map(|e| g.g.neg(e));
    [
        [zero, neg[2], x[1]],
        [x[2], zero, neg[0]],
        [neg[1], x[0], zero],
    ]
}

/// `a bᵀ`.
fn mat_mul_t(g: &mut Builder, a: &Mat3, b: &Mat3) -> Mat3 {
    [0, 1, 2].map(|r| [0, 1, 2].map(|c| g.g.dot(&a[r], &b[c])))
}

/// q̈ of the chain of `links` with bodies `params` (and their rates `rates`, for F q̇), joint torques plus
/// jets `drive` = τ + Q, velocities `qd` and gravity `gravity` in the root frame; and the pivots D_i, all
/// positive exactly when M is positive definite (they are those of M's factorisation from the tip).
pub(super) fn forward_dynamics(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    rates: &[BodyParams],
    qd: &[Expr],
    drive: &[Expr],
    gravity: [f64; 3],
) -> (Vec<Expr>, Vec<Expr>) {
    let bodies = velocities(b, links, params, rates, qd);
    let articulated = articulated(b, links, bodies, drive);
    let qdd = accelerations(b, links, &articulated, gravity);
    (qdd, articulated.pivots)
}

/// What the pass from the root finds of each body: its velocity-product acceleration, its rigid-body
/// inertia and its bias force (which the pass from the tip turns into the articulated ones).
struct Bodies {
    bias_accel: Vec<Twist>,
    inertia: Vec<Inertia6>,
    force: Vec<Twist>,
}

/// From the root: the velocities, and each body's velocity-product acceleration, inertia and bias force.
fn velocities(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    rates: &[BodyParams],
    qd: &[Expr],
) -> Bodies {
    let n = links.len();
    let mut out = Bodies {
        bias_accel: Vec::with_capacity(n),
        inertia: Vec::with_capacity(n),
        force: Vec::with_capacity(n),
    };
    let mut v = Twist::zero(b);
    for (k, link) in links.iter().enumerate() {
        let sq = link.axis.scale(b, qd[k]);
        let moved = link.to_child(b, &v);
        v = moved.add(b, &sq).sealed(b);
        out.bias_accel.push(v.cross(b, &sq).sealed(b));
        let body = Inertia6::of(b, &params[k]);
        let iv = body.apply(b, &v);
        let vxiv = v.cross_force(b, &iv);
        let rate = rates[k].apply(b, &v);
        out.force.push(vxiv.add(b, &rate).sealed(b));
        out.inertia.push(body);
    }
    out
}

/// What the pass from the tip leaves for the accelerations, root first: each joint's U = I^A S, 1/D with
/// D = Sᵀ U (the pivot), u = τ − Sᵀ p^A, and the bodies' velocity-product accelerations.
struct Articulated {
    u_vec: Vec<Twist>,
    inv_d: Vec<Expr>,
    u_scalar: Vec<Expr>,
    pivots: Vec<Expr>,
    bias_accel: Vec<Twist>,
}

/// From the tip: the articulated inertias and bias forces, each moved into its parent.
fn articulated(b: &mut Builder, links: &[Link], bodies: Bodies, drive: &[Expr]) -> Articulated {
    let n = links.len();
    let Bodies {
        bias_accel,
        mut inertia,
        mut force,
    } = bodies;
    let mut out = Articulated {
        u_vec: Vec::with_capacity(n),
        inv_d: Vec::with_capacity(n),
        u_scalar: Vec::with_capacity(n),
        pivots: Vec::with_capacity(n),
        bias_accel: Vec::new(),
    };
    for k in (0..n).rev() {
        let s = links[k].axis;
        let u = inertia[k].apply(b, &s).sealed(b);
        let d = s.dot(b, &u);
        let d = b.g.seal(d);
        let inv = b.g.recip(d);
        out.pivots.push(d);
        let sp = s.dot(b, &force[k]);
        let uk = b.g.sub(drive[k], sp);
        let uk = b.g.seal(uk);
        if k > 0 {
            let ia = inertia[k].downdate(b, &u, inv).sealed(b);
            let iac = ia.apply(b, &bias_accel[k]);
            let scale = b.g.mul(uk, inv);
            let uu = u.scale(b, scale);
            let pa = force[k].add(b, &iac).add(b, &uu).sealed(b);
            let (moved_i, moved_f) = links[k].to_parent(b, &ia, &pa);
            inertia[k - 1] = inertia[k - 1].add(b, &moved_i).sealed(b);
            force[k - 1] = force[k - 1].add(b, &moved_f).sealed(b);
        }
        out.u_vec.push(u);
        out.inv_d.push(inv);
        out.u_scalar.push(uk);
    }
    out.u_vec.reverse();
    out.inv_d.reverse();
    out.u_scalar.reverse();
    out.pivots.reverse();
    out.bias_accel = bias_accel;
    out
}

/// From the root: the accelerations, q̈_k = (u_k − U_kᵀ a_k) / D_k with a_k the body's acceleration before
/// its joint's (gravity entering as the base's acceleration upwards).
fn accelerations(
    b: &mut Builder,
    links: &[Link],
    art: &Articulated,
    gravity: [f64; 3],
) -> Vec<Expr> {
    let g = b.cvec(gravity);
    let mut accel = Twist {
        w: [b.g.zero(); 3],
        v: g.map(|e| b.g.neg(e)),
    };
    let mut qdd = Vec::with_capacity(links.len());
    for (k, link) in links.iter().enumerate() {
        let moved = link.to_child(b, &accel);
        let a = moved.add(b, &art.bias_accel[k]).sealed(b);
        let ua = art.u_vec[k].dot(b, &a);
        let num = b.g.sub(art.u_scalar[k], ua);
        let x = b.g.mul(num, art.inv_d[k]);
        let x = b.g.seal(x);
        let sx = link.axis.scale(b, x);
        accel = a.add(b, &sx).sealed(b);
        qdd.push(x);
    }
    qdd
}

impl Link {
    /// An articulated inertia and a force of this link's frame, expressed in the parent's frame.
    fn to_parent(&self, b: &mut Builder, i: &Inertia6, f: &Twist) -> (Inertia6, Twist) {
        let (rot, origin, offset) = self.parts();
        let mut i = *i;
        let mut f = *f;
        if let Some(r) = rot {
            i = i.rotated(b, &r).sealed(b);
            let rn = b.mat_vec(&r, &f.w);
            let rf = b.mat_vec(&r, &f.v);
            f = Twist { w: rn, v: rf }.sealed(b);
        }
        i = i.rotated(b, &origin).sealed(b);
        let zero = [b.g.zero(); 3];
        f = f.force_to_parent(b, &origin, &zero);
        let i = i.shifted(b, &offset).sealed(b);
        let ident = b.identity();
        let f = f.force_to_parent(b, &ident, &offset).sealed(b);
        (i, f)
    }
}
