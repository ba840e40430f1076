//! The work the screen needs: flights, the one-step preview, searches, maps and the share of
//! returning throws as [`Job`]s, the pool their batches run on, and the model's scheduling
//! ([`App::next_job`] hands them out, [`App::accept`] takes their results).

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::design::{Design, Param, Tuning};
use crate::sim::batch::{
    self, BatchError, Control, Forgiveness, MapSpec, ReturnMap, ScatterStats, Shard,
};
use crate::sim::events;
use crate::sim::solve::{FreeParam, Goal, Solution, SolveSpec, score_with};
use crate::sim::{Flight, FlightSummary, SimConfig, SimError, Simulator};
use crate::throw::{Throw, ThrowParam};

use super::super::catch_map::{CatchMap, MapKey};
use super::super::sliders::SliderSpec;
use super::App;
pub use super::overlay::FoundTuning;
use super::overlay::{Found, Overlay};
use super::preview::{BestStep, Preview, PreviewKey, StepOutcome, THROWER_CONTROLS};
use super::slots::{Awaited, Out, Slot};
use super::state::{Panel, State};
use super::status::StatusKind;

/// Scattered throws behind the flight box's "comes back in P% of throws": `simulate --scatter`'s
/// default count (with its spread, seed and 5 m), so the UI and the command give the same share.
pub const FORGIVENESS_THROWS: usize = crate::sim::batch::DEFAULT_SCATTER_THROWS;

/// How the flight box's share of returning throws is drawn and judged.
pub fn forgiveness_spec() -> Forgiveness {
    Forgiveness {
        throws: FORGIVENESS_THROWS,
        ..Forgiveness::default()
    }
}

/// What a summary of a preview stopped early says (the preview is asked for again).
const CANCELLED: &str = "cancelled";

/// A simulator for one boomerang and settings, or why there can be none.
pub type SharedSimulator = Arc<Result<Simulator, SimError>>;

/// A flight wanted by the screen.
#[derive(Debug, Clone)]
pub struct FlightJob {
    /// The boomerang and the settings, ready to fly.
    pub simulator: SharedSimulator,
    /// The throw.
    pub throw: Throw,
}

impl FlightJob {
    /// Flies it: the flight, or the library's message for why it cannot be flown.
    pub fn fly(&self) -> Result<Flight, String> {
        match &*self.simulator {
            Ok(sim) => sim.fly(&self.throw).map_err(|e| e.to_string()),
            Err(e) => Err(e.to_string()),
        }
    }

    /// Flies it for its summary only.
    pub fn fly_summary(&self) -> Result<FlightSummary, String> {
        match &*self.simulator {
            Ok(sim) => sim.fly_summary(&self.throw).map_err(|e| e.to_string()),
            Err(e) => Err(e.to_string()),
        }
    }
}

/// A tuning search to run.
#[derive(Debug, Clone)]
pub struct TuningSearch {
    /// The untuned design.
    pub design: Arc<Design>,
    /// The tuning on screen, where the search starts.
    pub tuning: Tuning,
    /// The settings.
    pub config: SimConfig,
    /// The free values, as the rows name them (`all.twist`, `lift.dihedral`).
    pub free: Vec<Param>,
}

/// A search for the throw that is caught at the thrower's feet.
#[derive(Debug, Clone)]
pub struct SearchJob {
    /// The boomerang and the settings.
    pub simulator: SharedSimulator,
    /// The throw to start from.
    pub start: Throw,
    /// The free sliders and their steps: the found values are put on these.
    pub grid: Vec<(ThrowParam, SliderSpec)>,
    /// What to search.
    pub spec: SolveSpec,
    /// Flights flown so far, read by the UI while the search runs.
    pub progress: Arc<std::sync::atomic::AtomicUsize>,
    /// The Tuning tab's search: the tuning values free, the throw held (`None`: a throw search).
    pub tuning: Option<TuningSearch>,
}

/// What a job is for.
#[derive(Debug, Clone, PartialEq)]
pub enum JobKind {
    /// The flight on screen.
    Main,
    /// The one-step preview: flights down and up (either may be absent, at a slider's end).
    Preview {
        /// What the preview is for.
        key: Box<PreviewKey>,
        /// The slider's value after the step down and up.
        values: [Option<f64>; 2],
        /// The summaries' steps: (parameter, −1 or +1), for the best step.
        steps: Vec<(Param, i32)>,
    },
    /// The search (`f`).
    Search {
        /// The free sliders.
        free: Vec<ThrowParam>,
    },
    /// A catch map (coarse or refined), flown by `sim::batch::compute_map`.
    Map {
        /// What it is a map of.
        key: Box<MapKey>,
    },
    /// The share of scattered throws that come back, for the flight box.
    Forgiveness {
        /// The state it is for.
        state: Box<State>,
    },
}

/// Work of the library's batches (`sim::batch`), flown on a one-thread rayon pool of its own.
#[derive(Debug, Clone)]
pub enum BatchTask {
    /// A catch map.
    Map {
        /// The untuned design.
        design: Arc<Design>,
        /// The tuning the map starts from.
        tuning: Tuning,
        /// The throw the map starts from.
        throw: Throw,
        /// The settings.
        config: SimConfig,
        /// The axes (what each cell shows is the catch).
        spec: Box<MapSpec>,
        /// The cells flown so far (the Map tab's title counts them).
        done: Arc<std::sync::atomic::AtomicUsize>,
    },
    /// "comes back in P% of throws".
    Forgiveness {
        /// The boomerang and the settings.
        simulator: SharedSimulator,
        /// The throw scattered around.
        throw: Throw,
        /// How.
        spec: Forgiveness,
    },
}

/// What a batch gave.
#[derive(Debug, Clone)]
pub enum BatchOutcome {
    /// The map, or why there is none (cancelled included).
    Map(Result<ReturnMap, BatchError>),
    /// The share, or why there is none (cancelled included).
    Forgiveness(Result<ScatterStats, BatchError>),
}

impl BatchTask {
    /// Runs it on the batch pool, stopping early once `cancel` is set.
    pub(super) fn run(&self, cancel: &AtomicBool) -> BatchOutcome {
        let control = Control {
            cancel: Some(cancel),
            done: None,
        };
        batch_pool().install(|| match self {
            BatchTask::Map {
                design,
                tuning,
                throw,
                config,
                spec,
                done,
            } => BatchOutcome::Map(batch::compute_map(
                design,
                tuning,
                throw,
                config,
                spec,
                Shard::default(),
                &Control {
                    done: Some(done),
                    ..control
                },
            )),
            BatchTask::Forgiveness {
                simulator,
                throw,
                spec,
            } => BatchOutcome::Forgiveness(match &**simulator {
                Ok(sim) => batch::forgiveness(sim, throw, spec, &control),
                Err(e) => Err(BatchError::Sim(e.clone())),
            }),
        })
    }
}

/// The pool the UI's batches run on: one thread, so that a map or a scatter takes one core and
/// leaves the other to the screen's flights (rayon's global pool would take them all).
fn batch_pool() -> &'static rayon::ThreadPool {
    static POOL: std::sync::OnceLock<rayon::ThreadPool> = std::sync::OnceLock::new();
    POOL.get_or_init(|| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .thread_name(|_| "boomsim-batch".to_string())
            .build()
            .expect("a one-thread pool starts")
    })
}

/// Flights to simulate for the screen, and what they are for.
#[derive(Debug, Clone)]
pub struct Job {
    /// Which job this is (results of superseded jobs are dropped).
    pub id: u64,
    /// What it is for.
    pub kind: JobKind,
    /// The flights (for a preview: down and up, `None` at a slider's end).
    pub flights: Vec<Option<FlightJob>>,
    /// Flights flown for their summaries only (the best-step candidates).
    pub summaries: Vec<FlightJob>,
    /// A search, if the job is one.
    pub search: Option<SearchJob>,
    /// A batch of the library, if the job is one.
    pub batch: Option<BatchTask>,
    /// Set to stop the job early: its state was left behind, or (on a shared thread) a job that
    /// goes first is waiting. Only batches look at it.
    pub cancel: Option<Arc<AtomicBool>>,
}

/// A job's flights, or each one's error.
#[derive(Debug, Clone)]
pub struct JobResult {
    /// The job's id.
    pub id: u64,
    /// What it was for.
    pub kind: JobKind,
    /// One per flight of the job.
    pub flights: Vec<Option<Result<Flight, String>>>,
    /// One per summary-only flight of the job.
    pub summaries: Vec<Result<FlightSummary, String>>,
    /// The search's answer, if the job was one.
    pub solution: Option<Result<Solution, String>>,
    /// The found throw's whole flight (a search only), drawn in the field while it is offered.
    pub found_flight: Option<Flight>,
    /// A tuning search's tuning (the Tuning tab's `f`), if the job was one that found any.
    pub found_tuning: Option<FoundTuning>,
    /// The batch's answer, if the job was one.
    pub batch: Option<BatchOutcome>,
}

/// The found throw with its free values on their sliders' fine steps, so that the screen, a
/// value typed from it and the saved file all fly the same throw; flown again for its summary
/// (the search's own best may sit between two steps; that one flight is not counted as the
/// search's). It is judged again as the search judges: met only if caught within the tolerance
/// (goal catch) or scoring (an event), its event score that of the throw on the steps.
fn on_slider_steps(
    sim: &Simulator,
    mut solution: Solution,
    grid: &[(ThrowParam, SliderSpec)],
    spec: &SolveSpec,
) -> Solution {
    let mut throw = solution.throw;
    for (p, spec) in grid {
        let on_step = spec.at_value(p.get(&throw));
        p.set(&mut throw, on_step);
    }
    if throw != solution.throw
        && let Ok(summary) = sim.fly_summary(&throw)
    {
        let (cost, met) = score_with(&spec.goal, &summary, &spec.event_options);
        solution.found = met && (spec.goal != Goal::Catch || cost <= spec.tolerance_m);
        solution.score = cost;
        if let Goal::Event { event } = spec.goal {
            solution.event = Some(events::score_event(event, &summary, &spec.event_options));
        }
        solution.throw = throw;
        solution.summary = summary;
    }
    solution
}

impl Job {
    /// Flies the job's flights (the part that may take long; it touches nothing but its input).
    pub fn run(self) -> JobResult {
        if let Some(s) = &self.search
            && let Some(t) = &s.tuning
        {
            let (solution, found_tuning, found_flight) = t.run(s);
            return JobResult {
                id: self.id,
                kind: self.kind,
                flights: Vec::new(),
                summaries: Vec::new(),
                solution: Some(solution),
                found_flight,
                found_tuning,
                batch: None,
            };
        }
        let search_simulator = self.search.as_ref().map(|s| Arc::clone(&s.simulator));
        let solution = self.search.map(|s| match &*s.simulator {
            Ok(sim) => crate::sim::solve::solve_counting(sim, &s.start, &s.spec, &s.progress)
                .map(|found| on_slider_steps(sim, found, &s.grid, &s.spec))
                .map_err(|e| e.to_string()),
            Err(e) => Err(e.to_string()),
        });
        let found_flight = match (&solution, search_simulator.as_deref()) {
            (Some(Ok(found)), Some(Ok(sim))) => sim.fly(&found.throw).ok(),
            _ => None,
        };
        let never = AtomicBool::new(false);
        let batch = self
            .batch
            .map(|b| b.run(self.cancel.as_deref().unwrap_or(&never)));
        JobResult {
            id: self.id,
            kind: self.kind,
            flights: self
                .flights
                .into_iter()
                .map(|f| f.map(|f| f.fly()))
                .collect(),
            // A preview's candidates stop once its stop flag is set.
            summaries: self
                .summaries
                .iter()
                .map(|f| match &self.cancel {
                    Some(c) if c.load(Ordering::Relaxed) => Err(CANCELLED.to_string()),
                    _ => f.fly_summary(),
                })
                .collect(),
            solution,
            found_flight,
            found_tuning: None,
            batch,
        }
    }

    /// A job of flights only.
    fn flights(id: u64, kind: JobKind, flights: Vec<Option<FlightJob>>) -> Job {
        Job {
            id,
            kind,
            flights,
            summaries: Vec::new(),
            search: None,
            batch: None,
            cancel: None,
        }
    }
}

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
                Panel::Throw | Panel::Map => self.throw_row,
                Panel::Tuning => self.tuning_row,
            },
            arm: self.arm,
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
