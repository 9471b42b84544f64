//! Body frames slid along their joints' axes: Denavit and Hartenberg's choice of origin, made for a URDF
//! whose frames were placed elsewhere, where it makes the generated code shorter. Between [`crate::chain`]
//! and [`crate::dynamics`].
//!
//! A revolute joint's rotation leaves every point of its axis in place, so the frame of the body it moves can
//! have its origin anywhere on that axis: moved by t along the unit axis a, the joint's offset in the parent
//! becomes p + t R_o a and every point of the body, in its frame, x − t a. The motion of every point of the
//! robot is the same, so M, C, F, g, the forward dynamics and the energies are the same functions to the
//! rounding (tested), and nothing the user sees is stated in the new frames:
//!
//! - φ0 keeps the meaning the file gives it, the body's standard parameters about its URDF joint frame:
//!   [`crate::dynamics`] carries them to the slid origin symbolically (`Body::origin_shift`);
//! - the regressors are derived in the frames as written, where φ0 is stated (in the slid frames each of
//!   its columns is a combination of the slid body's columns: the Gen3's 2757 operations become 3434);
//! - the slid chain moves its links' frames and its elements' centres of mass and ports with the origins,
//!   so the links' frames are the file's either way: derived both ways, each set (poses, Jacobians, J̇ q̇)
//!   is taken through the slid frames where that is a tenth shorter or more (the iiwa 14's J̇ q̇, 294
//!   operations against 380; every other set of the five slid arms as written).
//!
//! The rule, for each revolute joint from the root: among the slides that zero one component of the
//! joint's offset or of the next joint's (a Gen3 joint's `0 0.005375 -0.12838` before an axis along −y
//! becomes `0 0 -0.12838`), the one that leaves the fewest nonzero components, none where nothing is gained.
//! Fewer offsets is not always less code, and the one pass shares less between dynamics and regressor in
//! different frames, so [`crate::load`] derives the robot both ways and keeps the slid frames only where the
//! generated code has fewer operations in all and at most 2 % more in `control_step` (BENCHMARKS.md §1,
//! tenth session: the Gen3, the iiwa 14, the Kinova Jaco2, the UR5 and the UR10 slid; M 3–21 % fewer
//! operations, C 2–9 %, the forward dynamics 1–12 %; twenty-eighth session: the 2 %).

use std::fmt;

use crate::chain::{mat_vec, Chain, Flux, Motion};

/// A frame slid along its joint's axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Slid {
    /// The joint whose body frame moved.
    pub joint: String,
    /// How far along its unit axis, m.
    pub by: f64,
}

impl fmt::Display for Slid {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // To the nanometre: the slide solves for a component's zero, so its last digits are rounding (and
        // a slide that rounds to nothing reads 0, not -0).
        write!(
            f,
            "joint \"{}\" by {} m",
            self.joint,
            (self.by * 1e9).round() / 1e9 + 0.0
        )
    }
}

/// A component of an axis this large can be solved for; smaller ones would slide a frame far away.
const MIN_COMPONENT: f64 = 0.5;

/// The longest chain weighed slid: the second derivation costs the generator its time again, and on longer
/// chains the one pass loses more sharing than the terms gain (the 24-joint chain of BENCHMARKS.md §4: its
/// generation 1.8–2.7 s to 2.5–3.1 s, and the slid frames rejected, `control_step` 95,321 operations
/// against 90,797).
pub const MAX_JOINTS: usize = 12;

/// `chain` with its body frames slid by the rule, or `None` where the rule slides none or the chain is
/// longer than [`MAX_JOINTS`].
pub fn slid(chain: &Chain) -> Option<Chain> {
    if chain.joints.len() > MAX_JOINTS {
        return None;
    }
    let mut out = chain.clone();
    for k in 0..out.joints.len() {
        if out.joints[k].motion != Motion::Revolute {
            continue;
        }
        let axis = out.joints[k].axis;
        let in_parent = mat_vec(&out.joints[k].origin.r, &axis);
        let next = out.joints.get(k + 1).map(|j| j.origin.p);
        if let Some(slide) = best(out.joints[k].origin.p, in_parent, next, axis) {
            apply(&mut out, k, slide);
        }
    }
    (!out.slid.is_empty()).then_some(out)
}

/// A slide by `t` that zeroes component `zero` of the joint's own offset (`own: true`) or of the next
/// joint's.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Slide {
    t: f64,
    own: bool,
    zero: usize,
}

/// The offsets after `slide`: the component it zeroes set to 0 exactly (not to a rounding's residue).
fn moved(
    own: [f64; 3],
    in_parent: [f64; 3],
    next: Option<[f64; 3]>,
    axis: [f64; 3],
    s: Slide,
) -> ([f64; 3], Option<[f64; 3]>) {
    let mut own = [0, 1, 2].map(|i| own[i] + s.t * in_parent[i]);
    let mut next = next.map(|p| [0, 1, 2].map(|i| p[i] - s.t * axis[i]));
    match (s.own, next.as_mut()) {
        (true, _) => own[s.zero] = 0.0,
        (false, Some(p)) => p[s.zero] = 0.0,
        (false, None) => unreachable!("a slide zeroing the next offset has a next joint"),
    }
    (own, next)
}

/// The slide with the fewest nonzero offset components, if it has fewer than none; of equals, the shortest.
fn best(
    own: [f64; 3],
    in_parent: [f64; 3],
    next: Option<[f64; 3]>,
    axis: [f64; 3],
) -> Option<Slide> {
    let nonzero = |p: &[f64; 3]| p.iter().filter(|x| **x != 0.0).count();
    let before = nonzero(&own) + next.as_ref().map_or(0, nonzero);
    let mut candidates = Vec::new();
    for i in 0..3 {
        if own[i] != 0.0 && in_parent[i].abs() >= MIN_COMPONENT {
            let t = -own[i] / in_parent[i];
            candidates.push(Slide {
                t,
                own: true,
                zero: i,
            });
        }
        if let Some(p) = next {
            if p[i] != 0.0 && axis[i].abs() >= MIN_COMPONENT {
                let t = p[i] / axis[i];
                candidates.push(Slide {
                    t,
                    own: false,
                    zero: i,
                });
            }
        }
    }
    let cost = |s: &Slide| {
        let (o, n) = moved(own, in_parent, next, axis, *s);
        nonzero(&o) + n.as_ref().map_or(0, nonzero)
    };
    candidates
        .into_iter()
        .filter(|s| cost(s) < before)
        .min_by(|a, b| cost(a).cmp(&cost(b)).then(a.t.abs().total_cmp(&b.t.abs())))
}

/// Slides body `k`'s frame: its joint's offset, the next joint's, its links' frames and its elements'
/// points move; its constant parameters stay about the URDF joint frame, with the shift recorded.
fn apply(chain: &mut Chain, k: usize, s: Slide) {
    let axis = chain.joints[k].axis;
    let in_parent = mat_vec(&chain.joints[k].origin.r, &axis);
    let next = chain.joints.get(k + 1).map(|j| j.origin.p);
    let (own, next) = moved(chain.joints[k].origin.p, in_parent, next, axis, s);
    chain.joints[k].origin.p = own;
    if let Some(p) = next {
        chain.joints[k + 1].origin.p = p;
    }
    let shift = axis.map(|x| s.t * x);
    let back = |p: [f64; 3]| [0, 1, 2].map(|i| p[i] - shift[i]);
    for frame in chain.frames.iter_mut().filter(|f| f.body == Some(k)) {
        frame.pose.p = back(frame.pose.p);
    }
    let body = &mut chain.bodies[k];
    body.origin_shift = [0, 1, 2].map(|i| body.origin_shift[i] + shift[i]);
    for el in &mut body.varying {
        el.com = back(el.com);
        if let Flux::Jet { port, .. } = &mut el.flux {
            *port = back(*port);
        }
    }
    chain.slid.push(Slid {
        joint: chain.joints[k].name.clone(),
        by: s.t,
    });
}

#[cfg(test)]
// The Gen3's approximations of π/2 and π are what is tested.
#[allow(clippy::approx_constant)]
mod tests {
    use super::*;

    /// The header's slide, to the nanometre: one that rounds to nothing reads 0, not -0.
    #[test]
    fn a_slide_is_shown_to_the_nanometre_without_a_negative_zero() {
        let slid = |by| {
            Slid {
                joint: "j".into(),
                by,
            }
            .to_string()
        };
        assert_eq!(slid(-1e-12), "joint \"j\" by 0 m");
        assert_eq!(slid(-0.0333333333333), "joint \"j\" by -0.033333333 m");
    }

    /// The Gen3's second joint: its offset's y component lies along its own axis (−y of the parent, 3.7e-6
    /// rad off) and is slid away; the z component and the next joint's stay.
    #[test]
    fn an_offset_along_the_axis_is_slid_away() {
        let alpha: f64 = 1.5708;
        let in_parent = [0.0, -alpha.sin(), alpha.cos()];
        let own = [0.0, 0.005375, -0.12838];
        let next = Some([0.0, -0.21038, -0.006375]);
        let s = best(own, in_parent, next, [0.0, 0.0, 1.0]).unwrap();
        assert!(s.own && s.zero == 1, "{s:?}");
        assert!((s.t - 0.005375 / alpha.sin()).abs() < 1e-15);
        let (o, n) = moved(own, in_parent, next, [0.0, 0.0, 1.0], s);
        assert_eq!(o[..2], [0.0, 0.0]);
        assert!((o[2] - (-0.12838 + s.t * alpha.cos())).abs() < 1e-15);
        assert_eq!(n.unwrap()[..2], [0.0, -0.21038]);
    }

    /// Nothing is slid where no slide removes a component: the Gen3's first joint (an offset along its
    /// axis, but the next offset gains what it loses) and a joint whose offset is across its axis.
    #[test]
    fn no_slide_without_a_gain() {
        let pi: f64 = 3.1416;
        let first = best(
            [0.0, 0.0, 0.15643],
            [0.0, -pi.sin(), pi.cos()],
            Some([0.0, 0.005375, -0.12838]),
            [0.0, 0.0, 1.0],
        );
        assert_eq!(first, None);
        let across = best(
            [0.3, 0.0, 0.0],
            [0.0, 0.0, 1.0],
            Some([0.2, 0.0, 0.0]),
            [0.0, 0.0, 1.0],
        );
        assert_eq!(across, None);
    }

    /// The chain of a reference arm (`tests/fixtures/reference/`), as `load` builds it.
    fn reference_chain(name: &str) -> Chain {
        let path = format!(
            "{}/../tests/fixtures/reference/{name}",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(&path).unwrap();
        let urdf = crate::urdf::parse(name, &text).unwrap();
        let checked = crate::check::check(&urdf).unwrap();
        crate::chain::build(&checked)
    }

    /// Slid frames are the same robot: every term and every link frame of the Kinova Jaco2, the UR5 and the
    /// iiwa 14 (the rule slides three joints, one and four) equal to the frames as written at random
    /// states, to the rounding; φ0 and the regressor's columns the file's. The iiwa 14's J̇ q̇ is taken
    /// through the slid frames, so its frames are compared derived both ways.
    #[test]
    fn slid_frames_are_the_same_robot() {
        use crate::eval::{Evaluator, State};
        let options = crate::Options::default();
        let frames_slid: [(&str, usize, &[&str]); 3] = [
            ("kinova.urdf", 3, &[]),
            ("ur5.urdf", 1, &[]),
            ("iiwa14.urdf", 4, &["J̇q̇"]),
        ];
        for (name, slides, frames_slid) in frames_slid {
            let chain = reference_chain(name);
            let slid = slid(&chain).expect("the rule slides");
            assert_eq!(slid.slid.len(), slides, "{name}: {:?}", slid.slid);
            let written = crate::dynamics::derive(&chain, &options);
            let moved = crate::dynamics::derive_in(&chain, Some(&slid), &options);
            // The sets of frames taken through the slid frames are those compared below to rounding.
            let sets: Vec<&str> = moved.frames_slid.iter().map(|(set, _, _)| *set).collect();
            assert_eq!(sets, frames_slid, "{name}");
            let names = |m: &crate::SymbolicModel| {
                m.phi0.iter().map(|p| p.name.clone()).collect::<Vec<_>>()
            };
            assert_eq!(names(&written), names(&moved));
            let (a, b) = (Evaluator::new(&written), Evaluator::new(&moved));
            let n = chain.joints.len();
            let mut rng = crate::SplitMix64::new(0x51d3);
            for _ in 0..4 {
                let mut v = |scale: f64| {
                    (0..n)
                        .map(|_| rng.uniform(-scale, scale))
                        .collect::<Vec<_>>()
                };
                let state = State {
                    q: v(3.0),
                    qd: v(2.0),
                    v: v(2.0),
                    a: v(5.0),
                    tau: v(10.0),
                    phi1: vec![],
                    phi2: vec![],
                };
                let (x, y) = (a.eval(&state).unwrap(), b.eval(&state).unwrap());
                for ((key, xs), (_, ys)) in x.blocks().zip(y.blocks()) {
                    let scale = xs.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                    for (p, q) in xs.iter().zip(ys) {
                        assert!(
                            (p - q).abs() <= 1e-12 * scale,
                            "{name} {key}: {p} against {q}"
                        );
                    }
                }
                for (f, g) in x.frames().iter().zip(y.frames()) {
                    assert_eq!(f.link, g.link);
                    let parts = |v: &crate::eval::FrameValues| {
                        [
                            v.position.clone(),
                            v.rotation.clone(),
                            v.jacobian.clone(),
                            v.bias.clone(),
                        ]
                    };
                    for (xs, ys) in parts(f).iter().zip(parts(g).iter()) {
                        let scale = xs.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                        for (p, q) in xs.iter().zip(ys) {
                            assert!(
                                (p - q).abs() <= 1e-12 * scale,
                                "{name} frame {}: {p} against {q}",
                                f.link
                            );
                        }
                    }
                }
            }
        }
    }

    /// A time-varying element on a slid body (the second, so that its jet's moment about the slid origin
    /// reaches the first joint): its mass and inertia (φ1), their rates (F) and the jet's thrust (Q) move
    /// with the origin, so that every term is the same at random φ1 and φ2 too.
    #[test]
    fn a_leaking_vessel_on_a_slid_body_is_the_same_robot() {
        use crate::eval::{Evaluator, State};
        let text = r#"<robot name="r">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.1 0.02 0.3"/><mass value="2"/>
    <inertia ixx="0.1" ixy="0.01" ixz="0" iyy="0.12" iyz="0" izz="0.05"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.4"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
  <link name="fore"><inertial><origin xyz="0.2 0 0.05"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="arm"/><child link="fore"/>
    <origin xyz="0.3 0.1 0.25" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
  <link name="vessel"><inertial><origin xyz="0.05 0.01 0.02"/><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.002"/></inertial>
    <time_varying mass="true" inertia="true" flux="jet" port="0 0.05 0.1" velocity="0 1.5 0"/></link>
  <joint name="mount" type="fixed"><parent link="fore"/><child link="vessel"/><origin xyz="0.1 0 0.2"/></joint>
</robot>"#;
        let urdf = crate::urdf::parse("r.urdf", text).unwrap();
        let checked = crate::check::check(&urdf).unwrap();
        let chain = crate::chain::build(&checked);
        let moved = slid(&chain).expect("the joints' offsets lie partly along their axes");
        let joints: Vec<&str> = moved.slid.iter().map(|s| s.joint.as_str()).collect();
        assert_eq!(joints, ["j1", "j2"]);
        let options = crate::Options::default();
        let written = crate::dynamics::derive(&chain, &options);
        let other = crate::dynamics::derive_in(&chain, Some(&moved), &options);
        let (a, b) = (Evaluator::new(&written), Evaluator::new(&other));
        let p1 = written.phi1.len();
        assert!(p1 > 0);
        let mut rng = crate::SplitMix64::new(0x7e55e1);
        for _ in 0..4 {
            let mut v = |k: usize, scale: f64| {
                (0..k)
                    .map(|_| rng.uniform(-scale, scale))
                    .collect::<Vec<_>>()
            };
            let phi1 = written.phi1.iter().map(|p| p.value * 1.5).collect();
            let state = State {
                q: v(2, 3.0),
                qd: v(2, 2.0),
                v: v(2, 2.0),
                a: v(2, 5.0),
                tau: v(2, 1.0),
                phi1,
                phi2: v(p1, 1.0),
            };
            let (x, y) = (a.eval(&state).unwrap(), b.eval(&state).unwrap());
            for ((key, xs), (_, ys)) in x.blocks().zip(y.blocks()) {
                let scale = xs.iter().fold(1.0f64, |m, v| m.max(v.abs()));
                for (p, q) in xs.iter().zip(ys) {
                    assert!((p - q).abs() <= 1e-12 * scale, "{key}: {p} against {q}");
                }
            }
        }
    }

    /// `load` keeps the slid dynamics where they are shorter and the one pass is not longer (the Kinova
    /// Jaco2: its header says so), the frames as written where nothing is gained (the Panda, whose offsets
    /// the rule cannot reduce).
    #[test]
    fn load_keeps_the_slid_frames_where_they_are_shorter() {
        let load = |name: &str| {
            let path = format!(
                "{}/../tests/fixtures/reference/{name}",
                env!("CARGO_MANIFEST_DIR")
            );
            let text = std::fs::read_to_string(&path).unwrap();
            crate::load(name, &text, &crate::Options::default()).unwrap()
        };
        let kinova = load("kinova.urdf");
        let (ops_slid, ops_written) = kinova.chain.slide_weighed.expect("weighed and kept");
        assert!(ops_slid < ops_written, "{ops_slid} against {ops_written}");
        assert_eq!(kinova.chain.slid.len(), 3);
        let header = crate::header("kinova.urdf", &kinova, "Kinova");
        assert!(
            header.contains("// Body frames slid along their joints' axes")
                && header.contains("joint \"j2s6s200_joint_1\" by -0.11875 m"),
            "{header}"
        );
        let panda = load("panda_arm.urdf");
        assert_eq!(panda.chain.slide_weighed, None);
        assert!(slid(&panda.chain).is_none());
        assert!(!crate::header("panda_arm.urdf", &panda, "Panda").contains("slid"));
    }

    /// Of two slides that remove one component each, the shorter; a slide through the next joint's offset
    /// where the own has none to give.
    #[test]
    fn the_shortest_of_equal_slides() {
        let s = best(
            [0.0, 0.0, 0.4],
            [0.0, 0.0, 1.0],
            Some([0.1, 0.0, 0.25]),
            [0.0, 0.0, 1.0],
        )
        .unwrap();
        // −0.4 zeroes the own offset and makes the next one's z 0.65; 0.25 zeroes the next one's z.
        assert_eq!((s.own, s.zero, s.t), (false, 2, 0.25));
    }
}
