//! The flight: launch geometry read back as angles, Hess's equations in their flight-frame
//! component forms, invariances (no air, a superposed doubled design), stop conditions, and the
//! sample flight of PHYSICS.md section 9.

use crate::common;

use boomsim::aero::Loads;
use boomsim::design::Design;
use boomsim::dynamics::{Angles, Body, FlightFrame, State, derivative, incidence_rad};
use boomsim::sim::{
    Integrator, Preset, SimConfig, SimError, Simulator, StopReason, Throw, initial_state,
};
use common::{assert_close, design, fly, simulate};
use nalgebra::Vector3;
use proptest::prelude::*;

fn sample_throw() -> Throw {
    design("classic2d").throw.unwrap()
}

#[test]
fn sample_throw_initial_state_reads_back_as_the_throw() {
    // PHYSICS.md section 6 geometry, read back with section 7's angles: stand-up 50°,
    // elevation −10° (Hess's sign for aiming 10° up), direction −89°, incidence 0°.
    let s = initial_state(&sample_throw());
    let a = Angles::new(&s, &FlightFrame::new(&s, None));
    assert_close("stand-up", a.stand_up_rad.to_degrees(), 50.0, 1e-9);
    assert_close("elevation", a.elevation_rad.to_degrees(), -10.0, 1e-9);
    assert_close("direction", a.direction_rad.to_degrees(), -89.0, 1e-9);
    assert_close("incidence", a.incidence_rad.to_degrees(), 0.0, 1e-9);
    assert_close("speed", s.speed_m_s(), 15.0, 1e-12);
    assert_close(
        "spin",
        s.spin_rad_s,
        2.0 * std::f64::consts::PI * 21.0,
        1e-12,
    );
    assert_eq!(s.position, Vector3::new(0.0, 0.0, 1.8));
    // A right-handed throw leans its lift side to the thrower's left (+Y) and travels right.
    assert!(s.spin_axis.y > 0.0 && s.velocity.y < 0.0);
}

#[test]
fn incidence_at_release_tilts_the_velocity_onto_the_underside() {
    let mut t = sample_throw();
    t.incidence_deg = 7.0;
    let s = initial_state(&t);
    assert_close("incidence", incidence_rad(&s).to_degrees(), 7.0, 1e-9);
}

fn unit(v: [f64; 3]) -> Vector3<f64> {
    Vector3::from(v).normalize()
}

proptest! {
    /// The vector form of Hess's equations against the familiar flight-frame forms
    /// dVc/dt = (−F_x cos α − F_z sin α)/M and dα/dt = (F_x sin α − F_z cos α)/(M Vc) + T_x/(I3 ω),
    /// on random states and loads; relative tolerance 1e-9.
    #[test]
    fn component_forms_agree_with_the_vector_form(
        v in prop::array::uniform3(-20.0f64..20.0),
        z in prop::array::uniform3(-1.0f64..1.0),
        f in prop::array::uniform3(-2.0f64..2.0),
        t in prop::array::uniform3(-0.01f64..0.01),
        spin in 20.0f64..200.0,
        g in 0.0f64..10.0,
    ) {
        let vel = Vector3::from(v);
        prop_assume!(vel.norm() > 1.0 && Vector3::from(z).norm() > 0.2);
        let state = State { position: Vector3::zeros(), velocity: vel, spin_axis: unit(z), spin_rad_s: spin };
        let frame = FlightFrame::new(&state, None);
        prop_assume!((vel - vel.dot(&frame.z) * frame.z).norm() > 0.1);
        let loads = Loads { force: Vector3::from(f), torque: Vector3::from(t) };
        let body = Body { mass_kg: 0.048, i3_kg_m2: 5.5e-4, gravity_m_s2: g };
        let d = derivative(&state, &frame, &loads, &body);
        // Total force in flight-frame components, gravity included.
        let total = frame.to_flight(&(d.velocity * body.mass_kg));
        let vc = state.speed_m_s();
        let alpha = incidence_rad(&state);
        let dvc_vector = vel.dot(&d.velocity) / vc;
        let dvc_form = (-total.x * alpha.cos() - total.z * alpha.sin()) / body.mass_kg;
        prop_assert!((dvc_vector - dvc_form).abs() <= 1e-9 * (1.0 + dvc_form.abs()), "dVc/dt {} vs {}", dvc_vector, dvc_form);
        // sin α = −V·ẑ/Vc, so cos α · dα/dt = −(V'·ẑ + V·ẑ')/Vc + (V·ẑ) Vc'/Vc².
        let vz = vel.dot(&state.spin_axis);
        let dsin = -(d.velocity.dot(&state.spin_axis) + vel.dot(&d.spin_axis)) / vc + vz * dvc_vector / (vc * vc);
        let dalpha_vector = dsin / alpha.cos();
        let dalpha_form = (total.x * alpha.sin() - total.z * alpha.cos()) / (body.mass_kg * vc)
            + loads.torque.x / (body.i3_kg_m2 * spin);
        prop_assert!((dalpha_vector - dalpha_form).abs() <= 1e-9 * (1.0 + dalpha_form.abs()), "dα/dt {} vs {}", dalpha_vector, dalpha_form);
    }
}

#[test]
fn torque_directions_follow_hess() {
    // A positive T_x turns ẑ towards x̂ (the boomerang turns left); a positive T_y turns ẑ
    // towards ŷ (it lays over); T_z spins it up.
    let state = initial_state(&sample_throw());
    let frame = FlightFrame::new(&state, None);
    // No gravity, so that only the torque moves the frame.
    let body = Body {
        mass_kg: 0.048,
        i3_kg_m2: 5.5e-4,
        gravity_m_s2: 0.0,
    };
    let dx = derivative(
        &state,
        &frame,
        &Loads {
            force: Vector3::zeros(),
            torque: Vector3::x() * 1e-3,
        },
        &body,
    );
    let dy = derivative(
        &state,
        &frame,
        &Loads {
            force: Vector3::zeros(),
            torque: Vector3::y() * 1e-3,
        },
        &body,
    );
    let dz = derivative(
        &state,
        &frame,
        &Loads {
            force: Vector3::zeros(),
            torque: Vector3::z() * 1e-3,
        },
        &body,
    );
    let rate = 1e-3 / (body.i3_kg_m2 * state.spin_rad_s);
    assert_close("ẑ' along x̂", dx.spin_axis.dot(&frame.x), rate, 1e-12);
    assert_close("ẑ' along ŷ", dy.spin_axis.dot(&frame.y), rate, 1e-12);
    assert_close("ω'", dz.spin_rad_s, 1e-3 / body.i3_kg_m2, 1e-9);
    // Laying over: a stand-up angle that falls.
    let after = state.advanced(&dy, 0.01);
    let a0 = Angles::new(&state, &frame).stand_up_rad;
    let a1 = Angles::new(&after, &FlightFrame::new(&after, Some(frame.x))).stand_up_rad;
    assert_close("stand-up falls by the tilt", a0 - a1, rate * 0.01, 1e-9);
}

#[test]
fn without_air_the_path_is_euler_s_parabola_and_the_spin_is_constant() {
    // ρ = 0: only gravity. Forward Euler gives X_n = X0 + V0·nΔt and
    // Z_n = h + V0z·nΔt − g Δt² n(n−1)/2 exactly (to rounding).
    let d = design("classic2d");
    let throw = sample_throw();
    let config = SimConfig {
        air_density_kg_m3: 0.0,
        ..SimConfig::preset(Preset::Coarse)
    };
    let flight = simulate(&d.boomerang(), &throw, &config);
    let v0 = initial_state(&throw).velocity;
    let (dt, g) = (config.dt_s, config.gravity_m_s2);
    assert_eq!(flight.stop, StopReason::Landed);
    for (n, s) in flight
        .samples
        .iter()
        .enumerate()
        .take(flight.samples.len() - 1)
    {
        let t = n as f64 * dt;
        let nf = n as f64;
        assert_close("X", s.position_m[0], v0.x * t, 1e-9);
        assert_close("Y", s.position_m[1], v0.y * t, 1e-9);
        assert_close(
            "Z",
            s.position_m[2],
            1.8 + v0.z * t - g * dt * dt * nf * (nf - 1.0) / 2.0,
            1e-9,
        );
        assert_eq!(s.spin_hz, 21.0, "spin at step {n}");
    }
    // Landing interpolated to Z = 0, between the last two steps.
    let last = flight.samples.last().unwrap();
    assert_eq!(last.position_m[2], 0.0);
    let before = flight.samples[flight.samples.len() - 2];
    assert!(last.t_s > before.t_s && last.t_s <= before.t_s + dt);
}

#[test]
fn without_air_or_gravity_it_flies_straight_until_the_time_limit() {
    let config = SimConfig {
        air_density_kg_m3: 0.0,
        gravity_m_s2: 0.0,
        t_max_s: 2.0,
        ..SimConfig::preset(Preset::Coarse)
    };
    let flight = simulate(&design("tri3").boomerang(), &sample_throw(), &config);
    assert_eq!(flight.stop, StopReason::TimeLimit);
    assert_eq!(flight.samples.len(), 201);
    assert_close("flight time", flight.summary.flight_time_s, 2.0, 1e-12);
    assert_close(
        "range",
        flight.summary.range_m,
        15.0 * (10f64).to_radians().cos() * 2.0,
        1e-9,
    );
}

/// A design made of every element of `d` twice, one on top of the other.
fn superposed_twice(d: &Design) -> Design {
    let mut twice = d.clone();
    twice.elements.extend(d.elements.clone());
    twice
}

#[test]
fn a_superposed_doubled_design_flies_the_same_path() {
    // Twice the mass, I3, force and torque: the same accelerations, so the same flight (to
    // rounding), with both integrators.
    let d = design("classic2d");
    let twice = superposed_twice(&d);
    for integrator in [Integrator::Euler, Integrator::Rk4] {
        let config = SimConfig {
            integrator,
            ..SimConfig::preset(Preset::Coarse)
        };
        let a = simulate(&d.boomerang(), &sample_throw(), &config);
        let b = simulate(&twice.boomerang(), &sample_throw(), &config);
        assert_eq!(a.samples.len(), b.samples.len(), "{integrator:?}");
        for (x, y) in a.samples.iter().zip(&b.samples) {
            for k in 0..3 {
                assert_close("position", y.position_m[k], x.position_m[k], 1e-6);
            }
            assert_close("spin", y.spin_hz, x.spin_hz, 1e-6);
        }
    }
}

#[test]
fn hex6_flies_tri3_s_path_when_the_phases_are_a_multiple_of_six() {
    // hex6 is tri3 plus tri3 turned by 60°: with N = 12 phases (30° apart) the turned copy sees
    // the same phases, so the averaged loads are exactly twice tri3's.
    let tri = design("tri3");
    let hex = design("hex6");
    let throw = tri.throw.unwrap();
    let config = SimConfig::preset(Preset::Coarse);
    let a = simulate(&tri.boomerang(), &throw, &config);
    let b = simulate(&hex.boomerang(), &throw, &config);
    let n = a.samples.len().min(b.samples.len());
    assert!(n > 300);
    for (x, y) in a.samples[..n - 1].iter().zip(&b.samples[..n - 1]) {
        let d = ((x.position_m[0] - y.position_m[0]).powi(2)
            + (x.position_m[1] - y.position_m[1]).powi(2))
        .sqrt();
        assert!(d < 0.05, "at t = {} the paths are {d} m apart", x.t_s);
    }
}

#[test]
fn sample_flight_returns_as_physics_md_describes() {
    // PHYSICS.md section 9: out to about 20 m, up to about 6 m, turning left through nearly a
    // full circle while laying over to almost flat, back near the thrower after about 7.5 s,
    // hovering down, with roughly two thirds of its spin left.
    let f = fly(&design("classic2d"), Preset::Coarse);
    let s = f.summary;
    assert_eq!(s.stop, StopReason::Landed);
    assert!((15.0..=25.0).contains(&s.range_m), "range {}", s.range_m);
    assert!(
        (3.0..=9.0).contains(&s.max_height_m),
        "height {}",
        s.max_height_m
    );
    assert!(
        (5.0..=10.0).contains(&s.flight_time_s),
        "time {}",
        s.flight_time_s
    );
    let landing = s.landing_distance_m.unwrap();
    assert!(landing <= 10.0, "lands {landing} m away");
    let turned = f.samples.last().unwrap().direction_deg - f.samples[0].direction_deg;
    assert!(turned > 180.0, "turned left through {turned}°");
    assert!(
        s.min_stand_up_deg < 20.0,
        "least stand-up {}",
        s.min_stand_up_deg
    );
    assert!(
        (0.5..=0.85).contains(&s.spin_left_fraction),
        "spin left {}",
        s.spin_left_fraction
    );
    let last = f.samples.last().unwrap();
    assert!(
        last.incidence_deg > 45.0,
        "hovering down: incidence {}",
        last.incidence_deg
    );
    assert!(
        s.catch.is_some_and(|c| c.distance_m < 8.0),
        "catch {:?}",
        s.catch
    );
    assert!(
        s.tip_speed_ratio > 1.0 && s.tip_speed_ratio < 2.0,
        "ωR/Vc {}",
        s.tip_speed_ratio
    );
}

#[test]
fn fine_and_coarse_agree_for_the_first_four_seconds() {
    let d = design("classic2d");
    let coarse = fly(&d, Preset::Coarse);
    let fine = fly(&d, Preset::Fine);
    for c in coarse.samples.iter().filter(|s| s.t_s <= 4.0) {
        let f = fine
            .samples
            .iter()
            .min_by(|a, b| (a.t_s - c.t_s).abs().total_cmp(&(b.t_s - c.t_s).abs()))
            .unwrap();
        assert!((f.t_s - c.t_s).abs() < 1e-9);
        let gap = (0..3)
            .map(|k| (f.position_m[k] - c.position_m[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            gap < 0.5,
            "at t = {} coarse and fine are {gap} m apart",
            c.t_s
        );
        assert_close("stand-up", f.stand_up_deg, c.stand_up_deg, 2.0);
    }
}

#[test]
fn rk4_agrees_with_fine_euler() {
    let d = design("classic2d");
    let fine = fly(&d, Preset::Fine);
    let config = SimConfig {
        integrator: Integrator::Rk4,
        ..SimConfig::preset(Preset::Fine)
    };
    let rk4 = simulate(&d.boomerang(), &sample_throw(), &config);
    assert_close("range", rk4.summary.range_m, fine.summary.range_m, 0.5);
    assert_close(
        "flight time",
        rk4.summary.flight_time_s,
        fine.summary.flight_time_s,
        0.5,
    );
}

#[test]
fn same_inputs_give_the_same_numbers() {
    let d = design("tri3");
    assert_eq!(fly(&d, Preset::Fine), fly(&d, Preset::Fine));
}

#[test]
fn a_flight_that_blows_up_is_an_error_naming_the_step() {
    // Regression (issue 7): absurdly dense air overflowed the loads and the flight was reported
    // as a result. It is an error now, at the first step, with what to change.
    let d = design("classic2d");
    let config = SimConfig {
        air_density_kg_m3: 1e300,
        ..SimConfig::preset(Preset::Coarse)
    };
    // ρ = 1e300 is outside the allowed settings: refused before flying.
    assert!(matches!(
        Simulator::new(&d.boomerang(), &config),
        Err(SimError::Setting(_))
    ));
    // tri3 at 95 Hz in air of 4.2 kg/m³ with a 0.07 s RK4 step flew to a "range" of 1.1e16 m
    // and exited 0.
    let mut throw = design("tri3").throw.unwrap();
    throw.spin_hz = 95.0;
    let config = SimConfig {
        dt_s: 0.07,
        air_density_kg_m3: 4.2,
        integrator: Integrator::Rk4,
        ..SimConfig::preset(Preset::Coarse)
    };
    let err = Simulator::new(&design("tri3").boomerang(), &config)
        .unwrap()
        .fly(&throw)
        .unwrap_err();
    let SimError::Diverged { step, t_s, .. } = err else {
        panic!("expected a divergence, got {err}");
    };
    assert!(
        step <= 20 && t_s <= 1.4,
        "caught late: step {step}, t {t_s}"
    );
    let text = err.to_string();
    assert!(
        text.contains(&format!("diverged at step {step}"))
            && text.contains("smaller --dt")
            && text.contains("--preset fine"),
        "{text}"
    );
}

#[test]
fn the_spin_stop_is_reported_at_1_hz_not_at_the_overshoot() {
    // Regression (issue 7): a flight stopped for low spin reported the step's overshoot (once
    // "spin left −115009 Hz"). The last sample is interpolated to where the spin crosses 1 Hz.
    let d = design("classic2d");
    let mut slow = sample_throw();
    slow.spin_hz = 1.05;
    let g = simulate(
        &d.boomerang(),
        &slow,
        &SimConfig {
            gravity_m_s2: 0.0,
            ..SimConfig::preset(Preset::Coarse)
        },
    );
    assert_eq!(g.stop, StopReason::SpinTooLow);
    let last = g.samples.last().unwrap();
    assert_close("final spin", last.spin_hz, 1.0, 1e-12);
    assert_close("summary spin", g.summary.final_spin_hz, 1.0, 1e-12);
    let before = g.samples[g.samples.len() - 2];
    assert!(before.spin_hz > 1.0 && before.t_s < last.t_s);
}

#[test]
fn summary_only_flights_give_the_same_summary_as_full_flights() {
    for name in ["classic2d", "tri3", "hex6"] {
        let d = design(name);
        for preset in [Preset::Coarse, Preset::Fine] {
            let sim = Simulator::new(&d.boomerang(), &SimConfig::preset(preset)).unwrap();
            let throw = d.throw.unwrap();
            assert_eq!(
                sim.fly(&throw).unwrap().summary,
                sim.fly_summary(&throw).unwrap(),
                "{name} {preset:?}"
            );
        }
    }
}

/// Numbers from an independent Python implementation of PHYSICS.md sections 1–9, written from
/// the text alone (not from this code) for this check: `validation/hess.py`, re-run with
/// `python3 validation/check.py hess` (see `validation/README.md`). Along the whole path it
/// agrees with boomsim to 1e-12 m (`validation/paths.py`). Tolerances are the printed digits of
/// that reference.
#[test]
fn val_sample_flights_match_the_independent_python_implementation() {
    let check = |name: &str, preset: Preset, want: [f64; 9]| {
        let s = fly(&design(name), preset).summary;
        let [range, range_t, height, time, lx, ly, catch, spin, stand] = want;
        assert_close("range", s.range_m, range, 1e-4);
        assert_close("range time", s.range_t_s, range_t, 5e-3);
        assert_close("greatest height", s.max_height_m, height, 1e-4);
        assert_close("flight time", s.flight_time_s, time, 1e-5);
        let [x, y] = s.landing_point_m.unwrap();
        assert_close("landing X", x, lx, 1e-4);
        assert_close("landing Y", y, ly, 1e-4);
        assert_close("catch", s.catch.unwrap().distance_m, catch, 1e-4);
        assert_close("final spin", s.final_spin_hz, spin, 1e-4);
        assert_close("least stand-up", s.min_stand_up_deg, stand, 1e-3);
    };
    check(
        "classic2d",
        Preset::Coarse,
        [
            17.6551, 2.33, 5.8874, 8.71856, 3.3955, -4.5607, 4.7087, 14.7875, 12.313,
        ],
    );
    check(
        "classic2d",
        Preset::Fine,
        [
            17.8141, 2.345, 5.8545, 8.56712, 3.0788, -4.8873, 4.8052, 14.5875, 12.744,
        ],
    );
    check(
        "tri3",
        Preset::Coarse,
        [
            18.641185, 2.33, 4.0276, 5.778553, 0.965287, -2.265477, 1.794589, 13.616740, 28.786200,
        ],
    );
}
