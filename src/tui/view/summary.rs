//! The flight box: the flight summary in the library's own words (`crate::present`: the rows of
//! `boomsim simulate`, the landing and the catch in fewer words), the return first and coloured by how near it comes back (under it
//! the score of the event chosen with `e`, if any), then
//! ωR/Vc, the boomerang and the steps where there is room; or why the flight failed. After `m`,
//! the other model's return of the same throw is the second row ("with Hess"). Each row is a
//! label column (no label needs two rows: the short words of `present::short_summary_rows`) and
//! a value that wraps under itself, never between a number and its unit ("17.0 m behind" stays
//! whole); rows are shown in order, as many as the box holds (the last cut with an ellipsis
//! where it needs more rows than are left). The box keeps one form whatever its rows say (its
//! title and sides), so that its first number never moves; while a search's answer is offered
//! it shows that flight's numbers, as the plots do, and its title says so.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::{Borders, Widget};

use crate::present::{self, Verdict};
use crate::study::events::EventScore;
use crate::theme;

use super::super::app::{App, Overlay, forgiveness_spec};
use super::style::Look;
use crate::sim::Flight;

/// The label column's width.
const LABEL_COLS: u16 = 12;

/// The found throw's (or tuning's) flight, while the search's answer is offered: the box then
/// shows its numbers, as the plots show its curves, and says so in its title.
fn found_flight(app: &App) -> Option<&Flight> {
    match &app.overlay {
        Overlay::Found(f) => f.flight.as_ref(),
        _ => None,
    }
}

/// The box's title: whose flight its numbers are.
fn title(app: &App) -> &'static str {
    match &app.overlay {
        Overlay::Found(f) if f.flight.is_some() && f.tuning.is_some() => {
            " Flight of the tuning found "
        }
        Overlay::Found(f) if f.flight.is_some() => " Flight of the throw found ",
        _ => " Flight ",
    }
}

/// The rows the box shows, in order: (label, value, the value's style).
fn rows(app: &App, look: &Look) -> Vec<(String, String, Style)> {
    let found = found_flight(app);
    let flight = match found.map_or_else(|| app.outcome(), Ok) {
        Ok(f) => f,
        Err(_) => {
            // The simulator's message is drawn whole where the plots go.
            return vec![(
                "comes back".to_string(),
                "no flight: this throw cannot be flown (why: on the right)".to_string(),
                look.fg(theme::UI_POOR),
            )];
        }
    };
    let verdict = match Verdict::of(&flight.summary.outcome) {
        Verdict::Near => theme::UI_GOOD,
        Verdict::Middling => theme::UI_FAIR,
        Verdict::Far | Verdict::NoReturn => theme::UI_POOR,
    };
    let mut out: Vec<(String, String, Style)> = present::short_summary_rows(flight)
        .into_iter()
        .enumerate()
        .map(|(i, r)| {
            let style = if i == 0 {
                look.bold().fg(look.colour(verdict))
            } else {
                Style::default()
            };
            // "greatest height" would take two rows of the label column.
            let label = if r.label == "greatest height" {
                "highest"
            } else {
                r.label
            };
            (label.to_string(), r.value, style)
        })
        .collect();
    if found.is_some() {
        // The share of scattered throws and the other model are the screen's throw's: the
        // found one has neither.
        if let Some(event) = app.event {
            let score = crate::study::events::score_event(
                event,
                &flight.summary,
                &crate::study::events::EventOptions::default(),
            );
            out.insert(1, event_row(&score, look));
        }
    } else {
        out.insert(1, forgiveness_row(app, look));
        if let Some(score) = app.event_score() {
            out.insert(1, event_row(&score, look));
        }
    }
    if let Some(other) = app.other_model().filter(|_| found.is_none()) {
        out.insert(
            1,
            (
                other.label().to_string(),
                crate::present::short_return_words(&other.flight.summary.outcome),
                look.dim(),
            ),
        );
    }
    // Below 1 the retreating tip moves backwards through the air (it meets still air at 1):
    // the blade-element model is least trustworthy there, so it is flagged, high in the box
    // where it is never cut off, with what to do (in one row at 80 columns; the help says why).
    let ratio = flight.summary.tip_speed_ratio;
    if ratio < 1.0 {
        out.insert(
            2,
            (
                "ωR/Vc".to_string(),
                format!("{ratio:.2}: more spin, less speed"),
                look.bold().fg(look.colour(theme::UI_POOR)),
            ),
        );
    } else {
        out.push((
            "ωR/Vc".to_string(),
            format!("{ratio:.2} at release"),
            Style::default(),
        ));
    }
    let m = &app.boomerang().mass;
    out.push((
        "boomerang".to_string(),
        format!(
            "{:.1} g, radius {:.1} cm",
            m.mass_kg * 1000.0,
            m.radius_m * 100.0
        ),
        Style::default(),
    ));
    out.push((
        "steps".to_string(),
        crate::present::steps_words(&app.config),
        Style::default(),
    ));
    out
}

/// The chosen event's score and its parts in [`crate::present::short_event_row`]'s words; bold,
/// as the thrower asked for it.
fn event_row(score: &EventScore, look: &Look) -> (String, String, Style) {
    let row = crate::present::short_event_row(score);
    (row.label.to_string(), row.value, look.bold())
}

/// The share of `boomsim simulate --scatter`'s throws caught within its distance, for the throw
/// on screen, naming the distance and the count; dim
/// dots while it is computed (never the share of a throw left behind).
fn forgiveness_row(app: &App, look: &Look) -> (String, String, Style) {
    let label = "scatter".to_string();
    match app.forgiveness() {
        Some(Ok(stats)) => (
            label,
            present::comes_back_within(&stats.comes_back, &forgiveness_spec()),
            Style::default(),
        ),
        Some(Err(_)) => (
            label,
            "no share: the throws could not be flown".to_string(),
            look.dim(),
        ),
        None => (
            label,
            present::comes_back_within_computing(&forgiveness_spec()),
            look.dim(),
        ),
    }
}

fn row_height(look: &Look, _label: &str, value: &str, width: u16) -> u16 {
    wrap_value(&look.text(value), width.saturating_sub(LABEL_COLS)).len() as u16
}

/// Whether `word` is a unit (with the punctuation after it) that must stay on the line of the
/// number before it.
fn is_unit(word: &str) -> bool {
    matches!(
        word.trim_end_matches([',', ')', ':', ';', '.']),
        "m" | "s" | "Hz" | "m/s" | "°" | "deg" | "g" | "cm" | "%"
    )
}

/// `text` wrapped at spaces into lines of at most `width` characters (at least one line), a
/// number and the unit after it kept together; a word longer than a line is cut.
pub fn wrap_value(text: &str, width: u16) -> Vec<String> {
    let width = usize::from(width.max(1));
    let mut words: Vec<String> = Vec::new();
    for w in text.split(' ').filter(|w| !w.is_empty()) {
        match words.last_mut() {
            Some(prev) if is_unit(w) && prev.ends_with(|c: char| c.is_ascii_digit()) => {
                prev.push(' ');
                prev.push_str(w);
            }
            _ => words.push(w.to_string()),
        }
    }
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in words {
        let (n, w) = (line.chars().count(), word.chars().count());
        if n > 0 && n + 1 + w <= width {
            line.push(' ');
            line.push_str(&word);
            continue;
        }
        if n > 0 {
            lines.push(std::mem::take(&mut line));
        }
        let chars: Vec<char> = word.chars().collect();
        let mut chunks = chars.chunks(width).peekable();
        while let Some(chunk) = chunks.next() {
            let piece: String = chunk.iter().collect();
            if chunks.peek().is_some() {
                lines.push(piece);
            } else {
                line = piece;
            }
        }
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

/// Draws the flight box: its title and sides, and its bottom edge where every row fits; the
/// rows in order, as many as it holds (the last one cut with an ellipsis where it needs more
/// rows than are left).
/// With `joined`, its title row is the border under the slider panel too (its corners drawn
/// as joints: see [`super::panels::brief`]).
pub fn render_summary(app: &App, look: &Look, area: Rect, buf: &mut Buffer, joined: bool) {
    let all = rows(app, look);
    let height = |inner_w: u16| -> u16 {
        all.iter()
            .map(|(l, v, _)| row_height(look, l, v, inner_w))
            .sum()
    };
    // One form whatever the rows say, so that nothing in the box moves from one step to the
    // next: its title and sides always, its bottom edge where every row fits above it.
    let titled = look.block(Line::styled(look.text(title(app)), look.bold()));
    let block = if height(area.width.saturating_sub(2)) + 2 <= area.height {
        titled
    } else {
        titled.borders(Borders::TOP | Borders::LEFT | Borders::RIGHT)
    };
    let inner = block.inner(area);
    block.render(area, buf);
    if joined && area.width >= 2 && area.height > 0 {
        let (left, right) = if look.g.ascii {
            ("+", "+")
        } else {
            ("├", "┤")
        };
        buf[(area.x, area.y)].set_symbol(left);
        buf[(area.right() - 1, area.y)].set_symbol(right);
    }
    let mut y = inner.y;
    for (label, value, style) in all {
        let h = row_height(look, &label, &value, inner.width);
        if y >= inner.bottom() {
            break;
        }
        let label_style = if style == Style::default() {
            look.dim()
        } else {
            look.bold()
        };
        Line::styled(look.text(&label), label_style)
            .render(Rect::new(inner.x, y, LABEL_COLS - 1, 1), buf);
        let value_cols = inner.width.saturating_sub(LABEL_COLS);
        // A row the box's last rows cannot hold whole is cut there, with an ellipsis.
        let room = usize::from(inner.bottom() - y);
        let mut wrapped = wrap_value(&look.text(&value), value_cols);
        if wrapped.len() > room {
            wrapped.truncate(room);
            if let Some(last) = wrapped.last_mut() {
                let dots = look.text("…");
                let keep = usize::from(value_cols).saturating_sub(dots.chars().count() + 1);
                *last = format!(
                    "{} {dots}",
                    last.chars().take(keep).collect::<String>().trim_end()
                );
            }
        }
        for (k, text) in wrapped.into_iter().enumerate() {
            Line::styled(text, style).render(
                Rect::new(inner.x + LABEL_COLS, y + k as u16, value_cols, 1),
                buf,
            );
        }
        y += h;
    }
    if app.busy() && y < inner.bottom() {
        Line::styled(look.text("simulating…"), look.dim())
            .render(Rect::new(inner.x, y, inner.width, 1), buf);
    }
}

#[cfg(test)]
mod tests {
    use super::wrap_value;

    #[test]
    fn values_wrap_between_words_never_between_a_number_and_its_unit() {
        // Regression (issue 18): "17.0 / m behind" at 80×24.
        assert_eq!(
            wrap_value("5.7 m: 17.0 m behind, 4.6 m right", 14),
            ["5.7 m: 17.0 m", "behind, 4.6 m", "right"]
        );
        assert_eq!(
            wrap_value("caught 4.7 m from the thrower", 29),
            ["caught 4.7 m from the thrower"]
        );
        assert_eq!(wrap_value("12.3° at 7.7 s", 6), ["12.3°", "at", "7.7 s"]);
        assert_eq!(wrap_value("", 10), [""]);
        assert_eq!(wrap_value("abcdefgh", 3), ["abc", "def", "gh"]);
    }
}
