//! `impl tvdyn::Kinematics`: a private function per frame and per quantity (pose, Jacobian, bias), selected
//! by a constant index (`frame_pose::<K>`: a `match` on a const generic, folded when the method is
//! instantiated, so that a caller pays for its frame alone) or at run time (`frame_pose_at`), all poses and
//! all Jacobians each in one function sharing the chain's transforms, and the terms the table gives the
//! trait (potential energy, centre of mass).

use std::fmt::Write as _;

use super::rust::Scalar;
use super::{strs, struct_value, EmitError, Emitter, LINT_ALLOWS, LINT_ALLOW_CLIPPY};
use crate::sym::Expr;
use crate::terms::{Dim, Input, Owner, Shape, Sizes};

const POSITION: Shape = Shape::Vector(Dim::Const(3));
const ROTATION: Shape = Shape::Matrix(Dim::Const(3), Dim::Const(3));
const JACOBIAN: Shape = Shape::Matrix(Dim::Const(6), Dim::N);
const BIAS: Shape = Shape::Vector(Dim::Const(6));

/// One of the per-frame quantities.
struct Quantity {
    /// The trait's methods are `frame_{name}` and `frame_{name}_at`; the helpers `__tvdyn_frame_{name}_{k}`.
    name: &'static str,
    /// Their arguments.
    inputs: &'static [Input],
    /// What they return (for `N` joints).
    ret: fn(usize) -> String,
}

const QUANTITIES: [Quantity; 3] = [
    Quantity {
        name: "pose",
        inputs: &[Input::Q],
        ret: |_| "::tvdyn::Pose".into(),
    },
    Quantity {
        name: "jacobian",
        inputs: &[Input::Q],
        ret: |n| format!("::tvdyn::Matrix<6, {n}>"),
    },
    Quantity {
        name: "bias",
        inputs: &[Input::Q, Input::Qd],
        ret: |_| "::tvdyn::Vector<6>".into(),
    },
];

impl Emitter<'_> {
    /// `impl T { the frames' constants and helpers }` and `impl tvdyn::Kinematics<N, P1, NF> for T`.
    pub(super) fn kinematics_impl(&self, type_name: &str) -> Result<String, EmitError> {
        let m = self.model;
        let Sizes { n, p1, .. } = self.sizes;
        let nf = m.frames.len();
        let names = strs(m.chain.frames.iter().map(|f| f.link.as_str()));
        let mut helpers = format!(
            "{LINT_ALLOW_CLIPPY}impl {type_name} {{\n\
             /// Frames: one for every link of the URDF.\n\
             pub const NF: usize = {nf};\n\
             /// The links, in the URDF's order: frame k is link `FRAME_NAMES[k]`.\n\
             pub const FRAME_NAMES: [&'static str; {nf}] = [{names}];\n\
             {FRAME_INDEX}"
        );
        for (k, f) in m.frames.iter().enumerate() {
            let pose = [
                (POSITION, f.position.as_slice()),
                (ROTATION, f.rotation.as_slice()),
            ];
            let fields = ["position", "rotation"];
            helpers += &self.method_with(
                &format!("__tvdyn_frame_pose_{k}"),
                Scalar::F64,
                &[Input::Q],
                &pose,
                "::tvdyn::Pose",
                |values, _| struct_value("::tvdyn::Pose", &fields, values),
            )?;
            helpers += &self.method_with(
                &format!("__tvdyn_frame_jacobian_{k}"),
                Scalar::F64,
                &[Input::Q],
                &[(JACOBIAN, f.jacobian.as_slice())],
                &format!("::tvdyn::Matrix<6, {n}>"),
                |values, _| values[0].clone(),
            )?;
            helpers += &self.method_with(
                &format!("__tvdyn_frame_bias_{k}"),
                Scalar::F64,
                &[Input::Q, Input::Qd],
                &[(BIAS, f.bias.as_slice())],
                "::tvdyn::Vector<6>",
                |values, _| values[0].clone(),
            )?;
        }
        helpers += "}\n";
        let mut body = format!(
            "{LINT_ALLOWS}impl ::tvdyn::Kinematics<{n}, {p1}, {nf}> for {type_name} {{\n\
             const FRAME_NAMES: [&'static str; {nf}] = Self::FRAME_NAMES;\n"
        );
        for q in &QUANTITIES {
            body += &self.selectors(q, nf);
        }
        body += &self.all_frames()?;
        for spec in m.emitted().filter(|s| s.owner == Owner::Kinematics) {
            body += &self.term(spec)?;
        }
        body += "}\n";
        Ok(helpers + &body)
    }

    /// `frame_{q}::<K>` and `frame_{q}_at`: the helper of frame K, or of frame `frame` if there is one.
    fn selectors(&self, q: &Quantity, nf: usize) -> String {
        let n = self.sizes.n;
        let ret = (q.ret)(n);
        let params: String = q
            .inputs
            .iter()
            .map(|i| format!(", {}: &::tvdyn::Vector<{n}>", i.arg()))
            .collect();
        let args: Vec<&str> = q.inputs.iter().map(|i| i.arg()).collect();
        let args = args.join(", ");
        let (mut by_const, mut by_index) = (String::new(), String::new());
        for k in 0..nf {
            let call = format!("self.__tvdyn_frame_{}_{k}({args})", q.name);
            let _ = writeln!(by_const, "{k} => {call},");
            let _ = writeln!(by_index, "{k} => Some({call}),");
        }
        format!(
            "#[inline]\n\
             fn frame_{name}<const K: usize>(&self{params}) -> {ret} {{\n\
             const {{ assert!(K < {nf}, \"no frame of this index: see FRAME_NAMES\") }};\n\
             match K {{\n{by_const}_ => unreachable!(),\n}}\n}}\n\
             fn frame_{name}_at(&self{params}, frame: usize) -> Option<{ret}> {{\n\
             match frame {{\n{by_index}_ => None,\n}}\n}}\n",
            name = q.name,
        )
    }

    /// `frame_poses`, `frame_jacobians` and `frame_biases`: every frame in one function each.
    fn all_frames(&self) -> Result<String, EmitError> {
        let m = self.model;
        let (n, nf) = (self.sizes.n, m.frames.len());
        let poses: Vec<(Shape, &[Expr])> = m
            .frames
            .iter()
            .flat_map(|f| {
                [
                    (POSITION, f.position.as_slice()),
                    (ROTATION, f.rotation.as_slice()),
                ]
            })
            .collect();
        let fields = ["position", "rotation"];
        let all_poses = self.method_with(
            "frame_poses",
            Scalar::F64,
            &[Input::Q],
            &poses,
            &format!("[::tvdyn::Pose; {nf}]"),
            |values, _| {
                let each: Vec<String> = values
                    .chunks(2)
                    .map(|v| struct_value("::tvdyn::Pose", &fields, v))
                    .collect();
                format!("[{}]", each.join(", "))
            },
        )?;
        let jacobians: Vec<(Shape, &[Expr])> = m
            .frames
            .iter()
            .map(|f| (JACOBIAN, f.jacobian.as_slice()))
            .collect();
        let all_jacobians = self.method_with(
            "frame_jacobians",
            Scalar::F64,
            &[Input::Q],
            &jacobians,
            &format!("[::tvdyn::Matrix<6, {n}>; {nf}]"),
            |values, _| format!("[{}]", values.join(", ")),
        )?;
        let biases: Vec<(Shape, &[Expr])> =
            m.frames.iter().map(|f| (BIAS, f.bias.as_slice())).collect();
        let all_biases = self.method_with(
            "frame_biases",
            Scalar::F64,
            &[Input::Q, Input::Qd],
            &biases,
            &format!("[::tvdyn::Vector<6>; {nf}]"),
            |values, _| format!("[{}]", values.join(", ")),
        )?;
        Ok(all_poses + &all_jacobians + &all_biases)
    }
}

/// `T::frame("name")`: a frame's index in const context, for `frame_pose::<{ T::frame("tool0") }>`.
const FRAME_INDEX: &str =
    "/// The index of the frame of link `name`, for `frame_pose::<{ Self::frame(\"tool0\") }>`: \
a name that is not a link of the URDF does not compile there.\n\
pub const fn frame(name: &str) -> usize {\n\
let name = name.as_bytes();\n\
let mut k = 0;\n\
while k < Self::NF {\n\
let link = Self::FRAME_NAMES[k].as_bytes();\n\
if link.len() == name.len() {\n\
let mut i = 0;\n\
while i < name.len() && link[i] == name[i] {\n\
i += 1;\n\
}\n\
if i == name.len() {\n\
return k;\n\
}\n\
}\n\
k += 1;\n\
}\n\
panic!(\"no link of this name in the URDF: see FRAME_NAMES\")\n\
}\n";
