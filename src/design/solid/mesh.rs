//! The closed triangle mesh: its volume, its mirror image and its open edges.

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
