//! The regressor's τ by an unrolled recursion over the chain: the structure of the recursive Newton–Euler
//! algorithm, in the Slotine–Li polar form, specialised to one URDF at build time.
//!
//! Velocities, accelerations and Jacobian columns are carried from each body to its child by the local
//! transform alone (a constant rotation, the joint's rotation, a constant offset), and each is *sealed*
//! ([`crate::sym::Graph::seal`]) so that the next step treats it as one term: a step then costs a fixed
//! number of operations, where the expanded body Jacobians of the explicit form cost O(n) per body. With
//! body twists V_b(x) = J_b x and body spatial inertias I_b (chapter 2's M = Σ_b J_bᵀ I_b J_b),
//!
//! - V_k(x) = X_k V_{k−1}(x) + S_k x_k, for x = q̇ and x = v;
//! - α_k = X_k α_{k−1} + S_k a_k + ½ (V_k(q̇) × S_k v_k + V_k(v) × S_k q̇_k), α_{−1} = (0, −g): the polar
//!   (symmetric bilinear) form of Featherstone's A_k = X_k A_{k−1} + S_k q̈_k + V_k × S_k q̇_k, which is
//!   J_b a + ½ (J̇_b(q̇) v + J̇_b(v) q̇) minus gravity;
//! - f_b = I_b α_b + ½ (V_b(q̇) ×* I_b V_b(v) + V_b(v) ×* I_b V_b(q̇)) + İ_b V_b(v);
//! - τ_i = Σ_{b ≥ i} J_{b,i} · f_b with J_{i,i} = S_i and J_{b,i} = X_b J_{b−1,i},
//!
//! which is τ = M a + C(q, q̇) v + F v + g with the Christoffel C of (2.35) and F of (2.43) (3.7): the same
//! body forces as the explicit Newton–Euler form of [`super::newton_euler`], tested equal to it and to the
//! literal Christoffel form.

use super::spatial::{BodyParams, Builder, Mat3, Twist, Vec3};
use crate::chain::{Chain, Motion};
use crate::sym::Expr;

/// Joint k as a map of motion vectors from frame k−1 (the parent's, or the root's) into frame k.
pub(super) struct Link {
    /// Constant rotation of the joint frame in the parent frame.
    origin: Mat3,
    /// The joint's rotation about its axis (revolute joints).
    rotation: Option<Mat3>,
    /// Origin of frame k in the parent frame (prismatic joints: including the travel along the axis).
    offset: Vec3,
    /// The joint's motion subspace S_k, in frame k.
    pub(super) axis: Twist,
    /// Whether inertias and forces go to the parent's frame through the joint's rotation and then the
    /// constant one, sealed between, or through their product ([`two_rotations_are_shorter`]).
    two_rotations: TwoRotations,
    /// The coordinate axis the joint's axis lies along (either way), if it does.
    coordinate_axis: Option<usize>,
}

/// The links of a chain, with `q` the joint coordinates.
pub(super) fn links(b: &mut Builder, chain: &Chain, q: &[Expr]) -> Vec<Link> {
    chain
        .joints
        .iter()
        .zip(q)
        .map(|(joint, &qk)| {
            let origin = b.cmat(joint.origin.r);
            let po = b.cvec(joint.origin.p);
            let axis = b.cvec(joint.axis);
            let zero = [b.g.zero(); 3];
            match joint.motion {
                Motion::Revolute => Link {
                    origin,
                    rotation: Some(b.rotation(joint.axis, qk)),
                    offset: po,
                    axis: Twist { w: axis, v: zero },
                    two_rotations: two_rotations_are_shorter(joint),
                    coordinate_axis: coordinate_axis(joint.axis),
                },
                Motion::Prismatic => {
                    let in_parent = crate::chain::mat_vec(&joint.origin.r, &joint.axis);
                    let shift = in_parent.map(|x| b.g.scale(x, qk));
                    Link {
                        origin,
                        rotation: None,
                        offset: b.add3(&po, &shift),
                        axis: Twist { w: zero, v: axis },
                        // No rotation of its own: the origin's alone, the force sealed after it.
                        two_rotations: TwoRotations {
                            inertia: false,
                            force: true,
                        },
                        coordinate_axis: None,
                    }
                }
            }
        })
        .collect()
}

/// Whether a revolute joint's inertias and forces cost fewer operations carried to the parent's frame in two
/// rotations, the joint's and then its origin's, than in their product. Counted on a graph of their own,
/// with bodies' parameters and forces as variables: the operations of a second inertia (force) beside a
/// first, what each one more costs once the rotations' own entries are made (a column of M is carried
/// across every link before it: one rotation's product, made once, serves them all; the 24-joint chain's
/// M took 4 % more operations in two rotations weighed by a single force).
///
/// Where the origin turns by other than quarter turns (the Gen3's and the xArm 7's `1.5708`) every entry
/// of the product is a sum where each factor has a single block of sines and cosines, and R I Rᵀ pays for
/// it quadratically; where the origin permutes axes the product is as sparse as its factors; about a
/// general axis the joint's own rotation is dense.
fn two_rotations_are_shorter(joint: &crate::chain::ChainJoint) -> TwoRotations {
    let mut b = Builder {
        g: crate::sym::Graph::new(),
    };
    let q = b.g.var("q").1;
    let bodies = [generic_body(&mut b, "a"), generic_body(&mut b, "b")];
    let forces = [generic_force(&mut b, "a"), generic_force(&mut b, "b")];
    let mut second = |two: bool, of_inertia: bool| {
        let link = Link::revolute_alone(&mut b, joint, q, two);
        let mut outputs = |k: usize| -> Vec<Expr> {
            if of_inertia {
                let moved = link.inertia_to_parent(&mut b, &bodies[k]);
                let i = moved.i.into_iter().flatten();
                [moved.m].into_iter().chain(moved.h).chain(i).collect()
            } else {
                let moved = link.force_to_parent(&mut b, &forces[k]);
                moved.w.into_iter().chain(moved.v).collect()
            }
        };
        let first = outputs(0);
        let both = [first.clone(), outputs(1)].concat();
        let ops = |e: &[Expr]| {
            let count = b.g.op_count(e);
            count.adds + count.muls
        };
        ops(&both) - ops(&first)
    };
    TwoRotations {
        inertia: second(true, true) < second(false, true),
        force: second(true, false) <= second(false, false),
    }
}

/// A body's ten inertial parameters as variables named after `tag`.
fn generic_body(b: &mut Builder, tag: &str) -> BodyParams {
    let mut var = |name: &str| b.g.var(format!("{name}_{tag}")).1;
    let d = ["xx", "yy", "zz", "xy", "xz", "yz"].map(&mut var);
    BodyParams {
        m: var("m"),
        h: ["hx", "hy", "hz"].map(&mut var),
        i: [[d[0], d[3], d[4]], [d[3], d[1], d[5]], [d[4], d[5], d[2]]],
    }
}

/// A force as variables named after `tag`.
fn generic_force(b: &mut Builder, tag: &str) -> Twist {
    let mut var = |name: &str| b.g.var(format!("{name}_{tag}")).1;
    Twist {
        w: ["nx", "ny", "nz"].map(&mut var),
        v: ["fx", "fy", "fz"].map(&mut var),
    }
}

/// The coordinate axis `axis` lies along, either way.
fn coordinate_axis(axis: [f64; 3]) -> Option<usize> {
    (0..3).find(|&k| (0..3).all(|x| (x == k) == (axis[x] != 0.0)))
}

/// Which of a link's transforms to the parent's frame go in two rotations.
#[derive(Clone, Copy)]
struct TwoRotations {
    inertia: bool,
    force: bool,
}

impl Link {
    /// A revolute joint's link at angle `q` with its transforms in two rotations or one, as the choice
    /// weighs it ([`two_rotations_are_shorter`]).
    fn revolute_alone(
        b: &mut Builder,
        joint: &crate::chain::ChainJoint,
        q: Expr,
        two: bool,
    ) -> Link {
        Link {
            origin: b.cmat(joint.origin.r),
            rotation: Some(b.rotation(joint.axis, q)),
            offset: b.cvec(joint.origin.p),
            axis: Twist::zero(b),
            two_rotations: TwoRotations {
                inertia: two,
                force: two,
            },
            coordinate_axis: coordinate_axis(joint.axis),
        }
    }

    /// The joint's rotation (revolute joints), the constant rotation of its origin, and the offset of frame
    /// k in frame k−1: x_{k−1} = R_origin R_joint x_k + offset.
    pub(super) fn parts(&self) -> (Option<Mat3>, Mat3, Vec3) {
        (self.rotation, self.origin, self.offset)
    }

    /// The origin of frame k in frame k−1.
    pub(super) fn offset(&self) -> &Vec3 {
        &self.offset
    }

    /// X_kᵀ f: a force of frame k in frame k−1, n' = R n + offset × R f, f' = R f with R = R_origin R_joint,
    /// in two rotations (the joint's first, each step sealed) or one ([`two_rotations_are_shorter`]).
    pub(super) fn force_to_parent(&self, b: &mut Builder, f: &Twist) -> Twist {
        if !self.two_rotations.force {
            let r = self.rotation_in_parent(b);
            return f.force_to_parent(b, &r, &self.offset);
        }
        let mut f = *f;
        if let Some(r) = &self.rotation {
            let n = b.mat_vec(r, &f.w);
            let v = b.mat_vec(r, &f.v);
            f = Twist { w: n, v }.sealed(b);
        }
        let n = b.mat_vec(&self.origin, &f.w);
        let v = b.mat_vec(&self.origin, &f.v);
        let f = Twist { w: n, v }.sealed(b);
        let moment = b.cross(&self.offset, &f.v);
        Twist {
            w: b.add3(&f.w, &moment),
            v: f.v,
        }
    }

    /// The inertial parameters of a mass distribution given in frame k, in frame k−1, in two rotations or
    /// one ([`two_rotations_are_shorter`]).
    pub(super) fn inertia_to_parent(&self, b: &mut Builder, p: &BodyParams) -> BodyParams {
        match (&self.rotation, self.two_rotations.inertia) {
            (Some(r), true) => {
                let p = match self.coordinate_axis {
                    Some(k) => {
                        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                        p.turned(b, k, r[i][i], r[j][i])
                    }
                    None => {
                        let zero = [b.g.zero(); 3];
                        p.transformed(b, r, &zero)
                    }
                };
                p.sealed(b).transformed(b, &self.origin, &self.offset)
            }
            _ => {
                let r = self.rotation_in_parent(b);
                p.transformed(b, &r, &self.offset)
            }
        }
    }

    /// R = R_origin R_joint, frame k's rotation in frame k−1.
    pub(super) fn rotation_in_parent(&self, b: &mut Builder) -> Mat3 {
        match &self.rotation {
            Some(r) => b.mat_mul(&self.origin, r),
            None => self.origin,
        }
    }

    /// X_k x: a motion vector of frame k−1 in frame k, ω' = Rᵀ ω, v' = Rᵀ (v + ω × p), R = R_origin R_joint.
    pub(super) fn to_child(&self, b: &mut Builder, x: &Twist) -> Twist {
        let wp = b.cross(&x.w, &self.offset);
        let v = b.add3(&x.v, &wp);
        // The constant rotation first (free when it permutes axes, as most URDFs' do), sealed, then the
        // joint's, so that the latter multiplies single terms.
        let w0 = b.mat_t_vec(&self.origin, &x.w);
        let v0 = b.mat_t_vec(&self.origin, &v);
        let moved = Twist { w: w0, v: v0 }.sealed(b);
        match &self.rotation {
            Some(r) => {
                let w = b.mat_t_vec(r, &moved.w);
                let v = b.mat_t_vec(r, &moved.v);
                Twist { w, v }.sealed(b)
            }
            None => moved,
        }
    }
}

/// τ = M a + C(q, q̇) v + F v + g, linear in the parameters held by `params` (and `rates`, their rates).
#[allow(clippy::too_many_arguments)]
pub(super) fn regressor_torque(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    rates: &[BodyParams],
    qd: &[Expr],
    v: &[Expr],
    a: &[Expr],
    gravity: [f64; 3],
) -> Vec<Expr> {
    let n = links.len();
    let mut tau = vec![b.g.zero(); n];
    let mut carried = Carried::root(b, gravity);
    // jac[i] = J_{k,i} for the current body k.
    let mut jac: Vec<Twist> = Vec::with_capacity(n);
    for (k, link) in links.iter().enumerate() {
        for col in jac.iter_mut() {
            *col = link.to_child(b, col);
        }
        jac.push(link.axis);
        let force = carried.step(b, link, (&params[k], &rates[k]), (qd[k], v[k], a[k]));
        for (i, col) in jac.iter().enumerate() {
            let proj = col.dot(b, &force);
            tau[i] = b.g.add(tau[i], proj);
        }
    }
    tau
}

/// τ = M a + C(q, q̇) v + F v + g by the recursive Newton–Euler algorithm in the polar form, O(n): the
/// forward pass of [`regressor_torque`], then each body's force with its children's carried back to it,
/// F_k = f_k + X_{k+1}ᵀ F_{k+1} and τ_k = S_k · F_k, where the regressor projects every body's force on
/// every joint's column (O(n²), but linear in the parameters column by column). With the parameters'
/// values folded in, the inverse dynamics.
#[allow(clippy::too_many_arguments)]
pub(super) fn inverse_dynamics(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    rates: &[BodyParams],
    qd: &[Expr],
    v: &[Expr],
    a: &[Expr],
    gravity: [f64; 3],
) -> Vec<Expr> {
    let mut carried = Carried::root(b, gravity);
    let forces: Vec<Twist> = links
        .iter()
        .enumerate()
        .map(|(k, link)| carried.step(b, link, (&params[k], &rates[k]), (qd[k], v[k], a[k])))
        .collect();
    let mut tau = vec![b.g.zero(); links.len()];
    let mut from_children: Option<Twist> = None;
    for k in (0..links.len()).rev() {
        let total = match from_children {
            None => forces[k],
            Some(child) => {
                let carried_back = links[k + 1].force_to_parent(b, &child);
                forces[k].add(b, &carried_back).sealed(b)
            }
        };
        tau[k] = links[k].axis.dot(b, &total);
        from_children = Some(total);
    }
    tau
}

/// What the forward pass carries from body to body: the body twists V(q̇) and V(v) and the polar
/// acceleration α, starting from the root's (0, −g).
struct Carried {
    vq: Twist,
    vv: Twist,
    alpha: Twist,
}

impl Carried {
    fn root(b: &mut Builder, gravity: [f64; 3]) -> Carried {
        let zero = Twist::zero(b);
        let g = b.cvec(gravity);
        let alpha = Twist {
            w: zero.w,
            v: g.map(|e| b.g.neg(e)),
        };
        Carried {
            vq: zero,
            vv: zero,
            alpha,
        }
    }

    /// Carries the twists and α to body k across `link` and returns the body's force
    /// f_k = I α + ½ (V(q̇) ×* I V(v) + V(v) ×* I V(q̇)) + İ V(v), for its parameters and their rates.
    fn step(
        &mut self,
        b: &mut Builder,
        link: &Link,
        (p, rate): (&BodyParams, &BodyParams),
        (qd, v, a): (Expr, Expr, Expr),
    ) -> Twist {
        let s = link.axis;
        let sq = s.scale(b, qd);
        let sv = s.scale(b, v);
        let sa = s.scale(b, a);
        let moved = link.to_child(b, &self.vq);
        self.vq = moved.add(b, &sq).sealed(b);
        let moved = link.to_child(b, &self.vv);
        self.vv = moved.add(b, &sv).sealed(b);
        let moved = link.to_child(b, &self.alpha);
        let c1 = self.vq.cross(b, &sv);
        let c2 = self.vv.cross(b, &sq);
        let polar = c1.add(b, &c2).scale_const(b, 0.5);
        self.alpha = moved.add(b, &sa).add(b, &polar).sealed(b);

        let ivq = p.apply(b, &self.vq);
        let ivv = p.apply(b, &self.vv);
        let inertial = p.apply(b, &self.alpha);
        let c1 = self.vq.cross_force(b, &ivv);
        let c2 = self.vv.cross_force(b, &ivq);
        let cc = c1.add(b, &c2).scale_const(b, 0.5);
        let rate = rate.apply(b, &self.vv);
        inertial.add(b, &cc).add(b, &rate)
    }
}

/// g(q) by the static recursion, O(n): the recursion's base acceleration (0, −g) carried to each body
/// (a_k = R_kᵀ a_{k−1}: no angular part, so no offset enters), then the mass m^C_k and first moment h^C_k
/// of the bodies k … n−1 about origin k carried back (h^C_k = h_k + R_{k+1} h^C_{k+1} + m^C_{k+1} p_{k+1}),
/// and τ_k = S_k · (h^C_k × a_k, m^C_k a_k), the force of those bodies at rest: the recursion's τ at
/// q̇ = v = a = 0, where the bodies' forces are summed before they are projected rather than projected on
/// every joint. It is ∂V/∂q of (2.24) (tested equal), in 3 vectors a step where ∂V/∂q differentiates the
/// world poses, whose rotations are dense where the joints' axes are not at right angles (the Gen3's).
pub(super) fn gravity(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    gravity: [f64; 3],
) -> Vec<Expr> {
    let g = b.cvec(gravity);
    let mut a = g.map(|e| b.g.neg(e));
    let accelerations: Vec<Vec3> = links
        .iter()
        .map(|link| {
            let a0 = b.mat_t_vec(&link.origin, &a);
            let a0 = a0.map(|e| b.g.seal(e));
            a = match &link.rotation {
                Some(r) => b.mat_t_vec(r, &a0).map(|e| b.g.seal(e)),
                None => a0,
            };
            a
        })
        .collect();
    let mut tau = vec![b.g.zero(); links.len()];
    let mut carried: Option<(Expr, Vec3)> = None;
    for k in (0..links.len()).rev() {
        let own = &params[k];
        let (m, h) = match carried {
            None => (own.m, own.h),
            Some((mc, hc)) => {
                let child = &links[k + 1];
                let rh = match &child.rotation {
                    Some(r) => b.mat_vec(r, &hc).map(|e| b.g.seal(e)),
                    None => hc,
                };
                let rh = b.mat_vec(&child.origin, &rh);
                let mp = child.offset.map(|x| b.g.mul(mc, x));
                let moved = b.add3(&rh, &mp);
                (b.g.add(own.m, mc), b.add3(&own.h, &moved))
            }
        };
        let h = h.map(|e| b.g.seal(e));
        let ak = &accelerations[k];
        let force = Twist {
            w: b.cross(&h, ak),
            v: ak.map(|e| b.g.mul(m, e)),
        };
        tau[k] = links[k].axis.dot(b, &force);
        carried = Some((m, h));
    }
    tau
}

/// The Christoffel C(q, q̇) of (2.35) in the polar Newton–Euler form of [`super::newton_euler`] (column j is
/// Σ_b J_bᵀ ½ [I_b (J_{b,j} × (V_b − 2 P_{b,j})) + V_b ×* I_b J_{b,j} + J_{b,j} ×* I_b V_b] with
/// P_{b,j} = Σ_{i<j} J_{b,i} q̇_i), with J_{b,j}, V_b and P_{b,j} carried down the chain by the recursion
/// instead of expanded: P_{b,j} is body j−1's velocity moved into frame b. Row-major n×n.
pub(super) fn coriolis(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    qd: &[Expr],
) -> Vec<Expr> {
    let n = links.len();
    let mut c = vec![b.g.zero(); n * n];
    let zero = Twist::zero(b);
    let mut vq = zero;
    let mut jac: Vec<Twist> = Vec::with_capacity(n);
    // prefix[j] = P_{k,j} for the current body k.
    let mut prefix: Vec<Twist> = Vec::with_capacity(n);
    for (k, link) in links.iter().enumerate() {
        for col in jac.iter_mut() {
            *col = link.to_child(b, col);
        }
        for p in prefix.iter_mut() {
            *p = link.to_child(b, p);
        }
        jac.push(link.axis);
        let moved = link.to_child(b, &vq);
        prefix.push(moved);
        let sq = link.axis.scale(b, qd[k]);
        vq = moved.add(b, &sq).sealed(b);
        let p = &params[k];
        let ivq = p.apply(b, &vq);
        for j in 0..=k {
            let cj = jac[j];
            let two_p = prefix[j].scale_const(b, 2.0);
            let d = vq.sub(b, &two_p).sealed(b);
            let gamma = cj.cross(b, &d);
            let ig = p.apply(b, &gamma);
            let ij = p.apply(b, &cj);
            let t1 = vq.cross_force(b, &ij);
            let t2 = cj.cross_force(b, &ivq);
            let sum = ig.add(b, &t1).add(b, &t2);
            for i in 0..=k {
                let proj = jac[i].dot(b, &sum);
                c[i * n + j] = b.g.add_scaled(c[i * n + j], 0.5, proj);
            }
        }
    }
    c
}

/// T = ½ Σ_b V_bᵀ I_b V_b (2.23), with the body twists V_b = X_b V_{b−1} + S_b q̇_b carried down the chain:
/// O(n), where ½ q̇ᵀ M q̇ needs M.
pub(super) fn kinetic_energy(
    b: &mut Builder,
    links: &[Link],
    params: &[BodyParams],
    qd: &[Expr],
) -> Expr {
    let mut v = Twist::zero(b);
    let mut t = b.g.zero();
    for (k, link) in links.iter().enumerate() {
        let moved = link.to_child(b, &v);
        let s = link.axis.scale(b, qd[k]);
        v = moved.add(b, &s).sealed(b);
        let iv = params[k].apply(b, &v);
        let e = v.dot(b, &iv);
        t = b.g.add_scaled(t, 0.5, e);
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::{rpy_matrix, ChainJoint, JointLimit, Pose};

    fn joint(rpy: [f64; 3], xyz: [f64; 3], axis: [f64; 3]) -> ChainJoint {
        ChainJoint {
            name: "j".into(),
            motion: Motion::Revolute,
            origin: Pose {
                r: rpy_matrix(rpy),
                p: xyz,
            },
            axis,
            limit: JointLimit {
                lower: -1.0,
                upper: 1.0,
                velocity: 1.0,
                effort: 1.0,
            },
        }
    }

    /// A link of `joint` on a graph of its own, its transforms in two rotations or one, with a body's
    /// parameters and a force as variables; the values of every output at seeded values of the variables.
    fn carried(joint: &ChainJoint, two: bool) -> Vec<Vec<f64>> {
        let mut b = Builder {
            g: crate::sym::Graph::new(),
        };
        let q = b.g.var("q").1;
        let v: Vec<Expr> = (0..16).map(|k| b.g.var(format!("x{k}")).1).collect();
        let body = BodyParams {
            m: v[0],
            h: [v[1], v[2], v[3]],
            i: [[v[4], v[7], v[8]], [v[7], v[5], v[9]], [v[8], v[9], v[6]]],
        };
        let force = Twist {
            w: [v[10], v[11], v[12]],
            v: [v[13], v[14], v[15]],
        };
        let link = Link::revolute_alone(&mut b, joint, q, two);
        let moved = link.inertia_to_parent(&mut b, &body);
        let f = link.force_to_parent(&mut b, &force);
        let mut outputs = vec![moved.m];
        outputs.extend(moved.h);
        outputs.extend(moved.i.into_iter().flatten());
        outputs.extend(f.w.into_iter().chain(f.v));
        let tape = b.g.tape(&outputs);
        let mut rng = crate::SplitMix64::new(0x2207);
        (0..20)
            .map(|_| {
                let vars: Vec<f64> = (0..b.g.var_count())
                    .map(|_| rng.uniform(-2.0, 2.0))
                    .collect();
                tape.eval(&vars)
            })
            .collect()
    }

    /// In two rotations (the double-angle turn of the inertia about a coordinate axis among them) and in
    /// one, a link carries the same inertia and force, about each coordinate axis either way and about a
    /// general one, from an origin that permutes axes, one that turns by `1.5708` and a general one.
    #[test]
    #[allow(clippy::approx_constant)] // the Gen3's `1.5708` is the point
    fn two_rotations_carry_what_one_does() {
        let axes = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, -1.0],
            [0.0, 0.6, 0.8],
        ];
        let origins = [[0.0, 0.0, 0.0], [1.5708, 0.0, 0.0], [0.4, -0.3, 0.2]];
        for axis in axes {
            for rpy in origins {
                let j = joint(rpy, [0.1, -0.2, 0.3], axis);
                let (two, one) = (carried(&j, true), carried(&j, false));
                for (x, y) in two.iter().zip(&one) {
                    for (k, (a, b)) in x.iter().zip(y).enumerate() {
                        assert!(
                            (a - b).abs() < 1e-12 * (1.0 + b.abs()),
                            "axis {axis:?}, rpy {rpy:?}, output {k}: {a} vs {b}"
                        );
                    }
                }
            }
        }
    }

    /// The measured choice: two rotations where the joint turns about a coordinate axis behind an origin
    /// of `1.5708` (the Gen3's), one for the inertia where both the axis and the origin are general (the
    /// lift leaker's hip).
    #[test]
    #[allow(clippy::approx_constant)] // the Gen3's `1.5708` is the point
    fn two_rotations_where_they_are_shorter() {
        let gen3 = two_rotations_are_shorter(&joint(
            [1.5708, 0.0, 0.0],
            [0.0, 0.005, -0.12],
            [0.0, 0.0, 1.0],
        ));
        assert!(gen3.inertia && gen3.force);
        let general = two_rotations_are_shorter(&joint(
            [0.4, -0.3, 0.2],
            [0.0, 0.0, 0.1],
            [0.188144, -0.282216, 0.940721],
        ));
        assert!(!general.inertia);
    }
}
