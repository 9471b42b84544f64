//! The opt-in `lock`: joints held still at q = 0, between parsing and checks.
//!
//! Each locked joint is taken as a fixed joint at its `<origin>`, so that the links beyond it are lumped
//! into the body it hangs from, as Pinocchio's `buildReducedModel` does at the zero configuration. What it
//! is for: a gripper whose second finger `<mimic>`s the first (the fingers of most arms' URDFs: the ARX5,
//! the Piper, the Panda's hand), the branches of a tree around the chain one wants (a mobile base's wheels,
//! a head, the other arm), or a joint a task never moves. The `@generated` header and the type's rustdoc
//! list the joints so held: the robot as its user stated it, not as written.

use std::fmt;

use crate::diag::{Diagnostic, Diagnostics, Pos};
use crate::urdf::near_miss::near_miss;
use crate::urdf::{JointKind, Urdf};

/// A joint held still.
#[derive(Clone, Debug, PartialEq)]
pub struct Locked {
    /// Its name.
    pub joint: String,
    /// Where it is.
    pub pos: Pos,
}

impl fmt::Display for Locked {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "joint {:?} (line {}) held at 0",
            self.joint, self.pos.line
        )
    }
}

/// Takes every joint named in `names` as fixed. A name that is no joint of the file is an error, naming
/// the option and, where one is close, the joint meant: a lock that silently locks nothing leaves the
/// robot moving where its user thinks it still. A joint named twice, or fixed already, is held once.
pub fn lock_joints(
    file: &str,
    urdf: &mut Urdf,
    names: &[String],
) -> Result<Vec<Locked>, Diagnostics> {
    let mut errors = Vec::new();
    for name in names {
        if !urdf.joints.iter().any(|j| &j.name == name) {
            let joints: Vec<&str> = urdf.joints.iter().map(|j| j.name.as_str()).collect();
            let hint = match near_miss(name, &joints) {
                Some(meant) => format!("; did you mean {meant:?}?"),
                None => String::new(),
            };
            errors.push(Diagnostic {
                file: file.into(),
                pos: Pos { line: 1, col: 1 },
                message: format!("lock: robot {:?} has no joint {name:?}{hint}", urdf.robot),
            });
        }
    }
    if !errors.is_empty() {
        return Err(Diagnostics(errors));
    }
    let mut locked = Vec::new();
    for joint in urdf.joints.iter_mut().filter(|j| names.contains(&j.name)) {
        if joint.kind != JointKind::Fixed {
            joint.kind = JointKind::Fixed;
            locked.push(Locked {
                joint: joint.name.clone(),
                pos: joint.pos,
            });
        }
    }
    Ok(locked)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ARM: &str = r#"<robot name="r">
  <link name="a"/>
  <joint name="shoulder" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <link name="b"/>
  <joint name="finger" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/></joint>
  <link name="c"/>
  <joint name="flange" type="fixed"><parent link="b"/><child link="d"/></joint>
  <link name="d"/>
</robot>"#;

    fn lock(names: &[&str]) -> (Urdf, Result<Vec<Locked>, Diagnostics>) {
        let mut urdf = crate::urdf::parse("r.urdf", ARM).unwrap();
        let names: Vec<String> = names.iter().map(|s| s.to_string()).collect();
        let locked = lock_joints("r.urdf", &mut urdf, &names);
        (urdf, locked)
    }

    #[test]
    fn a_locked_joint_is_fixed_and_listed() {
        let (urdf, locked) = lock(&["finger", "flange", "finger"]);
        let locked = locked.unwrap();
        assert_eq!(locked.len(), 1, "{locked:?}");
        assert_eq!(locked[0].to_string(), "joint \"finger\" (line 5) held at 0");
        let kind = |n: &str| urdf.joints.iter().find(|j| j.name == n).unwrap().kind;
        assert_eq!(kind("finger"), JointKind::Fixed);
        assert_eq!(kind("shoulder"), JointKind::Revolute);
    }

    #[test]
    fn a_name_that_is_no_joint_is_an_error_naming_the_one_meant() {
        let (_, locked) = lock(&["fingr", "elbow"]);
        let e = locked.unwrap_err().to_string();
        assert!(
            e.contains(
                "r.urdf:1:1: lock: robot \"r\" has no joint \"fingr\"; did you mean \"finger\"?"
            ),
            "{e}"
        );
        assert!(e.contains("has no joint \"elbow\""), "{e}");
    }
}
