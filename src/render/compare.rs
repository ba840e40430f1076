//! The compare figure: one throw flown with Hess's model and with the rigid body. Left, both
//! paths from above (over the field's circles) and in 3-D with their shadows; right, stand-up,
//! incidence and spin against time over the span both fly. The rigid model's curves are drawn
//! through every 0.01 s sample, never thinned, so its wobble at the spin rate shows.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::charts::{chart_builder, number, plot_size, style_mesh};
use super::field::{Ground, circle_runs, ground_step};
use super::layout::{
    Context, LegendItem, draw_legend, fit_line, legend_height, padded_range, smooth_line,
};
use super::trajectory3d::{fit_box, p, projection};
use super::{CompareReport, DrawResult, Figure, FigureOptions, FlightReport};
use crate::sim::{Flight, Sample};

type Pick = fn(&Sample) -> f64;

pub(super) fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    report: &CompareReport<'_>,
    options: &FigureOptions,
) -> DrawResult<DB> {
    let c = report.comparison;
    // The layout helpers size text from a one-flight context; the rigid flight stands in.
    let single = FlightReport {
        design_name: report.design_name,
        boomerang: report.boomerang,
        throw: report.throw,
        flight: &c.rigid,
    };
    let ctx = Context::new(Figure::Compare, &single, options);
    root.fill(&ctx.colour(options.palette.paper))?;
    let body = draw_header(root, &ctx, report)?;
    let (w, h) = body.dim_in_pixel();
    let (left, right) = body.split_horizontally((w as f64 * 0.44).round() as u32);
    let (top, three_d) = left.split_vertically((h as f64 * 0.5).round() as u32);
    draw_top(
        &top,
        &ctx,
        c.hess.samples.as_slice(),
        c.rigid.samples.as_slice(),
    )?;
    draw_3d(&three_d, &ctx, &c.hess, &c.rigid)?;
    draw_series(
        &right,
        &ctx,
        &c.hess,
        &c.rigid,
        c.separation.compared_until_s,
        report.labels,
    )
}

/// The header: design and figure, the throw, and how the two flights end and part.
fn draw_header<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    report: &CompareReport<'_>,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let c = report.comparison;
    let (w, _) = root.dim_in_pixel();
    let m = ctx.margin as i32;
    let gap = (ctx.text_px * 0.35).round() as i32;
    let avail = w.saturating_sub(2 * ctx.margin);
    let body = ctx.text(ctx.text_px);
    // Named sides are not the two models: the design name says what they are.
    let heading = match report.labels {
        None => format!("{}  —  {}", report.design_name, Figure::Compare.heading()),
        Some(_) => report.design_name.to_string(),
    };
    let throw = fit_line(root, &ctx.throw_parts(), 5, &body, avail);
    let ends = |name: &str, f: &Flight| {
        format!(
            "{name}: {}, {:.2} s",
            f.summary.outcome.describe(),
            f.summary.flight_time_s
        )
    };
    let s = &c.separation;
    let [first, second] = report.labels.unwrap_or(["Hess", "rigid body"]);
    let parts = vec![
        ends(first, &c.hess),
        ends(second, &c.rigid),
        match s.first_parted_t_s {
            Some(t) => format!("1 m apart at {t:.2} s"),
            None => "never 1 m apart".to_string(),
        },
        format!("{:.1} m apart at {:.2} s", s.max_m, s.max_t_s),
    ];
    let summary = fit_line(root, &parts, 2, &body, avail);
    let mut y = m;
    root.draw_text(&heading, &ctx.bold(ctx.title_px), (m, y))?;
    y += ctx.title_px.round() as i32 + gap;
    root.draw_text(&throw, &body, (m, y))?;
    y += ctx.text_px.round() as i32 + gap;
    root.draw_text(&summary, &body, (m, y))?;
    y += ctx.text_px.round() as i32 + gap;
    let grid = ctx.colour(ctx.options.palette.grid);
    root.draw(&PathElement::new(
        vec![(m, y), (w as i32 - m, y)],
        grid.stroke_width(ctx.hair),
    ))?;
    Ok(root.split_vertically(y + gap).1)
}

fn legend(ctx: &Context<'_>, labels: Option<[&str; 2]>) -> [LegendItem; 2] {
    let pal = &ctx.options.palette;
    let [first, second] = labels.unwrap_or(["Hess's model", "rigid body"]);
    [
        LegendItem {
            label: first.to_string(),
            colour: pal.hess,
            filled: false,
            dash: super::layout::Dash::Solid,
            mark: None,
        },
        LegendItem {
            label: second.to_string(),
            colour: pal.rigid,
            filled: false,
            dash: super::layout::Dash::Solid,
            mark: None,
        },
    ]
}

/// The rigid model's lines: a little thinner, and through every sample.
fn rigid_width(ctx: &Context<'_>) -> u32 {
    ctx.line_w.saturating_sub(1).max(1)
}

fn draw_top<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    hess: &[Sample],
    rigid: &[Sample],
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let both: Vec<Sample> = hess.iter().chain(rigid).copied().collect();
    let (pw, ph) = plot_size(area, ctx, false)?;
    let ground = Ground::around(&both, 10.5, 0.04, 1.0).with_aspect(pw as f64 / ph.max(1) as f64);
    let step = ground_step(ground.size().0.max(ground.size().1));
    let mut chart = chart_builder(area, ctx, false)
        .build_cartesian_2d(ground.x_min..ground.x_max, ground.y_min..ground.y_max)?;
    chart.plotting_area().fill(&ctx.colour(pal.ground))?;
    let fmt = |v: &f64| format!("{v:.0}");
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_labels((ground.size().0 / step).round() as usize + 1)
        .y_labels((ground.size().1 / step).round() as usize + 1)
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .x_desc("X, into the wind (m)")
        .y_desc("Y, left (m)")
        .draw()?;
    let plot = chart.plotting_area();
    let field = &ctx.options.field;
    for (r, colour) in field
        .accuracy_circles_m
        .iter()
        .map(|r| (*r, pal.accuracy_circle))
        .chain(field.aussie_lines_m.iter().map(|r| (*r, pal.aussie_line)))
    {
        for run in circle_runs(r, &ground) {
            smooth_line(plot, run, ctx.stroke(colour, ctx.hair))?;
        }
    }
    plot.draw(&Circle::new(
        (0.0, 0.0),
        (ctx.small_px * 0.35).round() as i32,
        ctx.colour(pal.thrower).filled(),
    ))?;
    smooth_line(
        plot,
        hess.iter().map(|s| (s.position_m[0], s.position_m[1])),
        ctx.stroke(pal.hess, ctx.path_w),
    )?;
    plot.draw(&PathElement::new(
        rigid
            .iter()
            .map(|s| (s.position_m[0], s.position_m[1]))
            .collect::<Vec<_>>(),
        ctx.stroke(pal.rigid, rigid_width(ctx)),
    ))?;
    for (samples, colour) in [(hess, pal.hess), (rigid, pal.rigid)] {
        if let Some(last) = samples.last() {
            plot.draw(&Cross::new(
                (last.position_m[0], last.position_m[1]),
                (ctx.small_px * 0.45).round() as i32,
                ctx.stroke(colour, ctx.line_w),
            ))?;
        }
    }
    Ok(())
}

fn draw_3d<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    hess: &Flight,
    rigid: &Flight,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let both: Vec<Sample> = hess.samples.iter().chain(&rigid.samples).copied().collect();
    let ground = Ground::around(&both, 10.5, 0.04, 1.0);
    let step = ground_step(ground.size().0.max(ground.size().1));
    let ground = Ground::around(&both, 10.5, 0.04, step);
    let top_m = both.iter().map(|s| s.position_m[2]).fold(2.0, f64::max) * 1.1;
    let (aw, ah) = area.dim_in_pixel();
    let m = ctx.margin;
    let (gw, gh) = ground.size();
    let sides = fit_box(
        (gw, top_m, gh),
        &ctx.options.view,
        (aw.saturating_sub(2 * m), ah.saturating_sub(2 * m)),
    );
    let mut chart = ChartBuilder::on(area).margin(m).build_cartesian_3d(
        ground.x_min..ground.x_max,
        0.0..top_m,
        -ground.y_max..-ground.y_min,
    )?;
    chart.set_3d_pixel_range(sides);
    chart.with_projection(projection(&ctx.options.view));
    let plot = chart.plotting_area();
    plot.draw(&Polygon::new(
        vec![
            p(ground.x_min, ground.y_min, 0.0),
            p(ground.x_max, ground.y_min, 0.0),
            p(ground.x_max, ground.y_max, 0.0),
            p(ground.x_min, ground.y_max, 0.0),
        ],
        ctx.colour(pal.ground).filled(),
    ))?;
    let grid = ctx.stroke(pal.grid, ctx.hair);
    let mut x = (ground.x_min / step).ceil() * step;
    while x <= ground.x_max + 1e-9 {
        plot.draw(&PathElement::new(
            vec![p(x, ground.y_min, 0.0), p(x, ground.y_max, 0.0)],
            grid,
        ))?;
        x += step;
    }
    let mut y = (ground.y_min / step).ceil() * step;
    while y <= ground.y_max + 1e-9 {
        plot.draw(&PathElement::new(
            vec![p(ground.x_min, y, 0.0), p(ground.x_max, y, 0.0)],
            grid,
        ))?;
        y += step;
    }
    for r in &ctx.options.field.accuracy_circles_m {
        for run in circle_runs(*r, &ground) {
            smooth_line(
                plot,
                run.into_iter().map(|(x, y)| p(x, y, 0.0)),
                ctx.stroke(pal.accuracy_circle, ctx.hair),
            )?;
        }
    }
    for f in [hess, rigid] {
        smooth_line(
            plot,
            f.samples
                .iter()
                .map(|s| p(s.position_m[0], s.position_m[1], 0.0)),
            ctx.stroke(pal.shadow, ctx.hair),
        )?;
    }
    plot.draw(&PathElement::new(
        vec![
            p(0.0, 0.0, 0.0),
            p(0.0, 0.0, ctx.options.field.thrower_height_m),
        ],
        ctx.stroke(pal.thrower, ctx.line_w),
    ))?;
    smooth_line(
        plot,
        hess.samples
            .iter()
            .map(|s| p(s.position_m[0], s.position_m[1], s.position_m[2])),
        ctx.stroke(pal.hess, ctx.path_w),
    )?;
    plot.draw(&PathElement::new(
        rigid
            .samples
            .iter()
            .map(|s| p(s.position_m[0], s.position_m[1], s.position_m[2]))
            .collect::<Vec<_>>(),
        ctx.stroke(pal.rigid, rigid_width(ctx)),
    ))?;
    let note = format!("3-D, one scale; grid {step:.0} m");
    area.draw_text(&note, &ctx.text(ctx.small_px), (m as i32, m as i32))?;
    Ok(())
}

fn draw_series<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    hess: &Flight,
    rigid: &Flight,
    until_s: f64,
    labels: Option<[&str; 2]>,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let (legend_area, rest) = area.split_vertically(legend_height(ctx));
    draw_legend(&legend_area, ctx, &legend(ctx, labels))?;
    let t_end = until_s.max(0.1);
    let panels: [(&str, Pick); 3] = [
        ("stand-up (°)", |s| s.stand_up_deg),
        ("incidence (°)", |s| s.incidence_deg),
        ("spin (Hz)", |s| s.spin_hz),
    ];
    let rows = rest.split_evenly((3, 1));
    for (i, ((name, pick), panel)) in panels.into_iter().zip(rows.iter()).enumerate() {
        let within = |f: &Flight| -> Vec<(f64, f64)> {
            f.samples
                .iter()
                .filter(|s| s.t_s <= t_end + 1e-9)
                .map(|s| (s.t_s, pick(s)))
                .collect()
        };
        let (hp, rp) = (within(hess), within(rigid));
        let (lo, hi) = padded_range(hp.iter().chain(&rp).map(|(_, v)| *v), 0.06, (0.0, 1.0));
        let last = i == 2;
        let mut builder = chart_builder(panel, ctx, false);
        if !last {
            builder.x_label_area_size((ctx.small_px * 1.9).round() as u32);
        }
        let mut chart = builder.build_cartesian_2d(0.0..t_end, lo..hi)?;
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, ctx)
            .x_label_formatter(&number)
            .y_label_formatter(&number)
            .y_labels(5)
            .y_desc(name);
        if last {
            mesh.x_desc("time (s), over the span both fly");
        }
        mesh.draw()?;
        smooth_line(chart.plotting_area(), hp, ctx.stroke(pal.hess, ctx.line_w))?;
        chart.draw_series(LineSeries::new(rp, ctx.stroke(pal.rigid, rigid_width(ctx))))?;
    }
    Ok(())
}
