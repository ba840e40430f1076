//! What the batch figures (map, scatter) share: sizing, the header and legend row, and the one
//! vector drawing path ([`super::vector`]) with its error, so each figure only says how it draws
//! (and its [`Render`](super::output::Render) is the [`document`] at a [`FigureSize`]).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::colours::Rgb;
use super::context::{Sizes, ellipsized, fit_line};
use super::error::RenderError;
use super::font::FAMILY;
use super::options::FigureOptions;
use super::size::FigureSize;
use super::vector::{self, SUPERSAMPLE};
use crate::theme;

/// A batch figure that can draw itself on any plotters backend.
pub(super) trait BatchFigure {
    /// Its name in error messages.
    const NAME: &'static str;
    /// Draws the whole figure on `root`, its text and lines sized by `look`.
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, look: &Look) -> Drawn<DB>;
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

/// The drawn document at `size`'s pixels (the [`Render::draw_svg`](super::output::Render::draw_svg)
/// of the map and the scatter).
pub(super) fn document<F: BatchFigure>(fig: &F, size: FigureSize) -> Result<String, RenderError> {
    let (width, height) = size.pixels();
    FigureOptions::check_size(width, height)?;
    let look = Look::new(size);
    vector::draw_svg(width, height, |root| {
        fig.draw_on(root, &look).map_err(|e| draw_error(F::NAME, e))
    })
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
    /// Laid out for print ([`FigureSize::Printed`]): its 7 pt text fills more of the figure, so
    /// the legend wraps into rows instead of shrinking its text.
    pub printed: bool,
    sizes: Sizes,
}

impl Look {
    /// The look of a figure of `size`: no text under its [`FigureSize::min_text_em_px`].
    pub fn new(size: FigureSize) -> Look {
        let (w, h) = size.pixels();
        let z = Sizes::with_least_em(w, h, size.min_text_em_px());
        Look {
            printed: size.printed().is_some(),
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
    if look.printed {
        // In print the title is the body's size, bold, and wraps between words onto a second
        // line (cut with "…" past that) rather than running off the page.
        let style = look.bold(look.text_px);
        for line in wrap_words(root, title, &style, avail, 2) {
            root.draw_text(&line, &style, (m, y))?;
            y += look.text_px.round() as i32 + gap;
        }
    } else {
        root.draw_text(title, &look.bold(look.title_px), (m, y))?;
        y += look.title_px.round() as i32 + gap;
    }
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

/// `text` on at most `max_lines` lines of `width` pixels, broken between words; the last line cut
/// with "…" when the words do not fit.
fn wrap_words<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle<'_>,
    width: u32,
    max_lines: usize,
) -> Vec<String> {
    let fits = |line: &str| {
        area.estimate_text_size(line, style)
            .map(|(w, _)| w <= width)
            .unwrap_or(true)
    };
    let mut lines: Vec<String> = Vec::new();
    let mut current = String::new();
    let mut words = text.split(' ').peekable();
    while let Some(word) = words.next() {
        let joined = if current.is_empty() {
            word.to_string()
        } else {
            format!("{current} {word}")
        };
        if current.is_empty() || fits(&joined) {
            current = joined;
        } else if lines.len() + 1 < max_lines {
            lines.push(std::mem::replace(&mut current, word.to_string()));
        } else {
            // The last line: the rest of the words on it, cut to fit.
            let rest: Vec<&str> = std::iter::once(word).chain(words.by_ref()).collect();
            current = format!("{current} {}", rest.join(" "));
        }
    }
    lines.push(ellipsized(area, &current, style, width));
    lines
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
    /// A ring (an unfilled dot).
    Hollow(Rgb),
    /// A dashed line.
    Dashed(Rgb),
    /// A plus.
    Plus(Rgb),
    /// A line.
    Line(Rgb),
}

/// Rows a printed figure's legend may take: its text is never made smaller, so it wraps.
const PRINTED_LEGEND_ROWS: u32 = 3;

/// The height of a row of the legend under a batch figure's chart.
fn legend_row_height(look: &Look) -> u32 {
    (look.small_px * 1.45).round() as u32
}

/// The height of the legend under a batch figure's chart: `rows` rows on screen (one: a long row
/// is written smaller), up to [`PRINTED_LEGEND_ROWS`] rows in print.
pub(super) fn legend_height(look: &Look, rows: u32) -> u32 {
    if look.printed || rows > 1 {
        let rows = if look.printed {
            rows.max(PRINTED_LEGEND_ROWS)
        } else {
            rows
        };
        legend_row_height(look) * rows + (look.small_px * 0.75).round() as u32
    } else {
        (look.small_px * 2.2).round() as u32
    }
}

/// Draws a legend centred in `area`: one row when it fits or the area holds only one (written
/// smaller on screen if need be), else as many rows as it needs and the area holds, each
/// centred (the text kept at its size; in print never smaller).
pub(super) fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    look: &Look,
    items: &[(Swatch, String)],
) -> Drawn<DB> {
    let (w, h) = area.dim_in_pixel();
    let row_h = legend_row_height(look);
    let room = (h / row_h).max(1) as usize;
    let style = look.text(look.small_px);
    let sw = (look.small_px * 1.2).round() as i32;
    let pad = (look.small_px * 0.45).round() as i32;
    let spacing = (look.small_px * 1.4).round() as i32;
    let own = |(_, l): &(Swatch, String)| {
        sw + pad
            + area
                .estimate_text_size(l, &style)
                .map(|(w, _)| w as i32)
                .unwrap_or(0)
    };
    // Greedy rows: an item goes on the row while the row, spaced, still fits.
    let mut rows: Vec<std::ops::Range<usize>> = Vec::new();
    let (mut start, mut width) = (0, 0);
    for (i, item) in items.iter().enumerate() {
        let add = own(item) + if i > start { spacing } else { 0 };
        if i > start && width + add > w as i32 {
            rows.push(start..i);
            (start, width) = (i, own(item));
        } else {
            width += add;
        }
    }
    rows.push(start..items.len());
    if rows.len() == 1 || room == 1 {
        return legend_row(area, look, items);
    }
    if rows.len() > room {
        // The rows past the room go on the last one (on screen it is written smaller).
        let from = rows[room - 1].start;
        rows.truncate(room - 1);
        rows.push(from..items.len());
    }
    let top = h.saturating_sub(row_h * rows.len() as u32) / 2;
    for (r, range) in rows.into_iter().enumerate() {
        let y = top + row_h * r as u32;
        let row = area.clone().shrink((0, y), (w, row_h));
        legend_row(&row, look, &items[range])?;
    }
    Ok(())
}

/// Draws one legend row centred in `area`.
fn legend_row<DB: DrawingBackend>(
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
    // (In print a row never is: the legend wraps instead.)
    if swatches + text > w as i32 && text > 0 && !look.printed {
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
            Swatch::Hollow(c) => {
                area.draw(&Circle::new(
                    centre,
                    half / 2 + look.px(1.0),
                    Look::colour(*c).stroke_width(look.hair),
                ))?;
            }
            Swatch::Dashed(c) => {
                let dash = (x1 - x0) / 5;
                for k in [0, 2, 4] {
                    area.draw(&PathElement::new(
                        vec![(x0 + k * dash, cy), (x0 + (k + 1) * dash, cy)],
                        Look::colour(*c).stroke_width(2 * look.hair),
                    ))?;
                }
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
