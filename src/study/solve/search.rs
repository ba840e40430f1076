//! The search itself: the Halton cover in rounds, the refinements from its best points, the
//! points flown and the best so far.

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

use rayon::prelude::*;

use super::score::{FAILED, score_with};
use super::space::Space;
use super::spec::{FreeParam, Goal, Pressed, Side, Solution, SolveError, SolveSpec};
use crate::sim::{FlightSummary, SimError};
use crate::study::batch;
use crate::study::events;
use crate::throw::{Throw, ThrowParam};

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

pub(super) struct Search<'a> {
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
    pub(super) flown: Vec<Flown>,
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

    pub(super) fn done(&self) -> bool {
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
    pub(super) fn eval(&mut self, x: &[f64]) -> f64 {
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
    use crate::study::solve::scaled;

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
