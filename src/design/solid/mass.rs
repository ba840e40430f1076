//! The strips' masses from the carved solid, the last carvings kept.

use super::error::SolidError;
use super::heightfield::Heightfield;
use super::plan::{PlanShape, plan_shapes};
use super::profile::Profile;
use crate::design::element::Arm;

/// The strips' mass worked out from the carved solid (`[profile]`).
#[derive(Debug, Clone, PartialEq)]
pub struct SolidMass {
    /// The profile carved.
    pub profile: Profile,
    /// The solid's volume (m³).
    pub volume_m3: f64,
    /// The plan's area (m²).
    pub plan_area_m2: f64,
    /// The solid's mass, volume × density (kg), before any scaling to a measured mass.
    pub mass_kg: f64,
}

impl SolidMass {
    /// The share of the flat blank (the plan × the sheet's thickness) the carving leaves.
    pub fn fill(&self) -> f64 {
        self.volume_m3 / (self.plan_area_m2 * self.profile.thickness_m)
    }
}

/// The strips' masses (kg) from the solid of `arms` carved to `profile` in a material of
/// `density_g_cm3`: each strip (centre `centres_m`) gets the volume nearest it × the density.
///
/// Carving takes tens of milliseconds, and a design is cut again for every value a search, a
/// map or a slider tries — most of which (twist, dihedral, weights, the throw) leave the plan,
/// the profile and the material as they were. So the last [`CARVED_KEPT`] answers are kept,
/// each under the exact text of what it was carved from (the plan's polygons and edge kinds,
/// the strips' centres, the profile and the density, every number written to the last bit): the
/// same inputs give the same masses, bit for bit, whether carved or kept.
pub fn strip_masses(
    arms: &[Arm],
    centres_m: &[[f64; 2]],
    profile: &Profile,
    density_g_cm3: f64,
) -> Result<(Vec<f64>, SolidMass), SolidError> {
    let shapes = plan_shapes(arms)?;
    let key = format!("{shapes:?}|{centres_m:?}|{profile:?}|{density_g_cm3:?}");
    let kept = CARVED
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some((_, answer)) = kept.iter().find(|(k, _)| *k == key) {
        return Ok(answer.clone());
    }
    drop(kept);
    let answer = carved_strip_masses(&shapes, centres_m, profile, density_g_cm3)?;
    let mut kept = CARVED
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    if kept.len() >= CARVED_KEPT {
        kept.remove(0);
    }
    kept.push((key, answer.clone()));
    Ok(answer)
}

/// How many carvings [`strip_masses`] keeps.
pub const CARVED_KEPT: usize = 8;

/// The carvings kept, oldest first, each under the text of its inputs.
type Carvings = Vec<(String, (Vec<f64>, SolidMass))>;
static CARVED: std::sync::Mutex<Carvings> = std::sync::Mutex::new(Vec::new());

/// [`strip_masses`] without the kept answers: the carving itself.
fn carved_strip_masses(
    shapes: &[PlanShape],
    centres_m: &[[f64; 2]],
    profile: &Profile,
    density_g_cm3: f64,
) -> Result<(Vec<f64>, SolidMass), SolidError> {
    let field = Heightfield::build(shapes, profile)?;
    let density_kg_m3 = density_g_cm3 * 1e3;
    let masses: Vec<f64> = field
        .volume_near_m3(centres_m)
        .iter()
        .map(|v| v * density_kg_m3)
        .collect();
    let volume_m3 = field.volume_m3();
    Ok((
        masses,
        SolidMass {
            profile: *profile,
            volume_m3,
            plan_area_m2: field.plan_area_m2(),
            mass_kg: volume_m3 * density_kg_m3,
        },
    ))
}
