//! The model's scheduling of the screen's work: [`App::next_job`] hands out the [`Job`] the
//! screen needs next (the flight of the current state first, then a search asked for, then the
//! one-step preview, a map and the share of returning throws), [`App::accept`] takes a result
//! (dropped if its state was left behind), and [`App::settle`] flies in place what the state
//! needs (as the tests do).

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use crate::design::Param;
use crate::sim::Simulator;
use crate::study::batch::{BatchError, ScatterStats};
use crate::study::solve::{FreeParam, SolveSpec};
use crate::throw::ThrowParam;

use super::super::catch_map::CatchMap;
use super::jobs::{
    BatchOutcome, BatchTask, CANCELLED, FlightJob, Job, JobKind, JobResult, SearchJob,
    forgiveness_spec,
};
use super::model::App;
use super::other_model::OtherModel;
use super::overlay::{Found, Overlay};
use super::preview::{BestStep, Preview, PreviewKey, StepOutcome, THROWER_CONTROLS};
use super::slots::{Awaited, Out, Slot};
use super::state::{Panel, State};
use super::status::StatusKind;

impl App {
    /// The next flights the screen needs, if any: the flight of the current state first, then,
    /// when that is on screen, the one-step preview of the selected slider. Each job is handed
    /// out once; a newer one supersedes it.
    pub fn next_job(&mut self) -> Option<Job> {
        if self.boomerang_stale {
            self.boomerang = Arc::new(self.tuned_design().boomerang());
            self.boomerang_stale = false;
            self.flight_stale = true;
            self.simulator = (
                Arc::new(Simulator::new(&self.boomerang, &self.config)),
                self.config,
            );
        }
        if self.simulator.1 != self.config {
            self.simulator = (
                Arc::new(Simulator::new(&self.boomerang, &self.config)),
                self.config,
            );
            self.flight_stale = true;
        }
        self.cancel_left_behind();
        if self.flight_stale {
            self.flight_stale = false;
            // A preview out for the old state is of no use any more.
            self.jobs.forget(Slot::Preview);
            let id = self.jobs.new_id();
            self.jobs
                .put(Slot::Main, id, None, Awaited::Main(self.state()));
            return Some(Job::flights(
                id,
                JobKind::Main,
                vec![Some(FlightJob {
                    simulator: Arc::clone(&self.simulator.0),
                    throw: self.throw,
                })],
            ));
        }
        if self.search_wanted && !self.jobs.is_out(Slot::Main) {
            self.search_wanted = false;
            let id = self.jobs.new_id();
            let awaited = Awaited::Search {
                throw: self.throw,
                tuning: self.tuning.clone(),
            };
            self.jobs.put(Slot::Search, id, None, awaited);
            self.search_progress
                .store(0, std::sync::atomic::Ordering::Relaxed);
            if self.panel == Panel::Tuning {
                return Some(self.tuning_search_job(id));
            }
            let free: Vec<ThrowParam> = SolveSpec::DEFAULT_FREE.to_vec();
            let mut spec = SolveSpec::new(self.goal());
            // Inside the sliders' ranges, so that the found throw is one the sliders can show.
            spec.free = free
                .iter()
                .map(|&p| {
                    let s = self.throw_spec(p);
                    FreeParam::bounded(p, s.min, s.max).unwrap_or(FreeParam::full_range(p))
                })
                .collect();
            let grid = free.iter().map(|&p| (p, self.throw_spec(p))).collect();
            return Some(Job {
                id,
                kind: JobKind::Search { free },
                flights: Vec::new(),
                summaries: Vec::new(),
                search: Some(SearchJob {
                    simulator: Arc::clone(&self.simulator.0),
                    start: self.throw,
                    grid,
                    spec,
                    progress: Arc::clone(&self.search_progress),
                    tuning: None,
                }),
                batch: None,
                cancel: None,
            });
        }
        if self.jobs.is_out(Slot::Main)
            || self.jobs.is_out(Slot::Preview)
            || self.preview().is_some()
        {
            return self.map_job().or_else(|| self.forgiveness_job());
        }
        let key = self.preview_key();
        let mut values = [None, None];
        let mut flights = vec![None, None];
        for (i, steps) in [-1, 1].into_iter().enumerate() {
            if let Some((value, flight)) = self.step_flight(steps) {
                values[i] = Some(value);
                flights[i] = Some(flight);
            }
        }
        // The best step's candidates: on the Tuning tab every tuning value one fine step each
        // way with the throw held, elsewhere every slider the thrower controls.
        let (steps, summaries) = match self.panel {
            Panel::Tuning => self.tuning_step_candidates(),
            Panel::Throw | Panel::Map => self.throw_step_candidates(),
        };
        let id = self.jobs.new_id();
        // A flight of the screen handed to the worker while the preview runs stops it (its
        // state is left behind), so that a key is never kept waiting behind the candidates.
        let cancel = Arc::new(AtomicBool::new(false));
        self.jobs.put(
            Slot::Preview,
            id,
            Some(Arc::clone(&cancel)),
            Awaited::Preview,
        );
        Some(Job {
            id,
            kind: JobKind::Preview {
                key: Box::new(key),
                values,
                steps,
            },
            flights,
            summaries,
            search: None,
            batch: None,
            cancel: Some(cancel),
        })
    }

    /// Every slider the thrower controls ([`THROWER_CONTROLS`]) one fine step each way: the
    /// best step's candidates on the Throw and Map tabs.
    fn throw_step_candidates(&self) -> (Vec<(Param, i32)>, Vec<FlightJob>) {
        let mut steps = Vec::new();
        let mut summaries = Vec::new();
        for p in THROWER_CONTROLS {
            for dir in [-1, 1] {
                let old = p.get(&self.throw);
                let value = self.throw_spec(p).step(old, dir, false);
                if value == old {
                    continue;
                }
                let mut throw = self.throw;
                p.set(&mut throw, value);
                steps.push((Param::Throw(p), dir));
                summaries.push(FlightJob {
                    simulator: Arc::clone(&self.simulator.0),
                    throw,
                });
            }
        }
        (steps, summaries)
    }

    /// Takes a job's result. A result for a state left behind is dropped (a newer job is out).
    pub fn accept(&mut self, result: JobResult) {
        match result.kind {
            JobKind::Main => {
                let Some(out) = self.jobs.take(Slot::Main, result.id) else {
                    return;
                };
                self.simulations += 1;
                let state = match out.awaited {
                    Awaited::Main(state) => Some(state),
                    _ => None,
                };
                // The other model's flight of this throw stays, after `m` (or its undo).
                let switched = self.keep_other_model(state.as_ref());
                self.flight = result
                    .flights
                    .into_iter()
                    .next()
                    .flatten()
                    .unwrap_or_else(|| Err("no flight".to_string()));
                self.flight_state = state;
                let after = self.flight().map(|f| f.summary);
                if let (Some(change), Some(before)) =
                    (self.change.take(), self.summary_before.take())
                {
                    self.status = switched
                        .then(|| self.model_switch_status(&change))
                        .flatten()
                        .unwrap_or_else(|| {
                            format!(
                                "{change}: {}",
                                crate::present::effect_words(before.as_ref(), after.as_ref())
                            )
                        });
                    self.status_kind = StatusKind::Info;
                }
                if self.flight.is_err() {
                    self.status = "this throw cannot be flown (why: where the plots go); \
                                   u undoes the last change"
                        .to_string();
                    self.status_kind = StatusKind::Error;
                }
            }
            JobKind::Search { free } => {
                let Some(Out {
                    awaited:
                        Awaited::Search {
                            throw: start,
                            tuning: start_tuning,
                        },
                    ..
                }) = self.jobs.take(Slot::Search, result.id)
                else {
                    return;
                };
                if let Some(found) = result.found_tuning {
                    self.accept_tuning_search(
                        start,
                        start_tuning,
                        result.solution,
                        found,
                        result.found_flight,
                    );
                    return;
                }
                match result.solution {
                    Some(Ok(solution)) => {
                        if start != self.throw {
                            self.info(
                                "the throw changed during the search: f searches again".into(),
                            );
                        } else if solution.throw == self.throw {
                            self.info(format!(
                                "{}: the throw on screen already",
                                crate::present::verdict_in_flights(&solution)
                            ));
                        } else {
                            self.info(format!(
                                "{} ({} ms): Enter takes it, Esc discards it",
                                crate::present::verdict_in_flights(&solution),
                                solution.elapsed.as_millis()
                            ));
                            self.overlay = Overlay::Found(Box::new(Found {
                                solution,
                                free,
                                flight: result.found_flight,
                                tuning: None,
                            }));
                        }
                    }
                    Some(Err(e)) => {
                        self.status = format!("no search: {e}");
                        self.status_kind = StatusKind::Error;
                    }
                    None => {}
                }
            }
            JobKind::Map { key } => {
                if self.jobs.take(Slot::Map, result.id).is_none() {
                    return;
                }
                let Some(BatchOutcome::Map(out)) = result.batch else {
                    return;
                };
                let (axes, cells) = match out {
                    Ok(map) => (
                        [map.spec.x, map.spec.y],
                        map.cells
                            .into_iter()
                            .map(|c| {
                                c.flight
                                    .map(|f| f.summary.outcome)
                                    .map_err(|e| e.to_string())
                            })
                            .collect(),
                    ),
                    // Cut short (left behind, or a search went first): asked for again.
                    Err(BatchError::Cancelled { .. }) => return,
                    // The settings refused for the whole map: every cell says why.
                    Err(e) => {
                        let axes = [key.axes[0], key.axes[1]];
                        let n = axes[0].count * axes[1].count;
                        (axes, vec![Err(e.to_string()); n])
                    }
                };
                self.map_tab.keep(CatchMap {
                    key: *key,
                    axes,
                    cells,
                });
            }
            JobKind::Forgiveness { state } => {
                if self.jobs.take(Slot::Forgiveness, result.id).is_none() {
                    return;
                }
                match result.batch {
                    Some(BatchOutcome::Forgiveness(Err(BatchError::Cancelled { .. }))) | None => {}
                    Some(BatchOutcome::Forgiveness(out)) => {
                        self.forgiveness = Some((*state, out.map_err(|e| e.to_string())));
                    }
                    Some(BatchOutcome::Map(_)) => {}
                }
            }
            JobKind::Preview { key, values, steps } => {
                if self.jobs.take(Slot::Preview, result.id).is_none() {
                    return;
                }
                // Stopped before its end: asked for again.
                if result
                    .summaries
                    .iter()
                    .any(|s| matches!(s, Err(e) if e == CANCELLED))
                {
                    return;
                }
                let now = self.flight().map(|f| f.summary.outcome);
                let mut best: Option<BestStep> = None;
                for ((param, dir), summary) in steps.iter().zip(&result.summaries) {
                    let Ok(summary) = summary else { continue };
                    let outcome = summary.outcome;
                    if best.is_none_or(|b| outcome.is_better_than(&b.outcome)) {
                        best = Some(BestStep {
                            param: *param,
                            steps: *dir,
                            size: self.axis_spec(*param).fine,
                            outcome,
                            better: now.is_none_or(|n| outcome.is_better_than(&n)),
                        });
                    }
                }
                let outcome = |i: usize| -> Option<StepOutcome> {
                    let value = values[i]?;
                    let flight = result.flights.get(i).cloned().flatten()?;
                    Some(StepOutcome {
                        value,
                        outcome: flight.ok().map(|f| f.summary.outcome),
                    })
                };
                let preview = Preview {
                    down: outcome(0),
                    up: outcome(1),
                    best,
                };
                self.preview = Some((*key, preview));
            }
        }
    }

    /// Takes the flight of the job just accepted, of `state`: when it is the other model's
    /// flight of the same throw and tuning as the one on screen, that one is kept as the
    /// other model's ([`OtherModel::kept`]). Returns whether the model was switched.
    fn keep_other_model(&mut self, state: Option<&State>) -> bool {
        let (Some(new), Some(old), Ok(flight)) = (state, &self.flight_state, &self.flight) else {
            return false;
        };
        self.other_model = OtherModel::kept(new, old, flight);
        self.other_model.is_some()
    }

    /// The status line after a switch of model: the new return, what the other model said, and
    /// why they differ.
    fn model_switch_status(&self, change: &str) -> Option<String> {
        let other = self.other_model()?;
        let now = self.flight()?;
        Some(other.switch_words(change, now, self.design.arms.len()))
    }

    /// Whether a job is out (the screen shows the state before it).
    pub fn busy(&self) -> bool {
        self.jobs.is_out(Slot::Main)
    }

    /// While a search runs, puts how many flights it has flown into the status line
    /// ("searching… 40 flights"); whether the status line changed.
    pub fn show_search_progress(&mut self) -> bool {
        if !self.searching() {
            return false;
        }
        let n = self
            .search_progress
            .load(std::sync::atomic::Ordering::Relaxed);
        let status = format!("searching… {n} flights (Esc cancels)");
        if self.status == status {
            return false;
        }
        self.status = status;
        self.status_kind = StatusKind::Info;
        true
    }

    /// Whether a search is asked for or running.
    pub fn searching(&self) -> bool {
        self.search_wanted || self.jobs.is_out(Slot::Search)
    }

    /// Flies, here and now, whatever the current state needs on screen (not the preview).
    pub fn settle(&mut self) {
        while self.flight_stale || self.boomerang_stale || self.jobs.is_out(Slot::Main) {
            if self.jobs.is_out(Slot::Main) && !self.flight_stale && !self.boomerang_stale {
                // Handed out to someone else: fly it again here.
                self.flight_stale = true;
            }
            match self.next_job() {
                Some(job) => {
                    let result = job.run();
                    self.accept(result);
                }
                None => break,
            }
        }
    }

    /// Stops the map and the forgiveness jobs whose state was left behind (they would still
    /// hold the background thread).
    pub(super) fn cancel_left_behind(&mut self) {
        let state = self.state();
        if let Some(Out {
            awaited: Awaited::Forgiveness(s),
            ..
        }) = self.jobs.get(Slot::Forgiveness)
            && *s != state
        {
            self.jobs.stop(Slot::Forgiveness);
        }
        let key = self.map_key();
        if let Some(Out {
            awaited: Awaited::Map { key: k, .. },
            ..
        }) = self.jobs.get(Slot::Map)
            && Some(k) != key.as_ref()
        {
            self.jobs.stop(Slot::Map);
        }
    }

    /// The forgiveness job the flight box needs next, if any.
    pub(super) fn forgiveness_job(&mut self) -> Option<Job> {
        let state = self.state();
        if self.jobs.is_out(Slot::Forgiveness)
            || self.boomerang_stale
            || self.forgiveness.as_ref().is_some_and(|(s, _)| *s == state)
        {
            return None;
        }
        let id = self.jobs.new_id();
        let cancel = Arc::new(AtomicBool::new(false));
        self.jobs.put(
            Slot::Forgiveness,
            id,
            Some(Arc::clone(&cancel)),
            Awaited::Forgiveness(state.clone()),
        );
        Some(Job {
            id,
            kind: JobKind::Forgiveness {
                state: Box::new(state),
            },
            flights: Vec::new(),
            summaries: Vec::new(),
            search: None,
            batch: Some(BatchTask::Forgiveness {
                simulator: Arc::clone(&self.simulator.0),
                throw: self.throw,
                spec: forgiveness_spec(),
            }),
            cancel: Some(cancel),
        })
    }

    /// The share of scattered throws that come back, for the current state: `None` while it is
    /// computed (the share of a state left behind is never shown as this one's).
    pub fn forgiveness(&self) -> Option<&Result<ScatterStats, String>> {
        let state = self.state();
        self.forgiveness
            .as_ref()
            .filter(|(s, _)| *s == state)
            .map(|(_, f)| f)
    }

    pub(super) fn preview_key(&self) -> PreviewKey {
        PreviewKey {
            panel: self.panel,
            row: match self.panel {
                Panel::Throw | Panel::Map => self.throw_tab.row,
                Panel::Tuning => self.tuning_tab.row,
            },
            arm: self.tuning_tab.arm,
            state: self.state(),
        }
    }

    /// The preview of the selected slider, if it has been computed for the current state.
    pub fn preview(&self) -> Option<Preview> {
        match &self.preview {
            Some((key, p)) if !self.is_stale() && *key == self.preview_key() => Some(*p),
            _ => None,
        }
    }

    /// Computes the preview of the selected slider here and now, unless it is already there.
    /// Returns whether anything new was computed.
    pub fn compute_preview(&mut self) -> bool {
        self.settle();
        if self.preview().is_some() {
            return false;
        }
        self.jobs.forget(Slot::Preview);
        match self.next_job() {
            Some(job) => {
                let result = job.run();
                self.accept(result);
                true
            }
            None => false,
        }
    }

    /// The flight after `steps` fine steps of the selected slider, and the slider's value then;
    /// `None` at the slider's end or on the arm chooser.
    pub(super) fn step_flight(&self, steps: i32) -> Option<(f64, FlightJob)> {
        match self.panel {
            Panel::Throw | Panel::Map => {
                let p = self.selected_param();
                let old = p.get(&self.throw);
                let value = self.throw_spec(p).step(old, steps, false);
                if value == old {
                    return None;
                }
                let mut throw = self.throw;
                p.set(&mut throw, value);
                Some((
                    value,
                    FlightJob {
                        simulator: Arc::clone(&self.simulator.0),
                        throw,
                    },
                ))
            }
            Panel::Tuning => self.tuning_step_flight(self.selected_row_param()?, steps),
        }
    }
}
