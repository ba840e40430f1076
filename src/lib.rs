//! boomsim: a boomerang flight simulator.
//!
//! The pipeline: a [`design`] (foil elements in named arms, from a TOML file or built in) is
//! validated and placed in its principal-axis body frame with its mass properties; [`aero`]
//! sums the lift and drag of every element over one spin revolution into a force and a torque in
//! Hess's flight frame; [`dynamics`] turns them into the time derivative of the state with Hess's
//! gyroscopic equations — or, with [`sim::Model::Rigid`], the loads at the instant drive a rigid
//! body with its full inertia (PHYSICS.md section 10); [`sim`] integrates from a [`throw`]'s
//! initial state to a stop and
//! reports the flight, its summary and whether it came back ([`sim::Return`]). [`sim::Simulator`]
//! is the one entry point: it validates the settings once, bounds the work, and flies any number
//! of throws. A [`scenario::Scenario`] bundles a design, a throw and the settings for the command
//! line and the terminal UI. [`render`] draws figures of a flight into images, and [`tui`] is the
//! terminal UI. The physics modules (`throw`, `design`, `aero`, `dynamics`, `sim`) do no I/O; the
//! model is specified in `docs/PHYSICS.md`.
//!
//! ```
//! use boomsim::design::Design;
//! use boomsim::sim::{SimConfig, Simulator};
//!
//! let design = Design::builtin("classic2d").expect("a built-in design");
//! let throw = design.throw.expect("its sample throw");
//! let simulator = Simulator::new(&design.boomerang(), &SimConfig::default())?;
//! let flight = simulator.fly(&throw)?;
//! println!(
//!     "range {:.1} m, {}",
//!     flight.summary.range_m,
//!     flight.summary.outcome.describe()
//! );
//! assert!(flight.summary.range_m > 15.0);
//! # Ok::<(), boomsim::sim::SimError>(())
//! ```

pub mod aero;
pub mod cli;
pub mod design;
pub mod dynamics;
pub mod files;
pub mod input;
pub mod present;
pub mod render;
pub mod scenario;
pub mod sim;
pub mod theme;
pub mod throw;
pub mod tui;
pub mod units;
