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
/// it is wrong: a finite mass ≥ 0, finite moments of a robot's size, none for a massless body, and a tensor
/// about the centre of mass that is positive semi-definite with principal moments obeying the triangle
/// inequality (each ≤ the sum of the other two), as for any distribution of mass.
pub(super) fn check_inertial(errors: &mut Errors, link: &str, inertial: &Inertial) {
    check_origin(
        errors,
        &inertial.origin,
        &format!("the <inertial> of link \"{link}\""),
    );
    let m = inertial.mass;
    // Mass is finite and non-negative.
    if !m.is_finite() || m < 0.0 {
        errors.error(
            inertial.mass_pos,
            format!("<mass> of link \"{link}\" is {m}; expected a finite mass ≥ 0"),
        );
        return;
    }
    if m > MAX_MAGNITUDE {
        errors.error(
            inertial.mass_pos,
            format!("<mass> of link \"{link}\" is {m:e} kg; expected at most {MAX_MAGNITUDE:e} kg"),
        );
        return;
    }
    let [ixx, ixy, ixz, iyy, iyz, izz] = inertial.inertia;
    if !inertial.inertia.iter().all(|x| x.is_finite()) {
        errors.error(
            inertial.inertia_pos,
            format!(
                "<inertia> of link \"{link}\" is {:?}; every value must be finite",
                inertial.inertia
            ),
        );
        return;
    }
    let scale = ixx
        .abs()
        .max(iyy.abs())
        .max(izz.abs())
        .max(ixy.abs())
        .max(ixz.abs())
        .max(iyz.abs());
    if scale > MAX_MAGNITUDE {
        errors.error(
            inertial.inertia_pos,
            format!(
                "<inertia> of link \"{link}\" is {:?}; expected values of at most {MAX_MAGNITUDE:e} kg·m² in magnitude",
                inertial.inertia
            ),
        );
        return;
    }
    // A massless body has no rotational inertia either.
    if m == 0.0 {
        if scale > 0.0 {
            errors.error(
                inertial.mass_pos,
                format!("link \"{link}\" has zero mass but a non-zero <inertia>; a massless body has no inertia"),
            );
        }
        return;
    }
    match tensor_problem(inertial.inertia) {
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
        None => {}
    }
}

/// What makes a (finite) inertia tensor impossible for a body, with its principal moments, ascending.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TensorProblem {
    /// A negative principal moment.
    NotPositiveSemiDefinite([f64; 3]),
    /// One principal moment larger than the sum of the other two.
    Triangle([f64; 3]),
}

/// The inertia tensor about the centre of mass (xx, xy, xz, yy, yz, zz, finite) is positive semi-definite
/// and its principal moments satisfy the triangle inequality (each ≤ the sum of the other two), as for any
/// distribution of mass; `None` if it is so (to 1e-9 of its largest entry).
pub fn tensor_problem(inertia: [f64; 6]) -> Option<TensorProblem> {
    let [ixx, ixy, ixz, iyy, iyz, izz] = inertia;
    let scale = inertia.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let tol = 1e-9 * scale.max(f64::MIN_POSITIVE);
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
}
