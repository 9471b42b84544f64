//! Generated dynamics of the synthetic 12-joint chain (tests/fixtures/chains/chain12.urdf, one annotated
//! payload): each term, the regressor and all of them for one state (`cargo bench --bench chain12`). A bench
//! target of its own because its release build takes minutes on a 2-core machine (see BENCHMARKS.md).

mod terms;

use criterion::{criterion_group, criterion_main, Criterion};

#[derive(Debug, Clone, Copy, Default, tvdyn::Model)]
#[tvdyn(urdf = "../tests/fixtures/chains/chain12.urdf")]
struct Chain12;

fn chain12(c: &mut Criterion) {
    terms::terms(&mut c.benchmark_group("chain12"), &Chain12);
}

criterion_group!(benches, chain12);
criterion_main!(benches);
