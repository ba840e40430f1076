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

use super::error::RenderError;
use super::font;
pub use super::size::PDF_DPI;

/// How many times the target size the vector drawing is made at.
pub const SUPERSAMPLE: u32 = 4;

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

/// usvg's options for every document the crate draws, figures and the cutting plan alike: the
/// bundled font and nothing else.
pub(super) fn options() -> usvg::Options<'static> {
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
    Ok(with_minus_signs(&text.replacen(&head, &sized, 1)))
}

/// The minus sign: U+2212, as a printed figure sets negative numbers.
pub const MINUS: char = '\u{2212}';

/// `svg` with every hyphen-minus in its text that begins a negative number ("-10", "(-0.5",
/// "to -3") set as the minus sign (U+2212): a hyphen before a digit, or before a point and a
/// digit, not preceded by a letter or digit (so "tri-3" and "2026-01" keep their hyphens). Every
/// figure's text passes through here, tick labels and headers alike, so none prints "-10".
pub fn with_minus_signs(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len() + 64);
    let mut rest = svg;
    while let Some(open) = rest.find("<text") {
        let Some(body) = rest[open..].find('>').map(|i| open + i + 1) else {
            break;
        };
        let Some(close) = rest[body..].find("</text>").map(|i| body + i) else {
            break;
        };
        out.push_str(&rest[..body]);
        out.push_str(&minus_signs_in(&rest[body..close]));
        rest = &rest[close..];
    }
    out.push_str(rest);
    out
}

/// [`with_minus_signs`] on one text's content.
pub fn minus_signs_in(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len() + 8);
    for (i, &c) in chars.iter().enumerate() {
        let before = i.checked_sub(1).map(|j| chars[j]);
        let next = chars.get(i + 1).copied();
        let after_point = chars.get(i + 2).copied();
        let number_follows = next.is_some_and(|n| n.is_ascii_digit())
            || (next == Some('.') && after_point.is_some_and(|n| n.is_ascii_digit()));
        let word_before = before.is_some_and(|b| b.is_alphanumeric() || b == '_');
        if c == '-' && number_follows && !word_before {
            out.push(MINUS);
        } else {
            out.push(c);
        }
    }
    out
}

fn tree(svg: &str) -> Result<usvg::Tree, RenderError> {
    usvg::Tree::from_str(svg, &options()).map_err(|e| RenderError::Vector(e.to_string()))
}

/// Rasterises a document from [`draw_svg`] at its target size into RGB pixels (on the white
/// the figures are drawn over; every figure fills its own background).
pub(super) fn rasterise(svg: &str) -> Result<RgbImage, RenderError> {
    let tree = tree(svg)?;
    let size = tree.size().to_int_size();
    pixels(
        &tree,
        size.width(),
        size.height(),
        tiny_skia::Transform::identity(),
    )
}

/// Rasterises any SVG document at `scale` image pixels per unit of its size (a cutting-plan page
/// sized in millimetres at `px_per_mm · 25.4 / 96`), on white.
pub fn rasterise_scaled(svg: &str, scale: f32) -> Result<RgbImage, RenderError> {
    let tree = tree(svg)?;
    let (w, h) = (
        (tree.size().width() * scale).round() as u32,
        (tree.size().height() * scale).round() as u32,
    );
    pixels(&tree, w, h, tiny_skia::Transform::from_scale(scale, scale))
}

/// `tree` drawn by resvg through `transform` into a `w`×`h` RGB image over white.
fn pixels(
    tree: &usvg::Tree,
    w: u32,
    h: u32,
    transform: tiny_skia::Transform,
) -> Result<RgbImage, RenderError> {
    let mut pixmap = tiny_skia::Pixmap::new(w, h).ok_or(RenderError::TooLarge {
        width: w,
        height: h,
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(tree, transform, &mut pixmap.as_mut());
    // Opaque over white: the premultiplied channels are the colour.
    let rgb: Vec<u8> = pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    Ok(RgbImage::from_raw(w, h, rgb).expect("the pixmap has w·h pixels"))
}

/// Converts a document from [`draw_svg`] into a one-page PDF: vector paths, the text as text in
/// the embedded (subset) DejaVu Sans, the page `width / PDF_DPI` inches wide (a figure asked for in
/// inches or millimetres is laid out at `PDF_DPI` pixels to the inch, so its page is that size).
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
