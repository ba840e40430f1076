//! How the figures draw lines: a series' dash pattern ([`Dash`]), lines without spiky joins
//! ([`smooth_line`], [`series_line`]) and the path coloured by time ([`time_coloured_line`]).

use plotters::coord::{CoordTranslate, Shift};
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::context::Context;
use super::error::DrawResult;

/// A line's dash pattern: series drawn together differ in pattern as well as colour, so they
/// read in grey and to a colour-blind reader.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Dash {
    /// Unbroken.
    Solid,
    /// Long dashes.
    Long,
    /// Short dashes.
    Short,
    /// Dots.
    Dot,
}

impl Dash {
    /// Dash and gap lengths (drawing pixels) for a line of width `w` (already [`Dash::width`]),
    /// none when solid.
    fn pattern(self, ctx: &Context<'_>, w: u32) -> Option<(u32, u32)> {
        let u = (ctx.small_px * 0.5).max(w as f64);
        let (dash, gap) = match self {
            Dash::Solid => return None,
            Dash::Long => (2.4 * u, 0.9 * u),
            Dash::Short => (1.0 * u, 0.8 * u),
            Dash::Dot => (w as f64, 0.6 * u),
        };
        Some((dash.round() as u32, gap.round() as u32))
    }

    /// The stroke width a line of width `w` is drawn at with this pattern: dots half as heavy
    /// again, since a dotted line inks a third of its length (and the light sky blue of
    /// incidence went faint at 640×480 at the data lines' width).
    fn width(self, w: u32) -> u32 {
        match self {
            Dash::Dot => (w * 3).div_ceil(2),
            _ => w,
        }
    }
}

/// A pixel position on the backend.
pub(super) type BackendCoord = (i32, i32);

/// Points of a line in screen pixels, consecutive points at least `min_px` apart (the last one
/// always kept). plotters draws a wide line as a polygon with mitred joins between integer
/// points; the sub-pixel segments of a densely sampled curve make those joins spiky.
pub(super) fn pixel_points<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    points: impl IntoIterator<Item = CT::From>,
    min_px: i32,
) -> Vec<BackendCoord> {
    let mut out: Vec<BackendCoord> = Vec::new();
    let mut pending = None;
    for p in points {
        let q = area.map_coordinate(&p);
        match out.last() {
            Some(last) if (q.0 - last.0).pow(2) + (q.1 - last.1).pow(2) < min_px * min_px => {
                pending = Some(q)
            }
            _ => {
                out.push(q);
                pending = None;
            }
        }
    }
    if let Some(q) = pending
        && out.last() != Some(&q)
    {
        out.push(q);
    }
    out
}

/// Draws a line through `points` (in `area`'s coordinates) without spiky joins.
pub(super) fn smooth_line<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    points: impl IntoIterator<Item = CT::From>,
    style: ShapeStyle,
) -> DrawResult<DB> {
    styled_line(area, ctx_free_min(style), points, style, None)
}

/// The least spacing of a line's points (drawing pixels): one stroke width, so that a densely
/// sampled curve gives the renderer no sub-width segments to join.
fn ctx_free_min(style: ShapeStyle) -> i32 {
    (style.stroke_width as i32).max(2)
}

/// Draws a line through `points` with `dash` (solid when `None`).
fn styled_line<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    min_px: i32,
    points: impl IntoIterator<Item = CT::From>,
    style: ShapeStyle,
    dash: Option<(u32, u32)>,
) -> DrawResult<DB> {
    let px = pixel_points(area, points, min_px);
    if px.len() < 2 {
        return Ok(());
    }
    let screen = area.use_screen_coord();
    match dash {
        None => screen.draw(&PathElement::new(px, style)),
        Some((d, g)) => screen.draw(&DashedPathElement::new(px, d, g, style)),
    }
}

/// Draws a series line through `points` (in `area`'s coordinates) with `dash`.
pub(super) fn series_line<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    ctx: &Context<'_>,
    points: impl IntoIterator<Item = CT::From>,
    style: ShapeStyle,
    dash: Dash,
) -> DrawResult<DB> {
    let style = ShapeStyle {
        stroke_width: dash.width(style.stroke_width),
        ..style
    };
    let pattern = dash.pattern(ctx, style.stroke_width);
    styled_line(area, ctx_free_min(style), points, style, pattern)
}

/// Draws a line through drawing pixels with `dash`.
pub(super) fn dashed<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    px: Vec<BackendCoord>,
    style: ShapeStyle,
    dash: Dash,
) -> DrawResult<DB> {
    let style = ShapeStyle {
        stroke_width: dash.width(style.stroke_width),
        ..style
    };
    match dash.pattern(ctx, style.stroke_width) {
        None => area.draw(&PathElement::new(px, style)),
        Some((d, g)) => area.draw(&DashedPathElement::new(px, d, g, style)),
    }
}

/// Draws a path coloured by time: `points` are (coordinate, share of the flight time).
pub(super) fn time_coloured_line<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    ctx: &Context<'_>,
    points: impl IntoIterator<Item = (CT::From, f64)>,
    width: u32,
) -> DrawResult<DB> {
    let mut px: Vec<(BackendCoord, f64)> = Vec::new();
    let min = (width as i32).max(2);
    for (p, s) in points {
        let q = area.map_coordinate(&p);
        match px.last() {
            Some((last, _)) if (q.0 - last.0).pow(2) + (q.1 - last.1).pow(2) < min * min => {}
            _ => px.push((q, s)),
        }
    }
    let screen = area.use_screen_coord();
    // Runs of a few segments, each in the colour of its middle.
    const RUN: usize = 4;
    let mut i = 0;
    while i + 1 < px.len() {
        let j = (i + RUN).min(px.len() - 1);
        let s = 0.5 * (px[i].1 + px[j].1);
        let c = ctx.colour((ctx.options.palette.time_ramp)(s));
        screen.draw(&PathElement::new(
            px[i..=j].iter().map(|(q, _)| *q).collect::<Vec<_>>(),
            c.stroke_width(width),
        ))?;
        i = j;
    }
    Ok(())
}
