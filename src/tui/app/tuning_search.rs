//! The Tuning tab's `f`: which twist and dihedral bring the boomerang back at this throw?
//!
//! The search is `boomsim solve --free`'s over the design ([`crate::study::solve_design`]): every
//! arm's twist and dihedral, each arm its own value (whichever arm the rows show), the throw
//! held, for the goal of the Throw tab's `f` (a catch at the thrower's feet, or the chosen
//! event's best score). It starts from the boomerang on screen (the tuning so far applied) and
//! searches changes to it, each kept inside the adjustment's range for every arm. The found
//! values are put on a hundredth of their unit (the precision the rows then show: the return
//! changes sharply with twist, so a tenth of a degree can turn a catch into a miss), flown
//! again there and judged again as the search judges, so that the screen, a typed value and the
//! saved files fly the same boomerang. It runs on the search thread like the throw search: keys
//! and the screen's flights keep working, Esc cancels, the status line counts its flights.

use std::sync::Arc;

use crate::design::{Adjustments, Param, TuningParam};
use crate::sim::{Flight, Simulator};
use crate::study::solve::{Goal, Solution, SolveSpec, score_with};
use crate::study::solve_design::{DesignFree, solve_design};

pub use super::jobs::TuningSearch;
use super::jobs::{Job, JobKind, SearchJob};
use super::model::App;
pub use super::overlay::FoundTuning;
use super::overlay::{Found, Overlay};
use super::status::StatusKind;

/// The tuning values the Tuning tab's `f` frees: what a maker bends.
pub const SEARCHED: [TuningParam; 2] = [TuningParam::Twist, TuningParam::Dihedral];

/// `v` on a hundredth of its unit (read back from its decimals, so that a file writes `1.77`).
fn on_hundredths(v: f64) -> f64 {
    let on = (v * 100.0).round() / 100.0;
    format!("{on:.2}").parse().unwrap_or(on)
}

impl TuningSearch {
    /// The bounds of a change to `p` that keep every arm it moves inside the adjustment's range.
    fn change_bounds(&self, p: Param) -> (f64, f64) {
        let (value, arms): (TuningParam, Vec<usize>) = match p {
            Param::Arm { arm, value } => (value, vec![arm]),
            Param::AllArms(value) => (value, (0..self.tuning.arms.len()).collect()),
            _ => return (0.0, 0.0),
        };
        let l = value.limits();
        let now: Vec<f64> = arms
            .iter()
            .filter_map(|&a| self.tuning.arms.get(a).map(|t| value.get(t)))
            .collect();
        let lowest = now.iter().copied().fold(f64::INFINITY, f64::min);
        let highest = now.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if !lowest.is_finite() {
            return (l.min, l.max);
        }
        ((l.min - lowest).max(l.min), (l.max - highest).min(l.max))
    }

    /// Runs the search: the solution in the search's words (its return the found tuning's, on
    /// the rows' precision), the tuning found, and its flight.
    pub fn run(
        &self,
        job: &SearchJob,
    ) -> (
        Result<Solution, String>,
        Option<FoundTuning>,
        Option<Flight>,
    ) {
        let design = &*self.design;
        // The boomerang on screen is the design the search changes.
        let base = match design.adjusted(&self.tuning) {
            Ok(d) => d,
            Err(e) => return (Err(e.to_string()), None, None),
        };
        let free: Result<Vec<DesignFree>, String> = self
            .free
            .iter()
            .map(|&p| {
                let (lo, hi) = self.change_bounds(p);
                DesignFree::bounded(p, lo, hi, &base)
            })
            .collect();
        let free = match free {
            Ok(f) => f,
            Err(e) => return (Err(e), None, None),
        };
        let found = match solve_design(
            &base,
            &job.start,
            &self.config,
            &free,
            &job.spec,
            &job.progress,
            None,
        ) {
            Ok(f) => f,
            Err(e) => return (Err(e.to_string()), None, None),
        };
        let mut tuning = self.tuning.clone();
        let mut values = Vec::new();
        let mut throw = job.start;
        for (p, from, to) in &found.values {
            let start = p.get(design, &job.start, &self.tuning);
            let value = on_hundredths(start + (to - from));
            p.set(design, &mut throw, &mut tuning, value);
            values.push((*p, start, p.get(design, &job.start, &tuning)));
        }
        let mut solution = found.solution;
        solution.throw = job.start;
        let tuned = match design.adjusted(&tuning) {
            Ok(d) => d,
            Err(e) => return (Err(e.to_string()), None, None),
        };
        let flown =
            Simulator::new(&tuned.boomerang(), &self.config).and_then(|sim| sim.fly(&job.start));
        let flight = match flown {
            Ok(f) => f,
            Err(e) => return (Err(e.to_string()), None, None),
        };
        // Judged again where the rows put it, as the search judges.
        let spec = &job.spec;
        let (cost, met) = score_with(&spec.goal, &flight.summary, &spec.event_options);
        solution.found = met && (spec.goal != Goal::Catch || cost <= spec.tolerance_m);
        solution.score = cost;
        if let Goal::Event { event } = spec.goal {
            solution.event = Some(crate::study::events::score_event(
                event,
                &flight.summary,
                &spec.event_options,
            ));
        }
        solution.summary = flight.summary;
        (
            Ok(solution),
            Some(FoundTuning { tuning, values }),
            Some(flight),
        )
    }
}

impl App {
    /// The values the Tuning tab's `f` frees: every arm's twist and dihedral, each arm its
    /// own value ("find me a tuning"), whichever arm the rows show.
    pub fn tuning_search_free(&self) -> Vec<Param> {
        (0..self.design.arms.len())
            .flat_map(|arm| SEARCHED.map(|value| Param::Arm { arm, value }))
            .collect()
    }

    /// The free values in words, for the status line: `every arm's twist and dihedral free
    /// (6 values, each arm its own)`.
    pub fn tuning_search_words(&self) -> String {
        let n = self.tuning_search_free().len();
        if self.design.arms.len() == 1 {
            return "the arm's twist and dihedral free".to_string();
        }
        format!("every arm's twist and dihedral free ({n} values, each arm its own)")
    }

    /// The Tuning tab's search job (`id` already noted as awaited).
    pub(super) fn tuning_search_job(&mut self, id: u64) -> Job {
        let spec = SolveSpec {
            free: Vec::new(),
            ..SolveSpec::new(self.goal())
        };
        Job {
            id,
            kind: JobKind::Search { free: Vec::new() },
            flights: Vec::new(),
            summaries: Vec::new(),
            search: Some(SearchJob {
                simulator: Arc::clone(&self.simulator.0),
                start: self.throw,
                grid: Vec::new(),
                spec,
                progress: Arc::clone(&self.search_progress),
                tuning: Some(TuningSearch {
                    design: Arc::new(self.design.clone()),
                    tuning: self.tuning.clone(),
                    config: self.config,
                    free: self.tuning_search_free(),
                }),
            }),
            batch: None,
            cancel: None,
        }
    }

    /// Takes a tuning search's answer: offered (Enter takes it) unless the throw or the
    /// tuning changed meanwhile, or it is the tuning on screen already.
    pub(super) fn accept_tuning_search(
        &mut self,
        start: crate::throw::Throw,
        start_tuning: Adjustments,
        solution: Option<Result<Solution, String>>,
        found: FoundTuning,
        flight: Option<Flight>,
    ) {
        let solution = match solution {
            Some(Ok(s)) => s,
            Some(Err(e)) => {
                self.status = format!("no search: {e}");
                self.status_kind = StatusKind::Error;
                return;
            }
            None => return,
        };
        if start != self.throw || start_tuning != self.tuning {
            self.info("the throw or the tuning changed during the search: f searches again".into());
            return;
        }
        let verdict = crate::present::verdict_in_flights(&solution);
        if found.tuning == self.tuning {
            self.info(format!("{verdict}: the tuning on screen already"));
            return;
        }
        self.info(format!(
            "{verdict} ({} ms): Enter takes it, Esc discards it",
            solution.elapsed.as_millis()
        ));
        self.overlay = Overlay::Found(Box::new(Found {
            solution,
            free: Vec::new(),
            flight,
            tuning: Some(found),
        }));
    }
}
