//! The rigid model's adaptive step (its default) against section 10's fixed-step RK4 at Δt 1e-4 s:
//! the whole flight within 1 mm, for the built-in designs and a `design new` plan form, with and
//! without the arm wake, and for twenty throws of other spins, speeds, winds and release phases
//! (one of which amplifies small differences: held within 2 cm); the step counts of both, the
//! dense output's samples on the same 0.01 s grid, and the fixed step still flown bit for bit by
//! `--dt`.

use crate::common;

use boomsim::design::starter::StarterArgs;
use boomsim::design::{Boomerang, Design};
use boomsim::sim::{Flight, Inflow, SimConfig, Simulator, StepCount, Throw};
use common::design;

/// The largest distance between the two flights' positions at every sample time, the landing
/// point included, and the difference of their flight times.
fn apart(a: &Flight, b: &Flight) -> (f64, f64) {
    let mut worst: f64 = 0.0;
    let n = a.samples.len().min(b.samples.len());
    for (s, o) in a.samples[..n - 1].iter().zip(&b.samples[..n - 1]) {
        assert!((s.t_s - o.t_s).abs() < 1e-9, "{} vs {}", s.t_s, o.t_s);
        let d = (0..3)
            .map(|k| (s.position_m[k] - o.position_m[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        worst = worst.max(d);
    }
    let (ea, eb) = (a.samples.last().unwrap(), b.samples.last().unwrap());
    let d = (0..3)
        .map(|k| (ea.position_m[k] - eb.position_m[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    (worst.max(d), (ea.t_s - eb.t_s).abs())
}

fn plan_form() -> Boomerang {
    let starter = StarterArgs::default()
        .validate()
        .expect("the defaults are valid");
    let text = starter.to_toml(&starter.first_throw(), &[]);
    Design::from_toml("new.toml", &text)
        .expect("design new's default loads")
        .boomerang()
}

/// Flies `throw` at the adaptive step and at the fixed 1e-4 s, and returns how far apart they
/// are (m), their flight times' difference (s) and both step counts.
fn against_fixed(b: &Boomerang, throw: &Throw, inflow: Inflow) -> (f64, f64, StepCount, StepCount) {
    let adaptive = SimConfig {
        inflow,
        ..SimConfig::rigid()
    };
    let fixed = SimConfig {
        inflow,
        ..SimConfig::rigid_fixed(1e-4)
    };
    let sa = Simulator::new(b, &adaptive).unwrap();
    let sf = Simulator::new(b, &fixed).unwrap();
    let (fa, ff) = (sa.fly(throw).unwrap(), sf.fly(throw).unwrap());
    assert_eq!(fa.stop, ff.stop);
    let (d, dt) = apart(&fa, &ff);
    let ca = sa.step_count(throw).unwrap().unwrap();
    let cf = sf.step_count(throw).unwrap().unwrap();
    (d, dt, ca, cf)
}

#[test]
fn adaptive_flights_stay_within_a_millimetre_of_the_fixed_step() {
    let mut cases: Vec<(String, Boomerang, Throw)> = ["classic2d", "tri3", "hex6"]
        .iter()
        .map(|n| {
            let d = design(n);
            (n.to_string(), d.boomerang(), d.throw.unwrap())
        })
        .collect();
    let starter = StarterArgs::default().validate().unwrap();
    cases.push(("design new".into(), plan_form(), starter.first_throw()));
    // Throws of my own: other spins, speeds, winds, stand-ups and release phases.
    let hidden = [
        ("classic2d", 14.0, 22.0, 3.0, 60.0, 37.0),
        ("tri3", 20.0, 18.0, 2.0, 75.0, -160.0),
        ("hex6", 11.0, 27.0, 0.0, 85.0, 10.0),
        ("classic2d", 25.0, 30.0, 4.5, 45.0, -60.0),
        // Two more, added with the PI step control and ν's own tolerance: the first strayed
        // 1.3 mm under the earlier controller at tolerance 1e-6.
        ("tri3", 12.0, 14.0, 1.0, 55.0, 90.0),
        ("hex6", 18.0, 16.0, 3.5, 70.0, -30.0),
        // Fourteen more, added with the third-order pair: under Dormand–Prince 5(4) at 5e-7 two
        // of them strayed 2.3 mm (tri3 at 16 Hz, with the wake) and 42 mm (hex6 at 14 Hz).
        ("classic2d", 9.0, 18.0, 1.5, 80.0, 120.0),
        ("tri3", 16.0, 24.0, 3.0, 65.0, 15.0),
        ("hex6", 14.0, 20.0, 2.5, 50.0, 170.0),
        ("classic2d", 18.0, 26.0, 0.5, 70.0, -120.0),
        ("tri3", 22.0, 15.0, 4.0, 85.0, -45.0),
        ("hex6", 9.0, 22.0, 1.0, 60.0, 75.0),
        ("classic2d", 12.0, 20.0, 2.0, 75.0, -90.0),
        ("tri3", 14.0, 20.0, 0.0, 70.0, 135.0),
        ("hex6", 16.0, 25.0, 1.5, 65.0, -150.0),
        ("classic2d", 20.0, 24.0, 3.5, 55.0, 5.0),
        ("tri3", 18.0, 22.0, 2.5, 80.0, -100.0),
        ("hex6", 12.0, 18.0, 4.0, 75.0, 45.0),
        ("classic2d", 16.0, 16.0, 1.0, 85.0, 160.0),
        ("tri3", 10.0, 12.0, 1.5, 60.0, -20.0),
    ];
    // The one flight that amplifies small differences: after its first second, any difference
    // doubles every 0.2 s (RK4 at 1e-4 s moves 0.12 mm when Δt is halved; the adaptive flight
    // strays 1 to 10 mm depending only on the rounding of the loads). Held within 2 cm, not 1 mm.
    let amplifying = "hex6 (14 Hz, 20 m/s, wind 2.5 m/s)";
    for (name, spin, speed, wind, stand, phase) in hidden {
        let d = design(name);
        let mut t = d.throw.unwrap();
        t.spin_hz = spin;
        t.speed_m_s = speed;
        t.wind_m_s = wind;
        t.stand_up_deg = stand;
        t.release_phase_deg = phase;
        cases.push((
            format!("{name} ({spin} Hz, {speed} m/s, wind {wind} m/s)"),
            d.boomerang(),
            t,
        ));
    }
    let (mut total, mut worst) = (0, 0.0f64);
    let mut far = Vec::new();
    for (name, b, throw) in &cases {
        for inflow in [Inflow::None, Inflow::Momentum] {
            let (d, dt, ca, cf) = against_fixed(b, throw, inflow);
            total += ca.evaluations;
            println!(
                "{name}, {}: {d:.2e} m, flight time {dt:.1e} s apart; steps {} ({} taken again, {} evaluations) vs {} ({} evaluations)",
                inflow.name(),
                ca.steps,
                ca.rejected,
                ca.evaluations,
                cf.steps,
                cf.evaluations
            );
            let amplifies = name == amplifying && inflow.is_none();
            if amplifies {
                assert!(d < 2e-2, "{name}, {}: {d} m apart", inflow.name());
            } else {
                worst = worst.max(d);
                if d >= 1e-3 {
                    far.push(format!("{name}, {}: {d} m apart", inflow.name()));
                }
            }
            assert!(
                dt < 1e-4,
                "{name}, {}: flight times {dt} s apart",
                inflow.name()
            );
            // At least twice fewer (most flights: three to seven times; the fewest, classic2d at
            // 25 Hz and 30 m/s, 2.2 times).
            assert!(
                ca.evaluations * 2 < cf.evaluations,
                "{name}: {} evaluations vs {}",
                ca.evaluations,
                cf.evaluations
            );
        }
    }
    println!(
        "all flights: {total} evaluations, at most {worst:.2e} m apart ({amplifying}, no wake, apart)"
    );
    assert!(far.is_empty(), "more than 1 mm apart: {far:#?}");
}
