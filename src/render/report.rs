//! What the figures are drawn from: one flight of a design ([`FlightReport`]), or one throw
//! flown on two sides ([`CompareReport`]).

use crate::design::Boomerang;
use crate::sim::{Flight, SimConfig, Throw};

/// What the figures show: a design's body and one simulated flight of it.
#[derive(Debug, Clone, Copy)]
pub struct FlightReport<'a> {
    /// The design's name, for headers.
    pub design_name: &'a str,
    /// The boomerang (mass properties, elements in the body frame).
    pub boomerang: &'a Boomerang,
    /// The throw.
    pub throw: &'a Throw,
    /// The simulated flight.
    pub flight: &'a Flight,
    /// The settings it was flown with: the header names the model, the arm wake and the preset
    /// when they are not the defaults ([`crate::present::figure_settings_parts`]).
    pub config: &'a SimConfig,
}

/// One throw flown on two sides, for the compare figure. The sides' labels (in the comparison)
/// name them in the header and the legend; the classic pair (Hess, rigid body) is headed
/// "Hess's model and the rigid body".
#[derive(Debug, Clone, Copy)]
pub struct CompareReport<'a> {
    /// The design's name (or what the two sides share), for the header.
    pub design_name: &'a str,
    /// The boomerang.
    pub boomerang: &'a Boomerang,
    /// The throw.
    pub throw: &'a Throw,
    /// The flights and their separation.
    pub comparison: &'a crate::study::compare::Comparison,
}
