//! The regressor of the joint torques of a motion, τ = M q̈ + C q̇ + F q̇ + g − Q: the regressor (3.7) at
//! v = q̇, a = q̈, what identification fits and Pinocchio's `computeJointTorqueRegressor` computes.
//!
//! Derived in the regressor's forms with the reference velocity v replaced by q̇ itself. The polar
//! (symmetric) terms of the recursion, ½ (V(q̇) × S v + V(v) × S q̇) and ½ (V(q̇) ×* I V(v) + V(v) ×* I V(q̇)),
//! then fall together to V × S q̇ and V ×* I V, and the two velocity recursions to one: on the six- and
//! seven-joint arms 17–23 % fewer operations than the regressor (the UR5 938 against 1216, the Panda 1604
//! against 1963).
//!
//! Derived after every other term, and factored after them, so that the graph of the others (and the code
//! generated from it) does not change; derived where the regressor has at most
//! [`TORQUE_REGRESSOR_MAX_OPS`] operations, the limit past which the method is not emitted.

use std::collections::HashMap;

use super::derive::{subtract_thrust, Candidates, Columns, State};
use super::factor::Factor;
use super::flux::Jet;
use super::select::{cheapest, Candidate, Choice, Form, MassForm};
use super::spatial::Builder;
use super::{
    christoffel, newton_euler, recursive, Formulation, Kinematics, Options, Parameters,
    CHRISTOFFEL_MAX_DOF,
};
use crate::chain::Chain;
use crate::sym::{Expr, Var};
use crate::terms::{Term, TORQUE_REGRESSOR_MAX_OPS};

/// What the derivation of the regressor at v = q̇ reads of the others.
pub(super) struct Inputs<'a> {
    pub(super) chain: &'a Chain,
    pub(super) options: &'a Options,
    pub(super) state: &'a State,
    pub(super) params: &'a Parameters,
    pub(super) kin: &'a Kinematics,
    /// M in each of its forms, φ0 not folded (the Christoffel forms' τ).
    pub(super) m_forms: &'a [Vec<Expr>],
    /// F and g, φ0 not folded.
    pub(super) mass_rate: &'a [Expr],
    pub(super) gravity: &'a [Expr],
    /// The candidates of C (their Christoffel forms serve here), φ0 not folded.
    pub(super) derived: &'a Candidates,
    pub(super) jets: &'a [Jet],
    /// The columns the regressor keeps: the same here, so that both return one `Regressor` type.
    pub(super) keep0: &'a [bool],
    pub(super) keep1: &'a [bool],
    /// The regressor as emitted (φ0 folded, sums gathered).
    pub(super) regressor: &'a [Expr],
}

/// Y0, Y1, Y2 at v = q̇, row-major and concatenated as the regressor's, gathered by `factor`, with the
/// choice of form. Past the limit (the method not emitted: `Emit::UpTo`), for the evaluator alone, the
/// regressor with v replaced by q̇, and no choice.
pub(super) fn derive(
    b: &mut Builder,
    x: &Inputs<'_>,
    factor: &mut Factor,
) -> (Vec<Expr>, Option<Choice>) {
    let ops = b.g.op_count(x.regressor);
    if ops.adds + ops.muls > TORQUE_REGRESSOR_MAX_OPS {
        let at_qd: HashMap<Var, Expr> = x
            .state
            .v
            .iter()
            .copied()
            .zip(x.state.qd_e.clone())
            .collect();
        let mut memo = HashMap::new();
        let y = x
            .regressor
            .iter()
            .map(|&e| b.g.substitute(e, &at_qd, &mut memo));
        return (y.collect(), None);
    }
    let (exprs, choice) = cheapest_form(b, x);
    (factor.apply(&mut b.g, &exprs), Some(choice))
}

/// The forms of the regressor at v = q̇, and the cheapest.
fn cheapest_form(b: &mut Builder, x: &Inputs<'_>) -> (Vec<Expr>, Choice) {
    let (state, n) = (x.state, x.chain.joints.len());
    let qd = &state.qd_e;
    let mut columns: Vec<(Form, Columns)> = Vec::new();
    let formulation = x.options.formulation;
    let rates = x.params.rates(b);
    if formulation == Formulation::NewtonEuler || n <= CHRISTOFFEL_MAX_DOF {
        let grav = b.cvec(x.options.gravity);
        let (_, tau) = newton_euler::coriolis_and_torque(
            b,
            &x.params.bodies,
            &rates,
            x.kin,
            qd,
            qd,
            &state.a_e,
            &grav,
        );
        columns.push((Form::NewtonEuler, Columns::of(b, &tau, x.params)));
    }
    let links = recursive::links(b, x.chain, &state.q_e);
    let tau = recursive::regressor_torque(
        b,
        &links,
        &x.params.bodies,
        &rates,
        qd,
        qd,
        &state.a_e,
        x.options.gravity,
    );
    columns.push((Form::Recursion, Columns::of(b, &tau, x.params)));
    // The Christoffel forms: τ = M q̈ + C q̇ + F q̇ + g with the C derived for the regressor.
    for (&f, m) in MassForm::ALL.iter().zip(x.m_forms) {
        let form = Form::Christoffel(f);
        let Some((_, c)) = x.derived.coriolis.iter().find(|(k, _)| *k == form) else {
            continue;
        };
        let tau = christoffel::torque(&mut b.g, m, c, x.mass_rate, x.gravity, &state.a_e, qd);
        columns.push((form, Columns::of(b, &tau, x.params)));
    }
    let candidates = columns
        .into_iter()
        .filter(|(form, _)| formulation.admits(*form))
        .map(|(form, mut cols)| {
            subtract_thrust(b, &mut cols, x.jets, x.params);
            Candidate::new(form, cols.regressor(n, x.keep0, x.keep1))
        })
        .collect();
    let (kept, choice) = cheapest(&b.g, Term::TorqueRegressor, candidates);
    (kept.exprs, choice)
}
