//! `boomsim compare` and `--model rigid` end to end: both summaries side by side, the separation
//! of the paths in text and JSON, and the refusals (a Δt that does not resolve the spin, a
//! release phase out of range, --model with compare).

use assert_cmd::Command;

fn run(args: &[&str]) -> std::process::Output {
    Command::cargo_bin("boomsim")
        .unwrap()
        .args(args)
        .output()
        .unwrap()
}

fn stdout_of(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn stderr_of_failure(args: &[&str]) -> String {
    let out = run(args);
    assert!(!out.status.success(), "{args:?} should fail");
    assert!(out.stdout.is_empty(), "no partial output on failure");
    String::from_utf8(out.stderr).unwrap()
}

#[test]
fn compare_prints_both_summaries_and_the_separation() {
    let text = stdout_of(&["compare", "--design", "classic2d"]);
    for needle in [
        "hess     coarse (Δt 0.01 s",
        "rigid    rigid body (Δt 0.0001 s, RK4",
        "Hess",
        "rigid body",
        "flight time      8.72 s (landed)",
        "1.37 s (landed)",
        "paths    largest separation",
        "first 1 m apart at 0.",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn compare_json_carries_both_models_and_the_separation() {
    let text = stdout_of(&["compare", "--design", "tri3", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["hess"]["config"]["model"], "hess");
    assert_eq!(v["rigid"]["config"]["model"], "rigid");
    assert_eq!(v["rigid"]["config"]["dt_s"], 1e-4);
    let sep = &v["separation"];
    let max = sep["max_m"].as_f64().unwrap();
    assert!(max > 0.1 && max < 5.0, "tri3's paths part by {max} m");
    assert!(sep["first_parted_t_s"].as_f64().unwrap() > 1.0, "{sep}");
}

#[test]
fn simulate_flies_the_rigid_model_and_refuses_a_step_that_misses_the_spin() {
    let text = stdout_of(&["simulate", "--model", "rigid"]);
    assert!(
        text.contains("rigid body (Δt 0.0001 s") && text.contains("1.37 s (landed)"),
        "{text}"
    );
    let err = stderr_of_failure(&["simulate", "--model", "rigid", "--dt", "0.002"]);
    assert!(
        err.contains("`--dt` = 0.002 s is too coarse for the rigid-body model")
            && err.contains("at least 40")
            && err.contains("--dt 0.00119 s or less"),
        "{err}"
    );
    let err = stderr_of_failure(&["simulate", "--release-phase", "200"]);
    assert!(
        err.contains("`--release-phase` = 200 is out of range"),
        "{err}"
    );
    let err = stderr_of_failure(&["compare", "--model", "rigid"]);
    assert!(err.contains("leave out --model"), "{err}");
    let err = stderr_of_failure(&["compare", "--rigid-dt", "0.002"]);
    assert!(
        err.contains("`--rigid-dt` = 0.002 s is too coarse")
            && err.contains("--rigid-dt 0.00119 s or less"),
        "{err}"
    );
}

#[test]
fn the_release_phase_changes_a_two_blader_s_rigid_flight_only() {
    let json = |args: &[&str]| -> serde_json::Value {
        serde_json::from_str(&stdout_of(
            &[&["simulate", "--format", "json"], args].concat(),
        ))
        .unwrap()
    };
    let flight_time = |v: &serde_json::Value| v["summary"]["flight_time_s"].as_f64().unwrap();
    let rigid0 = json(&["--model", "rigid"]);
    let rigid90 = json(&["--model", "rigid", "--release-phase", "90"]);
    assert!((flight_time(&rigid0) - flight_time(&rigid90)).abs() > 1e-3);
    let hess0 = json(&[]);
    let hess90 = json(&["--release-phase", "90"]);
    assert_eq!(hess0["samples"], hess90["samples"]);
}

#[test]
fn throw_files_carry_the_release_phase_and_refuse_it_out_of_range() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, phase: &str| {
        let path = dir.path().join(name);
        std::fs::write(
            &path,
            format!("spin_hz = 21\nspeed_m_s = 15\nwind_angle_deg = 89\nlayover_deg = 40\naim_deg = 10\nrelease_phase_deg = {phase}\n"),
        )
        .unwrap();
        path.to_str().unwrap().to_string()
    };
    let good = write("t90.toml", "90");
    let text = stdout_of(&["simulate", "--model", "rigid", "--throw", &good]);
    assert!(text.contains("release phase 90°"), "{text}");
    let bad = write("t190.toml", "190");
    let err = stderr_of_failure(&["simulate", "--throw", &bad]);
    assert!(
        err.contains(":6:21: `release_phase_deg` = 190 is out of range: allowed at least -180 and at most 180"),
        "{err}"
    );
}
