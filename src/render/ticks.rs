//! Axis numbers: a tick label with the decimals its step needs ([`format_tick`]) and a value
//! range padded for a chart ([`padded_range`]). The step itself is [`crate::units::nice_step`].

/// A tick label with as many decimals as the step needs.
pub(super) fn format_tick(v: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let v = if v.abs() < step * 1e-6 { 0.0 } else { v };
    format!("{v:.decimals$}")
}

/// Lower and upper ends of `values` padded by `pad` of the span, or `fallback` when empty.
pub(super) fn padded_range(
    values: impl Iterator<Item = f64>,
    pad: f64,
    fallback: (f64, f64),
) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return fallback;
    }
    let span = (hi - lo).max(1e-6);
    (lo - pad * span, hi + pad * span)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels() {
        assert_eq!(format_tick(2.0, 1.0), "2");
        assert_eq!(format_tick(0.5, 0.5), "0.5");
        assert_eq!(format_tick(-1e-12, 0.5), "0.0");
    }

    #[test]
    fn ranges_are_padded() {
        assert_eq!(
            padded_range([0.0, 10.0].into_iter(), 0.1, (0.0, 1.0)),
            (-1.0, 11.0)
        );
        assert_eq!(
            padded_range(std::iter::empty(), 0.1, (0.0, 1.0)),
            (0.0, 1.0)
        );
    }
}
