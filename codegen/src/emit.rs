//! The emitter: the symbolic model as straight-line Rust implementing `tvdyn::Model`.
//!
//! Each method binds the inputs it uses to named locals (`q_elbow`, `m_vessel`), computes sin/cos of each
//! joint angle once (`let (s_elbow, c_elbow) = q_elbow.sin_cos();`), binds every subexpression used more
//! than once to a `let`, and inlines the rest. Operations are printed in exactly the order and grouping in
//! which [`crate::sym::Tape`] evaluates them, so the compiled code and the library's own evaluation agree
//! to the bit. Nodes are visited in id order: the output is deterministic.

use std::collections::HashMap;
use std::fmt::Write as _;

use crate::dynamics::{Parameter, SymbolicModel};
use crate::sym::{Expr, Graph, Node, Var};

/// Rust code of `impl tvdyn::Model for <type_name>`, unformatted (see [`crate::format`]).
pub fn emit_impl(model: &SymbolicModel, type_name: &str) -> String {
    let names = Names::new(model);
    let n = model.dof();
    let (p0, p1) = (model.phi0.len(), model.phi1.len());
    let mut out = String::new();
    let strs = |xs: Vec<&str>| {
        xs.iter()
            .map(|s| format!("{s:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let nums = |xs: Vec<f64>| {
        xs.iter()
            .map(|x| literal(*x))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let _ = write!(
        out,
        "{LINT_ALLOWS}impl ::tvdyn::Model<{n}, {p0}, {p1}> for {type_name} {{\n\
         const ROBOT: &'static str = {robot:?};\n\
         const JOINT_NAMES: [&'static str; {n}] = [{joints}];\n\
         const PHI0_NAMES: [&'static str; {p0}] = [{phi0_names}];\n\
         const PHI1_NAMES: [&'static str; {p1}] = [{phi1_names}];\n\
         const PHI2_NAMES: [&'static str; {p1}] = [{phi2_names}];\n\
         const PHI0: [f64; {p0}] = [{phi0}];\n\
         const PHI1_NOMINAL: [f64; {p1}] = [{phi1}];\n\
         const GRAVITY: [f64; 3] = [{gravity}];\n",
        robot = model.robot,
        joints = strs(model.joints.iter().map(String::as_str).collect()),
        phi0_names = strs(model.phi0.iter().map(|p| p.name.as_str()).collect()),
        phi1_names = strs(model.phi1.iter().map(|p| p.name.as_str()).collect()),
        phi2_names = strs(model.phi2.iter().map(|p| p.name.as_str()).collect()),
        phi0 = nums(model.phi0.iter().map(|p| p.value).collect()),
        phi1 = nums(model.phi1.iter().map(|p| p.value).collect()),
        gravity = nums(model.gravity.to_vec()),
    );
    let vec_ty = |k: usize| format!("&::tvdyn::Vector<{k}>");
    let inputs_q = ("q", vec_ty(n), &model.q[..]);
    let inputs_qd = ("qd", vec_ty(n), &model.qd[..]);
    let inputs_v = ("v", vec_ty(n), &model.v[..]);
    let inputs_a = ("a", vec_ty(n), &model.a[..]);
    let phi1_vars: Vec<Var> = model.phi1.iter().map(|p| p.var).collect();
    let phi2_vars: Vec<Var> = model.phi2.iter().map(|p| p.var).collect();
    let inputs_phi1 = ("phi1", vec_ty(p1), &phi1_vars[..]);
    let inputs_phi2 = ("phi2", vec_ty(p1), &phi2_vars[..]);
    let mat = |r: usize, c: usize| format!("::tvdyn::Matrix::<{r}, {c}>");

    let g = &model.graph;
    out += "/// M(q, φ1) (2.22).\n";
    out += &function(
        g,
        &names,
        "mass_matrix",
        &[inputs_q.clone(), inputs_phi1.clone()],
        &format!("::tvdyn::Matrix<{n}, {n}>"),
        &[Output::Matrix(mat(n, n), n, &model.mass_matrix)],
        |parts| parts[0].clone(),
    );
    out += "/// C(q, q̇, φ1) from Christoffel symbols of the first kind (2.35).\n";
    out += &function(
        g,
        &names,
        "coriolis",
        &[inputs_q.clone(), inputs_qd.clone(), inputs_phi1.clone()],
        &format!("::tvdyn::Matrix<{n}, {n}>"),
        &[Output::Matrix(mat(n, n), n, &model.coriolis)],
        |parts| parts[0].clone(),
    );
    out += "/// F(q, φ2) = Σ ∂M/∂φ1ᵢ φ2ᵢ (2.43).\n";
    out += &function(
        g,
        &names,
        "mass_rate_term",
        &[inputs_q.clone(), inputs_phi2.clone()],
        &format!("::tvdyn::Matrix<{n}, {n}>"),
        &[Output::Matrix(mat(n, n), n, &model.mass_rate_term)],
        |parts| parts[0].clone(),
    );
    out += "/// g(q, φ1) = ∂V/∂q.\n";
    out += &function(
        g,
        &names,
        "gravity",
        &[inputs_q.clone(), inputs_phi1.clone()],
        &format!("::tvdyn::Vector<{n}>"),
        &[Output::Matrix(
            format!("::tvdyn::Vector::<{n}>"),
            n,
            &model.gravity_term,
        )],
        |parts| parts[0].clone(),
    );
    out += "/// Y0, Y1, Y2 of M a + C v + F v + g = Y0 φ0 + Y1 φ1 + Y2 φ2 (3.7).\n";
    out += &function(
        g,
        &names,
        "regressor",
        &[
            inputs_q.clone(),
            inputs_qd.clone(),
            inputs_v.clone(),
            inputs_a.clone(),
        ],
        &format!("::tvdyn::Regressor<{n}, {p0}, {p1}>"),
        &[
            Output::Matrix(mat(n, p0), n, &model.y0),
            Output::Matrix(mat(n, p1), n, &model.y1),
            Output::Matrix(mat(n, p1), n, &model.y2),
        ],
        |parts| {
            format!(
                "::tvdyn::Regressor {{ y0: {}, y1: {}, y2: {} }}",
                parts[0], parts[1], parts[2]
            )
        },
    );
    // `terms` shares the kinematics of M, C, F and g. For large arms it would repeat the bulk of the code
    // for little gain, so they keep the trait's default (the four calls).
    let together: Vec<Expr> = [
        &model.mass_matrix,
        &model.coriolis,
        &model.mass_rate_term,
        &model.gravity_term,
    ]
    .iter()
    .flat_map(|v| v.iter().copied())
    .collect();
    let ops = g.op_count(&together);
    if ops.adds + ops.muls <= MAX_SHARED_TERMS_OPS {
        out += "/// M, C, F and g together, sharing their common subexpressions.\n";
        out += &function(
            g,
            &names,
            "terms",
            &[inputs_q, inputs_qd, inputs_phi1, inputs_phi2],
            &format!("::tvdyn::Terms<{n}>"),
            &[
                Output::Matrix(mat(n, n), n, &model.mass_matrix),
                Output::Matrix(mat(n, n), n, &model.coriolis),
                Output::Matrix(mat(n, n), n, &model.mass_rate_term),
                Output::Matrix(format!("::tvdyn::Vector::<{n}>"), n, &model.gravity_term),
            ],
            |parts| {
                format!(
                    "::tvdyn::Terms {{ mass_matrix: {}, coriolis: {}, mass_rate_term: {}, gravity: {} }}",
                    parts[0], parts[1], parts[2], parts[3]
                )
            },
        );
    }
    out += "}\n";
    out += &emit_base(model, type_name);
    out
}

/// `impl tvdyn::BaseParameters` (see [`crate::base`]).
fn emit_base(model: &SymbolicModel, type_name: &str) -> String {
    let base = crate::base::base_parameters(model);
    let (n, p0, p1, pb) = (
        model.dof(),
        model.phi0.len(),
        model.phi1.len(),
        base.columns.len(),
    );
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
        .map(|row| {
            format!(
                "[{}]",
                row.iter()
                    .map(|x| literal(*x))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })
        .collect::<Vec<_>>()
        .join(", ");
    let values = base
        .values
        .iter()
        .map(|x| literal(*x))
        .collect::<Vec<_>>()
        .join(", ");
    format!(
        "{LINT_ALLOWS}impl ::tvdyn::BaseParameters<{n}, {p0}, {pb}> for {type_name} {{\n\
         const BASE_NAMES: [&'static str; {pb}] = [{names}];\n\
         const BASE_COLUMNS: [usize; {pb}] = [{columns}];\n\
         const BASE_MAP: [[f64; {p0}]; {pb}] = [{rows}];\n\
         const PHI0_BASE: [f64; {pb}] = [{values}];\n\
         /// The independent columns of Y0.\n\
         fn base_regressor(&self, q: &::tvdyn::Vector<{n}>, qd: &::tvdyn::Vector<{n}>, v: &::tvdyn::Vector<{n}>, a: &::tvdyn::Vector<{n}>) -> ::tvdyn::Matrix<{n}, {pb}> {{\n\
         let y0 = <Self as ::tvdyn::Model<{n}, {p0}, {p1}>>::regressor(self, q, qd, v, a).y0;\n\
         ::tvdyn::Matrix::<{n}, {pb}>::from_fn(|i, k| y0[(i, <Self as ::tvdyn::BaseParameters<{n}, {p0}, {pb}>>::BASE_COLUMNS[k])])\n\
         }}\n\
         }}\n"
    )
}

/// Identifiers for variables.
struct Names {
    by_var: HashMap<Var, String>,
    /// For a joint coordinate variable: the joint's identifier stem, for naming its sin and cos.
    stem: HashMap<Var, String>,
}

impl Names {
    fn new(model: &SymbolicModel) -> Self {
        let mut used = std::collections::HashSet::new();
        let mut unique = |base: String| -> String {
            let mut name = base.clone();
            let mut k = 2;
            while !used.insert(name.clone()) {
                name = format!("{base}_{k}");
                k += 1;
            }
            name
        };
        let mut by_var = HashMap::new();
        let mut stem = HashMap::new();
        for (j, joint) in model.joints.iter().enumerate() {
            let s = unique(ident(joint));
            by_var.insert(model.q[j], format!("q_{s}"));
            by_var.insert(model.qd[j], format!("qd_{s}"));
            by_var.insert(model.v[j], format!("v_{s}"));
            by_var.insert(model.a[j], format!("a_{s}"));
            stem.insert(model.q[j], s);
        }
        let param = |p: &Parameter| {
            // "vessel.m" → "m_vessel", "vessel.izz_dot" → "izz_dot_vessel".
            match p.name.rsplit_once('.') {
                Some((link, field)) => format!("{field}_{}", ident(link)),
                None => ident(&p.name),
            }
        };
        for p in model.phi1.iter().chain(&model.phi2) {
            by_var.insert(p.var, unique(format!("p_{}", param(p))));
        }
        Names { by_var, stem }
    }
}

/// A snake-case identifier from a URDF name.
fn ident(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'j');
    }
    s
}

/// A Rust f64 literal that round-trips.
pub fn literal(x: f64) -> String {
    // The checks keep non-finite numbers out of the model; should one get through, it still compiles.
    if x.is_nan() {
        return "f64::NAN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 {
            "f64::INFINITY".into()
        } else {
            "f64::NEG_INFINITY".into()
        };
    }
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'E']) {
        s
    } else {
        format!("{s}.0")
    }
}

/// Largest M + C + F + g (additions and multiplications) for which `terms` is emitted as one function.
pub const MAX_SHARED_TERMS_OPS: usize = 30_000;

/// Most `let`-bound temporaries in one function before they go into an array (see [`function`]).
const MAX_LETS: usize = 400;

enum Output<'a> {
    /// A matrix (or vector) constructor, its number of rows and its entries, row-major.
    Matrix(String, usize, &'a [Expr]),
}

/// Attributes of every generated impl. The code is machine-written straight-line arithmetic: clippy's style
/// lints have nothing to say to its reader, and its deny-by-default `approx_constant` would reject a URDF
/// whose numbers happen to be close to π/4 or 1/√2 (the UR5's payload flange), failing `cargo clippy` in the
/// user's crate on code they did not write.
const LINT_ALLOWS: &str =
    "#[automatically_derived]\n#[allow(clippy::all, clippy::pedantic, clippy::nursery)]\n";

/// How tightly an expression binds, for parenthesising.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Mul,
    Atom,
}

fn function(
    g: &Graph,
    names: &Names,
    name: &str,
    inputs: &[(&str, String, &[Var])],
    ret: &str,
    outputs: &[Output<'_>],
    assemble: impl Fn(&[String]) -> String,
) -> String {
    let roots: Vec<Expr> = outputs
        .iter()
        .flat_map(|Output::Matrix(_, _, es)| es.iter().copied())
        .collect();
    let reach = g.reachable(&roots);
    // Uses of each node by other reachable nodes and by the outputs.
    let mut uses = vec![0u32; g.len()];
    for (i, &r) in reach.iter().enumerate() {
        if r {
            for c in g.children(Expr::from_index(i)) {
                uses[c.index()] += 1;
            }
        }
    }
    for &e in &roots {
        uses[e.index()] += 2; // an output is always bound once
    }
    let mut body = String::new();
    // Inputs that are used.
    let mut used_vars = std::collections::HashSet::new();
    for (i, &r) in reach.iter().enumerate() {
        if let (true, Node::Var(v)) = (r, g.node(Expr::from_index(i))) {
            used_vars.insert(*v);
        }
    }
    let mut params = vec!["&self".to_string()];
    for (arg, ty, vars) in inputs {
        let any = vars.iter().any(|v| used_vars.contains(v));
        params.push(format!("{}{arg}: {ty}", if any { "" } else { "_" }));
        for (k, v) in vars.iter().enumerate() {
            if used_vars.contains(v) {
                let _ = writeln!(body, "let {} = {arg}[{k}];", names.by_var[v]);
            }
        }
    }
    // Sin and cos of joint angles, as pairs.
    let mut bound: HashMap<Expr, String> = HashMap::new();
    for (i, &r) in reach.iter().enumerate() {
        let e = Expr::from_index(i);
        if !r {
            continue;
        }
        if let Node::Sin(arg) | Node::Cos(arg) = g.node(e) {
            if let Node::Var(v) = g.node(*arg) {
                if let Some(stem) = names.stem.get(v) {
                    if bound.contains_key(&e) {
                        continue;
                    }
                    let sin = find(g, Node::Sin(*arg));
                    let cos = find(g, Node::Cos(*arg));
                    let q = &names.by_var[v];
                    let (s_name, c_name) = (format!("s_{stem}"), format!("c_{stem}"));
                    match (
                        sin.filter(|s| reach[s.index()]),
                        cos.filter(|c| reach[c.index()]),
                    ) {
                        (Some(s), Some(c)) => {
                            let _ = writeln!(body, "let ({s_name}, {c_name}) = {q}.sin_cos();");
                            bound.insert(s, s_name);
                            bound.insert(c, c_name);
                        }
                        (Some(s), None) => {
                            let _ = writeln!(body, "let {s_name} = {q}.sin();");
                            bound.insert(s, s_name);
                        }
                        (None, Some(c)) => {
                            let _ = writeln!(body, "let {c_name} = {q}.cos();");
                            bound.insert(c, c_name);
                        }
                        (None, None) => {}
                    }
                }
            }
        }
    }
    // Shared subexpressions, in id order. Each `let` opens a lexical scope, and rustc's debug-info
    // emission recurses once per nested scope: past a few thousand lets it overflows its stack. Large
    // functions therefore keep their temporaries in one array, `t[k]`, instead.
    let mut depth = vec![0u32; g.len()];
    let shared = reach
        .iter()
        .enumerate()
        .filter(|&(i, &r)| {
            r && uses[i] >= 2
                && !matches!(g.node(Expr::from_index(i)), Node::Const(_) | Node::Var(_))
        })
        .count();
    let array = shared > MAX_LETS;
    let mut temporaries = String::new();
    let mut next = 0;
    for (i, &r) in reach.iter().enumerate() {
        let e = Expr::from_index(i);
        if !r || bound.contains_key(&e) {
            continue;
        }
        match g.node(e) {
            Node::Const(_) | Node::Var(_) => continue,
            _ => {}
        }
        // Inline depth of this node if it were not bound.
        let d = 1 + g
            .children(e)
            .iter()
            .filter(|c| !bound.contains_key(c))
            .map(|c| depth[c.index()])
            .max()
            .unwrap_or(0);
        depth[i] = d;
        if uses[i] >= 2 || d > 6 {
            let (text, _) = render(g, names, &bound, e, true);
            let name = if array {
                let _ = writeln!(temporaries, "t[{next}] = {text};");
                format!("t[{next}]")
            } else {
                let _ = writeln!(temporaries, "let t{next} = {text};");
                format!("t{next}")
            };
            next += 1;
            bound.insert(e, name);
            depth[i] = 0;
        }
    }
    if array {
        let _ = writeln!(body, "let mut t = [0.0f64; {next}];");
    }
    body += &temporaries;
    let parts: Vec<String> = outputs
        .iter()
        .map(|&Output::Matrix(ref ctor, rows, es)| {
            // In nalgebra's storage order, column-major, so that the entries are moved, not transposed.
            let cols = es.len().checked_div(rows).unwrap_or(0);
            let entries: Vec<String> = (0..cols)
                .flat_map(|j| (0..rows).map(move |i| es[i * cols + j]))
                .map(|e| render(g, names, &bound, e, false).0)
                .collect();
            format!("{ctor}::from_column_slice(&[{}])", entries.join(", "))
        })
        .collect();
    let _ = writeln!(body, "{}", assemble(&parts));
    format!(
        "{}fn {name}({}) -> {ret} {{\n{body}}}\n",
        // Small terms inline into their callers; large ones would only multiply code and compile time.
        if next < 64 { "#[inline]\n" } else { "" },
        params.join(", ")
    )
}

fn find(g: &Graph, node: Node) -> Option<Expr> {
    g.lookup(&node)
}

/// Renders `e`; `top` is true when `e` itself is being bound (so it is not replaced by its own name).
fn render(
    g: &Graph,
    names: &Names,
    bound: &HashMap<Expr, String>,
    e: Expr,
    top: bool,
) -> (String, Prec) {
    if !top {
        if let Some(name) = bound.get(&e) {
            return (name.clone(), Prec::Atom);
        }
    }
    match g.node(e) {
        Node::Const(c) => {
            let x = c.get();
            if x < 0.0 {
                (literal(x), Prec::Sum)
            } else {
                (literal(x), Prec::Atom)
            }
        }
        Node::Var(v) => (
            names
                .by_var
                .get(v)
                .cloned()
                .unwrap_or_else(|| format!("/*{}*/0.0", g.var_name(*v))),
            Prec::Atom,
        ),
        Node::Sum(c, terms, _) => {
            let mut s = String::new();
            let c = c.get();
            if c != 0.0 {
                s += &literal(c);
            }
            for (k, &(coef, t)) in terms.iter().enumerate() {
                let coef = coef.get();
                let (ts, tp) = render(g, names, bound, t, false);
                let mag = coef.abs();
                // `k * (a * b)`: the product is formed first, as the tape does.
                let term = match (mag == 1.0, tp) {
                    (true, Prec::Sum) => format!("({ts})"),
                    (true, _) => ts,
                    (false, Prec::Atom) => format!("{} * {ts}", literal(mag)),
                    (false, _) => format!("{} * ({ts})", literal(mag)),
                };
                if s.is_empty() && k == 0 {
                    if coef < 0.0 {
                        s = format!("-{term}");
                    } else {
                        s = term;
                    }
                } else if coef < 0.0 {
                    s = format!("{s} - {term}");
                } else {
                    s = format!("{s} + {term}");
                }
            }
            (s, Prec::Sum)
        }
        Node::Mul(a, b) => {
            let (x, xp) = render(g, names, bound, *a, false);
            let (y, yp) = render(g, names, bound, *b, false);
            let x = if xp == Prec::Sum { format!("({x})") } else { x };
            let y = if yp == Prec::Atom {
                y
            } else {
                format!("({y})")
            };
            (format!("{x} * {y}"), Prec::Mul)
        }
        Node::Sin(a) => {
            let (x, xp) = render(g, names, bound, *a, false);
            let x = if xp == Prec::Atom {
                x
            } else {
                format!("({x})")
            };
            (format!("{x}.sin()"), Prec::Atom)
        }
        Node::Cos(a) => {
            let (x, xp) = render(g, names, bound, *a, false);
            let x = if xp == Prec::Atom {
                x
            } else {
                format!("({x})")
            };
            (format!("{x}.cos()"), Prec::Atom)
        }
    }
}
