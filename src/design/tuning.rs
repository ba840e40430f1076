//! Field tuning: the adjustments a thrower makes to a finished boomerang, per arm.
//!
//! Twist and dihedral are bent in (added to every element of the arm), weights are taped on at
//! the tip (added to the mass of the arm's element farthest from the untuned COM), and tape
//! flaps add drag (added to both drag factors of every element of the arm). A zero tuning leaves
//! the design unchanged.
//!
//! Each sum is held within the range a design file allows (drag factors at most 2, twist and
//! dihedral within ±30°, an element's mass at most 500 g), so a tuned design saved from the
//! terminal UI always loads again: a tape flap on an arm whose drag is already 1.9 gives 2, not
//! 2.4.

use serde::{Deserialize, Serialize};

use super::file::limits;
use super::shape::ShapeParam;
use super::{Design, FoilElement};
use crate::input::{InputError, Limits};
use crate::units::{deg_to_rad, g_to_kg};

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

/// Adjustments for every arm of a design, indexed like [`Design::arms`], and the shape values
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

impl Design {
    /// The index of the tip element of `arm`: its element farthest from the design's COM.
    pub fn tip_element(&self, arm: usize) -> Option<usize> {
        let (_, com) = self.mass_and_com();
        let dist = |e: &FoilElement| (e.position_m[0] - com[0]).hypot(e.position_m[1] - com[1]);
        self.elements
            .iter()
            .enumerate()
            .filter(|(_, e)| e.arm == arm)
            .max_by(|a, b| dist(a.1).total_cmp(&dist(b.1)))
            .map(|(i, _)| i)
    }

    /// This design with `tuning` applied: its shape values set and the arms cut again
    /// ([`Design::reshaped`]), then the arm adjustments, each sum held within the design file's
    /// limits (see the module's documentation). Arms beyond the tuning's length are left as they
    /// are. Shape values the design refuses are an error.
    pub fn try_tuned(&self, tuning: &Tuning) -> Result<Design, InputError> {
        if tuning.shape.is_empty() {
            return Ok(self.tuned_arms(tuning));
        }
        Ok(self.reshaped(&tuning.shape)?.tuned_arms(tuning))
    }

    /// [`Design::try_tuned`] for a tuning whose shape values are known to suit the design (the
    /// command line, the map, `solve` and the UI's typed values check them with
    /// [`Design::try_tuned`] first); should they not, only the arm adjustments are applied.
    pub fn tuned(&self, tuning: &Tuning) -> Design {
        self.try_tuned(tuning)
            .unwrap_or_else(|_| self.tuned_arms(tuning))
    }

    /// The arm adjustments of `tuning` applied to the cut elements (recorded in the design's
    /// origin, so that a new cut applies them again).
    fn tuned_arms(&self, tuning: &Tuning) -> Design {
        let mut out = self.clone();
        if let Some(origin) = &self.origin
            && tuning.arms.iter().any(|t| !t.is_zero())
        {
            let mut origin = (**origin).clone();
            origin.tunings.push(Tuning {
                arms: tuning.arms.clone(),
                shape: Vec::new(),
            });
            out.origin = Some(std::sync::Arc::new(origin));
        }
        for (arm, t) in tuning.arms.iter().enumerate().take(self.arms.len()) {
            if t.is_zero() {
                continue;
            }
            let tip = self.tip_element(arm);
            for (i, e) in out
                .elements
                .iter_mut()
                .enumerate()
                .filter(|(_, e)| e.arm == arm)
            {
                // The file's limits, converted once to SI (the sums stay exact inside them).
                let within = |lim: Limits, to_si: fn(f64) -> f64, v: f64| {
                    v.clamp(to_si(lim.min), to_si(lim.max))
                };
                let same = |v: f64| v;
                e.twist_rad = within(
                    limits::TWIST_DEG,
                    deg_to_rad,
                    e.twist_rad + deg_to_rad(t.twist_deg),
                );
                e.dihedral_rad = within(
                    limits::DIHEDRAL_DEG,
                    deg_to_rad,
                    e.dihedral_rad + deg_to_rad(t.dihedral_deg),
                );
                e.section.drag_chordwise =
                    within(limits::DRAG, same, e.section.drag_chordwise + t.tape_drag);
                e.section.drag_spanwise =
                    within(limits::DRAG, same, e.section.drag_spanwise + t.tape_drag);
                if Some(i) == tip {
                    e.mass_kg =
                        within(limits::MASS_G, g_to_kg, e.mass_kg + g_to_kg(t.added_mass_g));
                }
            }
        }
        out
    }
}
