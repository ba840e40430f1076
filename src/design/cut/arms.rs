//! The checks across a plan-form design's arms: that no two arms' strips lie on each other, and
//! that the arms are one piece.

use crate::design::element::{Arm, FoilElement};
use crate::design::plan_checks;
use crate::design::plan_form;
use crate::input::{FieldPath, InputError, Source};
use crate::units::m_to_cm;

/// Refuses a plan-form design whose arms overlap: a strip of one arm overlapping a strip of
/// another (by more than 0.01 mm), or a strip of a plan-form arm overlapping a strip of the same
/// arm that is not its neighbour (the arm doubles back on itself).
///
/// The pairs are found by a sweep along x over the strips' bounding boxes
/// ([`plan_checks::first_pair_meeting`]), so a design of many strips spread over the plan is
/// checked in about linear time, not by trying every pair.
pub(super) fn check_arms_apart(
    source: Source<'_>,
    root: &FieldPath,
    arms: &[Arm],
    elements: &[FoilElement],
) -> Result<(), InputError> {
    let rects: Vec<[[f64; 2]; 4]> = elements
        .iter()
        .map(|e| plan_form::rectangle(e.position_m, e.span_dir, e.span_m, e.chord_m))
        .collect();
    // Each strip's index within its arm, to tell neighbours.
    let mut within = Vec::with_capacity(elements.len());
    let mut count = vec![0usize; arms.len()];
    for e in elements {
        within.push(count[e.arm]);
        count[e.arm] += 1;
    }
    let boxes: Vec<[f64; 4]> = rects.iter().map(|r| plan_checks::bounding_box(r)).collect();
    // The first pair in the file's order is the one reported, as when every pair was tried.
    let first = plan_checks::first_pair_meeting(&boxes, |a, b| {
        let (ea, eb) = (&elements[a], &elements[b]);
        let clash = if ea.arm != eb.arm {
            true
        } else {
            arms[ea.arm].plan.is_some() && within[b] - within[a] > 1
        };
        clash && plan_form::convex_overlap(&rects[a], &rects[b], 1e-5)
    });
    let Some((a, b)) = first else {
        return Ok(());
    };
    let (ai, bi) = (elements[a].arm, elements[b].arm);
    let (na, nb) = (&arms[ai].name, &arms[bi].name);
    if ai == bi {
        return Err(source.invalid(
            &root.key("arm").index(ai).key("plan"),
            format!(
                "arm `{na}` overlaps itself: its strips {} and {} lie on each other, so their \
                 area and mass would count twice; the centreline doubles back or bends too \
                 sharply for the chord",
                within[a] + 1,
                within[b] + 1
            ),
        ));
    }
    // Where they overlap: near the hub when one of them is its arm's first strip.
    let at = |e: &FoilElement| e.position_m;
    let (pa, pb) = (at(&elements[a]), at(&elements[b]));
    let mid = [
        m_to_cm(0.5 * (pa[0] + pb[0])),
        m_to_cm(0.5 * (pa[1] + pb[1])),
    ];
    let what = if within[a] == 0 || within[b] == 0 {
        "overlap at the hub: their strips cross; start the strips farther out (strips_start_cm) \
         or open the angle between the arms"
            .to_string()
    } else {
        format!(
            "overlap away from the hub, at about ({:.1}, {:.1}) cm in the plan: strip {} of `{na}` \
             lies on strip {} of `{nb}` (the arms cross or lie side by side); move or turn one arm \
             so that they do not overlap",
            mid[0],
            mid[1],
            within[a] + 1,
            within[b] + 1
        )
    };
    Err(source.invalid(
        &root.key("arm").index(bi),
        format!("arms `{na}` and `{nb}` {what}"),
    ))
}

/// Refuses a plan-form design whose arms are not one piece: every arm's outline (a hand-written
/// arm's, the hull of its elements) must touch or overlap another's, so that the arms are joined
/// through one another to the first. Arms that only lie near each other would fly as one rigid
/// body with nothing holding them together. Straight arms all start at the plan origin, so their
/// root edges meet there; a centreline arm must start where another arm's outline is.
pub(super) fn check_arms_joined(
    source: Source<'_>,
    root: &FieldPath,
    arms: &[Arm],
    elements: &[FoilElement],
) -> Result<(), InputError> {
    let shapes: Vec<Vec<[f64; 2]>> = arms
        .iter()
        .enumerate()
        .map(|(ai, arm)| match &arm.plan {
            Some(plan) => plan.outline_m.clone(),
            None => {
                let corners: Vec<[f64; 2]> = elements
                    .iter()
                    .filter(|e| e.arm == ai)
                    .flat_map(|e| {
                        plan_form::rectangle(e.position_m, e.span_dir, e.span_m, e.chord_m)
                    })
                    .collect();
                plan_form::convex_hull(&corners)
            }
        })
        .collect();
    let Some(bi) = plan_checks::first_detached(&shapes) else {
        return Ok(());
    };
    let arm = &arms[bi];
    let root_cm = arm
        .plan
        .as_ref()
        .map(|p| p.centreline_m[0])
        .unwrap_or(shapes[bi][0]);
    Err(source.invalid(
        &root.key("arm").index(bi),
        format!(
            "arm `{}` is not joined to arm `{}`: its outline (from its root at ({}, {}) cm) \
             neither touches nor overlaps the other arms', so the boomerang would be two pieces; \
             start the arm where another arm's outline is (straight arms start at the hub, (0, 0))",
            arm.name,
            arms[0].name,
            crate::units::fmt_num(m_to_cm(root_cm[0])),
            crate::units::fmt_num(m_to_cm(root_cm[1]))
        ),
    ))
}
