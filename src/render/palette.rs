//! The colours of every figure element ([`Palette`]), by default the shared [`crate::theme`]
//! and the Okabe–Ito series colours of [`super::colours`].

use super::colours::{self, Rgb};
use crate::theme;

/// Colours of every figure element, by default the shared [`theme`].
#[derive(Debug, Clone, Copy)]
pub struct Palette {
    /// Colour of the path at a share `s` ∈ [0, 1] of the flight time (trajectory3d, top).
    /// Default [`colours::time_ramp`] (viridis).
    pub time_ramp: fn(f64) -> Rgb,
    /// The path's shadow on the ground. Default a light grey.
    pub shadow: Rgb,
    /// Stand-up angle. Default Okabe–Ito vermillion.
    pub stand_up: Rgb,
    /// Direction. Default Okabe–Ito blue.
    pub direction: Rgb,
    /// Elevation. Default Okabe–Ito bluish green.
    pub elevation: Rgb,
    /// Incidence. Default Okabe–Ito sky blue.
    pub incidence: Rgb,
    /// Spin. Default Okabe–Ito blue.
    pub spin: Rgb,
    /// Speed. Default Okabe–Ito orange.
    pub speed: Rgb,
    /// Height. Default Okabe–Ito blue.
    pub height: Rgb,
    /// The catch band. Default [`theme::CATCH_BAND`].
    pub catch_band: Rgb,
    /// The release height. Default a dark grey, dashed.
    pub release_height: Rgb,
    /// The ground of the field figures. Default [`theme::GROUND`].
    pub ground: Rgb,
    /// Accuracy circles. Default a neutral mid grey, apart in hue from the catch and the path.
    pub accuracy_circle: Rgb,
    /// Aussie-round lines. Default [`theme::AUSSIE_LINE`].
    pub aussie_line: Rgb,
    /// The wind arrow. Default [`theme::WIND`].
    pub wind: Rgb,
    /// The thrower. Default [`theme::THROWER`].
    pub thrower: Rgb,
    /// The range point. Default Okabe–Ito orange.
    pub range_point: Rgb,
    /// The landing point. Default black (Okabe–Ito), a heavy cross.
    pub landing: Rgb,
    /// The catch point. Default Okabe–Ito bluish green.
    pub catch: Rgb,
    /// Foil elements in the plan. Default [`theme::ELEMENT`].
    pub element: Rgb,
    /// Leading edges in the plan. Default [`theme::LEADING_EDGE`].
    pub leading_edge: Rgb,
    /// The COM in the plan. Default [`theme::COM`].
    pub com: Rgb,
    /// Principal axes in the plan. Default [`theme::PRINCIPAL_AXIS`].
    pub principal_axis: Rgb,
    /// Text and axes. Default [`theme::INK`].
    pub ink: Rgb,
    /// Grid lines. Default [`theme::GRID`].
    pub grid: Rgb,
    /// Background. Default [`theme::PAPER`].
    pub paper: Rgb,
    /// The compare figure's side A (Hess's model in the classic pair). Default Okabe–Ito blue.
    pub hess: Rgb,
    /// The compare figure's side B (the rigid body in the classic pair). Default Okabe–Ito
    /// vermillion.
    pub rigid: Rgb,
}

impl Palette {
    /// The colours drawn together as distinct series or marks in one chart, by chart: what a
    /// reader must tell apart (the figure tests hold them apart under deuteranopia).
    pub fn series_groups(&self) -> Vec<(&'static str, Vec<(&'static str, Rgb)>)> {
        vec![
            (
                "angles",
                vec![
                    ("stand-up", self.stand_up),
                    ("direction", self.direction),
                    ("elevation", self.elevation),
                    ("incidence", self.incidence),
                ],
            ),
            (
                "spin-speed",
                vec![("spin", self.spin), ("speed", self.speed)],
            ),
            (
                "height, side",
                vec![
                    ("height", self.height),
                    ("release height", self.release_height),
                    ("range point", self.range_point),
                    ("catch", self.catch),
                    ("landing", self.landing),
                ],
            ),
            (
                "top, trajectory3d",
                vec![
                    ("range point", self.range_point),
                    ("catch", self.catch),
                    ("landing", self.landing),
                ],
            ),
            (
                "compare",
                vec![("Hess", self.hess), ("rigid body", self.rigid)],
            ),
        ]
    }
}

impl Default for Palette {
    fn default() -> Palette {
        Palette {
            time_ramp: colours::time_ramp,
            shadow: (200, 200, 200),
            stand_up: colours::OI_VERMILLION,
            direction: colours::OI_BLUE,
            elevation: colours::OI_BLUISH_GREEN,
            incidence: colours::OI_SKY_BLUE,
            spin: colours::OI_BLUE,
            speed: colours::OI_ORANGE,
            height: colours::OI_BLUE,
            catch_band: theme::CATCH_BAND.rgb,
            release_height: (70, 70, 70),
            ground: theme::GROUND.rgb,
            accuracy_circle: colours::ACCURACY_GREY,
            aussie_line: theme::AUSSIE_LINE.rgb,
            wind: theme::WIND.rgb,
            thrower: theme::THROWER.rgb,
            range_point: colours::OI_ORANGE,
            landing: colours::OI_BLACK,
            catch: colours::OI_BLUISH_GREEN,
            element: theme::ELEMENT.rgb,
            leading_edge: theme::LEADING_EDGE.rgb,
            com: theme::COM.rgb,
            principal_axis: theme::PRINCIPAL_AXIS.rgb,
            ink: theme::INK.rgb,
            grid: theme::GRID.rgb,
            paper: theme::PAPER.rgb,
            hess: colours::OI_BLUE,
            rigid: colours::OI_VERMILLION,
        }
    }
}
