//! The terminal UI's model and its update: the [`App`] state, the [`Message`]s that change it,
//! and [`App::update`], which never touches the terminal or the filesystem.
//!
//! Changing the throw or the tuning only marks the flight stale; [`App::settle`] re-simulates
//! once, however many messages came before it. The event loop drains every pending key before
//! settling, so holding a key down never queues up simulations of states already left behind.
//! Saving is an [`Effect`] that the event loop performs and answers with [`Message::Saved`].

use crate::design::{Boomerang, Design, Tuning};
use crate::scenario::Scenario;
use crate::sim::{
    Flight, FlightSummary, Preset, SimConfig, SimError, Simulator, Throw, ThrowParam,
};

use super::sliders::{SliderSpec, TuningParam, throw_spec};

/// Which panel the sliders show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// The eight throw parameters.
    Throw,
    /// The per-arm field adjustments.
    Tuning,
}

/// Rows of the tuning panel: the arm chooser, then the four adjustments.
pub const TUNING_ROWS: usize = 1 + TuningParam::ALL.len();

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
    /// Back to the throw the UI started with.
    ResetThrow,
    /// Back to the untuned design.
    ResetTuning,
    /// Save the throw (and the tuned design) to files.
    Save,
    /// Show or hide the help overlay.
    ToggleHelp,
    /// Switch between Unicode plots and plain ASCII.
    ToggleAscii,
    /// Leave the UI.
    Quit,
    /// The outcome of a save: the status line to show, or the error.
    Saved(Result<String, String>),
}

/// Work the event loop does on the model's behalf (the model itself does no I/O).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Effect {
    /// Write the current throw (and tuned design) to new files, then send [`Message::Saved`].
    Save,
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

/// What one fine step of the selected slider would do: the value it would reach and how far
/// from the thrower the boomerang would then come back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// The slider's value after the step.
    pub value: f64,
    /// [`return_distance_m`] of the flight after the step.
    pub comes_back_m: Option<f64>,
}

/// One fine step each way from the current value of the selected slider (`None` at an end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preview {
    /// One step down.
    pub down: Option<StepOutcome>,
    /// One step up.
    pub up: Option<StepOutcome>,
}

/// Everything a preview depends on.
#[derive(Debug, Clone, PartialEq)]
struct PreviewKey {
    panel: Panel,
    row: usize,
    arm: usize,
    throw: Throw,
    tuning: Tuning,
    config: SimConfig,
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
    /// Whether the help overlay is shown.
    pub help: bool,
    /// Plain-ASCII plots and borders, for terminals or fonts without Braille and box drawing.
    pub ascii: bool,
    /// The status line.
    pub status: String,
    /// How the status line reads.
    pub status_kind: StatusKind,
    /// Set when the user asked to leave.
    pub quit: bool,
    throw_specs: [SliderSpec; 8],
    boomerang: Boomerang,
    flight: Flight,
    boomerang_stale: bool,
    flight_stale: bool,
    /// What the last change was, for the status line once the flight is re-simulated.
    change: Option<String>,
    /// The flight's summary before the pending changes.
    summary_before: Option<FlightSummary>,
    /// The last preview computed, and what it was computed for.
    preview: Option<(PreviewKey, Preview)>,
    /// How many flights [`App::settle`] has simulated.
    simulations: u64,
}

/// The opening status line.
pub const WELCOME: &str =
    "←/→ change the selected value · ↑/↓ select · Tab tuning · ? help · q quit";

impl App {
    /// The UI on a scenario: its design untuned, its throw, its settings. Simulates once, and
    /// fails if the settings are refused or that flight fails.
    pub fn new(scenario: Scenario, ascii: bool) -> Result<App, SimError> {
        let Scenario {
            design,
            design_source,
            throw,
            config,
        } = scenario;
        let throw_specs =
            ThrowParam::ALL.map(|p| throw_spec(p).including(p.get(&throw), p.limits()));
        let boomerang = design.boomerang();
        let flight = simulate(&boomerang, &throw, &config)?;
        Ok(App {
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
            help: false,
            ascii,
            status: WELCOME.to_string(),
            status_kind: StatusKind::Info,
            quit: false,
            throw_specs,
            boomerang,
            flight,
            boomerang_stale: false,
            flight_stale: false,
            change: None,
            summary_before: None,
            preview: None,
            simulations: 1,
        })
    }

    /// The built-in classic2d with its sample throw on the default preset: the UI `boomsim`
    /// opens with no options.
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
        let mut app = App::new(scenario, false).expect("the sample flies");
        app.compute_preview();
        app
    }

    /// The flight of the current throw and tuning (as of the last [`App::settle`]).
    pub fn flight(&self) -> &Flight {
        &self.flight
    }

    /// The tuned boomerang being flown (as of the last [`App::settle`]).
    pub fn boomerang(&self) -> &Boomerang {
        &self.boomerang
    }

    /// How many flights have been simulated for the screen (previews not counted).
    pub fn simulations(&self) -> u64 {
        self.simulations
    }

    /// Whether a change is waiting for [`App::settle`].
    pub fn is_stale(&self) -> bool {
        self.flight_stale || self.boomerang_stale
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

    /// Applies a message. Returns the I/O the event loop must do for it, if any.
    pub fn update(&mut self, message: Message) -> Option<Effect> {
        match message {
            Message::SelectPrevious => self.select(-1),
            Message::SelectNext => self.select(1),
            Message::Adjust { steps, coarse } => self.adjust(steps, coarse),
            Message::SwitchPanel => {
                self.panel = match self.panel {
                    Panel::Throw => Panel::Tuning,
                    Panel::Tuning => Panel::Throw,
                };
                self.info(match self.panel {
                    Panel::Throw => "throw: ↑/↓ select, ←/→ change · Tab tuning".to_string(),
                    Panel::Tuning => format!(
                        "tuning the {} arm: ↑/↓ select, ←/→ change · [ ] other arm · Tab throw",
                        self.arm_name()
                    ),
                });
            }
            Message::PreviousArm => self.change_arm(-1),
            Message::NextArm => self.change_arm(1),
            Message::TogglePreset => {
                let next = match self.preset() {
                    Some(Preset::Coarse) => Preset::Fine,
                    _ => Preset::Coarse,
                };
                let p = SimConfig::preset(next);
                self.config.dt_s = p.dt_s;
                self.config.phases = p.phases;
                self.config.refresh = p.refresh;
                self.changed(format!(
                    "preset {} (Δt {} s, {} spin phases)",
                    next.name(),
                    p.dt_s,
                    p.phases
                ));
                self.flight_stale = true;
            }
            Message::ResetThrow => {
                if self.throw == self.start_throw {
                    self.info("the throw is already the starting throw".to_string());
                } else {
                    self.throw = self.start_throw;
                    self.changed("throw reset".to_string());
                    self.flight_stale = true;
                }
            }
            Message::ResetTuning => {
                if self.tuning.is_zero() {
                    self.info("the boomerang is not tuned".to_string());
                } else {
                    self.tuning = Tuning::none(self.design.arms.len());
                    self.changed("tuning reset".to_string());
                    self.boomerang_stale = true;
                }
            }
            Message::Save => return Some(Effect::Save),
            Message::Saved(Ok(text)) => {
                self.status = text;
                self.status_kind = StatusKind::Done;
            }
            Message::Saved(Err(text)) => {
                self.status = format!("not saved: {text}");
                self.status_kind = StatusKind::Error;
            }
            Message::ToggleHelp => self.help = !self.help,
            Message::ToggleAscii => {
                self.ascii = !self.ascii;
                self.info(
                    if self.ascii {
                        "plain ASCII plots and borders"
                    } else {
                        "Unicode plots and borders"
                    }
                    .to_string(),
                );
            }
            Message::Quit => self.quit = true,
        }
        None
    }

    /// Re-simulates if anything changed since the last flight, and writes the change and its
    /// effect on the return into the status line.
    pub fn settle(&mut self) {
        if self.boomerang_stale {
            self.boomerang = self.tuned_design().boomerang();
            self.boomerang_stale = false;
            self.flight_stale = true;
        }
        if !self.flight_stale {
            return;
        }
        self.simulations += 1;
        self.flight_stale = false;
        match simulate(&self.boomerang, &self.throw, &self.config) {
            Ok(flight) => self.flight = flight,
            Err(e) => {
                // The screen keeps the last flight that flew; the status line says why this
                // one did not.
                self.change = None;
                self.summary_before = None;
                self.status = format!("this throw cannot be flown: {e}");
                self.status_kind = StatusKind::Error;
                return;
            }
        }
        if let (Some(change), Some(before)) = (self.change.take(), self.summary_before.take()) {
            self.status = format!(
                "{change}: {}",
                describe_effect(&before, &self.flight.summary)
            );
            self.status_kind = StatusKind::Info;
        }
    }

    fn preview_key(&self) -> PreviewKey {
        PreviewKey {
            panel: self.panel,
            row: match self.panel {
                Panel::Throw => self.throw_row,
                Panel::Tuning => self.tuning_row,
            },
            arm: self.arm,
            throw: self.throw,
            tuning: self.tuning.clone(),
            config: self.config,
        }
    }

    /// The preview of the selected slider, if it has been computed for the current state.
    pub fn preview(&self) -> Option<Preview> {
        match &self.preview {
            Some((key, p)) if !self.is_stale() && *key == self.preview_key() => Some(*p),
            _ => None,
        }
    }

    /// Computes the preview of the selected slider (two more simulations) unless it is already
    /// there. Returns whether anything new was computed, i.e. whether the screen should be drawn
    /// again. The event loop calls this only when no key is waiting, so it never delays a key.
    pub fn compute_preview(&mut self) -> bool {
        if self.is_stale() || self.preview().is_some() {
            return false;
        }
        let key = self.preview_key();
        let outcome = |app: &App, steps: i32| -> Option<StepOutcome> {
            match app.panel {
                Panel::Throw => {
                    let p = app.selected_param();
                    let old = p.get(&app.throw);
                    let value = app.throw_spec(p).step(old, steps, false);
                    if value == old {
                        return None;
                    }
                    let mut throw = app.throw;
                    p.set(&mut throw, value);
                    let flight = simulate(&app.boomerang, &throw, &app.config).ok()?;
                    Some(StepOutcome {
                        value,
                        comes_back_m: return_distance_m(&flight.summary),
                    })
                }
                Panel::Tuning => {
                    let p = app.selected_tuning()?;
                    let mut tuning = app.tuning.clone();
                    let arm = tuning.arms.get_mut(app.arm)?;
                    let old = p.get(arm);
                    let value = p.spec().step(old, steps, false);
                    if value == old {
                        return None;
                    }
                    p.set(arm, value);
                    let boomerang = app.design.tuned(&tuning).boomerang();
                    let flight = simulate(&boomerang, &app.throw, &app.config).ok()?;
                    Some(StepOutcome {
                        value,
                        comes_back_m: return_distance_m(&flight.summary),
                    })
                }
            }
        };
        let preview = Preview {
            down: outcome(self, -1),
            up: outcome(self, 1),
        };
        self.preview = Some((key, preview));
        true
    }

    /// The name of the arm being tuned.
    pub fn arm_name(&self) -> &str {
        self.design
            .arms
            .get(self.arm)
            .map_or("?", |a| a.name.as_str())
    }

    fn info(&mut self, text: String) {
        self.status = text;
        self.status_kind = StatusKind::Info;
    }

    /// Notes a change of the simulated state for the status line.
    fn changed(&mut self, what: String) {
        if self.summary_before.is_none() {
            self.summary_before = Some(self.flight.summary);
        }
        self.change = Some(what);
    }

    fn select(&mut self, by: isize) {
        let (row, rows) = match self.panel {
            Panel::Throw => (&mut self.throw_row, ThrowParam::ALL.len()),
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

    fn adjust(&mut self, steps: i32, coarse: bool) {
        match self.panel {
            Panel::Throw => {
                let p = self.selected_param();
                let spec = self.throw_spec(p);
                let old = p.get(&self.throw);
                let new = spec.step(old, steps, coarse);
                if new == old {
                    let end = if steps > 0 { "highest" } else { "lowest" };
                    self.info(format!(
                        "{} is at its {end} ({} {})",
                        p.label(),
                        spec.format(new),
                        p.unit()
                    ));
                    return;
                }
                p.set(&mut self.throw, new);
                self.changed(format!("{} {} {}", p.label(), spec.format(new), p.unit()));
                self.flight_stale = true;
            }
            Panel::Tuning => match self.selected_tuning() {
                None => self.change_arm(steps.signum() as isize),
                Some(p) => {
                    let spec = p.spec();
                    let Some(arm) = self.tuning.arms.get_mut(self.arm) else {
                        return;
                    };
                    let old = p.get(arm);
                    let new = spec.step(old, steps, coarse);
                    if new == old {
                        let end = if steps > 0 { "highest" } else { "lowest" };
                        self.info(format!("{} is at its {end}", p.label()));
                        return;
                    }
                    p.set(arm, new);
                    let unit = if p.unit().is_empty() {
                        String::new()
                    } else {
                        format!(" {}", p.unit())
                    };
                    let what = format!(
                        "{}: {} {}{unit}",
                        self.arm_name(),
                        p.label(),
                        spec.format(new)
                    );
                    self.changed(what);
                    self.boomerang_stale = true;
                }
            },
        }
    }
}

/// Flies `throw` through a [`Simulator`] built for this one flight.
fn simulate(
    boomerang: &crate::design::Boomerang,
    throw: &Throw,
    config: &SimConfig,
) -> Result<Flight, SimError> {
    Simulator::new(boomerang, config)?.fly(throw)
}

/// How far from the thrower a flight comes back: the nearer of the catch and the landing point
/// (a boomerang that lands at your feet could have been caught just before).
pub fn return_distance_m(s: &FlightSummary) -> Option<f64> {
    match (s.catch.map(|c| c.distance_m), s.landing_distance_m) {
        (Some(c), Some(l)) => Some(c.min(l)),
        (c, l) => c.or(l),
    }
}

fn describe_effect(before: &FlightSummary, after: &FlightSummary) -> String {
    match (return_distance_m(before), return_distance_m(after)) {
        (Some(b), Some(a)) => {
            let verdict = if a + 0.05 < b {
                "closer"
            } else if a > b + 0.05 {
                "farther"
            } else {
                "about the same"
            };
            format!("comes back {a:.1} m from you ({verdict}; was {b:.1} m)")
        }
        (None, Some(a)) => format!("comes back {a:.1} m from you"),
        (_, None) => format!("does not come down ({})", after.stop.describe()),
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
    fn the_sample_opens_on_the_first_throw_slider_with_its_flight() {
        let app = App::sample();
        assert_eq!(app.selected_param(), ThrowParam::Spin);
        assert_eq!(app.throw, app.design.throw.unwrap());
        assert!(app.flight().samples.len() > 100);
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
        let before = app.flight().summary;
        app.update(Message::Adjust {
            steps: 1,
            coarse: true,
        });
        assert!(app.is_stale());
        assert_eq!(app.throw.spin_hz, 23.0);
        app.settle();
        assert!(!app.is_stale());
        assert_ne!(app.flight().summary, before);
        assert!(
            app.status.starts_with("spin 23.0 Hz: comes back"),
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
        let before = app.flight().summary;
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
        assert_ne!(app.flight().summary, before);
        settled(&mut app, &[Message::ResetTuning]);
        assert!(app.tuning.is_zero());
        assert_eq!(app.flight().summary, before);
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
        let start = app.flight().summary;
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
        assert_eq!(app.flight().summary, start);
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
    fn the_preview_flies_one_step_each_way_and_follows_the_selection() {
        let mut app = App::sample();
        let p = app.preview().expect("the sample computes its preview");
        assert_eq!(p.down.unwrap().value, 20.5);
        assert_eq!(p.up.unwrap().value, 21.5);
        let predicted = p.up.unwrap().comes_back_m;
        settled(
            &mut app,
            &[Message::Adjust {
                steps: 1,
                coarse: false,
            }],
        );
        assert_eq!(return_distance_m(&app.flight().summary), predicted);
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
                up: None
            })
        );
    }

    #[test]
    fn save_is_left_to_the_event_loop() {
        let mut app = App::sample();
        assert_eq!(app.update(Message::Save), Some(Effect::Save));
        app.update(Message::Saved(Ok("saved x.toml".into())));
        assert_eq!(app.status_kind, StatusKind::Done);
        app.update(Message::Saved(Err("disk full".into())));
        assert_eq!(app.status, "not saved: disk full");
    }
}
