//! The Map tab's catch map: the catch distance over the two sliders chosen with `x` and `y`
//! around the throw, drawn in the field plot's box (and, on short screens, the time plots'
//! place too). Each cell is a half-block (two map rows a screen row, ▀ with its top cell's
//! colour in front and its bottom one's behind) in one of a few buckets; in ASCII mode, or
//! without colour, one character a cell (`#` `+` `-` `.` `:` blank `!`). The refined map has
//! exactly one cell per screen cell, sized to the box ([`grid_room`]), so no row is ever left
//! out. The cells caught within 2 m are outlined: their edge cells drawn in the outline colour,
//! or as `O`. The throw is marked on its cell (`●`, `@`), and a legend and the axis keys close
//! the box.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget, Wrap};

use crate::sim::Return;
use crate::study::batch::Axis;
use crate::theme::{self, ThemeColour};

use super::super::app::{App, Panel};
use super::super::catch_map::{self, CatchMap, MAX_SIDE};
use super::layout::{MAX_STATUS_ROWS, ScreenLayout};
use super::style::Look;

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

/// The character of an outline cell where cells are characters.
pub const OUTLINE_CHAR: char = 'O';

/// A cell's bucket: caught within 2, 5, 10 m; caught farther, landed or not back; not down; fell short;
/// could not be flown.
pub fn bucket(cell: &Result<Return, String>) -> usize {
    match cell {
        Ok(Return::Caught { distance_m, .. }) if *distance_m <= 2.0 => 0,
        Ok(Return::Caught { distance_m, .. }) if *distance_m <= 5.0 => 1,
        Ok(Return::Caught { distance_m, .. }) if *distance_m <= 10.0 => 2,
        Ok(Return::Caught { .. } | Return::Landed { .. } | Return::NotBack { .. }) => 3,
        Ok(Return::NotDown { .. }) => 4,
        Ok(Return::FellShort { .. }) => 5,
        Err(_) => 6,
    }
}

/// Whether cells are characters (ASCII, or no colour) rather than coloured half-blocks.
fn plain(look: &Look) -> bool {
    look.g.ascii || !look.colour
}

/// The legend at `width` columns: every bucket, the outline and the throw's mark, each item
/// kept whole on its line.
fn legend(look: &Look, width: u16) -> Vec<Line<'static>> {
    let mut items: Vec<(Span<'static>, String)> = Vec::new();
    let label = |l: &str| look.text(l).replace('?', "<=");
    for (colour, ch, name) in BUCKETS {
        let swatch = if plain(look) {
            Span::raw(if ch == ' ' { '_' } else { ch }.to_string())
        } else {
            Span::styled("█", look.fg(colour))
        };
        items.push((swatch, label(name)));
    }
    let outline = if plain(look) {
        Span::raw(OUTLINE_CHAR.to_string())
    } else {
        Span::styled("█", look.fg(theme::CAUGHT_OUTLINE))
    };
    items.push((outline, label(" outline ≤2m")));
    items.push((Span::styled(look.g.thrower, look.bold()), label(" throw")));
    let mut lines: Vec<Line<'static>> = Vec::new();
    let mut line: Vec<Span<'static>> = Vec::new();
    let mut used = 0usize;
    for (swatch, text) in items {
        let w = 1 + text.chars().count();
        if used > 0 && used + 1 + w > width as usize {
            lines.push(Line::from(std::mem::take(&mut line)));
            used = 0;
        }
        if used > 0 {
            line.push(Span::raw(" "));
            used += 1;
        }
        line.push(swatch);
        line.push(Span::raw(text));
        used += w;
    }
    lines.push(Line::from(line));
    lines
}

/// The axis keys, under the legend.
fn keys_line(look: &Look) -> Line<'static> {
    Line::styled(look.text("x/X y/Y: axes · arrows: move throw"), look.key())
}

/// Rows of the box that are not map: the two axis lines, the x axis's tick values, the
/// legend, the keys.
fn text_rows(look: &Look, width: u16) -> u16 {
    3 + legend(look, width).len() as u16 + 1
}

/// Columns left of the map for the y axis's tick values (up to five characters) and the tick.
pub const Y_GUTTER: u16 = 6;

/// The cells across and up the refined map has on `screen` (one a screen cell), with room
/// kept for the longest status line so that the map never has to lose a row; `None` when
/// there is no room for a map.
pub fn grid_room(app: &App, screen: Rect) -> Option<(usize, usize)> {
    let layout = ScreenLayout::for_tab(app, screen, Some(MAX_STATUS_ROWS), Panel::Map);
    if layout.too_small {
        return None;
    }
    let look = layout.look;
    let inner = look.block(Line::raw("")).inner(layout.field);
    let rows = inner.height.checked_sub(text_rows(&look, inner.width))? as usize;
    let nx = (inner.width.saturating_sub(Y_GUTTER) as usize).min(MAX_SIDE);
    let ny = if plain(&look) { rows } else { 2 * rows }.min(MAX_SIDE);
    (nx >= 3 && ny >= 3).then_some((nx, ny))
}

/// `i` of `n` scaled to `m` (nearest; the ends to the ends).
fn scale(i: usize, n: usize, m: usize) -> usize {
    if n <= 1 || m <= 1 {
        0
    } else {
        (i * (m - 1) + (n - 1) / 2) / (n - 1)
    }
}

/// An axis line: `y ↑ angle to wind 59…119 °`.
fn axis_line(app: &App, look: &Look, arrow: &str, axis: &Axis) -> Line<'static> {
    let spec = app.axis_spec(axis.param);
    let text = format!(
        "{arrow} {} {}…{} {}",
        app.axis_label(axis.param),
        spec.format(axis.low),
        spec.format(axis.high),
        axis.param.unit()
    );
    Line::styled(look.text(text.trim_end()), look.dim())
}

/// What each screen cell of a `dw` × `dh` grid shows (rows from the top): its bucket and
/// whether it is on the outline of the ≤2 m cells.
pub fn screen_cells(map: &CatchMap, dw: usize, dh: usize) -> Vec<(usize, bool)> {
    let (nx, ny) = (map.key.axes[0].count, map.key.axes[1].count);
    let (mx, my) = (map.axes[0].count, map.axes[1].count);
    let mut buckets = Vec::with_capacity(dw * dh);
    for r in 0..dh {
        // Fine cells of the screen cell, then the flown cell nearest them.
        let fj = ny - 1 - (r * ny / dh).min(ny - 1);
        let mj = scale(fj, ny, my);
        for c in 0..dw {
            let fi = (c * nx / dw).min(nx - 1);
            buckets.push(bucket(map.cell(scale(fi, nx, mx), mj)));
        }
    }
    let inside: Vec<bool> = buckets.iter().map(|b| *b == 0).collect();
    let edge = catch_map::outline(&inside, dw, dh);
    buckets.into_iter().zip(edge).collect()
}

/// Where the map's cells are on screen: the first column and row, the cells drawn across and
/// up (sub-rows: two a screen row with half-blocks), and whether cells are characters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Grid {
    x0: u16,
    y0: u16,
    dw: usize,
    dh: usize,
    plain: bool,
}

impl Grid {
    /// Screen rows the cells take.
    fn rows(&self) -> u16 {
        let rows = if self.plain {
            self.dh
        } else {
            self.dh.div_ceil(2)
        };
        rows as u16
    }

    /// The screen row of sub-row `r` (rows from the top).
    fn row_of(&self, r: usize) -> u16 {
        let row = if self.plain { r } else { r / 2 };
        self.y0 + row as u16
    }
}

/// The map drawn on the Map tab's box `area` (the current one, or while it is computed the last
/// one), and where its cells go.
fn drawn_grid<'a>(app: &'a App, look: &Look, area: Rect) -> Option<(&'a CatchMap, Grid)> {
    let map = app.map().or(app.last_map())?;
    let inner = look.block(Line::raw("")).inner(area);
    let plain = plain(look);
    let rows = inner.height.saturating_sub(text_rows(look, inner.width)) as usize;
    let room = inner.width.saturating_sub(Y_GUTTER) as usize;
    if rows < 1 || room < 3 {
        return None;
    }
    let (nx, ny) = (map.key.axes[0].count, map.key.axes[1].count);
    // One screen cell a fine cell; only a map of another window size is squeezed.
    let dw = nx.min(room);
    let dh = ny.min(if plain { rows } else { 2 * rows });
    let x0 = inner.x + Y_GUTTER + ((room - dw) / 2) as u16;
    Some((
        map,
        Grid {
            x0,
            y0: inner.y + 1,
            dw,
            dh,
            plain,
        },
    ))
}

/// The map cell under a click at (`column`, `row`) of the Map tab's box `area`: the values of
/// both axes there, when the map drawn is over the axes chosen now. With half-blocks a screen
/// cell holds two map cells: a click takes the upper one, or the lower one when the throw is on
/// the upper one already (a second click on the same screen cell).
pub fn cell_at(
    app: &App,
    look: &Look,
    area: Rect,
    column: u16,
    row: u16,
) -> Option<[(crate::design::Param, f64); 2]> {
    let (map, g) = drawn_grid(app, look, area)?;
    if map.key.axes.map(|a| a.param) != app.map_tab.axes
        || column < g.x0
        || column >= g.x0 + g.dw as u16
        || row < g.y0
        || row >= g.y0 + g.rows()
    {
        return None;
    }
    let (nx, ny) = (map.key.axes[0].count, map.key.axes[1].count);
    let fine_col = |c: usize| (c * nx / g.dw).min(nx - 1);
    let fine_row = |r: usize| ny - 1 - (r * ny / g.dh).min(ny - 1);
    let i = fine_col(usize::from(column - g.x0));
    let mut r = usize::from(row - g.y0);
    if !g.plain {
        r *= 2;
        let now = catch_map::node(&map.key.axes[1], app.axis_value(app.map_tab.axes[1]));
        let now_i = catch_map::node(&map.key.axes[0], app.axis_value(app.map_tab.axes[0]));
        if r + 1 < g.dh && now == Some(fine_row(r)) && now_i == Some(i) {
            r += 1;
        }
    }
    let j = fine_row(r);
    Some([
        (map.key.axes[0].param, map.key.axes[0].value(i)),
        (map.key.axes[1].param, map.key.axes[1].value(j)),
    ])
}

/// Draws the Map tab's box on `area`.
pub fn render_map(app: &App, look: &Look, area: Rect, buf: &mut Buffer) {
    Clear.render(area, buf);
    let current = app.map();
    // The cells flown so far of the map being flown, so that a slow (rigid) map shows it moves.
    let count = app
        .map_progress()
        .map_or(String::new(), |(done, total)| format!(" {done} of {total}"));
    let note = match current {
        Some(m) if m.refined() => String::new(),
        Some(_) => format!(" · refining…{count}"),
        None => format!(" · computing…{count}"),
    };
    let title = look.text(&format!(" Catch map{note} "));
    let block = look.block(Line::styled(title, look.bold()));
    let inner = block.inner(area);
    block.render(area, buf);
    let Some((map, g)) = drawn_grid(app, look, area) else {
        if app.map_key().is_none() && inner.height > 0 {
            Line::styled(look.text("no room for a map"), look.dim())
                .render(Rect { height: 1, ..inner }, buf);
        }
        return;
    };
    let Grid {
        x0,
        y0,
        dw,
        dh,
        plain,
    } = g;
    let (nx, ny) = (map.key.axes[0].count, map.key.axes[1].count);
    axis_line(app, look, "y ↑", &map.key.axes[1]).render(Rect { height: 1, ..inner }, buf);
    let cells = screen_cells(map, dw, dh);
    // The throw's cell, when the map is over the axes chosen now.
    let mark = (map.key.axes.map(|a| a.param) == app.map_tab.axes)
        .then(|| {
            let at =
                |a: usize| catch_map::node(&map.key.axes[a], app.axis_value(app.map_tab.axes[a]));
            Some(((at(0)? * dw) / nx, ((ny - 1 - at(1)?) * dh) / ny))
        })
        .flatten();
    let colour_of = |(b, edge): (usize, bool)| {
        look.colour(if edge {
            theme::CAUGHT_OUTLINE
        } else {
            BUCKETS[b].0
        })
    };
    for c in 0..dw {
        let x = x0 + c as u16;
        if plain {
            for r in 0..dh {
                let (b, edge) = cells[r * dw + c];
                let ch = if mark == Some((c, r)) {
                    look.g.thrower.chars().next().unwrap_or('@')
                } else if edge {
                    OUTLINE_CHAR
                } else {
                    BUCKETS[b].1
                };
                buf[(x, y0 + r as u16)]
                    .set_char(ch)
                    .set_style(Style::default());
            }
        } else {
            for sr in 0..dh.div_ceil(2) {
                let (a, b) = (2 * sr, 2 * sr + 1);
                let cell = &mut buf[(x, y0 + sr as u16)];
                if mark.is_some_and(|(mc, mr)| mc == c && (mr == a || mr == b)) {
                    // On the terminal's own background, so that it reads on any bucket.
                    cell.set_char('●')
                        .set_style(look.bold().fg(look.colour(theme::THROWER)).bg(Color::Reset));
                    continue;
                }
                let top = colour_of(cells[a * dw + c]);
                let under = if b < dh {
                    colour_of(cells[b * dw + c])
                } else {
                    Color::Reset
                };
                cell.set_char('▀')
                    .set_style(Style::default().fg(top).bg(under));
            }
        }
    }
    render_ticks(app, look, map, &g, inner, buf);
    let below = y0 + g.rows() + 1;
    axis_line(app, look, "x →", &map.key.axes[0])
        .render(Rect::new(inner.x, below, inner.width, 1), buf);
    let legend = legend(look, inner.width);
    let legend_rows = legend.len() as u16;
    let legend_y = below + 1;
    if legend_y + legend_rows <= inner.bottom() {
        Paragraph::new(legend)
            .wrap(Wrap { trim: false })
            .render(Rect::new(inner.x, legend_y, inner.width, legend_rows), buf);
    }
    let keys_y = legend_y + legend_rows;
    if keys_y < inner.bottom() {
        keys_line(look).render(Rect::new(inner.x, keys_y, inner.width, 1), buf);
    }
}

/// The axes' ticks: the y values of the highest, the middle and the lowest row in the gutter
/// left of the map (each with a `┤`), and the x values of the first, the middle and the last
/// column on the row under it (starting at, centred on and ending at their columns). The values
/// are the refined map's, so that they stay put while the coarse map is refined.
fn render_ticks(app: &App, look: &Look, map: &CatchMap, g: &Grid, inner: Rect, buf: &mut Buffer) {
    let (nx, ny) = (map.key.axes[0].count, map.key.axes[1].count);
    let style = look.dim();
    // Not `+`, which is a cell's character in ASCII mode.
    let tick = if look.g.ascii { "|" } else { "┤" };
    let y_axis = &map.key.axes[1];
    let y_spec = app.axis_spec(y_axis.param);
    let mut used_rows: Vec<u16> = Vec::new();
    for k in [ny - 1, (ny - 1) / 2, 0] {
        let r = ((ny - 1 - k) * g.dh) / ny;
        let y = g.row_of(r.min(g.dh.saturating_sub(1)));
        if used_rows.contains(&y) {
            continue;
        }
        used_rows.push(y);
        let text: String = look
            .text(&y_spec.format(y_axis.value(k)))
            .chars()
            .take(usize::from(Y_GUTTER) - 1)
            .collect();
        let w = text.chars().count() as u16;
        buf.set_string(g.x0 - 1 - w, y, &text, style);
        buf.set_string(g.x0 - 1, y, tick, style);
    }
    let x_axis = &map.key.axes[0];
    let x_spec = app.axis_spec(x_axis.param);
    let y = g.y0 + g.rows();
    if y >= inner.bottom() {
        return;
    }
    let mut taken_to = inner.x;
    for (n, k) in [0, (nx - 1) / 2, nx - 1].into_iter().enumerate() {
        let c = g.x0 + ((k * g.dw) / nx) as u16;
        let text = look.text(&x_spec.format(x_axis.value(k)));
        let w = text.chars().count() as u16;
        // The first value starts at its column, the middle one is centred on it, the last ends
        // at it.
        let start = match n {
            0 => c,
            1 => c.saturating_sub(w / 2),
            _ => (c + 1).saturating_sub(w),
        };
        if start < taken_to || start + w > inner.right() {
            continue;
        }
        buf.set_string(start, y, &text, style);
        taken_to = start + w + 1;
    }
}
