//! The section law for one element (PHYSICS.md section 3, steps 2–7), shared by both models:
//! the sawtooth lift curve, an element at a spin phase ([`PhaseElement`]) and its load
//! ([`ElementLoad`]), and the branch-free arctangent the law and the kernel both use.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use nalgebra::Vector3;

use crate::design::{BodyElement, Section};

/// Below this U² or u_p an element has no flow and no load.
pub(super) const NO_FLOW: f64 = 1e-12;

/// The sawtooth lift curve: `a` up to the stall angle `s`, falling linearly to zero at `2s`, zero
/// beyond; odd in `a`.
pub fn saw(a: f64, s: f64) -> f64 {
    let m = a.abs();
    if m <= s {
        a
    } else if m <= 2.0 * s {
        a.signum() * (2.0 * s - m)
    } else {
        0.0
    }
}

/// The geometry and section data of one element at one spin phase, everything in xyz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseElement {
    /// r, the element centre.
    pub position: Vector3<f64>,
    /// ẑ × r: the spin velocity per unit ω of the element centre.
    pub spin_velocity: Vector3<f64>,
    /// n̂.
    pub normal: Vector3<f64>,
    /// ĉ (trailing → leading edge).
    pub chord_axis: Vector3<f64>,
    /// ŝ.
    pub span_axis: Vector3<f64>,
    /// r_ac, where the load acts.
    pub aero_centre: Vector3<f64>,
    /// Area (m²).
    pub area_m2: f64,
    /// The section's aerodynamic data.
    pub section: Section,
}

impl PhaseElement {
    /// `el` rotated by `phase_rad` about ẑ.
    pub fn new(el: &BodyElement, phase_rad: f64) -> PhaseElement {
        let (c, s) = (phase_rad.cos(), phase_rad.sin());
        let rot = |v: &Vector3<f64>| Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z);
        let r = rot(&el.position);
        let spin_velocity = Vector3::z().cross(&r);
        let normal = rot(&el.normal);
        let aero_centre = rot(&el.aero_centre_position());
        PhaseElement {
            position: r,
            spin_velocity,
            normal,
            chord_axis: rot(&el.chord_axis),
            span_axis: rot(&el.span_axis),
            aero_centre,
            area_m2: el.foil.area_m2,
            section: el.foil.section,
        }
    }

    /// The load on this element moving at `u` relative to the air (PHYSICS.md section 3, steps
    /// 2–7), or `None` where there is no flow.
    #[inline]
    pub fn load(&self, u: &Vector3<f64>, air_density_kg_m3: f64) -> Option<ElementLoad> {
        let u_n = u.dot(&self.normal);
        let u_c = u.dot(&self.chord_axis);
        let u_s = u.dot(&self.span_axis);
        let u2 = u.norm_squared();
        let u_p = (u_c * u_c + u_s * u_s).sqrt();
        if u2 < NO_FLOW || u_p < NO_FLOW {
            return None;
        }
        let cos_l = u_c / u_p;
        let sin_l = u_s / u_p;
        let sec = &self.section;
        let alpha_s = if u_c >= 0.0 {
            sec.alpha_s_forward_rad
        } else {
            sec.alpha_s_backward_rad
        };
        // α_m = atan2(−u_n, u_p) with u_p > 0: the kernel's arctangent, within 2 ulp of the
        // platform's and the same on every machine.
        let alpha = atan2_right_half(-u_n, u_p) + alpha_s * cos_l.abs();
        let (cos2, sin2) = (cos_l * cos_l, sin_l * sin_l);
        let q = air_density_kg_m3 * u2 * self.area_m2;
        let lift = PI * q * saw(alpha, sec.stall_rad) * (cos2 + sec.spanwise_lift * sin2);
        let drag = q * (sec.drag_chordwise * cos2 + sec.drag_spanwise * sin2);
        // û = u/U; l̂ = normalize(n̂ − (n̂·û)û). The element axes are orthonormal, so
        // |n̂ − (n̂·û)û| = u_p/U and l̂ = (U² n̂ − u_n u)/(U u_p).
        let speed = u2.sqrt();
        let lift_dir = (u2 * self.normal - u_n * u) / (speed * u_p);
        let force = lift * lift_dir - (drag / speed) * u;
        Some(ElementLoad {
            cos_approach: cos_l,
            sin_approach: sin_l,
            attack_rad: alpha,
            lift,
            drag,
            lift_dir,
            force,
        })
    }
}

/// The load on one element, with the angles it came from (for tests and inspection).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementLoad {
    /// cos Λ = u_c/u_p: positive when the leading edge goes first.
    pub cos_approach: f64,
    /// sin Λ = u_s/u_p: positive when the element moves towards its tip.
    pub sin_approach: f64,
    /// Angle of attack α = α_m + α_s|cos Λ| (rad).
    pub attack_rad: f64,
    /// Signed lift L (N).
    pub lift: f64,
    /// Drag D (N).
    pub drag: f64,
    /// l̂: the lift direction, perpendicular to the motion on the n̂ side.
    pub lift_dir: Vector3<f64>,
    /// The element force `L l̂ − D û` (N).
    pub force: Vector3<f64>,
}

impl ElementLoad {
    /// The angle of approach Λ (rad).
    pub fn approach_rad(&self) -> f64 {
        self.sin_approach.atan2(self.cos_approach)
    }
}

/// One element's section data as the lane kernels read it (one lane of a block).
#[derive(Debug, Clone, Copy)]
pub(super) struct LaneSection {
    pub(super) area: f64,
    pub(super) alpha_fwd: f64,
    pub(super) alpha_bwd: f64,
    pub(super) stall: f64,
    pub(super) drag_c: f64,
    pub(super) drag_s: f64,
    pub(super) k: f64,
}

/// The section law in the lane kernels' branch-free form (Hess's phase-averaged block and the
/// rigid model's instant lanes share it): for the flow `u` past an element with normal, chord
/// and span axes `n`, `c`, `s`, the force `a n̂ + b u` as `(a, b)`, both 0 where there is no
/// flow. The law of [`PhaseElement::load`], arranged so that four lanes compile to one
/// register each (it rounds differently from that element-by-element form).
#[inline(always)]
pub(super) fn lane_law(
    [ux, uy, uz]: [f64; 3],
    [n, c, s]: [[f64; 3]; 3],
    sec: LaneSection,
    rho: f64,
) -> (f64, f64) {
    let dot = |e: [f64; 3]| ux * e[0] + uy * e[1] + uz * e[2];
    let u_n = dot(n);
    let u_c = dot(c);
    let u_s = dot(s);
    let u2 = ux * ux + uy * uy + uz * uz;
    let up2 = u_c * u_c + u_s * u_s;
    let (flowing, u2, u_p, speed, inv_up, inv_speed) = speeds(u2, up2);
    let alpha_s = leading_alpha(u_c, &sec);
    // α_m = atan2(−u_n, u_p), u_p > 0.
    let alpha = atan2_right_half(-u_n, u_p) + alpha_s * (u_c.abs() * inv_up);
    let inv_up2 = inv_up * inv_up;
    let (cos2, sin2) = (u_c * u_c * inv_up2, u_s * u_s * inv_up2);
    let q = rho * u2 * sec.area;
    let lift = PI * q * saw_branchless(alpha, sec.stall) * (cos2 + sec.k * sin2);
    let drag = q * (sec.drag_c * cos2 + sec.drag_s * sin2);
    let a = lift * speed * inv_up;
    let b = -(lift * u_n * inv_up + drag) * inv_speed;
    (if flowing { a } else { 0.0 }, if flowing { b } else { 0.0 })
}

/// [`saw`] without branches: `sign(a)·min(|a|, max(2s − |a|, 0))`, the same values.
#[inline(always)]
pub(super) fn saw_branchless(a: f64, s: f64) -> f64 {
    let m = a.abs();
    let t = 2.0 * s - m;
    let t = if t > 0.0 { t } else { 0.0 };
    let v = if m < t { m } else { t };
    if a < 0.0 { -v } else { v }
}

/// Coefficients of atan(z)/z as a polynomial in z² on |z| ≤ tan(π/8): a near-minimax fit at
/// Chebyshev nodes made for this crate, error below 1e-16.
pub(super) const ATAN_POLY: [f64; 11] = [
    0.9999999999999999,
    -0.33333333333325643,
    0.19999999998350315,
    -0.14285714146049389,
    0.11111104904439731,
    -0.09090745416029132,
    0.07689582164045268,
    -0.06637126692214745,
    0.05672608149469574,
    -0.04303922769818982,
    0.02061024855919267,
];

/// atan2(y, x) for x > 0, without branches (so the hot loop vectorizes) and with a single
/// division, within 2 ulp of the platform's: with m = min(|y|, x) and M = max(|y|, x), the angle
/// of m/M ≤ 1 is folded by atan(t) = π/4 + atan((t−1)/(t+1)) when t > tan(π/8), and by
/// atan(|y|/x) = π/2 − atan(x/|y|) when |y| > x.
#[inline(always)]
pub fn atan2_right_half(y: f64, x: f64) -> f64 {
    let (z, shifted, inverted) = atan_fold(y, x);
    let w = z * z;
    let c = &ATAN_POLY;
    let p = c[9] + w * c[10];
    let p = c[8] + w * p;
    let p = c[7] + w * p;
    let p = c[6] + w * p;
    let p = c[5] + w * p;
    let p = c[4] + w * p;
    let p = c[3] + w * p;
    let p = c[2] + w * p;
    let p = c[1] + w * p;
    let p = c[0] + w * p;
    atan_unfold(z * p + if shifted { FRAC_PI_4 } else { 0.0 }, inverted, y)
}

/// atan2(y, x), x > 0, folded for its polynomial: z = m/M or, when m/M > tan(π/8), (m − M)/(m +
/// M), with m = min(|y|, x) and M = max(|y|, x); and whether it was shifted by π/4 and inverted
/// about π/2. One division of the chosen operands (selecting the operands, not two quotients,
/// keeps the divider to one pass a lane: the same quotient either way).
#[inline(always)]
fn atan_fold(y: f64, x: f64) -> (f64, bool, bool) {
    let ay = y.abs();
    let inverted = ay > x;
    let (m, big) = if inverted { (x, ay) } else { (ay, x) };
    let shifted = m > (std::f64::consts::SQRT_2 - 1.0) * big;
    let (num, den) = if shifted {
        (m - big, m + big)
    } else {
        (m, big)
    };
    (num / den, shifted, inverted)
}

/// The angle from the folded one `r` (the polynomial's value, the π/4 shift added): inverted
/// about π/2 where it was, and given y's sign.
#[inline(always)]
fn atan_unfold(r: f64, inverted: bool, y: f64) -> f64 {
    let r = if inverted { FRAC_PI_2 - r } else { r };
    if y < 0.0 { -r } else { r }
}

/// The section law's speeds from U² and u_p²: whether there is flow, and where there is, U², u_p,
/// U, 1/u_p and 1/U (elsewhere as if both squares were 1), with one division for both
/// reciprocals.
#[inline(always)]
fn speeds(u2: f64, up2: f64) -> (bool, f64, f64, f64, f64, f64) {
    // No flow, no load: substitute harmless values (the law zeroes the result).
    let flowing = u2 >= NO_FLOW && up2 >= NO_FLOW * NO_FLOW;
    let u2 = if flowing { u2 } else { 1.0 };
    let up2 = if flowing { up2 } else { 1.0 };
    let u_p = up2.sqrt();
    let speed = u2.sqrt();
    let inv = 1.0 / (u_p * speed);
    (flowing, u2, u_p, speed, speed * inv, u_p * inv)
}

/// α_s by the edge that goes first, selected bitwise from both values (a branch-free blend: a
/// plain `if` here compiles to a per-lane choice of address, not a blend).
#[inline(always)]
fn leading_alpha(u_c: f64, sec: &LaneSection) -> f64 {
    let forward_mask = if u_c >= 0.0 { u64::MAX } else { 0 };
    f64::from_bits(
        (sec.alpha_fwd.to_bits() & forward_mask) | (sec.alpha_bwd.to_bits() & !forward_mask),
    )
}

/// The section law of [`lane_law`] with fused multiply–adds, the rigid model's adaptive kernel's
/// (`body_lanes`, `body_simd`): every `x y + z` of it one IEEE fused operation, the arctangent's
/// polynomial by Estrin's scheme ([`atan2_fused`]), and the factors that turn the lift curve's
/// value into `a` and `b` formed while the arctangent is worked out. Fewer operations and a
/// shorter chain of dependent ones (the flight waits on that chain at every stage of every
/// step); the same law to rounding. Hess's kernel keeps [`lane_law`], the bits its frozen numbers
/// were made with. In portable code `mul_add` is the same fused operation (in software where the
/// processor has none), so the portable build and the intrinsics give the same bits.
#[inline(always)]
pub(super) fn lane_law_fused(
    [ux, uy, uz]: [f64; 3],
    [n, c, s]: [[f64; 3]; 3],
    sec: LaneSection,
    rho: f64,
) -> (f64, f64) {
    let dot = |e: [f64; 3]| uz.mul_add(e[2], uy.mul_add(e[1], ux * e[0]));
    let u_n = dot(n);
    let u_c = dot(c);
    let u_s = dot(s);
    let u2 = uz.mul_add(uz, uy.mul_add(uy, ux * ux));
    let up2 = u_s.mul_add(u_s, u_c * u_c);
    let (flowing, u2, u_p, speed, inv_up, inv_speed) = speeds(u2, up2);
    let alpha_s = leading_alpha(u_c, &sec);
    let alpha = alpha_s.mul_add(u_c.abs() * inv_up, atan2_fused(-u_n, u_p));
    let inv_up2 = inv_up * inv_up;
    let (cos2, sin2) = (u_c * u_c * inv_up2, u_s * u_s * inv_up2);
    let q = rho * u2 * sec.area;
    let drag = q * sec.drag_c.mul_add(cos2, sec.drag_s * sin2);
    let lift = saw_branchless(alpha, sec.stall) * (PI * q * sec.k.mul_add(sin2, cos2));
    let a = lift * (speed * inv_up);
    let b = -lift.mul_add(u_n * inv_up * inv_speed, drag * inv_speed);
    (if flowing { a } else { 0.0 }, if flowing { b } else { 0.0 })
}

/// [`atan2_right_half`] with fused multiply–adds and its polynomial by Estrin's scheme (four
/// levels of dependent operations rather than ten): the same accuracy, other rounding.
#[inline(always)]
pub(super) fn atan2_fused(y: f64, x: f64) -> f64 {
    let (z, shifted, inverted) = atan_fold(y, x);
    let w = z * z;
    let c = &ATAN_POLY;
    let pair = |i: usize| w.mul_add(c[i + 1], c[i]);
    let w4 = w * w;
    let w8 = w4 * w4;
    let p03 = w4.mul_add(pair(2), pair(0));
    let p47 = w4.mul_add(pair(6), pair(4));
    let p8a = w4.mul_add(c[10], pair(8));
    let p = (w8 * w8).mul_add(p8a, w8.mul_add(p47, p03));
    atan_unfold(
        z.mul_add(p, if shifted { FRAC_PI_4 } else { 0.0 }),
        inverted,
        y,
    )
}
