//! Reading a design or throw file safely: only a regular file, only up to [`MAX_INPUT_BYTES`],
//! and never blocking. Anything else (a folder, a FIFO, a device, a socket, a symlink loop or a
//! dangling symlink) is refused by name before it is opened.

use std::fs::{self, File, FileType, Metadata};
use std::io::{self, Read};
use std::path::Path;

use anyhow::{Context, Result, bail};

/// The largest design or throw file read: 1 MiB. The shipped designs are about 2 KB; a design
/// with ten thousand elements is about 700 KB. A larger file is refused before it is read, so
/// `--design /dev/zero`-like inputs can never fill the memory.
pub const MAX_INPUT_BYTES: u64 = 1 << 20;

/// What is at a path, in words, when it is not a regular file.
fn kind(ft: &FileType) -> &'static str {
    if ft.is_dir() {
        return "a folder";
    }
    if ft.is_symlink() {
        return "a symlink";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_fifo() {
            return "a FIFO";
        }
        if ft.is_char_device() {
            return "a character device";
        }
        if ft.is_block_device() {
            return "a block device";
        }
        if ft.is_socket() {
            return "a socket";
        }
    }
    "not a regular file"
}

/// Refuses anything that is not a regular file, naming what it is.
pub(crate) fn refuse_unless_regular(meta: &Metadata) -> std::result::Result<(), String> {
    let ft = meta.file_type();
    if ft.is_file() {
        Ok(())
    } else {
        Err(format!("it is {}, not a file", kind(&ft)))
    }
}

/// Whether `err` says that resolving a path met too many symlinks (a loop).
pub(crate) fn is_symlink_loop(err: &io::Error) -> bool {
    #[cfg(unix)]
    {
        err.raw_os_error() == Some(libc::ELOOP)
    }
    #[cfg(not(unix))]
    {
        let _ = err;
        false
    }
}

/// Why `path` cannot be looked at, in words: a symlink loop and a dangling symlink are told apart
/// from a path where nothing is.
fn describe_metadata_error(path: &Path, err: &io::Error) -> String {
    if is_symlink_loop(err) {
        return "it is a symlink loop (too many levels of symbolic links)".to_string();
    }
    if err.kind() == io::ErrorKind::NotFound
        && fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink())
    {
        return "it is a symlink to nothing (its target does not exist)".to_string();
    }
    if err.kind() == io::ErrorKind::NotFound {
        return "no such file".to_string();
    }
    err.to_string()
}

/// Opens `path` for reading without ever blocking: `O_NONBLOCK`, so that a FIFO put in place
/// after the type check cannot hang the open (it is then refused by the second check).
fn open_nonblocking(path: &Path) -> io::Result<File> {
    let mut options = fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

/// Reads the text of `path`, a `what` ("design file", "throw file"), refusing anything but a
/// regular UTF-8 file of at most [`MAX_INPUT_BYTES`].
///
/// The type and size are checked from the path's metadata before opening, then again from the
/// opened file's own metadata (the path may have been replaced in between), and the read itself
/// is limited to one byte more than the cap (the file may grow while it is read).
pub fn read_input(path: &Path, what: &str) -> Result<String> {
    let shown = path.display();
    let meta = fs::metadata(path).map_err(|e| {
        anyhow::anyhow!(
            "cannot read {what} {shown}: {}",
            describe_metadata_error(path, &e)
        )
    })?;
    let check = |meta: &Metadata| -> Result<()> {
        if let Err(why) = refuse_unless_regular(meta) {
            bail!("cannot read {what} {shown}: {why}");
        }
        if meta.len() > MAX_INPUT_BYTES {
            bail!(
                "cannot read {what} {shown}: it is {} bytes, more than the {} bytes (1 MiB) a {what} may be",
                meta.len(),
                MAX_INPUT_BYTES
            );
        }
        Ok(())
    };
    check(&meta)?;
    let file = open_nonblocking(path).with_context(|| format!("cannot read {what} {shown}"))?;
    check(
        &file
            .metadata()
            .with_context(|| format!("cannot read {what} {shown}"))?,
    )?;
    let mut bytes = Vec::new();
    file.take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .with_context(|| format!("cannot read {what} {shown}"))?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        bail!(
            "cannot read {what} {shown}: it grew past the {MAX_INPUT_BYTES} bytes (1 MiB) a {what} may be while it was read"
        );
    }
    String::from_utf8(bytes).map_err(|e| {
        anyhow::anyhow!(
            "cannot read {what} {shown}: it is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(path: &Path) -> String {
        format!("{:#}", read_input(path, "design file").unwrap_err())
    }

    #[test]
    fn a_regular_file_is_read() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("d.toml");
        fs::write(&p, "name = \"x\"\n").unwrap();
        assert_eq!(read_input(&p, "design file").unwrap(), "name = \"x\"\n");
    }

    #[test]
    fn a_folder_and_a_missing_file_are_named() {
        let dir = tempfile::tempdir().unwrap();
        assert!(
            err(dir.path()).ends_with("it is a folder, not a file"),
            "{}",
            err(dir.path())
        );
        let missing = dir.path().join("missing.toml");
        assert!(err(&missing).ends_with("no such file"), "{}", err(&missing));
    }

    #[test]
    fn a_file_over_the_cap_is_refused_before_reading() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("big.toml");
        let f = File::create(&p).unwrap();
        f.set_len(MAX_INPUT_BYTES + 1).unwrap();
        let msg = err(&p);
        assert!(
            msg.contains("1048577 bytes, more than the 1048576 bytes (1 MiB)"),
            "{msg}"
        );
        f.set_len(MAX_INPUT_BYTES).unwrap();
        // Exactly at the cap is allowed (here: NUL bytes, which are valid UTF-8).
        assert_eq!(
            read_input(&p, "design file").unwrap().len() as u64,
            MAX_INPUT_BYTES
        );
    }

    #[test]
    fn bytes_that_are_not_text_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bin.toml");
        fs::write(&p, b"name = \xff").unwrap();
        assert!(
            err(&p).contains("not UTF-8 text (invalid byte at offset 7)"),
            "{}",
            err(&p)
        );
    }

    #[cfg(unix)]
    #[test]
    fn devices_fifos_sockets_and_symlink_loops_are_named_without_blocking() {
        use std::os::unix::fs::symlink;
        let dir = tempfile::tempdir().unwrap();
        for (path, kind) in [
            ("/dev/zero", "a character device"),
            ("/dev/urandom", "a character device"),
            ("/dev/null", "a character device"),
        ] {
            let msg = err(Path::new(path));
            assert!(msg.ends_with(&format!("it is {kind}, not a file")), "{msg}");
        }
        let fifo = dir.path().join("fifo");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        assert!(
            err(&fifo).ends_with("it is a FIFO, not a file"),
            "{}",
            err(&fifo)
        );
        let sock = dir.path().join("sock");
        let _listener = std::os::unix::net::UnixListener::bind(&sock).unwrap();
        assert!(
            err(&sock).ends_with("it is a socket, not a file"),
            "{}",
            err(&sock)
        );
        let a = dir.path().join("a");
        let b = dir.path().join("b");
        symlink(&b, &a).unwrap();
        symlink(&a, &b).unwrap();
        let msg = err(&a);
        assert!(
            msg.ends_with("it is a symlink loop (too many levels of symbolic links)"),
            "{msg}"
        );
        let dangling = dir.path().join("dangling");
        symlink(dir.path().join("nowhere"), &dangling).unwrap();
        let msg = err(&dangling);
        assert!(
            msg.ends_with("it is a symlink to nothing (its target does not exist)"),
            "{msg}"
        );
        // A symlink to a regular file is followed.
        let good = dir.path().join("good.toml");
        fs::write(&good, "x").unwrap();
        let link = dir.path().join("link.toml");
        symlink(&good, &link).unwrap();
        assert_eq!(read_input(&link, "design file").unwrap(), "x");
    }
}
