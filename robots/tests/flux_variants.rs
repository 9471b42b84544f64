//! The leak and spout variants of the NSK arm (issue 12): their URDFs are the thesis arm's but for the
//! vessel's flux, and their models are the thesis arm's M, C, g with F and Q of the flux: a leak has no F
//! term, a spout no F term and the thrust ṁ J_portᵀ R u of its jet, derived here by hand for the planar arm.

use tvdyn::{Model, Vector};
use tvdyn_robots::{NskTwoLink, NskTwoLinkLeak, NskTwoLinkSpout};
use tvdyn_tests::properties::{assert_close, max_abs, Rng};

/// Elbow and vessel offsets, and the spout (in the vessel frame) with its relative velocity.
const L1: f64 = 0.38;
const L2: f64 = 0.24;
const SPOUT: [f64; 2] = [0.0, 0.0508];
const U: [f64; 2] = [0.0, 1.5];

/// The URDF without its comments, robot name and annotation: what the variants share.
fn body(file: &str) -> String {
    let text = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file))
        .unwrap();
    let without_comments: String = text
        .split("<!--")
        .enumerate()
        .map(|(i, part)| {
            if i == 0 {
                part
            } else {
                part.split_once("-->").unwrap().1
            }
        })
        .collect();
    without_comments
        .lines()
        .filter(|l| !l.contains("<time_varying") && !l.contains("<robot name="))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_variants_urdfs_differ_only_in_the_vessel_flux() {
    let thesis = body("nsk_two_link.urdf");
    assert_eq!(body("nsk_two_link_leak.urdf"), thesis);
    assert_eq!(body("nsk_two_link_spout.urdf"), thesis);
}

#[test]
fn leak_and_spout_change_only_f_and_q() {
    let mut rng = Rng::new(12);
    for _ in 0..200 {
        let (q, qd): (Vector<2>, Vector<2>) = (rng.vector(3.0), rng.vector(3.0));
        let mw = rng.uniform(0.0, 3.289);
        let phi1 = Vector::<2>::new(1.814 + mw, 0.0023 + 0.5 * mw * 0.0508 * 0.0508);
        let mdot = rng.uniform(-0.206, 0.206);
        let phi2 = Vector::<2>::new(mdot, 0.5 * mdot * 0.0508 * 0.0508);
        let m = NskTwoLink.mass_matrix(&q, &phi1);
        for (mm, c, g, f, flux) in [
            (
                NskTwoLinkLeak.mass_matrix(&q, &phi1),
                NskTwoLinkLeak.coriolis(&q, &qd, &phi1),
                NskTwoLinkLeak.gravity(&q, &phi1),
                NskTwoLinkLeak.mass_rate_term(&q, &phi2),
                NskTwoLinkLeak.flux_force(&q, &phi2),
            ),
            (
                NskTwoLinkSpout.mass_matrix(&q, &phi1),
                NskTwoLinkSpout.coriolis(&q, &qd, &phi1),
                NskTwoLinkSpout.gravity(&q, &phi1),
                NskTwoLinkSpout.mass_rate_term(&q, &phi2),
                NskTwoLinkSpout.flux_force(&q, &phi2) - spout_thrust(&q, mdot),
            ),
        ] {
            assert_close(&mm, &m, 1e-12, max_abs(&m), "M");
            let c0 = NskTwoLink.coriolis(&q, &qd, &phi1);
            assert_close(&c, &c0, 1e-12, max_abs(&m), "C");
            assert_eq!(g, NskTwoLink.gravity(&q, &phi1));
            assert_eq!(max_abs(&f), 0.0, "the vessel's F term cancels");
            assert!(flux.amax() <= 1e-12 * mdot.abs().max(1e-12), "Q: {flux}");
        }
    }
}

/// ṁ J_portᵀ R(q1 + q2) u with the spout at (l1 c1 + (l2 + px) c12 − py s12, l1 s1 + (l2 + px) s12 + py c12).
fn spout_thrust(q: &Vector<2>, mdot: f64) -> Vector<2> {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let (a, b) = (L2 + SPOUT[0], SPOUT[1]);
    let col2 = [-a * s12 - b * c12, a * c12 - b * s12];
    let col1 = [-L1 * s1 + col2[0], L1 * c1 + col2[1]];
    let ru = [U[0] * c12 - U[1] * s12, U[0] * s12 + U[1] * c12];
    let dot = |c: [f64; 2]| c[0] * ru[0] + c[1] * ru[1];
    Vector::<2>::new(mdot * dot(col1), mdot * dot(col2))
}
