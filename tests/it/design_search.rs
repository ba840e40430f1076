//! Search over the design: a plan-form design written back as a file keeps its plan form and
//! gives the same elements bit for bit; `map` sweeps the shape of a plan form for a fixed throw;
//! `solve --free dingle.twist` brings an off-tune throw of classic2d back, checked by flying the
//! design file it writes with `simulate` (not by trusting the solver's report).

use crate::common;

use boomsim::design::{Adjustments, Design, Param, Tuning};
use serde_json::Value;

fn json_of(args: &[&str]) -> Value {
    let out = common::boomsim().args(args).output().expect("runs");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

/// Written and read back: the same elements, weights and mass, bit for bit.
fn assert_round_trips(what: &str, design: &Design) {
    let text = design.to_design_file();
    assert!(
        text.contains("[arm.plan]"),
        "{what}: the plan form is kept:\n{text}"
    );
    let back = Design::from_toml("written", &text).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert_eq!(back.elements, design.elements, "{what}: elements");
    assert_eq!(back.weights, design.weights, "{what}: weights");
    assert_eq!(back.throw, design.throw, "{what}: sample throw");
    assert_eq!(back.name, design.name);
}

#[test]
fn a_plan_form_design_written_and_read_back_is_the_same_design_bit_for_bit() {
    assert_round_trips("classic2d-plan", &common::design("classic2d-plan"));
    // A `design new` file: material, rounded tips, a sample throw.
    let dir = tempfile::tempdir().expect("a folder");
    let path = dir.path().join("new.toml");
    let out = common::boomsim()
        .args([
            "design",
            "new",
            "--arms",
            "3",
            "--length",
            "20",
            "--out",
            path.to_str().expect("utf-8"),
        ])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let made = boomsim::files::load_design(path.to_str().expect("utf-8")).expect("loads");
    assert_round_trips("design new --arms 3", &made);
    // Cut again with a new shape: the written file is the new shape.
    let plan = common::design("classic2d-plan");
    let mut t = Adjustments::none(2);
    let mut throw = plan.throw.expect("a sample throw");
    for (name, v) in [
        ("elbow", 104.0),
        ("lift.length", 21.5),
        ("all.chord-tip", 4.0),
    ] {
        Param::parse(name, &plan)
            .expect("a shape value")
            .set(&plan, &mut throw, &mut t, v);
    }
    let reshaped = plan.adjusted(&t).expect("cuts");
    assert_ne!(reshaped.elements, plan.elements);
    assert_round_trips("classic2d-plan reshaped", &reshaped);
    let text = reshaped.to_design_file();
    assert!(
        text.contains("elbow_deg = 104.0") && text.contains("chord_tip_cm = 4.0"),
        "{text}"
    );
}

#[test]
fn a_tuned_plan_form_design_is_written_with_its_plan_form_and_tuning() {
    let plan = common::design("classic2d-plan");
    let mut t = Tuning::none(2);
    t.arms[1].twist_deg = 1.5;
    t.arms[0].dihedral_deg = -1.0;
    t.arms[1].added_mass_g = 3.0;
    let tuned = plan.tuned(&t);
    let text = tuned.to_design_file();
    assert!(text.contains("[arm.plan]"), "{text}");
    let back = Design::from_toml("written", &text).expect("reads back");
    assert_eq!(back.elements.len(), tuned.elements.len());
    // Twist and dihedral to rounding (the sum of the degrees converted once); the taped weight
    // is a [[weight]] at the tip strip's centre.
    for (a, b) in back.elements.iter().zip(&tuned.elements) {
        common::assert_close("twist", a.twist_rad, b.twist_rad, 1e-12);
        common::assert_close("dihedral", a.dihedral_rad, b.dihedral_rad, 1e-12);
    }
    let tip = tuned.tip_element(1).expect("a tip strip");
    assert_eq!(back.weights.len(), 1);
    assert_eq!(back.weights[0].name, "dingle-tip");
    common::assert_close("tip weight", back.weights[0].mass_kg, 0.003, 1e-15);
    for k in 0..2 {
        common::assert_close(
            "tip weight position",
            back.weights[0].position_m[k],
            tuned.elements[tip].position_m[k],
            1e-12,
        );
    }
    let (m_back, m_tuned) = (back.boomerang().mass, tuned.boomerang().mass);
    common::assert_close("mass", m_back.mass_kg, m_tuned.mass_kg, 1e-12);
}

#[test]
fn map_sweeps_the_elbow_and_the_dingle_twist_of_a_plan_form_for_one_throw() {
    let out = common::boomsim()
        .args([
            "map",
            "--design",
            &common::design_path("classic2d-plan"),
            "--x",
            "elbow=100:130:4",
            "--y",
            "dingle.twist=-3:3:3",
            "--format",
            "csv",
        ])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8_lossy(&out.stdout);
    let mut lines = csv.lines();
    let header = lines.next().unwrap_or_default();
    assert!(
        header.starts_with("cell,ix,iy,elbow_deg,dingle.twist_deg,"),
        "{header}"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 12);
    // Along the row of the untuned dingle, the elbow changes the flight's range (column 8).
    assert!(header.split(',').nth(8) == Some("range_m"), "{header}");
    let ranges: Vec<&str> = rows
        .iter()
        .filter(|r| r.split(',').nth(4) == Some("0"))
        .map(|r| r.split(',').nth(8).unwrap_or_default())
        .collect();
    assert_eq!(ranges.len(), 4, "{csv}");
    assert!(
        ranges.windows(2).any(|w| w[0] != w[1]),
        "the elbow changes nothing: {csv}"
    );
}

/// classic2d's sample throw laid over 5° less: untuned it is caught 4.3 m from the thrower.
const OFF_TUNE: [&str; 2] = ["--layover", "35"];

#[test]
fn solve_with_the_dingle_twist_free_brings_an_off_tune_throw_back_checked_by_simulate() {
    let untuned = json_of(
        &[
            &["simulate", "--design", "classic2d", "--format", "json"][..],
            &OFF_TUNE[..],
        ]
        .concat(),
    );
    let d0 = untuned["summary"]["outcome"]["distance_m"]
        .as_f64()
        .unwrap_or(f64::INFINITY);
    assert!(d0 > 3.0, "untuned it comes back {d0} m away: not off tune");

    let dir = tempfile::tempdir().expect("a folder");
    let file = dir.path().join("tuned.toml");
    let file = file.to_str().expect("utf-8");
    let args = [
        &[
            "solve",
            "--design",
            "classic2d",
            "--free",
            "dingle.twist",
            "--tolerance",
            "1",
        ][..],
        &OFF_TUNE[..],
        &["--out", file, "--format", "json"][..],
    ]
    .concat();
    let solved = json_of(&args);
    assert_eq!(solved["met"], true, "{solved}");
    let twist = &solved["design_free"][0];
    assert_eq!(twist["name"], "dingle.twist");
    assert_ne!(twist["to"], twist["from"], "{twist}");
    // Fly the written design file as a maker would: its sample throw is the off-tune throw.
    let flown = json_of(&["simulate", "--design", file, "--format", "json"]);
    let outcome = &flown["summary"]["outcome"];
    assert_eq!(outcome["kind"], "caught", "{outcome}");
    let d = outcome["distance_m"].as_f64().expect("a distance");
    assert!(d <= 1.0, "caught {d} m from the thrower");
    // The same flight, bit for bit, as the solver reported.
    assert_eq!(solved["summary"], flown["summary"]);
    assert_eq!(
        flown["throw"], untuned["throw"],
        "the throw is the one given"
    );
    let text = std::fs::read_to_string(file).expect("written");
    assert!(text.contains("name = \"classic2d-tuned\""), "{text}");
}

#[test]
fn solve_mixes_throw_and_design_values_and_refuses_one_twice() {
    let plan = common::design_path("classic2d-plan");
    // Found or not in 12 flights (exit status 1 when not), the report names both.
    let out = common::boomsim()
        .args([
            "solve",
            "--design",
            &plan,
            "--free",
            "aim,elbow",
            "--bound",
            "elbow=110:125",
            "--max-flights",
            "12",
            "--format",
            "json",
        ])
        .output()
        .expect("runs");
    let solved: Value = serde_json::from_slice(&out.stdout).expect("a JSON report");
    assert_eq!(solved["free"][0]["name"], "aim");
    assert_eq!(solved["design_free"][0]["name"], "elbow");
    assert_eq!(solved["design_free"][0]["low"], 110.0);
    let to = solved["design_free"][0]["to"].as_f64().expect("a value");
    assert!((110.0..=125.0).contains(&to), "{to}");
    let out = common::boomsim()
        .args(["solve", "--free", "all.twist,lift.twist"])
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("`lift.twist` is named twice (as `all.twist`)"),
        "{stderr}"
    );
    let out = common::boomsim()
        .args(["solve", "--free", "dingle.twist", "--out", "x.json"])
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("names a json file"),
        "{stderr}"
    );
}
