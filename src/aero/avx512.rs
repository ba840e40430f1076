//! The element loop written out in AVX-512VL intrinsics on 256-bit registers: the same IEEE
//! operations, in the same order, as [`super::Block::coefficients`] and the running sums of
//! `Lanes::sums_portable`, so the same bits (tested against it on every call path).
//!
//! Why by hand: the compiler's build of the portable code works one block at a time, and one
//! block's coefficients are one long chain of dependent operations (two square roots, two
//! divisions and the arctangent's polynomial, Horner's rule as the bits require), which fills the
//! processor's window before the next block can start; it also merges some of the sums into
//! 512-bit registers. Here every operation stays 256 bits wide, selections are mask-register
//! blends, and six blocks' coefficients are worked out side by side, then added into the sums one
//! block after the other, in the element order: 2.0 µs a 32-phase load evaluation of classic2d
//! against 3.2 µs for the compiled portable code.

use std::arch::x86_64::*;

use super::{ATAN_POLY, Block, LANES, NO_FLOW, Sums};

/// The kernel's constants, broadcast once a call.
#[derive(Clone, Copy)]
struct Consts {
    vx: __m256d,
    vy: __m256d,
    vz: __m256d,
    w: __m256d,
    rho: __m256d,
    zero: __m256d,
    one: __m256d,
    two: __m256d,
    no_flow: __m256d,
    no_flow2: __m256d,
    abs_mask: __m256d,
    sign: __m256d,
    tan_pi_8: __m256d,
    pi: __m256d,
    pi_4: __m256d,
    pi_2: __m256d,
    poly: [__m256d; 11],
}

#[inline(always)]
unsafe fn load(x: &[f64; LANES]) -> __m256d {
    // SAFETY: four f64 in a row; unaligned load.
    unsafe { _mm256_loadu_pd(x.as_ptr()) }
}

/// The coefficients a, b of one block (see `Block::coefficients`, operation for operation).
#[inline]
#[target_feature(enable = "avx2,avx512f,avx512vl")]
unsafe fn coefficients(b: &Block, k: &Consts) -> (__m256d, __m256d) {
    unsafe {
        let add = |x, y| _mm256_add_pd(x, y);
        let mul = |x, y| _mm256_mul_pd(x, y);
        let ux = add(k.vx, mul(k.w, load(&b.q[0])));
        let uy = add(k.vy, mul(k.w, load(&b.q[1])));
        let uz = add(k.vz, mul(k.w, load(&b.q[2])));
        let dot = |e: &[[f64; LANES]; 3]| {
            add(
                add(mul(ux, load(&e[0])), mul(uy, load(&e[1]))),
                mul(uz, load(&e[2])),
            )
        };
        let u_n = dot(&b.n);
        let u_c = dot(&b.c);
        let u_s = dot(&b.s);
        let u2 = add(add(mul(ux, ux), mul(uy, uy)), mul(uz, uz));
        let up2 = add(mul(u_c, u_c), mul(u_s, u_s));
        let flowing = _mm256_cmp_pd_mask::<_CMP_GE_OQ>(u2, k.no_flow)
            & _mm256_cmp_pd_mask::<_CMP_GE_OQ>(up2, k.no_flow2);
        // Where flowing, the value; elsewhere 1 (blend picks its second operand where set).
        let u2 = _mm256_mask_blend_pd(flowing, k.one, u2);
        let up2 = _mm256_mask_blend_pd(flowing, k.one, up2);
        let u_p = _mm256_sqrt_pd(up2);
        let speed = _mm256_sqrt_pd(u2);
        let inv = _mm256_div_pd(k.one, mul(u_p, speed));
        let inv_up = mul(speed, inv);
        let inv_speed = mul(u_p, inv);
        let forward = _mm256_cmp_pd_mask::<_CMP_GE_OQ>(u_c, k.zero);
        let alpha_s = _mm256_mask_blend_pd(forward, load(&b.alpha_bwd), load(&b.alpha_fwd));
        // atan2_right_half(−u_n, u_p).
        let y = _mm256_xor_pd(u_n, k.sign);
        let x = u_p;
        let ay = _mm256_and_pd(y, k.abs_mask);
        let inverted = _mm256_cmp_pd_mask::<_CMP_GT_OQ>(ay, x);
        let m = _mm256_mask_blend_pd(inverted, ay, x);
        let big = _mm256_mask_blend_pd(inverted, x, ay);
        let shifted = _mm256_cmp_pd_mask::<_CMP_GT_OQ>(m, mul(k.tan_pi_8, big));
        let num = _mm256_mask_blend_pd(shifted, m, _mm256_sub_pd(m, big));
        let den = _mm256_mask_blend_pd(shifted, big, add(m, big));
        let z = _mm256_div_pd(num, den);
        let w2 = mul(z, z);
        let c = &k.poly;
        let mut p = add(c[9], mul(w2, c[10]));
        for i in (0..9).rev() {
            p = add(c[i], mul(w2, p));
        }
        let r = add(mul(z, p), _mm256_mask_blend_pd(shifted, k.zero, k.pi_4));
        let r = _mm256_mask_blend_pd(inverted, r, _mm256_sub_pd(k.pi_2, r));
        let negative = _mm256_cmp_pd_mask::<_CMP_LT_OQ>(y, k.zero);
        let alpha_m = _mm256_mask_blend_pd(negative, r, _mm256_xor_pd(r, k.sign));
        let alpha = add(
            alpha_m,
            mul(alpha_s, mul(_mm256_and_pd(u_c, k.abs_mask), inv_up)),
        );
        let inv_up2 = mul(inv_up, inv_up);
        let cos2 = mul(mul(u_c, u_c), inv_up2);
        let sin2 = mul(mul(u_s, u_s), inv_up2);
        let q = mul(mul(k.rho, u2), load(&b.area));
        // saw_branchless(alpha, stall).
        let am = _mm256_and_pd(alpha, k.abs_mask);
        let t = _mm256_sub_pd(mul(k.two, load(&b.stall)), am);
        let t = _mm256_max_pd(t, k.zero);
        let sv = _mm256_min_pd(am, t);
        let below = _mm256_cmp_pd_mask::<_CMP_LT_OQ>(alpha, k.zero);
        let saw = _mm256_mask_blend_pd(below, sv, _mm256_xor_pd(sv, k.sign));
        let lift = mul(mul(mul(k.pi, q), saw), add(cos2, mul(load(&b.k), sin2)));
        let drag = mul(
            q,
            add(mul(load(&b.drag_c), cos2), mul(load(&b.drag_s), sin2)),
        );
        let a = mul(mul(lift, speed), inv_up);
        let bb = mul(
            _mm256_xor_pd(add(mul(mul(lift, u_n), inv_up), drag), k.sign),
            inv_speed,
        );
        (
            _mm256_maskz_mov_pd(flowing, a),
            _mm256_maskz_mov_pd(flowing, bb),
        )
    }
}

/// The running sums over `blocks` for COM velocity `v` relative to the air, spin `w` and air
/// density `rho`.
///
/// # Safety
/// The processor must support AVX2, AVX-512F and AVX-512VL.
#[target_feature(enable = "avx2,avx512f,avx512vl")]
pub(super) unsafe fn sums(blocks: &[Block], v: [f64; 3], w: f64, rho: f64) -> Sums {
    unsafe {
        let k = Consts {
            vx: _mm256_set1_pd(v[0]),
            vy: _mm256_set1_pd(v[1]),
            vz: _mm256_set1_pd(v[2]),
            w: _mm256_set1_pd(w),
            rho: _mm256_set1_pd(rho),
            zero: _mm256_setzero_pd(),
            one: _mm256_set1_pd(1.0),
            two: _mm256_set1_pd(2.0),
            no_flow: _mm256_set1_pd(NO_FLOW),
            no_flow2: _mm256_set1_pd(NO_FLOW * NO_FLOW),
            abs_mask: _mm256_castsi256_pd(_mm256_set1_epi64x(i64::MAX)),
            sign: _mm256_set1_pd(-0.0),
            tan_pi_8: _mm256_set1_pd(std::f64::consts::SQRT_2 - 1.0),
            pi: _mm256_set1_pd(std::f64::consts::PI),
            pi_4: _mm256_set1_pd(std::f64::consts::FRAC_PI_4),
            pi_2: _mm256_set1_pd(std::f64::consts::FRAC_PI_2),
            poly: ATAN_POLY.map(|c| _mm256_set1_pd(c)),
        };
        let z = _mm256_setzero_pd();
        let mut a_n = [z; 3];
        let mut a_acn = [z; 3];
        let mut sb = z;
        let mut b_q = [z; 3];
        let mut b_ac = [z; 3];
        let mut b_acq = [z; 3];
        let mut add_block = |blk: &Block, a: __m256d, b: __m256d| {
            sb = _mm256_add_pd(sb, b);
            for d in 0..3 {
                a_n[d] = _mm256_add_pd(a_n[d], _mm256_mul_pd(a, load(&blk.n[d])));
                a_acn[d] = _mm256_add_pd(a_acn[d], _mm256_mul_pd(a, load(&blk.ac_x_n[d])));
                b_q[d] = _mm256_add_pd(b_q[d], _mm256_mul_pd(b, load(&blk.q[d])));
                b_ac[d] = _mm256_add_pd(b_ac[d], _mm256_mul_pd(b, load(&blk.ac[d])));
                b_acq[d] = _mm256_add_pd(b_acq[d], _mm256_mul_pd(b, load(&blk.ac_x_q[d])));
            }
        };
        // Six blocks' coefficients side by side: six independent chains for the processor to
        // overlap (two gave a fifth off a load evaluation, six about two fifths; more, nothing).
        let mut groups = blocks.chunks_exact(6);
        for g in &mut groups {
            let (a0, b0) = coefficients(&g[0], &k);
            let (a1, b1) = coefficients(&g[1], &k);
            let (a2, b2) = coefficients(&g[2], &k);
            let (a3, b3) = coefficients(&g[3], &k);
            let (a4, b4) = coefficients(&g[4], &k);
            let (a5, b5) = coefficients(&g[5], &k);
            // Into the sums in the element order.
            add_block(&g[0], a0, b0);
            add_block(&g[1], a1, b1);
            add_block(&g[2], a2, b2);
            add_block(&g[3], a3, b3);
            add_block(&g[4], a4, b4);
            add_block(&g[5], a5, b5);
        }
        for blk in groups.remainder() {
            let (a, b) = coefficients(blk, &k);
            add_block(blk, a, b);
        }
        let out = |x: __m256d| {
            let mut o = [0.0; LANES];
            _mm256_storeu_pd(o.as_mut_ptr(), x);
            o
        };
        Sums {
            a_n: a_n.map(out),
            a_acn: a_acn.map(out),
            b: out(sb),
            b_q: b_q.map(out),
            b_ac: b_ac.map(out),
            b_acq: b_acq.map(out),
        }
    }
}
