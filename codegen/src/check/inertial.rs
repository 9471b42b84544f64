//! The rules of physical data: origins finite and of a robot's size, inertial data that describe a body.

use super::MAX_MAGNITUDE;
use crate::diag::{Errors, Pos};
use crate::urdf::{Inertial, Link, Origin, Urdf};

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
///
/// Where the user `accept`s the link's inertia as written (`accept_inertia`), the two rules a positive
/// semi-definite tensor can still fail — a massless body's inertia, the triangle inequality — say only that
/// no distribution of mass has the tensor, not that M can become indefinite (each body adds J_bᵀ I_b J_b,
/// positive semi-definite, to it; singular it can be, as where no mass moves at all, which
/// [`crate::chain::Chain::joints_moving_no_mass`] names): they are waived and what they found returned, for
/// the header to list.
/// Every other rule holds as for any link.
pub(super) fn check_inertial(
    errors: &mut Errors,
    link: &str,
    inertial: &Inertial,
    accept: bool,
) -> Option<Accepted> {
    check_origin(
        errors,
        &inertial.origin,
        &format!("the <inertial> of link \"{link}\""),
    );
    if !(check_mass(errors, link, inertial) && check_inertia_values(errors, link, inertial)) {
        return None;
    }
    if !accept {
        let _ = check_massless(errors, link, inertial)
            && check_tensor(errors, link, inertial, false).is_ok();
        return None;
    }
    check_accepted_tensor(errors, link, inertial)
}

/// The tensor of a link named in `accept_inertia`: positive semi-definite, and no body's (past the triangle
/// inequality, or on a massless body), else there is nothing to accept and the name is refused.
fn check_accepted_tensor(errors: &mut Errors, link: &str, inertial: &Inertial) -> Option<Accepted> {
    let massless = inertial.mass == 0.0 && largest_moment(inertial) > 0.0;
    let zero = inertial.mass == 0.0 && !massless;
    let triangle = match zero {
        true => None,
        false => check_tensor(errors, link, inertial, true).ok()?,
    };
    if triangle.is_none() && !massless {
        let [a, b, c] = principal_moments(inertial);
        errors.error(
            inertial.inertia_pos,
            format!("accept_inertia names link \"{link}\", whose <inertia> is a body's (mass {}, principal moments {a:.6e}, {b:.6e}, {c:.6e}): nothing to accept", inertial.mass),
        );
        return None;
    }
    Some(Accepted {
        moments: triangle.unwrap_or_else(|| principal_moments(inertial)),
        massless,
        past_triangle: triangle.is_some(),
    })
}

/// The refusal of a link named in `accept_inertia` whose data are not judged: a link of the fixed base (the
/// root and what is fixed to it, by the file or by the joints `lock`, `tip` and `root` hold) enters no
/// term, and a statement about it says nothing, which is likelier a mistake (a link of another file, or
/// above the chain's `root`) than meant.
pub(super) fn refuse_accepted_on_base(errors: &mut Errors, link: &str, inertial: &Inertial) {
    errors.error(
        inertial.pos,
        format!("accept_inertia names link \"{link}\", which is fixed to the base (the file's root link, with what its fixed joints and those held by `lock`, `tip` or `root` fix to it): its inertial data enter no term and are not held to a body's rules, so there is nothing to accept"),
    );
}

/// The refusal of a link named in `accept_inertia` without inertial data to take as written.
pub(super) fn refuse_accepted_without_inertial(errors: &mut Errors, link: &Link) {
    errors.error(
        link.pos,
        format!(
            "accept_inertia names link \"{}\", which has no <inertial>: nothing to accept",
            link.name
        ),
    );
}

/// Every name in `accept_inertia` is a link of the file: a misspelt name would accept nothing and leave the
/// refusal it was meant to answer.
pub(super) fn check_accepted_links_exist(errors: &mut Errors, urdf: &Urdf, names: &[String]) {
    for name in names {
        if !urdf.links.iter().any(|l| &l.name == name) {
            let hint = crate::lock::did_you_mean(name, urdf.links.iter().map(|l| l.name.as_str()));
            errors.error(
                Pos { line: 1, col: 1 },
                format!(
                    "accept_inertia: robot {:?} has no link {name:?}{hint}",
                    urdf.robot
                ),
            );
        }
    }
}

/// What `accept_inertia` took as written of a link's inertial data
/// (see [`crate::check::check_accepting`]): the tensor's principal moments, ascending, and which of the two
/// rules no body's data break it breaks (one at least).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Accepted {
    /// The principal moments, ascending.
    pub moments: [f64; 3],
    /// A non-zero tensor on a body of zero mass.
    pub massless: bool,
    /// One principal moment larger than the sum of the other two.
    pub past_triangle: bool,
}

impl std::fmt::Display for Accepted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [a, b, c] = self.moments;
        if self.massless {
            write!(f, "zero mass with ")?;
        }
        match (self.past_triangle, a + b > 0.0) {
            (false, _) => write!(f, "principal moments {a:.6e}, {b:.6e}, {c:.6e}"),
            (true, true) => write!(
                f,
                "principal moments {a:.6e} + {b:.6e} < {c:.6e}, past the triangle inequality by {:.1} %",
                100.0 * (c - a - b) / (a + b)
            ),
            (true, false) => write!(
                f,
                "principal moments {a:.6e} + {b:.6e} < {c:.6e}, past the triangle inequality with the two smaller zero"
            ),
        }
    }
}

/// The principal moments of a link's tensor, ascending.
fn principal_moments(inertial: &Inertial) -> [f64; 3] {
    let [ixx, ixy, ixz, iyy, iyz, izz] = inertial.inertia;
    symmetric_eigenvalues([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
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
    if largest_moment(inertial) == 0.0 {
        return false;
    }
    let way_out = match tensor_problem(inertial.inertia, 0.0) {
        Some(TensorProblem::NotPositiveSemiDefinite([a, b, c])) => {
            format!(", nor is this one positive semi-definite (principal moments {a:.6e}, {b:.6e}, {c:.6e})")
        }
        _ => format!(": if the file means it, `accept_inertia = [\"{link}\"]` (`--accept-inertia {link}`) takes it as written"),
    };
    errors.error(
        inertial.mass_pos,
        format!("link \"{link}\" has zero mass but a non-zero <inertia>; a massless body has no inertia{way_out}"),
    );
    false
}

/// The tensor about the centre of mass is positive semi-definite with principal moments obeying the
/// triangle inequality (each ≤ the sum of the other two), as for any distribution of mass
/// ([`tensor_problem`]). `Err` where it is refused; the principal moments where it is past the triangle
/// inequality and `accept`ed.
fn check_tensor(
    errors: &mut Errors,
    link: &str,
    inertial: &Inertial,
    accept: bool,
) -> Result<Option<[f64; 3]>, ()> {
    match tensor_problem(inertial.inertia, inertial.mass) {
        Some(TensorProblem::NotPositiveSemiDefinite(eig)) => {
            let why = if accept {
                " (`accept_inertia` takes a tensor past the triangle inequality, not a negative moment, which makes M indefinite)"
            } else {
                ""
            };
            errors.error(
                inertial.inertia_pos,
                format!(
                    "<inertia> of link \"{link}\" is not positive semi-definite: principal moments {:.6e}, {:.6e}, {:.6e}{why}",
                    eig[0], eig[1], eig[2]
                ),
            );
            Err(())
        }
        Some(TensorProblem::Triangle(eig)) if accept => Ok(Some(eig)),
        Some(TensorProblem::Triangle(eig)) => {
            errors.error(
                inertial.inertia_pos,
                format!(
                    "<inertia> of link \"{link}\" violates the triangle inequality: principal moments {:.6e} + {:.6e} < {:.6e}; no body has it, though it cannot make M indefinite: if the file means it, `accept_inertia = [\"{link}\"]` (`--accept-inertia {link}`) takes it as written",
                    eig[0], eig[1], eig[2]
                ),
            );
            Err(())
        }
        None => Ok(None),
    }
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
