//! The emitter: the symbolic model as straight-line Rust implementing `tvdyn::Model` and
//! `tvdyn::BaseParameters`.
//!
//! One method per row of [`crate::terms::TERMS`] that the generated code implements, and per bundle of
//! [`crate::terms::BUNDLES`] small enough to share its members' arithmetic. Each method is first scheduled
//! ([`plan`]: the inputs it reads, sin/cos pairs of joint angles, subexpressions used more than once bound to
//! temporaries) and then printed ([`rust`]; a long method as a sequence of functions, `segments`). The
//! output is deterministic: nodes are visited in id order.

mod kinematics;
pub mod plan;
pub mod rust;
mod segments;

use std::collections::HashSet;

use crate::dynamics::SymbolicModel;
use crate::sym::{Expr, Var};
use crate::terms::{Bundle, Input, Owner, Returns, Shape, Sizes, Spec, Term, BUNDLES};
use plan::{Contract, Fusion, Plan};
use rust::{dispatches, function, literal, segmented, Arg, Names, Places, Role, Scalar, OUT};
use std::sync::Arc;

pub use rust::EmitError;

/// Entries from which a method writes its result where it is returned, as it computes them, rather than
/// building it at the end ([`Places`]): the regressor and `control_step` of every arm of three or more
/// joints (a six-joint arm's regressor has 306), `terms` from seven joints (154), not M, C or g (36 to 49),
/// for which the two ways came out within ±3 % of each other in instructions and time on the reference
/// arms, while the regressors ran 0.90–0.96 × the instructions and `control_step` 0.93–0.98 ×
/// (BENCHMARKS.md §1).
const IN_PLACE_FROM: usize = 128;

/// Operations from which a method writes its result in place whatever its entries: the Panda's and the Z1's
/// C (1953 and 1959 operations, 49 entries) but no other of the reference arms' M, C or g. The Z1's C so ran
/// 0.70–0.71 × the time in four runs alternated with the result built at the end (the Panda's 0.71–1.02 ×,
/// as noisy as this VM), with 0.974 and 1.000 × the instructions: its outputs, computed across a long
/// function, were spilled and reloaded in pairs for the final stores. The C of 1280–1294 operations (iiwa 14,
/// Kinova) moved 0.98–1.04 ×, and is left as it was (BENCHMARKS.md §1).
const IN_PLACE_OPS_FROM: usize = 1500;

/// A block of a result, for [`Emitter::places`].
struct Slot<'a> {
    shape: Shape,
    /// Its field in the struct returned; `None` for a block returned alone, or a forward dynamics' pivots.
    field: Option<&'a str>,
    /// Whether it is written in place; not an `Option`'s value and pivots.
    in_place: bool,
}

/// The slots of a bundle's blocks: every member's, its `Option`s' not in place.
fn bundle_slots(bundle: &Bundle) -> Vec<Slot<'static>> {
    let mut slots = Vec::new();
    for term in bundle.members {
        let spec = term.spec();
        let optional = spec.returns == Returns::IfPositive;
        for (i, b) in spec.blocks.iter().enumerate() {
            slots.push(Slot {
                shape: b.shape,
                field: (!optional || i == 0).then_some(b.field),
                in_place: !optional,
            });
        }
    }
    slots
}

/// Attributes of every generated impl. The code is machine-written straight-line arithmetic: clippy's style
/// lints have nothing to say to its reader, and its deny-by-default `approx_constant` would reject a URDF
/// whose numbers happen to be close to π/4 or 1/√2 (the UR5's payload flange), failing `cargo clippy` in the
/// user's crate on code they did not write.
const LINT_ALLOWS: &str =
    "#[automatically_derived]\n#[allow(clippy::all, clippy::pedantic, clippy::nursery)]\n";
/// The same for an inherent impl, which `automatically_derived` does not apply to; its constants and
/// helpers are the model's API whether or not a crate reads them, so `dead_code` has nothing to say either
/// where the code is `include!`d (a derive's macro spans hide it).
const INHERENT_LINT_ALLOWS: &str =
    "#[allow(dead_code, clippy::all, clippy::pedantic, clippy::nursery)]\n";

/// The outputs of the emitted bundles' members and their [`Contract`], if a bundle is emitted: a method
/// whose outputs are all among them (a member or a bundle) fuses its sums' products as the contract says,
/// and every other one those it does not bind.
fn contract(model: &SymbolicModel) -> Option<(HashSet<Expr>, Arc<Contract>)> {
    let g = &model.graph;
    let mut members: Vec<Term> = BUNDLES
        .iter()
        .filter(|b| is_emitted(model, b))
        .flat_map(|b| b.members.iter().copied())
        .collect();
    members.sort_unstable_by_key(|t| t.spec().method);
    members.dedup();
    if members.is_empty() {
        return None;
    }
    let outputs: Vec<Vec<Expr>> = members.iter().map(|t| model.exprs(*t)).collect();
    let contract = Contract::new(g, &outputs);
    Some((outputs.into_iter().flatten().collect(), Arc::new(contract)))
}

/// Whether `bundle` is emitted: its members are small enough to share one function (at most its
/// `max_ops` operations together).
fn is_emitted(model: &SymbolicModel, bundle: &Bundle) -> bool {
    let together: Vec<Expr> = bundle
        .members
        .iter()
        .flat_map(|t| model.exprs(*t))
        .collect();
    let ops = model.graph.op_count(&together);
    ops.adds + ops.muls <= bundle.max_ops
}

/// Rust code of `impl tvdyn::Model` and `impl tvdyn::BaseParameters` for `type_name`, unformatted (see
/// [`crate::format()`]).
pub fn emit_impl(model: &SymbolicModel, type_name: &str) -> Result<String, EmitError> {
    let emitter = Emitter::new(model);
    let mut out = emitter.inherent_impl(type_name);
    out += &emitter.model_header(type_name);
    for spec in model.emitted().filter(|s| s.owner == Owner::Model) {
        out += &emitter.term(spec)?;
    }
    for bundle in &BUNDLES {
        out += &emitter.bundle(bundle)?;
    }
    out += "}\n";
    out += &emitter.base_impl(type_name);
    out += &emitter.kinematics_impl(type_name)?;
    Ok(out)
}

/// The doc of the inherent impl where `lock` held joints still, `snap_angles` took angles as quarter
/// turns or `accept_inertia` took inertial data as written: the lists the `@generated` header prints, in
/// the one place a derive's user sees them (rustdoc of the type), since the derive's expansion has no
/// comments; the angles kept near quarter turns ([`crate::snap::NearTurns`]) and the joints that move no
/// mass, alone or together ([`SymbolicModel::no_mass_lines`]), are named there too. Empty where nothing was
/// locked, snapped, kept near a quarter turn or accepted and every motion moves mass, so that the code is
/// the same to the byte.
fn snapped_doc(model: &SymbolicModel) -> String {
    let chain = &model.chain;
    let mut sections: Vec<Vec<String>> = Vec::new();
    if !chain.locked.is_empty() {
        let mut lines = vec![
            "Joints held still (`lock`, `tip`, `root`), each taken as a fixed joint at its `<origin>` moved to \
             the coordinate it is held at: the robot as its user stated it, not as written."
                .to_string(),
            String::new(),
        ];
        lines.extend(chain.locked.iter().map(|l| format!("- {l}")));
        sections.push(lines);
    }
    if !chain.snapped.is_empty() {
        let mut lines = vec![
            format!(
                "`<origin rpy>` angles taken as the quarter turns they are within {} rad of \
                 (`snap_angles`): the robot as its user stated it, not as written.",
                chain.snap_tolerance
            ),
            String::new(),
        ];
        lines.extend(chain.snapped.iter().map(|s| format!("- {s}")));
        sections.push(lines);
    }
    if let Some(near) = &chain.near_turns {
        sections.push(vec![format!("{}.", crate::near_turns_text(near))]);
    }
    if !chain.accepted_inertia.is_empty() {
        let mut lines = vec![
            "Inertial data no body has, taken as written (`accept_inertia`; none makes M \
             indefinite): the robot as its user stated it."
                .to_string(),
            String::new(),
        ];
        lines.extend(chain.accepted_inertia.iter().map(|a| format!("- {a}")));
        sections.push(lines);
    }
    sections.extend(
        model
            .no_mass_lines()
            .into_iter()
            .map(|l| vec![format!("The {l}.")]),
    );
    sections
        .join(&String::new())
        .iter()
        .map(|l| {
            // `/// text` is `#[doc = " text"]`; an empty line, `#[doc = ""]`.
            let text = if l.is_empty() {
                String::new()
            } else {
                format!(" {l}")
            };
            format!("#[doc = {text:?}]\n")
        })
        .collect()
}

/// What every method of one model shares.
struct Emitter<'m> {
    model: &'m SymbolicModel,
    names: Names,
    sizes: Sizes,
    /// The joint coordinates, whose sines and cosines are paired.
    joints: HashSet<Var>,
    /// What the bundles and their members share to the bit, if a bundle is emitted ([`contract`]).
    contract: Option<(HashSet<Expr>, Arc<Contract>)>,
    /// Whether the methods under the contract run through `tvdyn::dispatch`: where an emitted bundle does
    /// (each member is a part of it: no smaller bundle's decision can be yes where the larger's is no), so
    /// that every one of them rounds alike ([`dispatches`]).
    contract_dispatches: bool,
    /// Whether the dispatched functions keep the AVX-512 copy ([`plan::leaves_out_avx512`]).
    avx512: bool,
}

impl<'m> Emitter<'m> {
    fn new(model: &'m SymbolicModel) -> Self {
        let mut emitter = Emitter {
            model,
            names: Names::new(model),
            sizes: model.sizes(),
            joints: model.q.iter().copied().collect(),
            contract: contract(model),
            contract_dispatches: false,
            avx512: plan::leaves_out_avx512(model).is_none(),
        };
        emitter.contract_dispatches = BUNDLES
            .iter()
            .filter(|b| is_emitted(model, b))
            .any(|b| emitter.would_dispatch(&b.inputs(), &emitter.bundle_blocks(b)));
        emitter
    }

    /// The blocks a bundle returns: its members', in order.
    fn bundle_blocks(&self, bundle: &Bundle) -> Vec<(Shape, &'m [Expr])> {
        let mut blocks: Vec<(Shape, &[Expr])> = Vec::new();
        for term in bundle.members {
            let spec = term.spec();
            for (b, es) in spec.blocks.iter().zip(self.model.blocks(*term)) {
                blocks.push((b.shape, es.as_slice()));
            }
        }
        blocks
    }

    /// `impl T { … }`: the sizes and names as constants of the type itself, so that a user can write
    /// `Vector<{ Arm::P1 }>` or `Arm::PHI1_NAMES` without knowing the numbers or naming the trait.
    fn inherent_impl(&self, type_name: &str) -> String {
        let m = self.model;
        let Sizes { n, p0, p1 } = self.sizes;
        let pb = m.base.columns.len();
        format!(
            "{snapped}{INHERENT_LINT_ALLOWS}impl {type_name} {{\n\
             /// Joints: the length of q.\n\
             pub const N: usize = {n};\n\
             /// Constant parameters φ0.\n\
             pub const P0: usize = {p0};\n\
             /// Time-varying parameters φ1, and their rates φ2.\n\
             pub const P1: usize = {p1};\n\
             /// Base parameters, the identifiable combinations of φ0.\n\
             pub const PB: usize = {pb};\n\
             /// `<robot name>` of the URDF.\n\
             pub const ROBOT: &'static str = {robot:?};\n\
             /// The joints, in chain order from the root (the order of q).\n\
             pub const JOINT_NAMES: [&'static str; {n}] = [{joints}];\n\
             /// Their `<limit>`s: travel, speed, effort (±∞ where the URDF gives none).\n\
             pub const JOINT_LIMITS: [::tvdyn::JointLimit; {n}] = [{limits}];\n\
             /// φ0, `body.field`.\n\
             pub const PHI0_NAMES: [&'static str; {p0}] = [{phi0_names}];\n\
             /// φ1, `link.field`.\n\
             pub const PHI1_NAMES: [&'static str; {p1}] = [{phi1_names}];\n\
             /// φ2, `link.field_dot`.\n\
             pub const PHI2_NAMES: [&'static str; {p1}] = [{phi2_names}];\n\
             }}\n",
            robot = m.robot,
            snapped = snapped_doc(m),
            joints = strs(m.joints.iter().map(String::as_str)),
            limits = joint_limits(&m.joint_limits),
            phi0_names = strs(m.phi0.iter().map(|p| p.name.as_str())),
            phi1_names = strs(m.phi1.iter().map(|p| p.name.as_str())),
            phi2_names = strs(m.phi2.iter().map(|p| p.name.as_str())),
        )
    }

    /// `impl ::tvdyn::Model<N, P0, P1> for T {` and its constants (the names those of the type itself).
    fn model_header(&self, type_name: &str) -> String {
        let m = self.model;
        let Sizes { n, p0, p1 } = self.sizes;
        format!(
            "{LINT_ALLOWS}impl ::tvdyn::Model<{n}, {p0}, {p1}> for {type_name} {{\n\
             const ROBOT: &'static str = Self::ROBOT;\n\
             const JOINT_NAMES: [&'static str; {n}] = Self::JOINT_NAMES;\n\
             const JOINT_LIMITS: [::tvdyn::JointLimit; {n}] = Self::JOINT_LIMITS;\n\
             const PHI0_NAMES: [&'static str; {p0}] = Self::PHI0_NAMES;\n\
             const PHI1_NAMES: [&'static str; {p1}] = Self::PHI1_NAMES;\n\
             const PHI2_NAMES: [&'static str; {p1}] = Self::PHI2_NAMES;\n\
             const PHI0: [f64; {p0}] = [{phi0}];\n\
             const PHI1_NOMINAL: [f64; {p1}] = [{phi1}];\n\
             const GRAVITY: [f64; 3] = [{gravity}];\n",
            phi0 = literals(m.phi0.iter().map(|p| p.value)),
            phi1 = literals(m.phi1.iter().map(|p| p.value)),
            gravity = literals(m.gravity),
        )
    }

    /// The method of one term.
    fn term(&self, spec: &Spec) -> Result<String, EmitError> {
        let blocks: Vec<(Shape, &[Expr])> = spec
            .blocks
            .iter()
            .zip(self.model.blocks(spec.term))
            .map(|(b, es)| (b.shape, es.as_slice()))
            .collect();
        // The dynamics are generic over the scalar; the kinematics, whose frames are chosen by a const
        // generic (`frame_pose::<K>`, which a second generic parameter would break), are f64.
        let scalar = match spec.owner {
            Owner::Model => Scalar::Generic,
            Owner::Kinematics => Scalar::F64,
        };
        let ret = self.return_type(spec.returns, spec.blocks[0].shape, scalar);
        let fields: Vec<&str> = spec.blocks.iter().map(|b| b.field).collect();
        let code = self.method(
            spec.method,
            scalar,
            spec.inputs,
            &blocks,
            &ret,
            spec.returns,
            &fields,
            spec.packed_trig,
        )?;
        // The form kept, which a derive's user sees here and not in the header.
        let form = match self.model.forms.iter().find(|c| c.term == spec.term) {
            Some(choice) => format!("///\n/// The form kept for this robot — {choice}.\n"),
            None => String::new(),
        };
        Ok(format!("/// {}\n{form}{code}", spec.doc))
    }

    /// The method of a bundle, if its members are small enough to share one function and that function
    /// would be whole ([`Emitter::would_be_segmented`]).
    fn bundle(&self, bundle: &Bundle) -> Result<String, EmitError> {
        if !is_emitted(self.model, bundle) {
            return Ok(String::new());
        }
        let blocks = self.bundle_blocks(bundle);
        if self.would_be_segmented(bundle, &blocks) {
            return Ok(String::new());
        }
        let scalar = Scalar::Generic;
        let ret = self.return_type(bundle.returns, blocks[0].0, scalar);
        let Returns::Struct { path, .. } = bundle.returns else {
            unreachable!("a bundle returns a struct of its members' blocks")
        };
        let places = self.places(&bundle_slots(bundle), Some(path), IN_PLACE_FROM, scalar);
        let (code, _) = self.method_with(
            Role::Method,
            bundle.method,
            scalar,
            &bundle.inputs(),
            &blocks,
            &ret,
            places.as_ref(),
            false,
            |values, parts, in_place| {
                // A member's blocks become fields, each as its own method returns it; in place, only an
                // `Option` is left to fill in.
                let mut fields = Vec::new();
                let mut last = Vec::new();
                let mut k = 0;
                for term in bundle.members {
                    let spec = term.spec();
                    match spec.returns {
                        Returns::IfPositive => {
                            let field = spec.blocks[0].field;
                            let never = self.never_positive(blocks[k + 1].1);
                            let value = if_positive(&values[k], &parts[k + 1], scalar, never);
                            fields.push(format!("{field}: {value}"));
                            last.push(format!("{OUT}.{field} = {value};"));
                        }
                        _ => fields.extend(
                            spec.blocks
                                .iter()
                                .enumerate()
                                .map(|(i, b)| format!("{}: {}", b.field, values[k + i])),
                        ),
                    }
                    k += spec.blocks.len();
                }
                if in_place && last.is_empty() {
                    // a block of the result alone would be rustc's `unused_braces` where the code is
                    // `include!`d (a derive's spans hide it)
                    OUT.to_string()
                } else if in_place {
                    format!("{{ {} {OUT} }}", last.join(" "))
                } else {
                    format!("{path} {{ {} }}", fields.join(", "))
                }
            },
        )?;
        Ok(format!("/// {}\n{code}", bundle.doc))
    }

    /// `fn name(&self, inputs…) -> ret` computing `blocks` and returning them as `returns` says.
    #[allow(clippy::too_many_arguments)]
    fn method(
        &self,
        name: &str,
        scalar: Scalar,
        inputs: &[Input],
        blocks: &[(Shape, &[Expr])],
        ret: &str,
        returns: Returns,
        fields: &[&str],
        packed_trig: bool,
    ) -> Result<String, EmitError> {
        let slots: Vec<Slot<'_>> = blocks
            .iter()
            .enumerate()
            .map(|(k, &(shape, _))| Slot {
                shape,
                field: matches!(returns, Returns::Struct { .. }).then(|| fields[k]),
                in_place: true,
            })
            .collect();
        let exprs: Vec<Expr> = blocks
            .iter()
            .flat_map(|(_, es)| es.iter().copied())
            .collect();
        let ops = self.model.graph.op_count(&exprs);
        let from = if ops.adds + ops.muls >= IN_PLACE_OPS_FROM {
            1
        } else {
            IN_PLACE_FROM
        };
        let places = match returns {
            Returns::Block => self.places(&slots, None, from, scalar),
            Returns::IfPositive => None,
            Returns::Struct { path, .. } => self.places(&slots, Some(path), from, scalar),
        };
        self.method_with(
            Role::Method,
            name,
            scalar,
            inputs,
            blocks,
            ret,
            places.as_ref(),
            packed_trig,
            |values, parts, in_place| match returns {
                _ if in_place => OUT.to_string(),
                Returns::Block => values[0].clone(),
                Returns::IfPositive => if_positive(
                    &values[0],
                    &parts[1],
                    scalar,
                    self.never_positive(blocks[1].1),
                ),
                Returns::Struct { path, .. } => struct_value(path, fields, values),
            },
        )
        .map(|(code, _)| code)
    }

    /// Where a result laid out as `slots` (one a block, in order) is written (see [`Places`]): if its
    /// blocks written in place have at least `from` entries ([`IN_PLACE_FROM`], or 1 for a method of
    /// [`IN_PLACE_OPS_FROM`] operations) and are vectors and matrices, alone or fields of the struct
    /// `path`. A slot not in place, an `Option` (its value is known only at the end), starts as `None`.
    ///
    /// The result starts as zeros, and the zero is `core::hint::black_box`ed: a constant zero makes LLVM
    /// clear the result with a `memset` call, which costs more than it saves on a six-joint arm's regressor
    /// (a 2.4 kB `rep stosb`: UR5 Y 235 → 275 ns), where an opaque one is stored by a few dozen vector
    /// stores, those overwritten removed (230 ns).
    fn places(
        &self,
        slots: &[Slot<'_>],
        path: Option<&str>,
        from: usize,
        scalar: Scalar,
    ) -> Option<Places> {
        let entries: usize = slots
            .iter()
            .filter(|s| s.in_place)
            .map(|s| {
                let (rows, cols) = s.shape.rows_cols(&self.sizes);
                rows * cols
            })
            .sum();
        if entries < from || slots.iter().any(|s| s.shape == Shape::Scalar) {
            return None;
        }
        let t = scalar.arg();
        let mut fields = Vec::new();
        let mut values = Vec::new();
        let mut blocks = Vec::new();
        for slot in slots {
            let (rows, cols) = slot.shape.rows_cols(&self.sizes);
            if !slot.in_place {
                blocks.push(None);
                fields.extend(slot.field);
                values.extend(
                    slot.field
                        .map(|_| "::core::option::Option::None".to_string()),
                );
                continue;
            }
            values.push(match slot.shape {
                Shape::Vector(_) => format!("::tvdyn::Vector::<{rows}{t}>::from_element(zero)"),
                _ => format!("::tvdyn::Matrix::<{rows}, {cols}{t}>::from_element(zero)"),
            });
            fields.extend(slot.field);
            let place = slot.field.map(|f| format!("{f}.")).unwrap_or_default();
            blocks.push(Some((place, rows)));
        }
        let value = match path {
            Some(path) => struct_value(path, &fields, &values),
            None => values.pop()?,
        };
        let zero = format!("::core::hint::black_box({})", scalar.literal(0.0));
        Some(Places {
            init: format!("{{ let zero = {zero}; {value} }}"),
            blocks,
        })
    }

    /// Whether a bundle's one function would be printed in segments (`segments`: 2,000 temporaries or more,
    /// its values handed from kernel to kernel through memory). Then the trait's default, the members'
    /// separate calls, serves: the Gen3's `control_step` in three segments (2,132 temporaries) took
    /// 1,664–1,712 ns by its fastest batch, its separate calls 1,518–1,572, and the trait's default in its
    /// place 1,502, 0.90 × the segmented one's (`tools/ab_timing.py`, 14 rounds over seven link layouts a
    /// side, twice, twenty-ninth session; the medians of `tools/bench_anchor.sh` had put it at 1.05–1.31 ×
    /// the separate calls in three runs). The contract of fusion still counts the bundle, so that its
    /// members' code is what it is where the bundle is emitted.
    fn would_be_segmented(&self, bundle: &Bundle, blocks: &[(Shape, &[Expr])]) -> bool {
        let inputs = bundle.inputs();
        let vars = self.input_vars(&inputs);
        let plan = self.plan(blocks);
        segmented(
            &plan,
            Role::Method,
            dispatches(&plan, &self.args(&inputs, &vars, Scalar::Generic)),
        )
    }

    /// Whether a method computing `blocks` from `inputs` would run through `tvdyn::dispatch` ([`dispatches`]).
    pub(super) fn would_dispatch(&self, inputs: &[Input], blocks: &[(Shape, &[Expr])]) -> bool {
        let vars = self.input_vars(inputs);
        dispatches(&self.plan(blocks), &self.args(inputs, &vars, Scalar::F64))
    }

    /// The schedule of a function returning `blocks`.
    fn plan(&self, blocks: &[(Shape, &[Expr])]) -> Plan {
        let rows: Vec<(usize, &[Expr])> = blocks
            .iter()
            .map(|&(shape, es)| (shape.rows_cols(&self.sizes).0, es))
            .collect();
        let fusion = match &self.contract {
            Some((outputs, contract))
                if blocks
                    .iter()
                    .all(|(_, es)| es.iter().all(|e| outputs.contains(e))) =>
            {
                Fusion::Contract(Arc::clone(contract))
            }
            _ => Fusion::Unbound,
        };
        let under_contract = matches!(fusion, Fusion::Contract(_));
        let mut plan = Plan::with_fusion(&self.model.graph, &rows, &self.joints, fusion);
        plan.contract_dispatched = self.contract_dispatches && under_contract;
        plan.avx512 = self.avx512;
        plan
    }

    /// The variables of each input, in order.
    fn input_vars(&self, inputs: &[Input]) -> Vec<Vec<Var>> {
        inputs.iter().map(|&i| self.model.input_vars(i)).collect()
    }

    /// The arguments of a function taking `inputs` (whose variables are `vars`) in `scalar`.
    fn args<'v>(&self, inputs: &[Input], vars: &'v [Vec<Var>], scalar: Scalar) -> Vec<Arg<'v>> {
        inputs
            .iter()
            .zip(vars)
            .map(|(&input, vars)| Arg {
                name: input.arg(),
                ty: format!(
                    "&::tvdyn::Vector<{}{}>",
                    self.sizes.of(input.dim()),
                    scalar.arg()
                ),
                vars,
            })
            .collect()
    }

    /// Whether one of `pivots` is a constant at most zero, so that [`if_positive`] is always `None`.
    fn never_positive(&self, pivots: &[Expr]) -> bool {
        let graph = &self.model.graph;
        pivots
            .iter()
            .any(|&e| graph.as_const(e).is_some_and(|x| x <= 0.0))
    }

    /// `fn name(&self, inputs…) -> ret` computing `blocks`, for `role`; `assemble` makes the result from the
    /// blocks' values (as `Vector`/`Matrix` expressions) and their entries (comma-separated). With whether
    /// the function, as a method, runs through `tvdyn::dispatch` (so that the methods selecting from a
    /// [`Role::Body`] can do so in its place).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn method_with(
        &self,
        role: Role,
        name: &str,
        scalar: Scalar,
        inputs: &[Input],
        blocks: &[(Shape, &[Expr])],
        ret: &str,
        places: Option<&Places>,
        packed_trig: bool,
        assemble: impl Fn(&[String], &[String], bool) -> String,
    ) -> Result<(String, bool), EmitError> {
        let mut plan = self.plan(blocks);
        plan.packed_trig = packed_trig;
        let vars = self.input_vars(inputs);
        let args = self.args(inputs, &vars, scalar);
        let shapes: Vec<Shape> = blocks.iter().map(|(s, _)| *s).collect();
        let dispatch = dispatches(&plan, &args);
        // A segmented body hands its values on from segment to segment and builds its result at the end.
        let places = places.filter(|_| !segmented(&plan, role, dispatch));
        let code = function(
            &self.model.graph,
            &self.names,
            &plan,
            name,
            scalar,
            role,
            &args,
            ret,
            places,
            |parts| {
                let values: Vec<String> = parts
                    .iter()
                    .zip(&shapes)
                    .map(|(entries, shape)| self.value(*shape, entries, scalar))
                    .collect();
                assemble(&values, parts, places.is_some())
            },
        )?;
        Ok((code, dispatch))
    }

    /// The Rust type of a method's result.
    fn return_type(&self, returns: Returns, first: Shape, scalar: Scalar) -> String {
        match returns {
            Returns::Block => self.shape_type(first, scalar),
            Returns::IfPositive => {
                format!("::core::option::Option<{}>", self.shape_type(first, scalar))
            }
            Returns::Struct {
                path,
                generics: &[],
            } => path.to_string(),
            Returns::Struct { path, generics } => {
                let args: Vec<String> = generics
                    .iter()
                    .map(|d| self.sizes.of(*d).to_string())
                    .collect();
                format!("{path}<{}{}>", args.join(", "), scalar.arg())
            }
        }
    }

    fn shape_type(&self, shape: Shape, scalar: Scalar) -> String {
        let t = scalar.arg();
        match shape {
            Shape::Scalar => scalar.ty().into(),
            Shape::Vector(d) => format!("::tvdyn::Vector<{}{t}>", self.sizes.of(d)),
            Shape::Matrix(r, c) => {
                format!(
                    "::tvdyn::Matrix<{}, {}{t}>",
                    self.sizes.of(r),
                    self.sizes.of(c)
                )
            }
        }
    }

    /// A block's value from its printed entries (in storage order).
    fn value(&self, shape: Shape, entries: &str, scalar: Scalar) -> String {
        let t = scalar.arg();
        match shape {
            Shape::Scalar => entries.to_string(),
            Shape::Vector(d) => format!(
                "::tvdyn::Vector::<{}{t}>::from_column_slice(&[{entries}])",
                self.sizes.of(d)
            ),
            Shape::Matrix(r, c) => format!(
                "::tvdyn::Matrix::<{}, {}{t}>::from_column_slice(&[{entries}])",
                self.sizes.of(r),
                self.sizes.of(c)
            ),
        }
    }

    /// `impl tvdyn::BaseParameters` (see [`crate::base`]). `base_regressor` is `#[inline]` although it is
    /// small enough to be inlined anyway: not generic, it would otherwise be compiled with the deriving
    /// crate, called or not, and with it the f64 regressor (on chain24, a third of a derive's build).
    fn base_impl(&self, type_name: &str) -> String {
        let base = &self.model.base;
        let Sizes { n, p0, p1 } = self.sizes;
        let pb = base.columns.len();
        let names = base
            .names
            .iter()
            .map(|s| format!("{s:?}"))
            .collect::<Vec<_>>()
            .join(", ");
        let columns = base
            .columns
            .iter()
            .map(|c| c.to_string())
            .collect::<Vec<_>>()
            .join(", ");
        let rows = base
            .map
            .iter()
            .map(|row| format!("[{}]", literals(row.iter().copied())))
            .collect::<Vec<_>>()
            .join(", ");
        let values = literals(base.values.iter().copied());
        format!(
            "{LINT_ALLOWS}impl ::tvdyn::BaseParameters<{n}, {p0}, {pb}> for {type_name} {{\n\
             const BASE_NAMES: [&'static str; {pb}] = [{names}];\n\
             const BASE_COLUMNS: [usize; {pb}] = [{columns}];\n\
             const BASE_MAP: [[f64; {p0}]; {pb}] = [{rows}];\n\
             const PHI0_BASE: [f64; {pb}] = [{values}];\n\
             /// The independent columns of Y0.\n\
             #[inline]\n\
             fn base_regressor(&self, q: &::tvdyn::Vector<{n}>, qd: &::tvdyn::Vector<{n}>, v: &::tvdyn::Vector<{n}>, a: &::tvdyn::Vector<{n}>) -> ::tvdyn::Matrix<{n}, {pb}> {{\n\
             let y0 = <Self as ::tvdyn::Model<{n}, {p0}, {p1}>>::regressor(self, q, qd, v, a).y0;\n\
             ::tvdyn::Matrix::<{n}, {pb}>::from_fn(|i, k| y0[(i, <Self as ::tvdyn::BaseParameters<{n}, {p0}, {pb}>>::BASE_COLUMNS[k])])\n\
             }}\n\
             }}\n"
        )
    }
}

/// `Some(value)` if every pivot is positive and every entry of the value finite, else `None`; `None` alone
/// where a pivot is a constant that is not (`never`: a joint moving no mass, `Form::Singular`).
fn if_positive(value: &str, pivots: &str, scalar: Scalar, never: bool) -> String {
    if never {
        return "::core::option::Option::None".into();
    }
    let zero = scalar.literal(0.0);
    format!(
        "{{ let value = {value}; if [{pivots}].iter().all(|d| *d > {zero}) && value.iter().all(|x| ::tvdyn::Real::is_finite(*x)) {{ ::core::option::Option::Some(value) }} else {{ ::core::option::Option::None }} }}"
    )
}

/// `path { field: value, … }`.
fn struct_value(path: &str, fields: &[&str], values: &[String]) -> String {
    let fields: Vec<String> = fields
        .iter()
        .zip(values)
        .map(|(f, v)| format!("{f}: {v}"))
        .collect();
    format!("{path} {{ {} }}", fields.join(", "))
}

/// Rust string literals, comma-separated.
fn strs<'s>(xs: impl IntoIterator<Item = &'s str>) -> String {
    xs.into_iter()
        .map(|s| format!("{s:?}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Round-tripping literals, comma-separated.
/// `::tvdyn::JointLimit { .. }, ..` of each joint.
fn joint_limits(limits: &[crate::chain::JointLimit]) -> String {
    let one = |l: &crate::chain::JointLimit| {
        format!(
            "::tvdyn::JointLimit {{ lower: {}, upper: {}, velocity: {}, effort: {} }}",
            literal(l.lower),
            literal(l.upper),
            literal(l.velocity),
            literal(l.effort)
        )
    };
    limits.iter().map(one).collect::<Vec<_>>().join(", ")
}

fn literals(xs: impl IntoIterator<Item = f64>) -> String {
    xs.into_iter().map(literal).collect::<Vec<_>>().join(", ")
}
