//! Two choices of what is flown and scored: the arm wake (`i`, the momentum inflow of PHYSICS.md
//! section 11, a model setting recorded for undo like `m`) and the competition event the flight
//! box scores and `f` searches for (`e`, cycling none → Accuracy → … → MTA → none; a way of
//! reading the flight, not part of it, so not recorded for undo).

use crate::study::events::{self, Event, EventOptions, EventScore};
use crate::study::solve::Goal;

use super::model::App;

impl App {
    /// `i`: the momentum inflow on or off, undoable.
    pub(super) fn toggle_inflow(&mut self) {
        let next = self.config.inflow.toggled();
        let what = if next.is_none() {
            "no arm wake (inflow none)".to_string()
        } else {
            format!("arm wake: inflow {}", next.name())
        };
        self.record(&what);
        self.config.inflow = next;
        self.changed(what);
        self.flight_stale = true;
    }

    /// `o`: the other hand. The flight is the mirror image ([`crate::throw::Hand`]). The hand is
    /// the throw's (undo restores it), and a saved design is made for it
    /// ([`crate::tui::save::tuned_design_for_saving`]).
    pub(super) fn toggle_hand(&mut self) {
        let next = self.throw.hand.toggled();
        let what = format!(
            "{}: the flight mirrored, thrown {} of the wind (o: back)",
            crate::present::hand_words(next),
            next.name()
        );
        self.record(&what);
        self.throw.hand = next;
        self.changed(what);
        self.flight_stale = true;
    }

    /// `e`: the next event to score, after the last none again.
    pub(super) fn cycle_event(&mut self) {
        self.event = match self.event {
            None => Some(Event::ALL[0]),
            Some(e) => Event::ALL
                .iter()
                .position(|&x| x == e)
                .and_then(|i| Event::ALL.get(i + 1).copied()),
        };
        self.info(match self.event {
            Some(e) => format!(
                "scoring {} (e: next event) · f searches for its best score",
                e.label()
            ),
            None => "no event scored (e: Accuracy) · f searches for a catch".to_string(),
        });
    }

    /// What `f` searches for: the chosen event's best score, or a catch at the thrower's feet.
    pub(super) fn goal(&self) -> Goal {
        match self.event {
            Some(event) => Goal::Event { event },
            None => Goal::Catch,
        }
    }

    /// The score of the flight on screen in the chosen event (with the rules' time to throw
    /// again), when an event is chosen and the flight flew.
    pub fn event_score(&self) -> Option<EventScore> {
        let event = self.event?;
        let flight = self.outcome().ok()?;
        Some(events::score_event(
            event,
            &flight.summary,
            &EventOptions::default(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use crate::present::model_flags;
    use crate::present::verdict_in_flights as verdict;
    use crate::sim::{Inflow, Simulator};
    use crate::study::events::{self, Event, EventOptions};
    use crate::study::solve::Goal;
    use crate::tui::app::{App, Message, Overlay};

    fn settled(app: &mut App, messages: &[Message]) {
        for m in messages {
            app.update(m.clone());
        }
        app.settle();
    }

    /// Every flight, search and batch the screen asks for, run to the end.
    fn run_jobs(app: &mut App) {
        while let Some(job) = app.next_job() {
            let r = job.run();
            app.accept(r);
        }
    }

    #[test]
    fn i_flies_with_the_arm_wake_and_undo_takes_it_off() {
        let mut app = App::sample();
        let without = app.flight().unwrap().summary;
        settled(&mut app, &[Message::ToggleInflow]);
        assert_eq!(app.config.inflow, Inflow::Momentum);
        let sim = Simulator::new(app.boomerang(), &app.config).unwrap();
        let with = sim.fly_summary(&app.throw).unwrap();
        assert_eq!(
            app.flight().unwrap().summary,
            with,
            "the screen's flight is the library's with the momentum inflow"
        );
        assert_ne!(with, without, "the arm wake changes the flight");
        assert!(app.status.contains("inflow momentum"), "{}", app.status);
        assert!(model_flags(&app.config).contains(&"--inflow momentum".to_string()));
        settled(&mut app, &[Message::Undo]);
        assert_eq!(app.config.inflow, Inflow::None);
        assert_eq!(app.flight().unwrap().summary, without);
        assert!(
            model_flags(&app.config)
                .iter()
                .all(|f| !f.contains("inflow"))
        );
        settled(&mut app, &[Message::Redo]);
        assert_eq!(app.config.inflow, Inflow::Momentum);
        assert_eq!(app.flight().unwrap().summary, with);
    }

    #[test]
    fn e_cycles_the_events_then_none_and_scores_the_flight_on_screen() {
        let mut app = App::sample();
        assert_eq!(app.event, None);
        assert_eq!(app.event_score(), None, "no event chosen, no score");
        for event in Event::ALL {
            app.update(Message::CycleEvent);
            assert_eq!(app.event, Some(event));
            assert!(app.status.contains(event.label()), "{}", app.status);
            let summary = app.flight().unwrap().summary;
            assert_eq!(
                app.event_score(),
                Some(events::score_event(
                    event,
                    &summary,
                    &EventOptions::default()
                ))
            );
        }
        app.update(Message::CycleEvent);
        assert_eq!(app.event, None, "after MTA, none again");
        // The choice is how the flight is read, not part of it: nothing to undo.
        app.update(Message::Undo);
        assert_eq!(app.status, "nothing to undo");
    }

    #[test]
    fn f_searches_for_the_chosen_event_and_says_what_it_found_in_solves_words() {
        let mut app = App::sample();
        app.update(Message::CycleEvent);
        app.update(Message::CycleEvent);
        assert_eq!(app.event, Some(Event::Aussie));
        app.update(Message::Find);
        assert!(
            app.status
                .starts_with("searching for the best Aussie Round score")
        );
        run_jobs(&mut app);
        let Overlay::Found(found) = &app.overlay else {
            panic!("{}", app.status)
        };
        let s = &found.solution;
        assert_eq!(
            s.goal,
            Goal::Event {
                event: Event::Aussie
            }
        );
        let score = s.event.as_ref().expect("an event search scores its throw");
        assert_eq!(
            *score,
            events::score_event(Event::Aussie, &s.summary, &EventOptions::default()),
            "the score is the offered throw's (on the sliders' steps)"
        );
        assert_eq!(s.found, score.value_or_zero() > 0.0, "met when it scores");
        assert!(app.status.starts_with(&verdict(s)), "{}", app.status);
        assert!(app.status.contains("Aussie Round"), "{}", app.status);
    }

    #[test]
    fn f_says_found_only_within_the_tolerance() {
        let mut app = App::sample();
        app.update(Message::Find);
        run_jobs(&mut app);
        let Overlay::Found(found) = &app.overlay else {
            panic!("{}", app.status)
        };
        let s = &found.solution;
        assert_eq!(s.goal, Goal::Catch);
        let caught = match s.summary.outcome {
            crate::sim::Return::Caught { distance_m, .. } => Some(distance_m),
            _ => None,
        };
        assert_eq!(
            s.found,
            caught.is_some_and(|d| d <= s.tolerance_m),
            "found exactly when caught within {} m: {:?}",
            s.tolerance_m,
            s.summary.outcome
        );
        let words = if s.found {
            "found: caught"
        } else {
            "best found: "
        };
        assert!(app.status.starts_with(words), "{}", app.status);
    }
}
