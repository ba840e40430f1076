//! What a flight reports (PHYSICS.md section 8): range, height, time, landing, the catch, what is
//! left of spin and speed, and the least stand-up angle.

use serde::Serialize;

use super::{Sample, StopReason, Throw};
use crate::design::Boomerang;
use crate::units::hz_to_rad_s;

/// Height band in which a returning boomerang can be caught (m).
pub const CATCH_BAND_M: (f64, f64) = (0.5, 2.5);

/// The closest pass to the thrower after the range point, while in the catch band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Catch {
    /// Horizontal distance from the thrower (m).
    pub distance_m: f64,
    /// When (s).
    pub t_s: f64,
    /// Where (m).
    pub position_m: [f64; 3],
}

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
    /// Summarises `samples` (at least one) of a flight of `boomerang` thrown as `throw`.
    pub fn new(
        boomerang: &Boomerang,
        throw: &Throw,
        samples: &[Sample],
        stop: StopReason,
    ) -> FlightSummary {
        let first = samples[0];
        let last = *samples.last().expect("a flight has its release sample");
        let argmax = |key: &dyn Fn(&Sample) -> f64| {
            samples
                .iter()
                .enumerate()
                .fold((0, f64::NEG_INFINITY), |best, (i, s)| {
                    let k = key(s);
                    if k > best.1 { (i, k) } else { best }
                })
        };
        let (range_i, range_m) = argmax(&|s| s.distance_m());
        let (height_i, max_height_m) = argmax(&|s| s.height_m());
        let (stand_i, neg_stand) = argmax(&|s| -s.stand_up_deg);
        let catch = samples[range_i..]
            .iter()
            .filter(|s| (CATCH_BAND_M.0..=CATCH_BAND_M.1).contains(&s.height_m()))
            .min_by(|a, b| a.distance_m().total_cmp(&b.distance_m()))
            .map(|s| Catch {
                distance_m: s.distance_m(),
                t_s: s.t_s,
                position_m: s.position_m,
            });
        let landed = stop == StopReason::Landed;
        FlightSummary {
            tip_speed_ratio: hz_to_rad_s(throw.spin_hz) * boomerang.mass.radius_m / throw.speed_m_s,
            range_m,
            range_t_s: samples[range_i].t_s,
            range_point_m: samples[range_i].position_m,
            max_height_m,
            max_height_t_s: samples[height_i].t_s,
            flight_time_s: last.t_s,
            stop,
            landing_point_m: landed.then_some([last.position_m[0], last.position_m[1]]),
            landing_distance_m: landed.then_some(last.distance_m()),
            catch,
            final_spin_hz: last.spin_hz,
            spin_left_fraction: last.spin_hz / first.spin_hz,
            final_speed_m_s: last.speed_m_s,
            min_stand_up_deg: -neg_stand,
            min_stand_up_t_s: samples[stand_i].t_s,
        }
    }
}
