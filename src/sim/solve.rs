//! `solve`: the throw that brings the boomerang back to the thrower's feet.
//!
//! The question a thrower has on the field is the reverse of a simulation: how must I throw this
//! boomerang, in this wind, so that it comes back? Hubbard & Moore (*Exactly returning
//! boomerangs*, Sports Engineering, 2014) showed that a search on the release conditions finds
//! exact-return throws. This module searches the **free** throw parameters (by default layover,
//! aim and the angle to the wind — what a thrower changes between throws; spin and speed are the
//! thrower's strength and stay fixed unless named), each inside its bounds, for a [`Goal`].
//!
//! **Method.** In rounds over the free parameters scaled to [0, 1] over their bounds (points
//! outside the box projected onto it; the angle to the wind free over the whole circle goes round
//! instead, −180° and 180° being one throw). The given throw is flown first (moved inside the
//! bounds if it lies outside them); a throw that cannot fly scores as a failed flight and the
//! search goes on, so it does not depend on where it starts. Each round flies a Halton cover of
//! the box, side by side on the machine's threads (the first round 20 points per free parameter,
//! each later round as many new points as all before it, so the cover's spacing shrinks), then
//! Nelder–Mead from the best few (4) distinct points of the cover not refined from yet — in the
//! first round from the given throw first — each restarted from its best point with a fresh,
//! smaller simplex while it improves, within its share of the flights (at most 1/24 of the
//! budget: many short refinements between finer covers). Rounds go on until the goal is met or
//! the flights run out. It needs no derivatives (a flight's return jumps where it starts or stops
//! passing through the catch band) and is deterministic: the same input gives the same answer,
//! whatever the threads. Flights are summary-only ([`Simulator::fly_summary`]); a throw already
//! flown is not flown again.
//!
//! **Scores** (smaller is better). Goal *catch*: a caught flight scores its catch distance. A
//! flight that came back but was not caught scores 1000 m plus how near its nearest pass came
//! plus twice how far that pass was outside the 0.5–2.5 m band, so the search still sees which way
//! is better (one through the catch band only past half its range, which is no catch, 1000 m plus
//! 100 times that distance over its range); one that fell short scores 2000 m plus what its range
//! lacked; one whose flight
//! failed (diverged) 3000 m. So a flight that fell short can never beat one that came back, and
//! any catch beats any miss. Goal *time aloft within d m*: a flight that comes back (caught or
//! landed) within d m scores minus its flight time; the others are scored as misses, as above.

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use rayon::prelude::*;
use serde::Serialize;

mod nelder_mead;

use super::batch::{self, Spread};
use super::events::{self, Event, EventOptions, EventScore};
use super::{FlightSummary, Return, SimError, Simulator, StopReason};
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
    /// The best score in a competition event ([`super::events`]); met when the throw scores.
    Event {
        /// The event.
        event: Event,
    },
}

impl Goal {
    /// Whether the search stops at the first throw that meets the goal (then the nearest such
    /// throw to the start is kept) rather than looking for the best score.
    fn stops_when_met(&self) -> bool {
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

const FAILED: f64 = 3000.0;

/// The cost of a flight for `goal` (smaller is better; see the module docs), and whether it
/// comes back as the goal asks (goal catch: caught, at any distance; the tolerance is the
/// search's). A flight stopped by the time limit is never caught.
pub fn score(goal: &Goal, s: &FlightSummary) -> (f64, bool) {
    score_with(goal, s, &EventOptions::default())
}

/// [`score`] with the thrower's part of the event scores.
pub fn score_with(goal: &Goal, s: &FlightSummary, opts: &EventOptions) -> (f64, bool) {
    let in_air = s.stop == StopReason::TimeLimit;
    let shape = |s: &FlightSummary| match s.outcome {
        Return::FellShort { min_range_m, .. } => events::return_shape(s, min_range_m),
        _ => events::return_shape(s, 0.0),
    };
    match (goal, s.outcome) {
        (Goal::Event { event }, _) => (
            events::search_cost(*event, s, opts),
            events::scores(*event, s, opts),
        ),
        (_, Return::FellShort { .. }) => (shape(s), false),
        (Goal::Catch, Return::Caught { distance_m, .. }) if !in_air => (distance_m, true),
        // Through the catch band only past half its range: a miss, the nearer (for its range)
        // the better.
        (Goal::Catch, _) if !in_air && s.catch.is_some() => {
            let d = s.catch.map_or(0.0, |c| c.distance_m);
            (events::MISS + 100.0 * d / s.range_m.max(1e-9), false)
        }
        (Goal::Catch, _) => (shape(s).max(events::MISS), false),
        (Goal::TimeAloft { within_m }, Return::NotBack { distance_m, .. }) if !in_air => {
            (events::MISS + (distance_m - within_m).max(0.0), false)
        }
        (Goal::TimeAloft { within_m }, r) => match r.distance_m() {
            Some(d) if d <= *within_m && !in_air => (-s.flight_time_s, true),
            Some(d) if !in_air => (events::MISS + d - within_m, false),
            _ => (shape(s).max(events::MISS), false),
        },
    }
}

/// The throw written to a throw file and read back: what `--out` writes is what was flown.
fn as_filed(throw: &Throw) -> Throw {
    Throw::from_toml("solve", &throw.to_toml()).unwrap_or(*throw)
}

/// The `i`-th point (from 1) of the Halton sequence in `n` dimensions: radical inverses in the
/// first primes, a low-discrepancy cover of [0, 1)ⁿ.
fn halton(i: usize, n: usize) -> Vec<f64> {
    const PRIMES: [usize; MAX_FREE] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37];
    PRIMES[..n]
        .iter()
        .map(|&b| {
            let (mut f, mut r, mut k) = (1.0, 0.0, i);
            while k > 0 {
                f /= b as f64;
                r += f * (k % b) as f64;
                k /= b;
            }
            r
        })
        .collect()
}

/// The most free parameters a search takes (the Halton cover's dimensions).
pub const MAX_FREE: usize = 12;

/// The first round's cover: this many points per free parameter.
const COVER_PER_FREE: usize = 20;
/// The most basins refined in each round.
const BASINS_PER_ROUND: usize = 4;
/// One basin's refinement takes at most this share of the budget (1/24: many short refinements
/// between finer covers rather than a few long ones; the accuracy event's scoring throws lie in
/// small islands that a long refinement of the wrong basin never reaches).
const BASIN_SHARE: usize = 24;
/// The most flights (candidates) one basin's refinement takes, per free parameter.
const BASIN_FLIGHTS_PER_FREE: usize = 40;

/// One candidate flown: scaled position, cost, whether it meets the goal.
type Flown = (Vec<f64>, f64, bool);

/// A simulator a point of the search flies with: the throw search's one, or a design
/// candidate's own.
pub(crate) enum SimRef<'a> {
    /// The search's one simulator.
    Borrowed(&'a Simulator),
    /// A candidate design's.
    Shared(std::sync::Arc<Simulator>),
}

impl std::ops::Deref for SimRef<'_> {
    type Target = Simulator;
    fn deref(&self) -> &Simulator {
        match self {
            SimRef::Borrowed(s) => s,
            SimRef::Shared(s) => s,
        }
    }
}

/// The box a search moves in: what each of its points flies.
pub(crate) trait Space: Sync {
    /// The simulator and the throw of the point `x` (scaled: each coordinate 0 to 1 over its
    /// bounds), or why that point cannot fly.
    fn at(&self, x: &[f64]) -> Result<(SimRef<'_>, Throw), SimError>;
    /// How far `x` is from the start, in natural steps (what a thrower or maker notices).
    fn change(&self, x: &[f64]) -> f64;
}

/// The throw's free parameters, flown with one simulator.
struct ThrowSpace<'a> {
    sim: &'a Simulator,
    start: Throw,
    spec: &'a SolveSpec,
}

impl ThrowSpace<'_> {
    fn throw_at(&self, x: &[f64]) -> Throw {
        throw_at(&self.start, &self.spec.free, x)
    }
}

/// The throw at the scaled point `x` of `free` (its first coordinates), as a throw file holds it.
pub(crate) fn throw_at(start: &Throw, free: &[FreeParam], x: &[f64]) -> Throw {
    let mut t = *start;
    for (f, &u) in free.iter().zip(x) {
        f.param
            .set(&mut t, f.lo + u.clamp(0.0, 1.0) * (f.hi - f.lo));
    }
    as_filed(&t)
}

impl Space for ThrowSpace<'_> {
    fn at(&self, x: &[f64]) -> Result<(SimRef<'_>, Throw), SimError> {
        Ok((SimRef::Borrowed(self.sim), self.throw_at(x)))
    }

    fn change(&self, x: &[f64]) -> f64 {
        change_steps(self.spec, &self.start, &self.throw_at(x))
    }
}

struct Search<'a> {
    space: &'a dyn Space,
    /// Per coordinate: whether it goes round (the angle to the wind over the whole circle)
    /// instead of stopping at the box's faces.
    wraps: Vec<bool>,
    /// Flights flown so far, for a caller that shows progress.
    counter: &'a AtomicUsize,
    cancel: Option<&'a AtomicBool>,
    spec: &'a SolveSpec,
    /// The robust search's standard normal draws.
    draws: Vec<[f64; ThrowParam::VARIED]>,
    flown: Vec<Flown>,
    /// Where each point flown is in `flown`, by its coordinates' bits.
    index: HashMap<Vec<u64>, usize>,
    flights: usize,
    /// The flight count at which the current stage stops.
    limit: usize,
    best: Option<Flown>,
    /// Why the first point that could not fly could not (a throw that diverged, a candidate
    /// design that cannot be made), and whether any point flew.
    failure: Option<SimError>,
    flew: bool,
}

/// What judging one point found: its cost, whether it meets the goal, the flights it took, and
/// why it could not fly (if it could not).
type Judged = (f64, bool, usize, Option<SimError>);

/// `x` put into the box: a coordinate that goes round (`wraps`) taken round when outside it
/// (1.25 is 0.25; 1 stays 1, so a start at 180° is not moved to −180°), the others projected
/// onto the faces.
fn put_in_box(wraps: &[bool], x: &[f64]) -> Vec<f64> {
    x.iter()
        .zip(wraps)
        .map(|(&u, &round)| {
            if round && !(0.0..=1.0).contains(&u) {
                u.rem_euclid(1.0)
            } else {
                u.clamp(0.0, 1.0)
            }
        })
        .collect()
}

/// The move from `from` to `to`, a coordinate that goes round (`wraps`) taken the short way
/// round (from 0.95 to 0.05 is +0.1).
fn short_way(wraps: &[bool], from: &[f64], to: &[f64]) -> Vec<f64> {
    from.iter()
        .zip(to)
        .zip(wraps)
        .map(|((a, b), &round)| {
            let d = b - a;
            if round { d - d.round() } else { d }
        })
        .collect()
}

fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

impl Search<'_> {
    /// `x` put into the box ([`put_in_box`]).
    fn project(&self, x: &[f64]) -> Vec<f64> {
        put_in_box(&self.wraps, x)
    }

    /// The move from `from` to `to` ([`short_way`]).
    fn towards(&self, from: &[f64], to: &[f64]) -> Vec<f64> {
        short_way(&self.wraps, from, to)
    }

    fn cancelled(&self) -> bool {
        self.cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    }

    fn out_of_flights(&self) -> bool {
        self.flights + self.spec.flights_per_candidate() > self.limit.min(self.spec.max_flights)
            || self.cancelled()
    }

    fn met_enough(&self) -> bool {
        let best_met = self.best.as_ref().is_some_and(|b| b.2);
        match self.spec.goal {
            Goal::Catch => self.flown.iter().any(|f| f.2),
            Goal::Event { event } => {
                // Nothing beats the event's greatest score, caught in the bullseye.
                best_met
                    && event
                        .max_points()
                        .is_some_and(|m| self.best.as_ref().is_some_and(|b| b.1 <= -m + 0.01))
            }
            Goal::TimeAloft { .. } => false,
        }
    }

    fn done(&self) -> bool {
        self.out_of_flights() || self.met_enough()
    }

    /// The cost and verdict of the point `x`: its flight, or the mean over the fixed scatter.
    fn judge(&self, x: &[f64]) -> Judged {
        let (sim, t) = match self.space.at(x) {
            Ok(st) => st,
            // A design that cannot be made or flown: counted as a failed flight.
            Err(e) => return (FAILED, false, 1, Some(e)),
        };
        let t = &t;
        let goal = &self.spec.goal;
        let opts = &self.spec.event_options;
        let one = |f: &Result<FlightSummary, SimError>| match f {
            Ok(s) => {
                let (c, ok) = score_with(goal, s, opts);
                (
                    c,
                    ok && (*goal != Goal::Catch || c <= self.spec.tolerance_m),
                )
            }
            Err(_) => (FAILED, false),
        };
        let flight = sim.fly_summary(t);
        let nominal = one(&flight);
        let failure = flight.err();
        let Some(r) = self.spec.robust else {
            return (nominal.0, nominal.1, 1, failure);
        };
        let throws: Vec<Throw> = self.draws.iter().map(|z| r.spread.apply(t, z)).collect();
        let costs: Vec<f64> = throws
            .par_iter()
            .map(|t| one(&sim.fly_summary(t)).0)
            .collect();
        // Summed in draw order: the same bits whatever the threads.
        let mean = costs.iter().sum::<f64>() / costs.len().max(1) as f64;
        (mean, nominal.1, 1 + throws.len(), failure)
    }

    /// Keeps what judging `x` found.
    fn record(&mut self, x: Vec<f64>, (s, ok, used, failure): Judged) {
        self.flights += used;
        match failure {
            Some(e) => {
                self.failure.get_or_insert(e);
            }
            None => self.flew = true,
        }
        if self.best.as_ref().is_none_or(|(_, b, _)| s < *b) {
            self.best = Some((x.clone(), s, ok));
        }
        self.index.insert(key(&x), self.flown.len());
        self.flown.push((x, s, ok));
        self.counter.store(self.flights, Ordering::Relaxed);
    }

    /// The cost at `x` (put into the box, [`Search::project`]), flying it unless already flown.
    fn eval(&mut self, x: &[f64]) -> f64 {
        let x = self.project(x);
        if let Some(&i) = self.index.get(&key(&x)) {
            return self.flown[i].1;
        }
        if self.out_of_flights() {
            return f64::INFINITY;
        }
        let judged = self.judge(&x);
        let s = judged.0;
        self.record(x, judged);
        s
    }

    /// Flies the points of `xs` not flown yet (projected onto the box), as many as the stage's
    /// flights allow, side by side on the machine's threads; they are kept in the order given,
    /// so the search is the same whatever the threads.
    fn eval_all(&mut self, xs: Vec<Vec<f64>>) {
        let per = self.spec.flights_per_candidate();
        let room = self
            .limit
            .min(self.spec.max_flights)
            .saturating_sub(self.flights)
            / per;
        let mut todo: Vec<Vec<f64>> = Vec::new();
        let mut seen = std::collections::HashSet::new();
        for x in xs {
            if todo.len() == room {
                break;
            }
            let x = self.project(&x);
            if !self.index.contains_key(&key(&x)) && seen.insert(key(&x)) {
                todo.push(x);
            }
        }
        let this = &*self;
        let judged: Vec<Option<Judged>> = todo
            .par_iter()
            .map(|x| {
                if this.cancelled() {
                    return None;
                }
                let j = this.judge(x);
                this.counter.fetch_add(j.2, Ordering::Relaxed);
                Some(j)
            })
            .collect();
        for (x, j) in todo.into_iter().zip(judged) {
            if let Some(j) = j {
                self.record(x, j);
            }
        }
    }
}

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

/// The change from the start a thrower notices, in natural steps (the angle to the wind the
/// short way round).
fn change_steps(spec: &SolveSpec, start: &Throw, t: &Throw) -> f64 {
    spec.free
        .iter()
        .map(|f| (f.param.change(start, t) / f.natural_step()).powi(2))
        .sum::<f64>()
        .sqrt()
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

/// `v` scaled to 0 … 1 over `lo` … `hi` (0 for an empty interval), held inside.
pub(crate) fn scaled(lo: f64, hi: f64, v: f64) -> f64 {
    if hi > lo {
        ((v - lo) / (hi - lo)).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// A first step of `natural` over `lo` … `hi`, scaled (at most half the interval).
pub(crate) fn first_step(lo: f64, hi: f64, natural: f64) -> f64 {
    if hi > lo {
        (natural / (hi - lo)).min(0.5)
    } else {
        0.0
    }
}

/// The search over `space` from the scaled point `x0` with first steps `steps` (see the module
/// docs): the solution, and the scaled point it was found at. `spec.free` are the first
/// coordinates of the space.
#[allow(clippy::too_many_arguments)]
pub(crate) fn run_search(
    space: &dyn Space,
    start: &Throw,
    spec: &SolveSpec,
    x0: Vec<f64>,
    steps: &[f64],
    flights: &AtomicUsize,
    cancel: Option<&AtomicBool>,
    began: Instant,
) -> Result<(Solution, Vec<f64>), SolveError> {
    let n = x0.len();
    let mut search = Search {
        space,
        wraps: (0..n)
            .map(|i| spec.free.get(i).is_some_and(FreeParam::wraps))
            .collect(),
        counter: flights,
        cancel,
        spec,
        draws: spec
            .robust
            .map_or(Vec::new(), |r| batch::normal_draws(r.throws, r.seed)),
        flown: Vec::new(),
        index: HashMap::new(),
        flights: 0,
        limit: spec.max_flights,
        best: None,
        failure: None,
        flew: false,
    };
    // 1. The given throw, flown even when the search is stopped at once (so there is always a
    // best so far). A throw that cannot fly is a point like any other: the search goes on.
    let judged = search.judge(&x0);
    search.record(x0.clone(), judged);
    // 2. Rounds: a Halton cover of the box (each round's as many new points as all before it,
    // so the cover's spacing shrinks), flown side by side; then Nelder–Mead from the best few
    // distinct points of the cover not refined from yet (in the first round from the given
    // throw first: the nearest, so that a thrower changes as little as possible), each with a
    // share of the flights. Until the goal is met or the flights run out.
    let per = spec.flights_per_candidate();
    let candidates = spec.max_flights / per;
    let mut cover: usize = (COVER_PER_FREE * n).min(candidates / 4).max(1);
    let per_basin = (candidates / BASIN_SHARE).clamp(4 * (n + 1), BASIN_FLIGHTS_PER_FREE * n);
    let mut halton_next = 1;
    let mut cover_points: Vec<usize> = Vec::new();
    let mut refined: Vec<Vec<f64>> = Vec::new();
    let mut first = true;
    while !search.done() {
        let before = search.flown.len();
        search.eval_all(
            (halton_next..halton_next + cover)
                .map(|i| halton(i, n))
                .collect(),
        );
        halton_next += cover;
        cover_points.extend(before..search.flown.len());
        // Distinct: apart by half the cover's spacing in some coordinate.
        let apart_by = 0.5 * (halton_next as f64).powf(-1.0 / n as f64);
        let mut ranked: Vec<&Flown> = cover_points.iter().map(|&i| &search.flown[i]).collect();
        ranked.sort_by(|a, b| a.1.total_cmp(&b.1));
        let mut basins: Vec<Vec<f64>> = if first { vec![x0.clone()] } else { Vec::new() };
        for (x, c, _) in ranked {
            if basins.len() == BASINS_PER_ROUND {
                break;
            }
            let apart = |c: &Vec<f64>| search.towards(c, x).iter().any(|d| d.abs() > apart_by);
            if *c < FAILED && basins.iter().chain(&refined).all(apart) {
                basins.push(x.clone());
            }
        }
        for b in basins {
            search.limit = spec.max_flights;
            if search.done() {
                break;
            }
            search.limit = search.flights + per_basin * per;
            let before = search.flown.len();
            search.refine(&b, steps);
            if let Some(end) = search.flown[before..]
                .iter()
                .min_by(|p, q| p.1.total_cmp(&q.1))
            {
                refined.push(end.0.clone());
            }
            refined.push(b);
        }
        first = false;
        cover = halton_next - 1;
        search.limit = spec.max_flights;
    }
    if !search.flew {
        return Err(SolveError::NothingFlies {
            tried: search.flown.len(),
            reason: search.failure.expect("a point that did not fly says why"),
        });
    }
    // 3. Goal catch: the met throw nearest the start, pulled toward it while it still meets.
    let pick = |search: &Search<'_>| -> Flown {
        let met = search.flown.iter().filter(|f| f.2).min_by(|a, b| {
            let da = space.change(&a.0);
            let db = space.change(&b.0);
            da.total_cmp(&db)
        });
        match met {
            Some(m) if spec.goal.stops_when_met() => m.clone(),
            _ => search.best.clone().expect("the start was flown"),
        }
    };
    let mut chosen = pick(&search);
    if chosen.2 && spec.goal.stops_when_met() {
        let mut t = 0.5;
        for _ in 0..4 {
            if search.out_of_flights() {
                break;
            }
            let x: Vec<f64> = search
                .towards(&chosen.0, &x0)
                .iter()
                .zip(&chosen.0)
                .map(|(d, b)| b + t * d)
                .collect();
            search.eval(&x);
            let nearer = pick(&search);
            if nearer.0 == chosen.0 {
                t *= 0.5;
            } else {
                chosen = nearer;
            }
        }
    }
    let (x, cost, found) = chosen;
    let (sim, throw) = space.at(&x).map_err(SolveError::Refly)?;
    let summary = sim.fly_summary(&throw).map_err(SolveError::Refly)?;
    let event = match spec.goal {
        Goal::Event { event } => Some(events::score_event(event, &summary, &spec.event_options)),
        _ => None,
    };
    let expected = match (spec.goal, spec.robust) {
        (Goal::Event { event }, Some(r)) => {
            let scattered: Vec<Option<FlightSummary>> = search
                .draws
                .par_iter()
                .map(|z| sim.fly_summary(&r.spread.apply(&throw, z)).ok())
                .collect();
            let refs: Vec<Option<&FlightSummary>> = scattered.iter().map(Option::as_ref).collect();
            events::expected_scores(&refs, &spec.event_options)
                .into_iter()
                .find(|e| e.event == event)
                .and_then(|e| e.expected)
        }
        _ => None,
    };
    let pressed = spec
        .free
        .iter()
        .zip(&x)
        .filter(|(f, _)| f.hi > f.lo)
        .filter_map(|(f, &u)| {
            let full = FreeParam::full_range(f.param);
            let side = if u <= 1e-9 && f.lo > full.lo + 1e-9 {
                Side::Low
            } else if u >= 1.0 - 1e-9 && f.hi < full.hi - 1e-9 {
                Side::High
            } else {
                return None;
            };
            Some(Pressed {
                param: f.param,
                side,
                bound: if side == Side::Low { f.lo } else { f.hi },
            })
        })
        .collect();
    let solution = Solution {
        start: *start,
        throw,
        summary,
        found,
        goal: spec.goal,
        tolerance_m: spec.tolerance_m,
        score: cost,
        event,
        expected,
        flights: search.flights,
        elapsed: began.elapsed(),
        pressed,
        interrupted: search.cancelled(),
    };
    Ok((solution, x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_angle_to_the_wind_goes_round_the_circle_and_the_other_parameters_stop_at_their_ends() {
        let full = FreeParam::full_range(ThrowParam::WindAngle);
        assert!(full.wraps());
        let narrow = FreeParam::bounded(ThrowParam::WindAngle, 0.0, 90.0).unwrap();
        assert!(!narrow.wraps());
        assert!(!FreeParam::full_range(ThrowParam::Layover).wraps());
        // Layover, then the angle to the wind over the whole circle.
        let wraps = [false, true];
        assert_eq!(put_in_box(&wraps, &[1.25, 1.25]), vec![1.0, 0.25]);
        assert_eq!(put_in_box(&wraps, &[-0.1, -0.1]), vec![0.0, 0.9]);
        assert_eq!(put_in_box(&wraps, &[0.5, 1.0]), vec![0.5, 1.0]);
        let d = short_way(&wraps, &[0.95, 0.95], &[0.05, 0.05]);
        assert!(
            (d[0] + 0.9).abs() < 1e-12 && (d[1] - 0.1).abs() < 1e-12,
            "{d:?}"
        );
        // 170° to −170° is +20° of the 360° circle, past 180°.
        let (lo, hi) = (full.lo, full.hi);
        let d = short_way(&[true], &[scaled(lo, hi, 170.0)], &[scaled(lo, hi, -170.0)]);
        assert!((d[0] * (hi - lo) - 20.0).abs() < 1e-9, "{d:?}");
    }
}
