//! Mass properties against formulas for simple shapes, and the shipped designs against the
//! PHYSICS.md section 9 targets (within 2%).

use crate::common;

use boomsim::design::{Design, builtin};
use common::{assert_close, design};

/// One design file's text with the given elements (x, y, span direction) and uniform plates.
fn plates(elements: &[(f64, f64, f64)], span_cm: f64, chord_cm: f64, mass_g: f64) -> Design {
    let mut text = format!(
        "name = \"test\"\n[defaults]\nspan_cm = {span_cm}\nchord_cm = {chord_cm}\nmass_g = {mass_g}\n\
         alpha_s_forward_deg = 2\nalpha_s_backward_deg = 1\nstall_deg = 12\n\
         drag_chordwise = 0.05\ndrag_spanwise = 0.05\n[[arm]]\nname = \"a\"\nelements = [\n"
    );
    for (x, y, d) in elements {
        text.push_str(&format!(
            "  {{ x_cm = {x}, y_cm = {y}, span_dir_deg = {d} }},\n"
        ));
    }
    text.push_str("]\n");
    Design::from_toml("test.toml", &text).unwrap()
}

const G_CM2: f64 = 1e-7; // kg·m² per g·cm²

#[test]
fn single_plate_has_the_rectangle_formulas() {
    // A 4 g plate, span 3 cm along x, chord 2 cm: about x (its span axis) m·chord²/12, about y
    // (its chord axis) m·span²/12, I3 the sum. Span along x gives the smaller moment about x_b.
    let d = plates(&[(5.0, -2.0, 0.0)], 3.0, 2.0, 4.0);
    let m = d.boomerang().mass;
    assert_close("M (kg)", m.mass_kg, 0.004, 1e-15);
    assert_close("COM x", m.com_m[0], 0.05, 1e-15);
    assert_close("COM y", m.com_m[1], -0.02, 1e-15);
    assert_close("I1 (g cm2)", m.i1_kg_m2 / G_CM2, 4.0 * 4.0 / 12.0, 1e-9);
    assert_close("I2 (g cm2)", m.i2_kg_m2 / G_CM2, 4.0 * 9.0 / 12.0, 1e-9);
    assert_close("I3", m.i3_kg_m2, m.i1_kg_m2 + m.i2_kg_m2, 1e-18);
    assert_close("area (cm2)", m.area_m2 * 1e4, 6.0, 1e-12);
    assert_close("principal angle", m.principal_angle_rad, 0.0, 1e-12);
    // R reaches the middle of the tip edge: half the span from the centre.
    assert_close("R (cm)", m.radius_m * 100.0, 1.5, 1e-12);
}

#[test]
fn plate_spanning_y_is_rotated_by_a_quarter_turn() {
    // Span along y: the smaller moment is about y, so the plan turns by ±90° (the smallest
    // rotation that puts it on x_b), and the element's span then lies along x_b.
    let d = plates(&[(0.0, 0.0, 90.0)], 3.0, 2.0, 4.0);
    let b = d.boomerang();
    assert_close(
        "|angle|",
        b.mass.principal_angle_rad.abs(),
        std::f64::consts::FRAC_PI_2,
        1e-12,
    );
    assert_close(
        "span along x_b",
        b.elements[0].span_dir_plan.x.abs(),
        1.0,
        1e-12,
    );
    assert!(b.mass.i1_kg_m2 < b.mass.i2_kg_m2);
}

#[test]
fn two_point_like_plates_follow_the_parallel_axis_theorem() {
    // Two 5 g plates 20 cm apart along a line at 30°: COM midway, I about the line's normal is
    // 2·m·10² plus the plates' own; the principal x_b lies along the line, rotated by 30°.
    let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let d = plates(
        &[(10.0 * c, 10.0 * s, 30.0), (-10.0 * c, -10.0 * s, 210.0)],
        1.0,
        1.0,
        5.0,
    );
    let m = d.boomerang().mass;
    let own = 5.0 * 1.0 / 12.0;
    assert_close("COM", m.com_m[0].hypot(m.com_m[1]), 0.0, 1e-15);
    assert_close("I1 (g cm2)", m.i1_kg_m2 / G_CM2, 2.0 * own, 1e-9);
    assert_close(
        "I2 (g cm2)",
        m.i2_kg_m2 / G_CM2,
        2.0 * (5.0 * 100.0 + own),
        1e-9,
    );
    assert_close(
        "angle (deg)",
        m.principal_angle_rad.to_degrees(),
        30.0,
        1e-9,
    );
    let b = d.boomerang();
    assert_close("element on x_b", b.elements[0].position.y, 0.0, 1e-15);
    assert_close("|x|", b.elements[0].position.x.abs(), 0.1, 1e-15);
}

#[test]
fn three_fold_symmetric_plan_is_not_rotated() {
    let arms: Vec<(f64, f64, f64)> = (0..3)
        .map(|k| {
            let a = (17.0 + 120.0 * k as f64).to_radians();
            (8.0 * a.cos(), 8.0 * a.sin(), 17.0 + 120.0 * k as f64)
        })
        .collect();
    let m = plates(&arms, 3.0, 4.0, 5.0).boomerang().mass;
    assert_eq!(m.principal_angle_rad, 0.0);
    assert_close("I1 = I2", m.i1_kg_m2, m.i2_kg_m2, 1e-9 * m.i2_kg_m2);
}

/// PHYSICS.md section 9 targets: M (g), I3 (g·cm²), A_tot (cm²), Rg (cm), R (cm).
fn check_targets(name: &str, targets: [f64; 5]) {
    let m = design(name).boomerang().mass;
    let got = [
        m.mass_kg * 1e3,
        m.i3_kg_m2 / G_CM2,
        m.area_m2 * 1e4,
        m.radius_of_gyration_m * 100.0,
        m.radius_m * 100.0,
    ];
    for ((label, g), t) in ["M", "I3", "A_tot", "Rg", "R"].iter().zip(got).zip(targets) {
        assert!(
            (g - t).abs() <= 0.02 * t,
            "{name} {label}: got {g:.3}, target {t} ± 2%"
        );
    }
}

#[test]
fn classic2d_meets_its_targets() {
    check_targets("classic2d", [48.0, 5475.0, 132.0, 10.68, 16.17]);
    assert_eq!(design("classic2d").elements.len(), 11);
}

#[test]
fn tri3_meets_its_targets() {
    check_targets("tri3", [44.4, 3980.0, 108.0, 9.5, 13.3]);
    assert_eq!(design("tri3").elements.len(), 9);
}

#[test]
fn hex6_is_tri3_doubled() {
    let tri = design("tri3").boomerang().mass;
    let hex = design("hex6").boomerang().mass;
    assert_close("M", hex.mass_kg, 2.0 * tri.mass_kg, 1e-9);
    assert_close("area", hex.area_m2, 2.0 * tri.area_m2, 1e-12);
    assert!(
        (hex.i3_kg_m2 - 2.0 * tri.i3_kg_m2).abs() <= 1e-3 * tri.i3_kg_m2,
        "I3 {} vs 2×{}",
        hex.i3_kg_m2,
        tri.i3_kg_m2
    );
}

#[test]
fn shipped_three_fold_symmetric_designs_are_not_rotated() {
    // PHYSICS.md section 2: I1 and I2 equal to within 1e-9 relative → no rotation at all. The
    // files give coordinates to 1e-9 cm so that tri3 and hex6 really are symmetric to that level.
    for name in ["tri3", "hex6"] {
        let m = design(name).boomerang().mass;
        assert_eq!(m.principal_angle_rad, 0.0, "{name}");
        assert!(
            (m.i2_kg_m2 - m.i1_kg_m2) <= 1e-9 * m.i2_kg_m2,
            "{name}: I1 {} I2 {}",
            m.i1_kg_m2,
            m.i2_kg_m2
        );
    }
}

#[test]
fn built_in_copies_match_the_files() {
    for name in builtin::NAMES {
        let from_file = design(name);
        let built_in = Design::builtin(name).unwrap();
        assert_eq!(from_file.elements, built_in.elements, "{name}");
    }
}
