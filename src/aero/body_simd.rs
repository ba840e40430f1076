//! The rigid model's instant loads ([`super::body_lanes`]) written out in AVX2 and FMA
//! intrinsics: the same IEEE operations, fused multiply–adds included, in the same order, as the
//! portable `body_lanes::sums` and `lane_law_fused`, so the same bits (tested against them).
//!
//! Why by hand, as for Hess's kernel (`simd`): one block's forces are one long chain of
//! dependent operations (two square roots, two divisions, the arctangent's polynomial), and the
//! compiled portable code works one block at a time, so the processor's window fills before the
//! next block can start. Here three blocks' forces (twelve elements, the built-in designs' whole
//! body) are worked out side by side, then added into the sums one block after the other, in the
//! element order. One evaluation of classic2d's eleven elements took 165 ns compiled from the
//! portable code; see `docs/benchmarks.md` for this kernel's figure.

use std::arch::x86_64::*;

use super::block::{BodyBlock, BodyFlow, LANES};
use super::simd::{Avx2, Law, Select, atan_fold, atan_unfold, leading_alpha, load, saw, speeds};

/// The flow shared by all elements, broadcast once a call.
#[derive(Clone, Copy)]
struct Broadcast {
    v: [__m256d; 3],
    w: [__m256d; 3],
    nu: __m256d,
    g: [__m256d; 2],
    law: Law,
}

/// `a b + c`, one IEEE fused operation a lane.
#[inline(always)]
unsafe fn fma(a: __m256d, b: __m256d, c: __m256d) -> __m256d {
    unsafe { _mm256_fmadd_pd(a, b, c) }
}

/// `a b − c`, one IEEE fused operation a lane.
#[inline(always)]
unsafe fn fms(a: __m256d, b: __m256d, c: __m256d) -> __m256d {
    unsafe { _mm256_fmsub_pd(a, b, c) }
}

/// One block's element forces `a n̂ + b u`, u = v + Ω × r (with `WAKE`, u_z + (ν + g·r)).
#[inline(always)]
unsafe fn forces<S: Select, const WAKE: bool>(b: &BodyBlock, k: &Broadcast) -> [__m256d; 3] {
    unsafe {
        let add = |x, y| _mm256_add_pd(x, y);
        let mul = |x, y| _mm256_mul_pd(x, y);
        let [vx, vy, vz] = k.v;
        let [wx, wy, wz] = k.w;
        let (rx, ry, rz) = (load(&b.r[0]), load(&b.r[1]), load(&b.r[2]));
        let ux = add(vx, fms(wy, rz, mul(wz, ry)));
        let uy = add(vy, fms(wz, rx, mul(wx, rz)));
        let uz = add(vz, fms(wx, ry, mul(wy, rx)));
        let uz = if WAKE {
            add(uz, add(k.nu, fma(k.g[0], rx, mul(k.g[1], ry))))
        } else {
            uz
        };
        let (a, bb) = law_fused::<S>([ux, uy, uz], b, &k.law);
        [
            fma(bb, ux, mul(a, load(&b.n[0]))),
            fma(bb, uy, mul(a, load(&b.n[1]))),
            fma(bb, uz, mul(a, load(&b.n[2]))),
        ]
    }
}

/// `lane_law_fused` on a block's four lanes, operation for operation.
#[inline(always)]
unsafe fn law_fused<S: Select>(
    [ux, uy, uz]: [__m256d; 3],
    b: &BodyBlock,
    k: &Law,
) -> (__m256d, __m256d) {
    unsafe {
        let mul = |x, y| _mm256_mul_pd(x, y);
        let sec = &b.sections;
        let dot = |e: &[[f64; LANES]; 3]| {
            fma(uz, load(&e[2]), fma(uy, load(&e[1]), mul(ux, load(&e[0]))))
        };
        let u_n = dot(&b.n);
        let u_c = dot(&b.c);
        let u_s = dot(&b.s);
        let u2 = fma(uz, uz, fma(uy, uy, mul(ux, ux)));
        let up2 = fma(u_s, u_s, mul(u_c, u_c));
        let (flowing, u2, u_p, speed, inv_up, inv_speed) = speeds::<S>(u2, up2, k);
        let alpha_s = leading_alpha::<S>(u_c, sec, k);
        // atan2_fused(−u_n, u_p).
        let y = _mm256_xor_pd(u_n, k.sign);
        let (z, shifted, inverted) = atan_fold::<S>(y, u_p, k);
        let w = mul(z, z);
        let c = &k.poly;
        let pair = |i: usize| fma(w, c[i + 1], c[i]);
        let w4 = mul(w, w);
        let w8 = mul(w4, w4);
        let p03 = fma(w4, pair(2), pair(0));
        let p47 = fma(w4, pair(6), pair(4));
        let p8a = fma(w4, c[10], pair(8));
        let p = fma(mul(w8, w8), p8a, fma(w8, p47, p03));
        let r = fma(z, p, S::or_zero(shifted, k.pi_4));
        let alpha_m = atan_unfold::<S>(r, inverted, y, k);
        let alpha = fma(
            alpha_s,
            mul(_mm256_and_pd(u_c, k.abs_mask), inv_up),
            alpha_m,
        );
        let inv_up2 = mul(inv_up, inv_up);
        let cos2 = mul(mul(u_c, u_c), inv_up2);
        let sin2 = mul(mul(u_s, u_s), inv_up2);
        let q = mul(mul(k.rho, u2), load(&sec.area));
        let drag = mul(
            q,
            fma(load(&sec.drag_c), cos2, mul(load(&sec.drag_s), sin2)),
        );
        let saw = saw::<S>(alpha, load(&sec.stall), k);
        let lift = mul(saw, mul(mul(k.pi, q), fma(load(&sec.k), sin2, cos2)));
        let a = mul(lift, mul(speed, inv_up));
        let bb = _mm256_xor_pd(
            fma(lift, mul(mul(u_n, inv_up), inv_speed), mul(drag, inv_speed)),
            k.sign,
        );
        (S::or_zero(flowing, a), S::or_zero(flowing, bb))
    }
}

/// Adds one block's forces and their moments about the centre of mass into the sums.
#[inline(always)]
unsafe fn add_block(acc: &mut [__m256d; 6], b: &BodyBlock, [fx, fy, fz]: [__m256d; 3]) {
    unsafe {
        let mul = |x, y| _mm256_mul_pd(x, y);
        let (ax, ay, az) = (load(&b.ac[0]), load(&b.ac[1]), load(&b.ac[2]));
        acc[0] = _mm256_add_pd(acc[0], fx);
        acc[1] = _mm256_add_pd(acc[1], fy);
        acc[2] = _mm256_add_pd(acc[2], fz);
        acc[3] = _mm256_add_pd(acc[3], fms(ay, fz, mul(az, fy)));
        acc[4] = _mm256_add_pd(acc[4], fms(az, fx, mul(ax, fz)));
        acc[5] = _mm256_add_pd(acc[5], fms(ax, fy, mul(ay, fx)));
    }
}

/// Σ f and Σ r_ac × f over `blocks` (force x, y, z, torque x, y, z), the lanes of each sum added
/// as `(l0 + l1) + (l2 + l3)`: `body_lanes::sums` then `finish`, bit for bit, with AVX2 (the
/// lanes are added in registers, so that the sums are not stored and read back in halves).
///
/// # Safety
/// The processor must support AVX2 and FMA.
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn loads_avx2<const WAKE: bool>(
    blocks: &[BodyBlock],
    flow: &BodyFlow,
) -> [f64; 6] {
    unsafe {
        // Broadcast field by field: a closure through `map` is not inlined into this
        // function's features, and would be a call per lane.
        let one = |x: f64| _mm256_set1_pd(x);
        let k = Broadcast {
            v: [one(flow.v[0]), one(flow.v[1]), one(flow.v[2])],
            w: [one(flow.w[0]), one(flow.w[1]), one(flow.w[2])],
            nu: one(flow.nu),
            g: [one(flow.g[0]), one(flow.g[1])],
            law: Law::new(flow.rho),
        };
        let mut acc = [_mm256_setzero_pd(); 6];
        // Three blocks side by side: three independent chains for the processor to overlap
        // (written out: arrays of results measured slower in Hess's kernel).
        let mut groups = blocks.chunks_exact(3);
        for g in &mut groups {
            let f0 = forces::<Avx2, WAKE>(&g[0], &k);
            let f1 = forces::<Avx2, WAKE>(&g[1], &k);
            let f2 = forces::<Avx2, WAKE>(&g[2], &k);
            add_block(&mut acc, &g[0], f0);
            add_block(&mut acc, &g[1], f1);
            add_block(&mut acc, &g[2], f2);
        }
        let rest = groups.remainder();
        if rest.len() == 2 {
            let f0 = forces::<Avx2, WAKE>(&rest[0], &k);
            let f1 = forces::<Avx2, WAKE>(&rest[1], &k);
            add_block(&mut acc, &rest[0], f0);
            add_block(&mut acc, &rest[1], f1);
        } else if let [b] = rest {
            let f = forces::<Avx2, WAKE>(b, &k);
            add_block(&mut acc, b, f);
        }
        // hadd(a, b) = (a0 + a1, b0 + b1, a2 + a3, b2 + b3); its halves added, the two sums.
        let mut out = [0.0; 6];
        for (pair, o) in acc.chunks_exact(2).zip(out.chunks_exact_mut(2)) {
            let h = _mm256_hadd_pd(pair[0], pair[1]);
            let sum = _mm_add_pd(_mm256_castpd256_pd128(h), _mm256_extractf128_pd::<1>(h));
            // SAFETY: two f64 in a row; unaligned store.
            _mm_storeu_pd(o.as_mut_ptr(), sum);
        }
        out
    }
}
