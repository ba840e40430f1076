//! The one colour theme shared by the PNG figures and the terminal UI.
//!
//! Each quantity has a true colour for figures and one of the 16 standard terminal colours, so
//! the terminal UI reads well over SSH without true colour. Neither plotters nor ratatui is named
//! here: each layer converts.

/// One of the 16 standard ANSI terminal colours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ansi16 {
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

/// A theme colour: true colour for figures, a 16-colour stand-in for terminals.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ThemeColour {
    /// Red, green, blue.
    pub rgb: (u8, u8, u8),
    /// The terminal's stand-in.
    pub ansi: Ansi16,
}

const fn c(r: u8, g: u8, b: u8, ansi: Ansi16) -> ThemeColour {
    ThemeColour {
        rgb: (r, g, b),
        ansi,
    }
}

/// Hess's model, where two models are drawn together (the compare figure).
pub const HESS: ThemeColour = c(31, 119, 180, Ansi16::LightBlue);
/// The rigid-body model, where two models are drawn together.
pub const RIGID: ThemeColour = c(214, 39, 40, Ansi16::LightRed);
/// The flight path (when not coloured by time).
pub const PATH: ThemeColour = c(31, 119, 180, Ansi16::LightBlue);
/// The path's shadow on the ground.
pub const SHADOW: ThemeColour = c(150, 150, 150, Ansi16::DarkGray);
/// Stand-up angle.
pub const STAND_UP: ThemeColour = c(214, 39, 40, Ansi16::LightRed);
/// Direction.
pub const DIRECTION: ThemeColour = c(44, 160, 44, Ansi16::LightGreen);
/// Elevation.
pub const ELEVATION: ThemeColour = c(148, 103, 189, Ansi16::LightMagenta);
/// Incidence.
pub const INCIDENCE: ThemeColour = c(255, 127, 14, Ansi16::LightYellow);
/// Spin.
pub const SPIN: ThemeColour = c(23, 190, 207, Ansi16::LightCyan);
/// Speed.
pub const SPEED: ThemeColour = c(188, 80, 144, Ansi16::Magenta);
/// Height.
pub const HEIGHT: ThemeColour = c(31, 119, 180, Ansi16::LightBlue);
/// The catch band (0.5–2.5 m up) in the side figure.
pub const CATCH_BAND: ThemeColour = c(225, 240, 225, Ansi16::Green);
/// The release height line in the side figure.
pub const RELEASE_HEIGHT: ThemeColour = c(110, 110, 110, Ansi16::Gray);
/// The centre of mass in the plan figure.
pub const COM: ThemeColour = c(20, 20, 20, Ansi16::White);
/// The principal axes in the plan figure.
pub const PRINCIPAL_AXIS: ThemeColour = c(90, 110, 160, Ansi16::LightBlue);
/// Text, axes and outlines in figures.
pub const INK: ThemeColour = c(35, 35, 35, Ansi16::White);
/// Grid lines in figures.
pub const GRID: ThemeColour = c(225, 225, 225, Ansi16::DarkGray);
/// A figure's background.
pub const PAPER: ThemeColour = c(255, 255, 255, Ansi16::White);
/// The ground of the field figures.
pub const GROUND: ThemeColour = c(243, 246, 238, Ansi16::Green);
/// Accuracy circles (2–10 m).
pub const ACCURACY_CIRCLE: ThemeColour = c(120, 170, 120, Ansi16::Green);
/// Aussie-round lines (20–50 m).
pub const AUSSIE_LINE: ThemeColour = c(190, 170, 110, Ansi16::Yellow);
/// The wind arrow.
pub const WIND: ThemeColour = c(70, 130, 200, Ansi16::Cyan);
/// The thrower.
pub const THROWER: ThemeColour = c(40, 40, 40, Ansi16::White);
/// The range point.
pub const RANGE_POINT: ThemeColour = c(230, 120, 0, Ansi16::Yellow);
/// The landing point.
pub const LANDING: ThemeColour = c(200, 0, 0, Ansi16::Red);
/// Leading edges in the plan figure.
pub const LEADING_EDGE: ThemeColour = c(200, 40, 40, Ansi16::Red);
/// Foil elements in the plan figure.
pub const ELEMENT: ThemeColour = c(205, 170, 125, Ansi16::Yellow);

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
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = s * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Map cells whose flight fell short: no colour of the value ramp.
pub const FELL_SHORT: ThemeColour = c(200, 200, 200, Ansi16::DarkGray);
/// Map cells whose flight has no value (not down, or no landing for `landing`).
pub const NO_VALUE: ThemeColour = c(238, 238, 238, Ansi16::Gray);
/// Map cells and scatter throws whose flight diverged.
pub const DIVERGED: ThemeColour = c(90, 20, 60, Ansi16::Magenta);
/// The outline of the map cells caught within 2 m.
pub const CAUGHT_OUTLINE: ThemeColour = c(20, 20, 20, Ansi16::White);
/// Catch points of a scatter.
pub const CATCH_POINT: ThemeColour = c(20, 120, 60, Ansi16::LightGreen);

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
    let s = if s.is_finite() {
        s.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = s * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}
