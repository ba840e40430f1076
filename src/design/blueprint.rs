//! The blueprint: the design file a design was cut from, as read and with the shape values set
//! since ([`super::shape`]), kept so that the arms can be cut again and the design written back
//! with its plan form (`writer`).

use std::sync::Arc;

use super::file::DesignSpec;
use super::tuning::Tuning;

/// The design file a design was read from, kept so that its shape can be set and the arms cut
/// again, and so that it can be written back with its plan form ([`super::Design::to_design_file`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignOrigin {
    /// The file's path or the built-in design's name, for messages.
    pub file: String,
    /// The file as read, with the shape values set since.
    pub spec: DesignSpec,
    /// The file's text as read: its comments are kept, and its description rebuilt from the
    /// values when it was made from them, when the design is written back.
    pub text: Arc<str>,
    /// The arm tunings applied to the cut design since, in order (replayed after a new cut).
    pub tunings: Vec<Tuning>,
}
