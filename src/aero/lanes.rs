//! The phase-averaged element loop ([`Lanes`]): the phase table in blocks, summed by the
//! portable kernel or, where the processor has them, the AVX2 / AVX-512VL intrinsics (`simd`),
//! every path the same bits.

use nalgebra::Vector3;

use super::block::{Block, LANES, Sums};
use super::inflow::InducedFlow;
use super::section::PhaseElement;
#[cfg(target_arch = "x86_64")]
use super::simd;

/// The phase table in blocks of four elements, for a hot loop the compiler can vectorize. The
/// last block is padded with empty elements (zero axes: no flow, no load).
///
/// Each element force is written as `a·n̂ + b·u` (PHYSICS.md section 3 rearranged, the same
/// arithmetic up to rounding): with û = u/U and l̂ = (U² n̂ − u_n u)/(U u_p) (the element axes are
/// orthonormal, so |n̂ − (n̂·û)û| = u_p/U), `L l̂ − D û = (L U/u_p) n̂ − (L u_n/(U u_p) + D/U) u`.
/// With u = v + ω q (v the COM velocity relative to the air, q = ẑ × r) the torque is
/// `r_ac × f = a (r_ac × n̂) + b (r_ac × v) + bω (r_ac × q)`, and `Σ b (r_ac × v) = (Σ b r_ac) × v`,
/// so the per-element work has no cross product.
#[derive(Debug, Clone, PartialEq, Default)]
pub(super) struct Lanes {
    blocks: Vec<Block>,
}

impl Lanes {
    pub(super) fn new(elements: &[PhaseElement]) -> Lanes {
        let blocks = elements
            .chunks(LANES)
            .map(|chunk| {
                let mut b = Block::default();
                for (j, e) in chunk.iter().enumerate() {
                    let set = |dst: &mut [[f64; LANES]; 3], v: Vector3<f64>| {
                        for (d, x) in dst.iter_mut().zip(v.iter()) {
                            d[j] = *x;
                        }
                    };
                    set(&mut b.n, e.normal);
                    set(&mut b.c, e.chord_axis);
                    set(&mut b.s, e.span_axis);
                    set(&mut b.q, e.spin_velocity);
                    set(&mut b.ac, e.aero_centre);
                    set(&mut b.ac_x_n, e.aero_centre.cross(&e.normal));
                    set(&mut b.ac_x_q, e.aero_centre.cross(&e.spin_velocity));
                    b.sections.set(j, e);
                }
                b
            })
            .collect();
        Lanes { blocks }
    }

    /// Σ f and Σ r_ac × f over all elements and phases: with the kernel written out in
    /// intrinsics (`simd`) where the processor has AVX-512VL or AVX2, else the portable code.
    /// Every path does the same IEEE operations in the same order, with no fused multiply-add: the
    /// same numbers (tested).
    pub(super) fn sums(&self, v: &Vector3<f64>, w: f64, rho: f64) -> (Vector3<f64>, Vector3<f64>) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
        {
            // SAFETY: the processor has just been seen to support AVX2, AVX-512F and VL.
            return unsafe { self.sums_avx512(v, w, rho) };
        }
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has just been seen to support AVX2.
            return unsafe { self.sums_avx2(v, w, rho) };
        }
        self.sums_portable(v, w, rho)
    }

    /// [`Lanes::sums`] with the wake's term `t = g·r` added to every element's u_z (`v` already
    /// carries ν in its z component). With q = ẑ × r = (−r_y, r_x, 0), `g·r = g_x q_y − g_y q_x`,
    /// so the kernel needs no new element data; the force gains `ẑ Σ b t` and the torque
    /// `Σ b t (r_ac × ẑ) = (Σ b t r_ac,y, −Σ b t r_ac,x, 0)`.
    pub(super) fn sums_in_wake(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
        induced: &InducedFlow,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let g = [induced.gradient_per_s[0], -induced.gradient_per_s[1]];
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
        {
            // SAFETY: the processor has just been seen to support AVX2, AVX-512F and VL.
            let sums = unsafe { simd::sums_avx512_wake(&self.blocks, [v.x, v.y, v.z], w, rho, g) };
            return finish_in_wake(&sums, v, w);
        }
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the processor has just been seen to support AVX2.
            let sums = unsafe { simd::sums_avx2_wake(&self.blocks, [v.x, v.y, v.z], w, rho, g) };
            return finish_in_wake(&sums, v, w);
        }
        finish_in_wake(&self.running_sums::<true>(v, w, rho, g), v, w)
    }

    /// The kernel in AVX2 intrinsics (`simd`), for processors without AVX-512.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    pub(super) fn sums_avx2(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        // SAFETY: this function is only entered where the processor has AVX2.
        let sums = unsafe { simd::sums_avx2(&self.blocks, [v.x, v.y, v.z], w, rho) };
        finish(&sums, v, w)
    }

    /// The kernel written out in AVX-512VL intrinsics on 256-bit registers (`simd`): the
    /// same operations in the same order.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    pub(super) fn sums_avx512(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        // SAFETY: this function is only entered where the processor has these features.
        let sums = unsafe { simd::sums_avx512(&self.blocks, [v.x, v.y, v.z], w, rho) };
        finish(&sums, v, w)
    }

    #[inline(always)]
    pub(super) fn sums_portable(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        finish(&self.running_sums::<false>(v, w, rho, [0.0; 2]), v, w)
    }

    /// The running sums of the portable kernel; with `WAKE`, the wake's term `t = g·r` (`g` is
    /// `(g_x, −g_y)`) in every u_z and its three sums.
    #[inline(always)]
    pub(super) fn running_sums<const WAKE: bool>(
        &self,
        v: &Vector3<f64>,
        w: f64,
        rho: f64,
        g: [f64; 2],
    ) -> Sums {
        let mut sums = Sums::default();
        let Sums {
            a_n: sum_a_n,
            a_acn: sum_a_acn,
            b: sum_b,
            b_q: sum_b_q,
            b_ac: sum_b_ac,
            b_acq: sum_b_acq,
            bt: sum_bt,
            bt_ac: sum_bt_ac,
        } = &mut sums;
        for block in &self.blocks {
            let (a, b, t) = block.coefficients::<WAKE>(v, w, rho, g);
            for j in 0..LANES {
                sum_b[j] += b[j];
                for d in 0..3 {
                    sum_a_n[d][j] += a[j] * block.n[d][j];
                    sum_a_acn[d][j] += a[j] * block.ac_x_n[d][j];
                    sum_b_q[d][j] += b[j] * block.q[d][j];
                    sum_b_ac[d][j] += b[j] * block.ac[d][j];
                    sum_b_acq[d][j] += b[j] * block.ac_x_q[d][j];
                }
                if WAKE {
                    let bt = b[j] * t[j];
                    sum_bt[j] += bt;
                    sum_bt_ac[0][j] += bt * block.ac[0][j];
                    sum_bt_ac[1][j] += bt * block.ac[1][j];
                }
            }
        }
        sums
    }
}

/// [`finish`] with the wake's terms: the force gains `ẑ Σ b t`, the torque `(Σ b t r_ac,y,
/// −Σ b t r_ac,x, 0)`.
#[inline(always)]
pub(super) fn finish_in_wake(s: &Sums, v: &Vector3<f64>, w: f64) -> (Vector3<f64>, Vector3<f64>) {
    let (mut force, mut torque) = finish(s, v, w);
    let sum = |x: &[f64; LANES]| -> f64 { x.iter().sum() };
    force.z += sum(&s.bt);
    torque.x += sum(&s.bt_ac[1]);
    torque.y -= sum(&s.bt_ac[0]);
    (force, torque)
}

/// Σ f and Σ r_ac × f from the running sums: lanes are added in a fixed order, so the same inputs
/// give the same numbers.
#[inline(always)]
fn finish(s: &Sums, v: &Vector3<f64>, w: f64) -> (Vector3<f64>, Vector3<f64>) {
    let total = |x: &[[f64; LANES]; 3]| {
        Vector3::new(x[0].iter().sum(), x[1].iter().sum(), x[2].iter().sum())
    };
    let sum_b: f64 = s.b.iter().sum();
    let force = total(&s.a_n) + sum_b * v + w * total(&s.b_q);
    let torque = total(&s.a_acn) + total(&s.b_ac).cross(v) + w * total(&s.b_acq);
    (force, torque)
}
