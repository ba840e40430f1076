//! The model's update: [`App::update`] applies a [`Message`] and returns the [`Effect`] the event
//! loop must carry out for it, if any; it never touches the terminal or the files. Changing the
//! throw or the tuning only marks the flight stale (`schedule` hands out its flight). Every change
//! of the throw, the tuning or the settings is recorded for undo and redo (`history`); the
//! typed-value prompt, the questions and the search's answer are [`Overlay`]s, and Esc closes
//! them and never quits.

use crate::design::{Adjustments, Param};
use crate::sim::{Model, Preset, SimConfig};
use crate::study::solve::SolveSpec;
use crate::throw::ThrowParam;

use super::super::sliders::{SliderSpec, param_spec};
use super::geometry::Drawn;
use super::message::{Effect, Message};
use super::model::App;
use super::overlay::{Overlay, Prompt, Question};
use super::slots::Slot;
use super::state::{Panel, State};
use super::status::StatusKind;

impl App {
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
                    self.set_tuning(Adjustments::none(self.design.arms.len()))
                        .expect("a design untuned is the design");
                    self.changed("tuning removed (u undoes it)".to_string());
                    self.boomerang_stale = true;
                }
                Overlay::Found(_) => {
                    let Overlay::Found(found) = std::mem::replace(&mut self.overlay, Overlay::None)
                    else {
                        return None;
                    };
                    if let Some(t) = found.tuning {
                        if !self.take_tuning(t.tuning, "found tuning", "not taken") {
                            return None;
                        }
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
            Message::Drawn(drawn) => return self.take_drawn(drawn),
            Message::Click(target) => self.click(target),
            Message::Wheel { target, up } => self.wheel(target, up),
        }
        None
    }

    /// Takes the screen as the view just drew it. On the Map tab, a map of another size is then
    /// needed: the event loop hands out the jobs and draws again.
    fn take_drawn(&mut self, drawn: Drawn) -> Option<Effect> {
        let resized = drawn.map_room != self.drawn.map_room;
        self.drawn = drawn;
        (resized && self.panel == Panel::Map).then_some(Effect::Reschedule)
    }

    /// Puts `text` in the status line as plain information.
    pub(super) fn info(&mut self, text: String) {
        self.status = text;
        self.status_kind = StatusKind::Info;
    }

    /// Says in the status line what was refused and why.
    pub(super) fn error(&mut self, text: String) {
        self.status = text;
        self.status_kind = StatusKind::Error;
    }

    /// Sets the tuning as one change named `what`, recorded for undo. A tuning the design
    /// refuses is not set, and the status line says `{refused}: {what}: why`. Whether it was set.
    pub(super) fn take_tuning(&mut self, tuning: Adjustments, what: &str, refused: &str) -> bool {
        let before = self.state();
        if let Err(e) = self.set_tuning(tuning) {
            let words = format!("{refused}: {what}: {}", self.refusal_words(&e));
            self.error(words);
            return false;
        }
        self.history.record(before, what);
        true
    }

    fn select(&mut self, by: isize) {
        match self.panel {
            Panel::Throw | Panel::Map => self.throw_tab.select(by),
            Panel::Tuning => self.tuning_tab.select(&self.design, by),
        }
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
    pub(super) fn set_selected(&mut self, new: f64) {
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
        let (mut throw, mut tuning) = (self.throw, self.tuning.clone());
        p.set(&self.design, &mut throw, &mut tuning, v);
        if !self.take_tuning(tuning, &what, "not set") {
            return;
        }
        self.throw = throw;
        self.changed(what);
        if p.is_tuning() {
            self.boomerang_stale = true;
        } else {
            self.flight_stale = true;
        }
    }

    /// Moves the selected slider by `steps` fine (or coarse) steps; on the arm chooser, to
    /// another arm.
    pub(super) fn adjust(&mut self, steps: i32, coarse: bool) {
        if self.panel == Panel::Tuning && self.tuning_tab.row == 0 {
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
                    if let Err(e) = self.design.adjusted(&tuning) {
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
        let Some(view) = self.drawn.field_view.filter(|_| self.flight().is_some()) else {
            self.info("no flight to lock the zoom on".to_string());
            return;
        };
        self.zoom = Some(view);
        self.info(format!(
            "zoom locked at {:.0} m across: shapes compare from step to step (z unlocks)",
            view.0[1] - view.0[0]
        ));
    }

    /// Shows `panel`, saying its keys in the status line.
    pub(super) fn switch_to(&mut self, panel: Panel) {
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

    /// Records the state before a change, for undo.
    pub(super) fn record(&mut self, what: &str) {
        let before = self.state();
        self.history.record(before, what);
    }

    /// Notes a change of the simulated state for the status line.
    pub(super) fn changed(&mut self, what: String) {
        if self.summary_before.is_none() {
            self.summary_before = Some(self.flight().map(|f| f.summary));
        }
        self.change = Some(what);
    }

    /// Puts `state` back (undo, redo). Its tuning cut when it was set, so it cuts again; were
    /// it refused, the tuning stays and the status says why.
    fn restore(&mut self, state: State) {
        if let Err(e) = self.set_tuning(state.tuning) {
            let words = format!("tuning not restored: {}", self.refusal_words(&e));
            self.error(words);
        }
        self.throw = state.throw;
        self.config = state.config;
        self.flight_stale = true;
    }

    fn undo_redo(&mut self, undo: bool) {
        let verb = if undo { "undid" } else { "redid" };
        let now = self.state();
        let Some(change) = self.history.step(undo, now) else {
            self.info(if undo {
                "nothing to undo".to_string()
            } else {
                "nothing to redo".to_string()
            });
            return;
        };
        self.changed(format!("{verb} {}", change.what));
        self.restore(change.before);
    }
}
