//! The element loop written out in x86 intrinsics on 256-bit registers, once, for two
//! instruction sets: AVX-512VL (selections in mask registers) and AVX2 (vector-mask blends). Both
//! do the same IEEE operations, in the same order, as [`super::block::Block::coefficients`] and the
//! running sums of `Lanes::sums_portable`, so the same bits (tested against it on every path).
//! The section law on four lanes ([`law`]) is written apart, with its folds ([`speeds`],
//! [`leading_alpha`], [`atan_fold`], [`atan_unfold`], [`saw`]), which the rigid model's fused
//! law (`body_simd`) shares.
//!
//! Why by hand: the compiler's build of the portable code works one block at a time, and one
//! block's coefficients are one long chain of dependent operations (two square roots, two
//! divisions and the arctangent's polynomial, Horner's rule as the bits require), which fills the
//! processor's window before the next block can start; it also merges some of the sums into
//! 512-bit registers. Here every operation stays 256 bits wide and six blocks' coefficients are
//! worked out side by side, then added into the sums one block after the other, in the element
//! order. A 32-phase load evaluation of classic2d takes 1.8 µs with AVX-512VL and 2.7 µs with
//! AVX2, against 3.2 µs for the compiled portable code.
//!
//! The kernel is one generic function, inlined into one entry point per instruction set, each
//! compiled with its target features; [`Select`] is all that differs between them. Everything
//! the entry points reach is `#[inline(always)]` (no closures that take arrays or the sums), so
//! that every intrinsic is inlined into a function with its features: checked in the
//! disassembly, which must show no calls.
//!
//! The arm wake (PHYSICS.md section 11) is the same kernel with `WAKE = true`: every element's
//! u_z gains `t = g_x q_y + (−g_y) q_x` and three more sums are kept. With `WAKE = false` those
//! lines are not compiled at all, so the kernel without inflow is the one it always was.

use std::arch::x86_64::*;

use super::block::{Block, LANES, LaneSections, Sums};
use super::section::{ATAN_POLY, NO_FLOW};

/// Comparisons and selections: the part of the kernel that differs between the instruction
/// sets. Every method is a plain IEEE comparison or a choice of whole lanes.
pub(super) trait Select: Copy {
    /// A lane mask.
    type Mask: Copy;
    /// a ≥ b, ordered (false where either is NaN).
    unsafe fn ge(a: __m256d, b: __m256d) -> Self::Mask;
    /// a > b, ordered.
    unsafe fn gt(a: __m256d, b: __m256d) -> Self::Mask;
    /// a < b, ordered.
    unsafe fn lt(a: __m256d, b: __m256d) -> Self::Mask;
    /// Both masks.
    unsafe fn both(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// `if m { yes } else { no }`, lane by lane.
    unsafe fn pick(m: Self::Mask, yes: __m256d, no: __m256d) -> __m256d;
    /// `if m { a } else { +0 }`, lane by lane.
    unsafe fn or_zero(m: Self::Mask, a: __m256d) -> __m256d;
}

/// AVX-512VL: masks in mask registers.
#[derive(Clone, Copy)]
struct Avx512;

impl Select for Avx512 {
    type Mask = __mmask8;
    #[inline(always)]
    unsafe fn ge(a: __m256d, b: __m256d) -> __mmask8 {
        unsafe { _mm256_cmp_pd_mask::<_CMP_GE_OQ>(a, b) }
    }
    #[inline(always)]
    unsafe fn gt(a: __m256d, b: __m256d) -> __mmask8 {
        unsafe { _mm256_cmp_pd_mask::<_CMP_GT_OQ>(a, b) }
    }
    #[inline(always)]
    unsafe fn lt(a: __m256d, b: __m256d) -> __mmask8 {
        unsafe { _mm256_cmp_pd_mask::<_CMP_LT_OQ>(a, b) }
    }
    #[inline(always)]
    unsafe fn both(a: __mmask8, b: __mmask8) -> __mmask8 {
        a & b
    }
    #[inline(always)]
    unsafe fn pick(m: __mmask8, yes: __m256d, no: __m256d) -> __m256d {
        // The blend takes its second operand where the mask is set.
        unsafe { _mm256_mask_blend_pd(m, no, yes) }
    }
    #[inline(always)]
    unsafe fn or_zero(m: __mmask8, a: __m256d) -> __m256d {
        unsafe { _mm256_maskz_mov_pd(m, a) }
    }
}

/// AVX2: masks as all-ones or all-zeros lanes.
#[derive(Clone, Copy)]
pub(super) struct Avx2;

impl Select for Avx2 {
    type Mask = __m256d;
    #[inline(always)]
    unsafe fn ge(a: __m256d, b: __m256d) -> __m256d {
        unsafe { _mm256_cmp_pd::<_CMP_GE_OQ>(a, b) }
    }
    #[inline(always)]
    unsafe fn gt(a: __m256d, b: __m256d) -> __m256d {
        unsafe { _mm256_cmp_pd::<_CMP_GT_OQ>(a, b) }
    }
    #[inline(always)]
    unsafe fn lt(a: __m256d, b: __m256d) -> __m256d {
        unsafe { _mm256_cmp_pd::<_CMP_LT_OQ>(a, b) }
    }
    #[inline(always)]
    unsafe fn both(a: __m256d, b: __m256d) -> __m256d {
        unsafe { _mm256_and_pd(a, b) }
    }
    #[inline(always)]
    unsafe fn pick(m: __m256d, yes: __m256d, no: __m256d) -> __m256d {
        // The blend takes its second operand where the mask's sign bit is set.
        unsafe { _mm256_blendv_pd(no, yes, m) }
    }
    #[inline(always)]
    unsafe fn or_zero(m: __m256d, a: __m256d) -> __m256d {
        unsafe { _mm256_and_pd(m, a) }
    }
}

/// The kernel's constants, broadcast once a call: the flow of Hess's model and the section
/// law's.
#[derive(Clone, Copy)]
struct Consts {
    vx: __m256d,
    vy: __m256d,
    vz: __m256d,
    w: __m256d,
    /// The wake's gradient (g_x, −g_y), broadcast (zero without the wake).
    gx: __m256d,
    gy_neg: __m256d,
    law: Law,
}

/// The section law's constants and the air density, broadcast once a call ([`law`]).
#[derive(Clone, Copy)]
pub(super) struct Law {
    pub(super) rho: __m256d,
    pub(super) zero: __m256d,
    pub(super) one: __m256d,
    pub(super) two: __m256d,
    pub(super) no_flow: __m256d,
    pub(super) no_flow2: __m256d,
    pub(super) abs_mask: __m256d,
    pub(super) sign: __m256d,
    pub(super) tan_pi_8: __m256d,
    pub(super) pi: __m256d,
    pub(super) pi_4: __m256d,
    pub(super) pi_2: __m256d,
    pub(super) poly: [__m256d; 11],
}

impl Law {
    /// The constants at air density `rho`.
    #[inline(always)]
    pub(super) unsafe fn new(rho: f64) -> Law {
        unsafe {
            Law {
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
                poly: [
                    _mm256_set1_pd(ATAN_POLY[0]),
                    _mm256_set1_pd(ATAN_POLY[1]),
                    _mm256_set1_pd(ATAN_POLY[2]),
                    _mm256_set1_pd(ATAN_POLY[3]),
                    _mm256_set1_pd(ATAN_POLY[4]),
                    _mm256_set1_pd(ATAN_POLY[5]),
                    _mm256_set1_pd(ATAN_POLY[6]),
                    _mm256_set1_pd(ATAN_POLY[7]),
                    _mm256_set1_pd(ATAN_POLY[8]),
                    _mm256_set1_pd(ATAN_POLY[9]),
                    _mm256_set1_pd(ATAN_POLY[10]),
                ],
            }
        }
    }
}

#[inline(always)]
pub(super) unsafe fn load(x: &[f64; LANES]) -> __m256d {
    // SAFETY: four f64 in a row; unaligned load.
    unsafe { _mm256_loadu_pd(x.as_ptr()) }
}

/// The coefficients a, b of one block, and with `WAKE` the wake's term t (see
/// `Block::coefficients`, operation for operation).
#[inline(always)]
unsafe fn coefficients<S: Select, const WAKE: bool>(
    b: &Block,
    k: &Consts,
) -> (__m256d, __m256d, __m256d) {
    unsafe {
        let add = |x, y| _mm256_add_pd(x, y);
        let mul = |x, y| _mm256_mul_pd(x, y);
        let ux = add(k.vx, mul(k.w, load(&b.q[0])));
        let uy = add(k.vy, mul(k.w, load(&b.q[1])));
        let uz = add(k.vz, mul(k.w, load(&b.q[2])));
        let (uz, wake_t) = if WAKE {
            let t = add(mul(k.gx, load(&b.q[1])), mul(k.gy_neg, load(&b.q[0])));
            (add(uz, t), t)
        } else {
            (uz, k.law.zero)
        };
        let (a, bb) = law::<S>([ux, uy, uz], [&b.n, &b.c, &b.s], &b.sections, &k.law);
        (a, bb, wake_t)
    }
}

/// The section law on four lanes (`lane_law`, operation for operation): for the flow `u` past
/// elements with axes `n`, `c`, `s` and section data `sec`, the force `a n̂ + b u` as `(a, b)`,
/// both zero where there is no flow.
#[inline(always)]
pub(super) unsafe fn law<S: Select>(
    [ux, uy, uz]: [__m256d; 3],
    [n, c, s]: [&[[f64; LANES]; 3]; 3],
    sec: &LaneSections,
    k: &Law,
) -> (__m256d, __m256d) {
    unsafe {
        let add = |x, y| _mm256_add_pd(x, y);
        let mul = |x, y| _mm256_mul_pd(x, y);
        let dot = |e: &[[f64; LANES]; 3]| {
            add(
                add(mul(ux, load(&e[0])), mul(uy, load(&e[1]))),
                mul(uz, load(&e[2])),
            )
        };
        let u_n = dot(n);
        let u_c = dot(c);
        let u_s = dot(s);
        let u2 = add(add(mul(ux, ux), mul(uy, uy)), mul(uz, uz));
        let up2 = add(mul(u_c, u_c), mul(u_s, u_s));
        let (flowing, u2, u_p, speed, inv_up, inv_speed) = speeds::<S>(u2, up2, k);
        let alpha_s = leading_alpha::<S>(u_c, sec, k);
        // atan2_right_half(−u_n, u_p).
        let y = _mm256_xor_pd(u_n, k.sign);
        let (z, shifted, inverted) = atan_fold::<S>(y, u_p, k);
        let w2 = mul(z, z);
        let c = &k.poly;
        let mut p = add(c[9], mul(w2, c[10]));
        for i in (0..9).rev() {
            p = add(c[i], mul(w2, p));
        }
        let r = add(mul(z, p), S::or_zero(shifted, k.pi_4));
        let alpha_m = atan_unfold::<S>(r, inverted, y, k);
        let alpha = add(
            alpha_m,
            mul(alpha_s, mul(_mm256_and_pd(u_c, k.abs_mask), inv_up)),
        );
        let inv_up2 = mul(inv_up, inv_up);
        let cos2 = mul(mul(u_c, u_c), inv_up2);
        let sin2 = mul(mul(u_s, u_s), inv_up2);
        let q = mul(mul(k.rho, u2), load(&sec.area));
        let saw = saw::<S>(alpha, load(&sec.stall), k);
        let drag = mul(
            q,
            add(mul(load(&sec.drag_c), cos2), mul(load(&sec.drag_s), sin2)),
        );
        let lift = mul(mul(mul(k.pi, q), saw), add(cos2, mul(load(&sec.k), sin2)));
        let a = mul(mul(lift, speed), inv_up);
        let bb = mul(
            _mm256_xor_pd(add(mul(mul(lift, u_n), inv_up), drag), k.sign),
            inv_speed,
        );
        (S::or_zero(flowing, a), S::or_zero(flowing, bb))
    }
}

/// The section law's speeds from U² and u_p²: whether there is flow, and where there is, U², u_p,
/// U, 1/u_p and 1/U (elsewhere as if both squares were 1), with one division (`lane_law`).
#[inline(always)]
#[allow(clippy::type_complexity)]
pub(super) unsafe fn speeds<S: Select>(
    u2: __m256d,
    up2: __m256d,
    k: &Law,
) -> (S::Mask, __m256d, __m256d, __m256d, __m256d, __m256d) {
    unsafe {
        let flowing = S::both(S::ge(u2, k.no_flow), S::ge(up2, k.no_flow2));
        // Where flowing, the value; elsewhere 1.
        let u2 = S::pick(flowing, u2, k.one);
        let up2 = S::pick(flowing, up2, k.one);
        let u_p = _mm256_sqrt_pd(up2);
        let speed = _mm256_sqrt_pd(u2);
        let inv = _mm256_div_pd(k.one, _mm256_mul_pd(u_p, speed));
        (
            flowing,
            u2,
            u_p,
            speed,
            _mm256_mul_pd(speed, inv),
            _mm256_mul_pd(u_p, inv),
        )
    }
}

/// α_s by the edge that goes first: the forward value where u_c ≥ 0.
#[inline(always)]
pub(super) unsafe fn leading_alpha<S: Select>(
    u_c: __m256d,
    sec: &LaneSections,
    k: &Law,
) -> __m256d {
    unsafe {
        S::pick(
            S::ge(u_c, k.zero),
            load(&sec.alpha_fwd),
            load(&sec.alpha_bwd),
        )
    }
}

/// atan2(y, x), x > 0, folded for its polynomial (`atan2_right_half`): z with |z| ≤ tan(π/8),
/// and whether the angle was shifted by π/4 and inverted about π/2.
#[inline(always)]
pub(super) unsafe fn atan_fold<S: Select>(
    y: __m256d,
    x: __m256d,
    k: &Law,
) -> (__m256d, S::Mask, S::Mask) {
    unsafe {
        let ay = _mm256_and_pd(y, k.abs_mask);
        let inverted = S::gt(ay, x);
        let m = S::pick(inverted, x, ay);
        let big = S::pick(inverted, ay, x);
        let shifted = S::gt(m, _mm256_mul_pd(k.tan_pi_8, big));
        let num = S::pick(shifted, _mm256_sub_pd(m, big), m);
        let den = S::pick(shifted, _mm256_add_pd(m, big), big);
        (_mm256_div_pd(num, den), shifted, inverted)
    }
}

/// The angle from the folded one `r` (the polynomial's value with the π/4 shift added): inverted
/// about π/2 where it was, and given y's sign.
#[inline(always)]
pub(super) unsafe fn atan_unfold<S: Select>(
    r: __m256d,
    inverted: S::Mask,
    y: __m256d,
    k: &Law,
) -> __m256d {
    unsafe {
        let r = S::pick(inverted, _mm256_sub_pd(k.pi_2, r), r);
        S::pick(S::lt(y, k.zero), _mm256_xor_pd(r, k.sign), r)
    }
}

/// The lift curve's value, `saw_branchless(alpha, stall)`.
#[inline(always)]
pub(super) unsafe fn saw<S: Select>(alpha: __m256d, stall: __m256d, k: &Law) -> __m256d {
    unsafe {
        let am = _mm256_and_pd(alpha, k.abs_mask);
        let t = _mm256_sub_pd(_mm256_mul_pd(k.two, stall), am);
        let t = _mm256_max_pd(t, k.zero);
        let sv = _mm256_min_pd(am, t);
        S::pick(S::lt(alpha, k.zero), _mm256_xor_pd(sv, k.sign), sv)
    }
}

/// The sixteen running sums, in registers.
struct Running {
    a_n: [__m256d; 3],
    a_acn: [__m256d; 3],
    b: __m256d,
    b_q: [__m256d; 3],
    b_ac: [__m256d; 3],
    b_acq: [__m256d; 3],
    bt: __m256d,
    bt_ac: [__m256d; 2],
}

impl Running {
    /// Adds one block's terms, each sum in the element order (with `WAKE`, the wake's too).
    #[inline(always)]
    unsafe fn add<const WAKE: bool>(&mut self, blk: &Block, a: __m256d, b: __m256d, t: __m256d) {
        unsafe {
            let term = |acc: __m256d, c: __m256d, x: &[f64; LANES]| {
                _mm256_add_pd(acc, _mm256_mul_pd(c, load(x)))
            };
            self.b = _mm256_add_pd(self.b, b);
            for d in 0..3 {
                self.a_n[d] = term(self.a_n[d], a, &blk.n[d]);
                self.a_acn[d] = term(self.a_acn[d], a, &blk.ac_x_n[d]);
                self.b_q[d] = term(self.b_q[d], b, &blk.q[d]);
                self.b_ac[d] = term(self.b_ac[d], b, &blk.ac[d]);
                self.b_acq[d] = term(self.b_acq[d], b, &blk.ac_x_q[d]);
            }
            if WAKE {
                let bt = _mm256_mul_pd(b, t);
                self.bt = _mm256_add_pd(self.bt, bt);
                self.bt_ac[0] = term(self.bt_ac[0], bt, &blk.ac[0]);
                self.bt_ac[1] = term(self.bt_ac[1], bt, &blk.ac[1]);
            }
        }
    }

    /// The sums, out of the registers.
    #[inline(always)]
    unsafe fn sums(&self) -> Sums {
        let out = |x: &__m256d| {
            let mut o = [0.0; LANES];
            // SAFETY: four f64 in a row; unaligned store.
            unsafe { _mm256_storeu_pd(o.as_mut_ptr(), *x) };
            o
        };
        Sums {
            a_n: self.a_n.each_ref().map(out),
            a_acn: self.a_acn.each_ref().map(out),
            b: out(&self.b),
            b_q: self.b_q.each_ref().map(out),
            b_ac: self.b_ac.each_ref().map(out),
            b_acq: self.b_acq.each_ref().map(out),
            bt: out(&self.bt),
            bt_ac: self.bt_ac.each_ref().map(out),
        }
    }
}

/// The running sums over `blocks` for COM velocity `v` relative to the air, spin `w` and air
/// density `rho`, with AVX-512VL.
///
/// # Safety
/// The processor must support AVX2, AVX-512F and AVX-512VL.
#[target_feature(enable = "avx2,avx512f,avx512vl")]
pub(super) unsafe fn sums_avx512(blocks: &[Block], v: [f64; 3], w: f64, rho: f64) -> Sums {
    // SAFETY: the caller vouches for the features this function is compiled with.
    unsafe { sums::<Avx512, false>(blocks, v, w, rho, [0.0; 2]) }
}

/// The running sums in the arm wake, gradient `g` = (g_x, −g_y), with AVX-512VL.
///
/// # Safety
/// The processor must support AVX2, AVX-512F and AVX-512VL.
#[target_feature(enable = "avx2,avx512f,avx512vl")]
pub(super) unsafe fn sums_avx512_wake(
    blocks: &[Block],
    v: [f64; 3],
    w: f64,
    rho: f64,
    g: [f64; 2],
) -> Sums {
    // SAFETY: the caller vouches for the features this function is compiled with.
    unsafe { sums::<Avx512, true>(blocks, v, w, rho, g) }
}

/// The running sums in the arm wake with AVX2.
///
/// # Safety
/// The processor must support AVX2.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn sums_avx2_wake(
    blocks: &[Block],
    v: [f64; 3],
    w: f64,
    rho: f64,
    g: [f64; 2],
) -> Sums {
    // SAFETY: as above.
    unsafe { sums::<Avx2, true>(blocks, v, w, rho, g) }
}

/// The same with AVX2.
///
/// # Safety
/// The processor must support AVX2.
#[target_feature(enable = "avx2")]
pub(super) unsafe fn sums_avx2(blocks: &[Block], v: [f64; 3], w: f64, rho: f64) -> Sums {
    // SAFETY: as above.
    unsafe { sums::<Avx2, false>(blocks, v, w, rho, [0.0; 2]) }
}

/// The kernel, inlined into the entry points above.
#[inline(always)]
unsafe fn sums<S: Select, const WAKE: bool>(
    blocks: &[Block],
    v: [f64; 3],
    w: f64,
    rho: f64,
    g: [f64; 2],
) -> Sums {
    unsafe {
        let k = Consts {
            vx: _mm256_set1_pd(v[0]),
            vy: _mm256_set1_pd(v[1]),
            vz: _mm256_set1_pd(v[2]),
            w: _mm256_set1_pd(w),
            gx: _mm256_set1_pd(g[0]),
            gy_neg: _mm256_set1_pd(g[1]),
            law: Law::new(rho),
        };
        let z = _mm256_setzero_pd();
        let mut acc = Running {
            a_n: [z; 3],
            a_acn: [z; 3],
            b: z,
            b_q: [z; 3],
            b_ac: [z; 3],
            b_acq: [z; 3],
            bt: z,
            bt_ac: [z; 2],
        };
        // Six blocks' coefficients side by side: six independent chains for the processor to
        // overlap (with AVX-512VL two gave a fifth off a load evaluation, six about two fifths,
        // more nothing; written out, because arrays of results measured a third slower).
        let mut groups = blocks.chunks_exact(6);
        for g in &mut groups {
            let (a0, b0, t0) = coefficients::<S, WAKE>(&g[0], &k);
            let (a1, b1, t1) = coefficients::<S, WAKE>(&g[1], &k);
            let (a2, b2, t2) = coefficients::<S, WAKE>(&g[2], &k);
            let (a3, b3, t3) = coefficients::<S, WAKE>(&g[3], &k);
            let (a4, b4, t4) = coefficients::<S, WAKE>(&g[4], &k);
            let (a5, b5, t5) = coefficients::<S, WAKE>(&g[5], &k);
            // Into the sums in the element order.
            acc.add::<WAKE>(&g[0], a0, b0, t0);
            acc.add::<WAKE>(&g[1], a1, b1, t1);
            acc.add::<WAKE>(&g[2], a2, b2, t2);
            acc.add::<WAKE>(&g[3], a3, b3, t3);
            acc.add::<WAKE>(&g[4], a4, b4, t4);
            acc.add::<WAKE>(&g[5], a5, b5, t5);
        }
        for blk in groups.remainder() {
            let (a, b, t) = coefficients::<S, WAKE>(blk, &k);
            acc.add::<WAKE>(blk, a, b, t);
        }
        acc.sums()
    }
}
