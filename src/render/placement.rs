//! Where a label goes, the one rule of every figure: beside its point on the side clearest of
//! the path, never on a label already placed ([`Taken`], [`clear_spot`], [`clear_label`]),
//! inside the plot's bounds (a label with a usual place keeps it while that is free,
//! [`written_or_clear`]); a ring's label goes round its ring past the labels placed
//! ([`LabelBox`]).

use plotters::coord::CoordTranslate;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::error::DrawResult;

/// Absolute pixel ranges (x, y) that labels must stay inside.
pub(super) type Bounds = (std::ops::Range<i32>, std::ops::Range<i32>);

/// A placed label's box (drawing pixels), against which the next label is checked: how ring
/// labels keep off each other (and off the wind's words) on every field figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct LabelBox {
    pub left: i32,
    pub top: i32,
    pub right: i32,
    pub bottom: i32,
}

impl LabelBox {
    /// The box of a `size` label whose top-left corner is `corner`.
    pub fn at((x, y): (i32, i32), (w, h): (i32, i32)) -> LabelBox {
        LabelBox {
            left: x,
            top: y,
            right: x + w,
            bottom: y + h,
        }
    }

    /// The box widened by `pad` on every side (a halo's width).
    pub fn padded(self, pad: i32) -> LabelBox {
        LabelBox {
            left: self.left - pad,
            top: self.top - pad,
            right: self.right + pad,
            bottom: self.bottom + pad,
        }
    }

    /// The box of a `size` text anchored at `at` (pixels) by `pos`, as plotters lays it out.
    pub fn anchored(at: (i32, i32), (w, h): (i32, i32), pos: Pos) -> LabelBox {
        let left = at.0
            - match pos.h_pos {
                HPos::Left => 0,
                HPos::Center => w / 2,
                HPos::Right => w,
            };
        let top = at.1
            - match pos.v_pos {
                VPos::Top => 0,
                VPos::Center => h / 2,
                VPos::Bottom => h,
            };
        LabelBox::at((left, top), (w, h))
    }

    /// Whether the two boxes share any area (touching edges do not).
    pub fn meets(&self, other: &LabelBox) -> bool {
        self.left < other.right
            && other.left < self.right
            && self.top < other.bottom
            && other.top < self.bottom
    }

    /// Whether the box meets any of `placed`.
    pub fn meets_any(&self, placed: &[LabelBox]) -> bool {
        placed.iter().any(|b| self.meets(b))
    }
}

/// Of the top-left `corners` of a `size` label (moved inside `bounds`), the first that is at least
/// `enough` pixels clear of every `path` pixel, or else the one farthest from them.
pub(super) fn clearest(
    corners: &[(i32, i32)],
    size: (i32, i32),
    path: &[(i32, i32)],
    bounds: &Bounds,
    enough: i32,
) -> (i32, i32) {
    let (w, h) = size;
    let inside = |(x, y): (i32, i32)| {
        (
            x.min(bounds.0.end - w).max(bounds.0.start),
            y.min(bounds.1.end - h).max(bounds.1.start),
        )
    };
    let clearance = |(x, y): (i32, i32)| {
        path.iter()
            .map(|&(px, py)| {
                let dx = (x - px).max(0).max(px - (x + w));
                let dy = (y - py).max(0).max(py - (y + h));
                dx * dx + dy * dy
            })
            .min()
            .unwrap_or(i32::MAX)
            .min(enough * enough)
    };
    corners
        .iter()
        .map(|c| inside(*c))
        .fold(((0, 0), -1), |best, c| {
            let d = clearance(c);
            if d > best.1 { (c, d) } else { best }
        })
        .0
}

/// Of a row of tick labels (each with its tick's index, the value over the step, and its box),
/// the least stride (1, 2, 5, 10 … ticks) at which the labels of the ticks whose index is a
/// multiple of it meet none of each other: a crowded axis labels every second or fifth tick, on
/// round values, instead of running its numbers together.
pub(super) fn tick_stride(ticks: &[(i64, LabelBox)]) -> i64 {
    let clear = |k: i64| {
        let kept: Vec<&LabelBox> = ticks
            .iter()
            .filter(|(i, _)| i % k == 0)
            .map(|(_, b)| b)
            .collect();
        kept.iter()
            .enumerate()
            .all(|(n, a)| kept[n + 1..].iter().all(|b| !a.meets(b)))
    };
    [1, 2, 5, 10, 20, 50, 100]
        .into_iter()
        .find(|k| clear(*k))
        .unwrap_or(1000)
}

/// What the labels of one figure keep clear of: the path (pixels), which a label may touch
/// when no side of its point is clear of it, and the labels already placed (their boxes), which
/// a label never covers: it goes farther out, or is left out when every spot is covered (the
/// legend names the marks).
#[derive(Debug, Clone, Default)]
pub(super) struct Taken {
    /// Pixels of the path and of what else the labels should keep off (marks, lines).
    pub path: Vec<(i32, i32)>,
    /// The boxes of the texts already drawn.
    pub labels: Vec<LabelBox>,
}

impl Taken {
    /// Nothing taken but the `path` pixels.
    pub fn path(path: Vec<(i32, i32)>) -> Taken {
        Taken {
            path,
            labels: Vec::new(),
        }
    }

    /// Records a text drawn at `corner` (top-left), `size` pixels: later labels keep off it.
    pub fn add_label(&mut self, corner: (i32, i32), size: (i32, i32)) {
        self.path.extend(box_pixels(corner, size));
        self.labels.push(LabelBox::at(corner, size));
    }
}

/// The top-left corner for a `size` label beside `anchor` (pixels), `gap` away, on whichever
/// side (right, left, above, below, the diagonals, or farther below or above) keeps it farthest
/// from the `taken` path, inside `bounds`, and on no label already placed: when every side near
/// the point is covered, the same sides twice and three times as far out; `None` when even those
/// are.
pub(super) fn clear_spot(
    anchor: (i32, i32),
    size: (i32, i32),
    gap: i32,
    taken: &Taken,
    bounds: &Bounds,
) -> Option<(i32, i32)> {
    let (w, h) = size;
    let (x, y) = anchor;
    let inside = |(x, y): (i32, i32)| {
        (
            x.min(bounds.0.end - w).max(bounds.0.start),
            y.min(bounds.1.end - h).max(bounds.1.start),
        )
    };
    let free = |c: &(i32, i32)| !LabelBox::at(*c, size).meets_any(&taken.labels);
    [1, 2, 3].into_iter().find_map(|k| {
        let (gap, far) = (k * gap, 3 * k * gap);
        let candidates: Vec<(i32, i32)> = [
            (x + gap, y - h / 2),
            (x - gap - w, y - h / 2),
            (x - w / 2, y - gap - h),
            (x - w / 2, y + gap),
            (x + gap, y + gap),
            (x + gap, y - gap - h),
            (x - gap - w, y + gap),
            (x - gap - w, y - gap - h),
            (x - w / 2, y + far),
            (x - w / 2, y - far - h),
        ]
        .into_iter()
        .map(inside)
        .filter(free)
        .collect();
        (!candidates.is_empty()).then(|| clearest(&candidates, size, &taken.path, bounds, gap))
    })
}

/// The top-left corner for a `size` label: `written` (where its figure writes it) when that box is
/// inside `bounds` and on no label placed, else [`clear_spot`] beside `anchor`: a label keeps its
/// usual place while it is free, and moves by the one rule when it is not.
pub(super) fn written_or_clear(
    written: (i32, i32),
    anchor: (i32, i32),
    size: (i32, i32),
    gap: i32,
    taken: &Taken,
    bounds: &Bounds,
) -> Option<(i32, i32)> {
    let b = LabelBox::at(written, size);
    let inside = b.left >= bounds.0.start
        && b.right <= bounds.0.end
        && b.top >= bounds.1.start
        && b.bottom <= bounds.1.end;
    if inside && !b.meets_any(&taken.labels) {
        Some(written)
    } else {
        clear_spot(anchor, size, gap, taken, bounds)
    }
}

/// The outline of a label box as pixels, so later labels can keep clear of it too.
pub(super) fn box_pixels((x, y): (i32, i32), (w, h): (i32, i32)) -> Vec<(i32, i32)> {
    let mut px = Vec::new();
    for i in (0..=w).step_by(3) {
        px.push((x + i, y));
        px.push((x + i, y + h));
    }
    for j in (0..=h).step_by(3) {
        px.push((x, y + j));
        px.push((x + w, y + j));
    }
    px
}

/// Draws `text` beside the point `at` of `area`, on the side clearest of `taken` and on no label
/// already placed ([`clear_spot`]), and records its box in `taken` so that the next label keeps
/// clear of it. A label with no free spot is left out.
pub(super) fn clear_label<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    at: &CT::From,
    text: &str,
    style: &TextStyle<'_>,
    gap: i32,
    taken: &mut Taken,
    bounds: &Bounds,
) -> DrawResult<DB> {
    let (w, h) = area.estimate_text_size(text, style)?;
    let size = (w as i32, h as i32);
    let Some(corner) = clear_spot(area.map_coordinate(at), size, gap, taken, bounds) else {
        return Ok(());
    };
    taken.add_label(corner, size);
    text_at_corner(area, corner, text, style)
}

/// Draws `text` with its top-left corner at `corner` (drawing pixels), wherever that is: plotters
/// moves a text's anchor inside the area it is drawn on, so a label placed outside a chart's
/// plotting area but inside its bounds (in the chart's margin) is anchored at a point of the
/// area and shifted from there to its corner.
pub(super) fn text_at_corner<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    corner: (i32, i32),
    text: &str,
    style: &TextStyle<'_>,
) -> DrawResult<DB> {
    let (xs, ys) = area.get_pixel_range();
    let anchor = (
        corner.0.clamp(xs.start, (xs.end - 1).max(xs.start)),
        corner.1.clamp(ys.start, (ys.end - 1).max(ys.start)),
    );
    area.use_screen_coord().draw(
        &(EmptyElement::at(anchor)
            + Text::new(
                text.to_string(),
                (corner.0 - anchor.0, corner.1 - anchor.1),
                style.pos(Pos::new(HPos::Left, VPos::Top)),
            )),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_keep_clear_of_the_path() {
        let bounds = (0..200, 0..200);
        // A path running left of the anchor: the label goes right.
        let path = Taken::path((0..100).map(|x| (x, 100)).collect());
        assert_eq!(
            clear_spot((100, 100), (30, 10), 5, &path, &bounds),
            Some((105, 95))
        );
        // A path running right of it: the label goes left.
        let path = Taken::path((100..200).map(|x| (x, 100)).collect());
        assert_eq!(
            clear_spot((100, 100), (30, 10), 5, &path, &bounds),
            Some((65, 95))
        );
        // Kept inside the bounds.
        assert_eq!(
            clear_spot((195, 100), (30, 10), 5, &Taken::default(), &bounds),
            Some((170, 95))
        );
    }

    #[test]
    fn a_label_keeps_its_place_while_it_is_free() {
        let bounds = (0..200, 0..200);
        let mut taken = Taken::default();
        assert_eq!(
            written_or_clear((10, 10), (5, 5), (30, 10), 5, &taken, &bounds),
            Some((10, 10))
        );
        // Covered: it moves beside its anchor, onto no label.
        taken.add_label((0, 0), (60, 30));
        let spot = written_or_clear((10, 10), (100, 100), (30, 10), 5, &taken, &bounds)
            .expect("room elsewhere");
        assert!(!LabelBox::at(spot, (30, 10)).meets_any(&taken.labels));
        // Out of bounds: moved inside.
        let spot = written_or_clear(
            (190, 100),
            (190, 100),
            (30, 10),
            5,
            &Taken::default(),
            &bounds,
        )
        .expect("room");
        assert!(spot.0 + 30 <= 200, "{spot:?}");
    }

    #[test]
    fn a_crowded_row_of_ticks_labels_every_second_or_fifth() {
        // Labels 30 px wide: 40 px apart they fit; 20 px apart every second does; 8 px apart
        // every fifth.
        let row = |apart: i32| -> Vec<(i64, LabelBox)> {
            (-4..=8)
                .map(|i| (i, LabelBox::at((i as i32 * apart, 0), (30, 10))))
                .collect()
        };
        assert_eq!(tick_stride(&row(40)), 1);
        assert_eq!(tick_stride(&row(20)), 2);
        assert_eq!(tick_stride(&row(8)), 5);
    }

    #[test]
    fn labels_never_cover_a_placed_label() {
        let bounds = (0..400, 0..400);
        // Labels all round the point, near: the label goes farther out, onto none of them.
        let mut taken = Taken::default();
        for corner in [(105, 95), (65, 95), (85, 85), (85, 105), (105, 105)] {
            taken.add_label(corner, (30, 10));
        }
        for corner in [(105, 85), (65, 105), (65, 85), (85, 115), (85, 75)] {
            taken.add_label(corner, (30, 10));
        }
        let spot = clear_spot((100, 100), (30, 10), 5, &taken, &bounds).expect("farther out");
        assert!(
            !LabelBox::at(spot, (30, 10)).meets_any(&taken.labels),
            "{spot:?} covers a label"
        );
        // A label over the whole plot: nowhere to go, so the label is left out.
        let mut taken = Taken::default();
        taken.add_label((0, 0), (400, 400));
        assert_eq!(clear_spot((100, 100), (30, 10), 5, &taken, &bounds), None);
    }

    #[test]
    fn label_boxes_meet_when_they_share_area() {
        let a = LabelBox::at((0, 0), (20, 10));
        assert!(a.meets(&LabelBox::at((19, 9), (5, 5))));
        // Touching edges are not a collision.
        assert!(!a.meets(&LabelBox::at((20, 0), (5, 5))));
        assert!(!a.meets(&LabelBox::at((0, 10), (5, 5))));
        // A halo makes them meet.
        assert!(a.padded(1).meets(&LabelBox::at((20, 0), (5, 5))));
        assert!(a.meets_any(&[LabelBox::at((50, 50), (1, 1)), LabelBox::at((5, 5), (1, 1))]));
        assert!(!a.meets_any(&[]));
    }
}
