//! A [`Scenario`](crate::scenario::Scenario): the design, the throw and the simulation settings of one flight, with where
//! the design came from — what the command line, the terminal UI and the searches share. It is
//! built by the caller (the CLI reads files and flags into one); this module does no I/O.

use crate::design::{Boomerang, Design};
use crate::sim::{Flight, SimConfig, SimError, Simulator};
use crate::throw::Throw;

/// A validated design, throw and simulation settings, with where the design came from.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The design.
    pub design: Design,
    /// Its path or built-in name, as the user gave it.
    pub design_source: String,
    /// The throw.
    pub throw: Throw,
    /// The simulation settings.
    pub config: SimConfig,
}

impl Scenario {
    /// The design's aligned body, ready to fly.
    pub fn boomerang(&self) -> Boomerang {
        self.design.boomerang()
    }

    /// A simulator for this design and these settings.
    pub fn simulator(&self) -> Result<Simulator, SimError> {
        Simulator::new(&self.boomerang(), &self.config)
    }

    /// Flies the scenario's throw.
    pub fn fly(&self) -> Result<Flight, SimError> {
        self.simulator()?.fly(&self.throw)
    }
}
