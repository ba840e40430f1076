//! The rigid-body flight (PHYSICS.md section 10): the throw's initial attitude, classic RK4 at a
//! fixed Δt that resolves the spin (`--dt`), or by default an adaptive step that agrees with it
//! ([`adaptive`]), samples every 0.01 s, and the stops, samples and summary Hess's flight uses
//! (sections 5, 7 and 8), so that the two models' flights compare one to one. With the arm wake's
//! inflow (section 11) the signed inflow ν is one more state, with Pitt & Peters's apparent-mass
//! lag, integrated with the others ([`RigidWakeModel`]).

pub mod adaptive;
mod fixed;
mod model;
mod state;
mod step;
mod tolerance;

pub use super::config::DEFAULT_RIGID_DT_S as DEFAULT_DT_S;
pub(super) use fixed::integrate;
pub use model::{
    MIN_STEPS_PER_REVOLUTION, RigidModel, RigidWakeModel, check_time_step, initial_state,
    rigid_body,
};
pub use state::RigidFlightState;
pub use step::SAMPLE_INTERVAL_S;
