//! Where everything goes on the screen, worked out once for drawing and for mouse clicks: the
//! header, the slider panel and the flight box on the left, the field and the time plots (on the
//! Tuning tab the plan) on the right, and the status line at the bottom: one row, whatever its
//! text, so that nothing moves when a message is long (a longer one is drawn over the rows above
//! it, up to three; see [`status_rows`]). Panels take the rows their wrapped text needs; the
//! plots get what is left.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;

use crate::throw::ThrowParam;

use super::super::app::{App, Panel, TUNING_ROWS, Target};
use super::gauges::{gauge_span, tuning_gauge_span};
use super::panels::{panel_rows, row_offset, tab_spans};
use super::style::{Look, wrapped_rows};

/// The smallest screen the UI draws on.
pub const MIN_COLS: u16 = 80;
/// The smallest screen the UI draws on.
pub const MIN_ROWS: u16 = 24;

/// From this many rows the height plot (with the catch band) is drawn.
pub const HEIGHT_PLOT_ROWS: u16 = 28;

/// Below this many rows the Map tab's map takes the time plots' place too.
pub const MAP_WITH_PLOTS_ROWS: u16 = 32;

/// Whether the time plots are drawn one character a cell, a letter a curve (ASCII mode, or no
/// colour to tell Braille curves apart).
pub fn plain_plots(look: &Look) -> bool {
    look.g.ascii || !look.colour
}

/// Rows of curves a plot has at least where curves are letters (three rows told the curves of
/// a plot apart from none: issue 18).
pub const PLAIN_CURVE_ROWS: u16 = 5;

/// Rows the field plot keeps at least where the plots are plain.
pub const PLAIN_FIELD_ROWS: u16 = 9;

/// The most rows the status line's text takes (drawn over the rows above the status row).
pub const MAX_STATUS_ROWS: u16 = 3;

/// The rows the status line's text takes at `width` columns, 1 to [`MAX_STATUS_ROWS`]: the
/// status row and the rows above it that a long message is drawn over.
pub fn status_rows(app: &App, look: &Look, width: u16) -> u16 {
    let status_text = [Line::raw(look.text(&format!(" {}", app.status)))];
    wrapped_rows(&status_text, width, MAX_STATUS_ROWS).clamp(1, MAX_STATUS_ROWS)
}

/// The time plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotKind {
    /// Spin (left scale) and speed (right scale).
    SpinSpeed,
    /// Stand-up, elevation and incidence; the direction's total turn in the title.
    Angles,
    /// Height, with the catch band.
    Height,
    /// Direction of flight, unwrapped.
    Direction,
}

/// The screen's areas.
#[derive(Debug, Clone, PartialEq)]
pub struct ScreenLayout {
    /// Too small to draw on: only a request for a larger window.
    pub too_small: bool,
    /// The whole screen.
    pub area: Rect,
    /// The top line.
    pub header: Rect,
    /// The status line(s).
    pub status: Rect,
    /// The slider panel.
    pub panel: Rect,
    /// Whether the left column is wide (long labels).
    pub wide: bool,
    /// Whether the left column is short (the panel leaves out the slider's hint).
    pub brief: bool,
    /// The flight box.
    pub summary: Rect,
    /// The field from above (with its border).
    pub field: Rect,
    /// The inside of the field plot.
    pub field_canvas: Rect,
    /// The time plots.
    pub plots: Vec<(PlotKind, Rect)>,
    /// The boomerang's plan (the Tuning tab, in the time plots' place).
    pub plan: Option<Rect>,
    /// The look the layout was made for.
    pub look: Look,
    /// The panel shown.
    pub panel_kind: Panel,
    /// The Tuning tab's rows (a plan-form design's plan rows after the tuning values).
    pub tuning_rows: usize,
}

impl ScreenLayout {
    /// The layout of `app` on `area`.
    pub fn new(app: &App, area: Rect) -> ScreenLayout {
        ScreenLayout::with_status(app, area, None)
    }

    /// The layout of `app` on `area` with the status line taking `status_rows` rows (`None`: its
    /// one row). The Map tab sizes its map for the longest status line, so that one drawn over
    /// the rows above never covers a map cell.
    pub fn with_status(app: &App, area: Rect, status_rows: Option<u16>) -> ScreenLayout {
        ScreenLayout::for_tab(app, area, status_rows, app.panel)
    }

    /// [`ScreenLayout::with_status`] as the tab `tab` lays it out, whichever tab `app` shows
    /// (the Map tab's room, worked out on every frame).
    pub fn for_tab(app: &App, area: Rect, status_rows: Option<u16>, tab: Panel) -> ScreenLayout {
        let look = Look::new(app.ascii, app.colour, app.light);
        let mut l = ScreenLayout {
            too_small: area.width < MIN_COLS || area.height < MIN_ROWS,
            area,
            header: Rect::default(),
            status: Rect::default(),
            panel: Rect::default(),
            wide: false,
            brief: false,
            summary: Rect::default(),
            field: Rect::default(),
            field_canvas: Rect::default(),
            plots: Vec::new(),
            plan: None,
            look,
            panel_kind: tab,
            tuning_rows: app.tuning_rows(),
        };
        if l.too_small {
            return l;
        }
        let status_rows = status_rows.unwrap_or(1);
        let [header, body, status] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Min(0),
            Constraint::Length(status_rows),
        ])
        .areas(area);
        l.header = header;
        l.status = status;
        let left_cols = if area.width >= 110 {
            50
        } else if area.width >= 96 {
            46
        } else {
            43
        };
        l.wide = left_cols >= 46;
        let [left, right] =
            Layout::horizontal([Constraint::Length(left_cols), Constraint::Min(0)]).areas(body);
        l.brief = super::panels::brief(left.height);
        let panel_h = panel_rows(app, tab, &look, left_cols, l.wide, left.height).min(left.height);
        let [panel, summary] =
            Layout::vertical([Constraint::Length(panel_h), Constraint::Min(0)]).areas(left);
        l.panel = panel;
        l.summary = summary;

        if tab == Panel::Map && area.height < MAP_WITH_PLOTS_ROWS {
            l.field = right;
            l.field_canvas = look.block(Line::raw("")).inner(right);
            return l;
        }
        let mut kinds = vec![PlotKind::SpinSpeed, PlotKind::Angles];
        if area.height >= HEIGHT_PLOT_ROWS {
            kinds.push(PlotKind::Height);
        }
        if body.height >= 34 {
            kinds.push(PlotKind::Direction);
        }
        let columns: u16 = if right.width >= 70 { 2 } else { 1 };
        let mut rows = (kinds.len() as u16).div_ceil(columns);
        let plot_h = (body.height * 45 / 100 / rows).clamp(5, 8);
        let plain = plain_plots(&look);
        let row_heights: Vec<u16> = if plain {
            // One character a cell: at least PLAIN_CURVE_ROWS rows of curves each, the time axis
            // only under the lowest plot of a column (they share it); plots that do not fit
            // with a field of PLAIN_FIELD_ROWS are left out, the last first.
            let ph = plot_h.max(PLAIN_CURVE_ROWS + 2);
            let total = |n: u16| n * ph - n.saturating_sub(1);
            while rows > 1 && total(rows) + PLAIN_FIELD_ROWS > body.height {
                rows -= 1;
            }
            kinds.truncate(usize::from(rows * columns));
            (0..rows).map(|r| ph - u16::from(r + 1 < rows)).collect()
        } else {
            vec![(rows * plot_h).min(body.height.saturating_sub(8))]
        };
        let plots_h: u16 = row_heights.iter().sum();
        let [field, plots] =
            Layout::vertical([Constraint::Min(8), Constraint::Length(plots_h)]).areas(right);
        l.field = field;
        l.field_canvas = look.block(Line::raw("")).inner(field);
        // The Tuning tab draws the plan where the time plots go (the field keeps its size, so
        // that the path does not jump between the tabs).
        if tab == Panel::Tuning {
            l.plan = Some(plots);
            return l;
        }
        let row_areas = if plain {
            Layout::vertical(row_heights.iter().map(|h| Constraint::Length(*h))).split(plots)
        } else {
            Layout::vertical(vec![Constraint::Ratio(1, u32::from(rows)); rows as usize])
                .split(plots)
        };
        for (i, kind) in kinds.into_iter().enumerate() {
            let row = row_areas[i / columns as usize];
            let cell = if columns == 2 {
                let halves = Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)])
                    .split(row);
                // A blank column between the two, so that their scales never run together.
                let mut cell = halves[i % 2];
                if i % 2 == 0 {
                    cell.width = cell.width.saturating_sub(1);
                }
                cell
            } else {
                row
            };
            l.plots.push((kind, cell));
        }
        l
    }

    /// The inside of the slider panel.
    pub fn panel_inner(&self) -> Rect {
        self.look.block(Line::raw("")).inner(self.panel)
    }

    /// What is at a screen cell, for a click.
    pub fn target(&self, column: u16, row: u16) -> Option<Target> {
        if self.too_small {
            return None;
        }
        if row == self.panel.y {
            let spans = tab_spans(&self.look, self.panel_kind, self.panel);
            for (panel, (x, w)) in [Panel::Throw, Panel::Tuning, Panel::Map]
                .into_iter()
                .zip(spans)
            {
                if column >= x && column < x + w {
                    return Some(Target::Tab(panel));
                }
            }
            return None;
        }
        let inner = self.panel_inner();
        if column < inner.x || column >= inner.right() || row < inner.y || row >= inner.bottom() {
            return None;
        }
        let rows = match self.panel_kind {
            Panel::Throw | Panel::Map => ThrowParam::ALL.len(),
            Panel::Tuning => self.tuning_rows,
        };
        let r = (0..rows).find(|r| inner.y + row_offset(self.panel_kind, *r) == row)?;
        let (start, len) = match (self.panel_kind, r) {
            (Panel::Tuning, 0) => {
                return Some(Target::Row {
                    row: r,
                    gauge: None,
                });
            }
            // The plan form's rows are drawn as the throw sliders are.
            (Panel::Throw | Panel::Map, _) => gauge_span(inner.width, self.wide),
            (Panel::Tuning, r) if r >= TUNING_ROWS => gauge_span(inner.width, self.wide),
            (Panel::Tuning, _) => tuning_gauge_span(&self.look, inner.width, self.wide),
        };
        let x0 = inner.x + start;
        let gauge = (column >= x0 && column < x0 + len)
            .then(|| f64::from(column - x0) / f64::from(len.saturating_sub(1).max(1)));
        Some(Target::Row { row: r, gauge })
    }
}
