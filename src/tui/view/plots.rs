//! The text plots: quantities against time, and the field seen from above.
//!
//! Both draw on ratatui's [`Canvas`]: Braille dots normally, one plain character per cell in
//! ASCII mode (a different letter per series, so the plot reads without colour too). Axis labels
//! sit beside the curves, never on them: the values with their unit in a gutter on the left (and
//! on the right for a second quantity with its own scale), the time below (0 s, the middle, the
//! end).
//!
//! The top-down view is the field as the thrower sees it standing at the origin and looking into
//! the wind: up the screen is +X (into the wind, downrange), right on the screen is the thrower's
//! right (−Y). A right-handed throw goes out up and to the right and comes back round to the left.
//! Both screen axes have the same scale (a terminal cell is taken to be twice as tall as wide),
//! so circles are round.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::Span;
use ratatui::widgets::canvas::{Canvas, Context, Line as CanvasLine, Points};
use ratatui::widgets::{Block, Widget};

use crate::sim::{Flight, Sample};
use crate::study::events::RULES;
use crate::theme;

use super::style::Look;

/// One curve of a time plot.
#[derive(Debug, Clone)]
pub struct Series {
    /// Its name in the legend.
    pub name: &'static str,
    /// Its colour.
    pub colour: Color,
    /// Its character in ASCII mode.
    pub ascii_mark: char,
    /// (t, value) pairs.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series of one quantity of the flight's samples, thinned to about `max_points`.
    pub fn of(
        name: &'static str,
        colour: Color,
        ascii_mark: char,
        samples: &[Sample],
        max_points: usize,
        value: impl Fn(&Sample) -> f64,
    ) -> Series {
        let stride = (samples.len() / max_points.max(2)).max(1);
        let mut points: Vec<(f64, f64)> = samples
            .iter()
            .step_by(stride)
            .map(|s| (s.t_s, value(s)))
            .collect();
        if let Some(last) = samples.last()
            && points.last().map(|p| p.0) != Some(last.t_s)
        {
            points.push((last.t_s, value(last)));
        }
        Series {
            name,
            colour,
            ascii_mark,
            points,
        }
    }
}

/// Rounds a plot range outward to a readable step, always including `must_include`.
fn nice_range(lo: f64, hi: f64, must_include: Option<f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (lo, hi);
    if let Some(z) = must_include {
        lo = lo.min(z);
        hi = hi.max(z);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-9 {
        hi = lo + 1.0;
    }
    let step = crate::units::nice_step((hi - lo) / 4.0);
    ((lo / step).floor() * step, (hi / step).ceil() * step)
}

/// Writes a number for an axis label: no decimals unless the range needs them.
fn axis_number(v: f64, span: f64) -> String {
    if span < 5.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.0}")
    }
}

/// One value axis of a time plot: its curves, its unit, and its scale.
#[derive(Debug, Clone)]
pub struct Axis {
    /// The curves on this scale.
    pub series: Vec<Series>,
    /// The unit written beside the top value.
    pub unit: &'static str,
    /// A value the range always includes (0 for most quantities).
    pub include: Option<f64>,
    /// Horizontal lines (a band's edges), in this axis' unit.
    pub marks: Vec<f64>,
    /// The marks' colour.
    pub mark_colour: Color,
}

impl Axis {
    /// An axis of some curves with a unit, including 0.
    pub fn new(series: Vec<Series>, unit: &'static str) -> Axis {
        Axis {
            series,
            unit,
            include: Some(0.0),
            marks: Vec::new(),
            mark_colour: Color::Reset,
        }
    }

    fn range(&self) -> (f64, f64) {
        let values = || {
            self.series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.1))
        };
        let lo = values()
            .chain(self.marks.iter().copied())
            .fold(f64::INFINITY, f64::min);
        let hi = values()
            .chain(self.marks.iter().copied())
            .fold(f64::NEG_INFINITY, f64::max);
        nice_range(lo, hi, self.include)
    }

    /// (top, middle, bottom) labels, the top one with the unit.
    fn labels(&self, (y0, y1): (f64, f64)) -> [String; 3] {
        let span = y1 - y0;
        [
            crate::units::with_unit(&axis_number(y1, span), self.unit),
            axis_number((y0 + y1) / 2.0, span),
            axis_number(y0, span),
        ]
    }
}

/// Quantities against time since release, with their scales beside the plot.
#[derive(Debug, Clone)]
pub struct TimePlot<'a> {
    /// The block (border and title) around the plot.
    pub block: Block<'a>,
    /// The scale on the left.
    pub left: Axis,
    /// A second quantity with its own scale, on the right.
    pub right: Option<Axis>,
    /// The flight's duration (s), the x range.
    pub t_end_s: f64,
    /// Whether the time axis is written under the curves (a plot right above another one
    /// with the same times may leave it to that one).
    pub time_axis: bool,
    /// Symbols and colours.
    pub look: Look,
}

impl TimePlot<'_> {
    /// The legend: each series' name in its colour (with its letter where curves are letters).
    pub fn legend(series: &[Series], plain: bool) -> Vec<Span<'static>> {
        let mut spans = Vec::new();
        for s in series {
            let text = if plain {
                format!(" {} {}", s.ascii_mark, s.name)
            } else {
                format!(" {}", s.name)
            };
            spans.push(Span::styled(text, Style::default().fg(s.colour)));
        }
        spans
    }
}

/// Draws `curves` (each with its scale) one letter a cell on `area`, over what is there (the
/// zero line): each curve's cells along its path, and where curves cross or run together their
/// letters taken in turn column by column (`ueue`), so that no curve hides another.
fn draw_letter_curves(curves: &[(&Series, (f64, f64))], t_end: f64, area: Rect, buf: &mut Buffer) {
    let (w, h) = (usize::from(area.width), usize::from(area.height));
    if w == 0 || h == 0 {
        return;
    }
    let mut claims: Vec<Vec<usize>> = vec![Vec::new(); w * h];
    let cell = |t: f64, v: f64, (y0, y1): (f64, f64)| -> Option<(f64, f64)> {
        let x = t / t_end * (w - 1) as f64;
        let y = (1.0 - (v - y0) / (y1 - y0)) * (h - 1) as f64;
        (x.is_finite() && y.is_finite()).then_some((x, y))
    };
    for (k, (series, range)) in curves.iter().enumerate() {
        for pair in series.points.windows(2) {
            let (Some(a), Some(b)) = (
                cell(pair[0].0, pair[0].1, *range),
                cell(pair[1].0, pair[1].1, *range),
            ) else {
                continue;
            };
            let n = (b.0 - a.0)
                .abs()
                .max((b.1 - a.1).abs())
                .ceil()
                .clamp(1.0, 4096.0) as usize;
            for step in 0..=n {
                let f = step as f64 / n as f64;
                let (c, r) = (
                    (a.0 + f * (b.0 - a.0)).round(),
                    (a.1 + f * (b.1 - a.1)).round(),
                );
                if c < 0.0 || r < 0.0 || c >= w as f64 || r >= h as f64 {
                    continue;
                }
                let at = &mut claims[r as usize * w + c as usize];
                if !at.contains(&k) {
                    at.push(k);
                }
            }
        }
    }
    for (i, at) in claims.iter().enumerate() {
        if at.is_empty() {
            continue;
        }
        let (c, r) = (i % w, i / w);
        let series = curves[at[c % at.len()]].0;
        buf[(area.x + c as u16, area.y + r as u16)]
            .set_char(series.ascii_mark)
            .set_style(Style::default().fg(series.colour));
    }
}

/// Writes `text` right-aligned so that it ends at column `right` (exclusive).
fn set_right(buf: &mut Buffer, right: u16, y: u16, text: &str, style: Style) {
    let w = text.chars().count() as u16;
    buf.set_string(right.saturating_sub(w), y, text, style);
}

impl Widget for TimePlot<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let inner = self.block.inner(area);
        self.block.render(area, buf);
        if inner.width < 12 || inner.height < 2 {
            return;
        }
        let look = self.look;
        let ascii = look.g.ascii;
        // Curves as letters, one a cell: in ASCII mode, and without colour (where Braille curves
        // would all look alike).
        let plain = ascii || !look.colour;
        let label_style = look.dim();
        let t_end = if self.t_end_s > 0.0 {
            self.t_end_s
        } else {
            1.0
        };
        let axes: Vec<(Axis, (f64, f64))> = std::iter::once(self.left)
            .chain(self.right)
            .map(|a| {
                let r = a.range();
                (a, r)
            })
            .collect();
        let labels: Vec<[String; 3]> = axes
            .iter()
            .map(|(a, r)| a.labels(*r).map(|l| look.text(&l)))
            .collect();
        let gutter = |i: usize| {
            labels.get(i).map_or(0, |l| {
                l.iter().map(|s| s.chars().count()).max().unwrap_or(0) as u16
            })
        };
        let (left_w, right_w) = (gutter(0), gutter(1));
        let curve_rows = inner.height - u16::from(self.time_axis);
        let canvas_area = Rect {
            x: inner.x + left_w,
            y: inner.y,
            width: inner
                .width
                .saturating_sub(left_w + right_w + u16::from(right_w > 0)),
            height: curve_rows,
        };
        if canvas_area.width < 4 {
            return;
        }
        // Each axis is drawn on a 0..1 canvas through its own scale.
        let unit_y = |v: f64, (y0, y1): (f64, f64)| (v - y0) / (y1 - y0);
        let zero_mark = look.g.zero_line;
        let dim_colour = look.colour(theme::UI_DIM);
        let canvas = Canvas::default()
            .x_bounds([0.0, t_end])
            .y_bounds([0.0, 1.0])
            .marker(if plain {
                Marker::Custom(zero_mark)
            } else {
                Marker::Braille
            })
            .paint(|ctx: &mut Context| {
                for (axis, r) in &axes {
                    if r.0 < 0.0 && r.1 > 0.0 {
                        let z = unit_y(0.0, *r);
                        ctx.draw(&CanvasLine::new(0.0, z, t_end, z, dim_colour));
                    }
                    for m in &axis.marks {
                        let y = unit_y(*m, *r);
                        let n = (canvas_area.width as usize).max(2);
                        let coords: Vec<(f64, f64)> = (0..n)
                            .step_by(2)
                            .map(|i| (t_end * i as f64 / n as f64, y))
                            .collect();
                        ctx.draw(&Points {
                            coords: &coords,
                            color: axis.mark_colour,
                        });
                    }
                }
                if plain {
                    return;
                }
                ctx.layer();
                for (axis, r) in &axes {
                    for s in &axis.series {
                        for w in s.points.windows(2) {
                            ctx.draw(&CanvasLine::new(
                                w[0].0,
                                unit_y(w[0].1, *r),
                                w[1].0,
                                unit_y(w[1].1, *r),
                                s.colour,
                            ));
                        }
                        ctx.layer();
                    }
                }
            });
        canvas.render(canvas_area, buf);
        if plain {
            let curves: Vec<(&Series, (f64, f64))> = axes
                .iter()
                .flat_map(|(a, r)| a.series.iter().map(move |s| (s, *r)))
                .collect();
            draw_letter_curves(&curves, t_end, canvas_area, buf);
        }
        // The value labels, beside the curves: top, middle (with room), bottom.
        let rows = [
            Some(canvas_area.y),
            (curve_rows >= 5).then(|| canvas_area.y + curve_rows / 2),
            Some(canvas_area.bottom() - 1),
        ];
        for (i, (axis, _)) in axes.iter().enumerate() {
            let style = match axis.series.as_slice() {
                [only] if axes.len() > 1 => Style::default().fg(only.colour),
                _ => label_style,
            };
            for (k, y) in rows.iter().enumerate() {
                let Some(y) = *y else { continue };
                if curve_rows < 2 && k == 2 && y == canvas_area.y {
                    continue;
                }
                if i == 0 {
                    set_right(buf, canvas_area.x, y, &labels[0][k], style);
                } else {
                    buf.set_string(canvas_area.right() + 1, y, &labels[1][k], style);
                }
            }
        }
        // The time axis, below the curves: 0 s, the middle, and the end.
        if !self.time_axis {
            return;
        }
        let y = inner.bottom() - 1;
        let mid = format!("{:.1}", t_end / 2.0);
        let end = format!("{t_end:.1} s");
        buf.set_string(canvas_area.x, y, "0 s", label_style);
        let mid_x = canvas_area.x + canvas_area.width / 2;
        let mid_w = mid.chars().count() as u16;
        if canvas_area.width >= 16 {
            buf.set_string(mid_x - mid_w / 2, y, &mid, label_style);
        }
        set_right(buf, canvas_area.right(), y, &end, label_style);
    }
}

/// The field from above: the path, the accuracy circles, the thrower, the wind and the landing.
#[derive(Debug, Clone)]
pub struct TopDown<'a> {
    /// The block (border and title) around the plot.
    pub block: Block<'a>,
    /// The flight.
    pub flight: &'a Flight,
    /// Wind speed (m/s), blowing from +X towards −X (down the screen).
    pub wind_m_s: f64,
    /// A locked view (screen metres), or `None` to fit the flight.
    pub view: Option<([f64; 2], [f64; 2])>,
    /// The other model's flight of the same throw, drawn as a faint dotted trace under the path,
    /// and what it is ("Hess", "rigid").
    pub trace: Option<(&'a Flight, &'a str)>,
    /// Symbols and colours.
    pub look: Look,
}

/// Accuracy circles (m): the rings of the rules ([`RULES`]).
pub const ACCURACY_RADII_M: [f64; 5] = RULES.ring_radius_m;
/// Aussie-round distance lines (m): the 20 m minimum and the distance lines of the rules.
pub const AUSSIE_RADII_M: [f64; 4] = RULES.aussie_lines_m();

/// Screen coordinates of a field point: right = −Y, up = +X.
fn screen(p: [f64; 3]) -> (f64, f64) {
    (-p[1], p[0])
}

/// Points spaced `spacing_m` apart around a circle of `radius_m` about the thrower: rings drawn
/// dotted, so that the solid flight path stands out from them even without colour. `dash`
/// points in a row, then as many left out (1: evenly dotted).
fn dotted_circle(radius_m: f64, spacing_m: f64, dash: usize) -> Vec<(f64, f64)> {
    let n =
        ((std::f64::consts::TAU * radius_m / spacing_m.max(1e-6)).round() as usize).clamp(8, 4000);
    (0..n)
        .filter(|i| dash <= 1 || (i / dash).is_multiple_of(2))
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            (radius_m * a.cos(), radius_m * a.sin())
        })
        .collect()
}

/// Points `spacing_m` apart along a flight's path (screen metres): a dotted trace.
fn dotted_path(samples: &[Sample], spacing_m: f64) -> Vec<(f64, f64)> {
    let spacing_m = spacing_m.max(1e-6);
    let mut out = Vec::new();
    let mut to_next = 0.0;
    for w in samples.windows(2) {
        let (a, b) = (screen(w[0].position_m), screen(w[1].position_m));
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        if !len.is_finite() {
            continue;
        }
        let mut at = to_next;
        while at <= len {
            let f = if len > 0.0 { at / len } else { 0.0 };
            out.push((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
            at += spacing_m;
        }
        to_next = at - len;
        // Bounded for any input: a path far longer than the plot is thinned, never unbounded.
        if out.len() > 20_000 {
            break;
        }
    }
    out
}

/// Plot bounds with equal scales on both axes for a canvas of `cols` × `rows` cells, centred on
/// the box [x0, x1] × [y0, y1] (screen metres).
pub fn equal_aspect_bounds(
    x: (f64, f64),
    y: (f64, f64),
    cols: u16,
    rows: u16,
) -> ([f64; 2], [f64; 2]) {
    let (cols, rows) = (f64::from(cols.max(1)), f64::from(rows.max(1)));
    // A cell is about twice as tall as it is wide: metres per cell width = m, per cell height = 2m.
    let m = ((x.1 - x.0) / cols)
        .max((y.1 - y.0) / (2.0 * rows))
        .max(1e-6);
    let (cx, cy) = ((x.0 + x.1) / 2.0, (y.0 + y.1) / 2.0);
    let (hw, hh) = (m * cols / 2.0, m * rows);
    ([cx - hw, cx + hw], [cy - hh, cy + hh])
}

/// The view that fits `flight` (and `also`, a trace beside it) on a canvas (the field plot's
/// inside): the paths and the thrower with a margin, the 2 m ring at least, and a free row at
/// the top and the bottom for labels.
pub fn field_view(flight: &Flight, also: Option<&Flight>, canvas: Rect) -> ([f64; 2], [f64; 2]) {
    let (mut x0, mut x1, mut y0, mut y1) = (-2.5f64, 2.5f64, -2.5f64, 2.5f64);
    for s in flight
        .samples
        .iter()
        .chain(also.into_iter().flat_map(|f| &f.samples))
    {
        let (x, y) = screen(s.position_m);
        if x.is_finite() && y.is_finite() {
            x0 = x0.min(x - 1.0);
            x1 = x1.max(x + 1.0);
            y0 = y0.min(y - 1.0);
            y1 = y1.max(y + 1.0);
        }
    }
    let label_rows = 1.0 / f64::from(canvas.height.max(2));
    let h = y1 - y0;
    y1 += h * label_rows;
    y0 -= h * label_rows;
    equal_aspect_bounds((x0, x1), (y0, y1), canvas.width, canvas.height)
}

impl Widget for TopDown<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let inner = self.block.inner(area);
        self.block.render(area, buf);
        if inner.width < 4 || inner.height < 2 {
            return;
        }
        let look = self.look;
        let g = look.g;
        let ascii = g.ascii;
        // Without colour (or in ASCII) the rings, the Aussie lines and the other model's trace
        // are one character a cell, each its own (`·`/`.`, `:`, `~`), so that only the flight's
        // path is drawn in Braille (`*` in ASCII): told apart by shape alone.
        let plain = ascii || !look.colour;
        let samples = &self.flight.samples;
        let pts: Vec<(f64, f64)> = samples.iter().map(|s| screen(s.position_m)).collect();
        // A locked view keeps its place and scale; refitted to the canvas so that circles stay
        // round should the window change size.
        let (xb, yb) = match self.view {
            Some((x, y)) => {
                equal_aspect_bounds((x[0], x[1]), (y[0], y[1]), inner.width, inner.height)
            }
            None => field_view(self.flight, self.trace.map(|(f, _)| f), inner),
        };
        // Aussie-round lines only as far as the flight goes (and the next one beyond it).
        let range_m = self.flight.summary.range_m;
        let aussie: Vec<f64> = AUSSIE_RADII_M
            .iter()
            .copied()
            .filter(|r| *r <= range_m + 10.0)
            .collect();
        let metres_per_dot =
            (xb[1] - xb[0]) / (f64::from(inner.width) * if plain { 1.0 } else { 2.0 });
        let landing = self
            .flight
            .summary
            .landing_point_m
            .map(|p| screen([p[0], p[1], 0.0]));
        let last = samples.last().map(|s| screen(s.position_m));
        let wind = if self.wind_m_s > 0.0 {
            format!("wind {} {:.1} m/s", g.wind_arrow, self.wind_m_s)
        } else {
            "calm".to_string()
        };
        let path_colour = look.colour(theme::PATH);
        let trace_colour = look.colour(theme::UI_DIM);
        // The trace: a dot every few dots' length along the other model's path.
        let trace: Vec<(f64, f64)> = self.trace.map_or_else(Vec::new, |(f, _)| {
            dotted_path(&f.samples, if plain { 2.0 } else { 3.0 } * metres_per_dot)
        });
        let ring_colour = look.colour(theme::ACCURACY_CIRCLE);
        let aussie_colour = look.colour(theme::AUSSIE_LINE);
        // The cell of a screen point, if it is inside the plot.
        let cell = |x: f64, y: f64| -> Option<(u16, u16)> {
            let c = ((x - xb[0]) / (xb[1] - xb[0]) * f64::from(inner.width)).floor();
            let r = ((yb[1] - y) / (yb[1] - yb[0]) * f64::from(inner.height)).floor();
            (c >= 0.0 && r >= 0.0 && c < f64::from(inner.width) && r < f64::from(inner.height))
                .then_some((c as u16, r as u16))
        };
        // The marks, drawn last, over the path and every label: the landing (or the end of a
        // flight that did not land), the catch, and the thrower on top of all.
        let end = match (landing, last) {
            (Some(p), _) => Some((p, g.landing)),
            (None, Some(p)) => Some((p, g.end)),
            _ => None,
        };
        let catch = self
            .flight
            .summary
            .catch
            .as_ref()
            .map(|c| screen(c.position_m));
        let marks: Vec<((u16, u16), &str, Style)> = [
            end.map(|(p, m)| (p, m, look.bold().fg(look.colour(theme::LANDING)))),
            catch.map(|p| (p, g.catch, look.bold().fg(look.colour(theme::THROWER)))),
            Some((
                (0.0, 0.0),
                g.thrower,
                look.bold().fg(look.colour(theme::THROWER)),
            )),
        ]
        .into_iter()
        .flatten()
        .filter_map(|((x, y), m, style)| cell(x, y).map(|c| (c, m, style)))
        .collect();
        // Ring labels: few (10 m and the Aussie-round lines), each outside its ring where the
        // ring crosses the thrower's row, on the side of the plot with more room, so that a
        // label stays put while the view stays; never on the top or bottom row (wind, scale,
        // downrange), over a mark, or run into another label.
        let mut taken: Vec<(u16, u16, u16)> = marks
            .iter()
            .map(|&((c, r), _, _)| (r, c.saturating_sub(1), c + 1))
            .collect(); // (row, first col, last col)
        let mut labels: Vec<(u16, u16, String, Color)> = Vec::new();
        let left_side = -xb[0] >= xb[1];
        let rings =
            std::iter::once((10.0, ring_colour)).chain(aussie.iter().map(|r| (*r, aussie_colour)));
        for (r, colour) in rings {
            let text = format!("{r:.0} m");
            let w = text.chars().count() as u16;
            let x = if left_side { -r } else { r };
            let Some((c, row)) = cell(x, 0.0) else {
                continue;
            };
            let first = if left_side {
                c.saturating_sub(w + 1)
            } else {
                c + 2
            };
            let last = first + w - 1;
            if row == 0 || row + 1 >= inner.height || last + 1 >= inner.width || first == 0 {
                continue;
            }
            let (a0, b0) = (first - 1, last + 1);
            if taken
                .iter()
                .any(|&(tr, a, b)| tr == row && a0 <= b && a <= b0)
            {
                continue;
            }
            taken.push((row, a0, b0));
            labels.push((first, row, text, colour));
        }
        let canvas = Canvas::default()
            .x_bounds(xb)
            .y_bounds(yb)
            .marker(if ascii {
                Marker::Custom('.')
            } else if plain {
                Marker::Custom('·')
            } else {
                Marker::Braille
            })
            .paint(move |ctx: &mut Context| {
                for r in ACCURACY_RADII_M {
                    let coords = dotted_circle(r, 2.5 * metres_per_dot, 1);
                    ctx.draw(&Points {
                        coords: &coords,
                        color: ring_colour,
                    });
                }
                if plain {
                    ctx.layer();
                    ctx.marker(Marker::Custom(':'));
                }
                for r in &aussie {
                    // Dashed, unlike the dotted rings.
                    let coords = dotted_circle(*r, 1.2 * metres_per_dot, 3);
                    ctx.draw(&Points {
                        coords: &coords,
                        color: aussie_colour,
                    });
                }
                if !trace.is_empty() {
                    ctx.layer();
                    if plain {
                        ctx.marker(Marker::Custom('~'));
                    }
                    ctx.draw(&Points {
                        coords: &trace,
                        color: trace_colour,
                    });
                }
                ctx.layer();
                if ascii {
                    ctx.marker(Marker::Custom('*'));
                } else if plain {
                    ctx.marker(Marker::Braille);
                }
                for w in pts.windows(2) {
                    ctx.draw(&CanvasLine::new(
                        w[0].0,
                        w[0].1,
                        w[1].0,
                        w[1].1,
                        path_colour,
                    ));
                }
            });
        canvas.render(inner, buf);
        for (c, r, text, colour) in labels {
            let padded = format!(" {text} ");
            buf.set_string(
                inner.x + c - 1,
                inner.y + r,
                &padded,
                Style::default().fg(colour),
            );
        }
        buf.set_string(inner.x, inner.y, &wind, look.fg(theme::WIND));
        // The scale always (a locked zoom says so on the bottom row, so that the scale is never
        // pushed off a narrow plot: issue 18).
        let scale = format!("{:.0} m across", xb[1] - xb[0]);
        let w = scale.len() as u16;
        if inner.width > w + wind.chars().count() as u16 + 1 {
            buf.set_string(inner.right() - w, inner.y, &scale, look.dim());
        }
        let down = format!("{} downrange", g.up_arrow);
        buf.set_string(inner.x, inner.bottom() - 1, &down, look.dim());
        let left = inner.x + down.chars().count() as u16 + 1;
        let mut notes: Vec<(String, Style)> = Vec::new();
        if let Some((_, name)) = self.trace {
            let mark = if plain { "~~" } else { "···" };
            notes.push((format!("{mark} {name}"), Style::default().fg(trace_colour)));
        }
        if self.view.is_some() {
            notes.push(("zoom locked".to_string(), look.dim()));
        }
        // The notes that fit, right-aligned on the bottom row, the last one nearest the corner.
        let mut right = inner.right();
        for (text, style) in notes.into_iter().rev() {
            let w = text.chars().count() as u16;
            if right < left + w {
                continue;
            }
            right -= w;
            buf.set_string(right, inner.bottom() - 1, &text, style);
            right = right.saturating_sub(1);
        }
        for ((c, r), mark, style) in marks {
            buf.set_string(inner.x + c, inner.y + r, mark, style);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_aspect_bounds_keep_metres_per_dot_equal() {
        let (xb, yb) = equal_aspect_bounds((-5.0, 15.0), (-2.0, 20.0), 40, 10);
        let per_col = (xb[1] - xb[0]) / 40.0;
        let per_row = (yb[1] - yb[0]) / 10.0;
        assert!(
            (per_row - 2.0 * per_col).abs() < 1e-12,
            "{per_col} {per_row}"
        );
        assert!(xb[0] <= -5.0 && xb[1] >= 15.0 && yb[0] <= -2.0 && yb[1] >= 20.0);
    }

    #[test]
    fn the_thrower_looks_up_the_screen_and_right_is_right() {
        // Downrange (+X) is up; the thrower's left (+Y) is screen left.
        assert_eq!(screen([10.0, 0.0, 0.0]), (0.0, 10.0));
        assert_eq!(screen([0.0, 3.0, 0.0]), (-3.0, 0.0));
    }

    #[test]
    fn nice_ranges_include_zero_and_round_outward() {
        assert_eq!(nice_range(3.2, 21.0, Some(0.0)), (0.0, 30.0));
        let (lo, hi) = nice_range(-12.0, 340.0, Some(0.0));
        assert!(lo <= -12.0 && hi >= 340.0);
        assert_eq!(nice_range(5.0, 5.0, None), (5.0, 6.0));
    }

    /// Two curves that run together for half the plot, then part: both letters show along
    /// the shared half (taking turns), each alone after it; drawn on an 8 × 4 plot.
    #[test]
    fn letter_curves_take_turns_where_they_meet() {
        let series = |mark, end: f64| Series {
            name: "x",
            colour: Color::Reset,
            ascii_mark: mark,
            points: vec![(0.0, 0.0), (1.0, 0.0), (2.0, end)],
        };
        let (a, b) = (series('u', 0.0), series('e', 3.0));
        let area = Rect::new(0, 0, 8, 4);
        let mut buf = Buffer::empty(area);
        draw_letter_curves(&[(&a, (0.0, 3.0)), (&b, (0.0, 3.0))], 2.0, area, &mut buf);
        let row = |y: u16| -> String { (0..8).map(|x| buf[(x, y)].symbol()).collect() };
        let bottom = row(3);
        // The shared stretch (columns 0–3) alternates; then u stays on the bottom row.
        assert_eq!(&bottom[..4], "ueue", "{bottom}");
        assert_eq!(&bottom[4..], "uuuu", "{bottom}");
        assert!(row(0).ends_with('e'), "e climbs to the top: {}", row(0));
    }

    #[test]
    fn dashed_circles_leave_gaps() {
        assert_eq!(dotted_circle(10.0, 1.0, 1).len(), 63);
        assert!(dotted_circle(10.0, 1.0, 3).len() < 40);
    }
}
