//! Standard output for the commands' reports: written in one piece, and never a panic. A reader
//! that closed the pipe (`boomsim simulate --format csv | head -1`) ends the output quietly, as
//! `head` expects; any other failure (a full disk) is an error.

use std::io::{ErrorKind, Write};

use anyhow::{Context, Result};

/// Writes `text` to standard output and flushes it.
pub fn print(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        other => other.context("cannot write to standard output"),
    }
}
