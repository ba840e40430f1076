//! A search's words: what `solve` (and the terminal UI's search) looked for, its verdict and
//! the bounds a found throw presses on.

use crate::sim::{FlightSummary, Return, StopReason};
use crate::study::events::Event;
use crate::study::solve::{Goal, Pressed, Side, Solution};
use crate::units::{fmt_num, with_unit};

use super::events::score_words;
use super::flight::return_words;

/// The goal in words: `caught at the thrower's feet`, `the most Aussie Round points`.
pub fn goal_words(goal: &Goal) -> String {
    match goal {
        Goal::Catch => "caught at the thrower's feet".to_string(),
        Goal::TimeAloft { within_m } => format!(
            "the longest flight that comes back within {} m",
            fmt_num(*within_m)
        ),
        Goal::Event { event } => match event {
            Event::FastCatch => "the fastest Fast Catch (five throws and catches)".to_string(),
            Event::Endurance => "the most Endurance catches in 5 minutes".to_string(),
            Event::Mta => "the longest MTA flight caught inside the circle".to_string(),
            e => format!("the most {} points", e.label()),
        },
    }
}

/// A bound the found throw presses on, in a thrower's words: `needs more than 60° of layover`.
pub fn pressed_words(p: &Pressed) -> String {
    let more = match p.side {
        Side::High => "more",
        Side::Low => "less",
    };
    format!(
        "needs {more} than {} of {}",
        with_unit(&fmt_num(p.bound), p.param.unit()),
        p.param.label()
    )
}

/// A flight's return in the search's words: a flight stopped by the time limit is "still in the
/// air", never caught.
pub fn search_return_words(s: &FlightSummary) -> String {
    if s.stop == StopReason::TimeLimit {
        return match s.outcome {
            Return::FellShort { .. } => return_words(&s.outcome),
            _ => format!(
                "still in the air at the time limit ({:.1} s), not caught",
                s.flight_time_s
            ),
        };
    }
    return_words(&s.outcome)
}

/// The verdict in words, the same on every screen: `found: caught 0.1 m from the thrower`, or
/// `best found: caught 6.5 m from the thrower (tolerance 0.25 m not reached after 400
/// flights)`.
pub fn verdict(sol: &Solution) -> String {
    let what = match &sol.event {
        Some(e) => format!("{} {}", e.event.label(), score_words(e)),
        None => search_return_words(&sol.summary),
    };
    let what = match sol.expected {
        Some(x) => format!("{what}, expected {x:.2} over the scatter"),
        None => what,
    };
    if sol.found {
        return format!("found: {what}");
    }
    let why = match sol.goal {
        Goal::Catch => format!("tolerance {} m not reached", fmt_num(sol.tolerance_m)),
        Goal::TimeAloft { within_m } => {
            format!("nothing came back within {} m", fmt_num(within_m))
        }
        Goal::Event { .. } => "no throw scored".to_string(),
    };
    let stopped = if sol.interrupted { "; interrupted" } else { "" };
    format!(
        "best found: {what} ({why}{stopped} after {} flights)",
        sol.flights
    )
}

/// The verdict as the terminal UI says it: a found throw with the flights it took (`found:
/// caught 0.1 m from the thrower in 51 flights`). A catch not as close as the tolerance is the
/// best found, not a failure: the tolerance only stops the search early (`best found in 73
/// flights: caught 0.6 m from the thrower (the search stops early within 0.25 m)`); other
/// goals not met say why, as [`verdict`] does.
pub fn verdict_in_flights(sol: &Solution) -> String {
    if sol.found {
        return format!("{} in {} flights", verdict(sol), sol.flights);
    }
    match (&sol.goal, &sol.event, sol.expected) {
        (Goal::Catch, None, None) if !sol.interrupted => format!(
            "best found in {} flights: {} (the search stops early within {} m)",
            sol.flights,
            search_return_words(&sol.summary),
            fmt_num(sol.tolerance_m)
        ),
        _ => verdict(sol),
    }
}

/// What `solve --timing` says on standard error: the flights, the search's wall time and, where
/// the system tells it, the CPU time the process spent in the search (all threads).
pub fn timing_words(
    flights: usize,
    wall: std::time::Duration,
    cpu: Option<std::time::Duration>,
) -> String {
    let ms = |d: std::time::Duration| format!("{:.0} ms", d.as_secs_f64() * 1e3);
    match cpu {
        Some(c) => format!(
            "timing: {flights} flights in {} (wall), {} of CPU on all threads",
            ms(wall),
            ms(c)
        ),
        None => format!("timing: {flights} flights in {} (wall)", ms(wall)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::throw::ThrowParam;

    #[test]
    fn a_pressed_bound_says_which_way_the_thrower_would_move_it() {
        let p = Pressed {
            param: ThrowParam::Layover,
            side: Side::High,
            bound: 60.0,
        };
        assert_eq!(pressed_words(&p), "needs more than 60° of layover");
        let p = Pressed {
            param: ThrowParam::Spin,
            side: Side::Low,
            bound: 8.5,
        };
        assert_eq!(pressed_words(&p), "needs less than 8.5 Hz of spin");
    }
}
