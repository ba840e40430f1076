//! File I/O at the application edge: designs and throws loaded by built-in name or path, and
//! atomic writes. The physics modules never touch the filesystem; the CLI and the terminal UI
//! come through here.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result, bail};

use crate::design::{Design, builtin};
use crate::sim::Throw;

/// Reads a design: a built-in name, or else a file path.
pub fn load_design(name_or_path: &str) -> Result<Design> {
    if let Some(d) = Design::builtin(name_or_path) {
        return Ok(d);
    }
    let path = Path::new(name_or_path);
    if !path.exists() {
        bail!(
            "no design `{name_or_path}`: not a built-in design ({}) and no such file",
            builtin::NAMES.join(", ")
        );
    }
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read design file {}", path.display()))?;
    Ok(Design::from_toml(&path.display().to_string(), &text)?)
}

/// Reads a throw file.
pub fn load_throw(path: &str) -> Result<Throw> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read throw file {path}"))?;
    Ok(Throw::from_toml(path, &text)?)
}

/// A temporary file holding `bytes`, in the folder of `path` so that it can be renamed onto it.
fn staged(path: &Path, bytes: &[u8]) -> Result<tempfile::NamedTempFile> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if path.is_dir() {
        bail!("cannot write {}: it is a folder", path.display());
    }
    let mut builder = tempfile::Builder::new();
    builder.prefix(".boomsim-");
    // tempfile makes owner-only files; the renamed result should be an ordinary file (0o666 less
    // the umask), like one the user's other tools write.
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    let mut tmp = builder
        .tempfile_in(dir)
        .with_context(|| format!("cannot write in {}", dir.display()))?;
    tmp.write_all(bytes)
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(tmp)
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so that a
/// failure never leaves a partial file behind. An existing file at `path` is replaced.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    staged(path, bytes)?
        .persist(path)
        .map_err(|e| e.error)
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// Writes `bytes` to a new file at `path`, atomically, refusing to replace an existing file.
pub fn write_new_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    staged(path, bytes)?
        .persist_noclobber(path)
        .map_err(|e| e.error)
        .with_context(|| format!("cannot write {} (it may exist already)", path.display()))?;
    Ok(())
}
