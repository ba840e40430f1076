//! A thrower's scatter: the seeded draws around one throw (see the [module docs](super) for why
//! they are reproducible), the flights, the shares that come back and the landing spread; and
//! `forgiveness`, that share for one throw.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rayon::prelude::*;
use serde::Serialize;

use super::control::Control;
use super::error::BatchError;
use super::limits::{DEFAULT_SCATTER_THROWS, DEFAULT_SEED, DEFAULT_WITHIN_M, MAX_FLIGHTS};
use crate::input::Limits;
use crate::sim::{FlightSummary, SimError, Simulator};
use crate::throw::{Throw, ThrowParam};

/// A thrower's scatter: the standard deviation σ of each throw parameter, in its own unit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    /// σ per parameter, in [`ThrowParam::ALL`] order.
    pub sigma: [f64; ThrowParam::VARIED],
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
        Spread {
            sigma: [0.0; ThrowParam::VARIED],
        }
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
    pub fn apply(&self, base: &Throw, z: &[f64; ThrowParam::VARIED]) -> Throw {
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

/// The stream of draws of a seed: for each throw in turn, eight standard normal numbers (see the
/// module docs). Drawing them a chunk at a time gives the same numbers as drawing them all.
#[derive(Debug, Clone)]
pub struct Draws {
    rng: ChaCha8Rng,
}

impl Draws {
    /// The draws of `seed`, from the first throw.
    pub fn new(seed: u64) -> Draws {
        Draws {
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    /// Uniform in (0, 1): 53 random bits, centred in their interval, never 0.
    fn uniform(&mut self) -> f64 {
        ((self.rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }

    /// The next throw's eight numbers.
    pub fn next_throw(&mut self) -> [f64; ThrowParam::VARIED] {
        let mut z = [0.0; ThrowParam::VARIED];
        for pair in z.chunks_exact_mut(2) {
            let (u1, u2) = (self.uniform(), self.uniform());
            let r = (-2.0 * libm::log(u1)).sqrt();
            let a = 2.0 * std::f64::consts::PI * u2;
            pair[0] = r * libm::cos(a);
            pair[1] = r * libm::sin(a);
        }
        z
    }
}

/// `n` sets of eight standard normal numbers drawn from `seed` (see the module docs).
pub fn normal_draws(n: usize, seed: u64) -> Vec<[f64; ThrowParam::VARIED]> {
    let mut draws = Draws::new(seed);
    (0..n).map(|_| draws.next_throw()).collect()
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

/// Throws drawn and flown at a time by a scatter (and by a map cell's `forgiveness`): what a
/// batch holds in memory is a chunk's throws and flights (about 0.4 kB each), never the count's.
pub const SCATTER_CHUNK: usize = 4096;

/// The most throws a scatter may keep in memory all at once ([`fly_scatter`]: a figure or a JSON
/// report of every throw), about 100 MB. Counts beyond it are streamed ([`fly_scatter_chunks`]).
pub const MAX_KEPT_THROWS: usize = 250_000;

/// Flies the scatter `spec` around `base` a chunk of `chunk` throws at a time (drawn, flown in
/// parallel, handed to `each` in draw order with the index of the chunk's first throw, then
/// dropped), and returns its [`ScatterStats`]. Memory is bounded by the chunk, whatever the
/// count. `each` returning `false` stops the scatter with [`BatchError::Cancelled`].
pub fn fly_scatter_chunks(
    sim: &Simulator,
    base: &Throw,
    spec: &Forgiveness,
    control: &Control<'_>,
    chunk: usize,
    mut each: impl FnMut(usize, &[ScatterThrow]) -> bool,
) -> Result<ScatterStats, BatchError> {
    if spec.throws > MAX_FLIGHTS {
        return Err(BatchError::TooLarge {
            what: "throws",
            count: spec.throws,
            max: MAX_FLIGHTS,
        });
    }
    sim.check_command_work(
        spec.throws,
        &format!("--throws {}", spec.throws),
        "use fewer --throws",
    )
    .map_err(BatchError::Sim)?;
    let chunk = chunk.max(1);
    let cancelled = || BatchError::Cancelled {
        done: control.done(),
        total: spec.throws,
    };
    let mut draws = Draws::new(spec.seed);
    let mut tally = ScatterTally::new(spec.within_m);
    let mut first = 0;
    while first < spec.throws {
        if control.cancelled() {
            return Err(cancelled());
        }
        let n = chunk.min(spec.throws - first);
        let throws: Vec<Throw> = (0..n)
            .map(|_| spec.spread.apply(base, &draws.next_throw()))
            .collect();
        let flights = fly_all(sim, &throws, control).ok_or_else(cancelled)?;
        let flown: Vec<ScatterThrow> = throws
            .into_iter()
            .zip(flights)
            .map(|(throw, flight)| ScatterThrow { throw, flight })
            .collect();
        for t in &flown {
            tally.add(&t.flight);
        }
        if !each(first, &flown) {
            return Err(cancelled());
        }
        first += n;
    }
    Ok(tally.finish())
}

/// Flies the scatter `spec` around `base`, keeping every throw (at most [`MAX_KEPT_THROWS`]).
pub fn fly_scatter(
    sim: &Simulator,
    base: &Throw,
    spec: &Forgiveness,
    control: &Control<'_>,
) -> Result<Scatter, BatchError> {
    if spec.throws > MAX_KEPT_THROWS {
        return Err(BatchError::TooLarge {
            what: "throws kept in memory",
            count: spec.throws,
            max: MAX_KEPT_THROWS,
        });
    }
    let mut kept = Vec::with_capacity(spec.throws);
    fly_scatter_chunks(sim, base, spec, control, SCATTER_CHUNK, |_, chunk| {
        kept.extend_from_slice(chunk);
        true
    })?;
    Ok(Scatter {
        base: *base,
        spec: *spec,
        throws: kept,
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
        let mut tally = ScatterTally::new(self.spec.within_m);
        for t in &self.throws {
            tally.add(&t.flight);
        }
        tally.finish()
    }
}

/// Landing points kept to take the landing spread exactly in two passes (1 MB); beyond them the
/// spread is taken in one pass about the mean of the first ones (see [`ScatterTally`]).
const EXACT_SPREAD_POINTS: usize = 1 << 16;

/// The counts of a scatter, and its landing spread, taken one flight at a time in draw order,
/// in bounded memory. The mean landing point is the sequential sum of the points over their
/// number, whatever the count. The covariance is taken in two passes about that mean while there
/// are at most `EXACT_SPREAD_POINTS` landing points (as [`landing_spread`] does); beyond, as
/// sums of the offsets from a pivot, the mean of those first points, less the mean offset's
/// share (Σ(x−p)² − n·(x̄−p)²): with the pivot that near the mean, no precision worth a
/// millimetre is lost.
#[derive(Debug, Clone)]
pub struct ScatterTally {
    within_m: f64,
    throws: usize,
    comes_back: usize,
    within_2m: usize,
    within_5m: usize,
    within_10m: usize,
    fell_short: usize,
    failed: usize,
    landed: usize,
    sum_m: [f64; 2],
    points: Vec<[f64; 2]>,
    /// The pivot and the sums of offsets from it (x, y, xx, yy, xy), once the points overflow.
    pivot: Option<([f64; 2], [f64; 5])>,
}

impl ScatterTally {
    /// An empty tally; a catch within `within_m` comes back.
    pub fn new(within_m: f64) -> ScatterTally {
        ScatterTally {
            within_m,
            throws: 0,
            comes_back: 0,
            within_2m: 0,
            within_5m: 0,
            within_10m: 0,
            fell_short: 0,
            failed: 0,
            landed: 0,
            sum_m: [0.0; 2],
            points: Vec::new(),
            pivot: None,
        }
    }

    /// Counts the next flight.
    pub fn add(&mut self, f: &Result<FlightSummary, SimError>) {
        self.throws += 1;
        let s = match f {
            Ok(s) => s,
            Err(_) => {
                self.failed += 1;
                return;
            }
        };
        let count = |b: bool| usize::from(b);
        self.comes_back += count(s.outcome.caught_within(self.within_m));
        self.within_2m += count(s.outcome.caught_within(2.0));
        self.within_5m += count(s.outcome.caught_within(5.0));
        self.within_10m += count(s.landing_distance_m.is_some_and(|d| d <= 10.0));
        self.fell_short += count(matches!(s.outcome, crate::sim::Return::FellShort { .. }));
        if let Some(p) = s.landing_point_m {
            self.add_landing(p);
        }
    }

    /// Counts a landing point.
    fn add_landing(&mut self, p: [f64; 2]) {
        self.landed += 1;
        self.sum_m[0] += p[0];
        self.sum_m[1] += p[1];
        if self.pivot.is_none() && self.points.len() < EXACT_SPREAD_POINTS {
            self.points.push(p);
            return;
        }
        let (pivot, sums) = self.pivot.get_or_insert_with(|| {
            let n = self.points.len() as f64;
            let pivot = [
                self.points.iter().map(|q| q[0]).sum::<f64>() / n,
                self.points.iter().map(|q| q[1]).sum::<f64>() / n,
            ];
            let mut sums = [0.0; 5];
            for q in &self.points {
                add_offset(&mut sums, pivot, *q);
            }
            (pivot, sums)
        });
        add_offset(sums, *pivot, p);
        if !self.points.is_empty() {
            self.points = Vec::new();
        }
    }

    /// The counts and the landing spread.
    pub fn finish(&self) -> ScatterStats {
        let share = |count| Share {
            count,
            of: self.throws,
        };
        let landing = match self.pivot {
            None => landing_spread(&self.points),
            Some((_, [sx, sy, sxx, syy, sxy])) => {
                let n = self.landed as f64;
                let mean = [self.sum_m[0] / n, self.sum_m[1] / n];
                let (dx, dy) = (sx / n, sy / n);
                Some(spread_of(
                    self.landed,
                    mean,
                    [
                        (sxx - n * dx * dx) / (n - 1.0),
                        (syy - n * dy * dy) / (n - 1.0),
                        (sxy - n * dx * dy) / (n - 1.0),
                    ],
                ))
            }
        };
        ScatterStats {
            throws: self.throws,
            comes_back: share(self.comes_back),
            caught_within_2m: share(self.within_2m),
            caught_within_5m: share(self.within_5m),
            landed_within_10m: share(self.within_10m),
            fell_short: share(self.fell_short),
            failed: share(self.failed),
            landing,
        }
    }
}

fn add_offset(sums: &mut [f64; 5], pivot: [f64; 2], p: [f64; 2]) {
    let (dx, dy) = (p[0] - pivot[0], p[1] - pivot[1]);
    sums[0] += dx;
    sums[1] += dy;
    sums[2] += dx * dx;
    sums[3] += dy * dy;
    sums[4] += dx * dy;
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
    Some(spread_of(
        points.len(),
        [mx, my],
        [cxx / (n - 1.0), cyy / (n - 1.0), cxy / (n - 1.0)],
    ))
}

/// The landing spread of `landed` points with this mean and covariance (xx, yy, xy).
fn spread_of(landed: usize, mean_m: [f64; 2], [cxx, cyy, cxy]: [f64; 3]) -> LandingSpread {
    // Eigenvalues of the 2×2 covariance.
    let mean = 0.5 * (cxx + cyy);
    let diff = (0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy).sqrt();
    let (l1, l2) = (mean + diff, (mean - diff).max(0.0));
    let angle = 0.5 * libm::atan2(2.0 * cxy, cxx - cyy);
    LandingSpread {
        landed,
        mean_m,
        sigma_major_m: l1.sqrt(),
        sigma_minor_m: l2.sqrt(),
        major_axis_deg: angle.to_degrees(),
    }
}

/// The share of `forgiveness.throws` scattered throws around `throw` that come back: what
/// `simulate --scatter` and the terminal UI report as "comes back in P% of throws". Drawn and
/// flown a chunk at a time: memory is bounded whatever the count.
pub fn forgiveness(
    sim: &Simulator,
    throw: &Throw,
    forgiveness: &Forgiveness,
    control: &Control<'_>,
) -> Result<ScatterStats, BatchError> {
    fly_scatter_chunks(sim, throw, forgiveness, control, SCATTER_CHUNK, |_, _| true)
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
    fn the_one_pass_landing_spread_is_the_two_pass_one() {
        // Beyond EXACT_SPREAD_POINTS the tally switches to sums about a pivot: the ellipse must
        // be the two-pass one to far better than a millimetre (points spread over ±40 m about
        // a mean 30 m out, drifting so the pivot is not the final mean).
        let n = 3 * EXACT_SPREAD_POINTS + 17;
        let z = normal_draws(n, 7);
        let points: Vec<[f64; 2]> = z
            .iter()
            .enumerate()
            .map(|(i, z)| {
                [
                    30.0 + 10.0 * z[0] + 1e-5 * i as f64,
                    -5.0 + 4.0 * z[1] + 3.0 * z[0],
                ]
            })
            .collect();
        let mut tally = ScatterTally::new(5.0);
        for p in &points {
            tally.add_landing(*p);
        }
        assert!(tally.pivot.is_some() && tally.points.is_empty());
        let one = tally.finish().landing.unwrap();
        let two = landing_spread(&points).unwrap();
        assert_eq!(one.landed, n);
        assert_eq!(
            one.mean_m, two.mean_m,
            "the mean is the same sum, bit for bit"
        );
        for (a, b) in [
            (one.sigma_major_m, two.sigma_major_m),
            (one.sigma_minor_m, two.sigma_minor_m),
            (one.major_axis_deg, two.major_axis_deg),
        ] {
            assert!((a - b).abs() < 1e-9 * b.abs().max(1.0), "{a} against {b}");
        }
        // Below the switch, the tally is the two-pass spread bit for bit.
        let mut small = ScatterTally::new(5.0);
        for p in &points[..1000] {
            small.add_landing(*p);
        }
        assert_eq!(small.finish().landing, landing_spread(&points[..1000]));
    }

    #[test]
    fn draws_in_chunks_are_the_draws_at_once() {
        let all = normal_draws(100, 3);
        let mut d = Draws::new(3);
        let chunked: Vec<[f64; ThrowParam::VARIED]> = (0..100).map(|_| d.next_throw()).collect();
        assert_eq!(all, chunked);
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
