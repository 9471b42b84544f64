//! The opt-in `lock` and `tip`: joints held still, between parsing and checks.
//!
//! Each locked joint is taken as a fixed joint at its `<origin>` followed by its motion to the coordinate it
//! is held at (0 unless given: a torso at its working height, a gripper half open), so that the links
//! beyond it are lumped into the body it hangs from, as Pinocchio's `buildReducedModel` does at its
//! reference configuration. What it
//! is for: a gripper whose second finger `<mimic>`s the first (the fingers of most arms' URDFs: the ARX5,
//! the Piper, the Panda's hand), the branches of a tree around the chain one wants (a mobile base's wheels,
//! a head, the other arm), or a joint a task never moves. `tip` names the link a chain ends at and locks
//! every joint off the path from the root to it, as KDL's `Tree::getChain` picks a chain out of a tree: an
//! arm of a humanoid or of a mobile manipulator without listing the forty joints around it. The
//! `@generated` header and the type's rustdoc list the joints so held: the robot as its user stated it, not
//! as written.

use std::collections::{HashMap, HashSet};
use std::fmt;

use crate::diag::{Diagnostic, Diagnostics, Pos};
use crate::urdf::near_miss::near_miss;
use crate::urdf::{JointKind, Mimic, Urdf};

/// A joint to hold still, as the user names it: `lock`'s entry.
#[derive(Clone, Debug, PartialEq)]
pub struct Lock {
    /// The joint's name.
    pub joint: String,
    /// The coordinate it is held at: rad for a revolute or continuous joint, m for a prismatic one.
    pub at: f64,
}

impl Lock {
    /// `joint` held at q = 0.
    pub fn at_zero(joint: impl Into<String>) -> Lock {
        Lock {
            joint: joint.into(),
            at: 0.0,
        }
    }
}

/// A joint held still.
#[derive(Clone, Debug, PartialEq)]
pub struct Locked {
    /// Its name.
    pub joint: String,
    /// Where it is.
    pub pos: Pos,
    /// The coordinate it is held at, rad or m.
    pub at: f64,
    /// Why it is held.
    pub why: Why,
}

/// Why a joint is held still.
#[derive(Clone, Debug, PartialEq)]
pub enum Why {
    /// `lock` names it.
    Named,
    /// It is off the chain to `tip`'s link, named here.
    OffChain(String),
    /// Its `<mimic>` follows this joint, which is held: it is held where the coupling puts it.
    Following(String),
}

impl fmt::Display for Locked {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "joint {:?} (line {}) held at {}",
            self.joint, self.pos.line, self.at
        )?;
        match &self.why {
            Why::Named => Ok(()),
            Why::OffChain(tip) => write!(f, ", off the chain to link {tip:?} (`tip`)"),
            Why::Following(leader) => write!(f, ", following joint {leader:?} by its <mimic>"),
        }
    }
}

/// Takes every joint named in `locks`, where `tip` names a link every joint off the path from the root to
/// it (at 0), and every joint whose `<mimic>` follows one of those (where the coupling puts it,
/// `follow_mimics`), as fixed. A name that is no joint (or link) of the file is an error, naming the option and,
/// where one is close, the one meant: a lock that silently locks nothing leaves the robot moving where its
/// user thinks it still. So is a coordinate that cannot be held (`check_hold`). A joint named twice at
/// the same coordinate, or fixed already and held at 0, is held once.
pub fn lock_joints(
    file: &str,
    urdf: &mut Urdf,
    locks: &[Lock],
    tip: Option<&str>,
) -> Result<Vec<Locked>, Diagnostics> {
    let mut errors: Vec<Diagnostic> = Vec::new();
    for message in locks
        .iter()
        .filter_map(|lock| check_hold(urdf, locks, lock))
    {
        let error = at_start(file, message);
        if !errors.contains(&error) {
            errors.push(error);
        }
    }
    let off_chain = match tip {
        Some(tip) => off_chain(file, urdf, tip).unwrap_or_else(|e| {
            errors.push(e);
            HashSet::new()
        }),
        None => HashSet::new(),
    };
    let mut holds = first_holds(urdf, locks, tip.zip(Some(&off_chain)));
    errors.extend(
        follow_mimics(urdf, &mut holds)
            .into_iter()
            .map(|m| at_start(file, m)),
    );
    if !errors.is_empty() {
        return Err(Diagnostics(errors));
    }
    Ok(hold(urdf, holds))
}

/// Each joint's hold before the `<mimic>`s are followed: where `lock` names it, at its coordinate; off the
/// chain to the tip (`(tip, off_chain)`), at 0; else none.
fn first_holds(
    urdf: &Urdf,
    locks: &[Lock],
    tip: Option<(&str, &HashSet<usize>)>,
) -> Vec<Option<(f64, Why)>> {
    let hold = |(k, joint): (usize, &crate::urdf::Joint)| match (
        locks.iter().find(|l| l.joint == joint.name),
        tip,
    ) {
        (Some(lock), _) => Some((lock.at, Why::Named)),
        (None, Some((tip, off))) if off.contains(&k) => Some((0.0, Why::OffChain(tip.into()))),
        _ => None,
    };
    urdf.joints.iter().enumerate().map(hold).collect()
}

/// Makes each moving joint with a hold fixed, remembering its type and coordinate for the chain, and lists
/// them in file order.
fn hold(urdf: &mut Urdf, holds: Vec<Option<(f64, Why)>>) -> Vec<Locked> {
    let mut locked = Vec::new();
    for (joint, hold) in urdf.joints.iter_mut().zip(holds) {
        let Some((at, why)) = hold else { continue };
        if joint.kind == JointKind::Fixed {
            continue;
        }
        joint.held = Some((joint.kind, at));
        joint.kind = JointKind::Fixed;
        locked.push(Locked {
            joint: joint.name.clone(),
            pos: joint.pos,
            at,
            why,
        });
    }
    locked
}

/// Holds every moving joint that `<mimic>`s a held one where the coupling puts it (q = multiplier ·
/// q_held + offset) unless `lock` names it (its user's coordinate stands): holding a gripper's driving
/// finger holds the fingers that follow it, and off the chain to a tip each follower sits where its
/// leader's 0 puts it. A follower of a follower is reached by passes (at most one a joint). The errors: a
/// `<mimic>` whose multiplier or offset is not a number, where it is so read.
fn follow_mimics(urdf: &Urdf, holds: &mut [Option<(f64, Why)>]) -> Vec<String> {
    let index: HashMap<&str, usize> = urdf
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| (j.name.as_str(), k))
        .collect();
    let mut errors = Vec::new();
    for _pass in 0..urdf.joints.len() {
        let mut changed = false;
        for (k, joint) in urdf.joints.iter().enumerate() {
            let Some(Mimic {
                joint: Some(leader),
                multiplier,
                offset,
                pos,
            }) = &joint.mimic
            else {
                continue;
            };
            let held_leader = index.get(leader.as_str()).and_then(|&l| holds[l].as_ref());
            let (Some((at_leader, _)), false) =
                (held_leader, matches!(holds[k], Some((_, Why::Named))))
            else {
                continue;
            };
            let at = multiplier * at_leader + offset;
            if !at.is_finite() {
                let e = format!(
                    "lock: joint {:?} follows joint {leader:?} by its <mimic> (line {}), whose multiplier and offset must be numbers to hold it there; name it in lock to hold it yourself",
                    joint.name, pos.line
                );
                if !errors.contains(&e) {
                    errors.push(e);
                }
                continue;
            }
            let hold = Some((at, Why::Following(leader.clone())));
            if holds[k] != hold {
                holds[k] = hold;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    errors
}

/// What is wrong with holding `lock.joint` at `lock.at`, if anything: the joint must be in the file (the
/// one meant is named where one is close); the coordinate must be a finite number, the same wherever the
/// joint is named, and, where one is given, within the travel of the joint's `<limit>` (a lift held at 2 m
/// of its 0.86 is a slip of the user's, not a pose of the robot's; a name alone is held at 0 as before,
/// wherever its limits are, the meaning `lock` has always had); a fixed joint has no coordinate but 0; and
/// a joint held elsewhere than 0 needs an axis to move along (the checks, which see it fixed, no longer look
/// at its axis).
fn check_hold(urdf: &Urdf, locks: &[Lock], lock: &Lock) -> Option<String> {
    let name = &lock.joint;
    let Some(joint) = urdf.joints.iter().find(|j| &j.name == name) else {
        let hint = did_you_mean(name, urdf.joints.iter().map(|j| j.name.as_str()));
        return Some(format!(
            "lock: robot {:?} has no joint {name:?}{hint}",
            urdf.robot
        ));
    };
    if !lock.at.is_finite() {
        return Some(format!(
            "lock: joint {name:?} held at {}: expected a finite coordinate",
            lock.at
        ));
    }
    let mut ats = locks.iter().filter(|l| &l.joint == name).map(|l| l.at);
    let first = ats.next().unwrap_or(lock.at);
    if let Some(other) = ats.find(|&at| at != first && !(at.is_nan() && first.is_nan())) {
        return Some(format!(
            "lock: joint {name:?} is held at {first} and at {other}: expected one coordinate"
        ));
    }
    let axis = joint.axis.0;
    if lock.at != 0.0 && joint.kind == JointKind::Fixed {
        return Some(format!(
            "lock: joint {name:?} is fixed: it has no coordinate to hold at {}",
            lock.at
        ));
    }
    let limited = matches!(joint.kind, JointKind::Revolute | JointKind::Prismatic);
    if let (true, Some((lower, upper, at))) = (limited, joint.limit) {
        if lock.at != 0.0 && lower <= upper && !(lower..=upper).contains(&lock.at) {
            return Some(format!(
                "lock: joint {name:?} held at {} is outside its <limit> (line {}), from {lower} to {upper}",
                lock.at, at.line
            ));
        }
    }
    if lock.at != 0.0 && (axis.iter().all(|&x| x == 0.0) || !axis.iter().all(|x| x.is_finite())) {
        return Some(format!(
            "lock: joint {name:?} has axis {axis:?}: expected a direction to hold it at {} along",
            lock.at
        ));
    }
    None
}

/// The indices of the joints off the path from the root to link `tip`: every joint of another branch and
/// every joint beyond `tip`. The walk goes up from `tip` through the joints whose child each link is, and
/// stops at a link it has seen, so that a cycle, which the checks report later, cannot hold it.
fn off_chain(file: &str, urdf: &Urdf, tip: &str) -> Result<HashSet<usize>, Diagnostic> {
    if !urdf.links.iter().any(|l| l.name == tip) {
        let hint = did_you_mean(tip, urdf.links.iter().map(|l| l.name.as_str()));
        return Err(at_start(
            file,
            format!("tip: robot {:?} has no link {tip:?}{hint}", urdf.robot),
        ));
    }
    let mut parent_joint: HashMap<&str, usize> = HashMap::new();
    for (k, j) in urdf.joints.iter().enumerate() {
        parent_joint.entry(j.child.0.as_str()).or_insert(k);
    }
    let mut on_path = HashSet::new();
    let mut seen = HashSet::new();
    let mut link = tip;
    while let Some(&k) = parent_joint.get(link) {
        if !seen.insert(link) {
            break;
        }
        on_path.insert(k);
        link = urdf.joints[k].parent.0.as_str();
    }
    Ok((0..urdf.joints.len())
        .filter(|k| !on_path.contains(k))
        .collect())
}

/// `; did you mean "…"?` where one of `names` is close to `name`, else nothing.
pub(crate) fn did_you_mean<'n>(name: &str, names: impl Iterator<Item = &'n str>) -> String {
    match near_miss(name, &names.collect::<Vec<_>>()) {
        Some(meant) => format!("; did you mean {meant:?}?"),
        None => String::new(),
    }
}

/// An error of an option, not of a place in the file: reported at its start.
fn at_start(file: &str, message: String) -> Diagnostic {
    Diagnostic {
        file: file.into(),
        pos: Pos { line: 1, col: 1 },
        message,
    }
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
  <joint name="elbow_x" type="revolute"><parent link="d"/><child link="e"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="e"/>
</robot>"#;

    fn lock(names: &[&str]) -> (Urdf, Result<Vec<Locked>, Diagnostics>) {
        let mut urdf = crate::urdf::parse("r.urdf", ARM).unwrap();
        let locks: Vec<Lock> = names.iter().map(|&s| Lock::at_zero(s)).collect();
        let locked = lock_joints("r.urdf", &mut urdf, &locks, None);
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

    /// A coordinate given is kept with the joint's type before, for the chain to move its child by; the
    /// holds that cannot be are refused, each once: a fixed joint away from 0, a coordinate not finite, a
    /// joint held at two, a coordinate past the joint's `<limit>`.
    #[test]
    fn a_joint_is_held_at_its_coordinate_or_refused() {
        let mut urdf = crate::urdf::parse("r.urdf", ARM).unwrap();
        let at = |joint: &str, at: f64| Lock {
            joint: joint.into(),
            at,
        };
        let locked = lock_joints("r.urdf", &mut urdf, &[at("finger", 0.02)], None).unwrap();
        assert_eq!(
            locked[0].to_string(),
            "joint \"finger\" (line 5) held at 0.02"
        );
        let finger = urdf.joints.iter().find(|j| j.name == "finger").unwrap();
        assert_eq!(finger.held, Some((JointKind::Prismatic, 0.02)));
        let mut urdf = crate::urdf::parse("r.urdf", ARM).unwrap();
        let locks = [
            at("flange", 0.1),
            at("shoulder", f64::NAN),
            at("finger", 0.01),
            at("finger", 0.03),
            at("shoulder", 0.5),
            at("elbow_x", 4.0),
        ];
        let e = lock_joints("r.urdf", &mut urdf, &locks, None).unwrap_err();
        let messages: Vec<&str> = e.0.iter().map(|d| d.message.as_str()).collect();
        assert_eq!(
            messages,
            [
                "lock: joint \"flange\" is fixed: it has no coordinate to hold at 0.1",
                "lock: joint \"shoulder\" held at NaN: expected a finite coordinate",
                "lock: joint \"finger\" is held at 0.01 and at 0.03: expected one coordinate",
                "lock: joint \"shoulder\" is held at NaN and at 0.5: expected one coordinate",
                "lock: joint \"elbow_x\" held at 4 is outside its <limit> (line 10), from -3 to 3",
            ]
        );
    }
}
