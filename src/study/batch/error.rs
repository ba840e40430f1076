//! Why a batch could not be set up, or did not finish ([`BatchError`]).

use crate::sim::SimError;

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
    /// [`Control::cancel`](crate::study::batch::Control::cancel) was set.
    #[error("interrupted after {done} of {total} flights")]
    Cancelled {
        /// Flights finished.
        done: usize,
        /// Flights planned.
        total: usize,
    },
}
