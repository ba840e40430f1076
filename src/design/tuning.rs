//! Field tuning: the adjustments a thrower makes to a finished boomerang, per arm (twist and
//! dihedral bent in, weight taped at the tip, tape flaps), and their allowed ranges. Applying
//! them to a design is `tuned`'s.

use serde::{Deserialize, Serialize};

use super::shape::ShapeParam;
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

/// Adjustments for every arm of a design, indexed like [`super::Design::arms`], and the shape values
/// set in its design file ([`super::shape`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Tuning {
    /// One entry per arm.
    pub arms: Vec<ArmTuning>,
    /// Shape values set (`lift.length` = 20 cm), in the order set; each parameter once.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub shape: Vec<(ShapeParam, f64)>,
}

impl Tuning {
    /// No adjustments for a design with `arms` arms.
    pub fn none(arms: usize) -> Tuning {
        Tuning {
            arms: vec![ArmTuning::default(); arms],
            shape: Vec::new(),
        }
    }

    /// Whether this changes nothing.
    pub fn is_zero(&self) -> bool {
        self.arms.iter().all(ArmTuning::is_zero) && self.shape.is_empty()
    }

    /// The shape value set for `p`, if any.
    pub fn shape_value(&self, p: &ShapeParam) -> Option<f64> {
        self.shape.iter().find(|(q, _)| q == p).map(|(_, v)| *v)
    }

    /// Sets the shape value of `p` (replacing an earlier one).
    pub fn set_shape(&mut self, p: ShapeParam, v: f64) {
        match self.shape.iter_mut().find(|(q, _)| *q == p) {
            Some(slot) => slot.1 = v,
            None => self.shape.push((p, v)),
        }
    }
}
