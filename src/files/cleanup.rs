//! Temporary files and folders that never outlive the process, even when it is interrupted.
//!
//! Every `.boomsim-*` temporary is created, renamed into place and removed while holding one
//! process-wide registry lock, and is listed in the registry for as long as it exists under its
//! temporary name. [`remove_temporaries_on_signals`] starts a thread that, on SIGINT, SIGTERM or
//! SIGHUP, takes that lock, removes everything listed and ends the process as the signal would
//! have: a temporary is therefore either not yet created, listed and removed, or already renamed
//! into place — never left behind. (SIGKILL cannot be caught: a `kill -9` during a write can
//! still leave one temporary.) Dropping a [`Temporary`] on an error path removes it as well.
//!
//! A search that can report its best so far ([`defer_signals`]) takes the first signal instead:
//! the watcher sets the search's stop flag and remembers the signal; the search then reports
//! and ends with the signal's status. A second signal ends the process at once, as above.

use std::fs::File;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

/// The temporaries that exist under their temporary names.
static REGISTRY: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn registry() -> MutexGuard<'static, Vec<PathBuf>> {
    // A panic while holding the lock leaves the list as valid as it was.
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

fn forget(list: &mut Vec<PathBuf>, path: &Path) {
    list.retain(|p| p != path);
}

/// Removes a listed path, file or folder, ignoring what is already gone.
fn remove(path: &Path) {
    if std::fs::remove_file(path).is_err() {
        let _ = std::fs::remove_dir_all(path);
    }
}

fn builder() -> tempfile::Builder<'static, 'static> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(".boomsim-");
    // tempfile makes owner-only files; the renamed result should be an ordinary file (0o666 less
    // the umask), like one the user's other tools write.
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
    builder
}

enum Inner {
    File(tempfile::NamedTempFile),
    /// Held for its `Drop`, which removes the folder and what is in it.
    Dir(#[allow(dead_code)] tempfile::TempDir),
}

/// A temporary file or folder named `.boomsim-*`, listed in the registry until it is renamed
/// into place or dropped (which removes it).
pub struct Temporary {
    inner: Option<Inner>,
    path: PathBuf,
}

impl Temporary {
    /// A new temporary file in `dir`.
    pub fn file_in(dir: &Path) -> io::Result<Temporary> {
        let mut list = registry();
        let tmp = builder().tempfile_in(dir)?;
        let path = tmp.path().to_path_buf();
        list.push(path.clone());
        Ok(Temporary {
            inner: Some(Inner::File(tmp)),
            path,
        })
    }

    /// A new temporary folder in `dir`.
    pub fn dir_in(dir: &Path) -> io::Result<Temporary> {
        let mut list = registry();
        let tmp = builder().tempdir_in(dir)?;
        let path = tmp.path().to_path_buf();
        list.push(path.clone());
        Ok(Temporary {
            inner: Some(Inner::Dir(tmp)),
            path,
        })
    }

    /// Its path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The open file, for a temporary file.
    pub fn as_file_mut(&mut self) -> Option<&mut File> {
        match &mut self.inner {
            Some(Inner::File(f)) => Some(f.as_file_mut()),
            _ => None,
        }
    }

    /// Renames the temporary file onto `target`, replacing what is there (or, with
    /// `no_clobber`, refusing to). On failure it stays listed and is removed when dropped.
    pub fn persist(mut self, target: &Path, no_clobber: bool) -> io::Result<()> {
        let mut list = registry();
        let Some(Inner::File(tmp)) = self.inner.take() else {
            return Err(io::Error::other(
                "only a temporary file can be renamed into place",
            ));
        };
        let result = if no_clobber {
            tmp.persist_noclobber(target)
        } else {
            tmp.persist(target)
        };
        match result {
            Ok(_) => {
                forget(&mut list, &self.path);
                Ok(())
            }
            Err(e) => {
                self.inner = Some(Inner::File(e.file));
                Err(e.error)
            }
        }
    }
}

impl Drop for Temporary {
    fn drop(&mut self) {
        let mut list = registry();
        // Dropping the tempfile handle removes the file or the folder (and its contents).
        drop(self.inner.take());
        forget(&mut list, &self.path);
    }
}

/// Renames each `(from, to)` (`from` inside a listed temporary folder) in turn, all under the
/// registry lock: a signal that arrives meanwhile is handled after the last rename, so it never
/// leaves a set half-renamed. Stops at the first failure, naming its target.
pub fn rename_all(pairs: &[(PathBuf, PathBuf)]) -> Result<(), (PathBuf, io::Error)> {
    let _list = registry();
    for (from, to) in pairs {
        std::fs::rename(from, to).map_err(|e| (to.clone(), e))?;
    }
    Ok(())
}

/// Removes every listed temporary and ends the process with `code`. The lock is held until the
/// process ends, so no temporary can be created or renamed after the clean-up.
pub fn exit_removing_temporaries(code: i32) -> ! {
    let list = registry();
    for path in list.iter() {
        remove(path);
    }
    std::process::exit(code)
}

/// The stop flag of a search that takes the first signal, and the signal once it came.
type Deferred = Option<(Arc<AtomicBool>, Option<i32>)>;
static DEFERRED: Mutex<Deferred> = Mutex::new(None);

fn deferred() -> MutexGuard<'static, Deferred> {
    DEFERRED.lock().unwrap_or_else(|e| e.into_inner())
}

/// From now until [`stop_deferring`], the first SIGINT, SIGTERM or SIGHUP sets `stop` instead of
/// ending the process (a second ends it at once): for a search that reports its best so far.
pub fn defer_signals(stop: Arc<AtomicBool>) {
    *deferred() = Some((stop, None));
}

/// Ends [`defer_signals`]: the signal that came meanwhile, if one did (the caller reports, then
/// ends with its status, 128 + the signal). Signals from now on end the process at once.
pub fn stop_deferring() -> Option<i32> {
    deferred().take().and_then(|(_, signal)| signal)
}

/// Whether the watcher passes `signal` to a deferring search (the first while one defers).
fn deferred_to_a_search(signal: i32) -> bool {
    let mut d = deferred();
    match d.as_mut() {
        Some((stop, got @ None)) => {
            *got = Some(signal);
            stop.store(true, Ordering::SeqCst);
            true
        }
        _ => false,
    }
}

/// Starts the watcher that removes the temporaries on SIGINT, SIGTERM or SIGHUP and then ends
/// the process as the signal would have (killed by it; 128 + the signal where that fails).
/// For the commands that write files; the terminal UI has its own watcher, which calls
/// [`exit_removing_temporaries`].
/// Starting it again does nothing: there is one watcher per process.
pub fn remove_temporaries_on_signals() -> io::Result<()> {
    static STARTED: Mutex<bool> = Mutex::new(false);
    let mut started = STARTED.lock().unwrap_or_else(|e| e.into_inner());
    if *started {
        return Ok(());
    }
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])?;
        std::thread::spawn(move || {
            for signal in signals.forever() {
                if deferred_to_a_search(signal) {
                    continue;
                }
                let list = registry();
                for path in list.iter() {
                    remove(path);
                }
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                std::process::exit(128 + signal);
            }
        });
    }
    *started = true;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn listed(path: &Path) -> bool {
        registry().iter().any(|p| p == path)
    }

    #[test]
    fn a_dropped_temporary_is_removed_and_forgotten() {
        let dir = tempfile::tempdir().unwrap();
        let mut t = Temporary::file_in(dir.path()).unwrap();
        t.as_file_mut().unwrap().write_all(b"x").unwrap();
        let path = t.path().to_path_buf();
        assert!(
            path.file_name()
                .unwrap()
                .to_str()
                .unwrap()
                .starts_with(".boomsim-")
        );
        assert!(path.exists() && listed(&path));
        drop(t);
        assert!(!path.exists() && !listed(&path));
        let d = Temporary::dir_in(dir.path()).unwrap();
        let path = d.path().to_path_buf();
        std::fs::write(path.join("inside"), b"x").unwrap();
        drop(d);
        assert!(!path.exists() && !listed(&path));
    }

    #[test]
    fn a_persisted_temporary_is_forgotten() {
        let dir = tempfile::tempdir().unwrap();
        let t = Temporary::file_in(dir.path()).unwrap();
        let path = t.path().to_path_buf();
        let target = dir.path().join("out");
        t.persist(&target, false).unwrap();
        assert!(target.exists() && !path.exists() && !listed(&path));
        // No clobbering: refused, and the temporary is still removed when dropped.
        let t = Temporary::file_in(dir.path()).unwrap();
        let path = t.path().to_path_buf();
        assert!(t.persist(&target, true).is_err());
        assert!(!path.exists() && !listed(&path));
    }
}
