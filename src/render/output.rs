//! The one figure trait ([`Render`]): a figure draws itself once, as an SVG document at its
//! pixel size, and the trait gives every output from that one drawing — the RGB image (resvg),
//! the PNG, the SVG (sized in inches for a printed size) and the PDF (svg2pdf) — so the formats
//! show one picture and no figure writes its own wrappers.

use image::RgbImage;

use super::error::RenderError;
use super::size::FigureSize;
use super::vector;

/// A figure that can be drawn: what it shows (`self`) and how ([`Render::Options`]).
pub trait Render {
    /// What the figure is drawn with besides what it shows: the flight figures, compare and
    /// solid take [`FigureOptions`](crate::render::FigureOptions), map and scatter a
    /// [`FigureSize`].
    type Options;

    /// The size `options` ask for.
    fn size(options: &Self::Options) -> FigureSize;

    /// Draws the figure once, as an SVG document of [`FigureSize::pixels`] (drawn at
    /// [`vector::SUPERSAMPLE`] times that inside its view box), text in DejaVu Sans: what every
    /// output below is made from.
    fn draw_svg(&self, options: &Self::Options) -> Result<String, RenderError>;

    /// The figure as RGB pixels: its drawing rasterised by resvg.
    fn rgb(&self, options: &Self::Options) -> Result<RgbImage, RenderError> {
        vector::rasterise(&self.draw_svg(options)?)
    }

    /// The figure as PNG bytes.
    fn png(&self, options: &Self::Options) -> Result<Vec<u8>, RenderError> {
        encode_png(&self.rgb(options)?)
    }

    /// The figure as an SVG document: its drawing, sized in inches when a printed size was
    /// asked for (the view box, and so the drawing, unchanged).
    fn svg(&self, options: &Self::Options) -> Result<String, RenderError> {
        Ok(Self::size(options).sized_for_print(self.draw_svg(options)?))
    }

    /// The figure as a one-page PDF: vector paths and text in the embedded DejaVu Sans, the page
    /// [`PDF_DPI`](super::size::PDF_DPI) pixels to the inch.
    fn pdf(&self, options: &Self::Options) -> Result<Vec<u8>, RenderError> {
        vector::to_pdf(&self.draw_svg(options)?)
    }
}

/// Encodes an image as PNG bytes.
pub fn encode_png(image: &RgbImage) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    image
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| RenderError::Encode(e.to_string()))?;
    Ok(bytes)
}
