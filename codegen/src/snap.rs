//! The opt-in snap of `<origin rpy>` angles to quarter turns (`snap_angles`), between parsing and checks.
//!
//! The generator keeps a robot as written, as Pinocchio does. A description that writes π/2 to four decimals
//! (`1.5708`, the Kinova Gen3's ros_kortex URDF) thus describes consecutive joint axes 3.7e-6 rad from
//! perpendicular, and every rotation through such a joint is carried as a dense product: the Gen3's terms
//! have 1.3–1.9 × the operations of the same arm with its quarter turns exact (BENCHMARKS.md §1). No exact
//! rewrite removes them, since the angle between two axes does not depend on the frames. With
//! `snap_angles = tol` the user states what the digits meant: an angle within `tol` of a multiple of π/2 is
//! taken as that multiple, and the `@generated` header lists every angle so taken, with how far it moved.
//!
//! Without the option the tolerance is [`DEFAULT`], 1e-11 rad, and nothing here changes or is listed:
//! [`crate::chain::rpy_matrix`] takes the angles within it exactly, as it always does. The derive's
//! expansion carries no comments: the same list is the doc of the type's inherent impl, which rustdoc shows.

use std::f64::consts::FRAC_PI_2;
use std::fmt;

use crate::diag::Pos;
use crate::urdf::{Origin, Urdf};

/// The tolerance without the option, rad: what [`crate::chain::rpy_matrix`] snaps on its own. π/2 and π
/// written to 11 or more significant digits (`1.57079632679`, 4.9e-12 off; `3.14159265359`, 2.1e-13) are
/// within it; to 10 (`3.141592654`, 4.1e-10 off; `1.570796327`, 2.1e-10) they are not, and are kept as
/// written: a snap of 4.1e-10 rad on each of six origins moved a real six-joint arm's C and g by 1.5e-9 and
/// 1.9e-9 relative (`tests/more_arms.rs`, `ten_digit_angles`), past the 1e-9 to which the models agree with
/// Pinocchio, which keeps every angle as written. A snap within 1e-11 moves the terms by ~1e-10 at most.
pub const DEFAULT: f64 = 1e-11;

/// The largest tolerance accepted, rad (0.57°): a file that writes π/2 as `1.57` (8e-4 off) is within it,
/// and an angle further off is a design, not a rounding.
pub const MAX: f64 = 1e-2;

/// An angle taken as a quarter turn.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapped {
    /// The element whose `<origin>` it is, named as the checks name it: `joint "j"` or
    /// `the <inertial> of link "l"`.
    pub element: String,
    /// Where the `<origin>` is.
    pub pos: Pos,
    /// 0, 1, 2 for roll, pitch, yaw.
    pub axis: usize,
    /// As written.
    pub written: f64,
    /// The multiple of π/2 it is taken as.
    pub quarters: i64,
}

impl Snapped {
    /// How far the angle moved, rad.
    pub fn moved(&self) -> f64 {
        (self.written - self.quarters as f64 * FRAC_PI_2).abs()
    }
}

impl fmt::Display for Snapped {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = ["roll", "pitch", "yaw"][self.axis];
        let turn = match self.quarters {
            0 => "0".to_string(),
            1 => "π/2".to_string(),
            -1 => "-π/2".to_string(),
            2 => "π".to_string(),
            -2 => "-π".to_string(),
            k if k % 2 == 0 => format!("{}π", k / 2),
            k => format!("{k}π/2"),
        };
        write!(
            f,
            "{} (line {}) rpy {name} {} as {turn}, moved {:.1e} rad",
            self.element,
            self.pos.line,
            self.written,
            self.moved()
        )
    }
}

/// The multiple of π/2 nearest `angle`, and how far `angle` is from it, rad (NaN for a non-finite angle).
pub fn nearest_quarter_turn(angle: f64) -> (f64, f64) {
    let quarters = (angle / FRAC_PI_2).round();
    (quarters, (angle - quarters * FRAC_PI_2).abs())
}

/// Why a tolerance is refused (what was expected and what was found), for the derive's and the CLI's
/// messages; `None` if it is accepted.
pub fn check_tolerance(tolerance: f64) -> Option<String> {
    if (DEFAULT..=MAX).contains(&tolerance) {
        None
    } else {
        // 1e-12 as written, not 0.000000000001.
        let found = if tolerance != 0.0 && tolerance.abs() < 1e-4 {
            format!("{tolerance:e}")
        } else {
            tolerance.to_string()
        };
        Some(format!(
            "expected a tolerance in radians from {DEFAULT:e} (what is taken without the option) to \
             {MAX} (0.57°: an angle further off is a design, not a rounding), found {found}"
        ))
    }
}

/// Takes every `<origin rpy>` angle of `urdf` within `tolerance` of a multiple of π/2, and not already
/// within [`DEFAULT`], as that multiple; returns them, the joints' in file order, then the inertials'.
pub fn snap_angles(urdf: &mut Urdf, tolerance: f64) -> Vec<Snapped> {
    let mut snapped = Vec::new();
    if tolerance <= DEFAULT {
        return snapped;
    }
    for joint in &mut urdf.joints {
        let element = format!("joint \"{}\"", joint.name);
        snap_origin(&mut joint.origin, &element, tolerance, &mut snapped);
    }
    for link in &mut urdf.links {
        if let Some(inertial) = &mut link.inertial {
            let element = format!("the <inertial> of link \"{}\"", link.name);
            snap_origin(&mut inertial.origin, &element, tolerance, &mut snapped);
        }
    }
    snapped
}

fn snap_origin(origin: &mut Origin, element: &str, tolerance: f64, out: &mut Vec<Snapped>) {
    for (axis, angle) in origin.rpy.iter_mut().enumerate() {
        let (quarters, moved) = nearest_quarter_turn(*angle);
        // Beyond i64 there is no rounding to speak of; NaN fails every comparison and is left to the checks.
        if !(DEFAULT..=tolerance).contains(&moved) || quarters.abs() > 1e15 {
            continue;
        }
        out.push(Snapped {
            element: element.to_string(),
            pos: origin.pos,
            axis,
            written: *angle,
            quarters: quarters as i64,
        });
        *angle = quarters * FRAC_PI_2;
    }
}

#[cfg(test)]
// The approximations of π/2 and π that files write are what is tested.
#[allow(clippy::approx_constant)]
mod tests {
    use super::*;

    fn urdf(rpy: &str) -> Urdf {
        let text = format!(
            r#"<robot name="r">
  <link name="base"/>
  <link name="arm"><inertial><origin rpy="{rpy}"/><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1" rpy="{rpy}"/><axis xyz="0 0 1"/></joint>
</robot>"#
        );
        crate::urdf::parse("r.urdf", &text).unwrap()
    }

    /// The Gen3's `1.5708`, `-1.5708` and `3.1416` are taken as π/2, −π/2 and π at 1e-4 rad, in joints and
    /// inertials alike; `1.57` (8e-4 off) and an angle that is no quarter turn are kept.
    #[test]
    fn angles_within_the_tolerance_are_taken_as_quarter_turns() {
        let mut u = urdf("1.5708 -1.5708 3.1416");
        let snapped = snap_angles(&mut u, 1e-4);
        assert_eq!(snapped.len(), 6);
        let exact = [FRAC_PI_2, -FRAC_PI_2, std::f64::consts::PI];
        assert_eq!(u.joints[0].origin.rpy, exact);
        assert_eq!(u.links[1].inertial.as_ref().unwrap().origin.rpy, exact);
        assert_eq!(snapped[0].element, "joint \"j\"");
        assert_eq!(snapped[3].element, "the <inertial> of link \"arm\"");
        assert_eq!(
            snapped[2].to_string(),
            "joint \"j\" (line 6) rpy yaw 3.1416 as π, moved 7.3e-6 rad"
        );
        let mut kept = urdf("1.57 0.3 -3.1416");
        let snapped = snap_angles(&mut kept, 1e-4);
        assert_eq!(
            kept.joints[0].origin.rpy,
            [1.57, 0.3, -std::f64::consts::PI]
        );
        assert_eq!(snapped.len(), 2);
        assert_eq!(snapped[0].quarters, -2);
    }

    /// Without the option nothing moves, and angles the chain snaps on its own (within 1e-11) are not listed.
    #[test]
    fn the_default_changes_nothing() {
        let mut u = urdf("1.5708 1.57079632679 0");
        let before = u.clone();
        assert!(snap_angles(&mut u, DEFAULT).is_empty());
        assert_eq!(u, before);
        let snapped = snap_angles(&mut u, 1e-4);
        assert_eq!(snapped.len(), 2, "{snapped:?}");
        assert!(snapped.iter().all(|s| s.written == 1.5708));
    }

    /// Fixed joints are snapped like moving ones (their rotations are lumped into constants), and turns
    /// past a half are named as multiples.
    #[test]
    fn fixed_joints_and_three_quarter_turns() {
        let text = r#"<robot name="r"><link name="a"/><link name="b"/>
  <joint name="f" type="fixed"><parent link="a"/><child link="b"/><origin rpy="0 4.7124 -6.2832"/></joint>
</robot>"#;
        let mut u = crate::urdf::parse("r.urdf", text).unwrap();
        let snapped = snap_angles(&mut u, 1e-4);
        let shown: Vec<String> = snapped.iter().map(|s| s.to_string()).collect();
        assert_eq!(
            shown,
            [
                "joint \"f\" (line 2) rpy pitch 4.7124 as 3π/2, moved 1.1e-5 rad",
                "joint \"f\" (line 2) rpy yaw -6.2832 as -2π, moved 1.5e-5 rad",
            ]
        );
    }

    /// A library caller's tolerance is held to the same range as the derive's and the CLI's; an error in
    /// the file quotes its angles as written, not as snapped.
    #[test]
    fn load_refuses_a_bad_tolerance_and_reports_the_file_as_written() {
        let text = r#"<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <origin xyz="NaN 0 0" rpy="1.5708 0 0"/></joint>
</robot>"#;
        let options = |snap_angles| crate::Options {
            snap_angles,
            ..Default::default()
        };
        let e = crate::load("r.urdf", text, &options(0.5)).err().unwrap();
        assert!(
            e.to_string()
                .starts_with("r.urdf:1:1: snap_angles: expected a tolerance"),
            "{e}"
        );
        let e = crate::load("r.urdf", text, &options(1e-4)).err().unwrap();
        assert!(e.to_string().contains("rpy=[1.5708, 0.0, 0.0]"), "{e}");
    }

    #[test]
    fn tolerances_out_of_range_are_refused() {
        for good in [1e-4, DEFAULT, MAX] {
            assert_eq!(check_tolerance(good), None);
        }
        for bad in [0.0, -1e-4, 0.02, f64::NAN, f64::INFINITY] {
            let message = check_tolerance(bad).unwrap();
            let want = "expected a tolerance in radians from 1e-11 (what is taken without the option) to 0.01";
            assert!(message.starts_with(want), "{message}");
            assert!(message.ends_with(&format!("found {bad}")), "{message}");
        }
    }
}
