//! Hess's model's loads: every element at every spin phase of one revolution ([`PhaseTable`]),
//! the force and torque averaged over the phases (PHYSICS.md section 3), with or without the
//! arm wake's induced flow (section 11).

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::inflow::InducedFlow;
use super::lanes::Lanes;
use super::loads::{Flow, Loads};
use super::section::PhaseElement;
use crate::design::Boomerang;

/// Every element at every spin phase of one revolution, phase-major.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseTable {
    phases: usize,
    elements: Vec<PhaseElement>,
    pub(super) lanes: Lanes,
}

impl PhaseTable {
    /// The table for `boomerang` with `phases` (N ≥ 1) spin phases per revolution.
    pub fn new(boomerang: &Boomerang, phases: usize) -> PhaseTable {
        assert!(phases >= 1, "at least one spin phase");
        let elements = (0..phases)
            .flat_map(|k| {
                let beta = 2.0 * PI * k as f64 / phases as f64;
                boomerang
                    .elements
                    .iter()
                    .map(move |e| PhaseElement::new(e, beta))
            })
            .collect::<Vec<_>>();
        let lanes = Lanes::new(&elements);
        PhaseTable {
            phases,
            elements,
            lanes,
        }
    }

    /// N, the number of spin phases.
    pub fn phases(&self) -> usize {
        self.phases
    }

    /// The mean force and torque over the phases (flight-frame components).
    pub fn loads(&self, flow: &Flow) -> Loads {
        let v = flow.velocity - flow.wind;
        let (force, torque) = self.lanes.sums(&v, flow.spin_rad_s, flow.air_density_kg_m3);
        let n = self.phases as f64;
        Loads {
            force: force / n,
            torque: torque / n,
        }
    }

    /// The mean loads with the arm wake's induced flow (PHYSICS.md section 11): every element's
    /// velocity relative to the air gains `induced.at(r) ẑ`. The same kernel as
    /// [`PhaseTable::loads`] with the wake's terms added; [`PhaseTable::loads`] itself is left
    /// exactly as it was, so that flights without inflow keep every bit.
    pub fn loads_in_wake(&self, flow: &Flow, induced: &InducedFlow) -> Loads {
        let mut v = flow.velocity - flow.wind;
        v.z += induced.axial_m_s;
        let (force, torque) =
            self.lanes
                .sums_in_wake(&v, flow.spin_rad_s, flow.air_density_kg_m3, induced);
        let n = self.phases as f64;
        Loads {
            force: force / n,
            torque: torque / n,
        }
    }

    /// The same mean loads summed term by term as PHYSICS.md writes them (element force
    /// `L l̂ − D û`, torque `r_ac × f`): slower, kept to check [`PhaseTable::loads`] against.
    pub fn loads_by_element(&self, flow: &Flow) -> Loads {
        self.loads_by_element_in_wake(flow, &InducedFlow::default())
    }

    /// [`PhaseTable::loads_by_element`] with the arm wake's induced flow: `u = V − W + ω ẑ × r
    /// + induced.at(r) ẑ`, term by term (to check [`PhaseTable::loads_in_wake`] against).
    pub fn loads_by_element_in_wake(&self, flow: &Flow, induced: &InducedFlow) -> Loads {
        let relative = flow.velocity - flow.wind;
        let mut force = Vector3::zeros();
        let mut torque = Vector3::zeros();
        for el in &self.elements {
            let mut u = relative + flow.spin_rad_s * el.spin_velocity;
            u.z += induced.at(&el.position);
            if let Some(load) = el.load(&u, flow.air_density_kg_m3) {
                force += load.force;
                torque += el.aero_centre.cross(&load.force);
            }
        }
        let n = self.phases as f64;
        Loads {
            force: force / n,
            torque: torque / n,
        }
    }
}
