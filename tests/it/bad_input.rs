//! Broken design and throw files are refused before simulating, with the file, line, field,
//! value and allowed range in the message.

use crate::common;

use boomsim::design::Design;
use boomsim::input::InputError;
use boomsim::sim::Throw;

const GOOD: &str = r#"name = "good"
[defaults]
span_cm = 3.0
chord_cm = 4.0
mass_g = 4.0
alpha_s_forward_deg = 2.0
alpha_s_backward_deg = 1.0
stall_deg = 12.0
drag_chordwise = 0.05
drag_spanwise = 0.05

[[arm]]
name = "lift"
elements = [
  { x_cm = 5.0, y_cm = 0.0, span_dir_deg = 0 },
  { x_cm = 8.0, y_cm = 0.0, span_dir_deg = 0 },
]

[[arm]]
name = "dingle"
elements = [
  { x_cm = 0.0, y_cm = 5.0, span_dir_deg = 90 },
]
"#;

fn design_error(text: &str) -> String {
    Design::from_toml("bad.toml", text)
        .expect_err("must be refused")
        .to_string()
}

#[test]
fn the_reference_file_is_good() {
    let d = Design::from_toml("good.toml", GOOD).unwrap();
    assert_eq!(d.elements.len(), 3);
    assert_eq!(d.arms[1].name, "dingle");
}

#[test]
fn negative_chord_names_file_line_field_value_and_range() {
    let text = GOOD.replace(
        "  { x_cm = 8.0, y_cm = 0.0, span_dir_deg = 0 },",
        "  { x_cm = 8.0, y_cm = 0.0, span_dir_deg = 0, chord_cm = -4 },",
    );
    let msg = design_error(&text);
    assert_eq!(
        msg,
        "bad.toml:16:58: `arm[0].elements[1].chord_cm` = -4 is out of range: allowed greater than 0 and at most 30 cm"
    );
}

#[test]
fn a_bad_default_points_at_the_defaults_table() {
    let msg = design_error(&GOOD.replace("stall_deg = 12.0", "stall_deg = 0"));
    assert!(
        msg.starts_with("bad.toml:8:13: `defaults.stall_deg` = 0 is out of range"),
        "{msg}"
    );
    assert!(msg.contains("greater than 0 and at most 45 °"), "{msg}");
}

#[test]
fn zero_elements_and_no_arms_are_refused() {
    let msg = design_error(&GOOD.replace("  { x_cm = 0.0, y_cm = 5.0, span_dir_deg = 90 },\n", ""));
    assert!(
        msg.contains("`arm[1].elements`") && msg.contains("arm `dingle` has no elements"),
        "{msg}"
    );
    let no_arms = &GOOD[..GOOD.find("[[arm]]").unwrap()];
    let msg = design_error(no_arms);
    assert!(msg.contains("the design has no arms"), "{msg}");
}

#[test]
fn unknown_fields_are_refused_with_the_expected_names() {
    let msg = design_error(&GOOD.replace("stall_deg = 12.0", "stall_deg = 12.0\nstal_angle = 3"));
    assert!(
        msg.starts_with("bad.toml: TOML parse error at line 9"),
        "{msg}"
    );
    assert!(
        msg.contains("unknown field `stal_angle`") && msg.contains("stall_deg"),
        "{msg}"
    );
}

#[test]
fn missing_properties_say_where_they_may_be_set() {
    let msg = design_error(&GOOD.replace("drag_spanwise = 0.05\n", ""));
    assert!(msg.contains("`arm[0].elements[0].drag_spanwise`"), "{msg}");
    assert!(
        msg.contains("set it in [defaults], in the arm, or in the element"),
        "{msg}"
    );
}

#[test]
fn malformed_toml_reports_the_line() {
    let msg = design_error(&GOOD.replace("chord_cm = 4.0", "chord_cm = = 4.0"));
    assert!(msg.contains("line 4"), "{msg}");
}

#[test]
fn a_wrong_type_reports_the_line() {
    let msg = design_error(&GOOD.replace("mass_g = 4.0", "mass_g = \"heavy\""));
    assert!(msg.contains("line 5") && msg.contains("mass_g"), "{msg}");
}

#[test]
fn mass_from_density_or_refused() {
    let text = GOOD.replace(
        "mass_g = 4.0",
        "density_g_cm3 = 0.7\nthickness_mm = 5\nfill = 0.9",
    );
    let d = Design::from_toml("ply.toml", &text).unwrap();
    // 0.7 g/cm³ × 3 cm × 4 cm × 0.5 cm × 0.9
    assert!((d.elements[0].mass_kg * 1e3 - 3.78).abs() < 1e-12);
    let msg = design_error(&GOOD.replace("mass_g = 4.0", "density_g_cm3 = 0.7"));
    assert!(msg.contains("no mass"), "{msg}");
}

const THROW: &str =
    "spin_hz = 21\nspeed_m_s = 15\nwind_angle_deg = 89\nlayover_deg = 40\naim_deg = 10\n";

fn throw_error(text: &str) -> InputError {
    Throw::from_toml("throw.toml", text).expect_err("must be refused")
}

#[test]
fn throw_file_defaults_and_ranges() {
    let t = Throw::from_toml("throw.toml", THROW).unwrap();
    assert_eq!(
        (t.stand_up_deg, t.height_m, t.wind_m_s, t.incidence_deg),
        (50.0, 1.8, 0.0, 0.0)
    );
    let msg = throw_error(&THROW.replace("spin_hz = 21", "spin_hz = 0")).to_string();
    assert_eq!(
        msg,
        "throw.toml:1:11: `spin_hz` = 0 is out of range: allowed greater than 1 and at most 100 Hz"
    );
    let msg = throw_error(&format!("{THROW}stand_up_deg = 50\n")).to_string();
    assert!(msg.contains("not both"), "{msg}");
    let msg = throw_error(&THROW.replace("aim_deg = 10\n", "")).to_string();
    assert!(msg.contains("`aim_deg`: missing"), "{msg}");
}

#[test]
fn throw_round_trips_through_its_file_form() {
    let t = Throw::from_toml("throw.toml", THROW).unwrap();
    assert_eq!(Throw::from_toml("again.toml", &t.to_toml()).unwrap(), t);
}

#[test]
fn design_round_trips_through_its_file_form() {
    for name in boomsim::design::builtin::NAMES {
        let d = common::design(name);
        let again = Design::from_toml("again.toml", &d.to_toml()).unwrap();
        assert_eq!(again.elements.len(), d.elements.len());
        for (a, b) in again.elements.iter().zip(&d.elements) {
            assert!((a.position_m[0] - b.position_m[0]).abs() < 1e-12, "{name}");
            assert!((a.twist_rad - b.twist_rad).abs() < 1e-12, "{name}");
            assert!((a.mass_kg - b.mass_kg).abs() < 1e-15, "{name}");
            assert_eq!(a.arm, b.arm);
        }
        assert_eq!(again.throw, d.throw);
    }
}

#[test]
fn tuning_changes_only_the_tuned_arm() {
    use boomsim::design::{ArmTuning, Tuning};
    let d = common::design("classic2d");
    let mut tuning = Tuning::none(d.arms.len());
    tuning.arms[1] = ArmTuning {
        twist_deg: 1.0,
        dihedral_deg: 0.0,
        added_mass_g: 2.0,
        tape_drag: 0.02,
    };
    let t = d.tuned(&tuning);
    let tip = d.tip_element(1).unwrap();
    for (i, (a, b)) in t.elements.iter().zip(&d.elements).enumerate() {
        if a.arm == 1 {
            assert!((a.twist_rad - b.twist_rad - 1f64.to_radians()).abs() < 1e-12);
            assert!((a.section.drag_chordwise - b.section.drag_chordwise - 0.02).abs() < 1e-12);
            let added = if i == tip { 0.002 } else { 0.0 };
            assert!((a.mass_kg - b.mass_kg - added).abs() < 1e-15);
        } else {
            assert_eq!(a, b);
        }
    }
    assert!(d.tuned(&Tuning::none(2)) == d);
}

/// Regression: control characters in a name or description were printed raw to the terminal
/// (an escape sequence acts on it). They are refused with the file, line and field.
#[test]
fn control_characters_in_names_and_descriptions_are_refused() {
    let msg = design_error(&GOOD.replace(r#"name = "good""#, r#"name = "good\u001b[2J""#));
    assert_eq!(
        msg,
        "bad.toml:1:8: `name`: contains the control character U+001B (character 5): names and \
         descriptions are printed on the terminal, so they may hold only printable characters"
    );
    let msg = design_error(&GOOD.replace(
        r#"name = "good""#,
        "name = \"good\"\ndescription = \"one\\ntwo\"",
    ));
    assert!(
        msg.starts_with(
            "bad.toml:2:15: `description`: contains the control character U+000A (character 4)"
        ),
        "{msg}"
    );
    let msg = design_error(&GOOD.replace(r#"name = "dingle""#, r#"name = "ding\u0085le""#));
    assert!(
        msg.starts_with("bad.toml:20:8: `arm[1].name`: contains the control character U+0085"),
        "{msg}"
    );
    // Printable Unicode is fine.
    let d = Design::from_toml(
        "ok.toml",
        &GOOD.replace(r#"name = "good""#, "name = \"bümerang – 118°\""),
    )
    .unwrap();
    assert_eq!(d.name, "bümerang – 118°");
}

/// Regression: `Design::tuned` added tape drag (and twist, dihedral, weight) without checking
/// the sum, so a saved tuned design could exceed a drag factor of 2 and be refused on reload.
/// Each sum is held within the file's limits, and the saved design loads again.
#[test]
fn a_tuned_design_stays_within_the_file_limits_and_reloads() {
    use boomsim::design::{ArmTuning, Tuning};
    let text = GOOD
        .replace("drag_chordwise = 0.05", "drag_chordwise = 1.9")
        .replace(
            "[defaults]",
            "[defaults]\ntwist_deg = 25.0\ndihedral_deg = -28.0",
        )
        // Big elements, so that 490 g each is still a possible mass per area (2.45 g/cm²).
        .replace("span_cm = 3.0", "span_cm = 20.0")
        .replace("chord_cm = 4.0", "chord_cm = 10.0")
        .replace("mass_g = 4.0", "mass_g = 490.0");
    let d = Design::from_toml("heavy.toml", &text).unwrap();
    let mut tuning = Tuning::none(d.arms.len());
    tuning.arms[0] = ArmTuning {
        twist_deg: 10.0,
        dihedral_deg: -10.0,
        added_mass_g: 30.0,
        tape_drag: 0.5,
    };
    let tuned = d.tuned(&tuning);
    let reloaded = Design::from_toml("tuned.toml", &tuned.to_toml())
        .unwrap_or_else(|e| panic!("a saved tuned design must load again: {e}"));
    for e in reloaded.elements.iter().filter(|e| e.arm == 0) {
        common::assert_close("drag_chordwise", e.section.drag_chordwise, 2.0, 1e-12);
        common::assert_close("drag_spanwise", e.section.drag_spanwise, 0.55, 1e-12);
        common::assert_close("twist", e.twist_rad.to_degrees(), 30.0, 1e-9);
        common::assert_close("dihedral", e.dihedral_rad.to_degrees(), -30.0, 1e-9);
    }
    let tip = d.tip_element(0).unwrap();
    common::assert_close(
        "tip mass (g)",
        reloaded.elements[tip].mass_kg * 1e3,
        500.0,
        1e-9,
    );
    // The other arm is untouched.
    assert_eq!(reloaded.elements[2].section.drag_chordwise, 1.9);
}
