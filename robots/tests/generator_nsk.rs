//! The model generated from `robots/nsk_two_link.urdf` against the hand derivation of chapter 4
//! (`tvdyn_robots::thesis`, errata corrected): issue 2, must-show 2.

use tvdyn::{Matrix, Model, Vector};
use tvdyn_robots::thesis::{self, NskThesis};
use tvdyn_robots::NskTwoLink;
use tvdyn_tests::properties::{assert_close, max_abs, Rng};

const STATES: usize = 2000;

/// Relative agreement required.
const TOL: f64 = 1e-12;

fn random_state(
    rng: &mut Rng,
) -> (
    Vector<2>,
    Vector<2>,
    Vector<2>,
    Vector<2>,
    Vector<2>,
    Vector<2>,
) {
    let q = rng.vector(std::f64::consts::PI);
    let qd = rng.vector(3.5);
    let zeta_d = rng.vector(3.5);
    let zeta_dd = rng.vector(15.0);
    // Vessel 1.814 kg empty to 5.103 kg full (Table 4.2, note §2), rates of the 0.206 kg/s pump either way.
    let mw = rng.uniform(0.0, 3.289);
    let phi1 = Vector::<2>::new(1.814 + mw, 0.0023 + 0.5 * mw * 0.0508 * 0.0508);
    let mdot = rng.uniform(-0.206, 0.206);
    let phi2 = Vector::<2>::new(mdot, 0.5 * mdot * 0.0508 * 0.0508);
    (q, qd, zeta_d, zeta_dd, phi1, phi2)
}

#[test]
fn generated_nsk_equals_the_thesis_model() {
    let mut rng = Rng::new(4_14);
    let (gen, hand) = (NskTwoLink, NskThesis);
    assert_eq!(
        <NskTwoLink as Model<2, 5, 2>>::PHI1_NAMES,
        ["vessel.m", "vessel.izz"]
    );
    assert_eq!(
        <NskTwoLink as Model<2, 5, 2>>::PHI2_NAMES,
        ["vessel.m_dot", "vessel.izz_dot"]
    );
    for _ in 0..STATES {
        let (q, qd, zd, zdd, phi1, phi2) = random_state(&mut rng);
        let m = hand.mass_matrix(&q, &phi1);
        assert_close(&gen.mass_matrix(&q, &phi1), &m, TOL, max_abs(&m), "M");
        let c = hand.coriolis(&q, &qd, &phi1);
        assert_close(
            &gen.coriolis(&q, &qd, &phi1),
            &c,
            TOL,
            max_abs(&m) * qd.amax(),
            "C (4.3)",
        );
        let f = hand.mass_rate_term(&q, &phi2);
        assert_close(
            &gen.mass_rate_term(&q, &phi2),
            &f,
            TOL,
            max_abs(&f),
            "F (4.4)",
        );
        assert_eq!(
            gen.gravity(&q, &phi1),
            Vector::<2>::zeros(),
            "the arm moves in the horizontal plane"
        );

        // Y1, Y2 against the a_ij of (4.14), with v = ζ̇, a = ζ̈.
        let y = gen.regressor(&q, &qd, &zd, &zdd);
        let aij = thesis::a_ij(&q, &qd, &zd, &zdd);
        let y1 = Matrix::<2, 2>::new(aij[0][0], aij[0][1], aij[1][0], aij[1][1]);
        let y2 = Matrix::<2, 2>::new(aij[0][2], aij[0][3], aij[1][2], aij[1][3]);
        let scale = max_abs(&y1).max(max_abs(&y2));
        assert_close(&y.y1, &y1, TOL, scale, "Y1 vs a11, a12, a21, a22");
        assert_close(&y.y2, &y2, TOL, scale, "Y2 vs a13, a14, a23, a24");
        // Y0 φ0 against the p1, p2, p3 terms of (4.6) corrected.
        let yh = hand.regressor(&q, &qd, &zd, &zdd);
        let p_terms = yh.y0 * hand.phi0();
        assert_close(
            &(y.y0 * gen.phi0()),
            &p_terms,
            TOL,
            p_terms.amax().max(1.0),
            "Y0 φ0 vs the p1/p2/p3 terms",
        );
        assert_close(&y.y1, &yh.y1, TOL, scale, "Y1 vs (4.6)");
        assert_close(&y.y2, &yh.y2, TOL, scale, "Y2 vs (4.6)");
    }
}

/// p1, p2, p3 and ν1–ν3, read off the generated model: M11 = p1 + 2 p2 cos q2 + ν1 m_p + I_p, etc.
#[test]
fn table_4_4_and_4_5_parameters() {
    let gen = NskTwoLink;
    let empty = Vector::<2>::zeros();
    let at = |q2: f64| gen.mass_matrix(&Vector::<2>::new(0.3, q2), &empty);
    let half_pi = std::f64::consts::FRAC_PI_2;
    let p1 = at(half_pi)[(0, 0)];
    let p2 = (at(0.0)[(0, 0)] - at(std::f64::consts::PI)[(0, 0)]) / 4.0;
    let p3 = at(0.7)[(1, 1)];
    // Table 4.4 prints p1 = 4.2420, which is wrong: its own formula I1 + I2 + I3c + l3² m2 + l1² (m3 + m4)
    // + I3 + I4 + l4² m4 gives 3.4117 (erratum E1: 4.2420 is what l1²(m2 + m3) in place of l1²(m3 + m4)
    // gives), and so does the generated model.
    assert!((p1 - 3.41168).abs() < 5e-6, "p1 = {p1}");
    assert!((p1 - thesis::P1).abs() < 1e-12);
    assert!(
        (p1 - 4.2420).abs() > 0.8,
        "the printed 4.2420 is not the formula's value"
    );
    // Table 4.4 to its printed 4 decimals.
    assert!((p2 - 0.1825).abs() < 5e-5, "p2 = {p2}");
    assert!((p3 - 0.1062).abs() < 5e-5, "p3 = {p3}");
    // Table 4.5: ν = ∂M/∂m_p, read as F with ṁ_p = 1, İ_p = 0.
    for q2 in [-2.5f64, -1.0, 0.0, 0.4, 1.9, 3.0] {
        let f = gen.mass_rate_term(&Vector::<2>::new(0.0, q2), &Vector::<2>::new(1.0, 0.0));
        let (nu1, nu2, nu3) = (f[(0, 0)], f[(0, 1)], f[(1, 1)]);
        assert!(
            (nu1 - (0.2020 + 0.1824 * q2.cos())).abs() < 5e-5,
            "ν1({q2}) = {nu1}"
        );
        assert!(
            (nu2 - (0.0576 + 0.0912 * q2.cos())).abs() < 5e-5,
            "ν2({q2}) = {nu2}"
        );
        assert!((nu3 - 0.0576).abs() < 5e-5, "ν3 = {nu3}");
        // ∂M/∂I_p = ones(2, 2).
        let fi = gen.mass_rate_term(&Vector::<2>::new(0.0, q2), &Vector::<2>::new(0.0, 1.0));
        assert_eq!(fi, Matrix::<2, 2>::from_element(1.0));
    }
}

/// Base parameters (issue 4, must-show 3). The NSK arm's standard φ0 has 5 non-zero columns: link1.izz,
/// link2.m, link2.mx, link2.my, link2.izz. link2.m acts only through l1² (as an inertia of link 1), so 4
/// are identifiable: [p1, p2, p3] up to an invertible map, and link2.my, the offset of arm 2's centre of
/// mass across the arm. The thesis takes that offset as 0 (the c.g. on the arm's axis), and so omits it
/// from Table 4.4; the URDF says 0 too.
#[test]
fn base_parameters_are_p1_p2_p3_and_the_cross_offset() {
    use tvdyn::BaseParameters;
    let names = <NskTwoLink as BaseParameters<2, 5, 4>>::BASE_NAMES;
    assert_eq!(
        names,
        [
            "link1.izz + 0.1444 link2.m",
            "link2.mx",
            "link2.my",
            "link2.izz"
        ]
    );
    let base = Vector::<4>::from(<NskTwoLink as BaseParameters<2, 5, 4>>::PHI0_BASE);
    // [p1, p2, p3] = T [b0, b1, b3], T invertible (det = l1).
    let t = Matrix::<3, 3>::new(
        1.0,
        0.0,
        1.0,
        0.0,
        thesis::table_4_3::L1,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    assert!(t.determinant().abs() > 0.1);
    let p = t * Vector::<3>::new(base[0], base[1], base[3]);
    let hand = NskThesis.phi0();
    assert!((p - hand).amax() < 1e-12, "{p} vs {hand}");
    assert_eq!(base[2], 0.0, "link2.my is 0 in the URDF");
    // The identity Y0 φ0 = Y0_base φ0_base, for any φ0, and the thesis' Y0 p on the base columns.
    let mut rng = Rng::new(7);
    let map = NskTwoLink.base_map();
    for _ in 0..200 {
        let (q, qd, v, a, _, _) = random_state(&mut rng);
        let y0 = NskTwoLink.regressor(&q, &qd, &v, &a).y0;
        let yb = NskTwoLink.base_regressor(&q, &qd, &v, &a);
        let phi: Vector<5> = rng.vector(1.0);
        assert_close(
            &(y0 * phi),
            &(yb * (map * phi)),
            1e-12,
            (y0 * phi).amax().max(1.0),
            "Y0 φ0 vs Y0_base φ0_base",
        );
        let hand_y = NskThesis.regressor(&q, &qd, &v, &a).y0 * hand;
        assert_close(
            &(yb * base),
            &hand_y,
            1e-12,
            hand_y.amax().max(1.0),
            "Y0_base φ0_base vs the thesis' Y0 p",
        );
    }
}
