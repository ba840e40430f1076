//! Mass properties (PHYSICS.md section 2) and the body plan frame.
//!
//! Elements are thin plates lying in the plan (dihedral is ignored for mass). The in-plane inertia
//! tensor about the COM is that of point masses plus each plate's own (m·span²/12 about its chord
//! axis, m·chord²/12 about its span axis). The plan is rotated about the COM by the smallest angle
//! that makes the tensor diagonal with I1 ≤ I2 (I1 about x_b); where I1 and I2 are equal to within
//! 1e-9 relative, it is not rotated at all. Weights ([`super::PointMass`]) are point masses in
//! the same sums: they move the COM and turn the principal axes.

use nalgebra::Vector3;

use super::element::{Arm, FoilElement};
use super::validated::Design;

/// Relative difference of I1 and I2 below which the plan is not rotated.
const ISOTROPIC_REL: f64 = 1e-9;

/// Mass properties of a design, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Total mass M (kg).
    pub mass_kg: f64,
    /// Centre of mass in the design file's plan coordinates (m).
    pub com_m: [f64; 2],
    /// Principal moment about x_b (kg·m²), the smaller one.
    pub i1_kg_m2: f64,
    /// Principal moment about y_b (kg·m²).
    pub i2_kg_m2: f64,
    /// Moment about the normal, I1 + I2 (kg·m²); the only one in Hess's equations.
    pub i3_kg_m2: f64,
    /// Total foil area (m²).
    pub area_m2: f64,
    /// Radius of gyration sqrt(I3/M) (m).
    pub radius_of_gyration_m: f64,
    /// R: distance from the COM to the farthest element edge: the middle of an element's outer
    /// (tip-side) edge, `|r + span/2 · ŝ0|` (m).
    pub radius_m: f64,
    /// Direction of the x_b (I1) axis in the design file's plan, counter-clockwise from the file's
    /// +x (rad): body coordinates = rotate(−angle) · (plan − COM). Zero for a three-fold symmetric
    /// plan.
    pub principal_angle_rad: f64,
}

impl MassProperties {
    /// Allowed total mass M (kg): 1 g to 5 kg.
    pub const MASS_KG: (f64, f64) = (1e-3, 5.0);
    /// Allowed total foil area (m²): 1 cm² to 1 m².
    pub const AREA_M2: (f64, f64) = (1e-4, 1.0);
    /// Allowed mass per foil area (kg/m²): 0.005 to 5 g/cm², tissue paper to solid steel plate.
    pub const AREAL_DENSITY_KG_M2: (f64, f64) = (0.05, 50.0);
    /// Allowed radius of gyration Rg (m): 5 mm to 1 m.
    pub const RADIUS_OF_GYRATION_M: (f64, f64) = (5e-3, 1.0);
    /// Allowed radius R (m): 1 cm to 2 m.
    pub const RADIUS_M: (f64, f64) = (1e-2, 2.0);

    /// Why a body with these mass properties cannot fly, if it cannot: M, I1, I2, I3, the area,
    /// Rg and R must be finite and inside their ranges (the constants above), I1 and I2 positive.
    pub fn implausible(&self) -> Option<String> {
        use crate::units::{kg_m2_to_g_cm2, kg_to_g, m_to_cm, m2_to_cm2};
        let inside = |v: f64, (lo, hi): (f64, f64)| v.is_finite() && v >= lo && v <= hi;
        let fmt = |v: f64| {
            if v.is_finite() && (v == 0.0 || (1e-3..1e6).contains(&v.abs())) {
                format!("{v:.3}")
            } else {
                format!("{v:.3e}")
            }
        };
        let m_g = kg_to_g(self.mass_kg);
        if !inside(self.mass_kg, Self::MASS_KG) {
            return Some(format!(
                "total mass M = {} g is impossible: allowed 1 g to 5000 g (check the elements' mass_g, or density_g_cm3 × thickness_mm × fill)",
                fmt(m_g)
            ));
        }
        if !inside(self.area_m2, Self::AREA_M2) {
            return Some(format!(
                "total foil area = {} cm² is impossible: allowed 1 cm² to 10000 cm² (check span_cm and chord_cm)",
                fmt(m2_to_cm2(self.area_m2))
            ));
        }
        let areal = self.mass_kg / self.area_m2;
        if !inside(areal, Self::AREAL_DENSITY_KG_M2) {
            return Some(format!(
                "mass per area M/A = {} g/cm² is impossible: allowed 0.005 g/cm² (tissue paper) to 5 g/cm² (steel plate)",
                fmt(areal * 0.1)
            ));
        }
        for (name, v) in [
            ("I1", self.i1_kg_m2),
            ("I2", self.i2_kg_m2),
            ("I3", self.i3_kg_m2),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Some(format!(
                    "moment of inertia {name} = {} g·cm² must be finite and positive",
                    fmt(kg_m2_to_g_cm2(v))
                ));
            }
        }
        if !inside(self.radius_of_gyration_m, Self::RADIUS_OF_GYRATION_M) {
            return Some(format!(
                "radius of gyration Rg = {} cm is impossible: allowed 0.5 cm to 100 cm",
                fmt(m_to_cm(self.radius_of_gyration_m))
            ));
        }
        if !inside(self.radius_m, Self::RADIUS_M) {
            return Some(format!(
                "radius R (COM to the farthest element edge) = {} cm is impossible: allowed 1 cm to 200 cm",
                fmt(m_to_cm(self.radius_m))
            ));
        }
        None
    }
}

/// A foil element in the body plan frame, with its axes worked out (PHYSICS.md section 2): the
/// design's element (`foil`: its arm, size, mass, section, dihedral, twist and aerodynamic
/// centre, and its place in the design file's plan coordinates) and where the body frame puts it.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyElement {
    /// The element as the design gives it (its `position_m` and `span_dir` are in the design's
    /// plan coordinates; [`BodyElement::position`] and the axes are the body frame's).
    pub foil: FoilElement,
    /// Centre in the body frame (m); z is 0.
    pub position: Vector3<f64>,
    /// ŝ0: the in-plane span direction.
    pub span_dir_plan: Vector3<f64>,
    /// ŝ: span axis after dihedral.
    pub span_axis: Vector3<f64>,
    /// ĉ: chord axis (trailing → leading edge) after dihedral and twist.
    pub chord_axis: Vector3<f64>,
    /// n̂: element normal after dihedral and twist.
    pub normal: Vector3<f64>,
}

impl BodyElement {
    /// Where the element's lift and drag act: `r + (0.5 − f_ac)·chord·ĉ`.
    pub fn aero_centre_position(&self) -> Vector3<f64> {
        self.position + (0.5 - self.foil.aero_centre) * self.foil.chord_m * self.chord_axis
    }
}

/// A design placed in its body plan frame: COM at the origin, principal axes along x_b and y_b.
#[derive(Debug, Clone, PartialEq)]
pub struct Boomerang {
    /// The design's name.
    pub name: String,
    /// The arms.
    pub arms: Vec<Arm>,
    /// Elements in the body frame.
    pub elements: Vec<BodyElement>,
    /// Mass properties.
    pub mass: MassProperties,
}

/// The in-plane inertia tensor [[Jxx, Jxy], [Jxy, Jyy]] of the elements about `centre`.
fn plan_inertia(design: &Design, centre: [f64; 2]) -> [f64; 3] {
    let (mut jxx, mut jyy, mut jxy) = (0.0, 0.0, 0.0);
    for e in &design.elements {
        let (x, y) = (e.position_m[0] - centre[0], e.position_m[1] - centre[1]);
        let [sx, sy] = e.span_dir;
        let (cx, cy) = (-sy, sx);
        let about_chord = e.mass_kg * e.span_m * e.span_m / 12.0;
        let about_span = e.mass_kg * e.chord_m * e.chord_m / 12.0;
        // Point mass, plus the plate's own tensor: about_span·ŝŝᵀ + about_chord·ĉĉᵀ.
        jxx += e.mass_kg * y * y + about_span * sx * sx + about_chord * cx * cx;
        jyy += e.mass_kg * x * x + about_span * sy * sy + about_chord * cy * cy;
        jxy += -e.mass_kg * x * y + about_span * sx * sy + about_chord * cx * cy;
    }
    for w in &design.weights {
        let (x, y) = (w.position_m[0] - centre[0], w.position_m[1] - centre[1]);
        jxx += w.mass_kg * y * y;
        jyy += w.mass_kg * x * x;
        jxy += -w.mass_kg * x * y;
    }
    [jxx, jyy, jxy]
}

/// Wraps an angle into (−π/2, π/2]: the principal axes are defined up to half turns.
fn wrap_half_turn(a: f64) -> f64 {
    use std::f64::consts::PI;
    let mut a = a % PI;
    if a > PI / 2.0 {
        a -= PI;
    } else if a <= -PI / 2.0 {
        a += PI;
    }
    a
}

impl Design {
    /// Mass properties and the aligned body, ready to fly.
    pub fn boomerang(&self) -> Boomerang {
        Boomerang::new(self)
    }

    /// Total mass (kg) and the centre of mass in the file's plan coordinates (m), weights
    /// included.
    pub fn mass_and_com(&self) -> (f64, [f64; 2]) {
        let mass_kg: f64 = self.elements.iter().map(|e| e.mass_kg).sum::<f64>()
            + self.weights.iter().map(|w| w.mass_kg).sum::<f64>();
        let mut com = [0.0, 0.0];
        for e in &self.elements {
            com[0] += e.mass_kg * e.position_m[0] / mass_kg;
            com[1] += e.mass_kg * e.position_m[1] / mass_kg;
        }
        for w in &self.weights {
            com[0] += w.mass_kg * w.position_m[0] / mass_kg;
            com[1] += w.mass_kg * w.position_m[1] / mass_kg;
        }
        (mass_kg, com)
    }
}

impl Boomerang {
    /// Works out the mass properties and places the design in its body plan frame.
    pub fn new(design: &Design) -> Boomerang {
        let (mass_kg, com) = design.mass_and_com();
        let [jxx, jyy, jxy] = plan_inertia(design, com);
        let mean = 0.5 * (jxx + jyy);
        let half_diff = (0.25 * (jxx - jyy).powi(2) + jxy * jxy).sqrt();
        let (i1, i2) = (mean - half_diff, mean + half_diff);
        // The direction of the smaller moment is θ_max + 90°, where 2θ_max = atan2(2Jxy, Jxx − Jyy).
        let angle = if (i2 - i1) <= ISOTROPIC_REL * i2.abs() {
            0.0
        } else {
            wrap_half_turn(0.5 * (2.0 * jxy).atan2(jxx - jyy) + std::f64::consts::FRAC_PI_2)
        };
        let (c, s) = (angle.cos(), angle.sin());
        // Body coordinates: rotate by −angle about the COM.
        let to_body = |x: f64, y: f64| (c * x + s * y, -s * x + c * y);
        let mut radius: f64 = 0.0;
        let elements = design
            .elements
            .iter()
            .map(|e| {
                let (px, py) = to_body(e.position_m[0] - com[0], e.position_m[1] - com[1]);
                let (sx, sy) = to_body(e.span_dir[0], e.span_dir[1]);
                let s0 = Vector3::new(sx, sy, 0.0);
                let c0 = Vector3::new(-sy, sx, 0.0);
                // R reaches the middle of the element's outer (tip-side) edge.
                let tip_edge = Vector3::new(px, py, 0.0) + 0.5 * e.span_m * s0;
                radius = radius.max(tip_edge.norm());
                let z = Vector3::z();
                let (cd, sd) = (e.dihedral_rad.cos(), e.dihedral_rad.sin());
                let (ct, st) = (e.twist_rad.cos(), e.twist_rad.sin());
                let span_axis = cd * s0 + sd * z;
                let n1 = cd * z - sd * s0;
                let normal = ct * n1 - st * c0;
                let chord_axis = ct * c0 + st * n1;
                BodyElement {
                    foil: e.clone(),
                    position: Vector3::new(px, py, 0.0),
                    span_dir_plan: s0,
                    span_axis,
                    chord_axis,
                    normal,
                }
            })
            .collect();
        let area_m2 = design.elements.iter().map(|e| e.area_m2).sum();
        let i3 = i1 + i2;
        Boomerang {
            name: design.name.clone(),
            arms: design.arms.clone(),
            elements,
            mass: MassProperties {
                mass_kg,
                com_m: com,
                i1_kg_m2: i1,
                i2_kg_m2: i2,
                i3_kg_m2: i3,
                area_m2,
                radius_of_gyration_m: (i3 / mass_kg).sqrt(),
                radius_m: radius,
                principal_angle_rad: angle,
            },
        }
    }
}
