//! The strips' masses of a design file with a `[profile]`: from the carved solid
//! ([`crate::design::solid`]), its volume × the material's density.

use crate::design::element::{Arm, FoilElement};
use crate::design::file::{ArmSpec, DesignSpec, ElementProps};
use crate::design::material::Material;
use crate::design::solid::ProfileSpec;
use crate::input::{FieldPath, InputError, Source};

impl DesignSpec {
    /// Sets the strips' masses from the solid carved to `profile` (the `[profile]` table): the
    /// material's density and thickness, every arm a plan form, no mass given otherwise.
    pub(super) fn solid_masses(
        &self,
        source: Source<'_>,
        profile: &ProfileSpec,
        arms: &[Arm],
        elements: &mut [FoilElement],
        material: Option<&mut Material>,
    ) -> Result<crate::design::solid::SolidMass, InputError> {
        let path = FieldPath::default().key("profile");
        let Some(material) = material else {
            return Err(source.invalid(
                &path,
                "a profile carves the sheet of a [material] table: give its name (or                  density_g_cm3) and thickness_mm",
            ));
        };
        if self.material.as_ref().is_some_and(|m| m.fill.is_some()) {
            return Err(source.invalid(
                &FieldPath::default().key("material").key("fill"),
                "the [profile] gives the share of the blank that is left: leave `fill` out",
            ));
        }
        let mut owners = vec![(FieldPath::default().key("defaults"), &self.defaults)];
        let arm_props: Vec<ElementProps> = self.arms.iter().map(ArmSpec::props).collect();
        for (ai, p) in arm_props.iter().enumerate() {
            owners.push((FieldPath::default().key("arm").index(ai), p));
        }
        for (at, p) in owners {
            let given = [
                ("mass_g", p.mass_g),
                ("density_g_cm3", p.density_g_cm3),
                ("thickness_mm", p.thickness_mm),
                ("fill", p.fill),
            ];
            if let Some((key, _)) = given.iter().find(|g| g.1.is_some()) {
                return Err(source.invalid(
                    &at.key(key),
                    format!(
                        "with a [profile] the strips' mass is the solid's volume × the                          [material]'s density: leave `{key}` out (a weighed boomerang's mass_g                          goes at the top of the file)"
                    ),
                ));
            }
        }
        let carved = profile.to_profile(source, &path, material.thickness_mm)?;
        let centres: Vec<[f64; 2]> = elements.iter().map(|e| e.position_m).collect();
        let (masses, solid) =
            crate::design::solid::strip_masses(arms, &centres, &carved, material.density_g_cm3)
                .map_err(|e| source.invalid(&path, e.to_string()))?;
        for (e, m) in elements.iter_mut().zip(masses) {
            e.mass_kg = m;
        }
        material.fill = solid.fill();
        Ok(solid)
    }
}
