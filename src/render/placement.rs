//! Where a label goes: beside its point on the side clearest of the path and of the labels
//! already placed ([`clear_spot`], [`clear_label`]), inside the plot's bounds.

use plotters::coord::CoordTranslate;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::error::DrawResult;

/// Absolute pixel ranges (x, y) that labels must stay inside.
pub(super) type Bounds = (std::ops::Range<i32>, std::ops::Range<i32>);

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

/// The top-left corner for a `size` label beside `anchor` (pixels), `gap` away, on whichever
/// side (right, left, above, below, the diagonals, or farther below or above) keeps it farthest
/// from the `path` pixels, inside `bounds`.
pub(super) fn clear_spot(
    anchor: (i32, i32),
    size: (i32, i32),
    gap: i32,
    path: &[(i32, i32)],
    bounds: &Bounds,
) -> (i32, i32) {
    let (w, h) = size;
    let (x, y) = anchor;
    let far = 3 * gap;
    let candidates = [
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
    ];
    clearest(&candidates, size, path, bounds, gap)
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

/// Draws `text` beside the point `at` of `area`, on the side clearest of `path` (pixels), and
/// adds its box to `path` so that the next label keeps clear of it.
pub(super) fn clear_label<DB: DrawingBackend, CT: CoordTranslate>(
    area: &DrawingArea<DB, CT>,
    at: &CT::From,
    text: &str,
    style: &TextStyle<'_>,
    gap: i32,
    path: &mut Vec<(i32, i32)>,
    bounds: &Bounds,
) -> DrawResult<DB> {
    let (w, h) = area.estimate_text_size(text, style)?;
    let size = (w as i32, h as i32);
    let corner = clear_spot(area.map_coordinate(at), size, gap, path, bounds);
    path.extend(box_pixels(corner, size));
    area.use_screen_coord().draw(&Text::new(
        text.to_string(),
        corner,
        style.pos(Pos::new(HPos::Left, VPos::Top)),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_keep_clear_of_the_path() {
        let bounds = (0..200, 0..200);
        // A path running left of the anchor: the label goes right.
        let path: Vec<_> = (0..100).map(|x| (x, 100)).collect();
        assert_eq!(
            clear_spot((100, 100), (30, 10), 5, &path, &bounds),
            (105, 95)
        );
        // A path running right of it: the label goes left.
        let path: Vec<_> = (100..200).map(|x| (x, 100)).collect();
        assert_eq!(
            clear_spot((100, 100), (30, 10), 5, &path, &bounds),
            (65, 95)
        );
        // Kept inside the bounds.
        assert_eq!(clear_spot((195, 100), (30, 10), 5, &[], &bounds), (170, 95));
    }
}
