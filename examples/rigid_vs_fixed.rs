//! The rigid model's adaptive step (its default) against section 10's fixed-step RK4 at Δt 1e-4 s
//! on throws drawn at random, beyond the test's own (`tests/it/rigid_adaptive.rs`): for each
//! flight, with and without the arm wake, how far apart the two flights come (the largest
//! distance between their positions at the same sample time, the last included) and the load
//! evaluations of each. Where they come more than 1 mm apart, the fixed step is flown again at
//! Δt 5e-5 s, to show how far it moves itself.
//!
//! Run with `cargo run --release --example rigid_vs_fixed [THROWS] [SEED]` (30 throws and seed 1
//! by default; about ten seconds). The throws: a built-in design (classic2d, tri3, hex6) with
//! its sample throw's aim and layover, and spin 9–25 Hz, speed 12–30 m/s, wind 0–4.5 m/s,
//! stand-up 45–85° and release phase −180–180°, drawn by a fixed generator, so a seed gives the
//! same throws on every machine.

use boomsim::design::Design;
use boomsim::sim::{Flight, Inflow, SimConfig, Simulator, Throw};

/// The largest distance between the two flights' positions at the same sample times, their
/// last samples included (m).
fn apart(a: &Flight, b: &Flight) -> f64 {
    let distance =
        |p: [f64; 3], q: [f64; 3]| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>().sqrt();
    let n = a.samples.len().min(b.samples.len());
    let along = a.samples[..n]
        .iter()
        .zip(&b.samples[..n])
        .map(|(s, o)| distance(s.position_m, o.position_m))
        .fold(0.0, f64::max);
    let (ea, eb) = (a.samples.last(), b.samples.last());
    let ends = match (ea, eb) {
        (Some(s), Some(o)) => distance(s.position_m, o.position_m),
        _ => 0.0,
    };
    along.max(ends)
}

/// A 64-bit linear congruential generator (Knuth's MMIX constants): uniform in [0, 1).
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let throws: usize = args.next().map_or(30, |s| s.parse().expect("a count"));
    let seed: u64 = args.next().map_or(1, |s| s.parse().expect("a seed"));
    let mut draw = Draw(seed);
    let names = ["classic2d", "tri3", "hex6"];
    let (mut worst, mut adaptive_total, mut fixed_total) = (0.0f64, 0, 0);
    let mut unsettled = 0;
    for _ in 0..throws {
        let name = names[(draw.next() * 3.0) as usize % 3];
        let design = Design::builtin(name).expect("built in");
        let boomerang = design.boomerang();
        let mut throw: Throw = design.throw.expect("a sample throw");
        throw.spin_hz = (9.0 + 16.0 * draw.next()).round();
        throw.speed_m_s = (12.0 + 18.0 * draw.next()).round();
        throw.wind_m_s = (draw.next() * 9.0).round() / 2.0;
        throw.stand_up_deg = (45.0 + 40.0 * draw.next()).round();
        throw.release_phase_deg = (-180.0 + 360.0 * draw.next()).round();
        for inflow in [Inflow::None, Inflow::Momentum] {
            let fly = |config: SimConfig| {
                let sim = Simulator::new(&boomerang, &SimConfig { inflow, ..config })
                    .expect("a valid configuration");
                let flight = sim.fly(&throw).expect("the throw flies");
                let count = sim
                    .step_count(&throw)
                    .expect("the throw flies")
                    .expect("a rigid flight counts its steps");
                (flight, count.evaluations)
            };
            let (adaptive, adaptive_evaluations) = fly(SimConfig::rigid());
            let (fixed, fixed_evaluations) = fly(SimConfig::rigid_fixed(1e-4));
            adaptive_total += adaptive_evaluations;
            fixed_total += fixed_evaluations;
            let d = apart(&adaptive, &fixed);
            let mut line = format!(
                "{name:9} {:4.0} Hz {:4.0} m/s wind {:3.1} m/s stand-up {:3.0}° phase {:5.0}°, {:8}: \
                 {:9.3} mm apart; evaluations {adaptive_evaluations} / {fixed_evaluations}",
                throw.spin_hz,
                throw.speed_m_s,
                throw.wind_m_s,
                throw.stand_up_deg,
                throw.release_phase_deg,
                inflow.name(),
                d * 1e3,
            );
            if d > 1e-3 {
                let (finer, _) = fly(SimConfig::rigid_fixed(5e-5));
                unsettled += 1;
                line += &format!(
                    "; the fixed step itself moves {:.3} mm at Δt 5e-5 s",
                    apart(&fixed, &finer) * 1e3
                );
            } else {
                worst = worst.max(d);
            }
            println!("{line}");
        }
    }
    println!(
        "{} flights: {unsettled} more than 1 mm apart, the others at most {:.3} mm; \
         evaluations {adaptive_total} adaptive against {fixed_total} fixed ({:.1}x fewer)",
        2 * throws,
        worst * 1e3,
        fixed_total as f64 / adaptive_total.max(1) as f64
    );
}
