//! Checks: every rule a URDF must satisfy to be modelled exactly. Each rule says what it is and why; all
//! violations are collected before failing. What passes here is a tree whose moving joints form one serial
//! chain, with physical inertial data, that [`crate::chain`] can turn into bodies without further checks.

use std::collections::HashMap;

use crate::diag::{Diagnostics, Pos, Sink};
use crate::urdf::{Inertial, JointKind, Origin, Urdf};

/// Most moving joints accepted. The symbolic Lagrangian grows like n⁴ and the generated code with it; past
/// this the build would take minutes, so the input is refused up front instead of hanging rustc.
pub const MAX_DOF: usize = 24;

/// Largest magnitude accepted for a length, an angle, a mass or a moment of inertia. URDF is in SI units: a
/// value beyond 10⁶ m, rad, kg or kg·m² is a unit error or a typo, and the model multiplies several of them
/// (m·l²·l², …), which would overflow to an infinite or NaN constant in the generated code.
pub const MAX_MAGNITUDE: f64 = 1e6;

/// A URDF that passed every check, with its tree resolved.
#[derive(Debug)]
pub struct Checked<'a> {
    /// The input.
    pub urdf: &'a Urdf,
    /// Index of the root link.
    pub root: usize,
    /// For each link, the index of the joint whose child it is (None for the root).
    pub parent_joint: Vec<Option<usize>>,
    /// For each link, the joints whose parent it is, in file order.
    pub child_joints: Vec<Vec<usize>>,
    /// Link index by name.
    pub link_index: HashMap<&'a str, usize>,
    /// For each link, its annotation (index into `urdf.annotations`).
    pub annotation: Vec<Option<usize>>,
}

/// Runs every check.
pub fn check(urdf: &Urdf) -> Result<Checked<'_>, Diagnostics> {
    let mut sink = Sink::new(urdf.file.clone());
    let n = urdf.links.len();

    // Names identify links and joints: a duplicate makes every reference to it ambiguous.
    let mut link_index: HashMap<&str, usize> = HashMap::new();
    for (i, link) in urdf.links.iter().enumerate() {
        if let Some(&first) = link_index.get(link.name.as_str()) {
            let p = urdf.links[first].pos;
            sink.error(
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
            sink.error(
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
    if n == 0 {
        sink.error(
            urdf.robot_pos,
            format!("robot \"{}\" has no <link>", urdf.robot),
        );
        return sink.finish(unreachable_checked(urdf));
    }

    // Every joint connects two existing, distinct links, and a link has at most one parent joint: URDF
    // describes a tree, and a second parent would close a kinematic loop, which a serial-chain model
    // cannot represent.
    let mut parent_joint: Vec<Option<usize>> = vec![None; n];
    let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (j, joint) in urdf.joints.iter().enumerate() {
        let parent = link_index.get(joint.parent.0.as_str()).copied();
        let child = link_index.get(joint.child.0.as_str()).copied();
        if parent.is_none() {
            sink.error(
                joint.parent.1,
                format!(
                    "joint \"{}\" names an unknown parent link \"{}\"",
                    joint.name, joint.parent.0
                ),
            );
        }
        if child.is_none() {
            sink.error(
                joint.child.1,
                format!(
                    "joint \"{}\" names an unknown child link \"{}\"",
                    joint.name, joint.child.0
                ),
            );
        }
        let (Some(p), Some(c)) = (parent, child) else {
            continue;
        };
        if p == c {
            sink.error(
                joint.pos,
                format!(
                    "joint \"{}\" connects link \"{}\" to itself: a cycle",
                    joint.name, joint.child.0
                ),
            );
            continue;
        }
        if let Some(other) = parent_joint[c] {
            sink.error(
                joint.child.1,
                format!(
                    "link \"{}\" is the child of joint \"{}\" and of joint \"{}\": a link has one parent (this closes a loop)",
                    joint.child.0, urdf.joints[other].name, joint.name
                ),
            );
            continue;
        }
        parent_joint[c] = Some(j);
        child_joints[p].push(j);
    }

    // Joint types: floating and planar joints have 6 and 3 coordinates and the base of a floating robot is
    // not fixed; mimic joints couple coordinates. None fits one coordinate per joint on a fixed base.
    for joint in &urdf.joints {
        match joint.kind {
            JointKind::Floating | JointKind::Planar => sink.error(
                joint.pos,
                format!(
                    "joint \"{}\" is {}: only revolute, continuous, prismatic and fixed joints are supported (one coordinate per joint, fixed base)",
                    joint.name,
                    joint.kind.as_str()
                ),
            ),
            _ => {}
        }
        // A <mimic> on a fixed joint couples nothing (URDFs of grippers keep it when the fingers are fixed).
        let moving = matches!(
            joint.kind,
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
        );
        if let (Some(p), true) = (joint.mimic, moving) {
            sink.error(
                p,
                format!("joint \"{}\" has <mimic>: coupled joints are not supported; model the coupling as one joint", joint.name),
            );
        }
        // The axis direction defines the joint; a zero or non-finite axis has none. Length is normalised.
        let moving = matches!(
            joint.kind,
            JointKind::Revolute | JointKind::Continuous | JointKind::Prismatic
        );
        let (axis, pos) = joint.axis;
        if moving {
            // The largest component, not the Euclidean norm, which under- or overflows for tiny or huge
            // (but valid) components.
            let norm = axis.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            if !axis.iter().all(|x| x.is_finite()) {
                sink.error(
                    pos,
                    format!("<axis> of joint \"{}\" is {axis:?}: not finite", joint.name),
                );
            } else if norm == 0.0 {
                sink.error(
                    pos,
                    format!(
                        "<axis> of joint \"{}\" is {axis:?}: a zero axis has no direction",
                        joint.name
                    ),
                );
            }
        }
        check_origin(
            &mut sink,
            &joint.origin,
            &format!("joint \"{}\"", joint.name),
        );
    }

    // Exactly one root: the fixed base. Several roots are several robots (or a missing joint); none means
    // every link has a parent, so the joints form a cycle.
    let roots: Vec<usize> = (0..n).filter(|&i| parent_joint[i].is_none()).collect();
    let root = match roots.as_slice() {
        [r] => *r,
        [] => {
            // Every link has a parent: walking up from any link repeats. Name the joints of that cycle.
            let mut seen = vec![false; n];
            let mut l = 0;
            while !std::mem::replace(&mut seen[l], true) {
                l = link_index[urdf.joints[parent_joint[l].unwrap()].parent.0.as_str()];
            }
            let start = l;
            let mut cycle = Vec::new();
            loop {
                let j = &urdf.joints[parent_joint[l].unwrap()];
                cycle.push(format!("\"{}\"", j.name));
                l = link_index[j.parent.0.as_str()];
                if l == start || cycle.len() > n {
                    break;
                }
            }
            cycle.reverse();
            sink.error(
                urdf.robot_pos,
                format!(
                    "robot \"{}\" has no root link: joints {} form a cycle",
                    urdf.robot,
                    cycle.join(" → ")
                ),
            );
            0
        }
        [first, rest @ ..] => {
            for &r in rest {
                sink.error(
                    urdf.links[r].pos,
                    format!(
                        "link \"{}\" is a second root (besides \"{}\"): no joint connects it; a URDF must be one tree",
                        urdf.links[r].name, urdf.links[*first].name
                    ),
                );
            }
            *first
        }
    };

    // Links not reachable from the root lie on a cycle (each has a parent, yet no path leads to the root).
    if roots.len() == 1 {
        let mut reached = vec![false; n];
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            if std::mem::replace(&mut reached[l], true) {
                continue;
            }
            for &j in &child_joints[l] {
                stack.push(link_index[urdf.joints[j].child.0.as_str()]);
            }
        }
        for (i, r) in reached.iter().enumerate() {
            if !r {
                let j = &urdf.joints[parent_joint[i].unwrap()];
                sink.error(
                    j.pos,
                    format!(
                        "joint \"{}\" is part of a cycle through link \"{}\"",
                        j.name, urdf.links[i].name
                    ),
                );
            }
        }
    }

    // A serial chain: every link has at most one child subtree that contains a moving joint. Fixed
    // branches (sensors, tool frames) are lumped; a second moving branch would need a tree model.
    if sink.is_ok() {
        let mut moving_below = vec![false; n];
        // Children come after parents in a depth-first order; process it in reverse.
        let mut order = Vec::with_capacity(n);
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            order.push(l);
            for &j in &child_joints[l] {
                stack.push(link_index[urdf.joints[j].child.0.as_str()]);
            }
        }
        for &l in order.iter().rev() {
            let mut moving_children = Vec::new();
            for &j in &child_joints[l] {
                let c = link_index[urdf.joints[j].child.0.as_str()];
                let joint_moves = !matches!(urdf.joints[j].kind, JointKind::Fixed);
                if joint_moves || moving_below[c] {
                    moving_children.push(j);
                }
            }
            if let [first, second, ..] = moving_children.as_slice() {
                let (a, b) = (&urdf.joints[*first], &urdf.joints[*second]);
                sink.error(
                    b.pos,
                    format!(
                        "moving branch at link \"{}\": joint \"{}\" starts a second chain of moving joints besides joint \"{}\"; only serial chains are supported",
                        urdf.links[l].name, b.name, a.name
                    ),
                );
            }
            moving_below[l] = !moving_children.is_empty();
        }
        let dof = urdf
            .joints
            .iter()
            .filter(|j| !matches!(j.kind, JointKind::Fixed))
            .count();
        if dof == 0 {
            sink.error(
                urdf.robot_pos,
                format!(
                    "robot \"{}\" has no moving joint: nothing to model",
                    urdf.robot
                ),
            );
        }
        if dof > MAX_DOF {
            sink.error(
                urdf.robot_pos,
                format!(
                    "robot \"{}\" has {dof} moving joints; the generator's limit is {MAX_DOF} (the symbolic model grows like n⁴): fix some joints or split the model",
                    urdf.robot
                ),
            );
        }
    }

    // Inertial data must describe a physical body, or M is not positive definite and every controller
    // built on it is wrong.
    for link in &urdf.links {
        if let Some(inertial) = &link.inertial {
            check_inertial(&mut sink, &link.name, inertial);
        }
    }

    // Annotations name existing links, once each, that carry mass and move.
    let mut annotation: Vec<Option<usize>> = vec![None; n];
    for (k, a) in urdf.annotations.iter().enumerate() {
        let Some(&l) = link_index.get(a.link.as_str()) else {
            sink.error(
                a.pos,
                format!("<time_varying> names an unknown link \"{}\"", a.link),
            );
            continue;
        };
        if let Some(first) = annotation[l] {
            let p: Pos = urdf.annotations[first].pos;
            sink.error(
                a.pos,
                format!(
                    "link \"{}\" is annotated <time_varying> twice (first at {}:{})",
                    a.link, p.line, p.col
                ),
            );
            continue;
        }
        annotation[l] = Some(k);
        if !a.mass && !a.inertia {
            sink.error(
                a.pos,
                format!("<time_varying> of link \"{}\" marks neither mass nor inertia as varying; remove it or set one to \"true\"", a.link),
            );
        }
        // A varying mass needs a nominal value and a centre of mass; zero mass has neither.
        match &urdf.links[l].inertial {
            None => sink.error(
                a.pos,
                format!("link \"{}\" is annotated <time_varying> but has no <inertial>: give its nominal mass, centre of mass and inertia", a.link),
            ),
            Some(i) if i.mass.is_finite() && i.mass <= 0.0 => sink.error(
                a.pos,
                format!("link \"{}\" is annotated <time_varying> but its nominal mass is {}; expected a positive mass", a.link, i.mass),
            ),
            _ => {}
        }
        if roots.len() == 1 && l == root {
            sink.error(
                a.pos,
                format!(
                    "link \"{}\" is the fixed root: its mass never moves, so it cannot vary",
                    a.link
                ),
            );
        }
    }

    sink.finish(Checked {
        urdf,
        root,
        parent_joint,
        child_joints,
        link_index,
        annotation,
    })
}

fn unreachable_checked(urdf: &Urdf) -> Checked<'_> {
    Checked {
        urdf,
        root: 0,
        parent_joint: Vec::new(),
        child_joints: Vec::new(),
        link_index: HashMap::new(),
        annotation: Vec::new(),
    }
}

/// Origins must be finite: a NaN pose propagates into every term. And of a robot's size (see
/// [`MAX_MAGNITUDE`]).
fn check_origin(sink: &mut Sink, origin: &Origin, what: &str) {
    if !origin.xyz.iter().chain(&origin.rpy).all(|x| x.is_finite()) {
        sink.error(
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
        sink.error(
            origin.pos,
            format!(
                "<origin> of {what} has xyz={:?} rpy={:?}: expected values of at most {MAX_MAGNITUDE:e} in magnitude (metres and radians)",
                origin.xyz, origin.rpy
            ),
        );
    }
}

fn check_inertial(sink: &mut Sink, link: &str, inertial: &Inertial) {
    check_origin(
        sink,
        &inertial.origin,
        &format!("the <inertial> of link \"{link}\""),
    );
    let m = inertial.mass;
    // Mass is finite and non-negative.
    if !m.is_finite() || m < 0.0 {
        sink.error(
            inertial.mass_pos,
            format!("<mass> of link \"{link}\" is {m}; expected a finite mass ≥ 0"),
        );
        return;
    }
    if m > MAX_MAGNITUDE {
        sink.error(
            inertial.mass_pos,
            format!("<mass> of link \"{link}\" is {m:e} kg; expected at most {MAX_MAGNITUDE:e} kg"),
        );
        return;
    }
    let [ixx, ixy, ixz, iyy, iyz, izz] = inertial.inertia;
    if !inertial.inertia.iter().all(|x| x.is_finite()) {
        sink.error(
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
        sink.error(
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
            sink.error(
                inertial.mass_pos,
                format!("link \"{link}\" has zero mass but a non-zero <inertia>; a massless body has no inertia"),
            );
        }
        return;
    }
    // The inertia tensor about the centre of mass is positive semi-definite, and its principal moments
    // satisfy the triangle inequality (each ≤ the sum of the other two), as for any distribution of mass.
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
        sink.error(
            inertial.inertia_pos,
            format!(
                "<inertia> of link \"{link}\" is not positive semi-definite: principal moments {:.6e}, {:.6e}, {:.6e}",
                eig[0], eig[1], eig[2]
            ),
        );
    } else if eig[0] + eig[1] < eig[2] - tol {
        sink.error(
            inertial.inertia_pos,
            format!(
                "<inertia> of link \"{link}\" violates the triangle inequality: principal moments {:.6e} + {:.6e} < {:.6e}",
                eig[0], eig[1], eig[2]
            ),
        );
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

    fn errors(body: &str) -> String {
        let text = format!("<robot name=\"r\">\n{body}\n</robot>");
        let urdf = crate::urdf::parse("r.urdf", &text).unwrap();
        match check(&urdf) {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        }
    }

    const INERTIAL: &str = r#"<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>"#;

    fn joint(name: &str, kind: &str, parent: &str, child: &str) -> String {
        format!(
            r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><axis xyz="0 0 1"/></joint>"#
        )
    }

    #[test]
    fn each_rule_names_the_element() {
        let l = |n: &str| format!(r#"<link name="{n}">{INERTIAL}</link>"#);
        let ok = format!("{}{}{}", l("a"), l("b"), joint("j", "revolute", "a", "b"));
        assert_eq!(errors(&ok), "");
        let cases: Vec<(String, &str)> = vec![
            (
                format!("{}{}{}", l("a"), l("a"), joint("j", "revolute", "a", "a")),
                "link \"a\" is defined twice",
            ),
            (
                format!("{}{}{}", l("a"), l("b"), joint("j", "revolute", "a", "c")),
                "unknown child link \"c\"",
            ),
            (
                format!("{}{}{}", l("a"), l("b"), l("c")) + &joint("j", "revolute", "a", "b"),
                "second root",
            ),
            (
                format!(
                    "{}{}{}{}",
                    l("a"),
                    l("b"),
                    joint("j", "revolute", "a", "b"),
                    joint("k", "revolute", "b", "a")
                ),
                "no root link",
            ),
            (
                format!(
                    "{}{}{}{}{}",
                    l("a"),
                    l("b"),
                    l("c"),
                    joint("j", "revolute", "a", "b"),
                    joint("k", "prismatic", "a", "c")
                ),
                "moving branch at link \"a\"",
            ),
            (
                format!("{}{}{}", l("a"), l("b"), joint("j", "floating", "a", "b")),
                "joint \"j\" is floating",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    l("b"),
                    joint("j", "revolute", "a", "b").replace("0 0 1", "0 0 0")
                ),
                "a zero axis",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    r#"<link name="b"><inertial><mass value="-1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#,
                    joint("j", "revolute", "a", "b")
                ),
                "<mass> of link \"b\" is -1",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    r#"<link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3"/></inertial></link>"#,
                    joint("j", "revolute", "a", "b")
                ),
                "violates the triangle inequality",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    r#"<link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#,
                    joint("j", "revolute", "a", "b")
                ),
                "not positive semi-definite",
            ),
            (
                format!(
                    "{}{}{}{}",
                    l("a"),
                    l("b"),
                    joint("j", "revolute", "a", "b"),
                    r#"<time_varying link="zz" mass="true"/>"#
                ),
                "names an unknown link \"zz\"",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    r#"<link name="b"><time_varying mass="true"/></link>"#,
                    joint("j", "revolute", "a", "b")
                ),
                "has no <inertial>",
            ),
        ];
        for (body, want) in cases {
            let e = errors(&body);
            assert!(e.starts_with("r.urdf:"), "{e}");
            assert!(e.contains(want), "{want:?} not in {e:?}");
        }
    }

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
