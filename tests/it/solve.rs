//! `boomsim solve` end to end: the found throw is checked by flying the throw file it writes with
//! `simulate`, not by trusting the solver's report; a search pinned by tight bounds fails and
//! names the bound; a dud that falls short can never win; the same input gives the same answer.

use crate::common;

use assert_cmd::Command;
use boomsim::sim::{Return, SimConfig, Simulator};
use boomsim::study::solve::{Goal, SolveSpec, score, solve};
use serde_json::Value;

fn boomsim() -> Command {
    let mut c = common::boomsim();
    c.timeout(std::time::Duration::from_secs(120));
    c
}

fn json_of(args: &[&str]) -> Value {
    let out = boomsim().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn the_sample_throws_are_solved_to_a_catch_at_the_feet_checked_by_simulate() {
    for design in ["classic2d", "tri3"] {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("found.toml");
        let file = file.to_str().unwrap();
        let out = boomsim()
            .args(["solve", "--design", design, "--out", file])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{design}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let report = String::from_utf8(out.stdout).unwrap();
        assert!(report.contains("search   found: caught"), "{report}");
        // Fly the written file, as a thrower would, and read the catch from simulate.
        let flown = json_of(&[
            "simulate", "--design", design, "--throw", file, "--format", "json",
        ]);
        let outcome = &flown["summary"]["outcome"];
        assert_eq!(outcome["kind"], "caught", "{design}: {outcome}");
        let d = outcome["distance_m"].as_f64().unwrap();
        assert!(d <= 0.5, "{design}: caught {d} m from the thrower");
        // The solver reported the same flight.
        let solved = json_of(&["solve", "--design", design, "--format", "json"]);
        assert_eq!(solved["summary"], flown["summary"], "{design}");
        // Only the free parameters moved.
        for fixed in [
            "spin_hz",
            "speed_m_s",
            "wind_m_s",
            "height_m",
            "incidence_deg",
        ] {
            assert_eq!(
                solved["start"][fixed], solved["throw"][fixed],
                "{design} {fixed}"
            );
        }
    }
}

#[test]
fn a_search_pinned_by_tight_bounds_fails_and_names_the_bound() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("never.toml");
    let out = boomsim()
        .args([
            "solve",
            "--bound",
            "layover=0:5",
            "--bound",
            "aim=0:2",
            "--bound",
            "wind-angle=0:10",
            "--out",
            file.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(
        stderr.contains("best found: ")
            && stderr.contains("(tolerance 0.25 m not reached after")
            && stderr.contains("needs more than 5° of layover"),
        "{stderr}"
    );
    // Layover's 0° cannot be moved, so it is never a hint.
    assert!(!stderr.contains("less than 0° of layover"), "{stderr}");
    // The best throw found is still shown, and written, with the failing status.
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(stdout.contains("search   best found: ") && stdout.contains("(at its bound)"));
    assert!(file.exists(), "the best throw is written with --out");
}

#[test]
fn a_dud_that_falls_short_never_wins() {
    // Regression (issue 8): `--speed 3.5 --aim -15 --height 0.2` "came back 0.4 m from you"
    // after 0.14 s. It fell short; no search may report it, or anything like it, as found.
    let out = boomsim()
        .args(["solve", "--speed", "3.5", "--aim", "-15", "--height", "0.2"])
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(1),
        "a 3.5 m/s throw cannot come back"
    );
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["met"], false);
    // Every flight that fell short scores worse than every flight that came back, however far.
    let d = common::design("classic2d");
    let sim = Simulator::new(&d.boomerang(), &SimConfig::default()).unwrap();
    let mut dud = d.throw.unwrap();
    dud.speed_m_s = 3.5;
    dud.aim_deg = -15.0;
    dud.height_m = 0.2;
    let short = sim.fly_summary(&dud).unwrap();
    assert!(matches!(short.outcome, Return::FellShort { .. }));
    let far = sim.fly_summary(&d.throw.unwrap()).unwrap();
    for goal in [Goal::Catch, Goal::TimeAloft { within_m: 20.0 }] {
        let (s_short, ok_short) = score(&goal, &short);
        let (s_far, _) = score(&goal, &far);
        assert!(
            !ok_short && s_short > s_far,
            "{goal:?}: {s_short} vs {s_far}"
        );
    }
}

#[test]
fn the_same_input_gives_the_same_answer() {
    let d = common::design("tri3");
    let sim = Simulator::new(&d.boomerang(), &SimConfig::default()).unwrap();
    let spec = SolveSpec::new(Goal::TimeAloft { within_m: 15.0 });
    let a = solve(&sim, &d.throw.unwrap(), &spec).unwrap();
    let b = solve(&sim, &d.throw.unwrap(), &spec).unwrap();
    assert_eq!(
        (a.throw, a.summary, a.flights),
        (b.throw, b.summary, b.flights)
    );
    assert!(a.flights <= spec.max_flights);
}

#[test]
fn solve_refuses_unknown_names_and_bounds_outside_the_range() {
    for (args, want) in [
        (
            vec!["--free", "layover,twist"],
            "`twist` is not a throw parameter",
        ),
        (vec!["--bound", "layover=20"], "write NAME=LO:HI"),
        (
            vec!["--bound", "layover=-5:60"],
            "outside layover's allowed range",
        ),
        (vec!["--bound", "spin=10:20"], "`spin` is not free"),
        (vec!["--free", "aim,aim"], "named twice"),
    ] {
        let out = boomsim().arg("solve").args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert!(stderr.contains(want), "{args:?}: {stderr}");
    }
}

#[test]
fn a_repeated_bound_is_refused() {
    let out = boomsim()
        .args([
            "solve",
            "--bound",
            "layover=0:50",
            "--bound",
            "layover=10:40",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("`layover` is bounded twice"), "{stderr}");
}

#[test]
fn without_gravity_nothing_is_caught_and_nothing_is_claimed() {
    // Regression (issue 17): `--gravity 0` "found" a catch 30.8 m out at the time limit.
    let out = boomsim()
        .args([
            "solve",
            "--design",
            "tri3",
            "--gravity",
            "0",
            "--max-flights",
            "60",
        ])
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["met"], false);
    assert!(
        report["verdict"]
            .as_str()
            .unwrap()
            .starts_with("best found: "),
        "{}",
        report["verdict"]
    );
}

#[test]
fn the_printed_command_flies_to_the_reported_numbers_with_every_setting() {
    // Regression (issue 17): the re-fly command left out --model, --preset, --gravity and
    // --min-range, and flew 0.4 m where solve said 0.1 m.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("r.toml");
    let file = file.to_str().unwrap();
    let settings = [
        "--preset",
        "fine",
        "--gravity",
        "9.7",
        "--min-range",
        "12",
        "--air-density",
        "1.1",
    ];
    let out = boomsim()
        .args([
            "solve", "--design", "tri3", "--out", file, "--format", "json",
        ])
        .args(settings)
        .output()
        .unwrap();
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    let refly = report["refly"].as_str().unwrap().to_string();
    for s in settings {
        assert!(refly.contains(s), "{refly} lacks {s}");
    }
    let words: Vec<&str> = refly.split(' ').skip(1).collect();
    let flown = json_of(&[words.as_slice(), &["--format", "json"]].concat());
    assert_eq!(flown["summary"], report["summary"], "{refly}");
    // Without --out, the command carries the throw itself, to the bit.
    let out = boomsim()
        .args(["solve", "--design", "tri3", "--format", "json"])
        .args(settings)
        .output()
        .unwrap();
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    let refly = report["refly"].as_str().unwrap().to_string();
    let words: Vec<&str> = refly.split(' ').skip(1).collect();
    let flown = json_of(&[words.as_slice(), &["--format", "json"]].concat());
    assert_eq!(flown["summary"], report["summary"], "{refly}");
}

#[test]
fn the_printed_command_keeps_the_tuning_given() {
    // Regression (issue 15): the re-fly command of a throw-only search left out `--tune`, so it
    // flew the untuned design.
    let tune = ["--tune", "all.twist=1.5"];
    let out = boomsim()
        .args(["solve", "--design", "tri3", "--format", "json"])
        .args(tune)
        .output()
        .unwrap();
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    let refly = report["refly"].as_str().unwrap().to_string();
    assert!(refly.contains(" --tune all.twist=1.5"), "{refly}");
    let words: Vec<&str> = refly.split(' ').skip(1).collect();
    let flown = json_of(&[words.as_slice(), &["--format", "json"]].concat());
    assert_eq!(flown["summary"], report["summary"], "{refly}");
    // The tuning matters: without it the same throw flies elsewhere.
    let untuned: Vec<&str> = refly
        .trim_end_matches(" --tune all.twist=1.5")
        .split(' ')
        .skip(1)
        .collect();
    assert_eq!(untuned.len() + 2, words.len(), "{refly}");
    let untuned = json_of(&[untuned.as_slice(), &["--format", "json"]].concat());
    assert_ne!(untuned["summary"], report["summary"]);
}

#[test]
fn a_few_of_the_thirty_starts_end_to_end_are_caught_by_simulate_flying_the_written_file() {
    for i in [0, 4, 8] {
        let (design, t) = common::starts::start(i);
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("found.toml");
        let file = file.to_str().unwrap();
        let throw: Vec<String> = [
            ("--stand-up", t.stand_up_deg),
            ("--aim", t.aim_deg),
            ("--wind", t.wind_m_s),
            ("--wind-angle", t.wind_angle_deg),
        ]
        .iter()
        .flat_map(|(f, v)| [f.to_string(), v.to_string()])
        .collect();
        let out = boomsim()
            .args([
                "solve", "--design", design, "--out", file, "--format", "json",
            ])
            .args(&throw)
            .output()
            .unwrap();
        let report: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(report["met"], out.status.success(), "start {i}");
        let flown = json_of(&[
            "simulate", "--design", design, "--throw", file, "--format", "json",
        ]);
        assert_eq!(flown["summary"], report["summary"], "start {i}");
        let outcome = &flown["summary"]["outcome"];
        assert_eq!(outcome["kind"], "caught", "start {i}: {outcome}");
        assert!(
            outcome["distance_m"].as_f64().unwrap() <= 0.25,
            "start {i}: {outcome}"
        );
    }
}

#[test]
fn an_aussie_search_scores_what_simulate_scores_for_the_written_throw() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("aussie.toml");
    let file = file.to_str().unwrap();
    let solved = json_of(&[
        "solve", "--goal", "aussie", "--out", file, "--format", "json",
    ]);
    assert_eq!(solved["met"], true);
    let points = solved["event"]["score"].as_f64().unwrap();
    assert!(points >= 10.0, "{}", solved["event"]);
    let flown = json_of(&["simulate", "--throw", file, "--format", "json"]);
    let aussie = flown["events"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["event"] == "aussie")
        .unwrap();
    assert_eq!(aussie["score"].as_f64(), Some(points), "{aussie}");
    // The parts add up to the score.
    let sum: f64 = aussie["parts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["value"].as_f64().unwrap())
        .sum();
    assert_eq!(sum, points);
    // scatter reports every event's expected score.
    let scatter = json_of(&[
        "scatter", "--throw", file, "--throws", "40", "--format", "json",
    ]);
    let expected = scatter["expected"].as_array().unwrap();
    assert_eq!(expected.len(), 5);
    let e = expected.iter().find(|e| e["event"] == "aussie").unwrap();
    let mean = e["expected"].as_f64().unwrap();
    assert!((0.0..=20.0).contains(&mean), "{e}");
}

/// Regression (found by `any_command`): `solve --robust --throws 5 --max-flights 5` panicked
/// (the budget flew no candidate, then the search indexed the empty list). The command line
/// refuses a budget under one candidate's flights, and so does the library.
#[test]
fn a_budget_under_one_robust_candidate_is_refused() {
    let out = boomsim()
        .args(["solve", "--robust", "--throws", "5", "--max-flights", "5"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("`--max-flights` = 5 is out of range: allowed at least 6 (one candidate: its throw and its --throws scattered throws)"),
        "{err}"
    );
    let design = common::design("classic2d");
    let throw = design.throw.unwrap();
    let sim = Simulator::new(&design.boomerang(), &SimConfig::default()).unwrap();
    let spec = SolveSpec {
        max_flights: 5,
        robust: Some(boomsim::study::solve::Robust {
            throws: 5,
            ..Default::default()
        }),
        ..SolveSpec::new(Goal::Catch)
    };
    let e = solve(&sim, &throw, &spec).unwrap_err();
    assert_eq!(
        e.to_string(),
        "a budget of 5 flights cannot fly one candidate, which takes 6"
    );
}

/// A two-blader of 60 cm arms cut from 1 mm ply (what `design new --arms 2 --length 60 --chord 5
/// --thickness 1` makes), whose sample throw diverges under the coarse preset.
const THIN: &str = r#"name = "thin"
[material]
name = "birch-ply"
thickness_mm = 1
fill = 0.8
[defaults]
alpha_s_forward_deg = 4.0
alpha_s_backward_deg = 0.5
stall_deg = 10.0
drag_chordwise = 0.025
drag_spanwise = 0.01
spanwise_lift = 0.4
aero_centre = 0.25
[hub]
elbow_deg = 105
[throw]
spin_hz = 8.0
speed_m_s = 15.0
wind_angle_deg = 89.0
layover_deg = 40.0
aim_deg = 10.0
incidence_deg = 0.0
height_m = 1.8
wind_m_s = 1.8
[[arm]]
name = "lift"
dihedral_deg = 5
twist_deg = -1.5
[arm.plan]
length_cm = 60
chord_cm = 5
strips_start_cm = 2.42
[[arm]]
name = "dingle"
dihedral_deg = 4
twist_deg = 3
[arm.plan]
length_cm = 60
chord_cm = 5
strips_start_cm = 2.42
"#;

/// Regression (issue 33, item 11): solve refused to search whenever the given throw diverged
/// ("the starting throw cannot be flown"), though the search does not depend on where it starts.
/// The diverging start is a point like any other: the search goes on and reports its best.
#[test]
fn a_start_that_diverges_is_searched_from_not_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("thin.toml");
    std::fs::write(&file, THIN).unwrap();
    let file = file.to_str().unwrap();
    let flown = boomsim()
        .args(["simulate", "--design", file])
        .output()
        .unwrap();
    assert!(
        String::from_utf8_lossy(&flown.stderr).contains("the flight diverged"),
        "the start diverges: {flown:?}"
    );
    let out = boomsim()
        .args([
            "solve",
            "--design",
            file,
            "--max-flights",
            "120",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("cannot be flown"), "{err}");
    let report: Value = serde_json::from_slice(&out.stdout).expect("a report");
    assert_eq!(report["met"], out.status.success(), "{report}");
    assert!(report["flights"].as_u64().unwrap() > 1, "{report}");
}

/// Regression (issue 33, item 11): `solve --design TWO --free elbow --bound elbow=40:50` said
/// "the starting throw cannot be flown" of a throw that flies: every candidate in the bound has
/// its arms overlapping at the hub. It now says that nothing it tried could fly, and why.
#[test]
fn a_design_bound_where_nothing_can_be_made_says_so_not_that_the_start_cannot_fly() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("two.toml");
    let two = THIN
        .replace("thickness_mm = 1", "thickness_mm = 6")
        .replace("length_cm = 60", "length_cm = 30")
        .replace("spin_hz = 8.0", "spin_hz = 14.0");
    std::fs::write(&file, two).unwrap();
    let file = file.to_str().unwrap();
    let out = boomsim()
        .args(["solve", "--design", file, "--free", "elbow"])
        .args(["--bound", "elbow=40:50", "--max-flights", "40"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("starting throw"), "{err}");
    assert!(
        err.contains("nothing the search tried could fly (40 tried); the first could not:")
            && err.contains("overlap at the hub"),
        "{err}"
    );
}

#[test]
fn timing_is_said_on_standard_error_only_with_timing_and_the_report_is_the_same_bytes() {
    let args = ["solve", "--max-flights", "60"];
    let plain = boomsim().args(args).output().unwrap();
    let timed = boomsim().args(args).arg("--timing").output().unwrap();
    // Not found in 60 flights or found: either way the same status and the same report.
    assert_eq!(plain.status.code(), timed.status.code());
    assert_eq!(
        String::from_utf8_lossy(&plain.stdout),
        String::from_utf8_lossy(&timed.stdout),
        "--timing changes nothing on standard output"
    );
    let report = String::from_utf8_lossy(&plain.stdout);
    assert!(!report.contains(" ms"), "no time in the report: {report}");
    let plain_err = String::from_utf8_lossy(&plain.stderr);
    assert!(!plain_err.contains("timing"), "{plain_err}");
    let err = String::from_utf8_lossy(&timed.stderr);
    let line = err
        .lines()
        .find(|l| l.starts_with("timing: "))
        .unwrap_or_else(|| panic!("no timing line: {err}"));
    let flights = report
        .lines()
        .find_map(|l| l.trim().strip_suffix(" free)"))
        .and_then(|l| l.split(' ').next())
        .unwrap_or_else(|| panic!("no flight count: {report}"));
    assert!(
        line.starts_with(&format!("timing: {flights} flights in "))
            && line.contains(" ms (wall), ")
            && line.ends_with(" ms of CPU on all threads"),
        "{line}"
    );
    let json = boomsim()
        .args(args)
        .args(["--format", "json"])
        .output()
        .unwrap();
    let json: Value = serde_json::from_slice(&json.stdout).unwrap();
    assert!(json.get("elapsed_ms").is_none(), "{json}");
    assert!(json.get("flights").is_some(), "{json}");
}
