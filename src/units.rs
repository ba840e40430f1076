//! Unit conversions at the file and screen boundary, and how a number is written there.
//!
//! Everything inside the physics is SI (m, kg, s, rad). Files, flags and screens speak the
//! throwers' and makers' units: grams, centimetres, degrees and hertz. This is the one place
//! that converts between them.

use std::f64::consts::PI;

/// Degrees to radians.
pub fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Radians to degrees.
pub fn rad_to_deg(rad: f64) -> f64 {
    rad.to_degrees()
}

/// Centimetres to metres.
pub fn cm_to_m(cm: f64) -> f64 {
    cm * 1e-2
}

/// Metres to centimetres.
pub fn m_to_cm(m: f64) -> f64 {
    m * 1e2
}

/// Square centimetres to square metres.
pub fn cm2_to_m2(cm2: f64) -> f64 {
    cm2 * 1e-4
}

/// Square metres to square centimetres.
pub fn m2_to_cm2(m2: f64) -> f64 {
    m2 * 1e4
}

/// Grams to kilograms.
pub fn g_to_kg(g: f64) -> f64 {
    g * 1e-3
}

/// Kilograms to grams.
pub fn kg_to_g(kg: f64) -> f64 {
    kg * 1e3
}

/// Moment of inertia: kg·m² to g·cm².
pub fn kg_m2_to_g_cm2(i: f64) -> f64 {
    i * 1e7
}

/// Spin rate: revolutions per second to rad/s.
pub fn hz_to_rad_s(hz: f64) -> f64 {
    2.0 * PI * hz
}

/// Spin rate: rad/s to revolutions per second.
pub fn rad_s_to_hz(rad_s: f64) -> f64 {
    rad_s / (2.0 * PI)
}

/// Millimetres to centimetres.
pub fn mm_to_cm(mm: f64) -> f64 {
    mm * 0.1
}

/// Inches to centimetres (the international inch, exactly 2.54 cm).
pub fn in_to_cm(inches: f64) -> f64 {
    inches * 2.54
}

/// Metres to millimetres.
pub fn m_to_mm(m: f64) -> f64 {
    m * 1e3
}

// Writing numbers. The library's own error messages (allowed ranges, refused values) need
// them as much as `present` does, so they live here, below both.

/// A number as a person would write it: no trailing `.0` noise, no exponent for common sizes.
pub fn fmt_num(v: f64) -> String {
    if v.is_finite() && v != 0.0 && !(1e-4..1e15).contains(&v.abs()) {
        format!("{v:e}")
    } else if v == v.trunc() && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

/// `v` with `decimals` decimals, never `-0` (nor `-0.0`): a value that rounds to zero is zero,
/// as a thrower would write it.
pub fn fixed(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// `v` with at most `decimals` decimals, trailing zeros dropped and never `-0`: `2`, `2.5`,
/// `0.05` (three decimals) — a tick label, a search bound.
pub fn trimmed(v: f64, decimals: usize) -> String {
    let text = fixed(v, decimals);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// A readable axis step: 1, 2 or 5 times a power of ten, the least at least `raw` (a hair under
/// counts, so float noise in `raw` never doubles the step); 1 when `raw` is not a positive
/// number. The one "nice step" of the figures' ticks, their keys and the terminal UI's plots.
pub fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * p)
        .find(|s| *s >= raw * (1.0 - 1e-9))
        .unwrap_or(10.0 * p)
}

/// A number already written, with its unit: `4.2°` (no space before a degree sign), `3.1 m/s`,
/// `1.5` (no unit).
pub fn with_unit(number: &str, unit: &str) -> String {
    let sep = if unit == "°" || unit.is_empty() {
        ""
    } else {
        " "
    };
    format!("{number}{sep}{unit}")
}

/// The unit after a space, as the terminal UI's columns write every unit, the degree sign
/// too (` Hz`, ` °`); nothing for no unit.
pub fn spaced_unit(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps() {
        assert_eq!(nice_step(0.3), 0.5);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(nice_step(1.2), 2.0);
        assert_eq!(nice_step(4.0), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert_eq!(nice_step(f64::NAN), 1.0);
    }

    #[test]
    fn round_trips() {
        assert!((rad_to_deg(deg_to_rad(37.0)) - 37.0).abs() < 1e-12);
        assert!((rad_s_to_hz(hz_to_rad_s(21.0)) - 21.0).abs() < 1e-12);
        assert!((kg_m2_to_g_cm2(1e-7) - 1.0).abs() < 1e-12);
        assert!((m2_to_cm2(cm2_to_m2(12.0)) - 12.0).abs() < 1e-12);
    }

    #[test]
    fn numbers_are_written_without_noise() {
        assert_eq!(fmt_num(10.0), "10");
        assert_eq!(fmt_num(0.25), "0.25");
        assert_eq!(fmt_num(1e-5), "1e-5");
        assert_eq!(fixed(-0.04, 1), "0.0");
        assert_eq!(fixed(-0.06, 1), "-0.1");
        assert_eq!(trimmed(2.0, 3), "2");
        assert_eq!(trimmed(2.5, 3), "2.5");
        assert_eq!(trimmed(0.0504, 3), "0.05");
        assert_eq!(trimmed(-0.0001, 3), "0");
        assert_eq!(trimmed(-1.25, 3), "-1.25");
        assert_eq!(trimmed(120.0, 0), "120");
        assert_eq!(with_unit("4.2", "°"), "4.2°");
        assert_eq!(with_unit("3.1", "m/s"), "3.1 m/s");
        assert_eq!(with_unit("1.5", ""), "1.5");
        assert_eq!(spaced_unit("°"), " °");
        assert_eq!(spaced_unit(""), "");
    }
}
