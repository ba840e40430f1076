//! The design file format (TOML): what a maker writes, in grams, centimetres and degrees.
//!
//! A design is a list of named arms, each a list of foil elements. Every element property can be
//! set design-wide in `[defaults]`, per arm, or per element; the most specific setting wins. This
//! module owns the serde structures and the allowed ranges; the validation that cuts a file into
//! an SI [`super::Design`] is [`super::cut`]'s, and writing a design as a file
//! `writer`'s.

use serde::{Deserialize, Serialize};

use super::material::MaterialSpec;
use super::plan_form::{HubSpec, PlanFormSpec};
use super::solid::ProfileSpec;
use super::weights::{self, WeightSpec};
use crate::input::{InputError, Source};
use crate::throw::ThrowSpec;

/// Defines the element property list once and the three places it may be written.
macro_rules! element_props {
    ($($(#[doc = $doc:literal])* $field:ident),* $(,)?) => {
        /// Foil-element properties, each optional: set in `[defaults]`, in an arm, or in an element.
        #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct ElementProps {
            $($(#[doc = $doc])* #[serde(default, skip_serializing_if = "Option::is_none")]
            pub $field: Option<f64>,)*
        }

        /// One arm: a name, its element properties, and its elements.
        #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct ArmSpec {
            /// The arm's name, e.g. `lift` or `dingle`; tuning applies per arm.
            pub name: String,
            $($(#[doc = $doc])* #[serde(default, skip_serializing_if = "Option::is_none")]
            pub $field: Option<f64>,)*
            /// The arm's foil elements (or give a `plan`).
            #[serde(default, skip_serializing_if = "Vec::is_empty")]
            pub elements: Vec<ElementSpec>,
            /// The arm's plan form, cut into strips (instead of `elements`).
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub plan: Option<PlanFormSpec>,
        }

        /// One foil element: where it is, which way its span points, and any overrides.
        #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct ElementSpec {
            /// Centre of the element in the plan (cm).
            pub x_cm: f64,
            /// Centre of the element in the plan (cm).
            pub y_cm: f64,
            /// Direction of the span, outward along the arm towards the tip, measured
            /// counter-clockwise from the plan's +x axis (degrees).
            pub span_dir_deg: f64,
            $($(#[doc = $doc])* #[serde(default, skip_serializing_if = "Option::is_none")]
            pub $field: Option<f64>,)*
        }

        impl ElementProps {
            /// Every property, in declaration order, mutably.
            fn values_mut(&mut self) -> Vec<&mut Option<f64>> {
                vec![$(&mut self.$field,)*]
            }

            /// `self` with every property that `over` sets replaced by `over`'s value.
            pub fn overlaid(&self, over: &ElementProps) -> ElementProps {
                ElementProps { $($field: over.$field.or(self.$field),)* }
            }
        }

        impl ArmSpec {
            /// The element properties this arm sets.
            pub fn props(&self) -> ElementProps {
                ElementProps { $($field: self.$field,)* }
            }

            /// Sets every property from `p`.
            pub fn set_props(&mut self, p: &ElementProps) {
                $(self.$field = p.$field;)*
            }
        }

        impl ElementSpec {
            /// The element properties this element sets.
            pub fn props(&self) -> ElementProps {
                ElementProps { $($field: self.$field,)* }
            }

            /// Sets every property from `p`.
            pub fn set_props(&mut self, p: &ElementProps) {
                $(self.$field = p.$field;)*
            }
        }
    };
}

element_props! {
    /// Length along the arm (cm).
    span_cm,
    /// Width across the arm (cm).
    chord_cm,
    /// Area (cm²); span × chord when not given.
    area_cm2,
    /// Mass (g). When not given, density × span × chord × thickness × fill.
    mass_g,
    /// Material density (g/cm³), for a mass worked out from the size.
    density_g_cm3,
    /// Thickness (mm), for a mass worked out from the size.
    thickness_mm,
    /// Share of the outline that is solid material (0–1, default 1), for a mass worked out from
    /// the size.
    fill,
    /// Inherent angle of attack α_s when the air meets the leading edge first (degrees).
    alpha_s_forward_deg,
    /// Inherent angle of attack α_s when the air meets the trailing edge first (degrees).
    alpha_s_backward_deg,
    /// Stall angle α_stall (degrees).
    stall_deg,
    /// Drag factor DF_c for air flowing across the arm.
    drag_chordwise,
    /// Drag factor DF_s for air flowing along the arm.
    drag_spanwise,
    /// K: fraction of lift produced by air flowing along the span (default 0.4).
    spanwise_lift,
    /// Dihedral d: the arm bent up out of the plan, tip up (degrees, default 0).
    dihedral_deg,
    /// Twist τ: leading edge raised about the span axis (degrees, default 0).
    twist_deg,
    /// Aerodynamic centre as a fraction of the chord from the leading edge (default 0.25).
    aero_centre,
}

/// A whole design file.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignSpec {
    /// Short name, e.g. `classic2d`.
    pub name: String,
    /// One line about the design.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub description: String,
    /// The measured total mass of the boomerang without its weights (g): the elements' masses
    /// are scaled to it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_g: Option<f64>,
    /// Element properties for every element unless an arm or element overrides them.
    #[serde(default)]
    pub defaults: ElementProps,
    /// What the boomerang is cut from, for masses worked out from the strips' size.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<MaterialSpec>,
    /// How the blank is carved: with it, the strips' masses come from the solid
    /// ([`crate::design::solid`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfileSpec>,
    /// How plan-form arms meet (a two-blader's elbow).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hub: Option<HubSpec>,
    /// Which hand it is made for ([`crate::throw::Hand`]), `"right"` (the default) or `"left"`:
    /// a left-handed design is the mirror image of the right-handed one the file describes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hand: Option<crate::throw::Hand>,
    /// The recommended throw, if the maker gives one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub throw: Option<ThrowSpec>,
    /// The arms, each with its elements.
    #[serde(default, rename = "arm")]
    pub arms: Vec<ArmSpec>,
    /// Point masses added (coins, lead tape) or taken away (holes).
    #[serde(default, rename = "weight", skip_serializing_if = "Vec::is_empty")]
    pub weights: Vec<WeightSpec>,
}

/// Allowed ranges of element properties (in file units).
pub mod limits {
    use crate::input::Limits;
    /// Element centre coordinates (cm).
    pub const POSITION_CM: Limits = Limits::closed(-100.0, 100.0);
    /// Span direction (degrees).
    pub const SPAN_DIR_DEG: Limits = Limits::closed(-360.0, 360.0);
    /// Span (cm).
    pub const SPAN_CM: Limits = Limits::above(0.0, 50.0);
    /// Chord (cm).
    pub const CHORD_CM: Limits = Limits::above(0.0, 30.0);
    /// Area (cm²).
    pub const AREA_CM2: Limits = Limits::above(0.0, 1500.0);
    /// Element mass (g).
    pub const MASS_G: Limits = Limits::above(0.0, 500.0);
    /// Density (g/cm³).
    pub const DENSITY_G_CM3: Limits = Limits::above(0.0, 25.0);
    /// Thickness (mm).
    pub const THICKNESS_MM: Limits = Limits::above(0.0, 50.0);
    /// Fill fraction.
    pub const FILL: Limits = Limits::above(0.0, 1.0);
    /// Inherent angle of attack (degrees).
    pub const ALPHA_S_DEG: Limits = Limits::closed(-15.0, 15.0);
    /// Stall angle (degrees).
    pub const STALL_DEG: Limits = Limits::above(0.0, 45.0);
    /// Drag factors.
    pub const DRAG: Limits = Limits::closed(0.0, 2.0);
    /// K, the spanwise lift fraction.
    pub const SPANWISE_LIFT: Limits = Limits::closed(0.0, 1.0);
    /// Dihedral (degrees).
    pub const DIHEDRAL_DEG: Limits = Limits::closed(-30.0, 30.0);
    /// Twist (degrees).
    pub const TWIST_DEG: Limits = Limits::closed(-30.0, 30.0);
    /// Aerodynamic centre (fraction of chord from the leading edge).
    pub const AERO_CENTRE: Limits = Limits::closed(0.0, 1.0);
}

impl DesignSpec {
    /// Parses a design file's text. `source.name` is used in error messages.
    pub fn parse(source: Source<'_>) -> Result<DesignSpec, InputError> {
        source.parse()
    }
}

/// How a name is spelt in a CSV or JSON column (`ab-c.twist_deg` is `ab_c.twist_deg`): two arms
/// or weights whose names are spelt alike would share their columns.
pub(super) fn column_spelling(name: &str) -> String {
    name.replace('-', "_")
}

/// `wanted`, or `wanted-2`, `wanted-3`, …: the first that no arm or weight of `spec` (an unnamed
/// weight by its automatic name) is named or spelt alike in the columns, for a weight the
/// design writer adds.
pub(super) fn free_name(spec: &DesignSpec, wanted: &str) -> String {
    let taken: Vec<String> = spec
        .arms
        .iter()
        .map(|a| a.name.clone())
        .chain(
            spec.weights
                .iter()
                .enumerate()
                .map(|(i, w)| w.name.clone().unwrap_or_else(|| weights::automatic_name(i))),
        )
        .map(|n| column_spelling(&n))
        .collect();
    (1..)
        .map(|k| {
            if k == 1 {
                wanted.to_string()
            } else {
                format!("{wanted}-{k}")
            }
        })
        .find(|n| !taken.contains(&column_spelling(n)))
        .expect("some name is free")
}

impl ElementProps {
    /// Moves every property that all of `props` share into the returned defaults, clearing it
    /// in each of them, so a written file states a shared value once.
    pub(super) fn factor_common(props: &mut [ElementProps]) -> ElementProps {
        let mut defaults = ElementProps::default();
        let Some(mut first) = props.first().cloned() else {
            return defaults;
        };
        for (j, slot) in defaults.values_mut().into_iter().enumerate() {
            let v = *first.values_mut()[j];
            if v.is_some() && props.iter_mut().all(|p| *p.values_mut()[j] == v) {
                *slot = v;
                props.iter_mut().for_each(|p| *p.values_mut()[j] = None);
            }
        }
        defaults
    }
}

#[cfg(test)]
mod name_tests {
    use super::*;

    #[test]
    fn a_written_weight_takes_a_name_no_arm_or_weight_has() {
        let spec = DesignSpec {
            arms: vec![
                ArmSpec {
                    name: "lift".to_string(),
                    ..ArmSpec::default()
                },
                ArmSpec {
                    name: "lift_tip-2".to_string(),
                    ..ArmSpec::default()
                },
            ],
            weights: vec![
                WeightSpec {
                    name: Some("lift-tip".to_string()),
                    ..WeightSpec::default()
                },
                WeightSpec::default(),
            ],
            ..DesignSpec::default()
        };
        // `lift-tip` is a weight's, `lift-tip-2` an arm's once `-` is `_`.
        assert_eq!(free_name(&spec, "lift-tip"), "lift-tip-3");
        // The unnamed second weight is `weight2`.
        assert_eq!(free_name(&spec, "weight2"), "weight2-2");
        assert_eq!(free_name(&spec, "dingle-tip"), "dingle-tip");
    }
}
