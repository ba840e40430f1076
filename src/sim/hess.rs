//! Hess's flight (PHYSICS.md sections 4, 5 and 11): the integration loop from release to a stop —
//! explicit Euler with loads held between refreshes, or RK4 with loads at every stage — with the
//! arm wake's fixed point solved at every load evaluation when the inflow is on, the divergence
//! bound, and the stops (landing and the 1 Hz spin interpolated within their step).

use serde::Serialize;

use super::config::{Inflow, Integrator, SimConfig};
use super::error::{Remedy, SimError};
use super::integrate::rk4_step;
use super::record::Recorder;
use super::release::initial_state;
use super::sample::Sample;
use super::stop::{self, MIN_SPEED_M_S, StopReason, energy_bound_j_kg};
use crate::aero::inflow::{Oncoming, solve_fixed_point};
use crate::aero::{Flow, Loads, PhaseTable};
use crate::dynamics::{Body, Derivative, FlightFrame, State, derivative};
use crate::throw::Throw;

/// One load evaluation's solve of the arm wake (Hess's model with inflow): where it was solved
/// and what it took. For tests and benchmarks ([`crate::sim::Simulator::inflow_solves`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InflowSolve {
    /// The time of the state the loads were evaluated at (s).
    pub t_s: f64,
    /// The flow the loads met there (flight-frame components).
    #[serde(skip)]
    pub flow: Flow,
    /// ν, the signed inflow found (m/s).
    pub inflow_m_s: f64,
    /// Load evaluations it took.
    pub evaluations: usize,
}

/// What Hess's loop needs of the simulator.
pub(super) struct HessFlight<'a> {
    pub config: &'a SimConfig,
    pub table: &'a PhaseTable,
    pub body: &'a Body,
    /// Rg, for the divergence bound (m).
    pub radius_of_gyration_m: f64,
    /// R, the spin disc's radius (m).
    pub radius_m: f64,
}

/// ½|V|² + g·Z + ½·Rg²·ω² (J/kg).
fn energy_j_kg(state: &State, g: f64, rg: f64) -> f64 {
    0.5 * state.velocity.norm_squared()
        + g * state.position.z
        + 0.5 * rg * rg * state.spin_rad_s * state.spin_rad_s
}

/// The arm wake's state between load evaluations: the last ν and the slope of h(ν) = ν − G(ν)
/// there, to start the next fixed point from.
#[derive(Debug, Clone, Copy)]
struct Wake {
    inflow_m_s: f64,
    slope: f64,
}

impl HessFlight<'_> {
    /// The loads at `state`: section 3's, or with the inflow section 11's fixed point, started
    /// from `wake` and leaving its solution there. `None` when the fixed point was not found.
    fn loads(
        &self,
        state: &State,
        frame: &FlightFrame,
        wind: &nalgebra::Vector3<f64>,
        wake: &mut Wake,
        solve: (f64, &mut Option<&mut Vec<InflowSolve>>),
    ) -> Option<Loads> {
        let config = self.config;
        let flow = Flow {
            velocity: frame.to_flight(&state.velocity),
            wind: frame.to_flight(wind),
            spin_rad_s: state.spin_rad_s,
            air_density_kg_m3: config.air_density_kg_m3,
        };
        match config.inflow {
            Inflow::None => Some(self.table.loads(&flow)),
            Inflow::Momentum => {
                let oncoming = Oncoming::new(
                    &(flow.velocity - flow.wind),
                    self.radius_m,
                    config.air_density_kg_m3,
                );
                let fixed = solve_fixed_point(wake.inflow_m_s, wake.slope, |nu| {
                    let loads = self.table.loads_in_wake(&flow, &oncoming.induced(nu));
                    (oncoming.fixed_point_target(loads.force.z, nu), loads)
                })
                .ok()?;
                *wake = Wake {
                    inflow_m_s: fixed.inflow_m_s,
                    slope: fixed.slope,
                };
                let (t_s, log) = solve;
                if let Some(log) = log {
                    log.push(InflowSolve {
                        t_s,
                        flow,
                        inflow_m_s: fixed.inflow_m_s,
                        evaluations: fixed.evaluations,
                    });
                }
                Some(fixed.loads)
            }
        }
    }

    /// Hess's integration loop (PHYSICS.md section 5): steps from release to a stop, handing
    /// every sample to `out` (and with the inflow, every fixed point to `log`). A sample carries
    /// the ν of the last load evaluation before it (0 at release and without inflow).
    pub(super) fn integrate<R: Recorder>(
        &self,
        throw: &Throw,
        out: &mut R,
        mut log: Option<&mut Vec<InflowSolve>>,
    ) -> Result<StopReason, SimError> {
        let config = self.config;
        let (g, rg) = (config.gravity_m_s2, self.radius_of_gyration_m);
        let wind = throw.wind_velocity();
        let mut wake = Wake {
            inflow_m_s: 0.0,
            slope: f64::NAN,
        };

        let mut state = initial_state(throw);
        let bound = energy_bound_j_kg(&state, throw, g, rg);
        let mut frame = FlightFrame::new(&state, None);
        let sample_of = |t_s: f64, s: &State, f: &FlightFrame, previous: Option<f64>| {
            if R::ANGLES {
                Sample::new(t_s, s, f, previous)
            } else {
                Sample::for_summary(t_s, s, f)
            }
        };
        let mut prev = sample_of(0.0, &state, &frame, None);
        out.push(prev);
        let mut held = Loads::default();
        let mut step: usize = 0;
        let refresh = config.refresh.max(1);
        let reason = loop {
            let t_now = step as f64 * config.dt_s;
            let next = match config.integrator {
                Integrator::Euler => {
                    if step.is_multiple_of(refresh) {
                        match self.loads(&state, &frame, &wind, &mut wake, (t_now, &mut log)) {
                            Some(loads) => held = loads,
                            None => break StopReason::InflowUnsolved,
                        }
                    }
                    state.advanced(&derivative(&state, &frame, &held, self.body), config.dt_s)
                }
                Integrator::Rk4 => {
                    let x0 = frame.x;
                    let mut unsolved = false;
                    let f = |s: &State| -> Derivative {
                        let fr = FlightFrame::new(s, Some(x0));
                        match self.loads(s, &fr, &wind, &mut wake, (t_now, &mut log)) {
                            Some(loads) => derivative(s, &fr, &loads, self.body),
                            None => {
                                unsolved = true;
                                derivative(s, &fr, &Loads::default(), self.body)
                            }
                        }
                    };
                    let next = rk4_step(&state, config.dt_s, f);
                    if unsolved {
                        break StopReason::InflowUnsolved;
                    }
                    next
                }
            };
            step += 1;
            let t_s = step as f64 * config.dt_s;
            let diverged = |cause| SimError::Diverged {
                step,
                t_s,
                cause,
                advice: Remedy::HessStep,
            };
            stop::check_step(
                next.is_finite(),
                || energy_j_kg(&next, g, rg),
                bound,
                || (next.speed_m_s(), next.spin_rad_s),
            )
            .map_err(diverged)?;
            let next_frame = FlightFrame::new(&next, Some(frame.x));
            let mut sample = sample_of(t_s, &next, &next_frame, Some(prev.direction_deg));
            sample.inflow_m_s = wake.inflow_m_s;
            stop::check_sample(&sample).map_err(diverged)?;
            // Where in this step the COM reached the ground, and where the spin crossed 1 Hz:
            // the flight stops at whichever came first, never at the step's overshoot.
            if let Some((last, reason)) =
                stop::within_step(&prev, &sample, [state.spin_rad_s, next.spin_rad_s])
            {
                out.push(last);
                break reason;
            }
            state = next;
            frame = next_frame;
            prev = sample;
            out.push(sample);
            // The sample's speed is this state's |V|, already worked out.
            if sample.speed_m_s <= MIN_SPEED_M_S {
                break StopReason::TooSlow;
            }
            // Compare step counts, not accumulated times, so t_max = k·Δt stops after exactly k
            // steps.
            if t_s >= config.t_max_s * (1.0 - 1e-12) {
                break StopReason::TimeLimit;
            }
        };
        Ok(reason)
    }
}
