//! `design new`: a maker's starting design from a few numbers (arms, elbow, length, chord,
//! thickness, material), written as a commented plan-form design file.
//!
//! The arms are straight, of constant chord, spaced evenly about the hub (a two-blader's two at
//! the given elbow, opening towards +y as in `classic2d`). Their strips start where neighbouring
//! arms' inner edges meet, plus 5 mm, so that no two strips overlap at the hub. The section
//! properties are `classic2d`'s (a named starting point; a profile's shape is not translated
//! into them), and the twist and dihedral are `classic2d`'s lift and dingle arm's for a
//! two-blader, and 3° of dihedral, no twist, for more arms. The caller (the CLI, which may fly
//! it) supplies the sample throw.

use std::fmt::Write as _;

use thiserror::Error;

use super::material;
use crate::input::Limits;
use crate::throw::Throw;
use crate::units::{fmt_num, trimmed};

/// The numbers a maker starts from.
#[derive(Debug, Clone, PartialEq)]
pub struct StarterArgs {
    /// The design's name.
    pub name: String,
    /// Number of arms (2 to 6).
    pub arms: u32,
    /// A two-blader's elbow angle (degrees); `None` for the default 105°.
    pub elbow_deg: Option<f64>,
    /// Each arm's length from the elbow vertex or hub centre to the tip (cm).
    pub length_cm: f64,
    /// The chord (cm).
    pub chord_cm: f64,
    /// The sheet's thickness (mm).
    pub thickness_mm: f64,
    /// A named material, or a density in g/cm³ as a number.
    pub material: String,
}

impl Default for StarterArgs {
    fn default() -> Self {
        StarterArgs {
            name: "my-boomerang".to_string(),
            arms: 2,
            elbow_deg: None,
            length_cm: 30.0,
            chord_cm: 5.0,
            thickness_mm: 6.0,
            material: "birch-ply".to_string(),
        }
    }
}

/// An argument of `design new` that cannot make a boomerang.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("--{argument} {value}: {reason}")]
pub struct StarterError {
    /// The argument's flag name, without dashes.
    pub argument: &'static str,
    /// Its value as given.
    pub value: String,
    /// Why not, and what is allowed.
    pub reason: String,
}

/// Allowed ranges of `design new`'s arguments.
pub mod limits {
    use crate::input::Limits;
    /// Arms.
    pub const ARMS: Limits = Limits::closed(2.0, 6.0);
    /// Elbow (degrees).
    pub const ELBOW_DEG: Limits = Limits::closed(60.0, 150.0);
    /// Arm length (cm).
    pub const LENGTH_CM: Limits = Limits::closed(8.0, 60.0);
    /// Chord (cm).
    pub const CHORD_CM: Limits = Limits::closed(1.5, 12.0);
    /// Thickness (mm).
    pub const THICKNESS_MM: Limits = Limits::closed(1.0, 15.0);
    /// Density given as a number (g/cm³).
    pub const DENSITY_G_CM3: Limits = Limits::closed(0.3, 3.0);
    /// The whole boomerang's mass (g).
    pub const MASS_G: f64 = 2000.0;
    /// The least mass of the whole boomerang (g): a design's least (worked out here as the
    /// file's strips will give it).
    pub const MIN_MASS_G: f64 = 1.0;
}

/// The profile `design new` writes for a chord (cm) and a sheet (mm): the leading edge rounded
/// over a fifth of the chord and the trailing edge bevelled over two fifths (whole mm), 1 mm
/// edges (at most half the sheet).
pub fn starter_profile(chord_cm: f64, thickness_mm: f64) -> super::solid::Profile {
    super::solid::Profile {
        thickness_m: thickness_mm * 1e-3,
        leading_edge_m: (2.0 * chord_cm).round() * 1e-3,
        trailing_bevel_m: (4.0 * chord_cm).round() * 1e-3,
        edge_m: super::solid::profile::defaults::EDGE_MM.min(0.5 * thickness_mm) * 1e-3,
    }
}

/// The default elbow of a two-blader (degrees).
pub const DEFAULT_ELBOW_DEG: f64 = 105.0;

/// A validated starter.
#[derive(Debug, Clone, PartialEq)]
pub struct Starter {
    args: StarterArgs,
    elbow_deg: Option<f64>,
    density_g_cm3: f64,
    strips_start_cm: f64,
}

fn range(argument: &'static str, v: f64, lim: Limits, unit: &str) -> Result<f64, StarterError> {
    if lim.contains(v) {
        Ok(v)
    } else {
        Err(StarterError {
            argument,
            value: fmt_num(v),
            reason: format!("out of range: allowed {}", lim.describe(unit)),
        })
    }
}

impl StarterArgs {
    /// Checks the arguments, naming the first that cannot make a boomerang.
    pub fn validate(&self) -> Result<Starter, StarterError> {
        if self.name.trim().is_empty() || crate::input::first_unprintable(&self.name).is_some() {
            return Err(StarterError {
                argument: "name",
                value: format!("{:?}", self.name),
                reason: match crate::input::first_unprintable(&self.name) {
                    Some(what) => {
                        format!("contains {what}: a design needs a name of printable characters")
                    }
                    None => "a design needs a name of printable characters".to_string(),
                },
            });
        }
        range("arms", self.arms as f64, limits::ARMS, "")?;
        let elbow_deg = match (self.arms, self.elbow_deg) {
            (2, e) => Some(range(
                "elbow",
                e.unwrap_or(DEFAULT_ELBOW_DEG),
                limits::ELBOW_DEG,
                "°",
            )?),
            (_, None) => None,
            (n, Some(e)) => {
                return Err(StarterError {
                    argument: "elbow",
                    value: fmt_num(e),
                    reason: format!(
                        "an elbow joins two arms; {n} arms are spaced evenly about the hub"
                    ),
                });
            }
        };
        let length = range("length", self.length_cm, limits::LENGTH_CM, "cm")?;
        let chord = range("chord", self.chord_cm, limits::CHORD_CM, "cm")?;
        let thickness = range("thickness", self.thickness_mm, limits::THICKNESS_MM, "mm")?;
        let density = match material::named(&self.material) {
            Some(m) => m.density_g_cm3,
            None => match self.material.parse::<f64>() {
                Ok(d) => range("material", d, limits::DENSITY_G_CM3, "g/cm³")?,
                Err(_) => {
                    return Err(StarterError {
                        argument: "material",
                        value: self.material.clone(),
                        reason: format!(
                            "unknown material: give one of {}, or a density in g/cm³",
                            material::names()
                        ),
                    });
                }
            },
        };
        // Half the angle between neighbouring arms: where their inner edges meet.
        let half_deg = match elbow_deg {
            Some(e) => 0.5 * e,
            None => 180.0 / self.arms as f64,
        };
        let strips_start_cm = (0.5 * chord / half_deg.to_radians().tan() + 0.5).max(0.0);
        let room = length - strips_start_cm;
        if room < 2.5 {
            return Err(StarterError {
                argument: "chord",
                value: fmt_num(chord),
                reason: format!(
                    "too wide for {} arms of {} cm: the arms' strips would overlap at the hub up to {:.1} cm out; narrow the chord or lengthen the arms",
                    self.arms,
                    fmt_num(length),
                    strips_start_cm
                ),
            });
        }
        // The strips' area as the file cuts it: from the (rounded) strips' start to the tip,
        // the rounded tip's semicircle in place of the last half chord.
        let strips_start_cm = (strips_start_cm * 100.0).round() / 100.0;
        let room = length - strips_start_cm;
        let tip_cut = chord * chord * (0.5 - std::f64::consts::PI / 8.0);
        let fill = starter_profile(chord, thickness).section_area_m2(chord * 1e-2)
            / (chord * 1e-2 * thickness * 1e-3);
        let mass_g = self.arms as f64 * (room * chord - tip_cut) * thickness * 0.1 * density * fill;
        if mass_g < limits::MIN_MASS_G * (1.0 + 1e-9) {
            return Err(StarterError {
                argument: "thickness",
                value: fmt_num(thickness),
                reason: format!(
                    "with these arms, length, chord and material the boomerang weighs {mass_g:.2} g: at least {} g; use a thicker sheet, a denser --material or larger arms",
                    limits::MIN_MASS_G
                ),
            });
        }
        if mass_g > limits::MASS_G {
            return Err(StarterError {
                argument: "thickness",
                value: fmt_num(thickness),
                reason: format!(
                    "with these arms, length, chord and material the boomerang weighs {mass_g:.0} g: at most {} g",
                    limits::MASS_G
                ),
            });
        }
        Ok(Starter {
            args: self.clone(),
            elbow_deg,
            density_g_cm3: density,
            strips_start_cm,
        })
    }
}

/// The values a plan-form design's description names (see [`plan_description`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PlanWords {
    /// Number of arms.
    pub arms: usize,
    /// A two-blader's elbow (degrees).
    pub elbow_deg: Option<f64>,
    /// Each arm's length (cm).
    pub length_cm: f64,
    /// The chord (cm).
    pub chord_cm: f64,
    /// The sheet's thickness (mm).
    pub thickness_mm: f64,
    /// The material's name, or its density (g/cm³).
    pub material: String,
}

/// A plan-form design's description as `design new` writes it, from its values: `two-blader, 105
/// degree elbow, 30 cm arms, 5 cm chord, 6 mm birch-ply`, or `3-blader, …`.
pub fn plan_description(w: &PlanWords) -> String {
    let shape = match w.elbow_deg {
        Some(e) => format!("two-blader, {} degree elbow", trimmed(e, 4)),
        None => format!("{}-blader", w.arms),
    };
    format!(
        "{shape}, {} cm arms, {} cm chord, {} mm {}",
        trimmed(w.length_cm, 4),
        trimmed(w.chord_cm, 4),
        trimmed(w.thickness_mm, 4),
        w.material
    )
}

/// A material given as a density alone, in a description's words: `0.3 g/cm³ sheet`.
fn density_words(density_g_cm3: f64) -> String {
    format!("{} g/cm³ sheet", fmt_num(density_g_cm3))
}

impl PlanWords {
    /// The values of a design file that [`plan_description`] names, when it has them all: arms
    /// of one length and one constant chord, the thickness in mm, a named material or a density.
    pub fn of(spec: &super::file::DesignSpec) -> Option<PlanWords> {
        use super::shape::{ShapeParam, ShapeTarget, ShapeValue};
        let get = |value, target| ShapeParam { value, target }.get_in(spec).ok();
        let each = |value| -> Option<f64> {
            let all: Vec<f64> = (0..spec.arms.len())
                .map(|a| get(value, ShapeTarget::Arm(a)))
                .collect::<Option<_>>()?;
            let first = *all.first()?;
            all.iter().all(|&v| v == first).then_some(first)
        };
        let material = spec.material.as_ref()?;
        Some(PlanWords {
            arms: spec.arms.len(),
            elbow_deg: if spec.arms.len() == 2 {
                Some(get(ShapeValue::Elbow, ShapeTarget::Design)?)
            } else {
                None
            },
            length_cm: each(ShapeValue::Length)?,
            chord_cm: each(ShapeValue::Chord)?,
            thickness_mm: material.thickness_mm?,
            material: match (&material.name, material.density_g_cm3) {
                (Some(name), _) => name.clone(),
                (None, Some(d)) => density_words(d),
                (None, None) => return None,
            },
        })
    }
}

impl Starter {
    /// A first sample throw, before any search: `classic2d`'s, its spin scaled so the tips move
    /// as fast as `classic2d`'s (21 Hz at its 19.35 cm lift arm).
    pub fn first_throw(&self) -> Throw {
        let mut t = super::validated::Design::builtin("classic2d")
            .and_then(|d| d.throw)
            .expect("classic2d has a sample throw");
        t.spin_hz = (21.0 * 19.35 / self.args.length_cm)
            .clamp(8.0, 30.0)
            .round();
        t
    }

    /// The design file's text with `throw` as its sample throw and `note` (comment lines, without
    /// `#`) above it.
    pub fn to_toml(&self, throw: &Throw, note: &[String]) -> String {
        let a = &self.args;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "# {}: a plan-form design written by `boomsim design new`.\n#\n# Lengths in cm, masses in g, angles in degrees. Each arm is given by its plan form\n# ([arm.plan]): boomsim cuts it into strip elements (one per 2.5 cm unless `strips` says),\n# exactly as a hand-written element list would give. Length keys name their unit: _cm, _mm\n# or _in (length_in = 12).",
            a.name
        );
        // A TOML string: `{:?}` would write Rust's `\u{200b}`, which TOML does not read.
        let _ = writeln!(s, "name = {}", toml::Value::String(a.name.clone()));
        let description = plan_description(&PlanWords {
            arms: a.arms as usize,
            elbow_deg: self.elbow_deg,
            length_cm: a.length_cm,
            chord_cm: a.chord_cm,
            thickness_mm: a.thickness_mm,
            // As the file names it, so that the words are the file's values; a density alone
            // reads as one: `1 mm 0.3 g/cm³ sheet`, not `1 mm 0.3`.
            material: material::named(&a.material)
                .map_or_else(|| density_words(self.density_g_cm3), |m| m.name.to_string()),
        });
        let _ = writeln!(s, "description = \"{description}\"");
        if !throw.hand.is_right() {
            let _ = writeln!(
                s,
                "# Left-handed: the plan below is written as its right-handed twin, and boomsim makes\n# the mirror image of it (the cutting plan drawn mirrored, every flight mirrored).\nhand = \"{}\"",
                throw.hand.name()
            );
        }
        let _ = writeln!(
            s,
            "# Weighed it? Give the measured mass (without the weights) and the strips are scaled to it:\n# mass_g = 62\n"
        );
        let _ = writeln!(
            s,
            "# The sheet; each strip's mass is its share of the carved solid (below) x the density."
        );
        let _ = writeln!(s, "[material]");
        match material::named(&a.material) {
            Some(m) => {
                let _ = writeln!(s, "name = \"{}\"  # {}", m.name, m.source);
            }
            None => {
                let _ = writeln!(s, "density_g_cm3 = {}", fmt_num(self.density_g_cm3));
            }
        }
        let _ = writeln!(s, "thickness_mm = {}\n", fmt_num(a.thickness_mm));
        let profile = starter_profile(a.chord_cm, a.thickness_mm);
        let _ = writeln!(
            s,
            "# The profile, as a maker marks it on the top face before sanding: the leading edge\n# rounded over leading_edge_mm in from the edge, the trailing edge bevelled over\n# trailing_bevel_mm, edge_mm of thickness left at both; the bottom is flat. `boomsim solid`\n# writes this solid as an STL to print (flat: bend in the dihedral and twist afterwards).\n[profile]\nleading_edge_mm = {}\ntrailing_bevel_mm = {}\nedge_mm = {}\n",
            fmt_num(profile.leading_edge_m * 1e3),
            fmt_num(profile.trailing_bevel_m * 1e3),
            fmt_num(profile.edge_m * 1e3)
        );
        let _ = writeln!(
            s,
            "# Section properties, classic2d's as a starting point. They are constants of the model\n# (PHYSICS.md section 2): a profile's shape is not translated into them.\n[defaults]\nalpha_s_forward_deg = 4.0\nalpha_s_backward_deg = 0.5\nstall_deg = 10.0\ndrag_chordwise = 0.025\ndrag_spanwise = 0.01\nspanwise_lift = 0.4\naero_centre = 0.25\n"
        );
        if let Some(e) = self.elbow_deg {
            let _ = writeln!(
                s,
                "# The two arms meet at the elbow vertex (the plan origin), the elbow opening towards +y.\n[hub]\nelbow_deg = {}\n",
                fmt_num(e)
            );
        }
        for line in note {
            let _ = writeln!(s, "# {line}");
        }
        // The hand is the design's, written once above.
        let throw_spec = crate::throw::ThrowSpec {
            hand: None,
            ..crate::throw::ThrowSpec::from_throw(throw)
        };
        let throw_text = toml::to_string(&throw_spec).expect("a throw always serializes");
        let _ = writeln!(s, "[throw]\n{throw_text}");
        let names: Vec<String> = match self.elbow_deg {
            Some(_) => vec!["lift".into(), "dingle".into()],
            None => (1..=a.arms).map(|i| format!("arm{i}")).collect(),
        };
        for (i, name) in names.iter().enumerate() {
            let (dihedral, twist, what) = match (self.elbow_deg, i) {
                (Some(_), 0) => (
                    5.0,
                    -1.5,
                    "The leading arm in the spin: its leading edge is on the outside of the elbow.",
                ),
                (Some(_), _) => (
                    4.0,
                    3.0,
                    "The trailing arm: its leading edge is on the inside of the elbow.",
                ),
                (None, _) => (3.0, 0.0, ""),
            };
            if !what.is_empty() {
                let _ = writeln!(s, "# {what}");
            }
            let _ = writeln!(
                s,
                "[[arm]]\nname = \"{name}\"\ndihedral_deg = {}\ntwist_deg = {}\n[arm.plan]",
                fmt_num(dihedral),
                fmt_num(twist)
            );
            if self.elbow_deg.is_none() {
                // Evenly about the hub from +y, written within (−180°, 180°].
                let mut dir = 90.0 + 360.0 * i as f64 / a.arms as f64;
                if dir > 180.0 {
                    dir -= 360.0;
                }
                let _ = writeln!(s, "direction_deg = {}", fmt_num(dir));
            }
            let _ = writeln!(
                s,
                "length_cm = {}     # vertex to tip, along the centreline\nchord_cm = {}\nstrips_start_cm = {}  # no strip inside this: where the arms meet\nrounded_tip = true\nleading_edge = \"left\"  # walking out along the arm (right-handed)\n",
                fmt_num(a.length_cm),
                fmt_num(a.chord_cm),
                fmt_num(self.strips_start_cm)
            );
        }
        let _ = writeln!(
            s,
            "# A weight: a coin taped on (negative mass_g for a hole), at a plan position (x_cm, y_cm)\n# or a fraction along an arm:\n# [[weight]]\n# name = \"coin\"\n# mass_g = 3\n# arm = \"{}\"\n# along = 0.9",
            names[names.len() - 1]
        );
        s
    }
}
