//! Unit conversions at the file and screen boundary.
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

/// Density: g/cm³ to kg/m³.
pub fn g_cm3_to_kg_m3(rho: f64) -> f64 {
    rho * 1e3
}

/// Millimetres to metres.
pub fn mm_to_m(mm: f64) -> f64 {
    mm * 1e-3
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        assert!((rad_to_deg(deg_to_rad(37.0)) - 37.0).abs() < 1e-12);
        assert!((rad_s_to_hz(hz_to_rad_s(21.0)) - 21.0).abs() < 1e-12);
        assert!((kg_m2_to_g_cm2(1e-7) - 1.0).abs() < 1e-12);
        assert!((m2_to_cm2(cm2_to_m2(12.0)) - 12.0).abs() < 1e-12);
    }
}
