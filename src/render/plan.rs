//! The plan figure: the boomerang as a maker sees it from its upper (lift) side, in its body
//! frame (COM at the origin, principal axes along x_b and y_b), at one scale on both axes in
//! centimetres. Every foil element is drawn to scale with its leading edge marked; each arm
//! carries its dihedral and twist; the header gives M, I3, R, Rg, A_tot, I1 and I2.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::charts::{chart_builder, number, plot_size, style_mesh};
use super::context::Context;
use super::error::DrawResult;
use super::field::Ground;
use super::legend::{LegendItem, draw_legend, legend_height};
use crate::design::{BodyElement, Boomerang};
use crate::units::{kg_m2_to_g_cm2, m_to_cm, rad_to_deg};

type Area2d<DB> = DrawingArea<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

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
    /// Its dihedral and twist.
    text: String,
}

/// "2°", or "0–2°" when the arm's elements differ.
fn angle_span(values: impl Iterator<Item = f64>) -> String {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return "—".to_string();
    }
    if (hi - lo).abs() < 0.05 {
        format!("{:.1}°", lo + 0.0)
    } else {
        format!("{lo:.1}–{hi:.1}°")
    }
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
            let text = format!(
                "dihedral {}, twist {}",
                angle_span(elements.iter().map(|e| rad_to_deg(e.foil.dihedral_rad))),
                angle_span(elements.iter().map(|e| rad_to_deg(e.foil.twist_rad)))
            );
            Some(ArmNote {
                name: arm.name.clone(),
                at,
                dir: s,
                text,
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
    style_mesh(&mut chart.configure_mesh(), ctx)
        .x_label_formatter(&number)
        .y_label_formatter(&number)
        .x_desc("x, body axis (cm)")
        .y_desc("y, body axis (cm)")
        .draw()?;
    let plot = chart.plotting_area();
    draw_circles_and_axes(plot, ctx, &view)?;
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
    // principal axis never strikes through them).
    let labels = arm_labels(ctx);
    for label in &labels {
        label.draw(plot, ctx)?;
    }
    let r = (ctx.small_px * 0.45).round() as i32;
    plot.draw(
        &(EmptyElement::at((0.0, 0.0))
            + Circle::new((0, 0), r, ctx.stroke(pal.com, ctx.line_w))
            + Cross::new((0, 0), r, ctx.stroke(pal.com, ctx.hair))
            + Text::new(
                "COM".to_string(),
                (r + ctx.px(3.0), r + ctx.px(1.0)),
                ctx.text(ctx.small_px).pos(Pos::new(HPos::Left, VPos::Top)),
            )),
    )?;
    draw_spin_sign(plot, ctx, &view, &labels)
}

fn draw_circles_and_axes<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
    view: &Ground,
) -> DrawResult<DB> {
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
        plot.draw(
            &(EmptyElement::at((r * a.cos(), r * a.sin()))
                + Text::new(
                    name.to_string(),
                    (ctx.px(4.0), ctx.px(2.0)),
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
    Label {
        text: format!("x axis: I1 {:.0} g·cm²", kg_m2_to_g_cm2(m.i1_kg_m2)),
        at: (x_end, 0.0),
        offset: (0, -ctx.px(4.0)),
        style: blue.pos(Pos::new(HPos::Right, VPos::Bottom)),
    }
    .draw(plot, ctx)?;
    Label {
        text: format!("y axis: I2 {:.0} g·cm²", kg_m2_to_g_cm2(m.i2_kg_m2)),
        at: (0.0, y_end),
        offset: (ctx.px(6.0), 0),
        style: blue.pos(Pos::new(HPos::Left, VPos::Top)),
    }
    .draw(plot, ctx)?;
    Ok(())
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

/// The arms' labels: the arm's name in bold and its dihedral and twist under it, beside its tip.
fn arm_labels(ctx: &Context<'_>) -> Vec<Label<'static>> {
    let line = (ctx.small_px * 1.2).round() as i32;
    let mut labels = Vec::new();
    for ArmNote {
        name,
        at,
        dir,
        text,
    } in arm_notes(ctx.report.boomerang, ctx.report.throw.hand.field_y(1.0))
    {
        let hpos = if dir.0 > 0.35 {
            HPos::Left
        } else if dir.0 < -0.35 {
            HPos::Right
        } else {
            HPos::Center
        };
        // Screen y runs down: an arm pointing up gets its note above the tip.
        let (y0, y1) = if dir.1 > 0.35 {
            (-line, 0)
        } else if dir.1 < -0.35 {
            (0, line)
        } else {
            (-line / 2, line / 2)
        };
        let vpos = VPos::Center;
        labels.push(Label {
            text: if name.contains("arm") {
                name.clone()
            } else {
                format!("{name} arm")
            },
            at,
            offset: (0, y0),
            style: ctx.bold(ctx.small_px).pos(Pos::new(hpos, vpos)),
        });
        labels.push(Label {
            text,
            at,
            offset: (0, y1 + ctx.px(2.0)),
            style: ctx.text(ctx.small_px).pos(Pos::new(hpos, vpos)),
        });
    }
    labels
}

/// A small counter-clockwise arrow in a corner: the spin, seen from the upper side. The
/// bottom-left corner, or the first of the others clear of the wood and the arms' labels.
fn draw_spin_sign<DB: DrawingBackend>(
    plot: &Area2d<DB>,
    ctx: &Context<'_>,
    view: &Ground,
    labels: &[Label<'_>],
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
    let overlaps = |a: (i32, i32, i32, i32), b: (i32, i32, i32, i32)| {
        a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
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
        !labels.iter().any(|l| overlaps(sign, l.bounds(plot, 0)))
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
            notes.iter().all(|n| n.text == "dihedral 0.0°, twist 0.0°"),
            "{notes:?}"
        );
        assert_eq!(angle_span([0.0, 2.0].into_iter()), "0.0–2.0°");
    }
}
