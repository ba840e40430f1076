//! The box a search moves in: the points it flies (a throw's free parameters, or a design
//! search's), the simulator each flies with, and scaling to and from the box.

use super::spec::{FreeParam, SolveSpec};
use crate::sim::{SimError, Simulator};
use crate::throw::Throw;

/// The throw written to a throw file and read back: what `--out` writes is what was flown.
fn as_filed(throw: &Throw) -> Throw {
    Throw::from_toml("solve", &throw.to_toml()).unwrap_or(*throw)
}

/// A simulator a point of the search flies with: the throw search's one, or a design
/// candidate's own.
pub(crate) enum SimRef<'a> {
    /// The search's one simulator.
    Borrowed(&'a Simulator),
    /// A candidate design's.
    Shared(std::sync::Arc<Simulator>),
}

impl std::ops::Deref for SimRef<'_> {
    type Target = Simulator;
    fn deref(&self) -> &Simulator {
        match self {
            SimRef::Borrowed(s) => s,
            SimRef::Shared(s) => s,
        }
    }
}

/// The box a search moves in: what each of its points flies.
pub(crate) trait Space: Sync {
    /// The simulator and the throw of the point `x` (scaled: each coordinate 0 to 1 over its
    /// bounds), or why that point cannot fly.
    fn at(&self, x: &[f64]) -> Result<(SimRef<'_>, Throw), SimError>;
    /// How far `x` is from the start, in natural steps (what a thrower or maker notices).
    fn change(&self, x: &[f64]) -> f64;
}

/// The throw's free parameters, flown with one simulator.
pub(super) struct ThrowSpace<'a> {
    pub(super) sim: &'a Simulator,
    pub(super) start: Throw,
    pub(super) spec: &'a SolveSpec,
}

impl ThrowSpace<'_> {
    fn throw_at(&self, x: &[f64]) -> Throw {
        throw_at(&self.start, &self.spec.free, x)
    }
}

/// The throw at the scaled point `x` of `free` (its first coordinates), as a throw file holds it.
pub(crate) fn throw_at(start: &Throw, free: &[FreeParam], x: &[f64]) -> Throw {
    let mut t = *start;
    for (f, &u) in free.iter().zip(x) {
        f.param
            .set(&mut t, f.lo + u.clamp(0.0, 1.0) * (f.hi - f.lo));
    }
    as_filed(&t)
}

impl Space for ThrowSpace<'_> {
    fn at(&self, x: &[f64]) -> Result<(SimRef<'_>, Throw), SimError> {
        Ok((SimRef::Borrowed(self.sim), self.throw_at(x)))
    }

    fn change(&self, x: &[f64]) -> f64 {
        change_steps(self.spec, &self.start, &self.throw_at(x))
    }
}

/// The change from the start a thrower notices, in natural steps (the angle to the wind the
/// short way round).
fn change_steps(spec: &SolveSpec, start: &Throw, t: &Throw) -> f64 {
    spec.free
        .iter()
        .map(|f| (f.param.change(start, t) / f.natural_step()).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// `v` scaled to 0 … 1 over `lo` … `hi` (0 for an empty interval), held inside.
pub(crate) fn scaled(lo: f64, hi: f64, v: f64) -> f64 {
    if hi > lo {
        ((v - lo) / (hi - lo)).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// A first step of `natural` over `lo` … `hi`, scaled (at most half the interval).
pub(crate) fn first_step(lo: f64, hi: f64, natural: f64) -> f64 {
    if hi > lo {
        (natural / (hi - lo)).min(0.5)
    } else {
        0.0
    }
}
