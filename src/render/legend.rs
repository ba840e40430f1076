//! The flight figures' header and legends: a legend row drawn outside the data ([`LegendItem`],
//! [`draw_legend`]), its items in as many rows as the figure's width needs (at most three), a
//! header's parts on more lines when even the parts that must stay do not fit (a narrow, printed
//! figure), and the colour key of a time-coloured path ([`draw_time_key`]).

use plotters::coord::Shift;
use plotters::prelude::*;

use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::colours::Rgb;
use super::context::{Context, ellipsized, fit_line};
use super::error::DrawResult;
use super::figure::Figure;
use super::lines::{Dash, dashed};
use super::marks::{Mark, draw_mark};
use super::palette::Palette;
use super::ticks::format_tick;

/// `parts` joined with middle dots as [`fit_line`] joins them, on as many lines as they need when
/// even the first `keep` do not fit in `width` pixels (a narrow, printed figure): the trailing
/// parts beyond `keep` are dropped first, then the rest wrapped between parts, never inside one.
pub(super) fn wrap_parts<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    parts: &[String],
    keep: usize,
    style: &TextStyle<'_>,
    width: u32,
) -> Vec<String> {
    let fits = |line: &str| {
        area.estimate_text_size(line, style)
            .map(|(w, _)| w <= width)
            .unwrap_or(true)
    };
    let line = fit_line(area, parts, keep, style, width);
    if fits(&line) || parts.len() <= 1 {
        return vec![line];
    }
    let n = keep.min(parts.len()).max(1);
    let mut lines: Vec<String> = Vec::new();
    let mut current = String::new();
    for part in &parts[..n] {
        let joined = if current.is_empty() {
            part.clone()
        } else {
            format!("{current}  ·  {part}")
        };
        if current.is_empty() || fits(&joined) {
            current = joined;
        } else {
            lines.push(std::mem::replace(&mut current, part.clone()));
        }
    }
    lines.push(current);
    lines
        .into_iter()
        .map(|l| ellipsized(area, &l, style, width))
        .collect()
}

/// The legend's items in rows that fit `area`'s width (at the usual spacing), at most three rows;
/// a row that still does not fit is cut by [`draw_legend`].
pub(super) fn legend_rows<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    items: &[LegendItem],
) -> Vec<std::ops::Range<usize>> {
    const MOST_ROWS: usize = 3;
    let (w, _) = area.dim_in_pixel();
    let style = ctx.text(ctx.text_px);
    let swatch = (ctx.text_px * 1.8).round() as i32;
    let pad = (ctx.text_px * 0.5).round() as i32;
    let spacing = (ctx.text_px * 1.6).round() as i32;
    let own = |i: &LegendItem| {
        swatch
            + pad
            + area
                .estimate_text_size(&i.label, &style)
                .map(|(tw, _)| tw as i32)
                .unwrap_or(0)
    };
    let mut rows = Vec::new();
    let (mut start, mut used) = (0, 0);
    for (k, item) in items.iter().enumerate() {
        let width = own(item);
        if k > start && used + spacing + width > w as i32 && rows.len() + 1 < MOST_ROWS {
            rows.push(start..k);
            start = k;
            used = width;
        } else {
            used += if k > start { spacing + width } else { width };
        }
    }
    rows.push(start..items.len());
    rows
}

/// Draws `items` as legend rows at the top of `area` ([`legend_rows`], each [`legend_height`]
/// tall) and returns the area below them.
pub(super) fn legend_above<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    items: &[LegendItem],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let rows = legend_rows(area, ctx, items);
    let (legend, rest) = area.split_vertically(legend_height(ctx) * rows.len() as u32);
    if rows.len() == 1 {
        draw_legend(&legend, ctx, items)?;
    } else {
        for (row, strip) in rows.iter().zip(legend.split_evenly((rows.len(), 1))) {
            draw_legend(&strip, ctx, &items[row.clone()])?;
        }
    }
    Ok(rest)
}

/// Draws the three header lines and returns the area below them.
pub(super) fn draw_header<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, _) = root.dim_in_pixel();
    let title_px = if ctx.compact() {
        ctx.text_px
    } else {
        ctx.title_px
    };
    let title = ctx.bold(title_px);
    let body = ctx.text(ctx.text_px);
    let avail = w.saturating_sub(2 * ctx.margin);
    let heading = format!(
        "{}  —  {}",
        crate::present::named_for_hand(ctx.report.design_name, ctx.report.throw.hand),
        ctx.figure.heading()
    );
    // What changes the numbers, when not the defaults (the model, the arm wake, the preset), in
    // the text report's words: in the title where it fits, else a line of its own.
    let settings = crate::present::figure_settings_parts(ctx.report.config);
    let mut lines: Vec<(String, &TextStyle<'_>, f64)> = Vec::new();
    let with_settings = format!("{heading}  ({})", settings.join(", "));
    let fits_title = |t: &str| {
        root.estimate_text_size(t, &title)
            .is_ok_and(|(tw, _)| tw <= avail)
    };
    if settings.is_empty() {
        lines.push((ellipsized(root, &heading, &title, avail), &title, title_px));
    } else if fits_title(&with_settings) {
        lines.push((with_settings, &title, title_px));
    } else {
        lines.push((ellipsized(root, &heading, &title, avail), &title, title_px));
        for l in wrap_parts(root, &settings, settings.len(), &body, avail) {
            lines.push((l, &body, ctx.text_px));
        }
    }
    // A flight another built-in flies too says so, on a line of its own (not the plan).
    if ctx.figure != Figure::Plan
        && let Some(note) = crate::present::twin_note(ctx.report.boomerang, ctx.report.config)
    {
        lines.push((ellipsized(root, &note, &body, avail), &body, ctx.text_px));
    }
    // The plan describes the design; every other figure the throw and its flight.
    let (first, second) = if ctx.figure == Figure::Plan {
        (ctx.design_parts(), ctx.design_counts())
    } else {
        (ctx.throw_parts(), ctx.summary_parts())
    };
    if ctx.compact() {
        // One line each, as many parts as fit (at least the first two, cut if even they do not).
        for parts in [&first, &second] {
            let line = fit_line(root, parts, 2, &body, avail);
            lines.push((ellipsized(root, &line, &body, avail), &body, ctx.text_px));
        }
    } else {
        for l in wrap_parts(root, &first, 5, &body, avail) {
            lines.push((l, &body, ctx.text_px));
        }
        for l in wrap_parts(root, &second, 3, &body, avail) {
            lines.push((l, &body, ctx.text_px));
        }
    }
    draw_header_lines(root, ctx, &lines)
}

/// Draws a header's `lines` (text, style, size in drawing pixels) down from the top margin and
/// the hairline under them, and returns the area below: every flight figure's header and the
/// compare figure's are drawn so.
pub(super) fn draw_header_lines<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    lines: &[(String, &TextStyle<'_>, f64)],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let m = ctx.margin as i32;
    let gap = (ctx.text_px * 0.35).round() as i32;
    let mut y = m;
    for (text, style, size) in lines {
        root.draw_text(text, style, (m, y))?;
        y += size.round() as i32 + gap;
    }
    below_header(root, ctx, y, gap)
}

/// The hairline under a header whose last line ends at `y`, and the area below it (`gap` under
/// the line).
fn below_header<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    y: i32,
    gap: i32,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, _) = root.dim_in_pixel();
    let m = ctx.margin as i32;
    let grid = ctx.colour(ctx.options.palette.grid);
    root.draw(&PathElement::new(
        vec![(m, y), (w as i32 - m, y)],
        grid.stroke_width(ctx.hair),
    ))?;
    Ok(root.split_vertically(y + gap).1)
}

/// One entry of a legend row.
pub(super) struct LegendItem {
    /// The label.
    pub label: String,
    /// Its colour.
    pub colour: Rgb,
    /// A filled box (an area) rather than a line.
    pub filled: bool,
    /// The line's pattern.
    pub dash: Dash,
    /// A mark instead of a line.
    pub mark: Option<Mark>,
}

impl LegendItem {
    /// A line of `colour` drawn with `dash`.
    pub fn line(label: &str, colour: Rgb, dash: Dash) -> LegendItem {
        LegendItem {
            label: label.to_string(),
            colour,
            filled: false,
            dash,
            mark: None,
        }
    }

    /// A filled area.
    pub fn area(label: &str, colour: Rgb) -> LegendItem {
        LegendItem {
            filled: true,
            ..LegendItem::line(label, colour, Dash::Solid)
        }
    }

    /// A mark.
    pub fn mark(label: &str, mark: Mark, pal: &Palette) -> LegendItem {
        LegendItem {
            mark: Some(mark),
            ..LegendItem::line(label, mark.colour(pal), Dash::Solid)
        }
    }
}

/// Height of a legend row (pixels).
pub(super) fn legend_height(ctx: &Context<'_>) -> u32 {
    (ctx.text_px * 1.8).round() as u32
}

/// Draws a legend row centred in `area` (which is [`legend_height`] tall) and returns nothing
/// else: the data area is separate, so the legend can never cover data.
pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    items: &[LegendItem],
) -> DrawResult<DB> {
    let (w, h) = area.dim_in_pixel();
    let style = ctx.text(ctx.text_px);
    let swatch = (ctx.text_px * 1.8).round() as i32;
    let pad = (ctx.text_px * 0.5).round() as i32;
    let mut spacing = (ctx.text_px * 1.6).round() as i32;
    let widths: Vec<i32> = items
        .iter()
        .map(|i| {
            area.estimate_text_size(&i.label, &style)
                .map(|(w, _)| w as i32)
                .unwrap_or(0)
        })
        .collect();
    let gaps = (items.len() as i32 - 1).max(1);
    // Labels too long for the row even at the closest spacing are cut with an ellipsis to a
    // fair share of it (the widest cap under which they all fit; shorter labels stay whole), so
    // that every item keeps its swatch and its first words on the figure.
    let mut labels: Vec<String> = items.iter().map(|i| i.label.clone()).collect();
    let mut widths = widths;
    let room = w as i32 - pad * gaps - (swatch + pad) * items.len() as i32;
    if widths.iter().sum::<i32>() > room {
        let mut sorted = widths.clone();
        sorted.sort_unstable();
        let mut rest = room.max(0);
        let mut cap = 0;
        for (k, &wk) in sorted.iter().enumerate() {
            let share = rest / (sorted.len() - k) as i32;
            if wk > share {
                cap = share;
                break;
            }
            rest -= wk;
        }
        for (label, tw) in labels.iter_mut().zip(widths.iter_mut()) {
            if *tw > cap {
                *label = ellipsized(area, label, &style, cap.max(0) as u32);
                *tw = area
                    .estimate_text_size(label, &style)
                    .map(|(w, _)| w as i32)
                    .unwrap_or(0);
            }
        }
    }
    let own: i32 = widths.iter().map(|tw| swatch + pad + tw).sum::<i32>();
    // Closer together, down to the swatch-to-label gap, when the row would not fit.
    if own + spacing * gaps > w as i32 {
        spacing = ((w as i32 - own) / gaps).max(pad);
    }
    let total = own + spacing * (items.len() as i32 - 1).max(0);
    let mut x = ((w as i32 - total) / 2).max(0);
    let cy = h as i32 / 2;
    for ((item, label), tw) in items.iter().zip(labels).zip(widths) {
        let c = ctx.colour(item.colour);
        if let Some(mark) = item.mark {
            draw_mark(area, ctx, (x + swatch / 2, cy), mark)?;
        } else if item.filled {
            let hh = (ctx.text_px * 0.45).round() as i32;
            area.draw(&Rectangle::new(
                [(x, cy - hh), (x + swatch, cy + hh)],
                c.filled(),
            ))?;
        } else {
            let style = c.stroke_width(ctx.line_w + ctx.hair / 2);
            dashed(area, ctx, vec![(x, cy), (x + swatch, cy)], style, item.dash)?;
        }
        area.draw(&Text::new(
            label,
            (x + swatch + pad, cy),
            style.pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
        x += swatch + pad + tw + spacing;
    }
    Ok(())
}

/// Width of the strip that holds the time colour key (pixels).
pub(super) fn time_key_width(ctx: &Context<'_>) -> u32 {
    (ctx.small_px * 5.5).round() as u32
}

/// Draws the colour key of a time-coloured path: a vertical ramp from release (bottom) to the
/// end of the flight (top), with times marked, in `area` (a strip at the figure's right).
pub(super) fn draw_time_key<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    let (w, h) = area.dim_in_pixel();
    let k = ctx.k as i32;
    let flight_time = ctx.report.flight.summary.flight_time_s.max(1e-9);
    let top = (h as f64 * 0.12).round() as i32;
    let bottom = (h as f64 * 0.88).round() as i32;
    let bar_w = (ctx.small_px * 1.1).round() as i32;
    let x0 = (w as i32 - bar_w) / 2 - (ctx.small_px * 0.9) as i32;
    area.draw(&Text::new(
        "time (s)".to_string(),
        (x0 + bar_w / 2, top - (ctx.small_px * 0.7) as i32),
        ctx.text(ctx.small_px)
            .pos(Pos::new(HPos::Center, VPos::Bottom)),
    ))?;
    let span = (bottom - top).max(1);
    // One band per image pixel row.
    for y in (top..bottom).step_by(k as usize) {
        let s = (bottom - y - k) as f64 / (span - k).max(1) as f64;
        let c = ctx.colour((ctx.options.palette.time_ramp)(s.clamp(0.0, 1.0)));
        let y1 = (y + k).min(bottom);
        area.draw(&Rectangle::new([(x0, y), (x0 + bar_w, y1)], c.filled()))?;
    }
    let ink = ctx.colour(ctx.options.palette.ink);
    area.draw(&Rectangle::new(
        [(x0, top), (x0 + bar_w, bottom)],
        ink.stroke_width(ctx.hair),
    ))?;
    let step = crate::units::nice_step(flight_time / 5.0);
    let label = ctx
        .text(ctx.small_px)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let mut t = 0.0;
    while t <= flight_time + 1e-9 {
        let y = bottom - ((t / flight_time) * span as f64).round() as i32;
        area.draw(&PathElement::new(
            vec![(x0 + bar_w, y), (x0 + bar_w + 4 * k, y)],
            ink.stroke_width(ctx.hair),
        ))?;
        area.draw(&Text::new(
            format_tick(t, step),
            (x0 + bar_w + 9 * k, y),
            label.clone(),
        ))?;
        t += step;
    }
    Ok(())
}
