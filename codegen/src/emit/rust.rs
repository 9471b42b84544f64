//! The Rust printer of a [`Plan`]: identifiers for the inputs and temporaries, literals that round-trip, and
//! expressions printed in exactly the order and grouping in which [`crate::sym::Tape`] evaluates them, so
//! that the compiled code and the library's own evaluation agree to rounding, not to the bit: the compiled
//! sines and cosines of a chain of three or more joints are `tvdyn::trig`'s (within an ulp of libm's, which
//! the tape calls), a dispatched copy fuses its multiply-adds on a CPU with FMA (`tvdyn::dispatch`), and a
//! sum whose constant is 0 starts from its first term where the tape adds it to +0, so that an entry may
//! be −0.0 compiled and +0.0 evaluated. The tests compare the two within 1e-12 of each block's largest.

use std::collections::{HashMap, HashSet};
use std::fmt::{self, Write as _};
use std::ops::Range;

use super::plan::{Bindings, Fusion, Plan, Storage, Trig};
use super::segments;
use crate::dynamics::{Parameter, SymbolicModel};
use crate::format::{BEGIN, END};
use crate::sym::{Expr, Graph, Node, Var};

/// An inconsistency between a plan and the model it was made from: a bug of the generator, reported as an
/// internal error rather than printed as code that computes something else.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EmitError {
    /// The function being printed.
    pub function: String,
    /// The variable without a binding.
    pub var: String,
}

impl fmt::Display for EmitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "variable `{}` has no binding in the generated `{}`",
            self.var, self.function
        )
    }
}

/// Identifiers for the variables of a model.
#[derive(Debug)]
pub struct Names {
    by_var: HashMap<Var, String>,
    /// For a joint coordinate: the joint's identifier stem, for naming its sine and cosine.
    stem: HashMap<Var, String>,
}

impl Names {
    /// `q_elbow`, `qd_elbow`, `v_elbow`, `a_elbow` for a joint, `p_m_vessel`, `p_izz_dot_vessel` for a
    /// time-varying parameter and its rate; made unique in that order.
    pub fn new(model: &SymbolicModel) -> Self {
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
            by_var.insert(model.tau[j], format!("tau_{s}"));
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

/// A snake-case identifier from a URDF name: ASCII letters lowercased, digits kept, every run of anything
/// else one `_` between words (never leading, trailing or doubled, which rustc's `non_snake_case` lint
/// would flag in the user's crate), and a letter in front of a leading digit.
pub fn ident(name: &str) -> String {
    let mut s = String::with_capacity(name.len());
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            s.push(c.to_ascii_lowercase());
        } else if !s.is_empty() && !s.ends_with('_') {
            s.push('_');
        }
    }
    if s.ends_with('_') {
        s.pop();
    }
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'j');
    }
    s
}

/// The scalar a generated function computes in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scalar {
    /// Generic over `T: tvdyn::Real` (the methods of `tvdyn::Model`): literals are `T::from_f64(x)`, the
    /// trigonometry `Real`'s methods, so that one body serves f64, f32 and dual numbers.
    Generic,
    /// `f64` (the kinematics): the trigonometry through `tvdyn::Real` all the same, so that the code also
    /// compiles in a `#![no_std]` crate, where `f64` has no `sin_cos` of its own.
    F64,
}

impl Scalar {
    /// `<T: ::tvdyn::Real>` after a generic function's name.
    pub fn generics(self) -> &'static str {
        match self {
            Scalar::Generic => "<T: ::tvdyn::Real>",
            Scalar::F64 => "",
        }
    }

    /// The type of a scalar value.
    pub fn ty(self) -> &'static str {
        match self {
            Scalar::Generic => "T",
            Scalar::F64 => "f64",
        }
    }

    /// `, T` to close the type arguments of a `Vector`, `Matrix` or result struct.
    pub fn arg(self) -> &'static str {
        match self {
            Scalar::Generic => ", T",
            Scalar::F64 => "",
        }
    }

    /// The literal `x` in this scalar.
    pub fn literal(self, x: f64) -> String {
        match self {
            Scalar::Generic => format!("T::from_f64({})", literal(x)),
            Scalar::F64 => literal(x),
        }
    }

    /// `x.{f}()` for a trigonometric `f` of `Real`.
    fn call(self, f: &str, x: &str) -> String {
        match self {
            Scalar::Generic => format!("{x}.{f}()"),
            Scalar::F64 => format!("::tvdyn::Real::{f}({x})"),
        }
    }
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

/// A function's argument: its name, its Rust type and the variables it holds.
#[derive(Debug)]
pub struct Arg<'a> {
    /// Name.
    pub name: &'static str,
    /// Type.
    pub ty: String,
    /// The variable of each entry.
    pub vars: &'a [Var],
}

/// Where a function writes its output blocks as it computes them, rather than building its result from
/// them at the end: the result starts as `init` (every entry zero) and entry k of block b, in storage order,
/// is `{place}.data.0[k / rows][k % rows]` for that block's `(place, rows)`. Built at the end, every entry
/// is live from the statement that computes it to the last, and a function of hundreds of entries (the
/// regressor) spills and reloads each; written at once, rustc places the result in the caller's memory
/// (the return slot) and the entry is stored once (BENCHMARKS.md §1). Only a body printed whole writes in
/// place; a segmented one (`super::segments`) hands its values on and builds its result at the end.
/// The result's last statement is then `assemble`'s, which returns it (`__out`), filling in first what is
/// known only at the end (an `Option` of forward dynamics).
#[derive(Clone, Debug)]
pub struct Places {
    /// The result with every entry zero.
    pub init: String,
    /// Each block's place in it and its number of rows; `None` for a block `assemble` takes at the end.
    pub blocks: Vec<Option<(String, usize)>>,
}

/// The name of the result written in place (see [`Places`]).
pub const OUT: &str = "__out";

/// `let` bindings of the sines and cosines `plan` needs: by one `Real::sin_cos_all` of all its angles,
/// which `f64` evaluates together, vectorised (`tvdyn::trig`), on a chain of three or more joints (an
/// output the function does not read bound to `_`), or `sin_cos_all_packed`, the same values, where the
/// plan says so (`Plan::packed_trig`); else by `sin_cos`, `sin` or `cos` of each angle.
pub(super) fn trigonometry(
    body: &mut String,
    bound: &mut Bindings,
    names: &Names,
    printer: &Printer<'_>,
    plan: &Plan,
    scalar: Scalar,
) -> Result<(), EmitError> {
    let names_of = |t: &Trig| {
        let stem = &names.stem[&t.var];
        (format!("s_{stem}"), format!("c_{stem}"))
    };
    if plan.trig_together && !plan.trig.is_empty() {
        let (mut qs, mut ss, mut cs) = (Vec::new(), Vec::new(), Vec::new());
        for t in &plan.trig {
            let (s_name, c_name) = names_of(t);
            qs.push(printer.var(t.var)?);
            ss.push(if t.sin.is_some() { s_name } else { "_".into() });
            cs.push(if t.cos.is_some() { c_name } else { "_".into() });
        }
        // The kernel's `MulAdd` (or the compiled copy's) evaluates them, so that they round as the sums do;
        // packed for 512-bit vectors where the plan says so (`Plan::packed_trig`), the same values.
        let _ = writeln!(
            body,
            "let ([{}], [{}]) = {}::sin_cos_all{}([{}]);",
            ss.join(", "),
            cs.join(", "),
            printer.evaluator,
            if plan.packed_trig { "_packed" } else { "" },
            qs.join(", ")
        );
    } else {
        for t in &plan.trig {
            let q = printer.var(t.var)?;
            let (s_name, c_name) = names_of(t);
            let line = match (t.sin, t.cos) {
                (Some(_), Some(_)) => {
                    format!("let ({s_name}, {c_name}) = {};", scalar.call("sin_cos", &q))
                }
                (Some(_), None) => format!("let {s_name} = {};", scalar.call("sin", &q)),
                (None, Some(_)) => format!("let {c_name} = {};", scalar.call("cos", &q)),
                (None, None) => continue,
            };
            let _ = writeln!(body, "{line}");
        }
    }
    for t in &plan.trig {
        let (s_name, c_name) = names_of(t);
        if let Some(s) = t.sin {
            bound.insert(s, s_name);
        }
        if let Some(c) = t.cos {
            bound.insert(c, c_name);
        }
    }
    Ok(())
}

/// Temporaries below this count make a function small enough to inline into its callers; larger ones would
/// only multiply code and compile time.
const MAX_INLINE_TEMPORARIES: usize = 64;

/// Angles from which a function whose trigonometry is vectorised (`Plan::trig_together`) goes through
/// `tvdyn::dispatch` however few its temporaries: in the AVX2 copy `sin_cos_all` packs four angles to a
/// register, in the baseline copy two, and on a 6–7-joint arm the trigonometry is a third to half of M and g (BENCHMARKS.md §1: without this, the UR5's M and the
/// gravity of three arms took 1.35–1.42 × in the default build what they take in the native one).
const MIN_DISPATCHED_ANGLES: usize = 3;

/// What a printed function is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A method a caller calls: `#[inline]` if small, through `tvdyn::dispatch` if large (see [`dispatches`]).
    Method,
    /// The body of methods that each return part of what it computes (the kinematics' per-frame
    /// selectors): `#[inline(always)]` and never dispatched itself, so that each selecting method, dispatched
    /// as a whole where the body would be, keeps only the part it returns.
    Body,
}

/// Whether a method of `plan` runs through `tvdyn::dispatch`: it reads an argument, and it is not small or
/// its contract is dispatched (`Plan::contract_dispatched`). Under the fusion contract (the bundles and
/// their members) one method dispatched dispatches them all: the AVX2+FMA copy fuses its multiply-adds and
/// the baseline one does not, so a small member left out would differ from the bundle that computes it by
/// rounding on a CPU with FMA (the lift leaker's `mass_matrix` from `terms`' in 955 of 1000 states), where
/// the contract promises the bit.
pub fn dispatches(plan: &Plan, args: &[Arg<'_>]) -> bool {
    let vector_trig = plan.trig_together && plan.trig.len() >= MIN_DISPATCHED_ANGLES;
    let small = plan.temporaries.len() < MAX_INLINE_TEMPORARIES && !vector_trig;
    (!small || plan.contract_dispatched)
        && args
            .iter()
            .any(|arg| arg.vars.iter().any(|v| plan.used_vars.contains(v)))
}

/// `fn name(&self, args) -> ret { … }` for `plan`; `assemble` builds the returned value from the printed
/// output blocks.
#[allow(clippy::too_many_arguments)]
pub fn function(
    g: &Graph,
    names: &Names,
    plan: &Plan,
    name: &str,
    scalar: Scalar,
    role: Role,
    args: &[Arg<'_>],
    ret: &str,
    places: Option<&Places>,
    assemble: impl Fn(&[String]) -> String,
) -> Result<String, EmitError> {
    let params = parameters(plan, args);
    let dispatch = dispatches(plan, args);
    let printer = Printer {
        g,
        names,
        function: name,
        scalar,
        evaluator: if dispatch && role == Role::Method {
            "A"
        } else {
            "::tvdyn::dispatch"
        },
        fusion: &plan.fusion,
    };
    let segmented = segmented(plan, role, dispatch);
    let body = if segmented {
        segments::body(&printer, names, plan, scalar, args, ret, &assemble)?
    } else {
        body(&printer, names, plan, scalar, args, places, &assemble)?
    };
    let signature = format!(
        "fn {name}{}({}) -> {ret}",
        scalar.generics(),
        params.join(", ")
    );
    let used: Vec<&Arg<'_>> = args
        .iter()
        .filter(|arg| arg.vars.iter().any(|v| plan.used_vars.contains(v)))
        .collect();
    let body = if dispatch && role == Role::Method && !segmented {
        dispatched(&body, &used, ret, scalar, plan.avx512)
    } else {
        body
    };
    let attribute = match role {
        Role::Body => "#[inline(always)]\n",
        Role::Method if !dispatch => "#[inline]\n",
        Role::Method => "",
    };
    let method = format!("{attribute}{signature} {{\n{body}}}\n");
    // Marked so that `crate::format` can format it alone, in parallel with the others.
    Ok(format!("{BEGIN}{method}{END}"))
}

/// Whether a function is printed in segments (`super::segments`): a dispatched method of
/// [`Storage::Declared`] temporaries.
pub fn segmented(plan: &Plan, role: Role, dispatch: bool) -> bool {
    role == Role::Method && dispatch && plan.storage == Storage::Declared
}

/// Temporaries declared together in one `let` (see [`Storage::Declared`]): few enough that the pattern is
/// cheap to check (one `let` of 20,000 names took rustc 15 s and 5.2 GB against 7 s and 1.3 GB in groups of
/// 256), many enough that the declarations nest no deeper than a few dozen scopes.
const DECLARED_TOGETHER: usize = 256;

/// `let [t0, t1, …]: [T; n];` for the temporaries numbered `numbers`, in groups of [`DECLARED_TOGETHER`]:
/// each is then assigned once, in order, which needs no `mut`, and is a local of its own, not an element of
/// an array.
pub(super) fn declare(body: &mut String, numbers: Range<usize>, scalar: Scalar) {
    for start in numbers.clone().step_by(DECLARED_TOGETHER) {
        let group = start..numbers.end.min(start + DECLARED_TOGETHER);
        let len = group.len();
        let names: Vec<String> = group.map(|k| format!("t{k}")).collect();
        let _ = writeln!(
            body,
            "let [{}]: [{}; {len}];",
            names.join(", "),
            scalar.ty()
        );
    }
}

/// The method's parameters: `&self`, then each argument, named `_x` where the plan reads none of it.
fn parameters(plan: &Plan, args: &[Arg<'_>]) -> Vec<String> {
    let mut params = vec!["&self".to_string()];
    for arg in args {
        let any = arg.vars.iter().any(|v| plan.used_vars.contains(v));
        let unused = if any { "" } else { "_" };
        params.push(format!("{unused}{}: {}", arg.name, arg.ty));
    }
    params
}

/// A function's body: its inputs, trigonometry and temporaries, then `assemble` of the output blocks.
fn body(
    printer: &Printer<'_>,
    names: &Names,
    plan: &Plan,
    scalar: Scalar,
    args: &[Arg<'_>],
    places: Option<&Places>,
    assemble: impl Fn(&[String]) -> String,
) -> Result<String, EmitError> {
    let mut bound: Bindings = HashMap::new();
    let mut body = String::new();
    for arg in args {
        for (k, v) in arg.vars.iter().enumerate() {
            if plan.used_vars.contains(v) {
                let _ = writeln!(body, "let {} = {}[{k}];", printer.var(*v)?, arg.name);
            }
        }
    }
    if let Some(p) = places {
        let _ = writeln!(body, "let mut {OUT} = {};", p.init);
    }
    trigonometry(&mut body, &mut bound, names, printer, plan, scalar)?;
    match plan.storage {
        Storage::Lets => {}
        Storage::Array => {
            let zero = scalar.literal(0.0);
            let _ = writeln!(body, "let mut t = [{zero}; {}];", plan.temporaries.len());
        }
        Storage::Declared => declare(&mut body, 0..plan.temporaries.len(), scalar),
    }
    let written = places.map(|p| Written::new(plan, p));
    for (k, &e) in plan.temporaries.iter().enumerate() {
        let (text, _) = printer.render(&bound, e, true)?;
        let name = match plan.storage {
            Storage::Lets => {
                let _ = writeln!(body, "let t{k} = {text};");
                format!("t{k}")
            }
            Storage::Array => {
                let _ = writeln!(body, "t[{k}] = {text};");
                format!("t[{k}]")
            }
            Storage::Declared => {
                let _ = writeln!(body, "t{k} = {text};");
                format!("t{k}")
            }
        };
        if let Some(w) = &written {
            w.write(&mut body, e, &name);
        }
        bound.insert(e, name);
    }
    if let Some(w) = &written {
        w.write_rest(&mut body, printer, &bound)?;
    }
    let _ = writeln!(body, "{}", assemble(&printer.blocks(&bound, plan)?));
    Ok(body)
}

/// The output entries of a plan by their [`Places`].
struct Written {
    /// The places (`__out.y0.data.0[3][1]`) of each output node.
    at: HashMap<Expr, Vec<String>>,
    /// The entries that are not temporaries (inputs, sines and cosines, constants), with their places.
    rest: Vec<(Expr, String)>,
}

impl Written {
    fn new(plan: &Plan, places: &Places) -> Written {
        let temporary: HashSet<Expr> = plan.temporaries.iter().copied().collect();
        let mut at: HashMap<Expr, Vec<String>> = HashMap::new();
        let mut rest = Vec::new();
        for (es, block) in plan.blocks.iter().zip(&places.blocks) {
            let Some((place, rows)) = block else {
                continue;
            };
            for (k, &e) in es.iter().enumerate() {
                let lvalue = format!("{OUT}.{place}data.0[{}][{}]", k / rows, k % rows);
                if temporary.contains(&e) {
                    at.entry(e).or_default().push(lvalue);
                } else {
                    rest.push((e, lvalue));
                }
            }
        }
        Written { at, rest }
    }

    /// `place = name;` for each place of the temporary `e`, just bound to `name`.
    fn write(&self, body: &mut String, e: Expr, name: &str) {
        for lvalue in self.at.get(&e).into_iter().flatten() {
            let _ = writeln!(body, "{lvalue} = {name};");
        }
    }

    /// `place = value;` for [`Written::rest`] but zeros, which are there already.
    fn write_rest(
        &self,
        body: &mut String,
        printer: &Printer<'_>,
        bound: &Bindings,
    ) -> Result<(), EmitError> {
        for (e, lvalue) in &self.rest {
            if matches!(printer.g.node(*e), Node::Const(c) if c.get() == 0.0) {
                continue;
            }
            let _ = writeln!(body, "{lvalue} = {};", printer.text(bound, *e, false)?);
        }
        Ok(())
    }
}

/// A large function's body as a `tvdyn::dispatch::Kernel` of its used arguments, handed to
/// `tvdyn::dispatch::run`, which runs it compiled for the widest instruction set the CPU has (issue 14,
/// point 3): the body is `#[inline(always)]` so that each of `run`'s variants compiles its own copy.
fn dispatched(body: &str, used: &[&Arg<'_>], ret: &str, scalar: Scalar, avx512: bool) -> String {
    let (generics, params) = match scalar {
        Scalar::Generic => ("<T: ::tvdyn::Real>", ", T: ::tvdyn::Real"),
        Scalar::F64 => ("", ""),
    };
    let fields: Vec<String> = used
        .iter()
        .map(|arg| {
            // Every argument is a reference to a vector (`Emitter::method_with`): the field borrows it.
            let ty = arg.ty.strip_prefix('&').unwrap_or(&arg.ty);
            format!("{}: &'a {ty},", arg.name)
        })
        .collect();
    let names: Vec<&str> = used.iter().map(|arg| arg.name).collect();
    let names = names.join(", ");
    format!(
        "struct Kernel<'a{params}> {{\n{}\n}}\n\
         impl{generics} ::tvdyn::dispatch::Kernel for Kernel<'_{}> {{\n\
         type Output = {ret};\n{}\
         #[inline(always)]\n\
         fn run<A: ::tvdyn::dispatch::MulAdd>(self) -> {ret} {{\n\
         let Kernel {{ {names} }} = self;\n{body}}}\n\
         }}\n\
         ::tvdyn::dispatch::run(Kernel {{ {names} }})\n",
        fields.join("\n"),
        scalar.arg(),
        without_avx512(avx512),
    )
}

/// The line of a kernel's impl that leaves out `tvdyn::dispatch`'s AVX-512 copy, where the model is too
/// large for it (`Plan::avx512`); nothing otherwise, the trait's default keeping it.
pub(super) fn without_avx512(avx512: bool) -> &'static str {
    if avx512 {
        ""
    } else {
        "const AVX512: bool = false;\n"
    }
}

/// The factors of a product printed for `mul_add`, the first with how tightly it binds.
type Factors = ((String, Prec), String);

/// `−x` of a printed factor.
fn negated((x, prec): (String, Prec)) -> String {
    if prec == Prec::Atom {
        format!("-{x}")
    } else {
        format!("-({x})")
    }
}

/// How tightly an expression binds, for parenthesising.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Mul,
    Atom,
}

pub(super) struct Printer<'a> {
    pub(super) g: &'a Graph,
    names: &'a Names,
    function: &'a str,
    scalar: Scalar,
    /// What evaluates `acc + a · b` in a sum (`{evaluator}::mul_add`) and the sines and cosines
    /// (`{evaluator}::sin_cos_all`): `A`, the kernel's `tvdyn::dispatch::MulAdd`, chosen per copy, in a
    /// dispatched method; `tvdyn::dispatch`'s functions (the compiled copy's) elsewhere.
    evaluator: &'static str,
    /// Which products the sums fuse ([`Plan::fusion`]).
    fusion: &'a Fusion,
}

impl Printer<'_> {
    /// The identifier of a variable; one without a binding is an internal error.
    pub(super) fn var(&self, v: Var) -> Result<String, EmitError> {
        self.names.by_var.get(&v).cloned().ok_or_else(|| EmitError {
            function: self.function.to_string(),
            var: self.g.var_name(v).to_string(),
        })
    }

    /// `e` printed; `top` is true when `e` itself is being bound (so it is not replaced by its own name).
    pub(super) fn text(&self, bound: &Bindings, e: Expr, top: bool) -> Result<String, EmitError> {
        self.render(bound, e, top).map(|(text, _)| text)
    }

    /// The plan's output blocks, each its entries printed and comma-separated.
    pub(super) fn blocks(&self, bound: &Bindings, plan: &Plan) -> Result<Vec<String>, EmitError> {
        plan.blocks
            .iter()
            .map(|es| {
                es.iter()
                    .map(|&e| self.text(bound, e, false))
                    .collect::<Result<Vec<_>, _>>()
                    .map(|entries| entries.join(", "))
            })
            .collect()
    }

    /// [`Printer::text`], with how tightly the printed expression binds.
    fn render(&self, bound: &Bindings, e: Expr, top: bool) -> Result<(String, Prec), EmitError> {
        if !top {
            if let Some(name) = bound.get(&e) {
                return Ok((name.clone(), Prec::Atom));
            }
        }
        Ok(match self.g.node(e) {
            Node::Const(c) => {
                let x = c.get();
                let generic = self.scalar == Scalar::Generic;
                (
                    self.scalar.literal(x),
                    if x < 0.0 && !generic {
                        Prec::Sum
                    } else {
                        Prec::Atom
                    },
                )
            }
            Node::Var(v) => (self.var(*v)?, Prec::Atom),
            Node::Sum {
                constant, terms, ..
            } => self.sum(bound, e, constant.get(), terms)?,
            Node::Mul(a, b) => {
                let (x, xp) = self.render(bound, *a, false)?;
                let (y, yp) = self.render(bound, *b, false)?;
                let x = if xp == Prec::Sum { format!("({x})") } else { x };
                let y = if yp == Prec::Atom {
                    y
                } else {
                    format!("({y})")
                };
                (format!("{x} * {y}"), Prec::Mul)
            }
            Node::Sin(a) => (self.scalar.call("sin", &self.atom(bound, *a)?), Prec::Atom),
            Node::Cos(a) => (self.scalar.call("cos", &self.atom(bound, *a)?), Prec::Atom),
            // `1.0 / a`, as the tape divides.
            Node::Recip(a) => (
                format!("{} / {}", self.scalar.literal(1.0), self.atom(bound, *a)?),
                Prec::Mul,
            ),
        })
    }

    /// `e` rendered as a method receiver.
    fn atom(&self, bound: &Bindings, e: Expr) -> Result<String, EmitError> {
        let (x, xp) = self.render(bound, e, false)?;
        Ok(if xp == Prec::Atom {
            x
        } else {
            format!("({x})")
        })
    }

    /// The factors of the term `k·t` of a sum, if it is a product: `k` and `t` for k ≠ 1, the factors of
    /// `t` if it is a product the plan fuses ([`Fusion`]); the first with how tightly it binds.
    fn factors(
        &self,
        bound: &Bindings,
        sum: Expr,
        k: f64,
        t: Expr,
    ) -> Result<Option<Factors>, EmitError> {
        if k != 1.0 {
            let (y, _) = self.render(bound, t, false)?;
            return Ok(Some(((self.scalar.literal(k), Prec::Atom), y)));
        }
        match self.g.node(t) {
            Node::Mul(a, b) if self.fusion.fuses(sum, t, bound.contains_key(&t)) => {
                let x = self.render(bound, *a, false)?;
                let (y, _) = self.render(bound, *b, false)?;
                Ok(Some((x, y)))
            }
            _ => Ok(None),
        }
    }

    /// `c + Σ kᵢ tᵢ`, left to right as the tape adds; each product after the first term as
    /// `mul_add(a, b, acc)`, which the copy of a dispatched method for a CPU with FMA rounds once. With how
    /// tightly it binds: a call if its last term is one.
    fn sum(
        &self,
        bound: &Bindings,
        e: Expr,
        c: f64,
        terms: &[(crate::sym::Num, Expr)],
    ) -> Result<(String, Prec), EmitError> {
        let mut s = String::new();
        // `s` as an argument: without the parentheses of a lone first term that is itself a sum.
        let mut acc: Option<String> = None;
        let mut prec = Prec::Sum;
        if c != 0.0 {
            s += &self.scalar.literal(c);
        }
        for (k, &(coef, t)) in terms.iter().enumerate() {
            let coef = coef.get();
            if !s.is_empty() {
                if let Some((x, y)) = self.factors(bound, e, coef.abs(), t)? {
                    let x = if coef < 0.0 { negated(x) } else { x.0 };
                    let acc = acc.take().unwrap_or(s);
                    s = format!("{}::mul_add({x}, {y}, {acc})", self.evaluator);
                    prec = Prec::Atom;
                    continue;
                }
            }
            acc = None;
            prec = Prec::Sum;
            let (ts, tp) = self.render(bound, t, false)?;
            let mag = coef.abs();
            // `k * (a * b)`: the product is formed first, as the tape does.
            let term = match (mag == 1.0, tp) {
                (true, Prec::Sum) => {
                    if s.is_empty() && coef > 0.0 {
                        acc = Some(ts.clone());
                    }
                    format!("({ts})")
                }
                (true, _) => ts,
                (false, Prec::Atom) => format!("{} * {ts}", self.scalar.literal(mag)),
                (false, _) => format!("{} * ({ts})", self.scalar.literal(mag)),
            };
            s = if s.is_empty() && k == 0 {
                if coef < 0.0 {
                    format!("-{term}")
                } else {
                    term
                }
            } else if coef < 0.0 {
                format!("{s} - {term}")
            } else {
                format!("{s} + {term}")
            };
        }
        Ok((s, prec))
    }
}

#[cfg(test)]
mod tests {
    use super::{function, ident, EmitError, Names, Places, Role, Scalar};
    use crate::emit::plan::Plan;
    use crate::sym::Graph;

    /// `plan` printed as `gravity`, an f64 method of no arguments (so never dispatched).
    fn gravity(
        g: &Graph,
        names: &Names,
        plan: &Plan,
        assemble: impl Fn(&[String]) -> String,
    ) -> Result<String, EmitError> {
        function(
            g,
            names,
            plan,
            "gravity",
            Scalar::F64,
            Role::Method,
            &[],
            "f64",
            None,
            assemble,
        )
    }

    /// A variable the model does not bind (a bug of the generator) is an internal error naming the
    /// function and the variable, never printed as a stand-in value.
    #[test]
    fn an_unbound_variable_is_an_error_not_code() {
        let urdf = include_str!("../../../robots/nsk_two_link.urdf");
        let mut model = crate::load("nsk.urdf", urdf, &Default::default()).unwrap();
        let names = Names::new(&model);
        let (_, stray) = model.graph.var("stray");
        let q = model.graph.var_expr(model.q[0]);
        let e = model.graph.mul(stray, q);
        let plan = Plan::new(&model.graph, &[(1, &[e][..])], &Default::default());
        let printed = gravity(&model.graph, &names, &plan, |p| p[0].clone());
        assert_eq!(
            printed,
            Err(EmitError {
                function: "gravity".into(),
                var: "stray".into()
            })
        );
    }

    /// `a + b·c + 0.5·(a + b)` and `(a + c) + a·(b + c)`: each product after the first term a `mul_add` on what
    /// came before, the compiled copy's where the function is not dispatched; a sum that is a lone first
    /// term is an argument without its parentheses.
    #[test]
    fn the_products_of_a_sum_are_multiply_adds() {
        let urdf = include_str!("../../../robots/nsk_two_link.urdf");
        let mut model = crate::load("nsk.urdf", urdf, &Default::default()).unwrap();
        let names = Names::new(&model);
        let g = &mut model.graph;
        let [a, b, c] = [model.q[0], model.qd[0], model.qd[1]].map(|v| g.var_expr(v));
        let bc = g.mul(b, c);
        let ab = g.add(a, b);
        let half = g.seal(ab);
        let first = g.add(a, bc);
        let e = g.add_scaled(first, 0.5, half);
        let ac = g.add(a, c);
        let sealed = g.seal(ac);
        let bc_sum = g.add(b, c);
        let sealed2 = g.seal(bc_sum);
        let product = g.mul(a, sealed2);
        let f = g.add(sealed, product);
        let plan = Plan::new(g, &[(2, &[e, f][..])], &Default::default());
        let printed = gravity(g, &names, &plan, |p| p.join(", ")).unwrap();
        let flat = printed.replace(char::is_whitespace, "");
        for expected in [
            "::tvdyn::dispatch::mul_add(0.5,q_shoulder+qd_shoulder,\
             ::tvdyn::dispatch::mul_add(qd_shoulder,qd_elbow,q_shoulder))",
            "::tvdyn::dispatch::mul_add(q_shoulder,qd_shoulder+qd_elbow,q_shoulder+qd_elbow)",
        ] {
            assert!(flat.contains(expected), "{expected} in {printed}");
        }
        assert!(!printed.contains("(::tvdyn"), "{printed}");
    }

    /// Under a contract (the bundles and their members, `super::plan::Contract`) a product that is a later
    /// term of a sum is fused into its multiply-add whether or not the plan binds it, if the sum is its only
    /// reader in some member computing the sum: `a + b·c` prints the same alone and beside `(b·c)·a` and
    /// `(b·c)·b` of another member, which make `b·c` a temporary, so that the sum rounds the same in every
    /// function that computes it (`terms` equals the separate methods to the bit); the bound product's
    /// factors are bound too rather than computed twice. Read twice in the sum's only member, it is added
    /// after its own rounding everywhere; under [`Fusion::Unbound`] (the other methods) it is fused where
    /// unbound.
    #[test]
    fn a_bound_product_is_still_fused_into_its_sum() {
        let urdf = include_str!("../../../robots/nsk_two_link.urdf");
        let mut model = crate::load("nsk.urdf", urdf, &Default::default()).unwrap();
        let names = Names::new(&model);
        let g = &mut model.graph;
        let [a, b, c] = [model.q[0], model.qd[0], model.qd[1]].map(|v| g.var_expr(v));
        let sb = g.sin(b);
        let bc = g.mul(sb, c);
        let e = g.add(a, bc);
        let (others_a, others_b) = (g.mul(bc, a), g.mul(bc, b));
        let flat = |plan: &Plan| {
            gravity(g, &names, plan, |p| p.join(", "))
                .unwrap()
                .replace(char::is_whitespace, "")
        };
        let none = std::collections::HashSet::new();
        let plan = |outputs: &[crate::sym::Expr], members: &[Vec<crate::sym::Expr>]| {
            let contract = super::Fusion::Contract(std::sync::Arc::new(
                crate::emit::plan::Contract::new(g, members),
            ));
            Plan::with_fusion(g, &[(outputs.len(), outputs)], &none, contract)
        };
        let outputs = [e, others_a, others_b];
        // Members {e} and {b·c·a, b·c·b}: in e's only member, e is b·c's only reader.
        let apart = [vec![e], vec![others_a, others_b]];
        let fused =
            "::tvdyn::dispatch::mul_add(qd_elbow,::tvdyn::Real::sin(qd_shoulder),q_shoulder)";
        let alone = flat(&plan(&[e], &apart));
        assert!(alone.contains(fused), "{fused} in {alone}");
        let beside = flat(&plan(&outputs, &apart));
        for expected in [
            "lett0=::tvdyn::Real::sin(qd_shoulder);",
            "lett1=qd_elbow*t0;",
            "::tvdyn::dispatch::mul_add(qd_elbow,t0,q_shoulder)",
        ] {
            assert!(beside.contains(expected), "{expected} in {beside}");
        }
        assert!(!beside.contains("q_shoulder+t1"), "{beside}");
        // The sum's only member reading b·c twice: added after its rounding, alone and beside.
        let together = [vec![e, others_a]];
        let alone = flat(&plan(&[e], &together));
        assert!(
            alone.contains("q_shoulder+qd_elbow*::tvdyn::Real::sin(qd_shoulder)"),
            "{alone}"
        );
        assert!(flat(&plan(&outputs, &together)).contains("q_shoulder+t0"));
        // Fusion::Unbound (the other methods): fused alone, not where bound.
        assert!(flat(&Plan::new(g, &[(1, &[e][..])], &none)).contains(fused));
        assert!(flat(&Plan::new(g, &[(3, &outputs[..])], &none)).contains("q_shoulder+t0"));
    }

    /// Written in place, each entry goes where nalgebra stores it (column-major: entry (i, j) of the 2×2
    /// block is `data.0[j][i]`) as soon as its temporary is bound, a value in two entries to both, an input
    /// after the temporaries, a zero nowhere (the result starts as zeros); then `assemble`'s last word.
    #[test]
    fn a_result_in_place_gets_each_entry_where_it_is_stored() {
        let urdf = include_str!("../../../robots/nsk_two_link.urdf");
        let mut model = crate::load("nsk.urdf", urdf, &Default::default()).unwrap();
        let names = Names::new(&model);
        let g = &mut model.graph;
        let [a, b] = [model.q[0], model.qd[0]].map(|v| g.var_expr(v));
        let ab = g.mul(a, b);
        let zero = g.constant(0.0);
        // Row-major [[ab, a], [0, ab]].
        let plan = Plan::new(g, &[(2, &[ab, a, zero, ab][..])], &Default::default());
        let places = Places {
            init: "Zeros".into(),
            blocks: vec![Some(("m.".into(), 2))],
        };
        let printed = function(
            g,
            &names,
            &plan,
            "gravity",
            Scalar::F64,
            Role::Method,
            &[],
            "f64",
            Some(&places),
            |_| "__out".into(),
        )
        .unwrap();
        let lines: Vec<&str> = printed.lines().map(str::trim).collect();
        let at = |line: &str| lines.iter().position(|l| *l == line);
        let init = at("let mut __out = Zeros;").expect("the result first");
        let bound = at("let t0 = q_shoulder * qd_shoulder;").expect("the product bound");
        let first = at("__out.m.data.0[0][0] = t0;").expect("(0, 0)");
        let second = at("__out.m.data.0[1][1] = t0;").expect("(1, 1)");
        let input = at("__out.m.data.0[1][0] = q_shoulder;").expect("(0, 1)");
        assert!(init < bound && bound < first && first < second && second < input);
        assert!(
            !printed.contains("data.0[0][1]"),
            "the zero (1, 0): {printed}"
        );
        assert_eq!(lines[input + 1], "__out", "{printed}");
    }

    /// The sines and cosines of M and g are packed (their rows' `packed_trig`), the other methods' are
    /// not: each method of the pouring arm (three joints, trigonometry together) by the call it makes.
    #[test]
    fn only_the_rows_that_say_so_pack_their_trigonometry() {
        let urdf = include_str!("../../../robots/pouring_arm.urdf");
        let code = crate::generate("pouring_arm.urdf", urdf, "Arm", &Default::default()).unwrap();
        let mut packed = Vec::new();
        let mut plain = 0;
        for method in code.split("\n    fn ").skip(1) {
            let name = method.split(['<', '(']).next().unwrap_or_default();
            if method.contains("sin_cos_all_packed(") {
                packed.push(name.to_string());
            } else if method.contains("sin_cos_all(") {
                plain += 1;
            }
        }
        assert_eq!(packed, ["mass_matrix", "gravity"]);
        assert!(plain >= 5, "{plain} methods with plain sines and cosines");
        let rows: Vec<&str> = crate::terms::TERMS
            .iter()
            .filter(|t| t.packed_trig)
            .map(|t| t.method)
            .collect();
        assert_eq!(rows, ["mass_matrix", "gravity"]);
    }

    #[test]
    fn identifiers_are_snake_case_whatever_the_name() {
        assert_eq!(ident("shoulder_pan_joint"), "shoulder_pan_joint");
        assert_eq!(ident("Panda-Joint 1"), "panda_joint_1");
        assert_eq!(ident("__a\n\"*/b__"), "a_b");
        assert_eq!(ident("2nd"), "j2nd");
        assert_eq!(ident("中\u{2028}"), "j");
        for name in ["x__y", "_x", "x_", "a  b", "A.B", "é-é"] {
            let s = ident(name);
            assert!(
                !s.contains("__") && !s.starts_with('_') && !s.ends_with('_'),
                "{name:?} → {s:?}"
            );
            assert!(!s.chars().any(|c| c.is_ascii_uppercase()), "{s}");
        }
    }
}
