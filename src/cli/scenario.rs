//! Design, throw and simulation options shared by `simulate`, `render`, `solve` and the terminal
//! UI, and their conversion into a validated [`Scenario`].

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};

use super::params::ThrowFlags;
use super::settings::SettingFlags;
use crate::design::{Adjustments, Param, builtin};
use crate::files::{load_design, load_throw};
use crate::input::{InputError, Limits};
pub use crate::scenario::Scenario;
use crate::sim::SimConfig;
use crate::throw::Hand;

/// The throwing hand on the command line ([`Hand`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum HandArg {
    /// Right-handed: thrown to the right of the wind, spinning counter-clockwise seen from above.
    Right,
    /// Left-handed: the mirror image, thrown to the left of the wind, spinning clockwise.
    Left,
}

impl From<HandArg> for Hand {
    fn from(a: HandArg) -> Hand {
        match a {
            HandArg::Right => Hand::Right,
            HandArg::Left => Hand::Left,
        }
    }
}

/// The hand a command flies, draws or writes: `flag` if given, else left when the design or
/// the throw file says so.
pub fn chosen_hand(flag: Option<HandArg>, said: &[Hand]) -> Hand {
    match flag {
        Some(h) => h.into(),
        None if said.contains(&Hand::Left) => Hand::Left,
        None => Hand::Right,
    }
}

/// Which boomerang, which throw, and how to simulate.
///
/// Every numeric flag takes `allow_hyphen_values`: clap's own negative-number test knows neither
/// `-1e-09` nor `-inf`, and read them as flags ("unexpected argument '-1'"). Any value is parsed
/// here and a value out of range is refused with the flag and the range, like every other. The
/// throw's flags come from its registry ([`ThrowFlags`]), the model settings' from theirs
/// ([`SettingFlags`]).
#[derive(Debug, Clone, Default, Args)]
pub struct ScenarioArgs {
    /// Built-in design name (classic2d, tri3, hex6) or path to a design TOML file.
    #[arg(long, short = 'd', value_name = "NAME_OR_PATH", default_value = builtin::DEFAULT)]
    pub design: String,
    /// Throw TOML file; without it, the design's recommended throw.
    #[arg(long, short = 't', value_name = "PATH")]
    pub throw: Option<String>,
    /// The throwing hand: left flies the mirror image of the right-handed flight (the design
    /// mirrored, thrown as far left of the wind as --wind-angle says). Default: the design's or
    /// the throw file's `hand`, else right.
    #[arg(long, value_enum, value_name = "HAND")]
    pub hand: Option<HandArg>,
    /// One flag per throw parameter (`--spin`, `--speed`, `--layover` or `--stand-up`, …),
    /// made from the registry.
    #[command(flatten)]
    pub throw_flags: ThrowFlags,
    /// Tune the design: ARM.NAME=VALUE (repeatable), NAME one of twist, dihedral, added-mass,
    /// tape-drag; ARM an arm of the design or `all` (every arm), e.g. --tune dingle.twist=1.5.
    /// A plan-form design's shape too: elbow=100, lift.length=20, all.chord-tip=4, weight1.mass=3.
    #[arg(long, value_name = "ARM.NAME=VALUE", allow_hyphen_values = true)]
    pub tune: Vec<String>,
    /// One flag per model setting (`--model`, `--inflow`, `--preset`, `--dt`, …,
    /// `--min-range`), made from the registry.
    #[command(flatten)]
    pub settings: SettingFlags,
}

fn flag_error(flag: &str, value: f64, limits: Limits, unit: &str) -> InputError {
    InputError::OutOfRange {
        source_name: "command line".to_string(),
        location: None,
        field: format!("--{flag}"),
        value,
        allowed: limits.describe(unit),
    }
}

impl ScenarioArgs {
    /// Loads and validates everything; any problem is refused before simulating.
    pub fn resolve(&self) -> Result<Scenario> {
        let design = load_design(&self.design)?;
        let mut throw = match (&self.throw, &design.throw) {
            (Some(path), _) => load_throw(path)?,
            (None, Some(t)) => *t,
            (None, None) => bail!(
                "design `{}` has no recommended throw: give one with --throw FILE",
                design.name
            ),
        };
        let hand = chosen_hand(self.hand, &[design.hand, throw.hand]);
        throw.hand = hand;
        for &(param, flag, v) in &self.throw_flags.given {
            if !param.limits().contains(v) {
                return Err(flag_error(flag, v, param.limits(), param.unit()).into());
            }
            param.set(&mut throw, v);
        }
        let design = if self.tune.is_empty() {
            design
        } else {
            let mut tuning = Adjustments::none(design.arms.len());
            let mut given: Vec<(Param, &String)> = Vec::new();
            for t in &self.tune {
                let (param, v) = Param::parse_assignment(t, &design)
                    .map_err(|e| anyhow::anyhow!("--tune: {e}"))?;
                // Two --tune setting one value (`all.twist` and `lift.twist`) would mean
                // whichever came last: refused, as a repeated --bound is.
                if let Some((_, first)) = given.iter().find(|(p, _)| p.overlaps(&param)) {
                    bail!(
                        "--tune `{first}` and --tune `{t}` both set `{}`: give each value once",
                        param.name(&design)
                    );
                }
                given.push((param, t));
                if !param.is_tuning() {
                    bail!(
                        "--tune `{t}`: `{}` is a throw parameter: give it as --{}",
                        param.name(&design),
                        param.name(&design)
                    );
                }
                if !param.limits().contains(v) {
                    return Err(flag_error(
                        &format!("tune {}", param.name(&design)),
                        v,
                        param.limits(),
                        param.unit(),
                    )
                    .into());
                }
                param.set(&design, &mut throw, &mut tuning, v);
            }
            design
                .adjusted(&tuning)
                .map_err(|e| anyhow::anyhow!("--tune: {e}"))?
        };
        // The settings' own check names each as its flag does.
        let config =
            SimConfig::from_given(&self.settings.given).map_err(|e| InputError::OutOfRange {
                source_name: "command line".to_string(),
                location: None,
                field: format!("--{}", e.field),
                value: e.value,
                allowed: e.allowed,
            })?;
        Ok(Scenario {
            // A tuned design is named with its tuning, as the command line gives it again.
            design_source: std::iter::once(self.design.clone())
                .chain(self.tune.iter().map(|t| format!("--tune {t}")))
                .collect::<Vec<_>>()
                .join(" "),
            design: design.with_hand(hand),
            throw,
            config,
        })
    }
}
