//! Shared by the dynamics benchmarks and the timing binary: 256 random states cycled through, so that no input is
//! constant, and one benchmark per term.

use criterion::{measurement::WallTime, BenchmarkGroup};
use std::hint::black_box;
use tvdyn::{Model, Vector};
use tvdyn_tests::properties::Rng;

pub const K: usize = 256;

#[derive(Clone, Copy, Debug)]
pub struct State<const N: usize, const P1: usize> {
    pub q: Vector<N>,
    pub qd: Vector<N>,
    pub qdd: Vector<N>,
    pub phi1: Vector<P1>,
    pub phi2: Vector<P1>,
}

/// θ = π·U(−1, 1), q̇ = 2·U, q̈ = 5·U (as the Pinocchio harness), φ1 = nominal·(1 + 0.5·U), φ2 = U.
pub fn states<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    rng: &mut Rng,
) -> Vec<State<N, P1>> {
    let nominal = Vector::<P1>::from(M::PHI1_NOMINAL);
    (0..K)
        .map(|_| State {
            q: Vector::<N>::from_fn(|_, _| std::f64::consts::PI * rng.uniform(-1.0, 1.0)),
            qd: Vector::<N>::from_fn(|_, _| 2.0 * rng.uniform(-1.0, 1.0)),
            qdd: Vector::<N>::from_fn(|_, _| 5.0 * rng.uniform(-1.0, 1.0)),
            phi1: nominal.map(|p| p * (1.0 + 0.5 * rng.uniform(-1.0, 1.0))),
            phi2: Vector::<P1>::from_fn(|_, _| rng.uniform(-1.0, 1.0)),
        })
        .collect()
}

/// One benchmark per term, the regressor, and all of them for one state (`terms()` + `regressor()`).
pub fn terms<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    model: &M,
) {
    let st = states::<N, P0, P1, M>(&mut Rng::new(12345));
    let m = black_box(model);
    let mut i = 0usize;
    let mut next = move || {
        i = (i + 1) % K;
        i
    };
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
