//! The top figure: the path seen from above (X to the right, into the wind; Y up, the thrower's
//! left), at one scale on both axes, coloured by time, over the field's circles, with the thrower,
//! the wind, the range point and the landing point.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::charts::{chart_builder, ground_labels, plot_size, style_mesh};
use super::context::Context;
use super::error::DrawResult;
use super::field::{Ground, circle_runs, ground_step};
use super::legend::{LegendItem, draw_time_key, legend_above, time_key_width};
use super::lines::{Dash, pixel_points, smooth_line, time_coloured_line};
use super::marks::{Mark, labelled_mark, mark_radius};
use super::placement::{LabelBox, Taken};
use crate::sim::Sample;

type Area2d<DB> = DrawingArea<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The direction (radians from +X) along which to label the circles: the one of eight whose ray
/// passes farthest from the path between 2 and 10 m out.
fn label_ray(samples: &[Sample]) -> f64 {
    (0..8)
        .map(|i| std::f64::consts::FRAC_PI_4 * i as f64 + std::f64::consts::FRAC_PI_8)
        .map(|a| {
            let clearance = (1..=5)
                .map(|k| {
                    let r = 2.0 * k as f64;
                    let (x, y) = (r * a.cos(), r * a.sin());
                    samples
                        .iter()
                        .map(|s| (s.position_m[0] - x).hypot(s.position_m[1] - y))
                        .fold(f64::INFINITY, f64::min)
                })
                .fold(f64::INFINITY, f64::min);
            (a, clearance)
        })
        .fold((0.0, f64::NEG_INFINITY), |best, (a, c)| {
            if c > best.1 + 1e-9 { (a, c) } else { best }
        })
        .0
}

pub(super) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    let samples = &ctx.report.flight.samples;
    let area = legend_above(area, ctx, &field_legend(ctx, false))?;
    let (w, _) = area.dim_in_pixel();
    let (chart_area, key_area) = area.split_horizontally(w - time_key_width(ctx));
    let (pw, ph) = plot_size(&chart_area, ctx, false)?;
    let first = Ground::around(samples, 10.5, 0.04, 1.0);
    let ground = first.with_aspect(pw as f64 / ph.max(1) as f64);
    let step = ground_step(ground.size().0.max(ground.size().1));
    let mut chart = chart_builder(&chart_area, ctx, false)
        .build_cartesian_2d(ground.x_min..ground.x_max, ground.y_min..ground.y_max)?;
    let pal = &ctx.options.palette;
    chart.plotting_area().fill(&ctx.colour(pal.ground))?;
    let x_fmt = |v: &f64| format!("{v:.0}");
    let y_fmt = |v: &f64| format!("{v:.0}");
    // A label a grid step, fewer where they would run together (a printed column).
    let (x_labels, y_labels) = ground_labels(ctx, &ground, step, (pw, ph), x_fmt);
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_labels(x_labels)
        .y_labels(y_labels)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .x_desc("X, into the wind (m)")
        .y_desc("Y, thrower's left (m)")
        .draw()?;
    let plot = chart.plotting_area();
    // The texts that stay where they are (the thrower's name, the wind's words) first: the
    // rings' labels keep off them, and the marks' labels off all of these.
    let mut fixed = vec![thrower_label_box(plot, ctx)?];
    fixed.extend(wind_words_box(plot, ctx, &ground)?);
    let rings = draw_circles(plot, ctx, &ground, label_ray(samples), &fixed)?;
    fixed.extend(rings);
    draw_marks(plot, ctx, &ground, fixed)?;
    draw_time_key(&key_area, ctx)
}

/// The thrower's name: right of the thrower's dot and under it.
const THROWER: &str = "thrower";

/// Where the thrower's name is drawn: its offset from the thrower (drawing pixels) and anchor.
fn thrower_label_at(ctx: &Context<'_>) -> ((i32, i32), Pos) {
    let r = mark_radius(ctx);
    (
        (-r - ctx.px(3.0), r + ctx.px(2.0)),
        Pos::new(HPos::Right, VPos::Top),
    )
}

/// The thrower's name's box (drawing pixels).
fn thrower_label_box<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
) -> Result<LabelBox, DrawingAreaErrorKind<DB::ErrorType>> {
    let (off, pos) = thrower_label_at(ctx);
    let (w, h) = plot.estimate_text_size(THROWER, &ctx.text(ctx.small_px))?;
    let (x, y) = plot.map_coordinate(&(0.0, 0.0));
    Ok(LabelBox::anchored(
        (x + off.0, y + off.1),
        (w as i32, h as i32),
        pos,
    ))
}

/// The wind's words' box on its halo (drawing pixels), under the arrow; none when calm (the
/// word "calm" sits where the arrow would, which the rings' labels already keep off).
fn wind_words_box<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
    ground: &Ground,
) -> Result<Option<LabelBox>, DrawingAreaErrorKind<DB::ErrorType>> {
    let wind = ctx.report.throw.wind_m_s;
    if wind <= 0.0 {
        return Ok(None);
    }
    let WindSpot { at: (cx, cy), len } = wind_spot(ctx, ground);
    let text = ctx.text_in(ctx.small_px, ctx.options.palette.wind);
    let (px, py) = plot.map_coordinate(&(cx, cy - 0.5 * 0.3 * len));
    let (w, h) = plot.estimate_text_size(&wind_words(wind), &text)?;
    let (w, h) = (w as i32, h as i32);
    Ok(Some(
        LabelBox::at((px - w / 2, py + ctx.px(4.0)), (w, h)).padded(ctx.px(2.0)),
    ))
}

/// The wind's words.
fn wind_words(wind_m_s: f64) -> String {
    format!("wind {wind_m_s:.1} m/s")
}

/// The flight's catch, if it was caught.
pub(super) fn caught(ctx: &Context<'_>) -> Option<crate::sim::summary::Catch> {
    let summary = &ctx.report.flight.summary;
    match summary.outcome {
        crate::sim::Return::Caught { .. } => summary.catch,
        _ => None,
    }
}

/// The legend of the field figures' marks: range, and the catch or the landing when there is one.
pub(super) fn mark_legend(ctx: &Context<'_>) -> Vec<LegendItem> {
    let pal = &ctx.options.palette;
    let summary = &ctx.report.flight.summary;
    // A printed figure's legend names the marks only: its header gives the distances.
    let brief = ctx.compact();
    let mut items = vec![LegendItem::mark(
        &if brief {
            "range".to_string()
        } else {
            format!("range {:.1} m", summary.range_m)
        },
        Mark::Range,
        pal,
    )];
    if let Some(c) = caught(ctx) {
        items.push(LegendItem::mark(
            &if brief {
                "catch".to_string()
            } else {
                format!("catch, {:.1} m from the thrower", c.distance_m)
            },
            Mark::Catch,
            pal,
        ));
    }
    if let Some(d) = summary.landing_distance_m {
        items.push(LegendItem::mark(
            &if brief {
                "landing".to_string()
            } else {
                format!("landing, {d:.1} m out")
            },
            Mark::Landing,
            pal,
        ));
    }
    items
}

/// The legend of a field figure: its marks ([`mark_legend`]), then what is drawn on the ground —
/// the grey accuracy rings, the tan Aussie-round lines where the ground reaches them, and the
/// grey shadow of the path when `shadow` (the 3-D figure) — so no line on the field goes
/// unexplained.
pub(super) fn field_legend(ctx: &Context<'_>, shadow: bool) -> Vec<LegendItem> {
    let pal = &ctx.options.palette;
    let field = &ctx.options.field;
    let samples = &ctx.report.flight.samples;
    let mut items = mark_legend(ctx);
    let span = |radii: &[f64]| match radii {
        [] => None,
        [one] => Some(format!("{} m", crate::units::trimmed(*one, 1))),
        [first, .., last] => Some(format!(
            "{}–{} m",
            crate::units::trimmed(*first, 1),
            crate::units::trimmed(*last, 1)
        )),
    };
    if let Some(r) = span(&field.accuracy_circles_m) {
        items.push(LegendItem::line(
            &if ctx.compact() {
                format!("rings {r}")
            } else {
                format!("accuracy rings {r}")
            },
            pal.accuracy_circle,
            Dash::Solid,
        ));
    }
    let ground = Ground::around(samples, 10.5, 0.04, 1.0);
    let reached: Vec<f64> = field
        .aussie_lines_m
        .iter()
        .copied()
        .filter(|r| !circle_runs(*r, &ground).is_empty())
        .collect();
    // Each line is labelled with its distance on the field.
    if !reached.is_empty() {
        items.push(LegendItem::line(
            "Aussie-round lines",
            pal.aussie_line,
            Dash::Solid,
        ));
    }
    if shadow {
        items.push(LegendItem::line("shadow", pal.shadow, Dash::Solid));
    }
    items
}

/// Draws the field's rings and their labels, clear of each other, of the wind's arrow and of the
/// `fixed` texts' boxes; returns the labels' boxes (on their halos).
fn draw_circles<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
    ground: &Ground,
    ray: f64,
    fixed: &[LabelBox],
) -> Result<Vec<LabelBox>, DrawingAreaErrorKind<DB::ErrorType>> {
    let pal = &ctx.options.palette;
    let field = &ctx.options.field;
    let small = ctx
        .text(ctx.small_px)
        .pos(Pos::new(HPos::Center, VPos::Center));
    let wind_box = wind_spot(ctx, ground).area(ground);
    let mut placed: Vec<LabelBox> = Vec::new();
    let circles = field
        .accuracy_circles_m
        .iter()
        .map(|r| (*r, pal.accuracy_circle))
        .chain(field.aussie_lines_m.iter().map(|r| (*r, pal.aussie_line)));
    for (radius, colour) in circles {
        for run in circle_runs(radius, ground) {
            smooth_line(plot, run, ctx.stroke(colour, ctx.hair * 2))?;
        }
        let text = if radius >= 10.0 {
            format!("{radius:.0} m")
        } else {
            format!("{radius:.0}")
        };
        let (tw, th) = plot.estimate_text_size(&text, &small).unwrap_or((0, 0));
        let pad = ctx.px(2.0);
        // The label's box (drawing pixels) on its halo, centred at a point of the ground.
        let label_box = |x: f64, y: f64| {
            let (px, py) = plot.map_coordinate(&(x, y));
            let (hw, hh) = (tw as i32 / 2, th as i32 / 2);
            LabelBox::at((px - hw, py - hh), (2 * hw, 2 * hh)).padded(pad)
        };
        // On the ray clear of the path, or where the circle first shows going round from it (a
        // 20 m line the ray misses is labelled too), never on the wind's arrow and words nor on
        // another circle's label.
        let on_ray = (radius * ray.cos(), radius * ray.sin());
        let taken = |x: f64, y: f64| {
            wind_box.contains(x, y)
                || label_box(x, y).meets_any(&placed)
                || label_box(x, y).meets_any(fixed)
        };
        let spot = if ground.contains(on_ray.0, on_ray.1) && !taken(on_ray.0, on_ray.1) {
            Some(on_ray)
        } else {
            super::field::circle_label_point(radius, ground, ray, &taken)
        };
        if let Some((x, y)) = spot {
            placed.push(label_box(x, y));
            plot.draw(
                &(EmptyElement::at((x, y))
                    + Rectangle::new(
                        [
                            (-(tw as i32) / 2 - pad, -(th as i32) / 2 - pad),
                            (tw as i32 / 2 + pad, th as i32 / 2 + pad),
                        ],
                        ctx.colour(pal.ground).filled(),
                    )
                    + Text::new(text, (0, 0), small.clone())),
            )?;
        }
    }
    Ok(placed)
}

/// Draws the range line, the path, the thrower, the marks with their labels (on none of the
/// `placed` texts) and the wind.
fn draw_marks<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
    ground: &Ground,
    placed: Vec<LabelBox>,
) -> DrawResult<DB> {
    let samples = &ctx.report.flight.samples;
    let summary = &ctx.report.flight.summary;
    let pal = &ctx.options.palette;
    let small = ctx.text(ctx.small_px);
    let r = mark_radius(ctx);

    // Range: a line from the thrower to the farthest point.
    let [rx, ry, _] = summary.range_point_m;
    plot.draw(&DashedPathElement::new(
        vec![(0.0, 0.0), (rx, ry)],
        (ctx.small_px * 0.5) as u32,
        (ctx.small_px * 0.4) as u32,
        ctx.stroke(pal.range_point, ctx.hair),
    ))?;

    // The path, coloured by time.
    let t_end = summary.flight_time_s.max(1e-9);
    time_coloured_line(
        plot,
        ctx,
        samples
            .iter()
            .map(|s| ((s.position_m[0], s.position_m[1]), s.t_s / t_end)),
        ctx.path_w,
    )?;

    // The thrower, facing +X.
    let (off, pos) = thrower_label_at(ctx);
    plot.draw(
        &(EmptyElement::at((0.0, 0.0))
            + Circle::new((0, 0), r + ctx.px(1.0), ctx.colour(pal.thrower).filled())
            + PathElement::new(
                vec![(0, 0), (3 * r, 0)],
                ctx.stroke(pal.thrower, ctx.line_w),
            )
            + Text::new(THROWER.to_string(), off, small.pos(pos))),
    )?;
    let mut avoid = Taken::path(pixel_points(
        plot,
        samples.iter().map(|s| (s.position_m[0], s.position_m[1])),
        1,
    ));
    avoid.labels = placed;
    let bounds = plot.get_pixel_range();
    let range_text = format!("range {:.1} m", summary.range_m);
    labelled_mark(
        plot,
        ctx,
        &(rx, ry),
        Mark::Range,
        &range_text,
        &mut avoid,
        &bounds,
    )?;
    if let Some([lx, ly]) = summary.landing_point_m {
        labelled_mark(
            plot,
            ctx,
            &(lx, ly),
            Mark::Landing,
            "landing",
            &mut avoid,
            &bounds,
        )?;
    }
    // The catch on top of everything.
    if let Some(c) = caught(ctx) {
        let at = (c.position_m[0], c.position_m[1]);
        labelled_mark(plot, ctx, &at, Mark::Catch, "catch", &mut avoid, &bounds)?;
    }

    // The wind, in the corner clearest of the path; it blows from +X towards −X.
    let WindSpot { at: (cx, cy), len } = wind_spot(ctx, ground);
    let wind = ctx.report.throw.wind_m_s;
    let text = ctx.text_in(ctx.small_px, pal.wind);
    if wind > 0.0 {
        let (x0, x1) = (cx + len / 2.0, cx - len / 2.0);
        let head = 0.3 * len;
        let style = ctx.stroke(pal.wind, ctx.thick());
        plot.draw(&PathElement::new(vec![(x0, cy), (x1, cy)], style))?;
        plot.draw(&PathElement::new(
            vec![
                (x1 + head, cy + 0.5 * head),
                (x1, cy),
                (x1 + head, cy - 0.5 * head),
            ],
            style,
        ))?;
        let words = wind_words(wind);
        // A halo of the ground's colour under the words, so a field line they cross breaks
        // there instead of striking through them.
        let (px, py) = plot.map_coordinate(&(cx, cy - 0.5 * head));
        let (w, h) = plot.estimate_text_size(&words, &text)?;
        let (w, h, pad) = (w as i32, h as i32, ctx.px(2.0));
        let top = py + ctx.px(4.0);
        plot.use_screen_coord().draw(&Rectangle::new(
            [
                (px - w / 2 - pad, top - pad),
                (px + w / 2 + pad, top + h + pad),
            ],
            ctx.colour(pal.ground).filled(),
        ))?;
        plot.draw(
            &(EmptyElement::at((cx, cy - 0.5 * head))
                + Text::new(
                    words,
                    (0, ctx.px(4.0)),
                    text.pos(Pos::new(HPos::Center, VPos::Top)),
                )),
        )?;
    } else {
        plot.draw(
            &(EmptyElement::at((cx, cy))
                + Text::new(
                    "calm".to_string(),
                    (0, 0),
                    text.pos(Pos::new(HPos::Center, VPos::Center)),
                )),
        )?;
    }
    Ok(())
}

/// Where the wind's arrow goes: its centre (m) and length (m).
struct WindSpot {
    at: (f64, f64),
    len: f64,
}

impl WindSpot {
    /// The ground the arrow and its words take, with room for a circle's label beside them (the
    /// words hang under the arrow).
    fn area(&self, ground: &Ground) -> Ground {
        let (gw, gh) = ground.size();
        let (half_w, m) = (0.5 * self.len + 0.07 * gw, 0.03 * gh);
        Ground {
            x_min: self.at.0 - half_w,
            x_max: self.at.0 + half_w,
            y_min: self.at.1 - 0.5 * 0.3 * self.len - 0.1 * gh - m,
            y_max: self.at.1 + 0.5 * 0.3 * self.len + 0.05 * gh + m,
        }
    }
}

/// The wind's arrow: in the corner clearest of the path.
fn wind_spot(ctx: &Context<'_>, ground: &Ground) -> WindSpot {
    let (gw, gh) = ground.size();
    WindSpot {
        at: ground.clearest_corner(&ctx.report.flight.samples, 0.14 * gw.min(gh)),
        len: 0.16 * gw.min(gh),
    }
}
