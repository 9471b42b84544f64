//! One criterion benchmark per term, the regressor, all of them for one state (`terms()` +
//! `regressor()`), and the generated inverse dynamics beside the trait's default formula (M, C, F, g and Q
//! formed and multiplied), shared by `dynamics.rs` and `chain12.rs`.

use criterion::{measurement::WallTime, BenchmarkGroup};
use std::hint::black_box;
use tvdyn::Model;
use tvdyn_benches::{cycle, states};
use tvdyn_tests::properties::Rng;

/// One benchmark per term, the regressor, and all of them for one state (`terms()` + `regressor()`).
pub fn terms<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    model: &M,
) {
    let st = states::<N, P0, P1, M>(&mut Rng::new(12345));
    let m = black_box(model);
    let mut next = cycle();
    g.bench_function("M", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.mass_matrix(&s.q, &s.phi1)
        })
    });
    g.bench_function("C", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.coriolis(&s.q, &s.qd, &s.phi1)
        })
    });
    g.bench_function("F", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.mass_rate_term(&s.q, &s.phi2)
        })
    });
    g.bench_function("g", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.gravity(&s.q, &s.phi1)
        })
    });
    g.bench_function("Y", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.regressor(&s.q, &s.qd, &s.qd, &s.qdd)
        })
    });
    g.bench_function("inverse_dynamics", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.inverse_dynamics(&s.q, &s.qd, &s.qd, &s.qdd, &s.phi1, &s.phi2)
        })
    });
    g.bench_function("joint_torques", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.joint_torques(&s.q, &s.qd, &s.qdd, &s.phi1, &s.phi2)
        })
    });
    // What `Model::inverse_dynamics`' default computes, which the generated method replaces.
    g.bench_function("inverse_dynamics_from_terms", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            let t = m.terms(&s.q, &s.qd, &s.phi1, &s.phi2);
            t.mass_matrix * s.qdd + t.coriolis * s.qd + t.mass_rate_term * s.qd + t.gravity
                - m.flux_force(&s.q, &s.phi2)
        })
    });
    g.bench_function("all", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            (
                m.terms(&s.q, &s.qd, &s.phi1, &s.phi2),
                m.regressor(&s.q, &s.qd, &s.qd, &s.qdd),
            )
        })
    });
}
