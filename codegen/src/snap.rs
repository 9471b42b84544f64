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
//! [`crate::chain::rpy_matrix`] takes the angles within it exactly, as it always does. The angles kept near
//! quarter turns ([`NearTurns`]) are named instead, with the tolerance that would take them, so that the user
//! learns of the option. The derive's expansion carries no comments: the same lists are the doc of the type's
//! inherent impl, which rustdoc shows.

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

impl Snapped {
    /// The quarter turn it is taken as, named: `π/2`, `-π`, `3π/2`.
    fn turn(&self) -> String {
        match self.quarters {
            0 => "0".to_string(),
            1 => "π/2".to_string(),
            -1 => "-π/2".to_string(),
            2 => "π".to_string(),
            -2 => "-π".to_string(),
            k if k % 2 == 0 => format!("{}π", k / 2),
            k => format!("{k}π/2"),
        }
    }

    /// The element, line and angle: `joint "j" (line 6) rpy yaw 3.1416`.
    fn angle(&self) -> String {
        let name = ["roll", "pitch", "yaw"][self.axis];
        format!(
            "{} (line {}) rpy {name} {}",
            self.element, self.pos.line, self.written
        )
    }
}

impl fmt::Display for Snapped {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} as {}, moved {:.1e} rad",
            self.angle(),
            self.turn(),
            self.moved()
        )
    }
}

/// The angles a file writes near quarter turns that the generator keeps as written: past [`DEFAULT`] and
/// within [`MAX`], not taken by `snap_angles` (its tolerance too small, or no option). Each makes the
/// rotations through it dense, where a quarter turn permutes axes: the Kinova Gen3's `1.5708` gives its
/// terms 1.3–1.9 × the operations of the same arm with its quarter turns exact. The `@generated` header and
/// the type's rustdoc name them and the tolerance that would take them, so that a user whose file rounds
/// π/2 learns of the option; whether the digits meant π/2 is the user's to say, so nothing is taken.
#[derive(Clone, Debug, PartialEq)]
pub struct NearTurns {
    /// How many angles, the joints' and the inertials'.
    pub count: usize,
    /// The one furthest from its quarter turn (the first such in file order).
    pub furthest: Snapped,
}

impl NearTurns {
    /// The smallest power of ten that takes them all, as `snap_angles` would be written: `1e-5` for the
    /// Gen3's 7.3e-6 rad.
    pub fn tolerance(&self) -> String {
        let moved = self.furthest.moved();
        let power = |exponent: i32| {
            let exponent = exponent.clamp(DEFAULT.log10() as i32, MAX.log10() as i32);
            (exponent, format!("1e{exponent}"))
        };
        let (exponent, written) = power(moved.log10().ceil() as i32);
        // `log10` may round a distance just past a power of ten down onto it.
        match written.parse::<f64>() {
            Ok(t) if t < moved => power(exponent + 1).1,
            _ => written,
        }
    }
}

impl fmt::Display for NearTurns {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (kept, which) = match self.count {
            1 => ("1 angle near a quarter turn is".to_string(), ""),
            n => (
                format!("{n} angles near quarter turns are"),
                "the furthest ",
            ),
        };
        write!(
            f,
            "{kept} kept as written (as Pinocchio reads them), {which}{}, {:.1e} rad from {}",
            self.furthest.angle(),
            self.furthest.moved(),
            self.furthest.turn()
        )
    }
}

/// The angles of `urdf` kept near quarter turns ([`NearTurns`]), if any: call it after [`snap_angles`],
/// whose angles are then exact.
pub fn near_quarter_turns(urdf: &Urdf) -> Option<NearTurns> {
    let mut near = Vec::new();
    for joint in &urdf.joints {
        let element = || format!("joint \"{}\"", joint.name);
        near_in(&joint.origin, element, &mut near);
    }
    for link in &urdf.links {
        if let Some(inertial) = &link.inertial {
            let element = || format!("the <inertial> of link \"{}\"", link.name);
            near_in(&inertial.origin, element, &mut near);
        }
    }
    let count = near.len();
    // The first of the furthest: `max_by` would keep the last of equals.
    let furthest = near
        .into_iter()
        .reduce(|a, b| if b.moved() > a.moved() { b } else { a })?;
    Some(NearTurns { count, furthest })
}

fn near_in(origin: &Origin, element: impl Fn() -> String, out: &mut Vec<Snapped>) {
    for (axis, &angle) in origin.rpy.iter().enumerate() {
        if let Some(quarters) = quarter_turn_within(angle, MAX) {
            out.push(Snapped {
                element: element(),
                pos: origin.pos,
                axis,
                written: angle,
                quarters,
            });
        }
    }
}

/// The multiple of π/2 that `angle` is within `tolerance` of but not within [`DEFAULT`] (which the chain
/// takes exactly on its own), if any.
fn quarter_turn_within(angle: f64, tolerance: f64) -> Option<i64> {
    let (quarters, moved) = nearest_quarter_turn(angle);
    // Beyond i64 there is no rounding to speak of; NaN fails every comparison and is left to the checks.
    ((DEFAULT..=tolerance).contains(&moved) && quarters.abs() <= 1e15).then_some(quarters as i64)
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
        let Some(quarters) = quarter_turn_within(*angle, tolerance) else {
            continue;
        };
        out.push(Snapped {
            element: element.to_string(),
            pos: origin.pos,
            axis,
            written: *angle,
            quarters,
        });
        *angle = quarters as f64 * FRAC_PI_2;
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

    /// Angles kept near quarter turns are counted, the furthest named with the tolerance that takes them
    /// all; once taken by `snap_angles` they are exact and no longer near, and angles within [`DEFAULT`],
    /// past [`MAX`] or no quarter turn are not counted.
    #[test]
    fn angles_kept_near_quarter_turns_are_named_with_the_tolerance_that_takes_them() {
        let u = urdf("1.5708 -1.5708 3.1416");
        let near = near_quarter_turns(&u).unwrap();
        assert_eq!(near.count, 6);
        assert_eq!(near.tolerance(), "1e-5");
        assert_eq!(
            near.to_string(),
            "6 angles near quarter turns are kept as written (as Pinocchio reads them), the furthest \
             joint \"j\" (line 6) rpy yaw 3.1416, 7.3e-6 rad from π"
        );
        let mut snapped = u.clone();
        snap_angles(&mut snapped, 1e-4);
        assert_eq!(near_quarter_turns(&snapped), None);
        // 3.7e-6 taken, 7.3e-6 kept.
        let mut partly = u.clone();
        snap_angles(&mut partly, 5e-6);
        let near = near_quarter_turns(&partly).unwrap();
        assert_eq!((near.count, near.furthest.axis), (2, 2));
        assert_eq!(
            near_quarter_turns(&urdf("1.57079632679 0.3 0")),
            None,
            "within 1e-11, or no quarter turn"
        );
        assert_eq!(near_quarter_turns(&urdf("1.5908 0 0")), None, "past 1e-2");
        let one = near_quarter_turns(&urdf("0 1.57 0")).unwrap();
        assert_eq!(one.count, 2, "the joint's and the inertial's");
        assert_eq!(one.tolerance(), "1e-3");
        // Just past a power of ten, the next one.
        let just_past =
            near_quarter_turns(&urdf(&format!("{} 0 0", FRAC_PI_2 + 1.000_000_1e-5))).unwrap();
        assert_eq!(just_past.tolerance(), "1e-4");
        let ten_digits = near_quarter_turns(&urdf("3.141592654 0 0")).unwrap();
        assert_eq!(ten_digits.tolerance(), "1e-9");
        assert!(
            ten_digits.to_string().ends_with("4.1e-10 rad from π"),
            "{ten_digits}"
        );
    }

    /// The header says which angles were kept near quarter turns and what would take them; with the
    /// option, it lists what was taken instead.
    #[test]
    fn the_header_names_the_angles_kept_near_quarter_turns() {
        let text = r#"<robot name="r"><link name="a"/>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/></inertial></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <origin xyz="0 0 0.1" rpy="1.5708 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"#;
        let header = |snap_angles| {
            let options = crate::Options {
                snap_angles,
                ..Default::default()
            };
            let model = crate::load("r.urdf", text, &options).unwrap();
            crate::header("r.urdf", &model, "R")
        };
        let kept = header(DEFAULT);
        assert!(
            kept.contains(
                "// 1 angle near a quarter turn is kept as written (as Pinocchio reads them), joint \"j\" \
                 (line 4) rpy roll 1.5708, 3.7e-6 rad from π/2: if they mean quarter turns, \
                 `snap_angles = 1e-5` (`--snap-angles 1e-5`) takes them so"
            ),
            "{kept}"
        );
        let taken = header(1e-4);
        assert!(!taken.contains("kept as written"), "{taken}");
        assert!(
            taken.contains("rpy roll 1.5708 as π/2, moved 3.7e-6 rad"),
            "{taken}"
        );
    }

    /// The tolerance the hint names takes every angle it counts, and the code then has fewer operations:
    /// three joints turned by `1.5708` about alternate axes, as the Gen3's are.
    #[test]
    fn the_tolerance_named_takes_every_angle_and_saves_operations() {
        let link = |name: &str| {
            format!(
                r#"<link name="{name}"><inertial><origin xyz="0.01 0.02 0.1"/><mass value="1"/>
    <inertia ixx="0.2" ixy="0.01" ixz="0.02" iyy="0.25" iyz="0.03" izz="0.3"/></inertial></link>"#
            )
        };
        let joint = |name: &str, parent: &str, child: &str, roll: &str| {
            format!(
                r#"<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>
    <origin xyz="0 0.005 0.2" rpy="{roll} 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>"#
            )
        };
        let text = format!(
            "<robot name=\"r\"><link name=\"base\"/>{}{}{}{}{}{}</robot>",
            link("a"),
            link("b"),
            link("c"),
            joint("j1", "base", "a", "0"),
            joint("j2", "a", "b", "1.5708"),
            joint("j3", "b", "c", "-1.5708"),
        );
        let model = |snap_angles| {
            let options = crate::Options {
                snap_angles,
                ..Default::default()
            };
            crate::load("r.urdf", &text, &options).unwrap()
        };
        let written = model(DEFAULT);
        let near = written.chain.near_turns.clone().unwrap();
        assert_eq!(near.count, 2);
        let snapped = model(near.tolerance().parse().unwrap());
        assert_eq!(snapped.chain.snapped.len(), near.count);
        assert_eq!(snapped.chain.near_turns, None);
        assert!(
            snapped.code_ops() < written.code_ops(),
            "{} against {}",
            snapped.code_ops(),
            written.code_ops()
        );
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
