//! What every flight figure is drawn with ([`Context`]): text sizes and line widths scaled to the
//! image ([`Sizes`], shared with the batch and solid figures), the text and line styles, the
//! header's words, and fitting a line of text to a width ([`fit_line`], [`ellipsized`]).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::Pos;

use super::colours::Rgb;
use super::figure::Figure;
use super::font::FAMILY;
use super::options::FigureOptions;
use super::report::FlightReport;
use super::size::MIN_TEXT_EM_PX;
use super::vector::SUPERSAMPLE;

/// Sizes and the data of one figure being drawn.
pub(super) struct Context<'a> {
    /// Which figure.
    pub figure: Figure,
    /// What it shows.
    pub report: &'a FlightReport<'a>,
    /// How it looks.
    pub options: &'a FigureOptions,
    /// Drawing pixels per image pixel: figures are drawn at [`SUPERSAMPLE`] times their size,
    /// so every size below is in drawing pixels.
    pub k: f64,
    /// Header title text height (drawing pixels).
    pub title_px: f64,
    /// Body text height.
    pub text_px: f64,
    /// Small text: tick labels, annotations.
    pub small_px: f64,
    /// Width of data lines.
    pub line_w: u32,
    /// Width of the flight path.
    pub path_w: u32,
    /// Width of hairlines: grid, axes, outlines.
    pub hair: u32,
    /// Outer margin.
    pub margin: u32,
}

/// Text and line sizes for an image `w`×`h` pixels, in drawing pixels (`k` per image pixel).
/// They scale with the image; text never drops below what reads on a 640×480 figure (the small
/// text's em is at least 11 image pixels: plotters' size is 1.24 em).
#[derive(Debug, Clone, Copy)]
pub(super) struct Sizes {
    pub k: f64,
    pub title_px: f64,
    pub text_px: f64,
    pub small_px: f64,
    pub line_w: u32,
    pub path_w: u32,
    pub hair: u32,
    pub margin: u32,
}

impl Sizes {
    /// The sizes for an image `w`×`h`, no text's em under `least_em_px` image pixels (at least
    /// [`MIN_TEXT_EM_PX`]; a printed figure's 7 pt is more).
    pub fn with_least_em(w: u32, h: u32, least_em_px: f64) -> Sizes {
        let k = SUPERSAMPLE as f64;
        // 1 at 1000×750.
        let s = (w as f64 / 1000.0).min(h as f64 / 750.0);
        let em = 1.24 * least_em_px.max(MIN_TEXT_EM_PX);
        let px = |v: f64| ((v * k).round() as u32).max(1);
        Sizes {
            k,
            title_px: (22.0 * s).max(em + 5.0) * k,
            text_px: (16.0 * s).max(em + 1.5) * k,
            small_px: (14.0 * s).max(em) * k,
            line_w: px((2.2 * s).max(1.5)),
            path_w: px((2.6 * s).max(2.0)),
            hair: px(s.max(0.8)),
            margin: px((14.0 * s).max(8.0)),
        }
    }

    /// `v` image pixels in drawing pixels.
    pub fn px(&self, v: f64) -> i32 {
        (v * self.k).round() as i32
    }
}

impl<'a> Context<'a> {
    pub fn new(
        figure: Figure,
        report: &'a FlightReport<'a>,
        options: &'a FigureOptions,
    ) -> Context<'a> {
        let z = Sizes::with_least_em(
            options.width_px,
            options.height_px,
            options.min_text_em_px(),
        );
        Context {
            figure,
            report,
            options,
            k: z.k,
            title_px: z.title_px,
            text_px: z.text_px,
            small_px: z.small_px,
            line_w: z.line_w,
            path_w: z.path_w,
            hair: z.hair,
            margin: z.margin,
        }
    }

    /// `v` image pixels in drawing pixels.
    pub fn px(&self, v: f64) -> i32 {
        (v * self.k).round() as i32
    }

    /// Whether the figure is laid out for print at a column's width ([`PrintedSize`](super::size::PrintedSize)):
    /// its 7 pt text fills more of the figure, so the header keeps to three short lines and the
    /// legends to their marks' names (the header gives the numbers).
    pub fn compact(&self) -> bool {
        self.options.printed.is_some()
    }

    /// A data line made one image pixel heavier: markers, arrows, the legend's swatches.
    pub fn thick(&self) -> u32 {
        self.line_w + self.k as u32
    }

    /// A palette colour for plotters.
    pub fn colour(&self, c: Rgb) -> RGBColor {
        RGBColor(c.0, c.1, c.2)
    }

    /// Text in the ink colour.
    pub fn text(&self, size: f64) -> TextStyle<'static> {
        self.text_in(size, self.options.palette.ink)
    }

    /// Text in a series' colour `c`, darkened where it would not read on the paper
    /// ([`super::colours::text_shade`]): tick labels in their series' hue, still legible.
    pub fn text_of_series(&self, size: f64, c: Rgb) -> TextStyle<'static> {
        self.text_in(
            size,
            super::colours::text_shade(c, self.options.palette.paper),
        )
    }

    /// Text in colour `c`.
    pub fn text_in(&self, size: f64, c: Rgb) -> TextStyle<'static> {
        TextStyle {
            font: (FAMILY, size).into_font(),
            color: self.colour(c).to_backend_color(),
            pos: Pos::default(),
        }
    }

    /// Bold text in the ink colour.
    pub fn bold(&self, size: f64) -> TextStyle<'static> {
        let mut style = self.text(size);
        style.font = (FAMILY, size, FontStyle::Bold).into_font();
        style
    }

    /// A solid line style.
    pub fn stroke(&self, c: Rgb, width: u32) -> ShapeStyle {
        self.colour(c).stroke_width(width)
    }

    /// The throw as the header says it: [`crate::present::throw_parts`] and where it was
    /// launched from the wind.
    pub fn throw_parts(&self) -> Vec<String> {
        let t = self.report.throw;
        let mut parts = crate::present::throw_parts(t);
        parts.push(crate::present::launch_words(t));
        parts
    }

    /// The design's mass properties, for the plan's header.
    pub fn design_parts(&self) -> Vec<String> {
        use crate::units::{kg_m2_to_g_cm2, kg_to_g, m_to_cm, m2_to_cm2};
        let m = &self.report.boomerang.mass;
        vec![
            format!("M {:.1} g", kg_to_g(m.mass_kg)),
            format!("I3 {:.0} g·cm²", kg_m2_to_g_cm2(m.i3_kg_m2)),
            format!("R {:.2} cm", m_to_cm(m.radius_m)),
            format!("Rg {:.2} cm", m_to_cm(m.radius_of_gyration_m)),
            format!("A_tot {:.0} cm²", m2_to_cm2(m.area_m2)),
            format!(
                "I1 {:.0}, I2 {:.0} g·cm²",
                kg_m2_to_g_cm2(m.i1_kg_m2),
                kg_m2_to_g_cm2(m.i2_kg_m2)
            ),
        ]
    }

    /// The design's arms and elements, for the plan's header. On a printed column, whose plan
    /// has no room for a note at every arm, arms that all have one dihedral and twist are given
    /// it here, once.
    pub fn design_counts(&self) -> Vec<String> {
        let b = self.report.boomerang;
        let alike = crate::present::design::alike_arm_words(b).filter(|_| self.compact());
        vec![
            match alike {
                Some(words) => format!("{} arms, each {words}", b.arms.len()),
                None => format!("{} arms", b.arms.len()),
            },
            format!("{} foil elements", b.elements.len()),
            "seen from the upper (lift) side, body frame, COM at the origin".to_string(),
        ]
    }

    /// The flight summary as the header says it.
    pub fn summary_parts(&self) -> Vec<String> {
        crate::present::summary_parts(&self.report.flight.summary)
    }
}

/// Joins `parts` with middle dots, dropping trailing parts beyond the first `keep` until the line
/// fits in `width` pixels.
pub(super) fn fit_line<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    parts: &[String],
    keep: usize,
    style: &TextStyle<'_>,
    width: u32,
) -> String {
    let mut n = parts.len();
    loop {
        let line = parts[..n].join("  ·  ");
        let fits = area
            .estimate_text_size(&line, style)
            .map(|(w, _)| w <= width)
            .unwrap_or(true);
        if fits || n <= keep {
            return line;
        }
        n -= 1;
    }
}

/// `text` as it fits in `width` pixels: whole, or cut at a character and ended with "…" (at
/// least the ellipsis).
pub(super) fn ellipsized<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle<'_>,
    width: u32,
) -> String {
    let fits = |s: &str| {
        area.estimate_text_size(s, style)
            .map(|(w, _)| w <= width)
            .unwrap_or(true)
    };
    if fits(text) {
        return text.to_string();
    }
    let chars: Vec<char> = text.chars().collect();
    // The longest cut that fits, found by halving (the width grows with every character).
    let (mut lo, mut hi) = (0, chars.len());
    while lo < hi {
        let mid = (lo + hi).div_ceil(2);
        let cut: String = chars[..mid].iter().collect();
        if fits(&format!("{}…", cut.trim_end())) {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    let cut: String = chars[..lo].iter().collect();
    format!("{}…", cut.trim_end())
}
