//! Plan-form arms: an arm given by its centreline and chord is cut into the strips a hand-written
//! element list would give (classic2d's geometry, exactly), a banana arm's strips follow its
//! centreline, and bad plan forms are refused with errors naming the field.

use crate::common;

use boomsim::design::Design;
use common::{assert_close, design};

/// The section block every test design shares.
const SECTION: &str = "alpha_s_forward_deg = 4.0\nalpha_s_backward_deg = 0.5\nstall_deg = 10.0\n\
                       drag_chordwise = 0.025\ndrag_spanwise = 0.01\nspanwise_lift = 0.4\naero_centre = 0.25\n";

fn load(text: &str) -> Result<Design, String> {
    Design::from_toml("t.toml", text).map_err(|e| e.to_string())
}

/// classic2d by hand, unrounded: element k of an arm at angle θ sits 6.15 + 2.4·k cm from the
/// elbow vertex along θ (θ = 149° for the lift arm, 31° for the dingle), 2.4 × 5 cm.
fn classic2d_by_hand() -> Design {
    let mut text = format!(
        "name = \"classic2d\"\n[defaults]\nspan_cm = 2.4\nchord_cm = 5.0\nmass_g = 4.3636\n{SECTION}"
    );
    for (name, deg, n, dih, tw) in [("lift", 149.0, 6, 5.0, -1.5), ("dingle", 31.0, 5, 4.0, 3.0)] {
        text.push_str(&format!(
            "[[arm]]\nname = \"{name}\"\ndihedral_deg = {dih}\ntwist_deg = {tw}\nelements = [\n"
        ));
        let t = f64::to_radians(deg);
        for k in 0..n {
            let r = 6.15 + 2.4 * k as f64;
            text.push_str(&format!(
                "  {{ x_cm = {:.15}, y_cm = {:.15}, span_dir_deg = {deg} }},\n",
                r * t.cos(),
                r * t.sin()
            ));
        }
        text.push_str("]\n");
    }
    load(&text).unwrap()
}

#[test]
fn classic2d_as_a_plan_form_gives_the_hand_written_elements() {
    // Same positions, span axes and areas to 1e-9 (SI) as the unrounded hand-written list; the
    // same masses, sections, dihedral and twist; and the shipped file (rounded to 0.001 cm, i.e.
    // 5e-6 m) to its rounding.
    let plan = design("classic2d-plan");
    let by_hand = classic2d_by_hand();
    let shipped = design("classic2d");
    assert_eq!(plan.elements.len(), 11);
    for (reference, tol_pos) in [(&by_hand, 1e-9), (&shipped, 5.1e-6)] {
        assert_eq!(plan.elements.len(), reference.elements.len());
        for (i, (p, h)) in plan.elements.iter().zip(&reference.elements).enumerate() {
            assert_eq!(p.arm, h.arm, "element {i}");
            for k in 0..2 {
                assert_close(
                    &format!("element {i} position[{k}]"),
                    p.position_m[k],
                    h.position_m[k],
                    tol_pos,
                );
                assert_close(
                    &format!("element {i} span_dir[{k}]"),
                    p.span_dir[k],
                    h.span_dir[k],
                    1e-12,
                );
            }
            assert_close(&format!("element {i} area"), p.area_m2, h.area_m2, 1e-9);
            assert_close(&format!("element {i} span"), p.span_m, h.span_m, 1e-9);
            assert_close(&format!("element {i} chord"), p.chord_m, h.chord_m, 1e-12);
            assert_eq!(p.mass_kg, h.mass_kg);
            assert_eq!(p.section, h.section);
            assert_eq!(p.dihedral_rad, h.dihedral_rad);
            assert_eq!(p.twist_rad, h.twist_rad);
        }
    }
    let (a, b) = (plan.boomerang().mass, by_hand.boomerang().mass);
    assert_close("I3", a.i3_kg_m2, b.i3_kg_m2, 1e-12 * b.i3_kg_m2);
    assert_close("COM y", a.com_m[1], b.com_m[1], 1e-9);
}

#[test]
fn default_strip_count_is_one_per_2_5_cm_and_units_convert() {
    // 12 cm of strips → ceil(12 / 2.5) = 5 strips of 2.4 cm. The same arm in mm and in inches.
    let base = |len: &str, chord: &str| {
        format!(
            "name = \"u\"\n[defaults]\nmass_g = 4\n{SECTION}[hub]\nelbow_deg = 110\n\
             [[arm]]\nname = \"a\"\n[arm.plan]\n{len}\n{chord}\nstrips_start_cm = 3\n\
             [[arm]]\nname = \"b\"\n[arm.plan]\n{len}\n{chord}\nstrips_start_cm = 3\n"
        )
    };
    let cm = load(&base("length_cm = 15", "chord_cm = 5.08")).unwrap();
    let mm = load(&base("length_mm = 150", "chord_mm = 50.8")).unwrap();
    let inch = load(&base("length_in = 5.905511811023622", "chord_in = 2")).unwrap();
    assert_eq!(cm.elements.len(), 10);
    for d in [&mm, &inch] {
        assert_eq!(d.elements.len(), 10);
        for (a, b) in cm.elements.iter().zip(&d.elements) {
            assert_close("span", a.span_m, b.span_m, 1e-12);
            assert_close("chord", a.chord_m, b.chord_m, 1e-12);
            assert_close("x", a.position_m[0], b.position_m[0], 1e-12);
        }
    }
    assert_close("span (cm)", cm.elements[0].span_m * 100.0, 2.4, 1e-12);
    // The elbow puts the first arm at 90 + 55 = 145°.
    assert_close(
        "direction",
        cm.elements[0].span_dir[1]
            .atan2(cm.elements[0].span_dir[0])
            .to_degrees(),
        145.0,
        1e-12,
    );
}

#[test]
fn banana_arm_strips_follow_the_centreline() {
    // A centreline along a quarter circle of radius 20 cm about (0, −20), from (0, 0) to
    // (20, −20), as 31 points: each strip's centre lies on the circle (to the polyline's sag,
    // r(1 − cos(π/120)) ≈ 0.07 mm), and its span direction is the circle's tangent there (to
    // the polygon's half-angle steps, 1.5°).
    let mut points = Vec::new();
    for k in 0..=30 {
        let a = std::f64::consts::FRAC_PI_2 * (1.0 - k as f64 / 30.0);
        points.push(format!(
            "[{:.12}, {:.12}]",
            20.0 * a.cos(),
            -20.0 + 20.0 * a.sin()
        ));
    }
    let text = format!(
        "name = \"banana\"\n[defaults]\nmass_g = 3\n{SECTION}\
         [[arm]]\nname = \"a\"\n[arm.plan]\ncentreline_cm = [{}]\nchord_cm = 4\nstrips = 10\n\
         [[arm]]\nname = \"b\"\n[arm.plan]\ndirection_deg = 180\nlength_cm = 15\nchord_cm = 4\nstrips_start_cm = 3\n",
        points.join(", ")
    );
    let d = load(&text).unwrap();
    let strips: Vec<_> = d.arm_elements(0).collect();
    assert_eq!(strips.len(), 10);
    let arc = std::f64::consts::FRAC_PI_2 * 20.0;
    for (k, e) in strips.iter().enumerate() {
        let (x, y) = (e.position_m[0] * 100.0, e.position_m[1] * 100.0);
        let r = x.hypot(y + 20.0);
        assert_close(&format!("strip {k} radius (cm)"), r, 20.0, 0.01);
        // Outward along the arc the tangent is (sin a, −cos a) at the angle a of the point.
        let a = (y + 20.0).atan2(x);
        let tangent = [a.sin(), -a.cos()];
        let dot = tangent[0] * e.span_dir[0] + tangent[1] * e.span_dir[1];
        assert!(
            dot > (1.5f64).to_radians().cos(),
            "strip {k}: span direction {:?} against the tangent {tangent:?}",
            e.span_dir
        );
        // Span: the arc length over 10 strips (the polyline's length, to 0.03%).
        assert_close(
            &format!("strip {k} span (cm)"),
            e.span_m * 100.0,
            arc / 10.0,
            arc / 10.0 * 3e-4,
        );
    }
    // The strips go round the curve in order: the span direction turns clockwise by about 90°.
    let first = strips[0].span_dir[1]
        .atan2(strips[0].span_dir[0])
        .to_degrees();
    let last = strips[9].span_dir[1]
        .atan2(strips[9].span_dir[0])
        .to_degrees();
    assert_close("turn (deg)", first - last, 81.0, 1.6);
}

#[test]
fn tapered_and_rounded_arms_have_the_outline_s_area() {
    // Chord 6 → 3 cm over 20 cm, rounded tip (radius 1.5 cm): the strips' areas add to the
    // outline's, ∫ chord over the straight part plus the half disc.
    let text = format!(
        "name = \"taper\"\n[material]\nname = \"birch-ply\"\nthickness_mm = 6\n[defaults]\n{SECTION}\
         [[arm]]\nname = \"a\"\n[arm.plan]\ndirection_deg = 0\nlength_cm = 20\nchord_root_cm = 6\nchord_tip_cm = 3\nrounded_tip = true\n\
         [[arm]]\nname = \"b\"\n[arm.plan]\ndirection_deg = 180\nlength_cm = 20\nchord_root_cm = 6\nchord_tip_cm = 3\nrounded_tip = true\n"
    );
    let d = load(&text).unwrap();
    let area_cm2: f64 = d.arm_elements(0).map(|e| e.area_m2 * 1e4).sum();
    // Straight part 0..18.5 cm: chord 6 − 0.15 s; then the half disc of radius 1.5.
    let straight = 6.0 * 18.5 - 0.075 * 18.5 * 18.5;
    let want = straight + 0.5 * std::f64::consts::PI * 1.5 * 1.5;
    assert_close("arm area (cm2)", area_cm2, want, 1e-9);
    assert_eq!(d.arm_elements(0).count(), 8, "20 cm at 2.5 cm a strip");
}

#[track_caller]
fn refused(text: &str, field: &str, words: &str) {
    let err = load(text).expect_err("should be refused");
    assert!(err.contains(field), "error names `{field}`: {err}");
    assert!(err.contains(words), "error says `{words}`: {err}");
}

fn two_arms(plan_a: &str, plan_b: &str) -> String {
    format!(
        "name = \"bad\"\n[defaults]\nmass_g = 4\n{SECTION}\
         [[arm]]\nname = \"a\"\n[arm.plan]\n{plan_a}\n[[arm]]\nname = \"b\"\n[arm.plan]\n{plan_b}\n"
    )
}

const GOOD: &str = "direction_deg = 180\nlength_cm = 15\nchord_cm = 5\nstrips_start_cm = 3";

#[test]
fn bad_plan_forms_are_refused_with_the_field_named() {
    refused(
        &two_arms("direction_deg = 0\nlength_cm = 0\nchord_cm = 5", GOOD),
        "arm[0].plan.length_cm",
        "greater than 0",
    );
    refused(
        &two_arms("direction_deg = 0\nlength_cm = -3\nchord_cm = 5", GOOD),
        "length_cm",
        "out of range",
    );
    refused(
        &two_arms("direction_deg = 0\nlength_cm = 15\nchord_cm = 0", GOOD),
        "arm[0].plan.chord_cm",
        "greater than 0",
    );
    refused(
        &two_arms("direction_deg = 0\nlength_cm = 15\nchord_mm = -40", GOOD),
        "arm[0].plan.chord_mm",
        "in mm",
    );
    refused(
        &two_arms(
            "direction_deg = 0\nlength_cm = 15\nchords_cm = [5, 0]",
            GOOD,
        ),
        "arm[0].plan.chords_cm[1]",
        "out of range",
    );
    // A hairpin centreline with a wide chord: the inner edge crosses itself.
    refused(
        &two_arms(
            "centreline_cm = [[0, 0], [12, 0], [12, 2], [4, 2]]\nchord_cm = 4",
            GOOD,
        ),
        "arm[0].plan",
        "crosses itself",
    );
    // Two arms 20° apart, strips from the vertex: they overlap at the hub.
    refused(
        &two_arms(
            "direction_deg = 0\nlength_cm = 15\nchord_cm = 5",
            "direction_deg = 20\nlength_cm = 15\nchord_cm = 5",
        ),
        "arm[1]",
        "overlap at the hub",
    );
    // One arm is not a boomerang.
    refused(
        &format!(
            "name = \"one\"\n[defaults]\nmass_g = 4\n{SECTION}[[arm]]\nname = \"a\"\n[arm.plan]\n{GOOD}\n"
        ),
        "arm",
        "at least 2 arms",
    );
    refused(
        &two_arms(
            "direction_deg = 0\nlength_cm = 15\nlength_mm = 150\nchord_cm = 5",
            GOOD,
        ),
        "length_mm",
        "twice",
    );
    refused(
        &two_arms("length_cm = 15\nchord_cm = 5", GOOD),
        "arm[0].plan.direction_deg",
        "direction",
    );
    refused(
        &two_arms(
            "direction_deg = 0\nlength_cm = 15\nchord_cm = 5\nleading_edge = \"right\"",
            GOOD,
        ),
        "leading_edge",
        "left-handed",
    );
    refused(
        &two_arms(
            "direction_deg = 0\nlength_cm = 15\nchord_cm = 5\nstrips_start_cm = 15",
            GOOD,
        ),
        "strips_start_cm",
        "beyond",
    );
    refused(
        &two_arms("direction_deg = 0\nlength_cm = 15\nchord_root_cm = 5", GOOD),
        "chord_tip_cm",
        "both",
    );
}

#[test]
fn errors_point_at_the_line() {
    let text = two_arms("direction_deg = 0\nlength_cm = 15\nchord_cm = -1", GOOD);
    let err = load(&text).unwrap_err();
    // The chord is on line 14 of the text.
    let line = text
        .lines()
        .position(|l| l.starts_with("chord_cm = -1"))
        .unwrap()
        + 1;
    assert!(err.contains(&format!("t.toml:{line}:")), "{err}");
}

/// Regression (issue 33, item 11): a centreline too long was refused as "`centreline_cm` =
/// 298.48", a length shown as if it were a point. It now says what was measured, and how.
#[test]
fn a_centreline_too_long_says_it_is_the_length_along_it() {
    let err = load(&two_arms(
        "centreline_cm = [[0, 0], [90, 0], [90, 60]]\nchord_cm = 5",
        GOOD,
    ))
    .unwrap_err();
    assert!(
        err.contains("`arm[0].plan.centreline_cm`"),
        "names the field: {err}"
    );
    assert!(
        err.contains("the arm's length measured along its centreline is"),
        "says it is a length along the line: {err}"
    );
    assert!(!err.contains("= 150"), "not shown as a point value: {err}");
}
