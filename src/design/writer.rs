//! A design written back as a design file, keeping what the maker wrote: a design read from a
//! file with plan-form arms is written as that file (its plan form, hub, material, measured mass,
//! weights and defaults), with the shape values set since and the tuning applied since folded
//! in; any other design is written element by element ([`Design::to_toml`]). The library returns
//! the text; the caller writes it.

use super::file::{ElementProps, limits};
use super::weights::WeightSpec;
use super::{ArmTuning, Design};
use crate::throw::ThrowSpec;
use crate::units::m_to_cm;

/// Adds `t`'s twist, dihedral and tape drag to the properties `own` (inheriting from
/// `inherited`), each sum held within the design file's limits, as [`Design::tuned`] holds the
/// elements'.
fn fold(own: &mut ElementProps, inherited: &ElementProps, t: &ArmTuning) {
    let sum = |own: Option<f64>, up: Option<f64>, add: f64, lim: crate::input::Limits| {
        Some((own.or(up).unwrap_or(0.0) + add).clamp(lim.min, lim.max))
    };
    if t.twist_deg != 0.0 {
        own.twist_deg = sum(
            own.twist_deg,
            inherited.twist_deg,
            t.twist_deg,
            limits::TWIST_DEG,
        );
    }
    if t.dihedral_deg != 0.0 {
        own.dihedral_deg = sum(
            own.dihedral_deg,
            inherited.dihedral_deg,
            t.dihedral_deg,
            limits::DIHEDRAL_DEG,
        );
    }
    if t.tape_drag != 0.0 {
        own.drag_chordwise = sum(
            own.drag_chordwise,
            inherited.drag_chordwise,
            t.tape_drag,
            limits::DRAG,
        );
        own.drag_spanwise = sum(
            own.drag_spanwise,
            inherited.drag_spanwise,
            t.tape_drag,
            limits::DRAG,
        );
    }
}

impl Design {
    /// The design as a design file's text, keeping its plan form (see the module docs). The
    /// name, description and sample throw are this design's. Tuning is folded into the file as a
    /// maker would write it: twist, dihedral and tape drag into the arm's values (into each
    /// element's for an arm of elements), a weight taped on at a tip as a `[[weight]]` at the
    /// centre of the arm's tip strip. Reading the text back gives this design: the same elements
    /// bit for bit when nothing was tuned, and to rounding (the sum of two angles converted once
    /// rather than twice) when it was.
    pub fn to_design_file(&self) -> String {
        let Some(origin) = self
            .origin
            .as_deref()
            .filter(|o| o.spec.arms.iter().any(|a| a.plan.is_some()))
        else {
            return self.to_toml();
        };
        let mut spec = origin.spec.clone();
        spec.name = self.name.clone();
        spec.description = self.description.clone();
        spec.throw = self.throw.as_ref().map(ThrowSpec::from_throw);
        let mut tip_g = vec![0.0; spec.arms.len()];
        for tuning in &origin.tunings {
            for (ai, t) in tuning.arms.iter().enumerate().take(spec.arms.len()) {
                if t.is_zero() {
                    continue;
                }
                tip_g[ai] += t.added_mass_g;
                let defaults = spec.defaults.clone();
                let arm = &mut spec.arms[ai];
                if arm.plan.is_some() {
                    let mut own = arm.props();
                    fold(&mut own, &defaults, t);
                    arm.set_props(&own);
                } else {
                    let inherited = defaults.overlaid(&arm.props());
                    for el in &mut arm.elements {
                        let mut own = el.props();
                        fold(&mut own, &inherited, t);
                        el.set_props(&own);
                    }
                }
            }
        }
        for (ai, grams) in tip_g.iter().enumerate() {
            if *grams == 0.0 {
                continue;
            }
            let Some(tip) = self.tip_element(ai) else {
                continue;
            };
            let at = self.elements[tip].position_m;
            let name = super::file::free_name(&spec, &format!("{}-tip", self.arms[ai].name));
            spec.weights.push(WeightSpec {
                name: Some(name),
                mass_g: *grams,
                x_cm: Some(m_to_cm(at[0])),
                y_cm: Some(m_to_cm(at[1])),
                ..WeightSpec::default()
            });
        }
        let body = toml::to_string(&spec).expect("a design file always serializes");
        format!(
            "# {}: written by boomsim (the plan form as read, with the shape and tuning set since).\n{body}",
            spec.name
        )
    }
}
