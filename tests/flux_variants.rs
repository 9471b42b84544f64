//! Every robot of robots/ with a comoving and a jet variant of its annotations (written by `build.rs`)
//! passes the property checks, with what they find out about each parameter's flux as annotated: F keeps
//! only the at-rest rates (none here), Q only the jets' mass rates; and the flux changes nothing but F and Q.

#[allow(dead_code)]
mod variants {
    include!(concat!(env!("OUT_DIR"), "/flux_variants.rs"));
}

use tvdyn::{Model, Vector};
use tvdyn_robots::{LiftLeaker, NskTwoLink, PouringArm};
use tvdyn_tests::properties::{assert_close, check_model, max_abs, plausible_phi1, Rng};
use variants::*;

/// The variant `v` of `original`: the properties, the flux found per parameter, and M, C, g unchanged.
fn check_variant<const N: usize, const P0: usize, const P1: usize, O, V>(
    original: &O,
    v: &V,
    jet: bool,
    seed: u64,
) where
    O: Model<N, P0, P1>,
    V: Model<N, P0, P1>,
{
    assert_eq!(O::PHI1_NAMES, V::PHI1_NAMES);
    let found = check_model(v, seed, 60, 2.0);
    let plain = check_model(original, seed, 5, 2.0);
    for (i, name) in V::PHI1_NAMES.iter().enumerate() {
        assert!(
            plain.in_f[i] && !plain.in_q[i],
            "{name}: at rest in the original"
        );
        assert!(
            !found.in_f[i],
            "{name}: a comoving or jet rate has no F term"
        );
        // A jet is on each link whose mass varies; its mass rate pushes, nothing else does.
        let pushes = jet && name.ends_with(".m");
        assert_eq!(found.in_q[i], pushes, "{name}: Q");
    }
    let mut rng = Rng::new(seed + 1);
    for _ in 0..20 {
        let (q, qd): (Vector<N>, Vector<N>) = (rng.vector(2.0), rng.vector(2.0));
        let phi1 = plausible_phi1::<N, P0, P1, O>(&mut rng);
        let m = original.mass_matrix(&q, &phi1);
        assert_close(&v.mass_matrix(&q, &phi1), &m, 1e-12, max_abs(&m), "M");
        let c = original.coriolis(&q, &qd, &phi1);
        assert_close(&v.coriolis(&q, &qd, &phi1), &c, 1e-12, max_abs(&m), "C");
        let g = original.gravity(&q, &phi1);
        assert_close(&v.gravity(&q, &phi1), &g, 1e-12, g.amax().max(1.0), "g");
    }
}

#[test]
fn nsk_two_link_comoving_and_jet() {
    check_variant(&NskTwoLink, &NskTwoLinkComoving, false, 1);
    check_variant(&NskTwoLink, &NskTwoLinkJet, true, 2);
}

#[test]
fn pouring_arm_comoving_and_jet() {
    check_variant(&PouringArm, &PouringArmComoving, false, 3);
    check_variant(&PouringArm, &PouringArmJet, true, 4);
}

#[test]
fn lift_leaker_comoving_and_jet() {
    check_variant(&LiftLeaker, &LiftLeakerComoving, false, 5);
    check_variant(&LiftLeaker, &LiftLeakerJet, true, 6);
}

/// The jet's thrust against the kinematics (themselves checked against Pinocchio): for each link whose mass
/// varies, Q = Σ ṁ J_portᵀ R u with J_port = J_v − [R p]× J_ω from the link frame's Jacobian and pose, p and
/// u the port and velocity `build.rs` gave every jet.
fn check_thrust<const N: usize, const P0: usize, const P1: usize, const NF: usize, V>(
    v: &V,
    seed: u64,
) where
    V: Model<N, P0, P1> + tvdyn::Kinematics<N, P1, NF>,
{
    let (port, velocity) = (
        Vector::<3>::new(0.03, -0.02, 0.05),
        Vector::<3>::new(0.4, -1.1, 0.6),
    );
    let mut rng = Rng::new(seed);
    for _ in 0..20 {
        let q: Vector<N> = rng.vector(2.0);
        let phi2: Vector<P1> = rng.vector(1.0);
        let mut want = Vector::<N>::zeros();
        for (i, name) in V::PHI1_NAMES.iter().enumerate() {
            let Some(link) = name.strip_suffix(".m") else {
                continue;
            };
            let k = V::frame_index(link).unwrap();
            let pose = v.frame_pose_at(&q, k).unwrap();
            let jac = v.frame_jacobian_at(&q, k).unwrap();
            let r = pose.rotation * port;
            let j_port = jac.fixed_rows::<3>(0) - r.cross_matrix() * jac.fixed_rows::<3>(3);
            want += j_port.transpose() * (pose.rotation * velocity) * phi2[i];
        }
        let got = v.flux_force(&q, &phi2);
        assert_close(
            &got,
            &want,
            1e-12,
            want.amax().max(1e-9),
            "Q vs ṁ J_portᵀ R u",
        );
        assert!(want.amax() > 0.0);
    }
}

#[test]
fn the_jets_thrust_is_that_of_their_ports_in_space() {
    check_thrust(&NskTwoLinkJet, 7);
    check_thrust(&PouringArmJet, 8);
    check_thrust(&LiftLeakerJet, 9);
}
