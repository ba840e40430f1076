//! The model settings in words: what a model and the sides of a comparison are called, the
//! steps and the settings in a sentence, the flags that give them, and the one command that
//! flies a throw again with every setting that changes its result (for `solve`'s report and the
//! terminal UI's save alike). What each setting is called, its part of the sentence and its
//! flag are the registry's ([`crate::sim::SETTINGS`]); here they are put together.

use std::fmt::Write as _;

use crate::sim::rigid::{self, adaptive};
use crate::sim::{Inflow, Integrator, Model, Preset, RigidStep, SimConfig, settings_in_order};
use crate::throw::{THROW_PARAMS, Throw, ThrowParam};
use crate::units::fmt_num;

/// What a model is called beside another: `Hess`, `rigid body`.
pub fn model_label(model: Model) -> &'static str {
    model.label()
}

/// What the two sides of a comparison are called when the user names them not: their models
/// (`Hess`, `rigid body`) and, when both fly one model, what else tells them apart — the arm
/// wake (`Hess, momentum inflow`), the preset or Δt, and failing all that `(a)` and `(b)`.
pub fn side_labels(configs: &[SimConfig; 2]) -> [String; 2] {
    let [a, b] = configs;
    let mut labels = configs.map(|c| model_label(c.model).to_string());
    if a.model != b.model {
        return labels;
    }
    let steps = |c: &SimConfig| match (c.model, c.preset_name()) {
        (Model::Hess, Some(p)) => p.name().to_string(),
        (Model::Rigid, _) if c.is_rigid_adaptive() => "adaptive step".to_string(),
        _ => format!("Δt {} s", fmt_num(c.dt_s)),
    };
    for (label, c) in labels.iter_mut().zip(configs) {
        if a.inflow != b.inflow && !c.inflow.is_none() {
            label.push_str(&format!(", {} inflow", c.inflow.name()));
        }
        if (a.dt_s, a.phases, a.refresh, a.integrator, a.rigid_step)
            != (b.dt_s, b.phases, b.refresh, b.integrator, b.rigid_step)
        {
            label.push_str(&format!(", {}", steps(c)));
        }
    }
    if labels[0] == labels[1] {
        labels[0].push_str(" (a)");
        labels[1].push_str(" (b)");
    }
    labels
}

/// The steps in short, for a screen's row and a status line: `Δt 0.01 s, 12 spin phases` for
/// Hess's model, `rigid model, adaptive step` (or `rigid model, Δt 0.0001 s` at a fixed step) for
/// the rigid body.
pub fn steps_words(c: &SimConfig) -> String {
    match c.model {
        Model::Rigid => format!("rigid model, {}", rigid_step_words(c)),
        Model::Hess => format!("Δt {} s, {} spin phases", c.dt_s, c.phases),
    }
}

/// The rigid model's step in short: `adaptive step`, or `Δt 0.0001 s` at a fixed step.
pub fn rigid_step_words(c: &SimConfig) -> String {
    match c.rigid_step {
        RigidStep::Adaptive => "adaptive step".to_string(),
        RigidStep::Fixed => format!("Δt {} s", c.dt_s),
    }
}

/// What the rigid model's adaptive step does and guarantees, for the model line: the pair, its
/// tolerance, and its tested agreement with section 10's fixed step.
fn adaptive_step_words() -> String {
    format!(
        "adaptive step: Bogacki–Shampine 3(2) at tolerance {}, tested within 1 mm of RK4 at Δt {} s",
        fmt_num(adaptive::TOLERANCE),
        rigid::DEFAULT_DT_S
    )
}

/// The model, its steps and environment, and the inflow when one is on, in one sentence: what a
/// report's `model` line says. Under Euler the loads are held for `refresh` steps; under RK4 they
/// are evaluated at every stage, so `refresh` is not named. After the steps, each setting's own
/// part ([`crate::sim::SentencePart`]), in their order.
pub fn settings_words(c: &SimConfig) -> String {
    let mut words = if c.is_rigid_adaptive() {
        format!(
            "rigid body ({}; loads at the instant)",
            adaptive_step_words()
        )
    } else if c.model == Model::Rigid {
        format!("rigid body (Δt {} s, RK4, loads at the instant)", c.dt_s)
    } else {
        let preset = c
            .preset_name()
            .map_or("custom".to_string(), |p| p.name().to_string());
        let integration = match c.integrator {
            Integrator::Euler => {
                format!("loads every {} steps, {}", c.refresh, c.integrator.label())
            }
            Integrator::Rk4 => format!("{}, loads at every stage", c.integrator.label()),
        };
        format!("{preset} ({}, {integration})", steps_words(c))
    };
    for setting in settings_in_order(|s| s.sentence.map(|p| p.place)) {
        if let Some(part) = setting.sentence.and_then(|p| (p.text)(c)) {
            let _ = write!(words, ", {part}");
        }
    }
    words
}

/// What a figure's header says of the settings that change a flight's numbers, nothing for the
/// defaults, in the text report's words: the model when it is the rigid body (`rigid body`, with
/// its `Δt` when not its default), the preset when it is not coarse (`preset fine`, or the steps
/// when no preset matches), RK4 when asked for, and the arm wake when it is on (`arm wake:
/// momentum inflow`).
pub fn figure_settings_parts(c: &SimConfig) -> Vec<String> {
    let mut parts = Vec::new();
    match c.model {
        Model::Rigid => {
            parts.push(model_label(Model::Rigid).to_string());
            if c.dt_s != SimConfig::rigid().dt_s {
                parts.push(format!("Δt {} s", fmt_num(c.dt_s)));
            }
        }
        Model::Hess => {
            match c.preset_name() {
                Some(Preset::Coarse) => {}
                Some(p) => parts.push(format!("preset {}", p.name())),
                None => parts.push(steps_words(c)),
            }
            if c.integrator == Integrator::Rk4 {
                parts.push(c.integrator.label().to_string());
            }
        }
    }
    if !c.inflow.is_none() {
        parts.push(inflow_words(c.inflow).to_string());
    }
    parts
}

/// Built-in designs that fly one path (to rounding, 1e-9 m) under Hess's model without the arm
/// wake: hex6 is two tri3s joined at 60° (twice the loads, the mass and the inertia), and Hess's
/// loads are the mean over a revolution, so the two fly alike (tested: `figures_print`). With
/// the arm wake, or as rigid bodies, they part.
pub const FLY_ALIKE_UNDER_HESS: [(&str, &str); 1] = [("tri3", "hex6")];

/// A one-line note for a figure's header when the flight shown is one that another built-in
/// design flies too (`hex6 flies this same path: two tri3s joined, without the arm wake`), so
/// that a reader who sees two figures alike does not suspect a defect; `None` otherwise. The
/// boomerang is matched against the built-ins' own, so a design file that changes them gets no
/// note.
pub fn twin_note(boomerang: &crate::design::Boomerang, c: &SimConfig) -> Option<String> {
    if c.model != Model::Hess || !c.inflow.is_none() {
        return None;
    }
    // The built-ins' boomerangs, made once a process.
    static TWINS: std::sync::OnceLock<Vec<(&str, crate::design::Boomerang)>> =
        std::sync::OnceLock::new();
    let twins = TWINS.get_or_init(|| {
        FLY_ALIKE_UNDER_HESS
            .iter()
            .flat_map(|(a, b)| [*a, *b])
            .filter_map(|n| crate::design::Design::builtin(n).map(|d| (n, d.boomerang())))
            .collect()
    });
    let is = |name: &str| twins.iter().any(|(n, b)| *n == name && b == boomerang);
    FLY_ALIKE_UNDER_HESS.iter().find_map(|(a, b)| {
        let (other, why) = if is(a) {
            (b, format!("{b} is two {a}s joined"))
        } else if is(b) {
            (a, format!("{b} is two {a}s joined"))
        } else {
            return None;
        };
        Some(format!(
            "{other} flies this same path under Hess's model without the arm wake ({why})"
        ))
    })
}

/// The arm wake's setting in a reader's words: `no arm wake`, `arm wake: momentum inflow`.
pub fn inflow_words(inflow: Inflow) -> &'static str {
    inflow.label()
}

/// The command-line flags that give `config`, nothing for a default: each setting's
/// ([`crate::sim::ReflyFlag`]) in their order: `--model rigid`, a preset (or Δt, the spin phases
/// and the refresh when no preset matches), `--inflow`, `--min-range`, `--integrator`,
/// `--gravity`, `--air-density`, `--t-max`. Each value is written in Rust's shortest round-trip
/// form, so the flags give back the same bits.
pub fn model_flags(config: &SimConfig) -> Vec<String> {
    settings_in_order(|s| Some(s.refly.place))
        .iter()
        .filter_map(|s| s.refly_flag(config))
        .collect()
}

/// Where a re-fly command takes its throw from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ThrowGiven<'a> {
    /// A throw file: `--throw PATH`.
    File(&'a str),
    /// Every value of the throw as a flag, under its registry name, to the bit.
    Values(&'a Throw),
    /// The design file's own sample throw: no throw flag.
    InDesign,
}

/// The command that flies a throw again with every setting that changes its result: the design
/// as given, the throw, the tuning values on top of the design, and the model's flags.
#[derive(Debug, Clone, PartialEq)]
pub struct Refly<'a> {
    /// The design as the command line names it: a built-in name or a file.
    pub design: &'a str,
    /// The throw.
    pub throw: ThrowGiven<'a>,
    /// Tuning values on top of the design, as `--tune` takes them (`dingle.twist=1.5`), in order.
    pub tunes: Vec<String>,
    /// The simulation settings.
    pub config: &'a SimConfig,
}

impl Refly<'_> {
    /// `boomsim simulate …`: prints the flight.
    pub fn simulate_command(&self) -> String {
        self.command("boomsim simulate")
    }

    /// `boomsim …`: opens the terminal UI on it.
    pub fn ui_command(&self) -> String {
        self.command("boomsim")
    }

    fn command(&self, program: &str) -> String {
        let mut c = format!("{program} --design {}", self.design);
        match self.throw {
            ThrowGiven::File(path) => {
                let _ = write!(c, " --throw {path}");
            }
            ThrowGiven::Values(throw) => {
                // Every value under its registry name. The throw holds the stand-up and the
                // layover is derived from it (90° − stand-up), so the stand-up is written, which
                // keeps every bit; the layover would be one rounding away.
                for info in THROW_PARAMS
                    .iter()
                    .filter(|i| i.param != ThrowParam::Layover)
                {
                    let _ = write!(c, " --{} {}", info.meta.name, (info.get)(throw));
                }
                if !throw.hand.is_right() {
                    let _ = write!(c, " --hand {}", throw.hand.name());
                }
            }
            ThrowGiven::InDesign => {}
        }
        for t in &self.tunes {
            let _ = write!(c, " --tune {t}");
        }
        for flag in model_flags(self.config) {
            let _ = write!(c, " {flag}");
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_figure_names_the_model_the_wake_and_the_preset_only_when_not_the_defaults() {
        assert!(figure_settings_parts(&SimConfig::default()).is_empty());
        let wake = SimConfig {
            inflow: Inflow::Momentum,
            ..SimConfig::default()
        };
        assert_eq!(figure_settings_parts(&wake), ["arm wake: momentum inflow"]);
        let fine = SimConfig {
            inflow: Inflow::Momentum,
            ..SimConfig::preset(Preset::Fine)
        };
        assert_eq!(
            figure_settings_parts(&fine),
            ["preset fine", "arm wake: momentum inflow"]
        );
        assert_eq!(figure_settings_parts(&SimConfig::rigid()), ["rigid body"]);
    }

    #[test]
    fn the_default_settings_need_no_flags_and_each_other_setting_one() {
        assert!(model_flags(&SimConfig::default()).is_empty());
        let c = SimConfig {
            gravity_m_s2: 9.7,
            t_max_s: 20.0,
            ..SimConfig::default()
        };
        assert_eq!(model_flags(&c), ["--gravity 9.7", "--t-max 20"]);
        let mut rigid = SimConfig::rigid();
        rigid.min_range_m = 20.0;
        assert_eq!(model_flags(&rigid), ["--model rigid", "--min-range 20"]);
        // The fixed step is named even at its default Δt: without --dt the step is adaptive.
        assert_eq!(
            model_flags(&SimConfig::rigid_fixed(1e-4)),
            ["--model rigid", "--dt 0.0001"]
        );
        let custom = SimConfig {
            dt_s: 0.002,
            ..SimConfig::default()
        };
        assert_eq!(
            model_flags(&custom)[..3],
            [
                "--dt 0.002".to_string(),
                format!("--phases {}", custom.phases),
                format!("--refresh {}", custom.refresh)
            ]
        );
    }

    #[test]
    fn a_refly_command_names_the_throw_the_tuning_and_the_settings() {
        let throw = crate::design::Design::builtin("classic2d")
            .and_then(|d| d.throw)
            .expect("classic2d's sample throw");
        let config = SimConfig {
            min_range_m: 12.0,
            ..SimConfig::default()
        };
        let refly = Refly {
            design: "classic2d",
            throw: ThrowGiven::File("t.toml"),
            tunes: vec!["all.twist=1.5".to_string()],
            config: &config,
        };
        assert_eq!(
            refly.simulate_command(),
            "boomsim simulate --design classic2d --throw t.toml --tune all.twist=1.5 --min-range 12"
        );
        assert!(
            refly
                .ui_command()
                .starts_with("boomsim --design classic2d --throw")
        );
        let values = Refly {
            throw: ThrowGiven::Values(&throw),
            tunes: Vec::new(),
            ..refly.clone()
        }
        .simulate_command();
        for info in THROW_PARAMS {
            let flag = format!(" --{} ", info.meta.name);
            assert_eq!(
                values.contains(&flag),
                info.param != ThrowParam::Layover,
                "{values}: {flag}"
            );
        }
        let in_design = Refly {
            throw: ThrowGiven::InDesign,
            ..refly
        };
        assert!(!in_design.simulate_command().contains("--throw"));
    }
}
