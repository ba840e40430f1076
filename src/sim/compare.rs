//! Two flights of one throw side by side — Hess's model and the rigid body — and how far their
//! paths part: the largest separation and when, and when they first part by a given distance.

use serde::Serialize;

use super::{Flight, Model, SimConfig, SimError, Simulator, Throw};
use crate::design::Boomerang;

/// The separation at which two paths count as parted (m).
pub const PARTED_M: f64 = 1.0;

/// How far two flights' paths part.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Separation {
    /// The largest distance between the two COM positions at one time (m).
    pub max_m: f64,
    /// When (s).
    pub max_t_s: f64,
    /// When they are first [`PARTED_M`] apart (s), if they ever are.
    pub first_parted_t_s: Option<f64>,
    /// The time both flights cover, from release to the earlier stop (s).
    pub compared_until_s: f64,
}

/// The COM position of `flight` at `t_s`, interpolated linearly between its samples (its last
/// position after the last sample).
pub fn position_at(flight: &Flight, t_s: f64) -> [f64; 3] {
    let s = &flight.samples;
    let i = s.partition_point(|x| x.t_s <= t_s);
    if i == 0 {
        return s[0].position_m;
    }
    if i >= s.len() {
        return s[s.len() - 1].position_m;
    }
    let (a, b) = (&s[i - 1], &s[i]);
    let f = if b.t_s > a.t_s {
        (t_s - a.t_s) / (b.t_s - a.t_s)
    } else {
        1.0
    };
    std::array::from_fn(|k| a.position_m[k] + f * (b.position_m[k] - a.position_m[k]))
}

/// The separation of `a` and `b`, measured at every sample time of either flight up to the
/// earlier stop, the other flight interpolated linearly between its samples.
pub fn separation(a: &Flight, b: &Flight) -> Separation {
    let end = |f: &Flight| f.samples.last().map_or(0.0, |s| s.t_s);
    let until = end(a).min(end(b));
    let mut times: Vec<f64> = a
        .samples
        .iter()
        .chain(&b.samples)
        .map(|s| s.t_s)
        .filter(|t| *t <= until)
        .collect();
    times.sort_by(f64::total_cmp);
    times.dedup();
    let mut out = Separation {
        max_m: 0.0,
        max_t_s: 0.0,
        first_parted_t_s: None,
        compared_until_s: until,
    };
    for t in times {
        let (p, q) = (position_at(a, t), position_at(b, t));
        let d = (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>().sqrt();
        if d > out.max_m {
            out.max_m = d;
            out.max_t_s = t;
        }
        if d >= PARTED_M && out.first_parted_t_s.is_none() {
            out.first_parted_t_s = Some(t);
        }
    }
    out
}

/// One throw flown with both models.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// Hess's settings.
    pub hess_config: SimConfig,
    /// Hess's flight.
    pub hess: Flight,
    /// The rigid model's settings.
    pub rigid_config: SimConfig,
    /// The rigid body's flight.
    pub rigid: Flight,
    /// How far the paths part.
    pub separation: Separation,
}

/// Flies `throw` with Hess's model under `hess_config` and with the rigid body under
/// `rigid_config` (whose `model` fields are set here), and measures how far the paths part.
pub fn compare(
    boomerang: &Boomerang,
    throw: &Throw,
    hess_config: &SimConfig,
    rigid_config: &SimConfig,
) -> Result<Comparison, SimError> {
    let hess_config = SimConfig {
        model: Model::Hess,
        ..*hess_config
    };
    let rigid_config = SimConfig {
        model: Model::Rigid,
        ..*rigid_config
    };
    let hess = Simulator::new(boomerang, &hess_config)?.fly(throw)?;
    let rigid = Simulator::new(boomerang, &rigid_config)?.fly(throw)?;
    let separation = separation(&hess, &rigid);
    Ok(Comparison {
        hess_config,
        hess,
        rigid_config,
        rigid,
        separation,
    })
}
