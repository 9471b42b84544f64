//! The rules of physical data: origins finite and of a robot's size, inertial data that describe a body.

use super::MAX_MAGNITUDE;
use crate::diag::Errors;
use crate::urdf::{Inertial, Origin};

/// Origins must be finite: a NaN pose propagates into every term. And of a robot's size (see
/// [`MAX_MAGNITUDE`]).
pub(super) fn check_origin(errors: &mut Errors, origin: &Origin, what: &str) {
    if !origin.xyz.iter().chain(&origin.rpy).all(|x| x.is_finite()) {
        errors.error(
            origin.pos,
            format!(
                "<origin> of {what} has xyz={:?} rpy={:?}: every value must be finite",
                origin.xyz, origin.rpy
            ),
        );
    } else if origin
        .xyz
        .iter()
        .chain(&origin.rpy)
        .any(|x| x.abs() > MAX_MAGNITUDE)
    {
        errors.error(
            origin.pos,
            format!(
                "<origin> of {what} has xyz={:?} rpy={:?}: expected values of at most {MAX_MAGNITUDE:e} in magnitude (metres and radians)",
                origin.xyz, origin.rpy
            ),
        );
    }
}

/// Inertial data must describe a physical body, or M is not positive definite and every controller built on
/// it is wrong. The rules in turn, each checked only where the ones before hold (a NaN mass has no tensor
/// to judge): [`check_mass`], [`check_inertia_values`], [`check_massless`], [`check_tensor`].
pub(super) fn check_inertial(errors: &mut Errors, link: &str, inertial: &Inertial) {
    check_origin(
        errors,
        &inertial.origin,
        &format!("the <inertial> of link \"{link}\""),
    );
    let _ = check_mass(errors, link, inertial)
        && check_inertia_values(errors, link, inertial)
        && check_massless(errors, link, inertial)
        && check_tensor(errors, link, inertial);
}

/// The inertial data of a link of the fixed base (the root and the links fixed to it) enter no term, the base
/// never moving: only what no reader could take as numbers is refused (non-finite or absurdly large values),
/// not whether they describe a body. Real URDFs give their base a zero mass with a non-zero tensor (Bullet's
/// KUKA iiwa `model.urdf`) or a tensor past the triangle inequality, and their dynamics are sound.
pub(super) fn check_base_inertial(errors: &mut Errors, link: &str, inertial: &Inertial) {
    check_origin(
        errors,
        &inertial.origin,
        &format!("the <inertial> of link \"{link}\""),
    );
    let m = inertial.mass;
    if !m.is_finite() || m.abs() > MAX_MAGNITUDE {
        errors.error(
            inertial.mass_pos,
            format!("<mass> of link \"{link}\" is {m:e}; expected a finite mass of at most {MAX_MAGNITUDE:e} kg"),
        );
        return;
    }
    let _ = check_inertia_values(errors, link, inertial);
}

/// A mass is finite, ≥ 0 and of a robot's size (see [`MAX_MAGNITUDE`]): a negative mass makes M indefinite.
/// Whether the rules after it can be checked.
fn check_mass(errors: &mut Errors, link: &str, inertial: &Inertial) -> bool {
    let m = inertial.mass;
    if !m.is_finite() || m < 0.0 {
        errors.error(
            inertial.mass_pos,
            format!("<mass> of link \"{link}\" is {m}; expected a finite mass ≥ 0"),
        );
        return false;
    }
    if m > MAX_MAGNITUDE {
        errors.error(
            inertial.mass_pos,
            format!("<mass> of link \"{link}\" is {m:e} kg; expected at most {MAX_MAGNITUDE:e} kg"),
        );
        return false;
    }
    true
}

/// The moments are finite and of a robot's size: a NaN propagates into every term. Whether the rules after
/// it can be checked.
fn check_inertia_values(errors: &mut Errors, link: &str, inertial: &Inertial) -> bool {
    if !inertial.inertia.iter().all(|x| x.is_finite()) {
        errors.error(
            inertial.inertia_pos,
            format!(
                "<inertia> of link \"{link}\" is {:?}; every value must be finite",
                inertial.inertia
            ),
        );
        return false;
    }
    if largest_moment(inertial) > MAX_MAGNITUDE {
        errors.error(
            inertial.inertia_pos,
            format!(
                "<inertia> of link \"{link}\" is {:?}; expected values of at most {MAX_MAGNITUDE:e} kg·m² in magnitude",
                inertial.inertia
            ),
        );
        return false;
    }
    true
}

/// A massless body has no rotational inertia either (every particle of a distribution of mass adds to
/// both). Whether the tensor is left to check: not for a massless body, whose tensor is zero or wrong.
fn check_massless(errors: &mut Errors, link: &str, inertial: &Inertial) -> bool {
    if inertial.mass != 0.0 {
        return true;
    }
    if largest_moment(inertial) > 0.0 {
        errors.error(
            inertial.mass_pos,
            format!("link \"{link}\" has zero mass but a non-zero <inertia>; a massless body has no inertia"),
        );
    }
    false
}

/// The tensor about the centre of mass is positive semi-definite with principal moments obeying the
/// triangle inequality (each ≤ the sum of the other two), as for any distribution of mass
/// ([`tensor_problem`]).
fn check_tensor(errors: &mut Errors, link: &str, inertial: &Inertial) -> bool {
    match tensor_problem(inertial.inertia, inertial.mass) {
        Some(TensorProblem::NotPositiveSemiDefinite(eig)) => errors.error(
            inertial.inertia_pos,
            format!(
                "<inertia> of link \"{link}\" is not positive semi-definite: principal moments {:.6e}, {:.6e}, {:.6e}",
                eig[0], eig[1], eig[2]
            ),
        ),
        Some(TensorProblem::Triangle(eig)) => errors.error(
            inertial.inertia_pos,
            format!(
                "<inertia> of link \"{link}\" violates the triangle inequality: principal moments {:.6e} + {:.6e} < {:.6e}",
                eig[0], eig[1], eig[2]
            ),
        ),
        None => return true,
    }
    false
}

/// The largest magnitude of the six moments.
fn largest_moment(inertial: &Inertial) -> f64 {
    inertial.inertia.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// What makes a (finite) inertia tensor impossible for a body, with its principal moments, ascending.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TensorProblem {
    /// A negative principal moment.
    NotPositiveSemiDefinite([f64; 3]),
    /// One principal moment larger than the sum of the other two.
    Triangle([f64; 3]),
}

/// Below this length a body's extent is rounding, not geometry, m: an inertia tensor of mass m is held to
/// its rules only past m · `POINT_EXTENT`² (the tensor moved by less than the mass moved by a micrometre),
/// so that a point mass written with rounding noise (the iCub's head, 1.34 kg with `ixz="2.40741e-35"` and
/// nothing else; its ankles, `1.35525e-20`; its upper legs, 2.175 kg with `iyy="4.07592e-18"`) is the point
/// mass it means, while a rod of 1e-6 kg with one moment of 1e-6 kg·m² (the HyQ's feet) is still
/// impossible.
pub const POINT_EXTENT: f64 = 1e-6;

/// The inertia tensor about the centre of mass (xx, xy, xz, yy, yz, zz, finite) of a body of `mass` kg is
/// positive semi-definite and its principal moments satisfy the triangle inequality (each ≤ the sum of the
/// other two), as for any distribution of mass; `None` if it is so to 1e-9 of its largest entry or to
/// `mass` · [`POINT_EXTENT`]², whichever is larger (0 where the mass is not known).
pub fn tensor_problem(inertia: [f64; 6], mass: f64) -> Option<TensorProblem> {
    let [ixx, ixy, ixz, iyy, iyz, izz] = inertia;
    let scale = inertia.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let point = mass.abs() * POINT_EXTENT * POINT_EXTENT;
    let tol = (1e-9 * scale.max(f64::MIN_POSITIVE)).max(point);
    // Eigenvalues of the tensor scaled to entries ≤ 1, so that the squares in the rotations cannot overflow.
    let unit = if scale > 0.0 { scale } else { 1.0 };
    let s = |x: f64| x / unit;
    let eig = symmetric_eigenvalues([
        [s(ixx), s(ixy), s(ixz)],
        [s(ixy), s(iyy), s(iyz)],
        [s(ixz), s(iyz), s(izz)],
    ])
    .map(|l| l * unit);
    if eig.iter().any(|&l| l < -tol) {
        Some(TensorProblem::NotPositiveSemiDefinite(eig))
    } else if eig[0] + eig[1] < eig[2] - tol {
        Some(TensorProblem::Triangle(eig))
    } else {
        None
    }
}

/// Eigenvalues of a symmetric 3×3 matrix, ascending (cyclic Jacobi rotations).
pub fn symmetric_eigenvalues(mut a: [[f64; 3]; 3]) -> [f64; 3] {
    for _sweep in 0..50 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        if off <= 1e-30 * (a[0][0].powi(2) + a[1][1].powi(2) + a[2][2].powi(2)) || off == 0.0 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // a ← Jᵀ a J with J the rotation in the (p, q) plane.
            for k in 0..3 {
                let (akp, akq) = (a[k][p], a[k][q]);
                a[k][p] = c * akp - s * akq;
                a[k][q] = s * akp + c * akq;
            }
            for k in 0..3 {
                let (apk, aqk) = (a[p][k], a[q][k]);
                a[p][k] = c * apk - s * aqk;
                a[q][k] = s * apk + c * aqk;
            }
        }
    }
    let mut e = [a[0][0], a[1][1], a[2][2]];
    e.sort_by(|x, y| x.total_cmp(y));
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_of_a_rotated_diagonal() {
        // R diag(1, 2, 3) Rᵀ with R a rotation about (1, 1, 1).
        let (s, c) = 0.7f64.sin_cos();
        let k = [1.0 / 3f64.sqrt(); 3];
        let mut r = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let kx = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
                r[i][j] = c * f64::from(u8::from(i == j)) + s * kx[i][j] + (1.0 - c) * k[i] * k[j];
            }
        }
        let d = [1.0, 2.0, 3.0];
        let mut a = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] = (0..3).map(|m| r[i][m] * d[m] * r[j][m]).sum();
            }
        }
        let e = symmetric_eigenvalues(a);
        for (x, y) in e.iter().zip(d) {
            assert!((x - y).abs() < 1e-12, "{e:?}");
        }
    }

    /// A point mass written with rounding noise is the point mass it means; an impossible tensor is refused
    /// however light its body, and on a body of unknown mass the tolerance is relative alone.
    #[test]
    fn rounding_below_a_micrometre_of_extent_is_a_point_mass() {
        let point_noise = |ixz| [0.0, 0.0, ixz, 0.0, 0.0, 0.0];
        assert_eq!(
            tensor_problem(point_noise(2.40741e-35), 1.33687),
            None,
            "iCub's head"
        );
        assert_eq!(
            tensor_problem(point_noise(1.35525e-20), 0.2675),
            None,
            "iCub's ankle"
        );
        let leg = [0.0, 0.0, 0.0, 4.07592e-18, -2.71051e-20, 0.0];
        assert_eq!(tensor_problem(leg, 2.175), None, "iCub's upper leg");
        assert!(matches!(
            tensor_problem(point_noise(1.35525e-20), 0.0),
            Some(TensorProblem::NotPositiveSemiDefinite(_))
        ));
        assert!(matches!(
            tensor_problem(point_noise(1e-8), 0.01),
            Some(TensorProblem::NotPositiveSemiDefinite(_))
        ));
        assert!(
            matches!(
                tensor_problem([1e-6; 6], 1e-6),
                Some(TensorProblem::Triangle(_))
            ),
            "HyQ's foot: one moment of 3e-6 and two of 0"
        );
        assert_eq!(tensor_problem([0.02, 0.0, 0.0, 0.02, 0.0, 0.01], 2.0), None);
    }
}
