//! The rigid-body model of PHYSICS.md section 10 against what physics says it must do.
//!
//! A rigid body with no air (ρ = 0) feels only gravity, which acts at the COM: its COM follows the
//! parabola exactly, and its angular momentum `L = R I Ω` (in XYZ) and rotational energy
//! `½ Ω·I Ω` are constants of the motion. Classic RK4 keeps them to a local error of O(Δt⁵), so
//! over a fixed time their drift falls by about 2⁴ = 16 each time Δt is halved. A torque-free
//! symmetric top (I1 = I2) has a closed form: its symmetry axis turns about the fixed L at the
//! rate |L|/I1, at a constant angle to it. With air, the model's loads at one instant, averaged
//! over a revolution of body phase, are section 3's phase-averaged loads; and the whole flight
//! converges as Δt halves. Three-bladers (I1 = I2, no wobble) fly nearly Hess's path; classic2d
//! (I1 ≪ I2) does not. Every tolerance below is stated with what it covers, and every failure
//! prints both numbers.

use crate::common;

use std::f64::consts::PI;

use boomsim::aero::{BodyTable, Flow, PhaseTable};
use boomsim::design::Boomerang;
use boomsim::dynamics::rigid::{RigidBody, RigidState};
use boomsim::dynamics::{FlightFrame, State};
use boomsim::sim::integrate::rk4_step_of;
use boomsim::sim::rigid::{self as rigid_sim, RigidModel, rigid_body};
use boomsim::sim::{Flight, Model, Preset, SimConfig, SimError, Simulator, StopReason, Throw};
use common::{assert_close, design, simulate};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

fn throw_of(name: &str) -> Throw {
    design(name).throw.expect("shipped designs carry a throw")
}

/// Section 10's fixed-step RK4 at `dt_s` (what `--dt` flies): the numbers below are its.
fn rigid_config(dt_s: f64) -> SimConfig {
    SimConfig::rigid_fixed(dt_s)
}

fn fly_rigid(b: &Boomerang, throw: &Throw, config: &SimConfig) -> Flight {
    assert_eq!(config.model, Model::Rigid);
    simulate(b, throw, config)
}

/// Integrates `state` for `steps` steps of `h` with no air, calling `each` after every step.
fn coast(
    body: &Boomerang,
    state: RigidState,
    h: f64,
    steps: usize,
    mut each: impl FnMut(&RigidState, &RigidBody),
) -> RigidState {
    let table = BodyTable::new(body);
    let model = RigidModel::new(&table, rigid_body(body, 9.81), Vector3::zeros(), 0.0);
    let mut s = state;
    for _ in 0..steps {
        s = rk4_step_of(&model, &s, h).renormalized();
        each(&s, model.body());
    }
    s
}

/// A state spinning at `omega` (body components) with the body turned arbitrarily.
fn tumbling(omega: Vector3<f64>) -> RigidState {
    RigidState {
        position: Vector3::new(0.0, 0.0, 1.8),
        velocity: Vector3::new(10.0, -5.0, 3.0),
        orientation: UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1).into_inner(),
        angular_velocity: omega,
    }
}

#[test]
fn without_air_angular_momentum_and_energy_are_kept_to_fourth_order() {
    // classic2d's inertia (I1 = 257, I2 = 5227 g·cm²), tumbling: Ω tilted off z_b by ~10°. Over
    // 0.5 s (about 10 revolutions) the largest drift of L (relative, as a vector in XYZ) and of
    // the energy must fall by at least 12 per halving of Δt (RK4's order gives 16; measured:
    // L 16.0× and 16.0×, energy 25.8× and 24×, the energy error's leading term cancelling), and
    // be below 2e-9 at Δt = 1e-4 s (measured: L 1.2e-9, energy 1.2e-11).
    let b = design("classic2d").boomerang();
    let start = tumbling(Vector3::new(15.0, 18.0, 130.0));
    let drift = |h: f64| {
        let body = rigid_body(&b, 9.81);
        let (l0, e0) = (
            start.angular_momentum(&body),
            start.rotational_energy(&body),
        );
        let (mut dl, mut de) = (0.0f64, 0.0f64);
        coast(&b, start, h, (0.5 / h).round() as usize, |s, body| {
            dl = dl.max((s.angular_momentum(body) - l0).norm() / l0.norm());
            de = de.max((s.rotational_energy(body) - e0).abs() / e0);
        });
        (dl, de)
    };
    let runs: Vec<(f64, (f64, f64))> = [4e-4, 2e-4, 1e-4].iter().map(|&h| (h, drift(h))).collect();
    for w in runs.windows(2) {
        let (h, (dl0, de0)) = w[0];
        let (_, (dl1, de1)) = w[1];
        println!(
            "Δt {h}: |ΔL|/L {dl0:.3e} → {dl1:.3e} ({:.1}×), ΔE/E {de0:.3e} → {de1:.3e} ({:.1}×)",
            dl0 / dl1,
            de0 / de1
        );
        assert!(
            dl0 / dl1 >= 12.0,
            "L drift ratio at Δt {h}: {dl0:e} / {dl1:e} = {}",
            dl0 / dl1
        );
        assert!(
            de0 / de1 >= 12.0,
            "energy drift ratio at Δt {h}: {de0:e} / {de1:e} = {}",
            de0 / de1
        );
    }
    let (_, (dl, de)) = runs[2];
    assert!(
        dl < 2e-9 && de < 2e-9,
        "drift at Δt 1e-4 s: L {dl:e}, energy {de:e}"
    );
}

#[test]
fn without_air_the_path_is_the_parabola() {
    // ρ = 0: the COM feels only gravity, and RK4 integrates a constant acceleration exactly:
    // X(t) = X0 + V0 t − ½ g t² Ẑ to rounding (1e-9 m over the flight), every 0.01 s.
    let d = design("classic2d");
    let throw = throw_of("classic2d");
    let config = SimConfig {
        air_density_kg_m3: 0.0,
        ..rigid_config(1e-4)
    };
    let f = fly_rigid(&d.boomerang(), &throw, &config);
    assert_eq!(f.stop, StopReason::Landed);
    let s0 = boomsim::sim::initial_state(&throw);
    let (x0, v0) = (s0.position, s0.velocity);
    for s in &f.samples[..f.samples.len() - 1] {
        let t = s.t_s;
        let want = x0 + v0 * t + Vector3::new(0.0, 0.0, -0.5 * 9.81 * t * t);
        for k in 0..3 {
            assert_close(&format!("X[{k}] at {t} s"), s.position_m[k], want[k], 1e-9);
        }
        assert_close("spin", s.spin_hz, 21.0, 1e-9);
    }
    // Samples every 0.01 s (100 steps of 1e-4 s), then the landing.
    assert_close("second sample", f.samples[1].t_s, 0.01, 1e-12);
    let landing_t = (v0.z + (v0.z * v0.z + 2.0 * 9.81 * x0.z).sqrt()) / 9.81;
    // Interpolated linearly between steps 1e-4 s apart: the error is ½ g Δt² / |Vz| at most.
    assert_close("landing time", f.summary.flight_time_s, landing_t, 1e-7);
}

#[test]
fn torque_free_symmetric_top_precesses_at_its_analytic_rate() {
    // tri3: I1 = I2 (three-fold symmetric). Torque-free, Ω starting 5° off z_b: L stays fixed
    // in XYZ, the symmetry axis ẑ = R z_b keeps a constant angle θ to L and turns about it at
    // Ω_p = |L|/I1. Over 0.3 s (about 16 turns of the cone) the turned angle must match
    // Ω_p·t to 1e-7 relative, and θ stay constant to 1e-10 rad.
    let b = design("tri3").boomerang();
    let body = rigid_body(&b, 9.81);
    let i1 = body.inertia_kg_m2.x;
    assert!(
        (body.inertia_kg_m2.y - i1).abs() < 1e-9 * i1,
        "tri3 is symmetric"
    );
    let w = 2.0 * PI * 27.0;
    let start = tumbling(Vector3::new(w * 5f64.to_radians().tan(), 0.0, w));
    let l = start.angular_momentum(&body);
    let l_hat = l.normalize();
    let rate = l.norm() / i1;
    // Angles about L measured from a fixed reference perpendicular to it.
    let e1 = l_hat.cross(&Vector3::x()).normalize();
    let e2 = l_hat.cross(&e1);
    let axis = |s: &RigidState| s.rotation().column(2).into_owned();
    let azimuth = |z: Vector3<f64>| z.dot(&e2).atan2(z.dot(&e1));
    let cone = |z: Vector3<f64>| z.dot(&l_hat).clamp(-1.0, 1.0).acos();
    let theta0 = cone(axis(&start));
    let (mut turned, mut last) = (0.0, azimuth(axis(&start)));
    let mut worst_theta: f64 = 0.0;
    let h = 1e-4;
    let steps = 3000;
    coast(&b, start, h, steps, |s, _| {
        let z = axis(s);
        let a = azimuth(z);
        turned += (a - last + PI).rem_euclid(2.0 * PI) - PI;
        last = a;
        worst_theta = worst_theta.max((cone(z) - theta0).abs());
    });
    let t = steps as f64 * h;
    println!(
        "turned {turned} rad, analytic {} rad; cone angle drift {worst_theta:e}",
        rate * t
    );
    assert_close(
        "precession angle / analytic",
        turned / (rate * t),
        1.0,
        1e-7,
    );
    assert!(
        worst_theta < 1e-10,
        "cone angle drifted by {worst_theta:e} rad"
    );
}

/// The flight frame of the sample throw at release, and a body at spin phase `beta` in it.
fn body_at_phase(frame: &FlightFrame, beta: f64) -> Matrix3<f64> {
    let (c, s) = (beta.cos(), beta.sin());
    let x_b = c * frame.x + s * frame.y;
    let y_b = -s * frame.x + c * frame.y;
    Matrix3::from_columns(&[x_b, y_b, frame.z])
}

/// A flight state away from release: tilted, sinking, in a cross wind.
fn fixed_state() -> (State, Vector3<f64>) {
    let state = State {
        position: Vector3::new(3.0, -5.0, 2.0),
        velocity: Vector3::new(4.0, -11.0, -1.5),
        spin_axis: Vector3::new(0.2, 0.6, 0.8).normalize(),
        spin_rad_s: 2.0 * PI * 18.0,
    };
    (state, Vector3::new(-2.0, 0.5, 0.0))
}

/// The instantaneous loads at body phase `beta` (Ω = ω z_b), in flight-frame components.
fn instant_loads(
    table: &BodyTable,
    state: &State,
    frame: &FlightFrame,
    wind: Vector3<f64>,
    beta: f64,
) -> (Vector3<f64>, Vector3<f64>) {
    let r = body_at_phase(frame, beta);
    let omega = Vector3::new(0.0, 0.0, state.spin_rad_s);
    let loads = table.loads(&(r.transpose() * (state.velocity - wind)), &omega, 1.2);
    (
        frame.to_flight(&(r * loads.force)),
        frame.to_flight(&(r * loads.torque)),
    )
}

#[test]
fn revolution_mean_of_the_instant_loads_is_the_phase_average() {
    // Section 10's loads at body phases β_k = 2πk/N, averaged, are section 3's loads with N
    // phases (the same geometry, to rounding: 1e-12 relative); as N grows both converge to the
    // continuous revolution mean (here N = 720), the gap falling at least 4× per quadrupling
    // of N until rounding.
    let b = design("classic2d").boomerang();
    let table = BodyTable::new(&b);
    let (state, wind) = fixed_state();
    let frame = FlightFrame::new(&state, None);
    let flow = Flow {
        velocity: frame.to_flight(&state.velocity),
        wind: frame.to_flight(&wind),
        spin_rad_s: state.spin_rad_s,
        air_density_kg_m3: 1.2,
    };
    let mean = |n: usize| {
        let (mut f, mut t) = (Vector3::zeros(), Vector3::zeros());
        for k in 0..n {
            let (fk, tk) =
                instant_loads(&table, &state, &frame, wind, 2.0 * PI * k as f64 / n as f64);
            f += fk;
            t += tk;
        }
        (f / n as f64, t / n as f64)
    };
    let limit = PhaseTable::new(&b, 720).loads(&flow);
    let mut previous_gap = f64::INFINITY;
    for n in [3, 12, 48, 192] {
        let (f, t) = mean(n);
        let averaged = PhaseTable::new(&b, n).loads(&flow);
        assert!(
            (f - averaged.force).norm() <= 1e-12 * averaged.force.norm(),
            "N = {n}: force {f:?} vs {:?}",
            averaged.force
        );
        assert!(
            (t - averaged.torque).norm() <= 1e-12 * averaged.torque.norm(),
            "N = {n}: torque {t:?} vs {:?}",
            averaged.torque
        );
        let gap = (f - limit.force).norm() / limit.force.norm()
            + (t - limit.torque).norm() / limit.torque.norm();
        println!("N = {n}: gap to N = 720 {gap:.3e}");
        assert!(
            gap < previous_gap / 4.0 || gap < 1e-12,
            "N = {n}: gap {gap:e} after {previous_gap:e}"
        );
        previous_gap = gap;
    }
}

#[test]
fn body_frame_loads_are_section_10_s_field_frame_loads() {
    // BodyTable evaluates the loads in body components (Rᵀ(V − W) + Ω × r); section 10 writes
    // them in XYZ (r_w = R r, u = V − W + (RΩ) × r_w). A rotation keeps dot and cross products:
    // the two agree to rounding (1e-12 relative), for a tumbling Ω and any attitude.
    let b = design("classic2d").boomerang();
    let table = BodyTable::new(&b);
    for k in 0..20 {
        let a = k as f64 * 0.37;
        let q = UnitQuaternion::from_euler_angles(a, 1.3 - a, 0.5 * a);
        let r = q.to_rotation_matrix().into_inner();
        let omega = Vector3::new(10.0 * a.sin(), -8.0 * a.cos(), 120.0 + k as f64);
        let relative = Vector3::new(-12.0 + a, 4.0 * a.sin(), -2.0);
        let body = table.loads(&(r.transpose() * relative), &omega, 1.2);
        let (mut force, mut torque) = (Vector3::zeros(), Vector3::zeros());
        for el in table.elements() {
            let r_w = r * el.position;
            let u = relative + (r * omega).cross(&r_w);
            // Section 3's steps 2–7 with the element axes in XYZ.
            let mut world = *el;
            world.normal = r * el.normal;
            world.chord_axis = r * el.chord_axis;
            world.span_axis = r * el.span_axis;
            if let Some(load) = world.load(&u, 1.2) {
                force += load.force;
                torque += (r * el.aero_centre).cross(&load.force);
            }
        }
        assert!(
            (r * body.force - force).norm() <= 1e-12 * force.norm(),
            "force {:?} vs {force:?}",
            r * body.force
        );
        assert!(
            (r * body.torque - torque).norm() <= 1e-12 * torque.norm(),
            "torque {:?} vs {torque:?}",
            r * body.torque
        );
    }
}

/// The largest distance between two flights' positions at their common sample times up to `t_end`.
fn separation(a: &Flight, b: &Flight, t_end: f64) -> (f64, f64) {
    let mut worst = (0.0, 0.0);
    for s in a.samples.iter().filter(|s| s.t_s <= t_end + 1e-9) {
        if let Some(o) = b.samples.iter().find(|o| (o.t_s - s.t_s).abs() < 1e-9) {
            let d = (0..3)
                .map(|k| (s.position_m[k] - o.position_m[k]).powi(2))
                .sum::<f64>()
                .sqrt();
            if d > worst.0 {
                worst = (d, s.t_s);
            }
        }
    }
    worst
}

#[test]
fn rigid_flight_converges_as_the_step_halves() {
    // classic2d's sample throw over its first second (before it lands), at Δt = 4e-4 … 5e-5 s:
    // successive differences must fall by at least 3 per halving, and at the default 1e-4 s the
    // path must be within 3e-6 m of the 5e-5 s one. Measured: 2.4e-5, 5.9e-6, 1.4e-6 m — about
    // 4× a halving, second order and not RK4's fourth: the loads are only piecewise smooth in
    // the state (the sawtooth's corners at ±α_stall, the switch of α_s where u_c changes sign,
    // |cos Λ|), and every element crosses such a corner several times a revolution, each
    // crossing leaving an O(Δt²) error. The independent implementation sees the same
    // (`validation/rigid.py`, `python3 validation/check.py extras`: 2.4e-5, 5.9e-6, 1.4e-6 m).
    let d = design("classic2d");
    let b = d.boomerang();
    let throw = throw_of("classic2d");
    let flights: Vec<Flight> = [4e-4, 2e-4, 1e-4, 5e-5]
        .iter()
        .map(|&dt| {
            fly_rigid(
                &b,
                &throw,
                &SimConfig {
                    t_max_s: 1.0,
                    ..rigid_config(dt)
                },
            )
        })
        .collect();
    let gaps: Vec<f64> = flights
        .windows(2)
        .map(|w| separation(&w[0], &w[1], 1.0).0)
        .collect();
    println!("successive gaps {gaps:?}");
    for w in gaps.windows(2) {
        assert!(
            w[0] / w[1] >= 3.0,
            "gaps {:e} then {:e}: ratio {}",
            w[0],
            w[1],
            w[0] / w[1]
        );
    }
    assert!(gaps[2] < 3e-6, "Δt 1e-4 vs 5e-5 s: {} m", gaps[2]);
}

#[test]
fn three_bladers_follow_hess_over_the_first_second() {
    // tri3 and hex6 have I1 = I2: no wobble, and the instantaneous loads of a three-fold (six-
    // fold) rotor vary at 3ω (6ω) about their mean, which moves the spin axis by only
    // (torque ripple)/(I3 ω · 3ω). They should fly Hess's path, as far as the averaging and
    // Hess's own discretisation allow. Measured largest separations over the first second
    // (both at 1.0 s): against Hess coarse (the default), tri3 0.172 m and hex6 0.174 m, most of
    // it the coarse preset's own error; against a converged Hess (RK4, Δt 1e-3 s, N = 96),
    // tri3 0.097 m and hex6 0.081 m — the independent implementation finds 0.097 m and 0.081 m
    // against its own converged Hess (`python3 validation/check.py extras`), and PHYSICS.md
    // "about 0.1 m". The test allows 0.25 m and 0.12 m: a quarter above the measurement, far
    // below the metres a wobbling two-blader parts by.
    for name in ["tri3", "hex6"] {
        let d = design(name);
        let b = d.boomerang();
        let throw = throw_of(name);
        let rigid = fly_rigid(&b, &throw, &rigid_config(1e-4));
        let coarse = simulate(&b, &throw, &SimConfig::preset(Preset::Coarse));
        let converged = simulate(
            &b,
            &throw,
            &SimConfig {
                dt_s: 1e-3,
                phases: 96,
                integrator: boomsim::sim::Integrator::Rk4,
                ..SimConfig::preset(Preset::Coarse)
            },
        );
        let (c, ct) = separation(&rigid, &coarse, 1.0);
        let (v, vt) = separation(&rigid, &converged, 1.0);
        println!(
            "{name}: vs Hess coarse {c:.4} m at {ct:.2} s, vs converged Hess {v:.4} m at {vt:.2} s"
        );
        assert!(c < 0.25, "{name}: {c} m from Hess coarse at {ct} s");
        assert!(v < 0.12, "{name}: {v} m from converged Hess at {vt} s");
    }
}

#[test]
fn classic2d_lays_over_far_faster_than_hess() {
    // PHYSICS.md section 10: classic2d (I1 ≪ I2) lays over far faster than Hess's model says and
    // comes down after about 1.4 s (measured 1.371 s, 5.1 m from a converged Hess at 1 s).
    //
    // With I1 = I2 = I3/2 (I3 kept) the text says its stand-up stays near Hess's but it still
    // parts by about 3.5 m after 1 s: this code and the independent implementation
    // (`validation/rigid.py`) both find 3.57 m from a converged Hess at 1 s
    // (`python3 validation/check.py extras`).
    // A symmetric flat rotor nutates in space at (I3/I1)·Ω_z = 2ω, exactly the frequency of a
    // two-blader's twice-a-revolution load ripple, so the ripple drives the nutation at
    // resonance; a three-blader's ripple is at 3ω, off resonance. The test keeps the measurement
    // (between 2 and 5 m), so that a change to it is seen.
    let d = design("classic2d");
    let throw = throw_of("classic2d");
    let b = d.boomerang();
    let f = fly_rigid(&b, &throw, &rigid_config(1e-4));
    assert_eq!(f.stop, StopReason::Landed);
    assert!(
        (1.2..=1.6).contains(&f.summary.flight_time_s),
        "flight time {}",
        f.summary.flight_time_s
    );
    let hess = simulate(
        &b,
        &throw,
        &SimConfig {
            dt_s: 1e-3,
            phases: 96,
            integrator: boomsim::sim::Integrator::Rk4,
            ..SimConfig::default()
        },
    );
    let (sep, at) = separation(&f, &hess, 1.0);
    assert!(
        sep > 4.0,
        "with its own inertia: only {sep} m from Hess at {at} s"
    );
    let stand = |fl: &Flight| {
        fl.samples
            .iter()
            .find(|s| (s.t_s - 1.0).abs() < 1e-9)
            .unwrap()
            .stand_up_deg
    };
    assert!(
        stand(&f) < stand(&hess) - 20.0,
        "stand-up at 1 s: rigid {}, Hess {}",
        stand(&f),
        stand(&hess)
    );
    let mut round = b.clone();
    round.mass.i1_kg_m2 = 0.5 * b.mass.i3_kg_m2;
    round.mass.i2_kg_m2 = 0.5 * b.mass.i3_kg_m2;
    let r = fly_rigid(&round, &throw, &rigid_config(1e-4));
    let (sep_round, at_round) = separation(&r, &hess, 1.0);
    println!(
        "own inertia {sep:.4} m at {at:.2} s; I1 = I2 = I3/2 {sep_round:.4} m at {at_round:.2} s"
    );
    assert!(
        (2.0..=5.0).contains(&sep_round),
        "I1 = I2: {sep_round} m from Hess at {at_round} s"
    );
}

#[test]
fn tri3_turned_by_a_third_of_a_turn_flies_the_same_path() {
    // tri3 is three-fold symmetric: a release phase of 120° is the same body at the same
    // attitude, so the same flight (1e-9 m: the design's coordinates are symmetric to 1e-11 m).
    // A two-blader has no such symmetry: its flight depends on β0.
    let b = design("tri3").boomerang();
    let mut throw = throw_of("tri3");
    let config = SimConfig {
        t_max_s: 2.0,
        ..rigid_config(1e-4)
    };
    let a = fly_rigid(&b, &throw, &config);
    throw.release_phase_deg = 120.0;
    let c = fly_rigid(&b, &throw, &config);
    let (sep, at) = separation(&a, &c, 2.0);
    assert!(sep < 1e-9, "β0 = 120°: {sep} m apart at {at} s");
    let two = design("classic2d").boomerang();
    let mut t2 = throw_of("classic2d");
    let config = SimConfig {
        t_max_s: 1.0,
        ..rigid_config(1e-4)
    };
    let x = fly_rigid(&two, &t2, &config);
    t2.release_phase_deg = 90.0;
    let y = fly_rigid(&two, &t2, &config);
    let (sep, _) = separation(&x, &y, 1.0);
    println!("classic2d β0 0° vs 90°: {sep} m");
    assert!(sep > 1e-3, "classic2d β0 = 90°: only {sep} m from β0 = 0");
}

#[test]
fn a_step_that_does_not_resolve_the_spin_is_refused() {
    // 40 steps a revolution at 21 Hz: Δt ≤ 1/840 s. 2e-3 s gives 23.8 steps.
    let b = design("classic2d").boomerang();
    let throw = throw_of("classic2d");
    let sim = Simulator::new(&b, &rigid_config(2e-3)).unwrap();
    let err = sim.fly(&throw).unwrap_err();
    assert!(matches!(err, SimError::SpinNotResolved { .. }), "{err:?}");
    let text = err.to_string();
    assert!(
        text.contains("--dt")
            && text.contains("23.8 steps")
            && text.contains("at least 40")
            && text.contains("0.00119"),
        "{text}"
    );
    // The advice is accepted.
    assert!(sim_ok(&b, &throw, 0.00119));
    assert!(rigid_sim::check_time_step(&throw, 1.0 / 840.0).is_ok());
}

fn sim_ok(b: &Boomerang, throw: &Throw, dt: f64) -> bool {
    Simulator::new(
        b,
        &SimConfig {
            t_max_s: 0.05,
            ..rigid_config(dt)
        },
    )
    .unwrap()
    .fly(throw)
    .is_ok()
}

#[test]
fn summary_only_flights_give_the_same_summary() {
    let d = design("classic2d");
    let b = d.boomerang();
    let throw = throw_of("classic2d");
    let sim = Simulator::new(&b, &rigid_config(1e-4)).unwrap();
    assert_eq!(
        sim.fly_summary(&throw).unwrap(),
        sim.fly(&throw).unwrap().summary
    );
}

/// An independent Python implementation of section 10, `validation/rigid.py` (written from
/// PHYSICS.md alone, for this check, without reading this code; re-run with
/// `python3 validation/check.py rigid`, a few minutes; see `validation/README.md`), flew these
/// throws at Δt = 1e-4 s. Along the whole flights its 0.01 s samples agree with this code's to
/// 4.3e-13 m and 6.2e-12° (`validation/paths.py`: classic2d, tri3, hex6 sample throws, classic2d
/// at β0 = 90°, ρ = 0 with and without gravity; classic2d with I1 = I2 through the numbers
/// below). Its numbers, to 1e-9. Section 10 does not say how an RK4 stage's non-unit quaternion
/// `q + h k` becomes a rotation: both take that of q/|q|; the unit formula applied to q as it
/// stands moves classic2d's landing by 1.7e-9 m, more than this test allows.
#[test]
fn val_rigid_flights_match_the_independent_python_implementation() {
    let at = |f: &Flight, t: f64| *f.samples.iter().find(|s| (s.t_s - t).abs() < 1e-9).unwrap();
    let check = |name: &str,
                 beta: f64,
                 rho: f64,
                 time: f64,
                 landing: [f64; 2],
                 spin: f64,
                 one_s: Option<[f64; 3]>| {
        let mut throw = throw_of(name);
        throw.release_phase_deg = beta;
        let config = SimConfig {
            air_density_kg_m3: rho,
            ..rigid_config(1e-4)
        };
        let f = fly_rigid(&design(name).boomerang(), &throw, &config);
        let s = f.summary;
        assert_eq!(s.stop, StopReason::Landed, "{name}");
        assert_close(&format!("{name} flight time"), s.flight_time_s, time, 1e-9);
        let [x, y] = s.landing_point_m.unwrap();
        assert_close(&format!("{name} landing X"), x, landing[0], 1e-9);
        assert_close(&format!("{name} landing Y"), y, landing[1], 1e-9);
        assert_close(&format!("{name} final spin"), s.final_spin_hz, spin, 1e-9);
        if let Some(p) = one_s {
            let sample = at(&f, 1.0);
            for (k, want) in p.iter().enumerate() {
                assert_close(
                    &format!("{name} X[{k}] at 1 s"),
                    sample.position_m[k],
                    *want,
                    1e-9,
                );
            }
        }
    };
    check(
        "classic2d",
        0.0,
        1.2,
        1.37088048014308,
        [2.18904248720266, -18.6638840680473],
        16.5243501206096,
        Some([1.19169732597917, -13.8194475744632, 0.984000706140162]),
    );
    check(
        "tri3",
        0.0,
        1.2,
        5.33227608400866,
        [1.99595012940144, 0.188606579340267],
        13.6541750971285,
        Some([6.09846234063779, -11.5759966979546, 3.42001483571961]),
    );
    check(
        "hex6",
        0.0,
        1.2,
        5.40438202203547,
        [1.69954674463349, -0.177238452078004],
        13.6529008794428,
        Some([6.10004720435429, -11.5626848478477, 3.44561368861323]),
    );
    check(
        "classic2d",
        90.0,
        1.2,
        1.36308956433581,
        [2.07627797423689, -18.5991116978822],
        16.3493904719444,
        Some([1.11592376719748, -13.8481598920994, 0.958214706294745]),
    );
    check(
        "classic2d",
        0.0,
        0.0,
        0.926933601891402,
        [0.238971804134746, -13.6906854897143],
        21.0,
        None,
    );
    // classic2d with I1 = I2 = I3/2 (section 10's "with I1 set equal to I2"): the independent
    // implementation's flight too lands at 1.456 s, 3.57 m from a converged Hess at 1 s.
    let mut round = design("classic2d").boomerang();
    round.mass.i1_kg_m2 = 0.5 * round.mass.i3_kg_m2;
    round.mass.i2_kg_m2 = 0.5 * round.mass.i3_kg_m2;
    let f = fly_rigid(&round, &throw_of("classic2d"), &rigid_config(1e-4));
    assert_close(
        "I1 = I2 flight time",
        f.summary.flight_time_s,
        1.45572103588546,
        1e-9,
    );
    let [x, y] = f.summary.landing_point_m.unwrap();
    assert_close("I1 = I2 landing X", x, 5.3740472708974, 1e-9);
    assert_close("I1 = I2 landing Y", y, -18.0194756863493, 1e-9);
    let one = at(&f, 1.0).position_m;
    for (k, want) in [2.61571229756258, -13.1448338325725, 1.5629484884903]
        .iter()
        .enumerate()
    {
        assert_close(&format!("I1 = I2 X[{k}] at 1 s"), one[k], *want, 1e-9);
    }
}
