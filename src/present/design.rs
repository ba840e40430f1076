//! A design's words: its material and carved solid, as the plan sheet and `design show` write
//! them, each arm's dihedral and twist as the plan figure writes them, and what a tuning value's
//! "own" column is on the terminal UI's Tuning tab.

use crate::design::solid::{Profile, SolidMass};
use crate::design::{Boomerang, Material, TuningParam};
use crate::units::{fmt_num, rad_to_deg};

/// "2.0°", or "0.0–2.0°" when the values differ; "—" for none.
pub fn angle_span_words(values: impl Iterator<Item = f64>) -> String {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() {
        return "—".to_string();
    }
    if (hi - lo).abs() < 0.05 {
        format!("{:.1}°", lo + 0.0)
    } else {
        format!("{lo:.1}–{hi:.1}°")
    }
}

/// Arm `arm`'s dihedral and twist over its elements, each in words: `dihedral 5.0°` and
/// `twist −1.5°` (a range where its elements differ).
pub fn arm_angle_parts(b: &Boomerang, arm: usize) -> [String; 2] {
    let elements = || b.elements.iter().filter(move |e| e.foil.arm == arm);
    [
        format!(
            "dihedral {}",
            angle_span_words(elements().map(|e| rad_to_deg(e.foil.dihedral_rad)))
        ),
        format!(
            "twist {}",
            angle_span_words(elements().map(|e| rad_to_deg(e.foil.twist_rad)))
        ),
    ]
}

/// [`arm_angle_parts`] on one line: `dihedral 5.0°, twist −1.5°`.
pub fn arm_angle_words(b: &Boomerang, arm: usize) -> String {
    arm_angle_parts(b, arm).join(", ")
}

/// The one dihedral and twist of every arm, when the boomerang has more than one arm and they
/// all have the same ([`arm_angle_words`]): a figure too small for a note at each arm says it
/// once.
pub fn alike_arm_words(b: &Boomerang) -> Option<String> {
    let first = arm_angle_words(b, 0);
    (b.arms.len() > 1 && (1..b.arms.len()).all(|i| arm_angle_words(b, i) == first)).then_some(first)
}

/// The material in words: `birch-ply (0.68 g/cm³), 6 mm, fill 0.8`.
pub fn material_words(m: &Material) -> String {
    let what = match &m.name {
        Some(n) => format!("{n} ({} g/cm³)", fmt_num(m.density_g_cm3)),
        None => format!("{} g/cm³", fmt_num(m.density_g_cm3)),
    };
    format!(
        "{what}, {} mm, fill {}",
        fmt_num(m.thickness_mm),
        fmt_num(m.fill)
    )
}

/// The unit column of a tuning value on the Tuning tab: the registry's unit, or `DF` for the
/// tape flaps' drag factor (a number without a unit, added to the arm's DF_c and DF_s).
pub fn tuning_unit_words(p: TuningParam) -> &'static str {
    match p {
        TuningParam::TapeDrag => "DF",
        p => p.unit(),
    }
}

/// What the Tuning tab's "own" column holds for a tuning value, said under the selected row:
/// the arm as made, before any tuning (its mass is its own, not a weight taped on).
pub fn tuning_own_words(p: TuningParam) -> &'static str {
    match p {
        TuningParam::Twist | TuningParam::Dihedral => "own: as made",
        TuningParam::AddedMass => "own: arm mass",
        TuningParam::TapeDrag => "own: the arm's DF_c",
    }
}

/// The carved solid the strips' mass comes from, in words: `the carved solid, 136.8 cm³ ×
/// birch-ply (0.68 g/cm³) = 93.02 g (6 mm sheet; leading edge rounded over 10 mm, trailing
/// bevel 20 mm, 1 mm edges: 78% of the blank)`.
pub fn solid_words(m: &Material, s: &SolidMass) -> String {
    let what = match &m.name {
        Some(n) => format!("{n} ({} g/cm³)", fmt_num(m.density_g_cm3)),
        None => format!("{} g/cm³", fmt_num(m.density_g_cm3)),
    };
    let mm = |v: f64| fmt_num((v * 1e4).round() / 10.0);
    format!(
        "the carved solid, {:.1} cm³ × {what} = {:.2} g ({} mm sheet; leading edge rounded over {} mm, trailing bevel {} mm, {} mm edges: {:.0}% of the blank)",
        s.volume_m3 * 1e6,
        s.mass_kg * 1e3,
        fmt_num(m.thickness_mm),
        mm(s.profile.leading_edge_m),
        mm(s.profile.trailing_bevel_m),
        mm(s.profile.edge_m),
        100.0 * s.fill()
    )
}

/// What a solid holds and leaves out, one line a point, for `boomsim solid` and the solid
/// figure's header: its size, volume and mass; its profile; that it is right-handed and flat.
pub fn solid_lines(
    triangles: usize,
    volume_m3: f64,
    size_m: [f64; 3],
    material: Option<&Material>,
    profile: &Profile,
    default_profile: bool,
    hand: crate::throw::Hand,
) -> Vec<String> {
    let mm = |v: f64| fmt_num((v * 1e4).round() / 10.0);
    let mass = material.map_or(String::new(), |m| {
        let what = m
            .name
            .clone()
            .unwrap_or_else(|| format!("{} g/cm³", fmt_num(m.density_g_cm3)));
        format!(", {:.1} g of {what}", volume_m3 * m.density_g_cm3 * 1e6)
    });
    vec![
        format!(
            "{triangles} triangles, {:.1} cm³{mass}; {:.0} × {:.0} × {} mm",
            volume_m3 * 1e6,
            size_m[0] * 1e3,
            size_m[1] * 1e3,
            mm(size_m[2])
        ),
        format!(
            "flat bottom; leading edges rounded over {} mm, trailing edges bevelled over {} mm, {} mm left at the edges{}",
            mm(profile.leading_edge_m),
            mm(profile.trailing_bevel_m),
            mm(profile.edge_m),
            if default_profile {
                " (the default profile: the file has no [profile])"
            } else {
                ""
            }
        ),
        match hand {
            crate::throw::Hand::Right => "right-handed",
            crate::throw::Hand::Left => "left-handed (the mirror image of the file's plan)",
        }
        .to_string()
            + ", printed flat: dihedral and twist are not in it (bend or sand them in)",
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_material_reads_with_its_name_only_when_it_has_one() {
        let mut m = Material {
            name: Some("birch-ply".to_string()),
            density_g_cm3: 0.68,
            thickness_mm: 6.0,
            fill: 0.8,
        };
        assert_eq!(material_words(&m), "birch-ply (0.68 g/cm³), 6 mm, fill 0.8");
        m.name = None;
        assert_eq!(material_words(&m), "0.68 g/cm³, 6 mm, fill 0.8");
    }

    #[test]
    fn arms_alike_are_said_once() {
        use crate::design::Design;
        let tri3 = Design::builtin("tri3").expect("built in").boomerang();
        assert_eq!(
            alike_arm_words(&tri3).as_deref(),
            Some("dihedral 0.0°, twist 0.0°")
        );
        // classic2d's two arms differ (5.0° and 4.0° of dihedral).
        let classic = Design::builtin("classic2d").expect("built in").boomerang();
        assert_eq!(alike_arm_words(&classic), None);
        assert_eq!(arm_angle_words(&classic, 0), "dihedral 5.0°, twist -1.5°");
        assert_eq!(angle_span_words([0.0, 2.0].into_iter()), "0.0–2.0°");
    }
}
