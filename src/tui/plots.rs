//! The text plots: quantities against time, and the field seen from above.
//!
//! Both draw on ratatui's [`Canvas`]: Braille dots normally, one plain character per cell in
//! ASCII mode (a different letter per series, so the plot reads without colour too).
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
use ratatui::text::{Line, Span};
use ratatui::widgets::canvas::{Canvas, Context, Line as CanvasLine, Points};
use ratatui::widgets::{Block, Widget};

use crate::sim::{Flight, Sample};
use crate::theme;

use super::view::{Glyphs, colour};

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
        if let Some(last) = samples.last() {
            if points.last().map(|p| p.0) != Some(last.t_s) {
                points.push((last.t_s, value(last)));
            }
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
    let raw = (hi - lo) / 4.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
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

/// Quantities against time since release, with the y range written on the left edge.
#[derive(Debug, Clone)]
pub struct TimePlot<'a> {
    /// The block (border and title) around the plot.
    pub block: Block<'a>,
    /// The curves.
    pub series: Vec<Series>,
    /// A value the y range always includes (0 for most quantities).
    pub include: Option<f64>,
    /// Plain characters instead of Braille.
    pub ascii: bool,
    /// The flight's duration (s), the x range.
    pub t_end_s: f64,
    /// The symbols of the current mode.
    pub glyphs: Glyphs,
}

impl TimePlot<'_> {
    /// The legend: each series' name in its colour (with its letter in ASCII mode).
    pub fn legend(series: &[Series], ascii: bool) -> Vec<Span<'static>> {
        let mut spans = Vec::new();
        for s in series {
            let text = if ascii {
                format!(" {}={}", s.ascii_mark, s.name)
            } else {
                format!(" {}", s.name)
            };
            spans.push(Span::styled(text, Style::default().fg(s.colour)));
        }
        spans
    }
}

impl Widget for TimePlot<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let inner = self.block.inner(area);
        self.block.render(area, buf);
        if inner.width < 4 || inner.height < 2 {
            return;
        }
        let lo = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .fold(f64::INFINITY, f64::min);
        let hi = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .fold(f64::NEG_INFINITY, f64::max);
        let (y0, y1) = nice_range(lo, hi, self.include);
        let t_end = if self.t_end_s > 0.0 {
            self.t_end_s
        } else {
            1.0
        };
        let ascii = self.ascii;
        let series = &self.series;
        let top_label = axis_number(y1, y1 - y0);
        let bottom_label = axis_number(y0, y1 - y0);
        let bottom_len = bottom_label.len() as u16;
        let time_label = format!("{t_end:.1} s");
        let label_style = Style::default().fg(Color::DarkGray);
        let zero_line = y0 < 0.0 && y1 > 0.0;
        let zero_mark = self.glyphs.zero_line;
        let canvas = Canvas::default()
            .x_bounds([0.0, t_end])
            .y_bounds([y0, y1])
            .marker(if ascii {
                Marker::Custom(zero_mark)
            } else {
                Marker::Braille
            })
            .paint(move |ctx: &mut Context| {
                if zero_line {
                    ctx.draw(&CanvasLine::new(0.0, 0.0, t_end, 0.0, Color::DarkGray));
                    ctx.layer();
                }
                for s in series {
                    if ascii {
                        ctx.marker(Marker::Custom(s.ascii_mark));
                    }
                    for w in s.points.windows(2) {
                        ctx.draw(&CanvasLine::new(w[0].0, w[0].1, w[1].0, w[1].1, s.colour));
                    }
                    ctx.layer();
                }
                ctx.print(0.0, y1, Line::styled(top_label.clone(), label_style));
                ctx.print(0.0, y0, Line::styled(bottom_label.clone(), label_style));
            });
        canvas.render(inner, buf);
        // The time axis' end, at the bottom right inside the plot.
        let w = time_label.chars().count() as u16;
        if inner.width > w + bottom_len + 1 {
            buf.set_string(
                inner.right() - w,
                inner.bottom() - 1,
                &time_label,
                label_style,
            );
        }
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
    /// Plain characters instead of Braille.
    pub ascii: bool,
    /// The symbols of the current mode.
    pub glyphs: Glyphs,
}

/// Accuracy circles (m).
pub const ACCURACY_RADII_M: [f64; 5] = [2.0, 4.0, 6.0, 8.0, 10.0];
/// Aussie-round distance lines (m).
pub const AUSSIE_RADII_M: [f64; 4] = [20.0, 30.0, 40.0, 50.0];

/// Screen coordinates of a field point: right = −Y, up = +X.
fn screen(p: [f64; 3]) -> (f64, f64) {
    (-p[1], p[0])
}

/// Points spaced `spacing_m` apart around a circle of `radius_m` about the thrower: rings drawn
/// dotted, so that the solid flight path stands out from them even without colour.
fn dotted_circle(radius_m: f64, spacing_m: f64) -> Vec<(f64, f64)> {
    let n =
        ((std::f64::consts::TAU * radius_m / spacing_m.max(1e-6)).round() as usize).clamp(8, 2000);
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            (radius_m * a.cos(), radius_m * a.sin())
        })
        .collect()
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

impl Widget for TopDown<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let inner = self.block.inner(area);
        self.block.render(area, buf);
        if inner.width < 4 || inner.height < 2 {
            return;
        }
        let samples = &self.flight.samples;
        let pts: Vec<(f64, f64)> = samples.iter().map(|s| screen(s.position_m)).collect();
        // The path and the thrower, with a margin; the 2 m circle at least.
        let (mut x0, mut x1, mut y0, mut y1) = (-2.5f64, 2.5f64, -2.5f64, 2.5f64);
        for &(x, y) in &pts {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x - 1.0);
                x1 = x1.max(x + 1.0);
                y0 = y0.min(y - 1.0);
                y1 = y1.max(y + 1.0);
            }
        }
        // A row of labels at the top: leave it free of the path.
        let label_rows = 1.0 / f64::from(inner.height.max(2));
        y1 += (y1 - y0) * label_rows;
        let (xb, yb) = equal_aspect_bounds((x0, x1), (y0, y1), inner.width, inner.height);
        // Aussie-round lines only as far as the flight goes (and the next one beyond it).
        let range_m = self.flight.summary.range_m;
        let aussie: Vec<f64> = AUSSIE_RADII_M
            .iter()
            .copied()
            .filter(|r| *r <= range_m + 10.0)
            .collect();
        // Every accuracy ring where they are at least 4 dots apart, else every other one.
        let metres_per_dot =
            (xb[1] - xb[0]) / (f64::from(inner.width) * if self.ascii { 1.0 } else { 2.0 });
        let ring_step = if 2.0 / metres_per_dot >= 4.0 { 1 } else { 2 };
        let ascii = self.ascii;
        let g = self.glyphs;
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
        let path_colour = colour(theme::PATH);
        let canvas = Canvas::default()
            .x_bounds(xb)
            .y_bounds(yb)
            .marker(if ascii {
                Marker::Custom('.')
            } else {
                Marker::Braille
            })
            .paint(move |ctx: &mut Context| {
                for r in ACCURACY_RADII_M.iter().step_by(ring_step) {
                    let coords = dotted_circle(*r, 2.5 * metres_per_dot);
                    ctx.draw(&Points {
                        coords: &coords,
                        color: colour(theme::ACCURACY_CIRCLE),
                    });
                }
                for r in &aussie {
                    let coords = dotted_circle(*r, 2.5 * metres_per_dot);
                    ctx.draw(&Points {
                        coords: &coords,
                        color: colour(theme::AUSSIE_LINE),
                    });
                }
                ctx.layer();
                if ascii {
                    ctx.marker(Marker::Custom('*'));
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
                ctx.layer();
                ctx.print(
                    0.0,
                    0.0,
                    Line::styled(
                        g.thrower.to_string(),
                        Style::default().fg(colour(theme::THROWER)),
                    ),
                );
                match (landing, last) {
                    (Some((x, y)), _) => {
                        ctx.print(
                            x,
                            y,
                            Line::styled(
                                g.landing.to_string(),
                                Style::default().fg(colour(theme::LANDING)),
                            ),
                        );
                    }
                    (None, Some((x, y))) => {
                        ctx.print(
                            x,
                            y,
                            Line::styled(
                                g.end.to_string(),
                                Style::default().fg(colour(theme::LANDING)),
                            ),
                        );
                    }
                    _ => {}
                }
            });
        canvas.render(inner, buf);
        buf.set_string(
            inner.x,
            inner.y,
            &wind,
            Style::default().fg(colour(theme::WIND)),
        );
        let scale = format!("{:.0} m across", xb[1] - xb[0]);
        let w = scale.len() as u16;
        if inner.width > w + wind.chars().count() as u16 + 2 {
            buf.set_string(
                inner.right() - w,
                inner.y,
                &scale,
                Style::default().fg(Color::DarkGray),
            );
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
}
