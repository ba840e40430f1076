//! Standard output and standard error for the commands, without panics: `print!` panics when
//! standard output is a closed pipe or a full disk, these return the error instead.
//!
//! A closed pipe (`boomsim simulate --format csv | head -1`) is not a failure: the reader has
//! what it wanted. It becomes [`StdoutClosed`], which `main` turns into a quiet exit with status
//! 0, as `head`, `grep -q` and shells with `pipefail` expect. Any other write error (a full disk,
//! `> /dev/full`) is an error with exit status 1.

use std::io::{self, BufWriter, Write};

use anyhow::Result;

/// Standard output was closed by its reader before everything was written.
#[derive(Debug, thiserror::Error)]
#[error("standard output was closed before everything was written")]
pub struct StdoutClosed;

/// Writes to standard output (locked, buffered) whatever `write` produces, then flushes.
pub fn write_stdout(write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> Result<()> {
    let stdout = io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    let result = write(&mut out).and_then(|()| out.flush());
    // Whatever the buffer still holds after an error is dropped, not written again.
    let (_, _) = out.into_parts();
    match result {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Err(StdoutClosed.into()),
        Err(e) => Err(anyhow::Error::new(e).context("cannot write to standard output")),
    }
}

/// Writes `text` to standard output (see [`write_stdout`]).
pub fn print(text: &str) -> Result<()> {
    write_stdout(|w| w.write_all(text.as_bytes()))
}

/// Writes a line to standard error, ignoring failure: there is nowhere left to report it.
pub fn eprint_line(line: &str) {
    let mut err = io::stderr().lock();
    let _ = writeln!(err, "{line}");
}

/// Where a batch command's output goes, and writes it there: `--out` if given; else a figure
/// (`image`) into `output/<default_name>.<png|svg>`, the folder created as needed, and its path
/// printed; else standard output.
pub fn write_report(
    out: Option<&std::path::Path>,
    image: bool,
    png: bool,
    default_name: impl FnOnce() -> String,
    bytes: &[u8],
) -> Result<()> {
    let path = match (out, image) {
        (Some(p), _) => Some(p.to_path_buf()),
        (None, true) => {
            let dir = std::path::Path::new("output");
            crate::files::prepare_folder(dir, "the figure")?;
            let ext = if png { "png" } else { "svg" };
            Some(dir.join(format!("{}.{ext}", default_name())))
        }
        (None, false) => None,
    };
    match path {
        Some(path) => {
            crate::files::write_out(&path, |w| w.write_all(bytes))?;
            if image {
                print(&format!("{}\n", path.display()))?;
            }
            Ok(())
        }
        None => write_stdout(|w| w.write_all(bytes)),
    }
}
