//! Where a flight's samples go ([`Recorder`]: the whole time series, only the summary, or the
//! time series with the range of the charted quantities between samples, [`SampleBand`]): below
//! the loops, which depend on it and never on each other.

use serde::Serialize;

use super::sample::Sample;
use super::summary::SummaryBuilder;

/// Where a flight's samples go: all of them, or only into the summary.
pub(crate) trait Recorder {
    /// Whether the samples must carry every reported angle. The summary reads only the stand-up
    /// angle of its samples, so summary-only flights skip direction, elevation and incidence.
    const ANGLES: bool;
    /// Whether the loop should also hand over every step between samples ([`Recorder::step`]).
    /// Only a loop that samples less often than it steps (the rigid body's) does; working out a
    /// step's angles is skipped unless this is set, so the other recorders cost nothing more.
    const STEPS: bool = false;
    /// Takes one sample.
    fn push(&mut self, sample: Sample);
    /// Sees one step's state between samples (not kept as a sample).
    fn step(&mut self, _state: &Sample) {}
    /// Hears how many steps the flight took, at its end (the rigid model's adaptive step only).
    fn steps_taken(&mut self, _count: StepCount) {}
}

/// How many steps a rigid flight took ([`crate::sim::Simulator::step_count`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct StepCount {
    /// Steps taken (accepted).
    pub steps: usize,
    /// Steps tried and taken again shorter (the adaptive step's rejections; 0 at a fixed step).
    pub rejected: usize,
    /// Derivative evaluations (passes over the elements).
    pub evaluations: usize,
}

/// Keeps only a flight's step count.
#[derive(Debug, Default)]
pub(crate) struct StepCounter {
    pub count: StepCount,
}

impl Recorder for StepCounter {
    const ANGLES: bool = false;
    fn push(&mut self, _sample: Sample) {}
    fn steps_taken(&mut self, count: StepCount) {
        self.count = count;
    }
}

/// The least and greatest value of a quantity over an interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Span {
    /// The least value.
    pub min: f64,
    /// The greatest value.
    pub max: f64,
}

impl Span {
    fn at(v: f64) -> Span {
        Span { min: v, max: v }
    }

    fn include(&mut self, v: f64) {
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }
}

/// The range of the quantities the compare figure charts against time over every step from one
/// sample to the next, both samples included: what a flight sampled every 0.01 s does between
/// its samples. The rigid body nods at once and twice the spin rate (21 and 42 Hz for the sample
/// throw), faster than a 100 Hz sampling can follow; the band shows the whole swing, where a line
/// through the samples would alias it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SampleBand {
    /// The earlier sample's time (s).
    pub t_from_s: f64,
    /// The later sample's time (s).
    pub t_to_s: f64,
    /// Stand-up φ (degrees).
    pub stand_up_deg: Span,
    /// Incidence α (degrees).
    pub incidence_deg: Span,
    /// Spin f (Hz).
    pub spin_hz: Span,
}

impl SampleBand {
    fn at(s: &Sample) -> SampleBand {
        SampleBand {
            t_from_s: s.t_s,
            t_to_s: s.t_s,
            stand_up_deg: Span::at(s.stand_up_deg),
            incidence_deg: Span::at(s.incidence_deg),
            spin_hz: Span::at(s.spin_hz),
        }
    }

    fn include(&mut self, s: &Sample) {
        self.t_to_s = s.t_s;
        self.stand_up_deg.include(s.stand_up_deg);
        self.incidence_deg.include(s.incidence_deg);
        self.spin_hz.include(s.spin_hz);
    }
}

/// The whole time series and a [`SampleBand`] between every two successive samples.
#[derive(Debug, Default)]
pub(crate) struct BandRecorder {
    /// The samples, exactly those a `Vec<Sample>` recorder takes.
    pub samples: Vec<Sample>,
    /// One band per interval between samples: `samples.len() − 1` of them.
    pub bands: Vec<SampleBand>,
    open: Option<SampleBand>,
}

impl BandRecorder {
    /// A recorder with room for `capacity` samples.
    pub fn with_capacity(capacity: usize) -> BandRecorder {
        BandRecorder {
            samples: Vec::with_capacity(capacity),
            bands: Vec::with_capacity(capacity),
            open: None,
        }
    }
}

impl Recorder for BandRecorder {
    const ANGLES: bool = true;
    const STEPS: bool = true;
    fn push(&mut self, sample: Sample) {
        if let Some(mut band) = self.open.take() {
            band.include(&sample);
            self.bands.push(band);
        }
        self.open = Some(SampleBand::at(&sample));
        self.samples.push(sample);
    }
    fn step(&mut self, state: &Sample) {
        if let Some(band) = &mut self.open {
            band.include(state);
        }
    }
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
