//! The plan figure: the boomerang as a maker sees it from its upper (lift) side, in its body
//! frame (COM at the origin, principal axes along x_b and y_b), at one scale on both axes in
//! centimetres. Every foil element is drawn to scale with its leading edge marked; each arm
//! carries its dihedral and twist; the header gives M, I3, R, Rg, A_tot, I1 and I2.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::charts::{chart_builder, frame_text_boxes, number, plot_size, style_mesh};
use super::context::Context;
use super::error::DrawResult;
use super::field::Ground;
use super::legend::{LegendItem, draw_legend, legend_height};
use super::placement::{Bounds, LabelBox, Taken, clear_spot};
use crate::design::{BodyElement, Boomerang};
use crate::present::design::{alike_arm_words, arm_angle_parts};
use crate::units::{kg_m2_to_g_cm2, m_to_cm};

type Area2d<DB> = DrawingArea<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// How many numbers the plan's axes take (plotters' own count, said so that the arms' labels
/// can keep off them).
const TICK_LABELS: usize = 11;

/// A foil element drawn in the plan (cm).
struct Outline {
    /// The four corners, in order round the element.
    corners: [(f64, f64); 4],
    /// The ends of its leading edge: the side the chord axis ĉ0 = ẑ × ŝ0 points to.
    leading_edge: [(f64, f64); 2],
}

/// The element's outline in the plan (cm), seen from the upper side of a boomerang for the hand
/// whose plan `flip` gives: 1 for the right hand, −1 for the left, whose plan is the right-handed
/// one mirrored (y_b → −y_b, [`crate::throw::Hand`]).
fn outline_cm(e: &BodyElement, flip: f64) -> Outline {
    let o = outline_right_cm(e);
    let m = |(x, y): (f64, f64)| (x, flip * y);
    Outline {
        corners: o.corners.map(m),
        leading_edge: o.leading_edge.map(m),
    }
}

/// The element's outline in the right-handed plan (cm).
fn outline_right_cm(e: &BodyElement) -> Outline {
    let s = (e.span_dir_plan.x, e.span_dir_plan.y);
    let c = (-s.1, s.0);
    let (hs, hc) = (m_to_cm(e.foil.span_m) / 2.0, m_to_cm(e.foil.chord_m) / 2.0);
    let (px, py) = (m_to_cm(e.position.x), m_to_cm(e.position.y));
    let at = |a: f64, b: f64| {
        (
            px + a * hs * s.0 + b * hc * c.0,
            py + a * hs * s.1 + b * hc * c.1,
        )
    };
    Outline {
        corners: [at(-1.0, -1.0), at(1.0, -1.0), at(1.0, 1.0), at(-1.0, 1.0)],
        leading_edge: [at(-1.0, 1.0), at(1.0, 1.0)],
    }
}

/// What the plan writes beside one arm.
#[derive(Debug)]
struct ArmNote {
    /// The arm's name.
    name: String,
    /// Where the note goes: just beyond the arm's tip (cm).
    at: (f64, f64),
    /// Which way the arm points (unit vector in the plan).
    dir: (f64, f64),
    /// Its dihedral and twist, each in words.
    angles: [String; 2],
}

/// One note per arm.
fn arm_notes(b: &Boomerang, flip: f64) -> Vec<ArmNote> {
    b.arms
        .iter()
        .enumerate()
        .filter_map(|(i, arm)| {
            let elements: Vec<_> = b.elements.iter().filter(|e| e.foil.arm == i).collect();
            let tip = elements
                .iter()
                .max_by(|a, c| a.position.norm().total_cmp(&c.position.norm()))?;
            let s = (tip.span_dir_plan.x, flip * tip.span_dir_plan.y);
            let reach = m_to_cm(tip.foil.span_m) / 2.0 + 1.2;
            let at = (
                m_to_cm(tip.position.x) + reach * s.0,
                flip * m_to_cm(tip.position.y) + reach * s.1,
            );
            Some(ArmNote {
                name: arm.name.clone(),
                at,
                dir: s,
                angles: arm_angle_parts(b, i),
            })
        })
        .collect()
}

pub(super) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    ctx: &Context<'_>,
) -> DrawResult<DB> {
    let b = ctx.report.boomerang;
    let flip = ctx.report.throw.hand.field_y(1.0);
    let pal = &ctx.options.palette;
    let (legend, rest) = area.split_vertically(legend_height(ctx));
    draw_legend(
        &legend,
        ctx,
        &[
            LegendItem {
                label: "foil element".to_string(),
                colour: pal.element,
                filled: true,
                dash: super::lines::Dash::Solid,
                mark: None,
            },
            LegendItem {
                label: "leading edge".to_string(),
                colour: pal.leading_edge,
                filled: false,
                dash: super::lines::Dash::Solid,
                mark: None,
            },
            LegendItem {
                label: "principal axes".to_string(),
                colour: pal.principal_axis,
                filled: false,
                dash: super::lines::Dash::Solid,
                mark: None,
            },
        ],
    )?;
    // The header gives M, I3, R, Rg and A_tot: the whole area is the plan.
    let chart_area = rest;

    // Fitted to the boomerang: its elements and the COM, with room for the arm notes.
    let (mut x0, mut x1, mut y0, mut y1) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for e in &b.elements {
        for (x, y) in outline_cm(e, flip).corners {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
    }
    // Wider at the sides, where the arm notes run out from the tips.
    let span = (x1 - x0).max(y1 - y0);
    let (pad_x, pad_y) = (0.45 * span + 2.0, 0.22 * span + 1.5);
    let (pw, ph) = plot_size(&chart_area, ctx, false)?;
    let view = Ground {
        x_min: x0 - pad_x,
        x_max: x1 + pad_x,
        y_min: y0 - pad_y,
        y_max: y1 + pad_y,
    }
    .with_aspect(pw as f64 / ph.max(1) as f64);
    let mut chart = chart_builder(&chart_area, ctx, false)
        .build_cartesian_2d(view.x_min..view.x_max, view.y_min..view.y_max)?;
    let names = ("x, body axis (cm)", "y, body axis (cm)");
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_label_formatter(&number)
        .y_label_formatter(&number)
        .x_labels(TICK_LABELS)
        .y_labels(TICK_LABELS)
        .x_desc(names.0)
        .y_desc(names.1)
        .draw()?;
    let plot = chart.plotting_area();
    let mut placed = draw_circles_and_axes(plot, ctx, &view)?;
    placed.extend(frame_text_boxes(
        plot,
        ctx,
        (TICK_LABELS, TICK_LABELS),
        names,
    ));
    for e in &b.elements {
        let Outline {
            corners,
            leading_edge,
        } = outline_cm(e, flip);
        plot.draw(&Polygon::new(
            corners.to_vec(),
            ctx.colour(pal.element).filled(),
        ))?;
        let mut ring = corners.to_vec();
        ring.push(corners[0]);
        plot.draw(&PathElement::new(ring, ctx.stroke(pal.ink, ctx.hair)))?;
        plot.draw(&PathElement::new(
            leading_edge.to_vec(),
            ctx.stroke(pal.leading_edge, ctx.thick()),
        ))?;
    }
    // The arms' labels on halos over the axes and circles (after the wood, so that a dashed
    // principal axis never strikes through them), placed by the one rule: clear of the wood,
    // never on a text placed (the axes' and circles' words, the COM's, another arm's), inside
    // the plot (so off the axes' numbers).
    let r = (ctx.small_px * 0.45).round() as i32;
    let com = ("COM", (r + ctx.px(3.0), r + ctx.px(1.0)));
    let mut taken = Taken::path(wood_pixels(plot, ctx));
    taken.labels = placed;
    let (w, h) = plot.estimate_text_size(com.0, &ctx.text(ctx.small_px))?;
    let (cx, cy) = plot.map_coordinate(&(0.0, 0.0));
    taken.add_label((cx + com.1.0, cy + com.1.1), (w as i32, h as i32));
    let (xs, ys) = chart_area.get_pixel_range();
    let labels = place_arm_labels(plot, ctx, arm_labels(ctx), &mut taken, &(xs, ys));
    for label in &labels {
        label.draw(plot, ctx)?;
    }
    plot.draw(
        &(EmptyElement::at((0.0, 0.0))
            + Circle::new((0, 0), r, ctx.stroke(pal.com, ctx.line_w))
            + Cross::new((0, 0), r, ctx.stroke(pal.com, ctx.hair))
            + Text::new(
                com.0.to_string(),
                com.1,
                ctx.text(ctx.small_px).pos(Pos::new(HPos::Left, VPos::Top)),
            )),
    )?;
    draw_spin_sign(plot, ctx, &view, &taken.labels)
}

/// Draws the R and Rg circles and the principal axes with their words; returns the words'
/// boxes, which the arms' labels keep off.
fn draw_circles_and_axes<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
    view: &Ground,
) -> Result<Vec<LabelBox>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut placed = Vec::new();
    let b = ctx.report.boomerang;
    let pal = &ctx.options.palette;
    let small = ctx.text(ctx.small_px);
    let dash = ((ctx.small_px * 0.5) as u32, (ctx.small_px * 0.4) as u32);
    let circle = |r: f64| {
        (0..=180).map(move |i| {
            let a = std::f64::consts::TAU * i as f64 / 180.0;
            (r * a.cos(), r * a.sin())
        })
    };
    for (r, name) in [
        (m_to_cm(b.mass.radius_m), "R"),
        (m_to_cm(b.mass.radius_of_gyration_m), "Rg"),
    ] {
        plot.draw(&DashedPathElement::new(
            circle(r),
            dash.0,
            dash.1,
            ctx.stroke(pal.shadow, ctx.hair),
        ))?;
        let a = (-60f64).to_radians();
        let at = (r * a.cos(), r * a.sin());
        let off = (ctx.px(4.0), ctx.px(2.0));
        let (w, h) = plot.estimate_text_size(name, &small)?;
        let (px, py) = plot.map_coordinate(&at);
        placed.push(LabelBox::at((px + off.0, py + off.1), (w as i32, h as i32)));
        plot.draw(
            &(EmptyElement::at(at)
                + Text::new(
                    name.to_string(),
                    off,
                    small.pos(Pos::new(HPos::Left, VPos::Top)),
                )),
        )?;
    }
    let axis = ctx.stroke(pal.principal_axis, ctx.line_w);
    let (x_end, y_end) = (view.x_max * 0.96, view.y_max * 0.96);
    plot.draw(&DashedPathElement::new(
        [(view.x_min, 0.0), (view.x_max, 0.0)],
        dash.0 * 2,
        dash.1,
        axis,
    ))?;
    plot.draw(&DashedPathElement::new(
        [(0.0, view.y_min), (0.0, view.y_max)],
        dash.0 * 2,
        dash.1,
        axis,
    ))?;
    let m = &b.mass;
    let blue = ctx.text_in(ctx.small_px, pal.principal_axis);
    for label in [
        Label {
            text: format!("x axis: I1 {:.0} g·cm²", kg_m2_to_g_cm2(m.i1_kg_m2)),
            at: (x_end, 0.0),
            offset: (0, -ctx.px(4.0)),
            style: blue.pos(Pos::new(HPos::Right, VPos::Bottom)),
        },
        Label {
            text: format!("y axis: I2 {:.0} g·cm²", kg_m2_to_g_cm2(m.i2_kg_m2)),
            at: (0.0, y_end),
            offset: (ctx.px(6.0), 0),
            style: blue.pos(Pos::new(HPos::Left, VPos::Top)),
        },
    ] {
        label.draw(plot, ctx)?;
        placed.push(label.bbox(plot, ctx.px(2.0)));
    }
    Ok(placed)
}

/// A label on the plan: its text, where it is anchored (cm), its offset (drawing pixels) and how
/// it is anchored.
struct Label<'a> {
    text: String,
    at: (f64, f64),
    offset: (i32, i32),
    style: TextStyle<'a>,
}

impl Label<'_> {
    /// The label's box in drawing pixels (left, top, right, bottom), a halo's width around it.
    fn bounds<DB: DrawingBackend>(&self, plot: &Area2d<DB>, halo: i32) -> (i32, i32, i32, i32) {
        let (w, h) = plot
            .estimate_text_size(&self.text, &self.style)
            .unwrap_or((0, 0));
        let (w, h) = (w as i32, h as i32);
        let (px, py) = plot.map_coordinate(&self.at);
        let (x, y) = (px + self.offset.0, py + self.offset.1);
        let left = match self.style.pos.h_pos {
            HPos::Left => x,
            HPos::Right => x - w,
            HPos::Center => x - w / 2,
        };
        let top = match self.style.pos.v_pos {
            VPos::Top => y,
            VPos::Bottom => y - h,
            VPos::Center => y - h / 2,
        };
        (left - halo, top - halo, left + w + halo, top + h + halo)
    }

    /// [`Label::bounds`] as a [`LabelBox`].
    fn bbox<DB: DrawingBackend>(&self, plot: &Area2d<DB>, halo: i32) -> LabelBox {
        let (left, top, right, bottom) = self.bounds(plot, halo);
        LabelBox {
            left,
            top,
            right,
            bottom,
        }
    }

    /// Draws the label on a halo of paper, so that no line runs through its words.
    fn draw<DB: DrawingBackend>(&self, plot: &Area2d<DB>, ctx: &Context<'_>) -> DrawResult<DB> {
        let (l, t, r, b) = self.bounds(plot, ctx.px(2.0));
        let screen = plot.use_screen_coord();
        screen.draw(&Rectangle::new(
            [(l, t), (r, b)],
            ctx.colour(ctx.options.palette.paper).filled(),
        ))?;
        let (px, py) = plot.map_coordinate(&self.at);
        screen.draw(&Text::new(
            self.text.clone(),
            (px + self.offset.0, py + self.offset.1),
            self.style.clone(),
        ))
    }
}

/// The arms' labels: for each arm the ways to write it, best first, each a block of labels kept
/// together beside its tip: the arm's name in bold with its dihedral and twist on one line under
/// it, then on two lines (narrower, for a small figure), then the name alone. Where the header
/// says every arm's dihedral and twist (a printed column's plan, [`alike_arm_words`]), the name
/// alone.
fn arm_labels(ctx: &Context<'_>) -> Vec<Vec<Vec<Label<'static>>>> {
    let line = (ctx.small_px * 1.2).round() as i32;
    let said_once = ctx.compact() && alike_arm_words(ctx.report.boomerang).is_some();
    let mut arms = Vec::new();
    for ArmNote {
        name,
        at,
        dir,
        angles,
    } in arm_notes(ctx.report.boomerang, ctx.report.throw.hand.field_y(1.0))
    {
        let hpos = if dir.0 > 0.35 {
            HPos::Left
        } else if dir.0 < -0.35 {
            HPos::Right
        } else {
            HPos::Center
        };
        let name = if name.contains("arm") {
            name
        } else {
            format!("{name} arm")
        };
        // `lines` under one another beside the tip, the first (the name) in bold. Screen y runs
        // down: an arm pointing up gets its block above the tip, one pointing down below it,
        // one pointing sideways centred on it.
        let block = |lines: Vec<String>| {
            let n = lines.len() as i32;
            let first = if dir.1 > 0.35 {
                -(n - 1) * line
            } else if dir.1 < -0.35 {
                0
            } else {
                -(n - 1) * line / 2
            };
            lines
                .into_iter()
                .enumerate()
                .map(|(i, text)| {
                    let i = i as i32;
                    Label {
                        text,
                        at,
                        offset: (0, first + i * line + if i > 0 { ctx.px(2.0) } else { 0 }),
                        style: if i == 0 {
                            ctx.bold(ctx.small_px)
                        } else {
                            ctx.text(ctx.small_px)
                        }
                        .pos(Pos::new(hpos, VPos::Center)),
                    }
                })
                .collect::<Vec<_>>()
        };
        let [dihedral, twist] = angles;
        let mut ways = Vec::new();
        if !said_once {
            ways.push(block(vec![name.clone(), format!("{dihedral}, {twist}")]));
            ways.push(block(vec![name.clone(), dihedral, twist]));
        }
        ways.push(block(vec![name]));
        arms.push(ways);
    }
    arms
}

/// The pixels of the wood's outlines, which the arms' labels keep clear of.
fn wood_pixels<DB: DrawingBackend>(plot: &Area2d<DB>, ctx: &Context<'_>) -> Vec<(i32, i32)> {
    let flip = ctx.report.throw.hand.field_y(1.0);
    let mut px = Vec::new();
    for e in &ctx.report.boomerang.elements {
        let c = outline_cm(e, flip).corners;
        for k in 0..4 {
            let (a, b) = (c[k], c[(k + 1) % 4]);
            px.extend((0..=8).map(|i| {
                let f = i as f64 / 8.0;
                plot.map_coordinate(&(a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)))
            }));
        }
    }
    px
}

/// Places each arm's labels by the one rule: the first way to write them ([`arm_labels`]) that
/// fits where it is written beside the tip, inside `bounds` (the chart's area) and on no text
/// placed (the axes' numbers and names among them); else the first that has a spot on the side
/// of the tip clearest of the wood, on no text ([`clear_spot`]); an arm with no spot even for
/// its name is left unlabelled. Each block placed is added to `taken`.
fn place_arm_labels<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
    arms: Vec<Vec<Vec<Label<'static>>>>,
    taken: &mut Taken,
    bounds: &Bounds,
) -> Vec<Label<'static>> {
    let halo = ctx.px(2.0);
    // A block's box, a halo's width round its texts.
    let whole = |block: &[Label<'_>]| {
        let boxes: Vec<LabelBox> = block.iter().map(|l| l.bbox(plot, halo)).collect();
        LabelBox {
            left: boxes.iter().map(|b| b.left).min().unwrap_or(0),
            top: boxes.iter().map(|b| b.top).min().unwrap_or(0),
            right: boxes.iter().map(|b| b.right).max().unwrap_or(0),
            bottom: boxes.iter().map(|b| b.bottom).max().unwrap_or(0),
        }
    };
    let mut out = Vec::new();
    for ways in arms {
        let as_written = ways.iter().position(|block| {
            let b = whole(block);
            b.left >= bounds.0.start
                && b.right <= bounds.0.end
                && b.top >= bounds.1.start
                && b.bottom <= bounds.1.end
                && !b.meets_any(&taken.labels)
        });
        let spot = as_written
            .map(|k| {
                let b = whole(&ways[k]);
                (k, (b.left, b.top))
            })
            .or_else(|| {
                ways.iter().enumerate().find_map(|(k, block)| {
                    let b = whole(block);
                    let size = (b.right - b.left, b.bottom - b.top);
                    let tip = plot.map_coordinate(&block[0].at);
                    clear_spot(tip, size, ctx.px(4.0), taken, bounds).map(|c| (k, c))
                })
            });
        let Some((k, (x, y))) = spot else {
            continue;
        };
        let Some(block) = ways.into_iter().nth(k) else {
            continue;
        };
        let b = whole(&block);
        let shift = (x - b.left, y - b.top);
        for mut l in block {
            l.offset = (l.offset.0 + shift.0, l.offset.1 + shift.1);
            let b = l.bbox(plot, halo);
            taken.add_label((b.left, b.top), (b.right - b.left, b.bottom - b.top));
            out.push(l);
        }
    }
    out
}

/// A small counter-clockwise arrow in a corner: the spin, seen from the upper side. The
/// bottom-left corner, or the first of the others clear of the wood and a little clear of the
/// texts `placed` (the arms' labels, the axes' words).
fn draw_spin_sign<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
    view: &Ground,
    placed: &[LabelBox],
) -> DrawResult<DB> {
    let (w, _) = view.size();
    let r = 0.05 * w;
    // Counter-clockwise for the right hand; mirrored (clockwise) for the left.
    let flip = ctx.report.throw.hand.field_y(1.0);
    let inset = 0.09 * w;
    let corners = [
        (view.x_min + inset, view.y_min + inset),
        (view.x_max - inset - 2.4 * r, view.y_min + inset),
        (view.x_min + inset, view.y_max - inset),
        (view.x_max - inset - 2.4 * r, view.y_max - inset),
    ];
    // The sign's box in drawing pixels: the arrow's circle and "spin" to its right.
    let sign_box = |c: (f64, f64)| {
        let (l, t) = plot.map_coordinate(&(c.0 - 1.2 * r, c.1 + 1.2 * r));
        let (rr, b) = plot.map_coordinate(&(c.0 + 2.6 * r, c.1 - 1.2 * r));
        (l, t, rr, b)
    };
    let wood: Vec<(i32, i32)> = ctx
        .report
        .boomerang
        .elements
        .iter()
        .flat_map(|e| outline_cm(e, flip).corners)
        .map(|p| plot.map_coordinate(&p))
        .collect();
    let clear = |c: (f64, f64)| {
        let sign = sign_box(c);
        !LabelBox {
            left: sign.0,
            top: sign.1,
            right: sign.2,
            bottom: sign.3,
        }
        .padded(ctx.px(4.0))
        .meets_any(placed)
            && !wood
                .iter()
                .any(|&(x, y)| x >= sign.0 && x <= sign.2 && y >= sign.1 && y <= sign.3)
    };
    let c = corners
        .into_iter()
        .find(|c| clear(*c))
        .unwrap_or(corners[0]);
    let arc: Vec<_> = (0..=40)
        .map(|i| {
            let a = (30.0 + 270.0 * i as f64 / 40.0f64).to_radians();
            (c.0 + r * a.cos(), c.1 + flip * r * a.sin())
        })
        .collect();
    let ink = ctx.stroke(ctx.options.palette.ink, ctx.line_w);
    let end = *arc.last().expect("points");
    // The arrowhead at 300°, pointing along the counter-clockwise tangent (cos 30°, sin 30°).
    let (tx, ty) = (30f64.to_radians().cos(), flip * 30f64.to_radians().sin());
    let (nx, ny) = (-ty, tx);
    let hl = 0.45 * r;
    plot.draw(&PathElement::new(arc, ink))?;
    plot.draw(&Polygon::new(
        vec![
            (end.0 + 0.5 * hl * tx, end.1 + 0.5 * hl * ty),
            (
                end.0 - hl * tx + 0.6 * hl * nx,
                end.1 - hl * ty + 0.6 * hl * ny,
            ),
            (
                end.0 - hl * tx - 0.6 * hl * nx,
                end.1 - hl * ty - 0.6 * hl * ny,
            ),
        ],
        ctx.colour(ctx.options.palette.ink).filled(),
    ))?;
    plot.draw(
        &(EmptyElement::at((c.0 + 1.3 * r, c.1))
            + Text::new(
                "spin".to_string(),
                (0, 0),
                ctx.text(ctx.small_px)
                    .pos(Pos::new(HPos::Left, VPos::Center)),
            )),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::Design;

    #[test]
    fn element_outlines_are_to_scale() {
        let b = Design::builtin("classic2d").expect("built in").boomerang();
        for e in &b.elements {
            let Outline {
                corners: c,
                leading_edge: lead,
            } = outline_cm(e, 1.0);
            let d = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).hypot(a.1 - b.1);
            assert!((d(c[0], c[1]) - m_to_cm(e.foil.span_m)).abs() < 1e-9);
            assert!((d(c[1], c[2]) - m_to_cm(e.foil.chord_m)).abs() < 1e-9);
            assert!((d(lead[0], lead[1]) - m_to_cm(e.foil.span_m)).abs() < 1e-9);
        }
    }

    #[test]
    fn leading_edges_face_the_spin() {
        // A right-handed boomerang spins counter-clockwise seen from above: a point at r moves
        // along ẑ × r, and each element's leading edge must face that way. A left-handed one,
        // drawn mirrored (flip −1), spins clockwise: a point at r moves along −ẑ × r.
        for (name, flip) in [("classic2d", 1.0), ("tri3", 1.0), ("classic2d", -1.0)] {
            let b = Design::builtin(name).expect("built in").boomerang();
            for e in &b.elements {
                let lead = outline_cm(e, flip).leading_edge;
                let mid = (0.5 * (lead[0].0 + lead[1].0), 0.5 * (lead[0].1 + lead[1].1));
                let (px, py) = (m_to_cm(e.position.x), flip * m_to_cm(e.position.y));
                let motion = (-flip * py, flip * px);
                let facing = (mid.0 - px) * motion.0 + (mid.1 - py) * motion.1;
                assert!(
                    facing > 0.0,
                    "{name}: an element at ({px:.1}, {py:.1}) cm faces backwards"
                );
            }
        }
    }

    #[test]
    fn every_arm_gets_a_note() {
        let b = Design::builtin("tri3").expect("built in").boomerang();
        let notes = arm_notes(&b, 1.0);
        assert_eq!(notes.len(), 3);
        assert!(
            notes
                .iter()
                .all(|n| n.angles == ["dihedral 0.0°", "twist 0.0°"]),
            "{notes:?}"
        );
    }
}
