//! Writing output files safely: atomically (a `.boomsim-*` temporary in the same folder, then a
//! rename), only over a regular file or a symlink, and a set of figures all or nothing.

use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use super::cleanup::{Temporary, rename_all};
use super::read::refuse_unless_regular;

/// The folder a file at `path` is written in.
fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// Refuses an output target that exists and is neither a regular file nor a symlink (a folder,
/// a FIFO, a device, a socket): renaming onto it would replace it, or fail half-way.
///
/// A symlink is not followed: the rename replaces the link itself by the new regular file and
/// leaves the file it pointed at untouched.
pub fn check_target(path: &Path) -> Result<()> {
    match fs::symlink_metadata(path) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e).with_context(|| format!("cannot write {}", path.display())),
        Ok(m) if m.file_type().is_symlink() => Ok(()),
        Ok(m) => refuse_unless_regular(&m)
            .map_err(|why| anyhow::anyhow!("cannot write {}: {why}", path.display())),
    }
}

/// Makes sure `dir` is a folder to write `what` into, creating it (and its parents) if missing.
pub fn prepare_folder(dir: &Path, what: &str) -> Result<()> {
    if dir.exists() && !dir.is_dir() {
        bail!(
            "cannot write {what} into {}: it is a file, not a folder",
            dir.display()
        );
    }
    fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the output folder {}", dir.display()))
}

/// The folders [`prepare_folder`] would create for `dir`, deepest first (empty when it exists).
pub fn missing_folders(dir: &Path) -> Vec<PathBuf> {
    dir.ancestors()
        .take_while(|d| !d.as_os_str().is_empty() && fs::symlink_metadata(d).is_err())
        .map(Path::to_path_buf)
        .collect()
}

/// Removes the folders of `created` (deepest first, as [`missing_folders`] lists them) that are
/// still empty: what a failed write leaves of the folders made for it.
pub fn remove_empty_folders(created: &[PathBuf]) {
    for d in created {
        if fs::remove_dir(d).is_err() {
            return;
        }
    }
}

/// Writes `path` atomically with whatever `write` produces: through a temporary file in the
/// same folder, flushed to disk, then renamed onto `path` (with `no_clobber`, refusing to
/// replace an existing file). A failure, or a signal, leaves neither a partial file nor the
/// temporary behind.
pub fn write_streamed(
    path: &Path,
    no_clobber: bool,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<()> {
    check_target(path)?;
    let dir = folder_of(path);
    let mut tmp =
        Temporary::file_in(dir).with_context(|| format!("cannot write in {}", dir.display()))?;
    let file = tmp.as_file_mut().expect("a temporary file");
    let written = (|| {
        let mut out = BufWriter::new(&mut *file);
        write(&mut out)?;
        out.flush()?;
        drop(out);
        file.sync_all()
    })();
    written.with_context(|| format!("cannot write {}", path.display()))?;
    tmp.persist(path, no_clobber).with_context(|| {
        if no_clobber {
            format!("cannot write {} (it may exist already)", path.display())
        } else {
            format!("cannot write {}", path.display())
        }
    })
}

/// Writes a command's `--out FILE`: its folder created if missing (as `render --out` does), the
/// temporaries removed should a signal interrupt the write, and the file written atomically
/// over a regular file or a symlink (see [`write_streamed`]).
pub fn write_out(path: &Path, write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        prepare_folder(dir, "the output")?;
    }
    super::cleanup::remove_temporaries_on_signals()
        .context("cannot watch for signals during the write")?;
    write_streamed(path, false, write)
}

/// Writes `bytes` to `path` atomically (see [`write_streamed`]); an existing regular file is
/// replaced.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    write_streamed(path, false, |w| w.write_all(bytes))
}

/// Writes `bytes` to a new file at `path`, atomically, refusing to replace an existing file.
pub fn write_new_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    write_streamed(path, true, |w| w.write_all(bytes))
}

/// An advisory lock on a folder, held (until dropped) while a boomsim process replaces a set of
/// files in it. On Unix the folder itself is locked (`flock` on its descriptor, released when the
/// descriptor closes, even if the process dies), so no lock file is left behind; elsewhere there
/// is no lock, and concurrent renders into one folder may mix their sets.
struct FolderLock(#[allow(dead_code)] Option<File>);

fn lock_folder(dir: &Path) -> Result<FolderLock> {
    #[cfg(unix)]
    {
        use std::os::fd::AsRawFd;
        let failed = || format!("cannot lock the folder {}", dir.display());
        let file = File::open(dir).with_context(failed)?;
        loop {
            // SAFETY: flock on a descriptor this function owns; no memory is involved.
            if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX) } == 0 {
                return Ok(FolderLock(Some(file)));
            }
            let err = io::Error::last_os_error();
            if err.kind() != io::ErrorKind::Interrupted {
                return Err(err).with_context(failed);
            }
        }
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(FolderLock(None))
    }
}

/// Writes a set of files (`name`, contents) into the folder `dir`, all or nothing: every file is
/// first written into a `.boomsim-*` staging folder inside `dir` and flushed to disk, every
/// target is checked, and only then is each renamed into place, under an advisory lock on `dir`
/// so that concurrent boomsim processes replace whole sets one after the other, never mixed.
/// A failure before the renames leaves `dir` as it was; the renames themselves do not fail once
/// the targets are checked (same folder, same filesystem). Returns the paths written, in order.
/// `dir` must exist (see [`prepare_folder`]).
pub fn write_set_atomically(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<Vec<PathBuf>> {
    let targets: Vec<PathBuf> = files.iter().map(|(name, _)| dir.join(name)).collect();
    for target in &targets {
        check_target(target)?;
    }
    let _lock = lock_folder(dir)?;
    let staging =
        Temporary::dir_in(dir).with_context(|| format!("cannot write in {}", dir.display()))?;
    for ((name, bytes), target) in files.iter().zip(&targets) {
        let staged = staging.path().join(name);
        (|| {
            let mut f = File::create(&staged)?;
            f.write_all(bytes)?;
            f.sync_all()
        })()
        .with_context(|| format!("cannot write {}", target.display()))?;
    }
    // Checked again under the lock: another process may have put something in the way.
    for target in &targets {
        check_target(target)?;
    }
    let renames: Vec<(PathBuf, PathBuf)> = files
        .iter()
        .zip(&targets)
        .map(|((name, _), target)| (staging.path().join(name), target.clone()))
        .collect();
    rename_all(&renames).map_err(|(target, e)| {
        anyhow::Error::new(e).context(format!("cannot write {}", target.display()))
    })?;
    drop(staging);
    Ok(targets)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names_in(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_set_is_written_whole_and_leaves_no_staging_behind() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("figs");
        prepare_folder(&out, "figures").unwrap();
        let files = vec![
            ("a.png".to_string(), b"A".to_vec()),
            ("b.png".to_string(), b"B".to_vec()),
        ];
        let written = write_set_atomically(&out, &files).unwrap();
        assert_eq!(written, [out.join("a.png"), out.join("b.png")]);
        assert_eq!(names_in(&out), ["a.png", "b.png"]);
        assert_eq!(fs::read(out.join("b.png")).unwrap(), b"B");
    }

    #[test]
    fn a_target_in_the_way_leaves_the_folder_as_it_was() {
        // Regression: a failure on the second figure used to leave the first one written.
        let dir = tempfile::tempdir().unwrap();
        fs::write(dir.path().join("a.png"), b"old").unwrap();
        fs::create_dir(dir.path().join("b.png")).unwrap();
        let files = vec![
            ("a.png".to_string(), b"A".to_vec()),
            ("b.png".to_string(), b"B".to_vec()),
        ];
        let msg = format!(
            "{:#}",
            write_set_atomically(dir.path(), &files).unwrap_err()
        );
        assert!(msg.contains("b.png: it is a folder, not a file"), "{msg}");
        assert_eq!(fs::read(dir.path().join("a.png")).unwrap(), b"old");
        assert_eq!(names_in(dir.path()), ["a.png", "b.png"]);
    }

    #[cfg(unix)]
    #[test]
    fn targets_that_are_not_regular_files_are_refused_and_symlinks_replaced() {
        use std::os::unix::fs::symlink;
        // Only checked, never written: a broken check run as root would replace /dev/null.
        let msg = format!("{:#}", check_target(Path::new("/dev/null")).unwrap_err());
        assert_eq!(
            msg,
            "cannot write /dev/null: it is a character device, not a file"
        );
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("fifo");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        let msg = format!("{:#}", write_atomically(&fifo, b"x").unwrap_err());
        assert!(msg.ends_with("it is a FIFO, not a file"), "{msg}");
        use std::os::unix::fs::FileTypeExt;
        assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
        // A symlink: the link is replaced by the new file; its target is left alone.
        let target = dir.path().join("target");
        fs::write(&target, b"keep").unwrap();
        let link = dir.path().join("link");
        symlink(&target, &link).unwrap();
        write_atomically(&link, b"new").unwrap();
        assert!(fs::symlink_metadata(&link).unwrap().is_file());
        assert_eq!(fs::read(&link).unwrap(), b"new");
        assert_eq!(fs::read(&target).unwrap(), b"keep");
        assert_eq!(names_in(dir.path()), ["fifo", "link", "target"]);
    }
}
