//! The Tuning tab's part of the model: what its rows set (a value of the arm tuned, or of every
//! arm at once: the registry's `all.*` parameters, one offset added to each arm, so that the
//! arms' differences stay; or a plan-form value), the rows' sliders, setting one (refused in
//! words where the design cannot take it), and the best one step over the tuning values with the
//! throw held (every value of every arm, and of all arms at once, one fine step each way). The
//! tab's own state, the arm and the row selected, is [`TuningTab`].

use std::sync::Arc;

use crate::design::{Param, ShapeParam, ShapeTarget, TuningParam};
use crate::sim::Simulator;

use super::super::sliders::{SliderSpec, param_spec};
use super::jobs::FlightJob;
use super::model::App;
use super::tabs::TuningTab;

impl App {
    /// The arm chooser's places ([`TuningTab::arm_choices`]).
    pub fn arm_choices(&self) -> usize {
        TuningTab::arm_choices(&self.design)
    }

    /// Whether the tuning rows tune every arm at once.
    pub fn all_arms(&self) -> bool {
        self.tuning_tab.all_arms(&self.design)
    }

    /// The parameter a tuning row sets: `value` of the arm being tuned, or of all arms.
    pub fn tuning_param(&self, value: TuningParam) -> Param {
        self.tuning_tab.param(&self.design, value)
    }

    /// The plan-form rows of the arm chosen (or of all arms), after the tuning values
    /// ([`TuningTab::shape_rows`]).
    pub fn shape_rows(&self) -> Vec<ShapeParam> {
        self.tuning_tab.shape_rows(&self.design)
    }

    /// How many rows the Tuning tab has: the arm chooser, the tuning values, the plan form's.
    pub fn tuning_rows(&self) -> usize {
        self.tuning_tab.rows(&self.design)
    }

    /// The selected plan-form row's value, if a plan-form row is selected.
    pub fn selected_shape(&self) -> Option<ShapeParam> {
        self.tuning_tab.selected_shape(&self.design)
    }

    /// The parameter of the selected tuning row (a tuning value of the arm chosen or of all
    /// arms, or a plan-form value), unless the arm chooser is selected.
    pub fn selected_row_param(&self) -> Option<Param> {
        if let Some(p) = self.selected_shape() {
            return Some(Param::Shape(p));
        }
        let value = self.selected_tuning()?;
        if self.tuning.arms.get(self.tuning_tab.arm).is_none() && !self.all_arms() {
            return None;
        }
        Some(self.tuning_param(value))
    }

    /// A row's label: `twist`, or a plan-form value's (`length`, `elbow`).
    pub fn row_label(p: Param) -> &'static str {
        match p {
            Param::Arm { value, .. } | Param::AllArms(value) => value.label(),
            Param::Shape(s) => s.info().meta.label,
            Param::Throw(t) => t.label(),
        }
    }

    /// The name of the arm being tuned, or "all arms".
    pub fn arm_name(&self) -> &str {
        self.tuning_tab.arm_name(&self.design)
    }

    /// The arm's own value that a row's change adds to (all arms: the arms' mean), as the
    /// registry gives it ([`TuningParam::base`]).
    pub fn tuning_base(&self, value: TuningParam) -> f64 {
        let arms = self.design.arms.len();
        if self.all_arms() {
            (0..arms).map(|a| value.base(&self.design, a)).sum::<f64>() / arms as f64
        } else {
            value.base(&self.design, self.tuning_tab.arm)
        }
    }

    /// `[` / `]` (and ←/→ on the arm chooser): the previous or next arm, after the last one
    /// all arms at once, then the first again.
    pub(super) fn change_arm(&mut self, by: isize) {
        self.tuning_tab.change_arm(&self.design, by);
        let arms = self.design.arms.len();
        if self.all_arms() {
            self.info(format!(
                "tuning all {arms} arms at once: a change adds the same offset to every arm"
            ));
        } else {
            self.info(format!(
                "tuning the {} arm ({} of {arms})",
                self.arm_name(),
                self.tuning_tab.arm + 1
            ));
        }
    }

    /// The selected tuning row's slider: its label, spec, value and unit (`None` on the arm
    /// chooser).
    pub(super) fn tuning_slider(&self) -> Option<(String, SliderSpec, f64, &'static str)> {
        let p = self.selected_row_param()?;
        let whose = match p {
            Param::Shape(ShapeParam {
                target: ShapeTarget::Design,
                ..
            }) => String::new(),
            _ => format!("{} ", self.arm_name()),
        };
        Some((
            format!("{whose}{}", Self::row_label(p)),
            param_spec(p),
            p.get(&self.design, &self.throw, &self.tuning),
            p.unit(),
        ))
    }

    /// Sets the selected tuning row to `new`, recording the change (all arms: every arm moves by
    /// the same offset). A plan-form value that the design refuses (arms overlapping at the hub,
    /// an outline crossing itself) is not set; the status line says why.
    pub(super) fn set_tuning_row(&mut self, new: f64) {
        let Some(p) = self.selected_row_param() else {
            return;
        };
        if new == p.get(&self.design, &self.throw, &self.tuning) {
            return;
        }
        let mut tuning = self.tuning.clone();
        let mut throw = self.throw;
        p.set(&self.design, &mut throw, &mut tuning, new);
        let spec = param_spec(p);
        let what = match p {
            Param::Shape(s) => {
                crate::present::set_words(&s.name(&self.design), &spec.format(new), p.unit())
            }
            _ => crate::present::offset_words(
                self.arm_name(),
                Self::row_label(p),
                // The offset as the row shows it: back at none "0", never "+0".
                spec.format(new).parse::<f64>().unwrap_or(new),
                p.unit(),
            ),
        };
        if !self.take_tuning(tuning, &what, "not set") {
            return;
        }
        self.changed(what);
        self.boomerang_stale = true;
    }

    /// Why a change was refused, as the UI says it: without the design file's path (the
    /// header names the design), and with what can be done here. The strips' start has no
    /// slider, so the advice to move it says how to type it (`all.strips-start=5.9`).
    pub(super) fn refusal_words(&self, e: &impl std::fmt::Display) -> String {
        let text = e.to_string();
        let text = text
            .strip_prefix(&format!("{}: ", self.design_source))
            .unwrap_or(&text);
        let start = Param::parse("all.strips-start", &self.design)
            .map(|p| p.get(&self.design, &self.throw, &self.tuning));
        match start {
            Ok(cm) => text.replace(
                "start the strips farther out (strips_start_cm) or open the angle between the arms",
                &format!(
                    "open the angle between the arms again, or start the strips farther out: \
                     Enter, then all.strips-start={}",
                    crate::units::fmt_num((cm + 1.0).round())
                ),
            ),
            Err(_) => text.to_string(),
        }
    }

    /// The flight with `p` moved `steps` fine steps and the throw held, and `p`'s value then;
    /// `None` at the slider's end (or where the step changes no arm).
    pub(super) fn tuning_step_flight(&self, p: Param, steps: i32) -> Option<(f64, FlightJob)> {
        let old = p.get(&self.design, &self.throw, &self.tuning);
        let value = param_spec(p).step(old, steps, false);
        if value == old {
            return None;
        }
        let mut throw = self.throw;
        let mut tuning = self.tuning.clone();
        p.set(&self.design, &mut throw, &mut tuning, value);
        if tuning == self.tuning {
            return None;
        }
        // A plan-form step the design refuses is no step.
        let boomerang = self.design.adjusted(&tuning).ok()?.boomerang();
        Some((
            value,
            FlightJob {
                simulator: Arc::new(Simulator::new(&boomerang, &self.config)),
                throw: self.throw,
            },
        ))
    }

    /// The Tuning tab's best-step candidates: every tuning value of every arm and of all arms
    /// at once, one fine step each way, the throw held.
    pub(super) fn tuning_step_candidates(&self) -> (Vec<(Param, i32)>, Vec<FlightJob>) {
        let arms = self.design.arms.len();
        let mut steps = Vec::new();
        let mut flights = Vec::new();
        for value in TuningParam::ALL {
            let each = (0..arms).map(|arm| Param::Arm { arm, value });
            let all = (arms > 1).then_some(Param::AllArms(value));
            for p in each.chain(all) {
                for dir in [-1, 1] {
                    if let Some((_, flight)) = self.tuning_step_flight(p, dir) {
                        steps.push((p, dir));
                        flights.push(flight);
                    }
                }
            }
        }
        (steps, flights)
    }
}

#[cfg(test)]
mod tests {
    use crate::design::{Param, TuningParam};
    use crate::sim::Simulator;
    use crate::tui::app::{App, Message, Panel};

    fn step(app: &mut App, steps: i32) {
        app.update(Message::Adjust {
            steps,
            coarse: false,
        });
        app.settle();
    }

    /// The chooser goes round the arms and then all arms at once; a step there adds one offset
    /// to every arm, so that the arms' differences stay; undo takes it back.
    #[test]
    fn all_arms_adds_one_offset_to_every_arm_and_undo_takes_it_back() {
        let mut app = App::sample();
        app.update(Message::ShowPanel(Panel::Tuning));
        // Twist: the lift arm one step up, then all arms one step up.
        step(&mut app, 1);
        assert_eq!(app.arm_name(), "lift");
        app.update(Message::NextArm);
        assert_eq!(app.arm_name(), "dingle");
        app.update(Message::NextArm);
        assert!(app.all_arms());
        assert_eq!(app.arm_name(), "all arms");
        assert_eq!(
            app.tuning_param(TuningParam::Twist),
            Param::AllArms(TuningParam::Twist)
        );
        // The row shows the arms' mean change.
        let (_, _, value, _) = app.selected_slider().expect("a slider");
        assert_eq!(value, 0.25);
        step(&mut app, 1);
        assert_eq!(app.tuning.arms[0].twist_deg, 1.0);
        assert_eq!(app.tuning.arms[1].twist_deg, 0.5);
        assert!(
            // The mean change as it is (issue 30 §2: it used to read +0.8).
            app.status.starts_with("all arms: twist +0.75 °: "),
            "{}",
            app.status
        );
        // The flight is the tuned boomerang's.
        let tuned = app.design.adjusted(&app.tuning).expect("cuts").boomerang();
        let sim = Simulator::new(&tuned, &app.config).expect("flies");
        let want = sim.fly_summary(&app.throw).expect("flies");
        assert_eq!(app.flight().expect("flown").summary, want);
        // The base under the row is the arms' mean twist: (−1.5 + 3) / 2.
        assert!((app.tuning_base(TuningParam::Twist) - 0.75).abs() < 1e-12);
        app.update(Message::Undo);
        app.settle();
        assert_eq!(app.tuning.arms[0].twist_deg, 0.5);
        assert_eq!(app.tuning.arms[1].twist_deg, 0.0);
        // Round again to the first arm.
        app.update(Message::NextArm);
        assert_eq!(app.arm_name(), "lift");
        app.update(Message::PreviousArm);
        assert!(app.all_arms());
    }

    /// At an end of the adjustment's range every arm stops there: all arms at +10° twist
    /// leave no arm past it.
    #[test]
    fn all_arms_stops_each_arm_at_the_limit() {
        let mut app = App::sample();
        app.update(Message::ShowPanel(Panel::Tuning));
        app.tuning_tab.arm = app.design.arms.len();
        for _ in 0..30 {
            app.update(Message::Adjust {
                steps: 1,
                coarse: true,
            });
        }
        app.settle();
        let max = TuningParam::Twist.limits().max;
        assert!(app.tuning.arms.iter().all(|t| t.twist_deg == max));
        step(&mut app, 1);
        assert!(app.status.contains("at its highest"), "{}", app.status);
    }

    /// The Tuning tab's best step is the best of every tuning value's step, of one arm and of
    /// all arms, with the throw held; it never names a throw slider.
    #[test]
    fn the_tuning_best_step_is_the_best_tuning_step_with_the_throw_held() {
        let mut app = App::sample();
        app.update(Message::ShowPanel(Panel::Tuning));
        app.compute_preview();
        let best = app.preview().and_then(|p| p.best).expect("a best step");
        assert!(best.param.is_tuning(), "{:?}", best.param);
        let arms = app.design.arms.len();
        let mut flown = 0;
        for value in TuningParam::ALL {
            let targets = (0..arms)
                .map(|arm| Param::Arm { arm, value })
                .chain([Param::AllArms(value)]);
            for p in targets {
                for dir in [-1, 1] {
                    let Some((_, job)) = app.tuning_step_flight(p, dir) else {
                        continue;
                    };
                    flown += 1;
                    let r = job.fly_summary().expect("flies").outcome;
                    assert!(
                        !r.is_better_than(&best.outcome),
                        "{p:?} {dir}: {r:?} beats {best:?}"
                    );
                }
            }
        }
        // Twist and dihedral both ways on two arms and all; weight and tape only up.
        assert_eq!(flown, 2 * 3 * 2 + 2 * 3);
        // Back on the Throw tab the best step is a throw slider's again.
        app.update(Message::ShowPanel(Panel::Throw));
        app.compute_preview();
        let best = app.preview().and_then(|p| p.best).expect("a best step");
        assert!(!best.param.is_tuning(), "{:?}", best.param);
    }

    /// The plan-form design of the UI at `classic2d-plan.toml`'s sample throw.
    fn plan_form_app() -> App {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/designs/classic2d-plan.toml");
        let design = crate::files::load_design(path).expect("loads");
        let throw = design.throw.expect("a sample throw");
        let mut app = App::new(
            crate::scenario::Scenario {
                design,
                design_source: path.to_string(),
                throw,
                config: crate::sim::SimConfig::preset(crate::sim::Preset::Coarse),
            },
            false,
        );
        app.update(Message::ShowPanel(Panel::Tuning));
        app
    }

    /// Issue 19 §4: a plan-form design's Tuning tab has its length, chord and elbow as rows
    /// (a design of hand-written elements has none); a step of the elbow cuts the arms again
    /// (the plan and the flight follow), undo takes it back, and the save keeps the plan form.
    #[test]
    fn a_plan_form_design_has_length_chord_and_elbow_rows_that_cut_the_arms_again() {
        use crate::design::{ShapeTarget, ShapeValue};
        assert!(
            App::sample().shape_rows().is_empty(),
            "classic2d is elements"
        );
        let mut app = plan_form_app();
        let rows: Vec<ShapeValue> = app.shape_rows().iter().map(|p| p.value).collect();
        assert_eq!(
            rows,
            [ShapeValue::Length, ShapeValue::Chord, ShapeValue::Elbow]
        );
        assert_eq!(app.tuning_rows(), 8);
        // Down from the twist to the elbow (the last row), one step up.
        for _ in 0..6 {
            app.update(Message::SelectNext);
        }
        let elbow = app.selected_shape().expect("a plan-form row");
        assert_eq!(elbow.target, ShapeTarget::Design);
        let before = app.tuned_design().clone();
        step(&mut app, 1);
        assert_eq!(
            Param::Shape(elbow).get(&app.design, &app.throw, &app.tuning),
            119.0
        );
        assert!(app.status.starts_with("elbow 119.0 °: "), "{}", app.status);
        let after = app.tuned_design().clone();
        // The arms turned apart by half a degree each, the strips with them.
        let dir =
            |d: &crate::design::Design| d.elements[0].span_dir[1].atan2(d.elements[0].span_dir[0]);
        assert!(
            ((dir(&after) - dir(&before)).to_degrees() - 0.5).abs() < 1e-9,
            "{} → {}",
            dir(&before).to_degrees(),
            dir(&after).to_degrees()
        );
        let tuned = after.boomerang();
        let sim = Simulator::new(&tuned, &app.config).expect("flies");
        assert_eq!(
            app.flight().expect("flown").summary,
            sim.fly_summary(&app.throw).expect("flies")
        );
        // Saved with its plan form, the new elbow written, and flown the same.
        let dir_ = tempfile::tempdir().expect("a folder");
        let saved = crate::tui::save::save(dir_.path(), &app.design, &app.tuning, &app.throw)
            .expect("saved");
        let path = saved.design.expect("a design file");
        let text = std::fs::read_to_string(&path).expect("written");
        assert!(
            text.contains("[arm.plan]") && text.contains("elbow_deg = 119"),
            "{text}"
        );
        let loaded = crate::files::load_design(path.to_str().expect("a path")).expect("loads");
        for (a, b) in loaded.elements.iter().zip(&after.elements) {
            assert!((a.position_m[0] - b.position_m[0]).abs() < 1e-9);
            assert!((a.position_m[1] - b.position_m[1]).abs() < 1e-9);
        }
        app.update(Message::Undo);
        app.settle();
        assert!(app.tuning.is_zero());
        assert_eq!(app.tuned_design().elements, before.elements);
    }

    /// A plan-form value the design refuses is never set: shortening the lift arm step by step
    /// until its strips would start beyond its tip leaves a tuning that always cuts into a
    /// design, and the status line says why.
    #[test]
    fn a_refused_plan_form_value_is_not_set() {
        let mut app = plan_form_app();
        for _ in 0..4 {
            app.update(Message::SelectNext);
        }
        assert_eq!(
            app.selected_shape().map(|p| p.value),
            Some(crate::design::ShapeValue::Length)
        );
        let mut refused = false;
        for _ in 0..20 {
            app.update(Message::Adjust {
                steps: -1,
                coarse: true,
            });
            refused |= app.status.starts_with("not set: lift.length");
            assert!(app.design.adjusted(&app.tuning).is_ok(), "{}", app.status);
        }
        assert!(refused, "{}", app.status);
        let length = app.selected_slider().expect("the length row").2;
        assert!(length > 4.95, "{length}");
    }

    /// Issue 26: a tuning the design refuses is never on screen, not even in part. Setting it
    /// is the file's error, and the tuning, the design flown and the undo history
    /// stay as they were; a tuning that cuts is the design flown, its shape and its arms.
    #[test]
    fn a_tuning_the_design_refuses_changes_nothing() {
        let mut app = plan_form_app();
        let elbow = crate::design::Param::parse("elbow", &app.design).expect("a plan form");
        let twist = crate::design::Param::parse("lift.twist", &app.design).expect("an arm");
        let mut fine = app.tuning.clone();
        let (mut throw, start) = (app.throw, app.tuning.clone());
        elbow.set(&app.design, &mut throw, &mut fine, 100.0);
        twist.set(&app.design, &mut throw, &mut fine, 1.5);
        app.set_tuning(fine.clone()).expect("cuts");
        assert_eq!(app.tuning, fine);
        assert_eq!(
            *app.tuned_design(),
            app.design.adjusted(&fine).expect("cuts")
        );
        assert_ne!(app.tuned_design().elements, app.design.elements);
        // A lift arm 1 cm long, shorter than where its strips start: the file refuses it.
        let mut refused = fine.clone();
        let length = crate::design::Param::parse("lift.length", &app.design).expect("a plan form");
        length.set(&app.design, &mut throw, &mut refused, 1.0);
        let before = (app.tuned_design().clone(), app.tuning.clone());
        let err = app.set_tuning(refused).expect_err("refused").to_string();
        assert!(
            err.contains("classic2d-plan.toml") && err.contains("length 1 cm"),
            "{err}"
        );
        assert_eq!((app.tuned_design().clone(), app.tuning.clone()), before);
        assert_ne!(app.tuning, start);
    }

    /// A preview stopped early (its state left behind) is dropped and asked for again, never
    /// shown with the candidates it did not fly.
    #[test]
    fn a_stopped_preview_is_asked_for_again() {
        let mut app = App::sample();
        app.update(Message::ShowPanel(Panel::Tuning));
        app.settle();
        app.compute_preview();
        app.update(Message::SelectNext);
        let job = app.next_job().expect("the preview");
        job.cancel
            .as_ref()
            .expect("a preview can be stopped")
            .store(true, std::sync::atomic::Ordering::Relaxed);
        app.accept(job.run());
        assert!(app.preview().is_none());
        let again = app.next_job().expect("asked for again");
        assert!(matches!(
            again.kind,
            crate::tui::app::JobKind::Preview { .. }
        ));
    }
}
