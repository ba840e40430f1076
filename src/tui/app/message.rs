//! What the user asks for ([`Message`]; a click names what it landed on, a [`Target`]) and what
//! the event loop does on the model's behalf ([`Effect`]).

use crate::design::Param;

use super::geometry::Drawn;
use super::state::Panel;

/// Something the user asked for.
#[derive(Debug, Clone, PartialEq)]
pub enum Message {
    /// Select the row above.
    SelectPrevious,
    /// Select the row below.
    SelectNext,
    /// Move the selected slider by this many fine steps (or coarse steps).
    Adjust {
        /// Signed number of steps.
        steps: i32,
        /// Coarse steps instead of fine ones.
        coarse: bool,
    },
    /// Show the next panel (throw → tuning → map → throw).
    SwitchPanel,
    /// Show the previous panel (Shift-Tab).
    PreviousPanel,
    /// Show this panel (1, 2, 3).
    ShowPanel(Panel),
    /// Tune the previous arm.
    PreviousArm,
    /// Tune the next arm.
    NextArm,
    /// Switch the step preset between coarse and fine.
    TogglePreset,
    /// Switch the physics model between Hess's and the rigid body.
    ToggleModel,
    /// Switch the arm wake (PHYSICS.md section 11) between no inflow and the momentum inflow.
    ToggleInflow,
    /// Throw with the other hand: the left-handed flight is the right-handed one mirrored.
    ToggleHand,
    /// Score the next competition event in the flight box (and search for it with `f`), or none.
    CycleEvent,
    /// Back to the throw the UI started with.
    ResetThrow,
    /// Back to the untuned design (asks first).
    ResetTuning,
    /// Undo the last change.
    Undo,
    /// Redo the last change undone.
    Redo,
    /// Save the throw (and the tuned design) to files.
    Save,
    /// Show or hide the help overlay.
    ToggleHelp,
    /// Switch between Unicode plots and plain ASCII.
    ToggleAscii,
    /// Keep the field plot's scale as it is now, or let it follow the flight again.
    ToggleZoomLock,
    /// Search the throw that is caught at your feet (layover, aim and angle to the wind free).
    Find,
    /// The Map tab: sweep the next (or previous) slider along axis 0 (across) or 1 (up).
    MapAxis {
        /// 0: the x axis; 1: the y axis.
        axis: usize,
        /// The next slider (true) or the previous one.
        forward: bool,
    },
    /// Open the typed-value prompt on the selected slider.
    OpenPrompt,
    /// A character typed into the prompt.
    PromptChar(char),
    /// Backspace in the prompt.
    PromptBackspace,
    /// Enter in the prompt: check the value and set it.
    PromptSubmit,
    /// Esc: close the help, the prompt or a question. Never quits.
    Close,
    /// Yes to the question asked.
    Yes,
    /// Save, then quit (an answer to the quit question).
    SaveAndQuit,
    /// Leave the UI (asks first when there are unsaved changes; a second time, leaves).
    Quit,
    /// Suspend to the shell (Ctrl-Z); `fg` comes back.
    Suspend,
    /// A left click on something clickable (the event loop finds it through the layout).
    Click(Target),
    /// A mouse wheel turn, over something clickable or not.
    Wheel {
        /// What the pointer is over.
        target: Option<Target>,
        /// One step up (true) or down.
        up: bool,
    },
    /// The outcome of a save: the files written and the command that flies them again, or the
    /// error.
    Saved(Result<SavedFiles, String>),
    /// The screen as the view just drew it (sent by the event loop after each draw).
    Drawn(Drawn),
}

/// What a click landed on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// A tab.
    Tab(Panel),
    /// A slider-panel row, and where along its gauge (0 to 1), if on the gauge.
    Row {
        /// The row (throw: [`ThrowParam::ALL`](crate::throw::ThrowParam::ALL); tuning: 0 the
        /// arm chooser, then the adjustments).
        row: usize,
        /// The fraction along the gauge.
        gauge: Option<f64>,
    },
    /// A cell of the Map tab's map: the values of its two axes there (across, then up).
    MapCell {
        /// Each axis and its value at the cell.
        values: [(Param, f64); 2],
    },
}

/// The files of a save, as the status line names them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SavedFiles {
    /// The throw file.
    pub throw: String,
    /// The tuned design file, when the boomerang was tuned.
    pub design: Option<String>,
}

/// Work the event loop does on the model's behalf (the model itself does no I/O).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Effect {
    /// Write the current throw (and tuned design) to new files, then send [`Message::Saved`].
    Save,
    /// Give the terminal back to the shell and stop until `fg`, then redraw everything.
    Suspend,
    /// The screen as drawn changes what is needed (the map's room): hand out the jobs and draw
    /// again before waiting for a key.
    Reschedule,
}
