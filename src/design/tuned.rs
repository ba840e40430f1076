//! A design tuned and reshaped: the arm adjustments of a [`Tuning`] applied to the cut
//! elements, and the shape values set in the design's blueprint ([`DesignOrigin`]), which is cut
//! again ([`super::cut`]).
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

use super::blueprint::DesignOrigin;
use super::cut::checked;
use super::element::FoilElement;
use super::file::limits as file_limits;
use super::params::ALL_ARMS;
use super::shape::{ShapeParam, ShapeTarget};
use super::tuning::Tuning;
use super::validated::Design;
use crate::input::{InputError, Limits, Source};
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

    /// This design with `tuning` applied: its shape values set and the arms cut again
    /// ([`Design::reshaped`]), then the arm adjustments, each sum held within the design file's
    /// limits (see the module's documentation). Arms beyond the tuning's length are left as they
    /// are. Shape values the design refuses are an error.
    pub fn try_tuned(&self, tuning: &Tuning) -> Result<Design, InputError> {
        if tuning.shape.is_empty() {
            return Ok(self.tuned_arms(tuning));
        }
        Ok(self.reshaped(&tuning.shape)?.tuned_arms(tuning))
    }

    /// [`Design::try_tuned`] for a tuning whose shape values are known to suit the design (the
    /// command line, the map, `solve` and the UI's typed values check them with
    /// [`Design::try_tuned`] first); should they not, only the arm adjustments are applied.
    pub fn tuned(&self, tuning: &Tuning) -> Design {
        self.try_tuned(tuning)
            .unwrap_or_else(|_| self.tuned_arms(tuning))
    }

    /// The arm adjustments of `tuning` applied to the cut elements (recorded in the design's
    /// origin, so that a new cut applies them again).
    fn tuned_arms(&self, tuning: &Tuning) -> Design {
        let mut out = self.clone();
        if let Some(origin) = &self.origin
            && tuning.arms.iter().any(|t| !t.is_zero())
        {
            let mut origin = (**origin).clone();
            origin.tunings.push(Tuning {
                arms: tuning.arms.clone(),
                shape: Vec::new(),
            });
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

impl Design {
    /// The value of a shape parameter in the design file this design was read from, or why it
    /// has none (a design not read from a file has no shape parameters).
    pub fn shape_value(&self, p: &ShapeParam) -> Result<f64, String> {
        let origin = self
            .origin
            .as_ref()
            .ok_or_else(|| format!("design `{}` was not read from a design file", self.name))?;
        p.get_in(&origin.spec)
    }

    /// This design with the shape values `settings` set in its file and the arms cut again;
    /// the arm tunings applied since it was read are applied again, in order. The name,
    /// description and sample throw stay this design's. A shape the file refuses (an outline
    /// crossing itself, arms overlapping at the hub, a weight off the boomerang) is the file's
    /// error, naming the field.
    pub fn reshaped(&self, settings: &[(ShapeParam, f64)]) -> Result<Design, InputError> {
        let Some(origin) = self.origin.as_deref() else {
            return Err(InputError::Invalid {
                source_name: self.name.clone(),
                location: None,
                field: "design".to_string(),
                message: "a design not read from a design file has no shape parameters".to_string(),
            });
        };
        let mut spec = origin.spec.clone();
        for (p, v) in settings {
            p.set_in(&mut spec, *v)
                .map_err(|message| InputError::Invalid {
                    source_name: origin.file.clone(),
                    location: None,
                    field: p.name(self),
                    message,
                })?;
        }
        let source = Source {
            name: &origin.file,
            text: "",
        };
        let mut design = checked(&origin.file, spec.to_design(source)?)?;
        design.name = self.name.clone();
        design.description = self.description.clone();
        design.throw = self.throw;
        design.hand = self.hand;
        design.origin = Some(Arc::new(DesignOrigin {
            file: origin.file.clone(),
            spec,
            text: origin.text.clone(),
            tunings: Vec::new(),
        }));
        for t in &origin.tunings {
            design = design.tuned(t);
        }
        Ok(design)
    }
}

impl ShapeParam {
    /// The name as users type it: `elbow`, `lift.length`, `all.chord-tip`, `coin.mass`.
    pub fn name(&self, design: &Design) -> String {
        let n = self.info().meta.name;
        match self.target {
            ShapeTarget::Design => n.to_string(),
            ShapeTarget::Arm(a) => {
                format!(
                    "{}.{n}",
                    design.arms.get(a).map_or("?", |a| a.name.as_str())
                )
            }
            ShapeTarget::AllArms => format!("{}.{n}", ALL_ARMS),
            ShapeTarget::Weight(w) => format!(
                "{}.{n}",
                design.weights.get(w).map_or("?", |w| w.name.as_str())
            ),
        }
    }
}
