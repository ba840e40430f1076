//! `solve` over the design: tuning and shape values (`dingle.twist`, `elbow`, `lift.length`,
//! `weight1.mass`) searched, with any of the throw's parameters, so that the given throw comes
//! back — "which twist makes my boomerang come back at my 18 Hz, 14 m/s throw?".
//!
//! **What is flown.** Each candidate is the design as its file holds it: the values set
//! ([`Design::adjusted`]: a shape value cuts the arms again), the design written as a design
//! file ([`Design::to_design_file`], which keeps the plan form) and read back. So the file the
//! search writes flies exactly what the search flew, bit for bit. A candidate the design refuses
//! (arms overlapping at the hub, an outline crossing itself, impossible mass properties) or
//! that cannot fly scores as a failed flight. Candidates are cut and built once each (a point
//! that moves only the throw reuses its design's simulator).
//!
//! **Search.** [`super::solve`]'s: rounds of a Halton cover of the box and Nelder–Mead from its
//! best distinct points, over the throw's free parameters first and then the design's, each
//! scaled to its bounds; goal and scores as there. A candidate that cannot be made is a point like
//! any other (the start included); only if none the search tries can fly is that an error. The start is the design as given (the tuning values at 0, the shape values the file's);
//! design values are taken to a ten-thousandth of their unit.

use std::sync::atomic::{AtomicBool, AtomicUsize};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use super::solve::{
    self, FreeParam, SimRef, Solution, SolveError, SolveSpec, Space, first_step, scaled,
};
use crate::design::{Adjustments, Design, Param};
use crate::sim::{SimConfig, SimError, Simulator};
use crate::throw::Throw;

/// A design value the search may change, and its interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignFree {
    /// The parameter (a tuning or shape value).
    pub param: Param,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

impl DesignFree {
    /// Free over the parameter's whole range (open ends moved in by a hair).
    pub fn full_range(param: Param) -> DesignFree {
        let (lo, hi) = param.limits().searchable();
        DesignFree { param, lo, hi }
    }

    /// Free over `lo..=hi`, checked against the parameter's range.
    pub fn bounded(param: Param, lo: f64, hi: f64, design: &Design) -> Result<DesignFree, String> {
        let name = param.name(design);
        if lo > hi {
            return Err(format!(
                "bound {name}={lo}:{hi}: the low end must not exceed the high end"
            ));
        }
        let limits = param.limits();
        for v in [lo, hi] {
            if !limits.contains(v) {
                return Err(format!(
                    "bound {name}={lo}:{hi}: {v} is outside {name}'s allowed range ({})",
                    limits.describe(param.unit())
                ));
            }
        }
        Ok(DesignFree { param, lo, hi })
    }
}

/// What a design search found.
#[derive(Debug, Clone)]
pub struct DesignSolution {
    /// The search's answer: the throw and its flight are the written file's.
    pub solution: Solution,
    /// The tuned design as its file reads (its sample throw the found throw).
    pub design: Design,
    /// The tuned design file's text.
    pub text: String,
    /// Each free design value: the parameter, its value at the start and found.
    pub values: Vec<(Param, f64, f64)>,
}

/// A simulator of one candidate design, or why there is none.
type Built = Result<Arc<Simulator>, SimError>;

struct DesignSpace<'a> {
    design: &'a Design,
    /// The tuned design's name and description.
    name: String,
    description: String,
    start: Throw,
    config: &'a SimConfig,
    spec: &'a SolveSpec,
    free: &'a [DesignFree],
    /// The values at the start.
    from: Vec<f64>,
    /// Candidates built: the design values' bits and the simulator.
    built: Mutex<Vec<(Vec<u64>, Built)>>,
}

/// How many candidate designs are kept built.
const KEPT: usize = 16;

fn body_error(design: &Design, e: impl std::fmt::Display) -> SimError {
    SimError::Body {
        design: design.name.clone(),
        reason: e.to_string(),
    }
}

impl DesignSpace<'_> {
    /// The design values at `x`, to a ten-thousandth of their unit (what a file holds plainly;
    /// far finer than a maker bends or cuts), inside their bounds.
    fn values(&self, x: &[f64]) -> Vec<f64> {
        self.free
            .iter()
            .zip(&x[self.spec.free.len()..])
            .map(|(f, &u)| {
                let v = f.lo + u.clamp(0.0, 1.0) * (f.hi - f.lo);
                ((v * 1e4).round() / 1e4).clamp(f.lo, f.hi)
            })
            .collect()
    }

    /// The design with `values` set, as its file reads, with `throw` as its sample throw: the
    /// design read back and the file's text.
    fn filed(&self, values: &[f64], throw: &Throw) -> Result<(Design, String), SimError> {
        let mut tuning = Adjustments::none(self.design.arms.len());
        let mut t = *throw;
        for (f, &v) in self.free.iter().zip(values) {
            f.param.set(self.design, &mut t, &mut tuning, v);
        }
        let mut tuned = self
            .design
            .adjusted(&tuning)
            .map_err(|e| body_error(self.design, e))?;
        tuned.throw = Some(*throw);
        tuned.name = self.name.clone();
        tuned.description = self.description.clone();
        let text = tuned.to_design_file();
        let back = Design::from_toml(&format!("{} (tuned)", self.design.name), &text)
            .map_err(|e| body_error(self.design, e))?;
        Ok((back, text))
    }

    fn simulator(&self, values: &[f64], throw: &Throw) -> Built {
        let key: Vec<u64> = values.iter().map(|v| v.to_bits()).collect();
        if let Ok(built) = self.built.lock()
            && let Some((_, b)) = built.iter().find(|(k, _)| *k == key)
        {
            return b.clone();
        }
        let b = self
            .filed(values, throw)
            .and_then(|(d, _)| Simulator::new(&d.boomerang(), self.config))
            .map(Arc::new);
        if let Ok(mut built) = self.built.lock() {
            if built.len() >= KEPT {
                let _evicted = built.remove(0);
            }
            built.push((key, b.clone()));
        }
        b
    }
}

impl Space for DesignSpace<'_> {
    fn at(&self, x: &[f64]) -> Result<(SimRef<'_>, Throw), SimError> {
        let throw = solve::throw_at(&self.start, &self.spec.free, x);
        let sim = self.simulator(&self.values(x), &throw)?;
        Ok((SimRef::Shared(sim), throw))
    }

    fn change(&self, x: &[f64]) -> f64 {
        let throw = solve::throw_at(&self.start, &self.spec.free, x);
        let thrown: f64 = self
            .spec
            .free
            .iter()
            .map(|f| (f.param.change(&self.start, &throw) / f.natural_step()).powi(2))
            .sum();
        let made: f64 = self
            .free
            .iter()
            .zip(self.values(x))
            .zip(&self.from)
            .map(|((f, v), v0)| ((v - v0) / f.param.search_step()).powi(2))
            .sum();
        (thrown + made).sqrt()
    }
}

/// Searches `free` (the design's values) and `spec.free` (the throw's, may be empty) of
/// `design` thrown from `start`, for `spec.goal`; `flights` counts the flights flown, and
/// `cancel` stops the search with the best found so far.
pub fn solve_design(
    design: &Design,
    start: &Throw,
    config: &SimConfig,
    free: &[DesignFree],
    spec: &SolveSpec,
    flights: &AtomicUsize,
    cancel: Option<&AtomicBool>,
) -> Result<DesignSolution, SolveError> {
    let began = Instant::now();
    if free.is_empty() && spec.free.is_empty() {
        return Err(SolveError::NothingFree);
    }
    let tuning = Adjustments::none(design.arms.len());
    let from: Vec<f64> = free
        .iter()
        .map(|f| f.param.get(design, start, &tuning))
        .collect();
    let names: Vec<String> = free.iter().map(|f| f.param.name(design)).collect();
    let space = DesignSpace {
        design,
        name: format!("{}-tuned", design.name.trim_end_matches("-tuned")),
        description: format!(
            "{} (tuned by boomsim solve, free: {})",
            design.description,
            names.join(", ")
        ),
        start: *start,
        config,
        spec,
        free,
        from: from.clone(),
        built: Mutex::new(Vec::new()),
    };
    let mut x0: Vec<f64> = spec
        .free
        .iter()
        .map(|f| scaled(f.lo, f.hi, f.param.get(start)))
        .collect();
    x0.extend(free.iter().zip(&from).map(|(f, &v)| scaled(f.lo, f.hi, v)));
    let mut steps: Vec<f64> = spec
        .free
        .iter()
        .map(|f: &FreeParam| first_step(f.lo, f.hi, f.natural_step()))
        .collect();
    steps.extend(
        free.iter()
            .map(|f| first_step(f.lo, f.hi, f.param.search_step())),
    );
    let (mut solution, x) =
        solve::run_search(&space, start, spec, x0, &steps, flights, cancel, began)?;
    // The found design's file, its sample throw the found throw, read back and flown: what
    // `simulate --design FILE` flies.
    let values = space.values(&x);
    let (_, text) = space
        .filed(&values, &solution.throw)
        .map_err(SolveError::Refly)?;
    let filed = Design::from_toml("the tuned design", &text)
        .map_err(|e| SolveError::Refly(body_error(design, e)))?;
    let throw = filed.throw.unwrap_or(solution.throw);
    solution.summary = Simulator::new(&filed.boomerang(), config)
        .and_then(|s| s.fly_summary(&throw))
        .map_err(SolveError::Refly)?;
    solution.throw = throw;
    Ok(DesignSolution {
        solution,
        design: filed,
        text,
        values: free
            .iter()
            .zip(from)
            .zip(values)
            .map(|((f, a), b)| (f.param, a, b))
            .collect(),
    })
}
