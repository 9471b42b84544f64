//! Kinematics of every URDF link, lumped or not: its frame in the world (the root link's frame), the
//! geometric Jacobian of its origin in world axes and the bias J̇ q̇ of task-space control; and the centre of
//! mass of the arm with its Jacobian.
//!
//! A link on fixed joints moves with the body it is lumped into for the dynamics, at a constant pose in that
//! body's frame ([`crate::chain::Frame`]). Joint j's column of a frame's Jacobian is (z_j × (p − o_j), z_j)
//! for a revolute joint and (z_j, 0) for a prismatic one, z_j the joint's axis and o_j its origin in the
//! world, p the frame's origin; joints after the frame's body have zero columns. J̇ q̇ is the classical
//! acceleration of the frame's origin (linear and angular) at q̈ = 0, by the recursion of accelerations down
//! the chain (each body's ω, α, a sealed), which is d/dt (J q̇) at q̈ = 0 (tested against differences).

use super::kinematics::Kinematics;
use super::spatial::{BodyParams, Builder, Vec3};
use crate::chain::{Chain, Motion};
use crate::sym::{Expr, Graph, OpCount};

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

impl FrameExprs {
    /// Each quantity mapped by `f` (the sums gathered for evaluation, `super::factor`).
    pub(super) fn map(&self, mut f: impl FnMut(&[Expr]) -> Vec<Expr>) -> FrameExprs {
        FrameExprs {
            position: f(&self.position),
            rotation: f(&self.rotation),
            jacobian: f(&self.jacobian),
            bias: f(&self.bias),
        }
    }
}

/// A set of frames is taken through the slid body frames where it has at most 9/10 of the operations as
/// written: a few per cent fewer is within what register allocation moves either way (the Kinova's J̇ q̇,
/// 506 operations against 536, executed 1.03 × the instructions and took 1.03 × the time, its Jacobians
/// 636 against 660 0.97 × and 1.00 ×), while the iiwa 14's J̇ q̇, 294 against 380, took 0.92 × (callgrind
/// and `anchor_timing --set kinematics`, BENCHMARKS.md §1, eleventh session).
const SLID_FRAMES_NUM: usize = 9;
const SLID_FRAMES_DEN: usize = 10;

/// A set of the links' frames that the generated code evaluates together (`frame_poses`,
/// `frame_jacobians`, every J̇ q̇): its name in the header, its expressions in a frame, and how a frame takes
/// them from another derivation of the same frame.
pub(super) struct FrameSet {
    pub(super) name: &'static str,
    pub(super) exprs: fn(&FrameExprs) -> Vec<Expr>,
    take: fn(&mut FrameExprs, &FrameExprs),
}

/// The three sets, in the header's order.
pub(super) const SETS: [FrameSet; 3] = [
    FrameSet {
        name: "poses",
        exprs: |f| [f.position.clone(), f.rotation.clone()].concat(),
        take: |o, f| {
            o.position.clone_from(&f.position);
            o.rotation.clone_from(&f.rotation);
        },
    },
    FrameSet {
        name: "Jacobians",
        exprs: |f| f.jacobian.clone(),
        take: |o, f| o.jacobian.clone_from(&f.jacobian),
    },
    FrameSet {
        name: "J̇q̇",
        exprs: |f| f.bias.clone(),
        take: |o, f| o.bias.clone_from(&f.bias),
    },
];

/// The arithmetic of `set` over every frame of `frames`, shared subexpressions once.
pub(super) fn set_ops(g: &Graph, frames: &[FrameExprs], set: &FrameSet) -> OpCount {
    let es: Vec<Expr> = frames.iter().flat_map(set.exprs).collect();
    g.op_count(&es)
}

/// The links' frames of `written` with each of [`SETS`] taken from `slid` where its expressions have a
/// tenth fewer operations or more, and the sets so taken with both counts. Both are the same frames (the
/// slid chain moves its links' poses with the origins): the iiwa 14's J̇ q̇ has 294 operations through the
/// slid frames against 380, the Gen3's poses more.
pub(super) fn shorter_sets(
    g: &Graph,
    mut written: Vec<FrameExprs>,
    slid: Vec<FrameExprs>,
) -> (Vec<FrameExprs>, Vec<(&'static str, usize, usize)>) {
    let ops = |frames: &[FrameExprs], set: &FrameSet| {
        let c = set_ops(g, frames, set);
        c.adds + c.muls + c.divs + c.trig
    };
    let mut taken = Vec::new();
    for set in &SETS {
        let (s, w) = (ops(&slid, set), ops(&written, set));
        if s * SLID_FRAMES_DEN > w * SLID_FRAMES_NUM {
            continue;
        }
        taken.push((set.name, s, w));
        for (o, f) in written.iter_mut().zip(&slid) {
            (set.take)(o, f);
        }
    }
    (written, taken)
}

/// The kinematics of every link of `chain`, in its file order.
pub(super) fn frames(
    b: &mut Builder,
    chain: &Chain,
    kin: &Kinematics,
    qd: &[Expr],
) -> Vec<FrameExprs> {
    let n = chain.joints.len();
    let motion = body_motion(b, chain, kin, qd);
    chain
        .frames
        .iter()
        .map(|frame| {
            let zero = b.g.zero();
            let Some(k) = frame.body else {
                return FrameExprs {
                    position: b.cvec(frame.pose.p).to_vec(),
                    rotation: b.cmat(frame.pose.r).iter().flatten().copied().collect(),
                    jacobian: vec![zero; 6 * n],
                    bias: vec![zero; 6],
                };
            };
            let (rb, pb) = kin.world[k];
            let rf = b.cmat(frame.pose.r);
            let pf = b.cvec(frame.pose.p);
            let r = b.mat_mul(&rb, &rf);
            let offset = b.mat_vec(&rb, &pf);
            let p = b.add3(&pb, &offset);
            let jacobian = jacobian(b, chain, kin, k, &p);
            // a_p = a_k + α_k × d + ω_k × (ω_k × d), d = p − o_k.
            let m = &motion[k];
            let ad = b.cross(&m.alpha, &offset);
            let wd = b.cross(&m.omega, &offset);
            let wwd = b.cross(&m.omega, &wd);
            let lin = b.add3(&m.accel, &ad);
            let lin = b.add3(&lin, &wwd);
            FrameExprs {
                position: p.to_vec(),
                rotation: r.iter().flatten().copied().collect(),
                jacobian,
                bias: [lin, m.alpha].concat(),
            }
        })
        .collect()
}

/// A body's motion in the world at q̈ = 0: angular velocity ω, angular acceleration α, and the acceleration
/// a of its origin.
struct Motion3 {
    omega: Vec3,
    alpha: Vec3,
    accel: Vec3,
}

/// Every body's [`Motion3`], root to tip: for joint b with axis z_b (world) between origins o_{b−1}, o_b,
/// r = o_b − o_{b−1}:
/// ω_b = ω_{b−1} + z_b q̇_b and α_b = α_{b−1} + ω_{b−1} × z_b q̇_b (revolute), or ω_b = ω_{b−1}, α_b = α_{b−1};
/// a_b = a_{b−1} + α_{b−1} × r + ω_{b−1} × (ω_{b−1} × r), plus 2 ω_{b−1} × z_b q̇_b (prismatic).
fn body_motion(b: &mut Builder, chain: &Chain, kin: &Kinematics, qd: &[Expr]) -> Vec<Motion3> {
    let zero = [b.g.zero(); 3];
    let mut prev = Motion3 {
        omega: zero,
        alpha: zero,
        accel: zero,
    };
    let mut prev_origin = zero;
    let mut out = Vec::with_capacity(chain.joints.len());
    for (j, joint) in chain.joints.iter().enumerate() {
        let (rj, oj) = kin.world[j];
        let axis = b.cvec(joint.axis);
        let z = b.mat_vec(&rj, &axis);
        let zq = z.map(|x| b.g.mul(x, qd[j]));
        let r = [0, 1, 2].map(|i| b.g.sub(oj[i], prev_origin[i]));
        let ar = b.cross(&prev.alpha, &r);
        let wr = b.cross(&prev.omega, &r);
        let wwr = b.cross(&prev.omega, &wr);
        let mut accel = b.add3(&prev.accel, &ar);
        accel = b.add3(&accel, &wwr);
        let wz = b.cross(&prev.omega, &zq);
        let (omega, alpha) = match joint.motion {
            Motion::Revolute => (b.add3(&prev.omega, &zq), b.add3(&prev.alpha, &wz)),
            Motion::Prismatic => {
                let coriolis = wz.map(|x| b.g.scale(2.0, x));
                accel = b.add3(&accel, &coriolis);
                (prev.omega, prev.alpha)
            }
        };
        let seal = |b: &mut Builder, v: Vec3| v.map(|x| b.g.seal(x));
        let motion = Motion3 {
            omega: seal(b, omega),
            alpha: seal(b, alpha),
            accel: seal(b, accel),
        };
        out.push(Motion3 {
            omega: motion.omega,
            alpha: motion.alpha,
            accel: motion.accel,
        });
        prev = motion;
        prev_origin = oj;
    }
    out
}

/// The 6 × n Jacobian (row-major) of the point `p` (world) moving with body `k`.
fn jacobian(b: &mut Builder, chain: &Chain, kin: &Kinematics, k: usize, p: &Vec3) -> Vec<Expr> {
    let n = chain.joints.len();
    let mut jac = vec![b.g.zero(); 6 * n];
    for (j, joint) in chain.joints.iter().enumerate().take(k + 1) {
        let (rj, oj) = kin.world[j];
        let axis = b.cvec(joint.axis);
        // Sealed, so that p − o_j is a difference of two terms, not of two expanded sums.
        let z = b.mat_vec(&rj, &axis).map(|x| b.g.seal(x));
        let (p, oj) = (p.map(|x| b.g.seal(x)), oj.map(|x| b.g.seal(x)));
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

/// The centre of mass of the moving bodies in the world, c = Σ_b (m_b p_b + R_b h_b) / Σ_b m_b, and its
/// 3 × n Jacobian (row-major), [c, J] in each of two exact forms: ∂c/∂q by differentiation, and from the subtrees' first
/// moments S_j and masses M_j (bodies j … n−1): column j is z_j × (S_j − M_j o_j) / M for a revolute joint
/// and z_j M_j / M for a prismatic one. A chain without mass has no centre: its entries are not finite.
pub(super) fn center_of_mass(
    b: &mut Builder,
    chain: &Chain,
    params: &[BodyParams],
    kin: &Kinematics,
    q: &[crate::sym::Var],
) -> [Vec<Expr>; 2] {
    let n = chain.joints.len();
    let mut moments = Vec::with_capacity(n);
    for (body, (r, p)) in kin.world.iter().enumerate() {
        let bp = &params[body];
        let rh = b.mat_vec(r, &bp.h);
        let mp = p.map(|x| b.g.mul(bp.m, x));
        moments.push(b.add3(&mp, &rh));
    }
    let (mut moment, mut mass) = ([b.g.zero(); 3], b.g.zero());
    for (m, bp) in moments.iter().zip(params) {
        moment = b.add3(&moment, m);
        mass = b.g.add(mass, bp.m);
    }
    let inverse = b.g.recip(mass);
    let com: Vec<Expr> = moment.iter().map(|&x| b.g.mul(x, inverse)).collect();
    let differentiated = com
        .iter()
        .flat_map(|&c| q.iter().map(move |&qk| (c, qk)))
        .collect::<Vec<_>>()
        .into_iter()
        .map(|(c, qk)| b.g.diff(c, qk))
        .collect();
    let subtree = subtree_sums(b, chain, params, kin, &moments);
    [[com, differentiated].concat(), subtree]
}

/// The centre of mass and its Jacobian from the subtree sums (see [`center_of_mass`]).
fn subtree_sums(
    b: &mut Builder,
    chain: &Chain,
    params: &[BodyParams],
    kin: &Kinematics,
    moments: &[Vec3],
) -> Vec<Expr> {
    let n = chain.joints.len();
    let mut subtree = vec![([b.g.zero(); 3], b.g.zero()); n];
    let mut acc = ([b.g.zero(); 3], b.g.zero());
    for j in (0..n).rev() {
        acc = (b.add3(&acc.0, &moments[j]), b.g.add(acc.1, params[j].m));
        acc = (acc.0.map(|x| b.g.seal(x)), b.g.seal(acc.1));
        subtree[j] = acc;
    }
    let inverse = b.g.recip(subtree[0].1);
    let com = subtree[0].0.map(|x| b.g.mul(x, inverse));
    let mut jacobian = vec![b.g.zero(); 3 * n];
    for (j, joint) in chain.joints.iter().enumerate() {
        let (rj, oj) = kin.world[j];
        let axis = b.cvec(joint.axis);
        let z = b.mat_vec(&rj, &axis);
        let (s, m) = subtree[j];
        let column = match joint.motion {
            Motion::Revolute => {
                let arm = [0, 1, 2].map(|i| {
                    let mo = b.g.mul(m, oj[i]);
                    b.g.sub(s[i], mo)
                });
                b.cross(&z, &arm)
            }
            Motion::Prismatic => z.map(|x| b.g.mul(x, m)),
        };
        for r in 0..3 {
            jacobian[r * n + j] = b.g.mul(column[r], inverse);
        }
    }
    [com.to_vec(), jacobian].concat()
}
