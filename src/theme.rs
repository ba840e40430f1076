//! The one colour theme shared by the PNG figures and the terminal UI.
//!
//! Each quantity has a true colour for figures and two of the 16 standard terminal colours, one
//! for dark terminal backgrounds and one for light ones, so the terminal UI reads well over SSH
//! without true colour. Every stand-in is chosen to keep at least 3:1 contrast against its
//! background in xterm's standard palette ([`xterm_rgb`](crate::theme::xterm_rgb), [`contrast_ratio`](crate::theme::contrast_ratio)); the UI's tests
//! check that on rendered screens. Neither plotters nor ratatui is named here: each layer converts.

/// One of the 16 standard ANSI terminal colours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ansi16 {
    /// The terminal's own foreground (readable on whatever background it has).
    Default,
    /// Black.
    Black,
    /// Red.
    Red,
    /// Green.
    Green,
    /// Yellow.
    Yellow,
    /// Blue.
    Blue,
    /// Magenta.
    Magenta,
    /// Cyan.
    Cyan,
    /// Light grey.
    Gray,
    /// Dark grey.
    DarkGray,
    /// Bright red.
    LightRed,
    /// Bright green.
    LightGreen,
    /// Bright yellow.
    LightYellow,
    /// Bright blue.
    LightBlue,
    /// Bright magenta.
    LightMagenta,
    /// Bright cyan.
    LightCyan,
    /// White.
    White,
}

/// A theme colour: true colour for figures, 16-colour stand-ins for terminals.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ThemeColour {
    /// Red, green, blue.
    pub rgb: (u8, u8, u8),
    /// The stand-in on a dark terminal background.
    pub ansi: Ansi16,
    /// The stand-in on a light terminal background.
    pub ansi_light: Ansi16,
}

const fn c(r: u8, g: u8, b: u8, ansi: Ansi16, ansi_light: Ansi16) -> ThemeColour {
    ThemeColour {
        rgb: (r, g, b),
        ansi,
        ansi_light,
    }
}

/// Hess's model, where two models are drawn together (the compare figure).
pub const HESS: ThemeColour = c(31, 119, 180, Ansi16::LightBlue, Ansi16::Blue);
/// The rigid-body model, where two models are drawn together.
pub const RIGID: ThemeColour = c(214, 39, 40, Ansi16::LightRed, Ansi16::Red);
/// The flight path (when not coloured by time).
pub const PATH: ThemeColour = c(31, 119, 180, Ansi16::LightBlue, Ansi16::Blue);
/// The path's shadow on the ground.
pub const SHADOW: ThemeColour = c(150, 150, 150, Ansi16::DarkGray, Ansi16::DarkGray);
/// Stand-up angle.
pub const STAND_UP: ThemeColour = c(214, 39, 40, Ansi16::LightRed, Ansi16::Red);
/// Direction.
pub const DIRECTION: ThemeColour = c(44, 160, 44, Ansi16::LightGreen, Ansi16::Blue);
/// Elevation.
pub const ELEVATION: ThemeColour = c(148, 103, 189, Ansi16::LightMagenta, Ansi16::Magenta);
/// Incidence.
pub const INCIDENCE: ThemeColour = c(255, 127, 14, Ansi16::Yellow, Ansi16::DarkGray);
/// Spin.
pub const SPIN: ThemeColour = c(23, 190, 207, Ansi16::LightCyan, Ansi16::Blue);
/// Speed.
pub const SPEED: ThemeColour = c(188, 80, 144, Ansi16::LightMagenta, Ansi16::Magenta);
/// Height.
pub const HEIGHT: ThemeColour = c(31, 119, 180, Ansi16::LightBlue, Ansi16::Blue);
/// The catch band (0.5–2.5 m up) in the side figure.
pub const CATCH_BAND: ThemeColour = c(225, 240, 225, Ansi16::Green, Ansi16::DarkGray);
/// The release height line in the side figure.
pub const RELEASE_HEIGHT: ThemeColour = c(110, 110, 110, Ansi16::Gray, Ansi16::DarkGray);
/// The centre of mass in the plan figure.
pub const COM: ThemeColour = c(20, 20, 20, Ansi16::Default, Ansi16::Default);
/// The principal axes in the plan figure.
pub const PRINCIPAL_AXIS: ThemeColour = c(90, 110, 160, Ansi16::LightBlue, Ansi16::Blue);
/// Text, axes and outlines in figures.
pub const INK: ThemeColour = c(35, 35, 35, Ansi16::Default, Ansi16::Default);
/// Grid lines in figures.
pub const GRID: ThemeColour = c(225, 225, 225, Ansi16::DarkGray, Ansi16::DarkGray);
/// A figure's background.
pub const PAPER: ThemeColour = c(255, 255, 255, Ansi16::Default, Ansi16::Default);
/// The ground of the field figures.
pub const GROUND: ThemeColour = c(243, 246, 238, Ansi16::Green, Ansi16::DarkGray);
/// Accuracy circles (2–10 m).
pub const ACCURACY_CIRCLE: ThemeColour = c(120, 170, 120, Ansi16::Green, Ansi16::DarkGray);
/// Aussie-round lines (20–50 m).
pub const AUSSIE_LINE: ThemeColour = c(190, 170, 110, Ansi16::Yellow, Ansi16::Magenta);
/// The wind arrow.
pub const WIND: ThemeColour = c(70, 130, 200, Ansi16::Cyan, Ansi16::Blue);
/// The thrower.
pub const THROWER: ThemeColour = c(40, 40, 40, Ansi16::Default, Ansi16::Default);
/// The range point.
pub const RANGE_POINT: ThemeColour = c(230, 120, 0, Ansi16::Yellow, Ansi16::Magenta);
/// The landing point.
pub const LANDING: ThemeColour = c(200, 0, 0, Ansi16::LightRed, Ansi16::Red);
/// Leading edges in the plan figure.
pub const LEADING_EDGE: ThemeColour = c(200, 40, 40, Ansi16::Red, Ansi16::Red);
/// Foil elements in the plan figure.
pub const ELEMENT: ThemeColour = c(205, 170, 125, Ansi16::Yellow, Ansi16::DarkGray);

/// The terminal UI's faint text: labels, units, ranges, axes.
pub const UI_DIM: ThemeColour = c(127, 127, 127, Ansi16::DarkGray, Ansi16::DarkGray);
/// The terminal UI's selected slider, knob and tab.
pub const UI_ACCENT: ThemeColour = c(0, 150, 170, Ansi16::LightCyan, Ansi16::Blue);
/// The terminal UI's key hints.
pub const UI_KEY: ThemeColour = c(205, 205, 0, Ansi16::Yellow, Ansi16::Magenta);
/// A boomerang that comes back within reach (3 m), and a save that worked.
pub const UI_GOOD: ThemeColour = c(0, 160, 0, Ansi16::LightGreen, Ansi16::Blue);
/// A boomerang that comes back within 10 m.
pub const UI_FAIR: ThemeColour = c(205, 205, 0, Ansi16::Yellow, Ansi16::Magenta);
/// A boomerang that comes back farther, and errors.
pub const UI_POOR: ThemeColour = c(220, 0, 0, Ansi16::LightRed, Ansi16::Red);
/// The background of the active tab (its text is [`UI_ON_ACCENT`]).
pub const UI_TAB: ThemeColour = c(0, 150, 170, Ansi16::Cyan, Ansi16::Blue);
/// Text on [`UI_TAB`].
pub const UI_ON_ACCENT: ThemeColour = c(0, 0, 0, Ansi16::Black, Ansi16::White);
/// Frames of overlays (help, prompts, questions).
pub const UI_OVERLAY: ThemeColour = c(205, 205, 0, Ansi16::Yellow, Ansi16::Magenta);

/// xterm's standard palette for a stand-in (`Default` stands for `background`'s opposite).
pub fn xterm_rgb(a: Ansi16, light_background: bool) -> (u8, u8, u8) {
    match a {
        Ansi16::Default => {
            if light_background {
                (0, 0, 0)
            } else {
                (255, 255, 255)
            }
        }
        Ansi16::Black => (0, 0, 0),
        Ansi16::Red => (205, 0, 0),
        Ansi16::Green => (0, 205, 0),
        Ansi16::Yellow => (205, 205, 0),
        Ansi16::Blue => (0, 0, 238),
        Ansi16::Magenta => (205, 0, 205),
        Ansi16::Cyan => (0, 205, 205),
        Ansi16::Gray => (229, 229, 229),
        Ansi16::DarkGray => (127, 127, 127),
        Ansi16::LightRed => (255, 0, 0),
        Ansi16::LightGreen => (0, 255, 0),
        Ansi16::LightYellow => (255, 255, 0),
        Ansi16::LightBlue => (92, 92, 255),
        Ansi16::LightMagenta => (255, 0, 255),
        Ansi16::LightCyan => (0, 255, 255),
        Ansi16::White => (255, 255, 255),
    }
}

/// The one sRGB transfer rule (IEC 61966-2-1), used by the terminal UI's contrast checks and the
/// figures' colour science alike: an 8-bit channel to linear light (0 to 1). Its threshold is the
/// standard's 0.04045; WCAG 2.0 printed 0.03928, which no 8-bit value can tell apart (10/255 ≈
/// 0.0392 lies below both, 11/255 ≈ 0.0431 above both), so every contrast ratio is the same.
pub fn srgb_to_linear(c: u8) -> f64 {
    let c = f64::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear light (clamped to 0–1) back to an 8-bit sRGB channel: the inverse of
/// [`srgb_to_linear`], rounded.
pub fn linear_to_srgb(v: f64) -> u8 {
    let v = v.clamp(0.0, 1.0);
    let c = if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    };
    (c * 255.0).round() as u8
}

/// WCAG 2's relative luminance of an sRGB colour (0 black to 1 white).
pub fn luminance((r, g, b): (u8, u8, u8)) -> f64 {
    0.2126 * srgb_to_linear(r) + 0.7152 * srgb_to_linear(g) + 0.0722 * srgb_to_linear(b)
}

/// WCAG 2 contrast ratio of two sRGB colours (1 to 21).
pub fn contrast_ratio(a: (u8, u8, u8), b: (u8, u8, u8)) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// The colour at `s` ∈ [0, 1] along evenly spaced `stops`, mixed linearly between neighbours
/// (a non-finite `s` is the first stop).
fn ramp(stops: &[(u8, u8, u8)], s: f64) -> (u8, u8, u8) {
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = s * (stops.len() - 1) as f64;
    let i = (x.floor() as usize).min(stops.len() - 2);
    let f = x - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (stops[i], stops[i + 1]);
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Colour of a path point at `s` ∈ [0, 1] of the flight time: blue at release through green and
/// yellow to red at the end (a perceptually ordered ramp, readable in grey).
pub fn time_ramp(s: f64) -> (u8, u8, u8) {
    const STOPS: [(u8, u8, u8); 5] = [
        (48, 18, 140),
        (33, 102, 172),
        (40, 170, 120),
        (220, 200, 40),
        (210, 50, 30),
    ];
    ramp(&STOPS, s)
}

/// Map cells whose flight fell short: no colour of the value ramp.
pub const FELL_SHORT: ThemeColour = c(200, 200, 200, Ansi16::DarkGray, Ansi16::DarkGray);
/// Map cells whose flight has no value (not down, or no landing for `landing`).
pub const NO_VALUE: ThemeColour = c(238, 238, 238, Ansi16::Gray, Ansi16::LightBlue);
/// Map cells and scatter throws whose flight diverged.
pub const DIVERGED: ThemeColour = c(90, 20, 60, Ansi16::Magenta, Ansi16::LightRed);
/// The outline of the map cells caught within 2 m.
pub const CAUGHT_OUTLINE: ThemeColour = c(20, 20, 20, Ansi16::White, Ansi16::Black);
/// Catch points of a scatter.
pub const CATCH_POINT: ThemeColour = c(20, 120, 60, Ansi16::LightGreen, Ansi16::Blue);

/// Colour of a map value at `s` ∈ [0, 1] of the key: dark violet (least, or worst) through blue
/// and green to yellow (most, or best), perceptually ordered and readable in grey.
pub fn value_ramp(s: f64) -> (u8, u8, u8) {
    const STOPS: [(u8, u8, u8); 5] = [
        (68, 1, 84),
        (59, 82, 139),
        (33, 145, 140),
        (94, 201, 98),
        (253, 231, 37),
    ];
    ramp(&STOPS, s)
}

/// The terminal UI's map: caught within 2 m.
pub const MAP_CAUGHT_2: ThemeColour = c(0, 160, 0, Ansi16::LightGreen, Ansi16::Blue);
/// The terminal UI's map: caught within 5 m.
pub const MAP_CAUGHT_5: ThemeColour = c(205, 205, 0, Ansi16::Yellow, Ansi16::Magenta);
/// The terminal UI's map: caught within 10 m.
pub const MAP_CAUGHT_10: ThemeColour = c(230, 120, 0, Ansi16::LightRed, Ansi16::Red);
/// The terminal UI's map: caught farther out, or landed.
pub const MAP_FAR: ThemeColour = c(31, 119, 180, Ansi16::LightBlue, Ansi16::DarkGray);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wcag_threshold_and_the_standard_agree_on_every_byte() {
        // WCAG 2.0's 0.03928 and IEC 61966-2-1's 0.04045 put every 8-bit value on the same side,
        // so the one rule gives the ratios either would.
        for n in 0..=255u8 {
            let c = f64::from(n) / 255.0;
            assert_eq!(c <= 0.03928, c <= 0.04045, "{n}");
        }
        assert!((contrast_ratio((0, 0, 0), (255, 255, 255)) - 21.0).abs() < 1e-12);
        for n in [0u8, 10, 11, 128, 255] {
            assert_eq!(linear_to_srgb(srgb_to_linear(n)), n);
        }
    }
}
