//! The `boomsim` binary end to end: `simulate` in its three formats, `--out`, `design list` and
//! `design show`, and the wording and exit codes of refused input.

use crate::common;

use common::boomsim;

fn stdout_of(args: &[&str]) -> String {
    let out = boomsim().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn stderr_of_failure(args: &[&str]) -> String {
    let out = boomsim().args(args).output().unwrap();
    assert!(!out.status.success(), "{args:?} should fail");
    assert!(out.stdout.is_empty(), "no partial output on failure");
    String::from_utf8(out.stderr).unwrap()
}

#[test]
fn simulate_prints_a_readable_summary() {
    let text = stdout_of(&["simulate", "--design", "classic2d"]);
    for needle in [
        "design   classic2d",
        "ωR/Vc at release",
        "range ",
        "greatest height",
        "flight time",
        "(landed)",
        "landing ",
        "catch ",
        "spin left",
        "speed left",
        "least stand-up",
        "layover 40°",
    ] {
        assert!(text.contains(needle), "missing `{needle}` in\n{text}");
    }
}

#[test]
fn flags_override_the_design_s_throw() {
    let text = stdout_of(&[
        "simulate",
        "--spin-hz",
        "15",
        "--layover",
        "30",
        "--preset",
        "fine",
    ]);
    assert!(
        text.contains("spin 15.0 Hz") && text.contains("layover 30°"),
        "{text}"
    );
    assert!(
        text.contains("fine (Δt 0.005 s, 32 spin phases, loads every 3 steps"),
        "{text}"
    );
    let text = stdout_of(&[
        "simulate",
        "--stand-up",
        "60",
        "--dt",
        "0.002",
        "--phases",
        "24",
        "--refresh",
        "5",
        "--gravity",
        "0",
        "--t-max",
        "1",
    ]);
    assert!(
        text.contains("stand-up 60°")
            && text.contains("custom (Δt 0.002 s, 24 spin phases, loads every 5 steps"),
        "{text}"
    );
    assert!(text.contains("time limit reached"), "{text}");
}

#[test]
fn json_has_the_summary_and_the_whole_time_series() {
    let text = stdout_of(&["simulate", "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["design"], "classic2d");
    assert_eq!(v["summary"]["stop"], "landed");
    let samples = v["samples"].as_array().unwrap();
    assert!(samples.len() > 500);
    assert_eq!(samples[0]["stand_up_deg"].as_f64().unwrap().round(), 50.0);
    assert!(v["mass"]["i3_g_cm2"].as_f64().unwrap() > 5000.0);
}

#[test]
fn csv_has_one_row_per_step() {
    let text = stdout_of(&["simulate", "--format", "csv", "--t-max", "1"]);
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,x_m,y_m,z_m,speed_m_s,spin_hz,stand_up_deg,direction_deg,elevation_deg,incidence_deg,inflow_m_s"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 101, "release plus 100 steps of 0.01 s");
    assert!(rows[0].starts_with(
        "0.0000,0.000000,0.000000,1.800000,15.000000,21.000000,50.000000,-89.000000,-10.000000,"
    ));
}

#[test]
fn out_writes_the_file_and_prints_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flight.csv");
    let out = stdout_of(&["simulate", "-f", "csv", "--out", path.to_str().unwrap()]);
    assert!(out.is_empty());
    assert!(std::fs::read_to_string(&path).unwrap().starts_with("t_s,"));
}

#[test]
fn an_unwritable_out_fails_and_leaves_nothing_behind() {
    let dir = tempfile::tempdir().unwrap();
    let err = stderr_of_failure(&["simulate", "--out", dir.path().to_str().unwrap()]);
    assert!(err.contains("it is a folder"), "{err}");
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    let inside = file.join("f.txt");
    let err = stderr_of_failure(&["simulate", "--out", inside.to_str().unwrap()]);
    assert!(
        err.contains(&format!(
            "cannot write the output into {}: it is a file, not a folder",
            file.display()
        )),
        "{err}"
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temporary file left"
    );
}

/// Like `render --out`, `simulate --out` creates a missing folder (it used to fail with
/// "cannot write in").
#[test]
fn out_into_a_missing_folder_creates_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("no/such/dir/f.csv");
    let out = stdout_of(&["simulate", "-f", "csv", "--out", path.to_str().unwrap()]);
    assert!(out.is_empty());
    assert!(std::fs::read_to_string(&path).unwrap().starts_with("t_s,"));
    assert_eq!(
        std::fs::read_dir(path.parent().unwrap()).unwrap().count(),
        1
    );
}

#[test]
fn out_of_range_flags_are_refused_before_simulating() {
    let err = stderr_of_failure(&["simulate", "--spin-hz", "0"]);
    assert_eq!(
        err.trim(),
        "error: command line: `--spin-hz` = 0 is out of range: allowed greater than 1 and at most 100 Hz"
    );
    let err = stderr_of_failure(&["simulate", "--phases", "0"]);
    assert!(
        err.contains("`--phases` = 0 is out of range: allowed at least 1 and at most 720"),
        "{err}"
    );
    let err = stderr_of_failure(&["simulate", "--dt", "-0.01"]);
    assert!(
        err.contains("`--dt` = -0.01 is out of range: allowed greater than 0"),
        "{err}"
    );
    let err = stderr_of_failure(&["simulate", "--preset", "medium"]);
    assert!(err.contains("invalid value 'medium'"), "{err}");
}

#[test]
fn a_broken_design_file_is_reported_with_its_path_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("broken.toml");
    let text = std::fs::read_to_string(common::design_path("tri3"))
        .unwrap()
        .replace("chord_cm = 4.285714286", "chord_cm = -1");
    std::fs::write(&path, text).unwrap();
    let err = stderr_of_failure(&["simulate", "--design", path.to_str().unwrap()]);
    assert!(
        err.contains(&format!(
            "{}:8:12: `defaults.chord_cm` = -1 is out of range",
            path.display()
        )),
        "{err}"
    );
    let err = stderr_of_failure(&["simulate", "--design", "nosuch"]);
    assert!(
        err.contains("no design `nosuch`: not a built-in design (classic2d, tri3, hex6)"),
        "{err}"
    );
}

#[test]
fn a_throw_file_is_used_and_checked() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("throw.toml");
    std::fs::write(
        &path,
        "spin_hz = 25\nspeed_m_s = 16\nwind_angle_deg = 80\nlayover_deg = 35\naim_deg = 8\n",
    )
    .unwrap();
    let text = stdout_of(&["simulate", "--throw", path.to_str().unwrap()]);
    assert!(
        text.contains("spin 25.0 Hz, speed 16.0 m/s, layover 35°"),
        "{text}"
    );
    std::fs::write(
        &path,
        "spin_hz = 25\nspeed_m_s = 16\nwind_angle_deg = 80\nlayover_deg = 95\naim_deg = 8\n",
    )
    .unwrap();
    let err = stderr_of_failure(&["simulate", "--throw", path.to_str().unwrap()]);
    assert!(
        err.contains(
            ":4:15: `layover_deg` = 95 is out of range: allowed at least 0 and at most 90 °"
        ),
        "{err}"
    );
}

#[test]
fn design_list_and_show() {
    let list = stdout_of(&["design", "list"]);
    for name in ["classic2d", "tri3", "hex6"] {
        assert!(list.contains(name), "{list}");
    }
    let show = stdout_of(&["design", "show", "--design", "classic2d"]);
    for needle in [
        "M ", "I1 ", "I2 ", "I3 ", "A_tot", "Rg ", "R ", "lift", "dingle",
    ] {
        assert!(show.contains(needle), "missing {needle} in\n{show}");
    }
    let json: serde_json::Value = serde_json::from_str(&stdout_of(&[
        "design", "show", "--design", "tri3", "--format", "json",
    ]))
    .unwrap();
    assert_eq!(json["elements"].as_array().unwrap().len(), 9);
    assert!((json["mass_g"].as_f64().unwrap() - 44.4).abs() < 0.01);
    assert_eq!(json["elements"][0]["normal"].as_array().unwrap().len(), 3);
    let path = common::design_path("hex6");
    let json: serde_json::Value =
        serde_json::from_str(&stdout_of(&["design", "show", "-d", &path, "-f", "json"])).unwrap();
    assert_eq!(json["elements"].as_array().unwrap().len(), 18);
}

/// Regression: clap read `-1e-09` and `-inf` as flags ("unexpected argument '-1'", "'-i'").
/// Negative numbers in any notation are values, refused as out of range like any other.
#[test]
fn negative_numbers_in_any_notation_are_values() {
    for (args, expected) in [
        (
            &["simulate", "--layover", "-1e-09"][..],
            "`--layover` = -1e-9 is out of range: allowed at least 0 and at most 90 °",
        ),
        (
            &["simulate", "--spin-hz", "-inf"][..],
            "`--spin-hz` = -inf is out of range: allowed greater than 1 and at most 100 Hz",
        ),
        (
            &["simulate", "--dt", "-1E-3"][..],
            "`--dt` = -0.001 is out of range",
        ),
        (
            &["simulate", "--phases", "-3"][..],
            "`--phases` = -3 is out of range",
        ),
        (
            &["render", "--pitch", "-inf"][..],
            "-inf° is outside 0° to 90°",
        ),
    ] {
        let err = stderr_of_failure(args);
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    }
    // In range and negative: accepted.
    let text = stdout_of(&[
        "simulate",
        "--aim",
        "-5e0",
        "--wind-angle",
        "-45",
        "--t-max",
        "1",
    ]);
    assert!(text.contains("aim -5°, -45° to the wind"), "{text}");
}
