//! The sliders: which values the screen lets a thrower change, over what range, by what steps,
//! and how each is written on screen.
//!
//! A slider's range lies inside the value's validation limits (a throw the sliders reach always
//! validates) but is narrower: the part of the range a thrower actually uses, so that the gauge
//! shows something and the coarse step is a useful stride. If a loaded throw starts outside a
//! slider's range, the range is widened to include the starting value (never past the limits).

use crate::design::{ArmTuning, Design};
use crate::input::Limits;
use crate::throw::ThrowParam;

/// The range and steps of one slider.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliderSpec {
    /// Lowest value the slider reaches.
    pub min: f64,
    /// Highest value the slider reaches.
    pub max: f64,
    /// The step of ←/→.
    pub fine: f64,
    /// The step of Shift+←/→ and PgUp/PgDn.
    pub coarse: f64,
    /// Decimals shown.
    pub decimals: usize,
}

impl SliderSpec {
    const fn new(min: f64, max: f64, fine: f64, coarse: f64, decimals: usize) -> SliderSpec {
        SliderSpec {
            min,
            max,
            fine,
            coarse,
            decimals,
        }
    }

    /// This spec with its range widened to include `v`, as far as `limits` allow.
    pub fn including(self, v: f64, limits: Limits) -> SliderSpec {
        if !limits.contains(v) {
            return self;
        }
        SliderSpec {
            min: self.min.min(v),
            max: self.max.max(v),
            ..self
        }
    }

    /// `v` moved by `steps` fine or coarse steps and kept inside the slider's range. Float noise
    /// from repeated steps is rounded away (to a millionth of a fine step).
    pub fn step(&self, v: f64, steps: i32, coarse: bool) -> f64 {
        let size = if coarse { self.coarse } else { self.fine };
        let moved = v + f64::from(steps) * size;
        let grain = self.fine * 1e-6;
        ((moved / grain).round() * grain).clamp(self.min, self.max)
    }

    /// `v` on the fine steps' grid (the nearest step) and inside the range: what the slider
    /// shows, flown exactly.
    /// (Read back from its decimals, so that a file writes `0.3`, never `0.30000000000000004`.)
    pub fn at_value(&self, v: f64) -> f64 {
        let on = ((v / self.fine).round() * self.fine).clamp(self.min, self.max);
        format!("{on:.*}", self.decimals).parse().unwrap_or(on)
    }

    /// The value at `fraction` of the range (a click on the gauge), on the fine steps' grid.
    pub fn at_fraction(&self, fraction: f64) -> f64 {
        let v = self.min + fraction.clamp(0.0, 1.0) * (self.max - self.min);
        ((v / self.fine).round() * self.fine).clamp(self.min, self.max)
    }

    /// A typed value, checked against the slider's range: the value, or what is wrong with it
    /// in words for the prompt (`unit` as the screen writes it).
    pub fn parse(&self, text: &str, unit: &str) -> Result<f64, String> {
        let text = text.trim();
        if text.is_empty() {
            return Err("type a number, or Esc to cancel".to_string());
        }
        let v: f64 = text
            .parse()
            .map_err(|_| format!("{text:?} is not a number"))?;
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        if !v.is_finite() || v < self.min || v > self.max {
            return Err(format!(
                "{text} is outside the slider's range: {} to {}{unit}",
                self.format(self.min),
                self.format(self.max)
            ));
        }
        Ok(v)
    }

    /// Where `v` sits in the range, 0 at `min` and 1 at `max`.
    pub fn fraction(&self, v: f64) -> f64 {
        if self.max > self.min {
            ((v - self.min) / (self.max - self.min)).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// `v` with the slider's decimals.
    pub fn format(&self, v: f64) -> String {
        // Avoid "-0.0" for values that round to zero.
        let v = if format!("{v:.*}", self.decimals)
            .trim_start_matches('-')
            .trim_matches(['0', '.'])
            .is_empty()
        {
            0.0
        } else {
            v
        };
        format!("{v:.*}", self.decimals)
    }
}

/// The slider for a throw parameter (its range inside [`ThrowParam::limits`]).
pub fn throw_spec(p: ThrowParam) -> SliderSpec {
    match p {
        ThrowParam::Spin => SliderSpec::new(2.0, 40.0, 0.5, 2.0, 1),
        ThrowParam::Speed => SliderSpec::new(3.0, 35.0, 0.5, 2.0, 1),
        ThrowParam::Layover => SliderSpec::new(0.0, 90.0, 1.0, 5.0, 0),
        ThrowParam::Aim => SliderSpec::new(-15.0, 45.0, 1.0, 5.0, 0),
        ThrowParam::Wind => SliderSpec::new(0.0, 10.0, 0.1, 1.0, 1),
        ThrowParam::WindAngle => SliderSpec::new(-180.0, 180.0, 1.0, 10.0, 0),
        ThrowParam::Height => SliderSpec::new(0.2, 4.0, 0.05, 0.25, 2),
        ThrowParam::Incidence => SliderSpec::new(-15.0, 25.0, 0.5, 2.0, 1),
    }
}

/// A short label for narrow screens. The release height is never just "height": the flight
/// box's "highest" is the greatest height of the flight.
pub fn throw_short_label(p: ThrowParam) -> &'static str {
    match p {
        ThrowParam::WindAngle => "to wind",
        ThrowParam::Height => "release ht",
        _ => p.label(),
    }
}

/// What a throw slider is, in a thrower's words (one line of the slider panel).
pub fn throw_hint(p: ThrowParam) -> &'static str {
    match p {
        ThrowParam::Spin => "spin at release",
        ThrowParam::Speed => "how hard you throw",
        ThrowParam::Layover => "tilt from vertical: 0 upright, 90 flat",
        ThrowParam::Aim => "aim above the horizon",
        ThrowParam::Wind => "wind speed, blowing in your face",
        ThrowParam::WindAngle => "throw this far right of the wind",
        ThrowParam::Height => "hand height at release",
        ThrowParam::Incidence => "nose up against the flight at release",
    }
}

/// A field adjustment of one arm, for the tuning panel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TuningParam {
    /// Twist bent in (degrees).
    Twist,
    /// Dihedral bent in (degrees).
    Dihedral,
    /// Weight taped at the tip (g).
    AddedMass,
    /// Tape flaps' drag factor.
    TapeDrag,
}

impl TuningParam {
    /// All of them, in screen order.
    pub const ALL: [TuningParam; 4] = [
        TuningParam::Twist,
        TuningParam::Dihedral,
        TuningParam::AddedMass,
        TuningParam::TapeDrag,
    ];

    /// A label for screens.
    pub fn label(self) -> &'static str {
        match self {
            TuningParam::Twist => "twist",
            TuningParam::Dihedral => "dihedral",
            TuningParam::AddedMass => "added mass",
            TuningParam::TapeDrag => "tape flaps",
        }
    }

    /// The unit for screens.
    pub fn unit(self) -> &'static str {
        match self {
            TuningParam::Twist | TuningParam::Dihedral => "°",
            TuningParam::AddedMass => "g",
            TuningParam::TapeDrag => "",
        }
    }

    /// What the adjustment is, in a thrower's words.
    pub fn hint(self) -> &'static str {
        match self {
            TuningParam::Twist => "bent in, leading edge up",
            TuningParam::Dihedral => "bent in, tip up",
            TuningParam::AddedMass => "weight taped on at the tip",
            TuningParam::TapeDrag => "drag of tape flaps",
        }
    }

    /// The arm's own value that the adjustment adds to, in the slider's unit: the mean twist or
    /// dihedral of the arm's elements, the arm's mass, or its mean chordwise drag factor.
    pub fn base(self, design: &Design, arm: usize) -> f64 {
        let elements: Vec<_> = design.elements.iter().filter(|e| e.arm == arm).collect();
        let n = elements.len().max(1) as f64;
        match self {
            TuningParam::Twist => {
                elements
                    .iter()
                    .map(|e| e.twist_rad.to_degrees())
                    .sum::<f64>()
                    / n
            }
            TuningParam::Dihedral => {
                elements
                    .iter()
                    .map(|e| e.dihedral_rad.to_degrees())
                    .sum::<f64>()
                    / n
            }
            TuningParam::AddedMass => elements.iter().map(|e| e.mass_kg * 1000.0).sum(),
            TuningParam::TapeDrag => {
                elements
                    .iter()
                    .map(|e| e.section.drag_chordwise)
                    .sum::<f64>()
                    / n
            }
        }
    }

    /// What the base value is, for the tuning panel's column heading.
    pub fn base_name(self) -> &'static str {
        match self {
            TuningParam::Twist => "arm twist",
            TuningParam::Dihedral => "arm dihedral",
            TuningParam::AddedMass => "arm mass",
            TuningParam::TapeDrag => "arm drag DF_c",
        }
    }

    /// The allowed range ([`ArmTuning`]'s constants).
    pub fn limits(self) -> Limits {
        match self {
            TuningParam::Twist => ArmTuning::TWIST_DEG,
            TuningParam::Dihedral => ArmTuning::DIHEDRAL_DEG,
            TuningParam::AddedMass => ArmTuning::ADDED_MASS_G,
            TuningParam::TapeDrag => ArmTuning::TAPE_DRAG,
        }
    }

    /// The slider: the whole allowed range.
    pub fn spec(self) -> SliderSpec {
        let l = self.limits();
        match self {
            TuningParam::Twist | TuningParam::Dihedral => {
                SliderSpec::new(l.min, l.max, 0.5, 2.0, 1)
            }
            TuningParam::AddedMass => SliderSpec::new(l.min, l.max, 0.5, 5.0, 1),
            TuningParam::TapeDrag => SliderSpec::new(l.min, l.max, 0.01, 0.05, 2),
        }
    }

    /// The adjustment's value.
    pub fn get(self, t: &ArmTuning) -> f64 {
        match self {
            TuningParam::Twist => t.twist_deg,
            TuningParam::Dihedral => t.dihedral_deg,
            TuningParam::AddedMass => t.added_mass_g,
            TuningParam::TapeDrag => t.tape_drag,
        }
    }

    /// Sets the adjustment.
    pub fn set(self, t: &mut ArmTuning, v: f64) {
        match self {
            TuningParam::Twist => t.twist_deg = v,
            TuningParam::Dihedral => t.dihedral_deg = v,
            TuningParam::AddedMass => t.added_mass_g = v,
            TuningParam::TapeDrag => t.tape_drag = v,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_throw_slider_stays_inside_the_validation_limits() {
        for p in ThrowParam::ALL {
            let s = throw_spec(p);
            assert!(
                p.limits().contains(s.min),
                "{p:?} slider min {} outside {:?}",
                s.min,
                p.limits()
            );
            assert!(
                p.limits().contains(s.max),
                "{p:?} slider max {} outside {:?}",
                s.max,
                p.limits()
            );
            assert!(s.fine > 0.0 && s.coarse > s.fine, "{p:?} steps");
        }
        for p in TuningParam::ALL {
            let s = p.spec();
            assert!(
                p.limits().contains(s.min) && p.limits().contains(s.max),
                "{p:?}"
            );
        }
    }

    #[test]
    fn steps_clamp_at_the_ends_and_leave_no_float_noise() {
        let s = throw_spec(ThrowParam::Wind);
        let mut v = 0.0;
        for _ in 0..7 {
            v = s.step(v, 1, false);
        }
        assert_eq!(s.format(v), "0.7");
        assert!((v - 0.7).abs() < 1e-9, "{v}");
        assert_eq!(s.step(9.5, 1, true), 10.0);
        assert_eq!(s.step(0.05, -1, false), 0.0);
    }

    #[test]
    fn a_starting_value_outside_the_slider_widens_it_within_the_limits() {
        let s = throw_spec(ThrowParam::Spin).including(55.0, ThrowParam::Spin.limits());
        assert_eq!(s.max, 55.0);
        let t = throw_spec(ThrowParam::Spin).including(500.0, ThrowParam::Spin.limits());
        assert_eq!(t.max, 40.0);
    }

    #[test]
    fn formatting_never_shows_minus_zero() {
        let s = throw_spec(ThrowParam::Incidence);
        assert_eq!(s.format(-0.01), "0.0");
        assert_eq!(s.format(-0.5), "-0.5");
    }
}
