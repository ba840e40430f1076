//! Two flights of one throw side by side, and how far their paths part: the largest separation
//! and when, and when they first part by a given distance.
//!
//! The two sides are labelled flights: each its own model, arm wake and steps (and, for a
//! caller that has two, its own boomerang). The classic pair is Hess's model against the rigid
//! body ([`Pairing::hess_and_rigid`]); the same model with and without the arm wake, or on two
//! presets, is another. This is the one place that pairs settings for a comparison: `compare`,
//! `render --figure compare` and the README's examples all come here.

use serde::Serialize;

use crate::design::Boomerang;
use crate::sim::{
    Flight, Inflow, Model, Preset, RigidStep, SampleBand, SimConfig, SimError, Simulator, Throw,
    rigid,
};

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
    let mut out = Separation {
        max_m: 0.0,
        max_t_s: 0.0,
        first_parted_t_s: None,
        compared_until_s: until,
    };
    for (t, d) in distances(a, b) {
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

/// The distance between the two COM positions (m) at every sample time of either flight up to
/// the earlier stop, in time order: what [`separation`] summarises and the compare figure draws.
pub fn distances(a: &Flight, b: &Flight) -> Vec<(f64, f64)> {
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
    times
        .into_iter()
        .map(|t| {
            let (p, q) = (position_at(a, t), position_at(b, t));
            (t, (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>().sqrt())
        })
        .collect()
}

/// What one side of a comparison changes from the base settings; everything else is the base's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SideSpec {
    /// The model it flies.
    pub model: Model,
    /// Its arm wake; `None` for the base's.
    pub inflow: Option<Inflow>,
    /// Its steps, for a Hess side; `None` for the base's (the coarse preset when the base is
    /// the rigid model's).
    pub preset: Option<Preset>,
}

impl SideSpec {
    /// A side flying `model` with the base's settings.
    pub fn model(model: Model) -> SideSpec {
        SideSpec {
            model,
            ..SideSpec::default()
        }
    }
}

/// How the settings of the two sides are made from one base (a scenario's settings).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pairing {
    /// The base settings: the environment (g, ρ, t_max, the least range) of both sides, and the
    /// steps of a Hess side when they are Hess's.
    pub base: SimConfig,
    /// The rigid sides' fixed Δt (s); `None` for the base's step when the base is the rigid
    /// model's, else the adaptive step ([`SimConfig::rigid`]).
    pub rigid_dt_s: Option<f64>,
    /// What each side changes.
    pub sides: [SideSpec; 2],
}

impl Pairing {
    /// Hess's model against the rigid body, both with the base's arm wake.
    pub fn hess_and_rigid(base: SimConfig) -> Pairing {
        Pairing {
            base,
            rigid_dt_s: None,
            sides: [SideSpec::model(Model::Hess), SideSpec::model(Model::Rigid)],
        }
    }

    /// The settings each side flies with.
    ///
    /// * A Hess side: the base's steps and integrator when the base is Hess's (the coarse preset
    ///   when it is the rigid model's), the side's preset when it has one.
    /// * A rigid side: the fixed Δt of [`Pairing::rigid_dt_s`], else the base's rigid step when
    ///   the base is the rigid model's, else the adaptive step (its `phases`, `refresh` and
    ///   `integrator` are the unused defaults of [`SimConfig::rigid`]).
    /// * Both: the base's environment, and the side's arm wake or else the base's.
    pub fn configs(&self) -> [SimConfig; 2] {
        let base = &self.base;
        let environment = |c: SimConfig| SimConfig {
            t_max_s: base.t_max_s,
            gravity_m_s2: base.gravity_m_s2,
            air_density_kg_m3: base.air_density_kg_m3,
            min_range_m: base.min_range_m,
            ..c
        };
        let hess = match base.model {
            Model::Hess => *base,
            Model::Rigid => environment(SimConfig::default()),
        };
        let rigid_dt_s = self.rigid_dt_s.unwrap_or(match base.model {
            Model::Hess => rigid::DEFAULT_DT_S,
            Model::Rigid => base.dt_s,
        });
        // A step given is the fixed step; else the base's rigid step, or the adaptive default.
        let rigid_step = match (self.rigid_dt_s, base.model) {
            (Some(_), _) => RigidStep::Fixed,
            (None, Model::Rigid) => base.rigid_step,
            (None, Model::Hess) => RigidStep::Adaptive,
        };
        self.sides.map(|side| {
            let config = match side.model {
                Model::Hess => match side.preset {
                    Some(p) => {
                        let steps = SimConfig::preset(p);
                        SimConfig {
                            dt_s: steps.dt_s,
                            phases: steps.phases,
                            refresh: steps.refresh,
                            ..hess
                        }
                    }
                    None => hess,
                },
                Model::Rigid => SimConfig {
                    dt_s: rigid_dt_s,
                    rigid_step,
                    ..environment(SimConfig::rigid())
                },
            };
            SimConfig {
                model: side.model,
                inflow: side.inflow.unwrap_or(base.inflow),
                ..config
            }
        })
    }
}

/// One side of a comparison, to fly: what it is called and what it flies.
#[derive(Debug, Clone, Copy)]
pub struct Side<'a> {
    /// What the side is called in reports and figures ("Hess", "rigid body", "tri3").
    pub label: &'a str,
    /// The boomerang it flies.
    pub boomerang: &'a Boomerang,
    /// Its settings.
    pub config: SimConfig,
}

/// One side flown.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlownSide {
    /// What it is called.
    pub label: String,
    /// Its settings.
    pub config: SimConfig,
    /// Its flight.
    pub flight: Flight,
    /// The range of the charted quantities between samples ([`Simulator::fly_banded`]): empty
    /// when every step is a sample (Hess's model).
    pub bands: Vec<SampleBand>,
}

/// One throw flown on two sides.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// The two sides, in the order given.
    pub sides: [FlownSide; 2],
    /// How far the paths part.
    pub separation: Separation,
}

/// Flies `throw` on both sides and measures how far the paths part.
pub fn compare_sides(throw: &Throw, sides: [Side<'_>; 2]) -> Result<Comparison, SimError> {
    let fly = |side: &Side<'_>| -> Result<FlownSide, SimError> {
        let (flight, bands) = Simulator::new(side.boomerang, &side.config)?.fly_banded(throw)?;
        Ok(FlownSide {
            label: side.label.to_string(),
            config: side.config,
            flight,
            bands,
        })
    };
    let [a, b] = &sides;
    let (a, b) = (fly(a)?, fly(b)?);
    let separation = separation(&a.flight, &b.flight);
    Ok(Comparison {
        sides: [a, b],
        separation,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_classic_pair_keeps_hess_s_steps_and_gives_the_rigid_body_its_own() {
        let base = SimConfig {
            t_max_s: 4.0,
            inflow: Inflow::Momentum,
            ..SimConfig::preset(Preset::Fine)
        };
        let [hess, rigid] = Pairing::hess_and_rigid(base).configs();
        assert_eq!(hess, base);
        assert_eq!(
            rigid,
            SimConfig {
                t_max_s: 4.0,
                inflow: Inflow::Momentum,
                ..SimConfig::rigid()
            }
        );
        // From a rigid base: Hess on the coarse preset, the rigid body at the base's Δt.
        let base = SimConfig {
            gravity_m_s2: 9.0,
            ..SimConfig::rigid_fixed(5e-5)
        };
        let [hess, rigid] = Pairing::hess_and_rigid(base).configs();
        assert_eq!(
            hess,
            SimConfig {
                gravity_m_s2: 9.0,
                ..SimConfig::default()
            }
        );
        assert_eq!(rigid, base);
    }

    #[test]
    fn one_model_on_both_sides_differs_only_where_a_side_says() {
        let pairing = Pairing {
            base: SimConfig::default(),
            rigid_dt_s: None,
            sides: [
                SideSpec::model(Model::Hess),
                SideSpec {
                    inflow: Some(Inflow::Momentum),
                    preset: Some(Preset::Fine),
                    ..SideSpec::model(Model::Hess)
                },
            ],
        };
        let [a, b] = pairing.configs();
        assert_eq!(a, SimConfig::default());
        assert_eq!(
            b,
            SimConfig {
                inflow: Inflow::Momentum,
                ..SimConfig::preset(Preset::Fine)
            }
        );
    }
}
