//! Four elements' data field by field ([`Block`]), the section law rearranged branch-free over
//! them ([`Block::coefficients`]) and the running sums of the element loop ([`Sums`]): the data
//! the portable kernel and the intrinsics (`simd`) share.

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::section::{NO_FLOW, atan2_right_half, saw_branchless};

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
    pub(super) area: [f64; LANES],
    pub(super) alpha_fwd: [f64; LANES],
    pub(super) alpha_bwd: [f64; LANES],
    pub(super) stall: [f64; LANES],
    pub(super) drag_c: [f64; LANES],
    pub(super) drag_s: [f64; LANES],
    pub(super) k: [f64; LANES],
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
            let dot = |e: &[[f64; LANES]; 3]| ux * e[0][j] + uy * e[1][j] + uz * e[2][j];
            let u_n = dot(&self.n);
            let u_c = dot(&self.c);
            let u_s = dot(&self.s);
            let u2 = ux * ux + uy * uy + uz * uz;
            let up2 = u_c * u_c + u_s * u_s;
            // No flow, no load: substitute harmless values and zero the result.
            let flowing = u2 >= NO_FLOW && up2 >= NO_FLOW * NO_FLOW;
            let u2 = if flowing { u2 } else { 1.0 };
            let up2 = if flowing { up2 } else { 1.0 };
            let u_p = up2.sqrt();
            let speed = u2.sqrt();
            // One division for both 1/u_p and 1/U.
            let inv = 1.0 / (u_p * speed);
            let (inv_up, inv_speed) = (speed * inv, u_p * inv);
            // α_s by the edge that goes first, selected bitwise from both values (a branch-free
            // blend: a plain `if` here compiles to a per-lane choice of address, not a blend).
            let forward_mask = if u_c >= 0.0 { u64::MAX } else { 0 };
            let alpha_s = f64::from_bits(
                (self.alpha_fwd[j].to_bits() & forward_mask)
                    | (self.alpha_bwd[j].to_bits() & !forward_mask),
            );
            // α_m = atan2(−u_n, u_p), u_p > 0.
            let alpha = atan2_right_half(-u_n, u_p) + alpha_s * (u_c.abs() * inv_up);
            let inv_up2 = inv_up * inv_up;
            let (cos2, sin2) = (u_c * u_c * inv_up2, u_s * u_s * inv_up2);
            let q = rho * u2 * self.area[j];
            let lift = PI * q * saw_branchless(alpha, self.stall[j]) * (cos2 + self.k[j] * sin2);
            let drag = q * (self.drag_c[j] * cos2 + self.drag_s[j] * sin2);
            let a = lift * speed * inv_up;
            let b = -(lift * u_n * inv_up + drag) * inv_speed;
            a_out[j] = if flowing { a } else { 0.0 };
            b_out[j] = if flowing { b } else { 0.0 };
        }
        (a_out, b_out, t_out)
    }
}
