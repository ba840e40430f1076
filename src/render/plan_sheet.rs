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
//! A plan larger than one page's drawing window is tiled: the drawing is cut into windows
//! (portrait or landscape, whichever needs fewer pages), each window's edge drawn dashed with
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
const FONT: &str = "DejaVu Sans";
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
    body: String,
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
    // The shapes in plan metres: plan-form arms' outlines and the hub, or element rectangles.
    let mut shapes: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut leading: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut centrelines: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut hub = vec![[0.0, 0.0]];
    for (ai, arm) in design.arms.iter().enumerate() {
        match &arm.plan {
            Some(plan) => {
                shapes.push(plan.outline_m.clone());
                leading.push(plan.leading_edge_m.clone());
                centrelines.push(plan.centreline_m.clone());
                hub.push(plan.outline_m[0]);
                hub.push(plan.outline_m[plan.outline_m.len() - 1]);
            }
            None => {
                for e in design.arm_elements(ai) {
                    let r = crate::design::plan_form::rectangle(
                        e.position_m,
                        e.span_dir,
                        e.span_m,
                        e.chord_m,
                    );
                    leading.push(vec![r[3], r[2]]);
                    shapes.push(r.to_vec());
                }
            }
        }
    }
    if hub.len() > 2 {
        shapes.push(crate::design::plan_form::convex_hull(&hub));
    }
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
    let mut s = String::new();
    // The union's outline: every shape stroked, then every shape filled white over the strokes'
    // inner halves, which leaves the outer boundary.
    let _ = writeln!(
        s,
        r#"<g fill="none" stroke="black" stroke-width="0.8" stroke-linejoin="round">"#
    );
    for sh in &shapes {
        let _ = writeln!(s, r#"<path d="{}"/>"#, path_d(&to(sh), true));
    }
    let _ = writeln!(s, "</g>\n<g fill=\"white\" stroke=\"none\">");
    for sh in &shapes {
        let _ = writeln!(s, r#"<path d="{}"/>"#, path_d(&to(sh), true));
    }
    let _ = writeln!(s, "</g>");
    for c in &centrelines {
        let _ = writeln!(
            s,
            r##"<path d="{}" fill="none" stroke="#888888" stroke-width="0.25" stroke-dasharray="4 1.5 1 1.5"/>"##,
            path_d(&to(c), false)
        );
    }
    for l in &leading {
        let _ = writeln!(
            s,
            r#"<path d="{}" fill="none" stroke="{LEADING_COLOUR}" stroke-width="0.9" stroke-linecap="round"/>"#,
            path_d(&to(l), false)
        );
    }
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
        let p = at(mid);
        // The text's direction on the page (y down), kept upright.
        let mut angle = (-dir[1]).atan2(dir[0]).to_degrees();
        if angle > 90.0 {
            angle -= 180.0;
        } else if angle < -90.0 {
            angle += 180.0;
        }
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" font-family="{FONT}" font-size="3" text-anchor="middle" dominant-baseline="central" transform="rotate({} {} {})">{}: bevel the red (leading) edge</text>"#,
            num(p[0]),
            num(p[1]),
            num(angle),
            num(p[0]),
            num(p[1]),
            escape(&arm.name)
        );
    }
    // The COM.
    let com = at(b.mass.com_m);
    let _ = writeln!(
        s,
        r#"<g stroke="black" stroke-width="0.3" fill="none"><circle cx="{x}" cy="{y}" r="2.5"/><path d="M{l} {y} L{r} {y} M{x} {t} L{x} {bo}"/></g><text x="{tx}" y="{y}" font-family="{FONT}" font-size="3" dominant-baseline="central">COM</text>"#,
        x = num(com[0]),
        y = num(com[1]),
        l = num(com[0] - 4.0),
        r = num(com[0] + 4.0),
        t = num(com[1] - 4.0),
        bo = num(com[1] + 4.0),
        tx = num(com[0] + 4.5)
    );
    for w in &design.weights {
        let p = at(w.position_m);
        let fill = if w.mass_kg > 0.0 { "black" } else { "white" };
        let what = if w.mass_kg > 0.0 { "" } else { " (hole)" };
        let _ = writeln!(
            s,
            r#"<circle cx="{}" cy="{}" r="2" fill="{fill}" stroke="black" stroke-width="0.3"/><text x="{}" y="{}" font-family="{FONT}" font-size="3">{} {} g{what}</text>"#,
            num(p[0]),
            num(p[1]),
            num(p[0] + 3.0),
            num(p[1] - 2.5),
            escape(&w.name),
            crate::units::fmt_num((kg_to_g(w.mass_kg) * 100.0).round() / 100.0)
        );
    }
    // The title block.
    let ty = PAD_MM + plan_h + PAD_MM;
    let m = &b.mass;
    let mut lines = vec![
        format!("{} — 1:1 plan", design.name),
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
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" font-family="{FONT}" font-size="{}">{}</text>"#,
            num(PAD_MM),
            num(ty + 5.0 + 6.0 * i as f64),
            if i == 0 { "4.5" } else { "3.2" },
            escape(line)
        );
    }
    Drawing {
        width_mm,
        height_mm,
        body: s,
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
        r#"<text x="{}" y="{}" font-family="{FONT}" font-size="3">0</text><text x="{}" y="{}" font-family="{FONT}" font-size="3" text-anchor="end">10 cm: print at 100% and check this bar</text>"#,
        num(x),
        num(y + 7.5),
        num(x + SCALE_BAR_MM),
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

/// Lays the plan of `design` out on pages of `paper`.
pub fn plan_sheet(design: &Design, b: &Boomerang, paper: Paper) -> PlanSheet {
    let d = drawing(design, b);
    let (pw, ph) = paper.size_mm();
    let grid = |w: f64, h: f64| {
        let win = (w - 2.0 * MARGIN_MM, h - MARGIN_MM - FOOTER_MM);
        let cols = (d.width_mm / win.0 - 1e-9).ceil().max(1.0) as usize;
        let rows = (d.height_mm / win.1 - 1e-9).ceil().max(1.0) as usize;
        (rows, cols, win)
    };
    let portrait = grid(pw, ph);
    let landscape = grid(ph, pw);
    let ((rows, cols, win), (w, h)) = if landscape.0 * landscape.1 < portrait.0 * portrait.1 {
        (landscape, (ph, pw))
    } else {
        (portrait, (pw, ph))
    };
    let tiled = rows * cols > 1;
    let mut pages = Vec::with_capacity(rows * cols);
    for r in 0..rows {
        for c in 0..cols {
            let name = format!("{}{}", (b'A' + (r % 26) as u8) as char, c + 1);
            // Where the window's top-left corner falls in the drawing; a single page centres it.
            let (wx, wy, dx, dy) = if tiled {
                (c as f64 * win.0, r as f64 * win.1, MARGIN_MM, MARGIN_MM)
            } else {
                (
                    0.0,
                    0.0,
                    MARGIN_MM + 0.5 * (win.0 - d.width_mm),
                    MARGIN_MM + 0.5 * (win.1 - d.height_mm),
                )
            };
            let mut content = String::new();
            let _ = writeln!(
                content,
                r#"<clipPath id="window"><rect x="{}" y="{}" width="{}" height="{}"/></clipPath>"#,
                num(MARGIN_MM),
                num(MARGIN_MM),
                num(win.0),
                num(win.1)
            );
            let _ = writeln!(
                content,
                r#"<g clip-path="url(#window)"><g transform="translate({} {})">{}</g></g>"#,
                num(dx - wx),
                num(dy - wy),
                d.body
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
                format!("{} 1:1 plan", design.name)
            };
            content.push_str(&footer(h, &label));
            pages.push(page_svg(w, h, &content));
        }
    }
    PlanSheet {
        pages,
        page_mm: (w, h),
        grid: (rows, cols),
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
        d.body,
        footer(h, &format!("{} 1:1 plan", design.name)),
        m = num(MARGIN_MM)
    );
    page_svg(w, h, &content)
}

/// usvg's options with the bundled font.
fn usvg_options() -> usvg::Options<'static> {
    let mut options = usvg::Options {
        font_family: FONT.to_string(),
        ..usvg::Options::default()
    };
    options
        .fontdb_mut()
        .load_font_data(dejavu::sans::regular().to_vec());
    options
}

/// Points per millimetre in PDF.
pub const PT_PER_MM: f64 = 72.0 / 25.4;

/// The plan as a PDF: one PDF page per page of [`plan_sheet`], each the paper's size. Each page's
/// SVG becomes a form XObject drawn over the whole page (`w 0 0 h 0 0 cm /P0 Do`, w and h the
/// page's size in points), so 1 mm of the SVG is 1 mm of paper.
pub fn plan_pdf(design: &Design, b: &Boomerang, paper: Paper) -> Result<Vec<u8>, PlanError> {
    use pdf_writer::{Content, Finish, Name, Pdf, Rect, Ref};
    let sheet = plan_sheet(design, b, paper);
    let options = usvg_options();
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
