//! Numeric evaluation of the symbolic model, without compiling anything (the CLI's `eval`, and the
//! reference against which the compiled code is tested).

use crate::dynamics::SymbolicModel;
use crate::sym::Tape;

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
    /// Time-varying parameters φ1, in the model's order.
    pub phi1: Vec<f64>,
    /// Their rates φ2.
    pub phi2: Vec<f64>,
}

/// Every term at one state; matrices row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// M(q, φ1), n×n.
    pub mass_matrix: Vec<f64>,
    /// C(q, q̇, φ1), n×n.
    pub coriolis: Vec<f64>,
    /// F(q, φ2), n×n.
    pub mass_rate_term: Vec<f64>,
    /// g(q, φ1).
    pub gravity: Vec<f64>,
    /// M a + C v + F v + g.
    pub tau: Vec<f64>,
    /// Y0, n×P0.
    pub y0: Vec<f64>,
    /// Y1, n×P1.
    pub y1: Vec<f64>,
    /// Y2, n×P1.
    pub y2: Vec<f64>,
}

/// Compiled tapes of every term of a model.
#[derive(Debug)]
pub struct Evaluator<'m> {
    model: &'m SymbolicModel,
    tape: Tape,
    sizes: [usize; 7],
}

impl<'m> Evaluator<'m> {
    /// Prepares the evaluation of `model`.
    pub fn new(model: &'m SymbolicModel) -> Self {
        let groups = [
            &model.mass_matrix,
            &model.coriolis,
            &model.mass_rate_term,
            &model.gravity_term,
            &model.y0,
            &model.y1,
            &model.y2,
        ];
        let outputs: Vec<_> = groups.iter().flat_map(|g| g.iter().copied()).collect();
        Evaluator {
            model,
            tape: model.graph.tape(&outputs),
            sizes: groups.map(Vec::len),
        }
    }

    /// Evaluates at `state`. Slices shorter than the model's sizes are an error of the caller.
    pub fn eval(&self, state: &State) -> Result<Evaluation, String> {
        let m = self.model;
        let n = m.dof();
        for (what, len, want) in [
            ("q", state.q.len(), n),
            ("qd", state.qd.len(), n),
            ("v", state.v.len(), n),
            ("a", state.a.len(), n),
            ("phi1", state.phi1.len(), m.phi1.len()),
            ("phi2", state.phi2.len(), m.phi2.len()),
        ] {
            if len != want {
                return Err(format!("{what} has {len} values, expected {want}"));
            }
        }
        let mut vars = vec![0.0; m.graph.var_count()];
        let set = |vars: &mut Vec<f64>, ids: &[crate::sym::Var], xs: &[f64]| {
            for (v, x) in ids.iter().zip(xs) {
                vars[v.0 as usize] = *x;
            }
        };
        set(&mut vars, &m.q, &state.q);
        set(&mut vars, &m.qd, &state.qd);
        set(&mut vars, &m.v, &state.v);
        set(&mut vars, &m.a, &state.a);
        for (p, x) in m.phi1.iter().zip(&state.phi1) {
            vars[p.var.0 as usize] = *x;
        }
        for (p, x) in m.phi2.iter().zip(&state.phi2) {
            vars[p.var.0 as usize] = *x;
        }
        let out = self.tape.eval(&vars);
        let mut parts = Vec::with_capacity(7);
        let mut k = 0;
        for s in self.sizes {
            parts.push(out[k..k + s].to_vec());
            k += s;
        }
        let [mm, c, f, g, y0, y1, y2]: [Vec<f64>; 7] = parts.try_into().expect("seven groups");
        let mut tau = g.clone();
        for i in 0..n {
            for j in 0..n {
                tau[i] += mm[i * n + j] * state.a[j] + (c[i * n + j] + f[i * n + j]) * state.v[j];
            }
        }
        Ok(Evaluation {
            mass_matrix: mm,
            coriolis: c,
            mass_rate_term: f,
            gravity: g,
            tau,
            y0,
            y1,
            y2,
        })
    }
}
