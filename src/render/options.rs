//! Everything that decides how a flight figure looks ([`FigureOptions`]): its size, the 3-D
//! [`View`], the colours and the field's marks ([`FieldMarks`]).

use super::error::RenderError;
use super::palette::Palette;
use super::size::{FigureSize, MAX_SIDE_PX, MIN_SIZE_PX, PrintedSize};
use crate::study::events::RULES;

/// Accuracy circles of a competition field, radii around the thrower (m): the rings the rules
/// score ([`RULES`]).
pub const ACCURACY_CIRCLES_M: [f64; 5] = RULES.ring_radius_m;
/// Aussie-round lines, radii around the thrower (m): the rules' minimum range and distance lines.
pub const AUSSIE_LINES_M: [f64; 4] = RULES.aussie_lines_m();
/// Height of the thrower figure drawn for scale (m).
pub const THROWER_HEIGHT_M: f64 = 1.8;

/// What is drawn on the ground of the field figures (trajectory3d, top).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldMarks {
    /// Accuracy circles (m). Default [`ACCURACY_CIRCLES_M`].
    pub accuracy_circles_m: Vec<f64>,
    /// Aussie-round lines (m). Default [`AUSSIE_LINES_M`].
    pub aussie_lines_m: Vec<f64>,
    /// Height of the thrower figure (m). Default [`THROWER_HEIGHT_M`].
    pub thrower_height_m: f64,
}

impl Default for FieldMarks {
    fn default() -> FieldMarks {
        FieldMarks {
            accuracy_circles_m: ACCURACY_CIRCLES_M.to_vec(),
            aussie_lines_m: AUSSIE_LINES_M.to_vec(),
            thrower_height_m: THROWER_HEIGHT_M,
        }
    }
}

/// The view of the 3-D figure, in plotters' terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Tilt of the view above the ground (degrees): 0 looks along the ground, 90 straight down.
    /// Default 30°.
    pub pitch_deg: f64,
    /// Turn of the view about the vertical (degrees): 0 looks along +X from behind the thrower
    /// (the thrower faces into the wind), positive turns the viewpoint to the thrower's right.
    /// Default 30°: from behind the thrower's right shoulder.
    pub yaw_deg: f64,
}

impl View {
    /// Allowed pitch (degrees).
    pub const PITCH_DEG: (f64, f64) = (0.0, 90.0);
    /// Allowed yaw (degrees).
    pub const YAW_DEG: (f64, f64) = (-360.0, 360.0);
}

impl Default for View {
    fn default() -> View {
        View {
            pitch_deg: 30.0,
            yaw_deg: 30.0,
        }
    }
}

/// Everything that decides how a figure looks.
#[derive(Debug, Clone)]
pub struct FigureOptions {
    /// Width (pixels). Default 1200. For a [`PrintedSize`], its [`PrintedSize::pixels`].
    pub width_px: u32,
    /// Height (pixels). Default 900.
    pub height_px: u32,
    /// The size on paper, when one was asked for (`--size 3.4x2.55in`): text at least
    /// [`MIN_PRINTED_TEXT_PT`](super::size::MIN_PRINTED_TEXT_PT) and the SVG sized in inches. Default none: a screen figure.
    pub printed: Option<PrintedSize>,
    /// The 3-D view. Default [`View::default`].
    pub view: View,
    /// Colours. Default the shared theme.
    pub palette: Palette,
    /// Field marks. Default the competition field.
    pub field: FieldMarks,
}

impl Default for FigureOptions {
    fn default() -> FigureOptions {
        FigureOptions {
            width_px: 1200,
            height_px: 900,
            printed: None,
            view: View::default(),
            palette: Palette::default(),
            field: FieldMarks::default(),
        }
    }
}

impl FigureOptions {
    /// Options for a figure printed at `size`: laid out in its [`PrintedSize::pixels`].
    pub fn printed(size: PrintedSize) -> FigureOptions {
        let (width_px, height_px) = size.pixels();
        FigureOptions {
            width_px,
            height_px,
            printed: Some(size),
            ..FigureOptions::default()
        }
    }

    /// Options for a figure of `size`, the rest the defaults.
    pub fn sized(size: FigureSize) -> FigureOptions {
        match size {
            FigureSize::Pixels(width_px, height_px) => FigureOptions {
                width_px,
                height_px,
                ..FigureOptions::default()
            },
            FigureSize::Printed(p) => FigureOptions::printed(p),
        }
    }

    /// The figure's size: printed when a printed size was given, else its pixels.
    pub fn size(&self) -> FigureSize {
        match self.printed {
            Some(p) => FigureSize::Printed(p),
            None => FigureSize::Pixels(self.width_px, self.height_px),
        }
    }

    /// The least em of any text (image pixels), as [`FigureSize::min_text_em_px`].
    pub fn min_text_em_px(&self) -> f64 {
        self.size().min_text_em_px()
    }

    /// Checks the size against [`MIN_SIZE_PX`] and [`MAX_SIDE_PX`].
    pub fn check_size(width: u32, height: u32) -> Result<(), RenderError> {
        if width > MAX_SIDE_PX || height > MAX_SIDE_PX {
            return Err(RenderError::TooLarge { width, height });
        }
        if width < MIN_SIZE_PX.0 || height < MIN_SIZE_PX.1 {
            return Err(RenderError::TooSmall { width, height });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::RenderError;

    #[test]
    fn sizes_are_checked() {
        assert!(FigureOptions::check_size(640, 480).is_ok());
        assert_eq!(
            FigureOptions::check_size(100, 480),
            Err(RenderError::TooSmall {
                width: 100,
                height: 480
            })
        );
        assert_eq!(
            FigureOptions::check_size(9000, 480),
            Err(RenderError::TooLarge {
                width: 9000,
                height: 480
            })
        );
    }
}
