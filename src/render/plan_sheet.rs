//! The 1:1 cutting plan: a design's outline at full size on A4 or Letter pages, as SVG pages (in
//! millimetres) and as a PDF (the same pages, converted by svg2pdf with the bundled DejaVu font
//! embedded).
//!
//! A page shows, in the drawing's own millimetres: the outline (the union of the arms' outlines
//! and the hub for a plan-form design; each element's rectangle for a hand-written one), each
//! arm's leading edge in red (where the maker bevels), the centrelines, the COM, the weights, and
//! a title block with the design's name, mass, I3 and material. Every page's footer carries a
//! 10 cm scale bar, so a maker can check that the page printed at 100%.
//!
//! A plan larger than one page's drawing window is tiled: what is drawn is cut into windows
//! (portrait or landscape, whichever needs fewer pages, and of two that need as many the one
//! whose emptiest page is fuller), laid so that the slack is shared by the first and last
//! column and row (no last page with a sliver of the plan), each window's edge drawn dashed with
//! alignment crosses at its corners; trim one page along a dashed edge and lay it on the next so
//! that the crosses coincide. Pages are named by row letter and column number (A1, A2, B1 …).
//! This module does no I/O: it returns text and bytes.

use std::collections::HashMap;
use std::fmt::Write as _;

use thiserror::Error;

use crate::design::{Boomerang, Design};
use crate::units::{kg_m2_to_g_cm2, kg_to_g, m_to_mm};

/// Paper sizes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Paper {
    /// ISO A4, 210 × 297 mm.
    A4,
    /// US Letter, 8.5 × 11 in (215.9 × 279.4 mm).
    Letter,
}

impl Paper {
    /// Portrait width and height (mm).
    pub fn size_mm(self) -> (f64, f64) {
        match self {
            Paper::A4 => (210.0, 297.0),
            Paper::Letter => (215.9, 279.4),
        }
    }

    /// The paper's name as typed (`a4`, `letter`).
    pub fn name(self) -> &'static str {
        match self {
            Paper::A4 => "a4",
            Paper::Letter => "letter",
        }
    }
}

/// Page margins (mm): left, right and top; the bottom holds the footer.
const MARGIN_MM: f64 = 10.0;
const FOOTER_MM: f64 = 24.0;
/// Space around the outline inside the drawing (mm).
const PAD_MM: f64 = 12.0;
/// The title block's height below the outline (mm).
const TITLE_MM: f64 = 30.0;
/// The scale bar's length (mm).
pub const SCALE_BAR_MM: f64 = 100.0;
/// The font the plan names: DejaVu Sans (embedded in the PDF), else the viewer's sans-serif.
const FONT: &str = "DejaVu Sans, sans-serif";
const LEADING_COLOUR: &str = "#c0392b";

/// A plan laid out on pages.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanSheet {
    /// One SVG document per page, each the paper's size in millimetres.
    pub pages: Vec<String>,
    /// Page width and height (mm), landscape when the tiling chose it.
    pub page_mm: (f64, f64),
    /// Rows and columns of pages.
    pub grid: (usize, usize),
    /// What each page shows: its window (x0, y0, x1, y1) in the drawing's millimetres, in page
    /// order. A tiled plan's windows abut, laid evenly over what is drawn.
    pub windows_mm: Vec<[f64; 4]>,
    /// The box (x0, y0, x1, y1) of everything drawn, in the drawing's millimetres: the outline,
    /// its marks and labels, and the title block.
    pub drawn_mm: [f64; 4],
}

/// A plan that could not be written as PDF.
#[derive(Debug, Error)]
pub enum PlanError {
    /// usvg refused the SVG the plan was drawn as (a defect).
    #[error("cannot read the plan's SVG: {0}")]
    Svg(String),
    /// svg2pdf failed.
    #[error("cannot convert the plan to PDF: {0}")]
    Pdf(String),
}

/// The drawing in millimetres: its size and its content, drawn in its own coordinates.
struct Drawing {
    width_mm: f64,
    height_mm: f64,
    /// The box (x0, y0, x1, y1, mm) of everything drawn: the union of the pieces' boxes.
    drawn_mm: [f64; 4],
    /// Each piece of the drawing with the box (x0, y0, x1, y1, mm) it covers, in drawing order:
    /// a tiled page carries only the pieces its window shows.
    items: Vec<([f64; 4], String)>,
}

impl Drawing {
    /// The whole drawing.
    fn body(&self) -> String {
        self.items.iter().map(|(_, svg)| svg.as_str()).collect()
    }

    /// The pieces that reach into the window `x0..x1` × `y0..y1` (mm), in drawing order.
    fn window(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> String {
        self.items
            .iter()
            .filter(|(b, _)| b[0] <= x1 && b[2] >= x0 && b[1] <= y1 && b[3] >= y0)
            .map(|(_, svg)| svg.as_str())
            .collect()
    }
}

/// The box (x0, y0, x1, y1) of `points`, widened by `pad` on every side.
fn bounds(points: &[[f64; 2]], pad: f64) -> [f64; 4] {
    points
        .iter()
        .fold([f64::MAX, f64::MAX, f64::MIN, f64::MIN], |b, p| {
            [
                b[0].min(p[0] - pad),
                b[1].min(p[1] - pad),
                b[2].max(p[0] + pad),
                b[3].max(p[1] + pad),
            ]
        })
}

/// The distance from `p` to the nearest edge of the closed polygon `poly`.
fn boundary_distance(p: [f64; 2], poly: &[[f64; 2]]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len2 = dx * dx + dy * dy;
            let t = if len2 > 0.0 {
                (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
        })
        .fold(f64::INFINITY, f64::min)
}

/// How far inside another piece of wood a point of an edge may be and still be drawn as an
/// edge (m): the outlines meet along shared lines, where rounding puts a point either side.
const EDGE_TOLERANCE_M: f64 = 2e-4;
/// The length an edge is tested in (m).
const EDGE_PIECE_M: f64 = 5e-4;

/// Whether `p` lies inside `poly` by more than `EDGE_TOLERANCE_M`.
pub fn within_wood(p: [f64; 2], poly: &[[f64; 2]]) -> bool {
    crate::design::plan_form::inside(p, poly) && boundary_distance(p, poly) > EDGE_TOLERANCE_M
}

/// The runs of `edge` (plan metres) that lie in none of `others` — where the edge is an edge of
/// the cut piece, not a line across another arm's wood or the hub (a bevel line drawn there
/// would run into the next arm). Tested in pieces of `EDGE_PIECE_M`, each kept when its
/// middle is not [`within_wood`] of another shape.
pub fn clip_edge(edge: &[[f64; 2]], others: &[&[[f64; 2]]]) -> Vec<Vec<[f64; 2]>> {
    let keep = |p: [f64; 2]| !others.iter().any(|o| within_wood(p, o));
    let mut runs: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut run: Vec<[f64; 2]> = Vec::new();
    for w in edge.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let n = ((len / EDGE_PIECE_M).ceil() as usize).max(1);
        let at = |f: f64| [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
        for i in 0..n {
            let (f0, f1) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            if keep(at(0.5 * (f0 + f1))) {
                if run.is_empty() {
                    run.push(at(f0));
                }
                // Within one segment the run is straight: only its ends are points.
                if i + 1 == n {
                    run.push(b);
                }
            } else if !run.is_empty() {
                run.push(at(f0));
                runs.push(std::mem::take(&mut run));
            }
        }
    }
    if run.len() > 1 {
        runs.push(run);
    }
    runs.retain(|r| r.len() > 1);
    runs
}

/// The edge marks of `design` (plan metres): for each arm (by index), the runs of its leading
/// edge where the maker bevels — a plan-form arm's leading edge clipped to what is not another
/// arm's wood or the hub ([`clip_edge`]), a hand-written arm's elements' leading edges whole.
pub fn edge_marks(design: &Design) -> Vec<(usize, Vec<[f64; 2]>)> {
    let shapes = wood(design);
    let mut marks = Vec::new();
    for (ai, arm) in design.arms.iter().enumerate() {
        match &arm.plan {
            Some(plan) => {
                let others: Vec<&[[f64; 2]]> = shapes
                    .iter()
                    .filter(|(owner, _)| *owner != Some(ai))
                    .map(|(_, s)| s.as_slice())
                    .collect();
                for run in clip_edge(&plan.leading_edge_m, &others) {
                    marks.push((ai, run));
                }
            }
            None => {
                for r in element_rectangles(design, ai) {
                    marks.push((ai, vec![r[3], r[2]]));
                }
            }
        }
    }
    marks
}

/// The rectangles of a hand-written arm's elements (plan metres), its wood and its edge marks.
fn element_rectangles(design: &Design, arm: usize) -> impl Iterator<Item = [[f64; 2]; 4]> + '_ {
    design
        .arm_elements(arm)
        .map(|e| crate::design::plan_form::rectangle(e.position_m, e.span_dir, e.span_m, e.chord_m))
}

/// The pieces of wood the plan's outline is the union of (plan metres), each with the arm it
/// belongs to: plan-form arms' outlines, hand-written arms' element rectangles, and the hub (no
/// arm) that joins plan-form arms at the middle.
fn wood(design: &Design) -> Vec<(Option<usize>, Vec<[f64; 2]>)> {
    let mut shapes = Vec::new();
    let mut hub = vec![[0.0, 0.0]];
    for (ai, arm) in design.arms.iter().enumerate() {
        match &arm.plan {
            Some(plan) => {
                shapes.push((Some(ai), plan.outline_m.clone()));
                hub.push(plan.outline_m[0]);
                hub.push(plan.outline_m[plan.outline_m.len() - 1]);
            }
            None => {
                for r in element_rectangles(design, ai) {
                    shapes.push((Some(ai), r.to_vec()));
                }
            }
        }
    }
    if hub.len() > 2 {
        shapes.push((None, crate::design::plan_form::convex_hull(&hub)));
    }
    shapes
}

fn num(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    let r = if r == 0.0 { 0.0 } else { r };
    format!("{r}")
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn path_d(points: &[[f64; 2]], close: bool) -> String {
    let mut d = String::new();
    for (i, p) in points.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {} ",
            if i == 0 { "M" } else { "L" },
            num(p[0]),
            num(p[1])
        );
    }
    if close {
        d.push('Z');
    }
    d
}

/// Draws the plan of `design` (mass properties `b`) in its own millimetre coordinates.
fn drawing(design: &Design, b: &Boomerang) -> Drawing {
    // A left-handed design is the file's right-handed plan mirrored (y → −y, `Hand`): every
    // point goes through `mirror`, which is the identity for the right hand.
    let flip = design.hand.field_y(1.0);
    let mirror = |p: [f64; 2]| [p[0], flip * p[1]];
    let mirrored = |v: Vec<[f64; 2]>| v.into_iter().map(mirror).collect::<Vec<_>>();
    // The shapes in plan metres: plan-form arms' outlines and the hub, or element rectangles.
    let shapes: Vec<Vec<[f64; 2]>> = wood(design).into_iter().map(|(_, s)| mirrored(s)).collect();
    let leading: Vec<Vec<[f64; 2]>> = edge_marks(design)
        .into_iter()
        .map(|(_, r)| mirrored(r))
        .collect();
    let centrelines: Vec<Vec<[f64; 2]>> = design
        .arms
        .iter()
        .filter_map(|arm| arm.plan.as_ref().map(|p| mirrored(p.centreline_m.clone())))
        .collect();
    let all = shapes.iter().flatten();
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in all {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    let plan_w = m_to_mm(x1 - x0);
    let plan_h = m_to_mm(y1 - y0);
    let width_mm = (plan_w + 2.0 * PAD_MM).max(120.0);
    let height_mm = plan_h + 2.0 * PAD_MM + TITLE_MM;
    let ox = 0.5 * (width_mm - plan_w);
    // Plan metres → drawing millimetres, y turned down.
    let at = |p: [f64; 2]| [ox + m_to_mm(p[0] - x0), PAD_MM + m_to_mm(y1 - p[1])];
    let to = |v: &[[f64; 2]]| v.iter().map(|&p| at(p)).collect::<Vec<_>>();
    let mut items: Vec<([f64; 4], String)> = Vec::new();
    // The union's outline: every shape stroked, then every shape filled white over the strokes'
    // inner halves, which leaves the outer boundary.
    for sh in &shapes {
        let mm = to(sh);
        items.push((
            bounds(&mm, 1.0),
            format!(
                "<path d=\"{}\" fill=\"none\" stroke=\"black\" stroke-width=\"0.8\" stroke-linejoin=\"round\"/>\n",
                path_d(&mm, true)
            ),
        ));
    }
    for sh in &shapes {
        let mm = to(sh);
        items.push((
            bounds(&mm, 1.0),
            format!(
                "<path d=\"{}\" fill=\"white\" stroke=\"none\"/>\n",
                path_d(&mm, true)
            ),
        ));
    }
    for c in &centrelines {
        let mm = to(c);
        items.push((
            bounds(&mm, 1.0),
            format!(
                r##"<path d="{}" fill="none" stroke="#888888" stroke-width="0.25" stroke-dasharray="4 1.5 1 1.5"/>"##,
                path_d(&mm, false)
            ) + "\n",
        ));
    }
    for l in &leading {
        let mm = to(l);
        items.push((
            bounds(&mm, 1.0),
            format!(
                r#"<path d="{}" fill="none" stroke="{LEADING_COLOUR}" stroke-width="0.9" stroke-linecap="round"/>"#,
                path_d(&mm, false)
            ) + "\n",
        ));
    }
    // A text's reach from its anchor (mm): about 0.6 em a character, 3 mm type.
    let reach = |text: &str, size: f64| 0.62 * size * text.chars().count() as f64 + size;
    // Each arm's label along its centreline, between the root and the tip.
    for (ai, arm) in design.arms.iter().enumerate() {
        let (mid, dir) = match &arm.plan {
            Some(plan) => {
                let a = plan.point_at_fraction(0.45);
                let b = plan.point_at_fraction(0.55);
                (plan.point_at_fraction(0.5), [b[0] - a[0], b[1] - a[1]])
            }
            None => {
                let els: Vec<_> = design.arm_elements(ai).collect();
                let e = els[els.len() / 2];
                (e.position_m, e.span_dir)
            }
        };
        let p = at(mirror(mid));
        // The text's direction on the page (y down), kept upright.
        let mut angle = (-flip * dir[1]).atan2(dir[0]).to_degrees();
        if angle > 90.0 {
            angle -= 180.0;
        } else if angle < -90.0 {
            angle += 180.0;
        }
        let label = format!("{}: bevel the red (leading) edge", arm.name);
        // The turned text's box: half its length and half its height along the page's axes.
        let (half_len, half_h) = (0.5 * reach(&label, 3.0), 0.5 * 3.0);
        let (cos, sin) = (
            angle.to_radians().cos().abs(),
            angle.to_radians().sin().abs(),
        );
        let (rx, ry) = (cos * half_len + sin * half_h, sin * half_len + cos * half_h);
        items.push((
            [p[0] - rx, p[1] - ry, p[0] + rx, p[1] + ry],
            format!(
                r#"<text x="{}" y="{}" font-family="{FONT}" font-size="3" text-anchor="middle" dominant-baseline="central" transform="rotate({} {} {})">{}</text>"#,
                num(p[0]),
                num(p[1]),
                num(angle),
                num(p[0]),
                num(p[1]),
                escape(&label)
            ) + "\n",
        ));
    }
    // The COM.
    let com = at(mirror(b.mass.com_m));
    items.push((
        [com[0] - 5.0, com[1] - 5.0, com[0] + 20.0, com[1] + 5.0],
        format!(
        r#"<g stroke="black" stroke-width="0.3" fill="none"><circle cx="{x}" cy="{y}" r="2.5"/><path d="M{l} {y} L{r} {y} M{x} {t} L{x} {bo}"/></g><text x="{tx}" y="{y}" font-family="{FONT}" font-size="3" dominant-baseline="central">COM</text>"#,
        x = num(com[0]),
        y = num(com[1]),
        l = num(com[0] - 4.0),
        r = num(com[0] + 4.0),
        t = num(com[1] - 4.0),
        bo = num(com[1] + 4.0),
        tx = num(com[0] + 4.5)
    ) + "\n",
    ));
    for w in &design.weights {
        let p = at(mirror(w.position_m));
        let fill = if w.mass_kg > 0.0 { "black" } else { "white" };
        let what = if w.mass_kg > 0.0 { "" } else { " (hole)" };
        let label = format!(
            "{} {} g{what}",
            w.name,
            crate::units::fmt_num((kg_to_g(w.mass_kg) * 100.0).round() / 100.0)
        );
        items.push((
            [p[0] - 3.0, p[1] - 6.0, p[0] + 3.0 + reach(&label, 3.0), p[1] + 3.0],
            format!(
                r#"<circle cx="{}" cy="{}" r="2" fill="{fill}" stroke="black" stroke-width="0.3"/><text x="{}" y="{}" font-family="{FONT}" font-size="3">{}</text>"#,
                num(p[0]),
                num(p[1]),
                num(p[0] + 3.0),
                num(p[1] - 2.5),
                escape(&label)
            ) + "\n",
        ));
    }
    // The title block.
    let ty = PAD_MM + plan_h + PAD_MM;
    let m = &b.mass;
    let mut lines = vec![
        format!(
            "{} — 1:1 plan{}",
            design.name,
            if design.hand.is_right() {
                ""
            } else {
                ", left-handed: the mirror image of the right-handed plan in the file"
            }
        ),
        format!(
            "M {:.1} g   I3 {:.0} g·cm²   COM ⊕   leading edges in red",
            kg_to_g(m.mass_kg),
            kg_m2_to_g_cm2(m.i3_kg_m2)
        ),
    ];
    if let Some(mat) = &design.mass_sources.material {
        lines.push(format!("material: {}", crate::present::material_words(mat)));
    }
    for (i, line) in lines.iter().enumerate() {
        let (y, size) = (ty + 5.0 + 6.0 * i as f64, if i == 0 { 4.5 } else { 3.2 });
        items.push((
            [PAD_MM, y - size, PAD_MM + reach(line, size), y + 1.0],
            format!(
                r#"<text x="{}" y="{}" font-family="{FONT}" font-size="{}">{}</text>"#,
                num(PAD_MM),
                num(y),
                size,
                escape(line)
            ) + "\n",
        ));
    }
    let drawn_mm = items
        .iter()
        .fold([f64::MAX, f64::MAX, f64::MIN, f64::MIN], |b, (i, _)| {
            [
                b[0].min(i[0]),
                b[1].min(i[1]),
                b[2].max(i[2]),
                b[3].max(i[3]),
            ]
        });
    Drawing {
        width_mm,
        height_mm,
        drawn_mm,
        items,
    }
}

/// The footer of every page: a 10 cm scale bar (its outer rectangle is exactly 100 mm wide, with
/// `id="scale-bar"`), and the page's name.
fn footer(page_h: f64, label: &str) -> String {
    let x = MARGIN_MM;
    let y = page_h - FOOTER_MM + 8.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<rect id="scale-bar" x="{}" y="{}" width="{}" height="3" fill="none" stroke="black" stroke-width="0.2"/>"#,
        num(x),
        num(y),
        num(SCALE_BAR_MM)
    );
    for cm in 0..10 {
        if cm % 2 == 0 {
            let _ = writeln!(
                s,
                r#"<rect x="{}" y="{}" width="10" height="3" fill="black"/>"#,
                num(x + 10.0 * cm as f64),
                num(y)
            );
        }
    }
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" font-family="{FONT}" font-size="3">0</text><text x="{}" y="{}" font-family="{FONT}" font-size="3" text-anchor="middle">10</text><text x="{}" y="{}" font-family="{FONT}" font-size="3">cm: print at 100% and check this bar</text>"#,
        num(x),
        num(y + 7.5),
        num(x + SCALE_BAR_MM),
        num(y + 7.5),
        num(x + SCALE_BAR_MM + 4.0),
        num(y + 7.5)
    );
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" font-family="{FONT}" font-size="3">{}</text>"#,
        num(x),
        num(y + 12.5),
        escape(label)
    );
    s
}

fn page_svg(w: f64, h: f64, content: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}mm\" height=\"{h}mm\" viewBox=\"0 0 {w} {h}\">\n<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n{content}</svg>\n",
        w = num(w),
        h = num(h)
    )
}

/// The paper a tiled plan keeps around what is drawn, at its outer edges (mm).
const TILE_PAD_MM: f64 = 3.0;

/// One side of a tiling: `count` windows `window_mm` long, the first starting at `start_mm` (in
/// the drawing), abutting.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Side {
    count: usize,
    start_mm: f64,
    window_mm: f64,
}

impl Side {
    /// The fewest windows that cover `lo..hi` (mm), laid so that the slack (what the last window
    /// would hang past the drawing) is split between the two ends: the end pages each carry
    /// more than half a window of the plan, never a sliver of it.
    fn over(lo: f64, hi: f64, window_mm: f64) -> Side {
        let span = hi - lo;
        let count = (span / window_mm - 1e-9).ceil().max(1.0) as usize;
        let slack = count as f64 * window_mm - span;
        Side {
            count,
            start_mm: lo - 0.5 * slack,
            window_mm,
        }
    }

    /// The share of the emptiest window that `lo..hi` covers.
    fn least_share(&self, lo: f64, hi: f64) -> f64 {
        (0..self.count)
            .map(|i| {
                let a = self.start_mm + i as f64 * self.window_mm;
                ((hi.min(a + self.window_mm) - lo.max(a)) / self.window_mm).max(0.0)
            })
            .fold(f64::INFINITY, f64::min)
    }
}

/// A tiling of the drawing: columns and rows of windows, and the page (mm) they are printed on.
#[derive(Debug, Clone, Copy)]
struct Tiling {
    cols: Side,
    rows: Side,
    page_mm: (f64, f64),
}

impl Tiling {
    /// The tiling of `drawn` (x0, y0, x1, y1, mm), padded by [`TILE_PAD_MM`], on pages `w`×`h`.
    fn of(drawn: [f64; 4], (w, h): (f64, f64)) -> Tiling {
        let win = (w - 2.0 * MARGIN_MM, h - MARGIN_MM - FOOTER_MM);
        let p = TILE_PAD_MM;
        Tiling {
            cols: Side::over(drawn[0] - p, drawn[2] + p, win.0),
            rows: Side::over(drawn[1] - p, drawn[3] + p, win.1),
            page_mm: (w, h),
        }
    }

    fn pages(&self) -> usize {
        self.cols.count * self.rows.count
    }

    /// How full the emptiest page is: the least shares of its column and its row multiplied.
    fn least_fill(&self, drawn: [f64; 4]) -> f64 {
        self.cols.least_share(drawn[0], drawn[2]) * self.rows.least_share(drawn[1], drawn[3])
    }
}

/// The tiling of `d` on `paper`: portrait or landscape, whichever takes fewer pages, and of two
/// that take as many, the one whose emptiest page is fuller.
fn tiling(d: &Drawing, paper: Paper) -> Tiling {
    let (pw, ph) = paper.size_mm();
    let portrait = Tiling::of(d.drawn_mm, (pw, ph));
    let landscape = Tiling::of(d.drawn_mm, (ph, pw));
    let better = landscape.pages() < portrait.pages()
        || (landscape.pages() == portrait.pages()
            && landscape.least_fill(d.drawn_mm) > portrait.least_fill(d.drawn_mm) + 1e-9);
    if better { landscape } else { portrait }
}

/// Lays the plan of `design` out on pages of `paper`.
pub fn plan_sheet(design: &Design, b: &Boomerang, paper: Paper) -> PlanSheet {
    let d = drawing(design, b);
    let (pw, ph) = paper.size_mm();
    // A drawing that fits a page's window, its own margins and all, is centred on it (portrait
    // if it fits either way up); a larger one is tiled over what is drawn.
    let fits = |(w, h): (f64, f64)| {
        d.width_mm / (w - 2.0 * MARGIN_MM) - 1e-9 <= 1.0
            && d.height_mm / (h - MARGIN_MM - FOOTER_MM) - 1e-9 <= 1.0
    };
    let ((w, h), tiles) = match [(pw, ph), (ph, pw)].into_iter().find(|page| fits(*page)) {
        Some(page) => (page, None),
        None => {
            let t = tiling(&d, paper);
            (t.page_mm, Some(t))
        }
    };
    let (rows, cols) = tiles.map_or((1, 1), |t| (t.rows.count, t.cols.count));
    let win = (w - 2.0 * MARGIN_MM, h - MARGIN_MM - FOOTER_MM);
    let tiled = rows * cols > 1;
    let mut pages = Vec::with_capacity(rows * cols);
    let mut windows_mm = Vec::with_capacity(rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            let name = format!("{}{}", (b'A' + (r % 26) as u8) as char, c + 1);
            // Where the window's top-left corner falls in the drawing, and where the drawing's
            // corner goes on the page; a whole drawing is centred.
            let (wx, wy, dx, dy) = match tiles {
                Some(t) => (
                    t.cols.start_mm + c as f64 * win.0,
                    t.rows.start_mm + r as f64 * win.1,
                    MARGIN_MM,
                    MARGIN_MM,
                ),
                None => (
                    0.0,
                    0.0,
                    MARGIN_MM + 0.5 * (win.0 - d.width_mm),
                    MARGIN_MM + 0.5 * (win.1 - d.height_mm),
                ),
            };
            let (x0, y0) = (wx + MARGIN_MM - dx, wy + MARGIN_MM - dy);
            windows_mm.push([x0, y0, x0 + win.0, y0 + win.1]);
            let mut content = String::new();
            let _ = writeln!(
                content,
                r#"<clipPath id="window"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
                num(MARGIN_MM),
                num(MARGIN_MM),
                num(win.0),
                num(win.1)
            );
            // A tiled page carries only what its window shows (a 2 m design's 88 pages each
            // carried the whole drawing: 36 MB).
            let shown = if tiled {
                d.window(wx, wy, wx + win.0, wy + win.1)
            } else {
                d.body()
            };
            let _ = writeln!(
                content,
                r#"<g clip-path="url(#window)"><g transform="translate({} {})">{}</g></g>"#,
                num(dx - wx),
                num(dy - wy),
                shown
            );
            let label = if tiled {
                let mut neighbours = Vec::new();
                if c > 0 {
                    neighbours.push(format!("left {}{}", (b'A' + (r % 26) as u8) as char, c));
                }
                if c + 1 < cols {
                    neighbours.push(format!(
                        "right {}{}",
                        (b'A' + (r % 26) as u8) as char,
                        c + 2
                    ));
                }
                if r > 0 {
                    neighbours.push(format!(
                        "above {}{}",
                        (b'A' + ((r - 1) % 26) as u8) as char,
                        c + 1
                    ));
                }
                if r + 1 < rows {
                    neighbours.push(format!(
                        "below {}{}",
                        (b'A' + ((r + 1) % 26) as u8) as char,
                        c + 1
                    ));
                }
                // The window's edge, dashed, and + marks at its corners.
                let _ = writeln!(
                    content,
                    r#"<rect x="{}" y="{}" width="{}" height="{}" fill="none" stroke="black" stroke-width="0.2" stroke-dasharray="2 2"/>"#,
                    num(MARGIN_MM),
                    num(MARGIN_MM),
                    num(win.0),
                    num(win.1)
                );
                for (x, y) in [
                    (MARGIN_MM, MARGIN_MM),
                    (MARGIN_MM + win.0, MARGIN_MM),
                    (MARGIN_MM, MARGIN_MM + win.1),
                    (MARGIN_MM + win.0, MARGIN_MM + win.1),
                ] {
                    let _ = writeln!(
                        content,
                        r#"<path d="M{} {} L{} {} M{} {} L{} {}" stroke="black" stroke-width="0.3"/>"#,
                        num(x - 6.0),
                        num(y),
                        num(x + 6.0),
                        num(y),
                        num(x),
                        num(y - 6.0),
                        num(x),
                        num(y + 6.0)
                    );
                }
                format!(
                    "{} page {name} of {rows}×{cols} ({}); trim along the dashed edge, align the + marks",
                    design.name,
                    neighbours.join(", ")
                )
            } else {
                format!(
                    "{} 1:1 plan",
                    crate::present::named_for_hand(&design.name, design.hand)
                )
            };
            content.push_str(&footer(h, &label));
            pages.push(page_svg(w, h, &content));
        }
    }
    PlanSheet {
        pages,
        page_mm: (w, h),
        grid: (rows, cols),
        windows_mm,
        drawn_mm: d.drawn_mm,
    }
}

/// The plan as one SVG: the single page when it fits on one, otherwise one sheet the size of the
/// whole drawing (for a cutter or a large-format printer), with the scale bar below it.
pub fn plan_svg(design: &Design, b: &Boomerang, paper: Paper) -> String {
    let sheet = plan_sheet(design, b, paper);
    if sheet.pages.len() == 1 {
        return sheet.pages[0].clone();
    }
    let d = drawing(design, b);
    let w = d.width_mm.max(SCALE_BAR_MM + 2.0 * MARGIN_MM) + 2.0 * MARGIN_MM;
    let h = d.height_mm + MARGIN_MM + FOOTER_MM;
    let content = format!(
        "<g transform=\"translate({m} {m})\">{}</g>\n{}",
        d.body(),
        footer(
            h,
            &format!(
                "{} 1:1 plan",
                crate::present::named_for_hand(&design.name, design.hand)
            )
        ),
        m = num(MARGIN_MM)
    );
    page_svg(w, h, &content)
}

/// A page of [`plan_sheet`] in pixels, `px_per_mm` to the millimetre, drawn by the figures'
/// one rasteriser ([`super::vector::rasterise_scaled`]) with the bundled font.
pub fn page_rgb(page_svg: &str, px_per_mm: f32) -> Result<image::RgbImage, PlanError> {
    super::vector::rasterise_scaled(page_svg, px_per_mm * 25.4 / 96.0)
        .map_err(|e| PlanError::Svg(e.to_string()))
}

/// Points per millimetre in PDF.
pub const PT_PER_MM: f64 = 72.0 / 25.4;

/// The plan as a PDF: one PDF page per page of [`plan_sheet`], each the paper's size. Each page's
/// SVG becomes a form XObject drawn over the whole page (`w 0 0 h 0 0 cm /P0 Do`, w and h the
/// page's size in points), so 1 mm of the SVG is 1 mm of paper.
pub fn plan_pdf(design: &Design, b: &Boomerang, paper: Paper) -> Result<Vec<u8>, PlanError> {
    use pdf_writer::{Content, Finish, Name, Pdf, Rect, Ref};
    let sheet = plan_sheet(design, b, paper);
    let options = super::vector::options();
    let mut alloc = Ref::new(1);
    let catalog = alloc.bump();
    let tree_id = alloc.bump();
    let page_ids: Vec<Ref> = sheet.pages.iter().map(|_| alloc.bump()).collect();
    let mut pdf = Pdf::new();
    pdf.catalog(catalog).pages(tree_id);
    pdf.pages(tree_id)
        .kids(page_ids.iter().copied())
        .count(page_ids.len() as i32);
    let (w_pt, h_pt) = (
        (sheet.page_mm.0 * PT_PER_MM) as f32,
        (sheet.page_mm.1 * PT_PER_MM) as f32,
    );
    for (svg, &page_id) in sheet.pages.iter().zip(&page_ids) {
        let tree =
            usvg::Tree::from_str(svg, &options).map_err(|e| PlanError::Svg(e.to_string()))?;
        let (chunk, svg_id) = svg2pdf::to_chunk(&tree, svg2pdf::ConversionOptions::default())
            .map_err(|e| PlanError::Pdf(e.to_string()))?;
        let mut map = HashMap::new();
        let chunk = chunk.renumber(|old| *map.entry(old).or_insert_with(|| alloc.bump()));
        let svg_id = map[&svg_id];
        let content_id = alloc.bump();
        let name = Name(b"P0");
        let mut page = pdf.page(page_id);
        page.media_box(Rect::new(0.0, 0.0, w_pt, h_pt));
        page.parent(tree_id);
        page.contents(content_id);
        page.resources().x_objects().pair(name, svg_id);
        page.finish();
        let mut content = Content::new();
        content
            .save_state()
            .transform([w_pt, 0.0, 0.0, h_pt, 0.0, 0.0])
            .x_object(name)
            .restore_state();
        pdf.stream(content_id, &content.finish());
        pdf.extend(&chunk);
    }
    // The same bytes every run (svg2pdf's own order varies).
    super::pdf::canonical(&pdf.finish()).map_err(PlanError::Pdf)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_side_shares_its_slack_between_its_ends() {
        // 556 mm over 190 mm windows: three, hanging 7 mm past each end.
        let s = Side::over(10.0, 566.0, 190.0);
        assert_eq!(s.count, 3);
        assert!((s.start_mm - 3.0).abs() < 1e-9, "{s:?}");
        assert!((s.least_share(10.0, 566.0) - 183.0 / 190.0).abs() < 1e-9);
        // A hair over two windows: three, and the last no longer carries 1 mm of the plan —
        // each end carries just over half a window.
        let s = Side::over(0.0, 381.0, 190.0);
        assert_eq!(s.count, 3);
        let least = s.least_share(0.0, 381.0);
        assert!(least > 0.5 && least < 0.51, "{least}");
        // What fits one window is centred in it.
        let s = Side::over(20.0, 120.0, 190.0);
        assert_eq!((s.count, s.start_mm), (1, -25.0));
    }
}
