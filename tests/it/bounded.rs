//! Every allowed input finishes in bounded time and memory or is refused up front, and a flight
//! that blows up is a failure, never a result (issue 7, sections 1–4). Each test is a regression
//! case for a reproducer found by a hostile-input run of the binary: it names what broke.

use crate::common;

use std::time::{Duration, Instant};

use assert_cmd::Command;
use boomsim::design::Design;
use boomsim::sim::{SimConfig, SimError, Simulator};

fn boomsim() -> Command {
    let mut c = common::boomsim();
    // A refused or failed run must end well inside this; a hang fails the test instead of the
    // suite.
    c.timeout(Duration::from_secs(60));
    c
}

/// Runs boomsim with `args` in `dir`, expecting exit status 1 with nothing on stdout; returns
/// stderr.
fn refused_in(dir: &std::path::Path, args: &[&str]) -> String {
    let out = boomsim().current_dir(dir).args(args).output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(1),
        "{args:?} should be refused with status 1; stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stdout.is_empty(),
        "{args:?}: nothing on stdout when refused"
    );
    String::from_utf8(out.stderr).unwrap()
}

fn refused(args: &[&str]) -> String {
    refused_in(std::path::Path::new("."), args)
}

/// A design of `n` elements in a ring, as a file's text.
fn ring_design(n: usize) -> String {
    let mut text = String::from(
        "name = \"ring\"\n[defaults]\nspan_cm = 0.5\nchord_cm = 0.5\nmass_g = 0.01\n\
         alpha_s_forward_deg = 2\nalpha_s_backward_deg = 1\nstall_deg = 12\n\
         drag_chordwise = 0.05\ndrag_spanwise = 0.05\n\
         [throw]\nspin_hz = 20\nspeed_m_s = 15\nwind_angle_deg = 90\nlayover_deg = 40\naim_deg = 10\n\
         [[arm]]\nname = \"ring\"\nelements = [\n",
    );
    for i in 0..n {
        let a = i as f64 / n as f64 * std::f64::consts::TAU;
        text.push_str(&format!(
            "{{ x_cm = {:.4}, y_cm = {:.4}, span_dir_deg = {:.3} }},\n",
            12.0 * a.cos(),
            12.0 * a.sin(),
            a.to_degrees()
        ));
    }
    text.push_str("]\n");
    text
}

#[test]
fn a_vanishing_time_step_is_refused_naming_dt_and_the_limit() {
    // `simulate --dt 1e-300` never ended and grew 150 MB/s.
    let start = Instant::now();
    let msg = refused(&["simulate", "--dt", "1e-300"]);
    assert!(
        msg.contains("--dt 1e-300 s") && msg.contains("at most 300000") && msg.contains("--t-max"),
        "{msg}"
    );
    assert!(start.elapsed() < Duration::from_secs(30));
}

#[test]
fn a_time_series_too_large_to_write_is_refused() {
    // `--dt 1e-6 --format json` wrote 3.4 GB.
    let msg = refused(&["simulate", "--dt", "1e-6", "--format", "json"]);
    assert!(msg.contains("15000000 time steps"), "{msg}");
    // At the limit it flies: 15 s at 5e-5 s is 300,000 steps.
    let out = boomsim()
        .args(["simulate", "--dt", "5e-5", "--format", "csv"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let rows = out.stdout.iter().filter(|&&b| b == b'\n').count();
    assert!(rows > 1000 && rows <= 300_002, "{rows} rows");
}

#[test]
fn a_huge_phase_table_is_refused_naming_phases() {
    // A 10,000-element design with `--phases 720 --refresh 1` took 34 s and 2.8 GB.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("ring.toml"), ring_design(10_000)).unwrap();
    let start = Instant::now();
    let msg = refused_in(
        dir.path(),
        &[
            "simulate",
            "--design",
            "ring.toml",
            "--phases",
            "720",
            "--refresh",
            "1",
        ],
    );
    assert!(
        msg.contains("10000 foil elements × --phases 720") && msg.contains("at most 250000"),
        "{msg}"
    );
    assert!(start.elapsed() < Duration::from_secs(30));
}

#[test]
fn too_much_work_in_one_flight_is_refused_naming_the_flags() {
    let design = Design::from_toml("ring", &ring_design(1000)).unwrap();
    // 1000 elements × 200 phases, four load evaluations a step for 1500 RK4 steps: 1.2e9.
    // (The limit is 2e8.)
    let config = SimConfig {
        phases: 200,
        integrator: boomsim::sim::Integrator::Rk4,
        ..SimConfig::default()
    };
    let err = Simulator::new(&design.boomerang(), &config).unwrap_err();
    assert!(matches!(err, SimError::TooMuchWork { .. }), "{err}");
    let msg = err.to_string();
    assert!(
        msg.contains("--phases") && msg.contains("--refresh"),
        "{msg}"
    );
    // The same design at the coarse preset flies.
    let sim = Simulator::new(&design.boomerang(), &SimConfig::default()).unwrap();
    assert!(sim.fly_summary(&design.throw.unwrap()).is_ok());
}

#[test]
fn a_diverging_flight_fails_with_the_step_and_the_remedy() {
    // `--design tri3 --dt 0.07 --integrator rk4 --air-density 4.2 --spin-hz 95` printed a range
    // of 1.1e16 m and exited 0.
    let args = [
        "--design",
        "tri3",
        "--dt",
        "0.07",
        "--integrator",
        "rk4",
        "--air-density",
        "4.2",
        "--spin-hz",
        "95",
    ];
    for cmd in ["simulate", "render"] {
        let dir = tempfile::tempdir().unwrap();
        let mut all = vec![cmd];
        all.extend_from_slice(&args);
        // render hung inside plotters' line drawing on such flights.
        let start = Instant::now();
        let msg = refused_in(dir.path(), &all);
        assert!(
            msg.contains("the flight diverged at step")
                && msg.contains("smaller --dt")
                && msg.contains("--preset fine"),
            "{cmd}: {msg}"
        );
        assert!(start.elapsed() < Duration::from_secs(30));
        if cmd == "render" {
            let written: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
            assert!(written.is_empty(), "render wrote {written:?}");
        }
    }
}

#[test]
fn designs_with_impossible_mass_properties_are_refused_with_the_file() {
    // Each was accepted with exit 0, NaN or null in the JSON, or a non-finite state at t = 0.
    let base = std::fs::read_to_string(common::design_path("tri3")).unwrap();
    let cases = [
        ("mass_g = 4.933333333", "mass_g = 5e-324", "total mass"),
        ("mass_g = 4.933333333", "mass_g = 1e-300", "total mass"),
        ("mass_g = 4.933333333", "mass_g = 1e-6", "total mass"),
        (
            "mass_g = 4.933333333",
            "density_g_cm3 = 1e-300\nthickness_mm = 4\nfill = 1",
            "total mass",
        ),
        (
            "mass_g = 4.933333333",
            "density_g_cm3 = 0.7\nthickness_mm = 1e-300\nfill = 1",
            "total mass",
        ),
        (
            "mass_g = 4.933333333",
            "density_g_cm3 = 0.7\nthickness_mm = 4\nfill = 1e-300",
            "total mass",
        ),
        ("span_cm = 2.8", "span_cm = 1e-300", "foil area"),
        ("chord_cm = 4.285714286", "chord_cm = 1e-300", "foil area"),
    ];
    for (from, to, reason) in cases {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("odd.toml");
        std::fs::write(&path, base.replace(from, to)).unwrap();
        let msg = refused(&["simulate", "--design", path.to_str().unwrap()]);
        assert!(
            msg.contains(path.to_str().unwrap()) && msg.contains(reason) && msg.contains("allowed"),
            "{to}: {msg}"
        );
    }
}

#[test]
fn a_dud_at_the_feet_fell_short_and_is_not_a_return() {
    // `--speed 3.5 --aim -15 --height 0.2` "came back 0.4 m from you" after 0.14 s of flight.
    let out = boomsim()
        .args([
            "simulate", "--speed", "3.5", "--aim", "-15", "--height", "0.2",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let back = text
        .lines()
        .find(|l| l.starts_with("comes back"))
        .expect("a comes-back line");
    assert!(
        back.contains("fell short") && back.contains("10 m minimum"),
        "{back}"
    );
    // With the minimum lowered below its range it counts again.
    let out = boomsim()
        .args([
            "simulate",
            "--speed",
            "3.5",
            "--aim",
            "-15",
            "--height",
            "0.2",
            "--min-range",
            "0",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // Past the minimum now, but down at its farthest point: it does not come back (issue 27).
    assert_eq!(json["summary"]["outcome"]["kind"], "not_back");
}

/// A map whose two axes both tune the design makes every cell a design of its own. It held one
/// simulator (about 60 KB) a cell until the map was done: 14,400 cells took 870 MB, and the
/// largest map allowed (a million cells) would take some 60 GB. Now each cell builds its own
/// as it flies, so the same map runs in a few megabytes: here under a 700 MB address-space limit
/// (`ulimit -v`), which the old code broke at about 390 MB of it, aborting.
#[test]
fn a_map_over_two_tuning_axes_holds_one_design_a_thread_not_one_a_cell() {
    let bin = assert_cmd::cargo::cargo_bin("boomsim");
    let script = format!(
        "ulimit -v 700000 && exec '{}' map --x dingle.twist=-4:4:120 --y lift.twist=-4:4:120 \
         --height 0.3 --speed 8 --format csv",
        bin.display()
    );
    let out = std::process::Command::new("sh")
        .args(["-c", &script])
        .output()
        .expect("sh runs");
    assert!(
        out.status.success(),
        "the map ran out of memory or failed: {:?}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8(out.stdout).unwrap();
    // A header and one row a cell.
    assert_eq!(csv.lines().count(), 1 + 120 * 120);
}
