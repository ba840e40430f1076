//! Files and pipes end to end (issue 7, sections 5 and 6): inputs that are not regular files
//! are refused by name without blocking or filling the memory; standard output that is a closed
//! pipe ends quietly and a full disk is an error; `--out` refuses targets that are not regular
//! files, replaces a symlink rather than following it, and leaves no temporary file behind when
//! the process is interrupted.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use assert_cmd::cargo::cargo_bin;

fn boomsim() -> Command {
    Command::new(cargo_bin("boomsim"))
}

/// Waits for `child` at most `limit`; a process still running then is killed and the test fails
/// (a hang is the bug these tests look for).
fn finish_within(mut child: Child, limit: Duration, what: &str) -> Output {
    let start = Instant::now();
    loop {
        if child.try_wait().unwrap().is_some() {
            return child.wait_with_output().unwrap();
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Runs boomsim with `args`, expecting a refusal within 10 s; returns stderr.
fn refused(args: &[&str]) -> String {
    let child = boomsim()
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let out = finish_within(child, Duration::from_secs(10), &format!("{args:?}"));
    assert_eq!(out.status.code(), Some(1), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}");
    String::from_utf8(out.stderr).unwrap()
}

#[cfg(unix)]
fn mkfifo(path: &Path) {
    let c = std::ffi::CString::new(path.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0, "mkfifo");
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Regression: `--design FIFO` blocked for ever, `/dev/zero` and `/dev/urandom` were read until
/// the memory ran out, and a symlink loop said "no such file".
#[cfg(unix)]
#[test]
fn inputs_that_are_not_regular_files_are_refused_by_name_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("design.toml");
    mkfifo(&fifo);
    let fifo = fifo.to_str().unwrap();
    for (flag, what) in [("--design", "design file"), ("--throw", "throw file")] {
        let err = refused(&["simulate", flag, fifo]);
        assert_eq!(
            err.trim(),
            format!("error: cannot read {what} {fifo}: it is a FIFO, not a file")
        );
        for dev in ["/dev/zero", "/dev/urandom"] {
            let err = refused(&["simulate", flag, dev]);
            assert!(
                err.contains(&format!("{dev}: it is a character device, not a file")),
                "{err}"
            );
        }
    }
    let err = refused(&["design", "show", "--design", fifo]);
    assert!(err.contains("it is a FIFO, not a file"), "{err}");
    let err = refused(&["simulate", "--design", dir.path().to_str().unwrap()]);
    assert!(err.contains("it is a folder, not a file"), "{err}");
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    std::os::unix::fs::symlink(&b, &a).unwrap();
    std::os::unix::fs::symlink(&a, &b).unwrap();
    let err = refused(&["simulate", "--design", a.to_str().unwrap()]);
    assert!(
        err.contains("it is a symlink loop") && !err.contains("no such file"),
        "{err}"
    );
}

#[test]
fn an_input_over_one_mebibyte_is_refused_before_it_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let big = dir.path().join("big.toml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(4 << 30).unwrap(); // sparse: 4 GiB that take no room
    let err = refused(&["simulate", "--throw", big.to_str().unwrap()]);
    assert!(
        err.contains(
            "it is 4294967296 bytes, more than the 1048576 bytes (1 MiB) a throw file may be"
        ),
        "{err}"
    );
}

/// Regression: `simulate --format csv | head -1` panicked ("failed printing to stdout", exit 101).
#[test]
fn a_closed_pipe_ends_quietly_with_status_0() {
    for args in [
        &["simulate", "--format", "csv", "--dt", "0.001"][..],
        &["simulate", "--format", "json", "--dt", "0.001"][..],
    ] {
        let mut child = boomsim()
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Read the first line, then close the pipe as `head -1` does.
        let mut stdout = child.stdout.take().unwrap();
        let mut first = [0u8; 16];
        stdout.read_exact(&mut first).unwrap();
        drop(stdout);
        let out = finish_within(child, Duration::from_secs(60), "closed pipe");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
}

/// Regression: `simulate > /dev/full` and `design list > /dev/full` panicked (exit 101).
#[cfg(target_os = "linux")]
#[test]
fn a_full_disk_on_standard_output_is_an_error() {
    for args in [
        &["simulate"][..],
        &["simulate", "--format", "csv"][..],
        &["design", "list"][..],
        &["design", "show", "--design", "tri3"][..],
        &["design", "show", "--design", "tri3", "--format", "json"][..],
    ] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let out = boomsim().args(args).stdout(full).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert_eq!(
            stderr,
            "error: cannot write to standard output\n  caused by: No space left on device (os error 28)\n",
            "{args:?}"
        );
    }
}

/// Regression: a FIFO (or a character device) as `--out` was replaced by a regular file.
#[cfg(unix)]
#[test]
fn out_refuses_what_is_not_a_regular_file() {
    use std::os::unix::fs::FileTypeExt;
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("flight.json");
    mkfifo(&fifo);
    let err = refused(&["simulate", "--out", fifo.to_str().unwrap()]);
    assert!(
        err.contains("flight.json: it is a FIFO, not a file"),
        "{err}"
    );
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
    let err = refused(&["simulate", "--out", dir.path().to_str().unwrap()]);
    assert!(err.contains("it is a folder, not a file"), "{err}");
    assert_eq!(names_in(dir.path()), ["flight.json"], "no temporary left");
}

/// `--out` onto a symlink replaces the link with the new file; the file it pointed at is left
/// as it was (README, "Files and pipes").
#[cfg(unix)]
#[test]
fn out_onto_a_symlink_replaces_the_link_not_its_target() {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("target.txt");
    std::fs::write(&target, "keep me").unwrap();
    let link = dir.path().join("link.txt");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let out = boomsim()
        .args(["simulate", "--out", link.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let meta = std::fs::symlink_metadata(&link).unwrap();
    assert!(meta.file_type().is_file(), "the link became a regular file");
    assert!(
        std::fs::read_to_string(&link)
            .unwrap()
            .starts_with("design   classic2d")
    );
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "keep me");
}

/// Regression: interrupting `simulate --out` while it wrote left `.boomsim-*` temporaries (up to
/// 600 MB). The write is caught while its temporary exists (a long time series takes a second or
/// so to write), then the process is sent SIGINT or SIGTERM: it must end as that signal ends a
/// process, leaving neither the temporary nor the target.
#[cfg(unix)]
#[test]
fn an_interrupted_out_leaves_no_temporary_file() {
    use std::os::unix::process::ExitStatusExt;
    for signal in [libc::SIGINT, libc::SIGTERM] {
        let mut caught = 0;
        for _attempt in 0..5 {
            let dir = tempfile::tempdir().unwrap();
            let out: PathBuf = dir.path().join("flight.json");
            let mut child = boomsim()
                .args(["simulate", "--format", "json", "--dt", "0.0002", "--out"])
                .arg(&out)
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .spawn()
                .unwrap();
            let start = Instant::now();
            let mut seen = false;
            while child.try_wait().unwrap().is_none() && start.elapsed() < Duration::from_secs(60) {
                if names_in(dir.path())
                    .iter()
                    .any(|n| n.starts_with(".boomsim-"))
                {
                    unsafe { libc::kill(child.id() as i32, signal) };
                    seen = true;
                    break;
                }
                std::thread::sleep(Duration::from_millis(2));
            }
            let status = finish_within(child, Duration::from_secs(30), "interrupted write").status;
            if !seen || status.success() {
                continue; // finished before it could be caught: try again
            }
            caught += 1;
            assert_eq!(
                status.signal(),
                Some(signal),
                "ends as the signal ends a process: {status:?}"
            );
            assert_eq!(
                names_in(dir.path()),
                Vec::<String>::new(),
                "signal {signal}"
            );
        }
        assert!(
            caught > 0,
            "signal {signal}: no write was caught in progress in 5 runs"
        );
    }
}

/// clap's own help and version output ignored write errors (`boomsim --help > /dev/full` exited
/// 0); it now fails like every other output, and a closed pipe is still quiet.
#[cfg(target_os = "linux")]
#[test]
fn help_and_version_follow_the_same_rules() {
    for args in [
        &["--help"][..],
        &["simulate", "--help"][..],
        &["--version"][..],
    ] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let out = boomsim().args(args).stdout(full).output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("No space left on device"),
            "{args:?}"
        );
        let ok = boomsim().args(args).output().unwrap();
        assert_eq!(ok.status.code(), Some(0), "{args:?}");
    }
    let bad = boomsim().args(["simulate", "--bogus"]).output().unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("unexpected argument '--bogus'"));
}

/// `solve` follows the same rules as `simulate`: `--out` into a missing folder creates it, a
/// FIFO as `--out` is refused, and `--max-flights -3` is out of range, not a flag.
#[cfg(unix)]
#[test]
fn solve_writes_its_throw_file_like_simulate() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("new/folder/throw.toml");
    let run = boomsim()
        .args(["solve", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(std::fs::read_to_string(&out).unwrap().contains("spin_hz"));
    let fifo = dir.path().join("fifo.toml");
    mkfifo(&fifo);
    let err = refused(&["solve", "--out", fifo.to_str().unwrap()]);
    assert!(err.contains("fifo.toml: it is a FIFO, not a file"), "{err}");
    let err = refused(&["solve", "--max-flights", "-3"]);
    assert!(
        err.contains("`--max-flights` = -3 is out of range"),
        "{err}"
    );
}

/// Regression (issue 33, item 11): with standard output closed (`>&-`, descriptor 1 not open)
/// every command exited 0 and its report was lost, as Rust's runtime puts `/dev/null` there.
/// It is now an error with exit status 1 saying so; `> /dev/null`, asked for, still succeeds.
#[cfg(target_os = "linux")]
#[test]
fn a_closed_standard_output_is_an_error() {
    let bin = cargo_bin("boomsim");
    for command in ["\"$0\" simulate >&-", "\"$0\" design show >&-"] {
        let out = Command::new("sh")
            .args(["-c", command])
            .arg(&bin)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{command}: {err}");
        assert!(
            err.contains("standard output is not open"),
            "{command}: {err}"
        );
    }
    let discarded = Command::new("sh")
        .args(["-c", "\"$0\" simulate > /dev/null"])
        .arg(&bin)
        .output()
        .unwrap();
    assert_eq!(discarded.status.code(), Some(0));
    assert!(discarded.stderr.is_empty());
}
