//! Saving and flying again: the status line after a save and the command (with the model's
//! flags) that flies the saved files again.

use crate::sim::{Model, Preset, SimConfig};

use super::{App, Effect, SavedFiles, StatusKind};

impl App {
    /// The status line for saved files: what was written and the whole command that flies
    /// them again with these settings.
    pub(super) fn saved_status(&self, verb: &str, files: &SavedFiles) -> String {
        let written = match &files.design {
            Some(d) => format!("{} and {d}", files.throw),
            None => files.throw.clone(),
        };
        format!(
            "{verb} {written} · fly again: {}",
            self.refly_command(files)
        )
    }

    /// What the shell is told on leaving, when anything was saved: the last files written and
    /// the `simulate` command that flies them again with these settings.
    pub fn farewell(&self) -> Option<String> {
        let (_, _, files) = self.last_save.as_ref()?;
        let written = match &files.design {
            Some(d) => format!("{} and {d}", files.throw),
            None => files.throw.clone(),
        };
        let command = self
            .refly_command(files)
            .replacen("boomsim ", "boomsim simulate ", 1);
        Some(format!(
            "boomsim: saved {written}
fly it again: {command}"
        ))
    }

    /// The command that flies saved files with the current simulation settings.
    pub fn refly_command(&self, files: &SavedFiles) -> String {
        let design = files.design.as_deref().unwrap_or(&self.design_source);
        let mut cmd = format!("boomsim --design {design} --throw {}", files.throw);
        for flag in model_flags(&self.config) {
            cmd.push(' ');
            cmd.push_str(&flag);
        }
        cmd
    }

    pub(super) fn save(&mut self) -> Option<Effect> {
        if let Some((t, u, files)) = &self.last_save
            && *t == self.throw
            && *u == self.tuning
        {
            let files = files.clone();
            self.status = self.saved_status("already saved as", &files);
            self.status_kind = StatusKind::Done;
            if self.quit_after_save {
                self.quit = true;
            }
            return None;
        }
        Some(Effect::Save)
    }
}

/// The command-line flags that give `config` (nothing for the defaults), so that a re-fly
/// command reproduces the screen.
pub fn model_flags(config: &SimConfig) -> Vec<String> {
    let default = SimConfig::default();
    let mut flags = Vec::new();
    if config.model == Model::Rigid {
        flags.push("--model rigid".to_string());
        if config.dt_s != SimConfig::rigid().dt_s {
            flags.push(format!("--dt {}", config.dt_s));
        }
    } else {
        hess_step_flags(config, &mut flags);
    }
    if !config.inflow.is_none() {
        flags.push(format!("--inflow {}", config.inflow.name()));
    }
    if config.min_range_m != default.min_range_m {
        flags.push(format!("--min-range {}", config.min_range_m));
    }
    if config.integrator != default.integrator && config.model == Model::Hess {
        flags.push("--integrator rk4".to_string());
    }
    if config.gravity_m_s2 != default.gravity_m_s2 {
        flags.push(format!("--gravity {}", config.gravity_m_s2));
    }
    if config.air_density_kg_m3 != default.air_density_kg_m3 {
        flags.push(format!("--air-density {}", config.air_density_kg_m3));
    }
    if config.t_max_s != default.t_max_s {
        flags.push(format!("--t-max {}", config.t_max_s));
    }
    flags
}

/// The step flags of Hess's model: a preset, or Δt, N and the refresh.
fn hess_step_flags(config: &SimConfig, flags: &mut Vec<String>) {
    match config.preset_name() {
        Some(Preset::Coarse) => {}
        Some(p) => flags.push(format!("--preset {}", p.name())),
        None => {
            flags.push(format!("--dt {}", config.dt_s));
            flags.push(format!("--phases {}", config.phases));
            flags.push(format!("--refresh {}", config.refresh));
        }
    }
}
