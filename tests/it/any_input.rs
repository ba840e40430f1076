//! Property test over the whole input space (issue 7): random design files — valid ones and
//! mutated ones (a field removed, duplicated, retyped, or set to an extreme) — flown with random
//! throws and model settings anywhere in their allowed ranges. Every case must end one of two
//! ways: a named error (the file, the flag or the flight's failure), or a flight whose numbers
//! are all finite and physical and whose length is inside the step bound. A panic, a hang or a
//! non-finite number fails the test.
//!
//! 256 cases run in `cargo test`; `BOOMSIM_PROPTEST_CASES=5000 cargo test --test it any_input` runs
//! more.

use boomsim::design::Design;
use boomsim::sim::{Integrator, SimConfig, Simulator, StopReason};
use boomsim::throw::{Throw, ThrowParam};
use proptest::prelude::*;

fn cases() -> u32 {
    std::env::var("BOOMSIM_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256)
}

#[derive(Debug, Clone)]
struct Element {
    x_cm: f64,
    y_cm: f64,
    span_dir_deg: f64,
}

#[derive(Debug, Clone)]
struct Arm {
    dihedral_deg: f64,
    twist_deg: f64,
    elements: Vec<Element>,
}

#[derive(Debug, Clone)]
struct DesignGen {
    span_cm: f64,
    chord_cm: f64,
    mass_g: f64,
    alpha_fwd: f64,
    alpha_bwd: f64,
    stall: f64,
    drag_c: f64,
    drag_s: f64,
    k: f64,
    ac: f64,
    arms: Vec<Arm>,
}

impl DesignGen {
    fn text(&self) -> String {
        let mut t = format!(
            "name = \"random\"\ndescription = \"a generated design\"\n[defaults]\n\
             span_cm = {}\nchord_cm = {}\nmass_g = {}\nalpha_s_forward_deg = {}\n\
             alpha_s_backward_deg = {}\nstall_deg = {}\ndrag_chordwise = {}\n\
             drag_spanwise = {}\nspanwise_lift = {}\naero_centre = {}\n",
            self.span_cm,
            self.chord_cm,
            self.mass_g,
            self.alpha_fwd,
            self.alpha_bwd,
            self.stall,
            self.drag_c,
            self.drag_s,
            self.k,
            self.ac
        );
        for (i, arm) in self.arms.iter().enumerate() {
            t.push_str(&format!(
                "[[arm]]\nname = \"arm{i}\"\ndihedral_deg = {}\ntwist_deg = {}\nelements = [\n",
                arm.dihedral_deg, arm.twist_deg
            ));
            for e in &arm.elements {
                t.push_str(&format!(
                    "  {{ x_cm = {}, y_cm = {}, span_dir_deg = {} }},\n",
                    e.x_cm, e.y_cm, e.span_dir_deg
                ));
            }
            t.push_str("]\n");
        }
        t
    }
}

fn element() -> impl Strategy<Value = Element> {
    (-25.0..25.0f64, -25.0..25.0f64, -360.0..360.0f64).prop_map(|(x_cm, y_cm, span_dir_deg)| {
        Element {
            x_cm,
            y_cm,
            span_dir_deg,
        }
    })
}

fn arm() -> impl Strategy<Value = Arm> {
    (
        -30.0..30.0f64,
        -30.0..30.0f64,
        prop::collection::vec(element(), 1..5),
    )
        .prop_map(|(dihedral_deg, twist_deg, elements)| Arm {
            dihedral_deg,
            twist_deg,
            elements,
        })
}

fn design() -> impl Strategy<Value = DesignGen> {
    (
        (0.01..50.0f64, 0.01..30.0f64, 0.001..500.0f64),
        (-15.0..15.0f64, -15.0..15.0f64, 0.1..45.0f64),
        (0.0..2.0f64, 0.0..2.0f64, 0.0..1.0f64, 0.0..1.0f64),
        prop::collection::vec(arm(), 1..4),
    )
        .prop_map(
            |(
                (span_cm, chord_cm, mass_g),
                (alpha_fwd, alpha_bwd, stall),
                (drag_c, drag_s, k, ac),
                arms,
            )| {
                DesignGen {
                    span_cm,
                    chord_cm,
                    mass_g,
                    alpha_fwd,
                    alpha_bwd,
                    stall,
                    drag_c,
                    drag_s,
                    k,
                    ac,
                    arms,
                }
            },
        )
}

/// What a mutation does to one line of the file.
#[derive(Debug, Clone)]
enum Mutation {
    None,
    Remove(usize),
    Duplicate(usize),
    Retype(usize),
    Extreme(usize, &'static str),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let extreme = prop::sample::select(vec![
        "0", "-0.0", "1e300", "-1e300", "5e-324", "1e-300", "nan", "inf", "-inf", "1e-6",
    ]);
    prop_oneof![
        3 => Just(Mutation::None),
        1 => any::<usize>().prop_map(Mutation::Remove),
        1 => any::<usize>().prop_map(Mutation::Duplicate),
        1 => any::<usize>().prop_map(Mutation::Retype),
        2 => (any::<usize>(), extreme).prop_map(|(i, v)| Mutation::Extreme(i, v)),
    ]
}

fn mutate(text: &str, m: &Mutation) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let n = lines.len();
    match *m {
        Mutation::None => {}
        Mutation::Remove(i) => {
            lines.remove(i % n);
        }
        Mutation::Duplicate(i) => {
            let l = lines[i % n].clone();
            lines.insert(i % n, l);
        }
        Mutation::Retype(i) => {
            let l = &mut lines[i % n];
            if let Some((k, _)) = l.split_once(" = ") {
                *l = format!("{k} = \"text\"");
            }
        }
        Mutation::Extreme(i, v) => {
            let l = &mut lines[i % n];
            if let Some((k, rest)) = l.split_once(" = ") {
                // In an inline table, replace the first value only.
                let tail = rest.find(',').map_or("", |c| &rest[c..]);
                *l = format!("{k} = {v}{tail}");
            }
        }
    }
    lines.join("\n") + "\n"
}

fn throw() -> impl Strategy<Value = Throw> {
    let range = |p: ThrowParam| {
        let l = p.limits();
        let lo = if l.min_open { l.min + 1e-6 } else { l.min };
        lo..=l.max
    };
    (
        (
            range(ThrowParam::Spin),
            range(ThrowParam::Speed),
            range(ThrowParam::Layover),
            range(ThrowParam::Aim),
        ),
        (
            range(ThrowParam::Wind),
            range(ThrowParam::WindAngle),
            range(ThrowParam::Height),
            range(ThrowParam::Incidence),
        ),
    )
        .prop_map(
            |((spin, speed, layover, aim), (wind, angle, height, incidence))| Throw {
                spin_hz: spin,
                speed_m_s: speed,
                wind_angle_deg: angle,
                stand_up_deg: 90.0 - layover,
                aim_deg: aim,
                incidence_deg: incidence,
                height_m: height,
                wind_m_s: wind,
                release_phase_deg: 0.0,
            },
        )
}

fn config() -> impl Strategy<Value = SimConfig> {
    (
        (-5.0..-1.0f64, 1usize..=720, 1usize..=1000, -2.0..2.48f64),
        (
            any::<bool>(),
            0.0..=30.0f64,
            0.0..=5.0f64,
            0.0..=200.0f64,
            any::<bool>(),
        ),
    )
        .prop_map(
            |((log_dt, phases, refresh, log_t), (rk4, g, rho, min_range, wake))| SimConfig {
                dt_s: 10f64.powf(log_dt),
                phases,
                refresh,
                t_max_s: 10f64.powf(log_t),
                integrator: if rk4 {
                    Integrator::Rk4
                } else {
                    Integrator::Euler
                },
                gravity_m_s2: g,
                air_density_kg_m3: rho,
                min_range_m: min_range,
                model: boomsim::sim::Model::Hess,
                inflow: if wake {
                    boomsim::sim::Inflow::Momentum
                } else {
                    boomsim::sim::Inflow::None
                },
            },
        )
}

/// A flight's numbers must be finite and physical.
fn check_flight(flight: &boomsim::sim::Flight, throw: &Throw, config: &SimConfig) {
    assert!(!flight.samples.is_empty());
    assert!(flight.samples.len() <= Simulator::MAX_STEPS + 2);
    for s in &flight.samples {
        for v in [
            s.t_s,
            s.position_m[0],
            s.position_m[1],
            s.position_m[2],
            s.speed_m_s,
            s.spin_hz,
            s.stand_up_deg,
            s.direction_deg,
            s.elevation_deg,
            s.incidence_deg,
        ] {
            assert!(v.is_finite(), "non-finite sample {s:?}");
        }
        assert!(s.position_m[2] >= 0.0, "below ground: {s:?}");
        assert!(s.t_s <= config.t_max_s + config.dt_s, "past t_max: {s:?}");
        assert!(s.spin_hz >= 1.0 - 1e-9, "spin below the 1 Hz stop: {s:?}");
        assert!((-90.0..=90.0).contains(&s.incidence_deg), "{s:?}");
        assert!((-180.0..=180.0).contains(&s.stand_up_deg), "{s:?}");
        // The energy bound: nothing flies faster than a few times what the throw could give.
        let cap = 4.0 * (throw.speed_m_s + throw.wind_m_s + 100.0);
        assert!(s.speed_m_s <= cap, "speed {} beyond {cap}", s.speed_m_s);
    }
    let sum = &flight.summary;
    assert!(sum.range_m.is_finite() && sum.max_height_m.is_finite());
    assert!(sum.flight_time_s <= config.t_max_s + config.dt_s);
    if flight.stop == StopReason::Landed {
        assert_eq!(flight.samples.last().unwrap().position_m[2], 0.0);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn any_design_throw_and_model_ends_in_a_named_error_or_a_physical_flight(
        d in design(),
        m in mutation(),
        t in throw(),
        c in config(),
    ) {
        let text = mutate(&d.text(), &m);
        let design = match Design::from_toml("random.toml", &text) {
            Ok(design) => design,
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(msg.starts_with("random.toml"), "unnamed error: {msg}");
                return Ok(());
            }
        };
        let sim = match Simulator::new(&design.boomerang(), &c) {
            Ok(sim) => sim,
            Err(e) => {
                prop_assert!(!e.to_string().is_empty());
                return Ok(());
            }
        };
        match sim.fly(&t) {
            Ok(flight) => check_flight(&flight, &t, &c),
            Err(e) => prop_assert!(e.to_string().contains("diverged"), "{e}"),
        }
    }
}
