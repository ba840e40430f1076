//! The figures' colours for quantities and series, chosen to read in print, in grey and with a
//! colour-vision deficiency, and the colour science that checks them.
//!
//! * Time along a path is coloured by **viridis** (matplotlib's, sampled at nine stops), whose
//!   CIELAB lightness rises monotonically from release to the end of the flight, so the order of
//!   times reads in grey too. The ramp stops at 0.85 of viridis: its last, pale yellow eighth
//!   would vanish on the light ground.
//! * Series drawn together are taken from the **Okabe–Ito** palette (Okabe & Ito, *Color
//!   Universal Design*, 2008), each with its own dash pattern (`lines::Dash`) or
//!   marker, so two lines never depend on hue alone.
//! * [`deuteranopia`] simulates the commonest colour-vision deficiency with Machado, Oliveira &
//!   Fernandes's matrix (IEEE TVCG 15(6), 2009, severity 1.0, applied in linear sRGB), and
//!   [`lab`] gives CIELAB (D65) so that the distance between two simulated colours ([`delta_e`],
//!   CIE76) can be checked: the figure tests hold every chart's series apart by a least ΔE.
//!
//! The terminal UI keeps its own colours in [`crate::theme`]; the figures take those they share
//! with it (ink, paper, grid, ground, the field's circles) from there.

// The one sRGB rule (in the theme, shared with the terminal UI's contrast checks).
pub use crate::theme::{contrast_ratio, luminance};
use crate::theme::{linear_to_srgb as from_linear, srgb_to_linear as to_linear};

/// An RGB colour, 0–255 per channel.
pub type Rgb = (u8, u8, u8);

/// Okabe–Ito black.
pub const OI_BLACK: Rgb = (0, 0, 0);
/// Okabe–Ito orange.
pub const OI_ORANGE: Rgb = (230, 159, 0);
/// Okabe–Ito sky blue.
pub const OI_SKY_BLUE: Rgb = (86, 180, 233);
/// Okabe–Ito bluish green.
pub const OI_BLUISH_GREEN: Rgb = (0, 158, 115);
/// Okabe–Ito yellow.
pub const OI_YELLOW: Rgb = (240, 228, 66);
/// Okabe–Ito blue.
pub const OI_BLUE: Rgb = (0, 114, 178);
/// Okabe–Ito vermillion.
pub const OI_VERMILLION: Rgb = (213, 94, 0);
/// Okabe–Ito reddish purple.
pub const OI_REDDISH_PURPLE: Rgb = (204, 121, 167);

/// The accuracy circles of every figure's field: a neutral mid grey, apart in hue from the
/// catch and the path (rings in green merged with the catch marker and the path's last seconds,
/// viridis ending in green: what a thrower looks at most).
pub const ACCURACY_GREY: Rgb = (150, 150, 150);

/// matplotlib's viridis at 0, 1/8, …, 1.
const VIRIDIS: [Rgb; 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// The share of viridis the time ramp uses.
const TIME_END: f64 = 0.85;

/// viridis at `s` ∈ [0, 1] (clamped; a non-finite `s` is 0), mixed linearly between stops.
pub fn viridis(s: f64) -> Rgb {
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = s * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Colour of a path point at `s` ∈ [0, 1] of the flight time: dark violet at release to green
/// at the end, lightness rising all the way.
pub fn time_ramp(s: f64) -> Rgb {
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    viridis(s * TIME_END)
}

/// The least contrast coloured text keeps on the paper: WCAG's 4.5:1 for body text. A series'
/// own colour (Okabe–Ito orange is 2.0:1 on white) reads as a line but not as small text.
pub const TEXT_CONTRAST: f64 = 4.5;

/// `c` darkened (towards black in linear light, its hue kept) just enough for text on `paper`
/// to reach [`TEXT_CONTRAST`]; `c` itself when it already does.
pub fn text_shade(c: Rgb, paper: Rgb) -> Rgb {
    if contrast_ratio(c, paper) >= TEXT_CONTRAST {
        return c;
    }
    let v = [to_linear(c.0), to_linear(c.1), to_linear(c.2)];
    let at = |k: f64| {
        (
            from_linear(v[0] * k),
            from_linear(v[1] * k),
            from_linear(v[2] * k),
        )
    };
    // Bisection on the scale of linear light: contrast falls as the scale rises.
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if contrast_ratio(at(mid), paper) >= TEXT_CONTRAST {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // The rounding to 8 bits can lose a little: step down until it holds.
    let mut k = lo;
    while contrast_ratio(at(k), paper) < TEXT_CONTRAST && k > 0.0 {
        k = (k - 0.002).max(0.0);
    }
    at(k)
}

/// How `c` looks to a deuteranope (Machado et al. 2009, severity 1.0, in linear sRGB).
pub fn deuteranopia(c: Rgb) -> Rgb {
    const M: [[f64; 3]; 3] = [
        [0.367_322, 0.860_646, -0.227_968],
        [0.280_085, 0.672_501, 0.047_413],
        [-0.011_820, 0.042_940, 0.968_881],
    ];
    let v = [to_linear(c.0), to_linear(c.1), to_linear(c.2)];
    let row = |r: [f64; 3]| from_linear(r[0] * v[0] + r[1] * v[1] + r[2] * v[2]);
    (row(M[0]), row(M[1]), row(M[2]))
}

/// CIELAB (L*, a*, b*) of an sRGB colour, D65 white.
pub fn lab(c: Rgb) -> [f64; 3] {
    let (r, g, b) = (to_linear(c.0), to_linear(c.1), to_linear(c.2));
    let x = 0.412_456_4 * r + 0.357_576_1 * g + 0.180_437_5 * b;
    let y = 0.212_672_9 * r + 0.715_152_2 * g + 0.072_175_0 * b;
    let z = 0.019_333_9 * r + 0.119_192_0 * g + 0.950_304_1 * b;
    let (xn, yn, zn) = (0.950_47, 1.0, 1.088_83);
    let f = |t: f64| {
        const D: f64 = 6.0 / 29.0;
        if t > D * D * D {
            t.cbrt()
        } else {
            t / (3.0 * D * D) + 4.0 / 29.0
        }
    };
    let (fx, fy, fz) = (f(x / xn), f(y / yn), f(z / zn));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIE76 colour difference ΔE*ab of two sRGB colours.
pub fn delta_e(a: Rgb, b: Rgb) -> f64 {
    let (p, q) = (lab(a), lab(b));
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lab_of_white_black_and_grey() {
        let w = lab((255, 255, 255));
        assert!((w[0] - 100.0).abs() < 0.01 && w[1].abs() < 0.01 && w[2].abs() < 0.01);
        assert!(lab((0, 0, 0))[0].abs() < 1e-9);
        // sRGB 119 is 18.4% luminance: L* = 116·0.184^(1/3) − 16 ≈ 50.
        assert!((lab((119, 119, 119))[0] - 50.0).abs() < 0.3);
    }

    #[test]
    fn deuteranopia_keeps_greys_and_merges_red_with_green() {
        // Each row of Machado's matrix sums to 1: greys are unchanged (to rounding).
        for v in [0u8, 60, 128, 200, 255] {
            let d = deuteranopia((v, v, v));
            assert!(
                [d.0, d.1, d.2].iter().all(|c| c.abs_diff(v) <= 1),
                "{v}: {d:?}"
            );
        }
        // The red and green the old angle chart used become near one olive.
        let (red, green) = ((214, 39, 40), (44, 160, 44));
        assert!(delta_e(red, green) > 60.0);
        assert!(
            delta_e(deuteranopia(red), deuteranopia(green)) < 15.0,
            "{}",
            delta_e(deuteranopia(red), deuteranopia(green))
        );
    }

    #[test]
    fn the_time_ramp_rises_in_lightness() {
        let mut last = f64::NEG_INFINITY;
        for i in 0..=200 {
            let l = lab(time_ramp(i as f64 / 200.0))[0];
            assert!(l > last, "at {i}/200: L* {l} after {last}");
            last = l;
        }
    }
}
