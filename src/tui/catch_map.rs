//! The Map tab's model, apart from the screen: which sliders the map can sweep, the window of
//! values each axis covers around the throw (whole slider steps, inside the slider's range), the
//! computed map, and the outline of the cells caught within 2 m. The cells themselves are flown
//! by the library's `study::batch::compute_map`.
//!
//! The map holds everything but its two axes fixed, so moving the throw along an axis (the arrow
//! keys) leaves its cells as they are: the throw's mark moves to the next cell and nothing is
//! flown again until the throw leaves the window or something else changes.

use crate::design::{Adjustments, Design, Param, TuningParam};
use crate::sim::Return;
use crate::study::batch::Axis;
use crate::throw::{Throw, ThrowParam};

use super::sliders::SliderSpec;

/// Cells along an axis of the first, coarse map (the refined one has one cell a screen cell).
pub const COARSE: usize = 9;
/// The most cells along an axis of the refined map.
pub const MAX_SIDE: usize = 61;

/// The axes the map can sweep, in the order `x` and `y` cycle through them: the eight throw
/// sliders, then the four tuning values of arm `arm` (when the Tuning tab tunes one arm), then
/// the four tuning values of all arms at once (`all.twist`: one offset to every arm).
pub fn choices(arm: Option<usize>) -> Vec<Param> {
    let one_arm = arm.into_iter().flat_map(|arm| {
        TuningParam::ALL
            .into_iter()
            .map(move |value| Param::Arm { arm, value })
    });
    ThrowParam::ALL
        .into_iter()
        .map(Param::Throw)
        .chain(one_arm)
        .chain(TuningParam::ALL.into_iter().map(Param::AllArms))
        .collect()
}

/// The next axis after `now` (or before it, `forward` false) among [`choices`] of `arm`,
/// skipping `other` and what changes the same quantity (the two axes always differ: never
/// `all.twist` across `lift.twist`).
pub fn cycle(now: Param, other: Param, arm: Option<usize>, forward: bool) -> Param {
    let all = choices(arm);
    let n = all.len();
    let at = all.iter().position(|p| *p == now).unwrap_or(0);
    (1..=n)
        .map(|k| {
            if forward {
                all[(at + k) % n]
            } else {
                all[(at + n - k % n) % n]
            }
        })
        .find(|p| *p != other && !p.overlaps(&other))
        .unwrap_or(now)
}

/// How far the map reaches either side of the throw along `p`, in `p`'s unit: the part of a
/// slider where the return changes but is still worth looking at (the registry's
/// `map_half_span`).
pub fn half_span(p: Param) -> f64 {
    p.map_half_span()
}

/// The step between neighbouring cells of a `count`-cell axis along a slider: a whole number of
/// the slider's fine steps, so that every cell is a value the slider can show, and about
/// `2 × half_span` across.
pub fn cell_step(p: Param, spec: &SliderSpec, count: usize) -> f64 {
    let wanted = 2.0 * half_span(p) / count.saturating_sub(1).max(1) as f64;
    spec.fine * (wanted / spec.fine).round().max(1.0)
}

/// `count` values `step` apart with `centre` among them, kept inside the slider's range: the
/// window is shifted by whole steps at an end of the slider, and has fewer values where the
/// slider is too short for them all.
pub fn window(param: Param, centre: f64, step: f64, count: usize, spec: &SliderSpec) -> Axis {
    let eps = 1e-9 * step;
    let room_below = ((centre - spec.min + eps) / step).floor().max(0.0) as usize;
    let room_above = ((spec.max - centre + eps) / step).floor().max(0.0) as usize;
    let count = count.max(1);
    let mut below = (count - 1) / 2;
    let mut above = count - 1 - below;
    if below > room_below {
        below = room_below;
        above = (count - 1 - below).min(room_above);
    } else if above > room_above {
        above = room_above;
        below = (count - 1 - above).min(room_below);
    }
    Axis {
        param,
        low: centre - below as f64 * step,
        high: centre + above as f64 * step,
        count: below + above + 1,
    }
}

/// The index of the value of `axis` that `v` is (to a millionth of a step), if it is one.
pub fn node(axis: &Axis, v: f64) -> Option<usize> {
    let step = axis.step();
    let k = ((v - axis.low) / step).round();
    (k >= 0.0 && (k as usize) < axis.count && (axis.value(k as usize) - v).abs() <= 1e-6 * step)
        .then_some(k as usize)
}

/// What a map is of: the state with its two axes' values taken out (they vary across the map),
/// and the refined map's axes.
#[derive(Debug, Clone, PartialEq)]
pub struct MapKey {
    /// The throw, with the axes' throw values set to 0.
    pub throw: Throw,
    /// The tuning, with the axes' tuning values set to 0.
    pub tuning: Adjustments,
    /// The simulation settings.
    pub config: crate::sim::SimConfig,
    /// The refined map's axes: across, then up.
    pub axes: [Axis; 2],
    /// The cells across and up the screen had room for when the axes were chosen.
    pub room: (usize, usize),
}

/// A computed catch map.
#[derive(Debug, Clone, PartialEq)]
pub struct CatchMap {
    /// What it is a map of.
    pub key: MapKey,
    /// The axes flown: the refined ones, or [`COARSE`] values across the same spans.
    pub axes: [Axis; 2],
    /// Each cell's return, or why it could not be flown; row-major from the lowest y.
    pub cells: Vec<Result<Return, String>>,
}

impl CatchMap {
    /// Whether this is the refined map (one cell per screen cell).
    pub fn refined(&self) -> bool {
        self.axes[0].count == self.key.axes[0].count && self.axes[1].count == self.key.axes[1].count
    }

    /// The cell at column `i`, row `j` (from the lowest y).
    pub fn cell(&self, i: usize, j: usize) -> &Result<Return, String> {
        &self.cells[j * self.axes[0].count + i]
    }
}

/// Sets `p` to `v` in a throw and a tuning of `design`.
pub fn set_axis(p: Param, design: &Design, throw: &mut Throw, tuning: &mut Adjustments, v: f64) {
    p.set(design, throw, tuning, v);
}

/// The cells of a `nx` × `ny` grid (row-major) that lie on the edge of the set `inside`: in the
/// set, with at least one of their four neighbours on the grid outside it. The grid's own edge
/// is no boundary (the set may go on past the map), so a set that fills the map has no outline.
pub fn outline(inside: &[bool], nx: usize, ny: usize) -> Vec<bool> {
    let at = |i: usize, j: usize| inside[j * nx + i];
    let mut out = vec![false; nx * ny];
    for j in 0..ny {
        for i in 0..nx {
            if !at(i, j) {
                continue;
            }
            let outside = (i > 0 && !at(i - 1, j))
                || (i + 1 < nx && !at(i + 1, j))
                || (j > 0 && !at(i, j - 1))
                || (j + 1 < ny && !at(i, j + 1));
            out[j * nx + i] = outside;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hand-made grid: a ring of the set round a hole, a tail up to the map's top edge and a
    /// lone cell, on a 6 × 5 map. The outline is every set cell with a neighbour on the map
    /// outside the set; the cells that touch only the map's edge and the set are not on it.
    #[test]
    fn the_outline_is_exactly_the_boundary_of_the_set() {
        #[rustfmt::skip]
        let grid = [
            "##....",
            "###..#",
            "#.#...",
            "###...",
            "......",
        ];
        // Row 0 of the picture is the top: the grid runs from the lowest y.
        let (nx, ny) = (6, 5);
        let inside: Vec<bool> = grid
            .iter()
            .rev()
            .flat_map(|r| r.chars().map(|c| c == '#'))
            .collect();
        let got = outline(&inside, nx, ny);
        #[rustfmt::skip]
        let want = [
            "#o....",
            "#oo..o",
            "o.o...",
            "ooo...",
            "......",
        ];
        // 'o': outline; '#': in the set with all its neighbours on the map in it too (the
        // top-left cells touch only the map's edge and the set).
        let want: Vec<bool> = want
            .iter()
            .rev()
            .flat_map(|r| r.chars().map(|c| c == 'o'))
            .collect();
        assert_eq!(got, want, "outline of\n{}", grid.join("\n"));
        // Brute check: every outline cell is in the set and has a 4-neighbour outside it.
        for j in 0..ny {
            for i in 0..nx {
                let k = j * nx + i;
                let neighbours = [
                    (i > 0).then(|| k - 1),
                    (i + 1 < nx).then(|| k + 1),
                    (j > 0).then(|| k - nx),
                    (j + 1 < ny).then(|| k + nx),
                ];
                let edge = inside[k] && neighbours.iter().flatten().any(|&n| !inside[n]);
                assert_eq!(got[k], edge, "cell {i},{j}");
            }
        }
        assert!(outline(&[true; 12], 4, 3).iter().all(|&o| !o));
        assert!(outline(&[false; 12], 4, 3).iter().all(|&o| !o));
    }

    #[test]
    fn a_window_keeps_its_cells_on_the_slider_and_the_throw_on_a_cell() {
        let spec = super::super::sliders::throw_spec(ThrowParam::Layover);
        let p = Param::Throw(ThrowParam::Layover);
        let w = window(p, 40.0, 1.0, 31, &spec);
        assert_eq!((w.low, w.high, w.count), (25.0, 55.0, 31));
        assert_eq!(node(&w, 40.0), Some(15));
        assert_eq!(node(&w, 40.5), None);
        // Near the end of the slider the window shifts by whole steps.
        let w = window(p, 3.0, 1.0, 31, &spec);
        assert_eq!((w.low, w.high, w.count), (0.0, 30.0, 31));
        assert_eq!(node(&w, 3.0), Some(3));
        // A slider shorter than the window gives fewer cells.
        let w = window(p, 40.0, 4.0, 31, &spec);
        assert_eq!((w.low, w.high, w.count), (0.0, 88.0, 23));
        assert_eq!(node(&w, 40.0), Some(10));
    }

    #[test]
    fn the_axes_cycle_through_every_slider_and_never_meet() {
        let lay = Param::Throw(ThrowParam::Layover);
        let aim = Param::Throw(ThrowParam::Aim);
        assert_eq!(
            cycle(lay, aim, Some(0), true),
            Param::Throw(ThrowParam::Wind)
        );
        let mut p = lay;
        let mut seen = Vec::new();
        for _ in 0..choices(Some(1)).len() - 1 {
            p = cycle(p, aim, Some(1), true);
            assert_ne!(p, aim);
            seen.push(p);
        }
        assert_eq!(p, lay, "back where it started after every other choice");
        assert!(seen.contains(&Param::Arm {
            arm: 1,
            value: TuningParam::TapeDrag
        }));
        // The all-arms axes come last, after the arm's own.
        let at = |p: Param| seen.iter().position(|q| *q == p);
        assert!(
            at(Param::AllArms(TuningParam::Twist))
                > at(Param::Arm {
                    arm: 1,
                    value: TuningParam::TapeDrag
                })
        );
        assert_eq!(
            cycle(cycle(lay, aim, Some(0), true), aim, Some(0), false),
            lay
        );
        // With all arms chosen on the Tuning tab, no one arm's values.
        let all = choices(None);
        assert_eq!(all.len(), ThrowParam::ALL.len() + TuningParam::ALL.len());
        assert!(all.iter().all(|p| !matches!(p, Param::Arm { .. })));
        // An axis never overlaps the other: all.twist is skipped beside lift.twist.
        let lift_twist = Param::Arm {
            arm: 0,
            value: TuningParam::Twist,
        };
        let lift_tape = Param::Arm {
            arm: 0,
            value: TuningParam::TapeDrag,
        };
        assert_eq!(
            cycle(lift_tape, lift_twist, Some(0), true),
            Param::AllArms(TuningParam::Dihedral)
        );
    }
}
