//! Best-of timings of the benchmarks that matter most, for a shared machine: criterion's means
//! (`cargo bench`) move by ±30% with what else the host runs, while the best of many runs is
//! what the code takes when it has the core to itself. Run with
//! `cargo run --release --example best_of`; it takes about fifteen seconds here.
//!
//! Prints the sample flight of classic2d (coarse and fine, full and summary only), the rigid
//! model's sample flights of classic2d and tri3 (adaptive step, with and without the arm wake),
//! one load evaluation of 32 phases × 11 elements, the default 41 × 41 map and a 1000-throw
//! scatter on one and two threads, and the speed-up.

use std::hint::black_box;
use std::time::{Duration, Instant};

use boomsim::aero::{Flow, PhaseTable};
use boomsim::design::{Adjustments, Design};
use boomsim::sim::{Inflow, Preset, SimConfig, Simulator};
use boomsim::study::batch::{
    Control, Forgiveness, MapSpec, MapValue, Shard, compute_map, fly_scatter,
};
use nalgebra::Vector3;

/// The least time of `runs` runs of `f`.
fn best<T>(runs: usize, mut f: impl FnMut() -> T) -> Duration {
    (0..runs)
        .map(|_| {
            let start = Instant::now();
            black_box(f());
            start.elapsed()
        })
        .min()
        .expect("at least one run")
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn main() {
    let design = Design::builtin("classic2d").expect("built in");
    let boomerang = design.boomerang();
    let throw = design.throw.expect("classic2d has a sample throw");
    for (preset, runs) in [(Preset::Coarse, 3000), (Preset::Fine, 400)] {
        let sim = Simulator::new(&boomerang, &SimConfig::preset(preset)).expect("valid");
        let full = best(runs, || sim.fly(black_box(&throw)).expect("flies"));
        let summary = best(runs, || sim.fly_summary(black_box(&throw)).expect("flies"));
        println!(
            "sample flight, {:6}  {:.3} ms  (summary only {:.3} ms)",
            preset.name(),
            ms(full),
            ms(summary)
        );
    }
    for name in ["classic2d", "tri3"] {
        let d = Design::builtin(name).expect("built in");
        let (b, t) = (d.boomerang(), d.throw.expect("a sample throw"));
        let flight = |inflow| {
            let config = SimConfig {
                inflow,
                ..SimConfig::rigid()
            };
            let sim = Simulator::new(&b, &config).expect("valid");
            best(40, || sim.fly(black_box(&t)).expect("flies"))
        };
        let (without, with) = (flight(Inflow::None), flight(Inflow::Momentum));
        println!(
            "{name} sample flight, rigid, adaptive  {:.2} ms  (with the arm wake {:.2} ms, {:.2}x)",
            ms(without),
            ms(with),
            with.as_secs_f64() / without.as_secs_f64()
        );
    }
    let table = PhaseTable::new(&boomerang, 32);
    let flow = Flow {
        velocity: Vector3::new(-15.0, 0.0, -0.3),
        wind: Vector3::new(1.0, 0.5, 0.2),
        spin_rad_s: 130.0,
        air_density_kg_m3: 1.2,
    };
    let loads = best(200, || {
        for _ in 0..100 {
            black_box(table.loads(black_box(&flow)));
        }
    });
    println!(
        "one load evaluation, 32 phases x 11 elements  {:.2} us",
        loads.as_secs_f64() * 1e4
    );

    let config = SimConfig::preset(Preset::Coarse);
    let spec = MapSpec::around(&throw, MapValue::Catch);
    let tuning = Adjustments::none(design.arms.len());
    let sim = Simulator::new(&boomerang, &config).expect("valid");
    let scatter = Forgiveness::default();
    let mut times = Vec::new();
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool");
        let map = best(15, || {
            pool.install(|| {
                compute_map(
                    &design,
                    &tuning,
                    &throw,
                    &config,
                    &spec,
                    Shard::default(),
                    &Control::default(),
                )
                .expect("the map")
            })
        });
        let scattered = best(15, || {
            pool.install(|| fly_scatter(&sim, &throw, &scatter, &Control::default()).expect("ok"))
        });
        println!(
            "{threads} thread(s): map 41x41 coarse {:.0} ms, scatter 1000 coarse {:.0} ms",
            ms(map),
            ms(scattered)
        );
        times.push((map, scattered));
    }
    let speed_up = |a: Duration, b: Duration| a.as_secs_f64() / b.as_secs_f64();
    println!(
        "speed-up 1 -> 2 threads: map {:.2}x, scatter {:.2}x",
        speed_up(times[0].0, times[1].0),
        speed_up(times[0].1, times[1].1)
    );
}
