//! The work the screen needs: flights, the one-step preview, searches, maps and the share of
//! returning throws as [`Job`]s, what they give back ([`JobResult`]), and the pool their batches
//! run on. A job touches nothing but its input; the model's scheduling (`schedule`) hands them
//! out and takes their results.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::design::{Adjustments, Design, Param};
use crate::sim::{Flight, FlightSummary, SimConfig, SimError, Simulator};
use crate::study::batch::{
    self, BatchError, Control, Forgiveness, MapSpec, ReturnMap, ScatterStats, Shard,
};
use crate::study::events;
use crate::study::solve::{Goal, Solution, SolveSpec, score_with};
use crate::throw::{Throw, ThrowParam};

use super::super::catch_map::MapKey;
use super::super::sliders::SliderSpec;
pub use super::overlay::FoundTuning;
use super::preview::PreviewKey;
use super::state::State;

/// Scattered throws behind the flight box's "comes back in P% of throws": `simulate --scatter`'s
/// default count (with its spread, seed and 5 m), so the UI and the command give the same share.
pub const FORGIVENESS_THROWS: usize = crate::study::batch::DEFAULT_SCATTER_THROWS;

/// How the flight box's share of returning throws is drawn and judged.
pub fn forgiveness_spec() -> Forgiveness {
    Forgiveness {
        throws: FORGIVENESS_THROWS,
        ..Forgiveness::default()
    }
}

/// What a summary of a preview stopped early says (the preview is asked for again).
pub(super) const CANCELLED: &str = "cancelled";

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
    pub tuning: Adjustments,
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
    /// A catch map (coarse or refined), flown by `study::batch::compute_map`.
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

/// Work of the library's batches (`study::batch`), flown on a one-thread rayon pool of its own.
#[derive(Debug, Clone)]
pub enum BatchTask {
    /// A catch map.
    Map {
        /// The untuned design.
        design: Arc<Design>,
        /// The tuning the map starts from.
        tuning: Adjustments,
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
            Ok(sim) => crate::study::solve::solve_counting(sim, &s.start, &s.spec, &s.progress)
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
    pub(super) fn flights(id: u64, kind: JobKind, flights: Vec<Option<FlightJob>>) -> Job {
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
