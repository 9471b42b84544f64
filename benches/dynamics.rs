//! Generated dynamics of the NSK arm, the UR5 and the Panda: each of M, C, F, g, the split regressor
//! (Y0, Y1, Y2) and all of them for one state, on 256 random states cycled through (`cargo bench --bench
//! dynamics`). The 12-joint chain is in `benches/chain12.rs` (its release build takes minutes).
//! `tools/bench_anchor.sh` puts the same terms side by side with Pinocchio.

mod terms;

use criterion::{criterion_group, criterion_main, Criterion};
use tvdyn_benches::{Panda, Ur5};

fn dynamics(c: &mut Criterion) {
    terms::terms(&mut c.benchmark_group("nsk"), &tvdyn_robots::NskTwoLink);
    terms::terms(&mut c.benchmark_group("ur5"), &Ur5);
    terms::terms(&mut c.benchmark_group("panda"), &Panda);
}

criterion_group!(benches, dynamics);
criterion_main!(benches);
