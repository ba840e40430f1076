//! The flight box: how far from you it comes back, then range, greatest height, flight time,
//! landing, catch, spin left and ωR/Vc (and more where there is room), or why the flight failed.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Borders, Paragraph, Widget, Wrap};

use crate::sim::FlightSummary;
use crate::theme;

use super::super::app::{App, return_distance_m};
use super::style::Look;

/// Rows of the flight box's contents: always, and where there is room.
pub const SUMMARY_ROWS: u16 = 8;
/// The extra rows shown in a tall box.
pub const SUMMARY_EXTRA_ROWS: u16 = 4;

/// Where the boomerang comes down, in metres ahead (downrange) and to the side.
pub fn landing_words(distance_m: f64, point_m: [f64; 2]) -> String {
    let ahead = if point_m[0] >= 0.0 {
        format!("{:.0} m ahead", point_m[0])
    } else {
        format!("{:.0} m behind", -point_m[0])
    };
    let side = if point_m[1] <= 0.0 {
        format!("{:.0} m right", -point_m[1])
    } else {
        format!("{:.0} m left", point_m[1])
    };
    format!("{distance_m:.1} m: {ahead}, {side}")
}

fn lines(app: &App, look: &Look, extra: bool) -> Vec<Line<'static>> {
    let row = |label: &str, value: String| -> Line<'static> {
        Line::from(vec![
            Span::styled(look.text(&format!("{label:<12}")), look.dim()),
            Span::raw(look.text(&value)),
        ])
    };
    let flight = match app.outcome() {
        Ok(f) => f,
        Err(e) => {
            return vec![
                Line::styled(look.text("the flight failed:"), look.fg(theme::UI_POOR)),
                Line::raw(look.text(e)),
                Line::styled(look.text("u undoes the last change"), look.dim()),
            ];
        }
    };
    let s: &FlightSummary = &flight.summary;
    let mut lines = Vec::new();
    lines.push(match return_distance_m(s) {
        Some(d) => {
            let c = if d <= 3.0 {
                theme::UI_GOOD
            } else if d <= 10.0 {
                theme::UI_FAIR
            } else {
                theme::UI_POOR
            };
            Line::from(vec![
                Span::styled(look.text(&format!("{:<12}", "comes back")), look.bold()),
                Span::styled(
                    format!("{d:5.1} m from you"),
                    look.bold().fg(look.colour(c)),
                ),
            ])
        }
        None => row("comes back", "no: still flying at the end".to_string()),
    });
    lines.push(row(
        "range",
        format!("{:5.1} m at {:.1} s", s.range_m, s.range_t_s),
    ));
    lines.push(row(
        "highest",
        format!("{:5.1} m up at {:.1} s", s.max_height_m, s.max_height_t_s),
    ));
    lines.push(row(
        "flight time",
        format!("{:5.2} s, {}", s.flight_time_s, s.stop.describe()),
    ));
    lines.push(match (s.landing_distance_m, s.landing_point_m) {
        (Some(d), Some(p)) => row("landing", format!("{:>5}", landing_words(d, [p[0], p[1]]))),
        _ => {
            let h = flight.samples.last().map_or(0.0, |l| l.height_m());
            row("landing", format!("none; {h:.1} m up at the end"))
        }
    });
    lines.push(match s.catch {
        Some(c) => row(
            "catch",
            format!(
                "{:5.1} m at {:.1} s, {:.1} m up",
                c.distance_m, c.t_s, c.position_m[2]
            ),
        ),
        None => row("catch", "none in the 0.5–2.5 m band".to_string()),
    });
    lines.push(row(
        "spin left",
        format!(
            "{:5.1} Hz ({:.0}%)",
            s.final_spin_hz,
            100.0 * s.spin_left_fraction
        ),
    ));
    lines.push(row(
        "ωR/Vc",
        format!("{:5.2} at release", s.tip_speed_ratio),
    ));
    if extra {
        lines.push(row("speed left", format!("{:5.1} m/s", s.final_speed_m_s)));
        lines.push(row(
            "stand-up",
            format!(
                "{:5.1}° at least, at {:.1} s",
                s.min_stand_up_deg, s.min_stand_up_t_s
            ),
        ));
        let m = &app.boomerang().mass;
        lines.push(row(
            "boomerang",
            format!(
                "{:.1} g, radius {:.1} cm",
                m.mass_kg * 1000.0,
                m.radius_m * 100.0
            ),
        ));
        lines.push(row(
            "steps",
            format!(
                "Δt {} s, {} spin phases",
                app.config.dt_s, app.config.phases
            ),
        ));
    }
    lines
}

/// Draws the flight box; without room for its bottom border, it goes without.
pub fn render_summary(app: &App, look: &Look, area: Rect, buf: &mut Buffer) {
    let mut block = look.block(Line::styled(" Flight ", look.bold()));
    if area.height < SUMMARY_ROWS + 2 {
        block = block.borders(Borders::TOP | Borders::LEFT | Borders::RIGHT);
    }
    let inner = block.inner(area);
    block.render(area, buf);
    let extra = inner.height >= SUMMARY_ROWS + SUMMARY_EXTRA_ROWS;
    let busy = if app.busy() {
        vec![Line::styled(look.text("simulating…"), look.dim())]
    } else {
        Vec::new()
    };
    let mut all = lines(app, look, extra);
    if app.busy() && inner.height as usize > all.len() {
        all.extend(busy);
    }
    Paragraph::new(all)
        .wrap(Wrap { trim: false })
        .render(inner, buf);
}
