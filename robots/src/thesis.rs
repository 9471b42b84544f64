//! The NSK two-link arm as chapter 4 of the thesis derives it by hand, with the errata of
//! `docs/errata.md` corrected. It is written independently of the generator, so that the
//! model generated from `robots/nsk_two_link.urdf` can be checked against it.
//!
//! Parameters: φ0 = [p1 p2 p3] (Table 4.4), φ1 = [m_p I_p], φ2 = [ṁ_p İ_p] (4.7).

use tvdyn::{Matrix, Model, Real, Regressor, Vector};

/// Table 4.3 (SI). `l3`, `l4` are printed as "radius of gyration" but act as joint-to-c.g. distances (E19).
pub mod table_4_3 {
    /// Motor-1 rotor inertia.
    pub const I1: f64 = 0.2675;
    /// Arm-1 inertia about its c.g.
    pub const I2: f64 = 0.360;
    /// Motor-2 rotor inertia.
    pub const I3: f64 = 0.0077;
    /// Motor-2 stator inertia (printed "motor 1 stator"; it rides on link 1, E19).
    pub const I3C: f64 = 0.040;
    /// Arm-2 inertia about its c.g.
    pub const I4: f64 = 0.051;
    /// Arm-1 mass.
    pub const M2: f64 = 10.6;
    /// Motor-2 mass, at the elbow.
    pub const M3: f64 = 12.0;
    /// Arm-2 mass.
    pub const M4: f64 = 4.85;
    /// Arm-1 length (shoulder to elbow).
    pub const L1: f64 = 0.38;
    /// Arm-2 length (elbow to the vessel).
    pub const L2: f64 = 0.24;
    /// Shoulder to arm-1 c.g.
    pub const L3: f64 = 0.139;
    /// Elbow to arm-2 c.g.
    pub const L4: f64 = 0.099;
}

use table_4_3::*;

/// p1 of Table 4.4 from its formula: 3.41168. Table 4.4 prints 4.2420, which is wrong (erratum E1: it is what
/// l1²(m2 + m3) in place of l1²(m3 + m4) gives); pau8.c's own formula also gives 3.4117.
pub const P1: f64 = I1 + I2 + I3C + L3 * L3 * M2 + L1 * L1 * (M3 + M4) + I3 + I4 + L4 * L4 * M4;
/// p2 = l1 l4 m4 (Table 4.4: 0.1825).
pub const P2: f64 = L1 * L4 * M4;
/// p3 = I3 + I4 + l4² m4 (Table 4.4: 0.1062; the "l_p²" of the printed m22 is spurious, E2).
pub const P3: f64 = I3 + I4 + L4 * L4 * M4;

/// ν1(q2) = l1² + l2² + 2 l1 l2 cos q2 (Table 4.5: 0.2020 + 0.1824 cos q2).
pub fn nu1(q2: f64) -> f64 {
    L1 * L1 + L2 * L2 + 2.0 * L1 * L2 * q2.cos()
}
/// ν2(q2) = l2² + l1 l2 cos q2 (Table 4.5: 0.0576 + 0.0912 cos q2).
pub fn nu2(q2: f64) -> f64 {
    L2 * L2 + L1 * L2 * q2.cos()
}
/// ν3 = l2² (Table 4.5: 0.0576).
pub const NU3: f64 = L2 * L2;

/// The a_ij of (4.14), transcribed with the subscript typos of E9 fixed (ζ = [ζ1; ζ2]):
/// `Y1 = [[a11, a12], [a21, a22]]`, `Y2 = [[a13, a14], [a23, a24]]` with v = ζ̇, a = ζ̈.
pub fn a_ij(
    q: &Vector<2>,
    qd: &Vector<2>,
    zeta_d: &Vector<2>,
    zeta_dd: &Vector<2>,
) -> [[f64; 4]; 2] {
    let (v1, v2, v3) = (nu1(q[1]), nu2(q[1]), NU3);
    let s2 = q[1].sin();
    let a11 = v1 * zeta_dd[0] + v2 * zeta_dd[1]
        - L1 * L2 * s2 * (qd[1] * zeta_d[0] + (qd[0] + qd[1]) * zeta_d[1]);
    let a12 = zeta_dd[0] + zeta_dd[1];
    let a13 = v1 * zeta_d[0] + v2 * zeta_d[1];
    let a14 = zeta_d[0] + zeta_d[1];
    let a21 = v2 * zeta_dd[0] + v3 * zeta_dd[1] + L1 * L2 * s2 * qd[0] * zeta_d[0];
    let a22 = zeta_dd[0] + zeta_dd[1];
    let a23 = v2 * zeta_d[0] + v3 * zeta_d[1];
    let a24 = zeta_d[0] + zeta_d[1];
    [[a11, a12, a13, a14], [a21, a22, a23, a24]]
}

/// The hand-derived NSK model of chapter 4 (M (E3, E2), C (4.3), F (4.4), Y (4.6) corrected by E5–E8).
#[derive(Clone, Copy, Debug, Default)]
pub struct NskThesis;

impl Model<2, 3, 2> for NskThesis {
    const ROBOT: &'static str = "nsk_two_link (thesis chapter 4)";
    const JOINT_NAMES: [&'static str; 2] = ["shoulder", "elbow"];
    const PHI0_NAMES: [&'static str; 3] = ["p1", "p2", "p3"];
    const PHI1_NAMES: [&'static str; 2] = ["m_p", "I_p"];
    const PHI2_NAMES: [&'static str; 2] = ["m_p_dot", "I_p_dot"];
    const PHI0: [f64; 3] = [P1, P2, P3];
    /// The empty vessel of Table 4.2: m_p1 = 1.814 kg, I_p1 = 0.0023 kg·m².
    const PHI1_NOMINAL: [f64; 2] = [1.814, 0.0023];
    /// The arm moves in the horizontal plane.
    const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

    /// (4.2) with the m11 line the OCR lost (E3) and m22 without the spurious l_p² (E2).
    fn mass_matrix<T: Real>(&self, q: &Vector<2, T>, phi1: &Vector<2, T>) -> Matrix<2, 2, T> {
        let (mp, ip) = (phi1[0], phi1[1]);
        let c2 = q[1].cos();
        let m11 = k::<T>(P1) + k::<T>(2.0 * P2) * c2 + nu1_of(q[1]) * mp + ip;
        let m12 = k::<T>(P3) + k::<T>(P2) * c2 + nu2_of(q[1]) * mp + ip;
        let m22 = k::<T>(P3) + k::<T>(NU3) * mp + ip;
        Matrix::<2, 2, T>::new(m11, m12, m12, m22)
    }

    /// (4.3) with p7 = (p2 + l1 l2 m_p) sin q2.
    fn coriolis<T: Real>(
        &self,
        q: &Vector<2, T>,
        qd: &Vector<2, T>,
        phi1: &Vector<2, T>,
    ) -> Matrix<2, 2, T> {
        let p7 = (k::<T>(P2) + k::<T>(L1 * L2) * phi1[0]) * q[1].sin();
        -Matrix::<2, 2, T>::new(qd[1] * p7, (qd[0] + qd[1]) * p7, -qd[0] * p7, k::<T>(0.0))
    }

    /// (4.4).
    fn mass_rate_term<T: Real>(&self, q: &Vector<2, T>, phi2: &Vector<2, T>) -> Matrix<2, 2, T> {
        let (mpd, ipd) = (phi2[0], phi2[1]);
        let (n1, n2) = (nu1_of(q[1]), nu2_of(q[1]));
        Matrix::<2, 2, T>::new(
            n1 * mpd + ipd,
            n2 * mpd + ipd,
            n2 * mpd + ipd,
            k::<T>(NU3) * mpd + ipd,
        )
    }

    /// The arm moves in the horizontal plane: g = 0.
    fn gravity<T: Real>(&self, _q: &Vector<2, T>, _phi1: &Vector<2, T>) -> Vector<2, T> {
        Vector::zeros()
    }

    /// (4.6) corrected (E5–E8), generalised to any v, a: columns [v·1 v·2 v·3 | w·1 w·3 | w·2 w·4].
    fn regressor<T: Real>(
        &self,
        q: &Vector<2, T>,
        qd: &Vector<2, T>,
        v: &Vector<2, T>,
        a: &Vector<2, T>,
    ) -> Regressor<2, 3, 2, T> {
        let (s2, c2) = q[1].sin_cos();
        let kappa1 = -s2 * (qd[1] * v[0] + (qd[0] + qd[1]) * v[1]);
        let kappa2 = s2 * qd[0] * v[0];
        let (n1, n2, n3) = (nu1_of(q[1]), nu2_of(q[1]), k::<T>(NU3));
        let l1l2 = k::<T>(L1 * L2);
        Regressor {
            y0: Matrix::<2, 3, T>::new(
                a[0],
                c2 * (k::<T>(2.0) * a[0] + a[1]) + kappa1,
                a[1],
                k::<T>(0.0),
                c2 * a[0] + kappa2,
                a[0] + a[1],
            ),
            y1: Matrix::<2, 2, T>::new(
                n1 * a[0] + n2 * a[1] + l1l2 * kappa1,
                a[0] + a[1],
                n2 * a[0] + n3 * a[1] + l1l2 * kappa2,
                a[0] + a[1],
            ),
            y2: Matrix::<2, 2, T>::new(
                n1 * v[0] + n2 * v[1],
                v[0] + v[1],
                n2 * v[0] + n3 * v[1],
                v[0] + v[1],
            ),
        }
    }
}

/// A constant of the tables in the scalar `T`.
fn k<T: Real>(x: f64) -> T {
    T::from_f64(x)
}

/// ν1 in any scalar.
fn nu1_of<T: Real>(q2: T) -> T {
    k::<T>(L1 * L1 + L2 * L2) + k::<T>(2.0 * L1 * L2) * q2.cos()
}

/// ν2 in any scalar.
fn nu2_of<T: Real>(q2: T) -> T {
    k::<T>(L2 * L2) + k::<T>(L1 * L2) * q2.cos()
}
