//! One axis of a map: a parameter of the registry swept over `count` evenly spaced values, and
//! its check against the parameter's limits.

use super::error::BatchError;
use super::limits::MAX_AXIS_COUNT;
use crate::design::{Design, Param};
use crate::units::fmt_num;

/// One axis of a map: `count` values from `low` to `high`, evenly spaced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// What it sweeps.
    pub param: Param,
    /// First value.
    pub low: f64,
    /// Last value.
    pub high: f64,
    /// How many values (≥ 1; with 1 only `low`).
    pub count: usize,
}

impl Axis {
    /// `count` values across `centre ± half_width`, kept inside the parameter's limits.
    pub fn around(param: Param, centre: f64, half_width: f64, count: usize) -> Axis {
        let l = param.limits();
        Axis {
            param,
            low: (centre - half_width).max(l.min),
            high: (centre + half_width).min(l.max),
            count,
        }
    }

    /// Checks the count and that both ends lie inside the parameter's limits.
    pub fn validate(&self, design: &Design) -> Result<(), BatchError> {
        let name = self.param.name(design);
        if self.count == 0 || self.count > MAX_AXIS_COUNT {
            return Err(BatchError::Spec(format!(
                "axis `{name}`: {} values; allowed 1 to {MAX_AXIS_COUNT}",
                self.count
            )));
        }
        if self.count > 1 && self.low >= self.high {
            return Err(BatchError::Spec(format!(
                "axis `{name}`: low {} must be below high {}",
                fmt_num(self.low),
                fmt_num(self.high)
            )));
        }
        let limits = self.param.limits();
        for v in [self.low, self.high] {
            if !limits.contains(v) {
                return Err(BatchError::Spec(format!(
                    "axis `{name}`: {} is out of range: allowed {}",
                    fmt_num(v),
                    limits.describe(self.param.unit())
                )));
            }
        }
        Ok(())
    }

    /// The `i`-th value: `low + (high − low)·i/(count − 1)`, the last one exactly `high`.
    pub fn value(&self, i: usize) -> f64 {
        if self.count <= 1 || i == 0 {
            self.low
        } else if i + 1 >= self.count {
            self.high
        } else {
            self.low + (self.high - self.low) * i as f64 / (self.count - 1) as f64
        }
    }

    /// Distance between neighbouring values (the whole span for one value... or 1 when it is 0).
    pub fn step(&self) -> f64 {
        if self.count > 1 {
            (self.high - self.low) / (self.count - 1) as f64
        } else {
            1.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::throw::ThrowParam;

    #[test]
    fn axis_values_are_even_and_end_exactly() {
        let a = Axis {
            param: Param::Throw(ThrowParam::Layover),
            low: 20.0,
            high: 70.0,
            count: 51,
        };
        assert_eq!(a.value(0), 20.0);
        assert_eq!(a.value(1), 21.0);
        assert_eq!(a.value(50), 70.0);
        assert_eq!(a.step(), 1.0);
    }
}
