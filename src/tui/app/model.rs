//! The terminal UI's model, [`App`]: the design, the throw and the tuning on screen, each tab's
//! own state, the flight on screen and the jobs out for the next, what is drawn over the screen
//! and the status line; how the UI starts on a scenario; and what the view and the event loop
//! read of it. What changes it is `update` (a [`Message`](super::message::Message)) and
//! `schedule` (a job handed out, a result taken); neither touches the terminal or the files.

use std::sync::Arc;

use ratatui::layout::Rect;

use crate::design::{Adjustments, Boomerang, Design, TuningParam};
use crate::input::InputError;
use crate::scenario::Scenario;
use crate::sim::{Flight, FlightSummary, Preset, SimConfig, Simulator};
use crate::study::batch::ScatterStats;
use crate::study::events::Event;
use crate::throw::{Throw, ThrowParam};

use super::super::sliders::SliderSpec;
use super::geometry::Drawn;
use super::history::History;
use super::jobs::SharedSimulator;
use super::message::SavedFiles;
use super::other_model::OtherModel;
use super::overlay::Overlay;
use super::preview::{Preview, PreviewKey};
use super::slots::{Slot, Slots};
use super::state::{Panel, State};
use super::status::{StatusKind, WELCOME};
use super::tabs::{MapTab, ThrowTab, TuningTab};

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
    /// What the Tuning tab sets on top of the design (the arms' field tuning and the shape
    /// values), changed only through [`App::set_tuning`], which cuts it first.
    pub tuning: Adjustments,
    /// The design with [`App::tuning`] applied: cut when the tuning changes, so that a tuning
    /// on screen is always one that cuts.
    tuned: Arc<Design>,
    /// How the flight is simulated.
    pub config: SimConfig,
    /// Which panel the sliders show.
    pub panel: Panel,
    /// The Throw tab's own state: its sliders and the row selected (the Map tab's too).
    pub throw_tab: ThrowTab,
    /// The Tuning tab's own state: the arm tuned and the row selected.
    pub tuning_tab: TuningTab,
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
    /// The screen as last drawn, handed in by the event loop ([`Message::Drawn`]).
    ///
    /// [`Message::Drawn`]: super::message::Message::Drawn
    pub(super) drawn: Drawn,
    pub(super) boomerang: Arc<Boomerang>,
    /// The simulator of the tuned boomerang with the settings it was built for.
    pub(super) simulator: (SharedSimulator, SimConfig),
    pub(super) flight: Result<Flight, String>,
    /// The state the flight on screen is of (`None` before the first).
    pub(super) flight_state: Option<State>,
    /// The other model's flight, kept when the model was switched ([`other_model`]).
    pub(super) other_model: Option<OtherModel>,
    pub(super) boomerang_stale: bool,
    pub(super) flight_stale: bool,
    /// The jobs out, one slot per kind.
    pub(super) jobs: Slots,
    /// A search asked for and not yet handed out.
    pub(super) search_wanted: bool,
    /// The Map tab's own state: its axes and the last map computed.
    pub map_tab: MapTab,
    /// The share of scattered throws that come back, and the state it is of.
    pub(super) forgiveness: Option<(State, Result<ScatterStats, String>)>,
    /// What the last change was, for the status line once the flight is re-simulated.
    pub(super) change: Option<String>,
    /// The flight's summary before the pending changes.
    pub(super) summary_before: Option<Option<FlightSummary>>,
    /// The last preview computed, and what it was computed for.
    pub(super) preview: Option<(PreviewKey, Preview)>,
    /// The changes undo and redo work through.
    pub(super) history: History,
    /// The throw and tuning of the last save, and what it wrote.
    pub(super) last_save: Option<(Throw, Adjustments, SavedFiles)>,
    /// Quit once the save under way has worked.
    pub(super) quit_after_save: bool,
    /// How many flights have been simulated for the screen.
    pub(super) simulations: u64,
    /// Flights the running search has flown (its worker keeps it up to date).
    pub(super) search_progress: Arc<std::sync::atomic::AtomicUsize>,
    /// Hess's step settings (Δt, N, refresh) while the rigid model flies, for `m` back.
    pub(super) hess_steps: Option<(f64, usize, usize)>,
    /// The competition event the flight box scores and `f` searches for, if any (`e`).
    pub event: Option<Event>,
}

impl App {
    /// The UI on a scenario: its design untuned, its throw, its settings. Simulates once. What
    /// it knows of the screen arrives with the first draw ([`Drawn`]).
    pub fn new(scenario: Scenario, ascii: bool) -> App {
        let Scenario {
            design,
            design_source,
            throw,
            config,
        } = scenario;
        let boomerang = Arc::new(design.boomerang());
        let simulator = (Arc::new(Simulator::new(&boomerang, &config)), config);
        let mut app = App {
            tuning: Adjustments::none(design.arms.len()),
            tuned: Arc::new(design.clone()),
            design,
            design_source,
            throw,
            start_throw: throw,
            config,
            panel: Panel::Throw,
            throw_tab: ThrowTab::new(&throw),
            tuning_tab: TuningTab::default(),
            overlay: Overlay::None,
            ascii,
            colour: true,
            light: false,
            zoom: None,
            screen: Rect::new(0, 0, 80, 24),
            status: WELCOME.to_string(),
            status_kind: StatusKind::Info,
            quit: false,
            drawn: Drawn::default(),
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
            history: History::default(),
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
        self.flight_stale || self.boomerang_stale || self.jobs.is_out(Slot::Main)
    }

    /// The design with the current tuning applied.
    pub fn tuned_design(&self) -> &Design {
        &self.tuned
    }

    /// Sets the tuning to `adjustments`, cutting the design with it first: a shape the design
    /// refuses leaves the tuning as it was and is the error. The boomerang is flown again when
    /// the tuning changes.
    pub fn set_tuning(&mut self, adjustments: Adjustments) -> Result<(), InputError> {
        if adjustments == self.tuning {
            return Ok(());
        }
        self.tuned = Arc::new(self.design.adjusted(&adjustments)?);
        self.tuning = adjustments;
        self.boomerang_stale = true;
        Ok(())
    }

    /// The slider of a throw parameter (widened to include the starting throw).
    pub fn throw_spec(&self, p: ThrowParam) -> SliderSpec {
        self.throw_tab.spec(p)
    }

    /// The selected throw parameter.
    pub fn selected_param(&self) -> ThrowParam {
        self.throw_tab.selected()
    }

    /// The selected tuning adjustment, unless the arm chooser is selected.
    pub fn selected_tuning(&self) -> Option<TuningParam> {
        self.tuning_tab.selected_tuning()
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
        self.history.counts()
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

    /// The other model's flight of the throw and tuning on screen, if it was flown just before
    /// the model was switched ([`OtherModel::is_beside`]).
    pub fn other_model(&self) -> Option<&OtherModel> {
        let now = self.state();
        self.other_model.as_ref().filter(|o| o.is_beside(&now))
    }
}
