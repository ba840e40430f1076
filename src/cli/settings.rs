//! The command line's model-setting flags, made from the registry ([`crate::sim::SETTINGS`]):
//! one flag per setting (`--model`, `--inflow`, `--preset`, `--dt`, …, `--min-range`) with its
//! value name, help, choices and shown default, read back as the values given. A new registry
//! entry is a new flag; what the values make is the library's ([`SimConfig::from_given`]).
//!
//! [`SimConfig::from_given`]: crate::sim::SimConfig::from_given

use std::ffi::OsStr;

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};

use crate::sim::{Choice, Choices, SETTINGS, Setting, SettingKind, SettingValue};

/// A choice's flag value, read as its index among `choices`: the names, their help and the
/// errors of clap's own value enums (`[possible values: hess, rigid]`, a similar name
/// suggested), from the registry's [`Choice`]s.
#[derive(Debug, Clone, Copy)]
pub struct ChoiceParser {
    choices: &'static [Choice],
}

impl ChoiceParser {
    /// The parser of one of `choices`.
    pub fn new(choices: &'static [Choice]) -> ChoiceParser {
        ChoiceParser { choices }
    }

    fn possible(&self) -> impl Iterator<Item = PossibleValue> + '_ {
        self.choices
            .iter()
            .map(|c| PossibleValue::new(c.name).help(c.help))
    }
}

impl TypedValueParser for ChoiceParser {
    type Value = usize;

    fn parse_ref(
        &self,
        cmd: &Command,
        arg: Option<&Arg>,
        value: &OsStr,
    ) -> Result<usize, clap::Error> {
        // A value that is not UTF-8 is refused as a value enum refuses it: its lossy form, which
        // matches no name, named in the error.
        let text = value.to_string_lossy();
        let name = PossibleValuesParser::new(self.possible()).parse_ref(
            cmd,
            arg,
            OsStr::new(text.as_ref()),
        )?;
        let ignore_case = arg.is_some_and(|a| a.is_ignore_case_set());
        self.possible()
            .position(|p| p.matches(&name, ignore_case))
            .ok_or_else(|| clap::Error::new(clap::error::ErrorKind::InvalidValue).with_cmd(cmd))
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(self.possible()))
    }
}

/// The parser of an enumerated setting's value on a flag of its own (`--inflow-a`,
/// `--preset-b`), giving the value itself.
pub fn choice_of<T: Choices + Send + Sync>() -> impl TypedValueParser<Value = T> {
    ChoiceParser::new(T::CHOICES).map(|i| T::ALL[i])
}

/// The model settings' flags: one per registry entry, each optional.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SettingFlags {
    /// The values given (a flag's shown default too: `--preset coarse`), in registry order.
    pub given: Vec<(Setting, SettingValue)>,
}

impl SettingFlags {
    /// Whether a value of `setting` was given.
    pub fn has(&self, setting: Setting) -> bool {
        self.given.iter().any(|(s, _)| *s == setting)
    }
}

impl Args for SettingFlags {
    fn augment_args(mut cmd: Command) -> Command {
        for info in &SETTINGS {
            let arg = Arg::new(info.flag)
                .long(info.flag)
                .value_name(info.value_name)
                .help(info.help)
                .action(ArgAction::Set);
            // Every numeric flag takes hyphen values: clap's own negative-number test knows
            // neither `-1e-09` nor `-inf`. The value is checked against its range when the
            // settings are made.
            let arg = match info.kind {
                SettingKind::Real { .. } => arg
                    .allow_hyphen_values(true)
                    .value_parser(clap::value_parser!(f64)),
                SettingKind::Count { .. } => arg
                    .allow_hyphen_values(true)
                    .value_parser(clap::value_parser!(i64)),
                SettingKind::Choice {
                    choices,
                    shown_default,
                    ..
                } => {
                    let arg = arg.value_parser(ChoiceParser::new(choices));
                    match shown_default {
                        Some(d) => arg.default_value(d),
                        None => arg,
                    }
                }
            };
            cmd = cmd.arg(arg);
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for SettingFlags {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut given = Vec::new();
        for info in &SETTINGS {
            let value = match info.kind {
                SettingKind::Real { .. } => m
                    .get_one::<f64>(info.flag)
                    .map(|v| SettingValue::Number(*v)),
                SettingKind::Count { .. } => m
                    .get_one::<i64>(info.flag)
                    .map(|v| SettingValue::Number(*v as f64)),
                SettingKind::Choice { .. } => m
                    .get_one::<usize>(info.flag)
                    .map(|i| SettingValue::Choice(*i)),
            };
            if let Some(value) = value {
                given.push((info.setting, value));
            }
        }
        Ok(SettingFlags { given })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::SimConfig;

    fn command() -> Command {
        SettingFlags::augment_args(Command::new("boomsim"))
    }

    fn given(args: &[&str]) -> Result<SettingFlags, clap::Error> {
        let m = command()
            .try_get_matches_from(std::iter::once("boomsim").chain(args.iter().copied()))?;
        SettingFlags::from_arg_matches(&m)
    }

    #[test]
    fn every_setting_has_its_flag_with_its_help() {
        let cmd = command();
        for info in &SETTINGS {
            let arg = cmd
                .get_arguments()
                .find(|a| a.get_long() == Some(info.flag))
                .unwrap_or_else(|| panic!("no --{}", info.flag));
            assert_eq!(
                arg.get_help().map(ToString::to_string).as_deref(),
                Some(info.help)
            );
            if let SettingKind::Choice { choices, .. } = info.kind {
                let names: Vec<String> = arg
                    .get_possible_values()
                    .iter()
                    .map(|p| p.get_name().to_string())
                    .collect();
                let want: Vec<&str> = choices.iter().map(|c| c.name).collect();
                assert_eq!(names, want, "--{}", info.flag);
            }
        }
    }

    #[test]
    fn a_value_out_of_range_is_refused_naming_its_flag() {
        for info in &SETTINGS {
            let Some(limits) = info.setting.limits() else {
                continue;
            };
            let flag = format!("--{}", info.flag);
            let value = (limits.max + 1.0).to_string();
            let flags = given(&[&flag, &value]).expect("a number is a value");
            let e = SimConfig::from_given(&flags.given).expect_err(&flag);
            assert_eq!(e.field, info.flag);
            assert_eq!(e.value, limits.max + 1.0);
        }
    }

    #[test]
    fn a_choice_is_read_by_its_name_and_an_unknown_one_refused_with_the_names() {
        let flags = given(&["--model", "rigid", "--inflow", "momentum"]).expect("two choices");
        let c = SimConfig::from_given(&flags.given).expect("valid");
        assert_eq!(
            c,
            SimConfig {
                inflow: crate::sim::Inflow::Momentum,
                ..SimConfig::rigid()
            }
        );
        let e = given(&["--model", "rigd"])
            .expect_err("no such model")
            .to_string();
        assert!(e.contains("[possible values: hess, rigid]"), "{e}");
        assert!(e.contains("'rigid'"), "a similar name suggested: {e}");
    }
}
