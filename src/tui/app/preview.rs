//! The one-step preview: what one fine step of the selected slider would do each way
//! ([`StepOutcome`]), the best single step of the values a thrower (or, on the Tuning tab, a
//! maker) controls ([`BestStep`]), and what a preview depends on ([`PreviewKey`]).

use crate::design::Param;
use crate::sim::Return;
use crate::throw::ThrowParam;

use super::state::{Panel, State};

/// What one fine step of the selected slider would do: the value it would reach and whether
/// and how near the boomerang would then come back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOutcome {
    /// The slider's value after the step.
    pub value: f64,
    /// The flight's return after the step (`None`: the flight failed).
    pub outcome: Option<Return>,
}

impl StepOutcome {
    /// How far from the thrower it comes back (m), if it does (the library's one meaning).
    pub fn comes_back_m(&self) -> Option<f64> {
        self.outcome.and_then(|r| r.distance_m())
    }
}

/// What a thrower controls at release: layover, aim, the angle to the wind, and spin and speed
/// as strength. The best step looks only at these (never the wind, the release height or the
/// incidence, which a thrower does not choose throw by throw).
pub const THROWER_CONTROLS: [ThrowParam; 5] = [
    ThrowParam::Layover,
    ThrowParam::Aim,
    ThrowParam::WindAngle,
    ThrowParam::Spin,
    ThrowParam::Speed,
];

/// The one fine step that brings the boomerang back best: of any slider the thrower controls
/// ([`THROWER_CONTROLS`]) on the Throw and Map tabs, of any tuning value (of one arm or of all
/// arms, the throw held) on the Tuning tab.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BestStep {
    /// The slider.
    pub param: Param,
    /// −1 (down) or +1 (up).
    pub steps: i32,
    /// The step's size, in the slider's unit.
    pub size: f64,
    /// The return after it.
    pub outcome: Return,
    /// Whether it comes back better than now.
    pub better: bool,
}

/// One fine step each way from the current value of the selected slider (`None` at an end),
/// and the best one step of the sliders the thrower controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preview {
    /// One step down.
    pub down: Option<StepOutcome>,
    /// One step up.
    pub up: Option<StepOutcome>,
    /// The best step of the sliders the thrower controls (on the Tuning tab: of the tuning
    /// values), if any flew.
    pub best: Option<BestStep>,
}

/// Everything a preview depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct PreviewKey {
    pub(super) panel: Panel,
    pub(super) row: usize,
    pub(super) arm: usize,
    pub(super) state: State,
}
