//! The plan as polygons with each edge's kind (leading, trailing, other), as the cutting plan
//! draws it.

use super::error::SolidError;
use crate::design::element::Arm;

/// Which way an outline's edge faces in the spin.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeKind {
    /// The leading edge: rounded.
    Leading,
    /// The trailing edge: bevelled.
    Trailing,
    /// Not an arm's leading or trailing edge (the hub's outline, an arm's root): where it is on
    /// the outside, it carries the kind of the nearest arm edge that is.
    Other,
}

/// One polygon of the plan with each edge's kind (edge i runs from point i to point i + 1).
#[derive(Debug, Clone, PartialEq)]
pub struct PlanShape {
    /// The polygon (m), either winding.
    pub outline_m: Vec<[f64; 2]>,
    /// The kind of each edge.
    pub kinds: Vec<EdgeKind>,
}

/// The polygons whose union is the plan: each arm's outline (its leading edge, from root to tip
/// and round the leading half of a rounded tip, then the trailing edge back to the root) and the
/// hub (the hull of the arms' root corners and the plan origin), as the cutting plan draws them.
pub fn plan_shapes(arms: &[Arm]) -> Result<Vec<PlanShape>, SolidError> {
    let mut shapes = Vec::with_capacity(arms.len() + 1);
    let mut hub = vec![[0.0, 0.0]];
    for arm in arms {
        let Some(plan) = &arm.plan else {
            return Err(SolidError::NotPlanForm {
                arm: arm.name.clone(),
            });
        };
        let n = plan.outline_m.len();
        let leading = plan.leading_edge_m.len();
        let kinds = (0..n)
            .map(|i| match i {
                _ if i + 1 == n => EdgeKind::Other,
                _ if i + 1 < leading => EdgeKind::Leading,
                _ => EdgeKind::Trailing,
            })
            .collect();
        shapes.push(PlanShape {
            outline_m: plan.outline_m.clone(),
            kinds,
        });
        hub.push(plan.outline_m[0]);
        hub.push(plan.outline_m[n - 1]);
    }
    let hull = crate::design::plan_form::convex_hull(&hub);
    if hull.len() > 2 {
        shapes.push(PlanShape {
            kinds: vec![EdgeKind::Other; hull.len()],
            outline_m: hull,
        });
    }
    Ok(shapes)
}
