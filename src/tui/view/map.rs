//! The Map tab's catch map: the catch distance over two throw sliders around the throw, drawn
//! over the field plot's box. Each cell is a half-block (two map rows a screen row, ▀ with its
//! top cell's colour in front and its bottom one's behind) in one of a few buckets; in ASCII
//! mode, or without colour, one character a cell (`#` `+` `-` `.` `:` blank `!`). The throw is
//! marked on its cell (`●`, `@`), the cells caught within 2 m are the bright green (or `#`)
//! region, and a legend line names the buckets.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget, Wrap};

use crate::sim::Return;
use crate::theme::{self, ThemeColour};

use super::super::app::{App, CatchMap, MAP_AXES, MAP_FINE};
use super::style::{Look, wrapped_rows};

/// The buckets: colour, ASCII character, legend label.
const BUCKETS: [(ThemeColour, char, &str); 7] = [
    (theme::MAP_CAUGHT_2, '#', "≤2m"),
    (theme::MAP_CAUGHT_5, '+', "≤5"),
    (theme::MAP_CAUGHT_10, '-', "≤10"),
    (theme::MAP_FAR, '.', "far"),
    (theme::NO_VALUE, ':', "aloft"),
    (theme::FELL_SHORT, ' ', "short"),
    (theme::DIVERGED, '!', "failed"),
];

/// A cell's bucket: caught within 2, 5, 10 m; caught farther or landed; not down; fell short;
/// could not be flown.
pub fn bucket(cell: &Result<Return, String>) -> usize {
    match cell {
        Ok(Return::Caught { distance_m, .. }) if *distance_m <= 2.0 => 0,
        Ok(Return::Caught { distance_m, .. }) if *distance_m <= 5.0 => 1,
        Ok(Return::Caught { distance_m, .. }) if *distance_m <= 10.0 => 2,
        Ok(Return::Caught { .. } | Return::Landed { .. }) => 3,
        Ok(Return::NotDown { .. }) => 4,
        Ok(Return::FellShort { .. }) => 5,
        Err(_) => 6,
    }
}

/// Draws the Map tab's box on `area` (the field plot's place).
pub fn render_map(app: &App, look: &Look, area: Rect, buf: &mut Buffer) {
    Clear.render(area, buf);
    let current = app.map();
    let map = current.or(app.last_map());
    let note = match current {
        Some(m) if m.n >= MAP_FINE => "",
        Some(_) => " · refining…",
        None => " · computing…",
    };
    let title = look.text(&format!(" Catch map{note} "));
    let block = look.block(Line::styled(title, look.bold()));
    let inner = block.inner(area);
    block.render(area, buf);
    let Some(map) = map else {
        return;
    };
    let spec = |a: usize| app.throw_spec(MAP_AXES[a]);
    let range = |a: usize| {
        let p = MAP_AXES[a];
        format!(
            "{} {}…{} {}",
            p.label(),
            spec(a).format(map.value(a, 0)),
            spec(a).format(map.value(a, map.n - 1)),
            p.unit()
        )
    };
    let plain = look.g.ascii || !look.colour;
    let mut legend: Vec<Span<'static>> = Vec::new();
    for (colour, ch, label) in BUCKETS {
        let swatch = if plain {
            Span::raw(if ch == ' ' {
                "_".to_string()
            } else {
                ch.to_string()
            })
        } else {
            Span::styled("█", look.fg(colour))
        };
        legend.push(swatch);
        let label = if look.g.ascii {
            label.replace('≤', "<=")
        } else {
            label.to_string()
        };
        legend.push(Span::raw(format!("{label} ")));
    }
    let legend = vec![Line::from(legend)];
    let legend_rows = wrapped_rows(&legend, inner.width, 3);
    let top = Line::styled(look.text(&format!("y ↑ {}", range(1))), look.dim());
    let bottom = Line::styled(look.text(&format!("x → {}", range(0))), look.dim());
    let rows = inner.height.saturating_sub(2 + legend_rows);
    if rows < 2 || inner.width < 8 {
        return;
    }
    top.render(Rect { height: 1, ..inner }, buf);
    let grid = Rect::new(inner.x, inner.y + 1, inner.width, rows);
    let n = map.n;
    let w = (inner.width as usize).min(2 * n);
    let x0 = grid.x + ((grid.width as usize - w) / 2) as u16;
    // Half-rows (colour) or rows (plain) of map.
    let h = if plain {
        (rows as usize).min(n)
    } else {
        (2 * rows as usize).min(n)
    };
    let col = |c: usize| c * n / w;
    let cell_row = |r: usize| n - 1 - r * n / h;
    let centre = n / 2;
    let mark_c = (2 * centre + 1) * w / (2 * n);
    let mark_r = (2 * (n - 1 - centre) + 1) * h / (2 * n);
    let colour_of = |i: usize, j: usize| look.colour(BUCKETS[bucket(map.cell(i, j))].0);
    for c in 0..w {
        let x = x0 + c as u16;
        let i = col(c);
        if plain {
            for r in 0..h {
                let ch = BUCKETS[bucket(map.cell(i, cell_row(r)))].1;
                let ch = if c == mark_c && r == mark_r { '@' } else { ch };
                buf[(x, grid.y + r as u16)]
                    .set_char(ch)
                    .set_style(Style::default());
            }
        } else {
            for sr in 0..h.div_ceil(2) {
                let (a, b) = (2 * sr, 2 * sr + 1);
                let top = colour_of(i, cell_row(a));
                let under = if b < h {
                    colour_of(i, cell_row(b))
                } else {
                    ratatui::style::Color::Reset
                };
                let cell = &mut buf[(x, grid.y + sr as u16)];
                if c == mark_c && (a == mark_r || b == mark_r) {
                    let behind = if a == mark_r { top } else { under };
                    cell.set_char('●').set_style(
                        Style::default()
                            .fg(look.colour(theme::CAUGHT_OUTLINE))
                            .bg(behind),
                    );
                } else {
                    cell.set_char('▀')
                        .set_style(Style::default().fg(top).bg(under));
                }
            }
        }
    }
    let below = grid.y + h_rows(plain, h) as u16;
    bottom.render(Rect::new(inner.x, below, inner.width, 1), buf);
    let throw_line = below + 1;
    if throw_line < inner.bottom() {
        Paragraph::new(legend).wrap(Wrap { trim: false }).render(
            Rect::new(
                inner.x,
                throw_line,
                inner.width,
                inner.bottom() - throw_line,
            ),
            buf,
        );
    }
}

/// Screen rows `h` map rows take.
fn h_rows(plain: bool, h: usize) -> usize {
    if plain { h } else { h.div_ceil(2) }
}

/// The number of cells in each bucket (for tests and the status).
pub fn bucket_counts(map: &CatchMap) -> [usize; 7] {
    let mut out = [0; 7];
    for c in &map.cells {
        out[bucket(c)] += 1;
    }
    out
}
