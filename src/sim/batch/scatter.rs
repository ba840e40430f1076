//! A thrower's scatter: the seeded draws around one throw (see the [module docs](super) for why
//! they are reproducible), the flights, the shares that come back and the landing spread; and
//! `forgiveness`, that share for one throw.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rayon::prelude::*;
use serde::Serialize;

use super::{
    BatchError, Control, DEFAULT_SCATTER_THROWS, DEFAULT_SEED, DEFAULT_WITHIN_M, MAX_FLIGHTS,
};
use crate::input::Limits;
use crate::sim::{FlightSummary, SimError, Simulator};
use crate::throw::{Throw, ThrowParam};

/// A thrower's scatter: the standard deviation σ of each throw parameter, in its own unit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    /// σ per parameter, in [`ThrowParam::ALL`] order.
    pub sigma: [f64; 8],
}

impl Default for Spread {
    /// A club thrower's scatter, the registry's `scatter_sigma`: spin ±1 Hz, speed ±0.5 m/s,
    /// layover ±3°, aim ±2°, angle to the wind ±5°, wind ±0.3 m/s; release height and incidence
    /// exact.
    fn default() -> Spread {
        Spread {
            sigma: ThrowParam::ALL.map(|p| p.info().scatter_sigma),
        }
    }
}

impl Spread {
    /// No scatter at all.
    pub fn zero() -> Spread {
        Spread { sigma: [0.0; 8] }
    }

    /// Where `p`'s σ is kept: its place in [`ThrowParam::ALL`] (stand-up is the layover's);
    /// `None` for the release phase, which does not scatter.
    fn index(p: ThrowParam) -> Option<usize> {
        ThrowParam::ALL.iter().position(|q| *q == p.quantity())
    }

    /// σ of `p` (0 for one that does not scatter).
    pub fn get(&self, p: ThrowParam) -> f64 {
        Self::index(p).map_or(0.0, |i| self.sigma[i])
    }

    /// Sets σ of `p` (one of [`ThrowParam::ALL`]; ignored for any other).
    pub fn set(&mut self, p: ThrowParam, sigma: f64) {
        if let Some(i) = Self::index(p) {
            self.sigma[i] = sigma;
        }
    }

    /// The allowed σ of `p`: from 0 to half the parameter's range.
    pub fn limits(p: ThrowParam) -> Limits {
        let l = p.limits();
        Limits::closed(0.0, (l.max - l.min) / 2.0)
    }

    /// `base` moved by `z` standard deviations (one standard normal number per parameter),
    /// brought back inside the limits.
    pub fn apply(&self, base: &Throw, z: &[f64; 8]) -> Throw {
        let mut t = *base;
        for (i, p) in ThrowParam::ALL.into_iter().enumerate() {
            if self.sigma[i] == 0.0 {
                continue;
            }
            let v = p.get(base) + self.sigma[i] * z[i];
            p.set(&mut t, inside(p, v));
        }
        t
    }

    /// Whether nothing scatters.
    pub fn is_zero(&self) -> bool {
        self.sigma.iter().all(|s| *s == 0.0)
    }
}

/// `v` brought inside `p`'s limits: the angle to the wind wraps round, the others are clamped
/// (an open end is replaced by a value just inside it).
fn inside(p: ThrowParam, v: f64) -> f64 {
    let l = p.limits();
    if l.contains(v) {
        return v;
    }
    if p == ThrowParam::WindAngle {
        let w = (v + 180.0).rem_euclid(360.0) - 180.0;
        return if l.contains(w) { w } else { l.min };
    }
    let span = l.max - l.min;
    if v <= l.min {
        if l.min_open {
            l.min + 1e-6 * span
        } else {
            l.min
        }
    } else if l.max_open {
        l.max - 1e-6 * span
    } else {
        l.max
    }
}

/// `n` sets of eight standard normal numbers drawn from `seed` (see the module docs).
pub fn normal_draws(n: usize, seed: u64) -> Vec<[f64; 8]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // Uniform in (0, 1): 53 random bits, centred in their interval, never 0.
    let mut uniform = move || ((rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64);
    (0..n)
        .map(|_| {
            let mut z = [0.0; 8];
            for pair in z.chunks_exact_mut(2) {
                let (u1, u2) = (uniform(), uniform());
                let r = (-2.0 * libm::log(u1)).sqrt();
                let a = 2.0 * std::f64::consts::PI * u2;
                pair[0] = r * libm::cos(a);
                pair[1] = r * libm::sin(a);
            }
            z
        })
        .collect()
}

/// How a scatter is drawn and judged.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Forgiveness {
    /// The thrower's scatter.
    pub spread: Spread,
    /// Throws drawn.
    pub throws: usize,
    /// Seed of the draws.
    pub seed: u64,
    /// A catch within this distance (m) comes back.
    pub within_m: f64,
}

impl Default for Forgiveness {
    /// The default spread, 1000 throws, seed 1, within 5 m.
    fn default() -> Forgiveness {
        Forgiveness {
            spread: Spread::default(),
            throws: DEFAULT_SCATTER_THROWS,
            seed: DEFAULT_SEED,
            within_m: DEFAULT_WITHIN_M,
        }
    }
}

impl Forgiveness {
    /// The throws of this scatter around `base`.
    pub fn throws_around(&self, base: &Throw) -> Vec<Throw> {
        normal_draws(self.throws, self.seed)
            .iter()
            .map(|z| self.spread.apply(base, z))
            .collect()
    }
}

/// Whether a flight comes back: caught within `within_m`.
pub fn comes_back(flight: &Result<FlightSummary, SimError>, within_m: f64) -> bool {
    flight
        .as_ref()
        .is_ok_and(|s| s.outcome.caught_within(within_m))
}

/// One throw of a scatter and its flight.
#[derive(Debug, Clone, PartialEq)]
pub struct ScatterThrow {
    /// The throw.
    pub throw: Throw,
    /// Its flight, or why it failed.
    pub flight: Result<FlightSummary, SimError>,
}

/// A scatter of throws around one throw.
#[derive(Debug, Clone, PartialEq)]
pub struct Scatter {
    /// The throw scattered around.
    pub base: Throw,
    /// How it was drawn.
    pub spec: Forgiveness,
    /// Every throw, in draw order.
    pub throws: Vec<ScatterThrow>,
}

/// Flies the scatter `spec` around `base`.
pub fn fly_scatter(
    sim: &Simulator,
    base: &Throw,
    spec: &Forgiveness,
    control: &Control<'_>,
) -> Result<Scatter, BatchError> {
    if spec.throws > MAX_FLIGHTS {
        return Err(BatchError::TooLarge {
            what: "throws",
            count: spec.throws,
            max: MAX_FLIGHTS,
        });
    }
    let throws = spec.throws_around(base);
    let total = throws.len();
    let flights = fly_all(sim, &throws, control).ok_or(BatchError::Cancelled {
        done: control.done(),
        total,
    })?;
    Ok(Scatter {
        base: *base,
        spec: *spec,
        throws: throws
            .into_iter()
            .zip(flights)
            .map(|(throw, flight)| ScatterThrow { throw, flight })
            .collect(),
    })
}

/// Flies `throws` in parallel, in order; `None` if cancelled.
pub(super) fn fly_all(
    sim: &Simulator,
    throws: &[Throw],
    control: &Control<'_>,
) -> Option<Vec<Result<FlightSummary, SimError>>> {
    throws
        .par_iter()
        .map(|t| {
            if control.cancelled() {
                return None;
            }
            let r = sim.fly_summary(t);
            control.tick();
            Some(r)
        })
        .collect()
}

/// A share of throws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Share {
    /// How many.
    pub count: usize,
    /// Out of.
    pub of: usize,
}

impl Share {
    /// The share in percent (0 when there were none).
    pub fn percent(&self) -> f64 {
        if self.of == 0 {
            0.0
        } else {
            100.0 * self.count as f64 / self.of as f64
        }
    }
}

/// The landing spread: mean point and the 1-σ ellipse of the landing points (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LandingSpread {
    /// Flights that came down.
    pub landed: usize,
    /// Mean landing point (X, Y).
    pub mean_m: [f64; 2],
    /// Standard deviation along the ellipse's major axis (m).
    pub sigma_major_m: f64,
    /// Standard deviation along its minor axis (m).
    pub sigma_minor_m: f64,
    /// Direction of the major axis, degrees counter-clockwise from +X.
    pub major_axis_deg: f64,
}

/// What a scatter says.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScatterStats {
    /// Throws flown.
    pub throws: usize,
    /// Caught within [`Forgiveness::within_m`]: "comes back".
    pub comes_back: Share,
    /// Caught within 2 m.
    pub caught_within_2m: Share,
    /// Caught within 5 m.
    pub caught_within_5m: Share,
    /// Came down inside the 10 m circle.
    pub landed_within_10m: Share,
    /// Fell short of the minimum range.
    pub fell_short: Share,
    /// Flights that failed (diverged).
    pub failed: Share,
    /// The landing spread, when at least two came down.
    pub landing: Option<LandingSpread>,
}

impl Scatter {
    /// The counts and the landing spread (taken in draw order: the same whatever the threads).
    pub fn stats(&self) -> ScatterStats {
        let n = self.throws.len();
        let count = |f: &dyn Fn(&Result<FlightSummary, SimError>) -> bool| Share {
            count: self.throws.iter().filter(|t| f(&t.flight)).count(),
            of: n,
        };
        let points: Vec<[f64; 2]> = self
            .throws
            .iter()
            .filter_map(|t| t.flight.as_ref().ok().and_then(|s| s.landing_point_m))
            .collect();
        ScatterStats {
            throws: n,
            comes_back: count(&|f| comes_back(f, self.spec.within_m)),
            caught_within_2m: count(&|f| comes_back(f, 2.0)),
            caught_within_5m: count(&|f| comes_back(f, 5.0)),
            landed_within_10m: count(&|f| {
                f.as_ref()
                    .is_ok_and(|s| s.landing_distance_m.is_some_and(|d| d <= 10.0))
            }),
            fell_short: count(&|f| {
                f.as_ref()
                    .is_ok_and(|s| matches!(s.outcome, crate::sim::Return::FellShort { .. }))
            }),
            failed: count(&|f| f.is_err()),
            landing: landing_spread(&points),
        }
    }
}

/// Mean and 1-σ ellipse of `points` (sequential sums, in order); `None` below two points.
pub fn landing_spread(points: &[[f64; 2]]) -> Option<LandingSpread> {
    if points.len() < 2 {
        return None;
    }
    let n = points.len() as f64;
    let (mut sx, mut sy) = (0.0, 0.0);
    for p in points {
        sx += p[0];
        sy += p[1];
    }
    let (mx, my) = (sx / n, sy / n);
    let (mut cxx, mut cyy, mut cxy) = (0.0, 0.0, 0.0);
    for p in points {
        let (dx, dy) = (p[0] - mx, p[1] - my);
        cxx += dx * dx;
        cyy += dy * dy;
        cxy += dx * dy;
    }
    let (cxx, cyy, cxy) = (cxx / (n - 1.0), cyy / (n - 1.0), cxy / (n - 1.0));
    // Eigenvalues of the 2×2 covariance.
    let mean = 0.5 * (cxx + cyy);
    let diff = (0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy).sqrt();
    let (l1, l2) = (mean + diff, (mean - diff).max(0.0));
    let angle = 0.5 * libm::atan2(2.0 * cxy, cxx - cyy);
    Some(LandingSpread {
        landed: points.len(),
        mean_m: [mx, my],
        sigma_major_m: l1.sqrt(),
        sigma_minor_m: l2.sqrt(),
        major_axis_deg: angle.to_degrees(),
    })
}

/// The share of `forgiveness.throws` scattered throws around `throw` that come back: what
/// `simulate --scatter` and the terminal UI report as "comes back in P% of throws".
pub fn forgiveness(
    sim: &Simulator,
    throw: &Throw,
    forgiveness: &Forgiveness,
    control: &Control<'_>,
) -> Result<ScatterStats, BatchError> {
    Ok(fly_scatter(sim, throw, forgiveness, control)?.stats())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_are_standard_normal_and_seeded() {
        let z = normal_draws(4000, 7);
        assert_eq!(z, normal_draws(4000, 7));
        assert_ne!(z, normal_draws(4000, 8));
        let all: Vec<f64> = z.iter().flatten().copied().collect();
        let n = all.len() as f64;
        let mean = all.iter().sum::<f64>() / n;
        let var = all.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
        // 32000 draws: the mean within 4 standard errors of 0, the variance within 5% of 1.
        assert!(mean.abs() < 4.0 / n.sqrt(), "mean {mean}");
        assert!((var - 1.0).abs() < 0.05, "variance {var}");
    }

    #[test]
    fn drawn_values_stay_inside_the_limits() {
        assert_eq!(inside(ThrowParam::WindAngle, 185.0), -175.0);
        assert_eq!(inside(ThrowParam::Wind, -0.2), 0.0);
        assert!(
            ThrowParam::Spin
                .limits()
                .contains(inside(ThrowParam::Spin, 0.5))
        );
        assert_eq!(inside(ThrowParam::Layover, 95.0), 90.0);
    }

    #[test]
    fn the_landing_ellipse_follows_the_points() {
        // Points along a line at 45°: the major axis along it, no minor spread.
        let pts: Vec<[f64; 2]> = (0..11).map(|i| [i as f64, i as f64]).collect();
        let s = landing_spread(&pts).unwrap();
        assert_eq!(s.mean_m, [5.0, 5.0]);
        assert!(
            (s.major_axis_deg - 45.0).abs() < 1e-9,
            "{}",
            s.major_axis_deg
        );
        assert!(s.sigma_minor_m < 1e-6);
        let var = (0..11).map(|i| 2.0 * (i as f64 - 5.0).powi(2)).sum::<f64>() / 10.0;
        assert!((s.sigma_major_m - var.sqrt()).abs() < 1e-12);
    }
}
