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
//! one with the fewest operations, recording the choice (`derive`, in phases).
//! The terms delivered are the rows of [`crate::terms`].

mod articulated;
mod christoffel;
mod composite_coriolis;
mod derive;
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
pub mod singular;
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
use select::{Choice, Form};

pub use christoffel::coriolis as christoffel_coriolis;
pub use derive::{derive, derive_in};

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
/// The largest gravity component taken, m/s² (a thousand g: a centrifuge's, not a robot's). Larger or
/// non-finite components would reach the regressor's zero-column test as infinities or NaNs and drop
/// parameters that matter ([`check_gravity`]).
pub const MAX_GRAVITY: f64 = 1e4;

/// Gravity as [`Options::gravity`] takes it: three finite components of at most [`MAX_GRAVITY`] m/s². The
/// rule of [`crate::load`], the derive's `gravity = [...]` and the CLI's `--gravity` and `"gravity"`.
pub fn check_gravity(g: [f64; 3]) -> Result<(), String> {
    if g.iter().all(|x| x.is_finite() && x.abs() <= MAX_GRAVITY) {
        Ok(())
    } else {
        Err(format!(
            "gravity {g:?}: expected three finite components of at most {MAX_GRAVITY:e} m/s²"
        ))
    }
}

#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct Options {
    /// Gravity in the root frame, m/s²: [`check_gravity`]'s, which [`crate::load`] refuses otherwise.
    pub gravity: [f64; 3],
    /// How C and the regressor are formed.
    pub formulation: Formulation,
    /// `<origin rpy>` angles within this many radians of a multiple of π/2 are taken as that multiple
    /// ([`crate::snap`]); the default, [`crate::snap::DEFAULT`] = 1e-11 rad, changes nothing. [`crate::load`]
    /// refuses a value outside [`crate::snap::check_tolerance`]'s range, as the derive and the CLI do.
    pub snap_angles: f64,
    /// Joints held still ([`crate::lock`]): each taken as a fixed joint at its `<origin>` followed by its
    /// motion to the coordinate it is held at.
    pub lock: Vec<crate::lock::Lock>,
    /// The link the chain ends at ([`crate::lock`]): every joint off the path from the root to it held
    /// still at q = 0, as `lock` holds a joint. `None`, the default, takes the file's chain as it is.
    pub tip: Option<String>,
    /// The link the chain starts at ([`crate::lock`]): every joint on the path from the file's root to it
    /// held still at q = 0 or where `lock` puts it (and, without a `tip`, every joint outside its subtree), so that it is fixed where
    /// they hold it; gravity and the frames stay in the file's root frame. `None`, the default, starts at
    /// the file's root.
    pub root: Option<String>,
    /// Links whose inertial data are taken as written where no body has them though they cannot make M
    /// indefinite (a tensor past the triangle inequality, a massless body's inertia;
    /// [`crate::check::check_accepting`]).
    /// Empty, the default, holds every moving link to a body's rules.
    pub accept_inertia: Vec<String>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            gravity: [0.0, 0.0, -9.81],
            formulation: Formulation::Auto,
            snap_angles: crate::snap::DEFAULT,
            lock: Vec::new(),
            tip: None,
            root: None,
            accept_inertia: Vec::new(),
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
    /// With the joints `names` held still at q = 0 ([`crate::lock`]).
    pub fn with_lock(self, names: Vec<String>) -> Self {
        self.with_locks(names.into_iter().map(crate::lock::Lock::at_zero).collect())
    }
    /// With each joint of `locks` held still at its coordinate ([`crate::lock`]).
    pub fn with_locks(self, locks: Vec<crate::lock::Lock>) -> Self {
        Options {
            lock: locks,
            ..self
        }
    }
    /// With the chain ending at link `tip`, every joint off the path to it held still ([`crate::lock`]).
    pub fn with_tip(self, tip: Option<String>) -> Self {
        Options { tip, ..self }
    }
    /// With the chain starting at link `root`, every joint above it held still ([`crate::lock`]).
    pub fn with_root(self, root: Option<String>) -> Self {
        Options { root, ..self }
    }
    /// With the inertial data of the links `names` taken as written where no body has them
    /// ([`crate::check::check_accepting`]).
    pub fn with_accept_inertia(self, names: Vec<String>) -> Self {
        Options {
            accept_inertia: names,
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
    /// Their limits, in the same order.
    pub joint_limits: Vec<crate::chain::JointLimit>,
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
    /// [`select::MassForm::ALL`]. Kept so that the tests can check that they agree.
    pub mass_matrix_forms: Vec<Vec<Expr>>,
    /// Both exact forms of forward dynamics, q̈ then the pivots, φ0 folded: kept so that the tests can check
    /// that they agree.
    pub forward_dynamics_forms: Vec<(Form, Vec<Expr>)>,
    /// Every form of C that was weighed, φ0 folded: kept so that the tests can check that they agree.
    pub coriolis_forms: Vec<(Form, Vec<Expr>)>,
    /// Both forms of the inverse dynamics, from the terms and by the recursive Newton–Euler algorithm, φ0
    /// folded: kept so that the tests can check that they agree.
    pub inverse_dynamics_forms: Vec<(Form, Vec<Expr>)>,
    /// Every form of F that was weighed (F holds no φ0), for the same reason.
    pub mass_rate_forms: Vec<(Form, Vec<Expr>)>,
    /// The identifiable combinations of φ0.
    pub base: BaseParameters,
    /// The combinations of joints that move no mass where each joint alone does ([`singular`]), and the
    /// joints that move none with mass on their bodies (a point mass on the axis); a joint whose bodies
    /// have no mass is not among them ([`Chain::joints_moving_no_mass`] says so already).
    pub massless_motions: Vec<singular::MasslessMotion>,
    /// The chain the model was derived from: its links, bodies and time-varying elements.
    pub chain: Chain,
}

impl SymbolicModel {
    /// Degrees of freedom.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// One line for each joint that moves no mass ([`Chain::no_mass_lines`]) and each combination of joints
    /// that moves none ([`SymbolicModel::massless_motions`]), for the header and the rustdoc.
    pub fn no_mass_lines(&self) -> Vec<String> {
        let mut lines = self.chain.no_mass_lines();
        lines.extend(self.massless_motions.iter().map(|m| m.to_string()));
        lines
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

    /// The moving links' total mass at `phi1` (in [`SymbolicModel::phi1`]'s order): the constant masses and
    /// the time-varying ones. Where it is zero the centre of mass is undefined, as for a URDF without
    /// `<inertial>` (a robot described for its kinematics, whose regressor is still the identification's).
    pub fn total_mass(&self, phi1: &[f64]) -> f64 {
        let constant: f64 = self.chain.bodies.iter().map(|b| b.constant.m).sum();
        let varying = self
            .varying_links()
            .filter(|el| el.mass.is_some())
            .map(|el| {
                let name = format!("{}.m", el.link);
                let k = self.phi1.iter().position(|p| p.name == name);
                phi1[k.expect("a varying mass is a parameter of φ1")]
            });
        constant + varying.sum::<f64>()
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

    /// The inverse dynamics from M, C, F, g and Q and by the recursive Newton–Euler algorithm are the same
    /// function of q, q̇, v, a, φ1 and φ2 on every robot in robots/ (a leaking vessel and jets among them),
    /// the chains up to 8 joints and the Kinova Gen3 (twist angles off the axes); the recursion, O(n), is
    /// kept from six joints on (the Gen3's: 2106 operations against 5083).
    #[test]
    fn inverse_dynamics_forms_agree() {
        let gen3 = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../tests/fixtures/reference/gen3.urdf");
        let gen3 = ("gen3".to_string(), std::fs::read_to_string(gen3).unwrap());
        for (urdf, text) in robots().into_iter().chain(chains(3..=8)).chain([gen3]) {
            let model = crate::load(&urdf, &text, &Options::default()).unwrap();
            let forms = &model.inverse_dynamics_forms;
            assert_eq!(forms.len(), 2, "{urdf}");
            let choice = model.forms.iter().find(|c| c.term == Term::InverseDynamics);
            if model.dof() >= 6 {
                assert_eq!(choice.unwrap().form, Form::RecursiveNewtonEuler, "{urdf}");
            }
            let tapes: Vec<_> = forms.iter().map(|(_, e)| model.graph.tape(e)).collect();
            let kept = model.graph.tape(&model.exprs(Term::InverseDynamics));
            let mut rng = crate::SplitMix64::new(0x1d);
            for _ in 0..30 {
                let mut vars = vec![0.0; model.graph.var_count()];
                for v in model
                    .q
                    .iter()
                    .chain(&model.qd)
                    .chain(&model.v)
                    .chain(&model.a)
                {
                    vars[v.0 as usize] = rng.uniform(-2.0, 2.0);
                }
                for p in model.phi1.iter() {
                    vars[p.var.0 as usize] = p.value * rng.uniform(0.5, 2.0);
                }
                for p in model.phi2.iter() {
                    vars[p.var.0 as usize] = rng.uniform(-1.0, 1.0);
                }
                let (x, y, z) = (tapes[0].eval(&vars), tapes[1].eval(&vars), kept.eval(&vars));
                let scale = x.iter().fold(1.0f64, |s, v| s.max(v.abs()));
                for k in 0..model.dof() {
                    let worst = (x[k] - y[k]).abs().max((x[k] - z[k]).abs());
                    assert!(
                        worst < 1e-10 * scale,
                        "{urdf} τ[{k}]: {} vs {} vs {}",
                        x[k],
                        y[k],
                        z[k]
                    );
                }
            }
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
