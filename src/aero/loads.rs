//! What the loads are and what they meet: force and torque about the COM ([`Loads`]) and the
//! flow in flight-frame components ([`Flow`]).

use nalgebra::Vector3;

/// Aerodynamic force and torque about the COM: in flight-frame (xyz) components for Hess's model
/// ([`PhaseTable`](crate::aero::PhaseTable)), in body components for the rigid-body model
/// ([`BodyTable`](crate::aero::BodyTable)).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Loads {
    /// Force (N).
    pub force: Vector3<f64>,
    /// Torque about the COM (N·m).
    pub torque: Vector3<f64>,
}

/// The flow the boomerang meets, in flight-frame components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flow {
    /// COM velocity in xyz, `Vc (−cos α, 0, −sin α)` (m/s).
    pub velocity: Vector3<f64>,
    /// Wind velocity in xyz (m/s).
    pub wind: Vector3<f64>,
    /// Spin rate ω (rad/s).
    pub spin_rad_s: f64,
    /// Air density ρ (kg/m³).
    pub air_density_kg_m3: f64,
}
