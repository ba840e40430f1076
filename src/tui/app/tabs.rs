//! The tabs' own state, each with its own update that needs nothing else of the model (at most
//! the design it is about), as ratatui's demo2 keeps a state per tab: [`ThrowTab`] (the throw's
//! sliders and the row selected, which the Map tab shares), [`TuningTab`] (the arm tuned, or all
//! arms at once, and the row selected) and [`MapTab`] (the Map tab's axes and the last map
//! computed).

use crate::design::{Design, Param, ShapeParam, ShapeTarget, ShapeValue, TuningParam};
use crate::throw::{Throw, ThrowParam};

use super::super::catch_map::{self, CatchMap, MapKey};
use super::super::sliders::{SliderSpec, throw_spec};

/// The Throw tab: the throw's sliders and the one selected (the Map tab shows the same sliders
/// beside its map, with the same selection).
#[derive(Debug, Clone)]
pub struct ThrowTab {
    /// The selected throw slider, an index into [`ThrowParam::ALL`].
    pub row: usize,
    /// Each throw parameter's slider, widened to include the starting throw.
    specs: [SliderSpec; ThrowParam::VARIED],
}

impl ThrowTab {
    /// The first slider selected; the sliders widened to include `start`, the throw the UI
    /// starts with.
    pub fn new(start: &Throw) -> ThrowTab {
        ThrowTab {
            row: 0,
            specs: ThrowParam::ALL.map(|p| throw_spec(p).including(p.get(start), p.limits())),
        }
    }

    /// The slider of a throw parameter.
    pub fn spec(&self, p: ThrowParam) -> SliderSpec {
        let i = ThrowParam::ALL
            .iter()
            .position(|q| *q == p)
            .expect("every parameter is in ALL");
        self.specs[i]
    }

    /// The selected throw parameter.
    pub fn selected(&self) -> ThrowParam {
        ThrowParam::ALL[self.row]
    }

    /// ↑/↓: the row `by` rows down (up, negative), round from the last to the first.
    pub fn select(&mut self, by: isize) {
        let rows = ThrowParam::ALL.len() as isize;
        self.row = (self.row as isize + by).rem_euclid(rows) as usize;
    }

    /// A click on a row: that row (the last, past the end).
    pub fn select_row(&mut self, row: usize) {
        self.row = row.min(ThrowParam::ALL.len() - 1);
    }
}

/// Rows of the tuning panel of any design: the arm chooser, then the four adjustments (a
/// plan-form design has its plan form's rows after them: [`TuningTab::rows`]).
pub const TUNING_ROWS: usize = 1 + TuningParam::ALL.len();

/// What the arm chooser and the status line call every arm at once.
pub const ALL_ARMS_NAME: &str = "all arms";

/// The plan form's values a plan-form design shows as rows under the tuning values, when the
/// arm chosen (or every arm) has them: its length and chord (a tapered arm's root and tip
/// chords), then the design's elbow.
const SHAPE_ROWS: [ShapeValue; 5] = [
    ShapeValue::Length,
    ShapeValue::Chord,
    ShapeValue::ChordRoot,
    ShapeValue::ChordTip,
    ShapeValue::Elbow,
];

/// The Tuning tab: which arm the rows tune, or every arm at once (the arm chooser's last place,
/// the registry's `all.*` parameters), and the row selected. Its rows depend on the design (a
/// plan-form design's plan rows, which differ from arm to arm), which each question is given.
#[derive(Debug, Clone)]
pub struct TuningTab {
    /// The selected row: 0 the arm chooser, then [`TuningParam::ALL`], then the plan form's
    /// rows ([`TuningTab::shape_rows`]).
    pub row: usize,
    /// The arm being tuned; past the last arm, all arms at once.
    pub arm: usize,
}

impl Default for TuningTab {
    /// The first arm, its first tuning value selected.
    fn default() -> TuningTab {
        TuningTab { row: 1, arm: 0 }
    }
}

impl TuningTab {
    /// The arm chooser's places: each arm, then all arms at once (not for a one-armed design,
    /// where that is the arm itself).
    pub fn arm_choices(design: &Design) -> usize {
        let arms = design.arms.len();
        if arms > 1 { arms + 1 } else { arms.max(1) }
    }

    /// Whether the rows tune every arm of `design` at once.
    pub fn all_arms(&self, design: &Design) -> bool {
        design.arms.len() > 1 && self.arm >= design.arms.len()
    }

    /// The parameter a tuning row sets: `value` of the arm being tuned, or of all arms.
    pub fn param(&self, design: &Design, value: TuningParam) -> Param {
        if self.all_arms(design) {
            Param::AllArms(value)
        } else {
            Param::Arm {
                arm: self.arm,
                value,
            }
        }
    }

    /// The plan-form rows of the arm chosen (or of all arms), after the tuning values: each
    /// shape value the design file has for it (`SHAPE_ROWS`; a constant chord, or else the
    /// root and tip chords). None for a design of hand-written elements.
    pub fn shape_rows(&self, design: &Design) -> Vec<ShapeParam> {
        let arm = if self.all_arms(design) {
            ShapeTarget::AllArms
        } else {
            ShapeTarget::Arm(self.arm)
        };
        let has = |p: &ShapeParam| design.shape_value(p).is_ok();
        let constant_chord = has(&ShapeParam {
            value: ShapeValue::Chord,
            target: arm,
        });
        SHAPE_ROWS
            .iter()
            .filter(|v| {
                !(constant_chord && matches!(v, ShapeValue::ChordRoot | ShapeValue::ChordTip))
            })
            .map(|&value| ShapeParam {
                value,
                target: if value == ShapeValue::Elbow {
                    ShapeTarget::Design
                } else {
                    arm
                },
            })
            .filter(has)
            .collect()
    }

    /// How many rows the tab has: the arm chooser, the tuning values, the plan form's.
    pub fn rows(&self, design: &Design) -> usize {
        TUNING_ROWS + self.shape_rows(design).len()
    }

    /// The selected tuning adjustment, unless the arm chooser is selected.
    pub fn selected_tuning(&self) -> Option<TuningParam> {
        self.row.checked_sub(1).map(|i| TuningParam::ALL[i])
    }

    /// The selected plan-form row's value, if a plan-form row is selected.
    pub fn selected_shape(&self, design: &Design) -> Option<ShapeParam> {
        let i = self.row.checked_sub(TUNING_ROWS)?;
        self.shape_rows(design).get(i).copied()
    }

    /// The name of the arm being tuned, or "all arms".
    pub fn arm_name<'a>(&self, design: &'a Design) -> &'a str {
        if self.all_arms(design) {
            return ALL_ARMS_NAME;
        }
        design.arms.get(self.arm).map_or("?", |a| a.name.as_str())
    }

    /// ↑/↓: the row `by` rows down (up, negative), round from the last to the first.
    pub fn select(&mut self, design: &Design, by: isize) {
        let rows = self.rows(design) as isize;
        self.row = (self.row as isize + by).rem_euclid(rows) as usize;
    }

    /// A click on a row: that row (the last, past the end).
    pub fn select_row(&mut self, design: &Design, row: usize) {
        self.row = row.min(self.rows(design) - 1);
    }

    /// `[` / `]` (and ←/→ on the arm chooser): the arm `by` places on, after the last one all
    /// arms at once, then the first again. The row stays, unless the new arm has fewer
    /// plan-form rows (a tapered arm's two chords, or one).
    pub fn change_arm(&mut self, design: &Design, by: isize) {
        let places = TuningTab::arm_choices(design);
        self.arm = (self.arm as isize + by).rem_euclid(places as isize) as usize;
        self.row = self.row.min(self.rows(design) - 1);
    }
}

/// The Map tab: what it maps against what, and the last map computed.
#[derive(Debug, Clone)]
pub struct MapTab {
    /// The axes: across, then up (never the same).
    pub axes: [Param; 2],
    /// The last map computed (of the current state or not).
    map: Option<CatchMap>,
}

impl Default for MapTab {
    /// Layover across, the angle to the wind up; no map yet.
    fn default() -> MapTab {
        MapTab {
            axes: [
                Param::Throw(ThrowParam::Layover),
                Param::Throw(ThrowParam::WindAngle),
            ],
            map: None,
        }
    }
}

impl MapTab {
    /// `x` / `y`: the next (or previous) slider along `axis` (0 across, 1 up), never the other
    /// axis's; tuning sliders of arm `arm` (`None`: of all arms). Returns the new axis.
    pub fn cycle_axis(&mut self, axis: usize, arm: Option<usize>, forward: bool) -> Param {
        let axis = axis.min(1);
        let other = self.axes[1 - axis];
        self.axes[axis] = catch_map::cycle(self.axes[axis], other, arm, forward);
        self.axes[axis]
    }

    /// The map computed, if it is of `key`.
    pub fn map_of(&self, key: &MapKey) -> Option<&CatchMap> {
        self.map.as_ref().filter(|m| m.key == *key)
    }

    /// The last map computed, of whatever state (drawn while the new one is computed).
    pub fn last(&self) -> Option<&CatchMap> {
        self.map.as_ref()
    }

    /// Keeps a map just computed.
    pub fn keep(&mut self, map: CatchMap) {
        self.map = Some(map);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ↑/↓ go round the throw's rows (up from the first is the last, down from the last the
    /// first); a click past the end selects the last.
    #[test]
    fn the_throw_tab_goes_round_its_rows() {
        let design = Design::builtin("classic2d").expect("built in");
        let mut tab = ThrowTab::new(&design.throw.expect("a sample throw"));
        let last = ThrowParam::ALL.len() - 1;
        assert_eq!(tab.selected(), ThrowParam::ALL[0]);
        tab.select(-1);
        assert_eq!((tab.row, tab.selected()), (last, ThrowParam::ALL[last]));
        tab.select(1);
        assert_eq!(tab.row, 0);
        tab.select_row(99);
        assert_eq!(tab.row, last);
    }

    /// The arm chooser of a two-blader goes lift, dingle, all arms at once, then lift again
    /// (and back the other way); ↑/↓ go round the rows, which for a design of hand-written
    /// elements are the chooser and the tuning values only.
    #[test]
    fn the_tuning_tab_goes_round_the_arms_then_all_arms_and_round_its_rows() {
        let design = Design::builtin("classic2d").expect("built in");
        let mut tab = TuningTab::default();
        assert_eq!(TuningTab::arm_choices(&design), 3);
        assert_eq!(tab.arm_name(&design), "lift");
        tab.change_arm(&design, 1);
        assert_eq!(tab.arm_name(&design), "dingle");
        tab.change_arm(&design, 1);
        assert!(tab.all_arms(&design));
        assert_eq!(tab.arm_name(&design), ALL_ARMS_NAME);
        assert_eq!(
            tab.param(&design, TuningParam::Twist),
            Param::AllArms(TuningParam::Twist)
        );
        tab.change_arm(&design, 1);
        assert_eq!(tab.arm, 0);
        tab.change_arm(&design, -1);
        assert!(tab.all_arms(&design));
        assert_eq!(tab.rows(&design), TUNING_ROWS);
        assert_eq!(tab.selected_tuning(), Some(TuningParam::ALL[0]));
        tab.row = 0;
        assert_eq!(tab.selected_tuning(), None, "the arm chooser");
        tab.select(&design, -1);
        assert_eq!(tab.row, TUNING_ROWS - 1);
        tab.select(&design, 1);
        assert_eq!(tab.row, 0);
        tab.select_row(&design, 99);
        assert_eq!(tab.row, TUNING_ROWS - 1);
    }
}
