//! The state of a flying boomerang in the field frame (PHYSICS.md section 1), shared by both
//! models' reports.

use nalgebra::Vector3;

/// The state of a flying boomerang in the field frame XYZ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct State {
    /// COM position X (m).
    pub position: Vector3<f64>,
    /// COM velocity V (m/s).
    pub velocity: Vector3<f64>,
    /// Spin axis ẑ: unit normal of the boomerang's plane on its upper side.
    pub spin_axis: Vector3<f64>,
    /// Spin rate ω (rad/s), positive counter-clockwise about ẑ.
    pub spin_rad_s: f64,
}

impl State {
    /// Speed of the COM, Vc (m/s).
    pub fn speed_m_s(&self) -> f64 {
        self.velocity.norm()
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.position.iter().all(|v| v.is_finite())
            && self.velocity.iter().all(|v| v.is_finite())
            && self.spin_axis.iter().all(|v| v.is_finite())
            && self.spin_rad_s.is_finite()
    }
}
