//! Batches of flights (`study::batch`): map cells are ordinary flights, a scatter with no spread is
//! N copies of one flight, results do not depend on the thread count, shards partition the map,
//! and the map and scatter figures match their golden images.
//!
//! Golden images go through the one harness ([`crate::golden`]) at the figures' tolerance.

use crate::common;
use crate::golden;

use std::sync::atomic::AtomicBool;

use boomsim::cli::syntax;
use boomsim::design::{Adjustments, Design, Param, TuningParam};
use boomsim::render::map::MapFigure;
use boomsim::render::scatter::ScatterFigure;
use boomsim::render::{FigureSize, Render};
use boomsim::sim::{Preset, SimConfig, Simulator, Throw, ThrowParam};
use boomsim::study::batch::{
    Axis, BatchError, Control, Forgiveness, MapSpec, MapValue, ReturnMap, Shard, Spread,
    compute_map, fly_scatter,
};
use image::RgbImage;

fn classic() -> (Design, Throw) {
    let d = common::design("classic2d");
    let t = d.throw.expect("shipped designs carry a throw");
    (d, t)
}

fn coarse() -> SimConfig {
    SimConfig::preset(Preset::Coarse)
}

fn small_spec(value: MapValue) -> MapSpec {
    MapSpec {
        x: Axis {
            param: Param::Throw(ThrowParam::Layover),
            low: 20.0,
            high: 60.0,
            count: 5,
        },
        y: Axis {
            param: Param::Throw(ThrowParam::Speed),
            low: 8.0,
            high: 18.0,
            count: 4,
        },
        value,
        forgiveness: Forgiveness {
            throws: 6,
            ..Forgiveness::default()
        },
    }
}

fn map(spec: &MapSpec, shard: Shard) -> ReturnMap {
    let (d, t) = classic();
    compute_map(
        &d,
        &Adjustments::none(d.arms.len()),
        &t,
        &coarse(),
        spec,
        shard,
        &Control::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_simulator_can_be_shared_across_threads() {
    fn shared<T: Send + Sync + Clone>() {}
    shared::<Simulator>();
}

#[test]
fn map_cells_are_the_flights_of_their_throws() {
    let (d, t) = classic();
    let m = map(&small_spec(MapValue::Range), Shard::default());
    assert_eq!(m.cells.len(), 20);
    let sim = Simulator::new(&d.boomerang(), &coarse()).unwrap();
    for c in &m.cells {
        assert_eq!(c.index, c.iy * 5 + c.ix, "cells in row-major order");
        let mut throw = t;
        ThrowParam::Layover.set(&mut throw, c.x);
        ThrowParam::Speed.set(&mut throw, c.y);
        assert_eq!(c.throw, throw);
        let alone = sim.fly_summary(&throw).unwrap();
        let cell = c.flight.as_ref().unwrap();
        assert_eq!(
            cell.summary, alone,
            "cell {} differs from its lone flight",
            c.index
        );
        assert_eq!(cell.value, Some(alone.range_m));
    }
}

/// Summary-only flights skip the angles the summary never reads: across throws that are caught,
/// land, fall short or stay up, with both presets, they give the very numbers of full flights.
#[test]
fn summary_only_flights_are_bit_for_bit_the_full_flights_summaries() {
    let (d, t) = classic();
    let mut kinds = std::collections::BTreeSet::new();
    for preset in [Preset::Coarse, Preset::Fine] {
        let mut config = SimConfig::preset(preset);
        config.t_max_s = 6.0;
        let sim = Simulator::new(&d.boomerang(), &config).unwrap();
        for layover in [0.0, 15.0, 40.0, 70.0, 90.0] {
            for speed in [4.0, 9.0, 15.0, 25.0] {
                let mut throw = t;
                ThrowParam::Layover.set(&mut throw, layover);
                ThrowParam::Speed.set(&mut throw, speed);
                match (sim.fly(&throw), sim.fly_summary(&throw)) {
                    (Ok(full), Ok(summary)) => {
                        kinds.insert(summary.outcome.kind());
                        assert_eq!(full.summary, summary, "layover {layover}, speed {speed}");
                    }
                    (Err(a), Err(b)) => assert_eq!(a, b),
                    (a, b) => panic!("layover {layover}, speed {speed}: {a:?} but {b:?}"),
                }
            }
        }
    }
    assert!(kinds.len() >= 3, "too few kinds of flight: {kinds:?}");
}

#[test]
fn a_tuning_axis_flies_the_tuned_design() {
    let (d, t) = classic();
    let lift = d.arms.iter().position(|a| a.name == "lift").unwrap();
    let spec = MapSpec {
        x: syntax::axis("lift.twist=-2:2:3", &d).unwrap(),
        ..small_spec(MapValue::Catch)
    };
    let m = map(&spec, Shard::default());
    for c in m.cells.iter().filter(|c| c.iy == 1) {
        let mut tuning = Adjustments::none(d.arms.len());
        TuningParam::Twist.set(&mut tuning.arms[lift], c.x);
        let sim =
            Simulator::new(&d.adjusted(&tuning).expect("cuts").boomerang(), &coarse()).unwrap();
        let mut throw = t;
        ThrowParam::Speed.set(&mut throw, c.y);
        assert_eq!(
            c.flight.as_ref().unwrap().summary,
            sim.fly_summary(&throw).unwrap()
        );
    }
    // Twist changes the flight.
    let a = &m.cells[0].flight.as_ref().unwrap().summary;
    let b = &m.cells[2].flight.as_ref().unwrap().summary;
    assert_ne!(a.range_m, b.range_m);
}

#[test]
fn a_scatter_with_no_spread_is_one_flight_many_times() {
    let (d, t) = classic();
    let sim = Simulator::new(&d.boomerang(), &coarse()).unwrap();
    let spec = Forgiveness {
        spread: Spread::zero(),
        throws: 25,
        ..Forgiveness::default()
    };
    let s = fly_scatter(&sim, &t, &spec, &Control::default()).unwrap();
    let alone = sim.fly_summary(&t).unwrap();
    assert_eq!(s.throws.len(), 25);
    for k in &s.throws {
        assert_eq!(k.throw, t);
        assert_eq!(k.flight.as_ref().unwrap(), &alone);
    }
    let stats = s.stats();
    let within = alone.outcome.caught_within(spec.within_m);
    assert_eq!(stats.comes_back.count, if within { 25 } else { 0 });
    // 25 equal points: no spread but the rounding of their sum (1e-12 m).
    let l = stats.landing.unwrap();
    assert!(l.sigma_major_m < 1e-12, "{}", l.sigma_major_m);
    let p = alone.landing_point_m.unwrap();
    common::assert_close("mean landing X", l.mean_m[0], p[0], 1e-12);
    common::assert_close("mean landing Y", l.mean_m[1], p[1], 1e-12);
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let spec = small_spec(MapValue::Forgiveness);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| map(&spec, Shard::default()))
    };
    let one = run(1);
    let two = run(2);
    assert_eq!(one, two);
    let (d, t) = classic();
    let sim = Simulator::new(&d.boomerang(), &coarse()).unwrap();
    let spec = Forgiveness {
        throws: 40,
        ..Forgiveness::default()
    };
    let scatter = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| fly_scatter(&sim, &t, &spec, &Control::default()).unwrap())
    };
    let (a, b) = (scatter(1), scatter(2));
    assert_eq!(a, b);
    assert_eq!(a.stats(), b.stats());
}

#[test]
fn shards_together_are_the_whole_map() {
    let spec = small_spec(MapValue::Catch);
    let whole = map(&spec, Shard::default());
    let mut cells: Vec<_> = (1..=3)
        .flat_map(|k| map(&spec, Shard { index: k, count: 3 }).cells)
        .collect();
    cells.sort_by_key(|c| c.index);
    assert_eq!(cells, whole.cells);
}

#[test]
fn a_cancelled_batch_returns_nothing() {
    let (d, t) = classic();
    let cancel = AtomicBool::new(true);
    let control = Control {
        cancel: Some(&cancel),
        done: None,
    };
    let r = compute_map(
        &d,
        &Adjustments::none(d.arms.len()),
        &t,
        &coarse(),
        &small_spec(MapValue::Catch),
        Shard::default(),
        &control,
    );
    assert!(matches!(r, Err(BatchError::Cancelled { .. })), "{r:?}");
}

#[test]
fn bad_axes_are_refused_with_the_reason() {
    let (d, _) = classic();
    let err = |s: &str| syntax::axis(s, &d).unwrap_err().to_string();
    assert!(
        err("layover=20:70").contains("three numbers"),
        "{}",
        err("layover=20:70")
    );
    assert!(err("layover=20:95:5").contains("out of range"));
    assert!(err("spinn=1:2:3").contains("unknown parameter `spinn`"));
    assert!(err("tip.twist=-1:1:3").contains("no arm `tip`"));
    assert!(err("lift.bend=-1:1:3").contains("unknown tuning value"));
    assert!(err("layover=50:20:5").contains("below"));
    assert!(err("layover=20:50:0").contains("values"));
}

// ---- golden images ----------------------------------------------------------------------

const SIZE: (u32, u32) = (640, 480);

fn check_golden(name: &str, actual: &RgbImage) {
    golden::assert_matches(name, actual, golden::FIGURE);
}

#[test]
fn golden_map_figure() {
    let (d, t) = classic();
    let spec = MapSpec {
        x: syntax::axis("layover=10:70:25", &d).unwrap(),
        y: syntax::axis("speed=6:20:15", &d).unwrap(),
        ..MapSpec::around(&t, MapValue::Catch)
    };
    let m = map(&spec, Shard::default());
    let fig = MapFigure {
        design: &d,
        config: &coarse(),
        map: &m,
    };
    check_golden(
        "classic2d-map",
        &fig.rgb(&FigureSize::Pixels(SIZE.0, SIZE.1)).unwrap(),
    );
}

#[test]
fn golden_scatter_figure() {
    let (d, t) = classic();
    let sim = Simulator::new(&d.boomerang(), &coarse()).unwrap();
    let spec = Forgiveness {
        throws: 300,
        ..Forgiveness::default()
    };
    let s = fly_scatter(&sim, &t, &spec, &Control::default()).unwrap();
    let stats = s.stats();
    let base = sim.fly(&t).unwrap();
    let fig = ScatterFigure {
        design_name: &d.name,
        config: &coarse(),
        scatter: &s,
        stats: &stats,
        base: &base,
    };
    check_golden(
        "classic2d-scatter",
        &fig.rgb(&FigureSize::Pixels(SIZE.0, SIZE.1)).unwrap(),
    );
}

#[test]
fn the_map_names_its_axes_from_the_registry_and_shows_tuning_as_the_arm_s_own_value() {
    // A tuning axis sweeps an adjustment, but the figure shows what the arm then is: lift's
    // twist (its elements' mean, −1.5° in the design file) plus the offset, so the given throw
    // (no tuning) sits at −1.5°, not at "twist 0".
    let (d, t) = classic();
    let spec = MapSpec {
        x: syntax::axis("lift.twist=-2:2:5", &d).unwrap(),
        y: syntax::axis("wind-angle=60:120:4", &d).unwrap(),
        ..MapSpec::around(&t, MapValue::Catch)
    };
    let m = map(&spec, Shard::default());
    let fig = MapFigure {
        design: &d,
        config: &coarse(),
        map: &m,
    };
    let svg = fig.svg(&FigureSize::Pixels(800, 600)).unwrap();
    let lift = d.arms.iter().position(|a| a.name == "lift").unwrap();
    let base = TuningParam::Twist.base(&d, lift);
    assert!((base - -1.5).abs() < 1e-9, "lift's twist is {base}°");
    for needle in [
        "lift arm twist (°)",
        "angle to wind (°)",
        "given throw: lift arm twist \u{2212}1.5°, angle to wind 89°",
        "≥ ",
    ] {
        assert!(svg.contains(needle), "missing {needle:?} in the map's text");
    }
    assert!(!svg.contains("wind-angle"), "the typed name is not a label");
}
