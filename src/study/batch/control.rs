//! The stop and progress signals a batch shares with its caller ([`Control`]).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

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
