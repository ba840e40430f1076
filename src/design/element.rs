//! The cut design's parts: its named arms and its foil elements (SI, in the design file's own
//! plan coordinates), each with its section's aerodynamic data.

use super::plan_form::ArmPlan;

/// The word before the `.` of a tuning or shape parameter that addresses every arm; no arm may
/// be named so.
pub const ALL_ARMS: &str = "all";

/// A named arm (a two-blader's lift arm and dingle arm, a three-blader's three arms).
#[derive(Debug, Clone, PartialEq)]
pub struct Arm {
    /// The arm's name as written in the design file.
    pub name: String,
    /// Its plan as drawn, for a plan-form arm.
    pub plan: Option<ArmPlan>,
}

/// One foil element of a validated design, SI, in the design file's own plan coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct FoilElement {
    /// Index of the arm it belongs to in [`super::Design::arms`].
    pub arm: usize,
    /// Centre of the element in the plan (m).
    pub position_m: [f64; 2],
    /// Unit vector in the plan pointing outward along the arm, towards the tip.
    pub span_dir: [f64; 2],
    /// Length along the arm (m).
    pub span_m: f64,
    /// Width across the arm (m).
    pub chord_m: f64,
    /// Area (m²).
    pub area_m2: f64,
    /// Mass (kg).
    pub mass_kg: f64,
    /// The section's aerodynamic data.
    pub section: Section,
    /// Dihedral d (rad), tip up.
    pub dihedral_rad: f64,
    /// Twist τ (rad), leading edge up.
    pub twist_rad: f64,
    /// Aerodynamic centre as a fraction of the chord from the leading edge.
    pub aero_centre: f64,
}

/// A foil section's aerodynamic data (PHYSICS.md section 2), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Inherent angle of attack α_s when the air meets the leading edge first (rad).
    pub alpha_s_forward_rad: f64,
    /// Inherent angle of attack α_s when the air meets the trailing edge first (rad).
    pub alpha_s_backward_rad: f64,
    /// Stall angle α_stall (rad).
    pub stall_rad: f64,
    /// Drag factor DF_c for chordwise flow.
    pub drag_chordwise: f64,
    /// Drag factor DF_s for spanwise flow.
    pub drag_spanwise: f64,
    /// K: fraction of lift produced by spanwise flow.
    pub spanwise_lift: f64,
}
