//! `tvdyn::derivatives` on the UR5 and the Panda, against the f64 inverse and forward dynamics and
//! against dual numbers seeded on every input, one pass each (what `derivatives` did before it took
//! ∂τ/∂q̇ = 2C + F and the forward dynamics' partials through M⁻¹ in closed form):
//! `cargo bench --bench derivatives` (the dual-number code takes minutes to build in release).

use criterion::{
    criterion_group, criterion_main, measurement::WallTime, BenchmarkGroup, Criterion,
};
use std::hint::black_box;
use tvdyn::{derivatives, Dual, Matrix, Model, Vector};
use tvdyn_benches::{cycle, states, Panda, Ur5};
use tvdyn_tests::properties::Rng;

fn seeded<const N: usize>(x: &Vector<N>) -> Vector<N, Dual<N>> {
    Vector::<N, Dual<N>>::from_fn(|i, _| Dual::variable(x[i], i))
}

fn jacobian<const N: usize>(y: Vector<N, Dual<N>>) -> Matrix<N, N> {
    Matrix::<N, N>::from_fn(|i, k| y[i].du[k])
}

fn constant<const N: usize, const K: usize>(x: &Vector<N>) -> Vector<N, Dual<K>> {
    x.map(Dual::constant)
}

fn group<const N: usize, const P0: usize, const P1: usize, M: Model<N, P0, P1>>(
    g: &mut BenchmarkGroup<'_, WallTime>,
    model: &M,
) {
    let st = states::<N, P0, P1, M>(&mut Rng::new(12345));
    let m = black_box(model);
    let mut next = cycle();
    g.bench_function("inverse_dynamics_f64", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.inverse_dynamics(&s.q, &s.qd, &s.qd, &s.qdd, &s.phi1, &s.phi2)
        })
    });
    g.bench_function("inverse_partials", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            derivatives::inverse_dynamics(m, &s.q, &s.qd, &s.qdd, &s.phi1, &s.phi2)
        })
    });
    g.bench_function("inverse_partials_seeded_passes", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            let (p1, p2) = (constant::<P1, N>(&s.phi1), constant::<P1, N>(&s.phi2));
            let (qd, qdd) = (constant::<N, N>(&s.qd), constant::<N, N>(&s.qdd));
            let by_q = m.inverse_dynamics(&seeded(&s.q), &qd, &qd, &qdd, &p1, &p2);
            let qd_s = seeded(&s.qd);
            let by_qd = m.inverse_dynamics(&constant(&s.q), &qd_s, &qd_s, &qdd, &p1, &p2);
            (
                jacobian(by_q),
                jacobian(by_qd),
                m.mass_matrix(&s.q, &s.phi1),
            )
        })
    });
    g.bench_function("forward_dynamics_f64", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            m.forward_dynamics(&s.q, &s.qd, &s.qdd, &s.phi1, &s.phi2)
        })
    });
    g.bench_function("forward_partials", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            derivatives::forward_dynamics(m, &s.q, &s.qd, &s.qdd, &s.phi1, &s.phi2)
        })
    });
    g.bench_function("forward_partials_seeded_passes", |b| {
        b.iter(|| {
            let s = black_box(&st[next()]);
            let (p1, p2) = (constant::<P1, N>(&s.phi1), constant::<P1, N>(&s.phi2));
            let (q, qd, tau) = (constant(&s.q), constant(&s.qd), constant(&s.qdd));
            let fd = |q, qd, tau| m.forward_dynamics(&q, &qd, &tau, &p1, &p2).map(jacobian);
            (
                fd(seeded(&s.q), qd, tau),
                fd(q, seeded(&s.qd), tau),
                fd(q, qd, seeded(&s.qdd)),
            )
        })
    });
}

fn partials(c: &mut Criterion) {
    group(&mut c.benchmark_group("derivatives/ur5"), &Ur5);
    group(&mut c.benchmark_group("derivatives/panda"), &Panda);
}

criterion_group!(benches, partials);
criterion_main!(benches);
