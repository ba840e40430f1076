//! Where a flight's samples go ([`Recorder`]: the whole time series, or only the summary) and the
//! sample-level helpers both models' loops share (the spin stop's last sample, the finiteness
//! check): below the loops, which depend on it and never on each other.

use super::summary::SummaryBuilder;
use super::{MIN_SPIN_RAD_S, Sample};
use crate::units::rad_s_to_hz;

/// Where a flight's samples go: all of them, or only into the summary.
pub(crate) trait Recorder {
    /// Whether the samples must carry every reported angle. The summary reads only the stand-up
    /// angle of its samples, so summary-only flights skip direction, elevation and incidence.
    const ANGLES: bool;
    /// Takes one sample.
    fn push(&mut self, sample: Sample);
}

impl Recorder for Vec<Sample> {
    const ANGLES: bool = true;
    fn push(&mut self, sample: Sample) {
        Vec::push(self, sample);
    }
}

impl Recorder for SummaryBuilder {
    const ANGLES: bool = false;
    fn push(&mut self, sample: Sample) {
        self.add(&sample);
    }
}

/// The last sample of a flight whose spin crossed 1 Hz a fraction `w` of the way from `prev` to
/// `next`: interpolated there, with the spin exactly 1 Hz.
pub(crate) fn spin_stop(prev: &Sample, next: &Sample, w: f64) -> Sample {
    let mut last = prev.lerp(next, w.clamp(0.0, 1.0));
    last.spin_hz = rad_s_to_hz(MIN_SPIN_RAD_S);
    last
}

pub(crate) fn sample_is_finite(s: &Sample) -> bool {
    s.position_m.iter().all(|v| v.is_finite())
        && [
            s.speed_m_s,
            s.spin_hz,
            s.stand_up_deg,
            s.direction_deg,
            s.elevation_deg,
            s.incidence_deg,
        ]
        .iter()
        .all(|v| v.is_finite())
}
