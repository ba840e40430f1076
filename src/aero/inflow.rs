//! The arm wake (PHYSICS.md section 11): Glauert's momentum inflow through the spin disc, with
//! Pitt & Peters's fore–aft gradient of a skewed wake. Everything here is in a frame whose third
//! axis is the spin axis ẑ (Hess's flight frame xyz, or the rigid model's body frame), so the
//! induced velocity is along (0, 0, 1).
//!
//! * [`momentum_speed_m_s`]: Glauert's speed v, the smallest root of
//!   `v = |T_n| / (2 ρ A √(V_p² + (a + v)²))`;
//! * [`skew_gradient`]: the wake skew χ and κ = (15π/32) tan(χ/2);
//! * [`Oncoming`]: the air the disc meets (u0_n, V_p, d̂), and [`Oncoming::induced`], the
//!   [`InducedFlow`] the loads take for a signed inflow ν;
//! * [`Oncoming::fixed_point_target`]: G(ν) of the thrust;
//! * [`solve_fixed_point`]: Hess's model's fixed point ν = G(ν) at a load refresh, bracketed and
//!   closed to [`INFLOW_TOLERANCE_M_S`] within [`MAX_INFLOW_EVALUATIONS`] load evaluations.
//!
//! The physics only: no state, no integration (the models couple it, `sim::hess` and
//! `sim::rigid`).

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Vector3;

/// How closely Hess's model solves the fixed point ν = G(ν) at each refresh (m/s).
pub const INFLOW_TOLERANCE_M_S: f64 = 1e-9;
/// The most load evaluations one refresh may take to bracket and close the fixed point.
pub const MAX_INFLOW_EVALUATIONS: usize = 100;
/// How closely Glauert's speed is solved (m/s).
pub const SPEED_TOLERANCE_M_S: f64 = 1e-12;
/// Pitt & Peters's steady first-harmonic coefficient, κ = (15π/32) tan(χ/2): 15π/32 edgewise.
pub const PITT_PETERS_COEFFICIENT: f64 = 15.0 * PI / 32.0;
/// Below this in-plane speed (m/s) the wake has no downstream direction (d̂ = 0).
const NO_IN_PLANE_M_S: f64 = 1e-9;

/// The extra velocity of every element relative to the air, along ẑ: `axial + gradient · r`
/// (m/s), with r the element's centre relative to the COM. Section 11's `ν (1 + κ (r·d̂)/R)`:
/// `axial = ν` and `gradient = (ν κ / R) d̂` (its ẑ component is zero).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InducedFlow {
    /// ν, the signed inflow at the centre (m/s).
    pub axial_m_s: f64,
    /// (ν κ / R) d̂, in-plane components x, y (1/s).
    pub gradient_per_s: [f64; 2],
}

impl InducedFlow {
    /// The extra velocity along ẑ at `r` (m/s).
    pub fn at(&self, r: &Vector3<f64>) -> f64 {
        self.axial_m_s + (self.gradient_per_s[0] * r.x + self.gradient_per_s[1] * r.y)
    }
}

/// `sign(x)` with sign(0) = 1, as section 11 takes it.
pub fn sign_of(x: f64) -> f64 {
    if x < 0.0 { -1.0 } else { 1.0 }
}

/// Glauert's induced speed v ≥ 0 for a thrust `thrust_n` on a disc of `disc_area_m2` in air of
/// density ρ, with in-plane oncoming speed `in_plane_m_s` (V_p) and the oncoming flow along the
/// induced direction `along_m_s` (a): the **smallest** root of
/// `v √(V_p² + (a + v)²) = |T_n| / (2 ρ A)`, to [`SPEED_TOLERANCE_M_S`].
///
/// `g(v) = v √(V_p² + (a + v)²)` starts at 0 and grows; where a < 0 and a² > 8 V_p² it has a
/// local maximum at `v1 = (−3a − √(a² − 8V_p²))/4` and a local minimum at
/// `v2 = (−3a + √(a² − 8V_p²))/4` (the zeros of g′, `2v² + 3av + a² + V_p² = 0`), so the smallest
/// root lies in [0, v1] when g(v1) reaches the target and in [v2, √(|T_n|/(2ρA)) + |a|] otherwise.
/// On that interval g increases, and a safeguarded Newton iteration (bisection when a step leaves
/// the bracket) finds the root, started from `guess` (clamped into the bracket). No thrust, or
/// no air, gives v = 0.
pub fn momentum_speed_m_s(
    thrust_n: f64,
    air_density_kg_m3: f64,
    disc_area_m2: f64,
    in_plane_m_s: f64,
    along_m_s: f64,
    guess_m_s: f64,
) -> f64 {
    let denominator = 2.0 * air_density_kg_m3 * disc_area_m2;
    if denominator.is_nan() || denominator <= 0.0 || thrust_n == 0.0 || !thrust_n.is_finite() {
        return 0.0;
    }
    let target = thrust_n.abs() / denominator;
    let (vp, a) = (in_plane_m_s, along_m_s);
    let g = |v: f64| v * (vp * vp + (a + v) * (a + v)).sqrt();
    let upper = target.sqrt() + a.abs();
    let discriminant = a * a - 8.0 * vp * vp;
    let (lo, hi) = if a < 0.0 && discriminant > 0.0 {
        let root = discriminant.sqrt();
        let v1 = (-3.0 * a - root) / 4.0;
        if g(v1) >= target {
            (0.0, v1)
        } else {
            ((-3.0 * a + root) / 4.0, upper)
        }
    } else {
        (0.0, upper)
    };
    increasing_root(
        |v| g(v) - target,
        lo,
        hi,
        guess_m_s,
        |v| {
            let s = (vp * vp + (a + v) * (a + v)).sqrt();
            if s > 0.0 { s + v * (a + v) / s } else { 0.0 }
        },
    )
}

/// The root of `f`, increasing on [lo, hi] with f(lo) ≤ 0 ≤ f(hi), by Newton's method kept
/// inside a shrinking bracket (bisection when a step would leave it or `df` gives no slope), to
/// [`SPEED_TOLERANCE_M_S`]; at most 200 iterations.
fn increasing_root(
    f: impl Fn(f64) -> f64,
    mut lo: f64,
    mut hi: f64,
    guess: f64,
    df: impl Fn(f64) -> f64,
) -> f64 {
    let mut x = if guess.is_finite() && guess > lo && guess < hi {
        guess
    } else {
        0.5 * (lo + hi)
    };
    for _ in 0..200 {
        let fx = f(x);
        if fx == 0.0 {
            return x;
        }
        if fx < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let slope = df(x);
        let newton = x - fx / slope;
        let next = if slope > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - x).abs() <= SPEED_TOLERANCE_M_S || hi - lo <= SPEED_TOLERANCE_M_S {
            return next;
        }
        x = next;
    }
    x
}

/// The wake's skew χ = atan2(V_p, a + v), limited to [0°, 90°], and Pitt & Peters's gradient
/// κ = (15π/32) tan(χ/2): 0 in hover, 15π/32 ≈ 1.47 edgewise.
pub fn skew_gradient(in_plane_m_s: f64, along_m_s: f64, speed_m_s: f64) -> (f64, f64) {
    let chi = in_plane_m_s
        .atan2(along_m_s + speed_m_s)
        .clamp(0.0, FRAC_PI_2);
    (chi, kappa_of(in_plane_m_s, along_m_s + speed_m_s))
}

/// κ = (15π/32) tan(χ/2) without trigonometry: with b = a + v and S = √(V_p² + b²),
/// `tan(χ/2) = sin χ/(1 + cos χ) = V_p/(S + b)` for b ≥ 0 (χ ≤ 90°); for b < 0, χ is limited to
/// 90° and tan(χ/2) = 1; no flow at all (V_p = b = 0) is hover, χ = 0.
fn kappa_of(in_plane_m_s: f64, b: f64) -> f64 {
    if b < 0.0 {
        return PITT_PETERS_COEFFICIENT;
    }
    let s = (in_plane_m_s * in_plane_m_s + b * b).sqrt();
    if s == 0.0 {
        0.0
    } else {
        PITT_PETERS_COEFFICIENT * (in_plane_m_s / (s + b))
    }
}

/// The air the disc meets: section 11's oncoming flow `u0 = V − W`, in components on a frame
/// whose third axis is ẑ, and the disc.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oncoming {
    /// u0_n = u0 · ẑ (m/s).
    pub normal_m_s: f64,
    /// V_p = |u0_p| (m/s).
    pub in_plane_m_s: f64,
    /// d̂ = −u0_p / V_p, the downstream direction in the plane (x, y); 0 when V_p < 1e-9 m/s.
    pub downstream: [f64; 2],
    /// R, the disc's radius (m).
    pub radius_m: f64,
    /// ρ (kg/m³).
    pub air_density_kg_m3: f64,
}

impl Oncoming {
    /// The oncoming flow `relative` (u0 = V − W, components on a frame with ẑ third) on a disc
    /// of radius `radius_m` in air of density ρ.
    pub fn new(relative: &Vector3<f64>, radius_m: f64, air_density_kg_m3: f64) -> Oncoming {
        let vp = (relative.x * relative.x + relative.y * relative.y).sqrt();
        let downstream = if vp < NO_IN_PLANE_M_S {
            [0.0, 0.0]
        } else {
            [-relative.x / vp, -relative.y / vp]
        };
        Oncoming {
            normal_m_s: relative.z,
            in_plane_m_s: vp,
            downstream,
            radius_m,
            air_density_kg_m3,
        }
    }

    /// A = π R² (m²).
    pub fn disc_area_m2(&self) -> f64 {
        PI * self.radius_m * self.radius_m
    }

    /// κ(ν): the gradient with v = |ν| and a = sign(ν) u0_n.
    pub fn kappa(&self, inflow_m_s: f64) -> f64 {
        let a = sign_of(inflow_m_s) * self.normal_m_s;
        kappa_of(self.in_plane_m_s, a + inflow_m_s.abs())
    }

    /// The element velocities' extra term for a signed inflow ν: `ν (1 + κ(ν) (r·d̂)/R) ẑ`.
    pub fn induced(&self, inflow_m_s: f64) -> InducedFlow {
        let k = inflow_m_s * self.kappa(inflow_m_s) / self.radius_m;
        InducedFlow {
            axial_m_s: inflow_m_s,
            gradient_per_s: [k * self.downstream[0], k * self.downstream[1]],
        }
    }

    /// G = sign(T_n) · v(T_n): the signed inflow a thrust `thrust_n` (along ẑ) drives, Glauert's
    /// speed with s = sign(T_n) and a = s·u0_n; `guess_m_s` starts its solver.
    pub fn fixed_point_target(&self, thrust_n: f64, guess_m_s: f64) -> f64 {
        let s = sign_of(thrust_n);
        s * momentum_speed_m_s(
            thrust_n,
            self.air_density_kg_m3,
            self.disc_area_m2(),
            self.in_plane_m_s,
            s * self.normal_m_s,
            guess_m_s.abs(),
        )
    }

    /// Pitt & Peters's apparent-mass lag of the rigid model: τ = (4/(3π)) R / V_T with
    /// V_T = max(0.1, √(V_p² + (a + |ν|)²)) m/s and a = sign(ν) u0_n (s).
    pub fn lag_s(&self, inflow_m_s: f64) -> f64 {
        let a = sign_of(inflow_m_s) * self.normal_m_s;
        let b = a + inflow_m_s.abs();
        let vt = (self.in_plane_m_s * self.in_plane_m_s + b * b)
            .sqrt()
            .max(0.1);
        4.0 / (3.0 * PI) * self.radius_m / vt
    }
}

/// The fixed point of one refresh: ν, the loads evaluated at it, and what it took.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedPoint<L> {
    /// ν (m/s), within [`INFLOW_TOLERANCE_M_S`] of the root of h(ν) = ν − G(ν).
    pub inflow_m_s: f64,
    /// The slope of h near the root (a secant), to start the next refresh.
    pub slope: f64,
    /// The loads evaluated at ν.
    pub loads: L,
    /// Load evaluations taken.
    pub evaluations: usize,
}

/// An evaluated point of h(ν) = ν − G(ν), with its loads.
#[derive(Clone, Copy)]
struct Point<L> {
    x: f64,
    h: f64,
    loads: L,
}

/// Solves ν = G(ν) (PHYSICS.md section 11, Hess's coupling). `target(ν)` evaluates the loads with
/// ν and κ(ν) and returns G(ν) and the loads. `h(ν) = ν − G(ν)` increases with ν in ordinary
/// flight, so the root is bracketed by stepping out from `start` (the previous refresh's ν) —
/// Newton's step with `slope_hint` (the previous refresh's slope of h; 1 when it has none), then
/// secant steps, doubling when the secant points the wrong way — each step carried half the
/// tolerance past its estimate, so that a good estimate brackets at once. The bracket is then
/// closed by secant steps kept at least half the tolerance inside it, with bisection whenever a
/// step would leave it and after every three secant steps that did not close it. It is closed when its ends are within
/// [`INFLOW_TOLERANCE_M_S`]: the root lies between them, so either end is within the tolerance
/// of it, and the end where |h| is smaller is returned with its loads (no extra evaluation).
///
/// Returns the evaluations spent when the root is neither bracketed nor closed within
/// [`MAX_INFLOW_EVALUATIONS`], or h is not finite.
pub fn solve_fixed_point<L: Copy>(
    start: f64,
    slope_hint: f64,
    mut target: impl FnMut(f64) -> (f64, L),
) -> Result<FixedPoint<L>, usize> {
    let tol = INFLOW_TOLERANCE_M_S;
    let mut evaluations = 0;
    let mut eval = |x: f64, evaluations: &mut usize| {
        *evaluations += 1;
        let (g, loads) = target(x);
        Point { x, h: x - g, loads }
    };
    let mut current = eval(start, &mut evaluations);
    let done = |p: &Point<L>, slope: f64, evaluations: usize| FixedPoint {
        inflow_m_s: p.x,
        slope,
        loads: p.loads,
        evaluations,
    };
    let hint = if slope_hint.is_finite() && slope_hint > 1e-6 {
        slope_hint
    } else {
        1.0
    };
    if current.h == 0.0 {
        return Ok(done(&current, hint, 1));
    }
    let mut previous: Option<Point<L>> = None;
    let (mut below, mut above): (Option<Point<L>>, Option<Point<L>>) = (None, None);
    let file = |p: Point<L>, below: &mut Option<Point<L>>, above: &mut Option<Point<L>>| {
        if p.h < 0.0 {
            *below = Some(p);
        } else {
            *above = Some(p);
        }
    };
    file(current, &mut below, &mut above);
    let mut step: f64 = 0.0;
    // Secant steps in a row inside the bracket; the fourth is a bisection.
    let mut streak = 0;
    loop {
        if !current.h.is_finite() || evaluations >= MAX_INFLOW_EVALUATIONS {
            return Err(evaluations);
        }
        let secant = previous.and_then(|p| {
            let s = (current.h - p.h) / (current.x - p.x);
            (s.is_finite() && s > 0.0).then_some(s)
        });
        let next = match (below, above) {
            (Some(b), Some(a)) => {
                let (lo, hi) = (b.x.min(a.x), b.x.max(a.x));
                let width = hi - lo;
                if width <= tol {
                    let best = if b.h.abs() <= a.h.abs() { b } else { a };
                    let slope = (a.h - b.h) / (a.x - b.x);
                    let slope = if slope.is_finite() && slope > 0.0 {
                        slope
                    } else {
                        hint
                    };
                    return Ok(done(&best, slope, evaluations));
                }
                let inside = |x: f64| x > lo && x < hi;
                let falsi = b.x - b.h * (a.x - b.x) / (a.h - b.h);
                let trusted = streak < 3;
                let candidate = match secant.map(|s| current.x - current.h / s) {
                    Some(x) if inside(x) && trusted => x,
                    _ if inside(falsi) && trusted => falsi,
                    _ => 0.5 * (lo + hi),
                };
                streak = if trusted { streak + 1 } else { 0 };
                let margin = 0.5 * tol;
                candidate.clamp(lo + margin, hi - margin)
            }
            _ => {
                // Not bracketed yet: step out towards the root (h increases, so against h's sign).
                let towards = -current.h.signum();
                let estimate = match (previous, secant) {
                    (None, _) => -current.h / hint,
                    (Some(_), Some(s)) => -current.h / s,
                    // The secant points back: double the last step.
                    (Some(_), None) => 2.0 * step.abs() * towards,
                };
                step = estimate + towards * 0.5 * tol;
                current.x + step
            }
        };
        previous = Some(current);
        current = eval(next, &mut evaluations);
        file(current, &mut below, &mut above);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_fixed_point_closes_within_the_tolerance() {
        // G(ν) = 0.3 − 2ν (slope −2, like hex6's): h = 3ν − 0.3, root 0.1.
        for start in [0.0, 0.1, -5.0, 7.0] {
            let fp = solve_fixed_point(start, 1.0, |x| (0.3 - 2.0 * x, ())).unwrap();
            assert!(
                (fp.inflow_m_s - 0.1).abs() <= INFLOW_TOLERANCE_M_S,
                "{fp:?}"
            );
            assert!(fp.evaluations <= 6, "{fp:?}");
        }
    }

    /// No root: h(ν) = ν − G(ν) = −1 everywhere (G(ν) = ν + 1). The secant is flat, so the steps
    /// double outwards and the search gives up at the bound; the flight then stops with
    /// `StopReason::InflowUnsolved` rather than flying on with an unsolved wake.
    #[test]
    fn without_a_root_the_search_stops_at_its_bound() {
        let result = solve_fixed_point(0.0, 1.0, |x| (x + 1.0, ()));
        assert_eq!(result.unwrap_err(), MAX_INFLOW_EVALUATIONS);
    }

    /// A G that is not a number ends the search at once: no step is taken from NaN.
    #[test]
    fn a_load_that_is_not_a_number_ends_the_search_at_once() {
        let result = solve_fixed_point(0.2, 1.0, |_| (f64::NAN, ()));
        assert_eq!(result.unwrap_err(), 1);
    }

    /// A jump of G across the root (as hex6's smallest Glauert root disappearing at 2.9 s): h
    /// goes from −1 to +1 at ν = 0.05 without passing through 0. The bracket still closes on the
    /// jump to the tolerance, which is what the text's "closed when its ends are within the
    /// tolerance" asks; the end with the smaller |h| is returned.
    #[test]
    fn a_jump_across_the_root_is_bracketed_to_the_tolerance() {
        let g = |x: f64| {
            if x < 0.05 {
                (x + 1.0, ())
            } else {
                (x - 1.0, ())
            }
        };
        for start in [0.0, 0.3, -2.0] {
            let fp = solve_fixed_point(start, 1.0, g).unwrap();
            assert!(
                (fp.inflow_m_s - 0.05).abs() <= INFLOW_TOLERANCE_M_S,
                "{start}: {fp:?}"
            );
        }
    }
}
