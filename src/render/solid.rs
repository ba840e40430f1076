//! The solid figure (`render --figure solid`): the mesh `boomsim solid` writes, seen from a fixed
//! view above and to the side, every triangle shaded by the light falling on it, so the rounded
//! leading edges, the bevels and the flat top read at a glance. A header names the design and
//! says what the mesh holds and leaves out. Drawn through the one SVG path ([`super::vector`]), so
//! the PNG, SVG and PDF show one picture.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::colours::Rgb;
use super::context::Sizes;
use super::error::RenderError;
use super::font::FAMILY;
use super::options::FigureOptions;
use super::output::Render;
use super::size::FigureSize;
use super::vector;
use crate::design::solid::Solid;

/// What the solid figure draws: the design's name, its mesh, and the header's lines.
#[derive(Debug, Clone, Copy)]
pub struct SolidReport<'a> {
    /// The design's name, for the title.
    pub design_name: &'a str,
    /// The mesh (m).
    pub solid: &'a Solid,
    /// Lines under the title (what the mesh is, what it leaves out).
    pub lines: &'a [String],
}

/// The view: from 50° above the plan, looking along the direction 60° clockwise of the plan's
/// −y axis (fixed: every solid is seen the same way).
const ELEVATION_DEG: f64 = 50.0;
const AZIMUTH_DEG: f64 = -60.0;

impl Render for SolidReport<'_> {
    type Options = FigureOptions;

    fn size(options: &FigureOptions) -> FigureSize {
        options.size()
    }

    fn draw_svg(&self, options: &FigureOptions) -> Result<String, RenderError> {
        FigureOptions::check_size(options.width_px, options.height_px)?;
        let (w, h) = (options.width_px, options.height_px);
        vector::draw_svg(w, h, |root| {
            draw(root, self, options).map_err(|e| RenderError::Vector(e.to_string()))
        })
    }
}

/// A triangle as drawn: its screen corners and shade, and its depth for the painter's order.
struct Face {
    depth: f64,
    corners: [(f64, f64); 3],
    shade: f64,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = dot(a, a).sqrt();
    if n > 0.0 { a.map(|v| v / n) } else { a }
}

/// The triangles facing the viewer, projected (orthographic) and shaded, farthest first. A
/// triangle's shade is the light on the mean of its corners' normals (each corner's the
/// area-weighted mean of its triangles'), so a curved band reads as smooth, not striped by the
/// grid's diagonals.
fn faces(solid: &Solid) -> Vec<Face> {
    let (el, az) = (ELEVATION_DEG.to_radians(), AZIMUTH_DEG.to_radians());
    // From the solid towards the viewer; the screen's right and up.
    let eye = [el.cos() * az.cos(), el.cos() * az.sin(), el.sin()];
    let right = unit(cross([0.0, 0.0, 1.0], eye));
    let up = cross(eye, right);
    // The light from the viewer's upper left, low enough that the slopes show.
    let light = unit([
        0.5 * eye[0] - right[0] + 0.3 * up[0],
        0.5 * eye[1] - right[1] + 0.3 * up[1],
        0.8,
    ]);
    let corner = |t: &[u32; 3]| t.map(|i| solid.vertices_m[i as usize]);
    let mut normals = vec![[0.0; 3]; solid.vertices_m.len()];
    for t in &solid.triangles {
        let [a, b, c] = corner(t);
        let n = cross(sub(b, a), sub(c, a));
        for &i in t {
            let m = &mut normals[i as usize];
            *m = [m[0] + n[0], m[1] + n[1], m[2] + n[2]];
        }
    }
    let mut out = Vec::with_capacity(solid.triangles.len() / 2);
    for t in &solid.triangles {
        let [a, b, c] = corner(t);
        let face = cross(sub(b, a), sub(c, a));
        if dot(face, eye) <= 0.0 {
            continue;
        }
        let face = unit(face);
        // A wall's corners are shared with the top and the bottom: its own normal there.
        let smooth = t.iter().fold([0.0; 3], |s, &i| {
            let n = unit(normals[i as usize]);
            [s[0] + n[0], s[1] + n[1], s[2] + n[2]]
        });
        let n = if face[2].abs() < 0.5 {
            face
        } else {
            unit(smooth)
        };
        let shade = 0.35 + 0.65 * dot(n, light).max(0.0);
        let screen = |p: [f64; 3]| (dot(p, right), dot(p, up));
        out.push(Face {
            depth: dot(
                [a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]],
                eye,
            ),
            corners: [screen(a), screen(b), screen(c)],
            shade,
        });
    }
    out.sort_by(|x, y| x.depth.total_cmp(&y.depth));
    out
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    report: &SolidReport<'_>,
    options: &FigureOptions,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let z = Sizes::with_least_em(
        options.width_px,
        options.height_px,
        options.min_text_em_px(),
    );
    let pal = &options.palette;
    let rgb = |c: Rgb| RGBColor(c.0, c.1, c.2);
    root.fill(&rgb(pal.paper))?;
    let (w, h) = root.dim_in_pixel();
    let margin = z.margin as i32;
    let ink = rgb(pal.ink);
    let title = TextStyle::from((FAMILY, z.title_px).into_font()).color(&ink);
    let text = TextStyle::from((FAMILY, z.small_px).into_font()).color(&ink);
    let mut y = margin;
    root.draw(&Text::new(
        format!("{}: the solid to print", report.design_name),
        (margin, y),
        title,
    ))?;
    y += (z.title_px * 1.3) as i32;
    for line in report.lines {
        root.draw(&Text::new(line.clone(), (margin, y), text.clone()))?;
        y += (z.small_px * 1.25) as i32;
    }
    let top = y + margin;
    let faces = faces(report.solid);
    let (mut lo, mut hi) = (
        (f64::INFINITY, f64::INFINITY),
        (f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for f in &faces {
        for &(x, y) in &f.corners {
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
    }
    if faces.is_empty() {
        return Ok(());
    }
    let (room_w, room_h) = (
        w as f64 - 2.0 * margin as f64,
        h as f64 - top as f64 - margin as f64,
    );
    let scale = (room_w / (hi.0 - lo.0)).min(room_h / (hi.1 - lo.1));
    let (cx, cy) = (
        margin as f64 + 0.5 * (room_w - scale * (hi.0 - lo.0)),
        top as f64 + 0.5 * (room_h - scale * (hi.1 - lo.1)),
    );
    let base = pal.element;
    for f in &faces {
        let px: Vec<(f64, f64)> = f
            .corners
            .iter()
            .map(|&(x, y)| (cx + scale * (x - lo.0), cy + scale * (hi.1 - y)))
            .collect();
        // Each corner pushed a drawing pixel away from the middle: no seams between neighbours.
        let mid = (
            (px[0].0 + px[1].0 + px[2].0) / 3.0,
            (px[0].1 + px[1].1 + px[2].1) / 3.0,
        );
        let pts: Vec<(i32, i32)> = px
            .iter()
            .map(|&(x, y)| {
                let (dx, dy) = (x - mid.0, y - mid.1);
                let d = dx.hypot(dy).max(1e-9);
                ((x + dx / d).round() as i32, (y + dy / d).round() as i32)
            })
            .collect();
        let c = |v: u8| (v as f64 * f.shade).round().clamp(0.0, 255.0) as u8;
        root.draw(&Polygon::new(
            pts,
            RGBColor(c(base.0), c(base.1), c(base.2)).filled(),
        ))?;
    }
    Ok(())
}
