//! Issue 33's items 9 and 12: a legal arm that rounding refused, and small things in the words
//! and numbers (`-0.000000` in the CSV, `gen: ` with no description, `1 mm 0.3`, a solve row
//! running its label into its value, help texts that left out PDF and the shape values).

use std::path::Path;
use std::process::Output;

use crate::common::boomsim;

fn run(dir: &Path, args: &[&str]) -> Output {
    boomsim().current_dir(dir).args(args).output().unwrap()
}

fn ok(dir: &Path, args: &[&str]) -> String {
    let o = run(dir, args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

const HEAD: &str = "name = \"s\"\n[defaults]\nalpha_s_forward_deg = 4.0\nalpha_s_backward_deg = 0.5\n\
    stall_deg = 10.0\ndrag_chordwise = 0.025\ndrag_spanwise = 0.01\nmass_g = 2\n";

#[test]
fn a_straight_arm_of_the_longest_length_is_not_refused_by_rounding() {
    // Regression: `length_cm = 100` at 5° was refused as "`arm[0].plan.centreline_cm` =
    // 100.00000000000001 is out of range" (a key not in the file, and the cause rounding).
    let dir = tempfile::tempdir().unwrap();
    for length in [
        "length_cm = 100",
        "length_mm = 1000",
        "length_in = 39.37007874015748",
    ] {
        let text = format!(
            "{HEAD}[[arm]]\nname = \"a\"\n[arm.plan]\ndirection_deg = 5\n{length}\nchord_cm = 5\n\
             [[arm]]\nname = \"b\"\n[arm.plan]\ndirection_deg = 100\nlength_cm = 30\nchord_cm = 5\n\
             strips_start_cm = 3\n"
        );
        std::fs::write(dir.path().join("l.toml"), text).unwrap();
        let out = ok(dir.path(), &["design", "show", "--design", "l.toml"]);
        assert!(out.starts_with("s\n"), "{out}");
    }
    // A little more is still refused, as given.
    let text = format!(
        "{HEAD}[[arm]]\nname = \"a\"\n[arm.plan]\ndirection_deg = 5\nlength_cm = 100.001\n\
         chord_cm = 5\n[[arm]]\nname = \"b\"\n[arm.plan]\ndirection_deg = 100\nlength_cm = 30\n\
         chord_cm = 5\nstrips_start_cm = 3\n"
    );
    std::fs::write(dir.path().join("l.toml"), text).unwrap();
    let o = run(dir.path(), &["design", "show", "--design", "l.toml"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        err.contains("`arm[0].plan.length_cm` = 100.001 is out of range"),
        "{err}"
    );
}

#[test]
fn the_csv_never_writes_minus_zero() {
    // The first sample's incidence of this throw is a hair below zero: the CSV wrote
    // `-0.000000`.
    let dir = tempfile::tempdir().unwrap();
    for design in ["classic2d", "tri3", "hex6"] {
        for args in [
            &[][..],
            &["--aim", "-0.0000001", "--incidence", "-0.0000001"],
        ] {
            let csv = ok(
                dir.path(),
                &[
                    &["simulate", "--design", design, "--format", "csv"][..],
                    args,
                ]
                .concat(),
            );
            assert!(
                !csv.contains("-0.000000,") && !csv.contains(",-0.000000\n"),
                "{design}"
            );
            for line in csv.lines() {
                assert!(
                    !line.split(',').any(|f| f == "-0.000000" || f == "-0.0000"),
                    "{design}: {line}"
                );
            }
        }
    }
}

#[test]
fn design_show_and_design_new_say_what_there_is() {
    let dir = tempfile::tempdir().unwrap();
    // No description: the name alone, not `gen: `.
    let text = std::fs::read_to_string(crate::common::design_path("classic2d")).unwrap();
    let text: String = text
        .lines()
        .filter(|l| !l.starts_with("description"))
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(dir.path().join("d.toml"), text).unwrap();
    let out = ok(dir.path(), &["design", "show", "--design", "d.toml"]);
    assert_eq!(out.lines().next(), Some("classic2d"), "{out}");
    // A material given as a density reads as one.
    let toml = ok(
        dir.path(),
        &[
            "design",
            "new",
            "--name",
            "gen",
            "--material",
            "0.3",
            "--thickness",
            "1",
        ],
    );
    assert!(toml.contains(", 1 mm 0.3 g/cm³ sheet\""), "{toml}");
    let toml = ok(dir.path(), &["design", "new", "--name", "gen"]);
    assert!(toml.contains(" mm birch-ply\""), "{toml}");
}

#[test]
fn a_solve_row_keeps_a_space_after_a_long_label() {
    // Regression: `dingle arm dihedral0.00° → …` (the label filled its 17 columns).
    let dir = tempfile::tempdir().unwrap();
    let o = run(
        dir.path(),
        &["solve", "--free", "dingle.dihedral", "--max-flights", "6"],
    );
    let out = String::from_utf8_lossy(&o.stdout);
    let row = out
        .lines()
        .find(|l| l.starts_with("dingle arm dihedral"))
        .unwrap_or_else(|| panic!("{out}{}", String::from_utf8_lossy(&o.stderr)));
    assert!(row.starts_with("dingle arm dihedral 0.00° → "), "{row}");
    // A short label keeps its column: the values line up as before.
    let o = run(
        dir.path(),
        &["solve", "--free", "lift.twist", "--max-flights", "6"],
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("\nlift arm twist   "), "{out}");
}

#[test]
fn the_help_names_pdf_and_the_shape_values() {
    let dir = tempfile::tempdir().unwrap();
    let help = ok(dir.path(), &["--help"])
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        help.contains("write its figures as PNG, SVG or PDF files"),
        "{help}"
    );
    let help = ok(dir.path(), &["map", "--help"])
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    for name in [
        "ARM.length",
        "ARM.chord-tip",
        "ARM.strips-start",
        "WEIGHT.mass",
        "elbow",
    ] {
        assert!(help.contains(name), "{name}: {help}");
    }
}
