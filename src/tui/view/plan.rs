//! The Tuning tab's plan: the boomerang from above as the maker draws it, in the design file's
//! plan coordinates (x right, y up) at one scale on both axes. Each arm is its outline: a
//! plan-form arm's as cut (so it follows the length, chord and elbow sliders live), a
//! hand-written arm's strips as rectangles. The arm being tuned (or every arm, when all arms are
//! tuned at once) is drawn in the accent colour and, in ASCII mode, with `#` where the others
//! have `.`; each arm's name stands beyond its tip, the tuned one's in bold, so that the plan
//! reads without colour too. `+` is the COM with the tuning applied, `o` a weight (a design's
//! weights and the tip weights of the tuning). Braille, or plain ASCII in ASCII mode.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;
use ratatui::widgets::canvas::{Canvas, Context, Line as CanvasLine};

use crate::design::Design;
use crate::design::plan_form::rectangle;
use crate::theme;

use super::super::app::App;
use super::plots::equal_aspect_bounds;
use super::style::Look;

/// One arm as drawn: its closed outlines (m) and where its name goes.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmDrawing {
    /// The arm's name.
    pub name: String,
    /// Closed polygons in plan coordinates (m): the plan form's outline, or each strip.
    pub outlines: Vec<Vec<[f64; 2]>>,
    /// The tip: the centreline's end, or the outer end of the strip farthest out (m).
    pub tip_m: [f64; 2],
    /// The arm's outward direction at the tip (a unit vector).
    pub out_dir: [f64; 2],
}

/// The arms of `design` as the plan draws them.
pub fn arm_drawings(design: &Design) -> Vec<ArmDrawing> {
    let (_, com) = design.mass_and_com();
    design
        .arms
        .iter()
        .enumerate()
        .map(|(i, arm)| {
            if let Some(plan) = &arm.plan {
                let tip = plan.centreline_m.last().copied().unwrap_or(com);
                let before = plan
                    .centreline_m
                    .iter()
                    .rev()
                    .nth(1)
                    .copied()
                    .unwrap_or(com);
                return ArmDrawing {
                    name: arm.name.clone(),
                    outlines: vec![plan.outline_m.clone()],
                    tip_m: tip,
                    out_dir: unit([tip[0] - before[0], tip[1] - before[1]]),
                };
            }
            let elements: Vec<_> = design.arm_elements(i).collect();
            let outlines = elements
                .iter()
                .map(|e| rectangle(e.position_m, e.span_dir, e.span_m, e.chord_m).to_vec())
                .collect();
            let dist = |p: [f64; 2]| (p[0] - com[0]).hypot(p[1] - com[1]);
            let (tip, dir) = elements
                .iter()
                .map(|e| {
                    let h = 0.5 * e.span_m;
                    (
                        [
                            e.position_m[0] + h * e.span_dir[0],
                            e.position_m[1] + h * e.span_dir[1],
                        ],
                        e.span_dir,
                    )
                })
                .max_by(|a, b| dist(a.0).total_cmp(&dist(b.0)))
                .unwrap_or((com, [1.0, 0.0]));
            ArmDrawing {
                name: arm.name.clone(),
                outlines,
                tip_m: tip,
                out_dir: unit(dir),
            }
        })
        .collect()
}

fn unit(v: [f64; 2]) -> [f64; 2] {
    let n = v[0].hypot(v[1]);
    if n > 0.0 {
        [v[0] / n, v[1] / n]
    } else {
        [1.0, 0.0]
    }
}

/// The weights in the plan (m): the design's own, and each arm's tip weight of the tuning.
fn weight_points(app: &App, tuned: &Design) -> Vec<[f64; 2]> {
    let mut points: Vec<[f64; 2]> = tuned.weights.iter().map(|w| w.position_m).collect();
    for (arm, t) in app.tuning.arms.iter().enumerate() {
        if t.added_mass_g > 0.0
            && let Some(i) = app.design.tip_element(arm)
        {
            points.push(app.design.elements[i].position_m);
        }
    }
    points
}

/// A segment of an outline: its two ends (m).
type Segment = ([f64; 2], [f64; 2]);

fn draw_segments(ctx: &mut Context<'_>, segments: &[Segment], colour: Color) {
    for (a, b) in segments {
        ctx.draw(&CanvasLine::new(a[0], a[1], b[0], b[1], colour));
    }
}

/// Draws the plan in `area` (with its frame).
pub fn render_plan(app: &App, look: &Look, area: Rect, buf: &mut Buffer) {
    let tuned = app.tuned_design();
    let mut arms = arm_drawings(tuned);
    let (_, mut com) = tuned.mass_and_com();
    let mut weights = weight_points(app, tuned);
    // A left-handed boomerang is the mirror image of the file's plan (y → −y), as the plan
    // figure and the cutting plan draw it.
    if app.throw.hand == crate::throw::Hand::Left {
        let flip = |p: &mut [f64; 2]| p[1] = -p[1];
        for arm in &mut arms {
            arm.outlines.iter_mut().flatten().for_each(flip);
            flip(&mut arm.tip_m);
            flip(&mut arm.out_dir);
        }
        weights.iter_mut().for_each(flip);
        flip(&mut com);
    }
    // The extent of every outline (and the COM), with room for the names beyond the tips.
    let (mut x0, mut x1, mut y0, mut y1) = (com[0], com[0], com[1], com[1]);
    for p in arms.iter().flat_map(|a| a.outlines.iter().flatten()) {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    let pad = 0.12 * (x1 - x0).max(y1 - y0).max(0.01);
    let marks = if weights.is_empty() {
        "+ COM "
    } else {
        "+ COM · o weight "
    };
    let block = look.block(Line::from(vec![
        Span::styled(" Plan ", look.bold()),
        Span::styled(look.text(marks), look.dim()),
    ]));
    let inner = block.inner(area);
    block.render(area, buf);
    if inner.width < 6 || inner.height < 3 {
        return;
    }
    let (xb, yb) = equal_aspect_bounds(
        (x0 - pad, x1 + pad),
        (y0 - pad, y1 + pad),
        inner.width,
        inner.height,
    );
    // The boomerang's span: the greatest distance across its outlines (tip to tip).
    let points: Vec<[f64; 2]> = arms
        .iter()
        .flat_map(|a| a.outlines.iter().flatten().copied())
        .collect();
    let span_m = points
        .iter()
        .enumerate()
        .flat_map(|(i, a)| {
            points[i + 1..]
                .iter()
                .map(move |b| (a[0] - b[0]).hypot(a[1] - b[1]))
        })
        .fold(0.0, f64::max);
    let scale = format!("span {:.0} cm", span_m * 100.0);
    let tuned_arm = |i: usize| app.all_arms() || i == app.tuning_tab.arm;
    let accent = look.colour(theme::UI_ACCENT);
    let other = look.colour(theme::ELEMENT);
    let ascii = look.g.ascii;
    let segments = |pick: bool| -> Vec<Segment> {
        arms.iter()
            .enumerate()
            .filter(|(i, _)| tuned_arm(*i) == pick)
            .flat_map(|(_, a)| a.outlines.iter())
            .flat_map(|poly| (0..poly.len()).map(move |k| (poly[k], poly[(k + 1) % poly.len()])))
            .collect()
    };
    let (others, picked) = (segments(false), segments(true));
    Canvas::default()
        .x_bounds(xb)
        .y_bounds(yb)
        .marker(if ascii {
            Marker::Custom('.')
        } else {
            Marker::Braille
        })
        .paint(move |ctx: &mut Context| {
            draw_segments(ctx, &others, other);
            ctx.layer();
            if ascii {
                ctx.marker(Marker::Custom('#'));
            }
            draw_segments(ctx, &picked, accent);
        })
        .render(inner, buf);
    // Marks and names over the outlines.
    let cell = |p: [f64; 2]| -> Option<(u16, u16)> {
        let c = ((p[0] - xb[0]) / (xb[1] - xb[0]) * f64::from(inner.width)).floor();
        let r = ((yb[1] - p[1]) / (yb[1] - yb[0]) * f64::from(inner.height)).floor();
        (c >= 0.0 && r >= 0.0 && c < f64::from(inner.width) && r < f64::from(inner.height))
            .then_some((c as u16, r as u16))
    };
    let scale_w = scale.chars().count() as u16;
    if inner.width > scale_w + 1 {
        buf.set_string(inner.right() - scale_w, inner.y, &scale, look.dim());
    }
    // Whether a cell of the plan (inside coordinates) has an outline drawn in it.
    let drawn = |buf: &Buffer, c: u16, r: u16| {
        c < inner.width && r < inner.height && buf[(inner.x + c, inner.y + r)].symbol() != " "
    };
    for (i, a) in arms.iter().enumerate() {
        let name = look.text(&a.name);
        let w = name.chars().count() as u16;
        // Beyond the tip, along the arm: a name to the side starts (or ends) there, one above
        // or below is centred on it; moved out a step at a time (or a row up or down) until a
        // clear column parts it from every outline (a few tries, then where it was first).
        let place = |k: f64| -> Option<(u16, u16)> {
            let d = (0.6 + 0.35 * k) * pad;
            let (c, r) = cell([a.tip_m[0] + d * a.out_dir[0], a.tip_m[1] + d * a.out_dir[1]])?;
            let x = if a.out_dir[0] > 0.4 {
                c
            } else if a.out_dir[0] < -0.4 {
                (c + 1).saturating_sub(w)
            } else {
                c.saturating_sub(w / 2)
            };
            Some((x.min(inner.width.saturating_sub(w)), r))
        };
        let clear = |(x, r): (u16, u16)| (x.saturating_sub(1)..=x + w).all(|c| !drawn(buf, c, r));
        // Out along the arm first, then a row above or below (a name pushed against the frame).
        let Some(at) = (0..5)
            .filter_map(|k| place(f64::from(k)))
            .flat_map(|(x, r)| {
                [
                    Some(r),
                    r.checked_sub(1),
                    Some(r + 1).filter(|r| *r < inner.height),
                ]
                .into_iter()
                .flatten()
                .map(move |r| (x, r))
            })
            .find(|p| clear(*p))
            // Pushed against the frame and an outline both (the dingle of a plan form at
            // 80×24): a column or a few along the row, or a row or two up or down.
            .or_else(|| {
                let (x, r) = place(0.0)?;
                (1..=3u16)
                    .flat_map(|d| {
                        [
                            (x.checked_sub(d), Some(r)),
                            (Some(x + d), Some(r)),
                            (Some(x), r.checked_sub(d)),
                            (Some(x), Some(r + d)),
                        ]
                    })
                    .filter_map(|(x, r)| Some((x?, r?)))
                    .filter(|&(x, r)| x + w <= inner.width && r < inner.height)
                    .find(|p| clear(*p))
            })
            .or_else(|| place(0.0))
        else {
            continue;
        };
        let style = if tuned_arm(i) {
            look.bold().fg(accent)
        } else {
            look.dim()
        };
        buf.set_string(inner.x + at.0, inner.y + at.1, &name, style);
    }
    for w in &weights {
        if let Some((c, r)) = cell(*w) {
            buf.set_string(inner.x + c, inner.y + r, "o", look.bold());
        }
    }
    if let Some((c, r)) = cell(com) {
        buf.set_string(
            inner.x + c,
            inner.y + r,
            "+",
            Style::default().fg(look.colour(theme::COM)),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hand_written_arm_is_its_strips_and_its_tip_is_the_outer_end() {
        let d = Design::builtin("tri3").expect("built in");
        let arms = arm_drawings(&d);
        assert_eq!(arms.len(), 3);
        // arm1: three strips of 2.8 cm along +y, centres at 6.25, 9.05 and 11.85 cm.
        assert_eq!(arms[0].outlines.len(), 3);
        assert!(
            (arms[0].tip_m[1] - 0.1325).abs() < 1e-9,
            "{:?}",
            arms[0].tip_m
        );
        assert!(arms[0].tip_m[0].abs() < 1e-9);
        assert!((arms[0].out_dir[1] - 1.0).abs() < 1e-9);
    }

    #[test]
    fn a_plan_form_arm_is_its_outline() {
        let text = include_str!("../../../designs/classic2d-plan.toml");
        let d = Design::from_toml("classic2d-plan", text).expect("loads");
        let arms = arm_drawings(&d);
        assert_eq!(arms.len(), 2);
        assert_eq!(arms[0].outlines.len(), 1);
        // The lift arm's tip is 19.35 cm from the elbow vertex at the origin.
        let tip = arms[0].tip_m;
        assert!((tip[0].hypot(tip[1]) - 0.1935).abs() < 1e-9, "{tip:?}");
    }
}
