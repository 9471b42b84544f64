//! The UR5 and the Panda with a payload on a fixed joint at the flange, annotated
//! `<time_varying mass="true" inertia="true"/>` (issue 4, must-show 1): they generate and compile; F equals
//! M with the payload's parameters replaced by their rates, and every property of the generator holds;
//! with the payload's parameters at zero they are the plain arms.

use tvdyn::{Model, Vector};
use tvdyn_tests::properties::{assert_close, check_model, max_abs, Rng};

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/ur5_payload.urdf")]
struct Ur5Payload;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/ur5.urdf")]
struct Ur5;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/panda_payload.urdf")]
struct PandaPayload;

#[derive(Debug, tvdyn::Model)]
#[tvdyn(urdf = "fixtures/reference/panda_arm.urdf")]
struct Panda;

fn same_as_plain<
    const N: usize,
    const P0: usize,
    const P1: usize,
    A: Model<N, P0, P1>,
    B: Model<N, P0, 0>,
>(
    with: &A,
    plain: &B,
) {
    assert!(
        A::PHI1_NAMES.iter().all(|n| n.starts_with("payload.")),
        "{:?}",
        A::PHI1_NAMES
    );
    assert_eq!(A::PHI1_NAMES[0], "payload.m");
    let mut rng = Rng::new(5);
    let (zero, none) = (Vector::<P1>::zeros(), Vector::<0>::zeros());
    for _ in 0..100 {
        let (q, qd): (Vector<N>, Vector<N>) = (rng.vector(3.0), rng.vector(2.0));
        let m = plain.mass_matrix(&q, &none);
        assert_close(
            &with.mass_matrix(&q, &zero),
            &m,
            1e-12,
            max_abs(&m),
            "M with an empty payload",
        );
        let c = plain.coriolis(&q, &qd, &none);
        assert_close(
            &with.coriolis(&q, &qd, &zero),
            &c,
            1e-12,
            max_abs(&m),
            "C with an empty payload",
        );
        let g = plain.gravity(&q, &none);
        assert_close(
            &with.gravity(&q, &zero),
            &g,
            1e-12,
            g.amax().max(1.0),
            "g with an empty payload",
        );
        // And the nominal payload does change M.
        let loaded = with.mass_matrix(&q, &with.phi1_nominal());
        assert!(max_abs(&(loaded - m)) > 1e-6, "the payload has no effect");
    }
}

/// The payload's matter is at rest in the world (the default flux): each of its rates enters F as
/// `F(eᵢ) = ∂M/∂φ1ᵢ` at every state drawn and none pushes (Q = 0). `check_model` finds which, and checks
/// `F(eᵢ)` against M's change wherever it is not zero; a payload whose F were lost would pass that alone.
fn assert_payload_at_rest<const P1: usize>(found: tvdyn_tests::properties::FluxFound<P1>) {
    assert!(
        found.in_f.iter().all(|&f| f),
        "a rate of the payload is missing from F: {:?}",
        found.in_f
    );
    assert!(
        found.in_q.iter().all(|&q| !q),
        "a rate of the payload pushes: {:?}",
        found.in_q
    );
}

#[test]
fn ur5_with_payload() {
    assert_payload_at_rest(check_model(&Ur5Payload, 21, 200, 3.0));
    same_as_plain(&Ur5Payload, &Ur5);
}

#[test]
fn panda_with_payload() {
    assert_payload_at_rest(check_model(&PandaPayload, 22, 200, 3.0));
    same_as_plain(&PandaPayload, &Panda);
}

/// Kinematics, energies and forward dynamics of the payload arms (at the payload's nominal values, which is
/// what Pinocchio reads from the URDF) against Pinocchio (issue 13).
#[test]
fn payload_arms_kinematics_and_forward_dynamics_match_pinocchio() {
    tvdyn_tests::kinematics::check_against_pinocchio(&Ur5Payload, "ur5_payload");
    tvdyn_tests::kinematics::check_against_pinocchio(&PandaPayload, "panda_payload");
}
