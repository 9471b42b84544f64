//! Kinematics of every URDF link, lumped or not: its frame in the world (the root link's frame), the
//! geometric Jacobian of its origin in world axes and the bias J̇ q̇ of task-space control; and the centre of
//! mass of the arm with its Jacobian.
//!
//! A link on fixed joints moves with the body it is lumped into for the dynamics, at a constant pose in that
//! body's frame ([`crate::chain::Frame`]). Joint j's column of a frame's Jacobian is (z_j × (p − o_j), z_j)
//! for a revolute joint and (z_j, 0) for a prismatic one, z_j the joint's axis and o_j its origin in the
//! world, p the frame's origin; joints after the frame's body have zero columns. J̇ q̇ = Σ_k ∂(J q̇)/∂q_k q̇_k
//! exactly, the classical acceleration of the origin (linear and angular) at q̈ = 0.

use super::kinematics::Kinematics;
use super::spatial::{BodyParams, Builder, Vec3};
use crate::chain::{Chain, Motion};
use crate::sym::{Expr, Var};

/// One frame's kinematics.
#[derive(Debug)]
pub(crate) struct FrameExprs {
    /// Origin in the world.
    pub(crate) position: Vec<Expr>,
    /// World ← link rotation, row-major.
    pub(crate) rotation: Vec<Expr>,
    /// 6 × n, row-major: rows vx, vy, vz, ωx, ωy, ωz.
    pub(crate) jacobian: Vec<Expr>,
    /// J̇ q̇: linear, then angular.
    pub(crate) bias: Vec<Expr>,
}

/// The kinematics of every link of `chain`, in its file order.
pub(super) fn frames(
    b: &mut Builder,
    chain: &Chain,
    kin: &Kinematics,
    q: &[Var],
    qd: &[Expr],
) -> Vec<FrameExprs> {
    let n = chain.joints.len();
    chain
        .frames
        .iter()
        .map(|frame| {
            let (rotation, position, jacobian) = match frame.body {
                None => {
                    let zero = b.g.zero();
                    (
                        b.cmat(frame.pose.r),
                        b.cvec(frame.pose.p),
                        vec![zero; 6 * n],
                    )
                }
                Some(k) => {
                    let (rb, pb) = kin.world[k];
                    let rf = b.cmat(frame.pose.r);
                    let pf = b.cvec(frame.pose.p);
                    let r = b.mat_mul(&rb, &rf);
                    let offset = b.mat_vec(&rb, &pf);
                    let p = b.add3(&pb, &offset);
                    (r, p, jacobian(b, chain, kin, k, &p))
                }
            };
            let bias = bias(b, &jacobian, q, qd);
            FrameExprs {
                position: position.to_vec(),
                rotation: rotation.iter().flatten().copied().collect(),
                jacobian,
                bias,
            }
        })
        .collect()
}

/// The 6 × n Jacobian (row-major) of the point `p` (world) moving with body `k`.
fn jacobian(b: &mut Builder, chain: &Chain, kin: &Kinematics, k: usize, p: &Vec3) -> Vec<Expr> {
    let n = chain.joints.len();
    let mut jac = vec![b.g.zero(); 6 * n];
    for (j, joint) in chain.joints.iter().enumerate().take(k + 1) {
        let (rj, oj) = kin.world[j];
        let axis = b.cvec(joint.axis);
        let z = b.mat_vec(&rj, &axis);
        let (lin, ang) = match joint.motion {
            Motion::Revolute => {
                let arm = [0, 1, 2].map(|i| b.g.sub(p[i], oj[i]));
                (b.cross(&z, &arm), z)
            }
            Motion::Prismatic => (z, [b.g.zero(); 3]),
        };
        for r in 0..3 {
            jac[r * n + j] = lin[r];
            jac[(r + 3) * n + j] = ang[r];
        }
    }
    jac
}

/// J̇ q̇ = Σ_k ∂(J q̇)/∂q_k q̇_k.
fn bias(b: &mut Builder, jacobian: &[Expr], q: &[Var], qd: &[Expr]) -> Vec<Expr> {
    let n = q.len();
    (0..6)
        .map(|r| {
            let jqd = b.g.dot(&jacobian[r * n..(r + 1) * n], qd);
            let mut acc = b.g.zero();
            for (k, &qk) in q.iter().enumerate() {
                let d = b.g.diff(jqd, qk);
                let t = b.g.mul(d, qd[k]);
                acc = b.g.add(acc, t);
            }
            acc
        })
        .collect()
}

/// The centre of mass of the moving bodies in the world, c = Σ_b (m_b p_b + R_b h_b) / Σ_b m_b, and its
/// 3 × n Jacobian ∂c/∂q (row-major). The total mass is positive: check refuses an arm without mass.
pub(super) fn center_of_mass(
    b: &mut Builder,
    params: &[BodyParams],
    kin: &Kinematics,
    q: &[Var],
) -> (Vec<Expr>, Vec<Expr>) {
    let mut mass = b.g.zero();
    let mut moment = [b.g.zero(); 3];
    for (body, (r, p)) in kin.world.iter().enumerate() {
        let bp = &params[body];
        let rh = b.mat_vec(r, &bp.h);
        let mp = p.map(|x| b.g.mul(bp.m, x));
        let pos = b.add3(&mp, &rh);
        moment = b.add3(&moment, &pos);
        mass = b.g.add(mass, bp.m);
    }
    let inverse = b.g.recip(mass);
    let com: Vec<Expr> = moment.iter().map(|&x| b.g.mul(x, inverse)).collect();
    let jacobian = com
        .iter()
        .flat_map(|&c| q.iter().map(move |&qk| (c, qk)))
        .collect::<Vec<_>>()
        .into_iter()
        .map(|(c, qk)| b.g.diff(c, qk))
        .collect();
    (com, jacobian)
}
