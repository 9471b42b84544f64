//! The choice of form: every term is derived in several exact forms, equal as functions (tested), which
//! differ only in how much arithmetic they share; the one with the fewest operations is emitted. A
//! [`Candidate`] is a form with its expressions, a [`Choice`] what was kept and what it was weighed against,
//! which the `@generated` header prints.

use std::fmt;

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
    /// A combination of other terms.
    Combination,
    /// The centre of mass's Jacobian by differentiating it.
    Differentiated,
    /// The centre of mass's Jacobian from the subtrees' masses and first moments.
    SubtreeSums,
    /// q̈ by an LDLᵀ factorisation of M and the recursion's bias.
    Ldlt,
    /// q̈ by the articulated-body recursion.
    ArticulatedBodies,
}

impl fmt::Display for Form {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Form::Mass(m) => write!(f, "{}", m.name()),
            Form::MassRate(m) => write!(f, "∂M/∂φ1 of {}", m.name()),
            Form::RatesComposite => write!(f, "composite rigid bodies of İ_b, sealed"),
            Form::Potential => write!(f, "∂V/∂q"),
            Form::NewtonEuler => write!(f, "Newton–Euler"),
            Form::Recursion => write!(f, "recursion"),
            Form::CompositeBodies => write!(f, "composite bodies"),
            Form::Christoffel(m) => write!(f, "Christoffel symbols of {}", m.name()),
            Form::QuadraticForm => write!(f, "½ q̇ᵀ M q̇"),
            Form::BodyTwists => write!(f, "body twists"),
            Form::Combination => write!(f, "combination"),
            Form::Differentiated => write!(f, "∂c/∂q"),
            Form::SubtreeSums => write!(f, "subtree sums"),
            Form::Ldlt => write!(f, "LDLᵀ of M"),
            Form::ArticulatedBodies => write!(f, "articulated bodies"),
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

/// The form kept for a term, with the cost of every candidate (additions, multiplications and sines or
/// cosines, shared subexpressions counted once).
#[derive(Clone, Debug, PartialEq)]
pub struct Choice {
    /// The term.
    pub term: Term,
    /// The form kept.
    pub form: Form,
    /// Every candidate's form and cost, the kept one among them, in the order they were weighed.
    pub costs: Vec<(Form, usize)>,
    /// Whether each cost is the operations alone plus those added to other terms
    /// ([`cheapest_alongside`]).
    pub alongside: bool,
}

impl fmt::Display for Choice {
    /// `M: composite rigid bodies, 650 operations (Jacobians 2849, composite rigid bodies, sealed 702)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kept = self
            .costs
            .iter()
            .find(|(form, _)| *form == self.form)
            .map_or(0, |(_, c)| *c);
        let weighed = if self.alongside {
            " alone plus added to M, F and g"
        } else {
            ""
        };
        write!(
            f,
            "{}: {}, {kept} operations{weighed}",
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

/// The candidate with the fewest operations (the first of equals), and the choice made. `candidates` is
/// not empty.
pub fn cheapest(g: &Graph, term: Term, candidates: Vec<Candidate>) -> (Candidate, Choice) {
    cheapest_alongside(g, term, candidates, None)
}

/// [`cheapest`], each candidate weighed by its operations alone plus, with `alongside`, the operations it
/// adds to those expressions: for a term evaluated both alone and in a bundle with them (C in `terms()` and
/// `control_step`, beside M, F and g), a form that shares M's intermediates can be the faster although it
/// is a little longer alone (the Panda's C: composite bodies 2572 operations against 2636 for the
/// Christoffel symbols of sealed M, but 2 % more instructions alone and 6 % more in `terms`).
pub fn cheapest_alongside(
    g: &Graph,
    term: Term,
    candidates: Vec<Candidate>,
    alongside: Option<&[Expr]>,
) -> (Candidate, Choice) {
    let base = alongside.map_or(0, |a| cost(g, a));
    let weigh = |es: &[Expr]| match alongside {
        None => cost(g, es),
        Some(a) => {
            let both: Vec<Expr> = a.iter().chain(es).copied().collect();
            cost(g, es) + cost(g, &both) - base
        }
    };
    let costs: Vec<(Form, usize)> = candidates
        .iter()
        .map(|c| (c.form, weigh(&c.exprs)))
        .collect();
    let best = (0..candidates.len())
        .min_by_key(|&k| costs[k].1)
        .expect("at least one candidate");
    let kept = candidates.into_iter().nth(best).expect("in range");
    let choice = Choice {
        term,
        form: kept.form,
        costs,
        alongside: alongside.is_some(),
    };
    (kept, choice)
}
