//! Spatial algebra on the expression graph: 3-vectors and matrices of expressions, rotations, twists and
//! forces in body frames (Featherstone's motion and force vectors, (ω, v) and (n, f)), and the inertial
//! parameters of a body as the spatial inertia that maps one to the other.

use crate::sym::{Expr, Graph};

/// A 3-vector of expressions.
pub(super) type Vec3 = [Expr; 3];
/// A 3×3 matrix of expressions, row-major.
pub(super) type Mat3 = [[Expr; 3]; 3];

/// The graph under construction, with the 3-D algebra on it.
pub(super) struct Builder {
    pub(super) g: Graph,
}

impl Builder {
    pub(super) fn c(&mut self, x: f64) -> Expr {
        self.g.constant(x)
    }
    pub(super) fn cvec(&mut self, v: [f64; 3]) -> Vec3 {
        v.map(|x| self.c(x))
    }
    pub(super) fn cmat(&mut self, m: [[f64; 3]; 3]) -> Mat3 {
        m.map(|row| row.map(|x| self.c(x)))
    }
    pub(super) fn identity(&mut self) -> Mat3 {
        self.cmat([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    }
    pub(super) fn mat_mul(&mut self, a: &Mat3, b: &Mat3) -> Mat3 {
        let mut out = [[self.g.zero(); 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let col = [b[0][j], b[1][j], b[2][j]];
                out[i][j] = self.g.dot(&a[i], &col);
            }
        }
        out
    }
    pub(super) fn mat_vec(&mut self, a: &Mat3, v: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| self.g.dot(&a[i], v))
    }
    pub(super) fn mat_t_vec(&mut self, a: &Mat3, v: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| {
            let col = [a[0][i], a[1][i], a[2][i]];
            self.g.dot(&col, v)
        })
    }
    pub(super) fn add3(&mut self, a: &Vec3, b: &Vec3) -> Vec3 {
        [0, 1, 2].map(|i| self.g.add(a[i], b[i]))
    }
    pub(super) fn cross(&mut self, a: &Vec3, b: &Vec3) -> Vec3 {
        let mut comp = |i: usize, j: usize| {
            let x = self.g.mul(a[i], b[j]);
            let y = self.g.mul(a[j], b[i]);
            self.g.sub(x, y)
        };
        [comp(1, 2), comp(2, 0), comp(0, 1)]
    }
    /// Rotation by angle `q` about unit `k`: cos q 1 + sin q \[k\]× + (1 − cos q) k kᵀ (Rodrigues).
    pub(super) fn rotation(&mut self, k: [f64; 3], q: Expr) -> Mat3 {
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
#[derive(Clone, Copy)]
pub(super) struct BodyParams {
    /// Mass.
    pub(super) m: Expr,
    /// First moment m c.
    pub(super) h: Vec3,
    /// Inertia about the origin, the full symmetric matrix.
    pub(super) i: Mat3,
}

impl BodyParams {
    /// The parameters of both mass distributions together (given in the same frame).
    pub(super) fn add(&self, b: &mut Builder, o: &BodyParams) -> BodyParams {
        BodyParams {
            m: b.g.add(self.m, o.m),
            h: b.add3(&self.h, &o.h),
            i: [0, 1, 2].map(|r| [0, 1, 2].map(|s| b.g.add(self.i[r][s], o.i[r][s]))),
        }
    }

    /// The parameters with the first moment and inertia sealed, so that a recursion carrying them costs
    /// O(1) a step (the mass, a plain sum of parameters that no transform multiplies, stays as it is).
    pub(super) fn sealed(&self, b: &mut Builder) -> BodyParams {
        BodyParams {
            m: self.m,
            h: self.h.map(|e| b.g.seal(e)),
            i: self.i.map(|r| r.map(|e| b.g.seal(e))),
        }
    }

    /// The spatial inertia times a twist, about the body origin in the body frame:
    /// I (ω, v) = (I_o ω + h × v, m v − h × ω).
    pub(super) fn apply(&self, b: &mut Builder, t: &Twist) -> Twist {
        let iw = b.mat_vec(&self.i, &t.w);
        let hv = b.cross(&self.h, &t.v);
        let hw = b.cross(&self.h, &t.w);
        let mv = t.v.map(|e| b.g.mul(self.m, e));
        Twist {
            w: b.add3(&iw, &hv),
            v: [0, 1, 2].map(|k| b.g.sub(mv[k], hw[k])),
        }
    }

    /// The parameters in a frame turned about coordinate axis `k` by the rotation whose block on the other
    /// two axes (i, j) = (k+1, k+2) mod 3 is [[c, −s], [s, c]]: R I Rᵀ with I's block on (i, j) turned by
    /// the double angle, a' = ½(a + d) + ½(a − d) cos 2θ − b sin 2θ, b' = ½(a − d) sin 2θ + b cos 2θ, d' =
    /// a + d − a' (12 operations where the product R I Rᵀ takes 21), its column on axis k and the first
    /// moment turned as vectors, I_kk and the mass as they are.
    pub(super) fn turned(&self, b: &mut Builder, k: usize, c: Expr, s: Expr) -> BodyParams {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let cc = b.g.mul(c, c);
        let ss = b.g.mul(s, s);
        let cos2 = b.g.sub(cc, ss);
        let cs = b.g.mul(c, s);
        let sin2 = b.g.scale(2.0, cs);
        let turn = |b: &mut Builder, x: Expr, y: Expr| {
            let (cx, sy) = (b.g.mul(c, x), b.g.mul(s, y));
            let (sx, cy) = (b.g.mul(s, x), b.g.mul(c, y));
            (b.g.sub(cx, sy), b.g.add(sx, cy))
        };
        let (a, bb, d) = (self.i[i][i], self.i[i][j], self.i[j][j]);
        let sum = b.g.add(a, d);
        let mean = b.g.scale(0.5, sum);
        let diff = b.g.sub(a, d);
        let half_diff = b.g.scale(0.5, diff);
        let u_c = b.g.mul(half_diff, cos2);
        let b_s = b.g.mul(bb, sin2);
        let t = b.g.sub(u_c, b_s);
        let t = b.g.seal(t);
        let a2 = b.g.add(mean, t);
        let d2 = b.g.sub(mean, t);
        let u_s = b.g.mul(half_diff, sin2);
        let b_c = b.g.mul(bb, cos2);
        let b2 = b.g.add(u_s, b_c);
        let (ik, jk) = turn(b, self.i[i][k], self.i[j][k]);
        let (hi, hj) = turn(b, self.h[i], self.h[j]);
        let mut inertia = self.i;
        inertia[i][i] = a2;
        inertia[j][j] = d2;
        inertia[i][j] = b2;
        inertia[j][i] = b2;
        inertia[i][k] = ik;
        inertia[k][i] = ik;
        inertia[j][k] = jk;
        inertia[k][j] = jk;
        let mut h = self.h;
        h[i] = hi;
        h[j] = hj;
        BodyParams {
            m: self.m,
            h,
            i: inertia,
        }
    }

    /// The parameters of the same mass distribution in a parent frame, where this frame sits at rotation
    /// `r`, origin `p`: m' = m, h' = R h + m p, I' = R I Rᵀ + m(|p|² 1 − p pᵀ) + 2 (p·Rh) 1 − p (Rh)ᵀ − (Rh) pᵀ.
    pub(super) fn transformed(&self, b: &mut Builder, r: &Mat3, p: &Vec3) -> BodyParams {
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

/// A spatial vector in a body frame: a twist (ω, v) or, for forces, (moment, force).
#[derive(Clone, Copy)]
pub(super) struct Twist {
    /// Angular part ω (or moment n).
    pub(super) w: Vec3,
    /// Linear part v (or force f).
    pub(super) v: Vec3,
}

impl Twist {
    pub(super) fn zero(b: &mut Builder) -> Twist {
        let z = b.g.zero();
        Twist {
            w: [z; 3],
            v: [z; 3],
        }
    }
    pub(super) fn add(&self, b: &mut Builder, o: &Twist) -> Twist {
        Twist {
            w: b.add3(&self.w, &o.w),
            v: b.add3(&self.v, &o.v),
        }
    }
    pub(super) fn sub(&self, b: &mut Builder, o: &Twist) -> Twist {
        Twist {
            w: [0, 1, 2].map(|k| b.g.sub(self.w[k], o.w[k])),
            v: [0, 1, 2].map(|k| b.g.sub(self.v[k], o.v[k])),
        }
    }
    pub(super) fn scale(&self, b: &mut Builder, x: Expr) -> Twist {
        Twist {
            w: self.w.map(|e| b.g.mul(e, x)),
            v: self.v.map(|e| b.g.mul(e, x)),
        }
    }
    pub(super) fn scale_const(&self, b: &mut Builder, k: f64) -> Twist {
        Twist {
            w: self.w.map(|e| b.g.scale(k, e)),
            v: self.v.map(|e| b.g.scale(k, e)),
        }
    }
    /// Motion cross product self × o = (ω × ω', ω × v' + v × ω').
    pub(super) fn cross(&self, b: &mut Builder, o: &Twist) -> Twist {
        let ww = b.cross(&self.w, &o.w);
        let wv = b.cross(&self.w, &o.v);
        let vw = b.cross(&self.v, &o.w);
        Twist {
            w: ww,
            v: b.add3(&wv, &vw),
        }
    }
    /// Force cross product self ×* f = (ω × n + v × f, ω × f).
    pub(super) fn cross_force(&self, b: &mut Builder, f: &Twist) -> Twist {
        let wn = b.cross(&self.w, &f.w);
        let vf = b.cross(&self.v, &f.v);
        let wf = b.cross(&self.w, &f.v);
        Twist {
            w: b.add3(&wn, &vf),
            v: wf,
        }
    }
    /// Power pairing of a twist with a force: ω·n + v·f.
    pub(super) fn dot(&self, b: &mut Builder, f: &Twist) -> Expr {
        let x = b.g.dot(&self.w, &f.w);
        let y = b.g.dot(&self.v, &f.v);
        b.g.add(x, y)
    }

    /// A force (n, f) given in a child frame, expressed in the parent frame in which the child frame has
    /// rotation `r` and origin `p`: n' = R n + p × R f, f' = R f.
    pub(super) fn force_to_parent(&self, b: &mut Builder, r: &Mat3, p: &Vec3) -> Twist {
        let rf = b.mat_vec(r, &self.v);
        let rn = b.mat_vec(r, &self.w);
        let pf = b.cross(p, &rf);
        Twist {
            w: b.add3(&rn, &pf),
            v: rf,
        }
    }

    /// The twist with its components sealed.
    pub(super) fn sealed(&self, b: &mut Builder) -> Twist {
        Twist {
            w: self.w.map(|e| b.g.seal(e)),
            v: self.v.map(|e| b.g.seal(e)),
        }
    }
}
