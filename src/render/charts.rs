//! The time-series figures — angles, spin-speed and side — and the 2-D chart frame they share
//! with the top and plan figures: label areas sized to the text, the grid, tick labels and axis
//! names in the bundled font. Legends sit in a row above the data, never over it.

use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::DrawResult;
use super::layout::{Context, LegendItem, draw_legend, legend_height, padded_range, smooth_line};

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

/// A tick label: whole numbers without decimals.
pub(super) fn number(v: &f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{:.0}", v.round() + 0.0)
    } else {
        format!("{v:.1}")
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

pub(super) fn draw_angles<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let samples = &ctx.report.flight.samples;
    let series: [(&str, super::Rgb, fn(&crate::sim::Sample) -> f64); 4] = [
        ("stand-up", pal.stand_up, |s| s.stand_up_deg),
        ("direction", pal.direction, |s| s.direction_deg),
        ("elevation", pal.elevation, |s| s.elevation_deg),
        ("incidence", pal.incidence, |s| s.incidence_deg),
    ];
    let items: Vec<_> = series.iter().map(|(l, c, _)| item(l, *c)).collect();
    let area = with_legend(area, ctx, &items)?;
    let (lo, hi) = padded_range(
        series
            .iter()
            .flat_map(|(_, _, f)| samples.iter().map(f))
            .chain([0.0]),
        0.05,
        (-10.0, 90.0),
    );
    let mut chart = chart_builder(&area, ctx, false).build_cartesian_2d(time_range(ctx), lo..hi)?;
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_label_formatter(&number)
        .y_label_formatter(&number)
        .x_desc("time (s)")
        .y_desc("angle (°)")
        .draw()?;
    let t = time_range(ctx);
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
    plot.draw(
        &(EmptyElement::at((t.end, release))
            + Text::new(
                format!("released at {release:.2} m"),
                (-4, -3),
                small.pos(Pos::new(HPos::Right, VPos::Bottom)),
            )),
    )?;
    let x_mid = 0.5 * (t.start + t.end);
    let beside = |x: f64| {
        if x > x_mid {
            (-(r + 4), HPos::Right)
        } else {
            (r + 4, HPos::Left)
        }
    };
    let (dx, hpos) = beside(summary.max_height_t_s);
    plot.draw(
        &(EmptyElement::at((summary.max_height_t_s, summary.max_height_m))
            + Circle::new((0, 0), r, ctx.colour(pal.height).filled())
            + Text::new(
                format!(
                    "greatest height {:.1} m at {:.1} s",
                    summary.max_height_m, summary.max_height_t_s
                ),
                (dx, -r),
                small.pos(Pos::new(hpos, VPos::Bottom)),
            )),
    )?;
    let (dx, hpos) = beside(summary.range_t_s);
    plot.draw(
        &(EmptyElement::at((summary.range_t_s, summary.range_point_m[2]))
            + Circle::new((0, 0), r, ctx.colour(pal.range_point).filled())
            + Circle::new((0, 0), r, ctx.stroke(pal.ink, 1))
            + Text::new(
                format!("range point, {:.1} m out", summary.range_m),
                (dx, r),
                small.pos(Pos::new(hpos, VPos::Top)),
            )),
    )?;
    if summary.landing_point_m.is_some() {
        plot.draw(
            &(EmptyElement::at((summary.flight_time_s, 0.0))
                + Cross::new((0, 0), r + 1, ctx.stroke(pal.landing, ctx.line_w + 1))
                + Text::new(
                    "landing".to_string(),
                    (-(r + 4), -(ctx.small_px * 1.6) as i32),
                    small.pos(Pos::new(HPos::Right, VPos::Bottom)),
                )),
        )?;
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
    }
}
