//! Undo and redo: every change of the throw, the tuning or the settings is recorded with the
//! state before it, and what it did to the return is said once the flight is re-simulated.

use super::App;
use super::state::State;

/// One recorded change: the state before it, and what it was.
#[derive(Debug, Clone)]
pub(super) struct Change {
    pub(super) before: State,
    pub(super) what: String,
}

/// How many changes undo remembers.
const UNDO_DEPTH: usize = 1000;

impl App {
    /// Records the state before a change, for undo.
    pub(super) fn record(&mut self, what: &str) {
        self.undo.push(Change {
            before: self.state(),
            what: what.to_string(),
        });
        if self.undo.len() > UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.redo.clear();
    }

    /// Notes a change of the simulated state for the status line.
    pub(super) fn changed(&mut self, what: String) {
        if self.summary_before.is_none() {
            self.summary_before = Some(self.flight().map(|f| f.summary));
        }
        self.change = Some(what);
    }

    pub(super) fn restore(&mut self, state: State) {
        if state.tuning != self.tuning {
            self.boomerang_stale = true;
        }
        self.throw = state.throw;
        self.tuning = state.tuning;
        self.config = state.config;
        self.flight_stale = true;
    }

    pub(super) fn undo_redo(&mut self, undo: bool) {
        let (from, verb) = if undo {
            (&mut self.undo, "undid")
        } else {
            (&mut self.redo, "redid")
        };
        let Some(change) = from.pop() else {
            self.info(if undo {
                "nothing to undo".to_string()
            } else {
                "nothing to redo".to_string()
            });
            return;
        };
        let back = Change {
            before: self.state(),
            what: change.what.clone(),
        };
        if undo {
            self.redo.push(back);
        } else {
            self.undo.push(back);
        }
        self.changed(format!("{verb} {}", change.what));
        self.restore(change.before);
    }
}
