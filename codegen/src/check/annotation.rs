//! The rules of `<time_varying>` annotations: they name existing links, once each, that carry mass and move,
//! and say how the matter crosses the link's boundary in a way the model can use.

use std::collections::HashMap;

use super::{Tree, MAX_MAGNITUDE};
use crate::diag::{Errors, Pos};
use crate::urdf::{Annotation, FluxKind, JointKind, Urdf};

/// Each annotation names an existing link, at most once, marks something as varying, and its link has an
/// `<inertial>`, the nominal mass (zero for a vessel that starts empty, a gripper before it picks up a
/// part; a negative one is refused as any link's is) and the centre of mass, and is not the fixed
/// root (`root`, when the tree has exactly one), whose mass never moves. Returns, for each link, the index of
/// its annotation.
pub(super) fn check_annotations(
    urdf: &Urdf,
    link_index: &HashMap<&str, usize>,
    root: Option<usize>,
    errors: &mut Errors,
) -> Vec<Option<usize>> {
    let mut annotation: Vec<Option<usize>> = vec![None; urdf.links.len()];
    for (k, a) in urdf.annotations.iter().enumerate() {
        let Some(&l) = link_index.get(a.link.as_str()) else {
            let hint = super::tree::link_hint(urdf, &a.link);
            errors.error(
                a.pos,
                format!("<time_varying> names an unknown link \"{}\"{hint}", a.link),
            );
            continue;
        };
        if let Some(first) = annotation[l] {
            let p: Pos = urdf.annotations[first].pos;
            errors.error(
                a.pos,
                format!(
                    "link \"{}\" is annotated <time_varying> twice (first at {}:{})",
                    a.link, p.line, p.col
                ),
            );
            continue;
        }
        annotation[l] = Some(k);
        check_flux(a, errors);
        if !a.mass && !a.inertia {
            errors.error(
                a.pos,
                format!("<time_varying> of link \"{}\" marks neither mass nor inertia as varying; remove it or set one to \"true\"", a.link),
            );
        }
        match &urdf.links[l].inertial {
            None => errors.error(
                a.pos,
                format!("link \"{}\" is annotated <time_varying> but has no <inertial>: give its nominal mass, centre of mass and inertia", a.link),
            ),
            // A varying inertia on a mass that stays zero is a massless body's inertia, which no body has.
            Some(i) if !a.mass && i.mass == 0.0 => errors.error(
                a.pos,
                format!("link \"{}\" is annotated with a time-varying inertia but its mass is 0 and constant: a massless body has no inertia; annotate the mass too (mass=\"true\") or give the link its mass", a.link),
            ),
            _ => {}
        }
        if root == Some(l) {
            errors.error(
                a.pos,
                format!(
                    "link \"{}\" is the fixed root: its mass never moves, so it cannot vary",
                    a.link
                ),
            );
        }
    }
    annotation
}

/// An annotated link hangs from a moving joint somewhere between it and the root: one fixed to the root
/// through fixed joints only never moves, so its mass does not enter the dynamics and annotating it is a
/// mistake (the root itself is refused by [`check_annotations`]).
pub(super) fn check_annotated_links_move(
    urdf: &Urdf,
    link_index: &HashMap<&str, usize>,
    tree: &Tree,
    annotation: &[Option<usize>],
    root: usize,
    errors: &mut Errors,
) {
    for (l, a) in annotation.iter().enumerate() {
        let Some(k) = *a else { continue };
        if l == root {
            continue;
        }
        let mut link = l;
        let mut moves = false;
        let mut held = Vec::new();
        while let Some(j) = tree.parent_joint[link] {
            let joint = &urdf.joints[j];
            if joint.kind != JointKind::Fixed {
                moves = true;
                break;
            }
            if joint.held.is_some_and(|(kind, _)| kind != JointKind::Fixed) {
                held.push(format!("{:?}", joint.name));
            }
            link = link_index[joint.parent.0.as_str()];
        }
        if !moves {
            let a = &urdf.annotations[k];
            // Where `lock` or `tip` made it so, the joints that would move it say why a link the file
            // moves is still here.
            let by = match held.as_slice() {
                [] => String::new(),
                [one] => format!(" once joint {one} is held still (lock or tip)"),
                many => format!(
                    " once joints {} are held still (lock or tip)",
                    many.join(", ")
                ),
            };
            errors.error(
                a.pos,
                format!(
                    "link \"{}\" is annotated <time_varying> but is fixed to the root link{by}: it never moves, so its mass does not enter the dynamics",
                    a.link
                ),
            );
        }
    }
}

/// A jet is a mass flow through a point with a velocity: it needs `port` and `velocity`, both finite and of
/// a robot's size, and a varying mass (its thrust is ṁ u). The other fluxes have no port: a `port` or
/// `velocity` beside them would be silently ignored, so it is refused.
fn check_flux(a: &Annotation, errors: &mut Errors) {
    let (kind, at) = a.flux;
    let link = &a.link;
    let attributes = [("port", &a.port, "m"), ("velocity", &a.velocity, "m/s")];
    if kind != FluxKind::Jet {
        for (key, value, _) in attributes {
            if let Some((_, pos)) = value {
                errors.error(
                    *pos,
                    format!(
                        "<time_varying> of link \"{link}\": {key} is read only with flux=\"jet\", and this flux is \"{}\"",
                        kind.as_str()
                    ),
                );
            }
        }
        return;
    }
    if !a.mass {
        errors.error(
            at,
            format!("<time_varying> of link \"{link}\": flux=\"jet\" needs mass=\"true\": a jet's thrust is the mass rate times its velocity"),
        );
    }
    for (key, value, unit) in attributes {
        match value {
            None => errors.error(
                at,
                format!("<time_varying> of link \"{link}\": flux=\"jet\" needs {key}=\"x y z\" (in the link frame, {unit})"),
            ),
            Some((v, pos)) if !v.iter().all(|x| x.is_finite()) => errors.error(
                *pos,
                format!("<time_varying> of link \"{link}\": {key}={v:?}: every value must be finite"),
            ),
            Some((v, pos)) if v.iter().any(|x| x.abs() > MAX_MAGNITUDE) => errors.error(
                *pos,
                format!("<time_varying> of link \"{link}\": {key}={v:?}: expected values of at most {MAX_MAGNITUDE:e} in magnitude ({unit})"),
            ),
            Some(_) => {}
        }
    }
}
