//! The equations of motion: the flight state, Hess's flight frame and the reported angles
//! (PHYSICS.md sections 1 and 7), shared by both models, and each model's state derivative —
//! [`hess`](crate::dynamics::hess) (section 4) and [`rigid`](crate::dynamics::rigid) (section 10). As in nyx, a model gives the derivative of
//! its state and nothing else; the integrators ([`crate::sim::integrate`]) advance any state
//! that is [`Integrable`](crate::dynamics::Integrable), whatever the model.
//!
//! This file is the face: `mod` lines and `pub use`. The rooms run one way: `hess` and `rigid`
//! → `frame` → `state`, and `equations` (the two traits) below them all.

mod equations;
mod frame;
pub mod hess;
pub mod rigid;
mod state;

pub use equations::{Dynamics, Integrable};
pub use frame::{Angles, FlightFrame, incidence_rad};
pub use hess::{Body, Derivative, derivative};
pub use state::State;
