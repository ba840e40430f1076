//! The trajectory3d figure: the flight in 3-D over the competition field, the path coloured by
//! time with a colour key, its shadow and a drop line every second, the field circles, the
//! thrower for scale, the range and landing points, and the wind.
//!
//! plotters' 3-D coordinates have y vertical and a right-handed (x, y, z); field points
//! (X, Y, Z) are fed as (X, Z, −Y), a proper rotation, so a right-handed throw is drawn as one
//! and not mirrored. The axes are drawn here (ground grid, height scale on the back walls) rather
//! than by plotters, so that every axis is labelled and in metres at one scale: the box's pixel
//! size is set per axis from the metres it spans and fitted to the area for the chosen view.
//! The box is fitted to the flight ([`Ground::fitted`]): its ground the path's extent with a
//! small margin, its height the greatest height with a little headroom, not rounded out to the
//! grid.

use plotters::coord::Shift;
use plotters::coord::cartesian::Cartesian3d;
use plotters::coord::ranged3d::ProjectionMatrixBuilder;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::context::Context;
use super::error::DrawResult;
use super::field::{Ground, circle_label_point, circle_runs, ground_step, thrower_figure};
use super::legend::{draw_time_key, legend_above, time_key_width};
use super::lines::{pixel_points, smooth_line, time_coloured_line};
use super::marks::{Mark, labelled_mark, mark_at, mark_radius};
use super::options::View;
use super::placement::{LabelBox, Taken, text_at_corner, tick_stride};
use super::ticks::format_tick;
use super::top::{caught, field_legend};
use super::vector::minus_signs_in;

/// The ground the 3-D box keeps about the thrower however short the flight (m): the 2 m ring.
const FITTED_KEEP_RADIUS_M: f64 = 2.5;
/// The box's margin about the flight, a share of the ground's larger side.
const FITTED_PAD: f64 = 0.05;

type Area3d<'a, DB> = DrawingArea<DB, Cartesian3d<RangedCoordf64, RangedCoordf64, RangedCoordf64>>;

/// A field point (X, Y, Z) in plotters' 3-D coordinates.
pub(super) fn p(x: f64, y: f64, z: f64) -> (f64, f64, f64) {
    (x, z, -y)
}

/// The projection of a view: plotters' yaw 0 looks from the thrower's right, −90° from behind.
pub(super) fn projection(
    view: &View,
) -> impl Fn(ProjectionMatrixBuilder) -> plotters::coord::ranged3d::ProjectionMatrix {
    let (yaw, pitch) = (
        (view.yaw_deg - 90.0).to_radians(),
        view.pitch_deg.to_radians(),
    );
    move |mut pb: ProjectionMatrixBuilder| {
        pb.yaw = yaw;
        pb.pitch = pitch;
        pb.scale = 1.0;
        pb.into_matrix()
    }
}

/// Pixel sizes of the box's three sides (plotters' x, y, z) that keep one scale on all axes and
/// make the projected box fill `avail` pixels for `view`.
pub(super) fn fit_box(sides_m: (f64, f64, f64), view: &View, avail: (u32, u32)) -> (i32, i32, i32) {
    let k0 = 1000.0 / sides_m.0.max(sides_m.1).max(sides_m.2);
    let m = projection(view)(ProjectionMatrixBuilder::new());
    let (mut x0, mut x1, mut y0, mut y1) = (i32::MAX, i32::MIN, i32::MAX, i32::MIN);
    for sx in [-0.5, 0.5] {
        for sy in [-0.5, 0.5] {
            for sz in [-0.5, 0.5] {
                let (px, py) = m
                    * (
                        sx * sides_m.0 * k0,
                        sy * sides_m.1 * k0,
                        sz * sides_m.2 * k0,
                    );
                x0 = x0.min(px);
                x1 = x1.max(px);
                y0 = y0.min(py);
                y1 = y1.max(py);
            }
        }
    }
    let k = k0
        * (avail.0 as f64 / (x1 - x0).max(1) as f64).min(avail.1 as f64 / (y1 - y0).max(1) as f64);
    let px = |m: f64| ((m * k).round() as i32).max(1);
    (px(sides_m.0), px(sides_m.1), px(sides_m.2))
}

pub(super) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    let samples = &ctx.report.flight.samples;
    let summary = &ctx.report.flight.summary;
    let pal = &ctx.options.palette;
    let field = &ctx.options.field;
    let area = legend_above(area, ctx, &field_legend(ctx, true))?;
    let (w, _) = area.dim_in_pixel();
    let (chart_area, key_area) = area.split_horizontally(w - time_key_width(ctx));

    // The box follows the flight: its ground is the path's extent (and the thrower's 2 m ring)
    // with a small margin, its height the greatest height with a little headroom, all at one
    // scale so that the path's shape reads true.
    let ground = Ground::fitted(samples, FITTED_KEEP_RADIUS_M, FITTED_PAD);
    let step = ground_step(ground.size().0.max(ground.size().1));
    let top_m = samples
        .iter()
        .map(|s| s.position_m[2])
        .fold(field.thrower_height_m, f64::max);
    let z_top = top_m * 1.06;
    let label_px = ctx.small_px;
    let (mx, my) = (
        (label_px * 3.2).round() as u32,
        (label_px * 2.4).round() as u32,
    );
    let (gw, gh) = ground.size();
    let (aw, ah) = chart_area.dim_in_pixel();
    let avail = (aw.saturating_sub(2 * mx), ah.saturating_sub(2 * my));
    let sides_px = fit_box((gw, z_top, gh), &ctx.options.view, avail);
    // The finest height step whose labels stand at least 1.6 lines apart at the fitted scale.
    let z_step = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0]
        .into_iter()
        .find(|step| step * sides_px.1 as f64 / z_top >= 1.6 * label_px)
        .unwrap_or(200.0);
    let mut chart = ChartBuilder::on(&chart_area)
        .margin_left(mx)
        .margin_right(mx)
        .margin_top(my)
        .margin_bottom(my)
        .build_cartesian_3d(
            ground.x_min..ground.x_max,
            0.0..z_top,
            -ground.y_max..-ground.y_min,
        )?;
    chart.set_3d_pixel_range(sides_px);
    chart.with_projection(projection(&ctx.options.view));
    let plot = chart.plotting_area();
    // Labels keep inside the chart and the figure's side margin (a name moved out to clear the
    // numbers would else run to the paper's edge on a printed column).
    let bounds = {
        let (xs, ys) = chart_area.get_pixel_range();
        let m = ctx.margin as i32;
        ((xs.start + m).min(xs.end)..xs.end, ys)
    };
    let coord = plot.as_coord_spec();
    let depth = |x: f64, y: f64, z: f64| {
        let q = p(x, y, z);
        coord.projected_depth(&q.0, &q.1, &q.2)
    };
    let corners = [
        (ground.x_min, ground.y_min),
        (ground.x_min, ground.y_max),
        (ground.x_max, ground.y_min),
        (ground.x_max, ground.y_max),
    ];
    let near = *corners
        .iter()
        .min_by_key(|c| depth(c.0, c.1, 0.0))
        .expect("four corners");
    let far = *corners
        .iter()
        .max_by_key(|c| depth(c.0, c.1, 0.0))
        .expect("four corners");

    // The texts that cannot move (the scales' numbers and names) first, so that the labels
    // placed after them (the rings', the marks') keep off them.
    let mut fixed = draw_walls(plot, ctx, &ground, far, z_top, z_step)?;
    draw_ground(plot, ctx, &ground, step)?;
    let axis = axis_texts(plot, ctx, &bounds, &ground, near, step)?;
    // The wind's words keep off the scales' texts and off the marks (the range, the landing,
    // the catch), which a small box can bring next to the wind's corner.
    let r = mark_radius(ctx);
    let mark_box = |at: (f64, f64, f64)| {
        let (x, y) = plot.map_coordinate(&at);
        LabelBox::at((x - r, y - r), (2 * r, 2 * r))
    };
    let mut wind_avoids = walls_and(&fixed, &axis);
    wind_avoids.push(mark_box(p(
        summary.range_point_m[0],
        summary.range_point_m[1],
        summary.range_point_m[2],
    )));
    if let Some([lx, ly]) = summary.landing_point_m {
        wind_avoids.push(mark_box(p(lx, ly, 0.0)));
    }
    if let Some(c) = caught(ctx) {
        let [cx, cy, cz] = c.position_m;
        wind_avoids.push(mark_box(p(cx, cy, cz)));
    }
    let wind = wind_words(plot, ctx, &bounds, &ground, samples, &wind_avoids)?;
    // A scale's number gives way to a name or the wind's words that have nowhere else to go:
    // its neighbours still give the scale.
    let words: Vec<LabelBox> = axis
        .iter()
        .filter(|t| t.by_corner)
        .map(|t| t.bbox)
        .chain([wind.bbox])
        .collect();
    let axis: Vec<Text3d> = axis
        .into_iter()
        .filter(|t| t.by_corner || !t.bbox.meets_any(&words))
        .collect();
    fixed.extend(axis.iter().map(|t| t.bbox));
    fixed.push(wind.bbox);
    let ring_labels = draw_circles(plot, ctx, &ground, &fixed)?;

    // The shadow, and a drop line from the path to it every second.
    smooth_line(
        plot,
        samples
            .iter()
            .map(|s| p(s.position_m[0], s.position_m[1], 0.0)),
        ctx.stroke(pal.shadow, ctx.hair * 2),
    )?;
    let mut next_t = 1.0;
    for s in samples {
        if s.t_s + 1e-9 >= next_t {
            let [x, y, z] = s.position_m;
            plot.draw(&PathElement::new(
                vec![p(x, y, 0.0), p(x, y, z)],
                ctx.stroke(pal.shadow, ctx.hair),
            ))?;
            next_t += 1.0;
        }
    }

    // The thrower, for scale.
    let (segments, head) = thrower_figure(field.thrower_height_m);
    let thrower = ctx.stroke(pal.thrower, ctx.line_w);
    for [a, b] in segments {
        plot.draw(&PathElement::new(
            vec![p(a[0], a[1], a[2]), p(b[0], b[1], b[2])],
            thrower,
        ))?;
    }
    plot.draw(&Polygon::new(
        head.iter().map(|q| p(q[0], q[1], q[2])).collect::<Vec<_>>(),
        ctx.colour(pal.thrower).filled(),
    ))?;

    // The range point on the ground, and a line to it from the thrower.
    let [rx, ry, rz] = summary.range_point_m;
    plot.draw(&DashedPathElement::new(
        vec![p(0.0, 0.0, 0.0), p(rx, ry, 0.0)],
        (ctx.small_px * 0.5) as u32,
        (ctx.small_px * 0.4) as u32,
        ctx.stroke(pal.range_point, ctx.hair),
    ))?;
    plot.draw(&PathElement::new(
        vec![p(rx, ry, 0.0), p(rx, ry, rz)],
        ctx.stroke(pal.range_point, ctx.hair),
    ))?;

    // The path, coloured by time.
    let t_end = summary.flight_time_s.max(1e-9);
    time_coloured_line(
        plot,
        ctx,
        samples.iter().map(|s| {
            (
                p(s.position_m[0], s.position_m[1], s.position_m[2]),
                s.t_s / t_end,
            )
        }),
        ctx.path_w,
    )?;

    // Labels go on the side of their point clearest of the path and its shadow.
    let position = |s: &crate::sim::Sample| p(s.position_m[0], s.position_m[1], s.position_m[2]);
    let mut avoid = Taken::path(pixel_points(plot, samples.iter().map(position), 1));
    avoid.path.extend(pixel_points(
        plot,
        samples
            .iter()
            .map(|s| p(s.position_m[0], s.position_m[1], 0.0)),
        1,
    ));
    for b in ring_labels {
        avoid.add_label((b.left, b.top), (b.right - b.left, b.bottom - b.top));
    }
    avoid.labels.extend(fixed);
    let range_text = format!("range {:.1} m", summary.range_m);
    let range_at = p(rx, ry, rz);
    labelled_mark(
        plot,
        ctx,
        &range_at,
        Mark::Range,
        &range_text,
        &mut avoid,
        &bounds,
    )?;
    // At a column's width the landing and the catch are marks only: the legend names them, and
    // their words would cover the path where it comes home.
    if let Some([lx, ly]) = summary.landing_point_m {
        let at = p(lx, ly, 0.0);
        if ctx.compact() {
            mark_at(plot, ctx, &at, Mark::Landing)?;
        } else {
            labelled_mark(
                plot,
                ctx,
                &at,
                Mark::Landing,
                "landing",
                &mut avoid,
                &bounds,
            )?;
        }
    }
    if let Some(c) = caught(ctx) {
        let [cx, cy, cz] = c.position_m;
        // A drop line to the ground under the catch, then the mark on top of the path.
        plot.draw(&PathElement::new(
            vec![p(cx, cy, 0.0), p(cx, cy, cz)],
            ctx.stroke(pal.catch, ctx.hair),
        ))?;
        let at = p(cx, cy, cz);
        if ctx.compact() {
            mark_at(plot, ctx, &at, Mark::Catch)?;
        } else {
            labelled_mark(plot, ctx, &at, Mark::Catch, "catch", &mut avoid, &bounds)?;
        }
    }
    draw_wind(plot, ctx, &ground, samples)?;
    draw_texts(plot, std::slice::from_ref(&wind))?;
    draw_texts(plot, &axis)?;
    draw_time_key(&key_area, ctx)
}

fn draw_walls<DB: DrawingBackend>(
    plot: &Area3d<'_, DB>,
    ctx: &Context<'_>,
    ground: &Ground,
    far: (f64, f64),
    z_top: f64,
    z_step: f64,
) -> Result<Vec<LabelBox>, DrawingAreaErrorKind<DB::ErrorType>> {
    let pal = &ctx.options.palette;
    let grid = ctx.stroke(pal.grid, ctx.hair);
    let (fx, fy) = far;
    let (ox, oy) = (
        if fx == ground.x_min {
            ground.x_max
        } else {
            ground.x_min
        },
        if fy == ground.y_min {
            ground.y_max
        } else {
            ground.y_min
        },
    );
    // Two back walls through the far corner, with a line every z_step and one at the top.
    let mut z = 0.0;
    while z <= z_top + 1e-9 {
        plot.draw(&PathElement::new(
            vec![p(ox, fy, z), p(fx, fy, z), p(fx, oy, z)],
            grid,
        ))?;
        z += z_step;
    }
    if z - z_step < z_top - 1e-9 {
        plot.draw(&PathElement::new(
            vec![p(ox, fy, z_top), p(fx, fy, z_top), p(fx, oy, z_top)],
            grid,
        ))?;
    }
    let edge = ctx.stroke(pal.ink, ctx.hair);
    plot.draw(&PathElement::new(
        vec![p(fx, fy, 0.0), p(fx, fy, z_top)],
        edge,
    ))?;
    // Height labels up the far vertical edge, on its outer side.
    let small = ctx.text(ctx.small_px);
    let centre = plot.map_coordinate(&p(
        0.5 * (ground.x_min + ground.x_max),
        0.5 * (ground.y_min + ground.y_max),
        0.0,
    ));
    let base = plot.map_coordinate(&p(fx, fy, 0.0));
    let right = base.0 >= centre.0;
    let (dx, hpos) = if right {
        (ctx.px(6.0), HPos::Left)
    } else {
        (-ctx.px(6.0), HPos::Right)
    };
    // Each text's box, which the labels placed later keep off.
    let mut boxes = Vec::new();
    let mut text_at = |at: (f64, f64, f64), text: String, off: (i32, i32), pos: Pos| {
        let (w, h) = plot.estimate_text_size(&text, &small)?;
        let a = plot.map_coordinate(&at);
        boxes.push(LabelBox::anchored(
            (a.0 + off.0, a.1 + off.1),
            (w as i32, h as i32),
            pos,
        ));
        plot.draw(&(EmptyElement::at(at) + Text::new(text, off, small.pos(pos))))
    };
    let mut z = z_step;
    while z <= z_top + 1e-9 {
        text_at(
            p(fx, fy, z),
            format_tick(z, z_step),
            (dx, 0),
            Pos::new(hpos, VPos::Center),
        )?;
        z += z_step;
    }
    text_at(
        p(fx, fy, z_top),
        "height (m)".to_string(),
        (0, -(ctx.small_px * 0.8) as i32),
        Pos::new(HPos::Center, VPos::Bottom),
    )?;
    Ok(boxes)
}

fn draw_ground<DB: DrawingBackend>(
    plot: &Area3d<'_, DB>,
    ctx: &Context<'_>,
    ground: &Ground,
    step: f64,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let g = ground;
    ground_plane(plot, ctx, g, step)?;
    let edge = ctx.stroke(pal.ink, ctx.hair);
    plot.draw(&PathElement::new(
        vec![
            p(g.x_min, g.y_min, 0.0),
            p(g.x_max, g.y_min, 0.0),
            p(g.x_max, g.y_max, 0.0),
            p(g.x_min, g.y_max, 0.0),
            p(g.x_min, g.y_min, 0.0),
        ],
        edge,
    ))?;
    Ok(())
}

/// The ground of a 3-D box filled, with its grid every `step` metres: the trajectory3d figure's
/// and the compare figure's inset.
pub(super) fn ground_plane<DB: DrawingBackend>(
    plot: &Area3d<'_, DB>,
    ctx: &Context<'_>,
    ground: &Ground,
    step: f64,
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    let g = ground;
    plot.draw(&Polygon::new(
        vec![
            p(g.x_min, g.y_min, 0.0),
            p(g.x_max, g.y_min, 0.0),
            p(g.x_max, g.y_max, 0.0),
            p(g.x_min, g.y_max, 0.0),
        ],
        ctx.colour(pal.ground).filled(),
    ))?;
    let grid = ctx.stroke(pal.grid, ctx.hair);
    let mut x = first_multiple(g.x_min, step);
    while x <= g.x_max + 1e-9 {
        plot.draw(&PathElement::new(
            vec![p(x, g.y_min, 0.0), p(x, g.y_max, 0.0)],
            grid,
        ))?;
        x += step;
    }
    let mut y = first_multiple(g.y_min, step);
    while y <= g.y_max + 1e-9 {
        plot.draw(&PathElement::new(
            vec![p(g.x_min, y, 0.0), p(g.x_max, y, 0.0)],
            grid,
        ))?;
        y += step;
    }
    Ok(())
}

/// Draws the field's rings and their labels, clear of each other and of the `fixed` texts'
/// boxes; returns the labels' boxes, which the marks' labels keep clear of.
fn draw_circles<DB: DrawingBackend>(
    plot: &Area3d<'_, DB>,
    ctx: &Context<'_>,
    ground: &Ground,
    fixed: &[LabelBox],
) -> Result<Vec<LabelBox>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut placed: Vec<LabelBox> = Vec::new();
    let pal = &ctx.options.palette;
    let field = &ctx.options.field;
    let small = ctx.text(ctx.small_px);
    let circles = field
        .accuracy_circles_m
        .iter()
        .map(|r| (*r, pal.accuracy_circle))
        .chain(field.aussie_lines_m.iter().map(|r| (*r, pal.aussie_line)));
    for (radius, colour) in circles {
        for run in circle_runs(radius, ground) {
            smooth_line(
                plot,
                run.into_iter().map(|(x, y)| p(x, y, 0.0)),
                ctx.stroke(colour, ctx.hair * 2),
            )?;
        }
        // Every ring labelled, on the side of the field nearest the viewer's left, or where it
        // first shows going round from there clear of the rings' labels already placed (a small
        // figure draws the 2 m and 4 m rings' labels on one spot); a ring with no clear point
        // goes unlabelled: the legend names the rings. At a column's width none is: the box is
        // too small for the rings' words beside the marks, and the legend names the rings.
        if ctx.compact() {
            continue;
        }
        let text = format!("{radius:.0} m");
        let (w, h) = plot.estimate_text_size(&text, &small)?;
        let (w, h) = (w as i32, h as i32);
        let corner = |x: f64, y: f64| {
            let (ax, ay) = plot.map_coordinate(&p(x, y, 0.0));
            (ax - w / 2, ay - ctx.px(2.0) - h)
        };
        let label_box = |x: f64, y: f64| LabelBox::at(corner(x, y), (w, h));
        let taken = |x: f64, y: f64| {
            let b = label_box(x, y);
            b.meets_any(&placed) || b.meets_any(fixed)
        };
        if let Some((x, y)) = circle_label_point(radius, ground, 150f64.to_radians(), &taken) {
            placed.push(label_box(x, y));
            plot.draw(
                &(EmptyElement::at(p(x, y, 0.0))
                    + Text::new(
                        text,
                        (0, -ctx.px(2.0)),
                        small.pos(Pos::new(HPos::Center, VPos::Bottom)),
                    )),
            )?;
        }
    }
    Ok(placed)
}

/// The boxes of `walls` and of the `axis` texts.
fn walls_and(walls: &[LabelBox], axis: &[Text3d]) -> Vec<LabelBox> {
    walls
        .iter()
        .copied()
        .chain(axis.iter().map(|t| t.bbox))
        .collect()
}

/// Where the wind's arrow goes: its middle (m) and length (m), in the corner clearest of the path.
fn wind_arrow(ground: &Ground, samples: &[crate::sim::Sample]) -> ((f64, f64), f64) {
    let (gw, gh) = ground.size();
    (
        ground.clearest_corner(samples, 0.16 * gw.min(gh)),
        0.18 * gw.min(gh),
    )
}

/// The wind's words: beyond the arrow's tail, where the wind comes from, or (where a scale's
/// numbers are already there, `fixed`) beyond its tip, above it or below it; "calm" on the
/// corner when there is no wind.
fn wind_words<DB: DrawingBackend>(
    plot: &Area3d<'_, DB>,
    ctx: &Context<'_>,
    bounds: &(std::ops::Range<i32>, std::ops::Range<i32>),
    ground: &Ground,
    samples: &[crate::sim::Sample],
    fixed: &[LabelBox],
) -> Result<Text3d, DrawingAreaErrorKind<DB::ErrorType>> {
    let pal = &ctx.options.palette;
    let wind = ctx.report.throw.wind_m_s;
    let ((cx, cy), len) = wind_arrow(ground, samples);
    let small = ctx.text_in(ctx.small_px, pal.wind);
    if wind <= 0.0 {
        return Text3d::centred(plot, "calm", p(cx, cy, 0.0), (0, 0), &small);
    }
    // The wind blows from +X towards −X.
    let (x0, x1) = (cx + len / 2.0, cx - len / 2.0);
    let (tail, tip) = (
        plot.map_coordinate(&p(x0, cy, 0.0)),
        plot.map_coordinate(&p(x1, cy, 0.0)),
    );
    let words = format!("wind {wind:.1} m/s");
    let away = ctx.small_px * 0.9;
    // Above or below the arrow: clear of its ends on the screen, however it slants.
    let beside = (0, (tail.1 - tip.1).abs() / 2 + (0.5 * away) as i32);
    let spots = [
        (
            p(x0, cy, 0.0),
            outward_label((tail.0 - tip.0, tail.1 - tip.1), away),
        ),
        (
            p(x1, cy, 0.0),
            outward_label((tip.0 - tail.0, tip.1 - tail.1), away),
        ),
        (
            p(cx, cy, 0.0),
            ((0, beside.1), Pos::new(HPos::Center, VPos::Top)),
        ),
        (
            p(cx, cy, 0.0),
            ((0, -beside.1), Pos::new(HPos::Center, VPos::Bottom)),
        ),
    ];
    let mut laid = Vec::new();
    for (at, (off, pos)) in spots {
        laid.push(Text3d::inside(plot, bounds, &words, at, off, pos, &small)?);
    }
    let free = laid.iter().position(|t| !t.bbox.meets_any(fixed));
    Ok(laid.swap_remove(free.unwrap_or(0)))
}

/// Draws the wind's arrow (none when calm).
fn draw_wind<DB: DrawingBackend>(
    plot: &Area3d<'_, DB>,
    ctx: &Context<'_>,
    ground: &Ground,
    samples: &[crate::sim::Sample],
) -> DrawResult<DB> {
    let pal = &ctx.options.palette;
    if ctx.report.throw.wind_m_s <= 0.0 {
        return Ok(());
    }
    let ((cx, cy), len) = wind_arrow(ground, samples);
    let (x0, x1) = (cx + len / 2.0, cx - len / 2.0);
    let head = 0.3 * len;
    let style = ctx.stroke(pal.wind, ctx.thick());
    plot.draw(&PathElement::new(
        vec![p(x0, cy, 0.0), p(x1, cy, 0.0)],
        style,
    ))?;
    plot.draw(&PathElement::new(
        vec![
            p(x1 + head, cy + 0.5 * head, 0.0),
            p(x1, cy, 0.0),
            p(x1 + head, cy - 0.5 * head, 0.0),
        ],
        style,
    ))
}

/// A pixel offset of `dist` along `dir`, and the text anchor that keeps a label on that side.
fn outward_label(dir: (i32, i32), dist: f64) -> ((i32, i32), Pos) {
    let (dx, dy) = (dir.0 as f64, dir.1 as f64);
    let n = dx.hypot(dy).max(1.0);
    let (ux, uy) = (dx / n, dy / n);
    let h = if ux > 0.35 {
        HPos::Left
    } else if ux < -0.35 {
        HPos::Right
    } else {
        HPos::Center
    };
    let v = if uy > 0.35 {
        VPos::Top
    } else if uy < -0.35 {
        VPos::Bottom
    } else {
        VPos::Center
    };
    (
        ((ux * dist).round() as i32, (uy * dist).round() as i32),
        Pos::new(h, v),
    )
}

/// The first multiple of `step` at or above `v` (a grid line or tick on a ground that does not
/// start on one).
pub(super) fn first_multiple(v: f64, step: f64) -> f64 {
    (v / step - 1e-9).ceil() * step
}

/// A text of the 3-D figure laid out before it is drawn, so that the labels placed after it (the
/// rings', the marks', the wind's) keep off it.
struct Text3d {
    text: String,
    /// Where it is anchored, and the offset from there (pixels).
    at: (f64, f64, f64),
    off: (i32, i32),
    style: TextStyle<'static>,
    /// Its box (drawing pixels).
    bbox: LabelBox,
    /// Drawn by its box's corner (a name moved inside the chart), else centred on its point
    /// moved by `off` (a tick label).
    by_corner: bool,
}

impl Text3d {
    /// `text` centred on the point `at` moved by `off` pixels: a tick label.
    fn centred<DB: DrawingBackend>(
        plot: &Area3d<'_, DB>,
        text: &str,
        at: (f64, f64, f64),
        off: (i32, i32),
        style: &TextStyle<'static>,
    ) -> Result<Text3d, DrawingAreaErrorKind<DB::ErrorType>> {
        let style = style.pos(Pos::new(HPos::Center, VPos::Center));
        // Measured as printed: a negative number's minus sign is more than twice a hyphen's width.
        let text = &minus_signs_in(text);
        let (w, h) = plot.estimate_text_size(text, &style)?;
        let a = plot.map_coordinate(&at);
        Ok(Text3d {
            text: text.to_string(),
            at,
            off,
            bbox: LabelBox::anchored((a.0 + off.0, a.1 + off.1), (w as i32, h as i32), style.pos),
            style,
            by_corner: false,
        })
    }

    /// `text` at the point `at` moved by `off` pixels and anchored at `pos`, shifted back inside
    /// `bounds` (absolute pixel ranges) where it would stick out of them.
    fn inside<DB: DrawingBackend>(
        plot: &Area3d<'_, DB>,
        bounds: &(std::ops::Range<i32>, std::ops::Range<i32>),
        text: &str,
        at: (f64, f64, f64),
        off: (i32, i32),
        pos: Pos,
        style: &TextStyle<'static>,
    ) -> Result<Text3d, DrawingAreaErrorKind<DB::ErrorType>> {
        let text = &minus_signs_in(text);
        let (w, h) = plot.estimate_text_size(text, style)?;
        let (w, h) = (w as i32, h as i32);
        let a = plot.map_coordinate(&at);
        let b = LabelBox::anchored((a.0 + off.0, a.1 + off.1), (w, h), pos);
        let x = b.left.min(bounds.0.end - w).max(bounds.0.start);
        let y = b.top.min(bounds.1.end - h).max(bounds.1.start);
        Ok(Text3d {
            text: text.to_string(),
            at,
            off,
            style: style.pos(Pos::new(HPos::Left, VPos::Top)),
            bbox: LabelBox::at((x, y), (w, h)),
            by_corner: true,
        })
    }
}

/// Tick labels along the two ground edges nearest the viewer (every tick's where they have
/// room, every second or fifth where they would run together), and the axis names.
fn axis_texts<DB: DrawingBackend>(
    plot: &Area3d<'_, DB>,
    ctx: &Context<'_>,
    bounds: &(std::ops::Range<i32>, std::ops::Range<i32>),
    ground: &Ground,
    near: (f64, f64),
    step: f64,
) -> Result<Vec<Text3d>, DrawingAreaErrorKind<DB::ErrorType>> {
    let small = ctx.text(ctx.small_px);
    let g = ground;
    let (mid_x, mid_y) = (0.5 * (g.x_min + g.x_max), 0.5 * (g.y_min + g.y_max));
    let (nx, ny) = near;
    // The screen direction pointing out of the ground across an edge, scaled to `dist` pixels.
    let outward = |edge: (f64, f64), dist: f64| {
        let c = plot.map_coordinate(&p(mid_x, mid_y, 0.0));
        let s = plot.map_coordinate(&p(edge.0, edge.1, 0.0));
        let (dx, dy) = ((s.0 - c.0) as f64, (s.1 - c.1) as f64);
        let n = dx.hypot(dy).max(1.0);
        (
            (dx / n * dist).round() as i32,
            (dy / n * dist).round() as i32,
        )
    };
    // One edge's ticks, thinned to a stride at which their labels do not meet.
    let row = |lo: f64, hi: f64, off: (i32, i32), at: &dyn Fn(f64) -> (f64, f64, f64)| {
        let mut ticks = Vec::new();
        let mut v = first_multiple(lo, step);
        while v <= hi + 1e-9 {
            let text = Text3d::centred(plot, &format_tick(v, step), at(v), off, &small)?;
            ticks.push(((v / step).round() as i64, text));
            v += step;
        }
        let boxes: Vec<(i64, LabelBox)> = ticks.iter().map(|(i, t)| (*i, t.bbox)).collect();
        let k = tick_stride(&boxes);
        Ok::<_, DrawingAreaErrorKind<DB::ErrorType>>(
            ticks
                .into_iter()
                .filter(|(i, _)| i % k == 0)
                .map(|(_, t)| t)
                .collect::<Vec<_>>(),
        )
    };
    let title = |text: &str, at: (f64, f64, f64), (off, pos): ((i32, i32), Pos)| {
        Text3d::inside(plot, bounds, text, at, off, pos, &small)
    };
    let gap = ctx.small_px * 1.3;
    let x_ticks = row(g.x_min, g.x_max, outward((mid_x, ny), gap), &|x| {
        p(x, ny, 0.0)
    })?;
    let y_ticks = row(g.y_min, g.y_max, outward((nx, mid_y), gap * 1.2), &|y| {
        p(nx, y, 0.0)
    })?;
    // An axis's name goes farther out where it would cover the numbers (a small chart moves it
    // back inside, onto them); numbers it still covers give way to it (see `draw`).
    let ticks: Vec<LabelBox> = x_ticks.iter().chain(&y_ticks).map(|t| t.bbox).collect();
    let name = |text: &str, at: (f64, f64, f64), dir: (i32, i32), gap: f64| {
        let mut first = None;
        for k in [1.0, 1.5, 2.0, 3.0] {
            let t = title(text, at, outward_label(dir, gap * k))?;
            if !t.bbox.meets_any(&ticks) {
                return Ok(t);
            }
            first.get_or_insert(t);
        }
        Ok::<_, DrawingAreaErrorKind<DB::ErrorType>>(first.expect("four tries"))
    };
    let x_name = name(
        "X, into the wind (m)",
        p(mid_x + step / 2.0, ny, 0.0),
        outward((mid_x, ny), 1000.0),
        gap * 2.0,
    )?;
    let y_name = name(
        "Y, thrower's left (m)",
        p(nx, mid_y + step / 2.0, 0.0),
        outward((nx, mid_y), 1000.0),
        gap * 2.2,
    )?;
    let mut texts = x_ticks;
    texts.push(x_name);
    texts.extend(y_ticks);
    texts.push(y_name);
    Ok(texts)
}

/// Draws texts laid out beforehand ([`Text3d`]).
fn draw_texts<DB: DrawingBackend>(plot: &Area3d<'_, DB>, texts: &[Text3d]) -> DrawResult<DB> {
    for t in texts {
        if t.by_corner {
            text_at_corner(plot, (t.bbox.left, t.bbox.top), &t.text, &t.style)?;
        } else {
            plot.draw(
                &(EmptyElement::at(t.at) + Text::new(t.text.clone(), t.off, t.style.clone())),
            )?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_points_are_rotated_not_mirrored() {
        // X × Y = Z in the field must stay x × y = z in plotters' coordinates.
        let (ex, ey, ez) = (p(1.0, 0.0, 0.0), p(0.0, 1.0, 0.0), p(0.0, 0.0, 1.0));
        let cross = (
            ex.1 * ey.2 - ex.2 * ey.1,
            ex.2 * ey.0 - ex.0 * ey.2,
            ex.0 * ey.1 - ex.1 * ey.0,
        );
        assert_eq!(cross, ez);
    }

    #[test]
    fn from_behind_the_thrower_the_right_is_on_the_right() {
        let m = projection(&View {
            pitch_deg: 0.0,
            yaw_deg: 0.0,
        })(ProjectionMatrixBuilder::new());
        let right = m * p(0.0, -100.0, 0.0);
        let left = m * p(0.0, 100.0, 0.0);
        assert!(right.0 > left.0, "right {right:?} left {left:?}");
        let up = m * p(0.0, 0.0, 100.0);
        assert!(up.1 < 0, "up is up the screen: {up:?}");
    }

    #[test]
    fn the_box_keeps_one_scale() {
        let (x, y, z) = fit_box((30.0, 6.0, 20.0), &View::default(), (800, 600));
        assert!(
            (x as f64 / 30.0 - z as f64 / 20.0).abs() < 1.0
                && (x as f64 / 30.0 - y as f64 / 6.0).abs() < 1.0
        );
    }
}
