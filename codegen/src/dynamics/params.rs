//! The parameters of the model (3.7): for each body its 10 constant standard parameters (the candidates for
//! φ0), then the masses and inertias of its annotated elements (φ1) with their rates (φ2); and each body's
//! inertial parameters as linear expressions in them.

use std::collections::HashMap;

use super::spatial::{BodyParams, Builder};
use crate::chain::{Chain, Flux, TimeVaryingElement};
use crate::sym::{Expr, Var};

/// Pinocchio's order of a body's standard parameters, about the body frame's origin.
const STD_FIELDS: [&str; 10] = [
    "m", "mx", "my", "mz", "ixx", "ixy", "iyy", "ixz", "iyz", "izz",
];
/// The URDF's order of an inertia tensor.
pub const INERTIA_FIELDS: [&str; 6] = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];

/// A parameter of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// Name, `body.field` (e.g. `link2.mx`, `vessel.m`, `vessel.izz_dot`).
    pub name: String,
    /// Its variable in the graph.
    pub var: Var,
    /// Value from the URDF (nominal for φ1; 0 for φ2).
    pub value: f64,
}

impl Parameter {
    /// The field its name ends with (`m`, `mx`, `izz`, `izz_dot`): what kind of parameter it is.
    pub fn field(&self) -> &str {
        self.name.rsplit('.').next().unwrap_or("")
    }
}

/// Every parameter, and the bodies' inertial parameters in terms of them.
pub(super) struct Parameters {
    /// The constant standard parameters of every body, 10 a body.
    pub(super) phi0: Vec<Parameter>,
    /// The time-varying parameters of the annotated elements.
    pub(super) phi1: Vec<Parameter>,
    /// Their rates, in the same order.
    pub(super) phi2: Vec<Parameter>,
    /// Whether each φ1 belongs to an element whose matter joins and leaves at rest in the world, the only
    /// flux whose rate enters F (see [`crate::chain::Flux`]).
    pub(super) at_rest: Vec<bool>,
    /// Each body's mass, first moment and inertia, linear in φ0 and φ1.
    pub(super) bodies: Vec<BodyParams>,
}

impl Parameters {
    /// The parameters of `chain`'s bodies, in chain order.
    pub(super) fn new(b: &mut Builder, chain: &Chain) -> Parameters {
        let mut params = Parameters {
            phi0: Vec::new(),
            phi1: Vec::new(),
            phi2: Vec::new(),
            at_rest: Vec::new(),
            bodies: Vec::with_capacity(chain.bodies.len()),
        };
        for body in &chain.bodies {
            let mut p = params.constant_part(b, body);
            for el in &body.varying {
                let at_rest = el.flux == Flux::AtRest;
                if let Some(m0) = el.mass {
                    params.add_varying_mass(b, &mut p, el, m0);
                }
                if let Some(i0) = el.inertia {
                    params.add_varying_inertia(b, &mut p, el, i0);
                }
                params.at_rest.resize(params.phi1.len(), at_rest);
            }
            params.bodies.push(p);
        }
        params
    }

    /// A parameter of φ1 with its rate in φ2.
    fn varying(&mut self, b: &mut Builder, name: String, nominal: f64) -> Expr {
        let (var, e) = b.g.var(name.clone());
        self.phi1.push(Parameter {
            name: name.clone(),
            var,
            value: nominal,
        });
        let (rate, _) = b.g.var(format!("{name}_dot"));
        self.phi2.push(Parameter {
            name: format!("{name}_dot"),
            var: rate,
            value: 0.0,
        });
        e
    }

    /// The 10 standard parameters of `body` as variables of φ0: `[m, mx, my, mz, ixx, ixy, iyy, ixz, iyz, izz]`.
    fn constant_part(&mut self, b: &mut Builder, body: &crate::chain::Body) -> BodyParams {
        let c = &body.constant;
        let values = [
            c.m, c.h[0], c.h[1], c.h[2], c.i[0], c.i[1], c.i[3], c.i[2], c.i[4], c.i[5],
        ];
        let vars: Vec<Expr> = STD_FIELDS
            .iter()
            .zip(values)
            .map(|(field, value)| {
                let name = format!("{}.{field}", body.name);
                let (var, e) = b.g.var(name.clone());
                self.phi0.push(Parameter { name, var, value });
                e
            })
            .collect();
        BodyParams {
            m: vars[0],
            h: [vars[1], vars[2], vars[3]],
            i: [
                [vars[4], vars[5], vars[7]],
                [vars[5], vars[6], vars[8]],
                [vars[7], vars[8], vars[9]],
            ],
        }
    }

    /// A varying mass m enters as a point mass at the element's fixed centre of mass c:
    /// m, m c, m(|c|² 1 − c cᵀ).
    fn add_varying_mass(
        &mut self,
        b: &mut Builder,
        p: &mut BodyParams,
        el: &TimeVaryingElement,
        nominal: f64,
    ) {
        let m = self.varying(b, format!("{}.m", el.link), nominal);
        p.m = b.g.add(p.m, m);
        for k in 0..3 {
            p.h[k] = b.g.add_scaled(p.h[k], el.com[k], m);
        }
        let cc: f64 = el.com.iter().map(|x| x * x).sum();
        for r in 0..3 {
            for s in 0..3 {
                let coef = if r == s { cc } else { 0.0 } - el.com[r] * el.com[s];
                p.i[r][s] = b.g.add_scaled(p.i[r][s], coef, m);
            }
        }
    }

    /// A varying inertia I about the centre of mass, in the URDF's inertial frame, enters as R I Rᵀ with R the
    /// fixed rotation of that frame into the body frame.
    fn add_varying_inertia(
        &mut self,
        b: &mut Builder,
        p: &mut BodyParams,
        el: &TimeVaryingElement,
        nominal: [f64; 6],
    ) {
        let mut iv = [b.g.zero(); 6];
        for (k, field) in INERTIA_FIELDS.iter().enumerate() {
            iv[k] = self.varying(b, format!("{}.{field}", el.link), nominal[k]);
        }
        let full = [
            [iv[0], iv[1], iv[2]],
            [iv[1], iv[3], iv[4]],
            [iv[2], iv[4], iv[5]],
        ];
        let r = b.cmat(el.frame);
        let ri = b.mat_mul(&r, &full);
        for x in 0..3 {
            for y in 0..3 {
                let row = ri[x];
                let col = [r[y][0], r[y][1], r[y][2]];
                let term = b.g.dot(&row, &col);
                p.i[x][y] = b.g.add(p.i[x][y], term);
            }
        }
    }

    /// The same parameters about the origins of `chain`'s bodies where [`crate::slide`] moved them
    /// (`Body::origin_shift`, in the frames the parameters are stated in): the same φ, so that a term derived
    /// in the moved frames is the same function of them.
    pub(super) fn moved(&self, b: &mut Builder, chain: &Chain) -> Parameters {
        let bodies = self
            .bodies
            .iter()
            .zip(&chain.bodies)
            .map(|(p, body)| shifted(b, p, body.origin_shift))
            .collect();
        Parameters {
            phi0: self.phi0.clone(),
            phi1: self.phi1.clone(),
            phi2: self.phi2.clone(),
            at_rest: self.at_rest.clone(),
            bodies,
        }
    }

    /// φ0 replaced by its values from the URDF: the substitution that folds the constant parameters into a
    /// term.
    pub(super) fn constant_values(&self, b: &mut Builder) -> HashMap<Var, Expr> {
        self.phi0
            .iter()
            .map(|p| (p.var, b.g.constant(p.value)))
            .collect()
    }

    /// The rate of each body's parameters, İ_b: its φ1-part with φ1 replaced by φ2 (and φ0 by 0), so that
    /// F v = Σ_b J_bᵀ İ_b J_b v; only the at-rest elements' rates count, as in [`Parameters::at_rest_pairs`].
    pub(super) fn rates(&self, b: &mut Builder) -> Vec<BodyParams> {
        let mut rate_of: HashMap<Var, Expr> = HashMap::new();
        for p in &self.phi0 {
            rate_of.insert(p.var, b.g.zero());
        }
        for ((p1, p2), &at_rest) in self.phi1.iter().zip(&self.phi2).zip(&self.at_rest) {
            let r = if at_rest {
                b.g.var_expr(p2.var)
            } else {
                b.g.zero()
            };
            rate_of.insert(p1.var, r);
        }
        let mut memo = HashMap::new();
        self.bodies
            .iter()
            .map(|p| BodyParams {
                m: b.g.substitute(p.m, &rate_of, &mut memo),
                h: p.h.map(|e| b.g.substitute(e, &rate_of, &mut memo)),
                i: p.i
                    .map(|row| row.map(|e| b.g.substitute(e, &rate_of, &mut memo))),
            })
            .collect()
    }

    /// The pairs (φ1ᵢ, φ2ᵢ) of the elements whose matter joins and leaves at rest: F = Σ ∂M/∂φ1ᵢ φ2ᵢ over
    /// them. Matter that moves with its link carries its momentum along, which cancels the link's F term
    /// (the generalised Meshchersky equation, the matter shed from where it is in the link); a jet adds its
    /// thrust instead (`flux_force`, which says what its model leaves out). An inertia that is comoving at
    /// a constant mass (`mass="false"`) is matter exchanged in and out at equal rates with the link's
    /// velocity; one that changes by matter moving within the link is at rest (F = İ: its angular momentum
    /// kept).
    pub(super) fn at_rest_pairs(&self) -> (Vec<Parameter>, Vec<Parameter>) {
        let kept = |ps: &[Parameter]| -> Vec<Parameter> {
            ps.iter()
                .zip(&self.at_rest)
                .filter(|(_, &r)| r)
                .map(|(p, _)| p.clone())
                .collect()
        };
        (kept(&self.phi1), kept(&self.phi2))
    }

    /// The rate of `link`'s varying mass, if it varies.
    pub(super) fn mass_rate_of(&self, link: &str) -> Option<&Parameter> {
        let name = format!("{link}.m_dot");
        self.phi2.iter().find(|p| p.name == name)
    }
}

/// The parameters about a point `d` of the frame (a slid origin), from those about its origin: with
/// r' = r − d, h' = h − m d and I' = I − [2 (h·d) 1 − h dᵀ − d hᵀ] + m (|d|² 1 − d dᵀ), linear in them.
fn shifted(b: &mut Builder, p: &BodyParams, d: [f64; 3]) -> BodyParams {
    if d == [0.0; 3] {
        return *p;
    }
    let h = [0, 1, 2].map(|k| b.g.add_scaled(p.h[k], -d[k], p.m));
    let zero = b.g.zero();
    let hd = (0..3).fold(zero, |acc, k| b.g.add_scaled(acc, d[k], p.h[k]));
    let dd: f64 = d.iter().map(|x| x * x).sum();
    let mut i = p.i;
    for r in 0..3 {
        for c in 0..3 {
            let mut e = p.i[r][c];
            if r == c {
                e = b.g.add_scaled(e, -2.0, hd);
            }
            e = b.g.add_scaled(e, d[c], p.h[r]);
            e = b.g.add_scaled(e, d[r], p.h[c]);
            let point = if r == c { dd } else { 0.0 } - d[r] * d[c];
            i[r][c] = b.g.add_scaled(e, point, p.m);
        }
    }
    BodyParams { m: p.m, h, i }
}
