//! Aerodynamic loads on the foil elements, averaged over a spin revolution (PHYSICS.md section 3).
//!
//! For each of N spin phases β_k = 2πk/N every element is rotated by β_k about ẑ; its velocity
//! relative to the air gives an angle of approach Λ and an angle of attack α, from which lift
//! (thin-aerofoil C_L = 2πα with a sawtooth stall) and drag follow. Force and torque about the COM
//! are summed over the elements and averaged over the phases, in flight-frame components.
//!
//! The rotated element geometry depends only on the design and N, never on the flight state, so
//! it is worked out once in a [`PhaseTable`]; the flight only evaluates the flow.

use std::f64::consts::PI;

use nalgebra::Vector3;

use crate::design::{BodyElement, Boomerang};

/// Below this U² or u_p an element has no flow and no load.
const NO_FLOW: f64 = 1e-12;

/// Aerodynamic force and torque about the COM, in flight-frame (xyz) components.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Loads {
    /// Force (N).
    pub force: Vector3<f64>,
    /// Torque about the COM (N·m).
    pub torque: Vector3<f64>,
}

/// The flow the boomerang meets, in flight-frame components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flow {
    /// COM velocity in xyz, `Vc (−cos α, 0, −sin α)` (m/s).
    pub velocity: Vector3<f64>,
    /// Wind velocity in xyz (m/s).
    pub wind: Vector3<f64>,
    /// Spin rate ω (rad/s).
    pub spin_rad_s: f64,
    /// Air density ρ (kg/m³).
    pub air_density_kg_m3: f64,
}

/// The sawtooth lift curve: `a` up to the stall angle `s`, falling linearly to zero at `2s`, zero
/// beyond; odd in `a`.
pub fn saw(a: f64, s: f64) -> f64 {
    let m = a.abs();
    if m <= s {
        a
    } else if m <= 2.0 * s {
        a.signum() * (2.0 * s - m)
    } else {
        0.0
    }
}

/// The geometry and section data of one element at one spin phase, everything in xyz.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhaseElement {
    /// ẑ × r: the spin velocity per unit ω of the element centre.
    pub spin_velocity: Vector3<f64>,
    /// n̂.
    pub normal: Vector3<f64>,
    /// ĉ (trailing → leading edge).
    pub chord_axis: Vector3<f64>,
    /// ŝ.
    pub span_axis: Vector3<f64>,
    /// r_ac, where the load acts.
    pub aero_centre: Vector3<f64>,
    /// Area (m²).
    pub area_m2: f64,
    /// α_s, leading edge first (rad).
    pub alpha_s_forward_rad: f64,
    /// α_s, trailing edge first (rad).
    pub alpha_s_backward_rad: f64,
    /// α_stall (rad).
    pub stall_rad: f64,
    /// DF_c.
    pub drag_chordwise: f64,
    /// DF_s.
    pub drag_spanwise: f64,
    /// K.
    pub spanwise_lift: f64,
}

impl PhaseElement {
    /// `el` rotated by `phase_rad` about ẑ.
    pub fn new(el: &BodyElement, phase_rad: f64) -> PhaseElement {
        let (c, s) = (phase_rad.cos(), phase_rad.sin());
        let rot = |v: &Vector3<f64>| Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z);
        let r = rot(&el.position);
        PhaseElement {
            spin_velocity: Vector3::z().cross(&r),
            normal: rot(&el.normal),
            chord_axis: rot(&el.chord_axis),
            span_axis: rot(&el.span_axis),
            aero_centre: rot(&el.aero_centre_position()),
            area_m2: el.area_m2,
            alpha_s_forward_rad: el.alpha_s_forward_rad,
            alpha_s_backward_rad: el.alpha_s_backward_rad,
            stall_rad: el.stall_rad,
            drag_chordwise: el.drag_chordwise,
            drag_spanwise: el.drag_spanwise,
            spanwise_lift: el.spanwise_lift,
        }
    }

    /// The load on this element moving at `u` relative to the air (PHYSICS.md section 3, steps
    /// 2–7), or `None` where there is no flow.
    #[inline]
    pub fn load(&self, u: &Vector3<f64>, air_density_kg_m3: f64) -> Option<ElementLoad> {
        let u_n = u.dot(&self.normal);
        let u_c = u.dot(&self.chord_axis);
        let u_s = u.dot(&self.span_axis);
        let u2 = u.norm_squared();
        let u_p = (u_c * u_c + u_s * u_s).sqrt();
        if u2 < NO_FLOW || u_p < NO_FLOW {
            return None;
        }
        let cos_l = u_c / u_p;
        let sin_l = u_s / u_p;
        let alpha_s = if u_c >= 0.0 { self.alpha_s_forward_rad } else { self.alpha_s_backward_rad };
        let alpha = (-u_n).atan2(u_p) + alpha_s * cos_l.abs();
        let (cos2, sin2) = (cos_l * cos_l, sin_l * sin_l);
        let q = air_density_kg_m3 * u2 * self.area_m2;
        let lift = PI * q * saw(alpha, self.stall_rad) * (cos2 + self.spanwise_lift * sin2);
        let drag = q * (self.drag_chordwise * cos2 + self.drag_spanwise * sin2);
        // û = u/U; l̂ = normalize(n̂ − (n̂·û)û). The element axes are orthonormal, so
        // |n̂ − (n̂·û)û| = u_p/U and l̂ = (U² n̂ − u_n u)/(U u_p).
        let speed = u2.sqrt();
        let lift_dir = (u2 * self.normal - u_n * u) / (speed * u_p);
        let force = lift * lift_dir - (drag / speed) * u;
        Some(ElementLoad { cos_approach: cos_l, sin_approach: sin_l, attack_rad: alpha, lift, drag, lift_dir, force })
    }
}

/// The load on one element, with the angles it came from (for tests and inspection).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementLoad {
    /// cos Λ = u_c/u_p: positive when the leading edge goes first.
    pub cos_approach: f64,
    /// sin Λ = u_s/u_p: positive when the element moves towards its tip.
    pub sin_approach: f64,
    /// Angle of attack α = α_m + α_s|cos Λ| (rad).
    pub attack_rad: f64,
    /// Signed lift L (N).
    pub lift: f64,
    /// Drag D (N).
    pub drag: f64,
    /// l̂: the lift direction, perpendicular to the motion on the n̂ side.
    pub lift_dir: Vector3<f64>,
    /// The element force `L l̂ − D û` (N).
    pub force: Vector3<f64>,
}

impl ElementLoad {
    /// The angle of approach Λ (rad).
    pub fn approach_rad(&self) -> f64 {
        self.sin_approach.atan2(self.cos_approach)
    }
}

/// Every element at every spin phase of one revolution, phase-major.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseTable {
    phases: usize,
    elements: Vec<PhaseElement>,
}

impl PhaseTable {
    /// The table for `boomerang` with `phases` (N ≥ 1) spin phases per revolution.
    pub fn new(boomerang: &Boomerang, phases: usize) -> PhaseTable {
        assert!(phases >= 1, "at least one spin phase");
        let elements = (0..phases)
            .flat_map(|k| {
                let beta = 2.0 * PI * k as f64 / phases as f64;
                boomerang.elements.iter().map(move |e| PhaseElement::new(e, beta))
            })
            .collect();
        PhaseTable { phases, elements }
    }

    /// N, the number of spin phases.
    pub fn phases(&self) -> usize {
        self.phases
    }

    /// The mean force and torque over the phases (flight-frame components).
    pub fn loads(&self, flow: &Flow) -> Loads {
        let relative = flow.velocity - flow.wind;
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for el in &self.elements {
            let u = relative + flow.spin_rad_s * el.spin_velocity;
            if let Some(load) = el.load(&u, flow.air_density_kg_m3) {
                force += load.force;
                torque += el.aero_centre.cross(&load.force);
            }
        }
        let n = self.phases as f64;
        Loads { force: force / n, torque: torque / n }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sawtooth() {
        let s = 0.2;
        assert_eq!(saw(0.1, s), 0.1);
        assert_eq!(saw(-0.1, s), -0.1);
        assert_eq!(saw(0.2, s), 0.2);
        assert!((saw(0.3, s) - 0.1).abs() < 1e-15);
        assert!((saw(-0.3, s) + 0.1).abs() < 1e-15);
        assert_eq!(saw(0.4, s), 0.0);
        assert_eq!(saw(0.5, s), 0.0);
        assert_eq!(saw(-0.9, s), 0.0);
    }
}
