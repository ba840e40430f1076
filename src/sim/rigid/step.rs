//! What both rigid loops do at each step: the sample of a state, and the check that it is still
//! a flight.

use super::model::RigidModel;
use super::state::RigidFlightState;
use crate::dynamics::FlightFrame;
use crate::sim::error::DivergenceCause;
use crate::sim::sample::Sample;
use crate::sim::stop;

/// Time between output samples (s); the last state is always sampled too.
pub const SAMPLE_INTERVAL_S: f64 = 0.01;

/// A sample of the reported state `view` seen in `frame`, carrying ν.
pub(super) fn sample_of(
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
pub(super) fn check_state<S: RigidFlightState>(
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
