//! The jobs out, one slot per kind ([`Slot`]): at most one job of each kind is out at a time,
//! and a newer one supersedes it. A job's result is taken only from the slot its kind names and
//! only while that slot still holds the job's id ([`Slots::take`]); a result of a job left
//! behind finds its slot empty or holding a newer id, and is dropped. Each slot keeps what its
//! job was handed out for ([`Awaited`]): the state a flight or a share is of, where a search
//! started, what a map is of and how far it has got.

use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use crate::design::Adjustments;
use crate::throw::Throw;

use super::super::catch_map::MapKey;
use super::state::State;

/// The kinds of job the screen has out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Slot {
    /// The flight on screen.
    Main,
    /// The one-step preview of the selected slider.
    Preview,
    /// The search (`f`).
    Search,
    /// The Map tab's catch map.
    Map,
    /// The flight box's share of returning throws.
    Forgiveness,
}

/// What a job out was handed out for.
#[derive(Debug, Clone)]
pub enum Awaited {
    /// The flight of this state.
    Main(State),
    /// The preview (its key travels with the job).
    Preview,
    /// A search, and the throw and the tuning it started from.
    Search {
        /// The throw on screen when it started.
        throw: Throw,
        /// The tuning on screen when it started.
        tuning: Adjustments,
    },
    /// A catch map: what it is of, and its cells flown so far of how many.
    Map {
        /// What it is a map of.
        key: MapKey,
        /// The cells flown so far (the batch counts them).
        done: Arc<AtomicUsize>,
        /// The cells it flies.
        total: usize,
    },
    /// The share of returning throws of this state.
    Forgiveness(State),
}

/// A job out: its id, its stop flag (if it can be stopped) and what it is for.
#[derive(Debug, Clone)]
pub struct Out {
    /// The job's id.
    pub id: u64,
    /// Set to stop it early.
    pub cancel: Option<Arc<AtomicBool>>,
    /// What it was handed out for.
    pub awaited: Awaited,
}

/// The jobs out, by kind, and the ids handed out so far.
#[derive(Debug, Clone, Default)]
pub struct Slots {
    out: BTreeMap<Slot, Out>,
    last_id: u64,
}

impl Slots {
    /// A new job id (each one handed out once).
    pub fn new_id(&mut self) -> u64 {
        self.last_id += 1;
        self.last_id
    }

    /// Puts the job `id` in `slot` (any job there before is left behind, not stopped).
    pub fn put(&mut self, slot: Slot, id: u64, cancel: Option<Arc<AtomicBool>>, awaited: Awaited) {
        self.out.insert(
            slot,
            Out {
                id,
                cancel,
                awaited,
            },
        );
    }

    /// Whether a job of `slot`'s kind is out.
    pub fn is_out(&self, slot: Slot) -> bool {
        self.out.contains_key(&slot)
    }

    /// The job out in `slot`, if any.
    pub fn get(&self, slot: Slot) -> Option<&Out> {
        self.out.get(&slot)
    }

    /// Takes the job out in `slot` if it is the job `id` (its result is wanted); otherwise
    /// leaves the slot as it is and gives `None` (the result is of a job left behind).
    pub fn take(&mut self, slot: Slot, id: u64) -> Option<Out> {
        if self.out.get(&slot)?.id != id {
            return None;
        }
        self.out.remove(&slot)
    }

    /// Forgets the job out in `slot` (its result will be dropped); it is not stopped.
    pub fn forget(&mut self, slot: Slot) {
        self.out.remove(&slot);
    }

    /// Stops the job out in `slot` and forgets it.
    pub fn stop(&mut self, slot: Slot) {
        if let Some(out) = self.out.remove(&slot)
            && let Some(cancel) = out.cancel
        {
            cancel.store(true, Ordering::Relaxed);
        }
    }
}
