//! The symbolic model: the Lagrangian dynamics of a serial chain with time-varying masses (chapter 2).
//!
//! Each body's inertial parameters are linear expressions in symbolic parameters: its 10 constant
//! standard parameters (φ0 candidates) plus the masses and inertias of its annotated elements (φ1). From
//! body-frame Jacobians the kinetic energy gives M(q, φ) = Σ_b [m J_oᵀJ_o + (first-moment cross terms) +
//! J_ωᵀ I J_ω] (2.22), the potential energy gives g = ∂V/∂q (2.24), the Christoffel symbols of the first
//! kind give C (2.35) from ∂M/∂q at fixed φ, and F = Σ ∂M/∂φ1ᵢ φ2ᵢ (2.43). Because everything is linear
//! in φ, the regressor columns are exact derivatives of τ = M a + C v + F v + g by each parameter (3.7).
//! C and τ are built from body-frame Newton–Euler terms that equal the Christoffel form exactly (see the
//! comment at their construction, and [`christoffel_coriolis`], the literal (2.35) that the tests compare),
//! or by the unrolled recursion of [`recursive`]. Every term is derived in several exact forms and the one
//! with the fewest operations is emitted: the forms differ only in how much arithmetic they share.

use std::collections::HashMap;

use crate::chain::{Chain, Motion};
use crate::sym::{Expr, Graph, OpCount, Var};

mod recursive;

/// Options of a derivation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Gravity in the root frame, m/s².
    pub gravity: [f64; 3],
    /// How C and the regressor are formed.
    pub formulation: Formulation,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            gravity: [0.0, 0.0, -9.81],
            formulation: Formulation::Auto,
        }
    }
}

/// Exact forms of C and of the regressor's τ, equal as functions (tested), different in cost.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formulation {
    /// The literal Christoffel symbols of (2.35), differentiating M: compact for short chains (the NSK
    /// arm's C is the thesis' four terms), but its cost grows like n⁵.
    Christoffel,
    /// The body-frame Newton–Euler form with expanded body Jacobians, O(n³).
    NewtonEuler,
    /// C and the regressor's τ by the unrolled recursions of [`recursive`], O(n³) and O(n²).
    Recursive,
    /// Whichever is cheapest, term by term; Christoffel is tried up to [`CHRISTOFFEL_MAX_DOF`] joints.
    Auto,
}

/// Largest chain for which [`Formulation::Auto`] also derives the Christoffel form.
pub const CHRISTOFFEL_MAX_DOF: usize = 8;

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
    /// Terms with φ0 folded in: M(q, φ1), row-major n×n.
    pub mass_matrix: Vec<Expr>,
    /// C(q, q̇, φ1), row-major n×n.
    pub coriolis: Vec<Expr>,
    /// F(q, φ2), row-major n×n.
    pub mass_rate_term: Vec<Expr>,
    /// g(q, φ1).
    pub gravity_term: Vec<Expr>,
    /// Y0(q, q̇, v, a), row-major n×P0.
    pub y0: Vec<Expr>,
    /// Y1(q, q̇, v, a), row-major n×P1.
    pub y1: Vec<Expr>,
    /// Y2(q, v), row-major n×P1.
    pub y2: Vec<Expr>,
    /// Every exact form of M(q, φ0, φ1) that was derived (row-major, φ0 not folded); `mass_matrix` is the
    /// cheapest. Kept so that the tests can check that they agree.
    pub mass_matrix_forms: Vec<Vec<Expr>>,
}

impl SymbolicModel {
    /// Degrees of freedom.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Arithmetic needed by each term: M, C, F, g, Y (all three blocks).
    pub fn op_counts(&self) -> [(&'static str, OpCount); 5] {
        let y: Vec<Expr> = self
            .y0
            .iter()
            .chain(&self.y1)
            .chain(&self.y2)
            .copied()
            .collect();
        [
            ("M", self.graph.op_count(&self.mass_matrix)),
            ("C", self.graph.op_count(&self.coriolis)),
            ("F", self.graph.op_count(&self.mass_rate_term)),
            ("g", self.graph.op_count(&self.gravity_term)),
            ("Y", self.graph.op_count(&y)),
        ]
    }
}

type Vec3 = [Expr; 3];
/// Regressor columns for φ0, φ1, φ2 (one Vec of n entries per parameter).
type ColumnSets = (Vec<Vec<Expr>>, Vec<Vec<Expr>>, Vec<Vec<Expr>>);
type Mat3 = [[Expr; 3]; 3];

struct Builder {
    g: Graph,
}

impl Builder {
    fn c(&mut self, x: f64) -> Expr {
        self.g.constant(x)
    }
    fn cvec(&mut self, v: [f64; 3]) -> Vec3 {
        v.map(|x| self.c(x))
    }
    fn cmat(&mut self, m: [[f64; 3]; 3]) -> Mat3 {
        m.map(|row| row.map(|x| self.c(x)))
    }
    fn identity(&mut self) -> Mat3 {
        self.cmat([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    }
    fn mat_mul(&mut self, a: &Mat3, b: &Mat3) -> Mat3 {
        let mut out = [[self.g.zero(); 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let col = [b[0][j], b[1][j], b[2][j]];
                out[i][j] = self.g.dot(&a[i], &col);
            }
        }
        out
    }
    fn mat_vec(&mut self, a: &Mat3, v: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| self.g.dot(&a[i], v))
    }
    fn mat_t_vec(&mut self, a: &Mat3, v: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| {
            let col = [a[0][i], a[1][i], a[2][i]];
            self.g.dot(&col, v)
        })
    }
    fn add3(&mut self, a: &Vec3, b: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| self.g.add(a[i], b[i]))
    }
    fn cross(&mut self, a: &Vec3, b: &Vec3) -> Vec3 {
        let mut comp = |i: usize, j: usize| {
            let x = self.g.mul(a[i], b[j]);
            let y = self.g.mul(a[j], b[i]);
            self.g.sub(x, y)
        };
        [comp(1, 2), comp(2, 0), comp(0, 1)]
    }
    /// Rotation by angle `q` about unit `k`: cos q 1 + sin q [k]× + (1 − cos q) k kᵀ (Rodrigues).
    fn rotation(&mut self, k: [f64; 3], q: Expr) -> Mat3 {
        let c = self.g.cos(q);
        let s = self.g.sin(q);
        let one = self.g.one();
        let one_minus_c = self.g.sub(one, c);
        let skew = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
        let mut r = [[self.g.zero(); 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let diag = if i == j { c } else { self.g.zero() };
                let with_s = self.g.add_scaled(diag, skew[i][j], s);
                r[i][j] = self.g.add_scaled(with_s, k[i] * k[j], one_minus_c);
            }
        }
        r
    }
}

/// Symbolic parameters of one body: mass, first moment and inertia about the body origin, in the body frame.
struct BodyParams {
    m: Expr,
    h: Vec3,
    /// Full symmetric matrix.
    i: Mat3,
}

impl BodyParams {
    /// The spatial inertia times a twist, about the body origin in the body frame:
    /// I (ω, v) = (I_o ω + h × v, m v − h × ω).
    fn apply(&self, b: &mut Builder, t: &Twist) -> Twist {
        let iw = b.mat_vec(&self.i, &t.w);
        let hv = b.cross(&self.h, &t.v);
        let hw = b.cross(&self.h, &t.w);
        let mv = t.v.map(|e| b.g.mul(self.m, e));
        Twist {
            w: b.add3(&iw, &hv),
            v: [0, 1, 2].map(|k| b.g.sub(mv[k], hw[k])),
        }
    }
}

/// A spatial vector in a body frame: a twist (ω, v) or, for forces, (moment, force).
#[derive(Clone, Copy)]
struct Twist {
    w: Vec3,
    v: Vec3,
}

impl Twist {
    fn zero(b: &mut Builder) -> Twist {
        let z = b.g.zero();
        Twist {
            w: [z; 3],
            v: [z; 3],
        }
    }
    fn add(&self, b: &mut Builder, o: &Twist) -> Twist {
        Twist {
            w: b.add3(&self.w, &o.w),
            v: b.add3(&self.v, &o.v),
        }
    }
    fn sub(&self, b: &mut Builder, o: &Twist) -> Twist {
        Twist {
            w: [0, 1, 2].map(|k| b.g.sub(self.w[k], o.w[k])),
            v: [0, 1, 2].map(|k| b.g.sub(self.v[k], o.v[k])),
        }
    }
    fn scale(&self, b: &mut Builder, x: Expr) -> Twist {
        Twist {
            w: self.w.map(|e| b.g.mul(e, x)),
            v: self.v.map(|e| b.g.mul(e, x)),
        }
    }
    fn scale_const(&self, b: &mut Builder, k: f64) -> Twist {
        Twist {
            w: self.w.map(|e| b.g.scale(k, e)),
            v: self.v.map(|e| b.g.scale(k, e)),
        }
    }
    /// Motion cross product self × o = (ω × ω', ω × v' + v × ω').
    fn cross(&self, b: &mut Builder, o: &Twist) -> Twist {
        let ww = b.cross(&self.w, &o.w);
        let wv = b.cross(&self.w, &o.v);
        let vw = b.cross(&self.v, &o.w);
        Twist {
            w: ww,
            v: b.add3(&wv, &vw),
        }
    }
    /// Force cross product self ×* f = (ω × n + v × f, ω × f).
    fn cross_force(&self, b: &mut Builder, f: &Twist) -> Twist {
        let wn = b.cross(&self.w, &f.w);
        let vf = b.cross(&self.v, &f.v);
        let wf = b.cross(&self.w, &f.v);
        Twist {
            w: b.add3(&wn, &vf),
            v: wf,
        }
    }
    /// Power pairing of a twist with a force: ω·n + v·f.
    fn dot(&self, b: &mut Builder, f: &Twist) -> Expr {
        let x = b.g.dot(&self.w, &f.w);
        let y = b.g.dot(&self.v, &f.v);
        b.g.add(x, y)
    }
}

/// M by the composite-rigid-body algorithm in body frames: the composite inertia of bodies k…n−1 in frame k,
/// I^c_k = I_k + X(I^c_{k+1}), gives M_kk = S_kᵀ I^c_k S_k, and the force I^c_k S_k carried down the chain
/// gives M_jk = S_jᵀ F for j < k.
fn composite_mass_matrix(
    b: &mut Builder,
    chain: &Chain,
    params: &[BodyParams],
    local_r: &[Mat3],
    local_p: &[Vec3],
    seal: bool,
) -> Vec<Expr> {
    let n = chain.joints.len();
    let zero = b.g.zero();
    let axis: Vec<Twist> = chain
        .joints
        .iter()
        .map(|j| {
            let a = b.cvec(j.axis);
            match j.motion {
                Motion::Revolute => Twist { w: a, v: [zero; 3] },
                Motion::Prismatic => Twist { w: [zero; 3], v: a },
            }
        })
        .collect();
    let mut m = vec![zero; n * n];
    let mut composite: Option<BodyParams> = None;
    for k in (0..n).rev() {
        // I^c_k = I_k + (I^c_{k+1} expressed in frame k).
        let own = &params[k];
        let c = match composite.take() {
            None => BodyParams {
                m: own.m,
                h: own.h,
                i: own.i,
            },
            Some(child) => {
                let moved = child.transformed(b, &local_r[k + 1], &local_p[k + 1]);
                let moved = if seal {
                    BodyParams {
                        m: moved.m,
                        h: moved.h.map(|e| b.g.seal(e)),
                        i: moved.i.map(|r| r.map(|e| b.g.seal(e))),
                    }
                } else {
                    moved
                };
                BodyParams {
                    m: b.g.add(own.m, moved.m),
                    h: b.add3(&own.h, &moved.h),
                    i: [0, 1, 2].map(|r| [0, 1, 2].map(|s| b.g.add(own.i[r][s], moved.i[r][s]))),
                }
            }
        };
        let mut force = c.apply(b, &axis[k]);
        m[k * n + k] = axis[k].dot(b, &force);
        for j in (0..k).rev() {
            // The force in frame j + 1 expressed in frame j: n' = R n + p × R f, f' = R f.
            let (r, p) = (&local_r[j + 1], &local_p[j + 1]);
            let rf = b.mat_vec(r, &force.v);
            let rn = b.mat_vec(r, &force.w);
            let pf = b.cross(p, &rf);
            force = Twist {
                w: b.add3(&rn, &pf),
                v: rf,
            };
            if seal {
                force = force.sealed(b);
            }
            let e = axis[j].dot(b, &force);
            m[j * n + k] = e;
            m[k * n + j] = e;
        }
        composite = Some(c);
    }
    m
}

impl BodyParams {
    /// The parameters of the same mass distribution in a parent frame, where this frame sits at rotation
    /// `r`, origin `p`: m' = m, h' = R h + m p, I' = R I Rᵀ + m(|p|² 1 − p pᵀ) + 2 (p·Rh) 1 − p (Rh)ᵀ − (Rh) pᵀ.
    fn transformed(&self, b: &mut Builder, r: &Mat3, p: &Vec3) -> BodyParams {
        let rh = b.mat_vec(r, &self.h);
        let mp = p.map(|x| b.g.mul(self.m, x));
        let h = b.add3(&rh, &mp);
        // R I Rᵀ
        let ri = b.mat_mul(r, &self.i);
        let mut i = [[b.g.zero(); 3]; 3];
        let pp = b.g.dot(p, p);
        let m_pp = b.g.mul(self.m, pp);
        let p_rh = b.g.dot(p, &rh);
        for x in 0..3 {
            for y in x..3 {
                let row = ri[x];
                let col = [r[y][0], r[y][1], r[y][2]];
                let mut e = b.g.dot(&row, &col);
                let pxpy = b.g.mul(p[x], p[y]);
                let m_pxpy = b.g.mul(self.m, pxpy);
                e = b.g.sub(e, m_pxpy);
                let a1 = b.g.mul(p[x], rh[y]);
                let a2 = b.g.mul(rh[x], p[y]);
                e = b.g.sub(e, a1);
                e = b.g.sub(e, a2);
                if x == y {
                    e = b.g.add(e, m_pp);
                    e = b.g.add_scaled(e, 2.0, p_rh);
                }
                i[x][y] = e;
                i[y][x] = e;
            }
        }
        BodyParams { m: self.m, h, i }
    }
}

/// C from Christoffel symbols of the first kind (2.35), by exact differentiation of M at fixed parameters:
/// c_kj = Σ_i ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k) q̇_i. The generator uses the equal and much cheaper
/// Newton–Euler form; this literal one checks it.
pub fn christoffel_coriolis(g: &mut Graph, m: &[Expr], q: &[Var], qd: &[Var]) -> Vec<Expr> {
    let n = q.len();
    let dm: Vec<Vec<Expr>> = q
        .iter()
        .map(|&qi| {
            m.iter()
                .map(|&e| {
                    let d = g.diff(e, qi);
                    g.seal(d)
                })
                .collect()
        })
        .collect();
    let mut c = vec![g.zero(); n * n];
    for k in 0..n {
        for j in 0..n {
            let mut acc = g.zero();
            for i in 0..n {
                let s = g.add(dm[i][k * n + j], dm[j][k * n + i]);
                let s = g.sub(s, dm[k][i * n + j]);
                let qdi = g.var_expr(qd[i]);
                let t = g.mul(s, qdi);
                acc = g.add_scaled(acc, 0.5, t);
            }
            c[k * n + j] = acc;
        }
    }
    c
}

const STD_FIELDS: [&str; 10] = [
    "m", "mx", "my", "mz", "ixx", "ixy", "iyy", "ixz", "iyz", "izz",
];
const INERTIA_FIELDS: [&str; 6] = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];

/// Derives the symbolic model of a chain.
pub fn derive(chain: &Chain, options: &Options) -> SymbolicModel {
    let n = chain.joints.len();
    let mut b = Builder { g: Graph::new() };
    let state = |prefix: &str, b: &mut Builder| -> (Vec<Var>, Vec<Expr>) {
        chain
            .joints
            .iter()
            .map(|j| b.g.var(format!("{prefix}{}", j.name)))
            .unzip()
    };
    let (q, q_e) = state("q:", &mut b);
    let (qd, qd_e) = state("qd:", &mut b);
    let (v, v_e) = state("v:", &mut b);
    let (a, a_e) = state("a:", &mut b);

    // Parameters: 10 constant standard parameters per body, then each annotated element's varying ones.
    let mut phi0_all = Vec::new();
    let mut phi1_all = Vec::new();
    let mut phi2_all = Vec::new();
    let mut params = Vec::with_capacity(n);
    for body in &chain.bodies {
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
                phi0_all.push(Parameter { name, var, value });
                e
            })
            .collect();
        // [m, mx, my, mz, ixx, ixy, iyy, ixz, iyz, izz]
        let mut p = BodyParams {
            m: vars[0],
            h: [vars[1], vars[2], vars[3]],
            i: [
                [vars[4], vars[5], vars[7]],
                [vars[5], vars[6], vars[8]],
                [vars[7], vars[8], vars[9]],
            ],
        };
        for el in &body.varying {
            if let Some(m0) = el.mass {
                let name = format!("{}.m", el.link);
                let (var, m) = b.g.var(name.clone());
                phi1_all.push(Parameter {
                    name: name.clone(),
                    var,
                    value: m0,
                });
                let (var2, _) = b.g.var(format!("{name}_dot"));
                phi2_all.push(Parameter {
                    name: format!("{name}_dot"),
                    var: var2,
                    value: 0.0,
                });
                // m enters as a point mass at the fixed centre of mass: m, m c, m(|c|² 1 − c cᵀ).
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
            if let Some(i0) = el.inertia {
                let mut iv = [b.g.zero(); 6];
                for (k, field) in INERTIA_FIELDS.iter().enumerate() {
                    let name = format!("{}.{field}", el.link);
                    let (var, e) = b.g.var(name.clone());
                    phi1_all.push(Parameter {
                        name: name.clone(),
                        var,
                        value: i0[k],
                    });
                    let (var2, _) = b.g.var(format!("{name}_dot"));
                    phi2_all.push(Parameter {
                        name: format!("{name}_dot"),
                        var: var2,
                        value: 0.0,
                    });
                    iv[k] = e;
                }
                // R I Rᵀ with R the fixed rotation of the inertial frame into the body frame.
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
        }
        params.push(p);
    }

    // Local transforms: body k's frame in body k−1's (or the root's) frame.
    let mut local_r = Vec::with_capacity(n);
    let mut local_p = Vec::with_capacity(n);
    for (k, joint) in chain.joints.iter().enumerate() {
        let ro = b.cmat(joint.origin.r);
        let po = b.cvec(joint.origin.p);
        match joint.motion {
            Motion::Revolute => {
                let rot = b.rotation(joint.axis, q_e[k]);
                local_r.push(b.mat_mul(&ro, &rot));
                local_p.push(po);
            }
            Motion::Prismatic => {
                let axis_in_parent = crate::chain::mat_vec(&joint.origin.r, &joint.axis);
                let shift = axis_in_parent.map(|x| b.g.scale(x, q_e[k]));
                local_r.push(ro);
                local_p.push(b.add3(&po, &shift));
            }
        }
    }

    // Relative transforms frame j → body b (b ≥ j), and root → body b.
    // rel[j][b] = (R, p): body b's frame in frame j.
    let mut rel: Vec<Vec<(Mat3, Vec3)>> = Vec::with_capacity(n);
    for j in 0..n {
        let mut row = Vec::with_capacity(n - j);
        let ident = b.identity();
        let zero = [b.g.zero(); 3];
        row.push((ident, zero));
        for body in j + 1..n {
            let (r_prev, p_prev) = *row.last().unwrap();
            let r = b.mat_mul(&r_prev, &local_r[body]);
            let step = b.mat_vec(&r_prev, &local_p[body]);
            let p = b.add3(&p_prev, &step);
            row.push((r, p));
        }
        rel.push(row);
    }
    let mut world: Vec<(Mat3, Vec3)> = Vec::with_capacity(n);
    for body in 0..n {
        let (r_prev, p_prev) = match body {
            0 => (b.identity(), [b.g.zero(); 3]),
            _ => world[body - 1],
        };
        let r = b.mat_mul(&r_prev, &local_r[body]);
        let step = b.mat_vec(&r_prev, &local_p[body]);
        let p = b.add3(&p_prev, &step);
        world.push((r, p));
    }

    // Body-frame Jacobian columns: jw[b][j], jo[b][j] for j ≤ b.
    let mut jw: Vec<Vec<Vec3>> = Vec::with_capacity(n);
    let mut jo: Vec<Vec<Vec3>> = Vec::with_capacity(n);
    for body in 0..n {
        let mut w_cols = Vec::with_capacity(body + 1);
        let mut o_cols = Vec::with_capacity(body + 1);
        for (j, joint) in chain.joints.iter().enumerate().take(body + 1) {
            let (r, p) = rel[j][body - j];
            let axis = b.cvec(joint.axis);
            match joint.motion {
                Motion::Revolute => {
                    w_cols.push(b.mat_t_vec(&r, &axis));
                    let lin = b.cross(&axis, &p);
                    o_cols.push(b.mat_t_vec(&r, &lin));
                }
                Motion::Prismatic => {
                    w_cols.push([b.g.zero(); 3]);
                    o_cols.push(b.mat_t_vec(&r, &axis));
                }
            }
        }
        jw.push(w_cols);
        jo.push(o_cols);
    }

    // M (2.22), upper triangle, then mirrored.
    let mut m_full = vec![b.g.zero(); n * n];
    for i in 0..n {
        for j in i..n {
            let mut acc = b.g.zero();
            for body in j..n {
                let p = &params[body];
                let (oi, oj) = (jo[body][i], jo[body][j]);
                let (wi, wj) = (jw[body][i], jw[body][j]);
                let oo = b.g.dot(&oi, &oj);
                let t1 = b.g.mul(p.m, oo);
                let c1 = b.cross(&oi, &wj);
                let c2 = b.cross(&oj, &wi);
                let cs = b.add3(&c1, &c2);
                let t2 = b.g.dot(&p.h, &cs);
                let iw = b.mat_vec(&p.i, &wj);
                let t3 = b.g.dot(&wi, &iw);
                let s = b.g.add(t1, t2);
                let s = b.g.add(s, t3);
                acc = b.g.add(acc, s);
            }
            m_full[i * n + j] = acc;
            m_full[j * n + i] = acc;
        }
    }
    // The same M by the composite-rigid-body recursion, O(n²), plain and with its composite inertias and
    // forces sealed (each step then costs a fixed number of operations, but sums no longer cancel across
    // steps): often fewer operations. Keep the cheapest (after the constant parameters are folded in); all
    // are exact, and C, F and the Christoffel regressor are tried from each.
    let m_forms: Vec<Vec<Expr>> = vec![
        m_full.clone(),
        composite_mass_matrix(&mut b, chain, &params, &local_r, &local_p, false),
        composite_mass_matrix(&mut b, chain, &params, &local_r, &local_p, true),
    ];
    let cost = |g: &Graph, es: &[Expr]| {
        let k = g.op_count(es);
        k.adds + k.muls + k.trig
    };
    let cheapest = |g: &Graph, forms: &[Vec<Expr>]| -> usize {
        let costs: Vec<usize> = forms.iter().map(|f| cost(g, f)).collect();
        (0..forms.len()).min_by_key(|&k| costs[k]).unwrap_or(0)
    };
    {
        let values: HashMap<Var, Expr> = phi0_all
            .iter()
            .map(|p| (p.var, b.g.constant(p.value)))
            .collect();
        let mut memo = HashMap::new();
        let folded: Vec<Vec<Expr>> = m_forms
            .iter()
            .map(|m| {
                m.iter()
                    .map(|&e| b.g.substitute(e, &values, &mut memo))
                    .collect()
            })
            .collect();
        m_full = m_forms[cheapest(&b.g, &folded)].clone();
    }

    // Potential energy V = −Σ gᵀ (m p + R h) and g = ∂V/∂q (E21: with a plus sign in (2.33)).
    let grav = b.cvec(options.gravity);
    let mut potential = b.g.zero();
    for (body, (r, p)) in world.iter().enumerate() {
        let bp = &params[body];
        let rh = b.mat_vec(r, &bp.h);
        let mp = p.map(|x| b.g.mul(bp.m, x));
        let pos = b.add3(&mp, &rh);
        let e = b.g.dot(&grav, &pos);
        potential = b.g.sub(potential, e);
    }
    let gravity_general: Vec<Expr> = q.iter().map(|&qi| b.g.diff(potential, qi)).collect();

    // F = Σ ∂M/∂φ1ᵢ φ2ᵢ (2.43), from whichever form of M gives the cheaper F (F holds no φ0).
    let mass_rate_of = |b: &mut Builder, m: &[Expr]| -> Vec<Expr> {
        let mut f = vec![b.g.zero(); n * n];
        for (p1, p2) in phi1_all.iter().zip(&phi2_all) {
            let rate = b.g.var_expr(p2.var);
            for (idx, &e) in m.iter().enumerate() {
                let d = b.g.diff(e, p1.var);
                let t = b.g.mul(d, rate);
                f[idx] = b.g.add(f[idx], t);
            }
        }
        f
    };
    let mass_rate_general = {
        let forms: Vec<Vec<Expr>> = m_forms.iter().map(|m| mass_rate_of(&mut b, m)).collect();
        forms[cheapest(&b.g, &forms)].clone()
    };

    // The rate of each body's parameters, İ_b: its φ1-part with φ1 replaced by φ2 (and φ0 by 0), so that
    // F v = Σ_b J_bᵀ İ_b J_b v.
    let mut rate_of: HashMap<Var, Expr> = HashMap::new();
    for p in &phi0_all {
        rate_of.insert(p.var, b.g.zero());
    }
    for (p1, p2) in phi1_all.iter().zip(&phi2_all) {
        let r = b.g.var_expr(p2.var);
        rate_of.insert(p1.var, r);
    }
    let mut memo = HashMap::new();
    let rates: Vec<BodyParams> = params
        .iter()
        .map(|p| BodyParams {
            m: b.g.substitute(p.m, &rate_of, &mut memo),
            h: p.h.map(|e| b.g.substitute(e, &rate_of, &mut memo)),
            i: p.i
                .map(|row| row.map(|e| b.g.substitute(e, &rate_of, &mut memo))),
        })
        .collect();

    // C and the regressor's τ from the body-frame Newton–Euler terms. With body twists V_b = J_b q̇ and
    // body spatial inertias I_b, M = Σ_b J_bᵀ I_b J_b, and the Coriolis torque is
    // h(q̇) = Σ_b J_bᵀ (I_b J̇_b q̇ + V_b ×* I_b V_b). The Christoffel C of (2.35) is the unique C(q, x) y
    // that is bilinear and symmetric in (x, y) (Γ_ijk = Γ_jik) with C(q, q̇) q̇ = h(q̇): the polar form
    // Q(x, y) = Σ_b J_bᵀ [½ I_b (J̇_b(x) y + J̇_b(y) x) + ½ (V_b(x) ×* I_b V_b(y) + V_b(y) ×* I_b V_b(x))].
    // J̇_b(x) has columns J_{b,j} × Σ_{j<k≤b} J_{b,k} x_k, so column j of C = Q(q̇, e_j) is
    // Σ_b J_bᵀ ½ [I_b (J_{b,j} × (V_b − 2 P_{b,j})) + V_b ×* I_b J_{b,j} + J_{b,j} ×* I_b V_b],
    // P_{b,j} = Σ_{i<j} J_{b,i} q̇_i. This costs O(n³) where differentiating M costs O(n⁵).
    let mut coriolis_general = vec![b.g.zero(); n * n];
    let mut tau: Vec<Expr> = vec![b.g.zero(); n];
    for body in 0..n {
        let cols: Vec<Twist> = (0..=body)
            .map(|j| Twist {
                w: jw[body][j],
                v: jo[body][j],
            })
            .collect();
        let p = &params[body];
        let twist_of = |b: &mut Builder, x: &[Expr]| -> (Twist, Vec<Twist>) {
            // V_b(x) and the prefix sums P_{b,j}(x) = Σ_{i<j} J_{b,i} x_i.
            let mut acc = Twist::zero(b);
            let mut prefix = Vec::with_capacity(cols.len());
            for (j, c) in cols.iter().enumerate() {
                prefix.push(acc);
                let s = c.scale(b, x[j]);
                acc = acc.add(b, &s);
            }
            (acc, prefix)
        };
        let (vq, pq) = twist_of(&mut b, &qd_e);
        let (vv, pv) = twist_of(&mut b, &v_e);
        let ivq = p.apply(&mut b, &vq);
        let ivv = p.apply(&mut b, &vv);
        // C.
        for (j, cj) in cols.iter().enumerate() {
            let two_p = pq[j].scale_const(&mut b, 2.0);
            let d = vq.sub(&mut b, &two_p);
            let gamma = cj.cross(&mut b, &d);
            let ig = p.apply(&mut b, &gamma);
            let ij = p.apply(&mut b, cj);
            let t1 = vq.cross_force(&mut b, &ij);
            let t2 = cj.cross_force(&mut b, &ivq);
            let sum = ig.add(&mut b, &t1).add(&mut b, &t2);
            for (i, ci) in cols.iter().enumerate() {
                let proj = ci.dot(&mut b, &sum);
                coriolis_general[i * n + j] =
                    b.g.add_scaled(coriolis_general[i * n + j], 0.5, proj);
            }
        }
        // τ = M a + C(q, q̇) v + F v + g: the body force
        // F_b = I_b (J_b a + ½ (J̇_b(q̇) v + J̇_b(v) q̇) − (0, R_bᵀ g0)) + ½ (V(q̇) ×* I_b V(v) + V(v) ×* I_b V(q̇))
        //       + İ_b V(v), mapped to the joints by J_bᵀ.
        let mut alpha = Twist::zero(&mut b);
        for (j, cj) in cols.iter().enumerate() {
            let s = cj.scale(&mut b, a_e[j]);
            alpha = alpha.add(&mut b, &s);
            // J_j × ((V(q̇) − P_j(q̇)) v_j + (V(v) − P_j(v)) q̇_j), halved.
            let dq = vq.sub(&mut b, &pq[j]).scale(&mut b, v_e[j]);
            let dv = vv.sub(&mut b, &pv[j]).scale(&mut b, qd_e[j]);
            let both = dq.add(&mut b, &dv);
            let cr = cj.cross(&mut b, &both).scale_const(&mut b, 0.5);
            alpha = alpha.add(&mut b, &cr);
        }
        let (rw, _) = &world[body];
        let g_body = b.mat_t_vec(rw, &grav);
        let zero3 = [b.g.zero(); 3];
        let minus_g = Twist {
            w: zero3,
            v: g_body.map(|e| b.g.neg(e)),
        };
        let acc = alpha.add(&mut b, &minus_g);
        let f_inertial = p.apply(&mut b, &acc);
        let c1 = vq.cross_force(&mut b, &ivv);
        let c2 = vv.cross_force(&mut b, &ivq);
        let cc = c1.add(&mut b, &c2).scale_const(&mut b, 0.5);
        let f_rate = rates[body].apply(&mut b, &vv);
        let force = f_inertial.add(&mut b, &cc).add(&mut b, &f_rate);
        for (i, ci) in cols.iter().enumerate() {
            let proj = ci.dot(&mut b, &force);
            tau[i] = b.g.add(tau[i], proj);
        }
    }
    let columns = |b: &mut Builder, tau: &[Expr], ps: &[Parameter]| -> Vec<Vec<Expr>> {
        ps.iter()
            .map(|p| tau.iter().map(|&t| b.g.diff(t, p.var)).collect())
            .collect()
    };
    let ne = (
        coriolis_general.clone(),
        columns(&mut b, &tau, &phi0_all),
        columns(&mut b, &tau, &phi1_all),
        columns(&mut b, &tau, &phi2_all),
    );
    // The same τ by the unrolled recursion.
    let links = recursive::links(&mut b, chain, &q_e);
    let tau_rec = recursive::regressor_torque(
        &mut b,
        &links,
        &params,
        &rates,
        &qd_e,
        &v_e,
        &a_e,
        options.gravity,
    );
    let coriolis_rec = recursive::coriolis(&mut b, &links, &params, &qd_e);
    let rec = (
        columns(&mut b, &tau_rec, &phi0_all),
        columns(&mut b, &tau_rec, &phi1_all),
        columns(&mut b, &tau_rec, &phi2_all),
    );
    // The Christoffel form, and τ = M a + C v + F v + g with it.
    // With each form of M (they differ in shape, so their derivatives do too).
    let christoffel: Vec<(Vec<Expr>, ColumnSets)> = match options.formulation {
        Formulation::NewtonEuler | Formulation::Recursive => Vec::new(),
        Formulation::Auto if n > CHRISTOFFEL_MAX_DOF => Vec::new(),
        _ => m_forms
            .iter()
            .map(|m| {
                let c = christoffel_coriolis(&mut b.g, m, &q, &qd);
                let mut tau_c = Vec::with_capacity(n);
                for i in 0..n {
                    let mut acc = gravity_general[i];
                    for j in 0..n {
                        let ma = b.g.mul(m[i * n + j], a_e[j]);
                        let cf = b.g.add(c[i * n + j], mass_rate_general[i * n + j]);
                        let cv = b.g.mul(cf, v_e[j]);
                        acc = b.g.add(acc, ma);
                        acc = b.g.add(acc, cv);
                    }
                    tau_c.push(acc);
                }
                let cols = (
                    columns(&mut b, &tau_c, &phi0_all),
                    columns(&mut b, &tau_c, &phi1_all),
                    columns(&mut b, &tau_c, &phi2_all),
                );
                (c, cols)
            })
            .collect(),
    };
    // Drop parameters whose column is identically zero: structurally, or (trigonometric identities the
    // graph does not apply) at every one of many random states.
    let state_vars: Vec<Var> = q.iter().chain(&qd).chain(&v).chain(&a).copied().collect();
    let keep0 = nonzero_columns(&b.g, &ne.1, &state_vars);
    let keep1 = nonzero_columns(&b.g, &ne.2, &state_vars);

    // Fold the constant parameters into M, C, F, g.
    let values: HashMap<Var, Expr> = phi0_all
        .iter()
        .map(|p| (p.var, b.g.constant(p.value)))
        .collect();
    let mut memo = HashMap::new();
    let mut fold = |g: &mut Graph, es: &[Expr]| -> Vec<Expr> {
        es.iter()
            .map(|&e| g.substitute(e, &values, &mut memo))
            .collect()
    };
    let mass_matrix = fold(&mut b.g, &m_full);
    let mut coriolis = fold(&mut b.g, &ne.0);
    let mass_rate_term = fold(&mut b.g, &mass_rate_general);
    let gravity_term = fold(&mut b.g, &gravity_general);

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
    let (mut y0, mut y1, mut y2) = (
        row_major(&ne.1, &keep0),
        row_major(&ne.2, &keep1),
        row_major(&ne.3, &keep1),
    );
    let all = |a: &[Expr], b: &[Expr], c: &[Expr]| {
        a.iter().chain(b).chain(c).copied().collect::<Vec<_>>()
    };
    {
        let (z0, z1, z2) = (
            row_major(&rec.0, &keep0),
            row_major(&rec.1, &keep1),
            row_major(&rec.2, &keep1),
        );
        let force = options.formulation == Formulation::Recursive;
        let auto = options.formulation == Formulation::Auto;
        let c_folded = fold(&mut b.g, &coriolis_rec);
        if force || (auto && cost(&b.g, &c_folded) < cost(&b.g, &coriolis)) {
            coriolis = c_folded;
        }
        if force || (auto && cost(&b.g, &all(&z0, &z1, &z2)) < cost(&b.g, &all(&y0, &y1, &y2))) {
            (y0, y1, y2) = (z0, z1, z2);
        }
    }
    // Each term in the cheapest form (or the one asked for).
    for (k, (c, (c0, c1, c2))) in christoffel.into_iter().enumerate() {
        // Asked for the Christoffel form: the first candidate replaces Newton–Euler regardless.
        let force = options.formulation == Formulation::Christoffel && k == 0;
        let c_folded = fold(&mut b.g, &c);
        if force || cost(&b.g, &c_folded) < cost(&b.g, &coriolis) {
            coriolis = c_folded;
        }
        let (z0, z1, z2) = (
            row_major(&c0, &keep0),
            row_major(&c1, &keep1),
            row_major(&c2, &keep1),
        );
        if force || cost(&b.g, &all(&z0, &z1, &z2)) < cost(&b.g, &all(&y0, &y1, &y2)) {
            (y0, y1, y2) = (z0, z1, z2);
        }
    }
    let pick = |ps: &[Parameter], keep: &[bool]| -> Vec<Parameter> {
        ps.iter()
            .zip(keep)
            .filter(|(_, &k)| k)
            .map(|(p, _)| p.clone())
            .collect()
    };
    SymbolicModel {
        robot: chain.robot.clone(),
        joints: chain.joints.iter().map(|j| j.name.clone()).collect(),
        q,
        qd,
        v,
        a,
        phi0: pick(&phi0_all, &keep0),
        phi1: pick(&phi1_all, &keep1),
        phi2: pick(&phi2_all, &keep1),
        phi0_all,
        gravity: options.gravity,
        mass_matrix,
        coriolis,
        mass_rate_term,
        gravity_term,
        y0,
        y1,
        y2,
        mass_matrix_forms: m_forms,
        graph: b.g,
    }
}

/// Which columns are not identically zero. A column that is structurally zero is dropped; one that is not
/// is evaluated at random states, and dropped if it vanishes (to 1e-13 of the largest entry) at all of them.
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
            assert_eq!(ne.y0.len(), ch.y0.len());
            assert_eq!(rec.y0.len(), ch.y0.len());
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
                    phi1: v(ne.phi1.len()),
                    phi2: v(ne.phi2.len()),
                };
                let (x, y, z) = (
                    te.eval(&state).unwrap(),
                    tc.eval(&state).unwrap(),
                    tr.eval(&state).unwrap(),
                );
                for (what, a, b) in [
                    ("C", &x.coriolis, &y.coriolis),
                    ("Y0", &x.y0, &y.y0),
                    ("Y1", &x.y1, &y.y1),
                    ("Y2", &x.y2, &y.y2),
                    ("recursive C", &z.coriolis, &y.coriolis),
                    ("recursive Y0", &z.y0, &y.y0),
                    ("recursive Y1", &z.y1, &y.y1),
                    ("recursive Y2", &z.y2, &y.y2),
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
