//! The rigid-body flight loop: the fixed RK4 step of `--dt`, or the adaptive step by default.

use super::adaptive;
use super::model::RigidModel;
use super::state::RigidFlightState;
use super::step::{SAMPLE_INTERVAL_S, check_state, sample_of};
use crate::dynamics::{Dynamics, FlightFrame};
use crate::sim::config::{RigidStep, SimConfig};
use crate::sim::error::{Remedy, SimError};
use crate::sim::integrate::rk4_step_of;
use crate::sim::record::Recorder;
use crate::sim::stop::{self, MIN_SPEED_M_S, StopReason};
use crate::throw::Throw;

/// The rigid-body flight loop: with [`RigidStep::Adaptive`], [`adaptive::integrate`]; else RK4 at `config.dt_s` from release to a stop, handing samples to
/// `out` — at release, at the first step at or after every 0.01 s, and at the stop — and, when
/// the recorder asks for them ([`Recorder::STEPS`]), every step between. Stops and
/// divergence are those of Hess's loop ([`crate::sim::Simulator`]): a landing is interpolated to Z = 0
/// between the last two steps, a spin falling through 1 Hz to where it crosses, and a state that
/// goes non-finite or whose energy per unit mass (½|V|² + gZ + ½ Ω·IΩ/M) passes `bound_j_kg` is
/// an error.
///
/// `dynamics` are the equations flown ([`RigidModel`], or
/// [`RigidWakeModel`](super::model::RigidWakeModel) around it), `model` the rigid model for the
/// energy; samples carry the state's ν.
pub(in crate::sim) fn integrate<D, R>(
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
