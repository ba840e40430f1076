//! Undo and redo ([`History`]): every change of the throw, the tuning or the settings is recorded
//! with the state before it; undo gives that state back and keeps the one it leaves for redo.
//! (What a change did to the return is said once the flight is re-simulated: the model's
//! `changed`.)

use super::state::State;

/// One recorded change: the state before it, and what it was.
#[derive(Debug, Clone)]
pub(super) struct Change {
    pub(super) before: State,
    pub(super) what: String,
}

/// How many changes undo remembers.
const UNDO_DEPTH: usize = 1000;

/// The changes that can be undone, and those undone that can be redone.
#[derive(Debug, Clone, Default)]
pub(super) struct History {
    undo: Vec<Change>,
    redo: Vec<Change>,
}

impl History {
    /// Records `before`, the state before a change named `what`, for undo; a new change forgets
    /// what could be redone.
    pub(super) fn record(&mut self, before: State, what: &str) {
        self.undo.push(Change {
            before,
            what: what.to_string(),
        });
        if self.undo.len() > UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.redo.clear();
    }

    /// Undoes (`undo`) or redoes the last change, `now` being the state on screen: the change
    /// taken back (its state to restore), with `now` kept to go the other way. `None`: nothing
    /// to undo or redo.
    pub(super) fn step(&mut self, undo: bool, now: State) -> Option<Change> {
        let (from, to) = if undo {
            (&mut self.undo, &mut self.redo)
        } else {
            (&mut self.redo, &mut self.undo)
        };
        let change = from.pop()?;
        to.push(Change {
            before: now,
            what: change.what.clone(),
        });
        Some(change)
    }

    /// How many changes can be undone and redone.
    pub(super) fn counts(&self) -> (usize, usize) {
        (self.undo.len(), self.redo.len())
    }
}
