//! The symbolic engine: an expression graph with structural sharing.
//!
//! Every expression is a node of one [`Graph`]; building a node that already exists returns the existing
//! one (hash-consing), so a common subexpression is built once however often the derivation asks for it.
//! Constructors simplify as they build: constants fold, sums are kept as linear combinations
//! `c0 + Σ cᵢ tᵢ` over distinct terms (so `x − x` is 0 and `c + (1 − c)` is 1), and a product's scalar
//! factors are pulled into the enclosing combination. Differentiation is exact and memoised.
//!
//! The simplifications are identities of real numbers, exact for finite values: `0 · x` is 0 and
//! `sin² q + cos² q` is 1 whatever x and q, so a term does not read an input it does not depend on, and
//! a NaN or an infinity in such an input does not reach the result (the generated code's inputs are
//! checked where it matters: the controllers refuse non-finite measurements, `forward_dynamics` its
//! non-finite results).
//!
//! Node ids grow in construction order, and the graph is only ever walked in id order, so every output
//! derived from it is deterministic: the hash map is used for look-up only, never iterated.

use std::collections::HashMap;

/// An expression: an index into its [`Graph`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Expr(u32);

impl Expr {
    /// Position in the graph; children always have smaller indices than their parents.
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// The expression at a position of the graph.
    pub fn from_index(i: usize) -> Expr {
        Expr(i as u32)
    }
}

/// A symbolic variable (a joint coordinate, a parameter, ...): an index into `Graph::vars`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Var(pub u32);

/// One node of the graph.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A number.
    Const(Num),
    /// A variable.
    Var(Var),
    /// `constant + Σ coefᵢ · termᵢ`: terms distinct, sorted by id, neither constants nor unsealed sums;
    /// coefs ≠ 0. A *sealed* sum is one further sums take as a single term instead of merging its terms
    /// into theirs: an intermediate of a recursion, evaluated once (see [`Graph::seal`]).
    Sum {
        /// The constant c0.
        constant: Num,
        /// The terms (coefᵢ, termᵢ).
        terms: Box<[(Num, Expr)]>,
        /// Whether later sums take this one as a single term.
        sealed: bool,
    },
    /// `a · b` with `a ≤ b`, neither a constant nor a scaled term.
    Mul(Expr, Expr),
    /// `sin a`.
    Sin(Expr),
    /// `cos a`.
    Cos(Expr),
    /// `1 / a`: only where the derivation divides by a quantity it knows to be positive (a pivot of the
    /// positive definite M, a total mass).
    Recip(Expr),
}

/// The children of a node ([`Graph::children`]): up to two operands, or a sum's terms.
#[derive(Clone, Debug)]
pub enum Children<'a> {
    /// The operands of a product, a sine, a cosine or a reciprocal (none of a leaf).
    Few(std::iter::Take<std::array::IntoIter<Expr, 2>>),
    /// The terms of a sum.
    Terms(std::slice::Iter<'a, (Num, Expr)>),
}

impl Iterator for Children<'_> {
    type Item = Expr;
    fn next(&mut self) -> Option<Expr> {
        match self {
            Children::Few(it) => it.next(),
            Children::Terms(it) => it.next().map(|&(_, t)| t),
        }
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        match self {
            Children::Few(it) => it.size_hint(),
            Children::Terms(it) => it.size_hint(),
        }
    }
}

impl DoubleEndedIterator for Children<'_> {
    fn next_back(&mut self) -> Option<Expr> {
        match self {
            Children::Few(it) => it.next_back(),
            Children::Terms(it) => it.next_back().map(|&(_, t)| t),
        }
    }
}

impl ExactSizeIterator for Children<'_> {}

/// An f64 that can be hashed, as stored in a [`Node`]: its bits, with −0 folded into +0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Num(u64);

impl Num {
    fn new(x: f64) -> Self {
        Num(if x == 0.0 { 0 } else { x.to_bits() })
    }
    /// The number.
    pub fn get(self) -> f64 {
        f64::from_bits(self.0)
    }
}

/// A linear combination `c0 + Σ cᵢ tᵢ`, the working form of sums.
#[derive(Clone, Debug, Default)]
struct Linear {
    constant: f64,
    terms: Vec<(f64, Expr)>,
}

/// The terms `a + k·b` of two sorted term lists, sorted, like terms added (`a`'s coefficient first).
fn merge(a: impl Iterator<Item = (f64, Expr)>, k: f64, b: &[(Num, Expr)]) -> Vec<(f64, Expr)> {
    let mut a = a.peekable();
    let mut b = b.iter().map(|&(kb, t)| (kb.get(), t)).peekable();
    let mut out = Vec::with_capacity(a.size_hint().0 + b.len());
    loop {
        let next = match (a.peek(), b.peek()) {
            (Some(&(ka, ta)), Some(&(kb, tb))) if ta == tb => {
                a.next();
                b.next();
                (ka + k * kb, ta)
            }
            (Some(&(_, ta)), Some(&(_, tb))) if ta < tb => a.next().unwrap(),
            (Some(_), None) => a.next().unwrap(),
            (_, Some(&(kb, tb))) => {
                b.next();
                (k * kb, tb)
            }
            (None, None) => return out,
        };
        out.push(next);
    }
}

/// The terms of [`Graph::parts`]: a sum's, or a single one.
enum Parts<'a> {
    Of(&'a [(Num, Expr)]),
    One([(Num, Expr); 1]),
}

impl Parts<'_> {
    fn as_slice(&self) -> &[(Num, Expr)] {
        match self {
            Parts::Of(terms) => terms,
            Parts::One(term) => term,
        }
    }
}

/// The expression graph.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    /// `vars_below[e]`: one more than the highest variable `e` depends on (0: a constant), so that
    /// ∂e/∂v = 0 is known without a walk when v is above it — a derivative by a parameter then skips the
    /// kinematics, which depend on the joint state alone.
    vars_below: Vec<u32>,
    index: Index,
    vars: Vec<String>,
    derivatives: HashMap<(Expr, Var), Expr, Fx>,
}

/// The hasher of the graph's maps: FxHash (rustc's), where the standard SipHash spent a sixth of a long
/// chain's derivation hashing nodes. The keys are the generator's own, not an adversary's.
type Fx = std::hash::BuildHasherDefault<FxHasher>;

/// The nodes by content, each stored once (in `Graph::nodes`): a node's hash leads to the newest node of
/// that hash, whose `next` leads to the one before, so that a sum is looked up from its terms before a box
/// is made for it, and no node is cloned into a key (a map keyed by nodes held a second copy of every sum's
/// terms: a fifth of a 24-joint chain's derivation went to allocating and freeing them).
#[derive(Clone, Debug, Default)]
struct Index {
    newest: HashMap<u64, u32, Fx>,
    /// `next[e]`: the node before `e` with `e`'s hash, or [`Index::END`].
    next: Vec<u32>,
}

impl Index {
    const END: u32 = u32::MAX;

    /// The node of hash `hash` in `nodes` for which `is` holds.
    fn find(&self, nodes: &[Node], hash: u64, is: impl Fn(&Node) -> bool) -> Option<Expr> {
        let mut e = *self.newest.get(&hash)?;
        while e != Self::END {
            if is(&nodes[e as usize]) {
                return Some(Expr(e));
            }
            e = self.next[e as usize];
        }
        None
    }

    /// Records node `e` (the newest) of hash `hash`.
    fn insert(&mut self, hash: u64, e: Expr) {
        let before = self.newest.insert(hash, e.0).unwrap_or(Self::END);
        debug_assert_eq!(self.next.len(), e.index());
        self.next.push(before);
    }
}

/// The hash of a sum's content, without the sum: what [`node_hash`] gives its node.
fn sum_hash(constant: Num, terms: &[(Num, Expr)], sealed: bool) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = FxHasher::default();
    constant.hash(&mut h);
    terms.hash(&mut h);
    sealed.hash(&mut h);
    h.finish()
}

/// The hash of a node's content.
fn node_hash(node: &Node) -> u64 {
    use std::hash::{Hash, Hasher};
    match node {
        Node::Sum {
            constant,
            terms,
            sealed,
        } => sum_hash(*constant, terms, *sealed),
        other => {
            let mut h = FxHasher::default();
            other.hash(&mut h);
            h.finish()
        }
    }
}

/// Whether `node` is the sum of these parts.
fn is_sum(node: &Node, constant: Num, terms: &[(Num, Expr)], sealed: bool) -> bool {
    matches!(node, Node::Sum { constant: c, terms: t, sealed: s }
        if *c == constant && *s == sealed && **t == *terms)
}

#[derive(Default)]
struct FxHasher(u64);

impl std::hash::Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(word));
        }
    }
    fn write_u8(&mut self, x: u8) {
        self.write_u64(u64::from(x));
    }
    fn write_u32(&mut self, x: u32) {
        self.write_u64(u64::from(x));
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the graph has no node.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node of an expression.
    pub fn node(&self, e: Expr) -> &Node {
        &self.nodes[e.index()]
    }

    /// The expression of `node`, if the graph has it.
    pub fn lookup(&self, node: &Node) -> Option<Expr> {
        self.index.find(&self.nodes, node_hash(node), |n| n == node)
    }

    /// Name of a variable.
    pub fn var_name(&self, v: Var) -> &str {
        &self.vars[v.0 as usize]
    }

    /// Number of variables.
    pub fn var_count(&self) -> usize {
        self.vars.len()
    }

    fn intern(&mut self, node: Node) -> Expr {
        let hash = node_hash(&node);
        if let Some(e) = self.index.find(&self.nodes, hash, |n| *n == node) {
            return e;
        }
        self.push(hash, node)
    }

    /// The sum of these parts, a new node only if the graph has none: the box of its terms is made then.
    fn intern_sum(&mut self, constant: Num, terms: Vec<(Num, Expr)>, sealed: bool) -> Expr {
        let hash = sum_hash(constant, &terms, sealed);
        let found = self
            .index
            .find(&self.nodes, hash, |n| is_sum(n, constant, &terms, sealed));
        found.unwrap_or_else(|| {
            let terms = terms.into_boxed_slice();
            self.push(
                hash,
                Node::Sum {
                    constant,
                    terms,
                    sealed,
                },
            )
        })
    }

    /// `node`, which the graph does not have, as a new node of hash `hash`.
    fn push(&mut self, hash: u64, node: Node) -> Expr {
        let e = Expr(u32::try_from(self.nodes.len()).expect("expression graph exceeds u32 nodes"));
        let below = match &node {
            Node::Const(_) => 0,
            Node::Var(v) => v.0 + 1,
            Node::Sum { terms, .. } => terms
                .iter()
                .map(|&(_, t)| self.vars_below[t.index()])
                .max()
                .unwrap_or(0),
            Node::Mul(a, b) => self.vars_below[a.index()].max(self.vars_below[b.index()]),
            Node::Sin(a) | Node::Cos(a) | Node::Recip(a) => self.vars_below[a.index()],
        };
        self.vars_below.push(below);
        self.nodes.push(node);
        self.index.insert(hash, e);
        e
    }

    /// A new variable and the expression that stands for it.
    pub fn var(&mut self, name: impl Into<String>) -> (Var, Expr) {
        let v = Var(u32::try_from(self.vars.len()).expect("too many variables"));
        self.vars.push(name.into());
        (v, self.intern(Node::Var(v)))
    }

    /// The expression of an existing variable.
    pub fn var_expr(&mut self, v: Var) -> Expr {
        self.intern(Node::Var(v))
    }

    /// A constant.
    pub fn constant(&mut self, x: f64) -> Expr {
        self.intern(Node::Const(Num::new(x)))
    }

    /// The constant 0.
    pub fn zero(&mut self) -> Expr {
        self.constant(0.0)
    }

    /// The constant 1.
    pub fn one(&mut self) -> Expr {
        self.constant(1.0)
    }

    /// The value of `e` if it is a constant.
    pub fn as_const(&self, e: Expr) -> Option<f64> {
        match self.node(e) {
            Node::Const(c) => Some(c.get()),
            _ => None,
        }
    }

    /// Whether `e` is the constant 0.
    pub fn is_zero(&self, e: Expr) -> bool {
        self.as_const(e) == Some(0.0)
    }

    fn linear(&self, e: Expr) -> Linear {
        match self.node(e) {
            Node::Const(c) => Linear {
                constant: c.get(),
                terms: Vec::new(),
            },
            Node::Sum {
                constant,
                terms,
                sealed: false,
            } => Linear {
                constant: constant.get(),
                terms: terms.iter().map(|&(k, t)| (k.get(), t)).collect(),
            },
            _ => Linear {
                constant: 0.0,
                terms: vec![(1.0, e)],
            },
        }
    }

    /// `e` as `c0 + Σ kᵢ tᵢ` as [`linear`](Self::linear) gives it, its terms borrowed from the graph.
    fn parts(&self, e: Expr) -> (f64, Parts<'_>) {
        match self.node(e) {
            Node::Const(c) => (c.get(), Parts::Of(&[])),
            Node::Sum {
                constant,
                terms,
                sealed: false,
            } => (constant.get(), Parts::Of(terms)),
            _ => (0.0, Parts::One([(Num::new(1.0), e)])),
        }
    }

    /// For `sin² x` returns `(x, true)`, for `cos² x` `(x, false)`.
    fn trig_square(&self, e: Expr) -> Option<(Expr, bool)> {
        match self.node(e) {
            Node::Mul(a, b) if a == b => match self.node(*a) {
                Node::Sin(x) => Some((*x, true)),
                Node::Cos(x) => Some((*x, false)),
                _ => None,
            },
            _ => None,
        }
    }

    fn intern_linear(&mut self, mut lin: Linear) -> Expr {
        self.normalise(&mut lin);
        match lin.terms.as_slice() {
            [] => self.constant(lin.constant),
            [(k, t)] if *k == 1.0 && lin.constant == 0.0 => *t,
            _ => {
                let terms = lin.terms.iter().map(|&(k, t)| (Num::new(k), t)).collect();
                self.intern_sum(Num::new(lin.constant), terms, false)
            }
        }
    }

    /// `lin` without its zero terms, and with k1 sin² x + k2 cos² x as k2 + (k1 − k2) sin² x: what every
    /// sum the graph interns is, and what a sum built term by term is after each term ([`Self::accumulate`]).
    fn normalise(&self, lin: &mut Linear) {
        lin.terms.retain(|&(k, _)| k != 0.0);
        // k1 sin² x + k2 cos² x = k2 + (k1 − k2) sin² x: the one trigonometric identity the kinematics of
        // every revolute joint produces (|R v|² = |v|²).
        if lin.terms.len() >= 2 {
            let mut i = 0;
            while i < lin.terms.len() {
                if let Some((x, false)) = self.trig_square(lin.terms[i].1) {
                    let s = self
                        .lookup(&Node::Sin(x))
                        .and_then(|s| self.lookup(&Node::Mul(s, s)));
                    if let Some(j) = s.and_then(|s2| lin.terms.iter().position(|&(_, t)| t == s2)) {
                        let k2 = lin.terms[i].0;
                        lin.constant += k2;
                        lin.terms[j].0 -= k2;
                        lin.terms.remove(i);
                        lin.terms.retain(|&(k, _)| k != 0.0);
                        i = 0;
                        continue;
                    }
                }
                i += 1;
            }
        }
    }

    /// `acc + k·e` as [`Self::add_scaled`] forms it, without interning the partial sum: a sum built term by
    /// term (a rebuilt or differentiated sum, [`Self::sum`]) then adds one node, not one per term.
    fn accumulate(&self, acc: &mut Linear, k: f64, e: Expr) {
        if k == 0.0 {
            return;
        }
        let (c, parts) = self.parts(e);
        let terms = merge(acc.terms.iter().copied(), k, parts.as_slice());
        *acc = Linear {
            constant: acc.constant + k * c,
            terms,
        };
        self.normalise(acc);
    }

    /// `a + b`.
    pub fn add(&mut self, a: Expr, b: Expr) -> Expr {
        self.add_scaled(a, 1.0, b)
    }

    /// `a + k·b`, merging like terms.
    pub fn add_scaled(&mut self, a: Expr, k: f64, b: Expr) -> Expr {
        if k == 0.0 {
            return a;
        }
        let (ca, ta) = self.parts(a);
        let (cb, tb) = self.parts(b);
        let terms = ta.as_slice().iter().map(|&(k, t)| (k.get(), t));
        let out = Linear {
            constant: ca + k * cb,
            terms: merge(terms, k, tb.as_slice()),
        };
        self.intern_linear(out)
    }

    /// Sum of many expressions.
    pub fn sum(&mut self, items: impl IntoIterator<Item = Expr>) -> Expr {
        let mut acc = Linear::default();
        for e in items {
            self.accumulate(&mut acc, 1.0, e);
        }
        self.intern_linear(acc)
    }

    /// `a − b`.
    pub fn sub(&mut self, a: Expr, b: Expr) -> Expr {
        self.add_scaled(a, -1.0, b)
    }

    /// `−a`.
    pub fn neg(&mut self, a: Expr) -> Expr {
        self.scale(-1.0, a)
    }

    /// `k·a`.
    pub fn scale(&mut self, k: f64, a: Expr) -> Expr {
        if k == 0.0 {
            return self.zero();
        }
        if k == 1.0 {
            return a;
        }
        let mut lin = self.linear(a);
        lin.constant *= k;
        for t in &mut lin.terms {
            t.0 *= k;
        }
        self.intern_linear(lin)
    }

    /// `e = k·t` with `t` not scaled, if `e` is a single scaled term or a constant (`t` = None).
    fn split_scale(&self, e: Expr) -> (f64, Option<Expr>) {
        match self.node(e) {
            Node::Const(c) => (c.get(), None),
            Node::Sum {
                constant,
                terms,
                sealed: false,
            } if constant.get() == 0.0 && terms.len() == 1 => (terms[0].0.get(), Some(terms[0].1)),
            _ => (1.0, Some(e)),
        }
    }

    /// `a · b`.
    pub fn mul(&mut self, a: Expr, b: Expr) -> Expr {
        let (ka, ta) = self.split_scale(a);
        let (kb, tb) = self.split_scale(b);
        let k = ka * kb;
        match (ta, tb) {
            (None, None) => self.constant(k),
            (None, Some(_)) => self.scale(ka, b),
            (Some(_), None) => self.scale(kb, a),
            (Some(x), Some(y)) => {
                if k == 0.0 {
                    return self.zero();
                }
                let (x, y) = if x <= y { (x, y) } else { (y, x) };
                let p = self.intern(Node::Mul(x, y));
                self.scale(k, p)
            }
        }
    }

    /// `e` as a sealed sum, if it is a sum of at least two parts: later sums take it as one term, so a
    /// recursion (x_k = A x_{k−1} + b) costs one addition per step instead of re-adding every earlier term.
    /// Cancellations across the seal are no longer found, so only intermediates that are evaluated anyway
    /// (a recursion's velocities, accelerations, Jacobian columns) are sealed.
    pub fn seal(&mut self, e: Expr) -> Expr {
        match self.node(e) {
            Node::Sum {
                constant,
                terms,
                sealed: false,
            } if terms.len() + usize::from(constant.get() != 0.0) >= 2 => {
                let constant = *constant;
                let hash = sum_hash(constant, terms, true);
                let is = |n: &Node| is_sum(n, constant, terms, true);
                if let Some(s) = self.index.find(&self.nodes, hash, is) {
                    return s;
                }
                let terms = terms.to_vec().into_boxed_slice();
                self.push(
                    hash,
                    Node::Sum {
                        constant,
                        terms,
                        sealed: true,
                    },
                )
            }
            _ => e,
        }
    }

    /// `sin a`.
    pub fn sin(&mut self, a: Expr) -> Expr {
        match self.as_const(a) {
            Some(c) => self.constant(c.sin()),
            None => self.intern(Node::Sin(a)),
        }
    }

    /// `cos a`.
    pub fn cos(&mut self, a: Expr) -> Expr {
        match self.as_const(a) {
            Some(c) => self.constant(c.cos()),
            None => self.intern(Node::Cos(a)),
        }
    }

    /// `1 / a`.
    pub fn recip(&mut self, a: Expr) -> Expr {
        match self.as_const(a) {
            Some(c) => self.constant(1.0 / c),
            None => self.intern(Node::Recip(a)),
        }
    }

    /// Dot product.
    pub fn dot(&mut self, a: &[Expr], b: &[Expr]) -> Expr {
        let mut acc = self.zero();
        for (&x, &y) in a.iter().zip(b) {
            let p = self.mul(x, y);
            acc = self.add(acc, p);
        }
        acc
    }

    /// Exact partial derivative ∂e/∂v (memoised).
    pub fn diff(&mut self, e: Expr, v: Var) -> Expr {
        if self.vars_below[e.index()] <= v.0 {
            return self.zero();
        }
        if let Some(&d) = self.derivatives.get(&(e, v)) {
            return d;
        }
        let d = match self.node(e).clone() {
            Node::Const(_) => self.zero(),
            Node::Var(w) => {
                if w == v {
                    self.one()
                } else {
                    self.zero()
                }
            }
            // The derivative of a recursion's intermediate is the intermediate of the derived recursion:
            // `map_sum` keeps the seal.
            Node::Sum { terms, sealed, .. } => {
                self.map_sum(0.0, &terms, sealed, &mut |g, t| g.diff(t, v))
            }
            Node::Mul(a, b) => {
                let da = self.diff(a, v);
                let db = self.diff(b, v);
                let x = self.mul(da, b);
                let y = self.mul(a, db);
                self.add(x, y)
            }
            Node::Sin(a) => {
                let da = self.diff(a, v);
                let c = self.cos(a);
                self.mul(c, da)
            }
            Node::Cos(a) => {
                let da = self.diff(a, v);
                let s = self.sin(a);
                let ds = self.mul(s, da);
                self.neg(ds)
            }
            // d(1/a) = −(1/a)² da.
            Node::Recip(a) => {
                let da = self.diff(a, v);
                let r2 = self.mul(e, e);
                let d = self.mul(r2, da);
                self.neg(d)
            }
        };
        self.derivatives.insert((e, v), d);
        d
    }

    /// `e` with variables replaced by the expressions `value` maps them to (others kept).
    /// `memo` caches the replacement of each node across calls with the same substitution.
    pub fn substitute(
        &mut self,
        e: Expr,
        value: &HashMap<Var, Expr>,
        memo: &mut HashMap<Expr, Expr>,
    ) -> Expr {
        if let Some(&r) = memo.get(&e) {
            return r;
        }
        let r = match self.node(e) {
            Node::Var(v) => value.get(v).copied().unwrap_or(e),
            _ => self.rebuild(e, &mut |g, child| g.substitute(child, value, memo)),
        };
        memo.insert(e, r);
        r
    }

    /// The node of `e` built again from its children mapped by `child` (a sealed sum stays sealed;
    /// constants and variables are returned as they are). Children are mapped in order, each just before it
    /// is combined, so that the graph grows in the same order whatever the map.
    pub fn rebuild(&mut self, e: Expr, child: &mut dyn FnMut(&mut Graph, Expr) -> Expr) -> Expr {
        match self.node(e).clone() {
            Node::Const(_) | Node::Var(_) => e,
            Node::Sum {
                constant,
                terms,
                sealed,
            } => self.map_sum(constant.get(), &terms, sealed, child),
            Node::Mul(a, b) => {
                let x = child(self, a);
                let y = child(self, b);
                self.mul(x, y)
            }
            Node::Sin(a) => {
                let x = child(self, a);
                self.sin(x)
            }
            Node::Cos(a) => {
                let x = child(self, a);
                self.cos(x)
            }
            Node::Recip(a) => {
                let x = child(self, a);
                self.recip(x)
            }
        }
    }

    /// `constant + Σ kᵢ · f(tᵢ)`, sealed if `sealed`: the sum of [`rebuild`](Self::rebuild) and of a
    /// derivative.
    fn map_sum(
        &mut self,
        constant: f64,
        terms: &[(Num, Expr)],
        sealed: bool,
        f: &mut dyn FnMut(&mut Graph, Expr) -> Expr,
    ) -> Expr {
        let mut lin = Linear {
            constant,
            terms: Vec::new(),
        };
        for &(k, t) in terms {
            let ft = f(self, t);
            self.accumulate(&mut lin, k.get(), ft);
        }
        let acc = self.intern_linear(lin);
        if sealed {
            self.seal(acc)
        } else {
            acc
        }
    }

    /// Children of a node, without allocating: the walks over a 24-joint chain's graph visit millions.
    pub fn children(&self, e: Expr) -> Children<'_> {
        let few = |pair: [Expr; 2], n: usize| Children::Few(pair.into_iter().take(n));
        match self.node(e) {
            Node::Const(_) | Node::Var(_) => few([e, e], 0),
            Node::Sum { terms, .. } => Children::Terms(terms.iter()),
            Node::Mul(a, b) => few([*a, *b], 2),
            Node::Sin(a) | Node::Cos(a) | Node::Recip(a) => few([*a, *a], 1),
        }
    }

    /// Every node reachable from `outputs`, flagged by index.
    pub fn reachable(&self, outputs: &[Expr]) -> Vec<bool> {
        self.reached(outputs).0
    }

    /// Every node reachable from `outputs`, flagged by index, and the same nodes in id order (children
    /// before parents): what a walk over them costs is what it reaches, not the size of the graph (a
    /// frame's Jacobian of a 24-joint chain reaches a few thousand of its 700k nodes).
    pub fn reached(&self, outputs: &[Expr]) -> (Vec<bool>, Vec<Expr>) {
        let mut seen = vec![false; self.nodes.len()];
        let mut order = Vec::new();
        let mut stack: Vec<Expr> = outputs.to_vec();
        while let Some(e) = stack.pop() {
            if std::mem::replace(&mut seen[e.index()], true) {
                continue;
            }
            order.push(e);
            stack.extend(self.children(e));
        }
        order.sort_unstable();
        (seen, order)
    }

    /// A program that evaluates `outputs` for given variable values.
    pub fn tape(&self, outputs: &[Expr]) -> Tape {
        let (_, order) = self.reached(outputs);
        let mut slot = HashMap::with_capacity(order.len());
        for (k, &e) in order.iter().enumerate() {
            slot.insert(e, k);
        }
        let ops = order
            .iter()
            .map(|&e| match self.node(e) {
                Node::Const(c) => Op::Const(c.get()),
                Node::Var(v) => Op::Var(v.0 as usize),
                Node::Sum {
                    constant, terms, ..
                } => Op::Sum(
                    constant.get(),
                    terms.iter().map(|&(k, t)| (k.get(), slot[&t])).collect(),
                ),
                Node::Mul(a, b) => Op::Mul(slot[a], slot[b]),
                Node::Sin(a) => Op::Sin(slot[a]),
                Node::Cos(a) => Op::Cos(slot[a]),
                Node::Recip(a) => Op::Recip(slot[a]),
            })
            .collect();
        Tape {
            ops,
            outputs: outputs.iter().map(|e| slot[e]).collect(),
        }
    }

    /// Arithmetic operations needed to evaluate `outputs` once, each shared node counted once.
    pub fn op_count(&self, outputs: &[Expr]) -> OpCount {
        let (_, reached) = self.reached(outputs);
        let mut count = OpCount::default();
        for e in reached {
            match self.node(e) {
                Node::Const(_) | Node::Var(_) => {}
                Node::Sum {
                    constant, terms, ..
                } => {
                    let n = terms.len() + usize::from(constant.get() != 0.0);
                    count.adds += n.saturating_sub(1);
                    count.muls += terms.iter().filter(|(k, _)| k.get().abs() != 1.0).count();
                }
                Node::Mul(..) => count.muls += 1,
                Node::Sin(_) | Node::Cos(_) => count.trig += 1,
                Node::Recip(_) => count.divs += 1,
            }
        }
        count
    }
}

/// Operation counts of an evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub adds: usize,
    /// Multiplications.
    pub muls: usize,
    /// Sines and cosines (a `sin_cos` pair counts 2).
    pub trig: usize,
    /// Divisions.
    pub divs: usize,
}

#[derive(Clone, Debug)]
enum Op {
    Const(f64),
    Var(usize),
    Sum(f64, Vec<(f64, usize)>),
    Mul(usize, usize),
    Sin(usize),
    Cos(usize),
    Recip(usize),
}

/// A compiled evaluation of some outputs of a graph.
#[derive(Clone, Debug)]
pub struct Tape {
    ops: Vec<Op>,
    outputs: Vec<usize>,
}

impl Tape {
    /// Values of the outputs; `vars[v]` is the value of variable `v`.
    pub fn eval(&self, vars: &[f64]) -> Vec<f64> {
        let mut val = vec![0.0; self.ops.len()];
        for (k, op) in self.ops.iter().enumerate() {
            val[k] = match op {
                Op::Const(c) => *c,
                Op::Var(v) => vars[*v],
                Op::Sum(c, terms) => terms.iter().fold(*c, |acc, &(k, t)| acc + k * val[t]),
                Op::Mul(a, b) => val[*a] * val[*b],
                Op::Sin(a) => val[*a].sin(),
                Op::Cos(a) => val[*a].cos(),
                Op::Recip(a) => 1.0 / val[*a],
            };
        }
        self.outputs.iter().map(|&o| val[o]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_cancel_and_fold() {
        let mut g = Graph::new();
        let (_, x) = g.var("x");
        let c = g.cos(x);
        let one = g.one();
        let one_minus_c = g.sub(one, c);
        let back = g.add(c, one_minus_c);
        assert_eq!(g.as_const(back), Some(1.0));
        let z = g.sub(x, x);
        assert!(g.is_zero(z));
        let two_x = g.add(x, x);
        let three_x = g.scale(1.5, two_x);
        let again = g.scale(3.0, x);
        assert_eq!(three_x, again, "like terms merge into one node");
    }

    #[test]
    fn structural_sharing() {
        let mut g = Graph::new();
        let (_, x) = g.var("x");
        let (_, y) = g.var("y");
        let a = g.mul(x, y);
        let b = g.mul(y, x);
        assert_eq!(a, b);
        let s1 = g.sin(x);
        let s2 = g.sin(x);
        assert_eq!(s1, s2);
        let n = g.len();
        let _ = g.mul(x, y);
        assert_eq!(g.len(), n);
    }

    /// The index finds a sum by its content however it was built, tells a sealed sum from the unsealed one
    /// of the same terms, and chains nodes whose hashes collide.
    #[test]
    fn sums_are_found_by_content() {
        let mut g = Graph::new();
        let (_, x) = g.var("x");
        let (_, y) = g.var("y");
        let (_, z) = g.var("z");
        let xy = g.add(x, y);
        let xyz = g.add(xy, z);
        let yz = g.add(y, z);
        assert_eq!(g.add(x, yz), xyz, "the same sum, built in another order");
        let sealed = g.seal(xyz);
        assert_ne!(sealed, xyz);
        assert_eq!(g.lookup(g.node(sealed)), Some(sealed));
        assert_eq!(g.lookup(g.node(xyz)), Some(xyz));
        let n = g.len();
        assert_eq!(g.seal(xyz), sealed, "sealing again finds the sealed sum");
        assert_eq!(g.len(), n);
        // Every node under one hash: each is still found, and new ones are still told apart.
        let mut colliding = g.clone();
        let all: Vec<u32> = (0..colliding.len() as u32).collect();
        colliding.index = Index::default();
        for &e in &all {
            colliding.index.insert(0, Expr(e));
        }
        for &e in &all {
            let node = colliding.node(Expr(e)).clone();
            assert_eq!(
                colliding.index.find(&colliding.nodes, 0, |m| *m == node),
                Some(Expr(e))
            );
        }
    }

    /// A sum of many terms, and a derivative of one, add the sum's node and not one per partial sum; the
    /// partial sums' cancellations (cos² x + sin² x = 1) are still found.
    #[test]
    fn sums_built_term_by_term_are_one_node() {
        let mut g = Graph::new();
        let vars: Vec<Expr> = (0..6).map(|k| g.var(format!("x{k}")).1).collect();
        let products: Vec<Expr> = vars.windows(2).map(|w| g.mul(w[0], w[1])).collect();
        let n = g.len();
        let s = g.sum(products.iter().copied());
        assert_eq!(g.len(), n + 1);
        assert_eq!(g.children(s).len(), products.len());
        let (x0, y0) = (vars[0], vars[1]);
        let (s0, c0) = (g.sin(x0), g.cos(x0));
        let (ss, cc) = (g.mul(s0, s0), g.mul(c0, c0));
        let one = g.sum([y0, ss, cc]);
        let unit = g.constant(1.0);
        let expect = g.add(y0, unit);
        assert_eq!(one, expect, "sin² + cos² = 1 across the terms");
    }

    #[test]
    fn reached_lists_what_reachable_flags_children_first() {
        let mut g = Graph::new();
        let (_, x) = g.var("x");
        let (_, y) = g.var("y");
        let s = g.sin(x);
        let p = g.mul(s, y);
        let unused = g.cos(y);
        let e = g.add(p, x);
        let (flags, order) = g.reached(&[e]);
        assert_eq!(order, vec![x, y, s, p, e]);
        assert!(order.iter().all(|o| flags[o.index()]));
        assert_eq!(flags.iter().filter(|&&f| f).count(), order.len());
        assert!(!flags[unused.index()]);
    }

    #[test]
    fn products_pull_out_scalars() {
        let mut g = Graph::new();
        let (_, x) = g.var("x");
        let (_, y) = g.var("y");
        let a = g.scale(2.0, x);
        let b = g.scale(-3.0, y);
        let p = g.mul(a, b);
        let xy = g.mul(x, y);
        let expect = g.scale(-6.0, xy);
        assert_eq!(p, expect);
        let zero = g.zero();
        let zx = g.mul(zero, x);
        assert!(g.is_zero(zx));
    }

    #[test]
    fn derivatives_are_exact() {
        let mut g = Graph::new();
        let (vx, x) = g.var("x");
        let (vy, y) = g.var("y");
        // f = x² sin(x) y + 3 cos(x)
        let xx = g.mul(x, x);
        let s = g.sin(x);
        let xxs = g.mul(xx, s);
        let t = g.mul(xxs, y);
        let c = g.cos(x);
        let f = g.add_scaled(t, 3.0, c);
        let dfx = g.diff(f, vx);
        let dfy = g.diff(f, vy);
        let tape = g.tape(&[f, dfx, dfy]);
        let (x0, y0) = (0.7_f64, -1.3_f64);
        let out = tape.eval(&[x0, y0]);
        let expect_dx = (2.0 * x0 * x0.sin() + x0 * x0 * x0.cos()) * y0 - 3.0 * x0.sin();
        let expect_dy = x0 * x0 * x0.sin();
        assert!((out[0] - (x0 * x0 * x0.sin() * y0 + 3.0 * x0.cos())).abs() < 1e-15);
        assert!((out[1] - expect_dx).abs() < 1e-14);
        assert!((out[2] - expect_dy).abs() < 1e-15);
    }

    #[test]
    fn substitution_folds_constants() {
        let mut g = Graph::new();
        let (vx, x) = g.var("x");
        let (vp, p) = g.var("p");
        let px = g.mul(p, x);
        let e = g.add(px, p);
        let mut memo = HashMap::new();
        let two = g.constant(2.0);
        let s = g.substitute(e, &HashMap::from([(vp, two)]), &mut memo);
        let expect = {
            let two_x = g.scale(2.0, x);
            let two = g.constant(2.0);
            g.add(two_x, two)
        };
        assert_eq!(s, expect);
        let mut memo = HashMap::new();
        let zero = g.zero();
        let z = g.substitute(e, &HashMap::from([(vp, zero)]), &mut memo);
        assert!(g.is_zero(z));
        let _ = vx;
    }

    #[test]
    fn sealed_sums_are_one_term() {
        let mut g = Graph::new();
        let (vx, x) = g.var("x");
        let (_, y) = g.var("y");
        let (_, z) = g.var("z");
        let xy = g.add(x, y);
        let sealed = g.seal(xy);
        assert_ne!(sealed, xy);
        assert_eq!(g.seal(sealed), sealed, "sealing is idempotent");
        assert_eq!(g.seal(x), x, "a single term is not a sum");
        // Added to z, the sealed sum is one term: one addition, not two.
        let flat = g.add(xy, z);
        let kept = g.add(sealed, z);
        assert_eq!(g.op_count(&[flat]).adds, 2);
        assert_eq!(g.op_count(&[kept]).adds, 2, "its own addition plus one");
        let twice = g.add(kept, z);
        let flat_twice = g.add(flat, z);
        assert_eq!(g.children(twice).len(), 2);
        assert_eq!(g.children(flat_twice).len(), 3);
        // No cancellation across the seal, but the value is the same.
        let back = g.sub(sealed, xy);
        assert!(!g.is_zero(back));
        let tape = g.tape(&[back, kept, flat]);
        let out = tape.eval(&[0.3, -1.1, 2.5]);
        assert_eq!(out[0], 0.0);
        assert_eq!(out[1], out[2]);
        // Derivatives and substitutions of a sealed sum are sealed.
        let sq = g.mul(x, x);
        let s2 = g.add(sq, y);
        let s2 = g.seal(s2);
        let d = g.diff(s2, vx);
        assert_eq!(g.tape(&[d]).eval(&[0.3, 0.0, 0.0]), vec![0.6]);
        let (_, w) = g.var("w");
        let xw = g.mul(x, w);
        let s3 = g.add(xw, y);
        let s3 = g.seal(s3);
        let d3 = g.diff(s3, vx);
        assert_eq!(d3, w, "a single surviving term needs no seal");
        let two = g.constant(2.0);
        let mut memo = HashMap::new();
        let sub = g.substitute(s2, &HashMap::from([(vx, two)]), &mut memo);
        assert!(matches!(g.node(sub), Node::Sum { sealed: true, .. }));
    }
}
