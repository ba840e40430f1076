//! Field tuning: the adjustments a thrower makes to a finished boomerang, per arm (twist and
//! dihedral bent in, weight taped at the tip, tape flaps), and their allowed ranges. Applying
//! them to a design is `tuned`'s. Shape values (the design file's plan form and weights) are not
//! tuning: they cut the arms again from the design's blueprint (`reshape`); what `--tune` sets,
//! both together, is an [`super::adjustments::Adjustments`].

use serde::{Deserialize, Serialize};

use crate::input::Limits;

/// The adjustments to one arm.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ArmTuning {
    /// Twist added to every element of the arm (degrees, leading edge up).
    pub twist_deg: f64,
    /// Dihedral added to every element of the arm (degrees, tip up).
    pub dihedral_deg: f64,
    /// Weight taped on at the arm's tip (g).
    pub added_mass_g: f64,
    /// Drag factor added by tape flaps to both DF_c and DF_s of the arm's elements.
    pub tape_drag: f64,
}

impl ArmTuning {
    /// Allowed twist adjustment (degrees).
    pub const TWIST_DEG: Limits = Limits::closed(-10.0, 10.0);
    /// Allowed dihedral adjustment (degrees).
    pub const DIHEDRAL_DEG: Limits = Limits::closed(-10.0, 10.0);
    /// Allowed added weight (g).
    pub const ADDED_MASS_G: Limits = Limits::closed(0.0, 30.0);
    /// Allowed tape-flap drag.
    pub const TAPE_DRAG: Limits = Limits::closed(0.0, 0.5);

    /// Whether this changes nothing.
    pub fn is_zero(&self) -> bool {
        *self == ArmTuning::default()
    }
}

/// Adjustments for every arm of a design, indexed like [`super::Design::arms`].
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Tuning {
    /// One entry per arm.
    pub arms: Vec<ArmTuning>,
}

impl Tuning {
    /// No adjustments for a design with `arms` arms.
    pub fn none(arms: usize) -> Tuning {
        Tuning {
            arms: vec![ArmTuning::default(); arms],
        }
    }

    /// Whether this changes nothing.
    pub fn is_zero(&self) -> bool {
        self.arms.iter().all(ArmTuning::is_zero)
    }
}
