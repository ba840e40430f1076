//! What a search is asked (the goal, the free parameters and their bounds, the budget, the
//! robust search) and what it answers (the solution, the parameters pressed against a bound, why
//! it could not search).

use std::time::Duration;

use serde::Serialize;

use crate::sim::{FlightSummary, SimError};
use crate::study::batch::Spread;
use crate::study::events::{Event, EventOptions, EventScore};
use crate::throw::{Throw, ThrowParam};

/// What the search is for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "goal", rename_all = "kebab-case")]
pub enum Goal {
    /// Caught as near the thrower as possible; met when caught within the tolerance.
    Catch,
    /// The longest flight that is caught, or lands, within `within_m` of the thrower.
    TimeAloft {
        /// The greatest distance from the thrower that still counts (m).
        within_m: f64,
    },
    /// The best score in a competition event ([`events`](crate::study::events)); met when the throw scores.
    Event {
        /// The event.
        event: Event,
    },
}

impl Goal {
    /// Whether the search stops at the first throw that meets the goal (then the nearest such
    /// throw to the start is kept) rather than looking for the best score.
    pub(super) fn stops_when_met(&self) -> bool {
        matches!(self, Goal::Catch)
    }
}

/// A free parameter and the interval it may take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeParam {
    /// The parameter.
    pub param: ThrowParam,
    /// Lower bound (in the parameter's units).
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

impl FreeParam {
    /// The parameter free over its whole allowed range (open ends moved in by a hair).
    pub fn full_range(param: ThrowParam) -> FreeParam {
        let (lo, hi) = param.limits().searchable();
        FreeParam { param, lo, hi }
    }

    /// The parameter free over `lo..=hi`, checked against its allowed range.
    pub fn bounded(param: ThrowParam, lo: f64, hi: f64) -> Result<FreeParam, String> {
        let limits = param.limits();
        if lo > hi {
            return Err(format!(
                "bound {}={lo}:{hi}: the low end must not exceed the high end",
                param.name()
            ));
        }
        for v in [lo, hi] {
            if !limits.contains(v) {
                return Err(format!(
                    "bound {}={lo}:{hi}: {v} is outside {}'s allowed range ({})",
                    param.name(),
                    param.name(),
                    limits.describe(param.unit())
                ));
            }
        }
        Ok(FreeParam { param, lo, hi })
    }

    /// A first step of the search in this parameter's units: a change a thrower would notice.
    pub(crate) fn natural_step(&self) -> f64 {
        self.param.info().meta.search_step
    }

    /// Whether the interval is the whole circle (the angle to the wind over −180° … 180°): then
    /// the search goes round it, −180° and 180° being one throw, rather than stopping at its ends.
    pub fn wraps(&self) -> bool {
        self.param == ThrowParam::WindAngle && self.hi - self.lo >= 360.0
    }
}

/// The scatter a robust search averages over: the same throws (common random numbers) for
/// every candidate, so that two candidates differ only by their own merit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Robust {
    /// The thrower's scatter.
    pub spread: Spread,
    /// Scattered throws per candidate.
    pub throws: usize,
    /// Seed of the draws.
    pub seed: u64,
}

impl Default for Robust {
    /// The default club thrower's spread, 128 throws, seed 1.
    fn default() -> Robust {
        Robust {
            spread: Spread::default(),
            throws: 128,
            seed: 1,
        }
    }
}

/// What to search and for what.
#[derive(Debug, Clone, PartialEq)]
pub struct SolveSpec {
    /// The free parameters with their bounds; the others stay as thrown.
    pub free: Vec<FreeParam>,
    /// The goal.
    pub goal: Goal,
    /// Goal *catch*: met once caught this near (m). Default 0.25 m.
    pub tolerance_m: f64,
    /// The most flights to fly (a robust search counts every scattered throw). Default 1000.
    pub max_flights: usize,
    /// The thrower's part of the event scores (the time to throw again).
    pub event_options: EventOptions,
    /// Maximise the expected score over a fixed scatter instead of one throw's score.
    pub robust: Option<Robust>,
}

impl SolveSpec {
    /// The default free parameters: what a thrower changes between throws.
    pub const DEFAULT_FREE: [ThrowParam; 3] =
        [ThrowParam::Layover, ThrowParam::Aim, ThrowParam::WindAngle];
    /// Default catch tolerance (m).
    pub const DEFAULT_TOLERANCE_M: f64 = 0.25;
    /// Default flight budget.
    pub const DEFAULT_MAX_FLIGHTS: usize = 1000;
    /// Default candidate budget of a robust search (each flies the scatter once).
    pub const DEFAULT_ROBUST_CANDIDATES: usize = 150;

    /// The default search for `goal`: layover, aim and angle to the wind, each over its whole
    /// range.
    pub fn new(goal: Goal) -> SolveSpec {
        SolveSpec {
            free: Self::DEFAULT_FREE
                .iter()
                .map(|&p| FreeParam::full_range(p))
                .collect(),
            goal,
            tolerance_m: Self::DEFAULT_TOLERANCE_M,
            max_flights: Self::DEFAULT_MAX_FLIGHTS,
            event_options: EventOptions::default(),
            robust: None,
        }
    }

    /// Flights one candidate costs: one, or the scatter and the throw itself.
    pub fn flights_per_candidate(&self) -> usize {
        self.robust.map_or(1, |r| r.throws + 1)
    }
}

/// Which end of its interval a parameter pressed against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The low end.
    Low,
    /// The high end.
    High,
}

/// A free parameter whose best value sits on a bound that the thrower could move (a bound
/// narrower than the parameter's allowed range: never the angle to the wind's ±180°, which
/// wraps round, nor layover's 0°).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pressed {
    /// The parameter.
    pub param: ThrowParam,
    /// Which end.
    pub side: Side,
    /// The bound's value.
    pub bound: f64,
}

/// What the search found.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// The throw the search started from.
    pub start: Throw,
    /// The best throw found (as a throw file writes and reads it back).
    pub throw: Throw,
    /// Its flight.
    pub summary: FlightSummary,
    /// Whether it meets the goal: caught within the tolerance (goal catch), back within the
    /// distance (time aloft), scoring (an event). Only then may a caller say "found".
    pub found: bool,
    /// The goal searched for.
    pub goal: Goal,
    /// The catch tolerance (m).
    pub tolerance_m: f64,
    /// Its cost (smaller is better; see the module docs).
    pub score: f64,
    /// Goal event: what the throw scores.
    pub event: Option<EventScore>,
    /// A robust search: the expected score over the search's fixed scatter, in the event's unit.
    pub expected: Option<f64>,
    /// How many flights were flown.
    pub flights: usize,
    /// How long the search took.
    pub elapsed: Duration,
    /// The free parameters whose best value sits on a bound that could be moved.
    pub pressed: Vec<Pressed>,
    /// Whether the search was stopped (Ctrl-C) before it finished.
    pub interrupted: bool,
}

impl Solution {
    /// The free parameters' changes from the start: (parameter, from, to).
    pub fn changes(&self, spec: &SolveSpec) -> Vec<(ThrowParam, f64, f64)> {
        spec.free
            .iter()
            .map(|f| (f.param, f.param.get(&self.start), f.param.get(&self.throw)))
            .collect()
    }
}

/// Why a search could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// No point of the box the search tried could fly (or, searching the design, be made).
    #[error("nothing the search tried could fly ({tried} tried); the first could not: {reason}")]
    NothingFlies {
        /// The points tried.
        tried: usize,
        /// Why the first could not.
        reason: SimError,
    },
    /// The throw found cannot be flown again (a defect: it was flown by the search).
    #[error("the throw found cannot be flown again (a defect): {0}")]
    Refly(SimError),
    /// Nothing is free.
    #[error("nothing to search: give at least one free parameter")]
    NothingFree,
    /// A parameter is named twice.
    #[error("`{0}` is free twice")]
    Repeated(&'static str),
    /// The budget cannot fly one candidate (a robust candidate flies its throw and its scatter).
    #[error(
        "a budget of {max_flights} flights cannot fly one candidate, which takes {per_candidate}"
    )]
    TooFewFlights {
        /// The budget given.
        max_flights: usize,
        /// The flights of one candidate.
        per_candidate: usize,
    },
}
