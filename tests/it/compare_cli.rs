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
        "rigid    rigid body (adaptive step: Bogacki–Shampine 3(2)",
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
    assert_eq!(v["rigid"]["config"]["rigid_step"], "adaptive");
    let sep = &v["separation"];
    let max = sep["max_m"].as_f64().unwrap();
    assert!(max > 0.1 && max < 5.0, "tri3's paths part by {max} m");
    assert!(sep["first_parted_t_s"].as_f64().unwrap() > 1.0, "{sep}");
}

#[test]
fn simulate_flies_the_rigid_model_and_refuses_a_step_that_misses_the_spin() {
    let text = stdout_of(&["simulate", "--model", "rigid"]);
    assert!(
        text.contains("rigid body (adaptive step") && text.contains("1.37 s (landed)"),
        "{text}"
    );
    // --dt flies section 10's fixed step, and says so.
    let text = stdout_of(&["simulate", "--model", "rigid", "--dt", "1e-4"]);
    assert!(
        text.contains("rigid body (Δt 0.0001 s, RK4") && text.contains("1.37 s (landed)"),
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

#[test]
fn one_model_with_and_without_the_arm_wake_compares_as_two_labelled_sides() {
    // The same model on both sides: side B's flight is exactly `simulate --inflow momentum`'s,
    // side A's plain `simulate`'s, and the report names the sides by what sets them apart.
    let args = [
        "compare",
        "--design",
        "tri3",
        "--sides",
        "hess,hess",
        "--inflow-b",
        "momentum",
    ];
    let text = stdout_of(&args);
    for needle in [
        "a        Hess: coarse (Δt 0.01 s",
        "b        Hess, momentum inflow: coarse (Δt 0.01 s",
        ", arm wake: momentum inflow",
        "Hess, momentum inflow\n",
        "paths    largest separation",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&stdout_of(&[&args[..], &["--format", "json"]].concat())).unwrap();
    let simulate = |extra: &[&str]| -> serde_json::Value {
        let v: serde_json::Value = serde_json::from_str(&stdout_of(
            &[&["simulate", "--design", "tri3", "--format", "json"], extra].concat(),
        ))
        .unwrap();
        v["summary"].clone()
    };
    assert_eq!(json["a"]["label"], "Hess");
    assert_eq!(json["b"]["label"], "Hess, momentum inflow");
    assert_eq!(json["a"]["config"]["model"], "hess");
    assert!(json["a"]["config"].get("inflow").is_none());
    assert_eq!(json["b"]["config"]["inflow"], "momentum");
    assert_eq!(json["a"]["summary"], simulate(&[]));
    assert_eq!(json["b"]["summary"], simulate(&["--inflow", "momentum"]));
    assert!(json.get("hess").is_none() && json.get("rigid").is_none());
    let max = json["separation"]["max_m"].as_f64().unwrap();
    assert!(max > 1.0, "the wake moves tri3's catch by metres: {max} m");

    // Two presets, own labels.
    let text = stdout_of(&[
        "compare",
        "--sides",
        "hess,hess",
        "--preset-b",
        "fine",
        "--label-a",
        "coarse steps",
        "--label-b",
        "fine steps",
        "--t-max",
        "1",
    ]);
    assert!(
        text.contains("a        coarse steps: coarse (")
            && text.contains("b        fine steps: fine (")
            && text.contains("coarse steps"),
        "{text}"
    );
    // The classic pair in the other order keeps the models' names.
    let text = stdout_of(&["compare", "--sides", "rigid,hess", "--t-max", "0.5"]);
    assert!(
        text.contains("rigid    rigid body (") && text.contains("\nhess     coarse ("),
        "{text}"
    );
}

#[test]
fn side_options_that_name_no_side_or_one_twice_are_refused() {
    for (args, needle) in [
        (
            &[
                "compare",
                "--sides",
                "hess,hess",
                "--hess-inflow",
                "momentum",
            ][..],
            "both sides fly the Hess",
        ),
        (
            &[
                "compare",
                "--sides",
                "hess,hess",
                "--rigid-inflow",
                "momentum",
            ][..],
            "no side flies the rigid body",
        ),
        (
            &["compare", "--hess-inflow", "momentum", "--inflow-a", "none"][..],
            "both set the arm wake of side A",
        ),
        (
            &["compare", "--preset-b", "fine"][..],
            "side B flies the rigid body, whose step is --rigid-dt",
        ),
        (
            &["compare", "--sides", "hess,hess", "--rigid-dt", "1e-4"][..],
            "`--rigid-dt`: no side flies the rigid body",
        ),
        (&["compare", "--sides", "hess"][..], "give two models"),
        (
            &["compare", "--sides", "hess,euler"][..],
            "`euler` is not a model",
        ),
        (
            &["compare", "--label-a", ""][..],
            "a label is 1 to 60 characters",
        ),
        (
            &["render", "--inflow-b", "momentum", "--figure", "side"][..],
            "add --figure compare",
        ),
    ] {
        let err = stderr_of_failure(args);
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// The pixels of the `cols` columns at the right edge of `png`, over its top `rows` rows (the
/// header and the legend), that are not the paper's white.
fn ink_at_right_edge(png: &std::path::Path, cols: u32, rows: u32) -> Vec<(u32, u32)> {
    let img = image::open(png).unwrap().to_rgb8();
    let (w, _) = img.dimensions();
    (w - cols..w)
        .flat_map(|x| (0..rows).map(move |y| (x, y)))
        .filter(|&(x, y)| img.get_pixel(x, y).0 != [255, 255, 255])
        .collect()
}

#[test]
fn the_compare_figure_keeps_long_labels_inside_it() {
    // Regression: two 60-character labels (the most allowed) ran the title, the summary line
    // and the legend off a 640×480 figure's right edge. The same figure at its usual labels
    // keeps its golden (figures::classic2d_compare_figure_matches_its_reference).
    let dir = tempfile::tempdir().unwrap();
    let a = "a label of exactly sixty characters, which is the most, alas";
    let b = "and another label of sixty characters, which is the most too";
    assert_eq!((a.chars().count(), b.chars().count()), (60, 60));
    let out = dir.path().join("long");
    stdout_of(&[
        "render",
        "--figure",
        "compare",
        "--label-a",
        a,
        "--label-b",
        b,
        "--size",
        "640x480",
        "--out",
        out.to_str().unwrap(),
    ]);
    let png = out.join("classic2d-compare.png");
    let ink = ink_at_right_edge(&png, 4, 110);
    assert!(ink.is_empty(), "text at the right edge: {ink:?}");
}
