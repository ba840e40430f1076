//! How a flight ends, shared by both models' loops: why it stopped ([`StopReason`]), the step
//! that ends it and the last sample interpolated within that step (the landing at Z = 0, the spin
//! falling through 1 Hz: whichever came first, never the step's overshoot), and the divergence
//! check of a step's end (non-finite, or more energy than the throw could give it).

use serde::Serialize;

use super::error::DivergenceCause;
use super::sample::Sample;
use crate::dynamics::State;
use crate::throw::Throw;
use crate::units::rad_s_to_hz;

/// Spin below which the gyroscopic model no longer holds (rad/s): 1 Hz.
pub const MIN_SPIN_RAD_S: f64 = 2.0 * std::f64::consts::PI;
/// Speed below which the flight stops (m/s).
pub const MIN_SPEED_M_S: f64 = 0.1;

/// Why a flight stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// The COM reached the ground.
    Landed,
    /// t reached t_max.
    TimeLimit,
    /// The spin fell to 1 Hz: the gyroscopic model no longer holds.
    SpinTooLow,
    /// The speed fell to 0.1 m/s.
    TooSlow,
    /// The arm wake's fixed point (PHYSICS.md section 11) was not bracketed and closed within
    /// [`crate::aero::inflow::MAX_INFLOW_EVALUATIONS`] load evaluations at a refresh.
    InflowUnsolved,
}

/// Whether a step that ends at height `z_m` with spin `spin_rad_s` ends the flight: the COM on
/// or below the ground, or the spin at or below 1 Hz.
pub(super) fn ends_flight(z_m: f64, spin_rad_s: f64) -> bool {
    z_m <= 0.0 || spin_rad_s <= MIN_SPIN_RAD_S
}

/// The flight's last sample and why it stopped, if the step from `before` to `after` ended it
/// ([`ends_flight`]); `spin_rad_s` is ω at the step's two ends. Where in the step the COM reached
/// the ground, and where the spin crossed 1 Hz, each found linearly between the two ends: the
/// flight stops at whichever came first (the landing, when both came at the same point).
pub(super) fn within_step(
    before: &Sample,
    after: &Sample,
    spin_rad_s: [f64; 2],
) -> Option<(Sample, StopReason)> {
    let [w0, w1] = spin_rad_s;
    let landing = (after.position_m[2] <= 0.0).then(|| {
        let z0 = before.position_m[2];
        if z0 > after.position_m[2] {
            z0 / (z0 - after.position_m[2])
        } else {
            1.0
        }
    });
    let spin_out = (w1 <= MIN_SPIN_RAD_S).then(|| {
        if w0 > w1 {
            (w0 - MIN_SPIN_RAD_S) / (w0 - w1)
        } else {
            1.0
        }
    });
    match (landing, spin_out) {
        (Some(l), Some(w)) if w < l => Some((spin_stop(before, after, w), StopReason::SpinTooLow)),
        (Some(l), _) => {
            let mut landed = before.lerp(after, l.clamp(0.0, 1.0));
            landed.position_m[2] = 0.0;
            Some((landed, StopReason::Landed))
        }
        (None, Some(w)) => Some((spin_stop(before, after, w), StopReason::SpinTooLow)),
        (None, None) => None,
    }
}

/// The last sample of a flight whose spin crossed 1 Hz a fraction `w` of the way from `prev` to
/// `next`: interpolated there, with the spin exactly 1 Hz.
fn spin_stop(prev: &Sample, next: &Sample, w: f64) -> Sample {
    let mut last = prev.lerp(next, w.clamp(0.0, 1.0));
    last.spin_hz = rad_s_to_hz(MIN_SPIN_RAD_S);
    last
}

/// The energy per unit mass past which a flight of `throw` from `state` has diverged (J/kg):
/// four times its own energy with the release speed raised by the wind, plus 50 J/kg. `g` is
/// gravity (m/s²), `rg` the radius of gyration (m).
pub(super) fn energy_bound_j_kg(state: &State, throw: &Throw, g: f64, rg: f64) -> f64 {
    let v = state.speed_m_s() + throw.wind_m_s;
    let budget =
        0.5 * v * v + g * state.position.z + 0.5 * rg * rg * state.spin_rad_s * state.spin_rad_s;
    // Four times the budget, plus the energy of 10 m/s for slow throws in calm air.
    4.0 * budget + 50.0
}

/// Whether a step's end is still a flight: `finite`, and with no more energy per unit mass
/// (`energy_j_kg`, J/kg) than `bound_j_kg`; `motion` gives its speed (m/s) and spin (rad/s) for
/// the error. Both closures are called only where needed.
pub(super) fn check_step(
    finite: bool,
    energy_j_kg: impl FnOnce() -> f64,
    bound_j_kg: f64,
    motion: impl FnOnce() -> (f64, f64),
) -> Result<(), DivergenceCause> {
    if !finite {
        return Err(DivergenceCause::NonFinite);
    }
    let energy = energy_j_kg();
    if energy > bound_j_kg {
        let (speed_m_s, spin_rad_s) = motion();
        return Err(DivergenceCause::EnergyGrew {
            energy_j_kg: energy,
            bound_j_kg,
            speed_m_s,
            spin_hz: rad_s_to_hz(spin_rad_s),
        });
    }
    Ok(())
}

/// A sample refused as diverged when any of its numbers is not finite.
pub(super) fn check_sample(sample: &Sample) -> Result<(), DivergenceCause> {
    if sample.is_finite() {
        Ok(())
    } else {
        Err(DivergenceCause::NonFinite)
    }
}
