//! The words and numbers a person reads about a flight, written once for the command line, the
//! figures and the terminal UI: the summary as labelled rows (text report, UI box) and as short
//! parts (a figure's header), the landing point in a thrower's words, and what the sides of a
//! comparison are called. Everything here is
//! pure text: no terminal, no drawing.

use crate::sim::batch::{Forgiveness, ScatterStats, Share};
use crate::sim::{Flight, FlightSummary, Integrator, Model, Return, SimConfig, StopReason};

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
        row("comes back", s.outcome.describe()),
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
            format!("{:.2} s ({})", s.flight_time_s, s.stop.describe()),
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
            crate::input::fixed(s.min_stand_up_deg, 1),
            s.min_stand_up_t_s
        ),
    ));
    rows
}

/// [`summary_rows`] in the shorter words of a narrow screen (the terminal UI's flight box): the
/// landing and the catch without "from the thrower" (the return, first, already says from
/// where), and the least stand-up as `stand-up  least 12.3° at 7.7 s`, so that no label needs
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
        s.outcome.describe(),
        format!("range {:.1} m at {:.1} s", s.range_m, s.range_t_s),
        format!("greatest height {:.1} m", s.max_height_m),
        format!("flight time {:.2} s", s.flight_time_s),
    ];
    if s.stop != StopReason::Landed {
        parts.push(s.stop.describe().to_string());
    }
    parts
}

/// "comes back in P% of throws": the share of a scatter's throws that come back, in the words of
/// `simulate --scatter` (and the terminal UI's flight box).
pub fn comes_back_share(share: &Share) -> String {
    format!("comes back in {:.0}% of throws", share.percent())
}

/// The share as the terminal UI's flight box says it, naming what it counts: "87% within 5 m of
/// 1000 throws" (the usual spread of `simulate --scatter`).
pub fn comes_back_within(share: &Share, spec: &Forgiveness) -> String {
    format!(
        "{:.0}% within {} m of {} throws",
        share.percent(),
        crate::input::fmt_num(spec.within_m),
        share.of
    )
}

/// The terminal UI's stand-in for [`comes_back_within`] while the share is computed.
pub fn comes_back_within_computing(spec: &Forgiveness) -> String {
    format!(
        "…% within {} m of {} throws",
        crate::input::fmt_num(spec.within_m),
        spec.throws
    )
}

/// The terminal UI's stand-in for [`comes_back_share`] while the share is computed.
pub const COMES_BACK_COMPUTING: &str = "comes back in …% of throws";

/// The whole "comes back in P% of throws" line of `simulate --scatter` and `scatter`, with the
/// counts and what counts as coming back.
pub fn comes_back_line(stats: &ScatterStats, spec: &Forgiveness) -> String {
    format!(
        "{} ({} of {} scattered throws caught within {} m)",
        comes_back_share(&stats.comes_back),
        stats.comes_back.count,
        stats.comes_back.of,
        crate::input::fmt_num(spec.within_m)
    )
}

/// A flight's event score as one row: `Aussie Round     14 points: distance 0 (range 15.7 m),
/// catch 4 (caught), accuracy 10 (caught 0.21 m out)`, or with why it scores nothing.
pub fn event_row(e: &crate::sim::events::EventScore) -> SummaryRow {
    let parts: Vec<String> = e
        .parts
        .iter()
        .map(|p| {
            let v = if e.event.unit() == "points" {
                crate::input::fmt_num(p.value)
            } else {
                format!("{:.1} s", p.value)
            };
            format!("{} {v} ({})", p.name, p.detail)
        })
        .collect();
    let mut value = e.describe();
    if !parts.is_empty() {
        value = format!("{value}: {}", parts.join(", "));
    }
    if let Some(why) = e.zero_because {
        value = format!("{value} ({why})");
    }
    SummaryRow {
        label: e.event.label(),
        value,
    }
}

/// What a model is called beside another: `Hess`, `rigid body`.
pub fn model_label(model: Model) -> &'static str {
    match model {
        Model::Hess => "Hess",
        Model::Rigid => "rigid body",
    }
}

/// What the two sides of a comparison are called when the user names them not: their models
/// (`Hess`, `rigid body`) and, when both fly one model, what else tells them apart — the arm
/// wake (`Hess, momentum inflow`), the preset or Δt, and failing all that `(a)` and `(b)`.
pub fn side_labels(configs: &[SimConfig; 2]) -> [String; 2] {
    let [a, b] = configs;
    let mut labels = configs.map(|c| model_label(c.model).to_string());
    if a.model != b.model {
        return labels;
    }
    let steps = |c: &SimConfig| match (c.model, c.preset_name()) {
        (Model::Hess, Some(p)) => p.name().to_string(),
        _ => format!("Δt {} s", crate::input::fmt_num(c.dt_s)),
    };
    for (label, c) in labels.iter_mut().zip(configs) {
        if a.inflow != b.inflow && !c.inflow.is_none() {
            label.push_str(&format!(", {} inflow", c.inflow.name()));
        }
        if (a.dt_s, a.phases, a.refresh, a.integrator)
            != (b.dt_s, b.phases, b.refresh, b.integrator)
        {
            label.push_str(&format!(", {}", steps(c)));
        }
    }
    if labels[0] == labels[1] {
        labels[0].push_str(" (a)");
        labels[1].push_str(" (b)");
    }
    labels
}

/// The steps in short, for a screen's row and a status line: `Δt 0.01 s, 12 spin phases` for
/// Hess's model, `rigid model, Δt 0.0001 s` for the rigid body.
pub fn steps_words(c: &SimConfig) -> String {
    match c.model {
        Model::Rigid => format!("rigid model, Δt {} s", c.dt_s),
        Model::Hess => format!("Δt {} s, {} spin phases", c.dt_s, c.phases),
    }
}

/// The model, its steps and environment, and the inflow when one is on, in one sentence: what a
/// report's `model` line says. Under Euler the loads are held for `refresh` steps; under RK4 they
/// are evaluated at every stage, so `refresh` is not named.
pub fn settings_words(c: &SimConfig) -> String {
    let mut words = if c.model == Model::Rigid {
        format!("rigid body (Δt {} s, RK4, loads at the instant)", c.dt_s)
    } else {
        let preset = c
            .preset_name()
            .map_or("custom".to_string(), |p| p.name().to_string());
        let integration = match c.integrator {
            Integrator::Euler => format!("loads every {} steps, Euler", c.refresh),
            Integrator::Rk4 => "RK4, loads at every stage".to_string(),
        };
        format!("{preset} ({}, {integration})", steps_words(c))
    };
    words.push_str(&format!(
        ", g {} m/s², ρ {} kg/m³, t_max {} s, returns from {} m",
        c.gravity_m_s2,
        c.air_density_kg_m3,
        c.t_max_s,
        crate::input::fmt_num(c.min_range_m)
    ));
    if !c.inflow.is_none() {
        words.push_str(&format!(", {}", c.inflow));
    }
    words
}
