//! The thrust of the jets: matter that leaves (or joins) a link at a port with a velocity u relative to the
//! link exerts the generalised force Q(q, φ2) = Σ ṁ J_portᵀ R u of the generalised Meshchersky equation,
//! d/dt ∂T/∂q̇ − ∂T/∂q = τ + Σ ṁ (∂r/∂q)ᵀ w, with w the matter's absolute velocity. The model takes the
//! matter as shed from the link's own distribution with the link's velocity where it was — the comoving
//! flux, whose momentum cancels the link's F term (see `params::Parameters::at_rest_pairs`) — and then
//! pushed at the port with R u, which remains. Its transport inside the link to the port is left out:
//! matter crossing at the port's own velocity, w = v_port + R u, would leave
//! ṁ (J_portᵀ J_port − J_comᵀ J_com) q̇ and the inertia rate's part of F beside Q where the port is off the
//! centre of mass (a rocket's jet damping); on the NSK spout arm, at the state a review checked, about 3–5 %
//! of Q.
//!
//! Q is linear in φ2 (in each jet's ṁ), so its regressor columns are the thrust per unit mass rate. Each is
//! the force u at the port, with its moment p × u about the body origin, carried down the chain frame by
//! frame and projected on each joint's axis, as the composite-rigid-body recursion carries its forces.

use super::kinematics::Kinematics;
use super::params::Parameters;
use super::spatial::{Builder, Twist};
use crate::chain::{Chain, Flux, Motion};
use crate::sym::{Expr, Var};

/// A jet of the chain: the variable of its link's mass rate ṁ, and the generalised force per unit ṁ.
pub(super) struct Jet {
    /// ṁ of the link.
    pub(super) rate: Var,
    /// ∂Q/∂ṁ = J_portᵀ R u, one entry a joint.
    pub(super) unit: Vec<Expr>,
}

/// Every jet of `chain`, in chain order.
pub(super) fn jets(
    b: &mut Builder,
    chain: &Chain,
    params: &Parameters,
    kin: &Kinematics,
) -> Vec<Jet> {
    let mut jets = Vec::new();
    for (k, body) in chain.bodies.iter().enumerate() {
        for el in &body.varying {
            let Flux::Jet { port, velocity } = el.flux else {
                continue;
            };
            // check: a jet's mass varies.
            let Some(rate) = params.mass_rate_of(&el.link) else {
                continue;
            };
            let moment = crate::chain::cross(port, velocity);
            let wrench = Twist {
                w: b.cvec(moment),
                v: b.cvec(velocity),
            };
            jets.push(Jet {
                rate: rate.var,
                unit: generalised_force(b, chain, kin, k, wrench),
            });
        }
    }
    jets
}

/// Q = Σ ṁ ∂Q/∂ṁ over the jets: zero entries when there is none.
pub(super) fn flux_force(b: &mut Builder, jets: &[Jet], n: usize) -> Vec<Expr> {
    let mut q = vec![b.g.zero(); n];
    for jet in jets {
        let rate = b.g.var_expr(jet.rate);
        for (qj, &u) in q.iter_mut().zip(&jet.unit) {
            let t = b.g.mul(rate, u);
            *qj = b.g.add(*qj, t);
        }
    }
    q
}

/// The generalised force of a wrench (moment about the origin, force) given in body `k`'s frame: zero on
/// the joints after `k`, `S_jᵀ W` expressed in frame j on joint j ≤ k.
fn generalised_force(
    b: &mut Builder,
    chain: &Chain,
    kin: &Kinematics,
    k: usize,
    mut wrench: Twist,
) -> Vec<Expr> {
    let n = chain.joints.len();
    let mut q = vec![b.g.zero(); n];
    for j in (0..=k).rev() {
        let axis = b.cvec(chain.joints[j].axis);
        q[j] = match chain.joints[j].motion {
            Motion::Revolute => b.g.dot(&axis, &wrench.w),
            Motion::Prismatic => b.g.dot(&axis, &wrench.v),
        };
        if j > 0 {
            wrench = wrench.force_to_parent(b, &kin.local_r[j], &kin.local_p[j]);
        }
    }
    q
}
