//! One reported instant of a flight ([`Sample`], PHYSICS.md section 7): worked out from a state,
//! mirrored for the left hand, interpolated within a step; its quantities listed once
//! ([`Sample::COLUMNS`], [`Sample::values`]) for the interpolation, the finiteness check and the
//! CSV.

use serde::Serialize;

use crate::dynamics::{Angles, FlightFrame, State};
use crate::throw::Hand;
use crate::units::{rad_s_to_hz, rad_to_deg};

/// One reported instant of a flight (PHYSICS.md section 7), in the units charts use.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time since release (s).
    pub t_s: f64,
    /// COM position X, Y, Z (m).
    pub position_m: [f64; 3],
    /// Speed Vc (m/s).
    pub speed_m_s: f64,
    /// Spin f (Hz).
    pub spin_hz: f64,
    /// Stand-up angle φ (degrees): 90 vertical, 0 flat.
    pub stand_up_deg: f64,
    /// Direction ψ (degrees), unwrapped: grows while the boomerang turns left.
    pub direction_deg: f64,
    /// Elevation θ (degrees), Hess's sign: climbing gives θ < 0.
    pub elevation_deg: f64,
    /// Incidence α (degrees).
    pub incidence_deg: f64,
    /// ν, the signed inflow of the arm wake (m/s; PHYSICS.md section 11): positive when the
    /// thrust is along ẑ; 0 without inflow.
    pub inflow_m_s: f64,
}

impl Sample {
    /// Horizontal distance from the thrower (m).
    pub fn distance_m(&self) -> f64 {
        self.position_m[0].hypot(self.position_m[1])
    }

    /// Height (m).
    pub fn height_m(&self) -> f64 {
        self.position_m[2]
    }

    pub(crate) fn new(
        t_s: f64,
        state: &State,
        frame: &FlightFrame,
        previous_direction_deg: Option<f64>,
    ) -> Sample {
        let a = Angles::new(state, frame);
        let raw = rad_to_deg(a.direction_rad);
        let direction_deg = match previous_direction_deg {
            Some(prev) => {
                // The step's turn wrapped into [0°, 360°) before the 180° shift comes off.
                // Between two steps it almost always is already, and then rem_euclid would
                // return it unchanged (fmod of a value below its divisor is exact): skip the
                // call there.
                let x = raw - prev + 180.0;
                let wrapped = if (0.0..360.0).contains(&x) {
                    x
                } else {
                    x.rem_euclid(360.0)
                };
                prev + wrapped - 180.0
            }
            None => raw,
        };
        Sample {
            t_s,
            position_m: state.position.into(),
            speed_m_s: state.speed_m_s(),
            spin_hz: rad_s_to_hz(state.spin_rad_s),
            stand_up_deg: rad_to_deg(a.stand_up_rad),
            direction_deg,
            elevation_deg: rad_to_deg(a.elevation_rad),
            incidence_deg: rad_to_deg(a.incidence_rad),
            inflow_m_s: 0.0,
        }
    }

    /// The sample with only what a [`FlightSummary`](crate::sim::FlightSummary) reads (time, position, speed, spin and the
    /// stand-up angle, worked out exactly as in [`Sample::new`]); direction, elevation and
    /// incidence are left at 0.
    pub(crate) fn for_summary(t_s: f64, state: &State, frame: &FlightFrame) -> Sample {
        Sample {
            t_s,
            position_m: state.position.into(),
            speed_m_s: state.speed_m_s(),
            spin_hz: rad_s_to_hz(state.spin_rad_s),
            // Angles::new's stand-up, φ = atan2(ŷ·Ẑ, ẑ·Ẑ).
            stand_up_deg: rad_to_deg(frame.y.z.atan2(frame.z.z)),
            direction_deg: 0.0,
            elevation_deg: 0.0,
            incidence_deg: 0.0,
            inflow_m_s: 0.0,
        }
    }

    /// The sample of the same flight thrown with `hand` ([`Hand`]): for the left hand, Y and
    /// the direction of travel ψ negated (the mirror through the wind's vertical plane), every
    /// other number as it is; for the right hand, `self` bit for bit.
    pub fn for_hand(mut self, hand: Hand) -> Sample {
        self.position_m[1] = hand.field_y(self.position_m[1]);
        self.direction_deg = hand.field_y(self.direction_deg);
        self
    }

    /// The sample's quantities' names in [`Sample::values`] order: the CSV's header.
    pub const COLUMNS: [&'static str; 11] = [
        "t_s",
        "x_m",
        "y_m",
        "z_m",
        "speed_m_s",
        "spin_hz",
        "stand_up_deg",
        "direction_deg",
        "elevation_deg",
        "incidence_deg",
        "inflow_m_s",
    ];

    /// Every number of the sample, in [`Sample::COLUMNS`] order: the one list of its fields
    /// (a field added to `Sample` must be added here, or this does not compile).
    pub fn values(&self) -> [f64; 11] {
        let Sample {
            t_s,
            position_m: [x, y, z],
            speed_m_s,
            spin_hz,
            stand_up_deg,
            direction_deg,
            elevation_deg,
            incidence_deg,
            inflow_m_s,
        } = *self;
        [
            t_s,
            x,
            y,
            z,
            speed_m_s,
            spin_hz,
            stand_up_deg,
            direction_deg,
            elevation_deg,
            incidence_deg,
            inflow_m_s,
        ]
    }

    /// The sample of `values`, in [`Sample::COLUMNS`] order (the inverse of [`Sample::values`]).
    pub fn from_values(values: [f64; 11]) -> Sample {
        let [
            t_s,
            x,
            y,
            z,
            speed_m_s,
            spin_hz,
            stand_up_deg,
            direction_deg,
            elevation_deg,
            incidence_deg,
            inflow_m_s,
        ] = values;
        Sample {
            t_s,
            position_m: [x, y, z],
            speed_m_s,
            spin_hz,
            stand_up_deg,
            direction_deg,
            elevation_deg,
            incidence_deg,
            inflow_m_s,
        }
    }

    /// Whether every number of the sample is finite (the arm wake's ν among them).
    pub fn is_finite(&self) -> bool {
        self.values().iter().all(|v| v.is_finite())
    }

    /// The sample a fraction `s` of the way from `self` to `next`, every quantity `a + s (b − a)`.
    pub(crate) fn lerp(&self, next: &Sample, s: f64) -> Sample {
        let (a, b) = (self.values(), next.values());
        Sample::from_values(std::array::from_fn(|i| a[i] + s * (b[i] - a[i])))
    }
}
