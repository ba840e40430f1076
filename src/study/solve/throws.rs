//! The throw search's entry points: `solve` and its counting and cancellable forms.

use std::sync::atomic::{AtomicBool, AtomicUsize};
use std::time::Instant;

use super::search::run_search;
use super::space::{ThrowSpace, first_step, scaled};
use super::spec::{Solution, SolveError, SolveSpec};
use crate::sim::Simulator;
use crate::throw::Throw;

/// Searches the free parameters of `start` for `spec.goal` with `sim`.
pub fn solve(sim: &Simulator, start: &Throw, spec: &SolveSpec) -> Result<Solution, SolveError> {
    solve_counting(sim, start, spec, &AtomicUsize::new(0))
}

/// [`solve`], keeping `flights` up to date with the number of flights flown so far, for a
/// caller on another thread that shows the search's progress ("searching… 40 flights").
pub fn solve_counting(
    sim: &Simulator,
    start: &Throw,
    spec: &SolveSpec,
    flights: &AtomicUsize,
) -> Result<Solution, SolveError> {
    solve_controlled(sim, start, spec, flights, None)
}

/// [`solve_counting`], stopped early (with the best found so far, marked interrupted) once
/// `cancel` is set, for a Ctrl-C handler.
pub fn solve_controlled(
    sim: &Simulator,
    start: &Throw,
    spec: &SolveSpec,
    flights: &AtomicUsize,
    cancel: Option<&AtomicBool>,
) -> Result<Solution, SolveError> {
    let began = Instant::now();
    if spec.free.is_empty() {
        return Err(SolveError::NothingFree);
    }
    for (i, f) in spec.free.iter().enumerate() {
        if spec.free[..i].iter().any(|g| g.param == f.param) {
            return Err(SolveError::Repeated(f.param.name()));
        }
    }
    // Regression (found by the command-line property test): `--robust --throws 5
    // --max-flights 5` flew no candidate at all and then indexed the empty list of them.
    if spec.max_flights < spec.flights_per_candidate() {
        return Err(SolveError::TooFewFlights {
            max_flights: spec.max_flights,
            per_candidate: spec.flights_per_candidate(),
        });
    }
    let x0: Vec<f64> = spec
        .free
        .iter()
        .map(|f| scaled(f.lo, f.hi, f.param.get(start)))
        .collect();
    let steps: Vec<f64> = spec
        .free
        .iter()
        .map(|f| first_step(f.lo, f.hi, f.natural_step()))
        .collect();
    let space = ThrowSpace {
        sim,
        start: *start,
        spec,
    };
    run_search(&space, start, spec, x0, &steps, flights, cancel, began).map(|(s, _)| s)
}
