//! `solve` with the coarse preset: the default search (layover, aim and angle to the wind free,
//! goal catch) on the designs' sample throws; on each of issue 17's 30 varied starting throws
//! (the README gives the median); and `--goal aussie --robust` (150 candidates, each over 128
//! scattered throws, on the machine's threads).

use std::hint::black_box;
use std::time::Duration;

use boomsim::design::Design;
use boomsim::sim::{SimConfig, Simulator};
use boomsim::study::events::Event;
use boomsim::study::solve::{Goal, Robust, SolveSpec, solve};
use criterion::{Criterion, criterion_group, criterion_main};

#[path = "../tests/common/starts.rs"]
mod starts;

fn simulator(name: &str) -> Simulator {
    let design = Design::builtin(name).unwrap();
    Simulator::new(&design.boomerang(), &SimConfig::default()).unwrap()
}

fn solving(c: &mut Criterion) {
    for name in ["classic2d", "tri3"] {
        let throw = Design::builtin(name).unwrap().throw.unwrap();
        let sim = simulator(name);
        let spec = SolveSpec::new(Goal::Catch);
        let flights = solve(&sim, &throw, &spec).unwrap().flights;
        c.bench_function(
            &format!("solve {name} sample, coarse ({flights} flights)"),
            |b| b.iter(|| solve(black_box(&sim), black_box(&throw), black_box(&spec)).unwrap()),
        );
    }
}

fn thirty_starts(c: &mut Criterion) {
    let mut group = c.benchmark_group("solve 30 starts");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_millis(600));
    let spec = SolveSpec::new(Goal::Catch);
    for i in 0..30 {
        let (name, throw) = starts::start(i);
        let sim = simulator(name);
        let flights = solve(&sim, &throw, &spec).unwrap().flights;
        group.bench_function(format!("start {i:02} {name} ({flights} flights)"), |b| {
            b.iter(|| solve(black_box(&sim), black_box(&throw), black_box(&spec)).unwrap())
        });
    }
    group.finish();
}

fn robust(c: &mut Criterion) {
    let mut group = c.benchmark_group("solve robust");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(30));
    let throw = Design::builtin("classic2d").unwrap().throw.unwrap();
    let sim = simulator("classic2d");
    let mut spec = SolveSpec::new(Goal::Event {
        event: Event::Aussie,
    });
    spec.robust = Some(Robust::default());
    spec.max_flights = SolveSpec::DEFAULT_ROBUST_CANDIDATES * spec.flights_per_candidate();
    group.bench_function("classic2d aussie --robust (150 × 129 flights)", |b| {
        b.iter(|| solve(black_box(&sim), black_box(&throw), black_box(&spec)).unwrap())
    });
    group.finish();
}

criterion_group!(benches, solving, thirty_starts, robust);
criterion_main!(benches);
