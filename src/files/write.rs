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

/// A standard stream that an output path names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// `-`, `/dev/stdout`, `/dev/fd/1`, `/proc/self/fd/1`.
    Stdout,
    /// `/dev/stderr`, `/dev/fd/2`, `/proc/self/fd/2`.
    Stderr,
}

/// The standard stream `path` names, if it names one: `-` and `/dev/stdout` (with
/// `/dev/fd/1`, `/proc/self/fd/1`) are standard output, `/dev/stderr` (`/dev/fd/2`,
/// `/proc/self/fd/2`) standard error. Another descriptor (`/dev/stdin`, `/dev/fd/3`) is
/// refused: boomsim writes its output to a file or to one of those two streams, never by
/// renaming a file onto a descriptor's name.
pub fn stream_named(path: &Path) -> Result<Option<Stream>> {
    let Some(text) = path.to_str() else {
        return Ok(None);
    };
    match text {
        "-" | "/dev/stdout" | "/dev/fd/1" | "/proc/self/fd/1" => Ok(Some(Stream::Stdout)),
        "/dev/stderr" | "/dev/fd/2" | "/proc/self/fd/2" => Ok(Some(Stream::Stderr)),
        _ if text == "/dev/stdin"
            || text.starts_with("/dev/fd/")
            || text.starts_with("/proc/self/fd/") =>
        {
            bail!(
                "cannot write {text}: boomsim writes to a file, to standard output (- or \
                 /dev/stdout) or to standard error (/dev/stderr), not to another descriptor: \
                 redirect standard output instead"
            )
        }
        _ => Ok(None),
    }
}

/// The system folders no output is ever written in: their files are devices, links to the
/// process's descriptors and the kernel's own, and replacing one (as root) breaks the machine.
const SYSTEM_FOLDERS: [&str; 3] = ["/dev", "/proc", "/sys"];

/// The system folder ([`SYSTEM_FOLDERS`]) that the folder `dir` is in or is: as written, or
/// once it or any folder above it is resolved (`/tmp/../dev`, a symlink to `/dev/shm`).
fn system_folder(dir: &Path) -> Option<&'static str> {
    let written = std::path::absolute(dir).ok()?;
    SYSTEM_FOLDERS.into_iter().find(|root| {
        written
            .ancestors()
            .any(|d| d.starts_with(root) || fs::canonicalize(d).is_ok_and(|r| r.starts_with(root)))
    })
}

/// Refuses to write `shown` into the folder `dir` when that is a system folder or inside one;
/// a file (`file`) may go to standard output instead, which the error says.
fn refuse_system_folder(dir: &Path, shown: &Path, file: bool) -> Result<()> {
    match system_folder(dir) {
        Some(root) => bail!(
            "cannot write {}: it is in {root}, where boomsim never writes{}",
            shown.display(),
            if file {
                " (give --out - for standard output)"
            } else {
                ""
            }
        ),
        None => Ok(()),
    }
}

/// Refuses an output target that exists and is neither a regular file nor a symlink (a folder,
/// a FIFO, a device, a socket): renaming onto it would replace it, or fail half-way. A target
/// in `/dev`, `/proc` or `/sys` is refused whatever it is (`/dev/stdout` is a symlink there).
///
/// A symlink is not followed: the rename replaces the link itself by the new regular file and
/// leaves the file it pointed at untouched.
pub fn check_target(path: &Path) -> Result<()> {
    refuse_system_folder(folder_of(path), path, true)?;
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
    if stream_named(dir)?.is_some() {
        bail!(
            "cannot write {what} into {}: it names a standard stream, not a folder",
            dir.display()
        );
    }
    refuse_system_folder(dir, dir, false)?;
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
    if stream_named(path)?.is_some() {
        bail!(
            "cannot write {} as a file: it names a standard stream",
            path.display()
        );
    }
    refuse_system_folder(folder_of(path), path, true)?;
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

    #[test]
    fn the_standard_streams_are_named_and_other_descriptors_refused() {
        for out in ["-", "/dev/stdout", "/dev/fd/1", "/proc/self/fd/1"] {
            assert_eq!(
                stream_named(Path::new(out)).unwrap(),
                Some(Stream::Stdout),
                "{out}"
            );
        }
        for out in ["/dev/stderr", "/dev/fd/2", "/proc/self/fd/2"] {
            assert_eq!(
                stream_named(Path::new(out)).unwrap(),
                Some(Stream::Stderr),
                "{out}"
            );
        }
        for out in ["/dev/stdin", "/dev/fd/0", "/dev/fd/3", "/proc/self/fd/7"] {
            let msg = format!("{:#}", stream_named(Path::new(out)).unwrap_err());
            assert!(msg.contains("not to another descriptor"), "{msg}");
        }
        for out in ["x.csv", "./-", "out/-", "/devices/x"] {
            assert_eq!(stream_named(Path::new(out)).unwrap(), None, "{out}");
        }
    }

    #[cfg(unix)]
    #[test]
    fn nothing_in_dev_proc_or_sys_is_ever_a_target() {
        // Only checked, never written (a broken check run as root would replace the links).
        for out in [
            "/dev/stdout",
            "/dev/stderr",
            "/dev/fd/5",
            "/dev/null",
            "/dev/shm/new.csv",
            "/dev/no/such/folder/x.csv",
            "/proc/self/fd/1",
            "/sys/kernel/x",
            "/tmp/../dev/stdout",
        ] {
            let msg = format!("{:#}", check_target(Path::new(out)).unwrap_err());
            assert!(msg.contains("where boomsim never writes"), "{out}: {msg}");
            let msg = format!(
                "{:#}",
                prepare_folder(Path::new(out), "figures").unwrap_err()
            );
            assert!(
                msg.contains("where boomsim never writes")
                    || msg.contains("a standard stream")
                    || msg.contains("not to another descriptor"),
                "{out}: {msg}"
            );
        }
        // A folder that is a symlink into /dev is refused as /dev is.
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("devices");
        std::os::unix::fs::symlink("/dev", &link).unwrap();
        let msg = format!("{:#}", check_target(&link.join("stdout")).unwrap_err());
        assert!(
            msg.contains("it is in /dev, where boomsim never writes"),
            "{msg}"
        );
        // A symlink to /dev/stdout outside /dev is an ordinary link: the link is replaced.
        let out = dir.path().join("out.csv");
        std::os::unix::fs::symlink("/dev/stdout", &out).unwrap();
        check_target(&out).unwrap();
        assert!(system_folder(Path::new("relative/x")).is_none());
    }

    #[cfg(unix)]
    #[test]
    fn targets_that_are_not_regular_files_are_refused_and_symlinks_replaced() {
        use std::os::unix::fs::symlink;
        // Only checked, never written: a broken check run as root would replace /dev/null.
        let msg = format!("{:#}", check_target(Path::new("/dev/null")).unwrap_err());
        assert!(
            msg.starts_with("cannot write /dev/null: it is in /dev, where boomsim never writes"),
            "{msg}"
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
