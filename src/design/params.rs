//! The parameter vocabulary: every value a user can change, one registry entry each. Throw
//! parameters live in [`crate::throw::THROW_PARAMS`]; the field tuning of a design's arms lives
//! here ([`TUNING_PARAMS`]), and [`Param`] names any of them the way users type it:
//!
//! * a throw parameter: `spin`, `layover`, `stand-up` (the layover's alias), `wind-angle`, …;
//! * one arm's tuning: `ARM.twist`, `ARM.dihedral`, `ARM.added-mass`, `ARM.tape-drag` (`lift.twist`);
//! * every arm's tuning at once: `all.twist`, … — the arms' mean adjustment; setting it shifts
//!   every arm by the same offset, so their differences stay;
//! * the design file's shape ([`super::shape::SHAPE_PARAMS`]): `elbow`, `lift.length`,
//!   `all.chord-tip`, `weight1.mass`, … — the file's own values; setting one cuts the arms again.
//!
//! Flags, map axes, `solve --free` and `--bound`, scatter spreads, the terminal UI's sliders,
//! tuning rows and typed values, and the CSV/JSON columns all read these entries. Adding a
//! parameter is one entry.

use super::adjustments::Adjustments;
use super::element::{ALL_ARMS, FoilElement};
use super::shape::{SHAPE_PARAMS, Scope, ShapeParam, ShapeTarget, ShapeValue};
use super::tuning::ArmTuning;
use super::validated::Design;
use crate::input::{Limits, ParamMeta};
use crate::throw::{Throw, ThrowParam};

/// A field adjustment of one arm: the keys of [`TUNING_PARAMS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum TuningParam {
    /// Twist bent in (degrees).
    Twist,
    /// Dihedral bent in (degrees).
    Dihedral,
    /// Weight taped at the tip (g).
    AddedMass,
    /// Tape flaps' drag factor.
    TapeDrag,
}

/// One tuning parameter, as every consumer sees it (see the module docs).
#[derive(Debug, Clone, Copy)]
pub struct TuningParamInfo {
    /// The key.
    pub param: TuningParam,
    /// What every registry says of it: the name after `ARM.` (`added-mass`), the field of
    /// [`ArmTuning`] and the column after `ARM.` (`added_mass_g`), label, hint, unit, the allowed
    /// adjustment, steps.
    pub meta: ParamMeta,
    /// What the arm's own value is, for the tuning panel's column heading.
    pub base_name: &'static str,
    /// The adjustment's value.
    pub get: fn(&ArmTuning) -> f64,
    /// Sets the adjustment (unchecked).
    pub set: fn(&mut ArmTuning, f64),
    /// The arm's own value that the adjustment adds to, in the same unit: the mean twist or
    /// dihedral of the arm's elements, the arm's mass, or its mean chordwise drag factor.
    pub base: fn(&Design, usize) -> f64,
}

/// The mean of `f` over the elements of `arm` (0 for an arm with none).
fn arm_mean(design: &Design, arm: usize, f: fn(&FoilElement) -> f64) -> f64 {
    let (sum, n) = design
        .arm_elements(arm)
        .fold((0.0, 0usize), |(s, n), e| (s + f(e), n + 1));
    sum / n.max(1) as f64
}

/// The registry of tuning parameters, in [`TuningParam`] order (the tuning panel's rows).
pub static TUNING_PARAMS: [TuningParamInfo; 4] = [
    TuningParamInfo {
        param: TuningParam::Twist,
        meta: ParamMeta {
            name: "twist",
            field: "twist_deg",
            label: "twist",
            hint: "bent in, leading edge up",
            unit: "°",
            limits: ArmTuning::TWIST_DEG,
            step: 0.5,
            big_step: 2.0,
            decimals: 1,
            map_half_span: 3.0,
            search_step: 1.0,
        },
        base_name: "arm twist",
        get: |t| t.twist_deg,
        set: |t, v| t.twist_deg = v,
        base: |d, arm| arm_mean(d, arm, |e| e.twist_rad.to_degrees()),
    },
    TuningParamInfo {
        param: TuningParam::Dihedral,
        meta: ParamMeta {
            name: "dihedral",
            field: "dihedral_deg",
            label: "dihedral",
            hint: "bent in, tip up",
            unit: "°",
            limits: ArmTuning::DIHEDRAL_DEG,
            step: 0.5,
            big_step: 2.0,
            decimals: 1,
            map_half_span: 3.0,
            search_step: 1.0,
        },
        base_name: "arm dihedral",
        get: |t| t.dihedral_deg,
        set: |t, v| t.dihedral_deg = v,
        base: |d, arm| arm_mean(d, arm, |e| e.dihedral_rad.to_degrees()),
    },
    TuningParamInfo {
        param: TuningParam::AddedMass,
        meta: ParamMeta {
            name: "added-mass",
            field: "added_mass_g",
            label: "added mass",
            hint: "weight taped on at the tip",
            unit: "g",
            limits: ArmTuning::ADDED_MASS_G,
            step: 0.5,
            big_step: 5.0,
            decimals: 1,
            map_half_span: 5.0,
            search_step: 2.0,
        },
        base_name: "arm mass",
        get: |t| t.added_mass_g,
        set: |t, v| t.added_mass_g = v,
        base: |d, arm| d.arm_elements(arm).map(|e| e.mass_kg * 1000.0).sum(),
    },
    TuningParamInfo {
        param: TuningParam::TapeDrag,
        meta: ParamMeta {
            name: "tape-drag",
            field: "tape_drag",
            label: "tape flaps",
            hint: "drag of tape flaps",
            unit: "",
            limits: ArmTuning::TAPE_DRAG,
            step: 0.01,
            big_step: 0.05,
            decimals: 2,
            map_half_span: 0.2,
            search_step: 0.05,
        },
        base_name: "arm drag DF_c",
        get: |t| t.tape_drag,
        set: |t, v| t.tape_drag = v,
        base: |d, arm| arm_mean(d, arm, |e| e.section.drag_chordwise),
    },
];

impl TuningParam {
    /// All of them, in screen order.
    pub const ALL: [TuningParam; 4] = [
        TuningParam::Twist,
        TuningParam::Dihedral,
        TuningParam::AddedMass,
        TuningParam::TapeDrag,
    ];

    /// Its entry in the registry.
    pub fn info(self) -> &'static TuningParamInfo {
        &TUNING_PARAMS[self as usize]
    }

    /// The name after `ARM.` on the command line.
    pub fn name(self) -> &'static str {
        self.info().meta.name
    }

    /// The parameter of a name after `ARM.` (`twist`), or of its field (`twist_deg`).
    pub fn from_name(name: &str) -> Option<TuningParam> {
        TUNING_PARAMS
            .iter()
            .find(|i| i.meta.name == name || i.meta.field == name)
            .map(|i| i.param)
    }

    /// A label for screens.
    pub fn label(self) -> &'static str {
        self.info().meta.label
    }

    /// The unit for screens.
    pub fn unit(self) -> &'static str {
        self.info().meta.unit
    }

    /// What the adjustment is, in a thrower's words.
    pub fn hint(self) -> &'static str {
        self.info().meta.hint
    }

    /// What the base value is, for the tuning panel's column heading.
    pub fn base_name(self) -> &'static str {
        self.info().base_name
    }

    /// The arm's own value the adjustment adds to (see [`TuningParamInfo::base`]).
    pub fn base(self, design: &Design, arm: usize) -> f64 {
        (self.info().base)(design, arm)
    }

    /// The allowed range ([`ArmTuning`]'s constants).
    pub fn limits(self) -> Limits {
        self.info().meta.limits
    }

    /// The adjustment's value.
    pub fn get(self, t: &ArmTuning) -> f64 {
        (self.info().get)(t)
    }

    /// Sets the adjustment.
    pub fn set(self, t: &mut ArmTuning, v: f64) {
        (self.info().set)(t, v)
    }
}

/// Any parameter a user can change, as a map axis, a free parameter of `solve` or a typed value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Param {
    /// A throw parameter.
    Throw(ThrowParam),
    /// A tuning value of arm `arm` (an index into [`Design::arms`]): `lift.twist`.
    Arm {
        /// The arm.
        arm: usize,
        /// Which value.
        value: TuningParam,
    },
    /// A tuning value of every arm: `all.twist`, the arms' mean adjustment (see the module docs).
    AllArms(TuningParam),
    /// A value of the design file's shape: `elbow`, `lift.length`, `all.chord-tip`,
    /// `weight1.mass` (see [`super::shape`]).
    Shape(ShapeParam),
}

/// A parameter name that does not name a parameter of this design.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ParamError(pub String);

impl Param {
    /// Every parameter of `design`: the throw's (with stand-up and the release phase), then
    /// each tuning value of every arm, then of all arms together, then the shape values its
    /// design file has (the elbow, each plan-form arm's, all arms', each weight's).
    pub fn every(design: &Design) -> Vec<Param> {
        let arms = (0..design.arms.len())
            .flat_map(|arm| TuningParam::ALL.map(|value| Param::Arm { arm, value }));
        let targets = std::iter::once(ShapeTarget::Design)
            .chain((0..design.arms.len()).map(ShapeTarget::Arm))
            .chain(std::iter::once(ShapeTarget::AllArms))
            .chain((0..design.weights.len()).map(ShapeTarget::Weight));
        let shapes = targets.flat_map(|target| {
            SHAPE_PARAMS
                .iter()
                .filter(move |i| {
                    matches!(
                        (i.scope, target),
                        (Scope::Design, ShapeTarget::Design)
                            | (Scope::Arm, ShapeTarget::Arm(_) | ShapeTarget::AllArms)
                            | (Scope::Weight, ShapeTarget::Weight(_))
                    )
                })
                .map(move |i| ShapeParam {
                    value: i.value,
                    target,
                })
                .filter(move |p| design.shape_value(p).is_ok())
                .map(Param::Shape)
        });
        ThrowParam::every()
            .map(Param::Throw)
            .chain(arms)
            .chain(TuningParam::ALL.map(Param::AllArms))
            .chain(shapes)
            .collect()
    }

    /// The shape parameter `value` of `target`, checked to apply to `design`.
    fn shape(
        name: &str,
        value: ShapeValue,
        target: ShapeTarget,
        design: &Design,
    ) -> Result<Param, ParamError> {
        let p = ShapeParam { value, target };
        design
            .shape_value(&p)
            .map(|_| Param::Shape(p))
            .map_err(|why| ParamError(format!("`{name}`: {why}")))
    }

    /// Parses a name as users type it for `design`: `layover`, `stand-up`, `wind-angle`, …,
    /// `ARM.twist` for one of its arms, or `all.twist`. Old spellings (`spin-hz`) and file fields
    /// (`layover_deg`, `lift.twist_deg`) are read too.
    pub fn parse(name: &str, design: &Design) -> Result<Param, ParamError> {
        let name = name.trim();
        if let Some((arm, value_name)) = name.rsplit_once('.') {
            if let Some(value) = ShapeValue::from_name(value_name, Scope::Weight)
                && let Some(w) = design.weights.iter().position(|w| w.name == arm)
            {
                return Param::shape(name, value, ShapeTarget::Weight(w), design);
            }
            if let Some(value) = ShapeValue::from_name(value_name, Scope::Arm) {
                let target = match design.arms.iter().position(|a| a.name == arm) {
                    Some(a) => ShapeTarget::Arm(a),
                    None if arm == ALL_ARMS => ShapeTarget::AllArms,
                    None => return Err(no_arm(name, arm, design)),
                };
                return Param::shape(name, value, target, design);
            }
            let value = TuningParam::from_name(value_name).ok_or_else(|| {
                let weight_values = if design.weights.iter().any(|w| w.name == arm) {
                    format!("; of a weight: {}", ShapeValue::names(Scope::Weight))
                } else {
                    String::new()
                };
                ParamError(format!(
                    "`{name}`: unknown tuning value `{value_name}`: expected one of {}, or of a plan-form arm: {}{weight_values}",
                    TuningParam::ALL.map(TuningParam::name).join(", "),
                    ShapeValue::names(Scope::Arm)
                ))
            })?;
            if arm == ALL_ARMS {
                return Ok(Param::AllArms(value));
            }
            let arm = design
                .arms
                .iter()
                .position(|a| a.name == arm)
                .ok_or_else(|| no_arm(name, arm, design))?;
            return Ok(Param::Arm { arm, value });
        }
        if let Some(p) = ThrowParam::from_name(name) {
            return Ok(Param::Throw(p));
        }
        if let Some(value) = ShapeValue::from_name(name, Scope::Design) {
            return Param::shape(name, value, ShapeTarget::Design, design);
        }
        Err(ParamError(format!(
            "unknown parameter `{name}`: expected one of {}, elbow, or ARM.{} for an arm of the design (ARM `{ALL_ARMS}` for every arm), or ARM.{} for a plan-form arm",
            ThrowParam::names(),
            TuningParam::ALL.map(TuningParam::name).join("|"),
            ShapeValue::names(Scope::Arm).replace(", ", "|")
        )))
    }

    /// Parses `NAME=VALUE` (`layover=35`, `all.twist=-1.5`): the parameter and the number, not yet
    /// checked against the parameter's limits. The command line's `--tune` and the terminal
    /// UI's typed values read it.
    pub fn parse_assignment(text: &str, design: &Design) -> Result<(Param, f64), ParamError> {
        let (name, value) = text.split_once('=').ok_or_else(|| {
            ParamError(format!(
                "`{}`: write NAME=VALUE, e.g. layover=35 or {ALL_ARMS}.twist=-1",
                text.trim()
            ))
        })?;
        let param = Param::parse(name, design)?;
        let v = value
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| ParamError(format!("`{}` is not a number", value.trim())))?;
        Ok((param, v))
    }

    /// The name as [`Param::parse`] reads it and users type it: `wind-angle`, `lift.twist`.
    pub fn name(&self, design: &Design) -> String {
        match *self {
            Param::Throw(p) => p.name().to_string(),
            Param::Arm { arm, value } => format!("{}.{}", arm_name(design, arm), value.name()),
            Param::AllArms(value) => format!("{ALL_ARMS}.{}", value.name()),
            Param::Shape(p) => p.name(design),
        }
    }

    /// The CSV/JSON column: the file field (`layover_deg`, `speed_m_s`), after `ARM.` for a
    /// tuning value (`lift.twist_deg`, `all.added_mass_g`). A column has no hyphen: one in an
    /// arm's name is written `_`.
    pub fn column(&self, design: &Design) -> String {
        match *self {
            Param::Throw(p) => p.field().to_string(),
            Param::Arm { arm, value } => {
                format!("{}.{}", arm_name(design, arm), value.info().meta.field).replace('-', "_")
            }
            Param::AllArms(value) => format!("{ALL_ARMS}.{}", value.info().meta.field),
            Param::Shape(p) => {
                let field = p.info().meta.field;
                match p.name(design).rsplit_once('.') {
                    Some((owner, _)) => format!("{owner}.{field}").replace('-', "_"),
                    None => field.to_string(),
                }
            }
        }
    }

    /// A label for figures and screens, e.g. `layover`, `lift arm twist`, `every arm's twist`.
    pub fn label(&self, design: &Design) -> String {
        match *self {
            Param::Throw(p) => p.label().to_string(),
            Param::Arm { arm, value } => {
                format!("{} arm {}", arm_name(design, arm), value.label())
            }
            Param::AllArms(value) => format!("every arm's {}", value.label()),
            Param::Shape(p) => match p.target {
                ShapeTarget::Design => p.info().meta.label.to_string(),
                ShapeTarget::AllArms => format!("every arm's {}", p.info().meta.label),
                ShapeTarget::Arm(a) => {
                    format!("{} arm {}", arm_name(design, a), p.info().meta.label)
                }
                ShapeTarget::Weight(_) => {
                    let n = p.name(design);
                    let owner = n.rsplit_once('.').map_or("", |(o, _)| o);
                    format!("{owner} {}", p.info().meta.label)
                }
            },
        }
    }

    /// What its registry says of it (name, field, label, unit, limits, steps), the same schema
    /// for a throw, a tuning and a shape value.
    pub fn meta(&self) -> &'static ParamMeta {
        match *self {
            Param::Throw(p) => &p.info().meta,
            Param::Arm { value, .. } | Param::AllArms(value) => &value.info().meta,
            Param::Shape(p) => &p.info().meta,
        }
    }

    /// The unit.
    pub fn unit(&self) -> &'static str {
        self.meta().unit
    }

    /// The allowed range.
    pub fn limits(&self) -> Limits {
        self.meta().limits
    }

    /// The default step (see [`ParamMeta::step`]).
    pub fn step(&self) -> f64 {
        self.meta().step
    }

    /// `solve`'s first step in this parameter's unit.
    pub fn search_step(&self) -> f64 {
        self.meta().search_step
    }

    /// How far a map around the current value reaches either side (the terminal UI's map).
    pub fn map_half_span(&self) -> f64 {
        self.meta().map_half_span
    }

    /// Whether it changes the design (a tuning or shape value), not the throw.
    pub fn is_tuning(&self) -> bool {
        !matches!(self, Param::Throw(_))
    }

    /// Whether `self` and `other` change a common quantity (layover and stand-up; `all.twist`
    /// and `lift.twist`): two such parameters cannot both be map axes or both be free.
    pub fn overlaps(&self, other: &Param) -> bool {
        match (*self, *other) {
            (Param::Throw(a), Param::Throw(b)) => a.quantity() == b.quantity(),
            (Param::Arm { arm: a, value: u }, Param::Arm { arm: b, value: v }) => a == b && u == v,
            (Param::AllArms(u), Param::Arm { value: v, .. } | Param::AllArms(v))
            | (Param::Arm { value: u, .. }, Param::AllArms(v)) => u == v,
            (Param::Shape(a), Param::Shape(b)) => a.overlaps(&b),
            _ => false,
        }
    }

    /// The value in `throw` and `adjustments` for `design` (for `all.*`, the arms' mean; 0 without
    /// arms). A shape value is the one `adjustments` sets, if any, else the design file's (NaN for a
    /// value the design does not have, which [`Param::parse`] refuses).
    pub fn get(&self, design: &Design, throw: &Throw, adjustments: &Adjustments) -> f64 {
        match *self {
            Param::Shape(p) => shape_get(&p, design, adjustments),
            Param::Throw(p) => p.get(throw),
            Param::Arm { arm, value } => adjustments.arms.get(arm).map_or(0.0, |t| value.get(t)),
            Param::AllArms(value) => {
                let n = adjustments.arms.len();
                if n == 0 {
                    0.0
                } else {
                    adjustments.arms.iter().map(|t| value.get(t)).sum::<f64>() / n as f64
                }
            }
        }
    }

    /// Sets the value in `throw` and `adjustments` (unchecked for a throw parameter or one arm). For
    /// `all.*`, every arm is shifted by the same offset so that their mean is `v`, each held
    /// inside the adjustment's limits.
    ///
    /// A shape value is recorded in `adjustments` (see [`Design::adjusted`], which cuts the arms
    /// again); `all.*` of a shape value records every arm's, shifted by the same offset and not
    /// held inside the range (so that the arms' mean is `v`, or the shape is refused).
    pub fn set(&self, design: &Design, throw: &mut Throw, adjustments: &mut Adjustments, v: f64) {
        match *self {
            Param::Shape(p) if p.target == ShapeTarget::AllArms => {
                // Not held inside the range, unlike an arm's adjustment: a clamped arm would
                // leave the arms' mean (the value a map labels its cell with) short of `v`, so
                // an arm pushed out of range is refused by the file's check instead.
                let offset = v - shape_get(&p, design, adjustments);
                for arm in 0..design.arms.len() {
                    let one = ShapeParam {
                        target: ShapeTarget::Arm(arm),
                        ..p
                    };
                    let now = shape_get(&one, design, adjustments);
                    adjustments.shape.set(one, now + offset);
                }
            }
            Param::Shape(p) => adjustments.shape.set(p, v),
            Param::Throw(p) => p.set(throw, v),
            Param::Arm { arm, value } => {
                if let Some(t) = adjustments.arms.get_mut(arm) {
                    value.set(t, v);
                }
            }
            Param::AllArms(value) => {
                let offset = v - self.get(design, throw, adjustments);
                let l = value.limits();
                for t in &mut adjustments.arms {
                    value.set(t, (value.get(t) + offset).clamp(l.min, l.max));
                }
            }
        }
    }
}

fn arm_name(design: &Design, arm: usize) -> &str {
    design.arms.get(arm).map_or("?", |a| a.name.as_str())
}

/// A shape value: the one `adjustments` sets, else the design file's (for `all`, the arms' mean of either).
fn shape_get(p: &ShapeParam, design: &Design, adjustments: &Adjustments) -> f64 {
    if p.target == ShapeTarget::AllArms {
        let n = design.arms.len();
        let sum: f64 = (0..n)
            .map(|arm| {
                let one = ShapeParam {
                    target: ShapeTarget::Arm(arm),
                    ..*p
                };
                shape_get(&one, design, adjustments)
            })
            .sum();
        return sum / n.max(1) as f64;
    }
    adjustments
        .shape
        .value(p)
        .unwrap_or_else(|| design.shape_value(p).unwrap_or(f64::NAN))
}

/// The error for an arm name the design does not have.
fn no_arm(name: &str, arm: &str, design: &Design) -> ParamError {
    ParamError(format!(
        "`{name}`: design `{}` has no arm `{arm}` (its arms: {}; or `{ALL_ARMS}` for every arm)",
        design.name,
        design
            .arms
            .iter()
            .map(|a| a.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_registries_are_in_key_order_and_their_names_are_unique() {
        for (i, info) in crate::throw::THROW_PARAMS.iter().enumerate() {
            assert_eq!(info.param as usize, i, "{}", info.meta.name);
            assert_eq!(ThrowParam::from_name(info.meta.name), Some(info.param));
            assert_eq!(ThrowParam::from_name(info.meta.field), Some(info.param));
            for old in info.old_names {
                assert_eq!(ThrowParam::from_name(old), Some(info.param), "{old}");
            }
            let (lo, hi) = info.typical;
            assert!(
                info.meta.limits.contains(lo) && info.meta.limits.contains(hi),
                "{}",
                info.meta.name
            );
            assert!(
                info.meta.step > 0.0 && info.meta.big_step > info.meta.step,
                "{}",
                info.meta.name
            );
        }
        for (i, info) in TUNING_PARAMS.iter().enumerate() {
            assert_eq!(info.param as usize, i, "{}", info.meta.name);
            assert_eq!(TuningParam::from_name(info.meta.name), Some(info.param));
        }
        for (i, info) in SHAPE_PARAMS.iter().enumerate() {
            assert_eq!(info.value as usize, i, "{}", info.meta.name);
            assert_eq!(ShapeValue::ALL[i], info.value);
            for name in [info.meta.name, info.meta.field] {
                assert_eq!(
                    ShapeValue::from_name(name, info.scope),
                    Some(info.value),
                    "{name}"
                );
            }
            assert!(
                info.meta.step > 0.0 && info.meta.big_step > info.meta.step,
                "{}",
                info.meta.name
            );
            // No shape name is also a tuning value's: `lift.NAME` reads one way.
            assert_eq!(
                TuningParam::from_name(info.meta.name),
                None,
                "{}",
                info.meta.name
            );
        }
        assert_eq!(
            ShapeValue::from_name("chord_tip", Scope::Arm),
            Some(ShapeValue::ChordTip)
        );
        let design = Design::builtin("classic2d").expect("built in");
        let every = Param::every(&design);
        let names: Vec<String> = every.iter().map(|p| p.name(&design)).collect();
        for (p, n) in every.iter().zip(&names) {
            assert_eq!(Param::parse(n, &design).as_ref(), Ok(p), "{n}");
            assert_eq!(names.iter().filter(|m| *m == n).count(), 1, "{n} twice");
        }
    }

    #[test]
    fn all_arms_shifts_every_arm_by_one_offset() {
        let design = Design::builtin("classic2d").expect("built in");
        let mut throw = design.throw.expect("sample throw");
        let mut tuning = Adjustments::none(2);
        tuning.arms[0].twist_deg = 1.0;
        tuning.arms[1].twist_deg = -2.0;
        let all = Param::AllArms(TuningParam::Twist);
        assert_eq!(all.get(&design, &throw, &tuning), -0.5);
        all.set(&design, &mut throw, &mut tuning, 1.5);
        // +2° on each: the difference of 3° stays.
        assert_eq!(
            [tuning.arms[0].twist_deg, tuning.arms[1].twist_deg],
            [3.0, 0.0]
        );
        assert_eq!(all.get(&design, &throw, &tuning), 1.5);
        let lift = Param::Arm {
            arm: 0,
            value: TuningParam::Twist,
        };
        assert!(all.overlaps(&lift) && lift.overlaps(&all));
        assert!(!all.overlaps(&Param::AllArms(TuningParam::Dihedral)));
        assert!(Param::Throw(ThrowParam::StandUp).overlaps(&Param::Throw(ThrowParam::Layover)));
        assert!(matches!(
            Param::parse("stand-up", &design),
            Ok(Param::Throw(ThrowParam::StandUp))
        ));
    }
}
