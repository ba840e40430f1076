//! The throw at release (PHYSICS.md section 6): the direction of travel and the state the flight
//! starts from.

use nalgebra::Vector3;

use crate::dynamics::State;
use crate::throw::Throw;
use crate::units::{deg_to_rad, hz_to_rad_s};

/// The direction of travel at release, `t = (cos h_t cos e, sin h_t cos e, sin e)` with the
/// heading `h_t = −θ_w` (PHYSICS.md section 6); x̂ at release is `−t`.
pub fn release_direction(throw: &Throw) -> Vector3<f64> {
    let heading = -deg_to_rad(throw.wind_angle_deg);
    let aim = deg_to_rad(throw.aim_deg);
    Vector3::new(
        heading.cos() * aim.cos(),
        heading.sin() * aim.cos(),
        aim.sin(),
    )
}

/// The state at release (PHYSICS.md section 6).
pub fn initial_state(throw: &Throw) -> State {
    let stand_up = deg_to_rad(throw.stand_up_deg);
    let incidence = deg_to_rad(throw.incidence_deg);
    let travel = release_direction(throw);
    let x_hat = -travel;
    let left = Vector3::z().cross(&travel).normalize();
    let up = travel.cross(&left);
    let spin_axis = stand_up.cos() * up + stand_up.sin() * left;
    let velocity = throw.speed_m_s * (-incidence.cos() * x_hat - incidence.sin() * spin_axis);
    State {
        position: Vector3::new(0.0, 0.0, throw.height_m),
        velocity,
        spin_axis,
        spin_rad_s: hz_to_rad_s(throw.spin_hz),
    }
}
