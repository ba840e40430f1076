//! The rigid-body flight (PHYSICS.md section 10): the throw's initial attitude, classic RK4 at a
//! fixed Δt that resolves the spin, samples every 0.01 s, and the stops, samples and summary Hess's
//! flight uses (section 5, 7 and 8), so that the two models' flights compare one to one.

use nalgebra::{UnitQuaternion, Vector3};

use super::integrate::rk4_step_of;
use super::{
    Flight, FlightSummary, MIN_SPEED_M_S, MIN_SPIN_RAD_S, Sample, SimConfig, StopReason, Throw,
    initial_state as release_state,
};
use crate::aero::BodyTable;
use crate::design::Boomerang;
use crate::dynamics::rigid::{RigidBody, RigidDerivative, RigidState, derivative};
use crate::dynamics::{Dynamics, FlightFrame};
use crate::units::deg_to_rad;

/// Section 10's default time step (s): about 480 steps a revolution at 21 Hz.
pub const DEFAULT_DT_S: f64 = 1e-4;
/// The fewest steps per revolution at release that the rigid model accepts.
pub const MIN_STEPS_PER_REVOLUTION: f64 = 40.0;
/// Time between output samples (s); the last state is always sampled too.
pub const SAMPLE_INTERVAL_S: f64 = 0.01;

/// Why a rigid-body flight cannot be flown.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum RigidError {
    /// Δt does not resolve the spin at release.
    #[error(
        "`--dt` = {dt_s} s is too coarse for the rigid-body model: it gives {steps_per_revolution:.1} steps per revolution at the release spin of {spin_hz} Hz, and the model needs at least {min}: use `--dt` of at most {max_dt_s:.3e} s",
        min = MIN_STEPS_PER_REVOLUTION
    )]
    SpinNotResolved {
        /// The Δt asked for (s).
        dt_s: f64,
        /// The spin at release (Hz).
        spin_hz: f64,
        /// 1/(f Δt).
        steps_per_revolution: f64,
        /// The largest Δt accepted at this spin, 1/(40 f) (s).
        max_dt_s: f64,
    },
    /// The state went non-finite.
    #[error("the rigid-body flight diverged at step {step}: the state became non-finite")]
    Diverged {
        /// The step that failed.
        step: usize,
    },
}

fn sample_is_finite(s: &Sample) -> bool {
    s.position_m.iter().all(|v| v.is_finite())
        && [
            s.speed_m_s,
            s.spin_hz,
            s.stand_up_deg,
            s.direction_deg,
            s.elevation_deg,
            s.incidence_deg,
        ]
        .iter()
        .all(|v| v.is_finite())
}

fn last_direction(samples: &[Sample]) -> Option<f64> {
    samples.last().map(|s| s.direction_deg)
}

/// Refuses a Δt with fewer than [`MIN_STEPS_PER_REVOLUTION`] steps per revolution at release.
pub fn check_time_step(throw: &Throw, dt_s: f64) -> Result<(), RigidError> {
    let steps_per_revolution = 1.0 / (throw.spin_hz * dt_s);
    if steps_per_revolution >= MIN_STEPS_PER_REVOLUTION {
        Ok(())
    } else {
        Err(RigidError::SpinNotResolved {
            dt_s,
            spin_hz: throw.spin_hz,
            steps_per_revolution,
            max_dt_s: 1.0 / (MIN_STEPS_PER_REVOLUTION * throw.spin_hz),
        })
    }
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
pub struct RigidModel {
    table: BodyTable,
    body: RigidBody,
    wind: Vector3<f64>,
    air_density_kg_m3: f64,
}

impl RigidModel {
    /// The model of `boomerang` in wind `wind` (XYZ, m/s), air density ρ and gravity g.
    pub fn new(
        boomerang: &Boomerang,
        wind: Vector3<f64>,
        air_density_kg_m3: f64,
        gravity_m_s2: f64,
    ) -> RigidModel {
        RigidModel {
            table: BodyTable::new(boomerang),
            body: rigid_body(boomerang, gravity_m_s2),
            wind,
            air_density_kg_m3,
        }
    }

    /// The body's mass and inertia.
    pub fn body(&self) -> &RigidBody {
        &self.body
    }
}

impl Dynamics for RigidModel {
    type State = RigidState;

    fn derivative(&self, s: &RigidState) -> RigidDerivative {
        let rotation = s.rotation();
        let relative = rotation.transpose() * (s.velocity - self.wind);
        let loads = self
            .table
            .loads(&relative, &s.angular_velocity, self.air_density_kg_m3);
        derivative(s, &rotation, &loads, &self.body)
    }
}

/// The state at release (PHYSICS.md sections 6 and 10): X, V, ẑ and ω of section 6; the body at
/// spin phase 0 (`z_b = ẑ`, `x_b = x̂`, `y_b = ẑ × x̂`) turned about ẑ by the release phase β0;
/// `Ω = (0, 0, ω)`.
pub fn initial_state(throw: &Throw, release_phase_deg: f64) -> RigidState {
    let hess = release_state(throw);
    // Section 6's x̂ = −t, the direction of travel.
    let heading = -deg_to_rad(throw.wind_angle_deg);
    let aim = deg_to_rad(throw.aim_deg);
    let x_hat = -Vector3::new(
        heading.cos() * aim.cos(),
        heading.sin() * aim.cos(),
        aim.sin(),
    );
    let z_hat = hess.spin_axis;
    let y_hat = z_hat.cross(&x_hat);
    let beta = deg_to_rad(release_phase_deg);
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

/// Flies `throw` with the rigid-body model: RK4 at `config.dt_s` (section 10's default is
/// [`DEFAULT_DT_S`]), with `config`'s t_max, g and ρ (its phases, refresh and integrator are
/// Hess's and unused here). `release_phase_deg` is β0. Refuses a Δt that does not resolve the spin
/// ([`check_time_step`]); otherwise inputs are assumed validated.
///
/// Samples are taken at release, at the first step at or after every 0.01 s, and at the stop;
/// a landing is interpolated to Z = 0 between the last two steps (section 5), and a flight that
/// goes non-finite is an error.
pub fn simulate_rigid(
    boomerang: &Boomerang,
    throw: &Throw,
    release_phase_deg: f64,
    config: &SimConfig,
) -> Result<Flight, RigidError> {
    let dt = config.dt_s;
    check_time_step(throw, dt)?;
    let model = RigidModel::new(
        boomerang,
        throw.wind_velocity(),
        config.air_density_kg_m3,
        config.gravity_m_s2,
    );
    let mut state = initial_state(throw, release_phase_deg);
    let mut view = state.reported(&state.rotation());
    let mut frame = FlightFrame::new(&view, None);
    let capacity = (config.t_max_s / SAMPLE_INTERVAL_S).ceil().min(1e7) as usize + 2;
    let mut samples = Vec::with_capacity(capacity);
    samples.push(Sample::new(0.0, &view, &frame, None));
    let mut next_mark: usize = 1;
    let mut step: usize = 0;
    let stop = loop {
        let next = rk4_step_of(&model, &state, dt).renormalized();
        step += 1;
        if !next.is_finite() {
            return Err(RigidError::Diverged { step });
        }
        let t = step as f64 * dt;
        let next_view = next.reported(&next.rotation());
        let next_frame = FlightFrame::new(&next_view, Some(frame.x));
        let last_direction = last_direction(&samples);
        if next.position.z <= 0.0 {
            // Interpolate between the last two steps, as Hess's flight does.
            let before = Sample::new((step - 1) as f64 * dt, &view, &frame, last_direction);
            let after = Sample::new(t, &next_view, &next_frame, Some(before.direction_deg));
            if !sample_is_finite(&before) || !sample_is_finite(&after) {
                return Err(RigidError::Diverged { step });
            }
            let z0 = before.position_m[2];
            let s = if z0 > after.position_m[2] {
                z0 / (z0 - after.position_m[2])
            } else {
                1.0
            };
            let mut landed = before.lerp(&after, s.clamp(0.0, 1.0));
            landed.position_m[2] = 0.0;
            samples.push(landed);
            break StopReason::Landed;
        }
        state = next;
        view = next_view;
        frame = next_frame;
        let stop = if view.spin_rad_s <= MIN_SPIN_RAD_S {
            Some(StopReason::SpinTooLow)
        } else if view.speed_m_s() <= MIN_SPEED_M_S {
            Some(StopReason::TooSlow)
        } else if t >= config.t_max_s * (1.0 - 1e-12) {
            Some(StopReason::TimeLimit)
        } else {
            None
        };
        let due = t >= next_mark as f64 * SAMPLE_INTERVAL_S * (1.0 - 1e-12);
        if due || stop.is_some() {
            let sample = Sample::new(t, &view, &frame, last_direction);
            if !sample_is_finite(&sample) {
                return Err(RigidError::Diverged { step });
            }
            samples.push(sample);
            while next_mark as f64 * SAMPLE_INTERVAL_S <= t * (1.0 + 1e-12) {
                next_mark += 1;
            }
        }
        if let Some(stop) = stop {
            break stop;
        }
    };
    let summary = FlightSummary::new(&boomerang.mass, throw, &samples, stop, config);
    Ok(Flight {
        samples,
        stop,
        summary,
    })
}
