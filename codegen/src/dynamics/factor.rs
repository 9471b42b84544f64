//! The last step of the derivation: sums rewritten so that evaluating them takes fewer operations, the
//! value unchanged (up to rounding).
//!
//! The graph keeps sums flat (`c + Σ kᵢ tᵢ`), which is what lets the derivation find its cancellations,
//! but flat sums evaluate badly: the polar forms of the recursion scale every product of a bilinear term
//! by ½, and the folded parameters by a link's offset, so that `0.5·a + 0.5·b` costs two multiplications
//! where `0.5·(a + b)` costs one (the Panda's regressor had 484 such coefficients, 328 of them ½), and a sum
//! and its negative (`0.5·a + 0.5·b` and `−0.5·a − 0.5·b`) are two sums where one would do. So every sum,
//! once nothing is derived from it any more:
//!
//! - has the terms that share a coefficient's magnitude k ≠ 1 gathered into one term k·(±a ± b …), the
//!   inner sum sealed ([`Graph::seal`]) so that it stays a term of its own and is shared by every sum that
//!   gathers the same terms;
//! - is a sealed sum whose first term has coefficient +1 or its negative: `−a + b` becomes `−(a − b)`, which
//!   shares `a − b` with the sum `a − b` wherever that occurs; the sign is free where the negative is a term
//!   of a further sum (which subtracts it) and a factor of a product (whose sign is that sum's).
//!
//! The rewrite is a function of each node alone (memoised), so a subexpression shared by several terms is
//! rewritten once, to the same node, in all of them: `terms()` still equals the separate methods to the bit.

use std::collections::HashMap;

use crate::sym::{Expr, Graph, Node, Num};

/// The memoised rewrite: one for every term of a model, so that their shared nodes stay shared.
#[derive(Default)]
pub(super) struct Factor {
    /// The rewrite of each node rewritten so far, by its index.
    memo: Vec<Option<Expr>>,
}

impl Factor {
    /// `es` rewritten, in order (the graph grows in the same order on every run).
    pub(super) fn apply(&mut self, g: &mut Graph, es: &[Expr]) -> Vec<Expr> {
        es.iter().map(|&e| self.expr(g, e)).collect()
    }

    fn expr(&mut self, g: &mut Graph, e: Expr) -> Expr {
        if let Some(&Some(r)) = self.memo.get(e.index()) {
            return r;
        }
        let rebuilt = g.rebuild(e, &mut |g, child| self.expr(g, child));
        let r = match g.node(rebuilt).clone() {
            Node::Sum {
                constant, terms, ..
            } => factored(g, constant.get(), &terms),
            _ => rebuilt,
        };
        if self.memo.len() <= e.index() {
            self.memo.resize(g.len(), None);
        }
        self.memo[e.index()] = Some(r);
        r
    }
}

/// `c + Σ kᵢ tᵢ` with equal coefficient magnitudes gathered and the sign of the first term taken out.
fn factored(g: &mut Graph, c: f64, terms: &[(Num, Expr)]) -> Expr {
    let gathered = gather(g, terms);
    if gathered.len() + usize::from(c != 0.0) < 2 {
        return linear(g, c, &gathered);
    }
    // Sealed, whatever its sign, so that later sums do not merge its terms into theirs again.
    let sign = if gathered[0].0 < 0.0 { -1.0 } else { 1.0 };
    let positive: Vec<(f64, Expr)> = gathered.iter().map(|&(k, t)| (sign * k, t)).collect();
    let inner = linear(g, sign * c, &positive);
    let inner = g.seal(inner);
    g.scale(sign, inner)
}

/// The terms with each magnitude k ≠ 1 shared by two or more gathered into k·(sealed ±1 sum), in the order
/// of their first term; the others as they are.
fn gather(g: &mut Graph, terms: &[(Num, Expr)]) -> Vec<(f64, Expr)> {
    let mut groups: Vec<Vec<(f64, Expr)>> = Vec::new();
    let mut group_of: HashMap<u64, usize> = HashMap::new();
    for &(k, t) in terms {
        let k = k.get();
        let magnitude = k.abs();
        match group_of.get(&magnitude.to_bits()) {
            Some(&i) if magnitude != 1.0 => groups[i].push((k, t)),
            _ => {
                group_of.insert(magnitude.to_bits(), groups.len());
                groups.push(vec![(k, t)]);
            }
        }
    }
    groups
        .into_iter()
        .map(|members| match members.as_slice() {
            [one] => *one,
            [(lead, _), ..] => {
                let lead = *lead;
                let unit: Vec<(f64, Expr)> = members.iter().map(|&(k, t)| (k / lead, t)).collect();
                let inner = linear(g, 0.0, &unit);
                (lead, g.seal(inner))
            }
            [] => unreachable!("a group has a member"),
        })
        .collect()
}

/// `c + Σ kᵢ tᵢ` as the graph builds it.
fn linear(g: &mut Graph, c: f64, terms: &[(f64, Expr)]) -> Expr {
    let mut acc = g.constant(c);
    for &(k, t) in terms {
        acc = g.add_scaled(acc, k, t);
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::Factor;
    use crate::sym::{Graph, Node};

    /// `0.5·a + 0.5·b + c`: one multiplication, not two, and the same value.
    #[test]
    fn equal_coefficients_are_taken_out_once() {
        let mut g = Graph::new();
        let [a, b, c] = ["a", "b", "c"].map(|name| g.var(name).1);
        let half_a = g.scale(0.5, a);
        let half_b = g.scale(0.5, b);
        let e = g.sum([half_a, half_b, c]);
        let before = g.op_count(&[e]);
        let f = Factor::default().apply(&mut g, &[e]);
        let after = g.op_count(&f);
        assert_eq!((before.muls, before.adds), (2, 2));
        assert_eq!((after.muls, after.adds), (1, 2));
        let vars = [0.3, -1.7, 2.9];
        let (x, y) = (g.tape(&[e]).eval(&vars)[0], g.tape(&f).eval(&vars)[0]);
        assert!((x - y).abs() <= 1e-15 * x.abs(), "{x} {y}");
    }

    /// `a − 2b + 2c` and `−a + 2b − 2c`: one sum `a − 2·(b − c)`, the other its negation.
    #[test]
    fn a_sum_and_its_negative_are_one_sum() {
        let mut g = Graph::new();
        let [a, b, c] = ["a", "b", "c"].map(|name| g.var(name).1);
        let c2 = g.scale(2.0, c);
        let a_c = g.add(a, c2);
        let e = g.add_scaled(a_c, -2.0, b);
        let minus_e = g.neg(e);
        let f = Factor::default().apply(&mut g, &[e, minus_e]);
        let both = g.op_count(&f);
        let one = g.op_count(&f[..1]);
        assert_eq!(both, one, "the negative costs nothing of its own");
        assert_eq!((one.muls, one.adds), (1, 2));
        let reach = g.reachable(&f);
        let sums = (0..g.len())
            .filter(|&i| reach[i])
            .filter(|&i| {
                matches!(g.node(crate::sym::Expr::from_index(i)), Node::Sum { terms, .. } if terms.len() >= 2)
            })
            .count();
        assert_eq!(sums, 2, "a − 2·(…) and b − c, each once");
        let vars = [0.3, -1.7, 2.9];
        let values = g.tape(&f).eval(&vars);
        let expected = 0.3 - 2.0 * -1.7 + 2.0 * 2.9;
        assert_eq!(values, [expected, -expected]);
    }

    /// Every form of C derived for the Panda (each unfactored, as weighed): factored, fewer operations, and
    /// the same values at random states to rounding.
    #[test]
    fn the_pandas_coriolis_forms_factored_are_shorter_and_equal() {
        let urdf = include_str!("../../../tests/fixtures/reference/panda_arm.urdf");
        let mut model = crate::load("panda_arm.urdf", urdf, &Default::default()).unwrap();
        let forms: Vec<_> = model
            .coriolis_forms
            .iter()
            .map(|(_, c)| c.clone())
            .collect();
        let mut factor = Factor::default();
        let mut rng = crate::SplitMix64::new(0xfac);
        for c in forms {
            let f = factor.apply(&mut model.graph, &c);
            let (before, after) = (model.graph.op_count(&c), model.graph.op_count(&f));
            assert!(
                after.adds + after.muls < before.adds + before.muls,
                "{before:?} → {after:?}"
            );
            let (tc, tf) = (model.graph.tape(&c), model.graph.tape(&f));
            for _ in 0..20 {
                let mut vars = vec![0.0; model.graph.var_count()];
                for v in model.q.iter().chain(&model.qd) {
                    vars[v.0 as usize] = rng.uniform(-3.0, 3.0);
                }
                let (x, y) = (tc.eval(&vars), tf.eval(&vars));
                let scale = x.iter().fold(1.0f64, |s, v| s.max(v.abs()));
                for (x, y) in x.iter().zip(&y) {
                    assert!((x - y).abs() <= 1e-12 * scale, "{x} {y}");
                }
            }
        }
    }
}
