//! The two sides of a comparison on the command line (`compare`, `render --figure compare`):
//! which model each flies (`--sides hess,rigid`), what else a side changes (`--inflow-a`,
//! `--preset-b`, `--rigid-dt`, the older `--hess-inflow`/`--rigid-inflow`), and what it is called
//! (`--label-a`). They become a [`Pairing`] of the scenario's settings and are flown by
//! [`crate::study::compare`]; nothing here pairs settings itself.

use anyhow::{Result, bail};
use clap::Args;

use super::scenario::Scenario;
use super::settings::choice_of;
use crate::present::{model_label, side_labels};
use crate::sim::{Inflow, Model, Preset, Setting, SimConfig, SimError, Simulator, rigid};
use crate::study::compare::{Comparison, Pairing, Side, SideSpec, compare_sides};
use crate::units::fmt_num;

/// The most characters a side's label may have.
pub const MAX_LABEL_CHARS: usize = 60;

/// Options that set the two sides of a comparison.
#[derive(Debug, Clone, Default, Args)]
pub struct SidesArgs {
    /// The models of the two sides, A,B: hess or rigid each [default: hess,rigid]. With one
    /// model on both, say what else differs: --inflow-b momentum, --preset-b fine.
    #[arg(long, value_name = "A,B", value_parser = parse_sides)]
    pub sides: Option<[Model; 2]>,
    /// The arm wake of side A only (overrides --inflow there).
    #[arg(long, value_parser = choice_of::<Inflow>())]
    pub inflow_a: Option<Inflow>,
    /// The arm wake of side B only (overrides --inflow there).
    #[arg(long, value_parser = choice_of::<Inflow>())]
    pub inflow_b: Option<Inflow>,
    /// The arm wake of the side flying Hess's model (overrides --inflow there).
    #[arg(long, value_parser = choice_of::<Inflow>())]
    pub hess_inflow: Option<Inflow>,
    /// The arm wake of the side flying the rigid body (overrides --inflow there).
    #[arg(long, value_parser = choice_of::<Inflow>())]
    pub rigid_inflow: Option<Inflow>,
    /// The step preset of side A, a Hess side (overrides --preset, --dt, --phases, --refresh).
    #[arg(long, value_parser = choice_of::<Preset>())]
    pub preset_a: Option<Preset>,
    /// The step preset of side B, a Hess side.
    #[arg(long, value_parser = choice_of::<Preset>())]
    pub preset_b: Option<Preset>,
    /// What side A is called in the report and the figure [default: its model, and what sets
    /// it apart].
    #[arg(long, value_name = "TEXT")]
    pub label_a: Option<String>,
    /// What side B is called.
    #[arg(long, value_name = "TEXT")]
    pub label_b: Option<String>,
    /// The rigid model's time step (s) [default: 0.0001].
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub rigid_dt: Option<f64>,
}

/// Reads `--sides A,B`.
fn parse_sides(s: &str) -> Result<[Model; 2], String> {
    let model = |w: &str| match w.trim() {
        "hess" => Ok(Model::Hess),
        "rigid" => Ok(Model::Rigid),
        other => Err(format!(
            "`{other}` is not a model: each side is hess or rigid (e.g. hess,rigid)"
        )),
    };
    match s.split(',').collect::<Vec<_>>().as_slice() {
        [a, b] => Ok([model(a)?, model(b)?]),
        _ => Err(format!(
            "`{s}`: give two models, A,B, e.g. hess,rigid or hess,hess"
        )),
    }
}

/// A comparison's sides, resolved: the pairing and what each side is called.
#[derive(Debug, Clone)]
pub struct Sides {
    /// How the sides' settings come from the scenario's.
    pub pairing: Pairing,
    /// Their labels, given or made ([`side_labels`]).
    pub labels: [String; 2],
    /// What the report calls each side in its tags and JSON members: the models' names when
    /// the models differ (`hess`, `rigid`), else `a` and `b`.
    pub keys: [&'static str; 2],
}

impl Sides {
    /// Whether the labels say more than the models' names (or the sides are `a` and `b`): the
    /// report then writes them.
    pub fn labelled(&self) -> bool {
        self.keys == ["a", "b"]
            || self
                .labels
                .iter()
                .zip(self.pairing.sides)
                .any(|(l, s)| l != model_label(s.model))
    }
}

impl SidesArgs {
    /// Whether any side option was given.
    pub fn any(&self) -> bool {
        self.sides.is_some()
            || self.inflow_a.is_some()
            || self.inflow_b.is_some()
            || self.hess_inflow.is_some()
            || self.rigid_inflow.is_some()
            || self.preset_a.is_some()
            || self.preset_b.is_some()
            || self.label_a.is_some()
            || self.label_b.is_some()
            || self.rigid_dt.is_some()
    }

    /// Checks what needs no scenario: the rigid step's range and the labels.
    pub fn check(&self) -> Result<()> {
        let dt_limits = Setting::Dt.limits();
        if let (Some(dt), Some(limits)) = (self.rigid_dt, dt_limits)
            && !limits.contains(dt)
        {
            bail!(
                "command line: `--rigid-dt` = {} is out of range: allowed {}",
                fmt_num(dt),
                limits.describe(Setting::Dt.info().unit)
            );
        }
        for (flag, label) in [("--label-a", &self.label_a), ("--label-b", &self.label_b)] {
            if let Some(l) = label {
                if let Some(what) = crate::input::first_unprintable(l) {
                    bail!(
                        "command line: `{flag}` = {l:?}: contains {what}: a label is printed on the terminal and in the figures, so it may hold only printable characters"
                    );
                }
                let n = l.chars().count();
                if l.trim().is_empty() || n > MAX_LABEL_CHARS {
                    bail!(
                        "command line: `{flag}` = {l:?}: a label is 1 to {MAX_LABEL_CHARS} characters of text on one line ({n} given)"
                    );
                }
            }
        }
        Ok(())
    }

    /// The sides for `scenario`: each side's model and changes, refused where a flag names a
    /// side that is not there or two flags set one thing of one side.
    pub fn resolve(&self, scenario: &Scenario) -> Result<Sides> {
        self.check()?;
        let models = self.sides.unwrap_or([Model::Hess, Model::Rigid]);
        let mut specs = models.map(SideSpec::model);
        let by_model = |flag: &str, model: Model| -> Result<Option<usize>> {
            match models.iter().filter(|m| **m == model).count() {
                1 => Ok(models.iter().position(|m| *m == model)),
                0 => bail!(
                    "`{flag}`: no side flies the {} (--sides {})",
                    model_label(model),
                    sides_text(models)
                ),
                _ => bail!(
                    "`{flag}`: both sides fly the {}: set each with --inflow-a and --inflow-b",
                    model_label(model)
                ),
            }
        };
        let mut inflow: [Option<(&str, Inflow)>; 2] = [None, None];
        let mut set = |flag: &'static str, side: usize, value: Inflow| -> Result<()> {
            if let Some((other, _)) = inflow[side] {
                bail!(
                    "`{flag}` and `{other}` both set the arm wake of side {}",
                    ["A", "B"][side]
                );
            }
            inflow[side] = Some((flag, value));
            Ok(())
        };
        if let Some(v) = self.hess_inflow {
            let side = by_model("--hess-inflow", Model::Hess)?.unwrap_or(0);
            set("--hess-inflow", side, v)?;
        }
        if let Some(v) = self.rigid_inflow {
            let side = by_model("--rigid-inflow", Model::Rigid)?.unwrap_or(1);
            set("--rigid-inflow", side, v)?;
        }
        if let Some(v) = self.inflow_a {
            set("--inflow-a", 0, v)?;
        }
        if let Some(v) = self.inflow_b {
            set("--inflow-b", 1, v)?;
        }
        for (side, spec) in specs.iter_mut().enumerate() {
            spec.inflow = inflow[side].map(|(_, v)| v);
        }
        for (side, (flag, p)) in [("--preset-a", self.preset_a), ("--preset-b", self.preset_b)]
            .into_iter()
            .enumerate()
        {
            if let Some(p) = p {
                if models[side] != Model::Hess {
                    bail!(
                        "`{flag}`: side {} flies the rigid body, whose step is --rigid-dt",
                        ["A", "B"][side]
                    );
                }
                specs[side].preset = Some(p);
            }
        }
        if self.rigid_dt.is_some() && !models.contains(&Model::Rigid) {
            bail!(
                "`--rigid-dt`: no side flies the rigid body (--sides {})",
                sides_text(models)
            );
        }
        let pairing = Pairing {
            base: scenario.config,
            rigid_dt_s: self.rigid_dt,
            sides: specs,
        };
        let configs = pairing.configs();
        // Two sides that fly alike compare nothing: the same model, wake and step.
        if configs[0] == configs[1] {
            bail!(
                "`--sides {}`: both sides fly the same model with the same arm wake and step, so they would compare nothing: set one side apart (--inflow-a/--inflow-b, --preset-a/--preset-b), or compare two models",
                sides_text(models)
            );
        }
        // A rigid side whose step comes from --rigid-dt (or its default) is checked in those
        // words; one at the scenario's own --dt gets the simulator's, which name --dt.
        if (self.rigid_dt.is_some() || scenario.config.model == Model::Hess)
            && let Some(config) = configs
                .iter()
                .find(|c| c.model == Model::Rigid && !c.is_rigid_adaptive())
        {
            check_rigid_step(scenario, config)?;
        }
        let made = side_labels(&configs);
        let [a, b] = made;
        let labels = [
            self.label_a.clone().unwrap_or(a),
            self.label_b.clone().unwrap_or(b),
        ];
        let keys = if models[0] == models[1] {
            ["a", "b"]
        } else {
            models.map(Model::name)
        };
        Ok(Sides {
            pairing,
            labels,
            keys,
        })
    }
}

fn sides_text(models: [Model; 2]) -> String {
    format!("{},{}", models[0].name(), models[1].name())
}

/// Refuses a rigid step that does not resolve the throw's spin or makes too much work, naming
/// `--rigid-dt`.
fn check_rigid_step(scenario: &Scenario, config: &SimConfig) -> Result<()> {
    let dt = config.dt_s;
    if let Err(SimError::SpinNotResolved {
        steps_per_revolution,
        min_steps,
        max_dt_s,
        ..
    }) = rigid::check_time_step(&scenario.throw, dt)
    {
        bail!(
            "`--rigid-dt` = {} s is too coarse for the rigid-body model: it gives {} steps per revolution at the release spin of {} Hz, and the model needs at least {}: use --rigid-dt {} s or less",
            fmt_num(dt),
            crate::sim::short_of(steps_per_revolution, min_steps),
            fmt_num(scenario.throw.spin_hz),
            fmt_num(min_steps),
            fmt_num(max_dt_s)
        );
    }
    // The rigid body's work is bounded by `--rigid-dt`, not `--dt`: say so in the advice.
    if let Err(e @ (SimError::TooManySteps { .. } | SimError::TooMuchWork { .. })) =
        Simulator::new(&scenario.boomerang(), config)
    {
        bail!(
            "for the rigid body, {}",
            e.to_string().replace("--dt", "--rigid-dt")
        );
    }
    Ok(())
}

/// Flies the scenario's throw on both sides.
pub fn fly(scenario: &Scenario, sides: &Sides) -> Result<Comparison> {
    let boomerang = scenario.boomerang();
    let [a, b] = sides.pairing.configs();
    Ok(compare_sides(
        &scenario.throw,
        [
            Side {
                label: &sides.labels[0],
                boomerang: &boomerang,
                config: a,
            },
            Side {
                label: &sides.labels[1],
                boomerang: &boomerang,
                config: b,
            },
        ],
    )?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sides_parse() {
        assert_eq!(parse_sides("hess,rigid"), Ok([Model::Hess, Model::Rigid]));
        assert_eq!(parse_sides("hess, hess"), Ok([Model::Hess, Model::Hess]));
        assert!(parse_sides("hess").unwrap_err().contains("two models"));
        assert!(
            parse_sides("hess,rk4")
                .unwrap_err()
                .contains("`rk4` is not a model")
        );
    }
}
