//! The plan triangulated on a square grid (marching squares) and raised to the profile's height:
//! see the parent module for the method. [`Heightfield::build`] is here, where the carving is.

use std::collections::HashMap;

use super::error::{CELL_M, MAX_TRIANGLES, SolidError};
use super::heightfield::Heightfield;
use super::plan::{EdgeKind, PlanShape};
use super::profile::Profile;
use crate::design::plan_form::inside;

/// The shapes' summed area (m²): at least the plan's.
pub fn area_m2(shapes: &[PlanShape]) -> f64 {
    shapes.iter().map(|s| signed_area(&s.outline_m).abs()).sum()
}

fn signed_area(poly: &[[f64; 2]]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum::<f64>()
        * 0.5
}

fn perimeter_m(shapes: &[PlanShape]) -> f64 {
    shapes
        .iter()
        .map(|s| {
            let n = s.outline_m.len();
            (0..n)
                .map(|i| dist(s.outline_m[i], s.outline_m[(i + 1) % n]))
                .sum::<f64>()
        })
        .sum()
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// At least the triangles the solid will have: two a whole cell on the top and two on the
/// bottom, and along the outline up to three a cell on each face and two for the wall.
pub fn estimate_triangles(shapes: &[PlanShape], cell: f64) -> usize {
    let cells = area_m2(shapes) / (cell * cell);
    let rim = perimeter_m(shapes) / cell;
    (4.0 * cells + 10.0 * rim)
        .ceil()
        .min(usize::MAX as f64 / 2.0) as usize
}

/// An outline's edge on the outside of the plan, as a straight piece, with its kind.
struct Piece {
    a: [f64; 2],
    b: [f64; 2],
    kind: EdgeKind,
}

impl Piece {
    fn distance(&self, p: [f64; 2]) -> f64 {
        let (dx, dy) = (self.b[0] - self.a[0], self.b[1] - self.a[1]);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p[0] - self.a[0]) * dx + (p[1] - self.a[1]) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        dist(p, [self.a[0] + t * dx, self.a[1] + t * dy])
    }
}

/// Whether `p` is inside any of the shapes.
fn in_plan(shapes: &[PlanShape], p: [f64; 2]) -> bool {
    shapes.iter().any(|s| inside(p, &s.outline_m))
}

/// The outside of the plan's outline: every shape's edges cut into pieces of at most `step`,
/// each kept where the point just outside its middle is outside every shape, consecutive kept
/// pieces of one edge joined; an edge of kind `Other` takes the kind of the nearest arm edge
/// on the outside.
fn outside_pieces(shapes: &[PlanShape], step: f64) -> Vec<Piece> {
    let probe = 2e-5;
    let mut pieces: Vec<Piece> = Vec::new();
    for s in shapes {
        let n = s.outline_m.len();
        // Outward is to the right of a counter-clockwise polygon's edges.
        let turn = if signed_area(&s.outline_m) >= 0.0 {
            1.0
        } else {
            -1.0
        };
        for i in 0..n {
            let (a, b) = (s.outline_m[i], s.outline_m[(i + 1) % n]);
            let len = dist(a, b);
            if len <= 0.0 {
                continue;
            }
            let out = [turn * (b[1] - a[1]) / len, -turn * (b[0] - a[0]) / len];
            let count = (len / step).ceil().max(1.0) as usize;
            let at = |k: usize| {
                let t = k as f64 / count as f64;
                [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
            };
            let mut run: Option<usize> = None;
            for k in 0..=count {
                let kept = k < count && {
                    let (p, q) = (at(k), at(k + 1));
                    let mid = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
                    !in_plan(shapes, [mid[0] + probe * out[0], mid[1] + probe * out[1]])
                };
                match (kept, run) {
                    (true, None) => run = Some(k),
                    (false, Some(from)) => {
                        pieces.push(Piece {
                            a: at(from),
                            b: at(k),
                            kind: s.kinds[i],
                        });
                        run = None;
                    }
                    _ => {}
                }
            }
        }
    }
    let labelled: Vec<usize> = (0..pieces.len())
        .filter(|&i| pieces[i].kind != EdgeKind::Other)
        .collect();
    for i in 0..pieces.len() {
        if pieces[i].kind != EdgeKind::Other {
            continue;
        }
        let mid = [
            0.5 * (pieces[i].a[0] + pieces[i].b[0]),
            0.5 * (pieces[i].a[1] + pieces[i].b[1]),
        ];
        let nearest = labelled
            .iter()
            .copied()
            .min_by(|&x, &y| pieces[x].distance(mid).total_cmp(&pieces[y].distance(mid)));
        // A plan of hub alone has no arm edge: leave it square (trailing with no bevel reach
        // changes nothing the profile does not).
        pieces[i].kind = nearest.map_or(EdgeKind::Trailing, |k| pieces[k].kind);
    }
    pieces
}

/// The outline pieces in square buckets of `size`, so that the pieces within `size` of a point
/// are in its bucket's block of nine.
struct Buckets {
    size: f64,
    map: HashMap<(i64, i64), Vec<usize>>,
}

impl Buckets {
    fn new(pieces: &[Piece], size: f64) -> Buckets {
        let mut map: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
        for (i, p) in pieces.iter().enumerate() {
            let key = |v: f64| (v / size).floor() as i64;
            let (x0, x1) = (key(p.a[0].min(p.b[0])), key(p.a[0].max(p.b[0])));
            let (y0, y1) = (key(p.a[1].min(p.b[1])), key(p.a[1].max(p.b[1])));
            for bx in x0..=x1 {
                for by in y0..=y1 {
                    map.entry((bx, by)).or_default().push(i);
                }
            }
        }
        Buckets { size, map }
    }

    /// The distances from `p` to the nearest leading and trailing piece, each at most `size`
    /// (beyond that, `size`).
    fn distances(&self, pieces: &[Piece], p: [f64; 2]) -> (f64, f64) {
        let (bx, by) = (
            (p[0] / self.size).floor() as i64,
            (p[1] / self.size).floor() as i64,
        );
        let (mut lead, mut trail) = (self.size, self.size);
        for dx in -1..=1 {
            for dy in -1..=1 {
                let Some(list) = self.map.get(&(bx + dx, by + dy)) else {
                    continue;
                };
                for &i in list {
                    let d = pieces[i].distance(p);
                    match pieces[i].kind {
                        EdgeKind::Leading => lead = lead.min(d),
                        _ => trail = trail.min(d),
                    }
                }
            }
        }
        (lead, trail)
    }
}

/// Where on the segment a → b (a inside the plan, b outside) the outline crosses, by bisection.
fn crossing(shapes: &[PlanShape], a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let (mut lo, mut hi) = (a, b);
    for _ in 0..40 {
        let mid = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
        if in_plan(shapes, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])]
}

/// The plan's points and triangles as they are made, each point once.
struct Builder<'a> {
    shapes: &'a [PlanShape],
    cell: f64,
    origin: [i64; 2],
    points: Vec<[f64; 2]>,
    /// (kind, i, j) → point: kind 0 a grid corner, 1 a crossing on the side from (i, j) to
    /// (i + 1, j), 2 on the side from (i, j) to (i, j + 1).
    index: HashMap<(u8, i64, i64), u32>,
    triangles: Vec<[u32; 3]>,
    outline: Vec<[u32; 2]>,
    inside: HashMap<(i64, i64), bool>,
}

impl Builder<'_> {
    fn corner_at(&self, i: i64, j: i64) -> [f64; 2] {
        [
            (self.origin[0] + i) as f64 * self.cell,
            (self.origin[1] + j) as f64 * self.cell,
        ]
    }

    fn is_inside(&mut self, i: i64, j: i64) -> bool {
        if let Some(&v) = self.inside.get(&(i, j)) {
            return v;
        }
        let v = in_plan(self.shapes, self.corner_at(i, j));
        self.inside.insert((i, j), v);
        v
    }

    fn point(&mut self, key: (u8, i64, i64), at: impl FnOnce(&Self) -> [f64; 2]) -> u32 {
        if let Some(&k) = self.index.get(&key) {
            return k;
        }
        let p = at(self);
        let k = self.points.len() as u32;
        self.points.push(p);
        self.index.insert(key, k);
        k
    }

    fn corner(&mut self, i: i64, j: i64) -> u32 {
        self.point((0, i, j), |b| b.corner_at(i, j))
    }

    /// The crossing on the side between grid corners `p` and `q` (neighbours), one inside.
    fn side(&mut self, p: (i64, i64), q: (i64, i64)) -> u32 {
        let (lo, hi) = if p <= q { (p, q) } else { (q, p) };
        let kind = if lo.1 == hi.1 { 1 } else { 2 };
        let p_in = self.is_inside(p.0, p.1);
        self.point((kind, lo.0, lo.1), |b| {
            let (a, c) = (b.corner_at(p.0, p.1), b.corner_at(q.0, q.1));
            if p_in {
                crossing(b.shapes, a, c)
            } else {
                crossing(b.shapes, c, a)
            }
        })
    }

    /// The part of cell (i, j) inside the plan, as triangles and outline edges.
    fn cell(&mut self, i: i64, j: i64) {
        let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
        let inside: Vec<bool> = corners.iter().map(|c| self.is_inside(c.0, c.1)).collect();
        let count = inside.iter().filter(|&&v| v).count();
        if count == 0 {
            return;
        }
        // A saddle whose middle is outside is two separate corners.
        let saddle = count == 2 && inside[0] == inside[2];
        if saddle {
            let mid = self.corner_at(i, j);
            let mid = [mid[0] + 0.5 * self.cell, mid[1] + 0.5 * self.cell];
            if !in_plan(self.shapes, mid) {
                for k in [0, 1, 2, 3] {
                    if inside[k] {
                        let (prev, next) = (corners[(k + 3) % 4], corners[(k + 1) % 4]);
                        let c = self.corner(corners[k].0, corners[k].1);
                        let a = self.side(corners[k], next);
                        let b = self.side(prev, corners[k]);
                        self.triangles.push([c, a, b]);
                        self.outline.push([a, b]);
                    }
                }
                return;
            }
        }
        // Walk the cell's sides counter-clockwise: inside corners and crossings, in order; an
        // edge from one crossing to the next is the outline.
        let mut poly: Vec<(u32, bool)> = Vec::with_capacity(6);
        for k in 0..4 {
            let next = (k + 1) % 4;
            if inside[k] {
                let c = self.corner(corners[k].0, corners[k].1);
                poly.push((c, false));
            }
            if inside[k] != inside[next] {
                let x = self.side(corners[k], corners[next]);
                poly.push((x, true));
            }
        }
        let n = poly.len();
        for k in 0..n {
            let (a, b) = (poly[k], poly[(k + 1) % n]);
            if a.1 && b.1 && !inside.iter().all(|&v| v) {
                self.outline.push([a.0, b.0]);
            }
        }
        // Convex: a fan from the first point.
        for k in 1..n - 1 {
            self.triangles.push([poly[0].0, poly[k].0, poly[k + 1].0]);
        }
    }
}

/// The plan of `shapes` on a grid of `cell`, raised to `profile`.
pub fn carve(shapes: &[PlanShape], profile: &Profile, cell: f64) -> Heightfield {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in shapes.iter().flat_map(|s| &s.outline_m) {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // The grid is fixed to the plan's coordinates (corners at whole cells), a cell beyond the
    // plan on every side.
    let origin = [
        (lo[0] / cell).floor() as i64 - 1,
        (lo[1] / cell).floor() as i64 - 1,
    ];
    let cells = [
        ((hi[0] / cell).ceil() as i64 + 1 - origin[0]),
        ((hi[1] / cell).ceil() as i64 + 1 - origin[1]),
    ];
    let mut b = Builder {
        shapes,
        cell,
        origin,
        points: Vec::new(),
        index: HashMap::new(),
        triangles: Vec::new(),
        outline: Vec::new(),
        inside: HashMap::new(),
    };
    for j in 0..cells[1] {
        let y = (origin[1] + j) as f64 * cell;
        // Only the cells of this row that a shape reaches.
        let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
        for s in shapes {
            let n = s.outline_m.len();
            for k in 0..n {
                let (p, q) = (s.outline_m[k], s.outline_m[(k + 1) % n]);
                let (ylo, yhi) = (p[1].min(q[1]), p[1].max(q[1]));
                if yhi < y || ylo > y + cell {
                    continue;
                }
                x0 = x0.min(p[0].min(q[0]));
                x1 = x1.max(p[0].max(q[0]));
            }
        }
        if x0 > x1 {
            continue;
        }
        let i0 = ((x0 / cell).floor() as i64 - 1 - origin[0]).max(0);
        let i1 = ((x1 / cell).ceil() as i64 + 1 - origin[0]).min(cells[0]);
        for i in i0..i1 {
            b.cell(i, j);
        }
    }
    let pieces = outside_pieces(shapes, 0.5 * cell);
    let reach = profile.reach_m().max(cell);
    let buckets = Buckets::new(&pieces, reach);
    let heights_m = b
        .points
        .iter()
        .map(|&p| {
            let (lead, trail) = buckets.distances(&pieces, p);
            profile.height_m(lead, trail)
        })
        .collect();
    Heightfield {
        points_m: b.points,
        heights_m,
        triangles: b.triangles,
        outline: b.outline,
    }
}

impl Heightfield {
    /// Carves `shapes` to `profile`, refusing a mesh of more than [`MAX_TRIANGLES`] before
    /// building it.
    pub fn build(shapes: &[PlanShape], profile: &Profile) -> Result<Heightfield, SolidError> {
        let estimate = estimate_triangles(shapes, CELL_M);
        if estimate > MAX_TRIANGLES {
            return Err(SolidError::TooLarge {
                estimate,
                area_cm2: area_m2(shapes) * 1e4,
                limit: MAX_TRIANGLES,
            });
        }
        Ok(carve(shapes, profile, CELL_M))
    }
}
