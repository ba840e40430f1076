//! A design tuned: the arm adjustments of a [`Tuning`] applied to the cut elements, and
//! recorded in the design's blueprint ([`DesignOrigin`](super::blueprint::DesignOrigin)) so that a new cut (`reshape`) applies
//! them again.
//!
//! Twist and dihedral are bent in (added to every element of the arm), weights are taped on at
//! the tip (added to the mass of the arm's element farthest from the untuned COM), and tape
//! flaps add drag (added to both drag factors of every element of the arm). A zero tuning leaves
//! the design unchanged.
//!
//! Each sum is held within the range a design file allows (drag factors at most 2, twist and
//! dihedral within ±30°, an element's mass at most 500 g), so a tuned design saved from the
//! terminal UI always loads again: a tape flap on an arm whose drag is already 1.9 gives 2, not
//! 2.4.

use std::sync::Arc;

use super::element::FoilElement;
use super::file::limits as file_limits;
use super::tuning::Tuning;
use super::validated::Design;
use crate::input::Limits;
use crate::units::{deg_to_rad, g_to_kg};

impl Design {
    /// The index of the tip element of `arm`: its element farthest from the design's COM.
    pub fn tip_element(&self, arm: usize) -> Option<usize> {
        let (_, com) = self.mass_and_com();
        let dist = |e: &FoilElement| (e.position_m[0] - com[0]).hypot(e.position_m[1] - com[1]);
        self.elements
            .iter()
            .enumerate()
            .filter(|(_, e)| e.arm == arm)
            .max_by(|a, b| dist(a.1).total_cmp(&dist(b.1)))
            .map(|(i, _)| i)
    }

    /// This design with the arm adjustments of `tuning` applied, each sum held within the design
    /// file's limits (see the module's documentation), and recorded in the design's blueprint so
    /// that a new cut applies them again. Arms beyond the tuning's length are left as they are.
    /// It cannot fail: shape values, which can, are [`Design::reshaped`]'s.
    pub fn tuned(&self, tuning: &Tuning) -> Design {
        let mut out = self.clone();
        if let Some(origin) = &self.origin
            && tuning.arms.iter().any(|t| !t.is_zero())
        {
            let mut origin = (**origin).clone();
            origin.tunings.push(tuning.clone());
            out.origin = Some(Arc::new(origin));
        }
        for (arm, t) in tuning.arms.iter().enumerate().take(self.arms.len()) {
            if t.is_zero() {
                continue;
            }
            let tip = self.tip_element(arm);
            for (i, e) in out
                .elements
                .iter_mut()
                .enumerate()
                .filter(|(_, e)| e.arm == arm)
            {
                // The file's limits, converted once to SI (the sums stay exact inside them).
                let within = |lim: Limits, to_si: fn(f64) -> f64, v: f64| {
                    v.clamp(to_si(lim.min), to_si(lim.max))
                };
                let same = |v: f64| v;
                e.twist_rad = within(
                    file_limits::TWIST_DEG,
                    deg_to_rad,
                    e.twist_rad + deg_to_rad(t.twist_deg),
                );
                e.dihedral_rad = within(
                    file_limits::DIHEDRAL_DEG,
                    deg_to_rad,
                    e.dihedral_rad + deg_to_rad(t.dihedral_deg),
                );
                e.section.drag_chordwise = within(
                    file_limits::DRAG,
                    same,
                    e.section.drag_chordwise + t.tape_drag,
                );
                e.section.drag_spanwise = within(
                    file_limits::DRAG,
                    same,
                    e.section.drag_spanwise + t.tape_drag,
                );
                if Some(i) == tip {
                    e.mass_kg = within(
                        file_limits::MASS_G,
                        g_to_kg,
                        e.mass_kg + g_to_kg(t.added_mass_g),
                    );
                }
            }
        }
        out
    }
}
