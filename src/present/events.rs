//! An event score's words: the score, what each part was measured from and why a throw scores
//! nothing, the row a report prints and the terminal UI's shorter one, the expected score over a
//! scatter, and the score sheet as JSON carries it (its words included, for the reader).

use serde::Serialize;

use crate::study::events::{Basis, Event, EventScore, Expected, NoScore, RULES};
use crate::units::fmt_num;

use super::flight::SummaryRow;

/// A score in words: `14 points`, `52.3 s`, `no score`.
pub fn score_words(e: &EventScore) -> String {
    match e.score {
        Some(v) => match e.event.unit() {
            "s" => format!("{v:.1} s"),
            unit => format!("{} {unit}", fmt_num(v)),
        },
        None => "no score".to_string(),
    }
}

/// An expected score in words: `11.30 points (scores in 82% of throws)`, `41.0 s (scores in 90%
/// of throws)`, `never completes (scores in 0% of throws)`.
pub fn expected_words(e: &Expected) -> String {
    let share = format!("scores in {:.0}% of throws", 100.0 * e.scoring_share);
    match e.expected {
        Some(v) if e.event.unit() == "s" => format!("{v:.1} s ({share})"),
        Some(v) => format!("{v:.2} {} ({share})", e.event.unit()),
        None => format!("never completes ({share})"),
    }
}

/// What a part of a score was measured from: `range 43.2 m`, `caught 0.21 m out`, `lands
/// 3.05 m out`, `caught`, `at 4 m/s`, `assumed (--rethrow)`.
pub fn basis_words(b: &Basis) -> String {
    match *b {
        Basis::Range { range_m } => format!("range {range_m:.1} m"),
        Basis::Ring { caught, distance_m } => {
            let how = if caught { "caught" } else { "lands" };
            format!("{how} {distance_m:.2} m out")
        }
        Basis::Catch { caught: true } => "caught".to_string(),
        Basis::Catch { caught: false } => "not caught".to_string(),
        Basis::CaughtAt { distance_m } => format!("caught {distance_m:.1} m out"),
        Basis::RunBack { speed_m_s } => format!("at {} m/s", fmt_num(speed_m_s)),
        Basis::Rethrow => "assumed (--rethrow)".to_string(),
    }
}

/// Why a throw scores nothing: `did not pass 20 m`, `caught outside the 50 m circle`.
pub fn no_score_words(why: NoScore) -> String {
    let last_circle = fmt_num(RULES.ring_radius_m[RULES.ring_radius_m.len() - 1]);
    match why {
        NoScore::Short => format!("did not pass {} m", fmt_num(RULES.min_range_m)),
        NoScore::LandedOutside => format!("landed outside the {last_circle} m circle"),
        NoScore::NotDown => "did not come down".to_string(),
        NoScore::NotCaughtAndOutside => {
            format!("not caught and down outside the {last_circle} m circle")
        }
        NoScore::NotCaught => "not caught".to_string(),
        NoScore::CaughtOutside => format!(
            "caught outside the {} m circle",
            fmt_num(RULES.mta_radius_m)
        ),
    }
}

/// A flight's event score as one row: `Aussie Round     14 points: distance 0 (range 15.7 m),
/// catch 4 (caught), accuracy 10 (caught 0.21 m out)`, or with why it scores nothing.
pub fn event_row(e: &EventScore) -> SummaryRow {
    let parts: Vec<String> = e
        .parts
        .iter()
        .map(|p| {
            let v = if e.event.unit() == "points" {
                fmt_num(p.value)
            } else {
                format!("{:.1} s", p.value)
            };
            format!("{} {v} ({})", p.name, basis_words(&p.basis))
        })
        .collect();
    let mut value = score_words(e);
    if !parts.is_empty() {
        value = format!("{value}: {}", parts.join(", "));
    }
    if let Some(why) = e.zero_because {
        value = format!("{value} ({})", no_score_words(why));
    }
    SummaryRow {
        label: e.event.label(),
        value,
    }
}

/// The chosen event's score as the terminal UI's flight box shows it: the event's short name
/// (Aussie Round as `Aussie`, to fit the label column) and `14 points: distance 4, catch 4,
/// accuracy 6`, or why it scores nothing (`no score: not caught`).
pub fn short_event_row(e: &EventScore) -> SummaryRow {
    let label = match e.event {
        Event::Aussie => "Aussie",
        other => other.label(),
    };
    let mut value = score_words(e);
    if let Some(why) = e.zero_because {
        value.push_str(&format!(": {}", no_score_words(why)));
    } else if !e.parts.is_empty() {
        let parts: Vec<String> = e
            .parts
            .iter()
            // Points add up to points; the timed events' parts are times.
            .map(|p| match e.event.unit() {
                "points" => format!("{} {}", p.name, fmt_num(p.value)),
                _ => format!("{} {:.1} s", p.name, p.value),
            })
            .collect();
        value.push_str(&format!(": {}", parts.join(", ")));
    }
    SummaryRow { label, value }
}

/// One part of a score sheet: what it is for, its value and what it was measured from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PartSheet {
    /// What it is for.
    pub name: &'static str,
    /// Its value in the event's unit.
    pub value: f64,
    /// What it was measured from, in words ([`basis_words`]).
    pub detail: String,
}

/// A flight's score in one event as JSON carries it: the numbers, and the words that explain
/// them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScoreSheet {
    /// The event.
    pub event: Event,
    /// The score in the event's unit, if it counts.
    pub score: Option<f64>,
    /// The parts that make it up.
    pub parts: Vec<PartSheet>,
    /// Why it scores nothing, in words ([`no_score_words`]), if it does not.
    pub zero_because: Option<String>,
}

/// The score sheet of `e`.
pub fn score_sheet(e: &EventScore) -> ScoreSheet {
    ScoreSheet {
        event: e.event,
        score: e.score,
        parts: e
            .parts
            .iter()
            .map(|p| PartSheet {
                name: p.name,
                value: p.value,
                detail: basis_words(&p.basis),
            })
            .collect(),
        zero_because: e.zero_because.map(no_score_words),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scores_read_in_their_event_s_unit() {
        let score = |event, score| EventScore {
            event,
            score,
            parts: Vec::new(),
            zero_because: None,
        };
        assert_eq!(score_words(&score(Event::Aussie, Some(14.0))), "14 points");
        assert_eq!(score_words(&score(Event::FastCatch, Some(52.34))), "52.3 s");
        assert_eq!(score_words(&score(Event::Mta, None)), "no score");
        let expected = Expected {
            event: Event::Aussie,
            expected: Some(11.3),
            scoring_share: 0.82,
        };
        assert_eq!(
            expected_words(&expected),
            "11.30 points (scores in 82% of throws)"
        );
    }

    #[test]
    fn why_a_throw_scores_nothing_names_the_rules_circles() {
        assert_eq!(no_score_words(NoScore::Short), "did not pass 20 m");
        assert_eq!(
            no_score_words(NoScore::LandedOutside),
            "landed outside the 10 m circle"
        );
        assert_eq!(
            no_score_words(NoScore::NotCaughtAndOutside),
            "not caught and down outside the 10 m circle"
        );
        assert_eq!(
            no_score_words(NoScore::CaughtOutside),
            "caught outside the 50 m circle"
        );
        assert_eq!(
            basis_words(&Basis::Ring {
                caught: false,
                distance_m: 3.054
            }),
            "lands 3.05 m out"
        );
        assert_eq!(basis_words(&Basis::RunBack { speed_m_s: 4.0 }), "at 4 m/s");
    }
}
