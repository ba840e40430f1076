//! Batches of flights: a **return map** over two parameters, a thrower's **scatter** of throws
//! around one throw, and **forgiveness** (the share of scattered throws that come back). This is
//! the library part: no files, no printing, no terminal.
//!
//! **How the rooms fit.** [`axes`] is one axis of a map (a registry [`Param`](crate::design::Param)
//! swept over evenly spaced values); [`scatter`] draws a thrower's throws around one throw, flies
//! them and counts what comes back; [`map`] flies a grid of cells over two axes, and for
//! `forgiveness` a scatter around every cell. What all three share has its own rooms below them:
//! `limits` (defaults and sizes), `error` ([`BatchError`]) and `control` ([`Control`], the
//! stop/progress signals). Data flows one way: `map` → `axes`, `scatter`; all → `limits`,
//! `error`, `control`. This file is the face: `mod` lines and `pub use`.
//!
//! **Reproducible in parallel.** Flights run on rayon's pool, each independent of the others, and
//! are collected in index order; every count and sum is taken afterwards, sequentially, in that
//! order. So a map or a scatter gives the same numbers, bit for bit, whatever the thread count.
//!
//! **Seeded draws.** A scatter's throws are drawn in order from the seed, a chunk at a time: for throw `k`, eight
//! standard normal numbers (one per [`ThrowParam`](crate::throw::ThrowParam), in [`ThrowParam::ALL`](crate::throw::ThrowParam::ALL) order, whether or not
//! that parameter scatters) from a ChaCha8 stream, turned normal by Box–Muller with the pure-Rust
//! `libm` functions. So the same seed gives the same throws on every machine, and changing one
//! parameter's spread moves only that parameter. A drawn value outside the parameter's limits is
//! brought back inside them (the angle to the wind wraps round; the others are clamped).
//!
//! **What comes back.** A throw *comes back* when it is caught within [`Forgiveness::within_m`]
//! of the thrower (default [`DEFAULT_WITHIN_M`]): a catch by the definition of
//! [`Return`](crate::sim::Return), near enough to take without running. A map cell's `forgiveness` is
//! that share for K throws scattered around the cell's throw (the same K offsets for every cell,
//! so neighbouring cells differ only by their throw).
//!
//! **Stopping.** Every flight first looks at [`Control::cancel`]; once it is set the batch ends
//! with [`BatchError::Cancelled`] and returns nothing partial. The `done` counter of [`Control`]
//! counts finished flights, for a progress display.

pub mod axes;
mod control;
mod error;
mod limits;
pub mod map;
pub mod scatter;

pub use axes::Axis;
pub use control::Control;
pub use error::BatchError;
pub use limits::{
    DEFAULT_FORGIVENESS_THROWS, DEFAULT_SCATTER_THROWS, DEFAULT_SEED, DEFAULT_WITHIN_M,
    MAX_AXIS_COUNT, MAX_CELLS, MAX_FLIGHTS,
};
pub use map::{CellFlight, MapCell, MapSpec, MapValue, ReturnMap, Shard, compute_map};
pub use scatter::{
    Draws, Forgiveness, LandingSpread, MAX_KEPT_THROWS, SCATTER_CHUNK, Scatter, ScatterStats,
    ScatterTally, ScatterThrow, Share, Spread, comes_back, fly_scatter, fly_scatter_chunks,
    forgiveness, landing_spread, normal_draws,
};
