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
//! of throws; [`study`] flies many through it (competition events, two models compared, catch
//! maps and scatters, `solve`'s searches). A [`scenario::Scenario`] bundles a design, a throw and the settings for the command
//! line and the terminal UI. [`present`] turns the library's numbers and kinds into the words a
//! person reads, once for all of them; [`render`] draws figures of a flight into images, and
//! [`tui`] is the terminal UI. The physics modules (`throw`, `design`, `aero`, `dynamics`, `sim`,
//! `study`) do no I/O; the model is specified in `docs/PHYSICS.md`.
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
//!     boomsim::present::return_words(&flight.summary.outcome)
//! );
//! assert!(flight.summary.range_m > 15.0);
//! # Ok::<(), boomsim::sim::SimError>(())
//! ```

/// Aerodynamic loads: each foil element's lift and drag, averaged over a spin revolution.
pub mod aero;
/// The command line: flags and files into a validated scenario, one file a command.
#[cfg(feature = "cli")]
pub mod cli;
/// Boomerang designs: foil elements or plan forms, materials, weights, mass properties, tuning.
pub mod design;
/// The equations of motion: state and frames, Hess's gyroscopic model, the rigid body.
pub mod dynamics;
/// File I/O at the application edge: safe reads of designs and throws, atomic writes of outputs.
#[cfg(feature = "files")]
pub mod files;
/// Input errors and value ranges shared by design and throw files, flags and sliders.
pub mod input;
/// The words a person reads (returns, stops, summaries, verdicts, re-fly commands), written once.
pub mod present;
/// Figures of a flight and of batches (maps, scatters, plans), drawn as vectors and rasterised.
#[cfg(feature = "render")]
pub mod render;
/// A scenario: one flight's design, throw and settings, shared by CLI, UI and searches.
pub mod scenario;
/// The flight: integration, stops, samples, summary, the settings' registry.
pub mod sim;
/// The studies of many flights: events, compare, maps and scatters, solve and design search.
pub mod study;
/// The one colour theme shared by the figures and the terminal UI.
pub mod theme;
/// The throw: what the thrower chooses at release, its file, ranges and parameter registry.
pub mod throw;
/// The terminal UI: tune a throw and a boomerang and watch the flight change, over SSH.
#[cfg(feature = "tui")]
pub mod tui;
/// Unit conversions and how numbers are written, at the file and screen boundary (inside: SI).
pub mod units;
