//! The equations of motion: the flight state, Hess's flight frame and the reported angles
//! (PHYSICS.md sections 1 and 7), shared by both models, and each model's state derivative —
//! [`hess`](crate::dynamics::hess) (section 4) and [`rigid`](crate::dynamics::rigid) (section 10). As in nyx, a model gives the derivative of
//! its state and nothing else; the integrators ([`crate::sim::integrate`]) advance any state
//! that is [`Integrable`](crate::dynamics::Integrable), whatever the model.

pub mod hess;
pub mod rigid;

use nalgebra::Vector3;

pub use hess::{Body, Derivative, derivative};

/// Below this share of Vc the in-plane part of the velocity counts as vanished, and the previous
/// x̂ is kept (projected onto the plane).
const IN_PLANE_EPS: f64 = 1e-9;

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

/// Hess's flight frame xyz: ẑ the spin axis, x̂ in the plane opposite to the in-plane velocity,
/// ŷ = ẑ × x̂. Components of V in it are `Vc (−cos α, 0, −sin α)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightFrame {
    /// x̂ in XYZ.
    pub x: Vector3<f64>,
    /// ŷ in XYZ.
    pub y: Vector3<f64>,
    /// ẑ in XYZ.
    pub z: Vector3<f64>,
}

impl FlightFrame {
    /// The frame of `state`. Should the in-plane part of V vanish (below 1e-9·Vc), the previous
    /// x̂ is kept, projected onto the plane and renormalized; with no previous x̂ (or one along ẑ)
    /// any in-plane direction is taken.
    pub fn new(state: &State, previous_x: Option<Vector3<f64>>) -> FlightFrame {
        let z = state.spin_axis;
        let v = state.velocity;
        let in_plane = v - v.dot(&z) * z;
        let norm = in_plane.norm();
        let x = if norm > IN_PLANE_EPS * v.norm() && norm > 0.0 {
            -in_plane / norm
        } else {
            let fallback = previous_x
                .map(|p| p - p.dot(&z) * z)
                .filter(|p| p.norm() > IN_PLANE_EPS)
                .unwrap_or_else(|| any_perpendicular(&z));
            fallback.normalize()
        };
        FlightFrame {
            x,
            y: z.cross(&x),
            z,
        }
    }

    /// A field-frame vector's components in this frame.
    pub fn to_flight(&self, v: &Vector3<f64>) -> Vector3<f64> {
        Vector3::new(v.dot(&self.x), v.dot(&self.y), v.dot(&self.z))
    }

    /// A flight-frame vector's field-frame components.
    pub fn to_field(&self, v: &Vector3<f64>) -> Vector3<f64> {
        v.x * self.x + v.y * self.y + v.z * self.z
    }
}

fn any_perpendicular(z: &Vector3<f64>) -> Vector3<f64> {
    let helper = if z.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    helper - helper.dot(z) * z
}

/// Angle of incidence α: `sin α = −V·ẑ / Vc` (rad). α > 0 when the air meets the underside.
pub fn incidence_rad(state: &State) -> f64 {
    let vc = state.speed_m_s();
    if vc == 0.0 {
        return 0.0;
    }
    (-state.velocity.dot(&state.spin_axis) / vc)
        .clamp(-1.0, 1.0)
        .asin()
}

/// The angles reported for charts (PHYSICS.md section 7), in radians, direction not yet unwrapped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Angles {
    /// Stand-up φ = atan2(ŷ·Ẑ, ẑ·Ẑ): 90° a vertical disc, 0° flat.
    pub stand_up_rad: f64,
    /// Elevation θ = asin(x̂·Ẑ), Hess's sign: aiming up gives θ < 0.
    pub elevation_rad: f64,
    /// Direction ψ = atan2(−x̂_Y, −x̂_X), in (−π, π].
    pub direction_rad: f64,
    /// Incidence α.
    pub incidence_rad: f64,
}

impl Angles {
    /// The angles of `state` seen in `frame`.
    pub fn new(state: &State, frame: &FlightFrame) -> Angles {
        Angles {
            stand_up_rad: frame.y.z.atan2(frame.z.z),
            elevation_rad: frame.x.z.clamp(-1.0, 1.0).asin(),
            direction_rad: (-frame.x.y).atan2(-frame.x.x),
            incidence_rad: incidence_rad(state),
        }
    }
}

/// A state the integrators can advance: a point of the state space and its tangent (the
/// derivative), with `self + h·d` and RK4's weighted mean of four derivatives.
pub trait Integrable: Sized {
    /// The time derivative of the state.
    type Derivative;

    /// `self + h·d`, with whatever the state keeps within a step (Hess's ẑ stays a unit vector).
    fn advanced(&self, d: &Self::Derivative, h: f64) -> Self;

    /// RK4's `(k1 + 2 k2 + 2 k3 + k4) / 6`, component by component.
    fn rk4_mean(k: [&Self::Derivative; 4]) -> Self::Derivative;
}

/// Equations of motion: the derivative of a state (nyx's `Dynamics::eom`).
pub trait Dynamics {
    /// The state these equations advance.
    type State: Integrable;

    /// d(state)/dt at `state`.
    fn derivative(&self, state: &Self::State) -> <Self::State as Integrable>::Derivative;
}
