//! `solve` on classic2d's sample throw with the coarse preset: the default search (layover, aim
//! and angle to the wind free, goal catch).

use std::hint::black_box;

use boomsim::design::Design;
use boomsim::sim::solve::{Goal, SolveSpec, solve};
use boomsim::sim::{SimConfig, Simulator};
use criterion::{Criterion, criterion_group, criterion_main};

fn solving(c: &mut Criterion) {
    for name in ["classic2d", "tri3"] {
        let design = Design::builtin(name).unwrap();
        let throw = design.throw.unwrap();
        let sim = Simulator::new(&design.boomerang(), &SimConfig::default()).unwrap();
        let spec = SolveSpec::new(Goal::Catch);
        let flights = solve(&sim, &throw, &spec).unwrap().flights;
        c.bench_function(
            &format!("solve {name} sample, coarse ({flights} flights)"),
            |b| b.iter(|| solve(black_box(&sim), black_box(&throw), black_box(&spec)).unwrap()),
        );
    }
}

criterion_group!(benches, solving);
criterion_main!(benches);
