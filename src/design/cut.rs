//! Cutting a blueprint into a design: a design file's values checked and converted to SI, the
//! plan-form arms cut into strips, the cascade of element properties resolved, the weights
//! placed, and the mass properties checked, reporting the file, line, field, value and allowed
//! range of any problem.

use std::sync::Arc;

use super::blueprint::DesignOrigin;
use super::builtin;
use super::element::{ALL_ARMS, Arm, FoilElement, Section};
use super::file::{DesignSpec, ElementProps, ElementSpec, column_spelling, limits};
use super::mass::MassProperties;
use super::material::{self, Material};
use super::plan_form;
use super::validated::Design;
use super::weights::{Body, MassSources, PointMass};
use crate::input::{FieldPath, InputError, Limits, Source};
use crate::units::{cm_to_m, cm2_to_m2, deg_to_rad, g_to_kg};

mod arms;
mod solid_mass;

impl Design {
    /// Parses and validates a design file's text; `name` is the path or built-in name used in
    /// error messages.
    pub fn from_toml(name: &str, text: &str) -> Result<Design, InputError> {
        let source = Source { name, text };
        let spec = DesignSpec::parse(source)?;
        let mut design = checked(name, spec.to_design(source)?)?;
        design.origin = Some(Arc::new(DesignOrigin {
            file: name.to_string(),
            spec,
            text: text.into(),
            tunings: Vec::new(),
        }));
        Ok(design)
    }

    /// The built-in design of this name (see [`builtin::NAMES`]).
    pub fn builtin(name: &str) -> Option<Design> {
        let text = builtin::text(name)?;
        // The built-in designs are tested to load; a failure here is a build defect.
        Some(Design::from_toml(name, text).expect("built-in designs are valid"))
    }
}

/// `design` if its mass properties can fly, else the reason, as an error of file `name`.
pub(super) fn checked(name: &str, design: Design) -> Result<Design, InputError> {
    let mass = &design.boomerang().mass;
    let Some(reason) = mass.implausible() else {
        return Ok(design);
    };
    let (lo, hi) = MassProperties::MASS_KG;
    let weights_kg: f64 = design.weights.iter().map(|w| w.mass_kg).sum();
    let elements_kg = mass.mass_kg - weights_kg;
    // A total mass the weights carry out of range is the weights' fault, not the elements'.
    let weights_fault = !design.weights.is_empty()
        && !(lo..=hi).contains(&mass.mass_kg)
        && (lo..=hi).contains(&elements_kg);
    let (field, message) = if weights_fault {
        let g = crate::units::kg_to_g;
        let count = design.weights.len();
        let entries = if count == 1 {
            "entry adds"
        } else {
            "entries add"
        };
        let message = format!(
            "total mass M = {:.1} g is impossible: allowed {} g to {} g: the {count} [[weight]] {entries} {:.1} g to the elements' {:.1} g: lighten or remove weights",
            g(mass.mass_kg),
            g(lo),
            g(hi),
            g(weights_kg),
            g(elements_kg),
        );
        ("weight", message)
    } else {
        ("elements", reason)
    };
    Err(InputError::Invalid {
        source_name: name.to_string(),
        location: None,
        field: field.to_string(),
        message,
    })
}

/// Where each property of one element was set, so an error can point at the right line.
struct Cascade<'a> {
    defaults: &'a ElementProps,
    arm: (FieldPath, ElementProps),
    element: (FieldPath, ElementProps),
}

impl Cascade<'_> {
    /// The effective value of a property and the path where it was written.
    fn get(
        &self,
        field: &str,
        pick: impl Fn(&ElementProps) -> Option<f64>,
    ) -> Option<(f64, FieldPath)> {
        if let Some(v) = pick(&self.element.1) {
            return Some((v, self.element.0.key(field)));
        }
        if let Some(v) = pick(&self.arm.1) {
            return Some((v, self.arm.0.key(field)));
        }
        pick(self.defaults).map(|v| (v, FieldPath::default().key("defaults").key(field)))
    }
}

impl DesignSpec {
    /// Validates the design and converts it to SI, reporting the first problem found.
    pub fn to_design(&self, source: Source<'_>) -> Result<Design, InputError> {
        let root = FieldPath::default();
        if self.name.trim().is_empty() {
            return Err(source.invalid(&root.key("name"), "the design needs a name"));
        }
        check_printable(source, &root.key("name"), &self.name)?;
        check_printable(source, &root.key("description"), &self.description)?;
        let hand = self.hand.unwrap_or_default();
        let throw = match &self.throw {
            Some(t) => {
                // The [throw] table's hand is the design's unless it says otherwise, and it may
                // not: a left-handed boomerang is thrown left-handed.
                if let Some(h) = t.hand.filter(|&h| h != hand) {
                    return Err(source.invalid(
                        &root.key("throw").key("hand"),
                        format!(
                            "the design is {}-handed (`hand` above) and this throw {}-handed: \
                             give one hand (a left-handed boomerang is thrown left-handed)",
                            hand.name(),
                            h.name()
                        ),
                    ));
                }
                let mut throw = t.to_throw(source, &root.key("throw"))?;
                throw.hand = hand;
                Some(throw)
            }
            None => None,
        };
        if self.arms.is_empty() {
            return Err(source.invalid(
                &root.key("arm"),
                "the design has no arms: add at least one [[arm]] with elements",
            ));
        }
        let mut material = match &self.material {
            Some(m) => Some(m.to_material(source, &root.key("material"))?),
            None => None,
        };
        let plan_form = self.arms.iter().any(|a| a.plan.is_some());
        let elbow_deg = match self.hub.as_ref().and_then(|h| h.elbow_deg) {
            Some(e) => {
                let path = root.key("hub").key("elbow_deg");
                let e = plan_form::limits::ELBOW_DEG
                    .check("elbow_deg", "°", e)
                    .map_err(|err| source.out_of_range(&path, err))?;
                if self.arms.len() != 2 {
                    return Err(source.invalid(
                        &path,
                        format!(
                            "an elbow joins two arms; this design has {}: give each arm its direction_deg instead",
                            self.arms.len()
                        ),
                    ));
                }
                Some(e)
            }
            None => None,
        };
        if plan_form && self.arms.len() < 2 {
            return Err(source.invalid(
                &root.key("arm"),
                format!(
                    "a boomerang needs at least 2 arms; this one has {}",
                    self.arms.len()
                ),
            ));
        }
        let mut arms = Vec::with_capacity(self.arms.len());
        let mut elements = Vec::new();
        for (ai, arm) in self.arms.iter().enumerate() {
            let arm_path = root.key("arm").index(ai);
            check_owner_name(source, &arm_path.key("name"), "arm", &arm.name)?;
            let taken: Vec<(String, &str)> =
                arms.iter().map(|a: &Arm| (a.name.clone(), "arm")).collect();
            check_unique_name(source, &arm_path.key("name"), "arm", &arm.name, &taken)?;
            let (specs, plan, el_base) = match &arm.plan {
                Some(plan) => {
                    let plan_path = arm_path.key("plan");
                    if !arm.elements.is_empty() {
                        return Err(source.invalid(
                            &arm_path.key("elements"),
                            format!(
                                "arm `{}` has a plan and elements: give one or the other",
                                arm.name
                            ),
                        ));
                    }
                    for (key, set) in [
                        ("span_cm", arm.span_cm),
                        ("chord_cm", arm.chord_cm),
                        ("area_cm2", arm.area_cm2),
                    ] {
                        if set.is_some() {
                            return Err(source.invalid(
                                &arm_path.key(key),
                                format!(
                                    "arm `{}` is a plan form: its strips' {key} come from the plan; leave `{key}` out",
                                    arm.name
                                ),
                            ));
                        }
                    }
                    let hub_dir = elbow_deg.map(|e| plan_form::elbow_direction_deg(e, ai));
                    let cut = plan_form::cut(source, &plan_path, plan, hub_dir)?;
                    let strips = cut
                        .strips
                        .iter()
                        .map(|s| ElementSpec {
                            x_cm: s.x_cm,
                            y_cm: s.y_cm,
                            span_dir_deg: s.span_dir_deg,
                            span_cm: Some(s.span_cm),
                            chord_cm: Some(s.chord_cm),
                            ..ElementSpec::default()
                        })
                        .collect();
                    (strips, Some(cut.plan), plan_path)
                }
                None => {
                    if arm.elements.is_empty() {
                        return Err(source.invalid(
                            &arm_path.key("elements"),
                            format!("arm `{}` has no elements", arm.name),
                        ));
                    }
                    if elbow_deg.is_some() {
                        return Err(source.invalid(
                            &root.key("hub").key("elbow_deg"),
                            format!(
                                "the elbow sets plan-form arms' directions; arm `{}` is a list of elements",
                                arm.name
                            ),
                        ));
                    }
                    (arm.elements.clone(), None, arm_path.key("elements"))
                }
            };
            let is_plan = plan.is_some();
            arms.push(Arm {
                name: arm.name.clone(),
                plan,
            });
            for (ei, el) in specs.iter().enumerate() {
                let el_path = if is_plan {
                    el_base.clone()
                } else {
                    el_base.index(ei)
                };
                let cascade = Cascade {
                    defaults: &self.defaults,
                    arm: (arm_path.clone(), arm.props()),
                    element: (el_path.clone(), el.props()),
                };
                elements.push(resolve_element(
                    source,
                    ai,
                    &el_path,
                    el,
                    &cascade,
                    material.as_ref(),
                )?);
            }
        }
        if plan_form {
            arms::check_arms_apart(source, &root, &arms, &elements)?;
            arms::check_arms_joined(source, &root, &arms, &elements)?;
        }
        let solid = match &self.profile {
            Some(p) => {
                Some(self.solid_masses(source, p, &arms, &mut elements, material.as_mut())?)
            }
            None => None,
        };
        let mut sources = MassSources {
            material,
            solid,
            ..MassSources::default()
        };
        if let Some(measured) = self.mass_g {
            let path = root.key("mass_g");
            let measured = material::limits::MASS_G
                .check("mass_g", "g", measured)
                .map_err(|e| source.out_of_range(&path, e))?;
            let computed_g: f64 = elements.iter().map(|e| e.mass_kg).sum::<f64>() * 1e3;
            let factor = measured / computed_g;
            for e in &mut elements {
                e.mass_kg *= factor;
                if !(e.mass_kg > 0.0 && e.mass_kg <= g_to_kg(limits::MASS_G.max)) {
                    return Err(source.invalid(
                        &path,
                        format!(
                            "scaling the elements' {computed_g:.2} g to the measured {measured} g gives an element of {:.1} g: allowed {}",
                            e.mass_kg * 1e3,
                            limits::MASS_G.describe("g")
                        ),
                    ));
                }
            }
            sources.computed_g = Some(computed_g);
            sources.measured_g = Some(measured);
        }
        let body = body_shapes(&arms, &elements);
        let mut weights: Vec<PointMass> = Vec::with_capacity(self.weights.len());
        let mut taken: Vec<(String, &str)> = arms.iter().map(|a| (a.name.clone(), "arm")).collect();
        for (wi, w) in self.weights.iter().enumerate() {
            let path = root.key("weight").index(wi);
            let weight = w.to_point_mass(source, &path, wi, &body)?;
            let name_path = path.key("name");
            if let Some(name) = &w.name {
                check_owner_name(source, &name_path, "weight", name)?;
            }
            // An unnamed weight's automatic name (`weight2`) is taken as a given one is.
            if w.name.is_none()
                && let Some((other, what)) = taken
                    .iter()
                    .find(|(n, _)| column_spelling(n) == column_spelling(&weight.name))
            {
                return Err(source.invalid(
                    &path,
                    format!(
                        "this weight has no name, so it is called `{}`, as {what} `{other}` is: \
                         give this weight a name",
                        weight.name
                    ),
                ));
            }
            check_unique_name(source, &name_path, "weight", &weight.name, &taken)?;
            taken.push((weight.name.clone(), "weight"));
            weights.push(weight);
        }
        Ok(Design {
            name: self.name.clone(),
            description: self.description.clone(),
            arms,
            elements,
            throw,
            weights,
            mass_sources: sources,
            origin: None,
            hand,
        })
    }
}

/// The shapes whose union is the boomerang, for placing weights: each plan-form arm's outline
/// and the hub (the hull of the arms' root edges and the origin), and for hand-written arms the
/// convex hull of their elements.
fn body_shapes<'a>(arms: &'a [Arm], elements: &[FoilElement]) -> Body<'a> {
    let mut shapes = Vec::new();
    let mut hub = vec![[0.0, 0.0]];
    let mut corners = Vec::new();
    for (ai, arm) in arms.iter().enumerate() {
        match &arm.plan {
            Some(plan) => {
                shapes.push(plan.outline_m.clone());
                hub.push(plan.outline_m[0]);
                hub.push(plan.outline_m[plan.outline_m.len() - 1]);
            }
            None => {
                for e in elements.iter().filter(|e| e.arm == ai) {
                    corners.extend(plan_form::rectangle(
                        e.position_m,
                        e.span_dir,
                        e.span_m,
                        e.chord_m,
                    ));
                }
            }
        }
    }
    if hub.len() > 2 {
        shapes.push(plan_form::convex_hull(&hub));
    }
    if !corners.is_empty() {
        shapes.push(plan_form::convex_hull(&corners));
    }
    Body {
        arms: arms
            .iter()
            .map(|a| (a.name.as_str(), a.plan.as_ref()))
            .collect(),
        shapes,
    }
}

/// Refuses a name or description holding a character no name may hold (see
/// [`crate::input::unprintable_kind`]: control characters, bidi controls, line separators,
/// noncharacters).
fn check_printable(source: Source<'_>, path: &FieldPath, text: &str) -> Result<(), InputError> {
    match crate::input::first_unprintable(text) {
        None => Ok(()),
        Some(what) => Err(source.invalid(
            path,
            format!(
                "contains {what}: names and descriptions are printed on the terminal, so they \
                 may hold only printable characters"
            ),
        )),
    }
}

/// Refuses an arm's or a weight's name that cannot be typed before a value's name
/// (`NAME.twist=1` in `--tune`, `--x`, `--free`) or would not head CSV columns of its own:
/// empty, starting or ending with a space, `all` (every arm), or holding `.`, `,` or `=`.
fn check_owner_name(
    source: Source<'_>,
    path: &FieldPath,
    what: &str,
    name: &str,
) -> Result<(), InputError> {
    check_printable(source, path, name)?;
    let why = if name.trim().is_empty() {
        Some(format!("every {what} needs a name"))
    } else if name.trim() != name {
        Some(format!(
            "`{name}` starts or ends with a space, which `{}.…=` on the command line cannot \
             keep: leave the spaces out",
            name.trim()
        ))
    } else if name == ALL_ARMS {
        Some(format!(
            "`{name}` means every arm (`{name}.twist=1`): give the {what} another name"
        ))
    } else {
        name.chars().find(|c| matches!(c, '.' | ',' | '=')).map(|c| {
            format!(
                "`{name}` holds `{c}`, which separates a value's name (`{what}.twist=1`) or the \
                 CSV's columns: give the {what} a name without `.`, `,` or `=`"
            )
        })
    };
    match why {
        Some(why) => Err(source.invalid(path, why)),
        None => Ok(()),
    }
}

/// Refuses the `what` named `name` at `path` when an earlier arm or weight (`taken`: name and
/// what it is) has the same name, or one spelt alike in the columns.
fn check_unique_name(
    source: Source<'_>,
    path: &FieldPath,
    what: &str,
    name: &str,
    taken: &[(String, &str)],
) -> Result<(), InputError> {
    let Some((other, other_what)) = taken
        .iter()
        .find(|(n, _)| column_spelling(n) == column_spelling(name))
    else {
        return Ok(());
    };
    let message = if other == name && *other_what == what {
        format!("two {what}s are named `{name}`: {what} names must be unique")
    } else if other == name {
        format!(
            "{other_what} `{other}` has this name too: arms and weights are named alike in \
             `NAME.value` and the columns, so their names must be unique"
        )
    } else {
        format!(
            "`{name}` and {other_what} `{other}` are one name in the CSV and JSON columns \
             (`{}.…`): give names that differ in more than `-` and `_`",
            column_spelling(name)
        )
    };
    Err(source.invalid(path, message))
}

fn resolve_element(
    source: Source<'_>,
    arm: usize,
    path: &FieldPath,
    el: &ElementSpec,
    c: &Cascade<'_>,
    material: Option<&Material>,
) -> Result<FoilElement, InputError> {
    let check = |path: FieldPath, name: &str, unit: &str, lim: Limits, v: f64| {
        lim.check(name, unit, v)
            .map_err(|e| source.out_of_range(&path, e))
    };
    let required =
        |name: &str, unit: &str, lim: Limits, pick: fn(&ElementProps) -> Option<f64>| match c
            .get(name, pick)
        {
            Some((v, p)) => check(p, name, unit, lim, v),
            None => Err(source.invalid(
                &path.key(name),
                format!(
                    "no value for `{name}`: set it in [defaults], in the arm, or in the element"
                ),
            )),
        };
    let optional = |name: &str,
                    unit: &str,
                    lim: Limits,
                    default: f64,
                    pick: fn(&ElementProps) -> Option<f64>| {
        match c.get(name, pick) {
            Some((v, p)) => check(p, name, unit, lim, v),
            None => Ok(default),
        }
    };
    use limits::*;
    let x_cm = check(path.key("x_cm"), "x_cm", "cm", POSITION_CM, el.x_cm)?;
    let y_cm = check(path.key("y_cm"), "y_cm", "cm", POSITION_CM, el.y_cm)?;
    let dir_deg = check(
        path.key("span_dir_deg"),
        "span_dir_deg",
        "°",
        SPAN_DIR_DEG,
        el.span_dir_deg,
    )?;
    let span_cm = required("span_cm", "cm", SPAN_CM, |p| p.span_cm)?;
    let chord_cm = required("chord_cm", "cm", CHORD_CM, |p| p.chord_cm)?;
    let area_cm2 = optional("area_cm2", "cm²", AREA_CM2, span_cm * chord_cm, |p| {
        p.area_cm2
    })?;
    let mass_g = match c.get("mass_g", |p| p.mass_g) {
        Some((v, p)) => check(p, "mass_g", "g", MASS_G, v)?,
        None => {
            let missing = || {
                source.invalid(
                    &path.key("mass_g"),
                    "no mass: give `mass_g`, or `density_g_cm3` and `thickness_mm` (and `fill`), \
                     or a [material] table",
                )
            };
            let from_file = |name: &str, pick: fn(&ElementProps) -> Option<f64>, lim, unit| {
                c.get(name, pick)
                    .map(|(v, p)| check(p, name, unit, lim, v))
                    .transpose()
            };
            let density = from_file("density_g_cm3", |p| p.density_g_cm3, DENSITY_G_CM3, "g/cm³")?
                .or(material.map(|m| m.density_g_cm3))
                .ok_or_else(missing)?;
            let thickness = from_file("thickness_mm", |p| p.thickness_mm, THICKNESS_MM, "mm")?
                .or(material.map(|m| m.thickness_mm))
                .ok_or_else(missing)?;
            let fill = optional("fill", "", FILL, material.map_or(1.0, |m| m.fill), |p| {
                p.fill
            })?;
            density * span_cm * chord_cm * (thickness / 10.0) * fill
        }
    };
    let alpha_fwd = required("alpha_s_forward_deg", "°", ALPHA_S_DEG, |p| {
        p.alpha_s_forward_deg
    })?;
    let alpha_bwd = required("alpha_s_backward_deg", "°", ALPHA_S_DEG, |p| {
        p.alpha_s_backward_deg
    })?;
    let stall = required("stall_deg", "°", STALL_DEG, |p| p.stall_deg)?;
    let drag_c = required("drag_chordwise", "", DRAG, |p| p.drag_chordwise)?;
    let drag_s = required("drag_spanwise", "", DRAG, |p| p.drag_spanwise)?;
    let k = optional("spanwise_lift", "", SPANWISE_LIFT, 0.4, |p| p.spanwise_lift)?;
    let dihedral = optional("dihedral_deg", "°", DIHEDRAL_DEG, 0.0, |p| p.dihedral_deg)?;
    let twist = optional("twist_deg", "°", TWIST_DEG, 0.0, |p| p.twist_deg)?;
    let ac = optional("aero_centre", "", AERO_CENTRE, 0.25, |p| p.aero_centre)?;
    let dir = deg_to_rad(dir_deg);
    Ok(FoilElement {
        arm,
        position_m: [cm_to_m(x_cm), cm_to_m(y_cm)],
        span_dir: [dir.cos(), dir.sin()],
        span_m: cm_to_m(span_cm),
        chord_m: cm_to_m(chord_cm),
        area_m2: cm2_to_m2(area_cm2),
        mass_kg: g_to_kg(mass_g),
        section: Section {
            alpha_s_forward_rad: deg_to_rad(alpha_fwd),
            alpha_s_backward_rad: deg_to_rad(alpha_bwd),
            stall_rad: deg_to_rad(stall),
            drag_chordwise: drag_c,
            drag_spanwise: drag_s,
            spanwise_lift: k,
        },
        dihedral_rad: deg_to_rad(dihedral),
        twist_rad: deg_to_rad(twist),
        aero_centre: ac,
    })
}
