//! The rigid-body flight (PHYSICS.md section 10): the throw's initial attitude, classic RK4 at a
//! fixed Δt that resolves the spin (`--dt`), or by default an adaptive step that agrees with it
//! ([`adaptive`]), samples every 0.01 s, and the stops, samples and summary Hess's flight uses
//! (sections 5, 7 and 8), so that the two models' flights compare one to one. With the arm wake's
//! inflow (section 11) the signed inflow ν is one more state, with Pitt & Peters's apparent-mass
//! lag, integrated with the others ([`RigidWakeModel`]).

pub mod adaptive;

use nalgebra::{UnitQuaternion, Vector3};

pub use super::config::DEFAULT_RIGID_DT_S as DEFAULT_DT_S;
use super::config::{RigidStep, SimConfig};
use super::error::{DivergenceCause, Remedy, SimError};
use super::integrate::rk4_step_of;
use super::record::Recorder;
use super::release::{initial_state as release_state, release_direction};
use super::sample::Sample;
use super::stop::{self, MIN_SPEED_M_S, StopReason};
use crate::aero::BodyTable;
use crate::aero::inflow::Oncoming;
use crate::design::Boomerang;
use crate::dynamics::rigid::{
    RigidBody, RigidDerivative, RigidState, WakeDerivative, WakeState, derivative,
};
use crate::dynamics::{Dynamics, FlightFrame, Integrable};
use crate::throw::Throw;
use crate::units::deg_to_rad;

/// The fewest steps per revolution at release that the rigid model accepts.
pub const MIN_STEPS_PER_REVOLUTION: f64 = 40.0;
/// Time between output samples (s); the last state is always sampled too.
pub const SAMPLE_INTERVAL_S: f64 = 0.01;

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
        let loads = self
            .table
            .loads(&relative, &s.angular_velocity, self.air_density_kg_m3);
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
        let loads = m.table.loads_in_wake(
            &relative,
            &s.body.angular_velocity,
            m.air_density_kg_m3,
            &oncoming.induced(nu),
        );
        // T_n = F·ẑ: the body force's z_b component.
        let target = oncoming.fixed_point_target(loads.force.z, nu);
        WakeDerivative {
            body: derivative(&s.body, &rotation, &loads, &m.body),
            inflow_m_s2: (target - nu) / oncoming.lag_s(nu),
        }
    }
}

/// A state the rigid loop flies: the body's, with the arm wake's ν ([`WakeState`]) or without
/// ([`RigidState`], ν = 0).
pub trait RigidFlightState: Integrable<Derivative: Copy> + Copy {
    /// The rigid body's state.
    fn body(&self) -> &RigidState;
    /// The state with q renormalized (after each step).
    fn renormalized(&self) -> Self;
    /// ν (m/s).
    fn inflow_m_s(&self) -> f64;
    /// The state at release.
    fn at_release(throw: &Throw) -> Self;
    /// The adaptive step's error ratio of a step from `self` to `end`, whose embedded
    /// lower-order end is `embedded`: the largest over the components of
    /// |end − embedded| / (tolerance × (1 + size)); at most 1 accepts the step
    /// ([`adaptive::TOLERANCE`] for the body, [`adaptive::INFLOW_TOLERANCE`] for ν).
    fn error_ratio(&self, end: &Self, embedded: &Self) -> f64;
}

/// A rigid state's thirteen components: X, V, q and Ω.
fn components(s: &RigidState) -> [f64; 13] {
    let (x, v, q, w) = (
        s.position,
        s.velocity,
        s.orientation.coords,
        s.angular_velocity,
    );
    [
        x.x, x.y, x.z, v.x, v.y, v.z, q.x, q.y, q.z, q.w, w.x, w.y, w.z,
    ]
}

impl RigidFlightState for RigidState {
    fn body(&self) -> &RigidState {
        self
    }
    fn renormalized(&self) -> RigidState {
        RigidState::renormalized(self)
    }
    fn inflow_m_s(&self) -> f64 {
        0.0
    }
    fn at_release(throw: &Throw) -> RigidState {
        initial_state(throw)
    }
    fn error_ratio(&self, end: &RigidState, embedded: &RigidState) -> f64 {
        adaptive::error_ratio(
            adaptive::TOLERANCE,
            components(self),
            components(end),
            components(embedded),
        )
    }
}

impl RigidFlightState for WakeState {
    fn body(&self) -> &RigidState {
        &self.body
    }
    fn renormalized(&self) -> WakeState {
        WakeState {
            body: self.body.renormalized(),
            inflow_m_s: self.inflow_m_s,
        }
    }
    fn inflow_m_s(&self) -> f64 {
        self.inflow_m_s
    }
    /// ν(0) = 0.
    fn at_release(throw: &Throw) -> WakeState {
        WakeState {
            body: initial_state(throw),
            inflow_m_s: 0.0,
        }
    }
    fn error_ratio(&self, end: &WakeState, embedded: &WakeState) -> f64 {
        self.body
            .error_ratio(&end.body, &embedded.body)
            .max(adaptive::error_ratio(
                adaptive::INFLOW_TOLERANCE,
                [self.inflow_m_s],
                [end.inflow_m_s],
                [embedded.inflow_m_s],
            ))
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

/// A sample of the reported state `view` seen in `frame`, carrying ν.
fn sample_of(
    t_s: f64,
    view: &crate::dynamics::State,
    frame: &FlightFrame,
    previous: Option<f64>,
    inflow_m_s: f64,
) -> Sample {
    Sample {
        inflow_m_s,
        ..Sample::new(t_s, view, frame, previous)
    }
}

/// Whether a step's end `next` is still a flight: finite, and with no more energy per unit mass
/// than `bound_j_kg`.
fn check_state<S: RigidFlightState>(
    next: &S,
    model: &RigidModel<'_>,
    bound_j_kg: f64,
) -> Result<(), DivergenceCause> {
    stop::check_step(
        next.body().is_finite() && next.inflow_m_s().is_finite(),
        || model.energy_j_kg(next.body()),
        bound_j_kg,
        || (next.body().velocity.norm(), next.body().angular_velocity.z),
    )
}

/// The rigid-body flight loop: with [`RigidStep::Adaptive`], [`adaptive::integrate`]; else RK4 at `config.dt_s` from release to a stop, handing samples to
/// `out` — at release, at the first step at or after every 0.01 s, and at the stop — and, when
/// the recorder asks for them ([`Recorder::STEPS`]), every step between. Stops and
/// divergence are those of Hess's loop ([`crate::sim::Simulator`]): a landing is interpolated to Z = 0
/// between the last two steps, a spin falling through 1 Hz to where it crosses, and a state that
/// goes non-finite or whose energy per unit mass (½|V|² + gZ + ½ Ω·IΩ/M) passes `bound_j_kg` is
/// an error.
///
/// `dynamics` are the equations flown ([`RigidModel`], or [`RigidWakeModel`] around it), `model`
/// the rigid model for the energy; samples carry the state's ν.
pub(super) fn integrate<D, R>(
    dynamics: &D,
    model: &RigidModel<'_>,
    throw: &Throw,
    config: &SimConfig,
    bound_j_kg: f64,
    out: &mut R,
) -> Result<StopReason, SimError>
where
    D: Dynamics,
    D::State: RigidFlightState,
    R: Recorder,
{
    if config.rigid_step == RigidStep::Adaptive {
        return adaptive::integrate(dynamics, model, throw, config, bound_j_kg, out);
    }
    let dt = config.dt_s;
    let mut state = D::State::at_release(throw);
    let mut view = state.body().reported(&state.body().rotation());
    let mut frame = FlightFrame::new(&view, None);
    let mut last = sample_of(0.0, &view, &frame, None, state.inflow_m_s());
    out.push(last);
    let mut last_step: usize = 0;
    let mut next_mark: usize = 1;
    let mut step: usize = 0;
    loop {
        let next = rk4_step_of(dynamics, &state, dt).renormalized();
        step += 1;
        let t_s = step as f64 * dt;
        let diverged = |cause| SimError::Diverged {
            step,
            t_s,
            cause,
            advice: Remedy::RigidStep,
        };
        check_state(&next, model, bound_j_kg).map_err(diverged)?;
        let next_inflow_m_s = next.inflow_m_s();
        let next_view = next.body().reported(&next.body().rotation());
        let next_frame = FlightFrame::new(&next_view, Some(frame.x));
        if stop::ends_flight(next.body().position.z, next_view.spin_rad_s) {
            // Interpolate between the last two steps, as Hess's loop does.
            let before = if last_step + 1 == step {
                last
            } else {
                sample_of(
                    t_s - dt,
                    &view,
                    &frame,
                    Some(last.direction_deg),
                    state.inflow_m_s(),
                )
            };
            let after = sample_of(
                t_s,
                &next_view,
                &next_frame,
                Some(before.direction_deg),
                next_inflow_m_s,
            );
            stop::check_sample(&before).map_err(diverged)?;
            stop::check_sample(&after).map_err(diverged)?;
            if let Some((end, reason)) =
                stop::within_step(&before, &after, [view.spin_rad_s, next_view.spin_rad_s])
            {
                out.push(end);
                return Ok(reason);
            }
        }
        state = next;
        view = next_view;
        frame = next_frame;
        if R::STEPS {
            // Every step's charted quantities, for the range between samples (the direction,
            // which needs the previous sample's, is not among them).
            out.step(&sample_of(t_s, &view, &frame, None, state.inflow_m_s()));
        }
        let too_slow = view.speed_m_s() <= MIN_SPEED_M_S;
        // Step counts, not accumulated times, as in Hess's loop.
        let time_up = t_s >= config.t_max_s * (1.0 - 1e-12);
        let due = t_s >= next_mark as f64 * SAMPLE_INTERVAL_S * (1.0 - 1e-12);
        if due || too_slow || time_up {
            let sample = sample_of(
                t_s,
                &view,
                &frame,
                Some(last.direction_deg),
                state.inflow_m_s(),
            );
            stop::check_sample(&sample).map_err(diverged)?;
            out.push(sample);
            last = sample;
            last_step = step;
            while next_mark as f64 * SAMPLE_INTERVAL_S <= t_s * (1.0 + 1e-12) {
                next_mark += 1;
            }
        }
        if too_slow {
            return Ok(StopReason::TooSlow);
        }
        if time_up {
            return Ok(StopReason::TimeLimit);
        }
    }
}
