//! Shared by the dynamics benchmarks and the timing binary: 256 random states cycled through, so that no input
//! is constant. (The criterion groups of the benchmarks are in `benches/terms.rs`, so that the timing binary
//! of the side-by-side run builds without criterion.)

use tvdyn::{Model, Vector};
use tvdyn_tests::properties::Rng;

/// The UR5 of the reference set, unmodified.
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/ur5.urdf")]
pub struct Ur5;

/// The Panda arm of the reference set (its fingers fixed).
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/panda_arm.urdf")]
pub struct Panda;

/// The Kinova Jaco2 j2s6s200 of the reference set (6 joints, rpy offsets written with 11 digits of π).
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/kinova.urdf")]
pub struct Kinova;

/// The Unitree Z1 of the reference set (6 joints, fixed frames).
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/z1.urdf")]
pub struct Z1;

/// The UR10 of the reference set.
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/ur10.urdf")]
pub struct Ur10;

/// The KUKA iiwa 14 of the reference set (7 joints, rpy offsets of π and π/2).
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/iiwa14.urdf")]
pub struct Iiwa14;

/// The Kinova Gen3 7-DoF (ros_kortex; rpy written 1.5708 and 3.1416, about 4·10⁻⁶ rad off axis-aligned).
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/gen3.urdf")]
pub struct Gen3;

/// The Gen3 with `snap_angles = 1e-4`: its rpy taken as the quarter turns they round (the user's choice;
/// timed against Pinocchio on the file as written, whose times do not depend on the angles' values).
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/gen3.urdf", snap_angles = 1e-4)]
pub struct Gen3Snapped;

/// The Kinova Jaco2 j2s7s300 7-DoF of the reference set (Drake's, without its hand; rpy written with 11
/// digits of π): the arm added after the generator's tuning (eleventh session).
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/jaco7.urdf")]
pub struct Jaco7;

/// The Kinova Gen3 lite of the reference set (6 joints, rpy written `1.5708`, full inertia tensors; its
/// last link has no `<inertial>`, so joint J5 moves no mass and forward dynamics has no solution): an arm
/// from a vendor's file with nothing edited but the visuals (twelfth session).
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/gen3_lite.urdf")]
pub struct Gen3Lite;

/// The UFACTORY xArm 7 of the reference set (rpy written `1.5708`, as the Gen3's, so its rotations are
/// dense; no fixed frames): added in the twenty-sixth session from an outside check of arms the project
/// had not seen.
#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/reference/xarm7.urdf")]
pub struct Xarm7;

/// States cycled through.
pub const K: usize = 256;

/// The index of the next of the [`K`] states, round and round: a benchmark's `st[next()]`.
pub fn cycle() -> impl FnMut() -> usize {
    let mut i = 0usize;
    move || {
        i = (i + 1) % K;
        i
    }
}

#[derive(Clone, Copy, Debug)]
pub struct State<const N: usize, const P1: usize> {
    pub q: Vector<N>,
    pub qd: Vector<N>,
    pub qdd: Vector<N>,
    pub phi1: Vector<P1>,
    pub phi2: Vector<P1>,
}

/// θ = π·U(−1, 1), q̇ = 2·U, q̈ = 5·U (as the Pinocchio harness), φ1 = nominal·(1 + 0.5·U), φ2 = U.
pub fn states<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    rng: &mut Rng,
) -> Vec<State<N, P1>> {
    let nominal = Vector::<P1>::from(M::PHI1_NOMINAL);
    (0..K)
        .map(|_| State {
            q: Vector::<N>::from_fn(|_, _| std::f64::consts::PI * rng.uniform(-1.0, 1.0)),
            qd: Vector::<N>::from_fn(|_, _| 2.0 * rng.uniform(-1.0, 1.0)),
            qdd: Vector::<N>::from_fn(|_, _| 5.0 * rng.uniform(-1.0, 1.0)),
            phi1: nominal.map(|p| p * (1.0 + 0.5 * rng.uniform(-1.0, 1.0))),
            phi2: Vector::<P1>::from_fn(|_, _| rng.uniform(-1.0, 1.0)),
        })
        .collect()
}
