//! The symbolic model: the Lagrangian dynamics of a serial chain with time-varying masses (chapter 2).
//!
//! Each body's inertial parameters are linear expressions in symbolic parameters (`params`): its 10
//! constant standard parameters (φ0 candidates) plus the masses and inertias of its annotated elements (φ1).
//! From the chain's `kinematics` the kinetic energy gives M(q, φ) (2.22) (`mass_matrix`), the potential
//! energy gives g = ∂V/∂q (2.24) (`energy`), the Christoffel symbols of the first kind give C (2.35) from
//! ∂M/∂q at fixed φ (`christoffel`), and F = Σ ∂M/∂φ1ᵢ φ2ᵢ (2.43). Because everything is linear in φ, the
//! regressor columns are exact derivatives of τ = M a + C v + F v + g by each parameter (3.7).
//!
//! Every term is derived in several exact forms — M by Jacobians or composite rigid bodies; C and τ by the
//! literal Christoffel symbols, by body-frame Newton–Euler terms (`newton_euler`), by an unrolled
//! recursion (`recursive`), C also by composite bodies (`composite_coriolis`) — and [`select`] keeps the
//! one with the fewest operations, recording the choice.
//! The terms delivered are the rows of [`crate::terms`].

mod articulated;
mod christoffel;
mod composite_coriolis;
mod energy;
mod factor;
mod flux;
mod forward;
pub(crate) mod frames;
mod kinematics;
mod mass_matrix;
mod newton_euler;
mod params;
mod recursive;
pub mod select;
mod spatial;
mod torque_regressor;

use std::collections::HashMap;

use crate::base::BaseParameters;
use crate::chain::Chain;
use crate::sym::{Expr, Graph, OpCount, Var};
use crate::terms::{Emit, Input, Sizes, Term, TERMS};
use kinematics::Kinematics;
use params::Parameters;
pub use params::{Parameter, INERTIA_FIELDS};
use select::{cheapest, cheapest_alongside, Candidate, Choice, Cost, Form, MassForm};
use spatial::Builder;

pub use christoffel::coriolis as christoffel_coriolis;

/// Options of a derivation. Non-exhaustive, so that an option added later is not a breaking change: build
/// one from [`Options::default`] and the `with_*` methods.
///
/// ```
/// use tvdyn_codegen::{Formulation, Options};
/// let options = Options::default()
///     .with_gravity([0.0, 0.0, -1.62])
///     .with_snap_angles(1e-4);
/// assert_eq!((options.gravity[2], options.snap_angles), (-1.62, 1e-4));
/// assert_eq!(options.formulation, Formulation::Auto);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub struct Options {
    /// Gravity in the root frame, m/s².
    pub gravity: [f64; 3],
    /// How C and the regressor are formed.
    pub formulation: Formulation,
    /// `<origin rpy>` angles within this many radians of a multiple of π/2 are taken as that multiple
    /// ([`crate::snap`]); the default, [`crate::snap::DEFAULT`] = 1e-9 rad, changes nothing. [`crate::load`]
    /// refuses a value outside [`crate::snap::check_tolerance`]'s range, as the derive and the CLI do.
    pub snap_angles: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            gravity: [0.0, 0.0, -9.81],
            formulation: Formulation::Auto,
            snap_angles: crate::snap::DEFAULT,
        }
    }
}

impl Options {
    /// With gravity `g` in the root frame, m/s².
    pub fn with_gravity(self, g: [f64; 3]) -> Self {
        Options { gravity: g, ..self }
    }
    /// With C and the regressor formed as `formulation` says.
    pub fn with_formulation(self, formulation: Formulation) -> Self {
        Options {
            formulation,
            ..self
        }
    }
    /// With angles within `tolerance` rad of a multiple of π/2 taken as that multiple ([`crate::snap`]).
    pub fn with_snap_angles(self, tolerance: f64) -> Self {
        Options {
            snap_angles: tolerance,
            ..self
        }
    }
}

/// Exact forms of C and of the regressor's τ, equal as functions (tested), different in cost.
/// Non-exhaustive: a form may be added.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Formulation {
    /// The literal Christoffel symbols of (2.35), differentiating M: compact for short chains (the NSK
    /// arm's C is the thesis' four terms), but its cost grows like n⁵.
    Christoffel,
    /// The body-frame Newton–Euler form with expanded body Jacobians, O(n³).
    NewtonEuler,
    /// C and the regressor's τ by the unrolled recursions of `recursive`, O(n³) and O(n²).
    Recursive,
    /// Whichever is cheapest, term by term, C also by composite bodies (O(n²),
    /// `composite_coriolis`); Christoffel, Newton–Euler and the recursion's C are tried up to
    /// [`CHRISTOFFEL_MAX_DOF`] joints.
    Auto,
}

impl Formulation {
    /// Whether this formulation weighs a candidate of `form` for C and the regressor.
    fn admits(self, form: Form) -> bool {
        match self {
            Formulation::Auto => true,
            Formulation::NewtonEuler => form == Form::NewtonEuler,
            Formulation::Recursive => form == Form::Recursion,
            Formulation::Christoffel => matches!(form, Form::Christoffel(_)),
        }
    }
}

/// Largest chain for which [`Formulation::Auto`] also derives the Christoffel form.
pub const CHRISTOFFEL_MAX_DOF: usize = 8;

/// The derived model.
#[derive(Debug)]
pub struct SymbolicModel {
    /// The expression graph that holds every term.
    pub graph: Graph,
    /// `<robot name>`.
    pub robot: String,
    /// Joint names in chain order.
    pub joints: Vec<String>,
    /// Joint coordinates q.
    pub q: Vec<Var>,
    /// Joint velocities q̇.
    pub qd: Vec<Var>,
    /// Reference velocity v of the regressor.
    pub v: Vec<Var>,
    /// Reference acceleration a of the regressor.
    pub a: Vec<Var>,
    /// Constant parameters whose regressor column is not identically zero.
    pub phi0: Vec<Parameter>,
    /// Every constant standard parameter, kept or not (their values are folded into M, C, g).
    pub phi0_all: Vec<Parameter>,
    /// Time-varying parameters whose regressor column is not identically zero.
    pub phi1: Vec<Parameter>,
    /// Their rates, in the same order.
    pub phi2: Vec<Parameter>,
    /// Gravity used.
    pub gravity: [f64; 3],
    /// Each term of [`crate::terms::TERMS`], φ0 folded in: its blocks, each row-major.
    outputs: HashMap<Term, Vec<Vec<Expr>>>,
    /// The kinematics of every link of the URDF, in file order (`chain.frames`' order).
    pub(crate) frames: Vec<frames::FrameExprs>,
    /// The sets of [`SymbolicModel::frame_op_counts`] taken through the slid body frames, where that has a
    /// tenth fewer operations or more, with their operations and those as written.
    pub frames_slid: Vec<(&'static str, usize, usize)>,
    /// The joint torques τ, the input of forward dynamics.
    pub tau: Vec<Var>,
    /// The form each term was derived in, and what it was weighed against.
    pub forms: Vec<Choice>,
    /// Every exact form of M(q, φ0, φ1) that was derived (row-major, φ0 not folded), in the order of
    /// [`MassForm::ALL`]. Kept so that the tests can check that they agree.
    pub mass_matrix_forms: Vec<Vec<Expr>>,
    /// Both exact forms of forward dynamics, q̈ then the pivots, φ0 folded: kept so that the tests can check
    /// that they agree.
    pub forward_dynamics_forms: Vec<(Form, Vec<Expr>)>,
    /// Every form of C that was weighed, φ0 folded: kept so that the tests can check that they agree.
    pub coriolis_forms: Vec<(Form, Vec<Expr>)>,
    /// Every form of F that was weighed (F holds no φ0), for the same reason.
    pub mass_rate_forms: Vec<(Form, Vec<Expr>)>,
    /// The identifiable combinations of φ0.
    pub base: BaseParameters,
    /// The chain the model was derived from: its links, bodies and time-varying elements.
    pub chain: Chain,
}

impl SymbolicModel {
    /// Degrees of freedom.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The sizes N, P0, P1.
    pub fn sizes(&self) -> Sizes {
        Sizes {
            n: self.dof(),
            p0: self.phi0.len(),
            p1: self.phi1.len(),
        }
    }

    /// The blocks of a term, each row-major.
    pub fn blocks(&self, term: Term) -> &[Vec<Expr>] {
        &self.outputs[&term]
    }

    /// Every entry of a term, block after block.
    pub fn exprs(&self, term: Term) -> Vec<Expr> {
        self.blocks(term).iter().flatten().copied().collect()
    }

    /// The variables of an input, in order.
    pub fn input_vars(&self, input: Input) -> Vec<Var> {
        match input {
            Input::Q => self.q.clone(),
            Input::Qd => self.qd.clone(),
            Input::V => self.v.clone(),
            Input::A => self.a.clone(),
            Input::Phi1 => self.phi1.iter().map(|p| p.var).collect(),
            Input::Phi2 => self.phi2.iter().map(|p| p.var).collect(),
            Input::Tau => self.tau.clone(),
        }
    }

    /// The time-varying elements: each annotated link with whether its mass and its inertia vary.
    pub fn varying_links(&self) -> impl Iterator<Item = &crate::chain::TimeVaryingElement> {
        self.chain.bodies.iter().flat_map(|b| &b.varying)
    }

    /// Whether the generated impl writes the method of `spec` for this robot.
    pub fn emits(&self, spec: &crate::terms::Spec) -> bool {
        match spec.emit {
            Emit::Method => true,
            Emit::UnlessZero => !self.exprs(spec.term).iter().all(|&e| self.graph.is_zero(e)),
            Emit::TraitDefault => false,
            Emit::UpTo(max) => {
                let ops = self.graph.op_count(&self.exprs(spec.term));
                ops.adds + ops.muls <= max
            }
        }
    }

    /// The rows whose methods the generated impl writes for this robot, in table order.
    pub fn emitted(&self) -> impl Iterator<Item = &'static crate::terms::Spec> + '_ {
        TERMS.iter().filter(|s| self.emits(s))
    }

    /// Arithmetic needed by each term the generated code implements, by its symbol.
    pub fn op_counts(&self) -> Vec<(&'static str, OpCount)> {
        self.emitted()
            .map(|s| (s.symbol, self.graph.op_count(&self.exprs(s.term))))
            .collect()
    }

    /// Arithmetic of every frame's pose, of every Jacobian and of every J̇ q̇, each set together (what
    /// `frame_poses` and `frame_jacobians` evaluate, and all the biases).
    pub fn frame_op_counts(&self) -> [(&'static str, OpCount); 3] {
        frames::SETS
            .each_ref()
            .map(|set| (set.name, frames::set_ops(&self.graph, &self.frames, set)))
    }

    /// The arithmetic of the generated code: every term's method and every frame's, each counted alone (as
    /// each is called), what [`crate::load`] weighs two derivations of one robot by.
    pub fn code_ops(&self) -> usize {
        let counts = self.op_counts();
        let frames = self.frame_op_counts();
        let alone: usize = counts
            .iter()
            .chain(&frames)
            .map(|(_, c)| c.adds + c.muls + c.divs + c.trig)
            .sum();
        alone + self.bundle_ops().iter().map(|(_, c)| c).sum::<usize>()
    }

    /// The arithmetic of each one-pass bundle (`terms`, `control_step`), its members' shared.
    pub fn bundle_ops(&self) -> Vec<(&'static str, usize)> {
        crate::terms::BUNDLES
            .iter()
            .map(|bundle| {
                let all: Vec<Expr> = bundle.members.iter().flat_map(|&t| self.exprs(t)).collect();
                let c = self.graph.op_count(&all);
                (bundle.method, c.adds + c.muls + c.divs + c.trig)
            })
            .collect()
    }

    /// Arithmetic needed by every term the generated code implements, shared subexpressions counted once.
    pub fn op_count_all(&self) -> OpCount {
        let all: Vec<Expr> = self.emitted().flat_map(|s| self.exprs(s.term)).collect();
        self.graph.op_count(&all)
    }
}

/// Regressor columns of φ0, φ1 and φ2 (one `Vec` of n entries per parameter).
struct Columns {
    phi0: Vec<Vec<Expr>>,
    phi1: Vec<Vec<Expr>>,
    phi2: Vec<Vec<Expr>>,
}

impl Columns {
    /// The columns ∂τ/∂φ of τ, which is linear in φ.
    fn of(b: &mut Builder, tau: &[Expr], params: &Parameters) -> Columns {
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
    fn regressor(&self, n: usize, keep0: &[bool], keep1: &[bool]) -> Vec<Expr> {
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
struct State {
    q: Vec<Var>,
    qd: Vec<Var>,
    v: Vec<Var>,
    a: Vec<Var>,
    q_e: Vec<Expr>,
    qd_e: Vec<Expr>,
    v_e: Vec<Expr>,
    a_e: Vec<Expr>,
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

    fn apply(&mut self, g: &mut Graph, es: &[Expr]) -> Vec<Expr> {
        es.iter()
            .map(|&e| g.substitute(e, &self.values, &mut self.memo))
            .collect()
    }
}

/// The candidates of C and of the regressor that are derived from the Newton–Euler terms, the recursion and
/// (for short chains) the Christoffel symbols of each form of M; C's still hold φ0, the regressor's columns
/// are free of it.
struct Candidates {
    coriolis: Vec<(Form, Vec<Expr>)>,
    columns: Vec<(Form, Columns)>,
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
    let (keep0, keep1) = kept_columns(&b.g, &derived.columns[0].1, &s.state, &jets);
    let mut fold = Fold::new(&mut b, &s.params);
    let dynamics = folded_dynamics(&mut b, &mut fold, &s, &u, &derived.coriolis, &mut forms);
    let (phi, y_blocks) = chosen_regressor(&b.g, &s, &derived, (&keep0, &keep1), &mut forms);
    let kinetic = kinetic_energy(&mut b, &mut fold, &s, &dynamics.mass_matrix, &mut forms);
    let flux_force = flux::flux_force(&mut b, &jets, n);
    let tau = inverse_dynamics(&mut b, &s.state, &dynamics, &flux_force);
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
        (Term::MassMatrix, vec![dynamics.mass_matrix]),
        (Term::Coriolis, vec![dynamics.coriolis]),
        (Term::MassRateTerm, vec![dynamics.mass_rate_term]),
        (Term::Gravity, vec![dynamics.gravity_term]),
        (Term::Regressor, y_blocks),
        (Term::KineticEnergy, vec![kinetic]),
        (Term::FluxForce, vec![flux_force]),
        (Term::InverseDynamics, vec![tau]),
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
    debug_assert!(TERMS.iter().all(|s| outputs.contains_key(&s.term)));
    let (frames, frames_slid) = frames_either_way(&mut b, &s, &mut factor, frames);
    let dynamics_chain = dchain.clone();
    SymbolicModel {
        robot: chain.robot.clone(),
        joints: chain.joints.iter().map(|j| j.name.clone()).collect(),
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
        forms,
        mass_matrix_forms: u.m_forms,
        forward_dynamics_forms: kinematic.forward_forms,
        coriolis_forms: dynamics.coriolis_forms,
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
    let (r, p) = (&dkin.local_r, &dkin.local_p);
    vec![
        mass_matrix::jacobians(b, &dparams.bodies, dkin),
        mass_matrix::composite(b, dchain, &dparams.bodies, r, p, false),
        mass_matrix::composite(b, dchain, &dparams.bodies, r, p, true),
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
    let (dchain, dparams, dkin) = s.dynamics();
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
    let exprs = mass_matrix::composite(b, dchain, &rates, &dkin.local_r, &dkin.local_p, true);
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

/// Which parameters of φ0 and of φ1 (and φ2) to keep: those whose column is not identically zero,
/// structurally or (trigonometric identities the graph does not apply) at every one of many random states.
/// Any form's columns serve (they are equal as functions).
fn kept_columns(
    g: &Graph,
    columns: &Columns,
    state: &State,
    jets: &[flux::Jet],
) -> (Vec<bool>, Vec<bool>) {
    let keep0 = nonzero_columns(g, &columns.phi0, &state.all());
    let mut keep1 = nonzero_columns(g, &columns.phi1, &state.all());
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

/// M a + C v + F v + g − Q (2.44), from the folded terms.
fn inverse_dynamics(b: &mut Builder, state: &State, d: &Folded, flux_force: &[Expr]) -> Vec<Expr> {
    let (m, c, f, g) = (
        &d.mass_matrix,
        &d.coriolis,
        &d.mass_rate_term,
        &d.gravity_term,
    );
    christoffel::torque(&mut b.g, m, c, f, g, &state.a_e, &state.v_e)
        .into_iter()
        .zip(flux_force)
        .map(|(t, &q)| b.g.sub(t, q))
        .collect()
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
    let (tau, forward, forward_forms) = forward_dynamics(b, fold, forms, d);
    KinematicTerms {
        frames,
        potential,
        com,
        forward,
        forward_forms,
        tau,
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
/// is positive definite); and τ's variables, and every form weighed.
#[allow(clippy::type_complexity)]
fn forward_dynamics(
    b: &mut Builder,
    fold: &mut Fold,
    forms: &mut Vec<Choice>,
    d: &Later<'_>,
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
    let (kept, choice) = if d.chain.joints_moving_no_mass().is_empty() {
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
    recursions(b, &mut candidates, (chain, params, kin), &rates, s);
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
    (chain, params, kin): (&Chain, &Parameters, &Kinematics),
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
    let (r, p) = (&kin.local_r, &kin.local_p);
    let c_comp = composite_coriolis::coriolis(b, &links, bodies, r, p, qd);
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
fn subtract_thrust(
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The annotated robots of robots/: (file name, text).
    fn robots() -> Vec<(String, String)> {
        ["nsk_two_link.urdf", "pouring_arm.urdf", "lift_leaker.urdf"]
            .iter()
            .map(|urdf| {
                let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join("../robots")
                    .join(urdf);
                (urdf.to_string(), std::fs::read_to_string(path).unwrap())
            })
            .collect()
    }

    /// The synthetic chains tests/fixtures/chains/chain{n}.urdf of those sizes: (name, text).
    fn chains(sizes: impl IntoIterator<Item = usize>) -> Vec<(String, String)> {
        sizes
            .into_iter()
            .map(|n| {
                let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                    .join(format!("../tests/fixtures/chains/chain{n}.urdf"));
                (format!("chain{n}"), std::fs::read_to_string(path).unwrap())
            })
            .collect()
    }

    /// Forward dynamics by LDLᵀ and by articulated bodies agree on q̈, their pivots on the sign (both are
    /// factorisations of the same M), on every robot in robots/ and the chains up to 8 joints.
    #[test]
    fn forward_dynamics_forms_agree() {
        for (urdf, text) in robots().into_iter().chain(chains(3..=8)) {
            let model = crate::load(&urdf, &text, &Options::default()).unwrap();
            let forms = &model.forward_dynamics_forms;
            assert_eq!(forms.len(), 2, "{urdf}");
            let (ldlt, aba) = (&forms[0].1, &forms[1].1);
            let ta = model.graph.tape(ldlt);
            let tb = model.graph.tape(aba);
            let n = model.dof();
            let mut rng = crate::SplitMix64::new(0xfd);
            for _ in 0..50 {
                let mut vars = vec![0.0; model.graph.var_count()];
                for v in model.q.iter().chain(&model.qd).chain(&model.tau) {
                    vars[v.0 as usize] = rng.uniform(-2.0, 2.0);
                }
                for p in model.phi1.iter() {
                    vars[p.var.0 as usize] = p.value * rng.uniform(0.5, 2.0);
                }
                for p in model.phi2.iter() {
                    vars[p.var.0 as usize] = rng.uniform(-1.0, 1.0);
                }
                let (x, y) = (ta.eval(&vars), tb.eval(&vars));
                let scale = x[..n].iter().fold(1.0f64, |s, v| s.max(v.abs()));
                for k in 0..n {
                    assert!(
                        (x[k] - y[k]).abs() < 1e-9 * scale,
                        "{urdf} q̈[{k}]: {} vs {}",
                        x[k],
                        y[k]
                    );
                    assert!(
                        x[n + k] > 0.0 && y[n + k] > 0.0,
                        "{urdf}: pivots {x:?} {y:?}"
                    );
                }
            }
        }
    }

    /// g by ∂V/∂q (the Christoffel formulation's) and by the static recursion (the recursive
    /// formulation's) are the same function of q and φ1 on every robot in robots/ (the lift's prismatic
    /// joint among them), the Panda, the Kinova Gen3 (its axes 3.7e-6 rad from perpendicular) and the
    /// chains of 3 and 8 joints; and the automatic formulation keeps the static recursion on the Gen3.
    #[test]
    fn gravity_forms_agree() {
        let arms = ["panda_arm.urdf", "gen3.urdf"].map(|urdf| {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../tests/fixtures/reference")
                .join(urdf);
            (urdf.to_string(), std::fs::read_to_string(path).unwrap())
        });
        let form = |formulation| Options {
            formulation,
            ..Options::default()
        };
        for (urdf, text) in robots().into_iter().chain(arms).chain(chains([3, 8])) {
            let by = |f| crate::load(&urdf, &text, &form(f)).unwrap();
            let (potential, recursion) = (by(Formulation::Christoffel), by(Formulation::Recursive));
            let (x_eval, y_eval) = (
                crate::eval::Evaluator::new(&potential),
                crate::eval::Evaluator::new(&recursion),
            );
            let n = potential.dof();
            let mut rng = crate::SplitMix64::new(0x9a);
            let mut largest = 0.0f64;
            for _ in 0..30 {
                let mut v = |k: usize| (0..k).map(|_| rng.uniform(-3.0, 3.0)).collect::<Vec<f64>>();
                let (q, other, phi2) = (v(n), v(n), v(potential.phi2.len()));
                let phi1: Vec<f64> = potential
                    .phi1
                    .iter()
                    .map(|p| p.value * rng.uniform(0.5, 2.0))
                    .collect();
                let state = crate::eval::State {
                    q,
                    qd: other.clone(),
                    v: other.clone(),
                    a: other.clone(),
                    tau: other,
                    phi1,
                    phi2,
                };
                let x = x_eval.eval(&state).unwrap()["g"].to_vec();
                let y = y_eval.eval(&state).unwrap()["g"].to_vec();
                assert_eq!(x.len(), n);
                let scale = x.iter().fold(1.0f64, |s, z| s.max(z.abs()));
                largest = x.iter().fold(largest, |s, z| s.max(z.abs()));
                for (k, (p, r)) in x.iter().zip(&y).enumerate() {
                    assert!(
                        (p - r).abs() <= 1e-12 * scale,
                        "{urdf} g[{k}] by ∂V/∂q against the static recursion: {p} vs {r}"
                    );
                }
            }
            if !urdf.starts_with("nsk") {
                assert!(
                    largest > 1e-3,
                    "{urdf}: g vanished, the comparison is empty"
                );
            }
            let kept = |m: &SymbolicModel| {
                m.forms
                    .iter()
                    .find(|c| c.term == Term::Gravity)
                    .unwrap()
                    .form
            };
            assert_eq!(kept(&potential), Form::Potential, "{urdf}");
            assert_eq!(kept(&recursion), Form::StaticRecursion, "{urdf}");
            if urdf == "gen3.urdf" {
                let auto = crate::load(&urdf, &text, &Options::default()).unwrap();
                assert_eq!(kept(&auto), Form::StaticRecursion, "{urdf}");
            }
        }
    }

    /// Every form of F weighed (∂M/∂φ1ᵢ φ2ᵢ of each form of M, the composite recursion of the rates) is
    /// the same function of q and φ2 on every robot in robots/ and the chains with a payload up to 12
    /// joints.
    #[test]
    fn mass_rate_forms_agree() {
        for (urdf, text) in robots().into_iter().chain(chains([3, 5, 8, 12])) {
            let model = crate::load(&urdf, &text, &Options::default()).unwrap();
            let forms = &model.mass_rate_forms;
            assert_eq!(forms.len(), 4, "{urdf}");
            let tapes: Vec<_> = forms.iter().map(|(_, f)| model.graph.tape(f)).collect();
            let mut rng = crate::SplitMix64::new(0xf0);
            let mut vars = vec![0.0; model.graph.var_count()];
            let mut largest = 0.0f64;
            for _ in 0..30 {
                let inputs = model.q.iter().chain(model.phi2.iter().map(|p| &p.var));
                for v in inputs {
                    vars[v.0 as usize] = rng.uniform(-2.0, 2.0);
                }
                let reference = tapes[0].eval(&vars);
                let scale = reference.iter().fold(1.0f64, |s, z| s.max(z.abs()));
                largest = reference.iter().fold(largest, |s, z| s.max(z.abs()));
                for (k, tape) in tapes.iter().enumerate().skip(1) {
                    for (p, r) in tape.eval(&vars).iter().zip(&reference) {
                        assert!(
                            (p - r).abs() <= 1e-12 * scale,
                            "{urdf} F by {} against {}: {p} vs {r}",
                            forms[k].0,
                            forms[0].0
                        );
                    }
                }
            }
            assert!(
                largest > 1e-6,
                "{urdf}: F vanished, the comparison is empty"
            );
        }
    }

    /// Every form of C weighed (Newton–Euler, the recursion, composite bodies, the Christoffel symbols of
    /// each form of M) is the same function of q, q̇ and φ1 on every robot in robots/ and the chains up to 8
    /// joints, where every form is derived; and the C kept on chains of 9 and 12 joints (composite bodies,
    /// the only form derived past 8) is that of the recursion.
    #[test]
    fn coriolis_forms_agree() {
        for (urdf, text) in robots()
            .into_iter()
            .chain(chains([3, 4, 5, 6, 7, 8, 9, 12]))
        {
            let model = crate::load(&urdf, &text, &Options::default()).unwrap();
            let forms = &model.coriolis_forms;
            let expected = if model.dof() <= CHRISTOFFEL_MAX_DOF {
                6
            } else {
                1
            };
            assert_eq!(forms.len(), expected, "{urdf}");
            assert!(forms.iter().any(|(f, _)| *f == Form::CompositeBodies));
            let tapes: Vec<_> = forms.iter().map(|(_, c)| model.graph.tape(c)).collect();
            let recursive = Options {
                formulation: Formulation::Recursive,
                ..Options::default()
            };
            let rec = crate::load(&urdf, &text, &recursive).unwrap();
            let (auto, rec) = (
                crate::eval::Evaluator::new(&model),
                crate::eval::Evaluator::new(&rec),
            );
            let mut rng = crate::SplitMix64::new(0xc0);
            let mut vars = vec![0.0; model.graph.var_count()];
            let n = model.dof();
            for _ in 0..30 {
                let mut v = |k: usize| (0..k).map(|_| rng.uniform(-2.0, 2.0)).collect::<Vec<f64>>();
                let (q, qd, other, phi2) = (v(n), v(n), v(n), v(model.phi2.len()));
                let phi1: Vec<f64> = model
                    .phi1
                    .iter()
                    .map(|p| p.value * rng.uniform(0.5, 2.0))
                    .collect();
                for (var, x) in model.q.iter().zip(&q).chain(model.qd.iter().zip(&qd)) {
                    vars[var.0 as usize] = *x;
                }
                for (p, x) in model.phi1.iter().zip(&phi1) {
                    vars[p.var.0 as usize] = *x;
                }
                let state = crate::eval::State {
                    q,
                    qd,
                    v: other.clone(),
                    a: other.clone(),
                    tau: other,
                    phi1,
                    phi2,
                };
                let reference = rec.eval(&state).unwrap()["C"].to_vec();
                let kept = auto.eval(&state).unwrap()["C"].to_vec();
                assert_eq!(kept.len(), n * n);
                let scale = reference.iter().fold(1.0f64, |s, z| s.max(z.abs()));
                for (k, tape) in tapes.iter().enumerate() {
                    let forms_k = tape.eval(&vars);
                    for (what, c) in [(forms[k].0.to_string(), &forms_k), ("kept".into(), &kept)] {
                        for (p, r) in c.iter().zip(&reference) {
                            assert!(
                                (p - r).abs() <= 1e-12 * scale,
                                "{urdf} C by {what} against the recursion: {p} vs {r}"
                            );
                        }
                    }
                }
            }
        }
    }

    /// The formulations are equal as functions on every robot in robots/: C, and the regressor.
    #[test]
    fn newton_euler_and_recursion_equal_christoffel_symbols() {
        for (urdf, text) in robots() {
            let urdf = urdf.as_str();
            let with = |formulation| {
                crate::load(
                    urdf,
                    &text,
                    &Options {
                        formulation,
                        ..Options::default()
                    },
                )
                .unwrap()
            };
            let (ne, ch, rec) = (
                with(Formulation::NewtonEuler),
                with(Formulation::Christoffel),
                with(Formulation::Recursive),
            );
            assert_eq!(ne.phi0.len(), ch.phi0.len());
            assert_eq!(rec.phi0.len(), ch.phi0.len());
            let (te, tc, tr) = (
                crate::eval::Evaluator::new(&ne),
                crate::eval::Evaluator::new(&ch),
                crate::eval::Evaluator::new(&rec),
            );
            let mut rng = crate::SplitMix64::new(9);
            for _ in 0..50 {
                let n = ne.dof();
                let mut v = |k: usize| (0..k).map(|_| rng.uniform(-2.0, 2.0)).collect::<Vec<f64>>();
                let state = crate::eval::State {
                    q: v(n),
                    qd: v(n),
                    v: v(n),
                    a: v(n),
                    tau: v(n),
                    phi1: v(ne.phi1.len()),
                    phi2: v(ne.phi2.len()),
                };
                let (x, y, z) = (
                    te.eval(&state).unwrap(),
                    tc.eval(&state).unwrap(),
                    tr.eval(&state).unwrap(),
                );
                for (what, a, b) in [
                    ("C", &x["C"], &y["C"]),
                    ("Y0", &x["Y0"], &y["Y0"]),
                    ("Y1", &x["Y1"], &y["Y1"]),
                    ("Y2", &x["Y2"], &y["Y2"]),
                    ("recursive C", &z["C"], &y["C"]),
                    ("recursive Y0", &z["Y0"], &y["Y0"]),
                    ("recursive Y1", &z["Y1"], &y["Y1"]),
                    ("recursive Y2", &z["Y2"], &y["Y2"]),
                ] {
                    let scale = b.iter().fold(1.0f64, |s, z| s.max(z.abs()));
                    for (p, r) in a.iter().zip(b) {
                        assert!((p - r).abs() <= 1e-12 * scale, "{urdf} {what}: {p} vs {r}");
                    }
                }
            }
        }
    }

    /// The forms of M (Jacobians, composite rigid bodies plain and sealed) are equal as functions of q and
    /// of every parameter.
    #[test]
    fn mass_matrix_forms_agree() {
        for (urdf, text) in robots() {
            let urdf = urdf.as_str();
            let model = crate::load(urdf, &text, &Options::default()).unwrap();
            assert_eq!(model.mass_matrix_forms.len(), 3);
            let tapes: Vec<_> = model
                .mass_matrix_forms
                .iter()
                .map(|m| model.graph.tape(m))
                .collect();
            let inputs: Vec<Var> = model
                .q
                .iter()
                .copied()
                .chain(model.phi0_all.iter().map(|p| p.var))
                .chain(model.phi1.iter().map(|p| p.var))
                .collect();
            let mut rng = crate::SplitMix64::new(17);
            let mut vars = vec![0.0; model.graph.var_count()];
            for _ in 0..50 {
                for v in &inputs {
                    vars[v.0 as usize] = rng.uniform(-2.0, 2.0);
                }
                let reference = tapes[0].eval(&vars);
                let scale = reference.iter().fold(1.0f64, |s, z| s.max(z.abs()));
                for (k, tape) in tapes.iter().enumerate().skip(1) {
                    for (p, r) in tape.eval(&vars).iter().zip(&reference) {
                        assert!(
                            (p - r).abs() <= 1e-12 * scale,
                            "{urdf} M form {k}: {p} vs {r}"
                        );
                    }
                }
            }
        }
    }
}
