//! The marks of what matters on a figure ([`Mark`]: catch, range point, landing, greatest
//! height), drawn the same on every figure and in the legends.

use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;

use super::colours::Rgb;
use super::context::Context;
use super::error::DrawResult;
use super::lines::BackendCoord;
use super::palette::Palette;
use super::placement::{Bounds, Taken, clear_label};

/// The marks of what matters on a figure, the same on every figure and in the legends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Mark {
    /// Where it was caught: a filled circle, ringed.
    Catch,
    /// The point of greatest range: a filled diamond, outlined.
    Range,
    /// Where it came down: a heavy cross.
    Landing,
    /// The greatest height: a filled triangle, outlined.
    Peak,
}

impl Mark {
    /// The mark's colour.
    pub fn colour(self, pal: &Palette) -> Rgb {
        match self {
            Mark::Catch => pal.catch,
            Mark::Range => pal.range_point,
            Mark::Landing => pal.landing,
            Mark::Peak => pal.height,
        }
    }
}

/// Radius of a mark (drawing pixels).
pub(super) fn mark_radius(ctx: &Context<'_>) -> i32 {
    (ctx.small_px * 0.45).round() as i32
}

/// Draws `mark` centred on the drawing pixel `at`.
pub(super) fn draw_mark<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    at: BackendCoord,
    mark: Mark,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let r = mark_radius(ctx);
    let fill = ctx.colour(mark.colour(pal)).filled();
    let edge = ctx.stroke(pal.ink, ctx.hair);
    let (x, y) = at;
    match mark {
        Mark::Catch => {
            area.draw(&Circle::new(at, r, fill))?;
            area.draw(&Circle::new(at, r, edge))
        }
        Mark::Range => {
            let d = r + r / 4;
            let pts = vec![(x, y - d), (x + d, y), (x, y + d), (x - d, y)];
            area.draw(&Polygon::new(pts.clone(), fill))?;
            let mut ring = pts.clone();
            ring.push(pts[0]);
            area.draw(&PathElement::new(ring, edge))
        }
        Mark::Landing => area.draw(&Cross::new(
            at,
            r,
            ctx.stroke(mark.colour(pal), ctx.thick()),
        )),
        Mark::Peak => {
            let d = r + r / 4;
            let pts = vec![(x, y - d), (x + d, y + d * 3 / 4), (x - d, y + d * 3 / 4)];
            area.draw(&Polygon::new(pts.clone(), fill))?;
            let mut ring = pts.clone();
            ring.push(pts[0]);
            area.draw(&PathElement::new(ring, edge))
        }
    }
}

/// Draws `mark` at the point `at` of a chart's plotting area.
pub(super) fn mark_at<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    ctx: &Context<'_>,
    at: &CT::From,
    mark: Mark,
) -> DrawResult<DB> {
    let px = area.map_coordinate(at);
    draw_mark(&area.use_screen_coord(), ctx, px, mark)
}

/// Draws `mark` at the point `at` of a chart's plotting area and `text` beside it, in the small
/// text, on the side clearest of `taken` and on no label placed (a mark's radius and 4 px away;
/// [`clear_label`]), adding the label's box to `taken`: how the field figures label their range
/// point, landing and catch.
pub(super) fn labelled_mark<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    ctx: &Context<'_>,
    at: &CT::From,
    mark: Mark,
    text: &str,
    taken: &mut Taken,
    bounds: &Bounds,
) -> DrawResult<DB> {
    mark_at(area, ctx, at, mark)?;
    let gap = mark_radius(ctx) + ctx.px(4.0);
    clear_label(area, at, text, &ctx.text(ctx.small_px), gap, taken, bounds)
}
