//! boomsim: a boomerang flight simulator.
//!
//! The pipeline: a [`design`] (foil elements in named arms, from a TOML file or built in) is
//! validated and placed in its principal-axis body frame with its mass properties; [`aero`]
//! sums the lift and drag of every element over one spin revolution into a force and a torque in
//! Hess's flight frame; [`dynamics`] turns them into the time derivative of the state with Hess's
//! gyroscopic equations; [`sim`] integrates from the [`sim::throw`]'s initial state to a stop and
//! reports the flight. [`render`] draws figures of a flight into images, and [`tui`] is the terminal
//! UI. The physics modules (`design`, `aero`, `dynamics`, `sim`) do no I/O; the model is
//! specified in `docs/PHYSICS.md`.

pub mod aero;
pub mod cli;
pub mod design;
pub mod dynamics;
pub mod files;
pub mod input;
pub mod render;
pub mod sim;
pub mod theme;
pub mod tui;
pub mod units;
