//! What the sliders are on (the tab, [`Panel`]) and the part of the model that undo and redo
//! restore and a flight depends on ([`State`]).

use crate::design::Adjustments;
use crate::sim::SimConfig;
use crate::throw::Throw;

/// Which panel the sliders show.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// The eight throw parameters.
    Throw,
    /// The per-arm field adjustments.
    Tuning,
    /// The catch map around the throw (the throw sliders beside it).
    Map,
}

/// The part of the model that undo and redo restore, and that a flight depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// The throw.
    pub throw: Throw,
    /// The tuning.
    pub tuning: Adjustments,
    /// The simulation settings.
    pub config: SimConfig,
}
