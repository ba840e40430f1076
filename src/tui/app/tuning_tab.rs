//! The Tuning tab's model: which arm the rows tune, or every arm at once (the arm chooser's last
//! place, the registry's `all.*` parameters: one offset added to each arm, so that the arms'
//! differences stay), the rows' sliders, and the best one step over the tuning values with the
//! throw held (every value of every arm, and of all arms at once, one fine step each way).

use std::sync::Arc;

use crate::design::{Param, TuningParam};
use crate::sim::Simulator;

use super::super::sliders::{SliderSpec, param_spec, tuning_spec};
use super::App;
use super::jobs::FlightJob;

/// What the arm chooser and the status line call every arm at once.
pub const ALL_ARMS_NAME: &str = "all arms";

impl App {
    /// The arm chooser's places: each arm, then all arms at once (not for a one-armed design,
    /// where that is the arm itself).
    pub fn arm_choices(&self) -> usize {
        let arms = self.design.arms.len();
        if arms > 1 { arms + 1 } else { arms.max(1) }
    }

    /// Whether the tuning rows tune every arm at once.
    pub fn all_arms(&self) -> bool {
        self.design.arms.len() > 1 && self.arm >= self.design.arms.len()
    }

    /// The parameter a tuning row sets: `value` of the arm being tuned, or of all arms.
    pub fn tuning_param(&self, value: TuningParam) -> Param {
        if self.all_arms() {
            Param::AllArms(value)
        } else {
            Param::Arm {
                arm: self.arm,
                value,
            }
        }
    }

    /// The name of the arm being tuned, or "all arms".
    pub fn arm_name(&self) -> &str {
        if self.all_arms() {
            return ALL_ARMS_NAME;
        }
        self.design
            .arms
            .get(self.arm)
            .map_or("?", |a| a.name.as_str())
    }

    /// The arm's own value that a row's change adds to (all arms: the arms' mean), as the
    /// registry gives it ([`TuningParam::base`]).
    pub fn tuning_base(&self, value: TuningParam) -> f64 {
        let arms = self.design.arms.len();
        if self.all_arms() {
            (0..arms).map(|a| value.base(&self.design, a)).sum::<f64>() / arms as f64
        } else {
            value.base(&self.design, self.arm)
        }
    }

    /// `[` / `]` (and ←/→ on the arm chooser): the previous or next arm, after the last one
    /// all arms at once, then the first again.
    pub(super) fn change_arm(&mut self, by: isize) {
        let places = self.arm_choices();
        self.arm = (self.arm as isize + by).rem_euclid(places as isize) as usize;
        let arms = self.design.arms.len();
        if self.all_arms() {
            self.info(format!(
                "tuning all {arms} arms at once: a change adds the same offset to every arm"
            ));
        } else {
            self.info(format!(
                "tuning the {} arm ({} of {arms})",
                self.arm_name(),
                self.arm + 1
            ));
        }
    }

    /// The selected tuning row's slider: its label, spec, value and unit (`None` on the arm
    /// chooser).
    pub(super) fn tuning_slider(&self) -> Option<(String, SliderSpec, f64, &'static str)> {
        let value = self.selected_tuning()?;
        if self.tuning.arms.get(self.arm).is_none() && !self.all_arms() {
            return None;
        }
        Some((
            format!("{} {}", self.arm_name(), value.label()),
            tuning_spec(value),
            self.tuning_param(value)
                .get(&self.design, &self.throw, &self.tuning),
            value.unit(),
        ))
    }

    /// Sets the selected tuning row to `new`, recording the change (all arms: every arm moves by
    /// the same offset).
    pub(super) fn set_tuning_row(&mut self, new: f64) {
        let Some(value) = self.selected_tuning() else {
            return;
        };
        if self.tuning.arms.get(self.arm).is_none() && !self.all_arms() {
            return;
        }
        let p = self.tuning_param(value);
        if new == p.get(&self.design, &self.throw, &self.tuning) {
            return;
        }
        let unit = if value.unit().is_empty() {
            String::new()
        } else {
            format!(" {}", value.unit())
        };
        let what = format!(
            "{}: {} {:+}{unit}",
            self.arm_name(),
            value.label(),
            tuning_spec(value).format(new).parse::<f64>().unwrap_or(new)
        );
        self.record(&what);
        p.set(&self.design, &mut self.throw, &mut self.tuning, new);
        self.changed(what);
        self.boomerang_stale = true;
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
        let boomerang = self.design.tuned(&tuning).boomerang();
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
            app.status.starts_with("all arms: twist +0.8 °: "),
            "{}",
            app.status
        );
        // The flight is the tuned boomerang's.
        let tuned = app.design.tuned(&app.tuning).boomerang();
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
        app.arm = app.design.arms.len();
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
