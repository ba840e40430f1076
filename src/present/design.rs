//! A design's words: its material, as the plan sheet and `design show` write it.

use crate::design::Material;
use crate::units::fmt_num;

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
}
