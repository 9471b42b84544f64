//! The checked URDF tree as a serial chain of rigid bodies.
//!
//! Each moving joint starts a body. Links on fixed joints are lumped into the body they hang from: their
//! inertial data are added to its constant standard parameters (mass, first moment, inertia about the body
//! frame's origin, which are linear and so simply add up). Annotated links are the exception: they stay
//! separate elements of their body, with a fixed centre of mass and their own time-varying mass and/or
//! inertia, so that the model can take those as inputs.
//!
//! Building the chain refuses nothing: [`crate::check`] has refused everything that cannot be modelled,
//! including annotations on links that never move, and its magnitude rule keeps every composed pose and
//! lumped parameter finite.

use crate::check::Checked;
use crate::urdf::{JointKind, Origin};

/// A rigid transform: `x_parent = r · x_child + p`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation.
    pub r: [[f64; 3]; 3],
    /// Translation.
    pub p: [f64; 3],
}

impl Pose {
    /// The identity.
    pub const IDENTITY: Pose = Pose {
        r: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        p: [0.0; 3],
    };

    /// The pose of a URDF `<origin>`: R = Rz(yaw) Ry(pitch) Rx(roll).
    pub fn from_origin(o: &Origin) -> Pose {
        Pose {
            r: rpy_matrix(o.rpy),
            p: o.xyz,
        }
    }

    /// `self · other`.
    pub fn then(&self, other: &Pose) -> Pose {
        Pose {
            r: mat_mul(&self.r, &other.r),
            p: add(mat_vec(&self.r, &other.p), self.p),
        }
    }
}

/// Rotation matrix of roll, pitch, yaw about fixed x, y, z. An angle within [`crate::snap::DEFAULT`]
/// (1e-11 rad) of a multiple of π/2 is taken as that multiple, its sine and cosine exactly 0 and ±1, so that
/// an axis-aligned frame stays exactly axis-aligned and the generator does not emit terms of size 1e-12:
/// real URDFs write π/2 with 11 digits (`1.57079632679`, the UR and Kinova descriptions), whose cosine is
/// 5e-12, and without the snap every product through that frame is carried as a sum (the Kinova arm's code
/// doubles). The change is below what such a file's digits can say, and far below the 1e-9 to which the
/// models are tested against Pinocchio on those very files. π written to 10 digits (`3.141592654`, 4.1e-10
/// off) is kept as written: snapped, it moved a real arm's terms by 2e-9 (see [`crate::snap::DEFAULT`]).
/// The angles are snapped, not the matrix's entries: an angle further off, such as the Kinova Gen3's
/// `1.5708` (3.7e-6 rad from π/2), has a cosine far from 0 and a sine within 1e-11 of 1, and snapping only
/// the entries near 0 and ±1 made a matrix that is not a rotation (its columns' norms off by 7e-12, enough
/// that Y φ and M a + C v + g parted by 2.5e-11 relative); such an angle is kept as written.
pub fn rpy_matrix([roll, pitch, yaw]: [f64; 3]) -> [[f64; 3]; 3] {
    let (sr, cr) = sin_cos_snapped(roll);
    let (sp, cp) = sin_cos_snapped(pitch);
    let (sy, cy) = sin_cos_snapped(yaw);
    let r = [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ];
    // −0 as 0, so that the generated code's constants do not depend on the signs of zero products.
    r.map(|row| row.map(|x| if x == 0.0 { 0.0 } else { x }))
}

/// The sine and cosine of an angle, exact for an angle within [`crate::snap::DEFAULT`] rad of a multiple of π/2.
fn sin_cos_snapped(angle: f64) -> (f64, f64) {
    let (quarters, off) = crate::snap::nearest_quarter_turn(angle);
    if off < crate::snap::DEFAULT {
        match quarters.rem_euclid(4.0) as u8 {
            0 => (0.0, 1.0),
            1 => (1.0, 0.0),
            2 => (0.0, -1.0),
            _ => (-1.0, 0.0),
        }
    } else {
        angle.sin_cos()
    }
}

/// `a · b`.
pub fn mat_mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// `a · v`.
pub fn mat_vec(a: &[[f64; 3]; 3], v: &[f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

/// `a × b`.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Motion {
    /// Rotation by q about the axis (revolute and continuous joints; limits do not enter the dynamics).
    Revolute,
    /// Translation by q along the axis.
    Prismatic,
}

/// A moving joint of the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainJoint {
    /// Joint name.
    pub name: String,
    /// How it moves.
    pub motion: Motion,
    /// The joint frame at q = 0 in the previous body's frame (fixed joints in between composed in).
    pub origin: Pose,
    /// Unit axis in the joint frame.
    pub axis: [f64; 3],
    /// Its travel, speed and effort limits.
    pub limit: JointLimit,
}

/// A moving joint's limits as a generated model carries them (`tvdyn::model::JointLimit`, no term reads
/// them): the URDF's `<limit>` as written, its travel 0 to 0 where `lower` or `upper` is left out (the
/// URDF's defaults, as urdfdom reads them); the travel of a continuous joint or of one without `<limit>`
/// −∞ to ∞, and a speed or effort left out ∞.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointLimit {
    /// Lower end of the travel, rad or m.
    pub lower: f64,
    /// Upper end.
    pub upper: f64,
    /// Largest speed, rad/s or m/s.
    pub velocity: f64,
    /// Largest torque or force, N·m or N.
    pub effort: f64,
}

impl JointLimit {
    fn of(joint: &crate::urdf::Joint) -> Self {
        let unlimited = JointLimit {
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            velocity: f64::INFINITY,
            effort: f64::INFINITY,
        };
        let Some(limit) = joint.limit else {
            return unlimited;
        };
        let (lower, upper) = match joint.kind {
            JointKind::Continuous => (unlimited.lower, unlimited.upper),
            _ => (limit.lower.unwrap_or(0.0), limit.upper.unwrap_or(0.0)),
        };
        JointLimit {
            lower,
            upper,
            velocity: limit.velocity.unwrap_or(f64::INFINITY),
            effort: limit.effort.unwrap_or(f64::INFINITY),
        }
    }
}

/// Standard inertial parameters about a body frame's origin, in that frame: linear in the mass
/// distribution, so that lumped links add up.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StdParams {
    /// Mass.
    pub m: f64,
    /// First moment m·c.
    pub h: [f64; 3],
    /// Inertia about the origin: xx, xy, xz, yy, yz, zz.
    pub i: [f64; 6],
}

impl StdParams {
    /// The parameters of a mass `m` with centre `c` and inertia `ic` (about c, in the frame rotated by `r`).
    pub fn of(m: f64, c: [f64; 3], r: &[[f64; 3]; 3], ic: [f64; 6]) -> StdParams {
        let rot = rotate_inertia(r, ic);
        let mut p = StdParams {
            m,
            h: c.map(|x| m * x),
            i: rot,
        };
        p.add_point_mass(m, c);
        p
    }

    /// Adds the parallel-axis term m(|c|² 1 − c cᵀ).
    fn add_point_mass(&mut self, m: f64, c: [f64; 3]) {
        let [x, y, z] = c;
        self.i[0] += m * (y * y + z * z);
        self.i[1] -= m * x * y;
        self.i[2] -= m * x * z;
        self.i[3] += m * (x * x + z * z);
        self.i[4] -= m * y * z;
        self.i[5] += m * (x * x + y * y);
    }

    fn add(&mut self, o: &StdParams) {
        self.m += o.m;
        for k in 0..3 {
            self.h[k] += o.h[k];
        }
        for k in 0..6 {
            self.i[k] += o.i[k];
        }
    }
}

/// `r · I · rᵀ` of a symmetric tensor given as xx, xy, xz, yy, yz, zz.
pub fn rotate_inertia(r: &[[f64; 3]; 3], i: [f64; 6]) -> [f64; 6] {
    let full = sym_full(i);
    let mut out = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            out[a][b] = (0..3)
                .map(|k| (0..3).map(|l| r[a][k] * full[k][l] * r[b][l]).sum::<f64>())
                .sum();
        }
    }
    [
        out[0][0], out[0][1], out[0][2], out[1][1], out[1][2], out[2][2],
    ]
}

/// The full matrix of a symmetric tensor given as xx, xy, xz, yy, yz, zz.
pub fn sym_full([xx, xy, xz, yy, yz, zz]: [f64; 6]) -> [[f64; 3]; 3] {
    [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]
}

/// An annotated link: a mass element of its body whose mass and/or inertia vary in time.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeVaryingElement {
    /// The annotated link.
    pub link: String,
    /// Nominal mass, if the mass varies (otherwise it is in the body's constant parameters).
    pub mass: Option<f64>,
    /// Nominal inertia about the centre of mass in the URDF's inertial frame (xx, xy, xz, yy, yz, zz), if it
    /// varies (otherwise it is in the body's constant parameters).
    pub inertia: Option<[f64; 6]>,
    /// Centre of mass in the body frame (fixed).
    pub com: [f64; 3],
    /// Rotation from the URDF's inertial frame to the body frame.
    pub frame: [[f64; 3]; 3],
    /// How its matter joins and leaves it.
    pub flux: Flux,
}

/// How the matter of a time-varying element crosses its boundary (see [`crate::urdf::FluxKind`]), in the
/// body frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Flux {
    /// At rest in the world: the thesis' F term.
    AtRest,
    /// Moving with the body: no F term, no force.
    Comoving,
    /// Through `port` with `velocity` relative to the body, both in the body frame: no F term, and the
    /// thrust ṁ u at the port.
    Jet {
        /// The point where the matter crosses, m.
        port: [f64; 3],
        /// Its velocity relative to the body, m/s.
        velocity: [f64; 3],
    },
}

impl Flux {
    /// The flux of annotation `a`, whose link frame is at `pose` in the body frame.
    fn of(a: &crate::urdf::Annotation, pose: &Pose) -> Flux {
        use crate::urdf::FluxKind;
        match a.flux.0 {
            FluxKind::AtRest => Flux::AtRest,
            FluxKind::Comoving => Flux::Comoving,
            // check: a jet has a port and a velocity.
            FluxKind::Jet => Flux::Jet {
                port: add(
                    mat_vec(&pose.r, &a.port.map_or([0.0; 3], |(p, _)| p)),
                    pose.p,
                ),
                velocity: mat_vec(&pose.r, &a.velocity.map_or([0.0; 3], |(v, _)| v)),
            },
        }
    }
}

/// A rigid body of the chain: everything that moves with one joint.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// Name: the child link of the joint.
    pub name: String,
    /// Constant standard parameters of everything lumped into it.
    pub constant: StdParams,
    /// Its time-varying elements.
    pub varying: Vec<TimeVaryingElement>,
    /// Where the body frame's origin is in the URDF's joint frame, in which `constant` is stated (φ0 as the
    /// file defines it): zero unless [`crate::slide`] slid the frame along its joint's axis.
    pub origin_shift: [f64; 3],
}

/// Where a URDF link is: lumped into a body for the dynamics, never for the kinematics.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// The link.
    pub link: String,
    /// The body it moves with, or `None` for the root and the links fixed to it.
    pub body: Option<usize>,
    /// The link frame in the body frame (or, without a body, in the root frame).
    pub pose: Pose,
}

/// A serial chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// `<robot name>`.
    pub robot: String,
    /// The moving joints, root first; joint k moves body k.
    pub joints: Vec<ChainJoint>,
    /// The bodies.
    pub bodies: Vec<Body>,
    /// Every link of the URDF, in file order.
    pub frames: Vec<Frame>,
    /// The joints held still by the opt-in `lock` ([`crate::lock`]), for the header.
    pub locked: Vec<crate::lock::Locked>,
    /// The angles taken as quarter turns by the opt-in `snap_angles` ([`crate::snap`]), for the header.
    pub snapped: Vec<crate::snap::Snapped>,
    /// The angles kept as written near quarter turns ([`crate::snap::NearTurns`]), for the header's hint.
    pub near_turns: Option<crate::snap::NearTurns>,
    /// The inertial data `accept_inertia` took as written.
    pub accepted_inertia: Vec<crate::check::AcceptedInertia>,
    /// The tolerance they were taken within, rad.
    pub snap_tolerance: f64,
    /// The body frames [`crate::slide`] slid along their joints' axes, for the header.
    pub slid: Vec<crate::slide::Slid>,
    /// The operations of the generated code with the frames slid and as written, where both were derived.
    pub slide_weighed: Option<(usize, usize)>,
}

impl Chain {
    /// The joints that move no mass, root first: joint k moves bodies k, k + 1, … of the chain, and where
    /// none of them has mass, constant or time-varying (a URDF whose last link has no `<inertial>`, such as
    /// Kinova's Gen3 lite), M's row and column k are zero: M is singular and q̈ has no solution, so forward
    /// dynamics returns `None`. The model is the file's; the header and the type's rustdoc say so.
    ///
    /// A prismatic joint moves none either where the bodies after it have a rotational inertia but no mass
    /// (`accept_inertia`'s massless links): a translation turns no body, so its row and column are zero too.
    pub fn joints_moving_no_mass(&self) -> Vec<usize> {
        let massless = |b: &Body, translated: bool| {
            b.varying.is_empty()
                && b.constant.m == 0.0
                && (translated || b.constant.i.iter().all(|&x| x == 0.0))
        };
        let moves_none = |k: &usize| {
            let translated = self.joints[*k].motion == Motion::Prismatic;
            self.bodies[*k..].iter().all(|b| massless(b, translated))
        };
        (0..self.bodies.len()).filter(moves_none).collect()
    }

    /// One line per joint of [`Chain::joints_moving_no_mass`], for the header and the rustdoc.
    pub fn no_mass_lines(&self) -> Vec<String> {
        self.joints_moving_no_mass()
            .into_iter()
            .map(|k| {
                format!(
                    "joint {:?} moves no mass (link {:?} and what follows it have none): M is singular, `forward_dynamics` returns `None`",
                    self.joints[k].name, self.bodies[k].name
                )
            })
            .collect()
    }
}

/// Where a link visited by [`build`] hangs.
enum Attach {
    /// Fixed to the root, at this pose in the root frame: it never moves.
    Root(Pose),
    /// In body `b`, at this pose of the link frame in the body frame.
    Body(usize, Pose),
    /// It is the child of moving joint `j`, whose frame at q = 0 is at this pose in the previous body
    /// (or root) frame: it starts a new body.
    NewBody(usize, Pose),
}

/// Builds the chain of a checked URDF.
pub fn build(checked: &Checked<'_>) -> Chain {
    let urdf = checked.urdf;
    let mut chain = Chain {
        robot: urdf.robot.clone(),
        joints: Vec::new(),
        bodies: Vec::new(),
        frames: Vec::with_capacity(urdf.links.len()),
        locked: Vec::new(),
        snapped: Vec::new(),
        near_turns: None,
        accepted_inertia: checked.accepted_inertia.clone(),
        snap_tolerance: crate::snap::DEFAULT,
        slid: Vec::new(),
        slide_weighed: None,
    };
    let mut frames: Vec<Option<Frame>> = vec![None; urdf.links.len()];
    // Depth first. The tree is serial in its moving joints, so a moving joint is popped only after the one
    // before it in the chain: bodies are numbered in chain order.
    let mut stack: Vec<(usize, Attach)> = vec![(checked.root, Attach::Root(Pose::IDENTITY))];
    while let Some((l, attach)) = stack.pop() {
        let (body, pose) = match attach {
            Attach::Root(pose) => (None, pose),
            Attach::Body(b, pose) => (Some(b), pose),
            Attach::NewBody(j, origin) => {
                let joint = &urdf.joints[j];
                chain.joints.push(moving_joint(joint, origin));
                chain.bodies.push(Body {
                    name: urdf.links[l].name.clone(),
                    constant: StdParams::default(),
                    varying: Vec::new(),
                    origin_shift: [0.0; 3],
                });
                (Some(chain.bodies.len() - 1), Pose::IDENTITY)
            }
        };
        // A link fixed to the root never moves and does not enter the dynamics.
        if let Some(b) = body {
            add_link(checked, &mut chain.bodies[b], l, &pose);
        }
        frames[l] = Some(Frame {
            link: urdf.links[l].name.clone(),
            body,
            pose,
        });
        for &j in checked.child_joints[l].iter().rev() {
            stack.push(attached(checked, j, body, &pose));
        }
    }
    // check: every link is reachable from the root.
    chain.frames = frames.into_iter().flatten().collect();
    debug_assert_eq!(chain.frames.len(), urdf.links.len());
    debug_assert!(
        chain.bodies.iter().all(Body::is_finite),
        "check::MAX_MAGNITUDE keeps every lumped parameter finite"
    );
    chain
}

/// A moving joint of the chain, its axis made a unit vector. Check has refused a zero or non-finite axis;
/// where its Euclidean norm under- or overflows (tiny or huge components), it is scaled by its largest
/// component first.
fn moving_joint(joint: &crate::urdf::Joint, origin: Pose) -> ChainJoint {
    let (axis, _) = joint.axis;
    let norm = axis.iter().map(|x| x * x).sum::<f64>().sqrt();
    let (axis, norm) = if norm.is_finite() && norm > 1e-150 {
        (axis, norm)
    } else {
        let largest = axis.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let scaled = axis.map(|x| x / largest);
        (scaled, scaled.iter().map(|x| x * x).sum::<f64>().sqrt())
    };
    ChainJoint {
        name: joint.name.clone(),
        motion: if joint.kind == JointKind::Prismatic {
            Motion::Prismatic
        } else {
            Motion::Revolute
        },
        origin,
        axis: axis.map(|x| x / norm),
        limit: JointLimit::of(joint),
    }
}

/// The child link of joint `j` and how it attaches, the joint leaving a link at `pose` in `body`'s frame:
/// to the same body (or the root) through a fixed joint, as a new body through a moving one.
fn attached(checked: &Checked<'_>, j: usize, body: Option<usize>, pose: &Pose) -> (usize, Attach) {
    let joint = &checked.urdf.joints[j];
    let child = checked.link_index[joint.child.0.as_str()];
    let to_joint = pose.then(&Pose::from_origin(&joint.origin));
    let to_joint = match joint.held {
        Some((kind, at)) if at != 0.0 => to_joint.then(&held_motion(joint, kind, at)),
        _ => to_joint,
    };
    let next = match (joint.kind, body) {
        (JointKind::Fixed, Some(b)) => Attach::Body(b, to_joint),
        (JointKind::Fixed, None) => Attach::Root(to_joint),
        _ => Attach::NewBody(j, to_joint),
    };
    (child, next)
}

/// The motion of a joint `lock` holds at coordinate `at` (rad about, or m along, its unit axis): the pose of
/// its child at `at` in its frame at q = 0, Rodrigues' rotation or a translation.
fn held_motion(joint: &crate::urdf::Joint, kind: JointKind, at: f64) -> Pose {
    let a = moving_joint(joint, Pose::IDENTITY).axis;
    if kind == JointKind::Prismatic {
        return Pose {
            r: Pose::IDENTITY.r,
            p: a.map(|x| x * at),
        };
    }
    let (s, c) = at.sin_cos();
    let k = 1.0 - c;
    Pose {
        r: [
            [
                c + k * a[0] * a[0],
                k * a[0] * a[1] - s * a[2],
                k * a[0] * a[2] + s * a[1],
            ],
            [
                k * a[1] * a[0] + s * a[2],
                c + k * a[1] * a[1],
                k * a[1] * a[2] - s * a[0],
            ],
            [
                k * a[2] * a[0] - s * a[1],
                k * a[2] * a[1] + s * a[0],
                c + k * a[2] * a[2],
            ],
        ],
        p: [0.0; 3],
    }
}

impl Body {
    /// Whether every parameter is finite (what [`crate::check::MAX_MAGNITUDE`] guarantees).
    fn is_finite(&self) -> bool {
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        finite(&[self.constant.m])
            && finite(&self.constant.h)
            && finite(&self.constant.i)
            && self.varying.iter().all(|e| {
                finite(&e.com)
                    && e.frame.iter().all(|row| finite(row))
                    && finite(e.mass.as_slice())
                    && e.inertia.iter().all(|i| finite(i))
            })
    }
}

/// Adds link `l`, whose frame is at `pose` in the body frame, to `body`.
fn add_link(checked: &Checked<'_>, body: &mut Body, l: usize, pose: &Pose) {
    let urdf = checked.urdf;
    let link = &urdf.links[l];
    let Some(inertial) = &link.inertial else {
        return;
    };
    let frame = Pose::from_origin(&inertial.origin);
    let r = mat_mul(&pose.r, &frame.r);
    let com = add(mat_vec(&pose.r, &inertial.origin.xyz), pose.p);
    let annotation = checked.annotation[l].map(|k| &urdf.annotations[k]);
    match annotation {
        None => body
            .constant
            .add(&StdParams::of(inertial.mass, com, &r, inertial.inertia)),
        Some(a) => {
            // The parts that do not vary stay constant parameters of the body.
            if !a.mass {
                let mut point = StdParams {
                    m: inertial.mass,
                    h: com.map(|x| inertial.mass * x),
                    i: [0.0; 6],
                };
                point.add_point_mass(inertial.mass, com);
                body.constant.add(&point);
            }
            if !a.inertia {
                body.constant.add(&StdParams {
                    m: 0.0,
                    h: [0.0; 3],
                    i: rotate_inertia(&r, inertial.inertia),
                });
            }
            body.varying.push(TimeVaryingElement {
                link: link.name.clone(),
                mass: a.mass.then_some(inertial.mass),
                inertia: a.inertia.then_some(inertial.inertia),
                com,
                frame: r,
                flux: Flux::of(a, pose),
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A joint that moves no mass (the last link without `<inertial>`, as in Kinova's Gen3 lite) is named
    /// in the header and the type's rustdoc; a massless link before a massive one is not such a joint.
    #[test]
    fn a_joint_moving_no_mass_is_named() {
        let arm = |tip: &str, middle: &str| {
            format!(
                r#"<robot name="r">
  <link name="base"/>
  <link name="a"><inertial><mass value="1"/><origin xyz="0.1 0 0"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="b">{middle}</link>
  <link name="tip">{tip}</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="tip"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
</robot>"#
            )
        };
        let mass = r#"<inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;
        let chain = |text: &str| {
            let urdf = crate::urdf::parse("r.urdf", text).unwrap();
            build(&crate::check::check(&urdf).unwrap())
        };
        assert_eq!(chain(&arm("", "")).joints_moving_no_mass(), vec![1, 2]);
        assert_eq!(chain(&arm("", mass)).joints_moving_no_mass(), vec![2]);
        assert_eq!(
            chain(&arm(mass, "")).joints_moving_no_mass(),
            Vec::<usize>::new()
        );
        // A massless tip with an inertia (`accept_inertia`): turned by a revolute joint, it moves; slid by a
        // prismatic one, it does not.
        let spinning = r#"<inertial><mass value="0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;
        let accepted = |text: &str| {
            let urdf = crate::urdf::parse("r.urdf", text).unwrap();
            build(&crate::check::check_accepting(&urdf, &["tip".to_string()]).unwrap())
        };
        let revolute = arm(spinning, mass);
        assert_eq!(
            accepted(&revolute).joints_moving_no_mass(),
            Vec::<usize>::new()
        );
        let slid = revolute.replace(
            r#"<joint name="j3" type="revolute">"#,
            r#"<joint name="j3" type="prismatic">"#,
        );
        assert_eq!(accepted(&slid).joints_moving_no_mass(), vec![2]);
        let code =
            crate::generate("r.urdf", &arm("", mass), "R", &crate::Options::default()).unwrap();
        let line = r#"joint "j3" moves no mass (link "tip" and what follows it have none): M is singular, `forward_dynamics` returns `None`"#;
        assert!(code.contains(&format!("// The {line}.")), "{code}");
        assert!(code.contains(&format!("/// The {line}.")), "{code}");
        let massive =
            crate::generate("r.urdf", &arm(mass, ""), "R", &crate::Options::default()).unwrap();
        assert!(!massive.contains("moves no mass"), "{massive}");
        // Forward dynamics is `None` without computing anything (Form::Singular)...
        let body = |code: &str| {
            let at = code.find("fn forward_dynamics").unwrap();
            let open = at + code[at..].find("> {").unwrap() + 3;
            code[open..open + code[open..].find('}').unwrap()]
                .trim()
                .to_string()
        };
        const NONE: &str = "::core::option::Option::None";
        assert_eq!(body(&code), NONE);
        assert!(code.contains("FD: none, M being singular, 0 operations ("));
        assert!(code.contains(&format!("qdd: {NONE}")), "control_step's q̈");
        assert_ne!(body(&massive), NONE);
        // ... as every form it weighed would have found: the pivot of the joint moving no mass is never
        // positive.
        let options = crate::Options::default();
        let model = crate::load("r.urdf", &arm("", mass), &options).unwrap();
        let mut rng = crate::SplitMix64::new(5);
        for (form, exprs) in &model.forward_dynamics_forms {
            let tape = model.graph.tape(exprs);
            for _ in 0..20 {
                let vars: Vec<f64> = (0..model.graph.var_count())
                    .map(|_| rng.uniform(-2.0, 2.0))
                    .collect();
                let pivot = tape.eval(&vars)[3 + 2];
                assert!(
                    pivot <= 0.0 || pivot.is_nan(),
                    "{form}: pivot of j3 {pivot}"
                );
            }
        }
    }

    #[test]
    fn rpy_is_z_y_x() {
        let r = rpy_matrix([0.0, 0.0, std::f64::consts::FRAC_PI_2]);
        assert_eq!(r, [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
        let r = rpy_matrix([0.3, -0.4, 1.1]);
        // Orthonormal with determinant 1.
        let rt_r = mat_mul(
            &[
                [r[0][0], r[1][0], r[2][0]],
                [r[0][1], r[1][1], r[2][1]],
                [r[0][2], r[1][2], r[2][2]],
            ],
            &r,
        );
        for i in 0..3 {
            for j in 0..3 {
                assert!((rt_r[i][j] - f64::from(u8::from(i == j))).abs() < 1e-15);
            }
        }
    }

    /// The Kinova Gen3 writes π/2 as 1.5708 (3.7e-6 rad off): kept, and still a rotation to rounding; the
    /// Kinova Jaco2's 1.57079632679 (5e-12 off) and Drake's full-precision π are snapped to exact entries.
    #[test]
    #[allow(clippy::approx_constant)] // π/2 and π as URDFs write them are the point
    fn angles_near_quarter_turns_are_snapped_and_others_kept_orthonormal() {
        let r = rpy_matrix([1.5708, 2.1343e-17, -1.1102e-16]);
        assert_eq!(r[0], [1.0, 0.0, 0.0]);
        let (s, c) = 1.5708_f64.sin_cos();
        assert_eq!([r[1][1], r[1][2], r[2][1], r[2][2]], [c, -s, s, c]);
        assert!(s != 1.0 && c != 0.0);
        for i in 0..3 {
            for j in 0..3 {
                let dot: f64 = (0..3).map(|k| r[k][i] * r[k][j]).sum();
                assert!(
                    (dot - f64::from(u8::from(i == j))).abs() < 1e-15,
                    "{i} {j}: {dot}"
                );
            }
        }
        let r = rpy_matrix([1.57079632679, -3.14159265359, std::f64::consts::PI]);
        assert_eq!(r, [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]);
        assert!(r
            .iter()
            .flatten()
            .all(|x| x.to_bits() != (-0.0_f64).to_bits()));
        assert_eq!(
            rpy_matrix([-4.71238898038, 0.0, 0.0]),
            rpy_matrix([1.5707963267948966, 0.0, 0.0])
        );
    }

    #[test]
    fn huge_and_tiny_axes_keep_their_direction() {
        for (axis, unit) in [
            ("1e200 0 0", [1.0, 0.0, 0.0]),
            ("0 1e-200 0", [0.0, 1.0, 0.0]),
        ] {
            let text = format!(
                r#"<robot name="r"><link name="a"/><link name="b"/>
                <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="{axis}"/></joint></robot>"#
            );
            let urdf = crate::urdf::parse("r.urdf", &text).unwrap();
            let checked = crate::check::check(&urdf).unwrap();
            let chain = build(&checked);
            assert_eq!(chain.joints[0].axis, unit, "{axis}");
        }
    }

    #[test]
    fn lumped_parameters_add_up() {
        // Two unit masses at ±x: total mass 2, first moment 0, Izz = 2.
        let mut p = StdParams::of(1.0, [1.0, 0.0, 0.0], &Pose::IDENTITY.r, [0.0; 6]);
        p.add(&StdParams::of(
            1.0,
            [-1.0, 0.0, 0.0],
            &Pose::IDENTITY.r,
            [0.0; 6],
        ));
        assert_eq!(p.m, 2.0);
        assert_eq!(p.h, [0.0; 3]);
        assert_eq!(p.i, [0.0, 0.0, 0.0, 2.0, 0.0, 2.0]);
    }
}
