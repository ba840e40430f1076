//! Hess's gyroscopic equations of motion (PHYSICS.md section 4): the angular momentum is taken
//! as `I3 ω ẑ`, and the loads are the phase-averaged ones of section 3 in flight-frame components.

use nalgebra::Vector3;

use super::equations::Integrable;
use super::frame::FlightFrame;
use super::state::State;
use crate::aero::Loads;

/// What the equations of motion need of the boomerang and the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Mass M (kg).
    pub mass_kg: f64,
    /// Moment of inertia about the spin axis, I3 (kg·m²).
    pub i3_kg_m2: f64,
    /// Gravitational acceleration g (m/s²); 0 is allowed.
    pub gravity_m_s2: f64,
}

/// The time derivative of a [`State`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derivative {
    /// dX/dt = V.
    pub position: Vector3<f64>,
    /// dV/dt = F/M.
    pub velocity: Vector3<f64>,
    /// dẑ/dt = (T_x x̂ + T_y ŷ)/(I3 ω).
    pub spin_axis: Vector3<f64>,
    /// dω/dt = T_z/I3.
    pub spin_rad_s: f64,
}

/// Hess's equations of motion in vector form (PHYSICS.md section 4): `loads` are the aerodynamic
/// force and torque in flight-frame components; gravity is added here.
pub fn derivative(state: &State, frame: &FlightFrame, loads: &Loads, body: &Body) -> Derivative {
    let force =
        frame.to_field(&loads.force) + Vector3::new(0.0, 0.0, -body.mass_kg * body.gravity_m_s2);
    let t = loads.torque;
    Derivative {
        position: state.velocity,
        velocity: force / body.mass_kg,
        spin_axis: (t.x * frame.x + t.y * frame.y) / (body.i3_kg_m2 * state.spin_rad_s),
        spin_rad_s: t.z / body.i3_kg_m2,
    }
}

impl State {
    /// `self + h·d`, with ẑ renormalized.
    pub fn advanced(&self, d: &Derivative, h: f64) -> State {
        State {
            position: self.position + h * d.position,
            velocity: self.velocity + h * d.velocity,
            spin_axis: (self.spin_axis + h * d.spin_axis).normalize(),
            spin_rad_s: self.spin_rad_s + h * d.spin_rad_s,
        }
    }
}

impl Integrable for State {
    type Derivative = Derivative;

    fn advanced(&self, d: &Derivative, h: f64) -> State {
        State::advanced(self, d, h)
    }

    fn rk4_mean([k1, k2, k3, k4]: [&Derivative; 4]) -> Derivative {
        let comb = |a: Vector3<f64>, b: Vector3<f64>, c: Vector3<f64>, d: Vector3<f64>| {
            (a + 2.0 * b + 2.0 * c + d) / 6.0
        };
        Derivative {
            position: comb(k1.position, k2.position, k3.position, k4.position),
            velocity: comb(k1.velocity, k2.velocity, k3.velocity, k4.velocity),
            spin_axis: comb(k1.spin_axis, k2.spin_axis, k3.spin_axis, k4.spin_axis),
            spin_rad_s: (k1.spin_rad_s + 2.0 * k2.spin_rad_s + 2.0 * k3.spin_rad_s + k4.spin_rad_s)
                / 6.0,
        }
    }
}
