//! The output terms of a model: one row a term, with its name, its documentation and equation, its inputs
//! and the shape of its output. The table drives everything downstream of the derivation: the terms the
//! derivation must deliver, the methods the emitter writes, the evaluator's outputs, the operation counts of
//! the `@generated` header and the fields of `tvdyn eval`'s JSON. A new term is its derivation plus a row
//! here (and, when the generated code implements it, its method on the runtime's `Model` trait).

use std::fmt;

/// An input of a term: the arguments of the generated methods, in this order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Input {
    /// Joint coordinates q.
    Q,
    /// Joint velocities q̇.
    Qd,
    /// The regressor's reference velocity v.
    V,
    /// The regressor's reference acceleration a.
    A,
    /// Joint torques τ (forward dynamics).
    Tau,
    /// The time-varying parameters φ1.
    Phi1,
    /// Their rates φ2.
    Phi2,
}

impl Input {
    /// Every input, in argument order.
    pub const ALL: [Input; 7] = [
        Input::Q,
        Input::Qd,
        Input::V,
        Input::A,
        Input::Tau,
        Input::Phi1,
        Input::Phi2,
    ];

    /// The argument's name in the generated methods (and the field of a `tvdyn eval` state).
    pub fn arg(self) -> &'static str {
        match self {
            Input::Q => "q",
            Input::Qd => "qd",
            Input::V => "v",
            Input::A => "a",
            Input::Tau => "tau",
            Input::Phi1 => "phi1",
            Input::Phi2 => "phi2",
        }
    }

    /// Its length.
    pub fn dim(self) -> Dim {
        match self {
            Input::Q | Input::Qd | Input::V | Input::A | Input::Tau => Dim::N,
            Input::Phi1 | Input::Phi2 => Dim::P1,
        }
    }
}

/// A size of a model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    /// Joints.
    N,
    /// Constant parameters φ0.
    P0,
    /// Time-varying parameters φ1 (and their rates φ2).
    P1,
    /// A fixed size (3 for a point in space).
    Const(usize),
}

/// The sizes of a model, to resolve a [`Dim`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sizes {
    /// Joints.
    pub n: usize,
    /// Constant parameters.
    pub p0: usize,
    /// Time-varying parameters.
    pub p1: usize,
}

impl Sizes {
    /// The value of `d`.
    pub fn of(&self, d: Dim) -> usize {
        match d {
            Dim::N => self.n,
            Dim::P0 => self.p0,
            Dim::P1 => self.p1,
            Dim::Const(k) => k,
        }
    }
}

/// The shape of one block of a term's output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A number.
    Scalar,
    /// A column vector.
    Vector(Dim),
    /// A matrix: rows, columns.
    Matrix(Dim, Dim),
}

impl Shape {
    /// Rows and columns.
    pub fn rows_cols(&self, sizes: &Sizes) -> (usize, usize) {
        match *self {
            Shape::Scalar => (1, 1),
            Shape::Vector(d) => (sizes.of(d), 1),
            Shape::Matrix(r, c) => (sizes.of(r), sizes.of(c)),
        }
    }

    /// Number of entries.
    pub fn len(&self, sizes: &Sizes) -> usize {
        let (r, c) = self.rows_cols(sizes);
        r * c
    }
}

/// One block of a term's output: entries row-major.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Block {
    /// Its key in `tvdyn eval`'s JSON and in an evaluation.
    pub key: &'static str,
    /// Its field in the runtime's structs (`Regressor`, `Terms`).
    pub field: &'static str,
    /// Its shape.
    pub shape: Shape,
    /// Whether `tvdyn eval` writes it (not an intermediate such as a factorisation's pivots).
    pub json: bool,
}

/// How a method returns its blocks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Returns {
    /// The single block, as a number, vector or matrix.
    Block,
    /// `Some(first block)` when every entry of the second (a factorisation's pivots) is positive and
    /// every result is finite, else `None`.
    IfPositive,
    /// A struct of the runtime whose fields are the blocks' `field`s, with these generic sizes.
    Struct {
        /// Its path.
        path: &'static str,
        /// Its const generic arguments.
        generics: &'static [Dim],
    },
}

/// Whether the generated impl writes a term's method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Emit {
    /// It does.
    Method,
    /// It does unless the term is identically zero for the robot, where the trait's default (zero) serves
    /// at no cost.
    UnlessZero,
    /// The trait computes it from other terms by a default method; the evaluator still evaluates it.
    TraitDefault,
    /// It does while its operations (additions and multiplications) are at most this many; past it the
    /// trait's default serves.
    UpTo(usize),
}

/// Most operations of the regressor for which the regressor at v = q̇ is derived and emitted on its own
/// (`Emit::UpTo`): every arm of six or seven joints (the Panda's regressor 1963, its `torque_regressor`
/// 1604) and chains up to 12 joints (8754 and 7588). Past it a second regressor, compiled on top of the
/// first, would add to the long chains' build more than it saves them (chain24's: 29,706 operations
/// against 32,606, where the Panda's saves a fifth), and the trait's default, the regressor at v = q̇, serves.
pub const TORQUE_REGRESSOR_MAX_OPS: usize = 10_000;

/// A term.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Term {
    /// M(q, φ1) (2.22).
    MassMatrix,
    /// C(q, q̇, φ1) (2.35).
    Coriolis,
    /// F(q, φ2) (2.43).
    MassRateTerm,
    /// g(q, φ1).
    Gravity,
    /// Y0, Y1, Y2 (3.7).
    Regressor,
    /// Y0, Y1, Y2 of the joint torques of a motion: the regressor at v = q̇.
    TorqueRegressor,
    /// T(q, q̇, φ1) = ½ q̇ᵀ M q̇ (2.23).
    KineticEnergy,
    /// τ = M a + C v + F v + g − Q.
    InverseDynamics,
    /// τ = M q̈ + C q̇ + F q̇ + g − Q: the inverse dynamics at v = q̇.
    JointTorques,
    /// Q(q, φ2) = Σ ṁ J_portᵀ R u, the jets' thrust.
    FluxForce,
    /// V(q, φ1) = −Σ m gᵀ c (2.24).
    PotentialEnergy,
    /// The centre of mass of the arm and its Jacobian.
    CenterOfMass,
    /// q̈ = M⁻¹ (τ + Q − C q̇ − F q̇ − g).
    ForwardDynamics,
}

/// A row of the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Spec {
    /// The term.
    pub term: Term,
    /// The method's name on `tvdyn::Model`.
    pub method: &'static str,
    /// Its symbol in the header's operation counts.
    pub symbol: &'static str,
    /// The generated method's documentation, with its equation.
    pub doc: &'static str,
    /// Its arguments.
    pub inputs: &'static [Input],
    /// Its output.
    pub blocks: &'static [Block],
    /// How the method returns it.
    pub returns: Returns,
    /// Whether the generated impl writes the method.
    pub emit: Emit,
    /// The trait whose method it is.
    pub owner: Owner,
    /// Whether its sines and cosines are packed for 512-bit vectors (`tvdyn::dispatch::MulAdd::
    /// sin_cos_all_packed`, the same values): M and g, whose every sum starts from them, so that nothing
    /// else runs while they are computed (the Gen3's g 61 → 44 ns, its M 121 → 107 on a CPU with AVX-512;
    /// BENCHMARKS.md §1, twenty-seventh session). Not the longer methods, in which LLVM then keeps the
    /// vectors and takes a lane out at each use.
    pub packed_trig: bool,
}

/// The runtime trait a term's method belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Owner {
    /// `tvdyn::Model`: the dynamics.
    Model,
    /// `tvdyn::Kinematics`: where the links and the mass are.
    Kinematics,
}

const fn block(key: &'static str, field: &'static str, shape: Shape) -> Block {
    Block {
        key,
        field,
        shape,
        json: true,
    }
}

/// A block `tvdyn eval` does not write: an intermediate (a factorisation's pivots), or values its JSON has
/// under other keys (the regressor at v = q̇ is `Y0`, `Y1`, `Y2` of a state with v = q̇).
const fn hidden(key: &'static str, field: &'static str, shape: Shape) -> Block {
    Block {
        json: false,
        ..block(key, field, shape)
    }
}

/// A row whose method the generated code implements, returning its one block as it is.
const fn method(
    term: Term,
    method: &'static str,
    symbol: &'static str,
    doc: &'static str,
    inputs: &'static [Input],
    blocks: &'static [Block],
) -> Spec {
    Spec {
        term,
        method,
        symbol,
        doc,
        inputs,
        blocks,
        returns: Returns::Block,
        emit: Emit::Method,
        owner: Owner::Model,
        packed_trig: false,
    }
}

const NN: Shape = Shape::Matrix(Dim::N, Dim::N);
const STATE: &[Input] = &[Input::Q, Input::Qd, Input::Phi1];

/// Most operations of the joint torques at v = q̇ for which they are derived and emitted on their own
/// (`Emit::UpTo`): every arm of six or seven joints (the Panda's 940, the Gen3's 1221) and chains up to 12 joints (2636); past it
/// the trait's default, the inverse dynamics at v = q̇, serves, and the long chains' build pays nothing more.
pub const JOINT_TORQUES_MAX_OPS: usize = 3_000;

/// The table, in the order the generated impl writes the methods.
pub const TERMS: [Spec; 13] = [
    Spec {
        packed_trig: true,
        ..method(
            Term::MassMatrix,
            "mass_matrix",
            "M",
            "M(q, φ1) (2.22).",
            &[Input::Q, Input::Phi1],
            &[block("M", "mass_matrix", NN)],
        )
    },
    method(
        Term::Coriolis,
        "coriolis",
        "C",
        "C(q, q̇, φ1) of the Christoffel symbols of the first kind (2.35), so that Ṁ − 2C − F_all is skew, F_all = Σ ∂M/∂φ1ᵢ φ2ᵢ over every time-varying parameter (`mass_rate_term` where all matter joins at rest); computed in the form with the fewest operations (named below).",
        STATE,
        &[block("C", "coriolis", NN)],
    ),
    method(
        Term::MassRateTerm,
        "mass_rate_term",
        "F",
        "F(q, φ2) = Σ ∂M/∂φ1ᵢ φ2ᵢ (2.43) over the links whose matter joins and leaves at rest.",
        &[Input::Q, Input::Phi2],
        &[block("F", "mass_rate_term", NN)],
    ),
    Spec {
        packed_trig: true,
        ..method(
            Term::Gravity,
            "gravity",
            "g",
            "g(q, φ1) = ∂V/∂q.",
            &[Input::Q, Input::Phi1],
            &[block("g", "gravity", Shape::Vector(Dim::N))],
        )
    },
    Spec {
        returns: Returns::Struct {
            path: "::tvdyn::Regressor",
            generics: &[Dim::N, Dim::P0, Dim::P1],
        },
        ..method(
            Term::Regressor,
            "regressor",
            "Y",
            "Y0, Y1, Y2 of M a + C v + F v + g − Q = Y0 φ0 + Y1 φ1 + Y2 φ2 (3.7).",
            &[Input::Q, Input::Qd, Input::V, Input::A],
            &[
                block("Y0", "y0", Shape::Matrix(Dim::N, Dim::P0)),
                block("Y1", "y1", Shape::Matrix(Dim::N, Dim::P1)),
                block("Y2", "y2", Shape::Matrix(Dim::N, Dim::P1)),
            ],
        )
    },
    Spec {
        returns: Returns::Struct {
            path: "::tvdyn::Regressor",
            generics: &[Dim::N, Dim::P0, Dim::P1],
        },
        emit: Emit::UpTo(TORQUE_REGRESSOR_MAX_OPS),
        ..method(
            Term::TorqueRegressor,
            "torque_regressor",
            "Yτ",
            "Y0, Y1, Y2 of the joint torques of a motion (q, q̇, a = q̈): M q̈ + C q̇ + F q̇ + g − Q = Y0 φ0 + Y1 φ1 + Y2 φ2, the regressor (3.7) at v = q̇ (Pinocchio's joint-torque regressor, for identification), derived on its own: with v = q̇ the polar form's symmetrised terms fall together.",
            &[Input::Q, Input::Qd, Input::A],
            &[
                hidden("Y0_torque", "y0", Shape::Matrix(Dim::N, Dim::P0)),
                hidden("Y1_torque", "y1", Shape::Matrix(Dim::N, Dim::P1)),
                hidden("Y2_torque", "y2", Shape::Matrix(Dim::N, Dim::P1)),
            ],
        )
    },
    Spec {
        emit: Emit::UnlessZero,
        ..method(
            Term::FluxForce,
            "flux_force",
            "Q",
            "Q(q, φ2) = Σ ṁ J_portᵀ R u: the thrust of matter crossing a link's boundary with a velocity u relative to it (the generalised Meshchersky equation).",
            &[Input::Q, Input::Phi2],
            &[block("Q", "flux_force", Shape::Vector(Dim::N))],
        )
    },
    method(
        Term::KineticEnergy,
        "kinetic_energy",
        "T",
        "T(q, q̇, φ1) = ½ q̇ᵀ M q̇ (2.23).",
        STATE,
        &[block("kinetic_energy", "kinetic_energy", Shape::Scalar)],
    ),
    Spec {
        ..method(
            Term::InverseDynamics,
            "inverse_dynamics",
            "τ",
            "τ = M a + C v + F v + g − Q (2.44), generalised as in the regressor: by the recursive Newton–Euler algorithm or from the terms, whichever has fewer operations (named below).",
            &[
                Input::Q,
                Input::Qd,
                Input::V,
                Input::A,
                Input::Phi1,
                Input::Phi2,
            ],
            &[block("tau", "tau", Shape::Vector(Dim::N))],
        )
    },
    Spec {
        emit: Emit::UpTo(JOINT_TORQUES_MAX_OPS),
        ..method(
            Term::JointTorques,
            "joint_torques",
            "τq̇",
            "τ = M q̈ + C q̇ + F q̇ + g − Q: the joint torques of a motion (q, q̇, q̈), the inverse dynamics at v = q̇ (Pinocchio's rnea), derived on its own: one velocity recursion where v ≠ q̇ takes two.",
            &[Input::Q, Input::Qd, Input::A, Input::Phi1, Input::Phi2],
            &[hidden("tau_motion", "tau", Shape::Vector(Dim::N))],
        )
    },
    Spec {
        returns: Returns::IfPositive,
        ..method(
            Term::ForwardDynamics,
            "forward_dynamics",
            "FD",
            "q̈ = M⁻¹ (τ + Q − C q̇ − F q̇ − g) (2.44), by articulated bodies or an LDLᵀ factorisation of M, whichever has fewer operations (named below); `None` where M is not positive definite (an unphysical φ1).",
            &[Input::Q, Input::Qd, Input::Tau, Input::Phi1, Input::Phi2],
            &[
                block("qdd", "qdd", Shape::Vector(Dim::N)),
                hidden("pivots", "pivots", Shape::Vector(Dim::N)),
            ],
        )
    },
    Spec {
        owner: Owner::Kinematics,
        ..method(
            Term::PotentialEnergy,
            "potential_energy",
            "V",
            "V(q, φ1) = −Σ m gᵀ c (2.24), zero with every centre of mass at the root's origin.",
            &[Input::Q, Input::Phi1],
            &[block("potential_energy", "potential_energy", Shape::Scalar)],
        )
    },
    Spec {
        owner: Owner::Kinematics,
        returns: Returns::Struct {
            path: "::tvdyn::CenterOfMass",
            generics: &[Dim::N],
        },
        ..method(
            Term::CenterOfMass,
            "center_of_mass",
            "c",
            "The centre of mass of the moving links in the root frame, and its Jacobian ∂c/∂q.",
            &[Input::Q, Input::Phi1],
            &[
                block("com", "position", Shape::Vector(Dim::Const(3))),
                block("com_jacobian", "jacobian", Shape::Matrix(Dim::Const(3), Dim::N)),
            ],
        )
    },
];

impl Term {
    /// Its row.
    pub fn spec(self) -> &'static Spec {
        TERMS
            .iter()
            .find(|s| s.term == self)
            .expect("every term has a row")
    }
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.spec().method)
    }
}

/// A method that computes several terms at once, sharing their subexpressions, and returns them in a struct
/// of the runtime whose fields are the members' blocks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bundle {
    /// The method's name on `tvdyn::Model`.
    pub method: &'static str,
    /// Its documentation.
    pub doc: &'static str,
    /// The terms, in field order.
    pub members: &'static [Term],
    /// The struct it returns.
    pub returns: Returns,
    /// Largest number of operations (additions and multiplications) of the members together for which the
    /// bundle is emitted: past it, one function would repeat the bulk of the code for little gain, and the
    /// trait's default (the separate calls) serves. A bundle is compiled again on top of its members, and
    /// the compile time of a straight-line function grows faster than its length: with both bundles the
    /// release build of chain16 took 188 s and 5504 MB, without them 82 s and 1438 MB (BENCHMARKS.md §4).
    /// The limits keep both bundles on every arm of six or seven joints and on chains up to 10 joints; a
    /// bundle whose function would be printed in segments is left to the default as well (the Gen3's and the
    /// 7- to 10-joint chains' `control_step`: `emit::Emitter::would_be_segmented`).
    pub max_ops: usize,
}

/// The bundles.
pub const BUNDLES: [Bundle; 2] = [
    Bundle {
        method: "terms",
        doc: "M, C, F and g together, sharing their common subexpressions.",
        members: &[
            Term::MassMatrix,
            Term::Coriolis,
            Term::MassRateTerm,
            Term::Gravity,
        ],
        returns: Returns::Struct {
            path: "::tvdyn::Terms",
            generics: &[Dim::N],
        },
        max_ops: 12_000,
    },
    Bundle {
        method: "control_step",
        doc: "Everything a control step (and a simulation step) needs in one pass: M, C, F, g, Q, the regressor at (q, q̇, v, a) and q̈ at τ, sharing the trigonometry, the link transforms and every other common subexpression.",
        members: &[
            Term::MassMatrix,
            Term::Coriolis,
            Term::MassRateTerm,
            Term::Gravity,
            Term::FluxForce,
            Term::Regressor,
            Term::ForwardDynamics,
        ],
        returns: Returns::Struct {
            path: "::tvdyn::ControlStep",
            generics: &[Dim::N, Dim::P0, Dim::P1],
        },
        max_ops: 20_000,
    },
];

impl Bundle {
    /// The inputs of its members, in argument order.
    pub fn inputs(&self) -> Vec<Input> {
        Input::ALL
            .into_iter()
            .filter(|i| self.members.iter().any(|m| m.spec().inputs.contains(i)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_consistent() {
        let mut keys = Vec::new();
        for spec in &TERMS {
            assert_eq!(spec.term.spec(), spec);
            // Inputs in argument order, so that every method takes them the same way.
            assert!(
                spec.inputs.windows(2).all(|w| w[0] < w[1]),
                "{}",
                spec.method
            );
            assert!(!spec.blocks.is_empty());
            if spec.returns == Returns::Block {
                assert_eq!(spec.blocks.len(), 1, "{}", spec.method);
            }
            keys.extend(spec.blocks.iter().map(|b| b.key));
        }
        let n = keys.len();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), n, "block keys are unique");
        let terms = &BUNDLES[0];
        assert_eq!(
            terms.inputs(),
            vec![Input::Q, Input::Qd, Input::Phi1, Input::Phi2]
        );
    }
}
