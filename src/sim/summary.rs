//! What a flight reports (PHYSICS.md section 8): range, height, time, landing, the catch, what is
//! left of spin and speed, and the least stand-up angle.

use serde::Serialize;

use super::config::SimConfig;
pub use super::outcome::Catch;
use super::outcome::Return;
use super::sample::Sample;
use super::stop::StopReason;
use crate::design::MassProperties;
use crate::throw::{Hand, Throw};
use crate::units::hz_to_rad_s;

/// Height band in which a returning boomerang can be caught (m).
pub const CATCH_BAND_M: (f64, f64) = (0.5, 2.5);

/// A flight in a few numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlightSummary {
    /// ωR/Vc at release: tip speed over flight speed.
    pub tip_speed_ratio: f64,
    /// The greatest horizontal distance from the thrower (m).
    pub range_m: f64,
    /// When it was reached (s).
    pub range_t_s: f64,
    /// Where (m).
    pub range_point_m: [f64; 3],
    /// The greatest height (m).
    pub max_height_m: f64,
    /// When it was reached (s).
    pub max_height_t_s: f64,
    /// Time from release to the stop (s).
    pub flight_time_s: f64,
    /// Why the flight stopped.
    pub stop: StopReason,
    /// Where it came down (X, Y), if it landed.
    pub landing_point_m: Option<[f64; 2]>,
    /// How far from the thrower it came down (m), if it landed.
    pub landing_distance_m: Option<f64>,
    /// The catch, if it passed through the catch band after the range point.
    pub catch: Option<Catch>,
    /// Whether it came back, and how near: caught, landed, fell short or not down.
    pub outcome: Return,
    /// The closest horizontal pass to the thrower after the range point at any height (the
    /// catch is the closest inside the catch band): how near a flight that was not caught came.
    pub nearest_pass: Catch,
    /// Spin at the end (Hz).
    pub final_spin_hz: f64,
    /// Share of the release spin left at the end.
    pub spin_left_fraction: f64,
    /// Speed at the end (m/s).
    pub final_speed_m_s: f64,
    /// The least stand-up angle (degrees).
    pub min_stand_up_deg: f64,
    /// When it was reached (s).
    pub min_stand_up_t_s: f64,
}

impl FlightSummary {
    /// The summary of the same flight thrown with `hand`: for the left hand, every point's Y
    /// negated (the mirror, [`crate::throw::Hand`]); distances, times, heights and the return
    /// are the same numbers.
    pub fn for_hand(mut self, hand: Hand) -> FlightSummary {
        let y = |p: &mut [f64; 3]| p[1] = hand.field_y(p[1]);
        y(&mut self.range_point_m);
        if let Some(p) = &mut self.landing_point_m {
            p[1] = hand.field_y(p[1]);
        }
        if let Some(c) = &mut self.catch {
            y(&mut c.position_m);
        }
        y(&mut self.nearest_pass.position_m);
        self
    }

    /// Summarises `samples` (at least one) of a flight of a boomerang with mass properties
    /// `mass` thrown as `throw`; `config` gives the minimum range of a return.
    pub fn new(
        mass: &MassProperties,
        throw: &Throw,
        samples: &[Sample],
        stop: StopReason,
        config: &SimConfig,
    ) -> FlightSummary {
        let mut builder = SummaryBuilder::default();
        for s in samples {
            builder.add(s);
        }
        builder.finish(mass, throw, stop, config)
    }
}

/// Builds a [`FlightSummary`] from a flight's samples one at a time, keeping none of them: the
/// summary-only flights of searches and batches, and [`FlightSummary::new`], go through it, so
/// both give the same numbers. Ties go to the earliest sample.
#[derive(Debug, Clone, Default)]
pub(crate) struct SummaryBuilder {
    first: Option<Sample>,
    last: Option<Sample>,
    range: Option<Sample>,
    height: Option<Sample>,
    least_stand_up: Option<Sample>,
    /// The closest pass in the catch band since the current range point.
    catch: Option<Sample>,
    /// The closest pass at any height since the current range point.
    nearest: Option<Sample>,
    /// Horizontal distances of `range`, `catch` and `nearest` (m), kept so that each sample's
    /// distance is worked out once.
    range_d: f64,
    catch_d: f64,
    nearest_d: f64,
}

impl SummaryBuilder {
    /// Takes the next sample of the flight.
    pub(crate) fn add(&mut self, s: &Sample) {
        let s = *s;
        let d = s.distance_m();
        self.first.get_or_insert(s);
        self.last = Some(s);
        if self.range.is_none() || d > self.range_d {
            self.range = Some(s);
            self.range_d = d;
            // The catch is looked for after the range point, the range point included.
            self.catch = None;
            self.nearest = None;
        }
        if self.nearest.is_none() || d.total_cmp(&self.nearest_d).is_lt() {
            self.nearest = Some(s);
            self.nearest_d = d;
        }
        if self.height.is_none_or(|h| s.height_m() > h.height_m()) {
            self.height = Some(s);
        }
        if self
            .least_stand_up
            .is_none_or(|m| -s.stand_up_deg > -m.stand_up_deg)
        {
            self.least_stand_up = Some(s);
        }
        let in_band = (CATCH_BAND_M.0..=CATCH_BAND_M.1).contains(&s.height_m());
        if in_band && (self.catch.is_none() || d.total_cmp(&self.catch_d).is_lt()) {
            self.catch = Some(s);
            self.catch_d = d;
        }
    }

    /// The summary of the samples taken (at least one).
    pub(crate) fn finish(
        &self,
        mass: &MassProperties,
        throw: &Throw,
        stop: StopReason,
        config: &SimConfig,
    ) -> FlightSummary {
        let first = self.first.expect("a flight has its release sample");
        let last = self.last.expect("a flight has its release sample");
        let range = self.range.expect("a flight has its release sample");
        let height = self.height.expect("a flight has its release sample");
        let stand = self
            .least_stand_up
            .expect("a flight has its release sample");
        let pass = |s: Sample| Catch {
            distance_m: s.distance_m(),
            t_s: s.t_s,
            position_m: s.position_m,
        };
        let catch = self.catch.map(pass);
        let nearest_pass = pass(self.nearest.expect("a flight has its release sample"));
        let landed = stop == StopReason::Landed;
        let landing_distance_m = landed.then_some(last.distance_m());
        FlightSummary {
            tip_speed_ratio: hz_to_rad_s(throw.spin_hz) * mass.radius_m / throw.speed_m_s,
            range_m: range.distance_m(),
            range_t_s: range.t_s,
            range_point_m: range.position_m,
            max_height_m: height.height_m(),
            max_height_t_s: height.t_s,
            flight_time_s: last.t_s,
            stop,
            landing_point_m: landed.then_some([last.position_m[0], last.position_m[1]]),
            landing_distance_m,
            catch,
            outcome: Return::new(
                range.distance_m(),
                config.min_range_m,
                catch.as_ref(),
                landing_distance_m,
                &last,
            ),
            nearest_pass,
            final_spin_hz: last.spin_hz,
            spin_left_fraction: last.spin_hz / first.spin_hz,
            final_speed_m_s: last.speed_m_s,
            min_stand_up_deg: stand.stand_up_deg,
            min_stand_up_t_s: stand.t_s,
        }
    }
}
