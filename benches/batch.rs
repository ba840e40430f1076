//! Batches of flights (issue 10): the default 41 × 41 coarse return map around classic2d's sample
//! throw (1681 flights) and a 1000-throw scatter, each on one and on two threads of rayon's pool,
//! and a 21 × 21 rigid-body map on two threads.
//! Wall-clock times: on a shared machine run them when it is quiet.

use std::hint::black_box;

use boomsim::design::{Adjustments, Design};
use boomsim::sim::{Preset, SimConfig, Simulator};
use boomsim::study::batch::{
    Control, Forgiveness, MapSpec, MapValue, Shard, compute_map, fly_scatter,
};
use criterion::{Criterion, criterion_group, criterion_main};

fn batches(c: &mut Criterion) {
    let design = Design::builtin("classic2d").unwrap();
    let throw = design.throw.unwrap();
    let config = SimConfig::preset(Preset::Coarse);
    let spec = MapSpec::around(&throw, MapValue::Catch);
    let tuning = Adjustments::none(design.arms.len());
    let sim = Simulator::new(&design.boomerang(), &config).unwrap();
    let scatter = Forgiveness::default();
    let mut group = c.benchmark_group("batch");
    group.sample_size(10);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        group.bench_function(format!("map 41x41 coarse, {threads} thread(s)"), |b| {
            b.iter(|| {
                pool.install(|| {
                    compute_map(
                        &design,
                        &tuning,
                        black_box(&throw),
                        &config,
                        &spec,
                        Shard::default(),
                        &Control::default(),
                    )
                    .unwrap()
                })
            })
        });
        group.bench_function(format!("scatter 1000 coarse, {threads} thread(s)"), |b| {
            b.iter(|| {
                pool.install(|| {
                    fly_scatter(&sim, black_box(&throw), &scatter, &Control::default()).unwrap()
                })
            })
        });
    }
    group.finish();
}

/// A 21 × 21 rigid-body map around classic2d's sample throw on two threads, at the rigid model's
/// default adaptive step (issue 28: at the fixed step Δt 1e-4 s it took 24 s).
fn rigid_map(c: &mut Criterion) {
    let design = Design::builtin("classic2d").unwrap();
    let throw = design.throw.unwrap();
    let config = SimConfig::rigid();
    let mut spec = MapSpec::around(&throw, MapValue::Catch);
    spec.x.count = 21;
    spec.y.count = 21;
    let tuning = Adjustments::none(design.arms.len());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let mut group = c.benchmark_group("batch");
    group.sample_size(10);
    group.bench_function("map 21x21 rigid adaptive, 2 threads", |b| {
        b.iter(|| {
            pool.install(|| {
                compute_map(
                    &design,
                    &tuning,
                    black_box(&throw),
                    &config,
                    &spec,
                    Shard::default(),
                    &Control::default(),
                )
                .unwrap()
            })
        })
    });
    group.finish();
}

criterion_group!(benches, batches, rigid_map);
criterion_main!(benches);
