//! What `--tune` sets on top of a design, and the Tuning tab shows: shape values, which cut the
//! arms again from the design's blueprint (`reshape`), and the arms' field tuning, which bends,
//! weights and tapes the cut arms (`tuned`). [`Design::adjusted`] applies both, shape first; a
//! shape value the design refuses is an error, never skipped.

use super::reshape::ShapeSettings;
use super::tuning::{ArmTuning, Tuning};
use super::validated::Design;
use crate::input::InputError;

/// The values set on top of a design: its shape values and its arms' field tuning.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Adjustments {
    /// The field tuning of every arm, indexed like [`Design::arms`].
    pub arms: Vec<ArmTuning>,
    /// The shape values set, in the order set.
    pub shape: ShapeSettings,
}

impl Adjustments {
    /// Nothing set, for a design with `arms` arms.
    pub fn none(arms: usize) -> Adjustments {
        Adjustments {
            arms: vec![ArmTuning::default(); arms],
            shape: ShapeSettings::default(),
        }
    }

    /// Only the field tuning `tuning`, no shape value.
    pub fn tuning_only(tuning: Tuning) -> Adjustments {
        Adjustments {
            arms: tuning.arms,
            shape: ShapeSettings::default(),
        }
    }

    /// Whether this changes nothing.
    pub fn is_zero(&self) -> bool {
        self.arms.iter().all(ArmTuning::is_zero) && self.shape.is_empty()
    }

    /// The arms' field tuning.
    pub fn tuning(&self) -> Tuning {
        Tuning {
            arms: self.arms.clone(),
        }
    }
}

impl Design {
    /// This design with `adjustments` applied: its shape values set in the blueprint and the
    /// arms cut again ([`Design::reshaped`]), then the arms' field tuning ([`Design::tuned`]).
    /// Shape values the design refuses are the error, naming the field.
    pub fn adjusted(&self, adjustments: &Adjustments) -> Result<Design, InputError> {
        let tuning = adjustments.tuning();
        if adjustments.shape.is_empty() {
            return Ok(self.tuned(&tuning));
        }
        Ok(self.reshaped(&adjustments.shape)?.tuned(&tuning))
    }
}
