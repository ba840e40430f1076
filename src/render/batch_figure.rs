//! What the batch figures (map, scatter) share: sizing, the header and legend row, and the one
//! vector drawing path ([`super::vector`]) with its error, so each figure only says how it draws.

use image::RgbImage;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::font::FAMILY;
use super::layout::{Sizes, fit_line};
use super::vector::{self, SUPERSAMPLE};
use super::{FigureOptions, RenderError, Rgb};
use crate::theme;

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

/// Draws `fig` into a `width`×`height` RGB image: its SVG ([`to_svg`]) rasterised.
pub(super) fn to_rgb<F: BatchFigure>(
    fig: &F,
    width: u32,
    height: u32,
) -> Result<RgbImage, RenderError> {
    vector::rasterise(&to_svg(fig, width, height)?)
}

/// Draws `fig` as a `width`×`height` SVG document.
pub(super) fn to_svg<F: BatchFigure>(
    fig: &F,
    width: u32,
    height: u32,
) -> Result<String, RenderError> {
    FigureOptions::check_size(width, height)?;
    vector::draw_svg(width, height, |root| {
        fig.draw_on(root).map_err(|e| draw_error(F::NAME, e))
    })
}

/// Draws `fig` as a one-page PDF.
pub(super) fn to_pdf<F: BatchFigure>(
    fig: &F,
    width: u32,
    height: u32,
) -> Result<Vec<u8>, RenderError> {
    vector::to_pdf(&to_svg(fig, width, height)?)
}

/// Text sizes and line widths scaled to the image, as in the flight figures.
/// Sizes are in drawing pixels ([`SUPERSAMPLE`] per image pixel).
#[derive(Debug, Clone, Copy)]
pub(super) struct Look {
    pub title_px: f64,
    pub text_px: f64,
    pub small_px: f64,
    pub line_w: u32,
    pub hair: u32,
    pub margin: u32,
    sizes: Sizes,
}

impl Look {
    /// The look of a figure drawn on an area `w`×`h` drawing pixels.
    pub fn new(w: u32, h: u32) -> Look {
        let z = Sizes::new(w / SUPERSAMPLE, h / SUPERSAMPLE);
        Look {
            title_px: z.title_px,
            text_px: z.text_px,
            small_px: z.small_px,
            line_w: z.line_w,
            hair: z.hair,
            margin: z.margin,
            sizes: z,
        }
    }

    /// `v` image pixels in drawing pixels.
    pub fn px(&self, v: f64) -> i32 {
        self.sizes.px(v)
    }

    /// A line one image pixel heavier than the data lines.
    pub fn thick(&self) -> u32 {
        self.line_w + SUPERSAMPLE
    }

    pub fn colour(c: Rgb) -> RGBColor {
        RGBColor(c.0, c.1, c.2)
    }

    pub fn text(&self, size: f64) -> TextStyle<'static> {
        TextStyle {
            font: (FAMILY, size).into_font(),
            color: Self::colour(theme::INK.rgb).to_backend_color(),
            pos: Pos::default(),
        }
    }

    pub fn bold(&self, size: f64) -> TextStyle<'static> {
        let mut style = self.text(size);
        style.font = (FAMILY, size, FontStyle::Bold).into_font();
        style
    }
}

/// A drawing result on backend `DB`.
pub(super) type Drawn<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Draws a title and two lines of parts under it, a hairline, and returns the area below.
pub(super) fn header<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    look: &Look,
    title: &str,
    lines: [&[String]; 2],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, _) = root.dim_in_pixel();
    let m = look.margin as i32;
    let gap = (look.text_px * 0.35).round() as i32;
    let body = look.text(look.text_px);
    let avail = w.saturating_sub(2 * look.margin);
    let mut y = m;
    root.draw_text(title, &look.bold(look.title_px), (m, y))?;
    y += look.title_px.round() as i32 + gap;
    for parts in lines {
        root.draw_text(&fit_line(root, parts, 1, &body, avail), &body, (m, y))?;
        y += look.text_px.round() as i32 + gap;
    }
    root.draw(&PathElement::new(
        vec![(m, y), (w as i32 - m, y)],
        Look::colour(theme::GRID.rgb).stroke_width(look.hair),
    ))?;
    Ok(root.split_vertically(y + gap).1)
}

/// One entry of a legend row: a swatch drawn by `kind` and a label.
pub(super) enum Swatch {
    /// A filled box.
    Fill(Rgb),
    /// A box outline.
    Outline(Rgb),
    /// A filled box crossed by a white diagonal (a landed map cell).
    Hatched(Rgb),
    /// A marker: circle with a ring.
    Ring,
    /// A cross.
    Cross(Rgb),
    /// A dot.
    Dot(Rgb),
    /// A plus.
    Plus(Rgb),
    /// A line.
    Line(Rgb),
}

/// Draws a legend row centred in `area`.
pub(super) fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    look: &Look,
    items: &[(Swatch, String)],
) -> Drawn<DB> {
    let (w, h) = area.dim_in_pixel();
    let mut style = look.text(look.small_px);
    let sw = (look.small_px * 1.2).round() as i32;
    let pad = (look.small_px * 0.45).round() as i32;
    let mut spacing = (look.small_px * 1.4).round() as i32;
    let widths_in = |style: &TextStyle<'_>| -> Vec<i32> {
        items
            .iter()
            .map(|(_, l)| {
                area.estimate_text_size(l, style)
                    .map(|(w, _)| w as i32)
                    .unwrap_or(0)
            })
            .collect()
    };
    let mut widths = widths_in(&style);
    let gaps = (items.len() as i32 - 1).max(1);
    // A row too long even at the closest spacing is written smaller, so that it stays inside.
    let swatches = items.len() as i32 * (sw + pad) + 2 * pad * gaps;
    let text: i32 = widths.iter().sum();
    if swatches + text > w as i32 && text > 0 {
        let share = f64::from((w as i32 - swatches - 2).max(1)) / f64::from(text);
        style = look.text(look.small_px * share.clamp(0.6, 1.0));
        widths = widths_in(&style);
    }
    let own: i32 = widths.iter().map(|tw| sw + pad + tw).sum::<i32>();
    // Closer together, down to twice the swatch-to-label gap, when the row would not fit.
    if own + spacing * gaps > w as i32 {
        spacing = ((w as i32 - own) / gaps).max(2 * pad);
    }
    let total = own + spacing * (items.len() as i32 - 1).max(0);
    let mut x = ((w as i32 - total) / 2).max(0);
    let cy = h as i32 / 2;
    let half = sw / 2;
    let ink = Look::colour(theme::INK.rgb);
    for ((swatch, label), tw) in items.iter().zip(widths) {
        let (x0, y0, x1, y1) = (x, cy - half, x + sw, cy + half);
        let centre = (x + half, cy);
        match swatch {
            Swatch::Fill(c) => {
                area.draw(&Rectangle::new(
                    [(x0, y0), (x1, y1)],
                    Look::colour(*c).filled(),
                ))?;
                area.draw(&Rectangle::new(
                    [(x0, y0), (x1, y1)],
                    ink.stroke_width(look.hair),
                ))?;
            }
            Swatch::Hatched(c) => {
                area.draw(&Rectangle::new(
                    [(x0, y0), (x1, y1)],
                    Look::colour(*c).filled(),
                ))?;
                area.draw(&PathElement::new(
                    vec![(x0, y1), (x1, y0)],
                    WHITE.mix(0.85).stroke_width(look.hair * 2),
                ))?;
            }
            Swatch::Outline(c) => {
                // A closed path, not a stroked rectangle: plotters' SVG backend writes a
                // rectangle's outline without its width, which left a hairline box in the key
                // where the map draws a thick dark outline.
                let inset = (look.thick() / 2) as i32;
                let (a0, b0, a1, b1) = (x0 + inset, y0 + inset, x1 - inset, y1 - inset);
                area.draw(&PathElement::new(
                    vec![(a0, b0), (a1, b0), (a1, b1), (a0, b1), (a0, b0)],
                    Look::colour(*c).stroke_width(look.thick()),
                ))?;
            }
            Swatch::Ring => {
                area.draw(&Circle::new(centre, half, WHITE.filled()))?;
                area.draw(&Circle::new(centre, half, ink.stroke_width(2 * look.hair)))?;
                area.draw(&Circle::new(centre, look.px(2.0), ink.filled()))?;
            }
            Swatch::Cross(c) => {
                area.draw(&Cross::new(
                    centre,
                    half - look.px(1.0),
                    Look::colour(*c).stroke_width(2 * look.hair),
                ))?;
            }
            Swatch::Dot(c) => {
                area.draw(&Circle::new(
                    centre,
                    half / 2 + look.px(1.0),
                    Look::colour(*c).filled(),
                ))?;
            }
            Swatch::Line(c) => {
                area.draw(&PathElement::new(
                    vec![(x0, cy), (x1, cy)],
                    Look::colour(*c).stroke_width(2 * look.hair),
                ))?;
            }
            Swatch::Plus(c) => {
                let s = Look::colour(*c).stroke_width(look.thick());
                area.draw(&PathElement::new(vec![(x0, cy), (x1, cy)], s))?;
                area.draw(&PathElement::new(vec![(centre.0, y0), (centre.0, y1)], s))?;
            }
        }
        area.draw(&Text::new(
            label.clone(),
            (x + sw + pad, cy),
            style.pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
        x += sw + pad + tw + spacing;
    }
    Ok(())
}
