//! A design written back as a design file, keeping what the maker wrote: a design read from a
//! file with plan-form arms is written as that file (its plan form, hub, material, measured mass,
//! weights and defaults), with the shape values set since and the tuning applied since folded
//! in; any other design is written element by element ([`Design::to_toml`]). The library returns
//! the text; the caller writes it.

use super::blueprint::DesignOrigin;
use super::file::{ArmSpec, DesignSpec, ElementProps, ElementSpec, free_name, limits};
use super::starter::{PlanWords, plan_description};
use super::tuning::ArmTuning;
use super::validated::Design;
use super::weights::WeightSpec;
use crate::input::Source;
use crate::throw::{Throw, ThrowSpec};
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

/// The first line of a file this writer wrote, after the design's name.
const WRITTEN: &str =
    ": written by boomsim (the plan form as read, with the shape and tuning set since).";

impl Design {
    /// The design as a design file's text, keeping its plan form (see the module docs). The
    /// name, description and sample throw are this design's; a description that began with the
    /// words `design new` makes from the values ([`plan_description`]) begins with those words
    /// for the values now. Tuning is folded into the file as a
    /// maker would write it: twist, dihedral and tape drag into the arm's values (into each
    /// element's for an arm of elements), a weight taped on at a tip as a `[[weight]]` at the
    /// centre of the arm's tip strip. The comments of the file it was read from are kept, each
    /// above the table or value it was above (`keep_comments`). Reading the text back gives
    /// this design: the same elements bit for bit when nothing was tuned, and to rounding (the
    /// sum of two angles converted once rather than twice) when it was; and writing that back
    /// gives the same text.
    pub fn to_design_file(&self) -> String {
        let Some(origin) = self
            .origin
            .as_deref()
            .filter(|o| o.spec.arms.iter().any(|a| a.plan.is_some()))
        else {
            let body = self.to_toml();
            return match self.origin.as_deref() {
                Some(origin) => keep_comments(&origin.text, &body),
                None => body,
            };
        };
        let mut spec = origin.spec.clone();
        spec.name = self.name.clone();
        spec.description = rebuilt_description(origin, &self.description);
        spec.hand = (!self.hand.is_right()).then_some(self.hand);
        spec.throw = self.throw.as_ref().map(|t| self.throw_spec(t));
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
            let name = free_name(&spec, &format!("{}-tip", self.arms[ai].name));
            spec.weights.push(WeightSpec {
                name: Some(name),
                mass_g: *grams,
                x_cm: Some(m_to_cm(at[0])),
                y_cm: Some(m_to_cm(at[1])),
                ..WeightSpec::default()
            });
        }
        let body = toml::to_string(&spec).expect("a design file always serializes");
        let kept = keep_comments(&origin.text, &body);
        format!("# {}{WRITTEN}\n{kept}", spec.name)
    }
}

/// `description` with the words `design new` makes from the values of the file as read
/// replaced by the words for the values now (`origin`'s shape values set since), when the file's
/// description began with them; otherwise `description` as it is.
fn rebuilt_description(origin: &DesignOrigin, description: &str) -> String {
    let source = Source {
        name: &origin.file,
        text: &origin.text,
    };
    let (Ok(read), Some(now)) = (DesignSpec::parse(source), PlanWords::of(&origin.spec)) else {
        return description.to_string();
    };
    let Some(before) = PlanWords::of(&read).map(|w| plan_description(&w)) else {
        return description.to_string();
    };
    match description.strip_prefix(&before) {
        Some(rest) if read.description.starts_with(&before) => {
            format!("{}{rest}", plan_description(&now))
        }
        _ => description.to_string(),
    }
}

/// Where a line of a TOML file sits: its table (with the count of that header so far, so that
/// each `[[arm]]` and its `[arm.plan]` are told apart) and its key; `None` for a line that is
/// neither a header nor a key (a comment, a blank line, the rest of a value over several lines).
fn anchor(line: &str, table: &mut String, seen: &mut Vec<(String, usize)>) -> Option<String> {
    let code = code_part(line).0.trim();
    if code.starts_with('[') {
        let header = code.to_string();
        let n = match seen.iter_mut().find(|(h, _)| *h == header) {
            Some((_, n)) => {
                *n += 1;
                *n
            }
            None => {
                seen.push((header.clone(), 0));
                0
            }
        };
        *table = format!("{header}#{n}");
        return Some(table.clone());
    }
    let (key, _) = code.split_once('=')?;
    let key = key.trim();
    let bare = !key.is_empty()
        && key
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | '"'));
    bare.then(|| format!("{table}/{key}"))
}

/// A line split at its comment: the code, and the comment with the spaces before it (`""` when
/// there is none). A `#` inside a string is not a comment.
fn code_part(line: &str) -> (&str, &str) {
    let mut quote: Option<char> = None;
    let mut escaped = false;
    for (i, c) in line.char_indices() {
        match quote {
            Some('"') if escaped => escaped = false,
            Some('"') if c == '\\' => escaped = true,
            Some(q) if c == q => quote = None,
            Some(_) => {}
            None if c == '"' || c == '\'' => quote = Some(c),
            None if c == '#' => {
                let code = line[..i].trim_end();
                return (code, &line[code.len()..]);
            }
            None => {}
        }
    }
    (line, "")
}

/// `body` (a design file as serialized, without comments) with the comments of `read` (the file
/// it was read from): each block of comment lines above the header or key it was above, each
/// comment after a value after the same value, and comments above something `body` no longer has
/// above the next thing it has (at the end, those after the last). The first line this writer
/// wrote into `read` is left out (the caller writes it again). Writing `body` back with the
/// comments of its own output gives that output again.
pub(crate) fn keep_comments(read: &str, body: &str) -> String {
    let has: std::collections::BTreeSet<String> = {
        let (mut table, mut seen) = (String::new(), Vec::new());
        body.lines()
            .filter_map(|l| anchor(l, &mut table, &mut seen))
            .collect()
    };
    let mut above: Vec<(String, Vec<&str>)> = Vec::new();
    let mut after: Vec<(String, &str)> = Vec::new();
    let mut block: Vec<&str> = Vec::new();
    let (mut table, mut seen) = (String::new(), Vec::new());
    for line in read.lines() {
        let trimmed = line.trim();
        if trimmed.starts_with('#') {
            if !(trimmed.starts_with("# ") && trimmed.ends_with(WRITTEN) && block.is_empty()) {
                block.push(line);
            }
            continue;
        }
        if trimmed.is_empty() {
            if !block.is_empty() {
                block.push(line);
            }
            continue;
        }
        let Some(at) = anchor(line, &mut table, &mut seen).filter(|a| has.contains(a)) else {
            continue;
        };
        let comment = code_part(line).1;
        if !comment.is_empty() {
            after.push((at.clone(), comment));
        }
        while block.last().is_some_and(|l| l.trim().is_empty()) {
            block.pop();
        }
        if !block.is_empty() {
            above.push((at, std::mem::take(&mut block)));
        }
    }
    while block.last().is_some_and(|l| l.trim().is_empty()) {
        block.pop();
    }
    let mut out = String::with_capacity(body.len() + read.len());
    let (mut table, mut seen) = (String::new(), Vec::new());
    for line in body.lines() {
        let at = anchor(line, &mut table, &mut seen);
        if let Some(at) = &at {
            for (_, lines) in above.iter().filter(|(a, _)| a == at) {
                for l in lines {
                    out.push_str(l);
                    out.push('\n');
                }
            }
        }
        out.push_str(line);
        if let Some(at) = &at
            && let Some((_, comment)) = after.iter().find(|(a, _)| a == at)
        {
            out.push_str(comment);
        }
        out.push('\n');
    }
    if !block.is_empty() {
        out.push('\n');
        for l in block {
            out.push_str(l);
            out.push('\n');
        }
    }
    out
}

impl Design {
    /// The design as a file: every element written out in file units, values shared by all
    /// elements moved to `[defaults]`. Reading it back gives this design again (to rounding).
    pub fn to_spec(&self) -> DesignSpec {
        use crate::units::{kg_to_g, m_to_cm, m2_to_cm2, rad_to_deg};
        // Twelve significant digits: exact for anything a maker types, free of conversion noise.
        let tidy = |v: f64| format!("{v:.11e}").parse::<f64>().unwrap_or(v);
        let some = |v: f64| Some(tidy(v));
        let mut props: Vec<ElementProps> = self
            .elements
            .iter()
            .map(|e| {
                let outline = e.span_m * e.chord_m;
                ElementProps {
                    span_cm: some(m_to_cm(e.span_m)),
                    chord_cm: some(m_to_cm(e.chord_m)),
                    // Written only where it is not span × chord.
                    area_cm2: ((e.area_m2 - outline).abs() > 1e-9 * outline)
                        .then(|| tidy(m2_to_cm2(e.area_m2))),
                    mass_g: some(kg_to_g(e.mass_kg)),
                    alpha_s_forward_deg: some(rad_to_deg(e.section.alpha_s_forward_rad)),
                    alpha_s_backward_deg: some(rad_to_deg(e.section.alpha_s_backward_rad)),
                    stall_deg: some(rad_to_deg(e.section.stall_rad)),
                    drag_chordwise: some(e.section.drag_chordwise),
                    drag_spanwise: some(e.section.drag_spanwise),
                    spanwise_lift: some(e.section.spanwise_lift),
                    dihedral_deg: some(rad_to_deg(e.dihedral_rad)),
                    twist_deg: some(rad_to_deg(e.twist_rad)),
                    aero_centre: some(e.aero_centre),
                    ..ElementProps::default()
                }
            })
            .collect();
        // Shared by every element → [defaults]; shared within an arm → the arm.
        let defaults = ElementProps::factor_common(&mut props);
        let mut arms: Vec<ArmSpec> = Vec::with_capacity(self.arms.len());
        for (ai, arm) in self.arms.iter().enumerate() {
            let members: Vec<usize> = (0..self.elements.len())
                .filter(|&i| self.elements[i].arm == ai)
                .collect();
            let mut arm_props: Vec<ElementProps> =
                members.iter().map(|&i| props[i].clone()).collect();
            let mut spec = ArmSpec {
                name: arm.name.clone(),
                ..ArmSpec::default()
            };
            spec.set_props(&ElementProps::factor_common(&mut arm_props));
            for (&i, p) in members.iter().zip(&arm_props) {
                let e = &self.elements[i];
                let mut el = ElementSpec {
                    x_cm: tidy(m_to_cm(e.position_m[0])),
                    y_cm: tidy(m_to_cm(e.position_m[1])),
                    span_dir_deg: tidy(rad_to_deg(e.span_dir[1].atan2(e.span_dir[0]))),
                    ..ElementSpec::default()
                };
                el.set_props(p);
                spec.elements.push(el);
            }
            arms.push(spec);
        }
        DesignSpec {
            name: self.name.clone(),
            description: self.description.clone(),
            defaults,
            hand: (!self.hand.is_right()).then_some(self.hand),
            throw: self.throw.as_ref().map(|t| self.throw_spec(t)),
            arms,
            weights: self
                .weights
                .iter()
                .map(|w| WeightSpec {
                    name: Some(w.name.clone()),
                    mass_g: tidy(kg_to_g(w.mass_kg)),
                    x_cm: some(m_to_cm(w.position_m[0])),
                    y_cm: some(m_to_cm(w.position_m[1])),
                    ..WeightSpec::default()
                })
                .collect(),
            ..DesignSpec::default()
        }
    }

    /// The file form of the design's throw `t`: its hand is the design's (written once, at the
    /// top), so the table leaves it out.
    pub fn throw_spec(&self, t: &Throw) -> ThrowSpec {
        let mut spec = ThrowSpec::from_throw(t);
        if t.hand == self.hand {
            spec.hand = None;
        }
        spec
    }

    /// The design as TOML text (see [`Design::to_spec`]).
    pub fn to_toml(&self) -> String {
        toml::to_string(&self.to_spec()).expect("a design always serializes")
    }
}
