//! The time-series figures — angles, spin-speed and side — and the 2-D chart frame they share
//! with the top and plan figures: label areas sized to the text, the grid, tick labels and axis
//! names in the bundled font. Legends sit in a row above the data, never over it.

use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::coord::ranged1d::{BoldPoints, Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::colours::Rgb;
use super::context::Context;
use super::error::DrawResult;
use super::legend::{LegendItem, legend_above};
use super::lines::{Dash, pixel_points, series_line};
use super::marks::{Mark, mark_radius};
use super::placement::{LabelBox, Taken, box_pixels, clear_label, clearest};
use super::ticks::padded_range;

/// A chart builder on `area` with label areas for tick labels and axis names (and a right-hand
/// axis when `right`).
pub(super) fn chart_builder<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    right: bool,
) -> ChartBuilder<'a, 'b, DB> {
    let mut b = ChartBuilder::on(area);
    let (x_label, y_label) = label_areas(ctx);
    b.margin_top(ctx.margin / 2)
        .margin_bottom(ctx.margin / 2)
        .margin_left(ctx.margin)
        .margin_right(if right { ctx.margin } else { 2 * ctx.margin })
        .x_label_area_size(x_label)
        .y_label_area_size(y_label);
    if right {
        b.right_y_label_area_size(y_label);
    }
    b
}

/// The heights of [`chart_builder`]'s label areas: under the plot (its numbers and name), and
/// beside it (the same).
fn label_areas(ctx: &Context<'_>) -> (u32, u32) {
    (
        (ctx.small_px * 1.9 + ctx.text_px * 1.5).round() as u32,
        (ctx.small_px * 3.0 + ctx.text_px * 1.7).round() as u32,
    )
}

/// The tick length [`style_mesh`] gives every axis (drawing pixels).
fn tick_px(ctx: &Context<'_>) -> i32 {
    ctx.px(4.0)
}

/// The boxes of the texts a chart from [`chart_builder`] and [`style_mesh`] writes round its
/// `plot`: the numbers plotters puts at the ticks of its `labels` (x, y: as many as asked for,
/// formatted by [`number`], measured with their minus signs) and the axis names `names` (the
/// y name turned), where plotters draws them. A label placed in the chart's margins keeps off
/// them.
pub(super) fn frame_text_boxes<DB: DrawingBackend>(
    plot: &DrawingArea<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    ctx: &Context<'_>,
    labels: (usize, usize),
    names: (&str, &str),
) -> Vec<LabelBox> {
    let small = ctx.text(ctx.small_px);
    let named = ctx.text(ctx.text_px);
    let size = |text: &str, style: &TextStyle<'_>| {
        plot.estimate_text_size(&super::vector::minus_signs_in(text), style)
            .map_or((0, 0), |(w, h)| (w as i32, h as i32))
    };
    let (xs, ys) = plot.get_pixel_range();
    let spec = plot.as_coord_spec();
    // plotters sets a number twice the tick's length off the axis.
    let dist = 2 * tick_px(ctx);
    let mut boxes = Vec::new();
    for x in spec.x_spec().key_points(BoldPoints(labels.0)) {
        let (px, _) = plot.map_coordinate(&(x, 0.0));
        if xs.contains(&px) || px == xs.end {
            boxes.push(LabelBox::anchored(
                (px, ys.end + dist),
                size(&number(&x), &small),
                Pos::new(HPos::Center, VPos::Top),
            ));
        }
    }
    for y in spec.y_spec().key_points(BoldPoints(labels.1)) {
        let (_, py) = plot.map_coordinate(&(0.0, y));
        if ys.contains(&py) || py == ys.end {
            boxes.push(LabelBox::anchored(
                (xs.start - dist, py),
                size(&number(&y), &small),
                Pos::new(HPos::Right, VPos::Center),
            ));
        }
    }
    let (x_area, y_area) = label_areas(ctx);
    let (w, h) = size(names.0, &named);
    boxes.push(LabelBox::anchored(
        ((xs.start + xs.end) / 2, ys.end + x_area as i32),
        (w, h),
        Pos::new(HPos::Center, VPos::Bottom),
    ));
    // Turned a quarter anticlockwise about its anchor, at the outer edge of the label area.
    let (w, h) = size(names.1, &named);
    let left = xs.start - y_area as i32;
    let mid = (ys.start + ys.end) / 2;
    boxes.push(LabelBox {
        left,
        top: mid - w / 2,
        right: left + h,
        bottom: mid + w / 2,
    });
    boxes
}

/// The size in pixels of the data area [`chart_builder`] leaves in `area`.
pub(super) fn plot_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    right: bool,
) -> Result<(u32, u32), DrawingAreaErrorKind<DB::ErrorType>> {
    let chart = chart_builder(area, ctx, right).build_cartesian_2d(0.0..1.0, 0.0..1.0)?;
    Ok(chart.plotting_area().dim_in_pixel())
}

/// The grid, axes and text of every 2-D chart.
pub(super) fn style_mesh<'m, 'a, 'b, X, Y, DB>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
    ctx: &Context<'_>,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB>
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
    DB: DrawingBackend,
{
    let pal = &ctx.options.palette;
    mesh.label_style(ctx.text(ctx.small_px))
        .axis_desc_style(ctx.text(ctx.text_px))
        .bold_line_style(ctx.stroke(pal.grid, ctx.hair))
        .light_line_style(TRANSPARENT)
        .axis_style(ctx.stroke(pal.ink, ctx.hair))
        .set_all_tick_mark_size(tick_px(ctx))
}

/// A tick label: at most three decimals, trailing zeros dropped ("2", "2.5", "0.05").
pub(super) fn number(v: &f64) -> String {
    crate::units::trimmed(*v, 3)
}

/// How many tick labels an axis `length_px` long takes when each needs `room_px` of it: as many
/// as fit, at least 2, at most `most` (what the axis takes when there is room). plotters then
/// labels the finest 1–2–5 step that gives no more, so a narrow panel's labels thin out instead
/// of running together ("−15−10−5").
pub(super) fn labels_that_fit(length_px: u32, room_px: f64, most: usize) -> usize {
    (((length_px as f64 / room_px.max(1.0)).floor() as usize) + 1).clamp(2, most.max(2))
}

/// The room a horizontal axis's tick label needs: the widest of `labels` as drawn (its minus
/// sign set, [`super::vector::minus_signs_in`]: wider than the hyphen plotters measures) and a
/// gap of half a small em.
pub(super) fn x_label_room(ctx: &Context<'_>, labels: &[String]) -> f64 {
    let font = ctx.text(ctx.small_px).font;
    let widest = labels
        .iter()
        .map(|l| {
            font.box_size(&super::vector::minus_signs_in(l))
                .map_or(0, |(w, _)| w)
        })
        .max()
        .unwrap_or(0);
    widest as f64 + 0.5 * ctx.small_px / 1.24
}

/// The room a vertical axis's tick label needs: its line's height (the font's, with its line
/// gap) and a quarter of that between.
pub(super) fn y_label_room(ctx: &Context<'_>) -> f64 {
    1.25 * y_label_line(ctx).max(ctx.small_px)
}

/// A tick label's height as the font lays it out: two numbers closer than this stand on each
/// other.
pub(super) fn y_label_line(ctx: &Context<'_>) -> f64 {
    let (_, h) = ctx.text(ctx.small_px).font.box_size("0").unwrap_or((0, 0));
    h as f64
}

/// The tick counts of a field chart's two axes (a plot `plot_px` in size over `ground`): one a
/// grid `step` where the labels fit (`format`ted as drawn), fewer where they would crowd.
pub(super) fn ground_labels(
    ctx: &Context<'_>,
    ground: &super::field::Ground,
    step: f64,
    plot_px: (u32, u32),
    format: impl Fn(&f64) -> String,
) -> (usize, usize) {
    let (w, h) = ground.size();
    let ends = [ground.x_min, ground.x_max, ground.y_min, ground.y_max]
        .map(|v| format(&((v / step).trunc() * step)));
    (
        labels_that_fit(
            plot_px.0,
            x_label_room(ctx, &ends[..2]),
            (w / step).round() as usize + 1,
        ),
        labels_that_fit(
            plot_px.1,
            y_label_room(ctx),
            (h / step).round() as usize + 1,
        ),
    )
}

/// The legend row above a chart, and the area left for the chart.
fn with_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    items: &[LegendItem],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    legend_above(area, ctx, items)
}

fn item(label: &str, colour: Rgb, dash: Dash) -> LegendItem {
    LegendItem::line(label, colour, dash)
}

/// Ticks of an angle axis over `lo..hi` (degrees): the finest of 1, 2, 5, 10, 15, 30, 45, 90, 180
/// … degrees that gives at most [`MOST_ANGLE_TICKS`], so there are always at least three (a panel
/// over −40…80° is labelled every 30°, a full turn every 90°); and at least `room_deg` apart, the
/// degrees a label's line takes: a short panel, whose labels would otherwise stand on each other,
/// takes the next coarser step, down to the one tick at zero where not even two fit.
pub(super) fn angle_ticks(lo: f64, hi: f64, room_deg: f64) -> Vec<f64> {
    const STEPS: [f64; 12] = [
        0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 45.0, 90.0, 180.0,
    ];
    let span = (hi - lo).max(1e-9);
    let ticks = |step: f64| {
        let mut v = (lo / step).ceil() * step;
        let mut out = Vec::new();
        while v <= hi + 1e-9 {
            out.push(v + 0.0);
            v += step;
        }
        out
    };
    let beyond = 90.0 * (span / 90.0 / MOST_ANGLE_TICKS as f64).ceil();
    STEPS
        .into_iter()
        .filter(|s| span / s <= MOST_ANGLE_TICKS as f64)
        .chain((0..64).map(|k| beyond * 2f64.powi(k)))
        .find(|s| *s >= room_deg)
        .map(ticks)
        .unwrap_or_default()
}

/// The most labelled ticks on an angle axis.
pub(super) const MOST_ANGLE_TICKS: usize = 7;

/// The room under a panel of a figure whose panels share one time axis: the `last` panel's
/// numbers and name (the chart's own label area), an upper panel's numbers on screen, and on a
/// printed column only its ticks (the last panel numbers the axis, as compare's panels do: the
/// height goes to the data, so a short panel keeps two labels of its own).
fn shared_time_axis<DB: DrawingBackend>(
    builder: &mut ChartBuilder<'_, '_, DB>,
    ctx: &Context<'_>,
    last: bool,
) {
    if last {
        return;
    }
    builder.x_label_area_size(if ctx.compact() {
        ctx.px(6.0).max(1) as u32
    } else {
        (ctx.small_px * 1.9).round() as u32
    });
}

/// The flight's time span for the x axis (s).
fn time_range(ctx: &Context<'_>) -> std::ops::Range<f64> {
    0.0..ctx.report.flight.summary.flight_time_s.max(0.1)
}

/// Angles against time in two panels over one time axis: the direction above (it turns through
/// a full circle and more), stand-up, elevation and incidence below at their own, finer scale.
pub(super) fn draw_angles<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    type Angle = fn(&crate::sim::Sample) -> f64;
    let pal = &ctx.options.palette;
    let samples = &ctx.report.flight.samples;
    // The legend says each angle's zero and sign where a reader could guess wrong: the direction
    // is measured from into the wind, growing to the thrower's left; the elevation keeps Hess's
    // sign (PHYSICS.md section 7), negative while climbing.
    let direction: (&str, Rgb, Dash, Angle) = (
        "direction (0° upwind, + left)",
        pal.direction,
        Dash::Solid,
        |s| s.direction_deg,
    );
    let others: [(&str, Rgb, Dash, Angle); 3] = [
        ("stand-up", pal.stand_up, Dash::Solid, |s| s.stand_up_deg),
        ("elevation (climbing < 0)", pal.elevation, Dash::Long, |s| {
            s.elevation_deg
        }),
        ("incidence", pal.incidence, Dash::Dot, |s| s.incidence_deg),
    ];
    let items: Vec<_> = others
        .iter()
        .chain([&direction])
        .map(|(l, c, d, _)| item(l, *c, *d))
        .collect();
    let area = with_legend(area, ctx, &items)?;
    let (_, h) = area.dim_in_pixel();
    let (upper, lower) = area.split_vertically((h as f64 * 0.36).round() as u32);
    let t = time_range(ctx);
    let panels = [
        (&upper, "direction (°)", vec![direction]),
        (&lower, "angle (°)", others.to_vec()),
    ];
    // On a printed column the direction's panel is shorter than its name: one name, "angle (°)",
    // stands beside both panels (the legend says which line is which), centred on the two plots.
    let mut plots_y = Vec::new();
    for (i, (panel, name, series)) in panels.into_iter().enumerate() {
        let (lo, hi) = padded_range(
            series
                .iter()
                .flat_map(|(_, _, _, f)| samples.iter().map(f))
                .chain([0.0]),
            0.06,
            (-10.0, 90.0),
        );
        let mut builder = chart_builder(panel, ctx, false);
        let last = i == 1;
        shared_time_axis(&mut builder, ctx, last);
        let mut chart = builder.build_cartesian_2d(t.clone(), lo..hi)?;
        let (_, plot_h) = chart.plotting_area().dim_in_pixel();
        let ticks = angle_ticks(lo, hi, y_label_room(ctx) * (hi - lo) / plot_h.max(1) as f64);
        let mut mesh = chart.configure_mesh();
        // The angle ticks are drawn below, at multiples of 90° or 45°.
        style_mesh(&mut mesh, ctx)
            .x_label_formatter(&number)
            .y_label_formatter(&number)
            .y_labels(0);
        if !ctx.compact() {
            mesh.y_desc(name);
        }
        if last {
            mesh.x_desc("time (s)");
        } else if ctx.compact() {
            mesh.x_label_style(ctx.text(ctx.small_px).color(&TRANSPARENT));
        }
        mesh.draw()?;
        let plot = chart.plotting_area();
        let px0 = plot.get_pixel_range().0.start;
        plots_y.push(plot.get_pixel_range().1);
        let base = panel.get_base_pixel();
        let label = ctx
            .text(ctx.small_px)
            .pos(Pos::new(HPos::Right, VPos::Center));
        for v in &ticks {
            chart.draw_series(LineSeries::new(
                [(t.start, *v), (t.end, *v)],
                ctx.stroke(pal.grid, ctx.hair),
            ))?;
            let (_, y) = chart.plotting_area().map_coordinate(&(t.start, *v));
            panel.draw(&PathElement::new(
                vec![
                    (px0 - base.0 - ctx.px(4.0), y - base.1),
                    (px0 - base.0, y - base.1),
                ],
                ctx.stroke(pal.ink, ctx.hair),
            ))?;
            panel.draw(&Text::new(
                number(v),
                (px0 - base.0 - ctx.px(6.0), y - base.1),
                label.clone(),
            ))?;
        }
        chart.draw_series(LineSeries::new(
            [(t.start, 0.0), (t.end, 0.0)],
            ctx.stroke(pal.ink, ctx.hair),
        ))?;
        for (_, c, dash, f) in series {
            series_line(
                chart.plotting_area(),
                ctx,
                samples.iter().map(|s| (s.t_s, f(s))),
                ctx.stroke(c, ctx.line_w),
                dash,
            )?;
        }
    }
    if ctx.compact() {
        // Where plotters puts a left axis's name: at the label area's outer edge, turned.
        let x = area.get_pixel_range().0.start + ctx.margin as i32;
        let y = (plots_y[0].start + plots_y[1].end) / 2;
        area.use_screen_coord().draw(&Text::new(
            "angle (°)",
            (x, y),
            ctx.text(ctx.text_px)
                .transform(FontTransform::Rotate270)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))?;
    }
    Ok(())
}

/// Spin and speed against time in two panels over one time axis, each with its own grid: two
/// y-axes on one chart would cross their curves where the scales happen to meet.
pub(super) fn draw_spin_speed<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    type Pick = fn(&crate::sim::Sample) -> f64;
    let pal = &ctx.options.palette;
    let samples = &ctx.report.flight.samples;
    let panels: [(&str, Rgb, Dash, Pick); 2] = [
        ("spin (Hz)", pal.spin, Dash::Solid, |s| s.spin_hz),
        ("speed (m/s)", pal.speed, Dash::Long, |s| s.speed_m_s),
    ];
    // On a printed column the lower panel alone numbers the time axis and names it: it takes
    // the height of that on top of its share, so the two plots are as tall.
    let rows = if ctx.compact() {
        let (_, h) = area.dim_in_pixel();
        let named = (ctx.small_px * 1.9 + ctx.text_px * 1.5).round() as u32;
        let extra = named.saturating_sub(ctx.px(6.0).max(1) as u32);
        let (upper, lower) = area.split_vertically(h.saturating_sub(extra) / 2);
        vec![upper, lower]
    } else {
        area.split_evenly((2, 1))
    };
    let t = time_range(ctx);
    for (i, ((name, colour, dash, pick), panel)) in panels.into_iter().zip(rows.iter()).enumerate()
    {
        let top = samples.iter().map(pick).fold(1.0, f64::max) * 1.1;
        let last = i == 1;
        let mut builder = chart_builder(panel, ctx, false);
        shared_time_axis(&mut builder, ctx, last);
        let mut chart = builder.build_cartesian_2d(t.clone(), 0.0..top)?;
        let (_, plot_h) = chart.plotting_area().dim_in_pixel();
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, ctx)
            .x_label_formatter(&number)
            .y_label_formatter(&number)
            .y_labels(labels_that_fit(plot_h, y_label_room(ctx), 6))
            .y_label_style(ctx.text_of_series(ctx.small_px, colour))
            .y_desc(name);
        if last {
            mesh.x_desc("time (s)");
        } else if ctx.compact() {
            mesh.x_label_style(ctx.text(ctx.small_px).color(&TRANSPARENT));
        }
        mesh.draw()?;
        series_line(
            chart.plotting_area(),
            ctx,
            samples.iter().map(|s| (s.t_s, pick(s))),
            ctx.stroke(colour, ctx.line_w),
            dash,
        )?;
    }
    Ok(())
}

/// The horizontal axis of a height chart: time, or the distance downrange (along the
/// thrower's line to the range point, so the figure is the flight seen from the side).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Across {
    /// Time (s): the height figure.
    Time,
    /// Downrange distance (m): the side figure.
    Downrange,
}

/// The unit vector on the ground from the thrower towards the range point (+X when the range
/// point is overhead).
pub(super) fn downrange_dir(range_point_m: [f64; 3]) -> (f64, f64) {
    let (x, y) = (range_point_m[0], range_point_m[1]);
    let n = x.hypot(y);
    if n > 1e-9 { (x / n, y / n) } else { (1.0, 0.0) }
}

/// Height against time (the height figure) or against downrange distance (the side figure),
/// over the catch band and the release height, with the greatest height, the range point, the
/// catch and the landing marked.
pub(super) fn draw_height<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    across: Across,
) -> DrawResult<DB> {
    use crate::sim::summary::CATCH_BAND_M;
    let pal = &ctx.options.palette;
    let samples = &ctx.report.flight.samples;
    let summary = &ctx.report.flight.summary;
    let release = ctx.report.throw.height_m;
    let dir = downrange_dir(summary.range_point_m);
    let down = |p: [f64; 3]| p[0] * dir.0 + p[1] * dir.1;
    let h_of = |s: &crate::sim::Sample| match across {
        Across::Time => s.t_s,
        Across::Downrange => down(s.position_m),
    };
    let caught = match summary.outcome {
        crate::sim::Return::Caught { .. } => summary.catch,
        _ => None,
    };
    let mut items = vec![
        item("height", pal.height, Dash::Solid),
        item("released", pal.release_height, Dash::Short),
        LegendItem::area("catch band", pal.catch_band),
        LegendItem::mark("peak", Mark::Peak, pal),
        LegendItem::mark("range", Mark::Range, pal),
    ];
    if caught.is_some() {
        items.push(LegendItem::mark("catch", Mark::Catch, pal));
    }
    if summary.landing_point_m.is_some() {
        items.push(LegendItem::mark("landing", Mark::Landing, pal));
    }
    let area = with_legend(area, ctx, &items)?;
    let x = match across {
        Across::Time => time_range(ctx),
        Across::Downrange => {
            let (lo, hi) = padded_range(samples.iter().map(h_of).chain([0.0]), 0.04, (0.0, 1.0));
            lo..hi
        }
    };
    let top = summary.max_height_m.max(release).max(CATCH_BAND_M.1) * 1.15;
    let mut chart = chart_builder(&area, ctx, false).build_cartesian_2d(x.clone(), 0.0..top)?;
    chart.plotting_area().draw(&Rectangle::new(
        [(x.start, CATCH_BAND_M.0), (x.end, CATCH_BAND_M.1)],
        ctx.colour(pal.catch_band).filled(),
    ))?;
    // plotters' eleven height ticks, fewer where a printed column's panel would stack them.
    let (_, plot_h) = chart.plotting_area().dim_in_pixel();
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_label_formatter(&number)
        .y_label_formatter(&number)
        .y_labels(labels_that_fit(plot_h, y_label_room(ctx), 11))
        .x_desc(match across {
            Across::Time => "time (s)",
            Across::Downrange => "downrange, towards the range point (m)",
        })
        .y_desc("height (m)")
        .draw()?;
    series_line(
        chart.plotting_area(),
        ctx,
        [(x.start, release), (x.end, release)],
        ctx.stroke(pal.release_height, ctx.hair * 2),
        Dash::Short,
    )?;
    series_line(
        chart.plotting_area(),
        ctx,
        samples.iter().map(|s| (h_of(s), s.height_m())),
        ctx.stroke(pal.height, ctx.thick()),
        Dash::Solid,
    )?;

    let plot = chart.plotting_area();
    let small = ctx.text(ctx.small_px);
    let r = mark_radius(ctx);
    let bounds = plot.get_pixel_range();
    let mut avoid = Taken::path(pixel_points(
        plot,
        samples.iter().map(|s| (h_of(s), s.height_m())),
        1,
    ));
    // The release height's label just above its line, where the curve is farthest away.
    let text = format!("released at {release:.2} m");
    let (w, h) = plot.estimate_text_size(&text, &small)?;
    let size = (w as i32, h as i32);
    let corners: Vec<_> = [0.97, 0.5, 0.25, 0.75, 0.03]
        .iter()
        .map(|f| {
            let (px, py) = plot.map_coordinate(&(x.start + f * (x.end - x.start), release));
            (px - (f * w as f64) as i32, py - size.1 - ctx.px(3.0))
        })
        .collect();
    let corner = clearest(&corners, size, &avoid.path, &bounds, size.1);
    avoid.add_label(corner, size);
    plot.use_screen_coord()
        .draw(&Text::new(text, corner, small.clone()))?;

    let along = |t_s: f64, p: [f64; 3]| match across {
        Across::Time => t_s,
        Across::Downrange => down(p),
    };
    let peak_sample = samples
        .iter()
        .max_by(|a, b| a.height_m().total_cmp(&b.height_m()))
        .expect("a flight has samples");
    let peak = (
        along(summary.max_height_t_s, peak_sample.position_m),
        summary.max_height_m,
    );
    let range = (
        along(summary.range_t_s, summary.range_point_m),
        summary.range_point_m[2],
    );
    let mut marks = vec![
        (
            peak,
            Mark::Peak,
            format!(
                "greatest height {:.1} m at {:.1} s",
                summary.max_height_m, summary.max_height_t_s
            ),
        ),
        (
            range,
            Mark::Range,
            format!("range {:.1} m", summary.range_m),
        ),
    ];
    if let Some(c) = caught {
        // From the side the catch sits at its distance along the downrange line, not at its
        // distance from the thrower: the label says both.
        // A printed column's label keeps to the axis's distance: its header gives the other.
        let words = match across {
            Across::Time => format!("caught {:.1} m from the thrower", c.distance_m),
            Across::Downrange if ctx.compact() => {
                format!("caught {:.1} m downrange", down(c.position_m))
            }
            Across::Downrange => format!(
                "caught {:.1} m downrange ({:.1} m from the thrower)",
                down(c.position_m),
                c.distance_m
            ),
        };
        marks.push((
            (along(c.t_s, c.position_m), c.position_m[2]),
            Mark::Catch,
            words,
        ));
    }
    if let Some([lx, ly]) = summary.landing_point_m {
        marks.push((
            (along(summary.flight_time_s, [lx, ly, 0.0]), 0.0),
            Mark::Landing,
            "landing".to_string(),
        ));
    }
    // The marks, the greatest height last: where it falls on another mark (the range point at
    // the top of a climb) it is lifted clear, with a hairline down to where it is.
    let mut placed: Vec<(i32, i32)> = Vec::new();
    marks.sort_by_key(|(_, mark, _)| *mark == Mark::Peak);
    for (at, mark, _) in &marks {
        let (px, py) = plot.map_coordinate(at);
        let covered = placed
            .iter()
            .any(|(qx, qy)| (qx - px).pow(2) + (qy - py).pow(2) < (3 * r).pow(2));
        let spot = if *mark == Mark::Peak && covered {
            let lifted = (px, py - 3 * r);
            plot.use_screen_coord().draw(&PathElement::new(
                vec![(px, py), lifted],
                ctx.stroke(pal.ink, ctx.hair),
            ))?;
            lifted
        } else {
            (px, py)
        };
        super::marks::draw_mark(&plot.use_screen_coord(), ctx, spot, *mark)?;
        placed.push(spot);
        avoid
            .path
            .extend(box_pixels((spot.0 - r, spot.1 - r), (2 * r, 2 * r)));
    }
    for (at, _, text) in &marks {
        clear_label(plot, at, text, &small, r + ctx.px(4.0), &mut avoid, &bounds)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angle_ticks_fall_on_right_angles() {
        const ALL: f64 = 0.0;
        assert_eq!(
            angle_ticks(-20.0, 400.0, ALL),
            vec![0.0, 90.0, 180.0, 270.0, 360.0]
        );
        assert_eq!(
            angle_ticks(-10.0, 170.0, ALL),
            vec![0.0, 30.0, 60.0, 90.0, 120.0, 150.0]
        );
        assert_eq!(
            angle_ticks(-5.0, 60.0, ALL),
            vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0]
        );
        // hex6 with the arm wake: −40…80° had two labelled ticks (0 and 50).
        let ticks = angle_ticks(-40.0, 85.0, ALL);
        assert!(ticks.len() >= 4, "{ticks:?}");
        assert_eq!(ticks, vec![-30.0, 0.0, 30.0, 60.0]);
        // A short panel: its labels as far apart as a label's line, on the next coarser step.
        assert_eq!(
            angle_ticks(-10.0, 170.0, 40.0),
            vec![0.0, 45.0, 90.0, 135.0]
        );
        assert_eq!(angle_ticks(-20.0, 400.0, 150.0), vec![0.0, 180.0, 360.0]);
        // tri3's direction at a column's width: −40…220° on a panel a line and a half high, where
        // 0 and 180 stood on each other. Only the zero is labelled.
        assert_eq!(angle_ticks(-40.0, 220.0, 190.0), vec![0.0]);
    }

    #[test]
    fn downrange_points_at_the_range_point() {
        let (x, y) = downrange_dir([3.0, -4.0, 2.0]);
        assert!((x - 0.6).abs() < 1e-12 && (y + 0.8).abs() < 1e-12);
        assert_eq!(downrange_dir([0.0, 0.0, 5.0]), (1.0, 0.0));
    }

    #[test]
    fn a_narrow_axis_takes_fewer_labels() {
        // Room for every label: the axis's own count.
        assert_eq!(labels_that_fit(1000, 100.0, 9), 9);
        // 750 px at 130 px a label: five gaps, six labels.
        assert_eq!(labels_that_fit(750, 130.0, 9), 6);
        // Never fewer than two, never more than asked.
        assert_eq!(labels_that_fit(50, 130.0, 9), 2);
        assert_eq!(labels_that_fit(5000, 10.0, 4), 4);
    }

    #[test]
    fn numbers_drop_needless_decimals() {
        assert_eq!(number(&2.0), "2");
        assert_eq!(number(&-0.0), "0");
        assert_eq!(number(&2.5), "2.5");
        assert_eq!(number(&0.05), "0.05");
        assert_eq!(number(&-0.0001), "0");
        assert_eq!(number(&20.0), "20");
    }
}
