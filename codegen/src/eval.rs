//! Numeric evaluation of the symbolic model, without compiling anything (the CLI's `eval`, and the reference
//! against which the compiled code is tested): every term of [`crate::terms::TERMS`] at a state.

use std::collections::BTreeMap;

use crate::dynamics::SymbolicModel;
use crate::sym::Tape;
use crate::terms::{Input, TERMS};

/// One state to evaluate at.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// Joint coordinates.
    pub q: Vec<f64>,
    /// Joint velocities.
    pub qd: Vec<f64>,
    /// Reference velocity of the regressor.
    pub v: Vec<f64>,
    /// Reference acceleration of the regressor.
    pub a: Vec<f64>,
    /// Joint torques, for forward dynamics.
    pub tau: Vec<f64>,
    /// Time-varying parameters φ1, in the model's order.
    pub phi1: Vec<f64>,
    /// Their rates φ2.
    pub phi2: Vec<f64>,
}

impl State {
    /// The values of an input.
    pub fn input(&self, input: Input) -> &[f64] {
        match input {
            Input::Q => &self.q,
            Input::Qd => &self.qd,
            Input::V => &self.v,
            Input::A => &self.a,
            Input::Tau => &self.tau,
            Input::Phi1 => &self.phi1,
            Input::Phi2 => &self.phi2,
        }
    }
}

/// Every block of every term at one state, by its key (`"M"`, `"Y0"`, `"kinetic_energy"`, …), row-major;
/// and the kinematics of every frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    values: BTreeMap<&'static str, Vec<f64>>,
    frames: Vec<FrameValues>,
}

/// One frame's kinematics at a state, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameValues {
    /// The link.
    pub link: String,
    /// Its origin in the world.
    pub position: Vec<f64>,
    /// World ← link, 3 × 3.
    pub rotation: Vec<f64>,
    /// 6 × N: rows vx, vy, vz, ωx, ωy, ωz.
    pub jacobian: Vec<f64>,
    /// J̇ q̇, linear then angular.
    pub bias: Vec<f64>,
}

impl Evaluation {
    /// The block with `key`, if the table has one.
    pub fn get(&self, key: &str) -> Option<&[f64]> {
        self.values.get(key).map(Vec::as_slice)
    }

    /// Every block, by key.
    pub fn blocks(&self) -> impl Iterator<Item = (&'static str, &[f64])> {
        self.values.iter().map(|(k, v)| (*k, v.as_slice()))
    }

    /// Every frame, in the URDF's order of its links.
    pub fn frames(&self) -> &[FrameValues] {
        &self.frames
    }
}

impl std::ops::Index<&str> for Evaluation {
    type Output = [f64];

    /// The block with `key`.
    ///
    /// # Panics
    ///
    /// If no term of the table has a block with that key.
    fn index(&self, key: &str) -> &[f64] {
        self.get(key)
            .unwrap_or_else(|| panic!("no term has a block \"{key}\""))
    }
}

/// A compiled tape of every term of a model.
#[derive(Debug)]
pub struct Evaluator<'m> {
    model: &'m SymbolicModel,
    tape: Tape,
    /// The key and length of each block, in tape order.
    layout: Vec<(&'static str, usize)>,
}

impl<'m> Evaluator<'m> {
    /// Prepares the evaluation of `model`.
    pub fn new(model: &'m SymbolicModel) -> Self {
        let mut outputs = Vec::new();
        let mut layout = Vec::new();
        for spec in &TERMS {
            for (block, exprs) in spec.blocks.iter().zip(model.blocks(spec.term)) {
                layout.push((block.key, exprs.len()));
                outputs.extend_from_slice(exprs);
            }
        }
        for f in &model.frames {
            outputs.extend(
                [&f.position, &f.rotation, &f.jacobian, &f.bias]
                    .into_iter()
                    .flatten(),
            );
        }
        Evaluator {
            model,
            tape: model.graph.tape(&outputs),
            layout,
        }
    }

    /// Evaluates at `state`; an input of the wrong length is an error naming it.
    pub fn eval(&self, state: &State) -> Result<Evaluation, String> {
        let m = self.model;
        let sizes = m.sizes();
        let mut vars = vec![0.0; m.graph.var_count()];
        for input in Input::ALL {
            let (values, want) = (state.input(input), sizes.of(input.dim()));
            if values.len() != want {
                return Err(format!(
                    "{} has {} values, expected {want}",
                    input.arg(),
                    values.len()
                ));
            }
            for (v, x) in m.input_vars(input).iter().zip(values) {
                vars[v.0 as usize] = *x;
            }
        }
        let out = self.tape.eval(&vars);
        let mut values = BTreeMap::new();
        let mut k = 0;
        for &(key, len) in &self.layout {
            values.insert(key, out[k..k + len].to_vec());
            k += len;
        }
        let mut take = |len: usize| {
            k += len;
            out[k - len..k].to_vec()
        };
        let n = sizes.n;
        let frames = m
            .chain
            .frames
            .iter()
            .map(|f| FrameValues {
                link: f.link.clone(),
                position: take(3),
                rotation: take(9),
                jacobian: take(6 * n),
                bias: take(6),
            })
            .collect();
        Ok(Evaluation { values, frames })
    }
}
