//! `impl tvdyn::Kinematics`: per quantity (pose, Jacobian, bias) one straight-line body computing every
//! frame, sharing the chain's transforms (a private `#[inline(always)]` function), and three methods that
//! return from it: `frame_poses` all of it, `frame_pose::<K>` frame K's alone (a kernel of its own per K,
//! into which the body is inlined and where the other frames' arithmetic is dead code, so that a caller pays
//! for its frame alone at run time and compiles only the frames it names), and `frame_pose_at` frame
//! `frame`'s, chosen at run time, from all of them. And the terms the table gives the trait (potential
//! energy, centre of mass).
//!
//! Each frame used to have a function of its own per quantity, each computing its chain from the root:
//! O(n²) operations to print where the shared body has O(n) for poses (a third of chain24's 184k lines).

use super::rust::{Role, Scalar};
use super::{strs, struct_value, EmitError, Emitter, INHERENT_LINT_ALLOWS, LINT_ALLOWS};
use crate::dynamics::frames::FrameExprs;
use crate::sym::Expr;
use crate::terms::{Dim, Input, Owner, Shape, Sizes};

const POSITION: Shape = Shape::Vector(Dim::Const(3));
const ROTATION: Shape = Shape::Matrix(Dim::Const(3), Dim::Const(3));
const JACOBIAN: Shape = Shape::Matrix(Dim::Const(6), Dim::N);
const BIAS: Shape = Shape::Vector(Dim::Const(6));

/// A frame's output blocks, each with its shape.
type Blocks<'f> = Vec<(Shape, &'f [Expr])>;

/// One of the per-frame quantities.
struct Quantity {
    /// The trait's methods are `frame_{name}`, `frame_{name}_at` and `frame_{plural}`; the body
    /// `__tvdyn_frame_{plural}`.
    name: &'static str,
    plural: &'static str,
    /// Their arguments.
    inputs: &'static [Input],
    /// What they return for one frame (for `N` joints).
    ret: fn(usize) -> String,
    /// A frame's output blocks.
    blocks: fn(&FrameExprs) -> Blocks<'_>,
    /// A frame's value from its blocks' values.
    value: fn(&[String]) -> String,
}

const POSE_FIELDS: [&str; 2] = ["position", "rotation"];

const QUANTITIES: [Quantity; 3] = [
    Quantity {
        name: "pose",
        plural: "poses",
        inputs: &[Input::Q],
        ret: |_| "::tvdyn::Pose".into(),
        blocks: |f| {
            vec![
                (POSITION, f.position.as_slice()),
                (ROTATION, f.rotation.as_slice()),
            ]
        },
        value: |v| struct_value("::tvdyn::Pose", &POSE_FIELDS, v),
    },
    Quantity {
        name: "jacobian",
        plural: "jacobians",
        inputs: &[Input::Q],
        ret: |n| format!("::tvdyn::Matrix<6, {n}>"),
        blocks: |f| vec![(JACOBIAN, f.jacobian.as_slice())],
        value: |v| v[0].clone(),
    },
    Quantity {
        name: "bias",
        plural: "biases",
        inputs: &[Input::Q, Input::Qd],
        ret: |_| "::tvdyn::Vector<6>".into(),
        blocks: |f| vec![(BIAS, f.bias.as_slice())],
        value: |v| v[0].clone(),
    },
];

impl Emitter<'_> {
    /// `impl T { the frames' constants and bodies }` and `impl tvdyn::Kinematics<N, P1, NF> for T`.
    pub(super) fn kinematics_impl(&self, type_name: &str) -> Result<String, EmitError> {
        let m = self.model;
        let Sizes { n, p1, .. } = self.sizes;
        let nf = m.frames.len();
        let names = strs(m.chain.frames.iter().map(|f| f.link.as_str()));
        let mut helpers = format!(
            "{INHERENT_LINT_ALLOWS}impl {type_name} {{\n\
             /// Frames: one for every link of the URDF.\n\
             pub const NF: usize = {nf};\n\
             /// The links, in the URDF's order: frame k is link `FRAME_NAMES[k]`.\n\
             pub const FRAME_NAMES: [&'static str; {nf}] = [{names}];\n\
             {FRAME_INDEX}"
        );
        let mut body = format!(
            "{LINT_ALLOWS}impl ::tvdyn::Kinematics<{n}, {p1}, {nf}> for {type_name} {{\n\
             const FRAME_NAMES: [&'static str; {nf}] = Self::FRAME_NAMES;\n"
        );
        for q in &QUANTITIES {
            let (code, dispatch) = self.every_frame(q)?;
            // The selectors' shared body, not an API: hidden from a binary crate's docs, which list
            // private items.
            helpers += "#[doc(hidden)]\n";
            helpers += &code;
            body += &self.selectors(q, type_name, dispatch);
        }
        helpers += "}\n";
        for spec in m.emitted().filter(|s| s.owner == Owner::Kinematics) {
            body += &self.term(spec)?;
        }
        body += "}\n";
        Ok(helpers + &body)
    }

    /// `__tvdyn_frame_{plural}`: every frame's value in one body; with whether, as a method, it would run
    /// through `tvdyn::dispatch` (then so do the methods returning from it).
    fn every_frame(&self, q: &Quantity) -> Result<(String, bool), EmitError> {
        let frames = &self.model.frames;
        let blocks: Vec<(Shape, &[Expr])> = frames.iter().flat_map(|f| (q.blocks)(f)).collect();
        let width = frames.first().map_or(1, |f| (q.blocks)(f).len());
        let ret = format!("[{}; {}]", (q.ret)(self.sizes.n), frames.len());
        self.method_with(
            Role::Body,
            &format!("__tvdyn_frame_{}", q.plural),
            Scalar::F64,
            q.inputs,
            &blocks,
            &ret,
            None,
            false,
            |values, _, _| {
                let each: Vec<String> = values.chunks(width).map(q.value).collect();
                format!("[{}]", each.join(", "))
            },
        )
    }

    /// `frame_{q}::<K>`, `frame_{q}_at` and `frame_{plural}`, returning from `__tvdyn_frame_{plural}`
    /// (through `tvdyn::dispatch` if `dispatch`, as the body would as a method).
    fn selectors(&self, q: &Quantity, type_name: &str, dispatch: bool) -> String {
        let Sizes { n, p1, .. } = self.sizes;
        let nf = self.model.frames.len();
        let one = (q.ret)(n);
        let all = format!("[{one}; {nf}]");
        let params: String = q
            .inputs
            .iter()
            .map(|i| format!(", {}: &::tvdyn::Vector<{n}>", i.arg()))
            .collect();
        let every = if dispatch {
            kernel(q, type_name, n, None, &all, self.avx512)
        } else {
            direct(q, "")
        };
        format!(
            "#[inline]\n\
             fn frame_{name}<const K: usize>(&self{params}) -> {one} {{\n\
             const {{ ::core::assert!(K < {nf}, \"no frame of this index: see FRAME_NAMES\") }};\n\
             {by_const}\n}}\n\
             #[inline]\n\
             fn frame_{name}_at(&self{params}, frame: usize) -> ::core::option::Option<{one}> {{\n\
             (frame < {nf}).then(|| <Self as ::tvdyn::Kinematics<{n}, {p1}, {nf}>>::frame_{plural}(self, {args})[frame])\n}}\n\
             {all_attribute}fn frame_{plural}(&self{params}) -> {all} {{\n{every}\n}}\n",
            name = q.name,
            plural = q.plural,
            by_const = self.by_constant(q, type_name, dispatch),
            args = args(q),
            // As the other methods: `#[inline]` only if small (compiled with the deriving crate if not).
            all_attribute = if dispatch { "" } else { "#[inline]\n" },
        )
    }

    /// The body of `frame_{q}::<K>`: frame K's value through dispatch where its own arithmetic would be (a
    /// frame near the root may be a few operations, for which the dispatch's check would cost more than it
    /// gives), else directly; `if const` where the frames differ, folded when the method is instantiated.
    fn by_constant(&self, q: &Quantity, type_name: &str, dispatch: bool) -> String {
        let n = self.sizes.n;
        let each: Vec<bool> = self
            .model
            .frames
            .iter()
            .map(|f| dispatch && self.would_dispatch(q.inputs, &(q.blocks)(f)))
            .collect();
        let through_kernel = || kernel(q, type_name, n, Some("F"), &(q.ret)(n), self.avx512);
        if !each.iter().any(|&d| d) {
            direct(q, "[K]")
        } else if each.iter().all(|&d| d) {
            through_kernel()
        } else {
            let flags: Vec<String> = each.iter().map(bool::to_string).collect();
            format!(
                "if const {{ [{}][K] }} {{\n{}\n}} else {{\n{}\n}}",
                flags.join(", "),
                through_kernel(),
                direct(q, "[K]")
            )
        }
    }
}

/// The arguments of `q`'s methods, comma-separated.
fn args(q: &Quantity) -> String {
    let args: Vec<&str> = q.inputs.iter().map(|i| i.arg()).collect();
    args.join(", ")
}

/// `q`'s body called directly, its value indexed by `pick` ("" for every frame).
fn direct(q: &Quantity, pick: &str) -> String {
    format!("self.__tvdyn_frame_{}({}){pick}", q.plural, args(q))
}

/// `q`'s body run through `tvdyn::dispatch` as a kernel of the model and the arguments, returning `ret`:
/// every frame's value, or with `frame` the name of a const parameter (bound to the method's `K`), that
/// frame's alone — a kernel type for each K, into which the body is inlined and the other frames are dead.
/// The kernel names the model's type from the module (`self::`) and passes `{ K }` as a value, so that a
/// type named `Kernel`, `K` or `F` is not the local struct or a generic parameter there (`{ F }` too).
fn kernel(
    q: &Quantity,
    type_name: &str,
    n: usize,
    frame: Option<&str>,
    ret: &str,
    avx512: bool,
) -> String {
    let names: Vec<&str> = q.inputs.iter().map(|i| i.arg()).collect();
    let fields: String = names
        .iter()
        .map(|a| format!("{a}: &'a ::tvdyn::Vector<{n}>, "))
        .collect();
    let reads: Vec<String> = names.iter().map(|a| format!("self.{a}")).collect();
    let (params, generics, at, pick, turbofish) = match frame {
        Some(f) => (
            format!(", const {f}: usize"),
            format!("<const {f}: usize>"),
            format!(", {{ {f} }}"),
            format!("[{f}]"),
            "::<{ K }>",
        ),
        None => Default::default(),
    };
    format!(
        "struct Kernel<'a{params}> {{ model: &'a self::{type_name}, {fields}}}\n\
         impl{generics} ::tvdyn::dispatch::Kernel for Kernel<'_{at}> {{\n\
         type Output = {ret};\n{without}\
         #[inline(always)]\n\
         fn run<A: ::tvdyn::dispatch::MulAdd>(self) -> {ret} {{ self.model.__tvdyn_frame_{plural}({reads}){pick} }}\n\
         }}\n\
         ::tvdyn::dispatch::run(Kernel{turbofish} {{ model: self, {args} }})",
        plural = q.plural,
        reads = reads.join(", "),
        args = names.join(", "),
        without = super::rust::without_avx512(avx512),
    )
}

/// `T::frame("name")`: a frame's index in const context, for `frame_pose::<{ T::frame("tool0") }>`; the
/// lookup and its message (the name and the closest link) are the runtime's `tvdyn::model::frame_of`.
const FRAME_INDEX: &str =
    "/// The index of the frame of link `name`, for `frame_pose::<{ Self::frame(\"tool0\") }>`: \
a name that is not a link of the URDF does not compile there (the error names it and the closest link).\n\
pub const fn frame(name: &str) -> usize {\n\
::tvdyn::model::frame_of(&Self::FRAME_NAMES, name)\n\
}\n";
