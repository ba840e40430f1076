//! The rigid-body equations flown: the body's mass and inertia, the loads at the instant with or
//! without the arm wake, the state at release, and the fixed step's least resolution of the spin.

use nalgebra::{UnitQuaternion, Vector3};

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
    /// Whether the loads are summed four elements at a time ([`BodyTable::loads_in_lanes`], the
    /// adaptive step's kernel) rather than one by one (the fixed step's, bit for bit).
    in_lanes: bool,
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
            in_lanes: false,
        }
    }

    /// The model with its loads summed four elements at a time (`in_lanes`) or one by one.
    pub fn with_loads_in_lanes(self, in_lanes: bool) -> RigidModel<'a> {
        RigidModel { in_lanes, ..self }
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
        match (self.in_lanes, induced) {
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
        let rotation = s.rotation();
        let relative = rotation.transpose() * (s.velocity - self.wind);
        let loads = self.loads(&relative, &s.angular_velocity, None);
        derivative(s, &rotation, &loads, &self.body)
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
        let rotation = s.body.rotation();
        // u0 = V − W in body components, whose third axis is ẑ = R z_b.
        let relative = rotation.transpose() * (s.body.velocity - m.wind);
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
            body: derivative(&s.body, &rotation, &loads, &m.body),
            inflow_m_s2: (target - nu) / oncoming.lag_s(nu),
        }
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
