//! The rigid-body equations of motion (PHYSICS.md section 10): the boomerang as a rigid body with
//! its full inertia `I = diag(I1, I2, I3)`, a unit-quaternion attitude and Euler's equations, driven
//! by the loads at the instant (no phase mean, no `I3 ω ẑ` assumption).

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

use super::equations::Integrable;
use super::state::State;
use crate::aero::Loads;

/// The state of the rigid body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidState {
    /// COM position X in XYZ (m).
    pub position: Vector3<f64>,
    /// COM velocity V in XYZ (m/s).
    pub velocity: Vector3<f64>,
    /// Attitude q, taking body components to XYZ. Unit after every step; within an RK4 step the
    /// stages carry `q + h k`, whose rotation is that of `q / |q|` ([`RigidState::rotation`]).
    pub orientation: Quaternion<f64>,
    /// Ω, the angular velocity in body components (on x_b, y_b, z_b; rad/s).
    pub angular_velocity: Vector3<f64>,
}

/// The time derivative of a [`RigidState`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidDerivative {
    /// dX/dt = V.
    pub position: Vector3<f64>,
    /// dV/dt = F_aero/M + (0, 0, −g).
    pub velocity: Vector3<f64>,
    /// dq/dt = ½ q ⊗ (0, Ω).
    pub orientation: Quaternion<f64>,
    /// dΩ/dt = I⁻¹ (Rᵀ T − Ω × I Ω).
    pub angular_velocity: Vector3<f64>,
}

/// What the rigid-body equations need of the boomerang and the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    /// Mass M (kg).
    pub mass_kg: f64,
    /// The principal moments (I1, I2, I3) about x_b, y_b, z_b (kg·m²).
    pub inertia_kg_m2: Vector3<f64>,
    /// Gravitational acceleration g (m/s²); 0 is allowed.
    pub gravity_m_s2: f64,
}

impl RigidState {
    /// R(q): the rotation taking body components to XYZ, of the unit quaternion `q / |q|`.
    pub fn rotation(&self) -> Matrix3<f64> {
        UnitQuaternion::new_normalize(self.orientation)
            .to_rotation_matrix()
            .into_inner()
    }

    /// The state with q renormalized (after each step).
    pub fn renormalized(&self) -> RigidState {
        RigidState {
            orientation: self.orientation.normalize(),
            ..*self
        }
    }

    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.position.iter().all(|v| v.is_finite())
            && self.velocity.iter().all(|v| v.is_finite())
            && self.orientation.coords.iter().all(|v| v.is_finite())
            && self.angular_velocity.iter().all(|v| v.is_finite())
    }

    /// The angular momentum `R I Ω` in XYZ (kg·m²/s).
    pub fn angular_momentum(&self, body: &RigidBody) -> Vector3<f64> {
        self.rotation() * body.inertia_kg_m2.component_mul(&self.angular_velocity)
    }

    /// The rotational kinetic energy `½ Ω·I Ω` (J).
    pub fn rotational_energy(&self, body: &RigidBody) -> f64 {
        0.5 * self
            .angular_velocity
            .dot(&body.inertia_kg_m2.component_mul(&self.angular_velocity))
    }

    /// What is reported of the rigid body, as a flight [`State`]: X, V, the spin axis
    /// `ẑ = R z_b` and the spin `ω = Ω_z` (PHYSICS.md section 10, "Reported").
    pub fn reported(&self, rotation: &Matrix3<f64>) -> State {
        State {
            position: self.position,
            velocity: self.velocity,
            spin_axis: rotation.column(2).into_owned(),
            spin_rad_s: self.angular_velocity.z,
        }
    }
}

/// The rigid-body equations (PHYSICS.md section 10). `rotation` is [`RigidState::rotation`] of
/// `state` (passed in because the loads need it too); `loads` are the aerodynamic force and torque
/// about the COM in **body** components, so `Rᵀ T` is `loads.torque` itself.
#[inline]
pub fn derivative(
    state: &RigidState,
    rotation: &Matrix3<f64>,
    loads: &Loads,
    body: &RigidBody,
) -> RigidDerivative {
    let omega = state.angular_velocity;
    let inertia = body.inertia_kg_m2;
    let momentum = inertia.component_mul(&omega);
    let spin_rate = Quaternion::from_imag(omega);
    RigidDerivative {
        position: state.velocity,
        velocity: rotation * loads.force / body.mass_kg
            + Vector3::new(0.0, 0.0, -body.gravity_m_s2),
        orientation: 0.5 * (state.orientation * spin_rate),
        angular_velocity: (loads.torque - omega.cross(&momentum)).component_div(&inertia),
    }
}

impl Integrable for RigidState {
    type Derivative = RigidDerivative;

    /// `self + h·d`; q is not renormalized here (only after a whole step).
    #[inline]
    fn advanced(&self, d: &RigidDerivative, h: f64) -> RigidState {
        RigidState {
            position: self.position + h * d.position,
            velocity: self.velocity + h * d.velocity,
            orientation: Quaternion::from(self.orientation.coords + h * d.orientation.coords),
            angular_velocity: self.angular_velocity + h * d.angular_velocity,
        }
    }

    fn rk4_mean([k1, k2, k3, k4]: [&RigidDerivative; 4]) -> RigidDerivative {
        let comb = |a: Vector3<f64>, b: Vector3<f64>, c: Vector3<f64>, d: Vector3<f64>| {
            (a + 2.0 * b + 2.0 * c + d) / 6.0
        };
        let (a, b, c, d) = (
            k1.orientation.coords,
            k2.orientation.coords,
            k3.orientation.coords,
            k4.orientation.coords,
        );
        RigidDerivative {
            position: comb(k1.position, k2.position, k3.position, k4.position),
            velocity: comb(k1.velocity, k2.velocity, k3.velocity, k4.velocity),
            orientation: Quaternion::from((a + 2.0 * b + 2.0 * c + d) / 6.0),
            angular_velocity: comb(
                k1.angular_velocity,
                k2.angular_velocity,
                k3.angular_velocity,
                k4.angular_velocity,
            ),
        }
    }
}

/// The rigid body's state with the arm wake's signed inflow ν (PHYSICS.md section 11): ν is one
/// more state, integrated by RK4 with the others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WakeState {
    /// The body.
    pub body: RigidState,
    /// ν, the signed inflow (m/s).
    pub inflow_m_s: f64,
}

/// The time derivative of a [`WakeState`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WakeDerivative {
    /// The body's.
    pub body: RigidDerivative,
    /// dν/dt = (G(ν) − ν)/τ (m/s²).
    pub inflow_m_s2: f64,
}

impl Integrable for WakeState {
    type Derivative = WakeDerivative;

    #[inline]
    fn advanced(&self, d: &WakeDerivative, h: f64) -> WakeState {
        WakeState {
            body: self.body.advanced(&d.body, h),
            inflow_m_s: self.inflow_m_s + h * d.inflow_m_s2,
        }
    }

    fn rk4_mean([k1, k2, k3, k4]: [&WakeDerivative; 4]) -> WakeDerivative {
        WakeDerivative {
            body: RigidState::rk4_mean([&k1.body, &k2.body, &k3.body, &k4.body]),
            inflow_m_s2: (k1.inflow_m_s2
                + 2.0 * k2.inflow_m_s2
                + 2.0 * k3.inflow_m_s2
                + k4.inflow_m_s2)
                / 6.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternion_rate_turns_the_body_about_its_own_axes() {
        // dq/dt = ½ q ⊗ (0, Ω): a body spinning about its own x_b, starting turned 90° about Z,
        // turns about the field axis that x_b points along (Y).
        let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        let s = RigidState {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            orientation: q.into_inner(),
            angular_velocity: Vector3::new(2.0, 0.0, 0.0),
        };
        let body = RigidBody {
            mass_kg: 1.0,
            inertia_kg_m2: Vector3::new(1.0, 1.0, 2.0),
            gravity_m_s2: 0.0,
        };
        let r = s.rotation();
        let d = derivative(&s, &r, &Loads::default(), &body);
        // d(R)/dt = [ω_world]× R with ω_world = R Ω = (0, 2, 0).
        let h = 1e-7;
        let later = s.advanced(&d, h).rotation();
        let rate = (later - r) / h;
        let expected = Vector3::new(0.0, 2.0, 0.0).cross_matrix() * r;
        assert!((rate - expected).norm() < 1e-5, "{rate} vs {expected}");
    }
}
