//! The derivation of a chain's symbolic model: each term in its exact forms, weighed, the cheapest kept.
//!
//! [`derive_in`] runs the phases in order, each adding to one graph, so that the graph's node ids, and the
//! generated code emitted in their order, are the same on every run: the chain and its state as variables
//! ([`Setting`]); M in each form, g and F ([`unfolded`]); the candidates of C and of the regressor's columns
//! ([`c_and_tau_candidates`]); the parameters whose columns are not zero ([`kept_columns`]); φ0 folded into
//! M, C, F and g and the cheapest C kept ([`folded_dynamics`]); the cheapest regressor
//! ([`chosen_regressor`]); the terms added since (the energies, inverse and forward dynamics, the centre of
//! mass, the links' frames); the base parameters; the sums gathered for evaluation ([`gathered`]); the
//! regressor at v = q̇; the links' frames through the slid body frames where shorter.

use std::collections::HashMap;

use super::kinematics::Kinematics;
use super::params::{Parameter, Parameters};
use super::select::{cheapest, cheapest_alongside, Candidate, Choice, Cost, Form, MassForm};
use super::spatial::{self, Builder};
use super::{
    articulated, christoffel, composite_coriolis, energy, factor, flux, forward, frames,
    mass_matrix, newton_euler, recursive, singular, torque_regressor, Formulation, Options,
    SymbolicModel, CHRISTOFFEL_MAX_DOF,
};
use crate::chain::Chain;
use crate::sym::{Expr, Graph, Var};
use crate::terms::{Term, TERMS};

/// Regressor columns of φ0, φ1 and φ2 (one `Vec` of n entries per parameter).
pub(super) struct Columns {
    pub(super) phi0: Vec<Vec<Expr>>,
    pub(super) phi1: Vec<Vec<Expr>>,
    pub(super) phi2: Vec<Vec<Expr>>,
}

impl Columns {
    /// The columns ∂τ/∂φ of τ, which is linear in φ.
    pub(super) fn of(b: &mut Builder, tau: &[Expr], params: &Parameters) -> Columns {
        let mut columns = |ps: &[Parameter]| -> Vec<Vec<Expr>> {
            ps.iter()
                .map(|p| tau.iter().map(|&t| b.g.diff(t, p.var)).collect())
                .collect()
        };
        Columns {
            phi0: columns(&params.phi0),
            phi1: columns(&params.phi1),
            phi2: columns(&params.phi2),
        }
    }

    /// Y0, Y1, Y2 row-major (n rows), of the kept columns, one after the other.
    pub(super) fn regressor(&self, n: usize, keep0: &[bool], keep1: &[bool]) -> Vec<Expr> {
        let row_major = |cols: &[Vec<Expr>], keep: &[bool]| -> Vec<Expr> {
            let kept: Vec<&Vec<Expr>> = cols
                .iter()
                .zip(keep)
                .filter(|(_, &k)| k)
                .map(|(c, _)| c)
                .collect();
            (0..n)
                .flat_map(|i| kept.iter().map(move |c| c[i]))
                .collect()
        };
        let mut y = row_major(&self.phi0, keep0);
        y.extend(row_major(&self.phi1, keep1));
        y.extend(row_major(&self.phi2, keep1));
        y
    }
}

/// The joint state as variables: q, q̇, v, a, one a joint.
pub(super) struct State {
    pub(super) q: Vec<Var>,
    pub(super) qd: Vec<Var>,
    pub(super) v: Vec<Var>,
    pub(super) a: Vec<Var>,
    pub(super) q_e: Vec<Expr>,
    pub(super) qd_e: Vec<Expr>,
    pub(super) v_e: Vec<Expr>,
    pub(super) a_e: Vec<Expr>,
}

impl State {
    fn new(b: &mut Builder, chain: &Chain) -> State {
        let mut vars = |prefix: &str| -> (Vec<Var>, Vec<Expr>) {
            chain
                .joints
                .iter()
                .map(|j| b.g.var(format!("{prefix}{}", j.name)))
                .unzip()
        };
        let (q, q_e) = vars("q:");
        let (qd, qd_e) = vars("qd:");
        let (v, v_e) = vars("v:");
        let (a, a_e) = vars("a:");
        State {
            q,
            qd,
            v,
            a,
            q_e,
            qd_e,
            v_e,
            a_e,
        }
    }

    /// Every state variable (what the nonzero-column test samples).
    fn all(&self) -> Vec<Var> {
        self.q
            .iter()
            .chain(&self.qd)
            .chain(&self.v)
            .chain(&self.a)
            .copied()
            .collect()
    }
}

/// φ0 folded into expressions by substitution, with one memo for the whole derivation's folds.
struct Fold {
    values: HashMap<Var, Expr>,
    memo: HashMap<Expr, Expr>,
}

impl Fold {
    fn new(b: &mut Builder, params: &Parameters) -> Fold {
        Fold {
            values: params.constant_values(b),
            memo: HashMap::new(),
        }
    }

    /// With the time-varying parameters that [`kept_columns`] drops (and their rates) taken as zero: a
    /// column below rounding at every draw but not structurally zero (an axis written `6.1e-17 0 1`, as
    /// xacro's `${cos(pi/2)}` prints it, tilts a vessel's `ixz` into M by 1e-17) leaves the parameter out
    /// of φ1 while M, C, F and g still read its variable, which no input would bind. Its effect is below
    /// rounding, as the test that dropped it found; the evaluator takes an unbound variable as 0 too.
    fn dropping(mut self, g: &mut Graph, params: &Parameters, keep1: &[bool]) -> Fold {
        for ((p1, p2), &kept) in params.phi1.iter().zip(&params.phi2).zip(keep1) {
            if !kept {
                self.values.insert(p1.var, g.zero());
                self.values.insert(p2.var, g.zero());
            }
        }
        self
    }

    fn apply(&mut self, g: &mut Graph, es: &[Expr]) -> Vec<Expr> {
        es.iter()
            .map(|&e| g.substitute(e, &self.values, &mut self.memo))
            .collect()
    }
}

/// The candidates of C and of the regressor that are derived from the Newton–Euler terms, the recursion and
/// (for short chains) the Christoffel symbols of each form of M; C's still hold φ0, the regressor's columns
/// are free of it.
pub(super) struct Candidates {
    pub(super) coriolis: Vec<(Form, Vec<Expr>)>,
    pub(super) columns: Vec<(Form, Columns)>,
}

/// Derives the symbolic model of a chain.
pub fn derive(chain: &Chain, options: &Options) -> SymbolicModel {
    derive_in(chain, None, options)
}

/// Derives the symbolic model of a chain, its dynamics (M, C, F, g, Q, the forward dynamics, the energies
/// and the centre of mass) in the body frames of `moved` where given (the same chain with frames slid along
/// the joints' axes, [`crate::slide`]), its regressors in `chain`'s, and each set of the links' frames in
/// whichever is shorter: the same functions of the same φ either way.
///
/// The phases run in this order, each adding to one graph: the order fixes the graph's node ids and so the
/// generated code, which the snapshots pin.
pub fn derive_in(chain: &Chain, moved: Option<&Chain>, options: &Options) -> SymbolicModel {
    let n = chain.joints.len();
    let mut b = Builder { g: Graph::new() };
    let s = Setting::new(&mut b, chain, moved, options);
    let mut forms = Vec::new();
    let u = unfolded(&mut b, &s, &mut forms);
    let (derived, jets) = c_and_tau_candidates(&mut b, &s, &u);
    let (keep0, keep1) = kept_columns(&b.g, &derived.columns[0].1, &s.state, &jets, &s.params.phi1);
    let mut fold = Fold::new(&mut b, &s.params).dropping(&mut b.g, &s.params, &keep1);
    let dynamics = folded_dynamics(&mut b, &mut fold, &s, &u, &derived.coriolis, &mut forms);
    let (phi, y_blocks) = chosen_regressor(&b.g, &s, &derived, (&keep0, &keep1), &mut forms);
    let kinetic = kinetic_energy(&mut b, &mut fold, &s, &dynamics.mass_matrix, &mut forms);
    let flux_force = flux::flux_force(&mut b, &jets, n);
    let tau = inverse_dynamics(&mut b, &s.state, &s.state.v_e, &dynamics, &flux_force);
    let (dchain, dparams, dkin) = s.dynamics();
    let later = Later {
        chain: dchain,
        written: (chain, &s.kin),
        options,
        state: &s.state,
        params: dparams,
        kin: dkin,
        mass_matrix: &dynamics.mass_matrix,
        flux_force: &flux_force,
        potential: u.potential,
    };
    let kinematic = kinematic_terms(&mut b, &mut fold, &mut forms, &later);
    let state = &s.state;
    let base = crate::base::base_parameters(
        &b.g,
        [&state.q, &state.qd, &state.v, &state.a],
        &y_blocks[0],
        &phi.0,
    );
    let outputs = [
        (Term::MassMatrix, vec![dynamics.mass_matrix.clone()]),
        (Term::Coriolis, vec![dynamics.coriolis.clone()]),
        (Term::MassRateTerm, vec![dynamics.mass_rate_term.clone()]),
        (Term::Gravity, vec![dynamics.gravity_term.clone()]),
        (Term::Regressor, y_blocks),
        (Term::KineticEnergy, vec![kinetic]),
        (Term::FluxForce, vec![flux_force.clone()]),
        (Term::InverseDynamics, vec![tau.clone()]),
        (Term::PotentialEnergy, vec![vec![kinematic.potential]]),
        (Term::CenterOfMass, kinematic.com),
        (Term::ForwardDynamics, kinematic.forward),
    ];
    let mut factor = factor::Factor::default();
    let (mut outputs, frames) = gathered(&mut b.g, &mut factor, outputs, &kinematic.frames);
    let torque = torque_regressor::Inputs {
        chain,
        options,
        state,
        params: &s.params,
        kin: &s.kin,
        m_forms: &u.m_forms,
        mass_rate: &u.mass_rate,
        gravity: &u.gravity,
        derived: &derived,
        jets: &jets,
        keep0: &keep0,
        keep1: &keep1,
        regressor: &outputs[&Term::Regressor].concat(),
    };
    let (torque_y, choice) = torque_regressor::derive(&mut b, &torque, &mut factor);
    forms.extend(choice);
    let sizes = (n, phi.0.len(), phi.1.len());
    outputs.insert(Term::TorqueRegressor, regressor_blocks(&torque_y, sizes));
    let (frames, frames_slid) = frames_either_way(&mut b, &s, &mut factor, frames);
    let (tau, inverse_dynamics_forms, choice) =
        inverse_dynamics_kept(&mut b, &mut fold, &s, &flux_force, tau);
    if choice.form == Form::RecursiveNewtonEuler {
        let gathered = factor.apply(&mut b.g, &tau);
        outputs.insert(Term::InverseDynamics, vec![gathered]);
    }
    forms.push(choice);
    let (torques, choice) = joint_torques(&mut b, &mut fold, &s, &flux_force, &dynamics);
    let gathered = factor.apply(&mut b.g, &torques);
    outputs.insert(Term::JointTorques, vec![gathered]);
    forms.push(choice);
    debug_assert!(TERMS.iter().all(|s| outputs.contains_key(&s.term)));
    let dynamics_chain = dchain.clone();
    SymbolicModel {
        robot: chain.robot.clone(),
        joints: chain.joints.iter().map(|j| j.name.clone()).collect(),
        joint_limits: chain.joints.iter().map(|j| j.limit).collect(),
        q: s.state.q,
        qd: s.state.qd,
        v: s.state.v,
        a: s.state.a,
        phi0: phi.0,
        phi1: phi.1,
        phi2: phi.2,
        phi0_all: s.params.phi0,
        gravity: options.gravity,
        outputs,
        frames,
        frames_slid,
        tau: kinematic.tau,
        massless_motions: kinematic.massless_motions,
        forms,
        mass_matrix_forms: u.m_forms,
        forward_dynamics_forms: kinematic.forward_forms,
        coriolis_forms: dynamics.coriolis_forms,
        inverse_dynamics_forms,
        mass_rate_forms: u.mass_rate_forms,
        base,
        chain: dynamics_chain,
        graph: b.g,
    }
}

/// What a derivation reads: the chain as written (where φ0 and the links' frames are stated) and, where
/// its dynamics are slid ([`crate::slide`]), the slid chain with its parameters and kinematics.
struct Setting<'a> {
    chain: &'a Chain,
    options: &'a Options,
    state: State,
    params: Parameters,
    kin: Kinematics,
    moved: Option<(&'a Chain, Parameters, Kinematics)>,
}

impl<'a> Setting<'a> {
    fn new(
        b: &mut Builder,
        chain: &'a Chain,
        moved: Option<&'a Chain>,
        options: &'a Options,
    ) -> Setting<'a> {
        let state = State::new(b, chain);
        let params = Parameters::new(b, chain);
        let kin = Kinematics::new(b, chain, &state.q_e);
        let moved = moved.map(|c| {
            let moved_params = params.moved(b, c);
            let moved_kin = Kinematics::new(b, c, &state.q_e);
            (c, moved_params, moved_kin)
        });
        Setting {
            chain,
            options,
            state,
            params,
            kin,
            moved,
        }
    }

    /// The chain, parameters and kinematics the dynamics are derived in.
    fn dynamics(&self) -> (&Chain, &Parameters, &Kinematics) {
        match &self.moved {
            None => (self.chain, &self.params, &self.kin),
            Some((c, p, k)) => (c, p, k),
        }
    }
}

/// M in each form, F and g as derived, φ0 not yet folded: what the candidates of C and τ are built from.
struct Unfolded {
    /// M by Jacobians, by composite rigid bodies, and sealed ([`MassForm::ALL`]).
    m_forms: Vec<Vec<Expr>>,
    /// The form of M kept.
    m_full: Vec<Expr>,
    /// F in the form kept, and every form weighed.
    mass_rate: Vec<Expr>,
    mass_rate_forms: Vec<(Form, Vec<Expr>)>,
    /// g in the form kept.
    gravity: Vec<Expr>,
    /// The gravity vector, and the potential energy V(q, φ0, φ1).
    grav: spatial::Vec3,
    potential: Expr,
}

/// M, g and F, each in the form with the fewest operations (M and g weighed with φ0 folded in).
fn unfolded(b: &mut Builder, s: &Setting<'_>, forms: &mut Vec<Choice>) -> Unfolded {
    let (dchain, dparams, dkin) = s.dynamics();
    let m_forms = mass_matrix_forms(b, s);
    let m_full = m_forms[cheapest_mass_matrix(b, s, &m_forms, forms)].clone();
    // g = ∂V/∂q or by the static recursion.
    let grav = b.cvec(s.options.gravity);
    let potential = energy::potential(b, &dparams.bodies, dkin, &grav);
    let (gravity, choice) = gravity(b, dchain, s.options, dparams, &s.state, potential, &m_full);
    forms.push(choice);
    let (mass_rate, mass_rate_forms) = mass_rate_term(b, s, &m_forms, forms);
    Unfolded {
        m_forms,
        m_full,
        mass_rate,
        mass_rate_forms,
        gravity,
        grav,
        potential,
    }
}

/// M by Jacobians, by composite rigid bodies, and by composite rigid bodies sealed, in the dynamics' frames.
fn mass_matrix_forms(b: &mut Builder, s: &Setting<'_>) -> Vec<Vec<Expr>> {
    let (dchain, dparams, dkin) = s.dynamics();
    let links = recursive::links(b, dchain, &s.state.q_e);
    vec![
        mass_matrix::jacobians(b, &dparams.bodies, dkin),
        mass_matrix::composite(b, &links, &dparams.bodies, false),
        mass_matrix::composite(b, &links, &dparams.bodies, true),
    ]
}

/// The index of the form of M with the fewest operations once φ0 is folded in.
fn cheapest_mass_matrix(
    b: &mut Builder,
    s: &Setting<'_>,
    m_forms: &[Vec<Expr>],
    forms: &mut Vec<Choice>,
) -> usize {
    let mut fold = Fold::new(b, &s.params);
    let candidates = MassForm::ALL
        .iter()
        .zip(m_forms)
        .map(|(&f, m)| Candidate::new(Form::Mass(f), fold.apply(&mut b.g, m)))
        .collect();
    let (kept, choice) = cheapest(&b.g, Term::MassMatrix, candidates);
    forms.push(choice);
    MassForm::ALL
        .iter()
        .position(|&f| Form::Mass(f) == kept.form)
        .expect("a form of M")
}

/// F from whichever form of M gives the cheaper F (F holds no φ0), over the elements whose matter joins and
/// leaves at rest, or as M of the bodies' rates; with every form weighed.
fn mass_rate_term(
    b: &mut Builder,
    s: &Setting<'_>,
    m_forms: &[Vec<Expr>],
    forms: &mut Vec<Choice>,
) -> (Vec<Expr>, Vec<(Form, Vec<Expr>)>) {
    let (dchain, dparams, _) = s.dynamics();
    let (at_rest1, at_rest2) = s.params.at_rest_pairs();
    let mut candidates: Vec<Candidate> = MassForm::ALL
        .iter()
        .zip(m_forms)
        .map(|(&f, m)| {
            let exprs = mass_matrix::mass_rate_term(b, m, &at_rest1, &at_rest2);
            Candidate::new(Form::MassRate(f), exprs)
        })
        .collect();
    // F = Σ_b J_bᵀ İ_b J_b is M of the bodies' rates: one composite recursion, where ∂M/∂φ1ᵢ φ2ᵢ repeats
    // M's for every φ1ᵢ.
    let rates = dparams.rates(b);
    let links = recursive::links(b, dchain, &s.state.q_e);
    let exprs = mass_matrix::composite(b, &links, &rates, true);
    candidates.push(Candidate::new(Form::RatesComposite, exprs));
    let weighed = candidates
        .iter()
        .map(|c| (c.form, c.exprs.clone()))
        .collect();
    let (kept, choice) = cheapest(&b.g, Term::MassRateTerm, candidates);
    forms.push(choice);
    (kept.exprs, weighed)
}

/// C's candidates in the dynamics' frames and the regressor's columns in the file's, each jet's thrust
/// taken from its rate's column; and the jets.
fn c_and_tau_candidates(
    b: &mut Builder,
    s: &Setting<'_>,
    u: &Unfolded,
) -> (Candidates, Vec<flux::Jet>) {
    let (dchain, dparams, dkin) = s.dynamics();
    let mut derived = candidates_of_c_and_tau(b, (dchain, dparams, dkin), s, u);
    if s.moved.is_some() {
        // The regressor in the file's frames, where φ0 is stated: its columns are the slid bodies'
        // combined otherwise.
        let written = candidates_of_c_and_tau(b, (s.chain, &s.params, &s.kin), s, u);
        derived.columns = written.columns;
    }
    // The jets' thrust Q, linear in φ2: M a + C v + F v + g − Q = Y φ, so each jet's ṁ column of Y2 loses
    // its thrust per unit ṁ. Nothing is built for a robot without jets.
    let jets = flux::jets(b, dchain, dparams, dkin);
    for (_, columns) in &mut derived.columns {
        subtract_thrust(b, columns, &jets, &s.params);
    }
    (derived, jets)
}

/// Which parameters of φ0 and of φ1 (and φ2) to keep: those whose column is not zero, structurally or
/// (trigonometric identities the graph does not apply) to 1e-13 of the block's largest at every one of
/// twelve random states (so a column of 1e-17 from an axis written `6.1e-17 0 1` is dropped too: what a
/// dropped φ1 contributed leaves every term with it, [`Fold::dropping`]).
/// Any form's columns serve (they are equal as functions). A time-varying mass is kept whatever its column:
/// the centre of mass reads every mass (and V every mass off a vertical axis), so a mass on the axis of a
/// joint that turns about gravity's direction (a vessel on a turret), which moves neither M nor g, is
/// still an input of `center_of_mass` and `potential_energy`.
fn kept_columns(
    g: &Graph,
    columns: &Columns,
    state: &State,
    jets: &[flux::Jet],
    phi1: &[Parameter],
) -> (Vec<bool>, Vec<bool>) {
    let keep0 = nonzero_columns(g, &columns.phi0, &state.all());
    let mut keep1 = nonzero_columns(g, &columns.phi1, &state.all());
    for (k, p) in keep1.iter_mut().zip(phi1) {
        *k |= p.field() == "m";
    }
    if !jets.is_empty() {
        // A jet's mass may not enter M (a point mass on a joint axis) and still push through its rate.
        let thrust = nonzero_columns(g, &columns.phi2, &state.all());
        for (k, t) in keep1.iter_mut().zip(thrust) {
            *k |= t;
        }
    }
    (keep0, keep1)
}

/// M, C, F and g with φ0 folded in, C in the form with the fewest operations beside the others.
struct Folded {
    mass_matrix: Vec<Expr>,
    coriolis: Vec<Expr>,
    mass_rate_term: Vec<Expr>,
    gravity_term: Vec<Expr>,
    /// Every form of C weighed.
    coriolis_forms: Vec<(Form, Vec<Expr>)>,
}

/// Folds the constant parameters into M, C, F and g (in this order: the folds add to the graph), and keeps
/// the cheapest C the formulation admits.
fn folded_dynamics(
    b: &mut Builder,
    fold: &mut Fold,
    s: &Setting<'_>,
    u: &Unfolded,
    coriolis_candidates: &[(Form, Vec<Expr>)],
    forms: &mut Vec<Choice>,
) -> Folded {
    let mass_matrix = fold.apply(&mut b.g, &u.m_full);
    let mut coriolis = Vec::with_capacity(coriolis_candidates.len());
    coriolis.push({
        let (form, c) = &coriolis_candidates[0];
        Candidate::new(*form, fold.apply(&mut b.g, c))
    });
    let mass_rate_term = fold.apply(&mut b.g, &u.mass_rate);
    let gravity_term = fold.apply(&mut b.g, &u.gravity);
    for (form, c) in &coriolis_candidates[1..] {
        coriolis.push(Candidate::new(*form, fold.apply(&mut b.g, c)));
    }
    coriolis.retain(|c| s.options.formulation.admits(c.form));
    let coriolis_forms = coriolis.iter().map(|c| (c.form, c.exprs.clone())).collect();
    let alongside: Vec<Expr> = [&mass_matrix, &mass_rate_term, &gravity_term]
        .into_iter()
        .flatten()
        .copied()
        .collect();
    let alongside = Some(("M, F and g", alongside.as_slice()));
    let (coriolis, choice) = cheapest_alongside(&b.g, Term::Coriolis, coriolis, alongside);
    forms.push(choice);
    Folded {
        mass_matrix,
        coriolis: coriolis.exprs,
        mass_rate_term,
        gravity_term,
        coriolis_forms,
    }
}

/// The kept φ0, φ1, φ2 and the regressor's blocks Y0, Y1, Y2 (row-major) in the form with the fewest
/// operations the formulation admits.
fn chosen_regressor(
    g: &Graph,
    s: &Setting<'_>,
    derived: &Candidates,
    (keep0, keep1): (&[bool], &[bool]),
    forms: &mut Vec<Choice>,
) -> (PhiSets, Vec<Vec<Expr>>) {
    let n = s.chain.joints.len();
    let regressor = derived
        .columns
        .iter()
        .filter(|(form, _)| s.options.formulation.admits(*form))
        .map(|(form, cols)| Candidate::new(*form, cols.regressor(n, keep0, keep1)))
        .collect();
    let (regressor, choice) = cheapest(g, Term::Regressor, regressor);
    forms.push(choice);
    let pick = |ps: &[Parameter], keep: &[bool]| -> Vec<Parameter> {
        ps.iter()
            .zip(keep)
            .filter(|(_, &k)| k)
            .map(|(p, _)| p.clone())
            .collect()
    };
    let params = &s.params;
    let phi = (
        pick(&params.phi0, keep0),
        pick(&params.phi1, keep1),
        pick(&params.phi2, keep1),
    );
    let sizes = (n, phi.0.len(), phi.1.len());
    let blocks = regressor_blocks(&regressor.exprs, sizes);
    (phi, blocks)
}

/// The kept φ0, φ1 and φ2.
type PhiSets = (Vec<Parameter>, Vec<Parameter>, Vec<Parameter>);

/// Y0, Y1, Y2 of a regressor given as one row-major sequence, for `(n, p0, p1)` = (joints, φ0, φ1).
fn regressor_blocks(y: &[Expr], (n, p0, p1): (usize, usize, usize)) -> Vec<Vec<Expr>> {
    vec![
        y[..n * p0].to_vec(),
        y[n * p0..n * (p0 + p1)].to_vec(),
        y[n * (p0 + p1)..].to_vec(),
    ]
}

/// T by the body twists or as ½ q̇ᵀ M q̇, whichever has fewer operations: the first of the terms added
/// since, derived from the others so that the graph of the earlier ones (and the code generated from it)
/// does not change.
fn kinetic_energy(
    b: &mut Builder,
    fold: &mut Fold,
    s: &Setting<'_>,
    mass_matrix: &[Expr],
    forms: &mut Vec<Choice>,
) -> Vec<Expr> {
    let (dchain, dparams, _) = s.dynamics();
    let links = recursive::links(b, dchain, &s.state.q_e);
    let twists = recursive::kinetic_energy(b, &links, &dparams.bodies, &s.state.qd_e);
    let twists = fold.apply(&mut b.g, &[twists]);
    let quadratic = energy::kinetic(b, mass_matrix, &s.state.qd_e);
    let candidates = vec![
        Candidate::new(Form::QuadraticForm, vec![quadratic]),
        Candidate::new(Form::BodyTwists, twists),
    ];
    let (kept, choice) = cheapest(&b.g, Term::KineticEnergy, candidates);
    forms.push(choice);
    kept.exprs
}

/// M a + C v + F v + g − Q (2.44), from the folded terms, at the reference velocity `v` (the state's v, or
/// q̇ for the joint torques).
fn inverse_dynamics(
    b: &mut Builder,
    state: &State,
    v: &[Expr],
    d: &Folded,
    flux_force: &[Expr],
) -> Vec<Expr> {
    let (m, c, f, g) = (
        &d.mass_matrix,
        &d.coriolis,
        &d.mass_rate_term,
        &d.gravity_term,
    );
    let tau = christoffel::torque(&mut b.g, m, c, f, g, &state.a_e, v);
    less_thrust(&mut b.g, tau, flux_force)
}

/// The same by the recursive Newton–Euler algorithm in the polar form at the reference velocity `v`, φ0
/// folded in (with v = q̇ the graph holds its two velocity recursions as one, rnea's).
fn inverse_dynamics_by_recursion(
    b: &mut Builder,
    fold: &mut Fold,
    s: &Setting<'_>,
    v: &[Expr],
    flux_force: &[Expr],
) -> Vec<Expr> {
    let (dchain, dparams, _) = s.dynamics();
    let links = recursive::links(b, dchain, &s.state.q_e);
    let rates = dparams.rates(b);
    let (qd, a) = (&s.state.qd_e, &s.state.a_e);
    let gravity = s.options.gravity;
    let rec = recursive::inverse_dynamics(b, &links, &dparams.bodies, &rates, qd, v, a, gravity);
    let rec = fold.apply(&mut b.g, &rec);
    less_thrust(&mut b.g, rec, flux_force)
}

/// τ − Q, entry by entry: M a + C v + F v + g = τ + Q with the jets' thrust Q.
fn less_thrust(g: &mut Graph, tau: Vec<Expr>, flux_force: &[Expr]) -> Vec<Expr> {
    tau.into_iter()
        .zip(flux_force)
        .map(|(t, &q)| g.sub(t, q))
        .collect()
}

/// τ = M a + C v + F v + g − Q from the folded terms (`by_terms`) or by the recursive Newton–Euler
/// algorithm in the polar form with φ0 folded in (O(n)), whichever has fewer
/// operations, both forms, and the choice. Derived after every other term, so that their code does not
/// change.
#[allow(clippy::type_complexity)]
fn inverse_dynamics_kept(
    b: &mut Builder,
    fold: &mut Fold,
    s: &Setting<'_>,
    flux_force: &[Expr],
    by_terms: Vec<Expr>,
) -> (Vec<Expr>, Vec<(Form, Vec<Expr>)>, Choice) {
    let rec = inverse_dynamics_by_recursion(b, fold, s, &s.state.v_e, flux_force);
    let candidates = vec![
        Candidate::new(Form::Combination, by_terms),
        Candidate::new(Form::RecursiveNewtonEuler, rec),
    ];
    let weighed = candidates
        .iter()
        .map(|c| (c.form, c.exprs.clone()))
        .collect();
    let (kept, choice) = cheapest(&b.g, Term::InverseDynamics, candidates);
    (kept.exprs, weighed, choice)
}

/// τ = M q̈ + C q̇ + F q̇ + g − Q, the inverse dynamics at v = q̇: from the folded terms or by the recursive
/// Newton–Euler algorithm with v = q̇, whose two velocity recursions the graph then holds as one (rnea's),
/// whichever has fewer operations; derived last.
fn joint_torques(
    b: &mut Builder,
    fold: &mut Fold,
    s: &Setting<'_>,
    flux_force: &[Expr],
    d: &Folded,
) -> (Vec<Expr>, Choice) {
    let qd = &s.state.qd_e;
    let rec = inverse_dynamics_by_recursion(b, fold, s, qd, flux_force);
    let by_terms = inverse_dynamics(b, &s.state, qd, d, flux_force);
    let candidates = vec![
        Candidate::new(Form::Combination, by_terms),
        Candidate::new(Form::RecursiveNewtonEuler, rec),
    ];
    let (kept, choice) = cheapest(&b.g, Term::JointTorques, candidates);
    (kept.exprs, choice)
}

/// Sums gathered for evaluation, once nothing more is derived from them (each candidate near the cheapest
/// was weighed so, on a copy of the graph); in the order given, so that the graph grows the same way on
/// every run, and the frames' kinematics last, so that the terms' code does not depend on them.
fn gathered<const K: usize>(
    g: &mut Graph,
    factor: &mut factor::Factor,
    outputs: [(Term, Vec<Vec<Expr>>); K],
    frames: &[frames::FrameExprs],
) -> (HashMap<Term, Vec<Vec<Expr>>>, Vec<frames::FrameExprs>) {
    let outputs = outputs
        .into_iter()
        .map(|(term, blocks)| {
            let blocks = blocks.iter().map(|es| factor.apply(g, es)).collect();
            (term, blocks)
        })
        .collect();
    let frames = frames
        .iter()
        .map(|f| f.map(|es| factor.apply(g, es)))
        .collect();
    (outputs, frames)
}

/// The links' frames as derived in the file's body frames and, where the dynamics are slid, through the
/// slid ones too, each set kept where it is shorter (the frames are the same; their expressions are not).
/// Last, so that nothing before depends on them.
fn frames_either_way(
    b: &mut Builder,
    s: &Setting<'_>,
    factor: &mut factor::Factor,
    frames: Vec<frames::FrameExprs>,
) -> (Vec<frames::FrameExprs>, Vec<(&'static str, usize, usize)>) {
    match &s.moved {
        None => (frames, Vec::new()),
        Some((dchain, _, dkin)) => {
            let slid: Vec<frames::FrameExprs> = frames::frames(b, dchain, dkin, &s.state.qd_e)
                .iter()
                .map(|f| f.map(|es| factor.apply(&mut b.g, es)))
                .collect();
            frames::shorter_sets(&b.g, frames, slid)
        }
    }
}

/// What the terms derived after the dynamics need of it.
struct Later<'a> {
    /// The chain in the dynamics' frames (slid, [`crate::slide`], or as written).
    chain: &'a Chain,
    /// The chain as written and its kinematics, which the links' frames are derived in first (those
    /// through the slid frames are derived last and taken where shorter, [`frames::shorter_sets`]).
    written: (&'a Chain, &'a Kinematics),
    options: &'a Options,
    state: &'a State,
    params: &'a Parameters,
    kin: &'a Kinematics,
    /// M, φ0 folded, in its chosen form.
    mass_matrix: &'a [Expr],
    flux_force: &'a [Expr],
    /// V(q, φ0, φ1).
    potential: Expr,
}

/// The kinematic terms, φ0 folded.
struct KinematicTerms {
    frames: Vec<frames::FrameExprs>,
    potential: Expr,
    com: Vec<Vec<Expr>>,
    forward: Vec<Vec<Expr>>,
    forward_forms: Vec<(Form, Vec<Expr>)>,
    tau: Vec<Var>,
    massless_motions: Vec<singular::MasslessMotion>,
}

/// The frames of every link, the centre of mass, the potential energy and forward dynamics: derived after
/// every other term, so that the graph of those (and the code generated from it) does not change.
fn kinematic_terms(
    b: &mut Builder,
    fold: &mut Fold,
    forms: &mut Vec<Choice>,
    d: &Later<'_>,
) -> KinematicTerms {
    let frames = frames::frames(b, d.written.0, d.written.1, &d.state.qd_e);
    let potential = fold.apply(&mut b.g, &[d.potential])[0];
    let com = center_of_mass(b, fold, forms, d);
    let massless_motions =
        singular::massless_motions(&b.g, d.chain, d.mass_matrix, &d.state.q, &d.params.phi1);
    let massless = !massless_motions.is_empty();
    let (tau, forward, forward_forms) = forward_dynamics(b, fold, forms, d, massless);
    KinematicTerms {
        frames,
        potential,
        com,
        forward,
        forward_forms,
        tau,
        massless_motions,
    }
}

/// The centre of mass and its Jacobian, differentiated or by subtree sums, whichever has fewer operations.
fn center_of_mass(
    b: &mut Builder,
    fold: &mut Fold,
    forms: &mut Vec<Choice>,
    d: &Later<'_>,
) -> Vec<Vec<Expr>> {
    let forms_of_com = frames::center_of_mass(b, d.chain, &d.params.bodies, d.kin, &d.state.q);
    let candidates = [Form::Differentiated, Form::SubtreeSums]
        .into_iter()
        .zip(forms_of_com)
        .map(|(form, c)| Candidate::new(form, fold.apply(&mut b.g, &c)))
        .collect();
    let (kept, choice) = cheapest(&b.g, Term::CenterOfMass, candidates);
    forms.push(choice);
    vec![kept.exprs[..3].to_vec(), kept.exprs[3..].to_vec()]
}

/// q̈ = M⁻¹ (τ + Q − h), with h = C q̇ + F q̇ + g the regressor's recursion at v = q̇, a = 0, by the LDLᵀ of
/// M or by articulated bodies, whichever has fewer operations, with its pivots (all positive exactly when M
/// is positive definite); and τ's variables, and every form weighed. Where a joint or a combination of
/// joints moves no mass (`massless`, [`mod@singular`]), q̈ has no solution and the form kept is
/// [`Form::Singular`].
#[allow(clippy::type_complexity)]
fn forward_dynamics(
    b: &mut Builder,
    fold: &mut Fold,
    forms: &mut Vec<Choice>,
    d: &Later<'_>,
    massless: bool,
) -> (Vec<Var>, Vec<Vec<Expr>>, Vec<(Form, Vec<Expr>)>) {
    let (tau, tau_e): (Vec<Var>, Vec<Expr>) = d
        .chain
        .joints
        .iter()
        .map(|j| b.g.var(format!("tau:{}", j.name)))
        .unzip();
    let n = tau.len();
    let links = recursive::links(b, d.chain, &d.state.q_e);
    let rates = d.params.rates(b);
    let zero = vec![b.g.zero(); n];
    let (qd, bodies, gravity) = (&d.state.qd_e, &d.params.bodies, d.options.gravity);
    let bias = recursive::regressor_torque(b, &links, bodies, &rates, qd, qd, &zero, gravity);
    let bias = fold.apply(&mut b.g, &bias);
    let rhs: Vec<Expr> = (0..n)
        .map(|i| {
            let pushed = b.g.add(tau_e[i], d.flux_force[i]);
            b.g.sub(pushed, bias[i])
        })
        .collect();
    let (qdd, pivots) = forward::ldlt_solve(b, d.mass_matrix, &rhs);
    let drive: Vec<Expr> = (0..n).map(|i| b.g.add(tau_e[i], d.flux_force[i])).collect();
    let aba = articulated::forward_dynamics(b, &links, bodies, &rates, qd, &drive, gravity);
    let aba = fold.apply(&mut b.g, &[aba.0, aba.1].concat());
    let candidates = vec![
        Candidate::new(Form::Ldlt, [qdd, pivots].concat()),
        Candidate::new(Form::ArticulatedBodies, aba),
    ];
    let forward_forms = candidates
        .iter()
        .map(|c| (c.form, c.exprs.clone()))
        .collect();
    let (kept, choice) = cheapest(&b.g, Term::ForwardDynamics, candidates);
    let (kept, choice) = if d.chain.joints_moving_no_mass().is_empty() && !massless {
        (kept.exprs, choice)
    } else {
        singular(&mut b.g, n, choice)
    };
    forms.push(choice);
    let forward = vec![kept[..n].to_vec(), kept[n..].to_vec()];
    (tau, forward, forward_forms)
}

/// Forward dynamics where a joint moves no mass: M's row and column of it are zero at every state, so q̈
/// has no solution and every form's pivot of that joint is zero; rather than compute the others to find
/// it, q̈ is zero and every pivot too, which the emitter writes as `None` (the Gen3 lite's source computed
/// 1658 operations of LDLᵀ to return `None`: dead code that LLVM drops in a release build, but which the
/// compiler and a debug build pay for; 3,939 of its 26,528 lines). The forms weighed stay in the header.
fn singular(g: &mut Graph, n: usize, weighed: Choice) -> (Vec<Expr>, Choice) {
    let mut costs = weighed.costs;
    costs.push((Form::Singular, Cost::Gathered(0)));
    let choice = Choice {
        form: Form::Singular,
        costs,
        ..weighed
    };
    (vec![g.zero(); 2 * n], choice)
}

/// C (with φ0) and the regressor's columns in every form the formulation may weigh: Newton–Euler first, then
/// the recursion, C by composite bodies, then the Christoffel symbols of each form of M, with
/// τ = M a + C v + F v + g built from that M, the (unfolded) F and g. The forms that cost more than O(n²)
/// (all but the recursion's τ and composite bodies' C) are derived for chains of at most
/// [`CHRISTOFFEL_MAX_DOF`] joints, or when asked for.
fn candidates_of_c_and_tau(
    b: &mut Builder,
    (chain, params, kin): (&Chain, &Parameters, &Kinematics),
    s: &Setting<'_>,
    u: &Unfolded,
) -> Candidates {
    let n = chain.joints.len();
    let formulation = s.options.formulation;
    let rates = params.rates(b);
    let mut candidates = Candidates {
        coriolis: Vec::new(),
        columns: Vec::new(),
    };
    // The expanded Newton–Euler form costs O(n³) (C) and O(n⁴) (τ's columns) to derive and never wins
    // past a few joints (the Panda's C: 10,026 against the recursion's 8,136 operations): it is derived
    // up to CHRISTOFFEL_MAX_DOF joints, or when asked for.
    if formulation == Formulation::NewtonEuler || n <= CHRISTOFFEL_MAX_DOF {
        let (qd, v, a) = (&s.state.qd_e, &s.state.v_e, &s.state.a_e);
        let (c_ne, tau_ne) =
            newton_euler::coriolis_and_torque(b, &params.bodies, &rates, kin, qd, v, a, &u.grav);
        candidates.coriolis.push((Form::NewtonEuler, c_ne));
        let columns = Columns::of(b, &tau_ne, params);
        candidates.columns.push((Form::NewtonEuler, columns));
    }
    recursions(b, &mut candidates, (chain, params), &rates, s);
    let christoffel = match formulation {
        Formulation::NewtonEuler | Formulation::Recursive => false,
        Formulation::Auto => n <= CHRISTOFFEL_MAX_DOF,
        Formulation::Christoffel => true,
    };
    if christoffel {
        christoffel_symbols(b, &mut candidates, params, &s.state, u);
    }
    candidates
}

/// The recursion's τ (its columns) and, for short chains, its C; C by composite bodies.
fn recursions(
    b: &mut Builder,
    candidates: &mut Candidates,
    (chain, params): (&Chain, &Parameters),
    rates: &[spatial::BodyParams],
    s: &Setting<'_>,
) {
    let n = chain.joints.len();
    let state = &s.state;
    let links = recursive::links(b, chain, &state.q_e);
    let (qd, v, a) = (&state.qd_e, &state.v_e, &state.a_e);
    let bodies = &params.bodies;
    let gravity = s.options.gravity;
    let tau_rec = recursive::regressor_torque(b, &links, bodies, rates, qd, v, a, gravity);
    candidates
        .columns
        .push((Form::Recursion, Columns::of(b, &tau_rec, params)));
    // The recursion's C is O(n³) and lost to composite bodies' O(n²) on every arm and chain measured
    // (BENCHMARKS.md §4): it is derived up to CHRISTOFFEL_MAX_DOF joints, or when asked for.
    if s.options.formulation == Formulation::Recursive || n <= CHRISTOFFEL_MAX_DOF {
        let c_rec = recursive::coriolis(b, &links, bodies, qd);
        candidates.coriolis.push((Form::Recursion, c_rec));
    }
    let c_comp = composite_coriolis::coriolis(b, &links, bodies, qd);
    candidates.coriolis.push((Form::CompositeBodies, c_comp));
}

/// C from the Christoffel symbols of each form of M, and τ = M a + C v + F v + g built from that M and the
/// (unfolded) F and g.
fn christoffel_symbols(
    b: &mut Builder,
    candidates: &mut Candidates,
    params: &Parameters,
    state: &State,
    u: &Unfolded,
) {
    for (&f, m) in MassForm::ALL.iter().zip(&u.m_forms) {
        let c = christoffel::coriolis(&mut b.g, m, &state.q, &state.qd);
        let (fv, g) = (&u.mass_rate, &u.gravity);
        let tau = christoffel::torque(&mut b.g, m, &c, fv, g, &state.a_e, &state.v_e);
        candidates
            .columns
            .push((Form::Christoffel(f), Columns::of(b, &tau, params)));
        candidates.coriolis.push((Form::Christoffel(f), c));
    }
}

/// g(q, φ) in the form `options.formulation` asks for (the Christoffel form's ∂V/∂q of (2.24), the
/// recursions' static recursion) or, in [`Formulation::Auto`], the one with fewer operations once φ0 is
/// folded, alone plus those it adds to M beside which `terms()` evaluates it (the static recursion on every
/// arm of `tests/fixtures/reference/` but the UR5 and UR10: the Panda's 89 operations against 174, the
/// Gen3's 173 against 745). The forms are weighed on a copy of the graph and only the one kept is built in
/// it: the other's nodes would come before those of every later term and reorder their code. The kept
/// recursion's nodes that M shares still move M's code (the Z1's M executed 1.0 % more instructions, its
/// `terms()` 2.7 % more in 5 % fewer lines, against g 3 % and C 0.7 % fewer; BENCHMARKS.md §1).
fn gravity(
    b: &mut Builder,
    chain: &Chain,
    options: &Options,
    params: &Parameters,
    state: &State,
    potential: Expr,
    mass_matrix: &[Expr],
) -> (Vec<Expr>, Choice) {
    let build = |b: &mut Builder, form: Form| match form {
        Form::Potential => energy::gravity(b, potential, &state.q),
        _ => {
            let links = recursive::links(b, chain, &state.q_e);
            recursive::gravity(b, &links, &params.bodies, options.gravity)
        }
    };
    let admitted: &[Form] = match options.formulation {
        Formulation::Auto => &[Form::Potential, Form::StaticRecursion],
        Formulation::Christoffel => &[Form::Potential],
        Formulation::NewtonEuler | Formulation::Recursive => &[Form::StaticRecursion],
    };
    let mut trial = Builder { g: b.g.clone() };
    let mut fold = Fold::new(&mut trial, params);
    let mass_matrix = fold.apply(&mut trial.g, mass_matrix);
    let candidates = admitted
        .iter()
        .map(|&form| {
            let g = build(&mut trial, form);
            Candidate::new(form, fold.apply(&mut trial.g, &g))
        })
        .collect();
    let alongside = Some(("M", mass_matrix.as_slice()));
    let (kept, choice) = cheapest_alongside(&trial.g, Term::Gravity, candidates, alongside);
    (build(b, kept.form), choice)
}

/// Each jet's thrust per unit ṁ taken from its rate's column of Y2: M a + C v + F v + g − Q = Y φ with Q
/// linear in φ2.
pub(super) fn subtract_thrust(
    b: &mut Builder,
    columns: &mut Columns,
    jets: &[flux::Jet],
    params: &Parameters,
) {
    for jet in jets {
        let k = params
            .phi2
            .iter()
            .position(|p| p.var == jet.rate)
            .expect("a jet's rate is a φ2");
        for (y, &u) in columns.phi2[k].iter_mut().zip(&jet.unit) {
            *y = b.g.sub(*y, u);
        }
    }
}

fn nonzero_columns(g: &Graph, cols: &[Vec<Expr>], state: &[Var]) -> Vec<bool> {
    const SAMPLES: usize = 12;
    let mut keep: Vec<bool> = cols
        .iter()
        .map(|c| c.iter().any(|&e| !g.is_zero(e)))
        .collect();
    let outputs: Vec<Expr> = cols.iter().flatten().copied().collect();
    if outputs.is_empty() {
        return keep;
    }
    let tape = g.tape(&outputs);
    let mut rng = crate::SplitMix64::new(0x7664_796e);
    let mut max_abs = vec![0.0f64; cols.len()];
    let mut vars = vec![0.0; g.var_count()];
    for _ in 0..SAMPLES {
        for &v in state {
            vars[v.0 as usize] = rng.uniform(-2.0, 2.0);
        }
        let out = tape.eval(&vars);
        let mut k = 0;
        for (c, col) in cols.iter().enumerate() {
            for _ in col {
                max_abs[c] = max_abs[c].max(out[k].abs());
                k += 1;
            }
        }
    }
    let scale = max_abs.iter().copied().fold(0.0, f64::max);
    for (c, m) in max_abs.iter().enumerate() {
        if *m <= 1e-13 * scale {
            keep[c] = false;
        }
    }
    keep
}
