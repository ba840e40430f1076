//! Batches of flights: a **return map** over two parameters, a thrower's **scatter** of throws
//! around one throw, and **forgiveness** (the share of scattered throws that come back). This is
//! the library part: no files, no printing, no terminal.
//!
//! **How the rooms fit.** [`axes`] is one axis of a map (a registry [`Param`](crate::design::Param)
//! swept over evenly spaced values); [`scatter`] draws a thrower's throws around one throw, flies
//! them and counts what comes back; [`map`] flies a grid of cells over two axes, and for
//! `forgiveness` a scatter around every cell. This file holds what all three share: the limits,
//! the errors and the stop/progress signals. Data flows one way: `map` → `axes`, `scatter` → here.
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

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use super::SimError;

pub mod axes;
pub mod map;
pub mod scatter;

pub use axes::Axis;
pub use map::{CellFlight, MapCell, MapSpec, MapValue, ReturnMap, Shard, compute_map};
pub use scatter::{
    Draws, Forgiveness, LandingSpread, MAX_KEPT_THROWS, SCATTER_CHUNK, Scatter, ScatterStats,
    ScatterTally, ScatterThrow, Share, Spread, comes_back, fly_scatter, fly_scatter_chunks,
    forgiveness, landing_spread, normal_draws,
};

/// Default distance within which a caught throw counts as coming back (m).
pub const DEFAULT_WITHIN_M: f64 = 5.0;
/// Default number of scattered throws per map cell for `forgiveness`.
pub const DEFAULT_FORGIVENESS_THROWS: usize = 50;
/// Default number of throws in a scatter.
pub const DEFAULT_SCATTER_THROWS: usize = 1000;
/// Default seed of the draws.
pub const DEFAULT_SEED: u64 = 1;
/// The most cells a map may have.
pub const MAX_CELLS: usize = 1_000_000;
/// The most flights one batch may fly (cells × (1 + forgiveness throws), or scatter throws).
pub const MAX_FLIGHTS: usize = 100_000_000;
/// The most values along one axis.
pub const MAX_AXIS_COUNT: usize = 1001;

/// Why a batch could not be set up, or did not finish.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BatchError {
    /// An axis or parameter was written wrongly.
    #[error("{0}")]
    Spec(String),
    /// The batch would be too large.
    #[error("{what}: {count} is more than the {max} allowed")]
    TooLarge {
        /// What was counted.
        what: &'static str,
        /// How many.
        count: usize,
        /// The limit.
        max: usize,
    },
    /// The simulation settings or the body were refused.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// [`Control::cancel`] was set.
    #[error("interrupted after {done} of {total} flights")]
    Cancelled {
        /// Flights finished.
        done: usize,
        /// Flights planned.
        total: usize,
    },
}

/// Stop and progress signals shared with the caller.
#[derive(Debug, Default, Clone, Copy)]
pub struct Control<'a> {
    /// Set it to stop the batch (for example from a Ctrl-C handler).
    pub cancel: Option<&'a AtomicBool>,
    /// Incremented after every flight.
    pub done: Option<&'a AtomicUsize>,
}

impl Control<'_> {
    pub(crate) fn cancelled(&self) -> bool {
        self.cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    }

    pub(crate) fn tick(&self) {
        if let Some(d) = self.done {
            d.fetch_add(1, Ordering::Relaxed);
        }
    }

    pub(crate) fn done(&self) -> usize {
        self.done.map_or(0, |d| d.load(Ordering::Relaxed))
    }
}
