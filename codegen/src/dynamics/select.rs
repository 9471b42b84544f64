//! The choice of form: every term is derived in several exact forms, equal as functions (tested), which
//! differ only in how much arithmetic they share; the one with the fewest operations is emitted. A
//! [`Candidate`] is a form with its expressions, a [`Choice`] what was kept and what it was weighed against,
//! which the `@generated` header prints.

use std::fmt;

use super::factor::Factor;
use crate::sym::{Expr, Graph, OpCount};
use crate::terms::Term;

/// A form of M (2.22).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MassForm {
    /// Σ_b of the body Jacobians' products.
    Jacobians,
    /// The composite-rigid-body recursion.
    Composite,
    /// The composite-rigid-body recursion with its composite inertias and forces sealed.
    CompositeSealed,
}

impl MassForm {
    /// The three, in the order they are derived.
    pub const ALL: [MassForm; 3] = [
        MassForm::Jacobians,
        MassForm::Composite,
        MassForm::CompositeSealed,
    ];

    fn name(self) -> &'static str {
        match self {
            MassForm::Jacobians => "Jacobians",
            MassForm::Composite => "composite rigid bodies",
            MassForm::CompositeSealed => "composite rigid bodies, sealed",
        }
    }
}

/// How a term is formed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// M in one of its forms.
    Mass(MassForm),
    /// F = Σ ∂M/∂φ1ᵢ φ2ᵢ from a form of M.
    MassRate(MassForm),
    /// F = Σ_b J_bᵀ İ_b J_b by the composite-rigid-body recursion of the bodies' rates, sealed.
    RatesComposite,
    /// g = ∂V/∂q.
    Potential,
    /// g by the static recursion of the subtrees' masses and first moments.
    StaticRecursion,
    /// C or τ by the body-frame Newton–Euler terms with expanded Jacobians.
    NewtonEuler,
    /// C or τ by the unrolled recursion over the chain.
    Recursion,
    /// C by the composite bodies' inertias, inertia rates and momenta, O(n²).
    CompositeBodies,
    /// C by the Christoffel symbols (2.35) of a form of M, τ = M a + C v + F v + g with it.
    Christoffel(MassForm),
    /// T = ½ q̇ᵀ M q̇ from M's entries.
    QuadraticForm,
    /// T = ½ Σ V_bᵀ I_b V_b with the body twists of the recursion.
    BodyTwists,
    /// τ by the recursive Newton–Euler algorithm: body forces carried back to the root, O(n).
    RecursiveNewtonEuler,
    /// τ = M a + C v + F v + g − Q from those terms.
    Combination,
    /// The centre of mass's Jacobian by differentiating it.
    Differentiated,
    /// The centre of mass's Jacobian from the subtrees' masses and first moments.
    SubtreeSums,
    /// q̈ by an LDLᵀ factorisation of M and the recursion's bias.
    Ldlt,
    /// q̈ by the articulated-body recursion.
    ArticulatedBodies,
    /// No q̈: a joint moves no mass, so M is singular at every state and forward dynamics is `None`
    /// ([`crate::chain::Chain::joints_moving_no_mass`]).
    Singular,
}

impl fmt::Display for Form {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Form::Mass(m) => write!(f, "{}", m.name()),
            Form::MassRate(m) => write!(f, "∂M/∂φ1 of {}", m.name()),
            Form::RatesComposite => write!(f, "composite rigid bodies of İ_b, sealed"),
            Form::Potential => write!(f, "∂V/∂q"),
            Form::StaticRecursion => write!(f, "static recursion"),
            Form::NewtonEuler => write!(f, "Newton–Euler"),
            Form::Recursion => write!(f, "recursion"),
            Form::CompositeBodies => write!(f, "composite bodies"),
            Form::Christoffel(m) => write!(f, "Christoffel symbols of {}", m.name()),
            Form::QuadraticForm => write!(f, "½ q̇ᵀ M q̇"),
            Form::BodyTwists => write!(f, "body twists"),
            Form::RecursiveNewtonEuler => write!(f, "recursive Newton–Euler"),
            Form::Combination => write!(f, "from M, C, F, g and Q"),
            Form::Differentiated => write!(f, "∂c/∂q"),
            Form::SubtreeSums => write!(f, "subtree sums"),
            Form::Ldlt => write!(f, "LDLᵀ of M"),
            Form::ArticulatedBodies => write!(f, "articulated bodies"),
            Form::Singular => write!(f, "none, M being singular"),
        }
    }
}

/// A form of a term with its expressions (every block, in order).
#[derive(Clone, Debug)]
pub struct Candidate {
    /// The form.
    pub form: Form,
    /// Its expressions.
    pub exprs: Vec<Expr>,
}

impl Candidate {
    /// A candidate.
    pub fn new(form: Form, exprs: Vec<Expr>) -> Self {
        Candidate { form, exprs }
    }
}

/// What a candidate was weighed by.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cost {
    /// Its operations with its sums gathered, as the generated code evaluates them.
    Gathered(usize),
    /// Its operations as derived, not weighed again: more than `REWEIGHED_WITHIN` × the cheapest's, or
    /// the cheapest with no other near it.
    AsDerived(usize),
}

impl Cost {
    /// The operations.
    pub fn ops(self) -> usize {
        match self {
            Cost::Gathered(ops) | Cost::AsDerived(ops) => ops,
        }
    }
}

impl fmt::Display for Cost {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Cost::Gathered(ops) => write!(f, "{ops}"),
            Cost::AsDerived(ops) => write!(f, "{ops} as derived"),
        }
    }
}

/// The form kept for a term, with the cost of every candidate (additions, multiplications and sines or
/// cosines, shared subexpressions counted once; see [`Cost`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Choice {
    /// The term.
    pub term: Term,
    /// The form kept.
    pub form: Form,
    /// Every candidate's form and cost, the kept one among them, in the order they were weighed.
    pub costs: Vec<(Form, Cost)>,
    /// The terms each cost adds its operations to, beside its operations alone (`cheapest_alongside`):
    /// `"M, F and g"`.
    pub alongside: Option<&'static str>,
}

impl fmt::Display for Choice {
    /// `M: composite rigid bodies, sealed, 465 operations (Jacobians 2861 as derived, composite rigid bodies
    /// 518)`; `Y: recursion, 2439 operations as derived (Newton–Euler 7483 as derived, …)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kept = self
            .costs
            .iter()
            .find(|(form, _)| *form == self.form)
            .map_or(Cost::AsDerived(0), |(_, c)| *c);
        let (ops, as_derived) = match kept {
            Cost::Gathered(ops) => (ops, ""),
            Cost::AsDerived(ops) => (ops, " as derived"),
        };
        let weighed = match self.alongside {
            Some(terms) => format!(" alone plus added to {terms}"),
            None => String::new(),
        };
        write!(
            f,
            "{}: {}, {ops} operations{as_derived}{weighed}",
            self.term.spec().symbol,
            self.form
        )?;
        let others: Vec<String> = self
            .costs
            .iter()
            .filter(|(form, _)| *form != self.form)
            .map(|(form, c)| format!("{form} {c}"))
            .collect();
        if !others.is_empty() {
            write!(f, " ({})", others.join(", "))?;
        }
        Ok(())
    }
}

/// Operations to evaluate `es` once: the measure the choice minimises.
pub fn cost(g: &Graph, es: &[Expr]) -> usize {
    let OpCount {
        adds,
        muls,
        trig,
        divs,
    } = g.op_count(es);
    adds + muls + trig + divs
}

/// Candidates weighed again with their sums gathered ([`Factor`]), as they will be evaluated: those within
/// this factor of the fewest operations as derived, when there are two or more. Gathering removed 9–42 % of
/// the operations of the forms of C of the six- and seven-joint arms of `tests/fixtures/reference/` (of the
/// cheapest form 9–26 %), so a form costing 1.75 × the cheapest as derived cannot overtake it; weighing
/// every form so took a 24-joint chain's generation from 2.9 to 4.0–4.8 s and from 265 to 558 MB (its M by
/// Jacobians alone has 178k operations).
const REWEIGHED_WITHIN: f64 = 1.75;

/// The candidate with the fewest operations (the first of equals), and the choice made. `candidates` is
/// not empty.
pub(super) fn cheapest(g: &Graph, term: Term, candidates: Vec<Candidate>) -> (Candidate, Choice) {
    cheapest_alongside(g, term, candidates, None)
}

/// [`cheapest`], each candidate weighed by its operations alone plus, with `alongside` (the terms' names
/// and expressions), the operations it adds to those expressions: for a term evaluated both alone and in a bundle with them (C in `terms()` and
/// `control_step`, beside M, F and g), a form that shares M's intermediates can be the faster although it
/// is a little longer alone (the Panda's C: composite bodies 2572 operations against 2636 for the
/// Christoffel symbols of sealed M, but 2 % more instructions alone and 6 % more in `terms`).
///
/// The candidates near the cheapest ([`REWEIGHED_WITHIN`]) are weighed again as they will be evaluated,
/// their sums gathered, on a copy of the graph: the nodes of the generated code are then made by the
/// derivation's last step alone, in the order of its terms, whatever was weighed. (Made here instead, the
/// Panda's C, the same operations in another order, executed 9 % more instructions: LLVM packed fewer of
/// its products into vector registers.)
pub(super) fn cheapest_alongside(
    g: &Graph,
    term: Term,
    candidates: Vec<Candidate>,
    alongside: Option<(&'static str, &[Expr])>,
) -> (Candidate, Choice) {
    let (named, alongside) = (alongside.map(|(name, _)| name), alongside.map(|(_, es)| es));
    let derived: Vec<usize> = candidates
        .iter()
        .map(|c| weigh(g, alongside, &c.exprs))
        .collect();
    let fewest = derived
        .iter()
        .copied()
        .min()
        .expect("at least one candidate");
    let near = |ops: usize| ops as f64 <= REWEIGHED_WITHIN * fewest as f64;
    let mut costs: Vec<Cost> = derived.iter().map(|&ops| Cost::AsDerived(ops)).collect();
    if derived.iter().filter(|&&ops| near(ops)).count() >= 2 {
        let mut scratch = g.clone();
        let mut factor = Factor::default();
        let alongside = alongside.map(|a| factor.apply(&mut scratch, a));
        for (c, cost) in candidates.iter().zip(&mut costs) {
            if near(cost.ops()) {
                let evaluated = factor.apply(&mut scratch, &c.exprs);
                *cost = Cost::Gathered(weigh(&scratch, alongside.as_deref(), &evaluated));
            }
        }
    }
    let best = (0..candidates.len())
        .min_by_key(|&k| costs[k].ops())
        .expect("at least one candidate");
    let forms: Vec<Form> = candidates.iter().map(|c| c.form).collect();
    let kept = candidates.into_iter().nth(best).expect("in range");
    let choice = Choice {
        term,
        form: kept.form,
        costs: forms.into_iter().zip(costs).collect(),
        alongside: named,
    };
    (kept, choice)
}

/// The operations of `es` alone plus, with `alongside`, those it adds to them.
fn weigh(g: &Graph, alongside: Option<&[Expr]>, es: &[Expr]) -> usize {
    match alongside {
        None => cost(g, es),
        Some(a) => {
            let both: Vec<Expr> = a.iter().chain(es).copied().collect();
            cost(g, es) + cost(g, &both) - cost(g, a)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{cheapest, Candidate, Cost, Form, MassForm};
    use crate::sym::Graph;
    use crate::terms::Term;

    /// `ab + cd + ac` (5 operations) against `½(a + b + c + d)` written out (7 as derived, 4 gathered): the
    /// second is kept, weighed as it is evaluated, and returned as derived; `½ Σ` of the six products (17)
    /// is too far from the cheapest to be weighed again.
    #[test]
    fn candidates_near_the_cheapest_are_weighed_with_their_sums_gathered() {
        let mut g = Graph::new();
        let [a, b, c, d] = ["a", "b", "c", "d"].map(|name| g.var(name).1);
        let products = [(a, b), (c, d), (a, c)].map(|(x, y)| g.mul(x, y));
        let first = g.sum(products);
        let halves = [a, b, c, d].map(|x| g.scale(0.5, x));
        let second = g.sum(halves);
        let pairs = [(a, b), (a, c), (a, d), (b, c), (b, d), (c, d)].map(|(x, y)| {
            let p = g.mul(x, y);
            g.scale(0.5, p)
        });
        let third = g.sum(pairs);
        let candidates = vec![
            Candidate::new(Form::Mass(MassForm::Jacobians), vec![first]),
            Candidate::new(Form::Mass(MassForm::Composite), vec![second]),
            Candidate::new(Form::Mass(MassForm::CompositeSealed), vec![third]),
        ];
        let (kept, choice) = cheapest(&g, Term::MassMatrix, candidates);
        assert_eq!(kept.form, Form::Mass(MassForm::Composite));
        assert_eq!(kept.exprs, [second], "kept as derived");
        assert_eq!(
            choice.costs,
            [
                (Form::Mass(MassForm::Jacobians), Cost::Gathered(5)),
                (Form::Mass(MassForm::Composite), Cost::Gathered(4)),
                (Form::Mass(MassForm::CompositeSealed), Cost::AsDerived(17)),
            ]
        );
        assert_eq!(
            choice.to_string(),
            "M: composite rigid bodies, 4 operations (Jacobians 5, composite rigid bodies, sealed 17 as \
             derived)"
        );
    }
}
