//! [`Simulator`]: the one entry point for flying throws. It validates the simulation settings and
//! the body once, bounds the work a flight may take, builds the spin-phase table once, and then
//! flies any number of throws — keeping the whole time series ([`Simulator::fly`]) or only the
//! summary ([`Simulator::fly_summary`], for searches and batches).
//!
//! **Bounds.** Every flight it accepts finishes in bounded time and memory; anything larger is
//! refused up front, naming the limit and the settings that exceed it:
//! * at most [`Simulator::MAX_STEPS`] time steps (t_max / Δt);
//! * at most [`Simulator::MAX_TABLE_ENTRIES`] element × spin-phase entries in the phase table
//!   (its memory);
//! * at most [`Simulator::MAX_LOAD_EVALUATIONS`] element-load evaluations in one flight (its
//!   time: elements × phases × load refreshes, four a step for RK4).
//!
//! **Divergence.** A flight whose state goes non-finite, or whose mechanical energy per unit mass
//! (½|V|² + g·Z + ½·Rg²·ω², translational, potential and spin) grows past four times what the
//! throw could ever give it (its own energy with the release speed raised by the wind, plus a
//! margin), has diverged: the step was too large for the loads. That is an error
//! ([`SimError::Diverged`]) naming the step and what to change, never a result. Air can feed a
//! boomerang energy only through the wind, and then only up to about the wind's own speed, so a
//! real flight stays far inside that bound; a numerical blow-up crosses it within a few steps.

use super::integrate::rk4_step;
use super::rigid::{self, RigidModel};
use super::{
    FlightSummary, Integrator, MIN_SPEED_M_S, MIN_SPIN_RAD_S, Model, Sample, SimConfig, StopReason,
    initial_state,
};
use crate::aero::{BodyTable, Flow, Loads, PhaseTable};
use crate::design::{Boomerang, MassProperties};
use crate::dynamics::rigid::RigidBody;
use crate::dynamics::{Body, FlightFrame, State, derivative};
use crate::input::{RangeError, fmt_num};
use crate::sim::{Flight, Throw};
use crate::units::rad_s_to_hz;

/// Why a flight could not be flown, or stopped being a flight.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A simulation setting is out of its range.
    #[error("`--{}` = {} is out of range: allowed {}", .0.field, fmt_num(.0.value), .0.allowed)]
    Setting(RangeError),
    /// A throw value is out of its range.
    #[error("throw: `{}` = {} is out of range: allowed {}", .0.field, fmt_num(.0.value), .0.allowed)]
    Throw(RangeError),
    /// The body's mass properties cannot fly.
    #[error("design `{design}`: {reason}")]
    Body {
        /// The design's name.
        design: String,
        /// What is wrong.
        reason: String,
    },
    /// The flight would take too many steps.
    #[error(
        "the flight would take {} time steps (--t-max {} s / --dt {} s); at most {max} are allowed: use --dt {} s or more, or a shorter --t-max",
        fmt_num(format!("{steps:.3e}").parse().unwrap_or(*steps)),
        fmt_num(*t_max_s),
        fmt_num(*dt_s),
        fmt_num(*min_dt_s)
    )]
    TooManySteps {
        /// Steps asked for.
        steps: f64,
        /// The limit.
        max: usize,
        /// Δt (s).
        dt_s: f64,
        /// t_max (s).
        t_max_s: f64,
        /// The least Δt that fits at this t_max (s).
        min_dt_s: f64,
    },
    /// The spin-phase table would take too much memory.
    #[error(
        "the design's {elements} foil elements × --phases {phases} make {entries} phase-table entries; at most {max} are allowed: use fewer --phases (or a design with fewer elements)"
    )]
    TableTooLarge {
        /// Foil elements.
        elements: usize,
        /// Spin phases N.
        phases: usize,
        /// elements × phases.
        entries: usize,
        /// The limit.
        max: usize,
    },
    /// The flight would take too long.
    #[error(
        "the flight would need {evaluations:.2e} element-load evaluations ({breakdown}); at most {max:.0e} are allowed: {advice}"
    )]
    TooMuchWork {
        /// Evaluations asked for (weighted, for the rigid body, by its cost per element).
        evaluations: f64,
        /// Foil elements.
        elements: usize,
        /// Spin phases N.
        phases: usize,
        /// How many times the loads are computed.
        refreshes: f64,
        /// The limit.
        max: f64,
        /// How the count is made, in words.
        breakdown: String,
        /// What to change, for this model and integrator: only the settings that change it.
        advice: &'static str,
    },
    /// The rigid-body model's time step does not resolve the spin at release.
    #[error(
        "`--dt` = {} s is too coarse for the rigid-body model: it gives {} steps per revolution at the release spin of {} Hz, and the model needs at least {}: use --dt {} s or less",
        fmt_num(*dt_s),
        short_of(*steps_per_revolution, *min_steps),
        fmt_num(*spin_hz),
        fmt_num(*min_steps),
        fmt_num(*max_dt_s)
    )]
    SpinNotResolved {
        /// Δt (s).
        dt_s: f64,
        /// The spin at release (Hz).
        spin_hz: f64,
        /// 1/(f Δt).
        steps_per_revolution: f64,
        /// The least steps per revolution accepted.
        min_steps: f64,
        /// The largest Δt accepted at this spin, 1/(40 f) rounded down to three digits (s).
        max_dt_s: f64,
    },
    /// The flight blew up.
    #[error(
        "the flight diverged at step {step} (t = {t_s:.3} s): {cause}. The time step is too large for these loads: {}",
        advice.text()
    )]
    Diverged {
        /// The step that failed (1 = the first step).
        step: usize,
        /// Its time (s).
        t_s: f64,
        /// What gave it away.
        cause: DivergenceCause,
        /// What to change, for the model that diverged.
        advice: Remedy,
    },
}

/// What to change when a flight diverges: it depends on the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Remedy {
    /// Hess's model: a smaller Δt or the fine preset.
    HessStep,
    /// The rigid-body model: a smaller Δt.
    RigidStep,
}

impl Remedy {
    /// The advice in words.
    pub fn text(self) -> &'static str {
        match self {
            Remedy::HessStep => "use a smaller --dt, or --preset fine",
            Remedy::RigidStep => "use a smaller --dt (the rigid-body model's default is 1e-4 s)",
        }
    }
}

/// What showed that a flight diverged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DivergenceCause {
    /// The state went NaN or infinite.
    NonFinite,
    /// The energy per unit mass grew past its bound.
    EnergyGrew {
        /// ½|V|² + g·Z + ½·Rg²·ω² now (J/kg).
        energy_j_kg: f64,
        /// The bound (J/kg).
        bound_j_kg: f64,
        /// Speed now (m/s).
        speed_m_s: f64,
        /// Spin now (Hz).
        spin_hz: f64,
    },
}

impl std::fmt::Display for DivergenceCause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DivergenceCause::NonFinite => {
                write!(f, "the state became non-finite (NaN or infinite)")
            }
            DivergenceCause::EnergyGrew {
                energy_j_kg,
                bound_j_kg,
                speed_m_s,
                spin_hz,
            } => write!(
                f,
                "speed {speed_m_s:.3e} m/s and spin {spin_hz:.3e} Hz carry {energy_j_kg:.3e} J/kg, more than the {bound_j_kg:.0} J/kg the throw and the wind could ever give"
            ),
        }
    }
}

/// Flies throws of one boomerang with one set of simulation settings.
#[derive(Clone)]
pub struct Simulator {
    config: SimConfig,
    mass: MassProperties,
    table: PhaseTable,
    body: Body,
    body_table: BodyTable,
    rigid_body: RigidBody,
    elements: usize,
}

impl std::fmt::Debug for Simulator {
    /// The settings and the body in brief: the phase table is too large to print.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulator")
            .field("config", &self.config)
            .field("mass", &self.mass)
            .field("elements", &self.elements)
            .finish_non_exhaustive()
    }
}

/// Where a flight's samples go: all of them, or only into the summary.
pub(super) trait Recorder {
    /// Whether the samples must carry every reported angle. The summary reads only the stand-up
    /// angle of its samples, so summary-only flights skip direction, elevation and incidence.
    const ANGLES: bool;
    fn push(&mut self, sample: Sample);
}

impl Recorder for Vec<Sample> {
    const ANGLES: bool = true;
    fn push(&mut self, sample: Sample) {
        Vec::push(self, sample);
    }
}

impl Recorder for super::summary::SummaryBuilder {
    const ANGLES: bool = false;
    fn push(&mut self, sample: Sample) {
        self.add(&sample);
    }
}

/// `steps` (short of `min`) written with enough decimals that it reads as short of `min`: 39.99
/// rather than a `40.0` "needing at least 40".
pub fn short_of(steps: f64, min: f64) -> String {
    for decimals in 1..=9 {
        let text = format!("{steps:.decimals$}");
        if text.parse::<f64>().is_ok_and(|v| v < min) {
            return text;
        }
    }
    format!("just under {}", fmt_num(min))
}

impl Simulator {
    /// The most time steps one flight may take (15 s at Δt = 5e-5 s).
    pub const MAX_STEPS: usize = 300_000;
    /// The most element × spin-phase entries in the phase table (about 100 MB).
    pub const MAX_TABLE_ENTRIES: usize = 250_000;
    /// The most element-load evaluations in one flight (about two seconds on one core).
    pub const MAX_LOAD_EVALUATIONS: f64 = 2e8;
    /// What one rigid-body element-load evaluation costs, in Hess's phase-table evaluations:
    /// measured 30 ns against 9 ns (a 2,006-element design, one core), so that the bound above
    /// stands for the same two seconds in both models.
    pub const RIGID_EVALUATION_COST: f64 = 3.3;

    /// Validates `config` and the body, bounds the work, and builds the spin-phase table.
    pub fn new(boomerang: &Boomerang, config: &SimConfig) -> Result<Simulator, SimError> {
        config.validate().map_err(SimError::Setting)?;
        if let Some(reason) = boomerang.mass.implausible() {
            return Err(SimError::Body {
                design: boomerang.name.clone(),
                reason,
            });
        }
        let steps = (config.t_max_s / config.dt_s * (1.0 - 1e-12)).ceil();
        if steps > Self::MAX_STEPS as f64 {
            return Err(SimError::TooManySteps {
                steps,
                max: Self::MAX_STEPS,
                dt_s: config.dt_s,
                t_max_s: config.t_max_s,
                min_dt_s: config.t_max_s / Self::MAX_STEPS as f64,
            });
        }
        let elements = boomerang.elements.len();
        // The rigid-body model has no phase table: every load evaluation is one pass over the
        // elements.
        let phases = match config.model {
            Model::Hess => config.phases,
            Model::Rigid => 1,
        };
        let entries = elements.saturating_mul(phases);
        if entries > Self::MAX_TABLE_ENTRIES {
            return Err(SimError::TableTooLarge {
                elements,
                phases: config.phases,
                entries,
                max: Self::MAX_TABLE_ENTRIES,
            });
        }
        let refreshes = match (config.model, config.integrator) {
            (Model::Hess, Integrator::Euler) => (steps / config.refresh as f64).ceil(),
            (Model::Hess, Integrator::Rk4) | (Model::Rigid, _) => 4.0 * steps,
        };
        let (cost, breakdown, advice) = match (config.model, config.integrator) {
            (Model::Hess, Integrator::Euler) => (
                1.0,
                format!("{elements} elements × --phases {phases} × {refreshes} load refreshes"),
                "use fewer --phases, a larger --refresh, a larger --dt or a shorter --t-max",
            ),
            (Model::Hess, Integrator::Rk4) => (
                1.0,
                format!("{elements} elements × --phases {phases} × {refreshes} RK4 stages"),
                "use fewer --phases, a larger --dt or a shorter --t-max (RK4 evaluates the loads at every stage: --refresh does not change it)",
            ),
            (Model::Rigid, _) => (
                Self::RIGID_EVALUATION_COST,
                format!(
                    "{elements} elements × {refreshes} RK4 stages, each rigid-body evaluation counted {} times",
                    Self::RIGID_EVALUATION_COST
                ),
                "use a larger --dt, a shorter --t-max or a design with fewer elements",
            ),
        };
        let evaluations = refreshes * entries as f64 * cost;
        if evaluations > Self::MAX_LOAD_EVALUATIONS {
            return Err(SimError::TooMuchWork {
                evaluations,
                elements,
                phases,
                refreshes,
                max: Self::MAX_LOAD_EVALUATIONS,
                breakdown,
                advice,
            });
        }
        Ok(Simulator {
            config: *config,
            mass: boomerang.mass,
            table: PhaseTable::new(boomerang, phases),
            body: Body {
                mass_kg: boomerang.mass.mass_kg,
                i3_kg_m2: boomerang.mass.i3_kg_m2,
                gravity_m_s2: config.gravity_m_s2,
            },
            body_table: BodyTable::new(boomerang),
            rigid_body: rigid::rigid_body(boomerang, config.gravity_m_s2),
            elements,
        })
    }

    /// The settings it flies with.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The boomerang's mass properties.
    pub fn mass(&self) -> &MassProperties {
        &self.mass
    }

    /// How many foil elements the boomerang has.
    pub fn elements(&self) -> usize {
        self.elements
    }

    /// Validates `throw` and flies it, keeping one sample at release and one after every step.
    ///
    /// With the rigid-body model, one sample at release, at every 0.01 s and at the stop; a Δt
    /// with fewer than 40 steps per revolution at the throw's spin is refused.
    pub fn fly(&self, throw: &Throw) -> Result<Flight, SimError> {
        self.check_throw(throw)?;
        let interval = match self.config.model {
            Model::Hess => self.config.dt_s,
            Model::Rigid => rigid::SAMPLE_INTERVAL_S.max(self.config.dt_s),
        };
        let capacity = (self.config.t_max_s / interval).ceil() as usize + 2;
        let mut samples = Vec::with_capacity(capacity.min(Self::MAX_STEPS + 2));
        let stop = self.integrate(throw, &mut samples)?;
        let summary = FlightSummary::new(&self.mass, throw, &samples, stop, &self.config);
        Ok(Flight {
            samples,
            stop,
            summary,
            model: self.config.model,
        })
    }

    /// Validates `throw` and flies it, keeping only the summary: the same numbers as
    /// `fly(throw)?.summary`, without the time series.
    pub fn fly_summary(&self, throw: &Throw) -> Result<FlightSummary, SimError> {
        self.check_throw(throw)?;
        let mut builder = super::summary::SummaryBuilder::default();
        let stop = self.integrate(throw, &mut builder)?;
        Ok(builder.finish(&self.mass, throw, stop, &self.config))
    }

    /// Validates `throw`, and for the rigid-body model that the step resolves its spin.
    fn check_throw(&self, throw: &Throw) -> Result<(), SimError> {
        throw.validate().map_err(SimError::Throw)?;
        if self.config.model == Model::Rigid {
            rigid::check_time_step(throw, self.config.dt_s)?;
        }
        Ok(())
    }

    /// The energy per unit mass past which a flight of `throw` has diverged (J/kg).
    fn energy_bound_j_kg(&self, state: &State, throw: &Throw) -> f64 {
        let g = self.config.gravity_m_s2;
        let rg = self.mass.radius_of_gyration_m;
        let v = state.speed_m_s() + throw.wind_m_s;
        let budget = 0.5 * v * v
            + g * state.position.z
            + 0.5 * rg * rg * state.spin_rad_s * state.spin_rad_s;
        // Four times the budget, plus the energy of 10 m/s for slow throws in calm air.
        4.0 * budget + 50.0
    }

    fn energy_j_kg(&self, state: &State) -> f64 {
        let rg = self.mass.radius_of_gyration_m;
        0.5 * state.velocity.norm_squared()
            + self.config.gravity_m_s2 * state.position.z
            + 0.5 * rg * rg * state.spin_rad_s * state.spin_rad_s
    }

    /// Flies `throw` with the configured model, handing the samples to `out`.
    fn integrate<R: Recorder>(&self, throw: &Throw, out: &mut R) -> Result<StopReason, SimError> {
        match self.config.model {
            Model::Hess => self.integrate_hess(throw, out),
            Model::Rigid => {
                let bound = self.energy_bound_j_kg(&initial_state(throw), throw);
                let model = RigidModel::new(
                    &self.body_table,
                    self.rigid_body,
                    throw.wind_velocity(),
                    self.config.air_density_kg_m3,
                );
                rigid::integrate(&model, throw, &self.config, bound, out)
            }
        }
    }

    /// Hess's integration loop (PHYSICS.md section 5): steps from release to a stop, handing
    /// every sample to `out`.
    fn integrate_hess<R: Recorder>(
        &self,
        throw: &Throw,
        out: &mut R,
    ) -> Result<StopReason, SimError> {
        let config = &self.config;
        let wind = throw.wind_velocity();
        let loads_of = |state: &State, frame: &FlightFrame| -> Loads {
            self.table.loads(&Flow {
                velocity: frame.to_flight(&state.velocity),
                wind: frame.to_flight(&wind),
                spin_rad_s: state.spin_rad_s,
                air_density_kg_m3: config.air_density_kg_m3,
            })
        };

        let mut state = initial_state(throw);
        let bound = self.energy_bound_j_kg(&state, throw);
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
        let stop = loop {
            let next = match config.integrator {
                Integrator::Euler => {
                    if step.is_multiple_of(refresh) {
                        held = loads_of(&state, &frame);
                    }
                    state.advanced(&derivative(&state, &frame, &held, &self.body), config.dt_s)
                }
                Integrator::Rk4 => {
                    let x0 = frame.x;
                    let f = |s: &State| {
                        let fr = FlightFrame::new(s, Some(x0));
                        derivative(s, &fr, &loads_of(s, &fr), &self.body)
                    };
                    rk4_step(&state, config.dt_s, f)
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
            if !next.is_finite() {
                return Err(diverged(DivergenceCause::NonFinite));
            }
            let energy = self.energy_j_kg(&next);
            if energy > bound {
                return Err(diverged(DivergenceCause::EnergyGrew {
                    energy_j_kg: energy,
                    bound_j_kg: bound,
                    speed_m_s: next.speed_m_s(),
                    spin_hz: rad_s_to_hz(next.spin_rad_s),
                }));
            }
            let next_frame = FlightFrame::new(&next, Some(frame.x));
            let sample = sample_of(t_s, &next, &next_frame, Some(prev.direction_deg));
            if !sample_is_finite(&sample) {
                return Err(diverged(DivergenceCause::NonFinite));
            }
            // Where in this step the COM reached the ground, and where the spin crossed 1 Hz:
            // the flight stops at whichever came first, never at the step's overshoot.
            let landing = (next.position.z <= 0.0).then(|| {
                let z0 = prev.position_m[2];
                if z0 > sample.position_m[2] {
                    z0 / (z0 - sample.position_m[2])
                } else {
                    1.0
                }
            });
            let spin_out = (next.spin_rad_s <= MIN_SPIN_RAD_S).then(|| {
                let (w0, w1) = (state.spin_rad_s, next.spin_rad_s);
                if w0 > w1 {
                    (w0 - MIN_SPIN_RAD_S) / (w0 - w1)
                } else {
                    1.0
                }
            });
            match (landing, spin_out) {
                (Some(l), Some(w)) if w < l => {
                    out.push(spin_stop(&prev, &sample, w));
                    break StopReason::SpinTooLow;
                }
                (Some(l), _) => {
                    let mut landed = prev.lerp(&sample, l.clamp(0.0, 1.0));
                    landed.position_m[2] = 0.0;
                    out.push(landed);
                    break StopReason::Landed;
                }
                (None, Some(w)) => {
                    out.push(spin_stop(&prev, &sample, w));
                    break StopReason::SpinTooLow;
                }
                (None, None) => {}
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
        Ok(stop)
    }
}

/// The last sample of a flight whose spin crossed 1 Hz a fraction `w` of the way from `prev` to
/// `next`: interpolated there, with the spin exactly 1 Hz.
pub(super) fn spin_stop(prev: &Sample, next: &Sample, w: f64) -> Sample {
    let mut last = prev.lerp(next, w.clamp(0.0, 1.0));
    last.spin_hz = rad_s_to_hz(MIN_SPIN_RAD_S);
    last
}

pub(super) fn sample_is_finite(s: &Sample) -> bool {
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
