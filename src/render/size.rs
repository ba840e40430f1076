//! How big a figure is: pixels on a screen or a size on paper ([`FigureSize`], [`PrintedSize`]),
//! the least and largest sizes drawn, and the least text each allows.

/// Smallest image the figures can be drawn in (pixels).
pub const MIN_SIZE_PX: (u32, u32) = (480, 360);
/// Largest image (pixels per side): beyond this the buffer alone would be hundreds of megabytes.
pub const MAX_SIDE_PX: u32 = 8192;

/// Resolution the PDF page is laid out at: a 1200×900 figure is an 8 × 6 inch page, and a figure
/// asked for in inches is laid out at this many pixels to the inch.
pub const PDF_DPI: f32 = 150.0;

/// Least em of any text in a screen figure (image pixels).
pub const MIN_TEXT_EM_PX: f64 = 11.0;

/// A figure's size on paper (inches), for a journal column or a newsletter: the figure is laid
/// out at [`PDF_DPI`] pixels to the inch with every text at least [`MIN_PRINTED_TEXT_PT`],
/// the SVG says its width and height in inches and the PDF page is that size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrintedSize {
    /// Width (inches).
    pub width_in: f64,
    /// Height (inches).
    pub height_in: f64,
}

/// The least text size of a figure given a printed size (points): a journal's smallest legible
/// type.
pub const MIN_PRINTED_TEXT_PT: f64 = 7.0;

impl PrintedSize {
    /// The pixels the figure is laid out in: [`PDF_DPI`] to the inch.
    pub fn pixels(self) -> (u32, u32) {
        let px = |inches: f64| (inches * PDF_DPI as f64).round() as u32;
        (px(self.width_in), px(self.height_in))
    }

    /// The smallest printed size that is laid out in at least [`MIN_SIZE_PX`] (inches).
    pub fn min_in() -> (f64, f64) {
        let dpi = PDF_DPI as f64;
        (MIN_SIZE_PX.0 as f64 / dpi, MIN_SIZE_PX.1 as f64 / dpi)
    }
}

/// A figure's size as asked for: pixels on a screen, or a size on paper ([`PrintedSize`]: laid
/// out in its [`PrintedSize::pixels`], every text at least [`MIN_PRINTED_TEXT_PT`], the SVG and
/// PDF that size). Every figure takes it: the flight figures through [`FigureOptions`](super::options::FigureOptions), the map
/// and the scatter directly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FigureSize {
    /// Width and height in pixels.
    Pixels(u32, u32),
    /// A size on paper.
    Printed(PrintedSize),
}

impl FigureSize {
    /// The pixels the figure is laid out in.
    pub fn pixels(self) -> (u32, u32) {
        match self {
            FigureSize::Pixels(w, h) => (w, h),
            FigureSize::Printed(p) => p.pixels(),
        }
    }

    /// The size on paper, when one was asked for.
    pub fn printed(self) -> Option<PrintedSize> {
        match self {
            FigureSize::Pixels(..) => None,
            FigureSize::Printed(p) => Some(p),
        }
    }

    /// The least em of any text (image pixels): `MIN_TEXT_EM_PX` on screen, and
    /// [`MIN_PRINTED_TEXT_PT`] at the layout's [`PDF_DPI`] for a printed size.
    pub fn min_text_em_px(self) -> f64 {
        match self {
            FigureSize::Pixels(..) => MIN_TEXT_EM_PX,
            // A hair over, so that rounding never leaves a text at 6.999 pt.
            FigureSize::Printed(_) => MIN_PRINTED_TEXT_PT / 72.0 * PDF_DPI as f64 * 1.001,
        }
    }

    /// A drawn document given the printed size, when there is one: its width and height in
    /// inches (the view box, and so the drawing, unchanged).
    pub(super) fn sized_for_print(self, svg: String) -> String {
        let (w, h) = self.pixels();
        match self.printed() {
            None => svg,
            Some(p) => svg.replacen(
                &format!(r#"<svg width="{w}" height="{h}" "#),
                &format!(
                    r#"<svg width="{}in" height="{}in" "#,
                    crate::units::trimmed(p.width_in, 4),
                    crate::units::trimmed(p.height_in, 4)
                ),
                1,
            ),
        }
    }
}
