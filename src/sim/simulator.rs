//! [`Simulator`]: the one entry point for flying throws. It validates the simulation settings and
//! the body once, bounds the work a flight may take, builds the spin-phase table once, and then
//! flies any number of throws — keeping the whole time series ([`Simulator::fly`]; with the range
//! between samples, [`Simulator::fly_banded`]) or only the summary ([`Simulator::fly_summary`],
//! for searches and batches).
//!
//! **Bounds.** Every flight it accepts finishes in bounded time and memory; anything larger is
//! refused up front, naming the limit and the settings that exceed it:
//! * at most [`Simulator::MAX_STEPS`] time steps (t_max / Δt);
//! * at most [`Simulator::MAX_TABLE_ENTRIES`] element × spin-phase entries in the phase table
//!   (its memory);
//! * at most [`Simulator::MAX_LOAD_EVALUATIONS`] element-load evaluations in one flight (its
//!   time: elements × phases × load refreshes, four a step for RK4);
//! * and a whole command (a scatter, a map, a search) at most
//!   [`Simulator::MAX_COMMAND_EVALUATIONS`] in all its flights
//!   ([`Simulator::check_command_work`]).
//!
//! All of them count from one estimate of a flight's cost, [`Simulator::flight_work`].
//!
//! **Divergence.** A flight whose state goes non-finite, or whose mechanical energy per unit mass
//! (½|V|² + g·Z + ½·Rg²·ω², translational, potential and spin) grows past four times what the
//! throw could ever give it (its own energy with the release speed raised by the wind, plus a
//! margin), has diverged: the step was too large for the loads. That is an error
//! ([`SimError::Diverged`]) naming the step and what to change, never a result. Air can feed a
//! boomerang energy only through the wind, and then only up to about the wind's own speed, so a
//! real flight stays far inside that bound; a numerical blow-up crosses it within a few steps.
//!
//! The modules run one way: the simulator calls the models' loops (`hess`, [`super::rigid`]),
//! which end a flight through `stop`, hand their samples to a [`Recorder`] (`record`) and fail
//! with [`SimError`] (`error`); neither loop knows the simulator.

use super::config::{Inflow, Integrator, Model, SimConfig};
use super::error::SimError;
use super::flight::Flight;
use super::hess::{HessFlight, InflowSolve};
use super::record::{BandRecorder, Recorder, SampleBand, StepCount, StepCounter};
use super::release::initial_state;
use super::rigid::{self, RigidModel, RigidWakeModel};
use super::sample::Sample;
use super::stop::{StopReason, energy_bound_j_kg};
use super::summary::FlightSummary;
use crate::aero::inflow::MAX_INFLOW_EVALUATIONS;
use crate::aero::{BodyTable, PhaseTable};
use crate::design::{Boomerang, MassProperties};
use crate::dynamics::Body;
use crate::dynamics::rigid::RigidBody;
use crate::throw::Throw;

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
    /// The most element-load evaluations one flight may take.
    flight_evaluations: f64,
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
    /// The most element-load evaluations one command may take across all its flights, at the
    /// most each flight may take (about ten hours of one core): the documented largest scatter,
    /// 100,000,000 throws of a built-in design at the coarse preset (up to 3.2e12), fits; days of
    /// work are refused up front.
    pub const MAX_COMMAND_EVALUATIONS: f64 = 4e12;

    /// Validates `config` and the body, bounds the work, and builds the spin-phase table.
    pub fn new(boomerang: &Boomerang, config: &SimConfig) -> Result<Simulator, SimError> {
        config.validate().map_err(SimError::Setting)?;
        if let Some(reason) = boomerang.mass.implausible() {
            return Err(SimError::Body {
                design: boomerang.name.clone(),
                reason,
            });
        }
        let steps = Self::flight_steps(config);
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
        let work = Self::flight_work(config, elements);
        if work.evaluations > Self::MAX_LOAD_EVALUATIONS {
            return Err(SimError::TooMuchWork {
                evaluations: work.evaluations,
                elements,
                phases,
                refreshes: work.refreshes,
                per_refresh: work.per_refresh,
                max: Self::MAX_LOAD_EVALUATIONS,
                breakdown: work.breakdown,
                advice: work.advice,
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
            flight_evaluations: work.evaluations,
        })
    }

    /// The most time steps one flight may take with `config`: t_max / Δt, rounded up.
    pub fn flight_steps(config: &SimConfig) -> f64 {
        (config.t_max_s / config.dt_s * (1.0 - 1e-12)).ceil()
    }

    /// The most work one flight of `elements` foil elements may take with `config`: the
    /// per-flight cost estimate of each model, in element-load evaluations counted at a
    /// phase-table evaluation's cost, over [`Simulator::flight_steps`]. Every bound on work (one
    /// flight's, a whole command's) is made from this one estimate.
    pub fn flight_work(config: &SimConfig, elements: usize) -> FlightWork {
        let steps = Self::flight_steps(config);
        // The rigid-body model has no phase table: every load evaluation is one pass over the
        // elements.
        let phases = match config.model {
            Model::Hess => config.phases,
            Model::Rigid => 1,
        };
        let refreshes = match (config.model, config.integrator) {
            (Model::Hess, Integrator::Euler) => (steps / config.refresh as f64).ceil(),
            (Model::Hess, Integrator::Rk4) => 4.0 * steps,
            (Model::Rigid, _) => rigid::adaptive::step_bound(config).max_evaluations(),
        };
        // Hess's model with the arm wake may take up to MAX_INFLOW_EVALUATIONS load evaluations
        // a refresh to solve its fixed point; the rigid model's ν is a state (one a stage).
        let per_refresh = match (config.model, config.inflow) {
            (Model::Hess, Inflow::Momentum) => MAX_INFLOW_EVALUATIONS,
            _ => 1,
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
            (Model::Rigid, _) if config.is_rigid_adaptive() => (
                Self::RIGID_EVALUATION_COST,
                format!(
                    "{elements} elements × up to {refreshes} stages of the adaptive step, each rigid-body evaluation counted {} times",
                    Self::RIGID_EVALUATION_COST
                ),
                "use a shorter --t-max or a design with fewer elements",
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
        let entries = elements.saturating_mul(phases);
        FlightWork {
            evaluations: refreshes * per_refresh as f64 * entries as f64 * cost,
            refreshes,
            per_refresh,
            breakdown,
            advice,
        }
    }

    /// The most element-load evaluations one flight may take ([`Simulator::flight_work`]).
    pub fn flight_evaluations(&self) -> f64 {
        self.flight_evaluations
    }

    /// Refuses a command that would fly `flights` flights with this simulator when their work,
    /// at the most each flight may take, exceeds [`Simulator::MAX_COMMAND_EVALUATIONS`].
    /// `count` names the flights as the user asked for them (`--throws 1000000`), `fewer` says
    /// how to ask for fewer.
    pub fn check_command_work(
        &self,
        flights: usize,
        count: &str,
        fewer: &str,
    ) -> Result<(), SimError> {
        check_command_work(
            flights as f64 * self.flight_evaluations,
            flights,
            self.flight_evaluations,
            count,
            fewer,
            &self.config,
        )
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
    /// With the rigid-body model, one sample at release, at every 0.01 s and at the stop; a fixed
    /// Δt with fewer than 40 steps per revolution at the throw's spin is refused.
    pub fn fly(&self, throw: &Throw) -> Result<Flight, SimError> {
        self.check_throw(throw)?;
        let mut samples = Vec::with_capacity(self.sample_capacity());
        let stop = self.integrate(throw, &mut samples)?;
        Ok(self.flight(throw, samples, stop))
    }

    /// [`Simulator::fly`], and the range of the charted quantities over the steps between every
    /// two samples ([`SampleBand`], one per interval): the samples are bit for bit those of
    /// `fly`. Hess's model samples every step, so it has no bands (an empty list).
    pub fn fly_banded(&self, throw: &Throw) -> Result<(Flight, Vec<SampleBand>), SimError> {
        if self.config.model == Model::Hess {
            return Ok((self.fly(throw)?, Vec::new()));
        }
        self.check_throw(throw)?;
        let mut out = BandRecorder::with_capacity(self.sample_capacity());
        let stop = self.integrate(throw, &mut out)?;
        Ok((self.flight(throw, out.samples, stop), out.bands))
    }

    /// How many samples a flight can take.
    fn sample_capacity(&self) -> usize {
        let interval = match self.config.model {
            Model::Hess => self.config.dt_s,
            Model::Rigid => rigid::SAMPLE_INTERVAL_S.max(self.config.dt_s),
        };
        let capacity = (self.config.t_max_s / interval).ceil() as usize + 2;
        capacity.min(Self::MAX_STEPS + 2)
    }

    /// The flight of `throw` from the right-handed flight's `samples`: a left-handed throw is
    /// flown as the right-handed throw with its numbers and mirrored here (Y → −Y,
    /// [`crate::throw::Hand`]); the model never sees the hand.
    fn flight(&self, throw: &Throw, mut samples: Vec<Sample>, stop: StopReason) -> Flight {
        let summary = FlightSummary::new(&self.mass, throw, &samples, stop, &self.config);
        if !throw.hand.is_right() {
            for s in &mut samples {
                *s = s.for_hand(throw.hand);
            }
        }
        Flight {
            samples,
            stop,
            summary: summary.for_hand(throw.hand),
            model: self.config.model,
        }
    }

    /// Validates `throw` and flies it, keeping only the summary: the same numbers as
    /// `fly(throw)?.summary`, without the time series.
    pub fn fly_summary(&self, throw: &Throw) -> Result<FlightSummary, SimError> {
        self.check_throw(throw)?;
        let mut builder = super::summary::SummaryBuilder::default();
        let stop = self.integrate(throw, &mut builder)?;
        Ok(builder
            .finish(&self.mass, throw, stop, &self.config)
            .for_hand(throw.hand))
    }

    /// How many steps the rigid-body model takes to fly `throw` (none for Hess's model, which
    /// steps at its fixed Δt): at a fixed step, the steps to the stop; at the adaptive step, those
    /// taken and those taken again, and the derivative evaluations.
    pub fn step_count(&self, throw: &Throw) -> Result<Option<StepCount>, SimError> {
        if self.config.model == Model::Hess {
            return Ok(None);
        }
        if self.config.is_rigid_adaptive() {
            self.check_throw(throw)?;
            let mut counter = StepCounter::default();
            self.integrate(throw, &mut counter)?;
            return Ok(Some(counter.count));
        }
        let summary = self.fly_summary(throw)?;
        let steps = (summary.flight_time_s / self.config.dt_s * (1.0 - 1e-12)).ceil() as usize;
        Ok(Some(StepCount {
            steps,
            rejected: 0,
            evaluations: 4 * steps,
        }))
    }

    /// Validates `throw`, and for the rigid-body model that the step resolves its spin.
    fn check_throw(&self, throw: &Throw) -> Result<(), SimError> {
        throw.validate().map_err(SimError::Throw)?;
        if self.config.model == Model::Rigid && !self.config.is_rigid_adaptive() {
            rigid::check_time_step(throw, self.config.dt_s)?;
        }
        Ok(())
    }

    /// Flies `throw` with Hess's model and the arm wake's inflow, and returns every load
    /// evaluation's fixed point (time, flow, ν and the evaluations it took): for checking the
    /// fixed point and counting its cost. Empty without inflow or with the rigid model.
    pub fn inflow_solves(&self, throw: &Throw) -> Result<Vec<InflowSolve>, SimError> {
        self.check_throw(throw)?;
        let mut log = Vec::new();
        if self.config.model == Model::Hess {
            let mut builder = super::summary::SummaryBuilder::default();
            self.hess().integrate(throw, &mut builder, Some(&mut log))?;
        }
        Ok(log)
    }

    fn hess(&self) -> HessFlight<'_> {
        HessFlight {
            config: &self.config,
            table: &self.table,
            body: &self.body,
            radius_of_gyration_m: self.mass.radius_of_gyration_m,
            radius_m: self.mass.radius_m,
        }
    }

    /// Flies `throw` with the configured model, handing the samples to `out`.
    fn integrate<R: Recorder>(&self, throw: &Throw, out: &mut R) -> Result<StopReason, SimError> {
        match self.config.model {
            Model::Hess => self.hess().integrate(throw, out, None),
            Model::Rigid => {
                let bound = energy_bound_j_kg(
                    &initial_state(throw),
                    throw,
                    self.config.gravity_m_s2,
                    self.mass.radius_of_gyration_m,
                );
                let model = RigidModel::new(
                    &self.body_table,
                    self.rigid_body,
                    throw.wind_velocity(),
                    self.config.air_density_kg_m3,
                )
                .with_short_chain(self.config.is_rigid_adaptive());
                match self.config.inflow {
                    Inflow::None => {
                        rigid::integrate(&model, &model, throw, &self.config, bound, out)
                    }
                    Inflow::Momentum => {
                        let wake = RigidWakeModel::new(model.clone(), self.mass.radius_m);
                        rigid::integrate(&wake, &model, throw, &self.config, bound, out)
                    }
                }
            }
        }
    }
}

/// The most work one flight may take, and how it is counted ([`Simulator::flight_work`]).
#[derive(Debug, Clone, PartialEq)]
pub struct FlightWork {
    /// Element-load evaluations, counted at a phase-table evaluation's cost.
    pub evaluations: f64,
    /// How many times the loads are computed.
    pub refreshes: f64,
    /// The most load evaluations a refresh may take.
    pub per_refresh: usize,
    /// How the count is made, in words.
    pub breakdown: String,
    /// What to change to make a flight cheaper, for this model and integrator.
    pub advice: &'static str,
}

/// Refuses a command of `flights` flights that would take more than
/// [`Simulator::MAX_COMMAND_EVALUATIONS`] element-load evaluations in all (`evaluations`, the
/// most each flight may take summed; `per_flight` the most one of them takes).
pub fn check_command_work(
    evaluations: f64,
    flights: usize,
    per_flight: f64,
    count: &str,
    fewer: &str,
    config: &SimConfig,
) -> Result<(), SimError> {
    if evaluations <= Simulator::MAX_COMMAND_EVALUATIONS {
        return Ok(());
    }
    let cheaper = Simulator::flight_work(config, 0).advice;
    Err(SimError::CommandTooMuchWork {
        evaluations,
        flights,
        per_flight,
        max: Simulator::MAX_COMMAND_EVALUATIONS,
        count: count.to_string(),
        advice: format!("{fewer}, or make each flight cheaper: {cheaper}"),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::Design;
    use crate::sim::Sample;

    /// Keeps every sample and every step between samples, to check the bands against.
    #[derive(Default)]
    struct EveryStep {
        samples: Vec<Sample>,
        /// Each sample's index into `all`.
        at: Vec<usize>,
        all: Vec<Sample>,
    }

    impl Recorder for EveryStep {
        const ANGLES: bool = true;
        const STEPS: bool = true;
        fn push(&mut self, sample: Sample) {
            self.at.push(self.all.len());
            self.all.push(sample);
            self.samples.push(sample);
        }
        fn step(&mut self, state: &Sample) {
            self.all.push(*state);
        }
    }

    #[test]
    fn bands_are_the_range_of_every_step_between_samples_and_leave_the_samples_alone() {
        // classic2d nods at the spin rate (21 Hz) while sampled at 100 Hz: the steps between
        // samples reach past them, so a band that missed a step would show.
        let design = Design::builtin("classic2d").expect("built in");
        let throw = design.throw.expect("a sample throw");
        let config = SimConfig {
            t_max_s: 0.5,
            ..SimConfig::rigid()
        };
        let sim = Simulator::new(&design.boomerang(), &config).expect("valid");
        let plain = sim.fly(&throw).expect("flies");
        let (banded, bands) = sim.fly_banded(&throw).expect("flies");
        assert_eq!(
            plain, banded,
            "the samples and summary are bit for bit fly's"
        );
        let mut every = EveryStep::default();
        sim.integrate(&throw, &mut every).expect("flies");
        assert_eq!(every.samples, plain.samples);
        assert_eq!(bands.len(), plain.samples.len() - 1);
        let mut wider = 0;
        for (i, band) in bands.iter().enumerate() {
            let steps = &every.all[every.at[i]..=every.at[i + 1]];
            let span = |f: fn(&Sample) -> f64| {
                steps
                    .iter()
                    .map(f)
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                        (lo.min(v), hi.max(v))
                    })
            };
            assert_eq!(band.t_from_s, plain.samples[i].t_s);
            assert_eq!(band.t_to_s, plain.samples[i + 1].t_s);
            for (got, want) in [
                (band.stand_up_deg, span(|s| s.stand_up_deg)),
                (band.incidence_deg, span(|s| s.incidence_deg)),
                (band.spin_hz, span(|s| s.spin_hz)),
            ] {
                assert_eq!((got.min, got.max), want, "interval {i}");
            }
            let ends = [
                plain.samples[i].incidence_deg,
                plain.samples[i + 1].incidence_deg,
            ];
            if band.incidence_deg.max > ends[0].max(ends[1]) + 0.1 {
                wider += 1;
            }
        }
        assert!(
            wider > bands.len() / 4,
            "the steps between samples reach past them in only {wider} of {} intervals",
            bands.len()
        );
        // Hess's model samples every step: nothing between samples.
        let hess = Simulator::new(&design.boomerang(), &SimConfig::default()).expect("valid");
        assert!(hess.fly_banded(&throw).expect("flies").1.is_empty());
    }
}
