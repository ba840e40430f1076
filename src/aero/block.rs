//! Four elements' data field by field ([`Block`]), the section law rearranged branch-free over
//! them ([`Block::coefficients`]) and the running sums of the element loop ([`Sums`]): the data
//! the portable kernel and the intrinsics (`simd`) share; and the same for the rigid model's
//! instant loads ([`BodyBlock`], [`BodyFlow`]), which `body_lanes` and its intrinsics
//! (`body_simd`) share.

use nalgebra::Vector3;

use super::section::{LaneSection, PhaseElement, lane_law};

/// Elements per block of the hot loop.
pub(super) const LANES: usize = 4;

/// Four elements' data, field by field: the layout the compiler vectorizes (one AVX2 register a field).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct Block {
    pub(super) n: [[f64; LANES]; 3],
    pub(super) c: [[f64; LANES]; 3],
    pub(super) s: [[f64; LANES]; 3],
    pub(super) q: [[f64; LANES]; 3],
    pub(super) ac: [[f64; LANES]; 3],
    pub(super) ac_x_n: [[f64; LANES]; 3],
    pub(super) ac_x_q: [[f64; LANES]; 3],
    pub(super) sections: LaneSections,
}

/// Four elements' areas and section data, field by field (one register a field): what both
/// lane kernels read for the section law ([`lane_law`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct LaneSections {
    pub(super) area: [f64; LANES],
    pub(super) alpha_fwd: [f64; LANES],
    pub(super) alpha_bwd: [f64; LANES],
    pub(super) stall: [f64; LANES],
    pub(super) drag_c: [f64; LANES],
    pub(super) drag_s: [f64; LANES],
    pub(super) k: [f64; LANES],
}

impl LaneSections {
    /// Lane `j` set to element `e`'s area and section.
    pub(super) fn set(&mut self, j: usize, e: &PhaseElement) {
        self.area[j] = e.area_m2;
        self.alpha_fwd[j] = e.section.alpha_s_forward_rad;
        self.alpha_bwd[j] = e.section.alpha_s_backward_rad;
        self.stall[j] = e.section.stall_rad;
        self.drag_c[j] = e.section.drag_chordwise;
        self.drag_s[j] = e.section.drag_spanwise;
        self.k[j] = e.section.spanwise_lift;
    }

    /// Lane `j`.
    #[inline(always)]
    pub(super) fn at(&self, j: usize) -> LaneSection {
        LaneSection {
            area: self.area[j],
            alpha_fwd: self.alpha_fwd[j],
            alpha_bwd: self.alpha_bwd[j],
            stall: self.stall[j],
            drag_c: self.drag_c[j],
            drag_s: self.drag_s[j],
            k: self.k[j],
        }
    }
}

/// Four elements' body-frame data for the rigid model's instant loads (`body_lanes`), field
/// by field (one register a field). The last block is
/// padded with empty elements (zero axes: no flow, no load).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct BodyBlock {
    pub(super) r: [[f64; LANES]; 3],
    pub(super) n: [[f64; LANES]; 3],
    pub(super) c: [[f64; LANES]; 3],
    pub(super) s: [[f64; LANES]; 3],
    pub(super) ac: [[f64; LANES]; 3],
    pub(super) sections: LaneSections,
}

/// The flow the rigid model's instant loads share by all elements (`body_lanes`): v = Rᵀ(V − W), Ω, ρ and the wake's ν and gradient.
#[derive(Clone, Copy)]
pub(super) struct BodyFlow {
    pub(super) v: [f64; 3],
    pub(super) w: [f64; 3],
    pub(super) rho: f64,
    pub(super) nu: f64,
    pub(super) g: [f64; 2],
}

/// Lane `j` of a field of three components.
#[inline(always)]
pub(super) fn lane(v: &[[f64; LANES]; 3], j: usize) -> [f64; 3] {
    [v[0][j], v[1][j], v[2][j]]
}

/// The sixteen four-lane running sums of the element loop, before their lanes are added.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Sums {
    pub(super) a_n: [[f64; LANES]; 3],
    pub(super) a_acn: [[f64; LANES]; 3],
    pub(super) b: [f64; LANES],
    pub(super) b_q: [[f64; LANES]; 3],
    pub(super) b_ac: [[f64; LANES]; 3],
    pub(super) b_acq: [[f64; LANES]; 3],
    /// The wake's Σ b t (zero without it).
    pub(super) bt: [f64; LANES],
    /// The wake's Σ b t r_ac,x and Σ b t r_ac,y.
    pub(super) bt_ac: [[f64; LANES]; 2],
}

impl Block {
    /// The coefficients a, b of the block's elements, branch-free so that it vectorizes; with
    /// `WAKE`, also the wake's term `t = g_x q_y + (−g_y) q_x` added to u_z (`g` = (g_x, −g_y)).
    #[inline(always)]
    pub(super) fn coefficients<const WAKE: bool>(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
        g: [f64; 2],
    ) -> ([f64; LANES], [f64; LANES], [f64; LANES]) {
        let mut a_out = [0.0; LANES];
        let mut b_out = [0.0; LANES];
        let mut t_out = [0.0; LANES];
        for j in 0..LANES {
            let ux = v.x + w * self.q[0][j];
            let uy = v.y + w * self.q[1][j];
            let uz = v.z + w * self.q[2][j];
            let uz = if WAKE {
                let t = g[0] * self.q[1][j] + g[1] * self.q[0][j];
                t_out[j] = t;
                uz + t
            } else {
                uz
            };
            let (a, b) = lane_law(
                [ux, uy, uz],
                [lane(&self.n, j), lane(&self.c, j), lane(&self.s, j)],
                self.sections.at(j),
                rho,
            );
            a_out[j] = a;
            b_out[j] = b;
        }
        (a_out, b_out, t_out)
    }
}
