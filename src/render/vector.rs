//! The one drawing path of every figure: plotters draws it once as SVG at [`SUPERSAMPLE`] times
//! the target size (plotters' backends take whole pixels, so coordinates then resolve a quarter
//! of a target pixel), the document is given the target size with a view box, and that one
//! document is the SVG output, is rasterised by resvg (anti-aliased, sub-pixel geometry) into the
//! PNG, and is converted by svg2pdf into the PDF. PNG, SVG and PDF therefore show one picture.
//!
//! Text is DejaVu Sans from the `dejavu` crate in every output: plotters measures it with the
//! same font (registered in [`super::font`]), resvg and svg2pdf read it from a font database that
//! holds only the bundled regular and bold faces, and the PDF embeds it. No machine font is ever
//! looked up, so the pixels are the same on every machine and every run.

use std::sync::{Arc, OnceLock};

use image::RgbImage;
use plotters::coord::Shift;
use plotters::prelude::*;
use resvg::tiny_skia;
use resvg::usvg;

use super::RenderError;
use super::font;

/// How many times the target size the vector drawing is made at.
pub const SUPERSAMPLE: u32 = 4;

/// Resolution the PDF page is laid out at: a 1200×900 figure is an 8 × 6 inch page.
pub const PDF_DPI: f32 = 150.0;

/// The font database resvg and svg2pdf read: the bundled DejaVu Sans, regular and bold, and
/// nothing else, built once per process.
fn fonts() -> Arc<usvg::fontdb::Database> {
    static FONTS: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = usvg::fontdb::Database::new();
            db.load_font_data(dejavu::sans::regular().to_vec());
            db.load_font_data(dejavu::sans::bold().to_vec());
            db.set_sans_serif_family(font::DEJAVU);
            Arc::new(db)
        })
        .clone()
}

fn options() -> usvg::Options<'static> {
    usvg::Options {
        font_family: font::DEJAVU.to_string(),
        fontdb: fonts(),
        ..usvg::Options::default()
    }
}

/// Draws with `draw` on an SVG backend [`SUPERSAMPLE`] times `width`×`height` and returns the
/// document sized `width`×`height` (its view box the drawing's full extent). `draw` must size
/// everything for the supersampled area it is given.
pub(super) fn draw_svg(
    width: u32,
    height: u32,
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), RenderError>,
) -> Result<String, RenderError> {
    font::register();
    let (kw, kh) = (width * SUPERSAMPLE, height * SUPERSAMPLE);
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (kw, kh)).into_drawing_area();
        draw(&root)?;
        root.present()
            .map_err(|e| RenderError::Vector(e.to_string()))?;
    }
    // plotters opens with `<svg width="KW" height="KH" viewBox="0 0 KW KH" …>`: give the
    // document its target size and keep the view box.
    let head = format!(r#"<svg width="{kw}" height="{kh}" "#);
    let sized = format!(r#"<svg width="{width}" height="{height}" "#);
    Ok(text.replacen(&head, &sized, 1))
}

fn tree(svg: &str) -> Result<usvg::Tree, RenderError> {
    usvg::Tree::from_str(svg, &options()).map_err(|e| RenderError::Vector(e.to_string()))
}

/// Rasterises a document from [`draw_svg`] at its target size into RGB pixels (on the white
/// the figures are drawn over; every figure fills its own background).
pub(super) fn rasterise(svg: &str) -> Result<RgbImage, RenderError> {
    let tree = tree(svg)?;
    let size = tree.size().to_int_size();
    let (w, h) = (size.width(), size.height());
    let mut pixmap = tiny_skia::Pixmap::new(w, h).ok_or(RenderError::TooLarge {
        width: w,
        height: h,
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::identity(),
        &mut pixmap.as_mut(),
    );
    // Opaque over white: the premultiplied channels are the colour.
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    Ok(RgbImage::from_raw(w, h, rgb).expect("the pixmap has w·h pixels"))
}

/// Converts a document from [`draw_svg`] into a one-page PDF: vector paths, the text as text in
/// the embedded (subset) DejaVu Sans, the page `width / PDF_DPI` inches wide.
pub(super) fn to_pdf(svg: &str) -> Result<Vec<u8>, RenderError> {
    let tree = tree(svg)?;
    let pdf = svg2pdf::to_pdf(
        &tree,
        svg2pdf::ConversionOptions::default(),
        svg2pdf::PageOptions { dpi: PDF_DPI },
    )
    .map_err(|e| RenderError::Vector(e.to_string()))?;
    // The same bytes every run (svg2pdf's own order varies).
    super::pdf::canonical(&pdf).map_err(RenderError::Vector)
}
