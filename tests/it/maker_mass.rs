//! Mass as a maker gives it: from the material (area × thickness × density × fill), scaled to a
//! measured total, and weights (point masses) that move the COM and turn the principal axes,
//! all against values worked out by hand.

use crate::common;

use boomsim::design::Design;
use common::assert_close;

const SECTION: &str = "alpha_s_forward_deg = 4.0\nalpha_s_backward_deg = 0.5\nstall_deg = 10.0\n\
                       drag_chordwise = 0.025\ndrag_spanwise = 0.01\n";

/// Two straight arms along +x and −x, 15 cm long, 5 cm chord, strips from 3 cm: 5 strips of
/// 2.4 × 5 cm each, centres at 4.2, 6.6, 9.0, 11.4, 13.8 cm.
fn stick(extra_top: &str, extra_bottom: &str) -> String {
    format!(
        "name = \"stick\"\n{extra_top}\n[defaults]\n{SECTION}\
         [[arm]]\nname = \"a\"\n[arm.plan]\ndirection_deg = 0\nlength_cm = 15\nchord_cm = 5\nstrips_start_cm = 3\n\
         [[arm]]\nname = \"b\"\n[arm.plan]\ndirection_deg = 180\nlength_cm = 15\nchord_cm = 5\nstrips_start_cm = 3\n\
         {extra_bottom}"
    )
}

fn load(text: &str) -> Result<Design, String> {
    Design::from_toml("m.toml", text).map_err(|e| e.to_string())
}

const BIRCH: &str = "[material]\nname = \"birch-ply\"\nthickness_mm = 6";

#[test]
fn strip_mass_is_area_times_thickness_density_and_fill() {
    // 12 cm² × 0.6 cm × 0.68 g/cm³ × 0.8 (the default fill) = 3.9168 g a strip.
    let d = load(&stick(BIRCH, "")).unwrap();
    assert_eq!(d.elements.len(), 10);
    for e in &d.elements {
        assert_close("strip mass (g)", e.mass_kg * 1e3, 3.9168, 1e-12);
    }
    let m = d.boomerang().mass;
    assert_close("M (g)", m.mass_kg * 1e3, 39.168, 1e-11);
    // A fill of 1 and a density by number: 12 × 0.6 × 1.2 = 8.64 g.
    let d = load(&stick(
        "[material]\ndensity_g_cm3 = 1.2\nthickness_mm = 6\nfill = 1",
        "",
    ))
    .unwrap();
    assert_close("strip mass (g)", d.elements[0].mass_kg * 1e3, 8.64, 1e-12);
    // Thickness in inches: 0.25 in = 6.35 mm.
    let d = load(&stick(
        "[material]\nname = \"birch-ply\"\nthickness_in = 0.25",
        "",
    ))
    .unwrap();
    assert_close(
        "strip mass (g)",
        d.elements[0].mass_kg * 1e3,
        12.0 * 0.635 * 0.68 * 0.8,
        1e-12,
    );
}

#[test]
fn measured_mass_scales_every_strip() {
    // Weighed at 50 g: each of the 10 equal strips is 5 g, the COM and the shape unchanged.
    let d = load(&stick(&format!("mass_g = 50\n{BIRCH}"), "")).unwrap();
    for e in &d.elements {
        assert_close("strip mass (g)", e.mass_kg * 1e3, 5.0, 1e-12);
    }
    assert_close(
        "computed (g)",
        d.mass_sources.computed_g.unwrap(),
        39.168,
        1e-11,
    );
    assert_eq!(d.mass_sources.measured_g, Some(50.0));
    let m = d.boomerang().mass;
    assert_close("M (g)", m.mass_kg * 1e3, 50.0, 1e-12);
}

#[test]
fn a_3_g_weight_moves_the_com_and_turns_the_principal_axes() {
    // Ten 5 g strips (2.4 × 5 cm) at x = ±4.2, ±6.6, ±9.0, ±11.4, ±13.8 cm on y = 0, and 3 g at
    // (8, 1.5) cm. By hand (g, cm): M = 53; COM = (3·8, 3·1.5)/53 = (0.45283, 0.08491).
    // Inertia about the COM (parallel axes): each strip's own m·c²/12 about x and m·s²/12 about y.
    let d = load(&stick(
        &format!("mass_g = 50\n{BIRCH}"),
        "[[weight]]\nname = \"coin\"\nmass_g = 3\nx_cm = 8\ny_cm = 1.5\n",
    ))
    .unwrap();
    let m = d.boomerang().mass;
    let (big_m, cx, cy) = (53.0, 24.0 / 53.0, 4.5 / 53.0);
    assert_close("M (g)", m.mass_kg * 1e3, big_m, 1e-12);
    assert_close("COM x (cm)", m.com_m[0] * 100.0, cx, 1e-12);
    assert_close("COM y (cm)", m.com_m[1] * 100.0, cy, 1e-12);
    let xs = [4.2, 6.6, 9.0, 11.4, 13.8];
    let (mut jxx, mut jyy, mut jxy) = (0.0, 0.0, 0.0);
    for x in xs.iter().flat_map(|&x| [x, -x]) {
        let (dx, dy) = (x - cx, -cy);
        jxx += 5.0 * dy * dy + 5.0 * 25.0 / 12.0;
        jyy += 5.0 * dx * dx + 5.0 * 2.4 * 2.4 / 12.0;
        jxy -= 5.0 * dx * dy;
    }
    let (dx, dy) = (8.0 - cx, 1.5 - cy);
    jxx += 3.0 * dy * dy;
    jyy += 3.0 * dx * dx;
    jxy -= 3.0 * dx * dy;
    let mean = 0.5 * (jxx + jyy);
    let half = (0.25 * (jxx - jyy) * (jxx - jyy) + jxy * jxy).sqrt();
    // The smaller moment's axis: θ = ½ atan2(2Jxy, Jxx − Jyy) + 90°, wrapped into (−90°, 90°].
    let mut angle = 0.5 * (2.0 * jxy).atan2(jxx - jyy) + std::f64::consts::FRAC_PI_2;
    if angle > std::f64::consts::FRAC_PI_2 {
        angle -= std::f64::consts::PI;
    }
    let g_cm2 = 1e-7;
    assert_close("I1 (g cm2)", m.i1_kg_m2 / g_cm2, mean - half, 1e-9);
    assert_close("I2 (g cm2)", m.i2_kg_m2 / g_cm2, mean + half, 1e-9);
    assert_close("principal angle (rad)", m.principal_angle_rad, angle, 1e-12);
    // Without the weight the stick is symmetric: the axes lie along x; the coin turns them.
    let bare = load(&stick(&format!("mass_g = 50\n{BIRCH}"), ""))
        .unwrap()
        .boomerang()
        .mass;
    assert_close("bare angle", bare.principal_angle_rad, 0.0, 1e-12);
    assert!(angle.abs() > 1e-3, "the coin turns the axes by {angle} rad");
    // The weight adds 3·(8² + 1.5²) − 53·|COM|² to I3 (parallel axes about the new COM).
    let added = 3.0 * (64.0 + 2.25) - big_m * (cx * cx + cy * cy);
    assert_close(
        "I3 added (g cm2)",
        (m.i3_kg_m2 - bare.i3_kg_m2) / g_cm2,
        added,
        1e-9,
    );
}

#[test]
fn weights_along_an_arm_and_holes() {
    // `along = 0.5` on arm b (pointing along −x, 15 cm) is (−7.5, 0); a −2 g hole at (10, 0).
    let d = load(&stick(
        &format!("mass_g = 50\n{BIRCH}"),
        "[[weight]]\nmass_g = 4\narm = \"b\"\nalong = 0.5\n[[weight]]\nname = \"hole\"\nmass_g = -2\nx_mm = 100\ny_mm = 0\n",
    ))
    .unwrap();
    assert_eq!(d.weights[0].name, "weight1");
    assert_close("x (cm)", d.weights[0].position_m[0] * 100.0, -7.5, 1e-12);
    assert_close("y (cm)", d.weights[0].position_m[1] * 100.0, 0.0, 1e-12);
    let m = d.boomerang().mass;
    assert_close("M (g)", m.mass_kg * 1e3, 52.0, 1e-12);
    assert_close(
        "COM x (cm)",
        m.com_m[0] * 100.0,
        (4.0 * -7.5 - 2.0 * 10.0) / 52.0,
        1e-12,
    );
}

#[track_caller]
fn refused(text: &str, field: &str, words: &str) {
    let err = load(text).expect_err("should be refused");
    assert!(err.contains(field), "error names `{field}`: {err}");
    assert!(err.contains(words), "error says `{words}`: {err}");
}

#[test]
fn bad_materials_and_weights_are_refused() {
    refused(
        &stick("[material]\nname = \"oak-ish\"\nthickness_mm = 6", ""),
        "material.name",
        "birch-ply",
    );
    refused(
        &stick("[material]\ndensity_g_cm3 = 40\nthickness_mm = 6", ""),
        "material.density_g_cm3",
        "at most 10",
    );
    refused(
        &stick("[material]\nname = \"birch-ply\"\nthickness_mm = 0", ""),
        "material.thickness_mm",
        "at least 0.5",
    );
    refused(
        &stick(
            "[material]\nname = \"birch-ply\"\nthickness_mm = 6\nfill = 1.5",
            "",
        ),
        "material.fill",
        "at most 1",
    );
    refused(
        &stick("[material]\nname = \"birch-ply\"", ""),
        "material.thickness_mm",
        "thickness",
    );
    refused(
        &stick(&format!("mass_g = 0\n{BIRCH}"), ""),
        "mass_g",
        "at least 1",
    );
    refused(
        &stick(BIRCH, "[[weight]]\nmass_g = 3\nx_cm = 0\ny_cm = 10\n"),
        "weight[0]",
        "off the boomerang",
    );
    refused(
        &stick(BIRCH, "[[weight]]\nmass_g = 3\nx_cm = 16\ny_cm = 0\n"),
        "weight[0]",
        "off the boomerang",
    );
    refused(
        &stick(BIRCH, "[[weight]]\nmass_g = 0\nx_cm = 8\ny_cm = 0\n"),
        "weight[0].mass_g",
        "changes nothing",
    );
    refused(
        &stick(BIRCH, "[[weight]]\nmass_g = 500\nx_cm = 8\ny_cm = 0\n"),
        "weight[0].mass_g",
        "at most 100",
    );
    refused(
        &stick(BIRCH, "[[weight]]\nmass_g = 3\narm = \"c\"\nalong = 0.5\n"),
        "weight[0].arm",
        "no arm is named",
    );
    refused(
        &stick(BIRCH, "[[weight]]\nmass_g = 3\narm = \"a\"\nalong = 1.5\n"),
        "weight[0].along",
        "at most 1",
    );
    refused(
        &stick(BIRCH, "[[weight]]\nmass_g = 3\n"),
        "weight[0]",
        "place the weight",
    );
}

#[test]
fn a_hand_written_design_takes_weights_inside_its_elements_hull() {
    // classic2d with a 3 g coin near the dingle tip, and one off the plan.
    let text = boomsim::design::builtin::text("classic2d").unwrap();
    let with = format!("{text}\n[[weight]]\nname = \"coin\"\nmass_g = 3\nx_cm = 13\ny_cm = 8\n");
    let d = load(&with).unwrap();
    let m = d.boomerang().mass;
    assert_close("M (g)", m.mass_kg * 1e3, 11.0 * 4.3636 + 3.0, 1e-9);
    // And it is written back out (design files saved by the UI keep their weights).
    let again = load(&d.to_toml()).unwrap();
    assert_eq!(again.weights.len(), 1);
    assert_close(
        "reloaded M",
        again.boomerang().mass.mass_kg,
        m.mass_kg,
        1e-12,
    );
    let off = format!("{text}\n[[weight]]\nmass_g = 3\nx_cm = 0\ny_cm = -5\n");
    refused(&off, "weight[0]", "off the boomerang");
}

#[test]
fn design_show_reports_each_source_of_mass() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.toml");
    std::fs::write(
        &path,
        stick(
            &format!("mass_g = 50\n{BIRCH}"),
            "[[weight]]\nname = \"coin\"\nmass_g = 3\nx_cm = 8\ny_cm = 1.5\n",
        ),
    )
    .unwrap();
    let out = common::boomsim()
        .args(["design", "show", "--design", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("M         53.00 g"), "{text}");
    assert!(
        text.contains("50.00 g  10 strips (birch-ply (0.68 g/cm³), 6 mm, fill 0.8: 39.17 g, scaled to the measured 50 g)"),
        "{text}"
    );
    assert!(
        text.contains("+3.00 g  weight `coin` at (8.00, 1.50) cm"),
        "{text}"
    );
}

/// Regression (issue 33, item 11): 50 weights of 100 g carry the total past 5 kg; the refusal
/// blamed "the elements' mass_g". It now names the `[[weight]]` entries and the limit.
#[test]
fn weights_that_make_the_boomerang_too_heavy_are_blamed_by_name() {
    let weights = "[[weight]]\nmass_g = 100\nx_cm = 8\ny_cm = 0\n".repeat(50);
    let err = load(&stick(BIRCH, &weights)).unwrap_err().to_string();
    assert!(err.contains("`weight`"), "names the weights: {err}");
    assert!(
        err.contains("the 50 [[weight]] entries add 5000.0 g"),
        "says what they add: {err}"
    );
    assert!(
        err.contains("allowed 1 g to 5000 g"),
        "gives the limit: {err}"
    );
    assert!(
        !err.contains("elements' mass_g"),
        "does not blame the elements: {err}"
    );
}
