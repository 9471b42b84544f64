//! The schedule of one generated function, independent of the language it is printed in: which inputs it
//! reads, which sines and cosines of joint angles it computes as pairs, which subexpressions it binds to
//! temporaries and in what order, and the entries of its output blocks.
//!
//! Nodes are visited in id order, in which children come before their parents: a temporary is bound after
//! everything it uses, and the schedule is deterministic.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use crate::sym::{Expr, Graph, Node, Var};

/// Most temporaries of one function bound each by its own `let`; past it they go into one array, or are
/// declared up front (see [`Storage`]).
const MAX_LETS: usize = 400;

/// Temporaries from which a function declares them up front rather than keeping them in an array (see
/// [`Storage::Declared`]), in [`depth_first`] order: above every function the six- and seven-joint arms
/// generate; the 12-joint chain's regressor (2,035) and every large function of longer chains are
/// declared, and those that are methods are printed in segments (`super::segments`), each segment's
/// temporaries declared. A bundle that would be segmented is not generated (`Emitter::would_be_segmented`):
/// the Gen3's `control_step`, 2,132 temporaries since its body frames are slid. Kept in one array instead
/// (this limit at 3,000) it ran 0.92 × its three segments' time by the fastest batches, as the separate
/// calls do (`tools/ab_timing.py`, 14 rounds over seven link layouts a side, twenty-ninth session), so the
/// limit stays where the 12-joint chain's regressor, which `tests/scale_chains.rs` compiles and compares,
/// is in segments.
const DECLARED_FROM: usize = 2000;

/// Where a function of `temporaries` temporaries, `shared` of them nodes read twice or more, keeps them.
/// `Lets` is decided by the shared nodes (what the code had before the depth-forced bindings were added),
/// but never past [`DECLARED_FROM`] temporaries: a deep expression read once binds temporaries that no
/// sharing counts, and a few thousand nested `let` scopes overflow rustc's stack ([`Storage::Array`]).
fn storage(shared: usize, temporaries: usize) -> Storage {
    match temporaries {
        n if n >= DECLARED_FROM => Storage::Declared,
        _ if shared <= MAX_LETS => Storage::Lets,
        _ => Storage::Array,
    }
}

/// Where a function keeps its temporaries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Storage {
    /// Each bound by a `let` of its own.
    Lets,
    /// In one array `t[k]`. Each `let` opens a lexical scope nested in the one before, and rustc's
    /// debug-info emission recurses once per nested scope: past a few thousand it overflows its stack.
    Array,
    /// Declared up front, a group of them to one `let`, and assigned in order (`let [t0, t1, …]: [T; 256];`
    /// then `t0 = …;`): locals, as `let`s are, in a few dozen scopes. Indexing an array of thousands made
    /// type and borrow checking and LLVM's scalar replacement grow faster than the function (chain24,
    /// every method called: 257 s and 3.9 GB to build in arrays against 97 s and 1.5 GB declared;
    /// BENCHMARKS.md §4); on the six- and seven-joint arms, declared, the same code executed 0.97–1.07 × the
    /// instructions, so they keep the array. A dispatched method of these is printed in segments
    /// (`super::segments`), each declaring its own.
    Declared,
}

/// Inline depth past which a subexpression is bound to a temporary even if it is used once, so that no
/// printed expression nests deeper.
const MAX_DEPTH: u32 = 6;

/// Joints from which every method computes its sines and cosines together, vectorised. The choice is the
/// chain's, not the method's, so that each angle's sine is the same in every method (`terms` equals the
/// separate methods to the bit). On the two-joint NSK arm, whose methods take one or two angles, libm's
/// one-angle calls are faster: together, its regressor took 36 ns against 29 and `terms` + `regressor`
/// 52 against 32 (anchor_timing, alternated three times).
pub const TRIG_TOGETHER_MIN_JOINTS: usize = 3;

/// Sine and cosine of a joint angle, computed together where both are needed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Trig {
    /// The joint coordinate.
    pub var: Var,
    /// Its sine, if used.
    pub sin: Option<Expr>,
    /// Its cosine, if used.
    pub cos: Option<Expr>,
}

/// The schedule of one function.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The variables the function reads (a subset of its inputs').
    pub used_vars: HashSet<Var>,
    /// Sines and cosines of joint angles, in the order they are computed.
    pub trig: Vec<Trig>,
    /// Whether they are computed all together (`sin_cos_all`), as on a chain of at least
    /// [`TRIG_TOGETHER_MIN_JOINTS`] joints, or one angle at a time.
    pub trig_together: bool,
    /// Subexpressions bound to temporaries, in evaluation order.
    pub temporaries: Vec<Expr>,
    /// Where the temporaries are kept.
    pub storage: Storage,
    /// The output blocks: each block's entries in storage order (column-major).
    pub blocks: Vec<Vec<Expr>>,
    /// Which products this function's sums fuse ([`Fusion`]).
    pub fusion: Fusion,
    /// Whether it is under a contract whose bundles run through `tvdyn::dispatch`, so that it does too
    /// however small (`super::rust::dispatches`); false unless the emitter says so.
    pub contract_dispatched: bool,
    /// Whether, dispatched, it keeps `tvdyn::dispatch`'s AVX-512 copy (`Kernel::AVX512`): true unless the
    /// emitter says the model is too large for a third copy ([`AVX512_MAX_OPERATIONS`]).
    pub avx512: bool,
    /// Whether its sines and cosines are packed for 512-bit vectors (`sin_cos_all_packed`): its term's
    /// row says so (`crate::terms::Spec::packed_trig`); false unless the emitter says so.
    pub packed_trig: bool,
}

/// The arithmetic of a model's methods together (`SymbolicModel::code_ops`) up to which its dispatched
/// functions are compiled a third time, for AVX-512: every six- and seven-joint arm of the repository
/// (9,683–33,871; the Panda with a payload 24,282) and the synthetic chains up to eight joints (48,477),
/// not chain9 (60,767) nor chain24 (291,843), whose release build is at 52–55 s of issue 14's 60 s. The
/// copy costs up to a half more release build time (BENCHMARKS.md §3: chain8 17.7–23.5 s against
/// 14.9–15.7, the Panda with a payload 13.4–13.5 against 10.3–13.0, the Gen3 no more), for up to 1.7 × the
/// speed of the longest bodies on a CPU with AVX-512 (§1).
pub const AVX512_MAX_OPERATIONS: usize = 50_000;

/// The rule of [`AVX512_MAX_OPERATIONS`], in one place for the emitter and the header: the model's
/// operations in all if its dispatched functions leave out the AVX-512 copy, `None` if they keep it.
pub fn leaves_out_avx512(model: &crate::SymbolicModel) -> Option<usize> {
    let ops = model.code_ops();
    (ops > AVX512_MAX_OPERATIONS).then_some(ops)
}

/// Which products of coefficient ±1 after a sum's first term the printer fuses into `mul_add(a, b, acc)`.
#[derive(Clone, Debug)]
pub enum Fusion {
    /// Each that the function does not bind (a bound one is added after its own rounding).
    Unbound,
    /// Each that the [`Contract`] fuses into that sum, bound or not.
    Contract(Arc<Contract>),
}

impl Fusion {
    /// The products of `sum` the printer fuses whether or not they are bound, reading their factors where
    /// the sum is printed: those of [`Fusion::Contract`]; none under [`Fusion::Unbound`], which fuses only
    /// what is printed inline anyway.
    pub(super) fn fused_bound_or_not(&self, g: &Graph, sum: Expr) -> Vec<Expr> {
        match self {
            Fusion::Unbound => Vec::new(),
            Fusion::Contract(c) => fused_products(g, sum, c),
        }
    }

    /// Whether the printer fuses the product `product` of the sum `sum`, `bound` or not.
    pub fn fuses(&self, sum: Expr, product: Expr, bound: bool) -> bool {
        match self {
            Fusion::Unbound => !bound,
            Fusion::Contract(c) => c.fuses(sum, product),
        }
    }
}

/// What keeps a bundle of methods (`terms`, `control_step`) equal to its members to the bit: a sum rounds
/// the same in every one of them that computes it. A method alone fuses a product into a sum where it does
/// not bind it, and binds what it reads twice, so the same sum could round differently in a member and in
/// a bundle that also reads the product elsewhere (or in two members, when one reads the product twice).
/// Here the decision is the pair's: the sum's product is fused wherever the sum is computed, bound or not,
/// if in some member that computes the sum the sum is the product's only reader (where that member alone
/// fused it), and added after its own rounding everywhere otherwise (where every member alone bound it).
/// Requiring every member instead made M 1.03–1.07 × the instructions on six arms (its sums' products
/// read again by C); with some member, M and the regressor are within 2 % of the rule it replaces and C
/// within 2.5 % but the Z1's, 6.9 % (BENCHMARKS.md §1, "instructions_contract").
#[derive(Debug)]
pub struct Contract {
    /// Per member: by node index, whether it computes the node, and how often it reads it (an output
    /// counting twice, saturating).
    members: Vec<(Vec<bool>, Vec<u8>)>,
}

impl Contract {
    /// The contract of members returning these outputs.
    pub fn new(g: &Graph, members: &[Vec<Expr>]) -> Contract {
        let members = members
            .iter()
            .map(|roots| {
                let (reach, order) = g.reached(roots);
                let mut reads = vec![0u8; g.len()];
                for &e in roots {
                    reads[e.index()] = 2;
                }
                for &e in &order {
                    for c in g.children(e) {
                        reads[c.index()] = reads[c.index()].saturating_add(1);
                    }
                }
                (reach, reads)
            })
            .collect();
        Contract { members }
    }

    /// Whether `product`, a term of `sum`, is fused into it: in some member computing `sum`, `sum` reads it
    /// once and nothing else does.
    fn fuses(&self, sum: Expr, product: Expr) -> bool {
        self.members
            .iter()
            .filter(|(reach, _)| reach[sum.index()])
            .any(|(_, reads)| reads[product.index()] == 1)
    }
}

impl Plan {
    /// The plan of a function returning `blocks`, each given row-major with its number of rows; `joints`
    /// are the joint coordinates, whose sines and cosines are computed as pairs.
    pub fn new(g: &Graph, blocks: &[(usize, &[Expr])], joints: &HashSet<Var>) -> Plan {
        Plan::with_fusion(g, blocks, joints, Fusion::Unbound)
    }

    /// [`Plan::new`], its sums' products fused as `fusion` says.
    pub fn with_fusion(
        g: &Graph,
        blocks: &[(usize, &[Expr])],
        joints: &HashSet<Var>,
        fusion: Fusion,
    ) -> Plan {
        let roots: Vec<Expr> = blocks
            .iter()
            .flat_map(|(_, es)| es.iter().copied())
            .collect();
        let (reach, order) = g.reached(&roots);
        let uses = use_counts(g, &order, &roots, &fusion);
        let used_vars: HashSet<Var> = order
            .iter()
            .filter_map(|&e| match g.node(e) {
                Node::Var(v) => Some(*v),
                _ => None,
            })
            .collect();
        let trig = trig_pairs(g, &reach, &order, joints);
        let mut bound = vec![false; g.len()];
        for e in trig.iter().flat_map(|t| t.sin.into_iter().chain(t.cos)) {
            bound[e.index()] = true;
        }
        let shared = order
            .iter()
            .filter(|e| uses[e.index()] >= 2 && !is_leaf(g, **e))
            .count();
        let mut temporaries = temporaries(g, &order, &uses, &mut bound);
        let blocks: Vec<Vec<Expr>> = blocks
            .iter()
            .map(|&(rows, es)| column_major(rows, es))
            .collect();
        let storage = storage(shared, temporaries.len());
        if storage == Storage::Declared {
            let ordered = depth_first(g, &blocks, &temporaries, &trig);
            debug_assert_eq!(ordered.len(), temporaries.len(), "each temporary once");
            temporaries = ordered;
        }
        Plan {
            used_vars,
            trig,
            trig_together: joints.len() >= TRIG_TOGETHER_MIN_JOINTS,
            temporaries,
            storage,
            blocks,
            fusion,
            contract_dispatched: false,
            avx512: true,
            packed_trig: false,
        }
    }
}

fn is_leaf(g: &Graph, e: Expr) -> bool {
    matches!(g.node(e), Node::Const(_) | Node::Var(_))
}

/// Uses of each node by the other reachable nodes (`order`) and by the outputs (an output counts twice: it
/// is always bound once). Under [`Fusion::Contract`] a product that the printer fuses into a sum reads its
/// factors, not itself, whether or not it is bound ([`fused_products`]): its uses are those of its
/// factors, so that a factor is bound rather than computed twice, and a product read only so is never
/// evaluated whole (its own children count no use). `order` is children first.
fn use_counts(g: &Graph, order: &[Expr], roots: &[Expr], fusion: &Fusion) -> Vec<u32> {
    let mut uses = vec![0u32; g.len()];
    for &e in roots {
        uses[e.index()] += 2;
    }
    for &e in order.iter().rev() {
        if uses[e.index()] == 0 {
            continue;
        }
        let fused = fusion.fused_bound_or_not(g, e);
        for c in g.children(e) {
            match g.node(c) {
                Node::Mul(a, b) if fused.contains(&c) => {
                    uses[a.index()] += 1;
                    uses[b.index()] += 1;
                }
                _ => uses[c.index()] += 1,
            }
        }
    }
    uses
}

/// The terms of `e`, if it is a sum, that the printer fuses into multiply-adds under [`Fusion::Contract`]:
/// each product of coefficient ±1 after the first term (or after a non-zero constant) that the contract
/// fuses, as `mul_add(a, b, acc)` on the factors of `a · b` (`super::rust::Printer::sum`).
fn fused_products(g: &Graph, e: Expr, contract: &Contract) -> Vec<Expr> {
    let Node::Sum {
        constant, terms, ..
    } = g.node(e)
    else {
        return Vec::new();
    };
    let skip = usize::from(constant.get() == 0.0);
    terms
        .iter()
        .skip(skip)
        .filter(|(k, t)| {
            k.get().abs() == 1.0 && matches!(g.node(*t), Node::Mul(..)) && contract.fuses(e, *t)
        })
        .map(|&(_, t)| t)
        .collect()
}

/// The sines and cosines of joint coordinates that are reachable (flagged in `reach`, listed in `order`),
/// each coordinate once, paired.
fn trig_pairs(g: &Graph, reach: &[bool], order: &[Expr], joints: &HashSet<Var>) -> Vec<Trig> {
    let mut done: HashSet<Var> = HashSet::new();
    let mut out = Vec::new();
    for &e in order {
        let (Node::Sin(arg) | Node::Cos(arg)) = g.node(e) else {
            continue;
        };
        let Node::Var(v) = g.node(*arg) else {
            continue;
        };
        if !joints.contains(v) || !done.insert(*v) {
            continue;
        }
        let live = |node: Node| g.lookup(&node).filter(|x| reach[x.index()]);
        out.push(Trig {
            var: *v,
            sin: live(Node::Sin(*arg)),
            cos: live(Node::Cos(*arg)),
        });
    }
    out
}

/// The nodes to bind, of the reachable `order`: every one used at least twice, and any whose inline depth
/// would exceed [`MAX_DEPTH`]. `bound` flags the nodes bound already (by index), and those bound here.
fn temporaries(g: &Graph, order: &[Expr], uses: &[u32], bound: &mut [bool]) -> Vec<Expr> {
    let mut depth = vec![0u32; g.len()];
    let mut out = Vec::new();
    for &e in order {
        let i = e.index();
        if bound[i] || is_leaf(g, e) {
            continue;
        }
        // Inline depth of this node if it were not bound.
        depth[i] = 1 + g
            .children(e)
            .filter(|c| !bound[c.index()])
            .map(|c| depth[c.index()])
            .max()
            .unwrap_or(0);
        // A node read only as the factors of a multiply-add (no use of its own) is never printed whole.
        if uses[i] >= 2 || (uses[i] > 0 && depth[i] > MAX_DEPTH) {
            out.push(e);
            bound[i] = true;
            depth[i] = 0;
        }
    }
    out
}

/// `temporaries` depth first from the outputs: each output entry's values as one run, a value shared with
/// entries before it where the first reads it. Any order in which a value follows those it reads computes
/// the same numbers. Functions of [`DECLARED_FROM`] temporaries or more take this order rather than the
/// graph's, in which a value is often computed far from where it is read: a 24-joint chain's methods, cut
/// into segments (`super::segments`), hand on fewer values from one to the next (its gravity, cut in id
/// order, 1,151 of its 2,377 temporaries; in this order 125).
fn depth_first(g: &Graph, blocks: &[Vec<Expr>], temporaries: &[Expr], trig: &[Trig]) -> Vec<Expr> {
    let temporary: HashSet<Expr> = temporaries.iter().copied().collect();
    let trig: HashSet<Expr> = trig
        .iter()
        .flat_map(|t| t.sin.into_iter().chain(t.cos))
        .collect();
    let mut seen: HashSet<Expr> = HashSet::new();
    let mut order = Vec::with_capacity(temporaries.len());
    for &root in blocks.iter().flatten() {
        // (node, whether its children are done)
        let mut stack = vec![(root, false)];
        while let Some((e, done)) = stack.pop() {
            if done {
                if temporary.contains(&e) {
                    order.push(e);
                }
                continue;
            }
            if trig.contains(&e) || !seen.insert(e) {
                continue;
            }
            stack.push((e, true));
            for c in g.children(e).rev() {
                stack.push((c, false));
            }
        }
    }
    order
}

/// Row-major `es` with `rows` rows, in column-major order (nalgebra's storage, so that the entries are
/// moved into the matrix rather than transposed).
fn column_major(rows: usize, es: &[Expr]) -> Vec<Expr> {
    let cols = es.len().checked_div(rows).unwrap_or(0);
    (0..cols)
        .flat_map(|j| (0..rows).map(move |i| es[i * cols + j]))
        .collect()
}

/// The names of the nodes the printer must not inline: what the plan binds, by the printer's names.
pub type Bindings = HashMap<Expr, String>;

#[cfg(test)]
mod tests {
    use super::*;

    /// An expression read once all the way down binds a temporary every [`MAX_DEPTH`] levels and shares
    /// none: its temporaries, not its shared nodes, must decide that thousands of them are not `let`s.
    #[test]
    fn a_deep_expression_read_once_is_declared_past_the_limit() {
        let mut g = Graph::new();
        let vars: Vec<Expr> = (0..8).map(|k| g.var(format!("x{k}")).1).collect();
        let mut e = vars[0];
        for k in 0..(DECLARED_FROM + 10) * (MAX_DEPTH as usize + 2) {
            let x = vars[1 + k % 7];
            e = if k % 2 == 0 { g.mul(e, x) } else { g.add(e, x) };
        }
        let plan = Plan::new(&g, &[(1, &[e])], &HashSet::new());
        assert!(
            plan.temporaries.len() >= DECLARED_FROM,
            "{}",
            plan.temporaries.len()
        );
        assert_eq!(plan.storage, Storage::Declared);
    }

    #[test]
    fn storage_follows_the_shared_nodes_below_the_declared_limit() {
        assert_eq!(storage(MAX_LETS, DECLARED_FROM - 1), Storage::Lets);
        assert_eq!(storage(MAX_LETS + 1, MAX_LETS + 1), Storage::Array);
        assert_eq!(storage(0, DECLARED_FROM), Storage::Declared);
    }

    /// The AVX-512 copy is left out past [`AVX512_MAX_OPERATIONS`], and only there: every kernel of the
    /// nine-joint chain (above it) says so, including its segments' and its frames', and none of the
    /// eight-joint chain's (below it) does.
    #[test]
    fn a_large_model_leaves_out_the_avx512_copy() {
        let chains = [
            (
                "chain8.urdf",
                include_str!("../../../tests/fixtures/chains/chain8.urdf"),
                true,
            ),
            (
                "chain9.urdf",
                include_str!("../../../tests/fixtures/chains/chain9.urdf"),
                false,
            ),
        ];
        for (file, urdf, keeps) in chains {
            let ops = crate::load(file, urdf, &Default::default())
                .unwrap()
                .code_ops();
            assert_eq!(
                ops <= AVX512_MAX_OPERATIONS,
                keeps,
                "{file}: {ops} operations"
            );
            let code = crate::generate(file, urdf, "Chain", &Default::default()).unwrap();
            let kernels = code.matches("::tvdyn::dispatch::Kernel for").count();
            let without = code.matches("const AVX512: bool = false;").count();
            assert!(kernels > 10, "{file}: {kernels} kernels");
            assert_eq!(
                without,
                if keeps { 0 } else { kernels },
                "{file}: {kernels} kernels"
            );
        }
    }
}
