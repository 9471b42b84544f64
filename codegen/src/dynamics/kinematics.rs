//! The kinematics of the chain as expressions in q: each body's frame in its parent's, in every earlier
//! body's and in the root's, and the body-frame Jacobians of (2.19) that the energies are built from.

use super::spatial::{Builder, Mat3, Vec3};
use crate::chain::{Chain, Motion};
use crate::sym::Expr;

/// A pose: body frame → another frame, `x = R x_body + p`.
pub(super) type Pose = (Mat3, Vec3);

/// The kinematics of a chain.
pub(super) struct Kinematics {
    /// Body k's frame in body k−1's (or the root's) frame: rotation.
    pub(super) local_r: Vec<Mat3>,
    /// … and origin.
    pub(super) local_p: Vec<Vec3>,
    /// Body b's frame in the root frame.
    pub(super) world: Vec<Pose>,
    /// `jw[b][j]`: the angular velocity of body b per unit q̇_j, in body b's frame (j ≤ b).
    pub(super) jw: Vec<Vec<Vec3>>,
    /// `jo[b][j]`: the velocity of body b's origin per unit q̇_j, in body b's frame (j ≤ b).
    pub(super) jo: Vec<Vec<Vec3>>,
}

impl Kinematics {
    /// The kinematics of `chain` at joint coordinates `q`.
    pub(super) fn new(b: &mut Builder, chain: &Chain, q: &[Expr]) -> Kinematics {
        let (local_r, local_p) = local_transforms(b, chain, q);
        let rel = relative_poses(b, &local_r, &local_p);
        let world = world_poses(b, &local_r, &local_p);
        let (jw, jo) = body_jacobians(b, chain, &rel);
        Kinematics {
            local_r,
            local_p,
            world,
            jw,
            jo,
        }
    }
}

/// Body k's frame in body k−1's (or the root's) frame: the joint's constant origin, then its motion.
fn local_transforms(b: &mut Builder, chain: &Chain, q: &[Expr]) -> (Vec<Mat3>, Vec<Vec3>) {
    let n = chain.joints.len();
    let mut local_r = Vec::with_capacity(n);
    let mut local_p = Vec::with_capacity(n);
    for (k, joint) in chain.joints.iter().enumerate() {
        let ro = b.cmat(joint.origin.r);
        let po = b.cvec(joint.origin.p);
        match joint.motion {
            Motion::Revolute => {
                let rot = b.rotation(joint.axis, q[k]);
                local_r.push(b.mat_mul(&ro, &rot));
                local_p.push(po);
            }
            Motion::Prismatic => {
                let axis_in_parent = crate::chain::mat_vec(&joint.origin.r, &joint.axis);
                let shift = axis_in_parent.map(|x| b.g.scale(x, q[k]));
                local_r.push(ro);
                local_p.push(b.add3(&po, &shift));
            }
        }
    }
    (local_r, local_p)
}

/// `rel[j][b − j]`: body b's frame in body j's frame, for b ≥ j.
fn relative_poses(b: &mut Builder, local_r: &[Mat3], local_p: &[Vec3]) -> Vec<Vec<Pose>> {
    let n = local_r.len();
    let mut rel: Vec<Vec<Pose>> = Vec::with_capacity(n);
    for j in 0..n {
        let mut row = Vec::with_capacity(n - j);
        let ident = b.identity();
        let zero = [b.g.zero(); 3];
        row.push((ident, zero));
        for body in j + 1..n {
            let (r_prev, p_prev) = *row.last().unwrap();
            let r = b.mat_mul(&r_prev, &local_r[body]);
            let step = b.mat_vec(&r_prev, &local_p[body]);
            let p = b.add3(&p_prev, &step);
            row.push((r, p));
        }
        rel.push(row);
    }
    rel
}

/// Body b's frame in the root frame.
fn world_poses(b: &mut Builder, local_r: &[Mat3], local_p: &[Vec3]) -> Vec<Pose> {
    let n = local_r.len();
    let mut world: Vec<Pose> = Vec::with_capacity(n);
    for body in 0..n {
        let (r_prev, p_prev) = match body {
            0 => (b.identity(), [b.g.zero(); 3]),
            _ => world[body - 1],
        };
        let r = b.mat_mul(&r_prev, &local_r[body]);
        let step = b.mat_vec(&r_prev, &local_p[body]);
        let p = b.add3(&p_prev, &step);
        world.push((r, p));
    }
    world
}

/// Body-frame Jacobian columns (2.19): `jw[b][j]`, `jo[b][j]` for j ≤ b — joint j's axis, and for a revolute
/// joint the velocity it gives body b's origin, expressed in body b's frame.
fn body_jacobians(
    b: &mut Builder,
    chain: &Chain,
    rel: &[Vec<Pose>],
) -> (Vec<Vec<Vec3>>, Vec<Vec<Vec3>>) {
    let n = chain.joints.len();
    let mut jw: Vec<Vec<Vec3>> = Vec::with_capacity(n);
    let mut jo: Vec<Vec<Vec3>> = Vec::with_capacity(n);
    for body in 0..n {
        let mut w_cols = Vec::with_capacity(body + 1);
        let mut o_cols = Vec::with_capacity(body + 1);
        for (j, joint) in chain.joints.iter().enumerate().take(body + 1) {
            let (r, p) = rel[j][body - j];
            let axis = b.cvec(joint.axis);
            match joint.motion {
                Motion::Revolute => {
                    w_cols.push(b.mat_t_vec(&r, &axis));
                    let lin = b.cross(&axis, &p);
                    o_cols.push(b.mat_t_vec(&r, &lin));
                }
                Motion::Prismatic => {
                    w_cols.push([b.g.zero(); 3]);
                    o_cols.push(b.mat_t_vec(&r, &axis));
                }
            }
        }
        jw.push(w_cols);
        jo.push(o_cols);
    }
    (jw, jo)
}
