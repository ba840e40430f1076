//! The validated design: what a blueprint ([`DesignOrigin`]: the design file as read, with its
//! shape values set) is cut into ([`super::cut`]): arms, foil elements and weights in SI, in the
//! file's own plan coordinates, and the recommended throw. Tuning acts on it
//! (`tuned`); its mass properties and the aligned body come from it (`mass`).

use std::sync::Arc;

use super::blueprint::DesignOrigin;
use super::element::{Arm, FoilElement};
use super::weights::{MassSources, PointMass};
use crate::throw::{Hand, Throw};

/// A validated design: arms, foil elements and, if the maker gave one, a recommended throw.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// Short name, e.g. `classic2d`.
    pub name: String,
    /// One line about the design.
    pub description: String,
    /// The arms; elements refer to them by index.
    pub arms: Vec<Arm>,
    /// All foil elements, arm by arm.
    pub elements: Vec<FoilElement>,
    /// The recommended throw, if any.
    pub throw: Option<Throw>,
    /// Point masses added (or, negative, taken away), in the file's plan coordinates.
    pub weights: Vec<PointMass>,
    /// Where the elements' masses came from.
    pub mass_sources: MassSources,
    /// The design file it was read from, for its shape parameters and for writing it back with
    /// its plan form (`None` for a design made otherwise).
    pub origin: Option<Arc<DesignOrigin>>,
    /// The hand it is made for: a left-handed design is the mirror image of the right-handed
    /// one its arms, elements and weights describe ([`Hand`]). The body flown is
    /// always the right-handed one; the flight is mirrored from it.
    pub hand: Hand,
}

impl Design {
    /// The elements of arm `arm`.
    pub fn arm_elements(&self, arm: usize) -> impl Iterator<Item = &FoilElement> {
        self.elements.iter().filter(move |e| e.arm == arm)
    }

    /// The design made for `hand`, and its recommended throw thrown with it: the same numbers,
    /// mirrored for the left hand ([`Hand`]).
    pub fn with_hand(mut self, hand: Hand) -> Design {
        self.hand = hand;
        if let Some(t) = &mut self.throw {
            t.hand = hand;
        }
        self
    }
}
