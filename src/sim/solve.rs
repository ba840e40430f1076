//! `solve`: the throw that brings the boomerang back to the thrower's feet.
//!
//! The question a thrower has on the field is the reverse of a simulation: how must I throw this
//! boomerang, in this wind, so that it comes back? Hubbard & Moore (*Exactly returning
//! boomerangs*, Sports Engineering, 2014) showed that a search on the release conditions finds
//! exact-return throws. This module searches the **free** throw parameters (by default layover,
//! aim and the angle to the wind — what a thrower changes between throws; spin and speed are the
//! thrower's strength and stay fixed unless named), each inside its bounds, for a [`Goal`].
//!
//! **Method.** Nelder–Mead on the free parameters scaled to [0, 1] over their bounds, points
//! outside the box projected onto it, from the given throw (moved inside the bounds if it lies
//! outside them); restarted from the best point with a
//! fresh simplex while flights remain and the goal is not met. It needs no derivatives (a flight's
//! return jumps where it starts or stops passing through the catch band) and is deterministic: the
//! same input gives the same answer. Flights are summary-only ([`Simulator::fly_summary`]); a throw
//! already flown is not flown again.
//!
//! **Scores** (smaller is better). Goal *catch*: a caught flight scores its catch distance. A
//! flight that came back but was not caught scores 1000 m plus how near its nearest pass came
//! plus twice how far that pass was outside the 0.5–2.5 m band, so the search still sees which way
//! is better; one that fell short scores 2000 m plus what its range lacked; one whose flight
//! failed (diverged) 3000 m. So a flight that fell short can never beat one that came back, and
//! any catch beats any miss. Goal *time aloft within d m*: a flight that comes back (caught or
//! landed) within d m scores minus its flight time; the others are scored as misses, as above.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use serde::Serialize;

use super::{FlightSummary, Return, SimError, Simulator};
use crate::throw::{Throw, ThrowParam};

/// What the search is for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "goal", rename_all = "kebab-case")]
pub enum Goal {
    /// Caught as near the thrower as possible.
    Catch,
    /// The longest flight that is caught, or lands, within `within_m` of the thrower (MTA).
    TimeAloft {
        /// The greatest distance from the thrower that still counts (m).
        within_m: f64,
    },
}

impl Goal {
    /// The goal in words.
    pub fn describe(&self) -> String {
        match self {
            Goal::Catch => "caught at the thrower's feet".to_string(),
            Goal::TimeAloft { within_m } => format!(
                "the longest flight that comes back within {} m",
                crate::input::fmt_num(*within_m)
            ),
        }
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
        let l = param.limits();
        let nudge = |v: f64| v.abs().max(1.0) * 1e-9;
        FreeParam {
            param,
            lo: if l.min_open {
                l.min + nudge(l.min)
            } else {
                l.min
            },
            hi: if l.max_open {
                l.max - nudge(l.max)
            } else {
                l.max
            },
        }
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
    fn natural_step(&self) -> f64 {
        self.param.info().search_step
    }
}

/// What to search and for what.
#[derive(Debug, Clone, PartialEq)]
pub struct SolveSpec {
    /// The free parameters with their bounds; the others stay as thrown.
    pub free: Vec<FreeParam>,
    /// The goal.
    pub goal: Goal,
    /// Goal *catch*: stop once caught this near (m). Default 0.25 m.
    pub tolerance_m: f64,
    /// The most flights to fly. Default 400.
    pub max_flights: usize,
}

impl SolveSpec {
    /// The default free parameters: what a thrower changes between throws.
    pub const DEFAULT_FREE: [ThrowParam; 3] =
        [ThrowParam::Layover, ThrowParam::Aim, ThrowParam::WindAngle];
    /// Default catch tolerance (m).
    pub const DEFAULT_TOLERANCE_M: f64 = 0.25;
    /// Default flight budget.
    pub const DEFAULT_MAX_FLIGHTS: usize = 400;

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
        }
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

/// A free parameter whose best value sits on one of its bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pressed {
    /// The parameter.
    pub param: ThrowParam,
    /// Which end.
    pub side: Side,
    /// The bound's value.
    pub bound: f64,
}

impl Pressed {
    /// In a thrower's words: `needs more than 60° of layover`.
    pub fn describe(&self) -> String {
        let more = match self.side {
            Side::High => "more",
            Side::Low => "less",
        };
        let unit = self.param.unit();
        let sep = if unit == "°" { "" } else { " " };
        format!(
            "needs {more} than {}{sep}{unit} of {}",
            crate::input::fmt_num(self.bound),
            self.param.label()
        )
    }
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
    /// Whether it meets the goal: caught (goal catch), or back within the distance (time aloft).
    pub found: bool,
    /// Its score (see the module docs).
    pub score: f64,
    /// How many flights were flown.
    pub flights: usize,
    /// How long the search took.
    pub elapsed: Duration,
    /// The free parameters whose best value sits on a bound.
    pub pressed: Vec<Pressed>,
}

/// Why a search could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// The starting throw cannot be flown.
    #[error("the starting throw cannot be flown: {0}")]
    Start(SimError),
    /// Nothing is free.
    #[error("nothing to search: give at least one free parameter")]
    NothingFree,
    /// A parameter is named twice.
    #[error("`{0}` is free twice")]
    Repeated(&'static str),
}

const MISS: f64 = 1000.0;
const SHORT: f64 = 2000.0;
const FAILED: f64 = 3000.0;

/// The score of a flight for `goal` (smaller is better; see the module docs), and whether it
/// meets the goal.
pub fn score(goal: &Goal, s: &FlightSummary) -> (f64, bool) {
    let miss = |s: &FlightSummary| {
        let p = &s.nearest_pass;
        let h = p.position_m[2];
        let (lo, hi) = super::summary::CATCH_BAND_M;
        let outside = (lo - h).max(h - hi).max(0.0);
        MISS + p.distance_m + 2.0 * outside
    };
    match (goal, s.outcome) {
        (
            _,
            Return::FellShort {
                range_m,
                min_range_m,
            },
        ) => (SHORT + (min_range_m - range_m), false),
        (Goal::Catch, Return::Caught { distance_m, .. }) => (distance_m, true),
        (Goal::Catch, _) => (miss(s), false),
        (Goal::TimeAloft { within_m }, r) => match r.distance_m() {
            Some(d) if d <= *within_m => (-s.flight_time_s, true),
            Some(d) => (MISS + d - within_m, false),
            None => (miss(s), false),
        },
    }
}

/// The throw written to a throw file and read back: what `--out` writes is what was flown.
fn as_filed(throw: &Throw) -> Throw {
    Throw::from_toml("solve", &throw.to_toml()).unwrap_or(*throw)
}

struct Search<'a> {
    sim: &'a Simulator,
    /// Flights flown so far, for a caller that shows progress.
    counter: &'a AtomicUsize,
    start: Throw,
    spec: &'a SolveSpec,
    flown: Vec<(Vec<f64>, f64, bool)>,
    best: Option<(Vec<f64>, f64, bool)>,
}

impl Search<'_> {
    fn throw_at(&self, x: &[f64]) -> Throw {
        let mut t = self.start;
        for (f, &u) in self.spec.free.iter().zip(x) {
            f.param
                .set(&mut t, f.lo + u.clamp(0.0, 1.0) * (f.hi - f.lo));
        }
        as_filed(&t)
    }

    fn done(&self) -> bool {
        self.flown.len() >= self.spec.max_flights
            || self.best.as_ref().is_some_and(|(_, s, ok)| {
                *ok && matches!(self.spec.goal, Goal::Catch) && *s <= self.spec.tolerance_m
            })
    }

    /// The score at `x` (projected onto the box), flying it unless already flown.
    fn eval(&mut self, x: &[f64]) -> f64 {
        let x: Vec<f64> = x.iter().map(|u| u.clamp(0.0, 1.0)).collect();
        if let Some((_, s, _)) = self.flown.iter().find(|(y, _, _)| *y == x) {
            return *s;
        }
        if self.flown.len() >= self.spec.max_flights {
            return f64::INFINITY;
        }
        let (s, ok) = match self.sim.fly_summary(&self.throw_at(&x)) {
            Ok(summary) => score(&self.spec.goal, &summary),
            Err(_) => (FAILED, false),
        };
        if self.best.as_ref().is_none_or(|(_, b, _)| s < *b) {
            self.best = Some((x.clone(), s, ok));
        }
        self.flown.push((x, s, ok));
        self.counter.store(self.flown.len(), Ordering::Relaxed);
        s
    }

    /// One Nelder–Mead run from `x0` with initial steps `steps` (scaled units).
    fn nelder_mead(&mut self, x0: &[f64], steps: &[f64]) {
        let n = x0.len();
        let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
        let f0 = self.eval(x0);
        simplex.push((x0.to_vec(), f0));
        for i in 0..n {
            let mut x = x0.to_vec();
            x[i] = if x0[i] + steps[i] <= 1.0 {
                x0[i] + steps[i]
            } else {
                x0[i] - steps[i]
            };
            let f = self.eval(&x);
            simplex.push((x, f));
        }
        let at = |c: &[f64], d: &[f64], t: f64| -> Vec<f64> {
            c.iter().zip(d).map(|(a, b)| a + t * (b - a)).collect()
        };
        while !self.done() {
            simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
            let size = simplex[1..]
                .iter()
                .map(|(x, _)| {
                    x.iter()
                        .zip(&simplex[0].0)
                        .map(|(a, b)| (a - b).abs())
                        .fold(0.0, f64::max)
                })
                .fold(0.0, f64::max);
            if size < 1e-6 {
                break;
            }
            let worst = simplex[n].clone();
            let mut centroid = vec![0.0; n];
            for (x, _) in &simplex[..n] {
                for (c, v) in centroid.iter_mut().zip(x) {
                    *c += v / n as f64;
                }
            }
            let reflected = at(&centroid, &worst.0, -1.0);
            let fr = self.eval(&reflected);
            if fr < simplex[0].1 {
                let expanded = at(&centroid, &worst.0, -2.0);
                let fe = self.eval(&expanded);
                simplex[n] = if fe < fr {
                    (expanded, fe)
                } else {
                    (reflected, fr)
                };
                continue;
            }
            if fr < simplex[n - 1].1 {
                simplex[n] = (reflected, fr);
                continue;
            }
            let (contracted, fc) = if fr < worst.1 {
                let c = at(&centroid, &reflected, 0.5);
                let f = self.eval(&c);
                (c, f)
            } else {
                let c = at(&centroid, &worst.0, 0.5);
                let f = self.eval(&c);
                (c, f)
            };
            if fc < worst.1.min(fr) {
                simplex[n] = (contracted, fc);
                continue;
            }
            let best = simplex[0].0.clone();
            for v in simplex.iter_mut().skip(1) {
                if self.done() {
                    return;
                }
                let x = at(&best, &v.0, 0.5);
                let f = self.eval(&x);
                *v = (x, f);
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
    let began = Instant::now();
    if spec.free.is_empty() {
        return Err(SolveError::NothingFree);
    }
    for (i, f) in spec.free.iter().enumerate() {
        if spec.free[..i].iter().any(|g| g.param == f.param) {
            return Err(SolveError::Repeated(f.param.name()));
        }
    }
    sim.fly_summary(start).map_err(SolveError::Start)?;
    let scaled = |f: &FreeParam, v: f64| {
        if f.hi > f.lo {
            (v - f.lo) / (f.hi - f.lo)
        } else {
            0.0
        }
    };
    let x0: Vec<f64> = spec
        .free
        .iter()
        .map(|f| scaled(f, f.param.get(start)).clamp(0.0, 1.0))
        .collect();
    let steps: Vec<f64> = spec
        .free
        .iter()
        .map(|f| {
            if f.hi > f.lo {
                (f.natural_step() / (f.hi - f.lo)).min(0.5)
            } else {
                0.0
            }
        })
        .collect();
    let mut search = Search {
        sim,
        counter: flights,
        start: *start,
        spec,
        flown: Vec::new(),
        best: None,
    };
    search.nelder_mead(&x0, &steps);
    // Restarts from the best point, with the first steps and then smaller ones, while the goal
    // is not met and flights remain: a collapsed simplex is the usual way Nelder–Mead stalls.
    let mut shrink = 1.0;
    let mut restarts = 0;
    while !search.done() && restarts < 6 {
        let best = search.best.clone().expect("the start was flown").0;
        let before = search.flown.len();
        let s: Vec<f64> = steps.iter().map(|v| v * shrink).collect();
        search.nelder_mead(&best, &s);
        if search.flown.len() == before {
            break;
        }
        shrink *= 0.5;
        restarts += 1;
    }
    let (x, score_best, found) = search.best.clone().expect("the start was flown");
    let throw = search.throw_at(&x);
    let summary = sim
        .fly_summary(&throw)
        .expect("the best throw was flown once already");
    let pressed = spec
        .free
        .iter()
        .zip(&x)
        .filter(|(f, _)| f.hi > f.lo)
        .filter_map(|(f, &u)| {
            let side = if u <= 1e-9 {
                Side::Low
            } else if u >= 1.0 - 1e-9 {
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
    Ok(Solution {
        start: *start,
        throw,
        summary,
        found,
        score: score_best,
        flights: search.flown.len(),
        elapsed: began.elapsed(),
        pressed,
    })
}
