//! A design reshaped: shape values ([`ShapeSettings`]: `lift.length` = 20 cm, `elbow` = 110°,
//! `coin.mass` = 8 g) set in the design's blueprint ([`DesignOrigin`]), which is cut again
//! ([`super::cut`]); the arm tunings applied since the design was read are applied again after
//! the cut, in order. A shape the file refuses is the file's error, naming the field: reshaping
//! can fail, tuning (`tuned`) cannot.

use std::sync::Arc;

use super::blueprint::DesignOrigin;
use super::cut::checked;
use super::element::ALL_ARMS;
use super::shape::{ShapeParam, ShapeTarget};
use super::validated::Design;
use crate::input::{InputError, Source};

/// Shape values set on top of a design file, in the order set, each parameter once.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ShapeSettings {
    values: Vec<(ShapeParam, f64)>,
}

impl ShapeSettings {
    /// Whether no shape value is set.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The value set for `p`, if any.
    pub fn value(&self, p: &ShapeParam) -> Option<f64> {
        self.values.iter().find(|(q, _)| q == p).map(|(_, v)| *v)
    }

    /// Sets the value of `p` (replacing an earlier one, in its place).
    pub fn set(&mut self, p: ShapeParam, v: f64) {
        match self.values.iter_mut().find(|(q, _)| *q == p) {
            Some(slot) => slot.1 = v,
            None => self.values.push((p, v)),
        }
    }

    /// The values, in the order set.
    pub fn iter(&self) -> impl Iterator<Item = &(ShapeParam, f64)> {
        self.values.iter()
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

    /// This design with the shape values `settings` set in its blueprint and the arms cut again;
    /// the arm tunings applied since it was read are applied again, in order. The name,
    /// description and sample throw stay this design's. A shape the file refuses (an outline
    /// crossing itself, arms overlapping at the hub, a weight off the boomerang) is the file's
    /// error, naming the field.
    pub fn reshaped(&self, settings: &ShapeSettings) -> Result<Design, InputError> {
        let Some(origin) = self.origin.as_deref() else {
            return Err(InputError::Invalid {
                source_name: self.name.clone(),
                location: None,
                field: "design".to_string(),
                message: "a design not read from a design file has no shape parameters".to_string(),
            });
        };
        let mut spec = origin.spec.clone();
        for (p, v) in settings.iter() {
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
