//! The rules of the tree: names, joints that connect links, one root, nothing unreachable, one serial chain
//! of moving joints, and not too many of them.

use std::collections::HashMap;

use super::{Tree, MAX_DOF};
use crate::diag::{Errors, Pos};
use crate::urdf::{Joint, JointKind, Urdf};

/// Names identify links and joints: a duplicate makes every reference to it ambiguous. Returns the index of
/// each link by name (the first, for a duplicate).
pub(super) fn check_unique_names<'a>(
    urdf: &'a Urdf,
    errors: &mut Errors,
) -> HashMap<&'a str, usize> {
    let mut link_index: HashMap<&str, usize> = HashMap::new();
    for (i, link) in urdf.links.iter().enumerate() {
        if let Some(&first) = link_index.get(link.name.as_str()) {
            let p = urdf.links[first].pos;
            errors.error(
                link.pos,
                format!(
                    "link \"{}\" is defined twice (first at {}:{})",
                    link.name, p.line, p.col
                ),
            );
        } else {
            link_index.insert(&link.name, i);
        }
    }
    let mut joint_names: HashMap<&str, Pos> = HashMap::new();
    for joint in &urdf.joints {
        if let Some(p) = joint_names.get(joint.name.as_str()) {
            errors.error(
                joint.pos,
                format!(
                    "joint \"{}\" is defined twice (first at {}:{})",
                    joint.name, p.line, p.col
                ),
            );
        } else {
            joint_names.insert(&joint.name, joint.pos);
        }
    }
    link_index
}

/// A robot has links: without one there is nothing to check further. Returns whether it has any.
pub(super) fn check_has_links(urdf: &Urdf, errors: &mut Errors) -> bool {
    if urdf.links.is_empty() {
        errors.error(
            urdf.robot_pos,
            format!("robot \"{}\" has no <link>", urdf.robot),
        );
        return false;
    }
    true
}

/// `; did you mean "tool0"?` for a link name that is not one, where a link's name is close to it.
pub(super) fn link_hint(urdf: &Urdf, name: &str) -> String {
    let names: Vec<&str> = urdf.links.iter().map(|l| l.name.as_str()).collect();
    match crate::urdf::near_miss::near_miss(name, &names) {
        Some(meant) => format!("; did you mean \"{meant}\"?"),
        None => String::new(),
    }
}

/// Every joint connects two existing, distinct links, and a link has at most one parent joint: URDF
/// describes a tree, and a second parent would close a kinematic loop, which a serial-chain model cannot
/// represent. Returns the tree of the joints that do.
pub(super) fn check_joints_connect_links(
    urdf: &Urdf,
    link_index: &HashMap<&str, usize>,
    errors: &mut Errors,
) -> Tree {
    let n = urdf.links.len();
    let mut tree = Tree {
        parent_joint: vec![None; n],
        child_joints: vec![Vec::new(); n],
    };
    for (j, joint) in urdf.joints.iter().enumerate() {
        let parent = link_index.get(joint.parent.0.as_str()).copied();
        let child = link_index.get(joint.child.0.as_str()).copied();
        if parent.is_none() {
            errors.error(
                joint.parent.1,
                format!(
                    "joint \"{}\" names an unknown parent link \"{}\"{}",
                    joint.name,
                    joint.parent.0,
                    link_hint(urdf, &joint.parent.0)
                ),
            );
        }
        if child.is_none() {
            errors.error(
                joint.child.1,
                format!(
                    "joint \"{}\" names an unknown child link \"{}\"{}",
                    joint.name,
                    joint.child.0,
                    link_hint(urdf, &joint.child.0)
                ),
            );
        }
        let (Some(p), Some(c)) = (parent, child) else {
            continue;
        };
        if p == c {
            errors.error(
                joint.pos,
                format!(
                    "joint \"{}\" connects link \"{}\" to itself: a cycle",
                    joint.name, joint.child.0
                ),
            );
            continue;
        }
        if let Some(other) = tree.parent_joint[c] {
            errors.error(
                joint.child.1,
                format!(
                    "link \"{}\" is the child of joint \"{}\" and of joint \"{}\": a link has one parent (this closes a loop)",
                    joint.child.0, urdf.joints[other].name, joint.name
                ),
            );
            continue;
        }
        tree.parent_joint[c] = Some(j);
        tree.child_joints[p].push(j);
    }
    tree
}

/// Whether a joint moves (has a coordinate).
pub(crate) fn moves(joint: &Joint) -> bool {
    matches!(
        joint.kind,
        JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
    )
}

/// Joint types: floating and planar joints have 6 and 3 coordinates and the base of a floating robot is not
/// fixed; mimic joints couple coordinates. None fits one coordinate per joint on a fixed base. (A `<mimic>`
/// on a fixed joint couples nothing: URDFs of grippers keep it when the fingers are fixed.)
pub(super) fn check_joint_kind(joint: &Joint, errors: &mut Errors) {
    if let JointKind::Floating | JointKind::Planar = joint.kind {
        errors.error(
            joint.pos,
            format!(
                "joint \"{}\" is {}: only revolute, continuous, prismatic and fixed joints are supported (one coordinate per joint, fixed base)",
                joint.name,
                joint.kind.as_str()
            ),
        );
    }
    if let (Some(mimic), true) = (&joint.mimic, moves(joint)) {
        let follows = match &mimic.joint {
            Some(other) => format!(" (it follows joint \"{other}\")"),
            None => String::new(),
        };
        errors.error(
            mimic.pos,
            format!(
                "joint \"{}\" has <mimic>{follows}: coupled joints are not supported; hold it still if it may be (a gripper's finger: `lock` the joint it follows, and its <mimic> holds it too, or make it type=\"fixed\"), or model the coupling as one joint",
                joint.name
            ),
        );
    }
}

/// The axis direction defines a moving joint; a zero or non-finite axis has none. (Its length is
/// normalised, so only the direction matters.)
pub(super) fn check_axis(joint: &Joint, errors: &mut Errors) {
    if !moves(joint) {
        return;
    }
    let (axis, pos) = joint.axis;
    // The largest component, not the Euclidean norm, which under- or overflows for tiny or huge (but valid)
    // components.
    let norm = axis.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !axis.iter().all(|x| x.is_finite()) {
        errors.error(
            pos,
            format!("<axis> of joint \"{}\" is {axis:?}: not finite", joint.name),
        );
    } else if norm == 0.0 {
        errors.error(
            pos,
            format!(
                "<axis> of joint \"{}\" is {axis:?}: a zero axis has no direction",
                joint.name
            ),
        );
    }
}

/// A `<limit>`'s numbers are what the generated model carries as the joint's limits (`JOINT_LIMITS`), where
/// a controller or a planner compares against them: a NaN compares false with everything, so it would
/// hold no limit while reading as one. (±∞ is a limit: none.)
pub(super) fn check_limit(joint: &Joint, errors: &mut Errors) {
    let Some(limit) = joint.limit else {
        return;
    };
    let values = [
        ("lower", limit.lower),
        ("upper", limit.upper),
        ("effort", limit.effort),
        ("velocity", limit.velocity),
    ];
    for (key, value) in values {
        if value.is_some_and(f64::is_nan) {
            errors.error(
                limit.pos,
                format!(
                    "<limit> of joint \"{}\": {key} is NaN: expected a number (inf for no limit)",
                    joint.name
                ),
            );
        }
    }
}

/// Exactly one root: the fixed base. Several roots are several robots (or a missing joint); none means every
/// link has a parent, so the joints form a cycle. Returns the roots found.
pub(super) fn check_one_root(
    urdf: &Urdf,
    link_index: &HashMap<&str, usize>,
    tree: &Tree,
    errors: &mut Errors,
) -> Vec<usize> {
    let n = urdf.links.len();
    let roots: Vec<usize> = (0..n).filter(|&i| tree.parent_joint[i].is_none()).collect();
    match roots.as_slice() {
        [_] => {}
        [] => {
            let cycle = cycle_through(urdf, link_index, tree);
            errors.error(
                urdf.robot_pos,
                format!(
                    "robot \"{}\" has no root link: joints {} form a cycle",
                    urdf.robot,
                    cycle.join(" → ")
                ),
            );
        }
        [first, rest @ ..] => {
            for &r in rest {
                errors.error(
                    urdf.links[r].pos,
                    format!(
                        "link \"{}\" is a second root (besides \"{}\"): no joint connects it; a URDF must be one tree",
                        urdf.links[r].name, urdf.links[*first].name
                    ),
                );
            }
        }
    }
    roots
}

/// When every link has a parent, walking up from any link repeats: the joints of that cycle, quoted, in
/// order from the root side.
fn cycle_through(urdf: &Urdf, link_index: &HashMap<&str, usize>, tree: &Tree) -> Vec<String> {
    let n = urdf.links.len();
    let parent_of = |l: usize| {
        let j = &urdf.joints[tree.parent_joint[l].expect("every link has a parent")];
        (j, link_index[j.parent.0.as_str()])
    };
    let mut seen = vec![false; n];
    let mut l = 0;
    while !std::mem::replace(&mut seen[l], true) {
        l = parent_of(l).1;
    }
    let start = l;
    let mut cycle = Vec::new();
    loop {
        let (j, parent) = parent_of(l);
        cycle.push(format!("\"{}\"", j.name));
        l = parent;
        if l == start || cycle.len() > n {
            break;
        }
    }
    cycle.reverse();
    cycle
}

/// The children of link `l`, as link indices, in file order of their joints.
fn children<'t>(
    urdf: &'t Urdf,
    link_index: &'t HashMap<&str, usize>,
    tree: &'t Tree,
    l: usize,
) -> impl Iterator<Item = usize> + 't {
    tree.child_joints[l]
        .iter()
        .map(move |&j| link_index[urdf.joints[j].child.0.as_str()])
}

/// The links of the fixed base: the root and every link fixed to it through fixed joints only. They never
/// move, so their inertial data enter no term ([`crate::chain`] drops them). A `visited` guard keeps the
/// walk finite on a tree that [`check_reachable`] has found cyclic.
pub(super) fn fixed_to_root(
    urdf: &Urdf,
    link_index: &HashMap<&str, usize>,
    tree: &Tree,
    root: usize,
) -> Vec<bool> {
    let mut base = vec![false; urdf.links.len()];
    let mut stack = vec![root];
    while let Some(l) = stack.pop() {
        if std::mem::replace(&mut base[l], true) {
            continue;
        }
        stack.extend(
            tree.child_joints[l]
                .iter()
                .filter(|&&j| !moves(&urdf.joints[j]))
                .map(|&j| link_index[urdf.joints[j].child.0.as_str()]),
        );
    }
    base
}

/// Every link is reachable from the root: links that are not lie on a cycle (each has a parent, yet no path
/// leads to the root).
pub(super) fn check_reachable(
    urdf: &Urdf,
    link_index: &HashMap<&str, usize>,
    tree: &Tree,
    root: usize,
    errors: &mut Errors,
) {
    let mut reached = vec![false; urdf.links.len()];
    let mut stack = vec![root];
    while let Some(l) = stack.pop() {
        if std::mem::replace(&mut reached[l], true) {
            continue;
        }
        stack.extend(children(urdf, link_index, tree, l));
    }
    for (i, r) in reached.iter().enumerate() {
        if !r {
            let j = &urdf.joints[tree.parent_joint[i].expect("only the root has no parent")];
            errors.error(
                j.pos,
                format!(
                    "joint \"{}\" is part of a cycle through link \"{}\"",
                    j.name, urdf.links[i].name
                ),
            );
        }
    }
}

/// A serial chain: every link has at most one child subtree that contains a moving joint. Fixed branches
/// (sensors, tool frames) are lumped; a second moving branch would need a tree model.
pub(super) fn check_serial(
    urdf: &Urdf,
    link_index: &HashMap<&str, usize>,
    tree: &Tree,
    root: usize,
    errors: &mut Errors,
) {
    let n = urdf.links.len();
    let mut moving_below = vec![false; n];
    // Children come after parents in a depth-first order; process it in reverse.
    let mut order = Vec::with_capacity(n);
    let mut stack = vec![root];
    while let Some(l) = stack.pop() {
        order.push(l);
        stack.extend(children(urdf, link_index, tree, l));
    }
    for &l in order.iter().rev() {
        let moving_children: Vec<usize> = tree.child_joints[l]
            .iter()
            .copied()
            .filter(|&j| {
                let c = link_index[urdf.joints[j].child.0.as_str()];
                moves(&urdf.joints[j]) || moving_below[c]
            })
            .collect();
        if let [first, second, ..] = moving_children.as_slice() {
            let (a, b) = (&urdf.joints[*first], &urdf.joints[*second]);
            errors.error(
                b.pos,
                format!(
                    "moving branch at link \"{}\": joint \"{}\" starts a second chain of moving joints besides joint \"{}\"; only serial chains are supported: end the chain at a link (`tip`) or hold the other branch still (`lock`)",
                    urdf.links[l].name, b.name, a.name
                ),
            );
        }
        moving_below[l] = !moving_children.is_empty();
    }
}

/// At least one moving joint (else there is nothing to model) and at most [`MAX_DOF`].
pub(super) fn check_joint_count(urdf: &Urdf, errors: &mut Errors) {
    let dof = urdf.joints.iter().filter(|j| moves(j)).count();
    if dof == 0 {
        errors.error(
            urdf.robot_pos,
            format!(
                "robot \"{}\" has no moving joint: nothing to model",
                urdf.robot
            ),
        );
    }
    if dof > MAX_DOF {
        errors.error(
            urdf.robot_pos,
            format!(
                "robot \"{}\" has {dof} moving joints; the generator's limit is {MAX_DOF} (the generated code grows about as n², and longer chains build too slowly): hold some still (`lock`), or end the chain at a link (`tip`)",
                urdf.robot
            ),
        );
    }
}
