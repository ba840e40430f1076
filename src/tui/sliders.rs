//! The sliders: which values the screen lets a thrower change, over what range, by what steps,
//! and how each is written on screen. Each slider is made from its parameter's registry entry
//! ([`crate::throw::THROW_PARAMS`], [`crate::design::params::TUNING_PARAMS`]).
//!
//! A slider's range lies inside the value's validation limits (a throw the sliders reach always
//! validates) but is narrower: the part of the range a thrower actually uses, so that the gauge
//! shows something and the coarse step is a useful stride. If a loaded throw starts outside a
//! slider's range, the range is widened to include the starting value (never past the limits).

use crate::design::{Param, TuningParam};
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
        let unit = crate::units::spaced_unit(unit);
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

    /// A change `v` with its sign: the slider's decimals, or one more where `v` needs it to be
    /// shown as flown (a tuning search's values sit on hundredths of a degree), `0.0` for none.
    pub fn format_change(&self, v: f64) -> String {
        if v == 0.0 {
            return self.format(0.0);
        }
        let shown = |d: usize| format!("{v:+.d$}");
        let exact = |d: usize| shown(d).parse::<f64>().is_ok_and(|s| (s - v).abs() < 1e-9);
        shown(if exact(self.decimals) {
            self.decimals
        } else {
            self.decimals + 1
        })
    }

    /// `v` with the slider's decimals, or as many more (up to [`MORE_DECIMALS`]) as it has: a
    /// value from a file or a `design new` plan (layover 40.9 on a whole-degree slider) is
    /// shown as it is flown, so that typing what is shown flies the same throw.
    pub fn format(&self, v: f64) -> String {
        let decimals = self.decimals_of(v);
        // Avoid "-0.0" for values that round to zero.
        let v = if format!("{v:.*}", decimals)
            .trim_start_matches('-')
            .trim_matches(['0', '.'])
            .is_empty()
        {
            0.0
        } else {
            v
        };
        format!("{v:.*}", decimals)
    }

    /// The decimals that show `v` as it is: the slider's, or the fewest more that do.
    fn decimals_of(&self, v: f64) -> usize {
        let exact = |d: usize| {
            format!("{v:.d$}")
                .parse::<f64>()
                .is_ok_and(|s| (s - v).abs() <= 1e-9 * v.abs().max(1.0))
        };
        (self.decimals..=self.decimals + MORE_DECIMALS)
            .find(|&d| exact(d))
            .unwrap_or(self.decimals + MORE_DECIMALS)
    }
}

/// The most decimals a value is shown with beyond its slider's.
pub const MORE_DECIMALS: usize = 4;

/// The slider for a throw parameter: the registry's typical range and steps (inside
/// [`ThrowParam::limits`]).
pub fn throw_spec(p: ThrowParam) -> SliderSpec {
    let i = p.info();
    SliderSpec::new(
        i.typical.0,
        i.typical.1,
        i.meta.step,
        i.meta.big_step,
        i.meta.decimals,
    )
}

/// A short label for narrow screens (the registry's [`crate::throw::ThrowParamInfo::short_label`]).
pub fn throw_short_label(p: ThrowParam) -> &'static str {
    p.info().short_label
}

/// What a throw slider is, in a thrower's words (one line of the slider panel).
pub fn throw_hint(p: ThrowParam) -> &'static str {
    p.info().meta.hint
}

/// [`throw_hint`] for a throw with `hand`: the angle to the wind of a left-handed throw is to
/// the left of it ([`ThrowParam::hint_for`]).
pub fn throw_hint_for(p: ThrowParam, hand: crate::throw::Hand) -> &'static str {
    p.hint_for(hand)
}

/// The slider of a tuning value: its whole allowed range, the registry's steps.
pub fn tuning_spec(p: TuningParam) -> SliderSpec {
    whole_range(&p.info().meta)
}

/// A slider over the whole allowed range of a parameter, with its registry's steps.
fn whole_range(m: &crate::input::ParamMeta) -> SliderSpec {
    SliderSpec::new(m.limits.min, m.limits.max, m.step, m.big_step, m.decimals)
}

/// The slider of any parameter (a tuning value of one arm or of all arms: the tuning slider).
pub fn param_spec(p: Param) -> SliderSpec {
    match p {
        Param::Throw(t) => throw_spec(t),
        Param::Arm { value, .. } | Param::AllArms(value) => tuning_spec(value),
        Param::Shape(s) => whole_range(&s.info().meta),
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
            let s = tuning_spec(p);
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
    fn a_change_shows_the_hundredths_it_needs() {
        let s = tuning_spec(TuningParam::Twist);
        assert_eq!(s.format_change(0.0), "0.0");
        assert_eq!(s.format_change(1.5), "+1.5");
        assert_eq!(s.format_change(1.77), "+1.77");
        assert_eq!(s.format_change(-5.79), "-5.79");
    }

    #[test]
    fn a_value_off_the_sliders_steps_is_shown_with_the_decimals_it_has() {
        // Regression (issue 30 §2): a `design new` throw's layover 40.9 was shown `41`, and
        // typing 41 flew another throw; three steps up showed 44 and saved 43.9.
        let s = throw_spec(ThrowParam::Layover);
        assert_eq!(s.decimals, 0);
        assert_eq!(s.format(40.9), "40.9");
        assert_eq!(s.format(s.step(40.9, 3, false)), "43.9");
        assert_eq!(s.format(16.25), "16.25");
        assert_eq!(s.format(41.0), "41");
        // Float noise is not a decimal.
        assert_eq!(s.format(0.1 + 0.2 + 40.7), "41");
        let h = throw_spec(ThrowParam::Height);
        assert_eq!(h.format(1.8), "1.80");
    }

    #[test]
    fn formatting_never_shows_minus_zero() {
        let s = throw_spec(ThrowParam::Incidence);
        assert_eq!(s.format(-1e-12), "0.0");
        assert_eq!(s.format(-0.5), "-0.5");
        // A real hundredth is shown (issue 30 §2), with its sign.
        assert_eq!(s.format(-0.01), "-0.01");
    }
}
