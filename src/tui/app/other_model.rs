//! The other model's flight after `m`: when the flight on screen comes from the other physics
//! model than the one before it, of the same throw and tuning, the one before is kept, drawn as
//! a faint trace in the field and named in the flight box ("with Hess  caught 4.7 m from the
//! thrower"), and the status line says what it was and, in one line, why the two differ (the
//! README's "How far Hess's model holds"). Switching back shows the reverse. Any other change
//! (the throw, the tuning, the arm wake `i`, the steps, an undo) lets the trace go: it was flown
//! with settings no longer on screen.

use crate::design::Adjustments;
use crate::sim::{Flight, Model, SimConfig};
use crate::throw::Throw;

use super::state::State;

/// The flight of the model not on screen, for the throw and tuning on screen.
#[derive(Debug, Clone, PartialEq)]
pub struct OtherModel {
    /// The model it was flown with.
    pub model: Model,
    /// The throw.
    pub throw: Throw,
    /// The tuning.
    pub tuning: Adjustments,
    /// The settings it was flown with (its model's steps).
    pub config: SimConfig,
    /// Its flight.
    pub flight: Flight,
}

impl OtherModel {
    /// The flight box's label for it: "with Hess", "rigid body".
    pub fn label(&self) -> &'static str {
        match self.model {
            Model::Hess => "with Hess",
            Model::Rigid => "rigid body",
        }
    }

    /// Whether it is the other model's flight of the throw and tuning on screen, `now`, flown
    /// in the same air with the same arm wake.
    pub fn is_beside(&self, now: &State) -> bool {
        self.model != now.config.model
            && self.throw == now.throw
            && self.tuning == now.tuning
            && same_air_and_wake(&self.config, &now.config)
    }

    /// What to keep when the flight of `new` replaces `flight`, the flight of `old`: `flight`
    /// as the other model's when only the model was switched (same throw and tuning), else
    /// nothing (any other change lets the comparison go: it was flown with settings no longer
    /// on screen).
    pub fn kept(new: &State, old: &State, flight: &Flight) -> Option<OtherModel> {
        if new.config.model == old.config.model
            || new.throw != old.throw
            || new.tuning != old.tuning
        {
            return None;
        }
        Some(OtherModel {
            model: old.config.model,
            throw: old.throw,
            tuning: old.tuning.clone(),
            config: old.config,
            flight: flight.clone(),
        })
    }

    /// The status line after a switch of model (`change`) to the flight `now` of a boomerang
    /// of `arms` arms: the new return, what this, the other model, said, and why they differ.
    pub fn switch_words(&self, change: &str, now: &Flight, arms: usize) -> String {
        format!(
            "{change}: {} (was: {}, {}). {}",
            crate::present::return_words(&now.summary.outcome),
            crate::present::return_words(&self.flight.summary.outcome),
            model_words(self.model),
            why_they_differ(arms, now.summary.tip_speed_ratio)
        )
    }
}

/// The model's name in a sentence.
fn model_words(model: Model) -> &'static str {
    match model {
        Model::Hess => "Hess's model",
        Model::Rigid => "rigid body",
    }
}

/// Why the two models part for a boomerang of `arms` arms thrown at `tip_speed_ratio` (ωR/Vc at
/// release), in one line: the README's "How far Hess's model holds", whose three readings are
/// slow spin (ωR/Vc near 1 or below), the two-blader that nods at the spin rate, and the
/// three-blader that is the rotor Hess had in mind.
pub fn why_they_differ(arms: usize, tip_speed_ratio: f64) -> String {
    if tip_speed_ratio < 1.1 {
        format!(
            "At ωR/Vc {tip_speed_ratio:.2} one turn's loads are no longer one flight state's: \
             Hess's average over the turn comes apart."
        )
    } else if arms == 2 {
        "A two-blader is not a gyroscope: it nods at the spin rate, which Hess's average leaves \
         out."
            .to_string()
    } else {
        format!(
            "{arms} arms make the rotor Hess had in mind: the two agree for seconds, then part by \
             about a metre."
        )
    }
}

/// Whether two settings fly the same air, arm wake, time limit and return rule (the step
/// settings are each model's own).
fn same_air_and_wake(a: &SimConfig, b: &SimConfig) -> bool {
    a.inflow == b.inflow
        && a.gravity_m_s2 == b.gravity_m_s2
        && a.air_density_kg_m3 == b.air_density_kg_m3
        && a.t_max_s == b.t_max_s
        && a.min_range_m == b.min_range_m
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::tui::app::{App, Message};

    fn settled(app: &mut App, m: Message) {
        app.update(m);
        app.settle();
    }

    /// Issue 18 §6: after `m` the Hess flight stays as the other model's, the status line says
    /// what it was and why the two differ; `m` again shows the reverse; a change of the throw
    /// lets it go.
    #[test]
    fn m_keeps_the_other_models_flight_and_says_was_and_why() {
        let mut app = App::sample();
        let hess = app.flight().unwrap().clone();
        assert!(app.other_model().is_none(), "no trace before a switch");
        settled(&mut app, Message::ToggleModel);
        assert_eq!(app.config.model, Model::Rigid);
        let other = app.other_model().expect("Hess's flight kept");
        assert_eq!(other.model, Model::Hess);
        assert_eq!(other.flight, hess);
        let rigid = app.flight().unwrap().clone();
        assert!(
            app.status.contains(&format!(
                " (was: {}, Hess's model). A two-blader is not a gyroscope",
                crate::present::return_words(&hess.summary.outcome)
            )),
            "{}",
            app.status
        );
        settled(&mut app, Message::ToggleModel);
        let other = app.other_model().expect("the rigid flight kept");
        assert_eq!(other.model, Model::Rigid);
        assert_eq!(other.flight, rigid);
        assert!(app.status.contains(", rigid body). "), "{}", app.status);
        // Undo is a switch too.
        settled(&mut app, Message::Undo);
        assert_eq!(app.other_model().map(|o| o.model), Some(Model::Hess));
        // Another throw: the trace would be another throw's.
        settled(
            &mut app,
            Message::Adjust {
                steps: 1,
                coarse: false,
            },
        );
        assert!(app.other_model().is_none());
    }

    /// Issue 30 §10: `m m i` on classic2d kept the rigid flight (without the arm wake) beside
    /// a flight with it, and undoing everything kept it too.
    #[test]
    fn a_comparison_goes_when_the_arm_wake_changes_and_stays_gone_on_undo() {
        let mut app = App::sample();
        settled(&mut app, Message::ToggleModel);
        settled(&mut app, Message::ToggleModel);
        assert_eq!(app.other_model().map(|o| o.model), Some(Model::Rigid));
        settled(&mut app, Message::ToggleInflow);
        assert!(!app.config.inflow.is_none());
        assert!(app.other_model().is_none(), "flown without the arm wake");
        // Undoing `i` does not bring the old comparison back; undoing the `m`s flies new ones,
        // each with the settings beside it.
        settled(&mut app, Message::Undo);
        assert!(app.config.inflow.is_none());
        assert!(app.other_model().is_none(), "undoing brought it back");
        settled(&mut app, Message::Undo);
        settled(&mut app, Message::Undo);
        assert_eq!(app.config.model, Model::Hess);
        let other = app
            .other_model()
            .expect("the rigid flight of the last switch");
        assert!(other.config.inflow.is_none());
    }

    #[test]
    fn each_reading_of_the_readme_has_its_case() {
        assert!(why_they_differ(3, 0.73).contains("ωR/Vc 0.73"));
        assert!(why_they_differ(2, 0.9).contains("ωR/Vc 0.90"));
        assert!(why_they_differ(2, 1.42).starts_with("A two-blader is not a gyroscope"));
        assert!(why_they_differ(3, 1.32).starts_with("3 arms make the rotor Hess"));
        assert!(why_they_differ(6, 1.32).starts_with("6 arms"));
    }
}
