//! The arm wake (PHYSICS.md section 11): Glauert's momentum inflow with Pitt & Peters's fore–aft
//! gradient, in both models. Section 11's checks: without inflow every bit is what it was; the
//! speed solver's hover and fast edgewise limits and its smallest root; κ = 15π/32 at χ = 90°;
//! Hess's fixed point holds to its tolerance at every refresh; hex6 (two tri3s joined at the
//! centre) flies tri3's path without inflow and not with it; the rigid model without air has no
//! inflow and conserves as before. And the numbers an independent implementation of section 11
//! found (`val_inflow_*`; `validation/hess.py`).

use crate::common;

use boomsim::aero::PhaseTable;
use boomsim::aero::inflow::{
    INFLOW_TOLERANCE_M_S, Oncoming, PITT_PETERS_COEFFICIENT, momentum_speed_m_s, skew_gradient,
};
use boomsim::sim::{Flight, Inflow, Model, Preset, SimConfig, Simulator, StopReason, Throw};
use boomsim::study::compare::position_at;
use common::{assert_close, design, simulate};

fn momentum(config: SimConfig) -> SimConfig {
    SimConfig {
        inflow: Inflow::Momentum,
        ..config
    }
}

fn sample_throw(name: &str) -> Throw {
    design(name).throw.expect("shipped designs carry a throw")
}

fn fly(name: &str, config: &SimConfig) -> Flight {
    simulate(&design(name).boomerang(), &sample_throw(name), config)
}

/// FNV-1a over the bits of every reported number of every sample (the inflow excepted: it is new).
fn fingerprint(flight: &Flight) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for s in &flight.samples {
        let values = [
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
        ];
        for v in values {
            for byte in v.to_le_bytes() {
                h ^= byte as u64;
                h = h.wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
    }
    h
}

/// Without inflow every bit of every flight is what it was before the arm wake existed. The
/// fingerprints were computed from `simulate --format json` of the code before section 11 (the
/// same FNV-1a over the same numbers, parsed back from the JSON, which round-trips every bit),
/// for the three designs' sample throws: Hess coarse and fine, and the rigid body.
#[test]
fn without_inflow_every_bit_is_unchanged() {
    let frozen = [
        (
            "classic2d",
            Preset::Coarse,
            Model::Hess,
            873,
            0xba58_38cf_4693_d96b_u64,
        ),
        (
            "classic2d",
            Preset::Fine,
            Model::Hess,
            1715,
            0x349a_c4a4_d2a2_2886,
        ),
        (
            "classic2d",
            Preset::Coarse,
            Model::Rigid,
            139,
            0xe085_2178_7b8e_aa46,
        ),
        (
            "tri3",
            Preset::Coarse,
            Model::Hess,
            579,
            0xa745_92c6_7cbd_e017,
        ),
        (
            "tri3",
            Preset::Fine,
            Model::Hess,
            1176,
            0x6a25_5108_4ddf_6eab,
        ),
        (
            "tri3",
            Preset::Coarse,
            Model::Rigid,
            535,
            0x5eac_a077_290b_b772,
        ),
        (
            "hex6",
            Preset::Coarse,
            Model::Hess,
            579,
            0x15fb_ad8e_a274_54e1,
        ),
        (
            "hex6",
            Preset::Fine,
            Model::Hess,
            1176,
            0x7022_684c_8d55_7e27,
        ),
        (
            "hex6",
            Preset::Coarse,
            Model::Rigid,
            542,
            0x97d3_0d04_8b44_966f,
        ),
    ];
    for (name, preset, model, samples, hash) in frozen {
        let config = match model {
            Model::Hess => SimConfig::preset(preset),
            Model::Rigid => SimConfig::rigid_fixed(1e-4),
        };
        assert_eq!(config.inflow, Inflow::None, "the default is no inflow");
        let flight = fly(name, &config);
        assert_eq!(flight.samples.len(), samples, "{name} {preset:?} {model:?}");
        assert!(flight.samples.iter().all(|s| s.inflow_m_s == 0.0));
        assert_eq!(
            fingerprint(&flight),
            hash,
            "{name} {preset:?} {model:?}: a bit changed without inflow"
        );
    }
}

/// Hover (V_p = a = 0): `v² = T/(2ρA)`, so `v = √(T/(2ρA))`, to the solver's 1e-12 m/s.
#[test]
fn hover_limit_is_the_classic_induced_speed() {
    let (rho, area) = (1.2, std::f64::consts::PI * 0.13 * 0.13);
    for thrust in [1e-3, 0.1, 0.5, 1.0, 3.0, 40.0] {
        let v = momentum_speed_m_s(thrust, rho, area, 0.0, 0.0, 0.0);
        let hover = (thrust / (2.0 * rho * area)).sqrt();
        assert_close(&format!("hover v at T = {thrust} N"), v, hover, 1e-11);
    }
}

/// Edgewise with a = 0 the root is closed form, `v² = 2c²/(V_p² + √(V_p⁴ + 4c²))` with
/// c = T/(2ρA); as V_p grows, v·V_p/c → 1 (the fast edgewise limit `v → T/(2ρA V_p)`), from below.
#[test]
fn fast_edgewise_limit_is_thrust_over_mass_flow() {
    let (rho, area, thrust) = (1.2, 0.05, 0.8);
    let c = thrust / (2.0 * rho * area);
    let mut last_ratio = 0.0;
    for vp in [1.0, 3.0, 10.0, 30.0, 100.0, 1000.0] {
        let v = momentum_speed_m_s(thrust, rho, area, vp, 0.0, 0.0);
        let exact = (2.0 * c * c / (vp * vp + (vp.powi(4) + 4.0 * c * c).sqrt())).sqrt();
        assert_close(&format!("edgewise v at V_p = {vp}"), v, exact, 1e-11);
        let ratio = v * vp / c;
        assert!(ratio < 1.0 && ratio > last_ratio, "{vp}: {ratio}");
        last_ratio = ratio;
    }
    assert!(1.0 - last_ratio < 1e-6, "at 1000 m/s: {last_ratio}");
}

/// Where the oncoming flow opposes the induced flow (a < 0, the vortex-ring branch), the
/// equation can have three roots; the smallest is taken. With c = T/(2ρA) = 0.5 (T = 0.5 N,
/// ρ = 1, A = 0.5), V_p = 0 and a = −2 it reads v |v − 2| = 0.5: v(2 − v) = 0.5 gives 1 ∓ √0.5,
/// v(v − 2) = 0.5 gives 1 + √1.5; the answer is 1 − √0.5.
#[test]
fn the_smallest_root_is_taken() {
    let v = momentum_speed_m_s(0.5, 1.0, 0.5, 0.0, -2.0, 0.0);
    assert_close("smallest root", v, 1.0 - 0.5f64.sqrt(), 1e-11);
    // Started from a guess beside a larger root, still the smallest.
    let v = momentum_speed_m_s(0.5, 1.0, 0.5, 0.0, -2.0, 2.2);
    assert_close(
        "smallest root from a far guess",
        v,
        1.0 - 0.5f64.sqrt(),
        1e-11,
    );
    // With a little in-plane flow the roots move but the smallest is still on the first branch:
    // it satisfies the equation and lies below the local maximum of v√(V_p² + (a + v)²).
    let (vp, a) = (0.1, -2.0);
    let v = momentum_speed_m_s(0.5, 1.0, 0.5, vp, a, 0.0);
    assert_close("residual", v * vp.hypot(a + v), 0.5, 1e-11);
    let v1 = (-3.0 * a - (a * a - 8.0 * vp * vp).sqrt()) / 4.0;
    assert!(v < v1, "{v} is not on the first branch (below {v1})");
    // No thrust or no air: no inflow.
    assert_eq!(momentum_speed_m_s(0.0, 1.2, 0.05, 5.0, -1.0, 0.3), 0.0);
    assert_eq!(momentum_speed_m_s(0.7, 0.0, 0.05, 5.0, -1.0, 0.3), 0.0);
}

/// χ = atan2(V_p, a + v) limited to [0°, 90°]; κ = (15π/32) tan(χ/2): 15π/32 edgewise
/// (χ = 90°, and beyond it by the limit), 0 in hover.
#[test]
fn kappa_at_ninety_degrees_is_fifteen_pi_over_thirty_two() {
    let (chi, kappa) = skew_gradient(7.0, -0.4, 0.4);
    assert_eq!(chi, std::f64::consts::FRAC_PI_2);
    assert_close(
        "κ at χ = 90°",
        kappa,
        15.0 * std::f64::consts::PI / 32.0,
        1e-15,
    );
    assert_close(
        "15π/32",
        PITT_PETERS_COEFFICIENT,
        1.472_621_556_370_215_3,
        1e-15,
    );
    // a + v < 0: χ is limited to 90°.
    assert_eq!(skew_gradient(7.0, -3.0, 0.4).0, std::f64::consts::FRAC_PI_2);
    // Hover: no skew, no gradient.
    assert_eq!(skew_gradient(0.0, 0.0, 1.0), (0.0, 0.0));
    // χ = 45°: κ = (15π/32) tan(22.5°) = (15π/32)(√2 − 1).
    let (_, k) = skew_gradient(2.0, 1.5, 0.5);
    assert_close(
        "κ at 45°",
        k,
        PITT_PETERS_COEFFICIENT * (2f64.sqrt() - 1.0),
        1e-15,
    );
}

/// At every load refresh of the three sample flights (Hess, coarse), ν is within 1e-9 m/s of
/// the fixed point: h(ν) = ν − G(ν) changes sign between ν − 1e-9 and ν + 1e-9 (h worked out
/// here again from the public pieces: the phase table's loads with the induced flow, their
/// thrust, Glauert's speed). The refreshes take a few load evaluations each.
#[test]
fn the_fixed_point_holds_to_its_tolerance_at_every_refresh() {
    for name in ["classic2d", "tri3", "hex6"] {
        let d = design(name);
        let boomerang = d.boomerang();
        let config = momentum(SimConfig::default());
        let sim = Simulator::new(&boomerang, &config).unwrap();
        let solves = sim.inflow_solves(&sample_throw(name)).unwrap();
        assert!(solves.len() > 30, "{name}: {} refreshes", solves.len());
        let table = PhaseTable::new(&boomerang, config.phases);
        let radius = boomerang.mass.radius_m;
        for s in &solves {
            let oncoming = Oncoming::new(&(s.flow.velocity - s.flow.wind), radius, 1.2);
            let h = |nu: f64| {
                let loads = table.loads_in_wake(&s.flow, &oncoming.induced(nu));
                nu - oncoming.fixed_point_target(loads.force.z, nu)
            };
            let (below, above) = (
                h(s.inflow_m_s - INFLOW_TOLERANCE_M_S),
                h(s.inflow_m_s + INFLOW_TOLERANCE_M_S),
            );
            assert!(
                below <= 0.0 && above >= 0.0,
                "{name} at t = {} s: ν = {} gives h {below:e} … {above:e}",
                s.t_s,
                s.inflow_m_s
            );
        }
        let mean = solves.iter().map(|s| s.evaluations).sum::<usize>() as f64 / solves.len() as f64;
        let most = solves.iter().map(|s| s.evaluations).max().unwrap();
        assert!(
            mean <= 8.0 && most <= 40,
            "{name}: mean {mean}, most {most}"
        );
        // The flight's samples carry the refreshes' ν.
        let flight = sim.fly(&sample_throw(name)).unwrap();
        assert_eq!(flight.samples[0].inflow_m_s, 0.0, "ν(0) = 0");
        assert_eq!(flight.samples[1].inflow_m_s, solves[0].inflow_m_s);
    }
}

fn largest_separation(a: &Flight, b: &Flight) -> f64 {
    a.samples
        .iter()
        .map(|s| {
            let p = position_at(b, s.t_s);
            (0..3)
                .map(|k| (s.position_m[k] - p[k]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0, f64::max)
}

/// hex6 is two tri3s joined at the centre: twice the loads, the mass and I3, so without inflow
/// it flies tri3's path (to rounding); with inflow its thrust per disc area is doubled, its
/// inflow is larger and it lays over much faster — the paper's joined three-bladers.
#[test]
fn hex6_flies_tri3_s_path_without_inflow_and_not_with_it() {
    let throw = sample_throw("tri3");
    let fly_both = |config: &SimConfig| {
        let tri3 = simulate(&design("tri3").boomerang(), &throw, config);
        let hex6 = simulate(&design("hex6").boomerang(), &throw, config);
        (tri3, hex6)
    };
    let (tri3, hex6) = fly_both(&SimConfig::default());
    let apart = largest_separation(&tri3, &hex6);
    assert!(apart < 1e-9, "without inflow they part by {apart} m");
    let (tri3, hex6) = fly_both(&momentum(SimConfig::default()));
    let apart = largest_separation(&tri3, &hex6);
    assert!(apart > 5.0, "with inflow they part by only {apart} m");
    let at = |f: &Flight, t: f64| {
        f.samples
            .iter()
            .find(|s| s.t_s >= t - 1e-9)
            .copied()
            .unwrap()
    };
    let (t1, h1) = (at(&tri3, 1.0), at(&hex6, 1.0));
    assert!(
        h1.inflow_m_s > 1.8 * t1.inflow_m_s,
        "ν at 1 s: tri3 {}, hex6 {}",
        t1.inflow_m_s,
        h1.inflow_m_s
    );
    assert!(
        h1.stand_up_deg < t1.stand_up_deg - 5.0,
        "stand-up at 1 s: tri3 {}°, hex6 {}°",
        t1.stand_up_deg,
        h1.stand_up_deg
    );
}

/// Without air there is no thrust, so no inflow: the rigid model with inflow flies every bit of
/// its flight without (which conserves angular momentum and energy, `tests/it/rigid.rs`), with
/// ν = 0 throughout.
#[test]
fn rigid_without_air_has_no_inflow_and_conserves_as_before() {
    let vacuum = SimConfig {
        air_density_kg_m3: 0.0,
        t_max_s: 1.0,
        ..SimConfig::rigid()
    };
    for name in ["classic2d", "tri3"] {
        let without = fly(name, &vacuum);
        let with = fly(name, &momentum(vacuum));
        assert!(with.samples.iter().all(|s| s.inflow_m_s == 0.0));
        assert_eq!(with.samples, without.samples, "{name}");
    }
}

/// Hess's model with inflow and the rigid model with inflow over tri3's first second: the rigid
/// ν lags (τ = (4/(3π)) R/V_T, about 5 ms) behind the same inflow, and the paths stay close, as
/// without inflow (section 10: within about 0.1 m; 0.17 m here, 0.24 m with inflow).
#[test]
fn rigid_with_inflow_follows_hess_with_inflow_over_tri3_s_first_second() {
    let first_second = |c: SimConfig| SimConfig { t_max_s: 1.0, ..c };
    let hess = fly("tri3", &momentum(first_second(SimConfig::default())));
    let rigid = fly("tri3", &momentum(first_second(SimConfig::rigid())));
    let apart = largest_separation(&hess, &rigid);
    assert!(apart < 0.3, "parted by {apart} m");
    let without = largest_separation(
        &fly("tri3", &first_second(SimConfig::default())),
        &fly("tri3", &first_second(SimConfig::rigid())),
    );
    assert!(
        apart < 2.0 * without,
        "{apart} m with inflow, {without} m without"
    );
    let (h, r) = (hess.samples.last().unwrap(), rigid.samples.last().unwrap());
    assert_close("ν at 1 s", r.inflow_m_s, h.inflow_m_s, 0.05);
}

/// A stop of its own: a fixed point that is not found stops the flight with its own words.
#[test]
fn an_unsolved_inflow_has_its_own_stop_words() {
    let words = boomsim::present::stop_words(StopReason::InflowUnsolved);
    assert!(
        words.contains("arm wake") && words.contains("100"),
        "{words}"
    );
}

/// The state after `t_s` of flight (the sample at that step).
fn at_step(flight: &Flight, t_s: f64) -> boomsim::sim::Sample {
    *flight
        .samples
        .iter()
        .find(|s| (s.t_s - t_s).abs() < 1e-9)
        .expect("a sample at that step")
}

/// An independent implementation of PHYSICS.md sections 1–9 and 11 (Python, written from the text
/// alone without reading this code: `validation/hess.py` with `--inflow`, the pure forward Euler
/// that sections 4–5 write; re-run with `python3 validation/check.py inflow`, see
/// `validation/README.md`) flew the three sample throws with inflow, Hess's model, coarse
/// preset. Its numbers, and how closely this code meets them: the state at 0.5, 1 and 2 s
/// (position, stand-up), the ν solved at those refreshes, the flight time and the landing point.
/// This code may stop anywhere within 1e-9 m/s of each refresh's root (the independent
/// implementation closes its bracket to rounding), so the two differ from about the ninth digit;
/// the agreement found is stated in each tolerance.
#[test]
fn val_inflow_three_sample_throws_agree_with_an_independent_implementation() {
    struct At {
        t_s: f64,
        position_m: [f64; 3],
        stand_up_deg: f64,
        inflow_m_s: f64,
    }
    struct Case {
        name: &'static str,
        at: [At; 3],
        flight_time_s: f64,
        landing_m: [f64; 2],
    }
    let cases = [
        Case {
            name: "classic2d",
            at: [
                At {
                    t_s: 0.5,
                    position_m: [0.970211410721, -6.81319398127, 2.6493936435],
                    stand_up_deg: 42.6518832395,
                    inflow_m_s: 0.310735138557,
                },
                At {
                    t_s: 1.0,
                    position_m: [4.05769418495, -11.464102338, 3.76380629783],
                    stand_up_deg: 36.4937482954,
                    inflow_m_s: 0.325206320969,
                },
                At {
                    t_s: 2.0,
                    position_m: [10.7220029449, -13.3147830342, 6.45250283336],
                    stand_up_deg: 37.2585486285,
                    inflow_m_s: 0.351347132294,
                },
            ],
            flight_time_s: 6.79204924227,
            landing_m: [-0.711485535824, -4.81248231301],
        },
        Case {
            name: "tri3",
            at: [
                At {
                    t_s: 0.5,
                    position_m: [1.92379290539, -7.3424701323, 2.50162216548],
                    stand_up_deg: 46.1777257925,
                    inflow_m_s: 0.395117405595,
                },
                At {
                    t_s: 1.0,
                    position_m: [5.47712499283, -11.9510071923, 3.31705281828],
                    stand_up_deg: 41.5052285611,
                    inflow_m_s: 0.425026727202,
                },
                At {
                    t_s: 2.0,
                    position_m: [12.3501835519, -13.4310183269, 4.94664935414],
                    stand_up_deg: 38.8797450149,
                    inflow_m_s: 0.493847351517,
                },
            ],
            flight_time_s: 5.48268352881,
            landing_m: [8.16364077781, -3.22749364066],
        },
        Case {
            name: "hex6",
            at: [
                At {
                    t_s: 0.5,
                    position_m: [1.82835336346, -7.39537544831, 2.4228226888],
                    stand_up_deg: 43.1072805271,
                    inflow_m_s: 0.764235277574,
                },
                At {
                    t_s: 1.0,
                    position_m: [5.09679631547, -12.2663176534, 3.15321022744],
                    stand_up_deg: 31.5925518565,
                    inflow_m_s: 0.880046689919,
                },
                At {
                    t_s: 2.0,
                    position_m: [10.8440279293, -15.1967867502, 5.39962336771],
                    stand_up_deg: 14.3743790607,
                    inflow_m_s: 1.11517449457,
                },
            ],
            flight_time_s: 4.11207195368,
            landing_m: [8.51387290542, -16.2977095828],
        },
    ];
    let config = momentum(SimConfig::default());
    let (position_tol, angle_tol, inflow_tol, time_tol) = VAL_TOLERANCES;
    for case in &cases {
        let boomerang = design(case.name).boomerang();
        let throw = sample_throw(case.name);
        let sim = Simulator::new(&boomerang, &config).unwrap();
        let flight = sim.fly(&throw).unwrap();
        let solves = sim.inflow_solves(&throw).unwrap();
        for at in &case.at {
            let s = at_step(&flight, at.t_s);
            let what = |q: &str| format!("{} at {} s: {q}", case.name, at.t_s);
            for k in 0..3 {
                assert_close(
                    &what("position"),
                    s.position_m[k],
                    at.position_m[k],
                    position_tol,
                );
            }
            assert_close(
                &what("stand-up"),
                s.stand_up_deg,
                at.stand_up_deg,
                angle_tol,
            );
            let solved = solves
                .iter()
                .find(|x| (x.t_s - at.t_s).abs() < 1e-9)
                .expect("a refresh at that step");
            assert_close(&what("ν"), solved.inflow_m_s, at.inflow_m_s, inflow_tol);
        }
        assert_eq!(flight.stop, StopReason::Landed, "{}", case.name);
        let last = flight.samples.last().unwrap();
        assert_close(
            &format!("{}: flight time", case.name),
            last.t_s,
            case.flight_time_s,
            time_tol,
        );
        for k in 0..2 {
            assert_close(
                &format!("{}: landing", case.name),
                last.position_m[k],
                case.landing_m[k],
                position_tol,
            );
        }
    }
}

/// The agreement found with the independent implementation (its numbers are given to 12
/// digits): positions within 2e-10 m, stand-up within 1.3e-9°, ν within 1e-10 m/s at 0.5, 1 and
/// 2 s; flight times within 6e-11 s and landing points within 6.3e-10 m. `validation/hess.py`
/// re-run (`python3 validation/check.py inflow`) meets the same numbers within 2.2e-10 m,
/// 1.6e-9°, 1.7e-10 m/s, 6.5e-11 s and 6.5e-10 m. The tolerances: position (m), stand-up (°),
/// ν (m/s), flight time (s).
const VAL_TOLERANCES: (f64, f64, f64, f64) = (1e-9, 1e-8, 1e-9, 1e-9);

/// The binary end to end: `--inflow momentum` names itself on the model line and fills the CSV's
/// `inflow_m_s` column; `compare` sets one side; a wrong word is refused naming the choices.
#[test]
fn the_command_line_takes_the_inflow() {
    let out = common::boomsim()
        .args(["simulate", "--design", "hex6", "--inflow", "momentum"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let model = text.lines().find(|l| l.starts_with("model")).unwrap();
    assert!(model.ends_with(", arm wake: momentum inflow"), "{model}");
    let csv = common::boomsim()
        .args(["simulate", "--design", "hex6", "--inflow", "momentum"])
        .args(["--format", "csv", "--t-max", "1"])
        .output()
        .unwrap();
    let csv = String::from_utf8(csv.stdout).unwrap();
    let last = csv.lines().last().unwrap();
    let nu: f64 = last.rsplit(',').next().unwrap().parse().unwrap();
    assert!(nu > 0.5 && nu < 1.2, "ν at 1 s: {nu} ({last})");
    let plain = common::boomsim()
        .args(["simulate", "--format", "csv", "--t-max", "0.1"])
        .output()
        .unwrap();
    let plain = String::from_utf8(plain.stdout).unwrap();
    assert!(plain.lines().skip(1).all(|l| l.ends_with(",0.000000")));
    let compare = common::boomsim()
        .args(["compare", "--design", "tri3", "--t-max", "0.5"])
        .args(["--hess-inflow", "momentum"])
        .output()
        .unwrap();
    let compare = String::from_utf8(compare.stdout).unwrap();
    let line = |side: &str| {
        compare
            .lines()
            .find(|l| l.starts_with(side))
            .unwrap()
            .to_string()
    };
    assert!(line("hess").contains("arm wake"), "{compare}");
    assert!(!line("rigid").contains("arm wake"), "{compare}");
    let bad = common::boomsim()
        .args(["simulate", "--inflow", "glauert"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    let err = String::from_utf8(bad.stderr).unwrap();
    assert!(
        err.contains("--inflow") && err.contains("momentum"),
        "{err}"
    );
}
