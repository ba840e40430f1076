//! The sample flight of classic2d with both presets, classic2d's and tri3's with the rigid-body model
//! (adaptive and fixed step), and one load
//! evaluation of each model (the inner loops); each with the arm wake's inflow too (PHYSICS.md
//! section 11), in the same run, with the mean load evaluations a refresh of Hess's fixed point.

use std::hint::black_box;

use boomsim::aero::{BodyTable, Flow, InducedFlow, PhaseTable};
use boomsim::design::Design;
use boomsim::sim::{Inflow, Preset, SimConfig, Simulator};
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;

fn flights(c: &mut Criterion) {
    let design = Design::builtin("classic2d").unwrap();
    let boomerang = design.boomerang();
    let throw = design.throw.unwrap();
    for preset in [Preset::Coarse, Preset::Fine] {
        let sim = Simulator::new(&boomerang, &SimConfig::preset(preset)).unwrap();
        c.bench_function(&format!("sample flight, {}", preset.name()), |b| {
            b.iter(|| black_box(&sim).fly(black_box(&throw)).unwrap())
        });
        c.bench_function(
            &format!("sample flight, summary only, {}", preset.name()),
            |b| b.iter(|| black_box(&sim).fly_summary(black_box(&throw)).unwrap()),
        );
        let wake = SimConfig {
            inflow: Inflow::Momentum,
            ..SimConfig::preset(preset)
        };
        let sim = Simulator::new(&boomerang, &wake).unwrap();
        let solves = sim.inflow_solves(&throw).unwrap();
        let evaluations: usize = solves.iter().map(|s| s.evaluations).sum();
        eprintln!(
            "{}: {} refreshes, {:.2} load evaluations a refresh on average",
            preset.name(),
            solves.len(),
            evaluations as f64 / solves.len() as f64
        );
        c.bench_function(
            &format!("sample flight, {}, momentum inflow", preset.name()),
            |b| b.iter(|| black_box(&sim).fly(black_box(&throw)).unwrap()),
        );
    }
    let table = PhaseTable::new(&boomerang, 32);
    let flow = Flow {
        velocity: Vector3::new(-15.0, 0.0, -0.3),
        wind: Vector3::new(1.0, 0.5, 0.2),
        spin_rad_s: 130.0,
        air_density_kg_m3: 1.2,
    };
    c.bench_function("loads, 32 phases x 11 elements", |b| {
        b.iter(|| table.loads(black_box(&flow)))
    });
    let induced = InducedFlow {
        axial_m_s: 0.3,
        gradient_per_s: [-3.4, 0.2],
    };
    c.bench_function("loads in the wake, 32 phases x 11 elements", |b| {
        b.iter(|| table.loads_in_wake(black_box(&flow), black_box(&induced)))
    });
}

/// The rigid-body model (PHYSICS.md section 10) on the sample throws of classic2d and tri3, at
/// its default adaptive step and at the fixed step Δt 1e-4 s (`--dt 1e-4`, section 10's RK4 and
/// the rigid model's only step before the adaptive one), with and without the arm wake, in the
/// same run; the step counts are printed.
fn rigid(c: &mut Criterion) {
    for name in ["classic2d", "tri3"] {
        let design = Design::builtin(name).unwrap();
        let boomerang = design.boomerang();
        let throw = design.throw.unwrap();
        for inflow in [Inflow::None, Inflow::Momentum] {
            for (step, config) in [
                ("adaptive", SimConfig::rigid()),
                ("fixed 1e-4 s", SimConfig::rigid_fixed(1e-4)),
            ] {
                let config = SimConfig { inflow, ..config };
                let sim = Simulator::new(&boomerang, &config).unwrap();
                let count = sim.step_count(&throw).unwrap().unwrap();
                let wake = if inflow.is_none() {
                    ""
                } else {
                    ", momentum inflow"
                };
                eprintln!(
                    "{name}, rigid, {step}{wake}: {} steps, {} taken again, {} evaluations",
                    count.steps, count.rejected, count.evaluations
                );
                c.bench_function(&format!("{name} sample flight, rigid, {step}{wake}"), |b| {
                    b.iter(|| black_box(&sim).fly(black_box(&throw)).unwrap())
                });
            }
        }
    }
    let design = Design::builtin("classic2d").unwrap();
    let boomerang = design.boomerang();
    let table = BodyTable::new(&boomerang);
    let (v, w) = (
        Vector3::new(-15.0, 0.3, -0.3),
        Vector3::new(3.0, -2.0, 130.0),
    );
    c.bench_function("loads at the instant, 11 elements", |b| {
        b.iter(|| table.loads(black_box(&v), black_box(&w), 1.2))
    });
    c.bench_function("loads at the instant in lanes, 11 elements", |b| {
        b.iter(|| table.loads_in_lanes(black_box(&v), black_box(&w), 1.2, None))
    });
}

criterion_group!(benches, flights, rigid);
criterion_main!(benches);
