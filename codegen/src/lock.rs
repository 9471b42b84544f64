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
//! as written. `root` names the link a chain starts at and locks every joint above it, as MoveIt's
//! `<chain base_link tip_link>` groups and KDL's `getChain(root, tip)` take a chain between two links: the
//! torso-mounted arm of a humanoid without its waist.

use std::collections::{HashMap, HashSet};
use std::fmt;

use crate::diag::{number, Diagnostic, Diagnostics, Pos};
use crate::urdf::near_miss::near_misses;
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
    /// The joint its `<mimic>` follows, where that one moves on the chain: the robot moves this joint with
    /// it, the model holds it (off the chain to `tip`, outside or above `root`, as Pinocchio's reduced model
    /// holds it, or where `lock` names it).
    pub leader_moves: Option<String>,
}

/// Why a joint is held still.
#[derive(Clone, Debug, PartialEq)]
pub enum Why {
    /// `lock` names it.
    Named,
    /// It is off the chain to `tip`'s link, named here.
    OffChain(String),
    /// It is on the path from the file's root to `root`'s link, named here: above the chain.
    AboveRoot(String),
    /// It hangs outside the subtree of `root`'s link, named here (no `tip` given).
    OutsideRoot(String),
    /// Its `<mimic>` follows this joint, which is held: it is held where the coupling puts it.
    Following(String),
}

impl fmt::Display for Locked {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "joint {:?} (line {}) held at {}",
            self.joint,
            self.pos.line,
            number(self.at)
        )?;
        match &self.why {
            Why::Named => Ok(()),
            Why::OffChain(tip) => write!(f, ", off the chain to link {tip:?} (`tip`)"),
            Why::AboveRoot(root) => write!(f, ", above the chain's root link {root:?} (`root`)"),
            Why::OutsideRoot(root) => {
                write!(f, ", outside the subtree of link {root:?} (`root`)")
            }
            Why::Following(leader) => write!(f, ", following joint {leader:?} by its <mimic>"),
        }?;
        match &self.leader_moves {
            Some(leader) => write!(
                f,
                "; its <mimic> follows joint {leader:?}, which moves: the robot moves this joint with it, this model holds it"
            ),
            None => Ok(()),
        }
    }
}

/// Takes every joint named in `locks`, where `tip` names a link every joint off the path from the root to
/// it, where `root` names a link every joint on the path to it and (without `tip`) outside its subtree (all
/// at 0, `held_by_ends`), and every joint whose `<mimic>` follows one of those (where the coupling puts it,
/// `follow_mimics`), as fixed. A name that is no joint (or link) of the file is an error, naming the option and,
/// where one is close, the one meant: a lock that silently locks nothing leaves the robot moving where its
/// user thinks it still. So is a coordinate that cannot be held (`check_hold`). A joint named twice at
/// the same coordinate, or fixed already and held at 0, is held once.
pub fn lock_joints(
    file: &str,
    urdf: &mut Urdf,
    locks: &[Lock],
    tip: Option<&str>,
    root: Option<&str>,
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
    let ends = held_by_ends(file, urdf, tip, root).unwrap_or_else(|e| {
        errors.extend(e);
        HashMap::new()
    });
    let mut holds = first_holds(urdf, locks, &ends);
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

/// Each joint's hold before the `<mimic>`s are followed: where `lock` names it, at its coordinate; where the
/// chain's ends leave it out (`ends`), at 0; else none.
fn first_holds(urdf: &Urdf, locks: &[Lock], ends: &HashMap<usize, Why>) -> Vec<Option<(f64, Why)>> {
    let hold = |(k, joint): (usize, &crate::urdf::Joint)| match (
        locks.iter().find(|l| l.joint == joint.name),
        ends.get(&k),
    ) {
        (Some(lock), _) => Some((lock.at, Why::Named)),
        (None, Some(why)) => Some((0.0, why.clone())),
        (None, None) => None,
    };
    urdf.joints.iter().enumerate().map(hold).collect()
}

/// Makes each moving joint with a hold fixed, remembering its type and coordinate for the chain, and lists
/// them in file order.
fn hold(urdf: &mut Urdf, holds: Vec<Option<(f64, Why)>>) -> Vec<Locked> {
    let moving_leaders = moving_leaders(urdf, &holds);
    let mut locked = Vec::new();
    for ((joint, hold), leader_moves) in urdf.joints.iter_mut().zip(holds).zip(moving_leaders) {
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
            leader_moves,
        });
    }
    locked
}

/// For each joint, the joint its `<mimic>` follows where that one moves (a moving joint the holds leave
/// moving): a follower held (off the chain, or by name) then stays where the robot would move it, which
/// the header says.
fn moving_leaders(urdf: &Urdf, holds: &[Option<(f64, Why)>]) -> Vec<Option<String>> {
    let moves = |name: &str| {
        urdf.joints
            .iter()
            .zip(holds)
            .any(|(j, h)| j.name == name && h.is_none() && j.kind != JointKind::Fixed)
    };
    urdf.joints
        .iter()
        .map(|j| match &j.mimic {
            Some(Mimic {
                joint: Some(leader),
                ..
            }) if moves(leader) => Some(leader.clone()),
            _ => None,
        })
        .collect()
}

/// Holds every moving joint that `<mimic>`s a held one where the coupling puts it (q = multiplier ·
/// q_held + offset) unless `lock` names it (its user's coordinate stands): holding a gripper's driving
/// finger holds the fingers that follow it, and off the chain to a tip each follower sits where its
/// leader's 0 puts it. A follower of a follower is reached by passes (at most one a joint, and one more to
/// see nothing change). The errors: a `<mimic>` whose multiplier or offset is not a number, where it is so
/// read; a coordinate the follower cannot be held at ([`coordinate_problem`]: too large, a floating joint
/// off 0, no axis to move along), which the checks, seeing it fixed, would no longer look at; and a cycle
/// of `<mimic>`s whose offsets move each other at every pass.
fn follow_mimics(urdf: &Urdf, holds: &mut [Option<(f64, Why)>]) -> Vec<String> {
    let index: HashMap<&str, usize> = urdf
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| (j.name.as_str(), k))
        .collect();
    let mut errors = Vec::new();
    for _pass in 0..=urdf.joints.len() {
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
            if let Some(why) = (joint.kind != JointKind::Fixed)
                .then(|| coordinate_problem(joint, at))
                .flatten()
            {
                let e = format!(
                    "lock: joint {:?} follows joint {leader:?} by its <mimic> (line {}) to {}: {why}; name it in lock to hold it yourself",
                    joint.name,
                    pos.line,
                    number(at)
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
            return errors;
        }
    }
    // Passes that still change the holds after one a joint go round a cycle of <mimic>s (each offset
    // moving the next), which puts no joint anywhere.
    errors.push(format!(
        "lock: the <mimic>s of joints {} follow each other round a cycle: expected each to follow a joint that does not follow it back",
        mimic_cycle(urdf, &index).join(", ")
    ));
    errors
}

/// The joints of a cycle of `<mimic>`s, quoted, in the order they follow each other (none where there is
/// no cycle).
fn mimic_cycle(urdf: &Urdf, index: &HashMap<&str, usize>) -> Vec<String> {
    let leader = |k: usize| match &urdf.joints[k].mimic {
        Some(Mimic { joint: Some(l), .. }) => index.get(l.as_str()).copied(),
        _ => None,
    };
    for start in 0..urdf.joints.len() {
        let mut seen = vec![start];
        let mut k = start;
        while let Some(next) = leader(k) {
            if let Some(at) = seen.iter().position(|&j| j == next) {
                return seen[at..]
                    .iter()
                    .map(|&j| format!("{:?}", urdf.joints[j].name))
                    .collect();
            }
            seen.push(next);
            k = next;
        }
    }
    Vec::new()
}

/// What is wrong with holding `joint` at `at` beyond its being finite, if anything: the magnitude every
/// number of a URDF is held to ([`crate::check::MAX_MAGNITUDE`], so that the held pose stays finite); a
/// floating or planar joint has more than one coordinate, so only 0 holds it at its `<origin>`; and a joint
/// held elsewhere than 0 needs an axis to move along.
fn coordinate_problem(joint: &crate::urdf::Joint, at: f64) -> Option<String> {
    let axis = joint.axis.0;
    if at.abs() > crate::check::MAX_MAGNITUDE {
        Some(format!(
            "expected a coordinate of at most {} in magnitude",
            number(crate::check::MAX_MAGNITUDE)
        ))
    } else if at != 0.0 && matches!(joint.kind, JointKind::Floating | JointKind::Planar) {
        Some(
            "a floating or planar joint has more than one coordinate: expected 0, its <origin>"
                .into(),
        )
    } else if at != 0.0 && (axis.iter().all(|&x| x == 0.0) || !axis.iter().all(|x| x.is_finite())) {
        Some(format!(
            "its axis is {axis:?}: expected a direction to move along"
        ))
    } else {
        None
    }
}

/// What is wrong with holding `lock.joint` at `lock.at`, if anything: the joint must be in the file (the
/// one meant is named where one is close); the coordinate must be a finite number, the same wherever the
/// joint is named, and, where one is given, within the travel of the joint's `<limit>` (a lift held at 2 m
/// of its 0.86 is a slip of the user's, not a pose of the robot's; a name alone is held at 0 as before,
/// wherever its limits are, the meaning `lock` has always had); a fixed joint has no coordinate but 0; and
/// the rest is [`coordinate_problem`]'s, which a `<mimic>` follower is held to too (at most 10⁶, a floating
/// joint only at 0, an axis to move along: the checks, which see the joint fixed, no longer look at it).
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
            number(lock.at)
        ));
    }
    let mut ats = locks.iter().filter(|l| &l.joint == name).map(|l| l.at);
    let first = ats.next().unwrap_or(lock.at);
    if let Some(other) = ats.find(|&at| at != first && !(at.is_nan() && first.is_nan())) {
        return Some(format!(
            "lock: joint {name:?} is held at {} and at {}: expected one coordinate",
            number(first),
            number(other)
        ));
    }
    if lock.at != 0.0 && joint.kind == JointKind::Fixed {
        return Some(format!(
            "lock: joint {name:?} is fixed: it has no coordinate to hold at {}",
            number(lock.at)
        ));
    }
    let limited = matches!(joint.kind, JointKind::Revolute | JointKind::Prismatic);
    let travel = joint
        .limit
        .and_then(|l| Some((l.lower?, l.upper?, l.pos)))
        .filter(|_| limited);
    if let Some((lower, upper, at)) = travel {
        if lock.at != 0.0 && lower <= upper && !(lower..=upper).contains(&lock.at) {
            return Some(format!(
                "lock: joint {name:?} held at {} is outside its <limit> (line {}), from {} to {}",
                number(lock.at),
                at.line,
                number(lower),
                number(upper)
            ));
        }
    }
    coordinate_problem(joint, lock.at)
        .map(|why| format!("lock: joint {name:?} held at {}: {why}", number(lock.at)))
}

/// The joints the chain's ends hold, with why: with `tip`, every joint off the path from the file's root to
/// it (another branch, beyond the tip); with `root`, every joint on the path to it (above the chain: the
/// chain starts at that link, fixed where the joints above hold it, in the file's root frame, where gravity
/// and the frames stay) and, without `tip`, every joint outside its subtree. A `root` off the path to `tip`
/// is an error: the chain between them would run down one branch and up another.
fn held_by_ends(
    file: &str,
    urdf: &Urdf,
    tip: Option<&str>,
    root: Option<&str>,
) -> Result<HashMap<usize, Why>, Vec<Diagnostic>> {
    let errors = check_end_links(file, urdf, tip, root);
    if !errors.is_empty() {
        return Err(errors);
    }
    let all = 0..urdf.joints.len();
    let mut held = HashMap::new();
    if let Some(tip) = tip {
        let on_path = path_to(urdf, tip);
        held.extend(
            all.clone()
                .filter(|k| !on_path.contains(k))
                .map(|k| (k, Why::OffChain(tip.into()))),
        );
    }
    let Some(root) = root else { return Ok(held) };
    if tip == Some(root) {
        return Err(vec![at_start(
            file,
            format!(
                "root: link {root:?} is the tip too: a chain from a link to itself has no joint"
            ),
        )]);
    }
    let above = path_to(urdf, root);
    if let Some(tip) = tip {
        if !links_up_from(urdf, tip).contains(&root) {
            return Err(vec![at_start(
                file,
                format!("root: link {root:?} is not on the path from the file's root to the tip {tip:?}: a chain runs from its root down to its tip"),
            )]);
        }
    } else {
        let below = subtree(urdf, root);
        held.extend(
            all.filter(|k| !above.contains(k) && !below.contains(k))
                .map(|k| (k, Why::OutsideRoot(root.into()))),
        );
    }
    held.extend(above.into_iter().map(|k| (k, Why::AboveRoot(root.into()))));
    Ok(held)
}

/// `tip` and `root` name links of the file: a misspelt end would pick another chain, or none. Each that
/// does not is an error naming the one meant, where one is close.
fn check_end_links(
    file: &str,
    urdf: &Urdf,
    tip: Option<&str>,
    root: Option<&str>,
) -> Vec<Diagnostic> {
    let unknown = |what: &str, link: &str| {
        // A joint's name where its child link's was meant says so: the two are often numbered alike.
        let hint = match urdf.joints.iter().find(|j| j.name == link) {
            Some(j) => format!("; {link:?} is a joint, whose child link is {:?}", j.child.0),
            None => did_you_mean(link, urdf.links.iter().map(|l| l.name.as_str())),
        };
        let message = format!("{what}: robot {:?} has no link {link:?}{hint}", urdf.robot);
        (!urdf.links.iter().any(|l| l.name == link)).then(|| at_start(file, message))
    };
    [("tip", tip), ("root", root)]
        .into_iter()
        .filter_map(|(what, link)| unknown(what, link?))
        .collect()
}

/// Each joint whose child a link is, by the link's name (the first, where the checks will refuse two).
fn parent_joints(urdf: &Urdf) -> HashMap<&str, usize> {
    let mut parent_joint = HashMap::new();
    for (k, j) in urdf.joints.iter().enumerate() {
        parent_joint.entry(j.child.0.as_str()).or_insert(k);
    }
    parent_joint
}

/// The links from `link` up to the file's root, `link` first. The walk goes up through the joints whose
/// child each link is, and stops at a link it has seen, so that a cycle, which the checks report later,
/// cannot hold it.
fn links_up_from<'u>(urdf: &'u Urdf, link: &'u str) -> Vec<&'u str> {
    let parent_joint = parent_joints(urdf);
    let mut links = vec![link];
    let mut link = link;
    while let Some(&k) = parent_joint.get(link) {
        link = urdf.joints[k].parent.0.as_str();
        if links.contains(&link) {
            break;
        }
        links.push(link);
    }
    links
}

/// The indices of the joints on the path from the file's root to `link`.
fn path_to(urdf: &Urdf, link: &str) -> HashSet<usize> {
    let parent_joint = parent_joints(urdf);
    links_up_from(urdf, link)
        .iter()
        .filter_map(|l| parent_joint.get(l).copied())
        .collect()
}

/// The indices of the joints below `link`: those whose parent is `link` or a link below it (each link
/// visited once, so that a cycle cannot hold the walk).
fn subtree(urdf: &Urdf, link: &str) -> HashSet<usize> {
    let mut joints = HashSet::new();
    let mut seen = HashSet::from([link]);
    let mut todo = vec![link];
    while let Some(parent) = todo.pop() {
        for (k, j) in urdf.joints.iter().enumerate() {
            if j.parent.0 == parent && joints.insert(k) && seen.insert(j.child.0.as_str()) {
                todo.push(j.child.0.as_str());
            }
        }
    }
    joints
}

/// `; did you mean "…"?` where one of `names` is close to `name` (`"a" or "b"`, `"a", "b" or "c"` where
/// several are as close; past four, the first four and how many more), else nothing.
pub(crate) fn did_you_mean<'n>(name: &str, names: impl Iterator<Item = &'n str>) -> String {
    const SHOWN: usize = 4;
    let close = near_misses(name, &names.collect::<Vec<_>>());
    let quoted: Vec<String> = close.iter().take(SHOWN).map(|n| format!("{n:?}")).collect();
    match quoted.as_slice() {
        [] => String::new(),
        [one] => format!("; did you mean {one}?"),
        [init @ .., last] if close.len() <= SHOWN => {
            format!("; did you mean {} or {last}?", init.join(", "))
        }
        shown => format!(
            "; did you mean {}, … ({} names as close)?",
            shown.join(", "),
            close.len()
        ),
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
        let locked = lock_joints("r.urdf", &mut urdf, &locks, None, None);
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
    /// joint held at two, a coordinate past the joint's `<limit>` (written short however large).
    #[test]
    fn a_joint_is_held_at_its_coordinate_or_refused() {
        let mut urdf = crate::urdf::parse("r.urdf", ARM).unwrap();
        let at = |joint: &str, at: f64| Lock {
            joint: joint.into(),
            at,
        };
        let locked = lock_joints("r.urdf", &mut urdf, &[at("finger", 0.02)], None, None).unwrap();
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
            at("elbow_x", 4e300),
        ];
        let e = lock_joints("r.urdf", &mut urdf, &locks, None, None).unwrap_err();
        let messages: Vec<&str> = e.0.iter().map(|d| d.message.as_str()).collect();
        assert_eq!(
            messages,
            [
                "lock: joint \"flange\" is fixed: it has no coordinate to hold at 0.1",
                "lock: joint \"shoulder\" held at NaN: expected a finite coordinate",
                "lock: joint \"finger\" is held at 0.01 and at 0.03: expected one coordinate",
                "lock: joint \"shoulder\" is held at NaN and at 0.5: expected one coordinate",
                "lock: joint \"elbow_x\" held at 4e300 is outside its <limit> (line 10), from -3 to 3",
            ]
        );
    }

    /// `root` holds the joints above its link (a fixed one stays as it is), and without `tip` those outside
    /// its subtree; with `tip`, the joints off the path to the tip; a root off that path, or a name that is
    /// no link, is refused.
    #[test]
    fn the_ends_hold_the_joints_above_the_root_and_off_the_tip() {
        let ends = |tip: Option<&str>, root: Option<&str>| {
            let mut urdf = crate::urdf::parse("r.urdf", ARM).unwrap();
            lock_joints("r.urdf", &mut urdf, &[], tip, root)
                .map(|locked| locked.iter().map(|l| l.to_string()).collect::<Vec<_>>())
        };
        assert_eq!(
            ends(None, Some("b")).unwrap(),
            ["joint \"shoulder\" (line 3) held at 0, above the chain's root link \"b\" (`root`)"]
        );
        assert_eq!(
            ends(None, Some("d")).unwrap(),
            [
                "joint \"shoulder\" (line 3) held at 0, above the chain's root link \"d\" (`root`)",
                "joint \"finger\" (line 5) held at 0, outside the subtree of link \"d\" (`root`)",
            ]
        );
        assert_eq!(
            ends(Some("e"), Some("d")).unwrap(),
            [
                "joint \"shoulder\" (line 3) held at 0, above the chain's root link \"d\" (`root`)",
                "joint \"finger\" (line 5) held at 0, off the chain to link \"e\" (`tip`)",
            ]
        );
        assert_eq!(
            ends(Some("e"), Some("a")).unwrap().len(),
            1,
            "the file's root: nothing above"
        );
        assert_eq!(
            ends(None, Some("a")).unwrap(),
            Vec::<String>::new(),
            "the file's root: nothing held"
        );
        let e = ends(Some("e"), Some("e")).unwrap_err().to_string();
        assert!(
            e.contains("r.urdf:1:1: root: link \"e\" is the tip too"),
            "{e}"
        );
        // A joint above the root that `lock` names keeps its coordinate.
        let mut urdf = crate::urdf::parse("r.urdf", ARM).unwrap();
        let shoulder = Lock {
            joint: "shoulder".into(),
            at: 0.3,
        };
        let locked = lock_joints("r.urdf", &mut urdf, &[shoulder], None, Some("b")).unwrap();
        assert_eq!(
            locked[0].to_string(),
            "joint \"shoulder\" (line 3) held at 0.3"
        );
        let e = ends(Some("e"), Some("c")).unwrap_err().to_string();
        assert!(
            e.contains("r.urdf:1:1: root: link \"c\" is not on the path from the file's root to the tip \"e\""),
            "{e}"
        );
        let e = ends(Some("ee"), Some("dd")).unwrap_err().to_string();
        assert!(e.contains("tip: robot \"r\" has no link \"ee\""), "{e}");
        assert!(e.contains("root: robot \"r\" has no link \"dd\""), "{e}");
        let e = ends(Some("elbow_x"), None).unwrap_err().to_string();
        assert!(
            e.contains("tip: robot \"r\" has no link \"elbow_x\"; \"elbow_x\" is a joint, whose child link is \"e\""),
            "{e}"
        );
    }

    /// Every name as close is offered, the first four past four.
    #[test]
    fn did_you_mean_names_every_name_as_close() {
        let joints = ["joint1", "joint2", "joint7", "joint8", "joint9", "gripper"];
        assert_eq!(did_you_mean("joint8", joints.into_iter()), "");
        assert_eq!(
            did_you_mean("griper", joints.into_iter()),
            "; did you mean \"gripper\"?"
        );
        assert_eq!(
            did_you_mean("joint0", joints[..3].iter().copied()),
            "; did you mean \"joint1\", \"joint2\" or \"joint7\"?"
        );
        assert_eq!(
            did_you_mean("joint0", joints.into_iter()),
            "; did you mean \"joint1\", \"joint2\", \"joint7\", \"joint8\", … (5 names as close)?"
        );
    }

    /// A gripper: `drive` on the chain's side branch, `follow` `<mimic>`king it with `follower` (its
    /// attributes and axis), and `spin` the one moving joint of the chain.
    fn gripper(follower: &str, axis: &str) -> String {
        format!(
            r#"<robot name="g"><link name="a"/>
  <joint name="spin" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <link name="b"/>
  <joint name="drive" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/></joint>
  <link name="c"/>
  <joint name="follow" type="prismatic"><parent link="b"/><child link="d"/><axis xyz="{axis}"/>{follower}</joint>
  <link name="d"/>
</robot>"#
        )
    }

    fn lock_in(text: &str, locks: &[Lock]) -> Result<Vec<Locked>, Diagnostics> {
        let mut urdf = crate::urdf::parse("g.urdf", text).unwrap();
        lock_joints("g.urdf", &mut urdf, locks, None, None)
    }

    /// A follower is held where its `<mimic>` puts it, and there it meets the rules a named joint does
    /// (the checks see it fixed and no longer look): no axis, or a coordinate past every URDF number's
    /// magnitude, is refused at the `<mimic>`, naming it; at 0 the same follower is fine.
    #[test]
    fn a_follower_is_held_to_the_rules_of_a_named_joint() {
        let refused = |follower: &str, axis: &str, why: &str| {
            let e = lock_in(&gripper(follower, axis), &[Lock::at_zero("drive")])
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(
                    "lock: joint \"follow\" follows joint \"drive\" by its <mimic> (line 6)"
                ) && e.contains(why),
                "{e}"
            );
        };
        refused(
            r#"<mimic joint="drive" offset="0.5"/>"#,
            "0 0 0",
            "its axis is [0.0, 0.0, 0.0]",
        );
        refused(
            r#"<mimic joint="drive" offset="1e300"/>"#,
            "1 0 0",
            "to 1e300: expected a coordinate of at most 1000000",
        );
        let held = lock_in(
            &gripper(r#"<mimic joint="drive"/>"#, "0 0 0"),
            &[Lock::at_zero("drive")],
        )
        .unwrap();
        assert_eq!(held.len(), 2, "{held:?}");
        // Named in lock, the user's coordinate stands and is checked as theirs.
        let named = [
            Lock::at_zero("drive"),
            Lock {
                joint: "follow".into(),
                at: 0.01,
            },
        ];
        let e = lock_in(
            &gripper(r#"<mimic joint="drive" offset="0.5"/>"#, "0 0 0"),
            &named,
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .contains("lock: joint \"follow\" held at 0.01: its axis is [0.0, 0.0, 0.0]"),
            "{e}"
        );
    }

    /// A named coordinate is held to the magnitude of every URDF number, and a floating or planar joint,
    /// which has more than one coordinate, only at 0.
    #[test]
    fn a_named_coordinate_is_bounded_and_a_floating_joint_held_only_at_0() {
        let text = gripper("", "1 0 0");
        let e = lock_in(
            &text,
            &[Lock {
                joint: "drive".into(),
                at: 1e200,
            }],
        )
        .unwrap_err();
        assert!(
            e.to_string().contains(
                "lock: joint \"drive\" held at 1e200: expected a coordinate of at most 1000000"
            ),
            "{e}"
        );
        assert!(lock_in(
            &text,
            &[Lock {
                joint: "drive".into(),
                at: 1e6
            }]
        )
        .is_ok());
        for kind in ["floating", "planar"] {
            let text = text.replace(
                r#"name="drive" type="prismatic""#,
                &format!(r#"name="drive" type="{kind}""#),
            );
            let e = lock_in(
                &text,
                &[Lock {
                    joint: "drive".into(),
                    at: 0.3,
                }],
            )
            .unwrap_err();
            assert!(
                e.to_string()
                    .contains("a floating or planar joint has more than one coordinate"),
                "{kind}: {e}"
            );
            assert!(lock_in(&text, &[Lock::at_zero("drive")]).is_ok(), "{kind}");
        }
    }

    /// Two joints that `<mimic>` each other with offsets have no place to be held: each pass moves both.
    /// With no offset they agree at 0, and nothing is said.
    #[test]
    fn a_cycle_of_mimics_is_refused_naming_its_joints() {
        let cycle = gripper(r#"<mimic joint="drive" offset="0.01"/>"#, "1 0 0").replace(
            r#"name="drive" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>"#,
            r#"name="drive" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/><mimic joint="follow" offset="0.01"/>"#,
        );
        // Off the chain to `b`, both are held, each where the other's coordinate puts it.
        let off_chain = |text: &str| {
            let mut urdf = crate::urdf::parse("g.urdf", text).unwrap();
            lock_joints("g.urdf", &mut urdf, &[], Some("b"), None)
        };
        let e = off_chain(&cycle).unwrap_err().to_string();
        assert!(e.contains("lock: the <mimic>s of joints \"drive\", \"follow\" follow each other round a cycle"), "{e}");
        let still = cycle.replace(r#" offset="0.01""#, "");
        assert!(off_chain(&still).is_ok());
    }
}
