//! The compare figure: one throw flown on two labelled sides (Hess's model and the rigid body, or
//! one model with and without the arm wake, …). Left, both paths from above (over the field's
//! circles) and in 3-D with their shadows; right, stand-up, incidence and spin against time over
//! the span both fly.
//!
//! A side sampled less often than it steps (the rigid body: every 0.01 s, while it nods at once
//! and twice the spin rate, 21 and 42 Hz for the sample throw) is drawn against time as a band:
//! the least and greatest value over the steps between each two samples
//! ([`crate::sim::SampleBand`]), taken over a turn about each interval. A line through its
//! samples would alias the nodding into a zig-zag of the wrong frequency; the band shows how far
//! it really swings. Its path, which the nodding hardly moves, is a line through the samples.

use plotters::coord::Shift;
use plotters::coord::ranged1d::BoldPoints;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::charts::{
    chart_builder, ground_labels, labels_that_fit, number, plot_size, style_mesh, y_label_line,
    y_label_room,
};
use super::colours::Rgb;
use super::context::{Context, ellipsized, fit_line};
use super::error::{DrawResult, RenderError, draw_error};
use super::field::{Ground, circle_runs, ground_step};
use super::figure::Figure;
use super::flight::check_plottable;
use super::legend::{LegendItem, draw_header_lines, legend_above};
use super::lines::{Dash, pixel_points, series_line, smooth_line};
use super::marks::Mark;
use super::options::FigureOptions;
use super::output::Render;
use super::placement::{Bounds, LabelBox, Taken, clearest, text_at_corner, written_or_clear};
use super::report::{CompareReport, FlightReport};
use super::size::FigureSize;
use super::ticks::padded_range;
use super::trajectory3d::{fit_box, ground_plane, p, projection};
use super::{font, vector};
use crate::sim::{Flight, Model, Sample, SampleBand, Span};
use crate::study::compare::FlownSide;

type Pick = fn(&Sample) -> f64;
type PickBand = fn(&SampleBand) -> Span;

/// Whether the sides are the classic pair: Hess's model, then the rigid body, called so.
fn classic(sides: &[FlownSide; 2]) -> bool {
    sides[0].config.model == Model::Hess
        && sides[1].config.model == Model::Rigid
        && sides[0].label == "Hess"
        && sides[1].label == "rigid body"
}

/// How side B's lines are drawn: a second pattern when it is a line like side A's, so the two
/// read apart in grey; the rigid body's own solid, thinner line when its curves are bands.
fn second_dash(sides: &[FlownSide; 2]) -> Dash {
    if sides[1].bands.is_empty() {
        Dash::Long
    } else {
        Dash::Solid
    }
}

impl Render for CompareReport<'_> {
    type Options = FigureOptions;

    fn size(options: &FigureOptions) -> FigureSize {
        options.size()
    }

    fn draw_svg(&self, options: &FigureOptions) -> Result<String, RenderError> {
        FigureOptions::check_size(options.width_px, options.height_px)?;
        for f in self.comparison.sides.iter().map(|s| &s.flight) {
            if f.samples.is_empty() {
                return Err(RenderError::EmptyFlight);
            }
            check_plottable(&f.samples)?;
        }
        font::register();
        let (w, h) = (options.width_px, options.height_px);
        vector::draw_svg(w, h, |root| {
            draw(root, self, options).map_err(|e| draw_error(Figure::Compare, e))
        })
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    report: &CompareReport<'_>,
    options: &FigureOptions,
) -> DrawResult<DB> {
    let c = report.comparison;
    let [a, b] = &c.sides;
    // The layout helpers size text from a one-flight context; side B stands in.
    let single = FlightReport {
        design_name: report.design_name,
        boomerang: report.boomerang,
        throw: report.throw,
        flight: &b.flight,
        config: &b.config,
    };
    let ctx = Context::new(Figure::Compare, &single, options);
    root.fill(&ctx.colour(options.palette.paper))?;
    let body = draw_header(root, &ctx, report)?;
    // A printed column is too narrow for the legend over the right-hand column (three rows
    // there left its panels no height): it runs across the figure under the header.
    let body = if ctx.compact() {
        legend_above(&body, &ctx, &legend(&ctx, &c.sides))?
    } else {
        body
    };
    let (w, h) = body.dim_in_pixel();
    let (left, right) = body.split_horizontally((w as f64 * 0.44).round() as u32);
    let (top, three_d) = left.split_vertically((h as f64 * 0.5).round() as u32);
    let dash = second_dash(&c.sides);
    draw_top(
        &top,
        &ctx,
        a.flight.samples.as_slice(),
        b.flight.samples.as_slice(),
        dash,
    )?;
    draw_3d(&three_d, &ctx, &a.flight, &b.flight, dash)?;
    draw_series(&right, &ctx, &c.sides, c.separation.compared_until_s)
}

/// The header: design and figure, the throw, and how the two flights end and part.
fn draw_header<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    report: &CompareReport<'_>,
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    let c = report.comparison;
    let [a, b] = &c.sides;
    let (w, _) = root.dim_in_pixel();
    let avail = w.saturating_sub(2 * ctx.margin);
    let body = ctx.text(ctx.text_px);
    // The sides' labels in the title where they fit; else the figure's own heading (the legend
    // names the sides), cut with an ellipsis only if even that is too long.
    let title = ctx.bold(ctx.title_px);
    let name = crate::present::named_for_hand(report.design_name, report.throw.hand);
    let generic = format!("{name}  —  {}", Figure::Compare.heading());
    // Not the classic pair: the legend names each side in full; the title says what it is.
    let named = (!classic(&c.sides)).then(|| format!("{name}  —  one throw flown two ways"));
    let heading = match named {
        Some(h)
            if root
                .estimate_text_size(&h, &title)
                .is_ok_and(|(w, _)| w <= avail) =>
        {
            h
        }
        _ => ellipsized(root, &generic, &title, avail),
    };
    // A printed column keeps the throw to one line, as the flight figures do: as many parts
    // as fit (at least the first two, cut if even they do not).
    let throw = if ctx.compact() {
        let line = fit_line(root, &ctx.throw_parts(), 2, &body, avail);
        ellipsized(root, &line, &body, avail)
    } else {
        fit_line(root, &ctx.throw_parts(), 5, &body, avail)
    };
    let ends = |side: &FlownSide, words: fn(&crate::sim::Return) -> String| {
        let s = &side.flight.summary;
        format!(
            "{}: {}, {:.2} s",
            side.label,
            words(&s.outcome),
            s.flight_time_s
        )
    };
    let s = &c.separation;
    let mut both = [a, b].map(|side| ends(side, crate::present::return_words));
    // Long labels: the returns in fewer words rather than off the edge.
    let fits = |parts: &[String; 2]| {
        root.estimate_text_size(&parts.join("  ·  "), &body)
            .is_ok_and(|(w, _)| w <= avail)
    };
    if !fits(&both) {
        both = [a, b].map(|side| ends(side, crate::present::brief_return_words));
    }
    if !fits(&both) {
        // Still too long: each return's first words only (`not down`, `caught 4.7 m`).
        both = [a, b].map(|side| {
            let outcome = &side.flight.summary.outcome;
            format!(
                "{}: {}",
                side.label,
                crate::present::first_return_words(outcome)
            )
        });
    }
    if !fits(&both) {
        // Labels longer than half the line: each cut with an ellipsis to its half.
        let sep = root
            .estimate_text_size("  ·  ", &body)
            .map_or(0, |(w, _)| w);
        let half = avail.saturating_sub(sep) / 2;
        both = [a, b].map(|side| {
            let words = format!(
                ": {}",
                crate::present::first_return_words(&side.flight.summary.outcome)
            );
            let words_w = root.estimate_text_size(&words, &body).map_or(0, |(w, _)| w);
            let label = ellipsized(root, &side.label, &body, half.saturating_sub(words_w));
            format!("{label}{words}")
        });
    }
    let [end_a, end_b] = both;
    let parts = vec![
        end_a,
        end_b,
        match s.first_parted_t_s {
            Some(t) => format!("1 m apart at {t:.2} s"),
            None => "never 1 m apart".to_string(),
        },
        format!("{:.1} m apart at {:.2} s", s.max_m, s.max_t_s),
    ];
    let summary = fit_line(root, &parts, 2, &body, avail);
    draw_header_lines(
        root,
        ctx,
        &[
            (heading, &title, ctx.title_px),
            (throw, &body, ctx.text_px),
            (summary, &body, ctx.text_px),
        ],
    )
}

/// A side in full: its model and every setting that is not the default (the arm wake, the preset,
/// the steps), in the text report's words; `no arm wake` when only the other side has one.
fn side_words(side: &FlownSide, other: &FlownSide) -> String {
    let mut parts = vec![match side.config.model {
        Model::Hess => "Hess's model".to_string(),
        Model::Rigid => "rigid body".to_string(),
    }];
    parts.extend(
        crate::present::figure_settings_parts(&side.config)
            .into_iter()
            .filter(|p| p != "rigid body"),
    );
    if side.config.inflow.is_none() && !other.config.inflow.is_none() {
        parts.push(crate::present::inflow_words(side.config.inflow).to_string());
    }
    parts.join(", ")
}

fn legend(ctx: &Context<'_>, sides: &[FlownSide; 2]) -> Vec<LegendItem> {
    let pal = &ctx.options.palette;
    // The classic pair is named by its models; any other by its labels and each side in full.
    let [a, b] = if classic(sides) {
        ["Hess's model".to_string(), "rigid body".to_string()]
    } else {
        [(0, 1), (1, 0)].map(|(i, j)| {
            let words = side_words(&sides[i], &sides[j]);
            if words == sides[i].label {
                words
            } else {
                format!("{}: {words}", sides[i].label)
            }
        })
    };
    // A band beside a line says what it is; two bands need no words for it.
    let one_band = sides[0].bands.is_empty() != sides[1].bands.is_empty();
    let item = |label: &str, side: &FlownSide, colour: Rgb, dash: Dash| {
        if side.bands.is_empty() {
            LegendItem::line(label, colour, dash)
        } else if one_band {
            LegendItem::area(&format!("{label} (range over a turn)"), colour)
        } else {
            LegendItem::area(label, colour)
        }
    };
    vec![
        item(&a, &sides[0], pal.hess, Dash::Solid),
        item(&b, &sides[1], pal.rigid, second_dash(sides)),
        LegendItem::mark("where each stops", Mark::Landing, pal),
    ]
}

/// Side B's path lines: a little thinner, through every sample.
fn rigid_width(ctx: &Context<'_>) -> u32 {
    ctx.line_w.saturating_sub(1).max(1)
}

fn draw_top<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    hess: &[Sample],
    rigid: &[Sample],
    dash: Dash,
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
    // The panel is narrow: a label a grid step where they fit, fewer where they would run
    // together.
    let (x_labels, y_labels) = ground_labels(ctx, &ground, step, (pw, ph), fmt);
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_labels(x_labels)
        .y_labels(y_labels)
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
    series_line(
        plot,
        ctx,
        rigid.iter().map(|s| (s.position_m[0], s.position_m[1])),
        ctx.stroke(pal.rigid, rigid_width(ctx)),
        dash,
    )?;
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
    dash: Dash,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let both: Vec<Sample> = hess.samples.iter().chain(&rigid.samples).copied().collect();
    // Fitted to the two flights, as the trajectory3d figure's box is.
    let ground = Ground::fitted(&both, 2.5, 0.05);
    let step = ground_step(ground.size().0.max(ground.size().1));
    let top_m = both.iter().map(|s| s.position_m[2]).fold(2.0, f64::max) * 1.06;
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
    ground_plane(plot, ctx, &ground, step)?;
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
    series_line(
        plot,
        ctx,
        rigid
            .samples
            .iter()
            .map(|s| p(s.position_m[0], s.position_m[1], s.position_m[2])),
        ctx.stroke(pal.rigid, rigid_width(ctx)),
        dash,
    )?;
    // Axes through the thrower, their far ends named with their values, and the height at the
    // top of the thrower's pole's line: the inset's orientation and scale.
    let axis_ink = ctx.stroke(pal.ink, ctx.hair);
    let small = ctx.text(ctx.small_px);
    plot.draw(&PathElement::new(
        vec![p(ground.x_min, 0.0, 0.0), p(ground.x_max, 0.0, 0.0)],
        axis_ink,
    ))?;
    plot.draw(&PathElement::new(
        vec![p(0.0, ground.y_min, 0.0), p(0.0, ground.y_max, 0.0)],
        axis_ink,
    ))?;
    plot.draw(&PathElement::new(
        vec![p(0.0, 0.0, 0.0), p(0.0, 0.0, top_m)],
        axis_ink,
    ))?;
    // The note first; then each axis's words at its end, or by the one rule (clear of the
    // paths, on no words placed, inside the inset) where they would cover other words.
    let note = format!("3-D, one scale; grid {step:.0} m");
    let (ax, ay) = area.get_base_pixel();
    let corner = (ax + m as i32, ay + m as i32);
    let (w, h) = area.estimate_text_size(&note, &small)?;
    let mut taken = Taken::path(
        [hess, rigid]
            .iter()
            .flat_map(|f| {
                pixel_points(
                    plot,
                    f.samples
                        .iter()
                        .map(|s| p(s.position_m[0], s.position_m[1], s.position_m[2])),
                    ctx.px(2.0),
                )
            })
            .collect(),
    );
    taken.add_label(corner, (w as i32, h as i32));
    let (xs, ys) = area.get_pixel_range();
    let bounds: Bounds = (xs, ys);
    for (at, text) in [
        (
            p(ground.x_max, 0.0, 0.0),
            format!("X {} m", super::ticks::format_tick(ground.x_max, 1.0)),
        ),
        (
            p(0.0, ground.y_max, 0.0),
            format!("Y {} m", super::ticks::format_tick(ground.y_max, 1.0)),
        ),
        (
            p(0.0, 0.0, top_m),
            format!("{} m up", super::ticks::format_tick(top_m, 1.0)),
        ),
    ] {
        let (w, h) = plot.estimate_text_size(&text, &small)?;
        let size = (w as i32, h as i32);
        let anchor = plot.map_coordinate(&at);
        if let Some(c) = written_or_clear(anchor, anchor, size, ctx.px(3.0), &taken, &bounds) {
            taken.add_label(c, size);
            text_at_corner(plot, c, &text, &small)?;
        }
    }
    area.draw_text(&note, &small, (m as i32, m as i32))?;
    Ok(())
}

fn draw_series<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    sides: &[FlownSide; 2],
    until_s: f64,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let rest = if ctx.compact() {
        area.clone()
    } else {
        legend_above(area, ctx, &legend(ctx, sides))?
    };
    let t_end = until_s.max(0.1);
    let panels: [(&str, Pick, PickBand); 3] = [
        ("stand-up (°)", |s| s.stand_up_deg, |b| b.stand_up_deg),
        ("incidence (°)", |s| s.incidence_deg, |b| b.incidence_deg),
        ("spin (Hz)", |s| s.spin_hz, |b| b.spin_hz),
    ];
    let dash = second_dash(sides);
    // On a printed column only the last panel numbers the time axis and names it: it takes
    // the height of that on top of its share, so the four plots are as tall.
    let rows = if ctx.compact() {
        let (_, h) = rest.dim_in_pixel();
        let named = (ctx.small_px * 1.9 + ctx.text_px * 1.5).round() as u32;
        let extra = named.saturating_sub(ctx.px(6.0).max(1) as u32);
        let share = h.saturating_sub(extra) / 4;
        let (upper, last) = rest.split_vertically(3 * share);
        let mut rows = upper.split_evenly((3, 1));
        rows.push(last);
        rows
    } else {
        rest.split_evenly((4, 1))
    };
    for ((name, pick, pick_band), panel) in panels.into_iter().zip(rows.iter()) {
        let within = |f: &Flight| -> Vec<(f64, f64)> {
            f.samples
                .iter()
                .filter(|s| s.t_s <= t_end + 1e-9)
                .map(|s| (s.t_s, pick(s)))
                .collect()
        };
        let lines = [within(&sides[0].flight), within(&sides[1].flight)];
        let bands: [Vec<&SampleBand>; 2] = [0, 1].map(|k| {
            sides[k]
                .bands
                .iter()
                .filter(|b| b.t_to_s <= t_end + 1e-9)
                .collect()
        });
        let band_values = bands.iter().flatten().flat_map(|b| {
            let s = pick_band(b);
            [s.min, s.max]
        });
        let (lo, hi) = padded_range(
            lines.iter().flatten().map(|(_, v)| *v).chain(band_values),
            0.06,
            (0.0, 1.0),
        );
        // On a printed column the panels share the time axis numbered under the last one: the
        // others keep its ticks, not its numbers nor the height they take.
        let numbered = !ctx.compact();
        let mut builder = chart_builder(panel, ctx, false);
        builder.x_label_area_size(if numbered {
            (ctx.small_px * 1.9).round() as u32
        } else {
            ctx.px(6.0).max(1) as u32
        });
        let mut chart = builder.build_cartesian_2d(0.0..t_end, lo..hi)?;
        let y_labels = value_labels(&chart, ctx);
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, ctx)
            .x_labels(time_labels(panel, ctx))
            .x_label_formatter(&number)
            .y_label_formatter(&number)
            .y_labels(y_labels);
        if numbered {
            mesh.y_desc(name);
        } else {
            mesh.x_label_style(ctx.text(ctx.small_px).color(&TRANSPARENT));
        }
        mesh.draw()?;
        let plot = chart.plotting_area();
        // Side B first, side A over it.
        let looks = [(pal.hess, Dash::Solid), (pal.rigid, dash)];
        for k in [1, 0] {
            let (colour, dash) = looks[k];
            if bands[k].is_empty() {
                series_line(
                    plot,
                    ctx,
                    lines[k].iter().copied(),
                    ctx.stroke(colour, ctx.line_w),
                    dash,
                )?;
            } else {
                draw_band(plot, ctx, &bands[k], pick_band, colour)?;
            }
        }
        if !numbered {
            let curves = lines.iter().flatten().map(|&(t, v)| (t, v));
            name_inside(plot, ctx, name, curves, &[])?;
        }
    }
    draw_separation(&rows[3], ctx, sides, t_end)
}

/// A panel's name inside its plot, in the corner clearest of its curves (`curves`, data points)
/// and of the texts `placed`: a printed column's panels are shorter than their names turned
/// beside them. No halo: on a plot two lines high it would hide the data, where a line through
/// the letters hides nothing.
fn name_inside<DB: DrawingBackend>(
    plot: &DrawingArea<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    ctx: &Context<'_>,
    name: &str,
    curves: impl Iterator<Item = (f64, f64)>,
    placed: &[LabelBox],
) -> DrawResult<DB> {
    let style = ctx.text(ctx.small_px);
    let (w, h) = plot.estimate_text_size(name, &style)?;
    let (w, h) = (w as i32, h as i32);
    let (xs, ys) = plot.get_pixel_range();
    let inset = ctx.px(3.0);
    let corners = [
        (xs.start + inset, ys.start),
        (xs.end - inset - w, ys.start),
        (xs.start + inset, ys.end - h),
        (xs.end - inset - w, ys.end - h),
    ];
    let path = pixel_points(plot, curves, ctx.px(1.0));
    let bounds: Bounds = (xs, ys);
    // Never on a text placed (the separation panel's "1 m"), unless every corner is.
    let free: Vec<(i32, i32)> = corners
        .iter()
        .copied()
        .filter(|c| !LabelBox::at(*c, (w, h)).meets_any(placed))
        .collect();
    let c = clearest(
        if free.is_empty() { &corners } else { &free },
        (w, h),
        &path,
        &bounds,
        h,
    );
    text_at_corner(plot, c, name, &style)
}

/// How many time ticks a panel of the right-hand column takes: one per six small ems of its
/// width, 3 to 10 (plotters' ten crowded the narrow column).
fn time_labels<DB: DrawingBackend>(panel: &DrawingArea<DB, Shift>, ctx: &Context<'_>) -> usize {
    let (w, _) = panel.dim_in_pixel();
    ((w as f64 / (6.0 * ctx.small_px)) as usize).clamp(3, 10)
}

/// How many value ticks a panel of the right-hand column takes: five, fewer where its height
/// would stack them on each other (the four short panels at 640×480), and fewer still where
/// the numbers plotters would then choose stand closer than a label's line (a printed column's
/// panel, whose 1–2–5 step can put two numbers less than a line apart on a plot two lines
/// high).
fn value_labels<DB: DrawingBackend>(
    chart: &ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    ctx: &Context<'_>,
) -> usize {
    let plot = chart.plotting_area();
    let (_, h) = plot.dim_in_pixel();
    let most = labels_that_fit(h, y_label_room(ctx), 5);
    let room = y_label_line(ctx);
    let apart = |n: usize| {
        let ys: Vec<i32> = plot
            .as_coord_spec()
            .y_spec()
            .key_points(BoldPoints(n))
            .iter()
            .map(|v| plot.map_coordinate(&(0.0, *v)).1)
            .collect();
        ys.windows(2).all(|w| ((w[0] - w[1]).abs() as f64) >= room)
    };
    (1..=most).rev().find(|n| apart(*n)).unwrap_or(1)
}

/// The last panel: how far apart the two paths are (m) against time, with the 1 m at which the
/// header says they part marked, so the header's "1 m apart at 2.53 s" can be read off.
fn draw_separation<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
    sides: &[FlownSide; 2],
    t_end: f64,
) -> DrawResult<DB> {
    use crate::study::compare::{PARTED_M, distances};
    let pal = &ctx.options.palette;
    let apart: Vec<(f64, f64)> = distances(&sides[0].flight, &sides[1].flight)
        .into_iter()
        .filter(|(t, _)| *t <= t_end + 1e-9)
        .collect();
    let top = apart.iter().map(|(_, d)| *d).fold(PARTED_M, f64::max) * 1.1;
    let mut chart = chart_builder(panel, ctx, false).build_cartesian_2d(0.0..t_end, 0.0..top)?;
    let y_labels = value_labels(&chart, ctx);
    let mut mesh = chart.configure_mesh();
    style_mesh(&mut mesh, ctx)
        .x_labels(time_labels(panel, ctx))
        .x_label_formatter(&number)
        .y_label_formatter(&number)
        .y_labels(y_labels);
    // A printed column names the panel inside it, and the time axis shortly (the header says
    // the span).
    if ctx.compact() {
        mesh.x_desc("time (s)");
    } else {
        mesh.y_desc("apart (m)")
            .x_desc("time (s), over the span both fly");
    }
    mesh.draw()?;
    let plot = chart.plotting_area();
    series_line(
        plot,
        ctx,
        [(0.0, PARTED_M), (t_end, PARTED_M)],
        ctx.stroke(pal.release_height, ctx.hair * 2),
        Dash::Short,
    )?;
    let (x, y) = plot.map_coordinate(&(0.0, PARTED_M));
    let parted = format!("{} m", crate::units::trimmed(PARTED_M, 1));
    let parted_style = ctx.text(ctx.small_px);
    let (pw, ph) = plot.estimate_text_size(&parted, &parted_style)?;
    let parted_box = LabelBox::at(
        (x + ctx.px(4.0), y - ctx.px(2.0) - ph as i32),
        (pw as i32, ph as i32),
    );
    plot.use_screen_coord().draw(&Text::new(
        parted,
        (x + ctx.px(4.0), y - ctx.px(2.0)),
        parted_style.pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Left,
            plotters::style::text_anchor::VPos::Bottom,
        )),
    ))?;
    if ctx.compact() {
        name_inside(plot, ctx, "apart (m)", apart.iter().copied(), &[parted_box])?;
    }
    series_line(
        plot,
        ctx,
        apart,
        ctx.stroke(pal.ink, ctx.line_w),
        Dash::Solid,
    )
}

/// A banded side: filled between the least and the greatest value over a turn about each
/// interval between samples (the intervals whose middles lie within half a revolution at the
/// interval's spin), edged by thin lines so that a band narrower than a line still shows. Taken
/// over a whole turn, the band is the swing of the nodding itself; interval by interval (0.01 s
/// is a fifth of a turn at 21 Hz) its edges would beat against the sampling.
fn draw_band<DB: DrawingBackend, CT: plotters::coord::CoordTranslate<From = (f64, f64)>>(
    plot: &DrawingArea<DB, CT>,
    ctx: &Context<'_>,
    bands: &[&SampleBand],
    pick: PickBand,
    colour: Rgb,
) -> DrawResult<DB> {
    let (Some(first), Some(last)) = (bands.first(), bands.last()) else {
        return Ok(());
    };
    let colour = ctx.colour(colour);
    let mid = |b: &SampleBand| 0.5 * (b.t_from_s + b.t_to_s);
    let over_a_turn = |i: usize| -> (f64, f64) {
        let b = bands[i];
        let half_turn_s = 0.5 / (0.5 * (b.spin_hz.min + b.spin_hz.max)).max(1.0);
        let near = |j: &usize| (mid(bands[*j]) - mid(b)).abs() <= half_turn_s;
        let before = (0..i).rev().take_while(&near);
        let after = (i..bands.len()).take_while(&near);
        before
            .chain(after)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), j| {
                let s = pick(bands[j]);
                (lo.min(s.min), hi.max(s.max))
            })
    };
    let turns: Vec<(f64, f64)> = (0..bands.len()).map(over_a_turn).collect();
    // The edges averaged over the same turn: the greatest value over a window of whole sample
    // intervals steps as the window slides (a jagged edge); its mean over a turn does not.
    let ranges: Vec<(f64, f64)> = (0..bands.len())
        .map(|i| {
            let b = bands[i];
            let half_turn_s = 0.5 / (0.5 * (b.spin_hz.min + b.spin_hz.max)).max(1.0);
            let near: Vec<usize> = (0..bands.len())
                .filter(|j| (mid(bands[*j]) - mid(b)).abs() <= half_turn_s)
                .collect();
            let n = near.len().max(1) as f64;
            let (lo, hi) = near.iter().fold((0.0, 0.0), |(lo, hi), j| {
                (lo + turns[*j].0, hi + turns[*j].1)
            });
            (lo / n, hi / n)
        })
        .collect();
    let (first_range, last_range) = (ranges[0], ranges[ranges.len() - 1]);
    let edge = |end: fn((f64, f64)) -> f64| -> Vec<(f64, f64)> {
        std::iter::once((first.t_from_s, end(first_range)))
            .chain(bands.iter().zip(&ranges).map(|(b, r)| (mid(b), end(*r))))
            .chain(std::iter::once((last.t_to_s, end(last_range))))
            .collect()
    };
    let (upper, lower) = (edge(|r| r.1), edge(|r| r.0));
    let outline: Vec<(f64, f64)> = upper.iter().chain(lower.iter().rev()).copied().collect();
    plot.draw(&Polygon::new(outline, colour.mix(0.35).filled()))?;
    for line in [upper, lower] {
        smooth_line(plot, line, colour.stroke_width(ctx.hair))?;
    }
    Ok(())
}
