//! What the batch figures (map, scatter) share: sizing, the bundled font, the bitmap and SVG
//! backends and their error, so each figure only says how it draws.

use image::RgbImage;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::map::Drawn;
use super::{FigureOptions, RenderError};

/// A batch figure that can draw itself on any plotters backend.
pub(super) trait BatchFigure {
    /// Its name in error messages.
    const NAME: &'static str;
    /// Draws the whole figure on `root`.
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Drawn<DB>;
}

fn draw_error<E: std::error::Error + Send + Sync>(
    figure: &'static str,
    e: DrawingAreaErrorKind<E>,
) -> RenderError {
    RenderError::DrawBatch {
        figure,
        message: e.to_string(),
    }
}

/// Draws `fig` into a `width`×`height` RGB image.
pub(super) fn to_rgb<F: BatchFigure>(
    fig: &F,
    width: u32,
    height: u32,
) -> Result<RgbImage, RenderError> {
    FigureOptions::check_size(width, height)?;
    super::font::register();
    let mut buf = vec![0u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (width, height)).into_drawing_area();
        fig.draw_on(&root).map_err(|e| draw_error(F::NAME, e))?;
        root.present().map_err(|e| draw_error(F::NAME, e))?;
    }
    Ok(RgbImage::from_raw(width, height, buf).expect("the buffer has w·h·3 bytes"))
}

/// Draws `fig` as a `width`×`height` SVG document.
pub(super) fn to_svg<F: BatchFigure>(
    fig: &F,
    width: u32,
    height: u32,
) -> Result<String, RenderError> {
    FigureOptions::check_size(width, height)?;
    super::font::register();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (width, height)).into_drawing_area();
        fig.draw_on(&root).map_err(|e| draw_error(F::NAME, e))?;
        root.present().map_err(|e| draw_error(F::NAME, e))?;
    }
    Ok(text)
}
