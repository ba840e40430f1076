//! The rigid-body model's loads at the instant (PHYSICS.md section 10): the elements where the
//! body frame puts them ([`BodyTable`]), summed in body components, with or without the arm
//! wake's induced flow (section 11).

use nalgebra::Vector3;

use super::body_lanes::BodyLanes;
use super::inflow::InducedFlow;
use super::loads::Loads;
use super::section::PhaseElement;
use crate::design::Boomerang;

/// The elements where the body frame puts them (spin phase 0), for the rigid-body model's loads
/// at the instant (PHYSICS.md section 10).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyTable {
    elements: Vec<PhaseElement>,
    /// The same elements in blocks of four, for [`BodyTable::loads_in_lanes`].
    lanes: BodyLanes,
}

impl BodyTable {
    /// The elements of `boomerang` in its body frame.
    pub fn new(boomerang: &Boomerang) -> BodyTable {
        let elements: Vec<PhaseElement> = boomerang
            .elements
            .iter()
            .map(|e| PhaseElement::new(e, 0.0))
            .collect();
        BodyTable {
            lanes: BodyLanes::new(&elements),
            elements,
        }
    }

    /// The elements, in the body frame.
    pub fn elements(&self) -> &[PhaseElement] {
        &self.elements
    }

    /// The force and torque about the COM, **summed** over the elements, in body components:
    /// `relative` is the COM velocity relative to the air (V − W) and `angular_velocity` is Ω,
    /// both in body components.
    ///
    /// PHYSICS.md section 10 writes this in XYZ: `r_w = R r` (likewise ĉ, ŝ, n̂, r_ac),
    /// `u = V − W + (R Ω) × r_w`, then section 3's steps 2–7. A rotation keeps dot and cross
    /// products, so `u·n̂_w = (Rᵀu)·n̂` with `Rᵀu = Rᵀ(V − W) + Ω × r`, and `r_ac,w × f_w =
    /// R (r_ac × f)`: the same loads, seen in the body frame, where the geometry is fixed and
    /// only one vector a stage has to be rotated. `tests/it/rigid.rs` checks it against the XYZ form.
    pub fn loads(
        &self,
        relative: &Vector3<f64>,
        angular_velocity: &Vector3<f64>,
        air_density_kg_m3: f64,
    ) -> Loads {
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for el in &self.elements {
            let u = relative + angular_velocity.cross(&el.position);
            if let Some(load) = el.load(&u, air_density_kg_m3) {
                force += load.force;
                torque += el.aero_centre.cross(&load.force);
            }
        }
        Loads { force, torque }
    }

    /// [`BodyTable::loads`] with the arm wake's induced flow (PHYSICS.md section 11), in body
    /// components (ẑ = z_b): every element's velocity gains `induced.at(r) ẑ`, r its body-frame
    /// centre (`r_w · d̂ = r · Rᵀd̂`).
    pub fn loads_in_wake(
        &self,
        relative: &Vector3<f64>,
        angular_velocity: &Vector3<f64>,
        air_density_kg_m3: f64,
        induced: &InducedFlow,
    ) -> Loads {
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for el in &self.elements {
            let mut u = relative + angular_velocity.cross(&el.position);
            u.z += induced.at(&el.position);
            if let Some(load) = el.load(&u, air_density_kg_m3) {
                force += load.force;
                torque += el.aero_centre.cross(&load.force);
            }
        }
        Loads { force, torque }
    }

    /// [`BodyTable::loads`] (with `induced`, [`BodyTable::loads_in_wake`]) four elements at a
    /// time: the same law and the same sums up to rounding (each element force as `a n̂ + b u`,
    /// the sums lane by lane), about twice as fast. The adaptive step's kernel; the fixed step
    /// keeps the scalar one, bit for bit.
    pub fn loads_in_lanes(
        &self,
        relative: &Vector3<f64>,
        angular_velocity: &Vector3<f64>,
        air_density_kg_m3: f64,
        induced: Option<&InducedFlow>,
    ) -> Loads {
        self.lanes
            .loads(relative, angular_velocity, air_density_kg_m3, induced)
    }
}
