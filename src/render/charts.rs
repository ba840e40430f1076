//! The time-series figures — angles, spin-speed and side — and the 2-D chart frame they share
//! with the top and plan figures: label areas sized to the text, the grid, tick labels and axis
//! names in the bundled font. Legends sit in a row above the data, never over it.

use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;

use super::DrawResult;
use super::layout::{
    Context, LegendItem, box_pixels, clear_label, clearest, draw_legend, legend_height,
    padded_range, pixel_points, smooth_line,
};

/// A chart builder on `area` with label areas for tick labels and axis names (and a right-hand
/// axis when `right`).
pub(super) fn chart_builder<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    right: bool,
) -> ChartBuilder<'a, 'b, DB> {
    let mut b = ChartBuilder::on(area);
    let x_label = (ctx.small_px * 1.9 + ctx.text_px * 1.5).round() as u32;
    let y_label = (ctx.small_px * 3.0 + ctx.text_px * 1.7).round() as u32;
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
        .bold_line_style(ctx.stroke(pal.grid, 1))
        .light_line_style(TRANSPARENT)
        .axis_style(ctx.stroke(pal.ink, 1))
        .set_all_tick_mark_size(4)
}

/// A tick label: at most three decimals, trailing zeros dropped ("2", "2.5", "0.05").
pub(super) fn number(v: &f64) -> String {
    let text = format!("{:.3}", v + 0.0);
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.to_string()
    }
}

/// The legend row above a chart, and the area left for the chart.
fn with_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    items: &[LegendItem],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (legend, rest) = area.split_vertically(legend_height(ctx));
    draw_legend(&legend, ctx, items)?;
    Ok(rest)
}

fn item(label: &str, colour: super::Rgb) -> LegendItem {
    LegendItem {
        label: label.to_string(),
        colour,
        filled: false,
    }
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
    let direction: (&str, super::Rgb, Angle) = ("direction", pal.direction, |s| s.direction_deg);
    let others: [(&str, super::Rgb, Angle); 3] = [
        ("stand-up", pal.stand_up, |s| s.stand_up_deg),
        ("elevation", pal.elevation, |s| s.elevation_deg),
        ("incidence", pal.incidence, |s| s.incidence_deg),
    ];
    let items: Vec<_> = others
        .iter()
        .chain([&direction])
        .map(|(l, c, _)| item(l, *c))
        .collect();
    let area = with_legend(area, ctx, &items)?;
    let (_, h) = area.dim_in_pixel();
    let (upper, lower) = area.split_vertically((h as f64 * 0.36).round() as u32);
    let t = time_range(ctx);
    let panels = [
        (&upper, "direction (°)", vec![direction]),
        (&lower, "angle (°)", others.to_vec()),
    ];
    for (i, (panel, name, series)) in panels.into_iter().enumerate() {
        let (lo, hi) = padded_range(
            series
                .iter()
                .flat_map(|(_, _, f)| samples.iter().map(f))
                .chain([0.0]),
            0.06,
            (-10.0, 90.0),
        );
        let mut builder = chart_builder(panel, ctx, false);
        let last = i == 1;
        if !last {
            builder.x_label_area_size((ctx.small_px * 1.9).round() as u32);
        }
        let mut chart = builder.build_cartesian_2d(t.clone(), lo..hi)?;
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, ctx)
            .x_label_formatter(&number)
            .y_label_formatter(&number)
            .y_labels(if last { 10 } else { 5 })
            .y_desc(name);
        if last {
            mesh.x_desc("time (s)");
        }
        mesh.draw()?;
        chart.draw_series(LineSeries::new(
            [(t.start, 0.0), (t.end, 0.0)],
            ctx.stroke(pal.ink, 1),
        ))?;
        for (_, c, f) in series {
            smooth_line(
                chart.plotting_area(),
                samples.iter().map(|s| (s.t_s, f(s))),
                ctx.stroke(c, ctx.line_w),
            )?;
        }
    }
    Ok(())
}

pub(super) fn draw_spin_speed<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let samples = &ctx.report.flight.samples;
    let area = with_legend(
        area,
        ctx,
        &[
            item("spin (left axis)", pal.spin),
            item("speed (right axis)", pal.speed),
        ],
    )?;
    let top = |f: fn(&crate::sim::Sample) -> f64| samples.iter().map(f).fold(1.0, f64::max) * 1.1;
    let mut chart = chart_builder(&area, ctx, true)
        .build_cartesian_2d(time_range(ctx), 0.0..top(|s| s.spin_hz))?
        .set_secondary_coord(time_range(ctx), 0.0..top(|s| s.speed_m_s));
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_label_formatter(&number)
        .y_label_formatter(&number)
        .y_label_style(ctx.text_in(ctx.small_px, pal.spin))
        .x_desc("time (s)")
        .y_desc("spin (Hz)")
        .axis_desc_style(ctx.text(ctx.text_px))
        .draw()?;
    chart
        .configure_secondary_axes()
        .label_style(ctx.text_in(ctx.small_px, pal.speed))
        .axis_desc_style(ctx.text(ctx.text_px))
        .axis_style(ctx.stroke(pal.ink, 1))
        .y_label_formatter(&number)
        .y_desc("speed (m/s)")
        .draw()?;
    smooth_line(
        chart.plotting_area(),
        samples.iter().map(|s| (s.t_s, s.spin_hz)),
        ctx.stroke(pal.spin, ctx.line_w),
    )?;
    let speed_top = top(|s| s.speed_m_s);
    let spin_top = top(|s| s.spin_hz);
    // The speed on the spin axis's scale, so it can be drawn on the primary coordinates.
    let on_spin_axis = |v: f64| v / speed_top * spin_top;
    smooth_line(
        chart.plotting_area(),
        samples.iter().map(|s| (s.t_s, on_spin_axis(s.speed_m_s))),
        ctx.stroke(pal.speed, ctx.line_w),
    )?;
    Ok(())
}

pub(super) fn draw_side<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    use crate::sim::summary::CATCH_BAND_M;
    let pal = &ctx.options.palette;
    let samples = &ctx.report.flight.samples;
    let summary = &ctx.report.flight.summary;
    let release = ctx.report.throw.height_m;
    let area = with_legend(
        area,
        ctx,
        &[
            item("height", pal.height),
            item("release height", pal.release_height),
            LegendItem {
                label: "catch band".to_string(),
                colour: pal.catch_band,
                filled: true,
            },
        ],
    )?;
    let t = time_range(ctx);
    let top = summary.max_height_m.max(release).max(CATCH_BAND_M.1) * 1.15;
    let mut chart = chart_builder(&area, ctx, false).build_cartesian_2d(t.clone(), 0.0..top)?;
    chart.plotting_area().draw(&Rectangle::new(
        [(t.start, CATCH_BAND_M.0), (t.end, CATCH_BAND_M.1)],
        ctx.colour(pal.catch_band).filled(),
    ))?;
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_label_formatter(&number)
        .y_label_formatter(&number)
        .x_desc("time (s)")
        .y_desc("height (m)")
        .draw()?;
    let dash = ((ctx.small_px * 0.6) as u32, (ctx.small_px * 0.4) as u32);
    chart.draw_series(DashedLineSeries::new(
        [(t.start, release), (t.end, release)],
        dash.0,
        dash.1,
        ctx.stroke(pal.release_height, ctx.line_w),
    ))?;
    smooth_line(
        chart.plotting_area(),
        samples.iter().map(|s| (s.t_s, s.height_m())),
        ctx.stroke(pal.height, ctx.line_w + 1),
    )?;

    let plot = chart.plotting_area();
    let small = ctx.text(ctx.small_px);
    let r = (ctx.small_px * 0.42).round() as i32;
    let bounds = plot.get_pixel_range();
    let mut avoid = pixel_points(plot, samples.iter().map(|s| (s.t_s, s.height_m())), 1);
    // The release height's label just above its line, where the curve is farthest away.
    let text = format!("released at {release:.2} m");
    let (w, h) = plot.estimate_text_size(&text, &small)?;
    let size = (w as i32, h as i32);
    let corners: Vec<_> = [0.97, 0.5, 0.25, 0.75, 0.03]
        .iter()
        .map(|f| {
            let (x, y) = plot.map_coordinate(&(t.start + f * (t.end - t.start), release));
            (x - (f * w as f64) as i32, y - size.1 - 3)
        })
        .collect();
    let corner = clearest(&corners, size, &avoid, &bounds, size.1);
    avoid.extend(box_pixels(corner, size));
    plot.use_screen_coord()
        .draw(&Text::new(text, corner, small.clone()))?;

    let marker = |at: (f64, f64), c: super::Rgb| {
        EmptyElement::at(at)
            + Circle::new((0, 0), r, ctx.colour(c).filled())
            + Circle::new((0, 0), r, ctx.stroke(pal.ink, 1))
    };
    let peak = (summary.max_height_t_s, summary.max_height_m);
    let range = (summary.range_t_s, summary.range_point_m[2]);
    for (at, c) in [(peak, pal.height), (range, pal.range_point)] {
        plot.draw(&marker(at, c))?;
        let (x, y) = plot.map_coordinate(&at);
        avoid.extend(box_pixels((x - r, y - r), (2 * r, 2 * r)));
    }
    let peak_text = format!(
        "greatest height {:.1} m at {:.1} s",
        summary.max_height_m, summary.max_height_t_s
    );
    clear_label(plot, &peak, &peak_text, &small, r + 4, &mut avoid, &bounds)?;
    let range_text = format!("range point, {:.1} m out", summary.range_m);
    clear_label(
        plot,
        &range,
        &range_text,
        &small,
        r + 4,
        &mut avoid,
        &bounds,
    )?;
    if summary.landing_point_m.is_some() {
        let at = (summary.flight_time_s, 0.0);
        let cross = Cross::new((0, 0), r + 1, ctx.stroke(pal.landing, ctx.line_w + 1));
        plot.draw(&(EmptyElement::at(at) + cross))?;
        clear_label(plot, &at, "landing", &small, r + 4, &mut avoid, &bounds)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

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
