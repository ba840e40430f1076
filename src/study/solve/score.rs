//! What a flight costs the search for a goal (smaller is better; see the parent module).

use super::spec::Goal;
use crate::sim::{FlightSummary, Return, StopReason};
use crate::study::events::{self, EventOptions};

pub(super) const FAILED: f64 = 3000.0;

/// The cost of a flight for `goal` (smaller is better; see the module docs), and whether it
/// comes back as the goal asks (goal catch: caught, at any distance; the tolerance is the
/// search's). A flight stopped by the time limit is never caught.
pub fn score(goal: &Goal, s: &FlightSummary) -> (f64, bool) {
    score_with(goal, s, &EventOptions::default())
}

/// [`score`] with the thrower's part of the event scores.
pub fn score_with(goal: &Goal, s: &FlightSummary, opts: &EventOptions) -> (f64, bool) {
    let in_air = s.stop == StopReason::TimeLimit;
    let shape = |s: &FlightSummary| match s.outcome {
        Return::FellShort { min_range_m, .. } => events::return_shape(s, min_range_m),
        _ => events::return_shape(s, 0.0),
    };
    match (goal, s.outcome) {
        (Goal::Event { event }, _) => (
            events::search_cost(*event, s, opts),
            events::scores(*event, s, opts),
        ),
        (_, Return::FellShort { .. }) => (shape(s), false),
        (Goal::Catch, Return::Caught { distance_m, .. }) if !in_air => (distance_m, true),
        // Through the catch band only past half its range: a miss, the nearer (for its range)
        // the better.
        (Goal::Catch, _) if !in_air && s.catch.is_some() => {
            let d = s.catch.map_or(0.0, |c| c.distance_m);
            (events::MISS + 100.0 * d / s.range_m.max(1e-9), false)
        }
        (Goal::Catch, _) => (shape(s).max(events::MISS), false),
        (Goal::TimeAloft { within_m }, Return::NotBack { distance_m, .. }) if !in_air => {
            (events::MISS + (distance_m - within_m).max(0.0), false)
        }
        (Goal::TimeAloft { within_m }, r) => match r.distance_m() {
            Some(d) if d <= *within_m && !in_air => (-s.flight_time_s, true),
            Some(d) if !in_air => (events::MISS + d - within_m, false),
            _ => (shape(s).max(events::MISS), false),
        },
    }
}
