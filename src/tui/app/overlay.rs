//! What is drawn over the main screen and takes the keys ([`Overlay`]): the help, the
//! typed-value prompt, a question before work is lost, and a search's answer ([`Found`]) until it
//! is taken or discarded.

use crate::design::{Adjustments, Param};
use crate::sim::Flight;
use crate::study::solve::Solution;
use crate::throw::ThrowParam;

/// A question the UI asks before doing something that loses work.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Question {
    /// Quit although the throw or the tuning is not saved.
    Quit,
    /// Remove the tuning of every arm.
    RemoveTuning,
}

/// The typed-value prompt of a slider.
#[derive(Debug, Clone, PartialEq)]
pub struct Prompt {
    /// What has been typed.
    pub text: String,
    /// What is wrong with the last value entered, if anything.
    pub error: Option<String>,
}

/// What is drawn over the main screen, and takes the keys.
#[derive(Debug, Clone, PartialEq)]
pub enum Overlay {
    /// Nothing: the keys work the sliders.
    None,
    /// The help.
    Help,
    /// A typed value for the selected slider.
    Prompt(Prompt),
    /// A question, answered with y or n.
    Confirm(Question),
    /// The throw the search found: Enter takes it, Esc discards it.
    Found(Box<Found>),
}

/// The throw the search found, shown until taken (Enter) or discarded (Esc).
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// What the search found.
    pub solution: Solution,
    /// The free sliders, as searched.
    pub free: Vec<ThrowParam>,
    /// The found throw's flight, drawn in the field while the search's answer is asked.
    pub flight: Option<Flight>,
    /// A tuning search's answer (the Tuning tab's `f`): the tuning found, the throw held.
    pub tuning: Option<FoundTuning>,
}

/// What the Tuning tab's search (`tuning_search`) found, in the UI's terms.
#[derive(Debug, Clone, PartialEq)]
pub struct FoundTuning {
    /// The whole tuning found (the tuning on screen with the found changes).
    pub tuning: Adjustments,
    /// Each free value: the parameter, its value at the start and found (as the rows show it).
    pub values: Vec<(Param, f64, f64)>,
}
