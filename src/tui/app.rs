//! The terminal UI's model and its update: the [`App`] state, the [`Message`]s that change it,
//! and [`App::update`], which never touches the terminal or the filesystem.
//!
//! Changing the throw or the tuning only marks the flight stale. The flights themselves are
//! [`Job`]s ([`jobs`]): [`App::next_job`] hands out the one the screen needs next (the flight of
//! the current state first, then the one-step preview), anything may run it (the event loop's
//! worker thread, or [`App::settle`] in place), and [`App::accept`] takes the result, dropping it
//! if the state has moved on meanwhile. So a long flight never blocks a key, and holding a key
//! down never queues up flights of states already left behind.
//!
//! Every change of the throw, the tuning or the preset is recorded for undo (`u`) and redo
//! (Ctrl-R) (`history`). Questions (quit with unsaved changes, remove all tuning), the
//! typed-value prompt and the help are [`Overlay`]s; Esc closes them and never quits. Saving and
//! suspending are [`Effect`]s that the event loop performs.
//!
//! The model never imports the view: what it must know of the screen (the room for a map, the
//! field plot's view of the flight) arrives after each draw as [`Drawn`], handed in by the event
//! loop ([`Message::Drawn`]); clicks arrive as [`Target`]s the event loop found through the
//! layout.
//!
//! The rooms, from the bottom up. What the model is made of: [`state`] (the tab, and what undo
//! restores), [`overlay`] (what is drawn over the screen: help, prompt, question, a search's
//! answer), [`status`] (the status line's kinds), [`preview`] (the one-step preview and the best
//! step), [`message`] (what the user asks for, and what a click lands on), [`jobs`] (the
//! flights, maps and searches and their pool), [`slots`] (the jobs out, one slot per kind),
//! [`tabs`] (each tab's own state: the Throw tab's, the Tuning tab's, the Map tab's), `history`
//! (undo and redo), [`other_model`] (the other model's flight after `m`) and [`geometry`] (what
//! the model knows of the screen as last drawn). Then [`model`] (the [`App`] itself), and what changes it:
//! `update` (a message), `schedule` (the jobs handed out, their results taken), `map_tab` (the
//! Map tab's maps and moves), [`mouse`] (clicks and the wheel), `refly` (saving, and the command
//! that flies saved files again), `settings` (the arm wake, the hand, the event), [`tuning_tab`]
//! and [`tuning_search`] (the Tuning tab and its `f`).

pub mod geometry;
mod history;
pub mod jobs;
mod map_tab;
pub mod message;
pub mod model;
pub mod mouse;
pub mod other_model;
pub mod overlay;
pub mod preview;
mod refly;
mod schedule;
mod settings;
pub mod slots;
pub mod state;
pub mod status;
pub mod tabs;
#[cfg(test)]
mod tests;
pub mod tuning_search;
pub mod tuning_tab;
mod update;

pub use geometry::Drawn;
pub use jobs::{
    BatchOutcome, BatchTask, FORGIVENESS_THROWS, FlightJob, Job, JobKind, JobResult, SearchJob,
    SharedSimulator, forgiveness_spec,
};
pub use message::{Effect, Message, SavedFiles, Target};
pub use model::App;
pub use other_model::OtherModel;
pub use overlay::{Found, FoundTuning, Overlay, Prompt, Question};
pub use preview::{BestStep, Preview, PreviewKey, StepOutcome, THROWER_CONTROLS};
pub use state::{Panel, State};
pub use status::{StatusKind, WELCOME};
pub use tabs::{MapTab, TUNING_ROWS, ThrowTab, TuningTab};
