//! The shape parameters: a design file's plan form and weights as parameters of the registry
//! ([`SHAPE_PARAMS`]), so that a maker's questions ("which elbow?", "how long a dingle arm?",
//! "how heavy a coin?") are maps and searches like a thrower's:
//!
//! * `elbow`: a two-blader plan form's elbow angle (`[hub] elbow_deg`);
//! * `ARM.length`, `ARM.chord`, `ARM.chord-root`, `ARM.chord-tip`, `ARM.strips-start`,
//!   `ARM.direction`: a plan-form arm's geometry, in cm and degrees whatever unit the file wrote
//!   (the file's fields `chord_tip` … are read too); `all.NAME` for every arm at once: the arms'
//!   mean, and setting it shifts every arm by one offset, as `all.twist` does;
//! * `WEIGHT.mass`, `WEIGHT.along`, `WEIGHT.x`, `WEIGHT.y`: a `[[weight]]` by its name
//!   (`weight1`, … unless the file names it).
//!
//! Unlike a tuning value (an adjustment added to the cut elements, `tuning`), a shape
//! value is the design file's own value: setting one edits the file as read ([`super::DesignOrigin`])
//! and cuts the arms into strips again, so the strips, their masses and the weights follow as if
//! the maker had written the new value. Each applies only where the design has that geometry:
//! `elbow` on a design without one, `lift.length` on a curved arm or a list of elements, the
//! `along` of a weight placed by x and y are refused, saying why. Setting `chord-root` or
//! `chord-tip` of an arm of constant chord makes it a tapered arm (the other end keeps the chord).

use serde::{Deserialize, Serialize};

use super::file::{DesignSpec, limits as file_limits};
use super::plan_form::{PlanFormSpec, limits as plan_limits};
use super::weights::{WeightSpec, limits as weight_limits};
use crate::input::ParamMeta;
use crate::units::{in_to_cm, mm_to_cm};

/// Which value of the shape: the keys of [`SHAPE_PARAMS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShapeValue {
    /// A two-blader's elbow angle (degrees).
    Elbow,
    /// A straight arm's length (cm).
    Length,
    /// An arm's constant chord (cm).
    Chord,
    /// The chord at the root (cm).
    ChordRoot,
    /// The chord at the tip (cm).
    ChordTip,
    /// Where the strips start along the centreline (cm).
    StripsStart,
    /// A straight arm's direction (degrees).
    Direction,
    /// A weight's mass (g).
    Mass,
    /// A weight's place along its arm (0 root to 1 tip).
    Along,
    /// A weight's plan position x (cm).
    X,
    /// A weight's plan position y (cm).
    Y,
}

/// What a shape value belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// The design (the hub): named alone, `elbow`.
    Design,
    /// A plan-form arm: `ARM.NAME` or `all.NAME`.
    Arm,
    /// A weight: `WEIGHT.NAME`.
    Weight,
}

/// Which arm or weight a shape parameter addresses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShapeTarget {
    /// The design itself (`elbow`).
    Design,
    /// One arm, an index into [`super::Design::arms`].
    Arm(usize),
    /// Every arm (`all.length`).
    AllArms,
    /// One weight, an index into [`super::Design::weights`].
    Weight(usize),
}

/// A shape value of one target: `lift.length`, `elbow`, `weight1.mass`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct ShapeParam {
    /// Which value.
    pub value: ShapeValue,
    /// Of what.
    pub target: ShapeTarget,
}

/// One shape parameter, as every consumer sees it.
#[derive(Debug, Clone, Copy)]
pub struct ShapeParamInfo {
    /// The key.
    pub value: ShapeValue,
    /// What it belongs to.
    pub scope: Scope,
    /// What every registry says of it: the name after `ARM.` or `WEIGHT.` (`chord-tip`), the file's
    /// key in the unit (`chord_tip_cm`, whose stem `chord_tip` is read too), label, hint, unit, the
    /// design file's range, steps.
    pub meta: ParamMeta,
    /// The value in a design file, of arm or weight `index` (0 for the design); or why the
    /// file has no such value.
    pub get: fn(&DesignSpec, usize) -> Result<f64, String>,
    /// Sets the value (unchecked against the limits; the new cut checks the design).
    pub set: fn(&mut DesignSpec, usize, f64) -> Result<(), String>,
}

fn cm_of(cm: Option<f64>, mm: Option<f64>, inch: Option<f64>) -> Option<f64> {
    cm.or(mm.map(mm_to_cm)).or(inch.map(in_to_cm))
}

fn plan(spec: &DesignSpec, arm: usize) -> Result<&PlanFormSpec, String> {
    let a = spec.arms.get(arm).ok_or("no such arm")?;
    a.plan.as_ref().ok_or_else(|| {
        format!(
            "arm `{}` is a list of elements, not a plan form: it has no plan-form geometry to change",
            a.name
        )
    })
}

fn plan_mut(spec: &mut DesignSpec, arm: usize) -> Result<&mut PlanFormSpec, String> {
    plan(spec, arm)?;
    spec.arms[arm].plan.as_mut().ok_or_else(String::new)
}

fn arm_name(spec: &DesignSpec, arm: usize) -> &str {
    spec.arms.get(arm).map_or("?", |a| a.name.as_str())
}

/// Refuses a curved arm (a centreline polyline) for a straight arm's value.
fn straight(spec: &DesignSpec, arm: usize, what: &str) -> Result<(), String> {
    let p = plan(spec, arm)?;
    if p.centreline_cm.is_some() || p.centreline_mm.is_some() || p.centreline_in.is_some() {
        return Err(format!(
            "arm `{}` is curved (a centreline_* polyline): its {what} is its centreline's; edit the points in the file",
            arm_name(spec, arm)
        ));
    }
    Ok(())
}

fn no_stations(spec: &DesignSpec, arm: usize) -> Result<(), String> {
    let p = plan(spec, arm)?;
    if p.chords_cm.is_some() || p.chords_mm.is_some() || p.chords_in.is_some() {
        return Err(format!(
            "arm `{}` gives its chords at stations (chords_*): edit them in the file",
            arm_name(spec, arm)
        ));
    }
    Ok(())
}

fn constant_chord(p: &PlanFormSpec) -> Option<f64> {
    cm_of(p.chord_cm, p.chord_mm, p.chord_in)
}

fn chord_end(spec: &DesignSpec, arm: usize, tip: bool) -> Result<f64, String> {
    no_stations(spec, arm)?;
    let p = plan(spec, arm)?;
    let end = if tip {
        cm_of(p.chord_tip_cm, p.chord_tip_mm, p.chord_tip_in)
    } else {
        cm_of(p.chord_root_cm, p.chord_root_mm, p.chord_root_in)
    };
    end.or(constant_chord(p))
        .ok_or_else(|| format!("arm `{}` has no chord", arm_name(spec, arm)))
}

fn set_chord_end(spec: &mut DesignSpec, arm: usize, tip: bool, v: f64) -> Result<(), String> {
    let (root, tip_cm) = (chord_end(spec, arm, false)?, chord_end(spec, arm, true)?);
    let p = plan_mut(spec, arm)?;
    let (root, tip_cm) = if tip { (root, v) } else { (v, tip_cm) };
    p.chord_cm = None;
    p.chord_mm = None;
    p.chord_in = None;
    p.chord_root_cm = Some(root);
    p.chord_root_mm = None;
    p.chord_root_in = None;
    p.chord_tip_cm = Some(tip_cm);
    p.chord_tip_mm = None;
    p.chord_tip_in = None;
    Ok(())
}

fn weight(spec: &DesignSpec, i: usize) -> Result<&WeightSpec, String> {
    spec.weights
        .get(i)
        .ok_or_else(|| "no such weight".to_string())
}

fn weight_name(spec: &DesignSpec, i: usize) -> String {
    spec.weights
        .get(i)
        .and_then(|w| w.name.clone())
        .unwrap_or_else(|| super::weights::automatic_name(i))
}

/// A weight's plan position (cm), or why it has none (placed along an arm).
fn position(spec: &DesignSpec, i: usize) -> Result<[f64; 2], String> {
    let w = weight(spec, i)?;
    match (cm_of(w.x_cm, w.x_mm, w.x_in), cm_of(w.y_cm, w.y_mm, w.y_in)) {
        (Some(x), Some(y)) => Ok([x, y]),
        _ => Err(format!(
            "weight `{}` is placed along arm `{}`: move it with {}.along",
            weight_name(spec, i),
            w.arm.as_deref().unwrap_or("?"),
            weight_name(spec, i)
        )),
    }
}

fn set_position(spec: &mut DesignSpec, i: usize, axis: usize, v: f64) -> Result<(), String> {
    let mut p = position(spec, i)?;
    p[axis] = v;
    let w = &mut spec.weights[i];
    (w.x_cm, w.y_cm) = (Some(p[0]), Some(p[1]));
    (w.x_mm, w.y_mm, w.x_in, w.y_in) = (None, None, None, None);
    Ok(())
}

fn chord_get(s: &DesignSpec, a: usize) -> Result<f64, String> {
    no_stations(s, a)?;
    constant_chord(plan(s, a)?).ok_or_else(|| {
        let n = arm_name(s, a);
        format!(
            "arm `{n}` tapers (chord_root_*, chord_tip_*): use {n}.chord-root and {n}.chord-tip"
        )
    })
}

fn direction_get(s: &DesignSpec, a: usize) -> Result<f64, String> {
    straight(s, a, "direction")?;
    plan(s, a)?.direction_deg.ok_or_else(|| {
        format!(
            "arm `{}` takes its direction from the hub's elbow_deg: change `elbow`",
            arm_name(s, a)
        )
    })
}

fn along_get(s: &DesignSpec, w: usize) -> Result<f64, String> {
    weight(s, w)?.along.ok_or_else(|| {
        format!(
            "weight `{}` is placed by x and y, not along an arm: move it with its .x and .y",
            weight_name(s, w)
        )
    })
}

/// The registry of shape parameters, in [`ShapeValue`] order.
pub static SHAPE_PARAMS: [ShapeParamInfo; 11] = [
    ShapeParamInfo {
        value: ShapeValue::Elbow,
        scope: Scope::Design,
        meta: ParamMeta {
            name: "elbow",
            field: "elbow_deg",
            label: "elbow",
            hint: "the angle between a two-blader's arms",
            unit: "°",
            limits: plan_limits::ELBOW_DEG,
            step: 1.0,
            big_step: 5.0,
            decimals: 1,
            map_half_span: 15.0,
            search_step: 5.0,
        },
        get: |s, _| {
            s.hub.as_ref().and_then(|h| h.elbow_deg).ok_or_else(|| {
                format!(
                    "design `{}` has no elbow: `elbow` is a two-blader plan form's [hub] elbow_deg",
                    s.name
                )
            })
        },
        set: |s, _, v| {
            let hub = s.hub.as_mut().filter(|h| h.elbow_deg.is_some());
            let hub = hub.ok_or_else(|| format!("design `{}` has no elbow", s.name))?;
            hub.elbow_deg = Some(v);
            Ok(())
        },
    },
    ShapeParamInfo {
        value: ShapeValue::Length,
        scope: Scope::Arm,
        meta: ParamMeta {
            name: "length",
            field: "length_cm",
            label: "length",
            hint: "along the centreline, root to tip",
            unit: "cm",
            limits: plan_limits::LENGTH_CM,
            step: 0.5,
            big_step: 2.0,
            decimals: 2,
            map_half_span: 4.0,
            search_step: 2.0,
        },
        get: |s, a| {
            straight(s, a, "length")?;
            let p = plan(s, a)?;
            cm_of(p.length_cm, p.length_mm, p.length_in)
                .ok_or_else(|| format!("arm `{}` has no length", arm_name(s, a)))
        },
        set: |s, a, v| {
            straight(s, a, "length")?;
            let p = plan_mut(s, a)?;
            (p.length_cm, p.length_mm, p.length_in) = (Some(v), None, None);
            Ok(())
        },
    },
    ShapeParamInfo {
        value: ShapeValue::Chord,
        scope: Scope::Arm,
        meta: ParamMeta {
            name: "chord",
            field: "chord_cm",
            label: "chord",
            hint: "the arm's width, root to tip",
            unit: "cm",
            limits: plan_limits::CHORD_CM,
            step: 0.1,
            big_step: 0.5,
            decimals: 2,
            map_half_span: 1.5,
            search_step: 0.5,
        },
        get: chord_get,
        set: |s, a, v| {
            chord_get(s, a)?;
            let p = plan_mut(s, a)?;
            (p.chord_cm, p.chord_mm, p.chord_in) = (Some(v), None, None);
            Ok(())
        },
    },
    ShapeParamInfo {
        value: ShapeValue::ChordRoot,
        scope: Scope::Arm,
        meta: ParamMeta {
            name: "chord-root",
            field: "chord_root_cm",
            label: "root chord",
            hint: "the arm's width at the root",
            unit: "cm",
            limits: plan_limits::CHORD_CM,
            step: 0.1,
            big_step: 0.5,
            decimals: 2,
            map_half_span: 1.5,
            search_step: 0.5,
        },
        get: |s, a| chord_end(s, a, false),
        set: |s, a, v| set_chord_end(s, a, false, v),
    },
    ShapeParamInfo {
        value: ShapeValue::ChordTip,
        scope: Scope::Arm,
        meta: ParamMeta {
            name: "chord-tip",
            field: "chord_tip_cm",
            label: "tip chord",
            hint: "the arm's width at the tip",
            unit: "cm",
            limits: plan_limits::CHORD_CM,
            step: 0.1,
            big_step: 0.5,
            decimals: 2,
            map_half_span: 1.5,
            search_step: 0.5,
        },
        get: |s, a| chord_end(s, a, true),
        set: |s, a, v| set_chord_end(s, a, true, v),
    },
    ShapeParamInfo {
        value: ShapeValue::StripsStart,
        scope: Scope::Arm,
        meta: ParamMeta {
            name: "strips-start",
            field: "strips_start_cm",
            label: "strips' start",
            hint: "how far out along the arm the lifting strips begin",
            unit: "cm",
            limits: plan_limits::STRIPS_START_CM,
            step: 0.1,
            big_step: 1.0,
            decimals: 2,
            map_half_span: 2.0,
            search_step: 1.0,
        },
        get: |s, a| {
            let p = plan(s, a)?;
            Ok(cm_of(p.strips_start_cm, p.strips_start_mm, p.strips_start_in).unwrap_or(0.0))
        },
        set: |s, a, v| {
            let p = plan_mut(s, a)?;
            (p.strips_start_cm, p.strips_start_mm, p.strips_start_in) = (Some(v), None, None);
            Ok(())
        },
    },
    ShapeParamInfo {
        value: ShapeValue::Direction,
        scope: Scope::Arm,
        meta: ParamMeta {
            name: "direction",
            field: "direction_deg",
            label: "direction",
            hint: "a straight arm's direction from the hub, counter-clockwise from +x",
            unit: "°",
            limits: plan_limits::DIRECTION_DEG,
            step: 1.0,
            big_step: 5.0,
            decimals: 1,
            map_half_span: 10.0,
            search_step: 5.0,
        },
        get: direction_get,
        set: |s, a, v| {
            direction_get(s, a)?;
            plan_mut(s, a)?.direction_deg = Some(v);
            Ok(())
        },
    },
    ShapeParamInfo {
        value: ShapeValue::Mass,
        scope: Scope::Weight,
        meta: ParamMeta {
            name: "mass",
            field: "mass_g",
            label: "mass",
            hint: "a weight's mass, negative for a hole",
            unit: "g",
            limits: weight_limits::MASS_G,
            step: 0.5,
            big_step: 2.0,
            decimals: 1,
            map_half_span: 3.0,
            search_step: 1.0,
        },
        get: |s, w| Ok(weight(s, w)?.mass_g),
        set: |s, w, v| {
            weight(s, w)?;
            s.weights[w].mass_g = v;
            Ok(())
        },
    },
    ShapeParamInfo {
        value: ShapeValue::Along,
        scope: Scope::Weight,
        meta: ParamMeta {
            name: "along",
            field: "along",
            label: "place along the arm",
            hint: "0 at the root, 1 at the tip",
            unit: "",
            limits: weight_limits::ALONG,
            step: 0.01,
            big_step: 0.05,
            decimals: 2,
            map_half_span: 0.2,
            search_step: 0.1,
        },
        get: along_get,
        set: |s, w, v| {
            along_get(s, w)?;
            s.weights[w].along = Some(v);
            Ok(())
        },
    },
    ShapeParamInfo {
        value: ShapeValue::X,
        scope: Scope::Weight,
        meta: ParamMeta {
            name: "x",
            field: "x_cm",
            label: "x",
            hint: "a weight's plan position",
            unit: "cm",
            limits: file_limits::POSITION_CM,
            step: 0.1,
            big_step: 1.0,
            decimals: 2,
            map_half_span: 2.0,
            search_step: 1.0,
        },
        get: |s, w| Ok(position(s, w)?[0]),
        set: |s, w, v| set_position(s, w, 0, v),
    },
    ShapeParamInfo {
        value: ShapeValue::Y,
        scope: Scope::Weight,
        meta: ParamMeta {
            name: "y",
            field: "y_cm",
            label: "y",
            hint: "a weight's plan position",
            unit: "cm",
            limits: file_limits::POSITION_CM,
            step: 0.1,
            big_step: 1.0,
            decimals: 2,
            map_half_span: 2.0,
            search_step: 1.0,
        },
        get: |s, w| Ok(position(s, w)?[1]),
        set: |s, w, v| set_position(s, w, 1, v),
    },
];

impl ShapeValue {
    /// All of them, in registry order.
    pub const ALL: [ShapeValue; 11] = [
        ShapeValue::Elbow,
        ShapeValue::Length,
        ShapeValue::Chord,
        ShapeValue::ChordRoot,
        ShapeValue::ChordTip,
        ShapeValue::StripsStart,
        ShapeValue::Direction,
        ShapeValue::Mass,
        ShapeValue::Along,
        ShapeValue::X,
        ShapeValue::Y,
    ];

    /// Its entry in the registry.
    pub fn info(self) -> &'static ShapeParamInfo {
        &SHAPE_PARAMS[self as usize]
    }

    /// The value of `scope` named `name` as typed (`chord-tip`), by its file field
    /// (`chord_tip_cm`) or the field's stem (`chord_tip`).
    pub fn from_name(name: &str, scope: Scope) -> Option<ShapeValue> {
        SHAPE_PARAMS
            .iter()
            .filter(|i| i.scope == scope)
            .find(|i| {
                i.meta.name == name
                    || i.meta.field == name
                    || i.meta.name.replace('-', "_") == name
                    || i.meta
                        .field
                        .rsplit_once('_')
                        .is_some_and(|(stem, _)| stem == name)
            })
            .map(|i| i.value)
    }

    /// The names of `scope`'s values, for messages.
    pub fn names(scope: Scope) -> String {
        SHAPE_PARAMS
            .iter()
            .filter(|i| i.scope == scope)
            .map(|i| i.meta.name)
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// An arm tuning's or shape value's target out of range of this file.
fn bad_index() -> String {
    "no such arm or weight in this design".to_string()
}

impl ShapeParam {
    /// Its entry in the registry.
    pub fn info(&self) -> &'static ShapeParamInfo {
        self.value.info()
    }

    /// The value in a design file (for `all`, the arms' mean), or why the file has none.
    pub fn get_in(&self, spec: &DesignSpec) -> Result<f64, String> {
        let get = self.info().get;
        match self.target {
            ShapeTarget::Design => get(spec, 0),
            ShapeTarget::Arm(a) if a < spec.arms.len() => get(spec, a),
            ShapeTarget::Weight(w) if w < spec.weights.len() => get(spec, w),
            ShapeTarget::AllArms => {
                let values = (0..spec.arms.len())
                    .map(|a| get(spec, a))
                    .collect::<Result<Vec<f64>, String>>()?;
                Ok(values.iter().sum::<f64>() / values.len().max(1) as f64)
            }
            _ => Err(bad_index()),
        }
    }

    /// Sets the value in a design file (for `all`, every arm shifted by the offset that makes
    /// their mean `v`, each held inside the limits).
    pub fn set_in(&self, spec: &mut DesignSpec, v: f64) -> Result<(), String> {
        let info = self.info();
        match self.target {
            ShapeTarget::Design => (info.set)(spec, 0, v),
            ShapeTarget::Arm(a) if a < spec.arms.len() => (info.set)(spec, a, v),
            ShapeTarget::Weight(w) if w < spec.weights.len() => (info.set)(spec, w, v),
            ShapeTarget::AllArms => {
                let offset = v - self.get_in(spec)?;
                let l = info.meta.limits;
                for a in 0..spec.arms.len() {
                    let now = (info.get)(spec, a)?;
                    (info.set)(spec, a, (now + offset).clamp(l.min, l.max))?;
                }
                Ok(())
            }
            _ => Err(bad_index()),
        }
    }

    /// Whether `self` and `other` change a common value (`all.length` and `lift.length`; an
    /// arm's constant chord and its root or tip chord).
    pub fn overlaps(&self, other: &ShapeParam) -> bool {
        use ShapeValue::{Chord, ChordRoot, ChordTip};
        let same_value = self.value == other.value
            || matches!(
                (self.value, other.value),
                (Chord, ChordRoot | ChordTip) | (ChordRoot | ChordTip, Chord)
            );
        let same_target = self.target == other.target
            || matches!(
                (self.target, other.target),
                (ShapeTarget::AllArms, ShapeTarget::Arm(_))
                    | (ShapeTarget::Arm(_), ShapeTarget::AllArms)
            );
        same_value && same_target
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::Source;

    fn classic2d_plan() -> DesignSpec {
        let text = include_str!("../../designs/classic2d-plan.toml");
        DesignSpec::parse(Source {
            name: "classic2d-plan",
            text,
        })
        .expect("parses")
    }

    #[test]
    fn a_tip_chord_on_a_constant_chord_makes_a_taper_from_that_chord() {
        let mut spec = classic2d_plan();
        let tip = ShapeParam {
            value: ShapeValue::ChordTip,
            target: ShapeTarget::Arm(1),
        };
        assert_eq!(tip.get_in(&spec), Ok(5.0));
        tip.set_in(&mut spec, 3.5).expect("sets");
        let plan = spec.arms[1].plan.as_ref().expect("a plan form");
        assert_eq!(
            (plan.chord_cm, plan.chord_root_cm, plan.chord_tip_cm),
            (None, Some(5.0), Some(3.5))
        );
        // The constant chord is gone: `chord` now names a taper, and says so.
        let chord = ShapeParam {
            value: ShapeValue::Chord,
            ..tip
        };
        let why = chord.get_in(&spec).expect_err("tapered");
        assert!(why.contains("dingle.chord-root"), "{why}");
    }

    #[test]
    fn all_shifts_every_arm_by_one_offset_and_keeps_their_difference() {
        let mut spec = classic2d_plan();
        let all = ShapeParam {
            value: ShapeValue::Length,
            target: ShapeTarget::AllArms,
        };
        // (19.35 + 16.95) / 2
        assert!((all.get_in(&spec).expect("a mean") - 18.15).abs() < 1e-12);
        all.set_in(&mut spec, 19.15).expect("sets");
        let len = |a: usize| spec.arms[a].plan.as_ref().and_then(|p| p.length_cm);
        let (lift, dingle) = (len(0).expect("lift"), len(1).expect("dingle"));
        assert!((lift - 20.35).abs() < 1e-12 && (dingle - 17.95).abs() < 1e-12);
        // The elbow places both arms: their direction is not theirs to set.
        let dir = ShapeParam {
            value: ShapeValue::Direction,
            target: ShapeTarget::Arm(0),
        };
        assert!(dir.set_in(&mut spec, 150.0).is_err());
    }
}
