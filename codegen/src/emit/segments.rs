//! Long methods in segments (issue 14, point 4): a dispatched method whose temporaries are declared
//! (2,000 or more, [`Storage::Declared`](super::plan::Storage::Declared), in depth-first order) is printed
//! as a sequence of kernels of about [`SEGMENT_TEMPORARIES`] each, every one run through
//! `tvdyn::dispatch::run_outlined`, which keeps it a function of its own in both instruction sets. Every
//! six- and seven-joint arm's method is below that (the largest, the Panda's `control_step`, 1,908) and
//! is printed whole, as before; the 12-joint chain's regressor (2,053) and every large method of longer
//! chains are in segments.
//!
//! LLVM's register allocator and SLP vectoriser take time more than linear in the length of one straight
//! block (a profile of a 24-joint chain's Coriolis matrix, 7,000 temporaries: `tryLocalSplit` 8.6 %, the
//! vectoriser's scheduling 12 %). In segments each is a small function, and the two cores compile them side
//! by side.
//!
//! Segment `s` returns, as the array `x{s}`, the values of its own that later segments read; a later
//! segment borrows that array and reads each value from it where it uses it (`x0[17]`): a store, and a
//! load where it is read, as a spilled value costs, whichever segment reads it. The last segment builds the
//! method's result itself. The segments are cut where few values cross (see [`cut`]). Nothing else
//! changes: every temporary is the same expression printed the same way, in the same order, so that the
//! results are the same to the bit.
//!
//! What it costs and saves on the 24-joint chain (BENCHMARKS.md §4): its release build with every method
//! called 204 s and 1.5 GB whole against 76 s and 1.1 GB in segments (the same hour), while M, C, Y and
//! forward dynamics execute 1.14, 1.04, 1.13 and 1.05 × the instructions (the values handed on), g 0.89 ×.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt::Write as _;

use super::plan::{Bindings, Fusion, Plan};
use super::rust::{declare, trigonometry, Arg, EmitError, Names, Printer, Scalar};
use crate::sym::{Expr, Graph, Node, Var};

/// Temporaries of one segment, about (see [`cut`]).
const SEGMENT_TEMPORARIES: usize = 1000;

/// One segment: its temporaries and what it reads and hands on.
struct Segment<'p> {
    temporaries: &'p [Expr],
    /// The number of its first temporary (`t{first}`).
    first: usize,
    /// The values it reads that earlier segments define, with the segment defining each.
    inputs: BTreeMap<Expr, usize>,
    /// Its own values that later segments read, in the order of its array (the last segment has none).
    outputs: Vec<Expr>,
    /// The arguments' variables it reads.
    vars: BTreeSet<Var>,
}

#[derive(Default)]
struct Reads {
    values: BTreeSet<Expr>,
    vars: BTreeSet<Var>,
}

/// The bound values (temporaries and trigonometry) and variables `e` reads as printed, not looking inside
/// bound values other than `e` itself (`top`): a product its sum fuses, bound or not, is read as its
/// factors ([`Fusion::fused_bound_or_not`]).
fn reads(
    g: &Graph,
    fusion: &Fusion,
    owner: &HashMap<Expr, usize>,
    e: Expr,
    top: bool,
    out: &mut Reads,
) {
    if !top && owner.contains_key(&e) {
        out.values.insert(e);
        return;
    }
    match g.node(e) {
        Node::Var(v) => {
            out.vars.insert(*v);
        }
        Node::Const(_) => {}
        _ => {
            let fused = fusion.fused_bound_or_not(g, e);
            for c in g.children(e) {
                if fused.contains(&c) {
                    for factor in g.children(c) {
                        reads(g, fusion, owner, factor, false, out);
                    }
                } else {
                    reads(g, fusion, owner, c, false, out);
                }
            }
        }
    }
}

/// `order` cut into `⌈n / SEGMENT_TEMPORARIES⌉` segments of about equal length, each cut where, within a
/// quarter of a segment's length of the equal cut, the fewest values computed before it are read after it
/// (each costs a store and its loads more than in the function whole).
fn cut<'o>(g: &Graph, plan: &Plan, order: &'o [Expr]) -> Vec<&'o [Expr]> {
    let n = order.len();
    let count = n.div_ceil(SEGMENT_TEMPORARIES).max(1);
    if count == 1 {
        return vec![order];
    }
    let crossing = crossings(g, plan, order);
    let slack = n / (4 * count);
    let mut cuts = vec![0];
    for k in 1..count {
        let equal = k * n / count;
        let best = (equal - slack..=equal + slack)
            .min_by_key(|&p| (crossing[p], p.abs_diff(equal)))
            .unwrap_or(equal);
        cuts.push(best);
    }
    cuts.push(n);
    cuts.windows(2).map(|w| &order[w[0]..w[1]]).collect()
}

/// For each `p`, the values a cut before `order[p]` would hand on: defined before `order[p]` (the sines
/// and cosines before everything) and read by it or after it (the outputs after everything).
fn crossings(g: &Graph, plan: &Plan, order: &[Expr]) -> Vec<usize> {
    let n = order.len();
    // Positions shifted by one: 0 the trigonometry, i + 1 `order[i]`, n + 1 the outputs.
    let mut defined: HashMap<Expr, usize> = plan
        .trig
        .iter()
        .flat_map(|t| t.sin.into_iter().chain(t.cos))
        .map(|e| (e, 0))
        .collect();
    defined.extend(order.iter().enumerate().map(|(i, &e)| (e, i + 1)));
    let mut last: HashMap<Expr, usize> = HashMap::new();
    let readers = order.iter().enumerate().map(|(i, &e)| (e, true, i + 1));
    let outputs = plan.blocks.iter().flatten().map(|&e| (e, false, n + 1));
    for (e, top, at) in readers.chain(outputs) {
        let mut r = Reads::default();
        reads(g, &plan.fusion, &defined, e, top, &mut r);
        for v in r.values {
            last.insert(v, at);
        }
    }
    // A value defined at d and last read at l > d crosses the cuts before order[d] … order[l - 1].
    let mut change = vec![0isize; n + 2];
    for (v, &l) in &last {
        change[defined[v]] += 1;
        change[l] -= 1;
    }
    change
        .iter()
        .scan(0isize, |sum, c| {
            *sum += c;
            Some(sum.unsigned_abs())
        })
        .take(n)
        .collect()
}

/// The segments of `plan`: which segment defines each value (the first, the sines and cosines), and what
/// each reads and hands on.
fn segments<'p>(g: &Graph, plan: &'p Plan) -> Vec<Segment<'p>> {
    let chunks = cut(g, plan, &plan.temporaries);
    let mut owner: HashMap<Expr, usize> = HashMap::new();
    for t in &plan.trig {
        owner.extend(t.sin.iter().chain(&t.cos).map(|&e| (e, 0)));
    }
    for (s, chunk) in chunks.iter().enumerate() {
        owner.extend(chunk.iter().map(|&e| (e, s)));
    }
    let last = chunks.len() - 1;
    let mut read: Vec<Reads> = chunks.iter().map(|_| Reads::default()).collect();
    for (s, chunk) in chunks.iter().enumerate() {
        for &e in *chunk {
            reads(g, &plan.fusion, &owner, e, true, &mut read[s]);
        }
    }
    for &e in plan.blocks.iter().flatten() {
        reads(g, &plan.fusion, &owner, e, false, &mut read[last]);
    }
    read[0].vars.extend(plan.trig.iter().map(|t| t.var));
    let mut handed: Vec<BTreeSet<Expr>> = chunks.iter().map(|_| BTreeSet::new()).collect();
    for (s, r) in read.iter().enumerate() {
        for e in &r.values {
            if owner[e] < s {
                handed[owner[e]].insert(*e);
            }
        }
    }
    let mut first = 0;
    let mut segments = Vec::with_capacity(chunks.len());
    for (s, chunk) in chunks.into_iter().enumerate() {
        let inputs = read[s]
            .values
            .iter()
            .filter(|e| owner[*e] < s)
            .map(|e| (*e, owner[e]))
            .collect();
        segments.push(Segment {
            temporaries: chunk,
            first,
            inputs,
            outputs: handed[s].iter().copied().collect(),
            vars: std::mem::take(&mut read[s].vars),
        });
        first += chunk.len();
    }
    segments
}

/// What one segment's kernel borrows: the arguments whose variables it reads, and the arrays of the earlier
/// segments it reads from.
struct Fields<'a> {
    args: Vec<&'a Arg<'a>>,
    arrays: Vec<usize>,
}

impl<'a> Fields<'a> {
    fn of(segment: &Segment<'_>, args: &'a [Arg<'a>]) -> Self {
        let arrays: BTreeSet<usize> = segment.inputs.values().copied().collect();
        Fields {
            args: args
                .iter()
                .filter(|arg| arg.vars.iter().any(|v| segment.vars.contains(v)))
                .collect(),
            arrays: arrays.into_iter().collect(),
        }
    }

    fn names(&self) -> Vec<String> {
        let args = self.args.iter().map(|a| a.name.to_string());
        args.chain(self.arrays.iter().map(|r| format!("x{r}")))
            .collect()
    }
}

/// The body of a segmented method (see the module's documentation); `assemble` builds the returned value
/// (of type `ret`) from the printed output blocks.
#[allow(clippy::too_many_arguments)]
pub(super) fn body(
    printer: &Printer<'_>,
    names: &Names,
    plan: &Plan,
    scalar: Scalar,
    args: &[Arg<'_>],
    ret: &str,
    assemble: impl Fn(&[String]) -> String,
) -> Result<String, EmitError> {
    let segments = segments(printer.g, plan);
    // Where each handed value sits in its segment's array.
    let slot: HashMap<Expr, usize> = segments
        .iter()
        .flat_map(|s| s.outputs.iter().enumerate().map(|(k, &e)| (e, k)))
        .collect();
    let mut glue = String::new();
    let last = segments.len() - 1;
    for (s, segment) in segments.iter().enumerate() {
        let fields = Fields::of(segment, args);
        let mut bound: Bindings = segment
            .inputs
            .iter()
            .map(|(e, r)| (*e, format!("x{r}[{}]", slot[e])))
            .collect();
        let mut text = computed(printer, names, plan, scalar, segment, &fields, &mut bound)?;
        let output = if s == last {
            let _ = writeln!(text, "{}", assemble(&printer.blocks(&bound, plan)?));
            ret.to_string()
        } else {
            let handed: Vec<&str> = segment.outputs.iter().map(|e| bound[e].as_str()).collect();
            let _ = writeln!(text, "[{}]", handed.join(", "));
            format!("[{}; {}]", scalar.ty(), segment.outputs.len())
        };
        let kernel = format!("Segment{s}");
        glue += &kernel_item(
            &kernel,
            &fields,
            &segments,
            &output,
            &text,
            scalar,
            plan.avx512,
        );
        let call = format!(
            "::tvdyn::dispatch::run_outlined({})",
            construct(&kernel, &fields, scalar)
        );
        if s == last {
            let _ = writeln!(glue, "{call}");
        } else {
            let _ = writeln!(glue, "let x{s} = {call};");
        }
    }
    Ok(glue)
}

/// What a segment's kernel computes before it returns: the arguments' entries it reads, the trigonometry
/// (the first segment), its temporaries, each bound in `bound`.
fn computed(
    printer: &Printer<'_>,
    names: &Names,
    plan: &Plan,
    scalar: Scalar,
    segment: &Segment<'_>,
    fields: &Fields<'_>,
    bound: &mut Bindings,
) -> Result<String, EmitError> {
    let mut text = String::new();
    for arg in &fields.args {
        for (k, v) in arg.vars.iter().enumerate() {
            if segment.vars.contains(v) {
                let _ = writeln!(text, "let {} = {}[{k}];", printer.var(*v)?, arg.name);
            }
        }
    }
    if segment.first == 0 {
        trigonometry(&mut text, bound, names, printer, plan, scalar)?;
    }
    let numbers = segment.first..segment.first + segment.temporaries.len();
    declare(&mut text, numbers.clone(), scalar);
    for (k, &e) in numbers.zip(segment.temporaries) {
        let value = printer.text(bound, e, true)?;
        let _ = writeln!(text, "t{k} = {value};");
        bound.insert(e, format!("t{k}"));
    }
    Ok(text)
}

/// The kernel's value: `Segment1 { q, x0: &x0 }`.
fn construct(kernel: &str, fields: &Fields<'_>, scalar: Scalar) -> String {
    if fields.args.is_empty() && fields.arrays.is_empty() {
        return match scalar {
            Scalar::Generic => format!("{kernel}::<T>(::core::marker::PhantomData)"),
            Scalar::F64 => kernel.to_string(),
        };
    }
    let args = fields.args.iter().map(|a| a.name.to_string());
    let arrays = fields.arrays.iter().map(|r| format!("x{r}: &x{r}"));
    let all: Vec<String> = args.chain(arrays).collect();
    format!("{kernel} {{ {} }}", all.join(", "))
}

/// `struct Segment{s}` borrowing its fields, and its `tvdyn::dispatch::Kernel` impl running `text` and
/// returning `output`.
fn kernel_item(
    kernel: &str,
    fields: &Fields<'_>,
    segments: &[Segment<'_>],
    output: &str,
    text: &str,
    scalar: Scalar,
    avx512: bool,
) -> String {
    let without = super::rust::without_avx512(avx512);
    let t = scalar.ty();
    let generic = scalar == Scalar::Generic;
    let names = fields.names();
    if names.is_empty() {
        // Reads nothing variable: not reached by the models' methods, whose every temporary reads an
        // argument or a value before it, but printed correctly all the same.
        let (decl, imp, used) = if generic {
            (
                format!("struct {kernel}<T>(::core::marker::PhantomData<T>);\n"),
                "<T: ::tvdyn::Real>",
                "<T>",
            )
        } else {
            (format!("struct {kernel};\n"), "", "")
        };
        return format!(
            "{decl}impl{imp} ::tvdyn::dispatch::Kernel for {kernel}{used} {{\n\
             type Output = {output};\n{without}\
             #[inline(always)]\n\
             fn run<A: ::tvdyn::dispatch::MulAdd>(self) -> {output} {{\n{text}}}\n\
             }}\n"
        );
    }
    let (generics, impl_generics, use_generics) = if generic {
        ("<'a, T: ::tvdyn::Real>", "<T: ::tvdyn::Real>", "<'_, T>")
    } else {
        ("<'a>", "", "<'_>")
    };
    let args = fields.args.iter().map(|arg| {
        // Every argument is a reference to a vector (`Emitter::method_with`): the field borrows it.
        let ty = arg.ty.strip_prefix('&').unwrap_or(&arg.ty);
        format!("{}: &'a {ty},\n", arg.name)
    });
    let arrays = fields
        .arrays
        .iter()
        .map(|&r| format!("x{r}: &'a [{t}; {}],\n", segments[r].outputs.len()));
    let decls: String = args.chain(arrays).collect();
    format!(
        "struct {kernel}{generics} {{\n{decls}}}\n\
         impl{impl_generics} ::tvdyn::dispatch::Kernel for {kernel}{use_generics} {{\n\
         type Output = {output};\n{without}\
         #[inline(always)]\n\
         fn run<A: ::tvdyn::dispatch::MulAdd>(self) -> {output} {{\n\
         let {kernel} {{ {} }} = self;\n{text}}}\n\
         }}\n",
        names.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use std::collections::{HashMap, HashSet};

    use super::{reads, segments, Reads, SEGMENT_TEMPORARIES};
    use crate::emit::plan::Plan;
    use crate::sym::{Expr, Graph};

    /// Values from `a` and `b`, each the product of the two before it plus one a third of the way back (so
    /// that reads reach across segments): more than two segments' worth of temporaries.
    fn long_chain(g: &mut Graph, a: Expr, b: Expr) -> Vec<Expr> {
        let mut values = vec![a, b];
        for k in 0..2 * SEGMENT_TEMPORARIES + 300 {
            let p = g.mul(values[k], values[k + 1]);
            let s = g.add(p, values[k / 3]);
            values.push(s);
        }
        values
    }

    /// A segment prints only names it defines or borrows: every value it reads from before it is in the
    /// array of the segment that defined it, and the segments together are the plan's temporaries in
    /// order, so that each is printed once, where the whole function printed it.
    #[test]
    fn every_value_a_segment_reads_is_its_own_or_in_an_earlier_array() {
        let mut g = Graph::new();
        let (_, x) = g.var("x");
        let (_, y) = g.var("y");
        let values = long_chain(&mut g, x, y);
        let outputs = &values[values.len() - 10..];
        let plan = Plan::new(&g, &[(10, outputs)], &HashSet::new());
        assert!(plan.temporaries.len() > 2 * SEGMENT_TEMPORARIES);
        let segments = segments(&g, &plan);
        let count = plan.temporaries.len().div_ceil(SEGMENT_TEMPORARIES);
        assert!(count >= 3);
        assert_eq!(segments.len(), count);
        let equal = plan.temporaries.len() / count;
        for segment in &segments {
            let len = segment.temporaries.len();
            assert!(
                len >= equal / 2 && len <= equal * 3 / 2,
                "about equal: {len} of {equal}"
            );
        }
        let printed: Vec<_> = segments
            .iter()
            .flat_map(|s| s.temporaries.iter().copied())
            .collect();
        assert_eq!(
            printed, plan.temporaries,
            "each temporary once, in the plan's order"
        );
        let owner: HashMap<_, usize> = segments
            .iter()
            .enumerate()
            .flat_map(|(s, seg)| seg.temporaries.iter().map(move |&e| (e, s)))
            .collect();
        let mut across_two = 0;
        for (s, segment) in segments.iter().enumerate() {
            assert_eq!(
                segment.first,
                printed
                    .iter()
                    .position(|e| *e == segment.temporaries[0])
                    .unwrap()
            );
            for (e, &r) in &segment.inputs {
                assert_eq!(owner[e], r, "an input's segment is the one defining it");
                assert!(r < s, "which is earlier");
                assert!(segments[r].outputs.contains(e), "and hands it on");
                across_two += usize::from(r + 1 < s);
            }
            for (k, &e) in segment.temporaries.iter().enumerate() {
                let mut r = Reads::default();
                reads(&g, &plan.fusion, &owner, e, true, &mut r);
                for v in &r.values {
                    let own_before = segment.temporaries[..k].contains(v);
                    assert!(
                        own_before || segment.inputs.contains_key(v),
                        "{v:?} read by {e:?} unbound"
                    );
                }
            }
        }
        assert!(
            segments.last().unwrap().outputs.is_empty(),
            "the last builds the result"
        );
        assert!(
            across_two > 0,
            "the test reaches across more than one segment"
        );
    }

    /// The `f64` form (no generic scalar, a lifetime only) parses as Rust, and every segment but the first
    /// borrows the arrays it reads; the methods of today's models that are segmented are all generic (the
    /// 12-joint chain's, compiled by `tests/scale_chains.rs`), so that this is what checks it.
    #[test]
    fn an_f64_method_in_segments_is_rust() {
        use crate::emit::rust::{function, Arg, Names, Role, Scalar};
        let urdf = include_str!("../../../robots/nsk_two_link.urdf");
        let mut model = crate::load("nsk.urdf", urdf, &Default::default()).unwrap();
        let names = Names::new(&model);
        let g = &mut model.graph;
        let (a, b) = (g.var_expr(model.q[0]), g.var_expr(model.q[1]));
        let values = long_chain(g, a, b);
        let outputs = values[values.len() - 3..].to_vec();
        let plan = Plan::new(g, &[(3, &outputs[..])], &HashSet::new());
        let args = [Arg {
            name: "q",
            ty: "&::tvdyn::Vector<2>".into(),
            vars: &model.q,
        }];
        let code = function(
            g,
            &names,
            &plan,
            "three",
            Scalar::F64,
            Role::Method,
            &args,
            "[f64; 3]",
            None,
            |p| format!("[{}]", p[0]),
        )
        .unwrap();
        let code = crate::format::format(&format!("impl X {{\n{code}}}\n")).unwrap();
        assert!(code.contains("struct Segment0<'a> {"), "{code}");
        assert!(code.contains("impl ::tvdyn::dispatch::Kernel for Segment1<'_> {"));
        assert!(code.contains("x0: &'a [f64; "));
        assert!(code.contains("type Output = [f64; 3];"));
        assert!(!code.contains("T::"));
    }

    /// A bundle whose one function would be printed in segments is not generated, so that the trait's
    /// default, the separate calls, serves (`Emitter::would_be_segmented`): the 8-joint chain's
    /// `control_step` (2,608 temporaries) is left out and its `terms` kept; the 6-joint chain keeps both.
    #[test]
    fn a_bundle_that_would_be_segmented_is_left_to_the_default() {
        let methods = |name: &str, urdf: &str| {
            let code = crate::generate(name, urdf, "Chain", &Default::default()).unwrap();
            (
                code.contains("fn control_step<"),
                code.contains("fn terms<"),
            )
        };
        let chain8 = include_str!("../../../tests/fixtures/chains/chain8.urdf");
        let chain6 = include_str!("../../../tests/fixtures/chains/chain6.urdf");
        assert_eq!(methods("chain8.urdf", chain8), (false, true));
        assert_eq!(methods("chain6.urdf", chain6), (true, true));
    }

    /// Which methods are printed in segments, for `tests/scale_chains.rs`, which compiles the 12-joint
    /// chain in the dev profile (debug info on) and compares it with the evaluation: its regressor (2,035
    /// temporaries) is, in three, each declaring its temporaries in groups of 256 and assigning each once,
    /// the last building the result; its Coriolis matrix (1,808) is whole and keeps the array.
    #[test]
    fn the_twelve_joint_chain_has_its_regressor_in_segments() {
        let urdf = include_str!("../../../tests/fixtures/chains/chain12.urdf");
        let code = crate::generate("chain12.urdf", urdf, "Chain12", &Default::default()).unwrap();
        let body = |name: &str| {
            let start = code.find(&format!("fn {name}<")).unwrap();
            let end = code[start..].find("\n    }\n").unwrap();
            code[start..start + end].to_string()
        };
        let regressor = body("regressor");
        assert!(regressor.contains("let x1 = ::tvdyn::dispatch::run_outlined(Segment1 {"));
        assert!(regressor.contains("::tvdyn::dispatch::run_outlined(Segment2 {"));
        assert!(!regressor.contains("Segment3"));
        assert!(regressor.contains("type Output = ::tvdyn::Regressor<12,"));
        assert!(regressor.contains("x0: &'a [T; "));
        let groups = regressor.matches(": [T; 256];").count();
        assert!(
            (5..=8).contains(&groups),
            "2,035 in three segments, each in groups of 256 and one fewer: {groups}"
        );
        assert!(regressor.contains("\n                t0 = ") && !regressor.contains("t[0]"));
        let coriolis = body("coriolis");
        assert!(!coriolis.contains("run_outlined"));
        assert!(coriolis.contains("let mut t = [T::from_f64(0.0); 1808];"));
        assert!(coriolis.contains("::tvdyn::dispatch::run(Kernel"));
    }
}
