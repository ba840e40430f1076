//! A simulated flight as it is returned: its samples, why it stopped, its summary and the model
//! that flew it.

use serde::Serialize;

use super::config::Model;
use super::sample::Sample;
use super::stop::StopReason;
use super::summary::FlightSummary;

/// A simulated flight: the time series, why it stopped, and its summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Flight {
    /// One sample at release and one after every step. When the flight lands, the last sample is
    /// interpolated linearly to Z = 0 between the last two steps.
    pub samples: Vec<Sample>,
    /// Why it stopped.
    pub stop: StopReason,
    /// What a thrower reads off the flight.
    pub summary: FlightSummary,
    /// The model that flew it.
    pub model: Model,
}
