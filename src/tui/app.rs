//! The terminal UI's model and its update: the [`App`] state, the [`Message`]s that change it,
//! and [`App::update`], which never touches the terminal or the filesystem.
//!
//! Changing the throw or the tuning only marks the flight stale. The flights themselves are
//! [`Job`]s: [`App::next_job`] hands out the one the screen needs next (the flight of the current
//! state first, then the one-step preview), anything may run it (the event loop's worker thread,
//! or [`App::settle`] in place), and [`App::accept`] takes the result, dropping it if the state
//! has moved on meanwhile. So a long flight never blocks a key, and holding a key down never
//! queues up flights of states already left behind.
//!
//! Every change of the throw, the tuning or the preset is recorded for undo (`u`) and redo
//! (Ctrl-R). Questions (quit with unsaved changes, remove all tuning), the typed-value prompt and
//! the help are [`Overlay`]s; Esc closes them and never quits. Saving and suspending are
//! [`Effect`]s that the event loop performs.

use std::sync::Arc;

use ratatui::layout::Rect;

use crate::design::{Boomerang, Design, Tuning};
use crate::scenario::Scenario;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::sim::batch::{
    self, Axis, AxisParam, BatchError, Control, Forgiveness, MapSpec, MapValue, ReturnMap,
    ScatterStats, Shard,
};
use crate::sim::solve::{FreeParam, Goal, Solution, SolveSpec};
use crate::sim::{Flight, FlightSummary, Model, Preset, Return, SimConfig, SimError, Simulator};
use crate::throw::{Throw, ThrowParam};

use super::catch_map::{self, CatchMap, MapKey};
use super::sliders::{SliderSpec, TuningParam, throw_spec};
use super::view::layout::{ScreenLayout, Target};

/// Which panel the sliders show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// The eight throw parameters.
    Throw,
    /// The per-arm field adjustments.
    Tuning,
    /// The catch map around the throw (the throw sliders beside it).
    Map,
}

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

/// Rows of the tuning panel: the arm chooser, then the four adjustments.
pub const TUNING_ROWS: usize = 1 + TuningParam::ALL.len();

/// A question the UI asks before doing something that loses work.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Question {
    /// Quit although the throw or the tuning is not saved.
    Quit,
    /// Remove the tuning of every arm.
    RemoveTuning,
}

/// The typed-value prompt of a slider.
#[derive(Debug, Clone, PartialEq)]
pub struct Prompt {
    /// What has been typed.
    pub text: String,
    /// What is wrong with the last value entered, if anything.
    pub error: Option<String>,
}

/// What is drawn over the main screen, and takes the keys.
#[derive(Debug, Clone, PartialEq)]
pub enum Overlay {
    /// Nothing: the keys work the sliders.
    None,
    /// The help.
    Help,
    /// A typed value for the selected slider.
    Prompt(Prompt),
    /// A question, answered with y or n.
    Confirm(Question),
    /// The throw the search found: Enter takes it, Esc discards it.
    Found(Box<Found>),
}

/// Something the user asked for.
#[derive(Debug, Clone, PartialEq)]
pub enum Message {
    /// Select the row above.
    SelectPrevious,
    /// Select the row below.
    SelectNext,
    /// Move the selected slider by this many fine steps (or coarse steps).
    Adjust {
        /// Signed number of steps.
        steps: i32,
        /// Coarse steps instead of fine ones.
        coarse: bool,
    },
    /// Show the other panel (throw ↔ tuning).
    SwitchPanel,
    /// Tune the previous arm.
    PreviousArm,
    /// Tune the next arm.
    NextArm,
    /// Switch the step preset between coarse and fine.
    TogglePreset,
    /// Switch the physics model between Hess's and the rigid body.
    ToggleModel,
    /// Back to the throw the UI started with.
    ResetThrow,
    /// Back to the untuned design (asks first).
    ResetTuning,
    /// Undo the last change.
    Undo,
    /// Redo the last change undone.
    Redo,
    /// Save the throw (and the tuned design) to files.
    Save,
    /// Show or hide the help overlay.
    ToggleHelp,
    /// Switch between Unicode plots and plain ASCII.
    ToggleAscii,
    /// Keep the field plot's scale as it is now, or let it follow the flight again.
    ToggleZoomLock,
    /// Search the throw that is caught at your feet (layover, aim and angle to the wind free).
    Find,
    /// The Map tab: sweep the next (or previous) slider along axis 0 (across) or 1 (up).
    MapAxis {
        /// 0: the x axis; 1: the y axis.
        axis: usize,
        /// The next slider (true) or the previous one.
        forward: bool,
    },
    /// Open the typed-value prompt on the selected slider.
    OpenPrompt,
    /// A character typed into the prompt.
    PromptChar(char),
    /// Backspace in the prompt.
    PromptBackspace,
    /// Enter in the prompt: check the value and set it.
    PromptSubmit,
    /// Esc: close the help, the prompt or a question. Never quits.
    Close,
    /// Yes to the question asked.
    Yes,
    /// Save, then quit (an answer to the quit question).
    SaveAndQuit,
    /// Leave the UI (asks first when there are unsaved changes; a second time, leaves).
    Quit,
    /// Suspend to the shell (Ctrl-Z); `fg` comes back.
    Suspend,
    /// A left click at a screen cell.
    Click {
        /// Column.
        column: u16,
        /// Row.
        row: u16,
    },
    /// A mouse wheel turn at a screen cell.
    Wheel {
        /// Column.
        column: u16,
        /// Row.
        row: u16,
        /// One step up (true) or down.
        up: bool,
    },
    /// The outcome of a save: the files written and the command that flies them again, or the
    /// error.
    Saved(Result<SavedFiles, String>),
}

/// The files of a save, as the status line names them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SavedFiles {
    /// The throw file.
    pub throw: String,
    /// The tuned design file, when the boomerang was tuned.
    pub design: Option<String>,
}

/// Work the event loop does on the model's behalf (the model itself does no I/O).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Effect {
    /// Write the current throw (and tuned design) to new files, then send [`Message::Saved`].
    Save,
    /// Give the terminal back to the shell and stop until `fg`, then redraw everything.
    Suspend,
}

/// How the status line reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    /// Plain information.
    Info,
    /// Something worked (a save).
    Done,
    /// Something failed.
    Error,
}

/// What one fine step of the selected slider would do: the value it would reach and whether
/// and how near the boomerang would then come back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// The slider's value after the step.
    pub value: f64,
    /// The flight's return after the step (`None`: the flight failed).
    pub outcome: Option<Return>,
}

impl StepOutcome {
    /// How far from the thrower it comes back (m), if it does (the library's one meaning).
    pub fn comes_back_m(&self) -> Option<f64> {
        self.outcome.and_then(|r| r.distance_m())
    }
}

/// The one fine step of any throw slider that brings the boomerang back best.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BestStep {
    /// The slider.
    pub param: ThrowParam,
    /// −1 (down) or +1 (up).
    pub steps: i32,
    /// The step's size, in the slider's unit.
    pub size: f64,
    /// The return after it.
    pub outcome: Return,
    /// Whether it comes back better than now.
    pub better: bool,
}

/// One fine step each way from the current value of the selected slider (`None` at an end),
/// and the best one step of all the throw sliders.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preview {
    /// One step down.
    pub down: Option<StepOutcome>,
    /// One step up.
    pub up: Option<StepOutcome>,
    /// The best step of all the throw sliders, if any flew.
    pub best: Option<BestStep>,
}

/// The throw the search found, shown until taken (Enter) or discarded (Esc).
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// What the search found.
    pub solution: Solution,
    /// The free sliders, as searched.
    pub free: Vec<ThrowParam>,
}

/// Everything a preview depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct PreviewKey {
    panel: Panel,
    row: usize,
    arm: usize,
    state: State,
}

/// The part of the model that undo and redo restore, and that a flight depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// The throw.
    pub throw: Throw,
    /// The tuning.
    pub tuning: Tuning,
    /// The simulation settings.
    pub config: SimConfig,
}

/// One recorded change: the state before it, and what it was.
#[derive(Debug, Clone)]
struct Change {
    before: State,
    what: String,
}

/// How many changes undo remembers.
const UNDO_DEPTH: usize = 1000;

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

/// A search for the throw that is caught at the thrower's feet.
#[derive(Debug, Clone)]
pub struct SearchJob {
    /// The boomerang and the settings.
    pub simulator: SharedSimulator,
    /// The throw to start from.
    pub start: Throw,
    /// What to search.
    pub spec: SolveSpec,
    /// Flights flown so far, read by the UI while the search runs.
    pub progress: Arc<std::sync::atomic::AtomicUsize>,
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
        /// The other summaries' steps: (slider, −1 or +1), for the best step.
        steps: Vec<(ThrowParam, i32)>,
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
    fn run(&self, cancel: &AtomicBool) -> BatchOutcome {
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
            } => BatchOutcome::Map(batch::compute_map(
                design,
                tuning,
                throw,
                config,
                spec,
                Shard::default(),
                &control,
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
    /// The batch's answer, if the job was one.
    pub batch: Option<BatchOutcome>,
}

impl Job {
    /// Flies the job's flights (the part that may take long; it touches nothing but its input).
    pub fn run(self) -> JobResult {
        let solution = self.search.map(|s| match &*s.simulator {
            Ok(sim) => crate::sim::solve::solve_counting(sim, &s.start, &s.spec, &s.progress)
                .map_err(|e| e.to_string()),
            Err(e) => Err(e.to_string()),
        });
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
            summaries: self.summaries.iter().map(FlightJob::fly_summary).collect(),
            solution,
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

/// The terminal UI's whole state.
#[derive(Debug, Clone)]
pub struct App {
    /// The untuned design.
    pub design: Design,
    /// Where the design came from (built-in name or path).
    pub design_source: String,
    /// The throw being flown.
    pub throw: Throw,
    /// The throw the UI started with (what `r` goes back to).
    pub start_throw: Throw,
    /// The field adjustments, one entry per arm.
    pub tuning: Tuning,
    /// How the flight is simulated.
    pub config: SimConfig,
    /// Which panel the sliders show.
    pub panel: Panel,
    /// The selected throw slider, an index into [`ThrowParam::ALL`].
    pub throw_row: usize,
    /// The selected tuning row: 0 the arm chooser, then [`TuningParam::ALL`].
    pub tuning_row: usize,
    /// The arm being tuned.
    pub arm: usize,
    /// What is drawn over the screen and takes the keys.
    pub overlay: Overlay,
    /// Plain-ASCII plots and borders, for terminals or fonts without Braille and box drawing.
    pub ascii: bool,
    /// Whether colours are used (off for `NO_COLOR` and dumb terminals).
    pub colour: bool,
    /// Colours for a light terminal background.
    pub light: bool,
    /// The field plot's locked view (screen metres: x range, y range), if locked.
    pub zoom: Option<([f64; 2], [f64; 2])>,
    /// The screen's size as of the last draw (for mouse clicks).
    pub screen: Rect,
    /// The status line.
    pub status: String,
    /// How the status line reads.
    pub status_kind: StatusKind,
    /// Set when the user asked to leave.
    pub quit: bool,
    throw_specs: [SliderSpec; 8],
    boomerang: Arc<Boomerang>,
    /// The simulator of the tuned boomerang with the settings it was built for.
    simulator: (SharedSimulator, SimConfig),
    flight: Result<Flight, String>,
    boomerang_stale: bool,
    flight_stale: bool,
    /// The main job out for simulation, if any.
    awaiting: Option<u64>,
    /// The preview job out for simulation, if any.
    awaiting_preview: Option<u64>,
    /// A search asked for and not yet handed out.
    search_wanted: bool,
    /// The search out, and the throw it started from.
    awaiting_search: Option<(u64, Throw)>,
    /// The Map tab's axes: across, then up (never the same).
    pub map_axes: [AxisParam; 2],
    /// The map job out, what it is of, and its stop flag.
    awaiting_map: Option<(u64, MapKey, Arc<AtomicBool>)>,
    /// The last map computed (of the current state or not).
    map: Option<CatchMap>,
    /// The share of scattered throws that come back, and the state it is of.
    forgiveness: Option<(State, Result<ScatterStats, String>)>,
    /// The forgiveness job out, what it is for, and its stop flag.
    awaiting_forgiveness: Option<(u64, State, Arc<AtomicBool>)>,
    next_job_id: u64,
    /// What the last change was, for the status line once the flight is re-simulated.
    change: Option<String>,
    /// The flight's summary before the pending changes.
    summary_before: Option<Option<FlightSummary>>,
    /// The last preview computed, and what it was computed for.
    preview: Option<(PreviewKey, Preview)>,
    undo: Vec<Change>,
    redo: Vec<Change>,
    /// The throw and tuning of the last save, and what it wrote.
    last_save: Option<(Throw, Tuning, SavedFiles)>,
    /// Quit once the save under way has worked.
    quit_after_save: bool,
    /// How many flights have been simulated for the screen.
    simulations: u64,
    /// Flights the running search has flown (its worker keeps it up to date).
    search_progress: Arc<std::sync::atomic::AtomicUsize>,
    /// Hess's step settings (Δt, N, refresh) while the rigid model flies, for `m` back.
    hess_steps: Option<(f64, usize, usize)>,
}

/// The opening status line.
pub const WELCOME: &str = "←/→ change · ↑/↓ select · Enter type · u undo · ? help · q quit";

impl App {
    /// The UI on a scenario: its design untuned, its throw, its settings. Simulates once.
    pub fn new(scenario: Scenario, ascii: bool) -> App {
        let Scenario {
            design,
            design_source,
            throw,
            config,
        } = scenario;
        let throw_specs =
            ThrowParam::ALL.map(|p| throw_spec(p).including(p.get(&throw), p.limits()));
        let boomerang = Arc::new(design.boomerang());
        let simulator = (Arc::new(Simulator::new(&boomerang, &config)), config);
        let mut app = App {
            tuning: Tuning::none(design.arms.len()),
            design,
            design_source,
            throw,
            start_throw: throw,
            config,
            panel: Panel::Throw,
            throw_row: 0,
            tuning_row: 1,
            arm: 0,
            overlay: Overlay::None,
            ascii,
            colour: true,
            light: false,
            zoom: None,
            screen: Rect::new(0, 0, 80, 24),
            status: WELCOME.to_string(),
            status_kind: StatusKind::Info,
            quit: false,
            throw_specs,
            boomerang,
            simulator,
            flight: Err("not flown yet".to_string()),
            boomerang_stale: false,
            flight_stale: true,
            awaiting: None,
            awaiting_preview: None,
            search_wanted: false,
            awaiting_search: None,
            map_axes: [
                AxisParam::Throw(ThrowParam::Layover),
                AxisParam::Throw(ThrowParam::WindAngle),
            ],
            awaiting_map: None,
            map: None,
            forgiveness: None,
            awaiting_forgiveness: None,
            next_job_id: 0,
            change: None,
            summary_before: None,
            preview: None,
            undo: Vec::new(),
            redo: Vec::new(),
            last_save: None,
            quit_after_save: false,
            simulations: 0,
            hess_steps: None,
            search_progress: Arc::default(),
        };
        app.settle();
        app
    }

    /// The built-in classic2d with its sample throw on the default preset: the UI `boomsim`
    /// opens with no options, its preview computed.
    pub fn sample() -> App {
        let design = Design::builtin(crate::design::builtin::DEFAULT)
            .expect("the default design is built in");
        let throw = design.throw.expect("the default design has a sample throw");
        let scenario = Scenario {
            design,
            design_source: crate::design::builtin::DEFAULT.to_string(),
            throw,
            config: SimConfig::preset(Preset::Coarse),
        };
        let mut app = App::new(scenario, false);
        app.compute_preview();
        app
    }

    /// The flight of the current throw and tuning (as of the last accepted job), or why it
    /// failed.
    pub fn outcome(&self) -> Result<&Flight, &str> {
        self.flight.as_ref().map_err(String::as_str)
    }

    /// The flight on screen, if it did not fail.
    pub fn flight(&self) -> Option<&Flight> {
        self.flight.as_ref().ok()
    }

    /// The tuned boomerang being flown.
    pub fn boomerang(&self) -> &Boomerang {
        &self.boomerang
    }

    /// How many flights have been simulated for the screen (previews not counted).
    pub fn simulations(&self) -> u64 {
        self.simulations
    }

    /// Whether a change is waiting for its flight.
    pub fn is_stale(&self) -> bool {
        self.flight_stale || self.boomerang_stale || self.awaiting.is_some()
    }

    /// The design with the current tuning applied.
    pub fn tuned_design(&self) -> Design {
        self.design.tuned(&self.tuning)
    }

    /// The slider of a throw parameter (widened to include the starting throw).
    pub fn throw_spec(&self, p: ThrowParam) -> SliderSpec {
        let i = ThrowParam::ALL
            .iter()
            .position(|q| *q == p)
            .expect("every parameter is in ALL");
        self.throw_specs[i]
    }

    /// The selected throw parameter.
    pub fn selected_param(&self) -> ThrowParam {
        ThrowParam::ALL[self.throw_row]
    }

    /// The selected tuning adjustment, unless the arm chooser is selected.
    pub fn selected_tuning(&self) -> Option<TuningParam> {
        self.tuning_row.checked_sub(1).map(|i| TuningParam::ALL[i])
    }

    /// The preset the settings are, if they are one.
    pub fn preset(&self) -> Option<Preset> {
        self.config.preset_name()
    }

    /// Whether the help is shown.
    pub fn help(&self) -> bool {
        self.overlay == Overlay::Help
    }

    /// The state undo and redo work on.
    pub fn state(&self) -> State {
        State {
            throw: self.throw,
            tuning: self.tuning.clone(),
            config: self.config,
        }
    }

    /// How many changes can be undone and redone.
    pub fn history(&self) -> (usize, usize) {
        (self.undo.len(), self.redo.len())
    }

    /// Whether the throw or the tuning differs from both the start and the last save.
    pub fn unsaved(&self) -> bool {
        let at_start = self.throw == self.start_throw && self.tuning.is_zero();
        let saved = self
            .last_save
            .as_ref()
            .is_some_and(|(t, u, _)| *t == self.throw && *u == self.tuning);
        !at_start && !saved
    }

    /// Applies a message. Returns the I/O the event loop must do for it, if any.
    pub fn update(&mut self, message: Message) -> Option<Effect> {
        match message {
            Message::MapAxis { axis, forward } => self.change_map_axis(axis, forward),
            Message::SelectPrevious if self.panel == Panel::Map => self.map_move(0, 1),
            Message::SelectNext if self.panel == Panel::Map => self.map_move(0, -1),
            Message::Adjust { steps, coarse } if self.panel == Panel::Map => {
                self.map_move(if coarse { steps * 5 } else { steps }, 0)
            }
            Message::SelectPrevious => self.select(-1),
            Message::SelectNext => self.select(1),
            Message::Adjust { steps, coarse } => self.adjust(steps, coarse),
            Message::SwitchPanel => {
                let next = match self.panel {
                    Panel::Throw => Panel::Tuning,
                    Panel::Tuning => Panel::Map,
                    Panel::Map => Panel::Throw,
                };
                self.switch_to(next);
            }
            Message::PreviousArm => self.change_arm(-1),
            Message::NextArm => self.change_arm(1),
            Message::ToggleModel => {
                let (next, what) = match self.config.model {
                    Model::Hess => {
                        // Hess's step settings are kept for the way back.
                        self.hess_steps =
                            Some((self.config.dt_s, self.config.phases, self.config.refresh));
                        (
                            Model::Rigid,
                            format!(
                                "rigid-body model (Δt {} s)",
                                crate::sim::rigid::DEFAULT_DT_S
                            ),
                        )
                    }
                    Model::Rigid => (Model::Hess, "Hess's model".to_string()),
                };
                self.record(&what);
                match next {
                    Model::Rigid => self.config.dt_s = crate::sim::rigid::DEFAULT_DT_S,
                    Model::Hess => {
                        let coarse = SimConfig::preset(Preset::Coarse);
                        let (dt, phases, refresh) = self.hess_steps.take().unwrap_or((
                            coarse.dt_s,
                            coarse.phases,
                            coarse.refresh,
                        ));
                        self.config.dt_s = dt;
                        self.config.phases = phases;
                        self.config.refresh = refresh;
                    }
                }
                self.config.model = next;
                self.changed(what);
                self.flight_stale = true;
            }
            Message::TogglePreset if self.config.model != Model::Hess => {
                self.info(format!(
                    "the presets are Hess's model's; the {} model keeps its Δt {} s",
                    self.config.model.name(),
                    self.config.dt_s
                ));
            }
            Message::TogglePreset => {
                let next = match self.preset() {
                    Some(Preset::Coarse) => Preset::Fine,
                    _ => Preset::Coarse,
                };
                let p = SimConfig::preset(next);
                let what = format!(
                    "preset {} (Δt {} s, {} spin phases)",
                    next.name(),
                    p.dt_s,
                    p.phases
                );
                self.record(&what);
                self.config.dt_s = p.dt_s;
                self.config.phases = p.phases;
                self.config.refresh = p.refresh;
                self.changed(what);
                self.flight_stale = true;
            }
            Message::ResetThrow => {
                if self.throw == self.start_throw {
                    self.info("the throw is already the starting throw".to_string());
                } else {
                    self.record("throw reset");
                    self.throw = self.start_throw;
                    self.changed("throw reset (u undoes it)".to_string());
                    self.flight_stale = true;
                }
            }
            Message::ResetTuning => {
                if self.tuning.is_zero() {
                    self.info("the boomerang is not tuned".to_string());
                } else {
                    self.overlay = Overlay::Confirm(Question::RemoveTuning);
                }
            }
            Message::Undo => self.undo_redo(true),
            Message::Redo => self.undo_redo(false),
            Message::Save => return self.save(),
            Message::Saved(Ok(files)) => {
                self.status = self.saved_status("saved", &files);
                self.status_kind = StatusKind::Done;
                self.last_save = Some((self.throw, self.tuning.clone(), files));
                if self.quit_after_save {
                    self.quit = true;
                }
            }
            Message::Saved(Err(text)) => {
                self.quit_after_save = false;
                // The save's own message may already say so.
                self.status = if text.starts_with("not saved") {
                    text
                } else {
                    format!("not saved: {text}")
                };
                self.status_kind = StatusKind::Error;
            }
            Message::ToggleHelp => {
                self.overlay = if self.help() {
                    Overlay::None
                } else {
                    Overlay::Help
                };
            }
            Message::ToggleAscii => {
                self.ascii = !self.ascii;
                self.info(
                    if self.ascii {
                        "plain ASCII plots and borders (a: Unicode)"
                    } else {
                        "Unicode plots and borders (a: ASCII)"
                    }
                    .to_string(),
                );
            }
            Message::ToggleZoomLock => self.toggle_zoom(),
            Message::Find => {
                if self.searching() {
                    self.info("searching… (the search is already running)".to_string());
                } else {
                    self.search_wanted = true;
                    self.info(format!(
                        "searching… up to {} flights, layover, aim and angle to the wind free \
                         (Esc cancels)",
                        SolveSpec::DEFAULT_MAX_FLIGHTS
                    ));
                }
            }
            Message::OpenPrompt => self.open_prompt(),
            Message::PromptChar(c) => {
                if let Overlay::Prompt(p) = &mut self.overlay {
                    if p.text.chars().count() < 12 {
                        p.text.push(c);
                    }
                    p.error = None;
                }
            }
            Message::PromptBackspace => {
                if let Overlay::Prompt(p) = &mut self.overlay {
                    p.text.pop();
                    p.error = None;
                }
            }
            Message::PromptSubmit => self.submit_prompt(),
            Message::Close if self.overlay == Overlay::None && self.searching() => {
                self.search_wanted = false;
                self.awaiting_search = None;
                self.info("search cancelled (Esc)".to_string());
            }
            Message::Close => match self.overlay {
                Overlay::None => {
                    self.info("Esc closes the help, a prompt or a question; q quits".to_string())
                }
                _ => self.overlay = Overlay::None,
            },
            Message::Yes => match self.overlay {
                Overlay::Confirm(Question::Quit) => self.quit = true,
                Overlay::Confirm(Question::RemoveTuning) => {
                    self.overlay = Overlay::None;
                    self.record("tuning removed");
                    self.tuning = Tuning::none(self.design.arms.len());
                    self.changed("tuning removed (u undoes it)".to_string());
                    self.boomerang_stale = true;
                }
                Overlay::Found(_) => {
                    let Overlay::Found(found) = std::mem::replace(&mut self.overlay, Overlay::None)
                    else {
                        return None;
                    };
                    let what = "found throw taken (u undoes it)".to_string();
                    self.record("found throw");
                    self.throw = found.solution.throw;
                    self.changed(what);
                    self.flight_stale = true;
                }
                _ => {}
            },
            Message::SaveAndQuit => {
                if self.overlay == Overlay::Confirm(Question::Quit) {
                    self.overlay = Overlay::None;
                    self.quit_after_save = true;
                    return self.save();
                }
            }
            Message::Quit => {
                if self.overlay == Overlay::Confirm(Question::Quit) || !self.unsaved() {
                    self.quit = true;
                } else {
                    self.overlay = Overlay::Confirm(Question::Quit);
                }
            }
            Message::Suspend => return Some(Effect::Suspend),
            Message::Click { column, row } => self.click(column, row),
            Message::Wheel { column, row, up } => self.wheel(column, row, up),
        }
        None
    }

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
            self.awaiting_preview = None;
            let id = self.new_job_id();
            self.awaiting = Some(id);
            return Some(Job::flights(
                id,
                JobKind::Main,
                vec![Some(FlightJob {
                    simulator: Arc::clone(&self.simulator.0),
                    throw: self.throw,
                })],
            ));
        }
        if self.search_wanted && self.awaiting.is_none() {
            self.search_wanted = false;
            let id = self.new_job_id();
            self.awaiting_search = Some((id, self.throw));
            self.search_progress
                .store(0, std::sync::atomic::Ordering::Relaxed);
            let free: Vec<ThrowParam> = SolveSpec::DEFAULT_FREE.to_vec();
            let mut spec = SolveSpec::new(Goal::Catch);
            // Inside the sliders' ranges, so that the found throw is one the sliders can show.
            spec.free = free
                .iter()
                .map(|&p| {
                    let s = self.throw_spec(p);
                    FreeParam::bounded(p, s.min, s.max).unwrap_or(FreeParam::full_range(p))
                })
                .collect();
            return Some(Job {
                id,
                kind: JobKind::Search { free },
                flights: Vec::new(),
                summaries: Vec::new(),
                search: Some(SearchJob {
                    simulator: Arc::clone(&self.simulator.0),
                    start: self.throw,
                    spec,
                    progress: Arc::clone(&self.search_progress),
                }),
                batch: None,
                cancel: None,
            });
        }
        if self.awaiting.is_some() || self.awaiting_preview.is_some() || self.preview().is_some() {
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
        // Every throw slider one fine step each way, for the best step.
        let mut steps = Vec::new();
        let mut summaries = Vec::new();
        for p in ThrowParam::ALL {
            for dir in [-1, 1] {
                let old = p.get(&self.throw);
                let value = self.throw_spec(p).step(old, dir, false);
                if value == old {
                    continue;
                }
                let mut throw = self.throw;
                p.set(&mut throw, value);
                steps.push((p, dir));
                summaries.push(FlightJob {
                    simulator: Arc::clone(&self.simulator.0),
                    throw,
                });
            }
        }
        let id = self.new_job_id();
        self.awaiting_preview = Some(id);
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
            cancel: None,
        })
    }

    /// Takes a job's result. A result for a state left behind is dropped (a newer job is out).
    pub fn accept(&mut self, result: JobResult) {
        match result.kind {
            JobKind::Main => {
                if self.awaiting != Some(result.id) {
                    return;
                }
                self.awaiting = None;
                self.simulations += 1;
                self.flight = result
                    .flights
                    .into_iter()
                    .next()
                    .flatten()
                    .unwrap_or_else(|| Err("no flight".to_string()));
                let after = self.flight().map(|f| f.summary);
                if let (Some(change), Some(before)) =
                    (self.change.take(), self.summary_before.take())
                {
                    self.status = format!("{change}: {}", describe_effect(before, after));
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
                let Some((id, start)) = self.awaiting_search else {
                    return;
                };
                if id != result.id {
                    return;
                }
                self.awaiting_search = None;
                match result.solution {
                    Some(Ok(solution)) => {
                        if start != self.throw {
                            self.info(
                                "the throw changed during the search: f searches again".into(),
                            );
                        } else if solution.throw == self.throw {
                            self.info(format!(
                                "the throw is already the best found ({}); f searched {} flights",
                                solution.summary.outcome.describe(),
                                solution.flights
                            ));
                        } else {
                            let what = if solution.found {
                                "found"
                            } else {
                                "nothing caught; the best found"
                            };
                            self.info(format!(
                                "{what} in {} flights ({} ms): Enter takes it, Esc discards it",
                                solution.flights,
                                solution.elapsed.as_millis()
                            ));
                            self.overlay = Overlay::Found(Box::new(Found { solution, free }));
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
                if self
                    .awaiting_map
                    .as_ref()
                    .is_none_or(|(id, ..)| *id != result.id)
                {
                    return;
                }
                self.awaiting_map = None;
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
                self.map = Some(CatchMap {
                    key: *key,
                    axes,
                    cells,
                });
            }
            JobKind::Forgiveness { state } => {
                if self
                    .awaiting_forgiveness
                    .as_ref()
                    .is_none_or(|(id, ..)| *id != result.id)
                {
                    return;
                }
                self.awaiting_forgiveness = None;
                match result.batch {
                    Some(BatchOutcome::Forgiveness(Err(BatchError::Cancelled { .. }))) | None => {}
                    Some(BatchOutcome::Forgiveness(out)) => {
                        self.forgiveness = Some((*state, out.map_err(|e| e.to_string())));
                    }
                    Some(BatchOutcome::Map(_)) => {}
                }
            }
            JobKind::Preview { key, values, steps } => {
                if self.awaiting_preview != Some(result.id) {
                    return;
                }
                self.awaiting_preview = None;
                let now = self.flight().map(|f| f.summary.outcome);
                let mut best: Option<BestStep> = None;
                for ((param, dir), summary) in steps.iter().zip(&result.summaries) {
                    let Ok(summary) = summary else { continue };
                    let outcome = summary.outcome;
                    if best.is_none_or(|b| outcome.is_better_than(&b.outcome)) {
                        best = Some(BestStep {
                            param: *param,
                            steps: *dir,
                            size: self.throw_spec(*param).fine,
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
        self.awaiting.is_some()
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
        self.search_wanted || self.awaiting_search.is_some()
    }

    /// Flies, here and now, whatever the current state needs on screen (not the preview).
    pub fn settle(&mut self) {
        while self.flight_stale || self.boomerang_stale || self.awaiting.is_some() {
            if self.awaiting.is_some() && !self.flight_stale && !self.boomerang_stale {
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
    fn cancel_left_behind(&mut self) {
        let state = self.state();
        if let Some((_, s, cancel)) = &self.awaiting_forgiveness
            && *s != state
        {
            cancel.store(true, Ordering::Relaxed);
            self.awaiting_forgiveness = None;
        }
        let key = self.map_key();
        if let Some((_, k, cancel)) = &self.awaiting_map
            && Some(k) != key.as_ref()
        {
            cancel.store(true, Ordering::Relaxed);
            self.awaiting_map = None;
        }
    }

    /// The forgiveness job the flight box needs next, if any.
    fn forgiveness_job(&mut self) -> Option<Job> {
        let state = self.state();
        if self.awaiting_forgiveness.is_some()
            || self.boomerang_stale
            || self.forgiveness.as_ref().is_some_and(|(s, _)| *s == state)
        {
            return None;
        }
        let id = self.new_job_id();
        let cancel = Arc::new(AtomicBool::new(false));
        self.awaiting_forgiveness = Some((id, state.clone(), Arc::clone(&cancel)));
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

    /// The slider of a map axis (a throw slider, widened to the starting throw, or a tuning
    /// slider).
    pub fn axis_spec(&self, p: AxisParam) -> SliderSpec {
        match p {
            AxisParam::Throw(t) => self.throw_spec(t),
            AxisParam::Tuning { value, .. } => catch_map::tuning_param(value).spec(),
        }
    }

    /// The value of a map axis now.
    pub fn axis_value(&self, p: AxisParam) -> f64 {
        p.get(&self.throw, &self.tuning)
    }

    /// An axis's name on screen: `layover`, `lift arm twist`.
    pub fn axis_label(&self, p: AxisParam) -> String {
        match p {
            AxisParam::Throw(t) => t.label().to_string(),
            AxisParam::Tuning { arm, value } => format!(
                "{} {}",
                self.design.arms.get(arm).map_or("?", |a| a.name.as_str()),
                catch_map::tuning_param(value).label()
            ),
        }
    }

    /// What the Map tab's map is of now: the state without the axes' values, and the axes
    /// (those of the map computed or being computed while the throw sits on one of their cells,
    /// else new ones around the throw, sized to the screen). `None` off the Map tab, or where
    /// the screen has no room for a map.
    pub fn map_key(&self) -> Option<MapKey> {
        if self.panel != Panel::Map {
            return None;
        }
        let room = super::view::map::grid_room(self, self.screen)?;
        let mut throw = self.throw;
        let mut tuning = self.tuning.clone();
        for p in self.map_axes {
            catch_map::set_axis(p, &mut throw, &mut tuning, 0.0);
        }
        let same = |k: &MapKey| {
            k.throw == throw
                && k.tuning == tuning
                && k.config == self.config
                && k.room == room
                && (0..2).all(|a| {
                    k.axes[a].param == self.map_axes[a]
                        && catch_map::node(&k.axes[a], self.axis_value(self.map_axes[a])).is_some()
                })
        };
        let known = self
            .awaiting_map
            .as_ref()
            .map(|(_, k, _)| k)
            .into_iter()
            .chain(self.map.as_ref().map(|m| &m.key))
            .find(|k| same(k));
        if let Some(k) = known {
            return Some(k.clone());
        }
        let axes = [0, 1].map(|a| {
            let p = self.map_axes[a];
            let spec = self.axis_spec(p);
            let count = if a == 0 { room.0 } else { room.1 };
            let step = catch_map::cell_step(p, &spec, count);
            catch_map::window(p, self.axis_value(p), step, count, &spec)
        });
        Some(MapKey {
            throw,
            tuning,
            config: self.config,
            axes,
            room,
        })
    }

    /// The map job the Map tab needs next: coarse for a new map, then refined.
    fn map_job(&mut self) -> Option<Job> {
        if self.boomerang_stale || self.awaiting_map.is_some() {
            return None;
        }
        let key = self.map_key()?;
        let axes = match &self.map {
            Some(m) if m.key == key && m.refined() => return None,
            Some(m) if m.key == key => key.axes,
            _ => key.axes.map(|a| Axis {
                count: a.count.min(catch_map::COARSE),
                ..a
            }),
        };
        let id = self.new_job_id();
        let cancel = Arc::new(AtomicBool::new(false));
        self.awaiting_map = Some((id, key.clone(), Arc::clone(&cancel)));
        let spec = MapSpec {
            x: axes[0],
            y: axes[1],
            value: MapValue::Catch,
            forgiveness: forgiveness_spec(),
        };
        Some(Job {
            id,
            kind: JobKind::Map { key: Box::new(key) },
            flights: Vec::new(),
            summaries: Vec::new(),
            search: None,
            batch: Some(BatchTask::Map {
                design: Arc::new(self.design.clone()),
                tuning: self.tuning.clone(),
                throw: self.throw,
                config: self.config,
                spec: Box::new(spec),
            }),
            cancel: Some(cancel),
        })
    }

    /// The map of the current state, if one is computed (coarse or refined).
    pub fn map(&self) -> Option<&CatchMap> {
        let key = self.map_key()?;
        self.map.as_ref().filter(|m| m.key == key)
    }

    /// The last map computed, even of a state left behind (drawn while the new one is computed).
    pub fn last_map(&self) -> Option<&CatchMap> {
        self.map.as_ref()
    }

    /// Whether the Map tab waits for a map (or its refinement).
    pub fn map_pending(&self) -> bool {
        self.panel == Panel::Map && self.map().is_none_or(|m| !m.refined())
    }

    /// Computes the Map tab's maps here and now (coarse, then refined), and the flight box's
    /// share of returning throws.
    pub fn settle_map(&mut self) {
        self.settle();
        self.settle_forgiveness();
        self.awaiting_map = None;
        while let Some(job) = self.map_job() {
            let result = job.run();
            self.accept(result);
        }
    }

    /// Computes the flight box's "comes back in P% of throws" here and now.
    pub fn settle_forgiveness(&mut self) {
        self.settle();
        self.awaiting_forgiveness = None;
        if let Some(job) = self.forgiveness_job() {
            let result = job.run();
            self.accept(result);
        }
    }

    /// The Map tab's `x` / `y` keys: the next or previous slider along an axis.
    fn change_map_axis(&mut self, axis: usize, forward: bool) {
        if self.panel != Panel::Map {
            self.info("x and y choose the Map tab's axes (Tab to the map)".to_string());
            return;
        }
        let axis = axis.min(1);
        let other = self.map_axes[1 - axis];
        self.map_axes[axis] = catch_map::cycle(self.map_axes[axis], other, self.arm, forward);
        let name = self.axis_label(self.map_axes[axis]);
        self.info(format!(
            "map {}: {name} · {}",
            ["across", "up"][axis],
            self.map_keys_hint()
        ));
    }

    /// The Map tab's arrow keys in words.
    fn map_keys_hint(&self) -> String {
        format!(
            "←/→ {}, ↑/↓ {}",
            self.axis_label(self.map_axes[0]),
            self.axis_label(self.map_axes[1])
        )
    }

    fn switch_to(&mut self, panel: Panel) {
        self.panel = panel;
        self.info(match self.panel {
            Panel::Throw => "throw: ↑/↓ select, ←/→ change · Tab tuning".to_string(),
            Panel::Tuning => format!(
                "tuning the {} arm: ↑/↓ select, ←/→ change · [ ] other arm · Tab map",
                self.arm_name()
            ),
            Panel::Map => format!("map: {} · x/y axes · Tab throw", self.map_keys_hint()),
        });
    }

    /// Moves the throw (or the tuning) by `dx`, `dy` cells of the refined map along its axes,
    /// inside the sliders; onto the map's own cell values while it stays on the map.
    fn map_move(&mut self, dx: i32, dy: i32) {
        let Some(key) = self.map_key() else {
            self.info("the window is too small for a map".to_string());
            return;
        };
        let mut throw = self.throw;
        let mut tuning = self.tuning.clone();
        for (a, d) in [dx, dy].into_iter().enumerate() {
            if d == 0 {
                continue;
            }
            let axis = key.axes[a];
            let p = axis.param;
            let spec = self.axis_spec(p);
            let now = self.axis_value(p);
            let v = match catch_map::node(&axis, now) {
                Some(i) if (0..axis.count as i64).contains(&(i as i64 + i64::from(d))) => {
                    axis.value((i as i64 + i64::from(d)) as usize)
                }
                _ => now + f64::from(d) * axis.step(),
            };
            catch_map::set_axis(p, &mut throw, &mut tuning, v.clamp(spec.min, spec.max));
        }
        if throw == self.throw && tuning == self.tuning {
            self.info("the throw is at the sliders' end".to_string());
            return;
        }
        // Only the axes that moved, so that the status line stays one row.
        let what = self
            .map_axes
            .iter()
            .zip([dx, dy])
            .filter(|(_, d)| *d != 0)
            .map(|(&p, _)| {
                format!(
                    "{} {} {}",
                    self.axis_label(p),
                    self.axis_spec(p).format(p.get(&throw, &tuning)),
                    p.unit()
                )
            })
            .collect::<Vec<_>>()
            .join(", ");
        self.record(&what);
        if tuning != self.tuning {
            self.tuning = tuning;
            self.boomerang_stale = true;
        }
        self.throw = throw;
        self.changed(what);
        self.flight_stale = true;
    }

    fn new_job_id(&mut self) -> u64 {
        self.next_job_id += 1;
        self.next_job_id
    }

    fn preview_key(&self) -> PreviewKey {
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
        self.awaiting_preview = None;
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
    fn step_flight(&self, steps: i32) -> Option<(f64, FlightJob)> {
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
            Panel::Tuning => {
                let p = self.selected_tuning()?;
                let mut tuning = self.tuning.clone();
                let arm = tuning.arms.get_mut(self.arm)?;
                let old = p.get(arm);
                let value = p.spec().step(old, steps, false);
                if value == old {
                    return None;
                }
                p.set(arm, value);
                let boomerang = self.design.tuned(&tuning).boomerang();
                Some((
                    value,
                    FlightJob {
                        simulator: Arc::new(Simulator::new(&boomerang, &self.config)),
                        throw: self.throw,
                    },
                ))
            }
        }
    }

    /// The name of the arm being tuned.
    pub fn arm_name(&self) -> &str {
        self.design
            .arms
            .get(self.arm)
            .map_or("?", |a| a.name.as_str())
    }

    /// The status line for saved files: what was written and the whole command that flies
    /// them again with these settings.
    fn saved_status(&self, verb: &str, files: &SavedFiles) -> String {
        let written = match &files.design {
            Some(d) => format!("{} and {d}", files.throw),
            None => files.throw.clone(),
        };
        format!(
            "{verb} {written} · fly again: {}",
            self.refly_command(files)
        )
    }

    /// The command that flies saved files with the current simulation settings.
    pub fn refly_command(&self, files: &SavedFiles) -> String {
        let design = files.design.as_deref().unwrap_or(&self.design_source);
        let mut cmd = format!("boomsim --design {design} --throw {}", files.throw);
        for flag in model_flags(&self.config) {
            cmd.push(' ');
            cmd.push_str(&flag);
        }
        cmd
    }

    fn save(&mut self) -> Option<Effect> {
        if let Some((t, u, files)) = &self.last_save
            && *t == self.throw
            && *u == self.tuning
        {
            let files = files.clone();
            self.status = self.saved_status("already saved as", &files);
            self.status_kind = StatusKind::Done;
            if self.quit_after_save {
                self.quit = true;
            }
            return None;
        }
        Some(Effect::Save)
    }

    fn info(&mut self, text: String) {
        self.status = text;
        self.status_kind = StatusKind::Info;
    }

    /// Records the state before a change, for undo.
    fn record(&mut self, what: &str) {
        self.undo.push(Change {
            before: self.state(),
            what: what.to_string(),
        });
        if self.undo.len() > UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.redo.clear();
    }

    /// Notes a change of the simulated state for the status line.
    fn changed(&mut self, what: String) {
        if self.summary_before.is_none() {
            self.summary_before = Some(self.flight().map(|f| f.summary));
        }
        self.change = Some(what);
    }

    fn restore(&mut self, state: State) {
        if state.tuning != self.tuning {
            self.boomerang_stale = true;
        }
        self.throw = state.throw;
        self.tuning = state.tuning;
        self.config = state.config;
        self.flight_stale = true;
    }

    fn undo_redo(&mut self, undo: bool) {
        let (from, verb) = if undo {
            (&mut self.undo, "undid")
        } else {
            (&mut self.redo, "redid")
        };
        let Some(change) = from.pop() else {
            self.info(if undo {
                "nothing to undo".to_string()
            } else {
                "nothing to redo".to_string()
            });
            return;
        };
        let back = Change {
            before: self.state(),
            what: change.what.clone(),
        };
        if undo {
            self.redo.push(back);
        } else {
            self.undo.push(back);
        }
        self.changed(format!("{verb} {}", change.what));
        self.restore(change.before);
    }

    fn select(&mut self, by: isize) {
        let (row, rows) = match self.panel {
            Panel::Throw | Panel::Map => (&mut self.throw_row, ThrowParam::ALL.len()),
            Panel::Tuning => (&mut self.tuning_row, TUNING_ROWS),
        };
        *row = (*row as isize + by).rem_euclid(rows as isize) as usize;
    }

    fn change_arm(&mut self, by: isize) {
        let arms = self.design.arms.len().max(1);
        self.arm = (self.arm as isize + by).rem_euclid(arms as isize) as usize;
        self.info(format!(
            "tuning the {} arm ({} of {arms})",
            self.arm_name(),
            self.arm + 1
        ));
    }

    /// The selected slider's spec, value and unit, unless the arm chooser is selected.
    pub fn selected_slider(&self) -> Option<(String, SliderSpec, f64, &'static str)> {
        match self.panel {
            Panel::Throw | Panel::Map => {
                let p = self.selected_param();
                Some((
                    p.label().to_string(),
                    self.throw_spec(p),
                    p.get(&self.throw),
                    p.unit(),
                ))
            }
            Panel::Tuning => {
                let p = self.selected_tuning()?;
                let arm = self.tuning.arms.get(self.arm)?;
                Some((
                    format!("{} {}", self.arm_name(), p.label()),
                    p.spec(),
                    p.get(arm),
                    p.unit(),
                ))
            }
        }
    }

    /// Sets the selected slider to `new` (inside its range), recording the change.
    fn set_selected(&mut self, new: f64) {
        match self.panel {
            Panel::Throw | Panel::Map => {
                let p = self.selected_param();
                let spec = self.throw_spec(p);
                if new == p.get(&self.throw) {
                    return;
                }
                let what = format!("{} {} {}", p.label(), spec.format(new), p.unit());
                self.record(&what);
                p.set(&mut self.throw, new);
                self.changed(what);
                self.flight_stale = true;
            }
            Panel::Tuning => {
                let Some(p) = self.selected_tuning() else {
                    return;
                };
                let Some(old) = self.tuning.arms.get(self.arm).map(|a| p.get(a)) else {
                    return;
                };
                if new == old {
                    return;
                }
                let unit = if p.unit().is_empty() {
                    String::new()
                } else {
                    format!(" {}", p.unit())
                };
                let what = format!(
                    "{}: {} {:+}{unit}",
                    self.arm_name(),
                    p.label(),
                    p.spec().format(new).parse::<f64>().unwrap_or(new)
                );
                self.record(&what);
                if let Some(arm) = self.tuning.arms.get_mut(self.arm) {
                    p.set(arm, new);
                }
                self.changed(what);
                self.boomerang_stale = true;
            }
        }
    }

    fn adjust(&mut self, steps: i32, coarse: bool) {
        if self.panel == Panel::Tuning && self.selected_tuning().is_none() {
            self.change_arm(steps.signum() as isize);
            return;
        }
        let Some((label, spec, old, unit)) = self.selected_slider() else {
            return;
        };
        let new = spec.step(old, steps, coarse);
        if new == old {
            let end = if steps > 0 { "highest" } else { "lowest" };
            self.info(format!(
                "{label} is at its {end} ({} {unit})",
                spec.format(new)
            ));
            return;
        }
        self.set_selected(new);
    }

    fn open_prompt(&mut self) {
        match self.selected_slider() {
            Some(_) => {
                self.overlay = Overlay::Prompt(Prompt {
                    text: String::new(),
                    error: None,
                });
            }
            None => self.info("←/→ or [ ] choose the arm; Enter types a value on a slider".into()),
        }
    }

    fn submit_prompt(&mut self) {
        let Overlay::Prompt(prompt) = &self.overlay else {
            return;
        };
        let Some((_, spec, _, unit)) = self.selected_slider() else {
            self.overlay = Overlay::None;
            return;
        };
        match spec.parse(&prompt.text, unit) {
            Ok(v) => {
                self.overlay = Overlay::None;
                self.set_selected(v);
            }
            Err(e) => {
                if let Overlay::Prompt(p) = &mut self.overlay {
                    p.error = Some(e);
                }
            }
        }
    }

    fn toggle_zoom(&mut self) {
        if self.zoom.take().is_some() {
            self.info("zoom follows the flight (z locks it)".to_string());
            return;
        }
        let layout = ScreenLayout::new(self, self.screen);
        let Some(flight) = self.flight() else {
            self.info("no flight to lock the zoom on".to_string());
            return;
        };
        let view = super::plots::field_view(flight, layout.field_canvas, self.ascii);
        self.zoom = Some(view);
        self.info(format!(
            "zoom locked at {:.0} m across: shapes compare from step to step (z unlocks)",
            view.0[1] - view.0[0]
        ));
    }

    fn click(&mut self, column: u16, row: u16) {
        if self.overlay != Overlay::None {
            return;
        }
        let layout = ScreenLayout::new(self, self.screen);
        match layout.target(column, row) {
            Some(Target::Tab(panel)) if panel != self.panel => self.switch_to(panel),
            Some(Target::Tab(_)) => {}
            Some(Target::Row { row, gauge }) => {
                self.select_row(row);
                if let Some(fraction) = gauge
                    && let Some((_, spec, _, _)) = self.selected_slider()
                {
                    self.set_selected(spec.at_fraction(fraction));
                }
            }
            None => {}
        }
    }

    fn wheel(&mut self, column: u16, row: u16, up: bool) {
        if self.overlay != Overlay::None {
            return;
        }
        let layout = ScreenLayout::new(self, self.screen);
        if let Some(Target::Row { row, .. }) = layout.target(column, row) {
            self.select_row(row);
        }
        self.adjust(if up { 1 } else { -1 }, false);
    }

    fn select_row(&mut self, row: usize) {
        match self.panel {
            Panel::Throw | Panel::Map => self.throw_row = row.min(ThrowParam::ALL.len() - 1),
            Panel::Tuning => self.tuning_row = row.min(TUNING_ROWS - 1),
        }
    }
}

/// The command-line flags that give `config` (nothing for the defaults), so that a re-fly
/// command reproduces the screen.
pub fn model_flags(config: &SimConfig) -> Vec<String> {
    let default = SimConfig::default();
    let mut flags = Vec::new();
    if config.model == Model::Rigid {
        flags.push("--model rigid".to_string());
        if config.dt_s != SimConfig::rigid().dt_s {
            flags.push(format!("--dt {}", config.dt_s));
        }
    } else {
        hess_step_flags(config, &mut flags);
    }
    if !config.inflow.is_none() {
        flags.push(format!("--inflow {}", config.inflow.name()));
    }
    if config.min_range_m != default.min_range_m {
        flags.push(format!("--min-range {}", config.min_range_m));
    }
    if config.integrator != default.integrator && config.model == Model::Hess {
        flags.push("--integrator rk4".to_string());
    }
    if config.gravity_m_s2 != default.gravity_m_s2 {
        flags.push(format!("--gravity {}", config.gravity_m_s2));
    }
    if config.air_density_kg_m3 != default.air_density_kg_m3 {
        flags.push(format!("--air-density {}", config.air_density_kg_m3));
    }
    if config.t_max_s != default.t_max_s {
        flags.push(format!("--t-max {}", config.t_max_s));
    }
    flags
}

/// The step flags of Hess's model: a preset, or Δt, N and the refresh.
fn hess_step_flags(config: &SimConfig, flags: &mut Vec<String>) {
    match config.preset_name() {
        Some(Preset::Coarse) => {}
        Some(p) => flags.push(format!("--preset {}", p.name())),
        None => {
            flags.push(format!("--dt {}", config.dt_s));
            flags.push(format!("--phases {}", config.phases));
            flags.push(format!("--refresh {}", config.refresh));
        }
    }
}

/// What a change did to the return, in the library's words: the new return, and whether it
/// is nearer than before.
fn describe_effect(before: Option<FlightSummary>, after: Option<FlightSummary>) -> String {
    let Some(after) = after else {
        return "the flight failed".to_string();
    };
    let now = after.outcome.describe();
    match (
        before.as_ref().and_then(|b| b.outcome.distance_m()),
        after.outcome.distance_m(),
    ) {
        (Some(b), Some(a)) => {
            let verdict = if a + 0.05 < b {
                "closer"
            } else if a > b + 0.05 {
                "farther"
            } else {
                "about the same"
            };
            format!("{now} ({verdict}; was {b:.1} m)")
        }
        _ => now,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settled(app: &mut App, messages: &[Message]) {
        for m in messages {
            app.update(m.clone());
        }
        app.settle();
    }

    #[test]
    fn tab_cycles_throw_tuning_map() {
        let mut app = App::sample();
        for want in [Panel::Tuning, Panel::Map, Panel::Throw] {
            settled(&mut app, &[Message::SwitchPanel]);
            assert_eq!(app.panel, want);
        }
    }

    /// Jobs handed out until one of the kind `want` (the others are dropped unrun).
    fn job_of(app: &mut App, want: fn(&JobKind) -> bool) -> Job {
        for _ in 0..10 {
            match app.next_job() {
                Some(job) if want(&job.kind) => return job,
                Some(_) => {}
                None => break,
            }
        }
        panic!("no such job");
    }

    fn on_map_tab() -> App {
        let mut app = App::sample();
        settled(&mut app, &[Message::SwitchPanel, Message::SwitchPanel]);
        assert_eq!(app.panel, Panel::Map);
        app
    }

    #[test]
    fn the_map_tab_computes_its_map_with_the_library_and_the_throw_on_a_cell() {
        let mut app = on_map_tab();
        assert!(app.map().is_none());
        app.settle_map();
        let map = app.map().expect("a map of the current throw").clone();
        assert!(map.refined());
        let room = super::super::view::map::grid_room(&app, app.screen).unwrap();
        assert_eq!((map.axes[0].count, map.axes[1].count), room);
        assert_eq!(map.cells.len(), room.0 * room.1);
        // The same cells as the library's map over the same axes.
        let spec = MapSpec {
            x: map.axes[0],
            y: map.axes[1],
            value: MapValue::Catch,
            forgiveness: forgiveness_spec(),
        };
        let lib = batch::compute_map(
            &app.design,
            &app.tuning,
            &app.throw,
            &app.config,
            &spec,
            Shard::default(),
            &Control::default(),
        )
        .unwrap();
        let outcomes: Vec<_> = lib
            .cells
            .iter()
            .map(|c| {
                c.flight
                    .as_ref()
                    .map(|f| f.summary.outcome)
                    .map_err(|e| e.to_string())
            })
            .collect();
        assert_eq!(map.cells, outcomes);
        // The throw is on a cell, and that cell's flight is the throw's own.
        let at = |a: usize| {
            catch_map::node(&map.axes[a], app.axis_value(app.map_axes[a])).expect("on a cell")
        };
        let single = FlightJob {
            simulator: Arc::clone(&app.simulator.0),
            throw: app.throw,
        }
        .fly_summary()
        .unwrap();
        assert_eq!(map.cell(at(0), at(1)), &Ok(single.outcome));
        // The other tabs compute no map.
        let mut other = App::sample();
        for _ in 0..5 {
            assert!(
                other
                    .next_job()
                    .is_none_or(|j| !matches!(j.kind, JobKind::Map { .. }))
            );
        }
    }

    #[test]
    fn a_map_job_stays_while_the_throw_moves_on_the_map_and_stops_once_left_behind() {
        let mut app = on_map_tab();
        let job = job_of(&mut app, |k| matches!(k, JobKind::Map { .. }));
        let cancel = Arc::clone(job.cancel.as_ref().unwrap());
        // Along the map's axes the map stays what it is.
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: false,
            }],
        );
        app.next_job();
        assert!(!cancel.load(Ordering::Relaxed), "moving on the map kept it");
        // Another preset is another map.
        app.update(Message::TogglePreset);
        app.next_job();
        assert!(
            cancel.load(Ordering::Relaxed),
            "the map left behind was stopped"
        );
        let result = job.run();
        assert!(matches!(
            result.batch,
            Some(BatchOutcome::Map(Err(BatchError::Cancelled { .. })))
        ));
        app.accept(result);
        assert!(app.last_map().is_none());
        app.settle_map();
        assert_eq!(app.map().unwrap().key.config, app.config);
    }

    #[test]
    fn arrows_on_the_map_move_the_throw_one_cell_keep_the_map_and_undo_restores_it() {
        let mut app = on_map_tab();
        app.settle_map();
        let key = app.map().unwrap().key.clone();
        let start = app.throw;
        let (lay, wind) = (ThrowParam::Layover, ThrowParam::WindAngle);
        app.update(Message::Adjust {
            steps: 1,
            coarse: false,
        });
        let moved = lay.get(&app.throw) - lay.get(&start);
        assert!((moved - key.axes[0].step()).abs() < 1e-9, "{moved}");
        assert_eq!(wind.get(&app.throw), wind.get(&start));
        app.update(Message::SelectPrevious);
        let moved = wind.get(&app.throw) - wind.get(&start);
        assert!((moved - key.axes[1].step()).abs() < 1e-9, "{moved}");
        // The map is still the map of the moved throw: nothing to fly again.
        assert_eq!(app.map().map(|m| &m.key), Some(&key));
        settled(&mut app, &[Message::Undo, Message::Undo]);
        assert_eq!(app.throw, start);
        assert_eq!(app.map().map(|m| &m.key), Some(&key));
    }

    #[test]
    fn changing_the_axes_moves_the_arrow_keys_along_the_new_ones() {
        let mut app = on_map_tab();
        // x: layover → aim (the next slider); y: angle to the wind → release height.
        app.update(Message::MapAxis {
            axis: 0,
            forward: true,
        });
        app.update(Message::MapAxis {
            axis: 1,
            forward: true,
        });
        assert_eq!(
            app.map_axes,
            [
                AxisParam::Throw(ThrowParam::Aim),
                AxisParam::Throw(ThrowParam::Height)
            ]
        );
        app.settle_map();
        let key = app.map().unwrap().key.clone();
        assert_eq!(key.axes.map(|a| a.param), app.map_axes);
        let start = app.throw;
        settled(
            &mut app,
            &[
                Message::Adjust {
                    steps: 1,
                    coarse: false,
                },
                Message::SelectPrevious,
            ],
        );
        let mut want = start;
        want.aim_deg = key.axes[0].value(catch_map::node(&key.axes[0], start.aim_deg).unwrap() + 1);
        want.height_m =
            key.axes[1].value(catch_map::node(&key.axes[1], start.height_m).unwrap() + 1);
        assert_eq!(app.throw, want, "aim and height moved, nothing else");
        // An axis can be a tuning value of the arm being tuned: x backwards from aim passes
        // layover, speed, spin, then wraps round to the arm's tape flaps.
        for _ in 0..4 {
            app.update(Message::MapAxis {
                axis: 0,
                forward: false,
            });
        }
        let tape = AxisParam::Tuning {
            arm: 0,
            value: batch::TuningValue::TapeDrag,
        };
        assert_eq!(app.map_axes[0], tape);
        let key = app.map_key().unwrap();
        let throw = app.throw;
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: false,
            }],
        );
        assert_eq!(app.throw, throw);
        assert!((app.tuning.arms[0].tape_drag - key.axes[0].step()).abs() < 1e-12);
        assert!(app.boomerang().mass.mass_kg > 0.0);
        settled(&mut app, &[Message::Undo]);
        assert!(app.tuning.is_zero());
    }

    #[test]
    fn the_forgiveness_is_the_librarys_and_never_that_of_a_throw_left_behind() {
        let mut app = App::sample();
        assert!(app.forgiveness().is_none(), "computing at first");
        app.settle_forgiveness();
        let sim = Simulator::new(app.boomerang(), &app.config).unwrap();
        let want =
            batch::forgiveness(&sim, &app.throw, &forgiveness_spec(), &Control::default()).unwrap();
        assert_eq!(app.forgiveness(), Some(&Ok(want)));
        assert_eq!(want.throws, FORGIVENESS_THROWS);
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: false,
            }],
        );
        assert!(
            app.forgiveness().is_none(),
            "the old share is not this throw's"
        );
        // A job out for the old throw is stopped once the throw moves on.
        let job = job_of(&mut app, |k| matches!(k, JobKind::Forgiveness { .. }));
        let cancel = Arc::clone(job.cancel.as_ref().unwrap());
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: false,
            }],
        );
        app.next_job();
        assert!(cancel.load(Ordering::Relaxed));
    }

    #[test]
    fn the_sample_opens_on_the_first_throw_slider_with_its_flight() {
        let app = App::sample();
        assert_eq!(app.selected_param(), ThrowParam::Spin);
        assert_eq!(app.throw, app.design.throw.unwrap());
        assert!(app.flight().unwrap().samples.len() > 100);
        assert!(!app.is_stale());
    }

    #[test]
    fn selection_wraps_around_both_panels() {
        let mut app = App::sample();
        app.update(Message::SelectPrevious);
        assert_eq!(app.selected_param(), ThrowParam::Incidence);
        app.update(Message::SelectNext);
        assert_eq!(app.selected_param(), ThrowParam::Spin);
        app.update(Message::SwitchPanel);
        assert_eq!(app.panel, Panel::Tuning);
        assert_eq!(app.selected_tuning(), Some(TuningParam::Twist));
        for _ in 0..TUNING_ROWS {
            app.update(Message::SelectNext);
        }
        assert_eq!(app.selected_tuning(), Some(TuningParam::Twist));
    }

    #[test]
    fn a_change_marks_stale_and_settle_resimulates_once() {
        let mut app = App::sample();
        let before = app.flight().unwrap().summary;
        app.update(Message::Adjust {
            steps: 1,
            coarse: true,
        });
        assert!(app.is_stale());
        assert_eq!(app.throw.spin_hz, 23.0);
        app.settle();
        assert!(!app.is_stale());
        assert_ne!(app.flight().unwrap().summary, before);
        assert!(
            app.status.starts_with("spin 23.0 Hz: caught"),
            "{}",
            app.status
        );
    }

    #[test]
    fn throw_sliders_clamp_at_their_range_and_the_throw_stays_valid() {
        let mut app = App::sample();
        for row in 0..ThrowParam::ALL.len() {
            app.throw_row = row;
            let p = app.selected_param();
            for _ in 0..200 {
                app.update(Message::Adjust {
                    steps: 1,
                    coarse: true,
                });
            }
            assert_eq!(p.get(&app.throw), app.throw_spec(p).max, "{p:?}");
            app.throw
                .validate()
                .expect("the slider's top is a valid throw");
            for _ in 0..400 {
                app.update(Message::Adjust {
                    steps: -1,
                    coarse: true,
                });
            }
            assert_eq!(p.get(&app.throw), app.throw_spec(p).min, "{p:?}");
            app.throw
                .validate()
                .expect("the slider's bottom is a valid throw");
            app.update(Message::ResetThrow);
        }
        app.update(Message::Adjust {
            steps: -1,
            coarse: false,
        });
        assert!(app.status.contains("lowest"), "{}", app.status);
    }

    #[test]
    fn tuning_changes_the_design_and_the_flight() {
        let mut app = App::sample();
        let before = app.flight().unwrap().summary;
        settled(
            &mut app,
            &[
                Message::SwitchPanel,
                Message::SelectNext,
                Message::SelectNext,
            ],
        );
        assert_eq!(app.selected_tuning(), Some(TuningParam::AddedMass));
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: true,
            }],
        );
        assert_eq!(app.tuning.arms[0].added_mass_g, 5.0);
        assert!(app.tuning.arms[1].is_zero());
        let tuned = app.tuned_design();
        assert_ne!(tuned, app.design);
        let mass = |d: &Design| d.elements.iter().map(|e| e.mass_kg).sum::<f64>();
        assert!((mass(&tuned) - mass(&app.design) - 0.005).abs() < 1e-12);
        assert!((app.boomerang().mass.mass_kg - mass(&tuned)).abs() < 1e-12);
        assert_ne!(app.flight().unwrap().summary, before);
        settled(&mut app, &[Message::ResetTuning]);
        assert!(!app.tuning.is_zero(), "R asks first");
        assert_eq!(app.overlay, Overlay::Confirm(Question::RemoveTuning));
        settled(&mut app, &[Message::Yes]);
        assert!(app.tuning.is_zero());
        assert_eq!(app.flight().unwrap().summary, before);
    }

    #[test]
    fn the_arm_chooser_moves_between_arms() {
        let mut app = App::sample();
        app.update(Message::SwitchPanel);
        app.update(Message::SelectPrevious);
        assert_eq!(app.selected_tuning(), None);
        app.update(Message::Adjust {
            steps: 1,
            coarse: false,
        });
        assert_eq!(app.arm_name(), "dingle");
        app.update(Message::NextArm);
        assert_eq!(app.arm_name(), "lift");
        app.update(Message::PreviousArm);
        assert_eq!(app.arm, 1);
    }

    #[test]
    fn reset_brings_back_the_starting_throw_and_its_flight() {
        let mut app = App::sample();
        let start = app.flight().unwrap().summary;
        settled(
            &mut app,
            &[
                Message::SelectNext,
                Message::Adjust {
                    steps: 3,
                    coarse: true,
                },
            ],
        );
        assert_ne!(app.throw, app.start_throw);
        settled(&mut app, &[Message::ResetThrow]);
        assert_eq!(app.throw, app.start_throw);
        assert_eq!(app.flight().unwrap().summary, start);
    }

    #[test]
    fn the_preset_toggles_and_keeps_the_environment() {
        let mut app = App::sample();
        app.config.gravity_m_s2 = 9.7;
        settled(&mut app, &[Message::TogglePreset]);
        assert_eq!(app.preset(), Some(Preset::Fine));
        assert_eq!(app.config.gravity_m_s2, 9.7);
        settled(&mut app, &[Message::TogglePreset]);
        assert_eq!(app.preset(), Some(Preset::Coarse));
    }

    #[test]
    fn m_switches_to_the_rigid_body_and_back_to_the_same_hess_steps() {
        let mut app = App::sample();
        settled(&mut app, &[Message::TogglePreset]);
        let hess = app.flight().unwrap().summary;
        settled(&mut app, &[Message::ToggleModel]);
        assert_eq!(app.config.model, Model::Rigid);
        assert_eq!(app.config.dt_s, crate::sim::rigid::DEFAULT_DT_S);
        let rigid = app.flight().unwrap();
        assert_eq!(rigid.model, Model::Rigid);
        assert_ne!(rigid.summary, hess, "the rigid body flies its own flight");
        settled(&mut app, &[Message::ToggleModel]);
        assert_eq!(app.config.model, Model::Hess);
        assert_eq!(
            app.preset(),
            Some(Preset::Fine),
            "Hess's fine steps come back"
        );
        assert_eq!(app.flight().unwrap().summary, hess);
        // Undo goes back to the rigid body, and again to Hess's model.
        settled(&mut app, &[Message::Undo]);
        assert_eq!(app.config.model, Model::Rigid);
    }

    #[test]
    fn the_preview_flies_one_step_each_way_and_follows_the_selection() {
        let mut app = App::sample();
        let p = app.preview().expect("the sample computes its preview");
        assert_eq!(p.down.unwrap().value, 20.5);
        assert_eq!(p.up.unwrap().value, 21.5);
        let predicted = p.up.unwrap().comes_back_m();
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: false,
            }],
        );
        assert_eq!(
            app.flight().unwrap().summary.outcome.distance_m(),
            predicted
        );
        assert!(app.preview().is_none(), "a change invalidates the preview");
        assert!(app.compute_preview());
        assert!(!app.compute_preview(), "computed once");
        app.update(Message::SelectNext);
        assert!(app.preview().is_none());
        // At the top of a slider there is no step up.
        app.throw_row = 0;
        for _ in 0..100 {
            app.update(Message::Adjust {
                steps: 1,
                coarse: true,
            });
        }
        app.settle();
        app.compute_preview();
        assert_eq!(app.preview().unwrap().up, None);
        // The arm chooser has nothing to preview.
        settled(&mut app, &[Message::SwitchPanel, Message::SelectPrevious]);
        app.compute_preview();
        assert_eq!(
            app.preview(),
            Some(Preview {
                down: None,
                up: None,
                best: app.preview().and_then(|p| p.best),
            })
        );
    }

    fn files(throw: &str, design: Option<&str>) -> SavedFiles {
        SavedFiles {
            throw: throw.to_string(),
            design: design.map(str::to_string),
        }
    }

    #[test]
    fn save_is_left_to_the_event_loop_and_a_second_save_says_already_saved() {
        let mut app = App::sample();
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: false,
            }],
        );
        assert_eq!(app.update(Message::Save), Some(Effect::Save));
        app.update(Message::Saved(Ok(files("x.toml", None))));
        assert_eq!(app.status_kind, StatusKind::Done);
        assert_eq!(
            app.status,
            "saved x.toml · fly again: boomsim --design classic2d --throw x.toml"
        );
        assert!(!app.unsaved());
        // Nothing changed: no second copy.
        assert_eq!(app.update(Message::Save), None);
        assert!(
            app.status.starts_with("already saved as x.toml"),
            "{}",
            app.status
        );
        app.update(Message::Saved(Err("disk full".into())));
        assert_eq!(app.status, "not saved: disk full");
    }

    #[test]
    fn the_refly_command_carries_the_model_flags() {
        let mut app = App::sample();
        settled(&mut app, &[Message::TogglePreset]);
        app.config.gravity_m_s2 = 9.7;
        app.config.t_max_s = 20.0;
        assert_eq!(
            app.refly_command(&files("t.toml", Some("d.toml"))),
            "boomsim --design d.toml --throw t.toml --preset fine --gravity 9.7 --t-max 20"
        );
        let mut rigid = App::sample();
        rigid.config = SimConfig::rigid();
        rigid.config.min_range_m = 20.0;
        assert_eq!(
            rigid.refly_command(&files("t.toml", None)),
            "boomsim --design classic2d --throw t.toml --model rigid --min-range 20"
        );
        app.config.dt_s = 0.002;
        assert!(
            app.refly_command(&files("t.toml", None))
                .contains("--dt 0.002 --phases 32 --refresh 3"),
        );
    }

    #[test]
    fn every_change_undoes_and_redoes() {
        let mut app = App::sample();
        let start = app.state();
        let step = Message::Adjust {
            steps: 1,
            coarse: true,
        };
        settled(&mut app, &[step.clone(), Message::SelectNext, step.clone()]);
        settled(&mut app, &[Message::SwitchPanel, step.clone()]);
        settled(&mut app, &[Message::TogglePreset, Message::ResetThrow]);
        let end = app.state();
        assert_eq!(app.history(), (5, 0));
        for _ in 0..5 {
            settled(&mut app, &[Message::Undo]);
        }
        assert_eq!(app.state(), start);
        assert!(
            app.status.starts_with("undid spin 23.0 Hz: caught"),
            "{}",
            app.status
        );
        settled(&mut app, &[Message::Undo]);
        assert_eq!(app.status, "nothing to undo");
        for _ in 0..5 {
            settled(&mut app, &[Message::Redo]);
        }
        assert_eq!(app.state(), end);
        assert_eq!(app.flight().unwrap().summary, {
            let mut fresh = App::sample();
            fresh.throw = end.throw;
            fresh.tuning = end.tuning.clone();
            fresh.config = end.config;
            fresh.boomerang_stale = true;
            fresh.settle();
            fresh.flight().unwrap().summary
        });
        // A new change after an undo drops the redo list.
        settled(&mut app, &[Message::Undo, step]);
        assert_eq!(app.history().1, 0);
    }

    #[test]
    fn quitting_with_unsaved_changes_asks_and_esc_never_quits() {
        let mut app = App::sample();
        app.update(Message::Quit);
        assert!(app.quit, "nothing changed: q quits at once");
        let mut app = App::sample();
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: false,
            }],
        );
        app.update(Message::Quit);
        assert!(!app.quit);
        assert_eq!(app.overlay, Overlay::Confirm(Question::Quit));
        app.update(Message::Close);
        assert_eq!(app.overlay, Overlay::None);
        app.update(Message::Close);
        assert!(!app.quit);
        assert!(app.status.contains("q quits"), "{}", app.status);
        app.update(Message::Quit);
        // A second Ctrl-C (or q) at the question quits.
        app.update(Message::Quit);
        assert!(app.quit);
        // s at the question saves, then quits once the save worked.
        let mut app = App::sample();
        settled(
            &mut app,
            &[
                Message::Adjust {
                    steps: 1,
                    coarse: false,
                },
                Message::Quit,
            ],
        );
        assert_eq!(app.update(Message::SaveAndQuit), Some(Effect::Save));
        assert!(!app.quit);
        app.update(Message::Saved(Ok(files("a.toml", None))));
        assert!(app.quit);
    }

    #[test]
    fn a_typed_value_is_checked_against_the_slider_range() {
        let mut app = App::sample();
        app.update(Message::OpenPrompt);
        for c in "55".chars() {
            app.update(Message::PromptChar(c));
        }
        app.update(Message::PromptSubmit);
        match &app.overlay {
            Overlay::Prompt(p) => assert_eq!(
                p.error.as_deref(),
                Some("55 is outside the slider's range: 2.0 to 40.0 Hz")
            ),
            o => panic!("{o:?}"),
        }
        assert_eq!(app.throw.spin_hz, 21.0);
        app.update(Message::PromptBackspace);
        app.update(Message::PromptBackspace);
        for c in "23.3".chars() {
            app.update(Message::PromptChar(c));
        }
        app.update(Message::PromptSubmit);
        assert_eq!(app.overlay, Overlay::None);
        assert_eq!(app.throw.spin_hz, 23.3);
        app.settle();
        assert!(
            app.status.starts_with("spin 23.3 Hz: caught"),
            "{}",
            app.status
        );
        // Esc cancels.
        app.update(Message::OpenPrompt);
        app.update(Message::PromptChar('9'));
        app.update(Message::Close);
        assert_eq!(app.throw.spin_hz, 23.3);
        app.update(Message::OpenPrompt);
        app.update(Message::PromptChar('-'));
        app.update(Message::PromptSubmit);
        assert!(
            matches!(&app.overlay, Overlay::Prompt(p) if p.error.as_deref() == Some("\"-\" is not a number"))
        );
    }

    #[test]
    fn clicks_select_rows_and_set_gauges_and_the_wheel_steps() {
        let mut app = App::sample();
        app.screen = Rect::new(0, 0, 80, 24);
        let layout = ScreenLayout::new(&app, app.screen);
        let inner = layout.panel_inner();
        // The layout: the aim row, at the left of its label.
        app.update(Message::Click {
            column: inner.x + 2,
            row: inner.y + 3,
        });
        assert_eq!(app.selected_param(), ThrowParam::Aim);
        assert_eq!(
            app.throw, app.start_throw,
            "a click on a label only selects"
        );
        // The right end of the layover gauge sets 90.
        let (start, len) = super::super::view::gauges::gauge_span(inner.width, layout.wide);
        app.update(Message::Click {
            column: inner.x + start + len - 1,
            row: inner.y + 2,
        });
        assert_eq!(app.selected_param(), ThrowParam::Layover);
        assert_eq!(app.throw.layover_deg(), 90.0);
        // The wheel over the spin row steps spin.
        app.update(Message::Wheel {
            column: inner.x + 2,
            row: inner.y,
            up: true,
        });
        assert_eq!(app.throw.spin_hz, 21.5);
        // The tuning tab.
        let tabs = super::super::view::panels::tab_spans(&layout.look, app.panel, layout.panel);
        app.update(Message::Click {
            column: tabs[1].0 + 1,
            row: layout.panel.y,
        });
        assert_eq!(app.panel, Panel::Tuning);
    }

    #[test]
    fn a_job_left_behind_is_dropped() {
        let mut app = App::sample();
        app.update(Message::Adjust {
            steps: 1,
            coarse: false,
        });
        let old = app.next_job().expect("the new state's flight");
        app.update(Message::Adjust {
            steps: 1,
            coarse: false,
        });
        let new = app.next_job().expect("the newer state's flight");
        app.accept(old.run());
        assert!(app.is_stale(), "the old flight does not count");
        app.accept(new.run());
        assert!(!app.is_stale());
        assert_eq!(app.throw.spin_hz, 22.0);
        // Then the preview.
        let preview = app.next_job().expect("the preview");
        assert!(matches!(preview.kind, JobKind::Preview { .. }));
        // Then the flight box's share of returning throws, and nothing more.
        let share = app.next_job().expect("the forgiveness");
        assert!(matches!(share.kind, JobKind::Forgiveness { .. }));
        assert!(app.next_job().is_none(), "each handed out once");
        app.accept(preview.run());
        assert!(app.preview().is_some());
        app.accept(share.run());
        assert!(app.forgiveness().is_some());
        assert!(app.next_job().is_none());
    }

    /// Runs every job the app hands out, here, until it needs none.
    fn run_all(app: &mut App) {
        while let Some(job) = app.next_job() {
            let r = job.run();
            app.accept(r);
        }
    }

    #[test]
    fn a_running_search_shows_how_many_flights_it_has_flown() {
        let mut app = App::sample();
        app.update(Message::Find);
        // Run the jobs but hold back the search's answer: the search is still "running".
        let mut search = None;
        while let Some(job) = app.next_job() {
            let r = job.run();
            if r.solution.is_some() {
                search = Some(r);
                break;
            }
            app.accept(r);
        }
        let result = search.expect("a search job");
        let flights = result.solution.as_ref().unwrap().as_ref().unwrap().flights;
        assert!(app.show_search_progress());
        assert_eq!(
            app.status,
            format!("searching… {flights} flights (Esc cancels)")
        );
        assert!(!app.show_search_progress(), "no change, no redraw");
        app.accept(result);
        assert!(!app.searching() && !app.show_search_progress());
    }

    #[test]
    fn f_finds_a_throw_that_enter_takes_and_u_undoes() {
        let mut app = App::sample();
        let start = app.throw;
        app.update(Message::Find);
        assert!(app.searching());
        assert!(app.status.starts_with("searching…"), "{}", app.status);
        run_all(&mut app);
        let Overlay::Found(found) = app.overlay.clone() else {
            panic!("no found throw: {}", app.status);
        };
        assert!(found.solution.found, "{:?}", found.solution.summary.outcome);
        assert!(found.solution.summary.outcome.caught_within(0.5));
        // Only layover, aim and the angle to the wind moved, each inside its slider.
        let t = found.solution.throw;
        assert_eq!(
            (t.spin_hz, t.speed_m_s, t.wind_m_s, t.height_m),
            (
                start.spin_hz,
                start.speed_m_s,
                start.wind_m_s,
                start.height_m
            )
        );
        for p in [ThrowParam::Layover, ThrowParam::Aim, ThrowParam::WindAngle] {
            let spec = app.throw_spec(p);
            assert!((spec.min..=spec.max).contains(&p.get(&t)), "{p:?}");
        }
        // Esc discards it.
        app.update(Message::Close);
        assert_eq!(app.throw, start);
        // Again, and Enter takes it; u undoes it.
        app.update(Message::Find);
        run_all(&mut app);
        assert!(matches!(app.overlay, Overlay::Found(_)));
        app.update(Message::Yes);
        app.settle();
        assert_eq!(app.throw, t);
        assert!(
            app.status
                .starts_with("found throw taken (u undoes it): caught"),
            "{}",
            app.status
        );
        assert!(app.flight().unwrap().summary.outcome.caught_within(0.5));
        app.update(Message::Undo);
        app.settle();
        assert_eq!(app.throw, start);
    }

    #[test]
    fn the_best_step_is_the_best_of_every_throw_slider() {
        let mut app = App::sample();
        let best = app.preview().and_then(|p| p.best).expect("a best step");
        // Check it against every one-step flight.
        let sim = Simulator::new(app.boomerang(), &app.config).unwrap();
        for p in ThrowParam::ALL {
            for dir in [-1, 1] {
                let mut t = app.throw;
                let v = app.throw_spec(p).step(p.get(&t), dir, false);
                p.set(&mut t, v);
                let r = sim.fly_summary(&t).unwrap().outcome;
                assert!(
                    !r.is_better_than(&best.outcome),
                    "{p:?} {dir}: {r:?} beats {best:?}"
                );
            }
        }
        // It follows the state.
        app.update(Message::Adjust {
            steps: 1,
            coarse: true,
        });
        assert!(app.preview().is_none());
        app.compute_preview();
        assert!(app.preview().unwrap().best.is_some());
    }

    #[test]
    fn esc_cancels_a_search() {
        let mut app = App::sample();
        app.update(Message::Find);
        let job = app.next_job().expect("the search");
        app.update(Message::Close);
        assert!(!app.searching());
        assert_eq!(app.status, "search cancelled (Esc)");
        app.accept(job.run());
        assert_eq!(
            app.overlay,
            Overlay::None,
            "a cancelled search shows nothing"
        );
    }
}
