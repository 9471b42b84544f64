//! A model's type may be called what the generated code names inside its methods — `Kernel` (the dispatch
//! kernels' struct), `K` and `F` (the frames' const parameters), `Option`, `Some`, `None` — as a robot named
//! `kernel` is by the CLI's default: the code compiles (it did not: the frame kernels named the type where
//! the local struct or a generic parameter shadowed it, and `Option` was written bare) and computes what
//! the plainly named type computes, to the bit. The types are written by `build.rs` from the three-joint
//! chain, whose frames go through dispatch kernels both for every frame and for one frame `K`.

#[allow(dead_code, non_camel_case_types)]
mod shadowing {
    include!(concat!(env!("OUT_DIR"), "/shadowing_types.rs"));
}

use shadowing::*;
use tvdyn::{Kinematics, Model, Vector};

/// What a type computes at one state: M, the one pass, forward dynamics (an `Option`), the frame of
/// constant index 2 and every frame's Jacobian, as bits.
fn values<
    M: Model<3, P0, P1> + Kinematics<3, P1, NF>,
    const P0: usize,
    const P1: usize,
    const NF: usize,
>(
    m: &M,
    q: &Vector<3>,
) -> Vec<u64> {
    let qd = Vector::<3>::new(0.4, -0.9, 1.3);
    let phi1 = m.phi1_nominal();
    let phi2 = phi1 * 0.1;
    let mut v: Vec<f64> = m.mass_matrix(q, &phi1).iter().copied().collect();
    let s = m.control_step(q, &qd, &qd, &qd, &qd, &phi1, &phi2);
    v.extend(s.coriolis.iter().chain(s.y0.iter()));
    v.extend(
        m.forward_dynamics(q, &qd, &qd, &phi1, &phi2)
            .expect("M is positive definite")
            .iter(),
    );
    let pose = m.frame_pose::<2>(q);
    v.extend(pose.position.iter().chain(pose.rotation.iter()));
    v.extend(m.frame_pose_at(q, NF - 1).expect("a frame").position.iter());
    for j in m.frame_jacobians(q) {
        v.extend(j.iter());
    }
    v.into_iter().map(f64::to_bits).collect()
}

#[test]
fn a_type_named_as_the_generated_code_names_things_is_the_same_model() {
    let q = Vector::<3>::new(0.3, -1.1, 0.7);
    let plain = values(&shadow_plain::Plain, &q);
    assert!(plain.len() > 100, "{} values", plain.len());
    let others = [
        ("Kernel", values(&shadow_kernel::Kernel, &q)),
        ("K", values(&shadow_k::K, &q)),
        ("F", values(&shadow_f::F, &q)),
        ("Option", values(&shadow_option::Option, &q)),
        ("Some", values(&shadow_some::Some, &q)),
        ("None", values(&shadow_none::None, &q)),
    ];
    for (name, v) in others {
        assert_eq!(v, plain, "the type named {name}");
    }
    assert_eq!(
        shadow_kernel::Kernel::frame("l2"),
        shadow_plain::Plain::frame("l2")
    );
}
