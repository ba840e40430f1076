//! A batch's defaults and the limits on its size (cells, flights, values along an axis).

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
