//! The carved plan: the triangulated plan raised to the profile's height, its volume and its
//! share nearest each strip.

use super::mesh::Solid;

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
