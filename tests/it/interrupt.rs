//! Long commands under hostile conditions: the first SIGTERM ends map, scatter, solve and render
//! in every phase (setting up, flying, drawing) with status 143 and no temporaries left; a scatter
//! of the largest allowed count holds its memory bounded (peak RSS measured in /proc while it
//! flies); an absurd RAYON_NUM_THREADS is capped with a warning.
#![cfg(target_os = "linux")]

use std::os::unix::process::ExitStatusExt;
use std::path::Path;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// The boomsim binary cargo built for these tests.
fn binary() -> &'static str {
    env!("CARGO_BIN_EXE_boomsim")
}

fn spawn(dir: &Path, args: &[&str]) -> Child {
    Command::new(binary())
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("boomsim starts")
}

/// CPU time the process has used so far (user + system, all threads), from /proc/PID/stat;
/// `None` once it has ended.
fn cpu_time(pid: u32) -> Option<Duration> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The fields after the command name, which is in parentheses and may hold spaces.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split(' ').collect();
    // utime and stime are fields 14 and 15 of the whole line: 12 and 13 after the name.
    let ticks: u64 = fields.get(11)?.parse::<u64>().ok()? + fields.get(12)?.parse::<u64>().ok()?;
    // SAFETY: sysconf has no preconditions.
    let per_s = unsafe { libc::sysconf(libc::_SC_CLK_TCK) }.max(1) as u64;
    Some(Duration::from_millis(ticks * 1000 / per_s))
}

/// Waits until the child has used `cpu` of CPU time (it is then past its start, in the phase the
/// arguments make it spend its time in), or has ended.
fn wait_for_cpu(child: &mut Child, cpu: Duration) {
    while child.try_wait().expect("wait works").is_none() {
        match cpu_time(child.id()) {
            Some(t) if t < cpu => std::thread::sleep(Duration::from_millis(5)),
            _ => return,
        }
    }
}

/// Waits for the child to end, failing if it is still running after `limit` (the old handler
/// needed a second signal: a missed first signal would keep it running for minutes).
fn wait_at_most(child: &mut Child, limit: Duration, what: &str) -> ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait works") {
            return status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: still running {limit:?} after SIGTERM");
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn sigterm(child: &Child) {
    let pid = libc::pid_t::try_from(child.id()).expect("a pid fits");
    // SAFETY: kill with a valid signal number has no memory preconditions.
    assert_eq!(unsafe { libc::kill(pid, libc::SIGTERM) }, 0, "kill works");
}

/// Every path under `dir` (recursively).
fn entries(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir)
        .expect("the folder is readable")
        .flatten()
    {
        let p = e.path();
        out.push(p.display().to_string());
        if p.is_dir() {
            out.extend(entries(&p));
        }
    }
    out
}

/// Long runs of each command, each spending its time in one phase: flying (a big map, a long
/// scatter, a long search, a fine render) or drawing (a few flights drawn at the largest size).
const RUNS: &[(&str, &[&str])] = &[
    ("map, flying", &["map", "--preset", "fine"]),
    (
        "map, drawing",
        &[
            "map",
            "--x",
            "spin=20:22:2",
            "--y",
            "speed=20:22:2",
            "--size",
            "8192x8192",
        ],
    ),
    ("scatter, flying", &["scatter", "--throws", "100000000"]),
    (
        "scatter, drawing",
        &[
            "scatter",
            "--throws",
            "20",
            "--format",
            "png",
            "--size",
            "8192x8192",
        ],
    ),
    (
        "solve, searching",
        &[
            "solve",
            "--preset",
            "fine",
            "--goal",
            "time-aloft",
            "--max-flights",
            "5000",
        ],
    ),
    ("render, drawing", &["render", "--size", "8192x8192"]),
];

#[test]
fn the_first_sigterm_stops_every_long_command_in_every_phase_with_status_143() {
    for (what, args) in RUNS {
        // At once (setting up, reading the design), and once it is well into its phase.
        for cpu_ms in [0, 300] {
            let dir = tempfile::tempdir().unwrap();
            let mut child = spawn(dir.path(), args);
            wait_for_cpu(&mut child, Duration::from_millis(cpu_ms));
            sigterm(&child);
            let what = format!("{what} (SIGTERM after {cpu_ms} ms of CPU)");
            let status = wait_at_most(&mut child, Duration::from_secs(10), &what);
            assert!(
                status.signal() == Some(libc::SIGTERM) || status.code() == Some(143),
                "{what}: ended with {status:?}, not SIGTERM's 143"
            );
            let left: Vec<String> = entries(dir.path())
                .into_iter()
                .filter(|p| p.contains(".boomsim-"))
                .collect();
            assert!(left.is_empty(), "{what}: temporaries left behind: {left:?}");
        }
    }
}

/// Peak resident memory (kB) of a running process, from /proc/PID/status.
fn peak_rss_kb(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).expect("it is running");
    let line = status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .expect("VmHWM is reported");
    line.split_whitespace()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .expect("VmHWM is a number of kB")
}

#[test]
fn a_scatter_of_the_largest_count_flies_in_bounded_memory() {
    // 100 000 000 throws, the documented maximum: drawn all at once they took 6.4 GB before
    // the first flight. A chunk at a time, the peak after a second and a half of CPU (well into
    // the flights: several chunks flown in a release build) stays that of a few chunks.
    for format in ["text", "csv"] {
        let dir = tempfile::tempdir().unwrap();
        let mut child = spawn(
            dir.path(),
            &[
                "scatter",
                "--throws",
                "100000000",
                "--format",
                format,
                "--out",
                "s.out",
            ],
        );
        wait_for_cpu(&mut child, Duration::from_millis(1500));
        assert!(
            child.try_wait().unwrap().is_none(),
            "--format {format}: the scatter ended early"
        );
        let peak_kb = peak_rss_kb(child.id());
        sigterm(&child);
        let status = wait_at_most(&mut child, Duration::from_secs(10), "scatter");
        assert_eq!(status.signal(), Some(libc::SIGTERM));
        assert!(
            peak_kb < 150_000,
            "--format {format}: peak RSS {peak_kb} kB while flying 100 000 000 throws"
        );
        assert!(!dir.path().join("s.out").exists(), "nothing is written");
    }
}

#[test]
fn an_absurd_thread_count_is_capped_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(binary())
        .args(["scatter", "--throws", "20"])
        .env("RAYON_NUM_THREADS", "99999999999")
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning: RAYON_NUM_THREADS=99999999999 is more than 4 threads per CPU"),
        "{err}"
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("comes back"));
}

#[test]
fn negative_whole_numbers_get_the_range_message() {
    for args in [
        &["scatter", "--throws", "-1"][..],
        &["scatter", "--seed", "-1"],
        &["simulate", "--throws", "-5"],
        &["simulate", "--scatter", "-5"],
        &["map", "--throws", "-3", "--format", "csv"],
        &["render", "--size", "-1x-1"],
    ] {
        let out = Command::new(binary()).args(args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("is out of range: allowed at least"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    }
    let out = Command::new(binary())
        .args(["map", "--shard", "-1/2", "--format", "csv"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("write K/N with 1 ≤ K ≤ N"), "{err}");
}

/// Regression (issue 33, item 8): `solve --model rigid --design tri3 --max-flights 2000`
/// interrupted after 3 s exited 130 with nothing printed and no file. The first Ctrl-C stops the
/// search; its best so far is printed, marked interrupted, and written with `--out`; then the
/// status is 130.
#[test]
fn ctrl_c_during_solve_prints_and_writes_the_best_so_far_then_exits_130() {
    for format in ["json", "text"] {
        let dir = tempfile::tempdir().unwrap();
        let mut child = Command::new(binary())
            // The fixed step and a tolerance no throw meets keep it searching well past the
            // signal (the adaptive step finds tri3 a catch within the default 0.25 m in half a
            // second).
            .args([
                "solve", "--model", "rigid", "--dt", "1e-4", "--design", "tri3",
            ])
            .args([
                "--tolerance",
                "0.0001",
                "--max-flights",
                "2000",
                "--out",
                "best.toml",
                "--format",
                format,
            ])
            .current_dir(dir.path())
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("boomsim starts");
        // Well into the search (reading tri3 and building its simulator take a few ms).
        wait_for_cpu(&mut child, Duration::from_millis(1000));
        let pid = libc::pid_t::try_from(child.id()).expect("a pid fits");
        // SAFETY: kill with a valid signal number has no memory preconditions.
        assert_eq!(unsafe { libc::kill(pid, libc::SIGINT) }, 0, "kill works");
        let status = wait_at_most(&mut child, Duration::from_secs(20), "solve");
        let out = child.wait_with_output().expect("its output");
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(status.code(), Some(130), "{format}: {status:?}; {stderr}");
        assert!(
            stderr.contains(
                "interrupted: the best throw so far is shown above and written to best.toml"
            ),
            "{format}: {stderr}"
        );
        let written = std::fs::read_to_string(dir.path().join("best.toml"))
            .expect("the best so far is written");
        let written = boomsim::sim::Throw::from_toml("best.toml", &written).expect("a throw file");
        if format == "json" {
            let report: serde_json::Value = serde_json::from_str(&stdout).expect("JSON");
            assert_eq!(report["interrupted"], true, "{report}");
            assert!(report["flights"].as_u64().unwrap() < 2000, "{report}");
            let shown: boomsim::sim::Throw =
                serde_json::from_value(report["throw"].clone()).expect("the throw");
            assert_eq!(shown, written, "the throw shown is the throw written");
        } else {
            assert!(
                stdout.contains(", interrupted: the best so far (Halton cover"),
                "{stdout}"
            );
            assert!(stdout.contains("fly it with: boomsim simulate"), "{stdout}");
        }
    }
}
