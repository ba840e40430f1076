//! `--out` and the system's folders (issue 33, item 1): `-`, `/dev/stdout` and `/dev/stderr`
//! mean the streams; other descriptors are refused; nothing in `/dev`, `/proc` or `/sys` is ever
//! replaced or created.
//!
//! Regression: `simulate --out /dev/stdout` (and `scatter --out /dev/stderr`) applied the
//! "a symlink is replaced" rule: as root it turned `/dev/stdout` into a regular file, printed
//! `wrote /dev/stdout`, exited 0, and nothing reached standard output. The test that shows it
//! runs in a private mount namespace with a tmpfs over `/dev`, so that a broken build can only
//! ever replace the test's own links, never the machine's.

use std::path::Path;
use std::process::Output;

use crate::common::boomsim;

fn run(dir: &Path, args: &[&str]) -> Output {
    boomsim().current_dir(dir).args(args).output().unwrap()
}

#[cfg(target_os = "linux")]
#[test]
fn out_dev_stdout_is_the_stream_and_nothing_in_dev_is_replaced() {
    let dir = tempfile::tempdir().unwrap();
    let bin = env!("CARGO_BIN_EXE_boomsim");
    // Every boomsim run happens after the tmpfs is mounted (`&&`): without it none runs.
    let script = format!(
        "mount -t tmpfs boomsim-test /dev && \
         ln -s /proc/self/fd/1 /dev/stdout && ln -s /proc/self/fd/2 /dev/stderr && \
         ln -s /proc/self/fd /dev/fd && touch /dev/private && {{ \
         '{bin}' simulate --out /dev/stdout >sim.out 2>sim.err; echo $? >sim.rc; \
         '{bin}' scatter --throws 3 --out /dev/stderr >sc.out 2>sc.err; echo $? >sc.rc; \
         '{bin}' simulate --format csv --out /dev/fd/1 >fd.out 2>fd.err; echo $? >fd.rc; \
         '{bin}' simulate --out /dev/shm/x.txt >shm.out 2>shm.err; echo $? >shm.rc; \
         '{bin}' render --figure top --out /dev/figs >r.out 2>r.err; echo $? >r.rc; \
         ls -A /dev >dev.list; \
         for l in stdout stderr fd; do test -L /dev/$l || echo $l >>replaced; done; }}"
    );
    let status = std::process::Command::new("unshare")
        .args(["-m", "sh", "-c", &script])
        .current_dir(dir.path())
        .status();
    if !matches!(status, Ok(s) if s.success()) || !dir.path().join("sim.rc").exists() {
        eprintln!("skipped: no private mount namespace here (unshare -m needs root): {status:?}");
        return;
    }
    let read = |name: &str| std::fs::read_to_string(dir.path().join(name)).unwrap();
    // The report reached standard output; nothing was said about writing a file.
    assert_eq!(read("sim.rc").trim(), "0", "{}", read("sim.err"));
    assert!(
        read("sim.out").starts_with("design   classic2d"),
        "{}",
        read("sim.out")
    );
    assert!(!read("sim.err").contains("wrote"), "{}", read("sim.err"));
    assert_eq!(read("sc.rc").trim(), "0", "{}", read("sc.err"));
    assert!(
        read("sc.err").contains("scattered throws"),
        "{}",
        read("sc.err")
    );
    assert!(read("sc.out").is_empty());
    assert_eq!(read("fd.rc").trim(), "0", "{}", read("fd.err"));
    assert!(read("fd.out").starts_with("t_s,x_m,"), "{}", read("fd.out"));
    // Anywhere else in /dev is refused, naming the rule.
    for name in ["shm", "r"] {
        assert_eq!(read(&format!("{name}.rc")).trim(), "1");
        let err = read(&format!("{name}.err"));
        assert!(
            err.contains("it is in /dev, where boomsim never writes"),
            "{err}"
        );
    }
    assert!(
        !dir.path().join("replaced").exists(),
        "{}",
        read("replaced")
    );
    let mut listed: Vec<String> = read("dev.list").lines().map(str::to_string).collect();
    listed.sort();
    assert_eq!(listed, ["fd", "private", "stderr", "stdout"]);
}

#[test]
fn a_dash_is_standard_output_and_other_descriptors_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let o = run(dir.path(), &["simulate", "--format", "csv", "--out", "-"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("t_s,x_m,"));
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let o = run(dir.path(), &["design", "new", "--out", "-"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("[[arm]]"));
    let o = run(
        dir.path(),
        &[
            "map",
            "--x",
            "aim=5:10:2",
            "--y",
            "layover=30:40:2",
            "--format",
            "csv",
            "--out",
            "-",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("cell,"));
    // No file named `-` was made.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    for (args, expected) in [
        (
            &["simulate", "--out", "/dev/stdin"][..],
            "not to another descriptor",
        ),
        (
            &["simulate", "--out", "/dev/fd/3"],
            "not to another descriptor",
        ),
        (
            &["render", "--out", "-"],
            "it names a standard stream, not a folder",
        ),
        (
            &["simulate", "--out", "/proc/self/x"],
            "it is in /proc, where boomsim never writes",
        ),
    ] {
        let o = run(dir.path(), args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
    }
}
