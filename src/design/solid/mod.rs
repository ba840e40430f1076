//! The boomerang as a solid, for 3-D printing or milling: the plan form (every arm's outline
//! and the hub, as the cutting plan draws them) carved to its [`Profile`], as a closed triangle
//! mesh in the design file's plan coordinates (m). Geometry only: the STL file is written at the
//! application edge (`files::stl`).
//!
//! **How it is built.** The plan is sampled on a square grid of [`CELL_M`] (1 mm). A grid cell
//! wholly inside the plan is two triangles; a cell the outline crosses keeps the part inside,
//! its corners where the outline crosses the cell's sides found by bisection (marching squares),
//! so the outline is followed to within the grid's size at its corners and exactly along a
//! straight edge. Every point of that triangulated plan is raised to the profile's height there
//! ([`Profile::height_m`], from its distances to the nearest leading and trailing edge of the
//! plan's outline: the edges of the arms that are not inside another arm or the hub). The solid
//! is the flat bottom (the plan at z = 0), the carved top, and a wall round the outline, as tall
//! as the edge is thick: every edge of the mesh is shared by exactly two triangles, in opposite
//! directions, and the triangles face outward.
//!
//! **What it leaves out.** Dihedral and twist are not built in: the solid is printed flat and
//! bent or sanded afterwards, as makers do. Weights are not drawn into it.
//!
//! **Mass.** Its volume is exactly the sum of the prisms under the top's triangles, and each
//! prism belongs to the nearest strip (the hub's to the arms' first strips): with a profile, the
//! strips' masses are the solid's volume × the material's density, shared out that way.
//!
//! **Left-handed.** The right-handed solid is built; [`Solid::mirrored`] reflects it (y → −y,
//! the triangles' winding reversed so they still face outward).

mod grid;
pub mod profile;

pub use profile::{Profile, ProfileSpec};

use thiserror::Error;

use super::element::Arm;

/// The grid's cell (m): 1 mm, finer than a printer's nozzle needs for the outline and a
/// rounded edge sampled every millimetre.
pub const CELL_M: f64 = 1e-3;

/// The most triangles a solid may have: 2,000,000 (a 100 MB binary STL; a 40 cm two-blader
/// has about 150,000). A larger one is refused before it is built.
pub const MAX_TRIANGLES: usize = 2_000_000;

/// Why a design has no solid.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolidError {
    /// An arm is a list of elements, which has no outline to carve.
    #[error(
        "arm `{arm}` is a list of elements, not a plan form: a solid is carved from the arms' \
         outlines, so every arm needs an [arm.plan] (see `boomsim design new`, or \
         designs/classic2d-plan.toml for classic2d as a plan form)"
    )]
    NotPlanForm {
        /// The arm's name.
        arm: String,
    },
    /// The mesh would be larger than [`MAX_TRIANGLES`].
    #[error(
        "the solid would have about {estimate} triangles (a 1 mm grid over {area_cm2:.0} cm² of \
         plan): at most {limit} are written; the arms are too large to print in one piece"
    )]
    TooLarge {
        /// The estimated count.
        estimate: usize,
        /// The plan's area (cm²).
        area_cm2: f64,
        /// [`MAX_TRIANGLES`].
        limit: usize,
    },
}

/// The strips' mass worked out from the carved solid (`[profile]`).
#[derive(Debug, Clone, PartialEq)]
pub struct SolidMass {
    /// The profile carved.
    pub profile: Profile,
    /// The solid's volume (m³).
    pub volume_m3: f64,
    /// The plan's area (m²).
    pub plan_area_m2: f64,
    /// The solid's mass, volume × density (kg), before any scaling to a measured mass.
    pub mass_kg: f64,
}

impl SolidMass {
    /// The share of the flat blank (the plan × the sheet's thickness) the carving leaves.
    pub fn fill(&self) -> f64 {
        self.volume_m3 / (self.plan_area_m2 * self.profile.thickness_m)
    }
}

/// The strips' masses (kg) from the solid of `arms` carved to `profile` in a material of
/// `density_g_cm3`: each strip (centre `centres_m`) gets the volume nearest it × the density.
///
/// Carving takes tens of milliseconds, and a design is cut again for every value a search, a
/// map or a slider tries — most of which (twist, dihedral, weights, the throw) leave the plan,
/// the profile and the material as they were. So the last [`CARVED_KEPT`] answers are kept,
/// each under the exact text of what it was carved from (the plan's polygons and edge kinds,
/// the strips' centres, the profile and the density, every number written to the last bit): the
/// same inputs give the same masses, bit for bit, whether carved or kept.
pub fn strip_masses(
    arms: &[Arm],
    centres_m: &[[f64; 2]],
    profile: &Profile,
    density_g_cm3: f64,
) -> Result<(Vec<f64>, SolidMass), SolidError> {
    let shapes = plan_shapes(arms)?;
    let key = format!("{shapes:?}|{centres_m:?}|{profile:?}|{density_g_cm3:?}");
    let kept = CARVED
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some((_, answer)) = kept.iter().find(|(k, _)| *k == key) {
        return Ok(answer.clone());
    }
    drop(kept);
    let answer = carved_strip_masses(&shapes, centres_m, profile, density_g_cm3)?;
    let mut kept = CARVED
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if kept.len() >= CARVED_KEPT {
        kept.remove(0);
    }
    kept.push((key, answer.clone()));
    Ok(answer)
}

/// How many carvings [`strip_masses`] keeps.
pub const CARVED_KEPT: usize = 8;

/// The carvings kept, oldest first, each under the text of its inputs.
type Carvings = Vec<(String, (Vec<f64>, SolidMass))>;
static CARVED: std::sync::Mutex<Carvings> = std::sync::Mutex::new(Vec::new());

/// [`strip_masses`] without the kept answers: the carving itself.
fn carved_strip_masses(
    shapes: &[PlanShape],
    centres_m: &[[f64; 2]],
    profile: &Profile,
    density_g_cm3: f64,
) -> Result<(Vec<f64>, SolidMass), SolidError> {
    let field = Heightfield::build(shapes, profile)?;
    let density_kg_m3 = density_g_cm3 * 1e3;
    let masses: Vec<f64> = field
        .volume_near_m3(centres_m)
        .iter()
        .map(|v| v * density_kg_m3)
        .collect();
    let volume_m3 = field.volume_m3();
    Ok((
        masses,
        SolidMass {
            profile: *profile,
            volume_m3,
            plan_area_m2: field.plan_area_m2(),
            mass_kg: volume_m3 * density_kg_m3,
        },
    ))
}

/// Which way an outline's edge faces in the spin.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeKind {
    /// The leading edge: rounded.
    Leading,
    /// The trailing edge: bevelled.
    Trailing,
    /// Not an arm's leading or trailing edge (the hub's outline, an arm's root): where it is on
    /// the outside, it carries the kind of the nearest arm edge that is.
    Other,
}

/// One polygon of the plan with each edge's kind (edge i runs from point i to point i + 1).
#[derive(Debug, Clone, PartialEq)]
pub struct PlanShape {
    /// The polygon (m), either winding.
    pub outline_m: Vec<[f64; 2]>,
    /// The kind of each edge.
    pub kinds: Vec<EdgeKind>,
}

/// The polygons whose union is the plan: each arm's outline (its leading edge, from root to tip
/// and round the leading half of a rounded tip, then the trailing edge back to the root) and the
/// hub (the hull of the arms' root corners and the plan origin), as the cutting plan draws them.
pub fn plan_shapes(arms: &[Arm]) -> Result<Vec<PlanShape>, SolidError> {
    let mut shapes = Vec::with_capacity(arms.len() + 1);
    let mut hub = vec![[0.0, 0.0]];
    for arm in arms {
        let Some(plan) = &arm.plan else {
            return Err(SolidError::NotPlanForm {
                arm: arm.name.clone(),
            });
        };
        let n = plan.outline_m.len();
        let leading = plan.leading_edge_m.len();
        let kinds = (0..n)
            .map(|i| match i {
                _ if i + 1 == n => EdgeKind::Other,
                _ if i + 1 < leading => EdgeKind::Leading,
                _ => EdgeKind::Trailing,
            })
            .collect();
        shapes.push(PlanShape {
            outline_m: plan.outline_m.clone(),
            kinds,
        });
        hub.push(plan.outline_m[0]);
        hub.push(plan.outline_m[n - 1]);
    }
    let hull = super::plan_form::convex_hull(&hub);
    if hull.len() > 2 {
        shapes.push(PlanShape {
            kinds: vec![EdgeKind::Other; hull.len()],
            outline_m: hull,
        });
    }
    Ok(shapes)
}

/// The carved plan: the triangulated plan with the top's height at every point, and the
/// outline's edges (m).
#[derive(Debug, Clone, PartialEq)]
pub struct Heightfield {
    /// Points of the plan (m).
    pub points_m: Vec<[f64; 2]>,
    /// The top's height at each point (m).
    pub heights_m: Vec<f64>,
    /// Triangles of the plan, counter-clockwise seen from above.
    pub triangles: Vec<[u32; 3]>,
    /// The outline's edges, the plan on their left.
    pub outline: Vec<[u32; 2]>,
}

impl Heightfield {
    /// Carves `shapes` to `profile`, refusing a mesh of more than [`MAX_TRIANGLES`] before
    /// building it.
    pub fn build(shapes: &[PlanShape], profile: &Profile) -> Result<Heightfield, SolidError> {
        let estimate = grid::estimate_triangles(shapes, CELL_M);
        if estimate > MAX_TRIANGLES {
            return Err(SolidError::TooLarge {
                estimate,
                area_cm2: grid::area_m2(shapes) * 1e4,
                limit: MAX_TRIANGLES,
            });
        }
        Ok(grid::carve(shapes, profile, CELL_M))
    }

    /// The triangle `t`'s area in the plan (m²).
    fn area_m2(&self, t: &[u32; 3]) -> f64 {
        let [a, b, c] = t.map(|i| self.points_m[i as usize]);
        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))
    }

    /// The volume of the prism under triangle `t` (m³): exact for a top that is flat over it.
    fn prism_m3(&self, t: &[u32; 3]) -> f64 {
        let h: f64 = t.iter().map(|&i| self.heights_m[i as usize]).sum();
        self.area_m2(t) * h / 3.0
    }

    /// The plan's area (m²).
    pub fn plan_area_m2(&self) -> f64 {
        self.triangles.iter().map(|t| self.area_m2(t)).sum()
    }

    /// The solid's volume (m³): the prisms under the top.
    pub fn volume_m3(&self) -> f64 {
        self.triangles.iter().map(|t| self.prism_m3(t)).sum()
    }

    /// The volume nearest each of `centres_m` (m³): each prism goes to the centre nearest its
    /// triangle's centroid (the first of equals).
    pub fn volume_near_m3(&self, centres_m: &[[f64; 2]]) -> Vec<f64> {
        let mut out = vec![0.0; centres_m.len()];
        if centres_m.is_empty() {
            return out;
        }
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| self.points_m[i as usize]);
            let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
            let mut best = (f64::INFINITY, 0);
            for (k, p) in centres_m.iter().enumerate() {
                let d = (p[0] - g[0]).powi(2) + (p[1] - g[1]).powi(2);
                if d < best.0 {
                    best = (d, k);
                }
            }
            out[best.1] += self.prism_m3(t);
        }
        out
    }

    /// The closed solid: the top, the flat bottom and the wall round the outline.
    pub fn to_solid(&self) -> Solid {
        let n = self.points_m.len() as u32;
        let mut vertices_m = Vec::with_capacity(2 * n as usize);
        for (p, h) in self.points_m.iter().zip(&self.heights_m) {
            vertices_m.push([p[0], p[1], *h]);
        }
        for p in &self.points_m {
            vertices_m.push([p[0], p[1], 0.0]);
        }
        let mut triangles = Vec::with_capacity(2 * self.triangles.len() + 2 * self.outline.len());
        triangles.extend(self.triangles.iter().copied());
        triangles.extend(
            self.triangles
                .iter()
                .map(|&[a, b, c]| [a + n, c + n, b + n]),
        );
        for &[a, b] in &self.outline {
            triangles.push([a + n, b + n, b]);
            triangles.push([a + n, b, a]);
        }
        Solid {
            vertices_m,
            triangles,
        }
    }
}

/// A closed triangle mesh (m), its triangles counter-clockwise seen from outside.
#[derive(Debug, Clone, PartialEq)]
pub struct Solid {
    /// The vertices (m).
    pub vertices_m: Vec<[f64; 3]>,
    /// The triangles, as indices into the vertices.
    pub triangles: Vec<[u32; 3]>,
}

impl Solid {
    /// The enclosed volume (m³), by the divergence theorem over the triangles: positive when
    /// they face outward.
    pub fn volume_m3(&self) -> f64 {
        let v = |i: u32| self.vertices_m[i as usize];
        self.triangles
            .iter()
            .map(|&[a, b, c]| {
                let (a, b, c) = (v(a), v(b), v(c));
                let cross = [
                    b[1] * c[2] - b[2] * c[1],
                    b[2] * c[0] - b[0] * c[2],
                    b[0] * c[1] - b[1] * c[0],
                ];
                (a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]) / 6.0
            })
            .sum()
    }

    /// The mirror image through the plan's x axis (y → −y), for a left-handed boomerang: the
    /// triangles' winding is reversed so that they still face outward.
    pub fn mirrored(&self) -> Solid {
        Solid {
            vertices_m: self
                .vertices_m
                .iter()
                .map(|&[x, y, z]| [x, -y, z])
                .collect(),
            triangles: self.triangles.iter().map(|&[a, b, c]| [a, c, b]).collect(),
        }
    }

    /// The directed edges that break a closed surface: every edge a → b must be met by exactly
    /// one b → a and be used once. Empty for a watertight mesh.
    pub fn open_edges(&self) -> Vec<[u32; 2]> {
        let mut directed: Vec<[u32; 2]> = self
            .triangles
            .iter()
            .flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]])
            .collect();
        directed.sort_unstable();
        let mut bad = Vec::new();
        for (i, e) in directed.iter().enumerate() {
            let twice = (i > 0 && directed[i - 1] == *e)
                || directed.get(i + 1).is_some_and(|next| next == e);
            let opposite = directed.binary_search(&[e[1], e[0]]).is_ok();
            if twice || !opposite || e[0] == e[1] {
                bad.push(*e);
            }
        }
        bad
    }

    /// The corners of the box holding the solid (m).
    pub fn bounds_m(&self) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in &self.vertices_m {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        (lo, hi)
    }
}
