//! The rigid-body equations flown: the body's mass and inertia, the loads at the instant with or
//! without the arm wake, the state at release, and the fixed step's least resolution of the spin.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::aero::BodyTable;
use crate::aero::inflow::Oncoming;
use crate::design::Boomerang;
use crate::dynamics::Dynamics;
use crate::dynamics::rigid::{
    RigidBody, RigidDerivative, RigidState, WakeDerivative, WakeState, derivative,
};
use crate::sim::error::SimError;
use crate::sim::release::{initial_state as release_state, release_direction};
use crate::throw::Throw;
use crate::units::deg_to_rad;

/// The fewest steps per revolution at release that the rigid model accepts.
pub const MIN_STEPS_PER_REVOLUTION: f64 = 40.0;

/// Refuses a Δt with fewer than [`MIN_STEPS_PER_REVOLUTION`] steps per revolution at release.
pub fn check_time_step(throw: &Throw, dt_s: f64) -> Result<(), SimError> {
    let steps_per_revolution = 1.0 / (throw.spin_hz * dt_s);
    if steps_per_revolution >= MIN_STEPS_PER_REVOLUTION {
        return Ok(());
    }
    // 1/(40 f), rounded down to three significant digits so that the advice is accepted.
    let max = 1.0 / (MIN_STEPS_PER_REVOLUTION * throw.spin_hz);
    let scale = 10f64.powi(2 - max.log10().floor() as i32);
    Err(SimError::SpinNotResolved {
        dt_s,
        spin_hz: throw.spin_hz,
        steps_per_revolution,
        min_steps: MIN_STEPS_PER_REVOLUTION,
        max_dt_s: (max * scale).floor() / scale,
    })
}

/// The rigid body of `boomerang` under gravity `gravity_m_s2`.
pub fn rigid_body(boomerang: &Boomerang, gravity_m_s2: f64) -> RigidBody {
    let m = &boomerang.mass;
    RigidBody {
        mass_kg: m.mass_kg,
        inertia_kg_m2: Vector3::new(m.i1_kg_m2, m.i2_kg_m2, m.i3_kg_m2),
        gravity_m_s2,
    }
}

/// The rigid-body equations of motion with the loads at the instant: what RK4 evaluates at each
/// stage.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidModel<'a> {
    table: &'a BodyTable,
    body: RigidBody,
    wind: Vector3<f64>,
    air_density_kg_m3: f64,
    /// The adaptive step's arithmetic ([`RigidModel::with_short_chain`]) rather than the fixed
    /// step's (section 10 as written, bit for bit).
    short_chain: bool,
    /// 1/M and 1/I₁, 1/I₂, 1/I₃, for the adaptive step's arithmetic.
    reciprocals: Reciprocals,
}

/// A body's 1/M and principal 1/I (the adaptive step's arithmetic multiplies by them).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Reciprocals {
    per_mass: f64,
    per_inertia: Vector3<f64>,
}

impl<'a> RigidModel<'a> {
    /// The model of the elements `table` with mass and inertia `body`, in wind `wind` (XYZ, m/s)
    /// and air density ρ.
    pub fn new(
        table: &'a BodyTable,
        body: RigidBody,
        wind: Vector3<f64>,
        air_density_kg_m3: f64,
    ) -> RigidModel<'a> {
        RigidModel {
            table,
            body,
            wind,
            air_density_kg_m3,
            short_chain: false,
            reciprocals: Reciprocals {
                per_mass: 1.0 / body.mass_kg,
                per_inertia: body.inertia_kg_m2.map(|i| 1.0 / i),
            },
        }
    }

    /// The model with the adaptive step's arithmetic (`short_chain`) or the fixed step's. The
    /// adaptive step's is the same equations ordered for a shorter chain of dependent
    /// operations from one stage's state to the next stage's, since the flight waits on that
    /// chain at every stage: the loads summed four elements at a time with the section law in
    /// fused multiply–adds ([`BodyTable::loads_in_lanes`]), R from q by one division, R(q) =
    /// I + (2/|q|²)(…), rather than by normalizing q first, and the mass and inertia divided
    /// out as reciprocals. It rounds differently, within a few ulp an evaluation.
    pub fn with_short_chain(self, short_chain: bool) -> RigidModel<'a> {
        RigidModel {
            short_chain,
            ..self
        }
    }

    /// R(q) and the relative velocity `Rᵀ(V − W)` (body components), by the model's arithmetic.
    #[inline]
    fn rotation_and_relative(&self, s: &RigidState) -> (Matrix3<f64>, Vector3<f64>) {
        let rotation = if self.short_chain {
            rotation_by_one_division(&s.orientation)
        } else {
            s.rotation()
        };
        let relative = rotation.transpose() * (s.velocity - self.wind);
        (rotation, relative)
    }

    /// The rigid-body equations with `loads`, by the model's arithmetic.
    #[inline]
    fn equations(
        &self,
        s: &RigidState,
        rotation: &Matrix3<f64>,
        loads: &crate::aero::Loads,
    ) -> RigidDerivative {
        if self.short_chain {
            derivative_by_reciprocals(s, rotation, loads, &self.body, &self.reciprocals)
        } else {
            derivative(s, rotation, loads, &self.body)
        }
    }

    /// The loads at the relative velocity `relative` and Ω (body components), in the arm
    /// wake's `induced` flow if given, by the model's kernel.
    fn loads(
        &self,
        relative: &Vector3<f64>,
        angular_velocity: &Vector3<f64>,
        induced: Option<&crate::aero::InducedFlow>,
    ) -> crate::aero::Loads {
        let rho = self.air_density_kg_m3;
        match (self.short_chain, induced) {
            (true, _) => self
                .table
                .loads_in_lanes(relative, angular_velocity, rho, induced),
            (false, None) => self.table.loads(relative, angular_velocity, rho),
            (false, Some(i)) => self.table.loads_in_wake(relative, angular_velocity, rho, i),
        }
    }

    /// The mechanical energy per unit mass, ½|V|² + gZ + ½ Ω·IΩ/M (J/kg).
    pub fn energy_j_kg(&self, s: &RigidState) -> f64 {
        0.5 * s.velocity.norm_squared()
            + self.body.gravity_m_s2 * s.position.z
            + s.rotational_energy(&self.body) / self.body.mass_kg
    }

    /// The body's mass and inertia.
    pub fn body(&self) -> &RigidBody {
        &self.body
    }
}

impl Dynamics for RigidModel<'_> {
    type State = RigidState;

    fn derivative(&self, s: &RigidState) -> RigidDerivative {
        let (rotation, relative) = self.rotation_and_relative(s);
        let loads = self.loads(&relative, &s.angular_velocity, None);
        self.equations(s, &rotation, &loads)
    }
}

/// The rigid-body equations with the arm wake (PHYSICS.md section 11): the loads evaluated with
/// the state's ν and κ(ν), and ν lagging behind the inflow G(ν) that their thrust drives,
/// `dν/dt = (G(ν) − ν)/τ` (Pitt & Peters's apparent mass, τ = (4/(3π)) R / V_T).
#[derive(Debug, Clone, PartialEq)]
pub struct RigidWakeModel<'a> {
    model: RigidModel<'a>,
    radius_m: f64,
}

impl<'a> RigidWakeModel<'a> {
    /// `model` with the arm wake of a disc of radius `radius_m` (R, section 2).
    pub fn new(model: RigidModel<'a>, radius_m: f64) -> RigidWakeModel<'a> {
        RigidWakeModel { model, radius_m }
    }
}

impl Dynamics for RigidWakeModel<'_> {
    type State = WakeState;

    fn derivative(&self, s: &WakeState) -> WakeDerivative {
        let m = &self.model;
        // u0 = V − W in body components, whose third axis is ẑ = R z_b.
        let (rotation, relative) = m.rotation_and_relative(&s.body);
        let oncoming = Oncoming::new(&relative, self.radius_m, m.air_density_kg_m3);
        let nu = s.inflow_m_s;
        let loads = m.loads(
            &relative,
            &s.body.angular_velocity,
            Some(&oncoming.induced(nu)),
        );
        // T_n = F·ẑ: the body force's z_b component.
        let target = oncoming.fixed_point_target(loads.force.z, nu);
        WakeDerivative {
            body: m.equations(&s.body, &rotation, &loads),
            inflow_m_s2: (target - nu) / oncoming.lag_s(nu),
        }
    }
}

/// R(q) for a quaternion q of any length, `I + (2/|q|²)(…)`: the rotation of q/|q| with one
/// division and no square root (the adaptive step's arithmetic; [`RigidState::rotation`]
/// normalizes q first).
#[inline]
pub(super) fn rotation_by_one_division(q: &nalgebra::Quaternion<f64>) -> Matrix3<f64> {
    let (x, y, z, w) = (q.i, q.j, q.k, q.w);
    let s = 2.0 / ((x * x + y * y) + (z * z + w * w));
    let (xs, ys, zs) = (x * s, y * s, z * s);
    let (wx, wy, wz) = (w * xs, w * ys, w * zs);
    let (xx, xy, xz) = (x * xs, x * ys, x * zs);
    let (yy, yz, zz) = (y * ys, y * zs, z * zs);
    Matrix3::new(
        1.0 - (yy + zz),
        xy - wz,
        xz + wy,
        xy + wz,
        1.0 - (xx + zz),
        yz - wx,
        xz - wy,
        yz + wx,
        1.0 - (xx + yy),
    )
}

/// The rigid-body equations of [`derivative`] with the mass and the principal moments divided
/// out as reciprocals (the adaptive step's arithmetic).
#[inline]
fn derivative_by_reciprocals(
    state: &RigidState,
    rotation: &Matrix3<f64>,
    loads: &crate::aero::Loads,
    body: &RigidBody,
    reciprocals: &Reciprocals,
) -> RigidDerivative {
    let omega = state.angular_velocity;
    let per_inertia = reciprocals.per_inertia;
    let momentum = body.inertia_kg_m2.component_mul(&omega);
    RigidDerivative {
        position: state.velocity,
        velocity: (rotation * loads.force) * reciprocals.per_mass
            + Vector3::new(0.0, 0.0, -body.gravity_m_s2),
        orientation: 0.5 * (state.orientation * nalgebra::Quaternion::from_imag(omega)),
        angular_velocity: (loads.torque - omega.cross(&momentum)).component_mul(&per_inertia),
    }
}

/// The state at release (PHYSICS.md sections 6 and 10): X, V, ẑ and ω of section 6; the body at
/// spin phase 0 (`z_b = ẑ`, `x_b = x̂`, `y_b = ẑ × x̂`) turned about ẑ by the release phase β0;
/// `Ω = (0, 0, ω)`.
pub fn initial_state(throw: &Throw) -> RigidState {
    let hess = release_state(throw);
    let x_hat = -release_direction(throw);
    let z_hat = hess.spin_axis;
    let y_hat = z_hat.cross(&x_hat);
    let beta = deg_to_rad(throw.release_phase_deg);
    let (c, s) = (beta.cos(), beta.sin());
    let x_b = c * x_hat + s * y_hat;
    let y_b = -s * x_hat + c * y_hat;
    let q = UnitQuaternion::from_basis_unchecked(&[x_b, y_b, z_hat]);
    RigidState {
        position: hess.position,
        velocity: hess.velocity,
        orientation: q.into_inner().normalize(),
        angular_velocity: Vector3::new(0.0, 0.0, hess.spin_rad_s),
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Quaternion;

    use super::*;
    use crate::design::Design;

    /// Quaternions of several lengths and directions, none of unit length.
    fn quaternions() -> Vec<Quaternion<f64>> {
        let mut out = Vec::new();
        for k in 0..40 {
            let t = k as f64 * 0.61;
            let q = Quaternion::new(t.cos(), (1.3 * t).sin(), 0.4 - 0.02 * k as f64, t.sin());
            for scale in [0.5, 0.999, 1.001, 3.0] {
                out.push(q.normalize() * scale);
            }
        }
        out
    }

    /// R by one division is the rotation of q/|q| (nalgebra's, q normalized first) to rounding,
    /// whatever |q|, and a rotation: orthonormal, determinant 1.
    #[test]
    fn the_rotation_by_one_division_is_that_of_the_normalized_quaternion() {
        for q in quaternions() {
            let ours = rotation_by_one_division(&q);
            let theirs = UnitQuaternion::new_normalize(q)
                .to_rotation_matrix()
                .into_inner();
            assert!(
                (ours - theirs).abs().max() < 2e-15,
                "{q:?}: {ours} vs {theirs}"
            );
            let identity = ours.transpose() * ours;
            assert!((identity - nalgebra::Matrix3::identity()).abs().max() < 2e-15);
            assert!((ours.determinant() - 1.0).abs() < 2e-15);
        }
    }

    /// The adaptive step's arithmetic gives the fixed step's derivative to rounding, for
    /// classic2d's and tri3's bodies in states of every attitude, with and without the arm wake.
    #[test]
    fn the_short_chain_is_the_same_derivative_to_rounding() {
        for name in ["classic2d", "tri3"] {
            let design = Design::builtin(name).unwrap();
            let boomerang = design.boomerang();
            let table = BodyTable::new(&boomerang);
            let body = rigid_body(&boomerang, 9.81);
            let wind = Vector3::new(-2.0, 0.5, 0.0);
            let exact = RigidModel::new(&table, body, wind, 1.2);
            let short = exact.clone().with_short_chain(true);
            let close = |a: &RigidDerivative, b: &RigidDerivative| {
                let scale = 1.0 + b.velocity.norm() + b.angular_velocity.norm();
                (a.velocity - b.velocity).norm() < 1e-12 * scale
                    && (a.angular_velocity - b.angular_velocity).norm() < 1e-12 * scale
                    && (a.orientation.coords - b.orientation.coords).norm() < 1e-12 * scale
                    && a.position == b.position
            };
            for (k, q) in quaternions().into_iter().enumerate() {
                let t = k as f64 * 0.37;
                let s = RigidState {
                    position: Vector3::new(5.0, -3.0, 2.0),
                    velocity: Vector3::new(-20.0 * t.cos(), 4.0 * t.sin(), -1.0 + 0.05 * t),
                    orientation: q,
                    angular_velocity: Vector3::new(3.0 * t.sin(), -2.0 * t.cos(), 60.0 + t),
                };
                let (a, b) = (short.derivative(&s), exact.derivative(&s));
                assert!(close(&a, &b), "{name}, state {k}: {a:?} vs {b:?}");
                let wake = |m: &RigidModel<'_>| {
                    let w = WakeState {
                        body: s,
                        inflow_m_s: 0.3 * t.cos(),
                    };
                    RigidWakeModel::new(m.clone(), 0.3).derivative(&w)
                };
                let (a, b) = (wake(&short), wake(&exact));
                assert!(close(&a.body, &b.body), "{name}, state {k}, wake");
                assert!(
                    (a.inflow_m_s2 - b.inflow_m_s2).abs() < 1e-12 * (1.0 + b.inflow_m_s2.abs()),
                    "{name}, state {k}: ν' {} vs {}",
                    a.inflow_m_s2,
                    b.inflow_m_s2
                );
            }
        }
    }
}
