//! The search claims only what it found, from any start: over 30 fixed, varied starting throws
//! (the three designs, layover 10–70°, angle to the wind 30–120°, aim 0–25°, wind 0–4 m/s) and a
//! seeded random study of free sets, tolerances and minimum ranges, no search says "found"
//! (exit 0) without a flight that meets its goal, checked by flying the throw as a throw file
//! writes it; every failure still reports a best throw.

use crate::common;

use boomsim::sim::{Return, SimConfig, Simulator, StopReason, Throw, ThrowParam};
use boomsim::study::solve::{FreeParam, Goal, Solution, SolveSpec, solve};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rayon::prelude::*;

use crate::common::starts::start;

/// Flies the solution's throw the way `simulate --throw FILE` does: written as a throw file,
/// read back, flown with the whole time series.
fn fly_as_filed(sim: &Simulator, sol: &Solution) -> Return {
    let filed = Throw::from_toml("found.toml", &sol.throw.to_toml()).unwrap();
    assert_eq!(filed, sol.throw, "the reported throw is the filed one");
    let flight = sim.fly(&filed).unwrap();
    assert_eq!(
        flight.summary, sol.summary,
        "the report is the flight simulate flies"
    );
    flight.summary.outcome
}

/// The claim checked: found only when caught (not in the air at the time limit) within the
/// tolerance; otherwise the best throw is there and the words say what it was.
fn check_claim(what: &str, sim: &Simulator, sol: &Solution, tolerance_m: f64) -> Return {
    let outcome = fly_as_filed(sim, sol);
    if sol.found {
        assert!(
            outcome.caught_within(tolerance_m) && sol.summary.stop != StopReason::TimeLimit,
            "{what}: said found but {outcome:?} (tolerance {tolerance_m} m)"
        );
        assert!(
            boomsim::present::verdict(sol).starts_with("found: caught"),
            "{what}"
        );
    } else {
        let v = boomsim::present::verdict(sol);
        assert!(
            v.starts_with("best found: ") && v.contains("not reached after"),
            "{what}: {v}"
        );
    }
    outcome
}

#[test]
fn thirty_varied_starts_are_caught_within_half_a_metre_and_none_claims_a_miss() {
    let results: Vec<(usize, bool, Return)> = (0..30)
        .into_par_iter()
        .map(|i| {
            let (design, throw) = start(i);
            let d = common::design(design);
            let sim = Simulator::new(&d.boomerang(), &SimConfig::default()).unwrap();
            let spec = SolveSpec::new(Goal::Catch);
            let sol = solve(&sim, &throw, &spec).unwrap();
            let outcome = check_claim(&format!("start {i} ({design})"), &sim, &sol, 0.25);
            (i, sol.found, outcome)
        })
        .collect();
    let caught: Vec<usize> = results
        .iter()
        .filter(|(_, _, r)| r.caught_within(0.5))
        .map(|r| r.0)
        .collect();
    let missed: Vec<_> = results
        .iter()
        .filter(|(_, _, r)| !r.caught_within(0.5))
        .collect();
    assert!(
        caught.len() >= 29,
        "caught within 0.5 m: {} of 30; missed {missed:?}",
        caught.len()
    );
}

#[test]
fn a_seeded_random_study_of_free_sets_tolerances_and_minimum_ranges_claims_only_catches() {
    let pool = [
        ThrowParam::Layover,
        ThrowParam::Aim,
        ThrowParam::WindAngle,
        ThrowParam::Speed,
        ThrowParam::Spin,
        ThrowParam::Height,
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let mut uniform = move |lo: f64, hi: f64| {
        lo + (hi - lo) * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    };
    let cases: Vec<(usize, Vec<ThrowParam>, f64, f64)> = (0..100)
        .map(|_| {
            let design = uniform(0.0, 30.0) as usize;
            let n = 1 + uniform(0.0, 4.0) as usize;
            let mut free: Vec<ThrowParam> = Vec::new();
            while free.len() < n {
                let p = pool[uniform(0.0, pool.len() as f64) as usize];
                if !free.contains(&p) {
                    free.push(p);
                }
            }
            let tolerance = uniform(0.1, 1.0);
            let min_range = uniform(5.0, 25.0);
            (design, free, tolerance, min_range)
        })
        .collect();
    let found: usize = cases
        .par_iter()
        .enumerate()
        .map(|(k, (i, free, tolerance, min_range))| {
            let (design, throw) = start(*i);
            let d = common::design(design);
            let config = SimConfig {
                min_range_m: *min_range,
                ..SimConfig::default()
            };
            let sim = Simulator::new(&d.boomerang(), &config).unwrap();
            let mut spec = SolveSpec::new(Goal::Catch);
            spec.free = free.iter().map(|&p| FreeParam::full_range(p)).collect();
            spec.tolerance_m = *tolerance;
            let sol = solve(&sim, &throw, &spec).unwrap();
            let what =
                format!("case {k}: start {i}, free {free:?}, tol {tolerance}, min {min_range}");
            check_claim(&what, &sim, &sol, *tolerance);
            assert!(sol.flights <= spec.max_flights, "{what}");
            usize::from(sol.found)
        })
        .sum();
    // Not a claim about the physics: most of these searches can meet their goal, and a search
    // that never does would pass the checks above vacuously.
    assert!(found >= 50, "only {found} of 100 met their goal");
}
