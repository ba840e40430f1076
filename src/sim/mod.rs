//! The flight: throw → initial state, the integration loop with its presets, the stop
//! conditions, and the time series and summary a flight reports (PHYSICS.md sections 5–8).
//!
//! The default integrator is PHYSICS.md's explicit Euler with loads refreshed every `refresh`
//! steps and held constant in flight-frame components between refreshes. RK4 (loads at every
//! stage) is an option, never a silent change of the default results.
//!
//! The arm wake (PHYSICS.md section 11, [`Inflow::Momentum`](crate::sim::Inflow::Momentum)) is a model setting of both models,
//! off by default: without it every result is bit for bit that of sections 3–10.
//!
//! The rooms run one way: [`Simulator`](crate::sim::Simulator) → the models' loops (`hess`,
//! [`rigid`](crate::sim::rigid)) → `stop` (how a flight ends, shared by both), `record` (where
//! samples go) and `error` ([`SimError`](crate::sim::SimError)) → `sample`, `release`,
//! `settings` (the model settings' registry, [`SETTINGS`](crate::sim::SETTINGS), and the check
//! made from it) and `config` (what a flight is flown with). This file is the face: `mod` lines and `pub use`.

mod config;
mod error;
mod flight;
mod hess;
pub mod integrate;
mod outcome;
mod record;
mod release;
pub mod rigid;
mod sample;
mod settings;
mod simulator;
mod stop;
pub mod summary;

pub use crate::throw::{Hand, Throw, ThrowParam};
pub use config::{
    Choice, Choices, DEFAULT_AIR_DENSITY_KG_M3, DEFAULT_T_MAX_S, Inflow, Integrator, Model, Preset,
    RigidStep, STANDARD_GRAVITY_M_S2, SimConfig,
};
pub use error::short_of;
pub use error::{DivergenceCause, Remedy, SimError};
pub use flight::Flight;
pub use hess::InflowSolve;
pub use outcome::{Catch, DEFAULT_MIN_RANGE_M, RETURN_SHARE_OF_RANGE, Return};
pub use record::{SampleBand, Span, StepCount};
pub use release::{initial_state, release_direction};
pub use sample::Sample;
pub use settings::{
    CrossCheck, Place, ReflyFlag, SETTINGS, SentencePart, Setting, SettingInfo, SettingKind,
    SettingValue, settings_in_order,
};
pub use simulator::{FlightWork, Simulator, check_command_work};
pub use stop::{MIN_SPEED_M_S, MIN_SPIN_RAD_S, StopReason};
pub use summary::FlightSummary;
