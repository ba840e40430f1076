//! How to fly: the model, its step settings and the environment ([`SimConfig`]), the named
//! presets of PHYSICS.md section 5, each setting's allowed range, and what each value of an
//! enumerated setting is called ([`Choices`]: its name as typed, its label, its help). The
//! settings' registry over these is [`crate::sim::SETTINGS`] (`settings.rs`).

use serde::Serialize;

use super::outcome::DEFAULT_MIN_RANGE_M;

/// Standard gravity (m/s²).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.81;
/// Default air density (kg/m³).
pub const DEFAULT_AIR_DENSITY_KG_M3: f64 = 1.2;
/// Default flight time limit (s).
pub const DEFAULT_T_MAX_S: f64 = 15.0;
/// The rigid model's fixed time step, PHYSICS.md section 10's (s): about 480 steps a revolution
/// at 21 Hz ([`crate::sim::rigid::DEFAULT_DT_S`]).
pub const DEFAULT_RIGID_DT_S: f64 = 1e-4;

/// What one value of an enumerated setting is called, in one place: its name as typed (the
/// flag's value, `--model rigid`, and the name JSON writes), its label in a reader's words, and
/// the flag's help for it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Choice {
    /// The name as typed: `rigid`, `momentum`.
    pub name: &'static str,
    /// What a reader calls it: `rigid body`, `arm wake: momentum inflow`.
    pub label: &'static str,
    /// The flag's help for this value (`--help`'s "Possible values").
    pub help: &'static str,
}

/// An enumerated model setting: every value, and what each is called ([`Choice`]), in the
/// order of the enum's variants, so that a value's choice is `CHOICES[value as usize]`.
pub trait Choices: Copy + PartialEq + 'static {
    /// Every value, in the order of its variants.
    const ALL: &'static [Self];
    /// What each value is called, in the order of [`Choices::ALL`].
    const CHOICES: &'static [Choice];
}

/// The inherent `choice`, `name`, `label` and `from_name` of an enumerated setting, read from
/// its [`Choices`].
macro_rules! named_by_choices {
    ($t:ty) => {
        impl $t {
            /// What this value is called ([`Choices::CHOICES`]).
            pub fn choice(self) -> &'static Choice {
                &<$t as Choices>::CHOICES[self as usize]
            }

            /// The name as typed on the command line (and as JSON writes it).
            pub fn name(self) -> &'static str {
                self.choice().name
            }

            /// What a reader calls it.
            pub fn label(self) -> &'static str {
                self.choice().label
            }

            /// The value named `name` as typed.
            pub fn from_name(name: &str) -> Option<$t> {
                <$t as Choices>::ALL
                    .iter()
                    .copied()
                    .find(|v| v.name() == name)
            }
        }
    };
}

/// The time-stepping method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Integrator {
    /// Explicit Euler with loads refreshed every `refresh` steps (PHYSICS.md section 5).
    Euler,
    /// Classical fourth-order Runge–Kutta with loads evaluated at every stage (`refresh` unused).
    Rk4,
}

impl Choices for Integrator {
    const ALL: &'static [Integrator] = &[Integrator::Euler, Integrator::Rk4];
    const CHOICES: &'static [Choice] = &[
        Choice {
            name: "euler",
            label: "Euler",
            help: "Explicit Euler with held loads (PHYSICS.md, the default)",
        },
        Choice {
            name: "rk4",
            label: "RK4",
            help: "Fourth-order Runge–Kutta, loads at every stage",
        },
    ];
}

named_by_choices!(Integrator);

/// The physics model a flight is flown with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// Hess's gyroscopic model with phase-averaged loads (PHYSICS.md sections 3–5): the default.
    #[default]
    Hess,
    /// The rigid body with loads at the instant (PHYSICS.md section 10): an adaptive step by
    /// default, or RK4 at a fixed Δt that resolves the spin ([`RigidStep`]); `phases`, `refresh`
    /// and `integrator` unused.
    Rigid,
}

impl Choices for Model {
    const ALL: &'static [Model] = &[Model::Hess, Model::Rigid];
    const CHOICES: &'static [Choice] = &[
        Choice {
            name: "hess",
            label: "Hess",
            help: "Hess's gyroscopic model, loads averaged over a revolution (the default)",
        },
        Choice {
            name: "rigid",
            label: "rigid body",
            help: "The rigid body, loads at the instant (PHYSICS.md section 10); Δt 1e-4 s unless --dt",
        },
    ];
}

named_by_choices!(Model);

/// The arm wake: whether the arms fly through the air their own thrust pushes (PHYSICS.md
/// section 11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Inflow {
    /// No induced flow: sections 3–10 exactly (the default).
    #[default]
    None,
    /// Glauert's momentum inflow with Pitt & Peters's fore–aft gradient.
    Momentum,
}

impl Choices for Inflow {
    const ALL: &'static [Inflow] = &[Inflow::None, Inflow::Momentum];
    const CHOICES: &'static [Choice] = &[
        Choice {
            name: "none",
            label: "no arm wake",
            help: "No induced flow: each arm meets undisturbed air (the paper's model, the default)",
        },
        Choice {
            name: "momentum",
            label: "arm wake: momentum inflow",
            help: "Glauert's momentum inflow through the spin disc, with Pitt & Peters's fore–aft gradient",
        },
    ];
}

named_by_choices!(Inflow);

impl Inflow {
    /// Whether it is the default, [`Inflow::None`].
    pub fn is_none(&self) -> bool {
        *self == Inflow::None
    }

    /// The other setting: what a toggle turns it into.
    pub fn toggled(self) -> Inflow {
        match self {
            Inflow::None => Inflow::Momentum,
            Inflow::Momentum => Inflow::None,
        }
    }
}

/// How the rigid-body model steps through a flight (PHYSICS.md section 10's integration, or an
/// adaptive step that agrees with it). Hess's model does not use it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RigidStep {
    /// Classic RK4 at the fixed step `dt_s`, exactly as section 10 writes it: what `--dt` gives.
    #[default]
    Fixed,
    /// Bogacki and Shampine's embedded Runge–Kutta pair 3(2) with error control, its step chosen
    /// as the flight goes and its samples on the same 0.01 s grid by each step's interpolant
    /// ([`crate::sim::rigid::adaptive`]); `dt_s` is not used. The rigid model's default
    /// ([`SimConfig::rigid`]).
    Adaptive,
}

impl RigidStep {
    /// Whether it is the fixed step (what a configuration without the field means).
    pub fn is_fixed(&self) -> bool {
        *self == RigidStep::Fixed
    }
}

/// The named step settings of PHYSICS.md section 5.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Preset {
    /// Δt = 0.01 s, N = 12, refresh = 10.
    Coarse,
    /// Δt = 0.005 s, N = 32, refresh = 3: the more trustworthy.
    Fine,
}

impl Choices for Preset {
    const ALL: &'static [Preset] = &[Preset::Coarse, Preset::Fine];
    const CHOICES: &'static [Choice] = &[
        Choice {
            name: "coarse",
            label: "coarse",
            help: "Δt 0.01 s, 12 spin phases, loads refreshed every 10 steps",
        },
        Choice {
            name: "fine",
            label: "fine",
            help: "Δt 0.005 s, 32 spin phases, loads refreshed every 3 steps",
        },
    ];
}

named_by_choices!(Preset);

/// How to simulate: step settings and the environment. Each field a user sets is an entry of
/// the settings' registry ([`crate::sim::SETTINGS`]), which holds its flag, its range and its
/// words, and checks it ([`SimConfig::validate`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SimConfig {
    /// Time step Δt (s).
    pub dt_s: f64,
    /// N, the spin phases per revolution over which loads are averaged.
    pub phases: usize,
    /// Loads are recomputed every `refresh` steps (Euler only).
    pub refresh: usize,
    /// Flight time limit t_max (s). Default 15 s.
    pub t_max_s: f64,
    /// The integrator. Default Euler.
    pub integrator: Integrator,
    /// Gravitational acceleration g (m/s²); 0 allowed. Default 9.81.
    pub gravity_m_s2: f64,
    /// Air density ρ (kg/m³). Default 1.2.
    pub air_density_kg_m3: f64,
    /// The least range (m) a flight must reach to count as a return: below it the flight
    /// [fell short](crate::sim::Return::FellShort). Default 10 m; 20 m is the Aussie-round minimum.
    pub min_range_m: f64,
    /// The physics model. Default [`Model::Hess`].
    pub model: Model,
    /// The arm wake (PHYSICS.md section 11). Default [`Inflow::None`]; left out of JSON when it
    /// is the default, so output without inflow stays as it was.
    #[serde(skip_serializing_if = "Inflow::is_none")]
    pub inflow: Inflow,
    /// How the rigid-body model steps: [`RigidStep::Adaptive`] for [`SimConfig::rigid`], else
    /// [`RigidStep::Fixed`] at `dt_s`; Hess's model does not use it. Left out of JSON when fixed,
    /// so a fixed-step flight's output stays as it was.
    #[serde(skip_serializing_if = "RigidStep::is_fixed")]
    pub rigid_step: RigidStep,
}

impl Default for SimConfig {
    /// The coarse preset, Euler, standard gravity, ρ = 1.2, t_max = 15 s.
    fn default() -> Self {
        SimConfig::preset(Preset::Coarse)
    }
}

impl SimConfig {
    /// A preset with the default environment.
    pub fn preset(preset: Preset) -> SimConfig {
        let (dt_s, phases, refresh) = match preset {
            Preset::Coarse => (0.01, 12, 10),
            Preset::Fine => (0.005, 32, 3),
        };
        SimConfig {
            dt_s,
            phases,
            refresh,
            t_max_s: DEFAULT_T_MAX_S,
            integrator: Integrator::Euler,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
            air_density_kg_m3: DEFAULT_AIR_DENSITY_KG_M3,
            min_range_m: DEFAULT_MIN_RANGE_M,
            model: Model::Hess,
            inflow: Inflow::None,
            rigid_step: RigidStep::Fixed,
        }
    }

    /// The rigid-body model with its default, adaptive step ([`RigidStep::Adaptive`]), and the
    /// default environment. `dt_s` is section 10's fixed step, [`DEFAULT_RIGID_DT_S`], the one
    /// the adaptive step agrees with; [`SimConfig::rigid_fixed`] flies it.
    pub fn rigid() -> SimConfig {
        SimConfig {
            rigid_step: RigidStep::Adaptive,
            ..SimConfig::rigid_fixed(DEFAULT_RIGID_DT_S)
        }
    }

    /// The rigid-body model at the fixed step `dt_s` (classic RK4, section 10 exactly: what
    /// `--model rigid --dt S` flies), and the default environment.
    pub fn rigid_fixed(dt_s: f64) -> SimConfig {
        SimConfig {
            dt_s,
            model: Model::Rigid,
            rigid_step: RigidStep::Fixed,
            ..SimConfig::preset(Preset::Coarse)
        }
    }

    /// Whether it flies the rigid model's adaptive step.
    pub fn is_rigid_adaptive(&self) -> bool {
        self.model == Model::Rigid && self.rigid_step == RigidStep::Adaptive
    }

    /// The preset these step settings are, if any (Hess's model only).
    pub fn preset_name(&self) -> Option<Preset> {
        if self.model != Model::Hess {
            return None;
        }
        Preset::ALL.iter().copied().find(|p| {
            let q = SimConfig::preset(*p);
            q.dt_s == self.dt_s && q.phases == self.phases && q.refresh == self.refresh
        })
    }
}
