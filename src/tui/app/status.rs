//! The status line's kinds of message, and the opening one.

/// How the status line reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    /// Plain information.
    Info,
    /// Something worked (a save).
    Done,
    /// Something failed.
    Error,
}

/// The opening status line.
pub const WELCOME: &str = "←/→ change · ↑/↓ select · Enter type · u undo · ? help · q quit";
