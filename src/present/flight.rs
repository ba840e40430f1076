//! A flight's words: its return and why it stopped, the summary as labelled rows (text report,
//! UI box) and as short parts (a figure's header), the landing point in a thrower's words, the
//! throw in one line.

use crate::sim::{Flight, FlightSummary, Return, StopReason};
use crate::throw::{Throw, Written};
use crate::units::{fixed, fmt_num};

/// How good a return is, for colouring it: near, middling, far, or none.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Caught or landed within 3 m.
    Near,
    /// Within 10 m.
    Middling,
    /// Farther.
    Far,
    /// Fell short or did not come down.
    NoReturn,
}

impl Verdict {
    /// The verdict on a return.
    pub fn of(r: &Return) -> Verdict {
        match r.distance_m() {
            Some(d) if d <= 3.0 => Verdict::Near,
            Some(d) if d <= 10.0 => Verdict::Middling,
            Some(_) => Verdict::Far,
            None => Verdict::NoReturn,
        }
    }
}

/// One labelled line of a flight summary.
#[derive(Debug, Clone, PartialEq)]
pub struct SummaryRow {
    /// The label, e.g. `range`.
    pub label: &'static str,
    /// The value in words and units, e.g. `17.7 m at 2.3 s`.
    pub value: String,
}

/// Where a point lies for the thrower: `3.4 m ahead, 4.6 m right` (X ahead, +Y left).
pub fn ahead_and_side(p: [f64; 2]) -> String {
    let ahead = if p[0] >= 0.0 {
        format!("{:.1} m ahead", p[0])
    } else {
        format!("{:.1} m behind", -p[0])
    };
    let side = if p[1] <= 0.0 {
        format!("{:.1} m right", -p[1])
    } else {
        format!("{:.1} m left", p[1])
    };
    format!("{ahead}, {side}")
}

/// The flight summary as labelled rows, in the order a thrower reads them: the return first.
pub fn summary_rows(flight: &Flight) -> Vec<SummaryRow> {
    let s: &FlightSummary = &flight.summary;
    let row = |label, value| SummaryRow { label, value };
    let mut rows = vec![
        row("comes back", return_words(&s.outcome)),
        row(
            "range",
            format!("{:.1} m at {:.1} s", s.range_m, s.range_t_s),
        ),
        row(
            "greatest height",
            format!("{:.1} m at {:.1} s", s.max_height_m, s.max_height_t_s),
        ),
        row(
            "flight time",
            format!("{:.2} s ({})", s.flight_time_s, stop_words(s.stop)),
        ),
    ];
    rows.push(match (s.landing_point_m, s.landing_distance_m) {
        (Some(p), Some(d)) => row(
            "landing",
            format!("{d:.1} m from the thrower: {}", ahead_and_side(p)),
        ),
        _ => {
            let last = flight.samples.last().copied();
            let (d, h) = last.map_or((0.0, 0.0), |l| (l.distance_m(), l.height_m()));
            row(
                "landing",
                format!("did not land; last seen {d:.1} m from the thrower, {h:.1} m up"),
            )
        }
    });
    rows.push(match s.catch {
        Some(c) if far_pass(s) => row(
            "catch",
            format!(
                "none that comes back (through the band {:.1} m from the thrower at {:.1} s, past half the range)",
                c.distance_m, c.t_s
            ),
        ),
        Some(c) => row(
            "catch",
            format!(
                "{:.1} m from the thrower at {:.1} s, {:.1} m up",
                c.distance_m, c.t_s, c.position_m[2]
            ),
        ),
        None => row(
            "catch",
            "none (never between 0.5 and 2.5 m up after the range point)".to_string(),
        ),
    });
    rows.push(row(
        "spin left",
        format!(
            "{:.1} Hz ({:.0}% of release)",
            s.final_spin_hz,
            100.0 * s.spin_left_fraction
        ),
    ));
    rows.push(row("speed left", format!("{:.1} m/s", s.final_speed_m_s)));
    rows.push(row(
        "least stand-up",
        format!(
            "{}° at {:.1} s",
            fixed(s.min_stand_up_deg, 1),
            s.min_stand_up_t_s
        ),
    ));
    rows
}

/// Whether the flight's pass through the catch band was too far out to be a catch: it passed the
/// minimum range but was not caught ([`Return`] has the definition).
fn far_pass(s: &FlightSummary) -> bool {
    s.catch.is_some() && matches!(s.outcome, Return::Landed { .. } | Return::NotBack { .. })
}

/// [`summary_rows`] in the shorter words of a narrow screen (the terminal UI's flight box): the
/// landing and the catch without "from the thrower" (the return, first, already says from
/// where), a flight that does not come back as `not back: down 17.0 m`, and the least stand-up as `stand-up  least 12.3° at 7.7 s`, so that no label needs
/// two rows.
pub fn short_summary_rows(flight: &Flight) -> Vec<SummaryRow> {
    let s: &FlightSummary = &flight.summary;
    summary_rows(flight)
        .into_iter()
        .map(|row| match row.label {
            "landing" => match (s.landing_point_m, s.landing_distance_m) {
                (Some(p), Some(d)) => SummaryRow {
                    label: "landing",
                    value: format!("{d:.1} m: {}", ahead_and_side(p)),
                },
                _ => row,
            },
            "catch" => match s.catch {
                Some(c) if far_pass(s) => SummaryRow {
                    label: "catch",
                    value: format!(
                        "none that comes back (band {:.1} m out at {:.1} s)",
                        c.distance_m, c.t_s
                    ),
                },
                Some(c) => SummaryRow {
                    label: "catch",
                    value: format!(
                        "{:.1} m at {:.1} s, {:.1} m up",
                        c.distance_m, c.t_s, c.position_m[2]
                    ),
                },
                None => SummaryRow {
                    label: "catch",
                    value: "none (never 0.5–2.5 m up on the way back)".to_string(),
                },
            },
            "comes back" => SummaryRow {
                label: "comes back",
                value: short_return_words(&s.outcome),
            },
            "least stand-up" => SummaryRow {
                label: "stand-up",
                value: format!("least {}", row.value),
            },
            _ => row,
        })
        .collect()
}

/// The flight summary in a few short parts, for a figure's header line.
pub fn summary_parts(s: &FlightSummary) -> Vec<String> {
    let mut parts = vec![
        return_words(&s.outcome),
        format!("range {:.1} m at {:.1} s", s.range_m, s.range_t_s),
        format!("greatest height {:.1} m", s.max_height_m),
        format!("flight time {:.2} s", s.flight_time_s),
    ];
    if s.stop != StopReason::Landed {
        parts.push(stop_words(s.stop).to_string());
    }
    parts
}

/// A return in the words every screen uses: `caught 0.4 m from the thrower`, `lands 5.7 m from
/// the thrower`, `does not come back: catchable 18.5 m from the thrower, past half its 19.2 m
/// range`, `fell short: range 3.2 m, under the 10 m minimum`, `not down: 4.1 m away, 3.0 m up`.
pub fn return_words(r: &Return) -> String {
    match *r {
        Return::Caught { distance_m, .. } => {
            format!("caught {distance_m:.1} m from the thrower")
        }
        Return::Landed { distance_m } => format!("lands {distance_m:.1} m from the thrower"),
        Return::NotBack {
            distance_m,
            range_m,
            catchable,
        } => format!(
            "does not come back: {} {distance_m:.1} m from the thrower, past half its {range_m:.1} m range",
            not_back_verb(catchable)
        ),
        Return::FellShort {
            range_m,
            min_range_m,
        } => format!(
            "fell short: range {} m, under the {} m minimum",
            short_range(range_m, min_range_m),
            fmt_num(min_range_m)
        ),
        Return::NotDown {
            distance_m,
            height_m,
        } => format!("not down: {distance_m:.1} m away, {height_m:.1} m up"),
    }
}

/// What a flight that does not come back did far out: `catchable` (it passed through the catch
/// band) or `down`.
fn not_back_verb(catchable: bool) -> &'static str {
    if catchable { "catchable" } else { "down" }
}

/// [`return_words`] without "from the thrower", for a line that says it already or has no room
/// for it: `caught 0.4 m`, `lands 5.7 m`, `not back: catchable 18.5 m`; a flight that fell
/// short or is not down reads as in full.
pub fn brief_return_words(r: &Return) -> String {
    match *r {
        Return::Caught { distance_m, .. } => format!("caught {distance_m:.1} m"),
        Return::Landed { distance_m } => format!("lands {distance_m:.1} m"),
        Return::NotBack {
            distance_m,
            catchable,
            ..
        } => format!("not back: {} {distance_m:.1} m", not_back_verb(catchable)),
        _ => return_words(r),
    }
}

/// [`return_words`] for a narrow box whose range row says how far it went: a flight that does
/// not come back as `not back: down 17.0 m`, the others in full.
pub fn short_return_words(r: &Return) -> String {
    match r {
        Return::NotBack { .. } => brief_return_words(r),
        _ => return_words(r),
    }
}

/// A return in its first words only, for the narrowest line: `caught 0.4 m`, `lands 5.7 m`,
/// `not back`, `fell short`, `not down`.
pub fn first_return_words(r: &Return) -> String {
    match r {
        Return::NotBack { .. } => "not back".to_string(),
        Return::FellShort { .. } => "fell short".to_string(),
        Return::NotDown { .. } => "not down".to_string(),
        _ => brief_return_words(r),
    }
}

/// A range that fell short of `min_range_m`, written so that it reads as under it: one decimal,
/// or as many more (up to four) as it takes not to round up to the minimum (9.96 m under a
/// 10 m minimum is "9.96", never "10.0"); past that, cut down rather than rounded.
fn short_range(range_m: f64, min_range_m: f64) -> String {
    for decimals in 1..=4 {
        let text = fixed(range_m, decimals);
        if text.parse::<f64>().is_ok_and(|shown| shown < min_range_m) {
            return text;
        }
    }
    fixed((range_m * 1e4).floor() / 1e4, 4)
}

/// Why a flight stopped, in words.
pub fn stop_words(stop: StopReason) -> &'static str {
    match stop {
        StopReason::Landed => "landed",
        StopReason::TimeLimit => "time limit reached",
        StopReason::SpinTooLow => "spin fell below 1 Hz",
        StopReason::TooSlow => "speed fell below 0.1 m/s",
        StopReason::InflowUnsolved => {
            "the arm wake's inflow had no fixed point within 100 load evaluations"
        }
    }
}

/// The throw as a figure's header says it, in short parts: `spin 21.0 Hz`, `speed 15.0 m/s`,
/// `layover 40°`, `aim 10°`, `wind 1.8 m/s` (or `calm`); the figure adds the angle to the wind
/// in its own words.
pub fn throw_parts(t: &Throw) -> Vec<String> {
    vec![
        format!("spin {:.1} Hz", t.spin_hz),
        format!("speed {:.1} m/s", t.speed_m_s),
        format!("layover {:.0}°", t.layover_deg()),
        format!("aim {}°", fixed(t.aim_deg, 0)),
        if t.wind_m_s > 0.0 {
            format!("wind {:.1} m/s", t.wind_m_s)
        } else {
            "calm".to_string()
        },
    ]
}

/// Where the throw was launched from the wind, on the thrower's side: `launched 80° right of
/// the wind`, or for a left-handed throw `launched 80° left of the wind` (the same number,
/// mirrored: [`crate::throw::Hand`]).
pub fn launch_words(t: &Throw) -> String {
    format!(
        "launched {}° {} of the wind",
        fixed(t.wind_angle_deg, 0),
        t.hand.name()
    )
}

/// The angle to the wind as a throw's line gives it: `80° to the wind`, or for a left-handed
/// throw `80° left of the wind`.
pub fn to_wind_words(t: &Throw) -> String {
    let side = if t.hand.is_right() { "to" } else { "left of" };
    format!("{}° {side} the wind", fixed(t.wind_angle_deg, 0))
}

/// A design's name as headers give it: the name, and for the left hand `tri3, left-handed`
/// (a right-handed design is not marked: the model's hand, PHYSICS.md).
pub fn named_for_hand(name: &str, hand: crate::throw::Hand) -> String {
    if hand.is_right() {
        name.to_string()
    } else {
        format!("{name}, {}", hand_words(hand))
    }
}

/// `left-handed` or `right-handed`.
pub fn hand_words(hand: crate::throw::Hand) -> String {
    format!("{}-handed", hand.name())
}

/// The throw in one line, as throwers say it: every parameter of the registry
/// ([`crate::throw::THROW_PARAMS`]) by its [`crate::throw::Phrase`], in their places; a
/// left-handed throw says so first and gives the angle to the wind as left of it.
pub fn throw_words(t: &Throw) -> String {
    if !t.hand.is_right() {
        let right = Throw {
            hand: crate::throw::Hand::Right,
            ..*t
        };
        return format!(
            "left-handed: {}",
            throw_words(&right).replacen(&to_wind_words(&right), &to_wind_words(t), 1)
        );
    }
    let mut phrases: Vec<_> = crate::throw::THROW_PARAMS
        .iter()
        .map(|i| (i.phrase, (i.get)(t)))
        .collect();
    phrases.sort_by_key(|(p, _)| p.place);
    let mut words = String::new();
    for (p, v) in phrases {
        let sep = match p.when {
            Written::UnlessZero if v == 0.0 => continue,
            Written::Joined => " ",
            Written::Always | Written::UnlessZero => ", ",
        };
        if !words.is_empty() {
            words.push_str(sep);
        }
        words.push_str(&p.text.replacen("{}", &fixed(v, p.decimals), 1));
    }
    words
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_return_reads_as_the_thrower_sees_it() {
        let caught = Return::Caught {
            distance_m: 0.44,
            t_s: 5.0,
        };
        assert_eq!(return_words(&caught), "caught 0.4 m from the thrower");
        assert_eq!(
            return_words(&Return::Landed { distance_m: 5.66 }),
            "lands 5.7 m from the thrower"
        );
        let up = Return::NotDown {
            distance_m: 4.0,
            height_m: 3.0,
        };
        assert_eq!(return_words(&up), "not down: 4.0 m away, 3.0 m up");
        let dud = Return::FellShort {
            range_m: 3.0,
            min_range_m: 10.0,
        };
        assert_eq!(
            return_words(&dud),
            "fell short: range 3.0 m, under the 10 m minimum"
        );
        assert_eq!(brief_return_words(&caught), "caught 0.4 m");
        assert_eq!(brief_return_words(&up), return_words(&up));
        assert_eq!(first_return_words(&up), "not down");
        assert_eq!(first_return_words(&dud), "fell short");
        assert_eq!(first_return_words(&caught), "caught 0.4 m");
        let far = Return::NotBack {
            distance_m: 18.54,
            range_m: 19.2,
            catchable: true,
        };
        assert_eq!(
            return_words(&far),
            "does not come back: catchable 18.5 m from the thrower, past half its 19.2 m range"
        );
        assert_eq!(brief_return_words(&far), "not back: catchable 18.5 m");
        assert_eq!(first_return_words(&far), "not back");
        let down = Return::NotBack {
            distance_m: 12.0,
            range_m: 19.2,
            catchable: false,
        };
        assert!(return_words(&down).starts_with("does not come back: down 12.0 m from"));
    }

    #[test]
    fn a_range_that_fell_short_never_reads_as_the_minimum() {
        // Regression (issue 18): 9.96 m was written "10.0 m, under the 10 m minimum".
        let words = |range_m| {
            return_words(&Return::FellShort {
                range_m,
                min_range_m: 10.0,
            })
        };
        assert_eq!(
            words(9.96),
            "fell short: range 9.96 m, under the 10 m minimum"
        );
        assert_eq!(
            words(9.999_999),
            "fell short: range 9.9999 m, under the 10 m minimum"
        );
    }

    #[test]
    fn every_stop_has_its_own_words() {
        let all = [
            StopReason::Landed,
            StopReason::TimeLimit,
            StopReason::SpinTooLow,
            StopReason::TooSlow,
            StopReason::InflowUnsolved,
        ];
        let words: std::collections::BTreeSet<&str> = all.iter().map(|&s| stop_words(s)).collect();
        assert_eq!(words.len(), all.len());
        assert_eq!(stop_words(StopReason::SpinTooLow), "spin fell below 1 Hz");
    }

    #[test]
    fn the_throw_in_one_line_names_the_release_phase_only_when_it_is_set() {
        let mut t = crate::design::Design::builtin("classic2d")
            .and_then(|d| d.throw)
            .expect("classic2d's sample throw");
        t.stand_up_deg = 70.0;
        t.aim_deg = -0.2;
        let line = throw_words(&t);
        assert!(
            line.contains("layover 20° (stand-up 70°), aim 0°,"),
            "{line}"
        );
        assert!(!line.contains("release phase"), "{line}");
        t.release_phase_deg = 45.0;
        assert!(throw_words(&t).ends_with(", release phase 45°"));
    }

    /// The line written from the registry is the line written by hand before it (issue 26),
    /// the same text for the same throw.
    #[test]
    fn the_throw_line_from_the_registry_is_the_hand_written_one() {
        let base = crate::design::Design::builtin("classic2d")
            .and_then(|d| d.throw)
            .expect("classic2d's sample throw");
        let by_hand = |t: &Throw| {
            format!(
                "spin {:.1} Hz, speed {:.1} m/s, layover {}° (stand-up {}°), aim {}°, {}° to the wind, wind {:.1} m/s, incidence {}°, released at {:.2} m",
                t.spin_hz,
                t.speed_m_s,
                fixed(t.layover_deg(), 0),
                fixed(t.stand_up_deg, 0),
                fixed(t.aim_deg, 0),
                fixed(t.wind_angle_deg, 0),
                t.wind_m_s,
                fixed(t.incidence_deg, 0),
                t.height_m
            )
        };
        let mut odd = base;
        (odd.spin_hz, odd.speed_m_s, odd.stand_up_deg) = (33.25, 0.15, 89.5);
        (odd.aim_deg, odd.wind_angle_deg, odd.wind_m_s) = (-0.4, -179.6, 19.95);
        (odd.incidence_deg, odd.height_m) = (-7.5, 0.005);
        for t in [base, odd] {
            assert_eq!(throw_words(&t), by_hand(&t));
        }
    }
}
