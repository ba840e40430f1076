//! The terminal UI's model and its update: the [`App`] state, the [`Message`]s that change it,
//! and [`App::update`], which never touches the terminal or the filesystem.
//!
//! Changing the throw or the tuning only marks the flight stale. The flights themselves are
//! [`Job`]s ([`jobs`]): [`App::next_job`] hands out the one the screen needs next (the flight of
//! the current state first, then the one-step preview), anything may run it (the event loop's
//! worker thread, or [`App::settle`] in place), and [`App::accept`] takes the result, dropping it
//! if the state has moved on meanwhile. So a long flight never blocks a key, and holding a key
//! down never queues up flights of states already left behind.
//!
//! Every change of the throw, the tuning or the preset is recorded for undo (`u`) and redo
//! (Ctrl-R) (`history`). Questions (quit with unsaved changes, remove all tuning), the
//! typed-value prompt and the help are [`Overlay`]s; Esc closes them and never quits. Saving and
//! suspending are [`Effect`]s that the event loop performs.
//!
//! The model never imports the view: what it must know of the screen (the room for a map, the
//! field plot's view of a flight) it asks through [`Geometry`], which the view implements and the UI's
//! entry point hands over; clicks arrive as [`Target`]s the event loop found through the layout.
//!
//! The rooms: [`state`] (the tab, and what undo restores), [`overlay`] (what is drawn over the
//! screen: help, prompt, question, a search's answer), [`status`] (the status line's kinds),
//! [`preview`] (the one-step preview and the best step), [`message`] (what the user asks for),
//! [`jobs`] (the flights, maps and searches, their pool and their scheduling), [`slots`] (the
//! jobs out, one slot per kind), [`tabs`] (the tabs' own state: the Map tab's), `history` (undo),
//! `map_tab` (the Map tab's maps and moves), [`mouse`] (clicks and the wheel), `refly` (the command that
//! flies saved files again), [`other_model`] (the other model's flight after `m`),
//! [`tuning_tab`] and [`tuning_search`] (the Tuning tab and its `f`).

mod history;
pub mod jobs;
mod map_tab;
pub mod message;
pub mod mouse;
pub mod other_model;
pub mod overlay;
pub mod preview;
mod refly;
mod settings;
pub mod slots;
pub mod state;
pub mod status;
pub mod tabs;
#[cfg(test)]
mod tests;
pub mod tuning_search;
pub mod tuning_tab;

use std::sync::Arc;

use ratatui::layout::Rect;

use crate::design::{Boomerang, Design, Param, Tuning, TuningParam};
use crate::scenario::Scenario;
use crate::sim::batch::ScatterStats;
use crate::sim::events::Event;
use crate::sim::solve::SolveSpec;
use crate::sim::{Flight, FlightSummary, Model, Preset, SimConfig, Simulator};
use crate::throw::{Throw, ThrowParam};

use super::sliders::{SliderSpec, param_spec, throw_spec};

use history::Change;
pub use jobs::{
    BatchOutcome, BatchTask, FORGIVENESS_THROWS, FlightJob, Job, JobKind, JobResult, SearchJob,
    SharedSimulator, forgiveness_spec,
};
pub use message::{Effect, Message, SavedFiles};
pub use mouse::Target;
pub use other_model::OtherModel;
pub use overlay::{Found, FoundTuning, Overlay, Prompt, Question};
pub use preview::{BestStep, Preview, PreviewKey, StepOutcome, THROWER_CONTROLS};
use slots::{Slot, Slots};
pub use state::{Panel, State};
pub use status::{StatusKind, WELCOME};
pub use tabs::MapTab;
pub use tuning_tab::TUNING_ROWS;

/// What the model must know of the screen, answered by the view's layout (the model itself
/// never imports the view). `screen` is the terminal's area.
pub trait Geometry: std::fmt::Debug + Send + Sync {
    /// The Map tab's grid, cells across and up, on `screen` (`None`: no room for a map).
    fn map_room(&self, app: &App, screen: Rect) -> Option<(usize, usize)>;
    /// The view (screen metres: x range, y range) that fits `flight` in the field plot on
    /// `screen`, as the field plot draws it (what `z` locks).
    fn field_view(&self, app: &App, flight: &Flight, screen: Rect) -> ([f64; 2], [f64; 2]);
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
    /// The view's answers about the screen.
    geometry: &'static dyn Geometry,
    throw_specs: [SliderSpec; ThrowParam::VARIED],
    boomerang: Arc<Boomerang>,
    /// The simulator of the tuned boomerang with the settings it was built for.
    simulator: (SharedSimulator, SimConfig),
    flight: Result<Flight, String>,
    /// The state the flight on screen is of (`None` before the first).
    flight_state: Option<State>,
    /// The other model's flight, kept when the model was switched ([`other_model`]).
    other_model: Option<OtherModel>,
    boomerang_stale: bool,
    flight_stale: bool,
    /// The jobs out, one slot per kind.
    jobs: Slots,
    /// A search asked for and not yet handed out.
    search_wanted: bool,
    /// The Map tab's own state: its axes and the last map computed.
    pub map_tab: MapTab,
    /// The share of scattered throws that come back, and the state it is of.
    forgiveness: Option<(State, Result<ScatterStats, String>)>,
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
    /// The competition event the flight box scores and `f` searches for, if any (`e`).
    pub event: Option<Event>,
}

impl App {
    /// The UI on a scenario: its design untuned, its throw, its settings, laid out on the screen
    /// by `geometry`. Simulates once. (`App::new`, in the UI's entry point, hands over the
    /// view's layout.)
    pub fn with_geometry(scenario: Scenario, ascii: bool, geometry: &'static dyn Geometry) -> App {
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
            geometry,
            throw_specs,
            boomerang,
            simulator,
            flight: Err("not flown yet".to_string()),
            flight_state: None,
            other_model: None,
            boomerang_stale: false,
            flight_stale: true,
            jobs: Slots::default(),
            search_wanted: false,
            map_tab: MapTab::default(),
            forgiveness: None,
            change: None,
            summary_before: None,
            preview: None,
            undo: Vec::new(),
            redo: Vec::new(),
            last_save: None,
            quit_after_save: false,
            simulations: 0,
            hess_steps: None,
            event: None,
            search_progress: Arc::default(),
        };
        app.settle();
        app
    }

    /// The built-in classic2d with its sample throw on the default preset: the UI `boomsim`
    /// opens with no options, its preview computed.
    pub fn sample_with_geometry(geometry: &'static dyn Geometry) -> App {
        let design = Design::builtin(crate::design::builtin::DEFAULT)
            .expect("the default design is built in");
        let throw = design.throw.expect("the default design has a sample throw");
        let scenario = Scenario {
            design,
            design_source: crate::design::builtin::DEFAULT.to_string(),
            throw,
            config: SimConfig::preset(Preset::Coarse),
        };
        let mut app = App::with_geometry(scenario, false, geometry);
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
        self.flight_stale || self.boomerang_stale || self.jobs.is_out(Slot::Main)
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
            Message::PreviousPanel => {
                let previous = match self.panel {
                    Panel::Throw => Panel::Map,
                    Panel::Tuning => Panel::Throw,
                    Panel::Map => Panel::Tuning,
                };
                self.switch_to(previous);
            }
            Message::ShowPanel(panel) => self.switch_to(panel),
            Message::PreviousArm => self.change_arm(-1),
            Message::NextArm => self.change_arm(1),
            Message::ToggleInflow => self.toggle_inflow(),
            Message::ToggleHand => self.toggle_hand(),
            Message::CycleEvent => self.cycle_event(),
            Message::ToggleModel => {
                let (next, what) = match self.config.model {
                    Model::Hess => {
                        // Hess's step settings are kept for the way back.
                        self.hess_steps =
                            Some((self.config.dt_s, self.config.phases, self.config.refresh));
                        (
                            Model::Rigid,
                            format!(
                                "rigid-body model ({})",
                                crate::present::settings::rigid_step_words(&SimConfig::rigid())
                            ),
                        )
                    }
                    Model::Rigid => (Model::Hess, "Hess's model".to_string()),
                };
                self.record(&what);
                match next {
                    Model::Rigid => {
                        self.config.dt_s = crate::sim::rigid::DEFAULT_DT_S;
                        self.config.rigid_step = crate::sim::RigidStep::Adaptive;
                    }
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
                        self.config.rigid_step = crate::sim::RigidStep::Fixed;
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
                    "preset {} ({})",
                    next.name(),
                    crate::present::steps_words(&p)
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
                    let what = match self.event {
                        Some(e) => format!("searching for the best {} score…", e.label()),
                        None => "searching…".to_string(),
                    };
                    let free = if self.panel == Panel::Tuning {
                        format!("{}, the throw held", self.tuning_search_words())
                    } else {
                        "layover, aim and angle to the wind free".to_string()
                    };
                    self.info(format!(
                        "{what} up to {} flights, {free} (Esc cancels)",
                        SolveSpec::DEFAULT_MAX_FLIGHTS
                    ));
                }
            }
            Message::OpenPrompt => self.open_prompt(),
            Message::PromptChar(c) => {
                if let Overlay::Prompt(p) = &mut self.overlay {
                    // `2,5` is two and a half, as a decimal comma writes it. Letters stay
                    // (a typed `NAME=VALUE`, `dingle.added-mass=12.5`); a value with letters
                    // is refused in words on Enter, never dropped unseen.
                    let c = if c == ',' { '.' } else { c };
                    if p.text.chars().count() < 40 {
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
                self.jobs.forget(Slot::Search);
                self.info("search cancelled (Esc)".to_string());
            }
            Message::Close => match &self.overlay {
                Overlay::None => {
                    self.info("Esc closes the help, a prompt or a question; q quits".to_string())
                }
                // The status line said "Enter takes it": it must not outlive the offer.
                Overlay::Found(found) => {
                    let what = if found.tuning.is_some() {
                        "found tuning discarded (f searches again)"
                    } else {
                        "found throw discarded (f searches again)"
                    };
                    self.overlay = Overlay::None;
                    self.info(what.to_string());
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
                    if let Some(t) = found.tuning {
                        self.record("found tuning");
                        self.tuning = t.tuning;
                        self.changed("found tuning taken (u undoes it)".to_string());
                        self.boomerang_stale = true;
                        return None;
                    }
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
            Message::Click(target) => self.click(target),
            Message::Wheel { target, up } => self.wheel(target, up),
        }
        None
    }

    fn info(&mut self, text: String) {
        self.status = text;
        self.status_kind = StatusKind::Info;
    }

    fn select(&mut self, by: isize) {
        let (row, rows) = match self.panel {
            Panel::Throw | Panel::Map => (&mut self.throw_row, ThrowParam::ALL.len()),
            Panel::Tuning => {
                let rows = self.tuning_rows();
                (&mut self.tuning_row, rows)
            }
        };
        *row = (*row as isize + by).rem_euclid(rows as isize) as usize;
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
            Panel::Tuning => self.tuning_slider(),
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
                let what = crate::present::set_words(p.label(), &spec.format(new), p.unit());
                self.record(&what);
                p.set(&mut self.throw, new);
                self.changed(what);
                self.flight_stale = true;
            }
            Panel::Tuning => self.set_tuning_row(new),
        }
    }

    /// Sets any parameter (a typed `NAME=VALUE`), recording the change.
    fn set_param(&mut self, p: Param, v: f64) {
        if p.get(&self.design, &self.throw, &self.tuning) == v {
            return;
        }
        let what =
            crate::present::set_words(&p.name(&self.design), &param_spec(p).format(v), p.unit());
        self.record(&what);
        p.set(&self.design, &mut self.throw, &mut self.tuning, v);
        self.changed(what);
        if p.is_tuning() {
            self.boomerang_stale = true;
        } else {
            self.flight_stale = true;
        }
    }

    fn adjust(&mut self, steps: i32, coarse: bool) {
        if self.panel == Panel::Tuning && self.tuning_row == 0 {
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
        // `NAME=VALUE` sets any parameter of the registry by its name as typed.
        if let Some((name, value)) = prompt.text.split_once('=') {
            let typed = Param::parse(name, &self.design).and_then(|p| {
                let spec = match p {
                    Param::Throw(t) if ThrowParam::ALL.contains(&t) => self.throw_spec(t),
                    p => param_spec(p),
                };
                spec.parse(value, p.unit())
                    .map(|v| (p, v))
                    .map_err(crate::design::ParamError)
            });
            // A shape value must cut into a design that loads (arms apart, outline whole).
            let typed = typed.and_then(|(p, v)| {
                if let Param::Shape(_) = p {
                    let (mut throw, mut tuning) = (self.throw, self.tuning.clone());
                    p.set(&self.design, &mut throw, &mut tuning, v);
                    if let Err(e) = self.design.try_tuned(&tuning) {
                        return Err(crate::design::ParamError(self.refusal_words(&e)));
                    }
                }
                Ok((p, v))
            });
            match typed {
                Ok((p, v)) => {
                    self.overlay = Overlay::None;
                    self.set_param(p, v);
                }
                Err(e) => {
                    if let Overlay::Prompt(p) = &mut self.overlay {
                        p.error = Some(e.0);
                    }
                }
            }
            return;
        }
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
        let Some(flight) = self.flight() else {
            self.info("no flight to lock the zoom on".to_string());
            return;
        };
        let view = self.geometry.field_view(self, flight, self.screen);
        self.zoom = Some(view);
        self.info(format!(
            "zoom locked at {:.0} m across: shapes compare from step to step (z unlocks)",
            view.0[1] - view.0[0]
        ));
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
}
