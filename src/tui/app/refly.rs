//! Saving and flying again: the status line after a save and the command (with the model's
//! flags, in [`crate::present::Refly`]'s words) that flies the saved files again.

use crate::present::{Refly, ThrowGiven};

use super::message::{Effect, SavedFiles};
use super::model::App;
use super::status::StatusKind;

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
        let command = self.refly(files).simulate_command();
        Some(format!(
            "boomsim: saved {written}
fly it again: {command}"
        ))
    }

    /// The command that flies saved files with the current simulation settings.
    pub fn refly_command(&self, files: &SavedFiles) -> String {
        self.refly(files).ui_command()
    }

    /// The saved files and the settings on screen, as a re-fly command: the design file when
    /// one was saved (it holds the tuning), else the design as it was opened.
    fn refly<'a>(&'a self, files: &'a SavedFiles) -> Refly<'a> {
        Refly {
            design: files.design.as_deref().unwrap_or(&self.design_source),
            throw: ThrowGiven::File(&files.throw),
            tunes: Vec::new(),
            config: &self.config,
        }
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
