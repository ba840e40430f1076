//! File I/O at the application edge: designs and throws loaded by built-in name or path, read
//! safely ([`read_input`]: regular files only, at most 1 MiB, never blocking), and outputs written
//! atomically ([`write_streamed`], [`write_set_atomically`]) through `.boomsim-*` temporaries that
//! never outlive the process ([`cleanup`]). The physics modules never touch the filesystem; the
//! CLI and the terminal UI come through here.

pub mod cleanup;
mod read;
mod write;

use std::path::Path;

use anyhow::{Result, bail};

use crate::design::{Design, builtin};
use crate::sim::Throw;

pub use cleanup::{exit_removing_temporaries, remove_temporaries_on_signals};
pub use read::{MAX_INPUT_BYTES, read_input};
pub use write::{
    check_target, missing_folders, prepare_folder, remove_empty_folders, write_atomically,
    write_new_atomically, write_out, write_set_atomically, write_streamed,
};

/// Reads a design: a built-in name, or else a file path.
pub fn load_design(name_or_path: &str) -> Result<Design> {
    if let Some(d) = Design::builtin(name_or_path) {
        return Ok(d);
    }
    let path = Path::new(name_or_path);
    // Nothing at all there (not even a dangling symlink): the name may be a misspelt built-in.
    if std::fs::symlink_metadata(path).is_err_and(|e| e.kind() == std::io::ErrorKind::NotFound) {
        bail!(
            "no design `{name_or_path}`: not a built-in design ({}) and no such file",
            builtin::NAMES.join(", ")
        );
    }
    let text = read_input(path, "design file")?;
    Ok(Design::from_toml(&path.display().to_string(), &text)?)
}

/// Reads a throw file.
pub fn load_throw(path: &str) -> Result<Throw> {
    let text = read_input(Path::new(path), "throw file")?;
    Ok(Throw::from_toml(path, &text)?)
}
