//! The model settings' registry, [`SETTINGS`]: one [`SettingInfo`] for each value of a
//! [`SimConfig`] a user sets (the model, the arm wake, the preset, Δt, the spin phases, the
//! refresh, the integrator, gravity, air density, t_max, the least range), saying its flag (name,
//! value name, help), its unit and range or its choices, how it is read and set, where it is
//! checked, its part of the settings sentence and its flag in a re-fly command. Made from it:
//! the check ([`SimConfig::validate`]) and the settings from the values a user gives
//! ([`SimConfig::from_given`]), here; the command line's flags (`cli/settings.rs`) and the
//! sentence and re-fly flags (`present/settings.rs`). A new setting is one entry here, its field
//! in [`SimConfig`], and the physics that uses it.
//!
//! The steps (model, preset, Δt, phases, refresh, integrator) are said together in the
//! sentence's first part, since one decides what the others mean
//! ([`crate::present::settings_words`]); an entry of the environment says its own part.

use super::config::{
    Choice, Choices, DEFAULT_AIR_DENSITY_KG_M3, DEFAULT_RIGID_DT_S, DEFAULT_T_MAX_S, Inflow,
    Integrator, Model, Preset, RigidStep, STANDARD_GRAVITY_M_S2, SimConfig,
};
use super::outcome::DEFAULT_MIN_RANGE_M;
use crate::input::{Limits, RangeError};
use crate::units::fmt_num;

/// The model settings a user can set: the keys of the registry [`SETTINGS`], which holds
/// everything else about each. In the registry's order: the flags' order in `--help`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Setting {
    /// The physics model (`--model`).
    Model,
    /// The arm wake (`--inflow`).
    Inflow,
    /// The step preset (`--preset`).
    Preset,
    /// The time step Δt (`--dt`).
    Dt,
    /// The spin phases N (`--phases`).
    Phases,
    /// The loads' refresh (`--refresh`).
    Refresh,
    /// The integrator (`--integrator`).
    Integrator,
    /// Gravity g (`--gravity`).
    Gravity,
    /// Air density ρ (`--air-density`).
    AirDensity,
    /// The flight time limit t_max (`--t-max`).
    TMax,
    /// The least range of a return (`--min-range`).
    MinRange,
}

impl Setting {
    /// Every setting, in the registry's order.
    pub const ALL: [Setting; REGISTRY.len()] = {
        let mut all = [Setting::Model; REGISTRY.len()];
        let mut i = 0;
        while i < all.len() {
            all[i] = REGISTRY[i].setting;
            i += 1;
        }
        all
    };

    /// Everything the registry says of it.
    pub fn info(self) -> &'static SettingInfo {
        &SETTINGS[self as usize]
    }

    /// The flag's name as typed, without `--`, and the name an error gives: `t-max`.
    pub fn flag(self) -> &'static str {
        self.info().flag
    }

    /// The allowed range of a number (none for a choice).
    pub fn limits(self) -> Option<Limits> {
        match self.info().kind {
            SettingKind::Real { limits, .. } | SettingKind::Count { limits, .. } => Some(limits),
            SettingKind::Choice { .. } => None,
        }
    }

    /// The setting whose flag is `flag` (without `--`).
    pub fn from_flag(flag: &str) -> Option<Setting> {
        Setting::ALL.into_iter().find(|s| s.flag() == flag)
    }
}

/// A value a user gives for a setting: a number (a count's whole number too, unchecked until
/// given: see [`SettingInfo::apply`]) or the index of one of its choices.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SettingValue {
    /// A real number or a count.
    Number(f64),
    /// The index of a choice in the setting's [`SettingKind::Choice`] list.
    Choice(usize),
}

/// What kind of value a setting takes, its range or choices, and how it is read and set.
#[derive(Debug, Clone, Copy)]
pub enum SettingKind {
    /// A real number in `limits` (checked by [`SimConfig::validate`]).
    Real {
        /// The allowed range.
        limits: Limits,
        /// The value in a configuration.
        get: fn(&SimConfig) -> f64,
        /// Sets it (unchecked).
        set: fn(&mut SimConfig, f64),
    },
    /// A whole number in `limits`, checked when it is given (a negative count would not fit) and
    /// again by [`SimConfig::validate`].
    Count {
        /// The allowed range.
        limits: Limits,
        /// The value in a configuration.
        get: fn(&SimConfig) -> usize,
        /// Sets it.
        set: fn(&mut SimConfig, usize),
    },
    /// One of named values: an enum's [`Choices`].
    Choice {
        /// What each value is called, in the enum's order.
        choices: &'static [Choice],
        /// The name the flag's help gives as its default (`[default: coarse]`), if it shows one.
        shown_default: Option<&'static str>,
        /// Sets the value of index `i` in `choices`.
        set: fn(&mut SimConfig, usize),
    },
}

/// A setting's part of the settings sentence ([`crate::present::settings_words`]): `g 9.81 m/s²`.
#[derive(Debug, Clone, Copy)]
pub struct SentencePart {
    /// Its place among the parts: the sentence goes in this order, not the registry's.
    pub place: u8,
    /// The words, or nothing when the sentence leaves it out (an arm wake that is off).
    pub text: fn(&SimConfig) -> Option<String>,
}

/// A setting's flag in a re-fly command ([`crate::present::model_flags`]): `--gravity 9.7`.
#[derive(Debug, Clone, Copy)]
pub struct ReflyFlag {
    /// Its place among the flags: they go in this order, not the registry's.
    pub place: u8,
    /// The flag's value as typed, in Rust's shortest round-trip form for a number (the flags
    /// give back the same bits); nothing when the command needs no flag (the default, or a
    /// value another flag gives, as a preset gives Δt).
    pub value: fn(&SimConfig) -> Option<String>,
}

/// A check across settings ([`SettingInfo::also_check`]), naming the setting's flag.
pub type CrossCheck = fn(&SimConfig) -> Result<(), RangeError>;

/// Where a setting stands in one of the registry's orders, if it is in it
/// ([`settings_in_order`]).
pub type Place = fn(&SettingInfo) -> Option<u8>;

/// Everything about one model setting ([`SETTINGS`]).
#[derive(Debug, Clone, Copy)]
pub struct SettingInfo {
    /// The key.
    pub setting: Setting,
    /// The flag's name as typed, without `--`, and the name errors give: `t-max`.
    pub flag: &'static str,
    /// The flag's value name (`S`, `MODEL`).
    pub value_name: &'static str,
    /// The flag's help.
    pub help: &'static str,
    /// The unit its range is given in (`s`, `m/s²`; none for a count or a choice).
    pub unit: &'static str,
    /// Its kind, range or choices, get and set.
    pub kind: SettingKind,
    /// Its place among the checks: [`SimConfig::validate`] names the first value out of range
    /// in this order.
    pub check_place: u8,
    /// A check across settings, made right after its own range (t_max is at least one step).
    pub also_check: Option<CrossCheck>,
    /// Its part of the settings sentence; none for the steps, said together.
    pub sentence: Option<SentencePart>,
    /// Its flag in a re-fly command.
    pub refly: ReflyFlag,
}

impl SettingInfo {
    /// Checks its value in `c` against its range (and [`SettingInfo::also_check`]), naming the
    /// flag.
    pub fn check(&self, c: &SimConfig) -> Result<(), RangeError> {
        match self.kind {
            SettingKind::Real { limits, get, .. } => {
                limits.check(self.flag, self.unit, get(c))?;
            }
            SettingKind::Count { limits, get, .. } => {
                limits.check(self.flag, self.unit, get(c) as f64)?;
            }
            SettingKind::Choice { .. } => {}
        }
        match self.also_check {
            Some(check) => check(c),
            None => Ok(()),
        }
    }

    /// Sets the value given in `c`: a real unchecked (see [`SimConfig::validate`]), a count
    /// checked first, a choice by its index (one outside the choices changes nothing). A value
    /// of the other kind (a number for a choice) changes nothing.
    pub fn apply(&self, c: &mut SimConfig, value: SettingValue) -> Result<(), RangeError> {
        match (self.kind, value) {
            (SettingKind::Real { set, .. }, SettingValue::Number(v)) => set(c, v),
            (SettingKind::Count { limits, set, .. }, SettingValue::Number(v)) => {
                limits.check(self.flag, self.unit, v)?;
                set(c, v as usize);
            }
            (SettingKind::Choice { choices, set, .. }, SettingValue::Choice(i))
                if i < choices.len() =>
            {
                set(c, i)
            }
            _ => {}
        }
        Ok(())
    }

    /// Its flag in a re-fly command for `c` (`--gravity 9.7`), when the command needs it.
    pub fn refly_flag(&self, c: &SimConfig) -> Option<String> {
        (self.refly.value)(c).map(|v| format!("--{} {v}", self.flag))
    }
}

/// The entries that have a place in some order, in that order: the checks
/// (`|s| Some(s.check_place)`), the sentence's parts, the re-fly flags.
pub fn settings_in_order(place: impl Fn(&SettingInfo) -> Option<u8>) -> Vec<&'static SettingInfo> {
    let mut placed: Vec<(u8, &'static SettingInfo)> = SETTINGS
        .iter()
        .filter_map(|s| place(s).map(|p| (p, s)))
        .collect();
    placed.sort_by_key(|(p, _)| *p);
    placed.into_iter().map(|(_, s)| s).collect()
}

/// Whether Hess's steps need their own flags: no preset gives them.
fn custom_steps(c: &SimConfig) -> bool {
    c.model == Model::Hess && c.preset_name().is_none()
}

/// The registry of model settings, in the flags' order (`--help`). Each entry is everything
/// about one setting; see [`SettingInfo`].
pub static SETTINGS: [SettingInfo; REGISTRY.len()] = REGISTRY;

const REGISTRY: [SettingInfo; 11] = [
    SettingInfo {
        setting: Setting::Model,
        flag: "model",
        value_name: "MODEL",
        help: "Physics model: hess (the default) or rigid",
        unit: "",
        kind: SettingKind::Choice {
            choices: Model::CHOICES,
            shown_default: None,
            // The rigid body at its own step, the adaptive one; a --dt (applied after) makes it
            // section 10's fixed step.
            set: |c, i| {
                c.model = Model::ALL[i];
                if c.model == Model::Rigid {
                    c.dt_s = DEFAULT_RIGID_DT_S;
                    c.rigid_step = RigidStep::Adaptive;
                }
            },
        },
        check_place: 7,
        also_check: None,
        sentence: None,
        refly: ReflyFlag {
            place: 0,
            value: |c| (c.model != Model::Hess).then(|| c.model.name().to_string()),
        },
    },
    SettingInfo {
        setting: Setting::Inflow,
        flag: "inflow",
        value_name: "INFLOW",
        help: "The arm wake: none (the default) or momentum (the air each arm meets is pushed down by the disc's thrust; both models)",
        unit: "",
        kind: SettingKind::Choice {
            choices: Inflow::CHOICES,
            shown_default: None,
            set: |c, i| c.inflow = Inflow::ALL[i],
        },
        check_place: 8,
        also_check: None,
        sentence: Some(SentencePart {
            place: 4,
            text: |c| (!c.inflow.is_none()).then(|| c.inflow.label().to_string()),
        }),
        refly: ReflyFlag {
            place: 5,
            value: |c| (!c.inflow.is_none()).then(|| c.inflow.name().to_string()),
        },
    },
    SettingInfo {
        setting: Setting::Preset,
        flag: "preset",
        value_name: "PRESET",
        help: "Step preset; --dt, --phases and --refresh override its parts",
        unit: "",
        kind: SettingKind::Choice {
            choices: Preset::CHOICES,
            shown_default: Some("coarse"),
            // Given first: the steps the others override.
            set: |c, i| {
                let p = SimConfig::preset(Preset::ALL[i]);
                c.dt_s = p.dt_s;
                c.phases = p.phases;
                c.refresh = p.refresh;
            },
        },
        check_place: 9,
        also_check: None,
        sentence: None,
        refly: ReflyFlag {
            place: 1,
            value: |c| {
                c.preset_name()
                    .filter(|p| *p != Preset::Coarse)
                    .map(|p| p.name().to_string())
            },
        },
    },
    SettingInfo {
        setting: Setting::Dt,
        flag: "dt",
        value_name: "S",
        help: "Time step (s). The rigid-body model flies section 10's fixed-step RK4 at it instead of its adaptive step",
        unit: "s",
        kind: SettingKind::Real {
            limits: Limits::above(0.0, 0.1),
            get: |c| c.dt_s,
            set: |c, v| {
                c.dt_s = v;
                c.rigid_step = RigidStep::Fixed;
            },
        },
        check_place: 0,
        also_check: None,
        sentence: None,
        refly: ReflyFlag {
            place: 2,
            // Without --dt the rigid body's step is adaptive: a fixed one is named even at its
            // default Δt.
            value: |c| {
                let named = match c.model {
                    Model::Rigid => !c.is_rigid_adaptive(),
                    Model::Hess => custom_steps(c),
                };
                named.then(|| c.dt_s.to_string())
            },
        },
    },
    SettingInfo {
        setting: Setting::Phases,
        flag: "phases",
        value_name: "N",
        help: "Spin phases per revolution, N",
        unit: "",
        kind: SettingKind::Count {
            limits: Limits::closed(1.0, 720.0),
            get: |c| c.phases,
            set: |c, n| c.phases = n,
        },
        check_place: 1,
        also_check: None,
        sentence: None,
        refly: ReflyFlag {
            place: 3,
            value: |c| custom_steps(c).then(|| c.phases.to_string()),
        },
    },
    SettingInfo {
        setting: Setting::Refresh,
        flag: "refresh",
        value_name: "STEPS",
        help: "Recompute the loads every this many steps (Euler)",
        unit: "",
        kind: SettingKind::Count {
            limits: Limits::closed(1.0, 1000.0),
            get: |c| c.refresh,
            set: |c, n| c.refresh = n,
        },
        check_place: 2,
        also_check: None,
        sentence: None,
        refly: ReflyFlag {
            place: 4,
            value: |c| custom_steps(c).then(|| c.refresh.to_string()),
        },
    },
    SettingInfo {
        setting: Setting::Integrator,
        flag: "integrator",
        value_name: "INTEGRATOR",
        help: "Integrator",
        unit: "",
        kind: SettingKind::Choice {
            choices: Integrator::CHOICES,
            shown_default: Some("euler"),
            set: |c, i| c.integrator = Integrator::ALL[i],
        },
        check_place: 10,
        also_check: None,
        sentence: None,
        refly: ReflyFlag {
            place: 7,
            // The rigid body has its own integrator.
            value: |c| {
                (c.integrator != Integrator::Euler && c.model == Model::Hess)
                    .then(|| c.integrator.name().to_string())
            },
        },
    },
    SettingInfo {
        setting: Setting::Gravity,
        flag: "gravity",
        value_name: "M_S2",
        help: "Gravity (m/s²); 0 for none",
        unit: "m/s²",
        kind: SettingKind::Real {
            limits: Limits::closed(0.0, 30.0),
            get: |c| c.gravity_m_s2,
            set: |c, v| c.gravity_m_s2 = v,
        },
        check_place: 4,
        also_check: None,
        sentence: Some(SentencePart {
            place: 0,
            text: |c| Some(format!("g {} m/s²", c.gravity_m_s2)),
        }),
        refly: ReflyFlag {
            place: 8,
            value: |c| {
                (c.gravity_m_s2 != STANDARD_GRAVITY_M_S2).then(|| c.gravity_m_s2.to_string())
            },
        },
    },
    SettingInfo {
        setting: Setting::AirDensity,
        flag: "air-density",
        value_name: "KG_M3",
        help: "Air density (kg/m³)",
        unit: "kg/m³",
        kind: SettingKind::Real {
            limits: Limits::closed(0.0, 5.0),
            get: |c| c.air_density_kg_m3,
            set: |c, v| c.air_density_kg_m3 = v,
        },
        check_place: 5,
        also_check: None,
        sentence: Some(SentencePart {
            place: 1,
            text: |c| Some(format!("ρ {} kg/m³", c.air_density_kg_m3)),
        }),
        refly: ReflyFlag {
            place: 9,
            value: |c| {
                (c.air_density_kg_m3 != DEFAULT_AIR_DENSITY_KG_M3)
                    .then(|| c.air_density_kg_m3.to_string())
            },
        },
    },
    SettingInfo {
        setting: Setting::TMax,
        flag: "t-max",
        value_name: "S",
        help: "Flight time limit (s)",
        unit: "s",
        kind: SettingKind::Real {
            limits: Limits::above(0.0, 300.0),
            get: |c| c.t_max_s,
            set: |c, v| c.t_max_s = v,
        },
        check_place: 3,
        // A flight always takes whole steps: a shorter t_max would report a step's time.
        also_check: Some(|c| {
            if c.t_max_s < c.dt_s && !c.is_rigid_adaptive() {
                Err(RangeError {
                    field: Setting::TMax.flag().to_string(),
                    value: c.t_max_s,
                    allowed: format!(
                        "at least one time step (--{} {} s)",
                        Setting::Dt.flag(),
                        fmt_num(c.dt_s)
                    ),
                })
            } else {
                Ok(())
            }
        }),
        sentence: Some(SentencePart {
            place: 2,
            text: |c| Some(format!("t_max {} s", c.t_max_s)),
        }),
        refly: ReflyFlag {
            place: 10,
            value: |c| (c.t_max_s != DEFAULT_T_MAX_S).then(|| c.t_max_s.to_string()),
        },
    },
    SettingInfo {
        setting: Setting::MinRange,
        flag: "min-range",
        value_name: "M",
        help: "The least range (m) a flight must reach to count as coming back (20 for Aussie round)",
        unit: "m",
        kind: SettingKind::Real {
            limits: Limits::closed(0.0, 200.0),
            get: |c| c.min_range_m,
            set: |c, v| c.min_range_m = v,
        },
        check_place: 6,
        also_check: None,
        sentence: Some(SentencePart {
            place: 3,
            text: |c| Some(format!("returns from {} m", fmt_num(c.min_range_m))),
        }),
        refly: ReflyFlag {
            place: 6,
            value: |c| (c.min_range_m != DEFAULT_MIN_RANGE_M).then(|| c.min_range_m.to_string()),
        },
    },
];

impl SimConfig {
    /// Checks every setting against its range, in the registry's check order
    /// ([`SettingInfo::check_place`]); the error names the flag.
    pub fn validate(&self) -> Result<(), RangeError> {
        for info in settings_in_order(|s| Some(s.check_place)) {
            info.check(self)?;
        }
        Ok(())
    }

    /// The settings made from the values a user gives, over the defaults, and checked: the
    /// preset first (it gives the steps the others override), then each in the registry's
    /// order (`--model` before `--dt`, which makes the rigid body's step the fixed one). A
    /// count is refused as it is given, the rest by [`SimConfig::validate`]; the error names
    /// the flag.
    pub fn from_given(given: &[(Setting, SettingValue)]) -> Result<SimConfig, RangeError> {
        let mut in_order = given.to_vec();
        in_order.sort_by_key(|(s, _)| (*s != Setting::Preset, *s as usize));
        let mut config = SimConfig::default();
        for (setting, value) in in_order {
            setting.info().apply(&mut config, value)?;
        }
        config.validate()?;
        Ok(config)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_registry_is_in_the_keys_order() {
        for (i, info) in SETTINGS.iter().enumerate() {
            assert_eq!(info.setting as usize, i, "{}", info.flag);
            assert_eq!(Setting::from_flag(info.flag), Some(info.setting));
        }
    }

    #[test]
    fn each_order_names_every_place_once() {
        let places: [(&str, Place); 3] = [
            ("check", |s| Some(s.check_place)),
            ("sentence", |s| s.sentence.map(|p| p.place)),
            ("refly", |s| Some(s.refly.place)),
        ];
        for (what, place) in places {
            let mut seen: Vec<u8> = SETTINGS.iter().filter_map(place).collect();
            let n = seen.len();
            seen.sort();
            seen.dedup();
            assert_eq!(seen.len(), n, "two settings share a {what} place");
        }
    }

    /// An enum's choices stand in its variants' order, and JSON writes each value by its name.
    fn choices_match<T: Choices + serde::Serialize + std::fmt::Debug>() {
        assert_eq!(T::ALL.len(), T::CHOICES.len());
        for (v, c) in T::ALL.iter().zip(T::CHOICES) {
            let json = serde_json::to_string(v).expect("a value writes");
            assert_eq!(json, format!("\"{}\"", c.name), "{v:?}");
        }
    }

    #[test]
    fn choices_are_named_as_json_writes_them() {
        choices_match::<Model>();
        choices_match::<Inflow>();
        choices_match::<Integrator>();
        choices_match::<Preset>();
        for (i, m) in Model::ALL.iter().enumerate() {
            assert_eq!(*m as usize, i);
            assert_eq!(Model::from_name(m.name()), Some(*m));
        }
    }

    /// A setting's value other than the default's (inside its range), for each setting:
    /// every choice not the default, the middle of a number's range.
    fn other_values(info: &SettingInfo) -> Vec<SettingValue> {
        match info.kind {
            SettingKind::Real { limits, .. } | SettingKind::Count { limits, .. } => {
                let (lo, hi) = limits.searchable();
                let mid = (lo + hi) / 2.0;
                let mid = match info.kind {
                    SettingKind::Count { .. } => mid.round(),
                    _ => mid,
                };
                vec![SettingValue::Number(mid)]
            }
            SettingKind::Choice { choices, .. } => {
                (1..choices.len()).map(SettingValue::Choice).collect()
            }
        }
    }

    #[test]
    fn every_number_is_checked_against_its_range_by_its_flag() {
        for info in &SETTINGS {
            let Some(limits) = info.setting.limits() else {
                continue;
            };
            for outside in [limits.min - 1.0, limits.max + 1.0, f64::NAN] {
                let mut c = SimConfig::default();
                let given = [(info.setting, SettingValue::Number(outside))];
                let e = match info.kind {
                    // A count is refused as it is given (a negative one does not fit).
                    SettingKind::Count { .. } => SimConfig::from_given(&given),
                    _ => {
                        info.apply(&mut c, given[0].1)
                            .expect("a real is set unchecked");
                        c.validate().map(|_| c)
                    }
                }
                .expect_err(info.flag);
                assert_eq!(e.field, info.flag);
                assert_eq!(e.allowed, limits.describe(info.unit));
            }
        }
    }

    #[test]
    fn every_setting_changed_has_a_refly_flag_that_gives_it_back() {
        for info in &SETTINGS {
            for value in other_values(info) {
                let config = SimConfig::from_given(&[(info.setting, value)])
                    .unwrap_or_else(|e| panic!("{}: {e:?}", info.flag));
                assert_ne!(config, SimConfig::default(), "{}", info.flag);
                let flags: Vec<String> = settings_in_order(|s| Some(s.refly.place))
                    .iter()
                    .filter_map(|s| s.refly_flag(&config))
                    .collect();
                let prefix = format!("--{} ", info.flag);
                // Hess's steps given by one flag are named in full (Δt, phases, refresh).
                assert!(
                    flags.iter().any(|f| f.starts_with(&prefix)),
                    "{}: {flags:?}",
                    info.flag
                );
                let back: Vec<(Setting, SettingValue)> = flags
                    .iter()
                    .map(|f| {
                        let (flag, v) = f[2..].split_once(' ').expect("--NAME VALUE");
                        let s = Setting::from_flag(flag).expect("a registry flag");
                        let value = match s.info().kind {
                            SettingKind::Choice { choices, .. } => SettingValue::Choice(
                                choices.iter().position(|c| c.name == v).expect("a name"),
                            ),
                            _ => SettingValue::Number(v.parse().expect("a number")),
                        };
                        (s, value)
                    })
                    .collect();
                assert_eq!(SimConfig::from_given(&back), Ok(config), "{flags:?}");
            }
        }
    }
}
