//! What a boomerang is cut from: the `[material]` table of a design file (a named sheet material
//! or a density, the sheet's thickness and the profile's fill factor), and the named materials'
//! densities with where they come from.
//!
//! A strip's mass is its plan area × thickness × density × fill. The fill factor is the share of
//! the strip's flat outline × thickness that is still material after the profile is carved: a
//! flat plate is 1; a boomerang bevelled on the leading and trailing edges and rounded on top keeps
//! about 0.8 of its blank (the default, stated in the file `design new` writes). A maker who has
//! weighed the boomerang gives `mass_g` as well, and the strip masses are scaled to it.

use serde::{Deserialize, Serialize};

use crate::input::{FieldPath, InputError, Limits, Source};

/// A named sheet material and its density.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NamedMaterial {
    /// The name as written in files and flags (`birch-ply`).
    pub name: &'static str,
    /// Density (g/cm³).
    pub density_g_cm3: f64,
    /// Where the density comes from.
    pub source: &'static str,
}

/// The named materials. Sheet densities vary by maker and moisture by ±10%: a maker who weighs
/// the sheet (or the boomerang: `mass_g`) should give that instead.
pub const MATERIALS: [NamedMaterial; 9] = [
    NamedMaterial {
        name: "birch-ply",
        density_g_cm3: 0.68,
        source: "Finnish birch plywood, 680 kg/m³ (Handbook of Finnish Plywood, Finnish Forest Industries Federation, 2002)",
    },
    NamedMaterial {
        name: "beech",
        density_g_cm3: 0.72,
        source: "European beech at 12% moisture, about 720 kg/m³ (Wagenführ, Holzatlas, 6th ed., 2007)",
    },
    NamedMaterial {
        name: "phenolic",
        density_g_cm3: 1.36,
        source: "paper-based phenolic laminate (NEMA XX, e.g. Paxolin), 1.3–1.4 g/cm³ (NEMA LI 1-1998)",
    },
    NamedMaterial {
        name: "fibreglass",
        density_g_cm3: 1.85,
        source: "glass-epoxy laminate G-10/FR-4, 1.85 g/cm³ (NEMA LI 1-1998)",
    },
    NamedMaterial {
        name: "polypropylene",
        density_g_cm3: 0.905,
        source: "polypropylene homopolymer, 0.90–0.91 g/cm³ (Osswald & Menges, Materials Science of Polymers for Engineers, 3rd ed., 2012)",
    },
    NamedMaterial {
        name: "hdpe",
        density_g_cm3: 0.955,
        source: "high-density polyethylene, 0.94–0.97 g/cm³ (Osswald & Menges, 2012)",
    },
    NamedMaterial {
        name: "acrylic",
        density_g_cm3: 1.18,
        source: "PMMA sheet, 1.18–1.19 g/cm³ (Osswald & Menges, 2012)",
    },
    NamedMaterial {
        name: "polycarbonate",
        density_g_cm3: 1.20,
        source: "polycarbonate sheet, 1.20 g/cm³ (Osswald & Menges, 2012)",
    },
    NamedMaterial {
        name: "pla",
        density_g_cm3: 1.24,
        source: "PLA filament for 3-D printing, 1.24 g/cm³ solid (NatureWorks Ingeo 4043D data sheet); a printed part's infill lowers it: use fill",
    },
];

/// The named material called `name`.
pub fn named(name: &str) -> Option<&'static NamedMaterial> {
    MATERIALS.iter().find(|m| m.name == name)
}

/// The names of the materials, comma separated, for messages and help.
pub fn names() -> String {
    MATERIALS
        .iter()
        .map(|m| m.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// Allowed ranges of the `[material]` table.
pub mod limits {
    use crate::input::Limits;
    /// Density (g/cm³): foam to solid brass is far wider than any boomerang sheet.
    pub const DENSITY_G_CM3: Limits = Limits::closed(0.05, 10.0);
    /// Sheet thickness (mm).
    pub const THICKNESS_MM: Limits = Limits::closed(0.5, 25.0);
    /// Fill factor.
    pub const FILL: Limits = Limits::above(0.0, 1.0);
    /// Measured total mass (g).
    pub const MASS_G: Limits = Limits::closed(1.0, 2000.0);
}

/// The default fill factor of a carved profile.
pub const DEFAULT_FILL: f64 = 0.8;

/// The `[material]` table as written.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// A named material (see [`MATERIALS`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Or the density itself (g/cm³).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density_g_cm3: Option<f64>,
    /// Sheet thickness (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness_mm: Option<f64>,
    /// Sheet thickness (inches).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness_in: Option<f64>,
    /// Share of the blank left after carving the profile (default 0.8).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fill: Option<f64>,
}

/// A validated material.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// The named material, if one was named.
    pub name: Option<String>,
    /// Density (g/cm³).
    pub density_g_cm3: f64,
    /// Thickness (mm).
    pub thickness_mm: f64,
    /// Fill factor.
    pub fill: f64,
}

impl MaterialSpec {
    /// Validates the table at `path` of `source`.
    pub fn to_material(
        &self,
        source: Source<'_>,
        path: &FieldPath,
    ) -> Result<Material, InputError> {
        let check = |key: &str, unit: &str, lim: Limits, v: f64| {
            lim.check(key, unit, v)
                .map_err(|e| source.out_of_range(&path.key(key), e))
        };
        let density = match (&self.name, self.density_g_cm3) {
            (Some(_), Some(_)) => {
                return Err(source.invalid(
                    &path.key("density_g_cm3"),
                    "give either a material `name` or `density_g_cm3`, not both",
                ));
            }
            (Some(n), None) => match named(n) {
                Some(m) => m.density_g_cm3,
                None => {
                    return Err(source.invalid(
                        &path.key("name"),
                        format!(
                            "unknown material `{n}`: the named materials are {}; or give density_g_cm3",
                            names()
                        ),
                    ));
                }
            },
            (None, Some(d)) => check("density_g_cm3", "g/cm³", limits::DENSITY_G_CM3, d)?,
            (None, None) => {
                return Err(source.invalid(
                    path,
                    format!(
                        "the material needs a `name` ({}) or a `density_g_cm3`",
                        names()
                    ),
                ));
            }
        };
        let thickness_mm = match (self.thickness_mm, self.thickness_in) {
            (Some(_), Some(_)) => {
                return Err(source.invalid(
                    &path.key("thickness_in"),
                    "give the thickness once: thickness_mm or thickness_in",
                ));
            }
            (Some(t), None) => check("thickness_mm", "mm", limits::THICKNESS_MM, t)?,
            (None, Some(t)) => {
                let mm = crate::units::in_to_cm(t) * 10.0;
                limits::THICKNESS_MM
                    .check("thickness_in", "mm", mm)
                    .map_err(|mut e| {
                        e.value = t;
                        e.allowed = format!(
                            "{} (as inches: {:.3} to {:.3} in)",
                            e.allowed,
                            limits::THICKNESS_MM.min / 25.4,
                            limits::THICKNESS_MM.max / 25.4
                        );
                        source.out_of_range(&path.key("thickness_in"), e)
                    })?
            }
            (None, None) => {
                return Err(source.invalid(
                    &path.key("thickness_mm"),
                    "the material needs the sheet's thickness: thickness_mm (or thickness_in)",
                ));
            }
        };
        let fill = match self.fill {
            Some(f) => check("fill", "", limits::FILL, f)?,
            None => DEFAULT_FILL,
        };
        Ok(Material {
            name: self.name.clone(),
            density_g_cm3: density,
            thickness_mm,
            fill,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_named_material_is_inside_the_density_range() {
        for m in MATERIALS {
            assert!(
                limits::DENSITY_G_CM3.contains(m.density_g_cm3),
                "{}",
                m.name
            );
            assert!(named(m.name).is_some());
        }
    }
}
