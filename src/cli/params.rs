//! The command line's parameter flags, made from the registry
//! ([`crate::throw::THROW_PARAMS`]): one override flag per throw parameter (`--spin`,
//! `--layover`, `--stand-up`, …) and one scatter flag per parameter a thrower scatters
//! (`--sigma-spin`, …). A new registry entry is a new flag, with its help, value name and range.
//!
//! An old spelling (`--spin-hz`) stays a flag of its own, hidden from the help and named in the
//! new flag's help, so that an error names the flag as it was typed.

use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};

use crate::throw::{THROW_PARAMS, ThrowParam};

/// The range and unit of a parameter in words, for help texts.
fn allowed(p: ThrowParam) -> String {
    p.limits().describe(p.unit())
}

/// The first letter in upper case.
fn sentence(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map(|f| f.to_uppercase().collect::<String>() + c.as_str())
        .unwrap_or_default()
}

fn number_arg(id: &'static str, value_name: &'static str) -> Arg {
    // Every numeric flag takes hyphen values: clap's own negative-number test knows neither
    // `-1e-09` nor `-inf`. The value is checked against its range when the scenario is resolved.
    Arg::new(id)
        .long(id)
        .value_name(value_name)
        .action(ArgAction::Set)
        .allow_hyphen_values(true)
        .value_parser(clap::value_parser!(f64))
}

/// The throw's override flags: one per registry entry, each optional.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ThrowFlags {
    /// The values given: the parameter, the flag as typed (without `--`) and the value, in
    /// registry order.
    pub given: Vec<(ThrowParam, &'static str, f64)>,
}

impl Args for ThrowFlags {
    fn augment_args(mut cmd: Command) -> Command {
        for info in &THROW_PARAMS {
            let p = info.param;
            let mut help = format!("{} ({})", sentence(info.meta.hint), allowed(p));
            if !info.old_names.is_empty() {
                let old: Vec<String> = info.old_names.iter().map(|o| format!("--{o}")).collect();
                help.push_str(&format!(
                    "; the old spelling {} is read too",
                    old.join(", ")
                ));
            }
            let mut arg = number_arg(info.meta.name, info.value_name).help(help);
            // Two names of one quantity (layover, stand-up) exclude each other.
            for other in THROW_PARAMS.iter() {
                if other.param != p && other.param.quantity() == p.quantity() {
                    arg = arg.conflicts_with(other.meta.name);
                }
            }
            cmd = cmd.arg(arg);
            for old in info.old_names {
                cmd = cmd.arg(
                    number_arg(old, info.value_name)
                        .hide(true)
                        .conflicts_with(info.meta.name),
                );
            }
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for ThrowFlags {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut given = Vec::new();
        for info in &THROW_PARAMS {
            for id in std::iter::once(&info.meta.name).chain(info.old_names) {
                if let Some(v) = m.get_one::<f64>(id) {
                    given.push((info.param, *id, *v));
                }
            }
        }
        Ok(ThrowFlags { given })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

/// The scatter's flags `--sigma-NAME`: one per parameter a thrower varies
/// ([`ThrowParam::ALL`]), each the standard deviation in the parameter's unit.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SigmaFlags {
    /// The σ given: the parameter and the value, in registry order.
    pub given: Vec<(ThrowParam, f64)>,
}

/// The flags' names `sigma-NAME`, made once, in [`ThrowParam::ALL`] order.
static SIGMA_FLAGS: std::sync::LazyLock<Vec<String>> = std::sync::LazyLock::new(|| {
    ThrowParam::ALL
        .iter()
        .map(|p| format!("sigma-{}", p.name()))
        .collect()
});

/// The flag's name of the scatter of `p` (one of [`ThrowParam::ALL`]): `sigma-wind-angle`.
pub fn sigma_flag(p: ThrowParam) -> &'static str {
    let i = ThrowParam::ALL.iter().position(|q| *q == p).unwrap_or(0);
    SIGMA_FLAGS[i].as_str()
}

impl Args for SigmaFlags {
    fn augment_args(mut cmd: Command) -> Command {
        for p in ThrowParam::ALL {
            let info = p.info();
            let id = sigma_flag(p);
            let unit = if info.meta.unit == "°" {
                "degrees"
            } else {
                info.meta.unit
            };
            let help = format!(
                "Scatter of the {}, one standard deviation ({unit}; default {})",
                info.meta.label,
                crate::units::fmt_num(info.scatter_sigma)
            );
            cmd = cmd.arg(number_arg(id, info.value_name).help(help));
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for SigmaFlags {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let given = ThrowParam::ALL
            .into_iter()
            .filter_map(|p| m.get_one::<f64>(sigma_flag(p)).map(|v| (p, *v)))
            .collect();
        Ok(SigmaFlags { given })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}
