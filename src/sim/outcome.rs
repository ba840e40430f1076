//! What "comes back" means — one definition for the summary, the terminal UI, the figures and
//! the searches.
//!
//! A flight **comes back** when it reaches the minimum range (default 10 m) and then comes
//! within half its range of the thrower ([`RETURN_SHARE_OF_RANGE`]): it is **caught** when its
//! closest horizontal pass through the catch band (0.5–2.5 m up) after its range point is that
//! near, and otherwise **lands** when it comes down that near. One that reaches the minimum range
//! but is caught or comes down farther out **does not come back** (it came down near its
//! farthest point, or only began to turn home): catchable far out, or down far out. One whose
//! range stays below the minimum **fell short**: it never counts as a return, however near it
//! comes down (a dud dropped at one's feet is not a catch). One that stops in the air (time
//! limit, spin or speed too low) without a pass through the band is **not down**.
//!
//! Why half the range: the competition field (USBA, IFBA) asks a throw to pass the 20 m circle
//! and scores where it comes back inside the 10 m circle, half of that; and a boomerang within
//! half its range of the thrower is at least as far from its farthest point as from the thrower,
//! so it has come at least halfway home. The events do not use this definition: each scores
//! what its rules score ([`crate::study::events`]; a catch in the Aussie Round counts wherever it is
//! made).

use serde::Serialize;

use super::sample::Sample;

/// The default minimum range of a return (m).
pub const DEFAULT_MIN_RANGE_M: f64 = 10.0;

/// A flight comes back when it is caught, or comes down, within this share of its range from
/// the thrower (see the module docs for why).
pub const RETURN_SHARE_OF_RANGE: f64 = 0.5;

/// A pass near the thrower: the closest after the range point, in the catch band (the catch) or
/// at any height.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Catch {
    /// Horizontal distance from the thrower (m).
    pub distance_m: f64,
    /// When (s).
    pub t_s: f64,
    /// Where (m).
    pub position_m: [f64; 3],
}

/// Whether and how near a flight came back.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Return {
    /// It passed through the catch band after the range point within half its range of the
    /// thrower; closest pass.
    Caught {
        /// Horizontal distance from the thrower at the closest pass (m).
        distance_m: f64,
        /// When (s).
        t_s: f64,
    },
    /// It came down within half its range of the thrower without passing through the catch band
    /// that near after the range point.
    Landed {
        /// Horizontal distance from the thrower where it came down (m).
        distance_m: f64,
    },
    /// It passed the minimum range but was neither caught nor down within half its range of the
    /// thrower: it does not come back.
    NotBack {
        /// Horizontal distance from the thrower of its closest pass through the catch band when
        /// it is `catchable`, else of where it came down (m).
        distance_m: f64,
        /// Its range (m).
        range_m: f64,
        /// Whether it passed through the catch band after the range point (far out).
        catchable: bool,
    },
    /// Its range stayed below the minimum range: not a return.
    FellShort {
        /// Its range (m).
        range_m: f64,
        /// The minimum it needed (m).
        min_range_m: f64,
    },
    /// It stopped in the air without a catch (time limit, spin or speed too low).
    NotDown {
        /// Horizontal distance from the thrower when it stopped (m).
        distance_m: f64,
        /// Height when it stopped (m).
        height_m: f64,
    },
}

impl Return {
    /// The return of a flight with range `range_m`, its catch and its landing distance, and
    /// `last` its final sample.
    pub(crate) fn new(
        range_m: f64,
        min_range_m: f64,
        catch: Option<&Catch>,
        landing_distance_m: Option<f64>,
        last: &Sample,
    ) -> Return {
        if range_m < min_range_m {
            return Return::FellShort {
                range_m,
                min_range_m,
            };
        }
        let back = |d: f64| d <= RETURN_SHARE_OF_RANGE * range_m;
        match (catch, landing_distance_m) {
            (Some(c), _) if back(c.distance_m) => Return::Caught {
                distance_m: c.distance_m,
                t_s: c.t_s,
            },
            (_, Some(d)) if back(d) => Return::Landed { distance_m: d },
            (Some(c), _) => Return::NotBack {
                distance_m: c.distance_m,
                range_m,
                catchable: true,
            },
            (None, Some(d)) => Return::NotBack {
                distance_m: d,
                range_m,
                catchable: false,
            },
            (None, None) => Return::NotDown {
                distance_m: last.distance_m(),
                height_m: last.height_m(),
            },
        }
    }

    /// How far from the thrower it came back (m): the catch or the landing distance. `None` when
    /// it did not come back, fell short or did not come down: those are not returns.
    pub fn distance_m(&self) -> Option<f64> {
        match *self {
            Return::Caught { distance_m, .. } | Return::Landed { distance_m } => Some(distance_m),
            Return::NotBack { .. } | Return::FellShort { .. } | Return::NotDown { .. } => None,
        }
    }

    /// Whether it came back: caught or landed within half its range of the thrower.
    pub fn comes_back(&self) -> bool {
        self.distance_m().is_some()
    }

    /// Whether it was caught within `d` m of the thrower.
    pub fn caught_within(&self, d: f64) -> bool {
        matches!(*self, Return::Caught { distance_m, .. } if distance_m <= d)
    }

    /// The kind in one word, as in JSON and CSV: `caught`, `landed`, `not_back`, `fell_short`,
    /// `not_down`.
    pub fn kind(&self) -> &'static str {
        match self {
            Return::Caught { .. } => "caught",
            Return::Landed { .. } => "landed",
            Return::NotBack { .. } => "not_back",
            Return::FellShort { .. } => "fell_short",
            Return::NotDown { .. } => "not_down",
        }
    }

    /// Whether `self` is a better return than `other`: a catch beats a landing, which beats not
    /// coming back, which beats not coming down, which beats falling short; within a kind, nearer
    /// (or, falling short, farther out) is better. A flight that did not come back never beats
    /// one that did.
    pub fn is_better_than(&self, other: &Return) -> bool {
        self.rank() < other.rank()
    }

    /// A sort key: (kind, distance), smaller is better.
    fn rank(&self) -> (u8, f64) {
        match *self {
            Return::Caught { distance_m, .. } => (0, distance_m),
            Return::Landed { distance_m } => (1, distance_m),
            Return::NotBack { distance_m, .. } => (2, distance_m),
            Return::NotDown { distance_m, .. } => (3, distance_m),
            Return::FellShort { range_m, .. } => (4, -range_m),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(x: f64, z: f64) -> Sample {
        Sample {
            t_s: 1.0,
            position_m: [x, 0.0, z],
            speed_m_s: 1.0,
            spin_hz: 10.0,
            stand_up_deg: 10.0,
            direction_deg: 0.0,
            elevation_deg: 0.0,
            incidence_deg: 0.0,
            inflow_m_s: 0.0,
        }
    }

    #[test]
    fn a_dud_at_the_feet_fell_short_and_never_beats_a_far_landing() {
        let catch = Catch {
            distance_m: 0.4,
            t_s: 0.14,
            position_m: [0.4, 0.0, 1.0],
        };
        let dud = Return::new(3.0, 10.0, Some(&catch), Some(0.4), &sample(0.4, 0.0));
        assert_eq!(
            dud,
            Return::FellShort {
                range_m: 3.0,
                min_range_m: 10.0
            }
        );
        assert_eq!(dud.distance_m(), None);
        let far = Return::new(18.0, 10.0, None, Some(8.0), &sample(8.0, 0.0));
        assert_eq!(far, Return::Landed { distance_m: 8.0 });
        assert!(far.is_better_than(&dud));
        assert!(!dud.is_better_than(&far));
    }

    #[test]
    fn a_catch_beats_a_nearer_landing_and_nearer_catches_win() {
        let c = |d: f64| Catch {
            distance_m: d,
            t_s: 5.0,
            position_m: [d, 0.0, 1.0],
        };
        let caught = Return::new(18.0, 10.0, Some(&c(3.0)), Some(1.0), &sample(1.0, 0.0));
        assert_eq!(caught.distance_m(), Some(3.0));
        let landed = Return::Landed { distance_m: 1.0 };
        assert!(caught.is_better_than(&landed));
        let nearer = Return::new(18.0, 10.0, Some(&c(1.0)), None, &sample(1.0, 3.0));
        assert!(nearer.is_better_than(&caught));
        assert!(!caught.is_better_than(&caught));
        let up = Return::new(18.0, 10.0, None, None, &sample(4.0, 3.0));
        assert_eq!(
            up,
            Return::NotDown {
                distance_m: 4.0,
                height_m: 3.0
            }
        );
        assert!(landed.is_better_than(&up));
    }

    /// Regression (issue 27): hex6 with the arm wake was "caught 18.5 m from the thrower" after
    /// a range of 19.2 m: down near its farthest point, it never came back.
    #[test]
    fn a_flight_caught_or_down_past_half_its_range_does_not_come_back() {
        let c = |d: f64| Catch {
            distance_m: d,
            t_s: 4.0,
            position_m: [d, 0.0, 0.5],
        };
        let far = Return::new(19.2, 10.0, Some(&c(18.5)), Some(18.4), &sample(18.4, 0.0));
        assert_eq!(
            far,
            Return::NotBack {
                distance_m: 18.5,
                range_m: 19.2,
                catchable: true
            }
        );
        assert_eq!(far.kind(), "not_back");
        assert!(
            !far.comes_back() && !matches!(far, Return::Caught { .. }) && !far.caught_within(20.0)
        );
        assert_eq!(far.distance_m(), None);
        // Caught far out but down within half the range: it came back, to the ground.
        let low = Return::new(19.2, 10.0, Some(&c(18.5)), Some(9.6), &sample(9.6, 0.0));
        assert_eq!(low, Return::Landed { distance_m: 9.6 });
        let down_far = Return::new(19.2, 10.0, None, Some(9.7), &sample(9.7, 0.0));
        assert_eq!(
            down_far,
            Return::NotBack {
                distance_m: 9.7,
                range_m: 19.2,
                catchable: false
            }
        );
        // Exactly half the range is back.
        let half = Return::new(19.2, 10.0, Some(&c(9.6)), Some(9.7), &sample(9.7, 0.0));
        assert!(half.caught_within(9.6));
        // Any return beats not coming back; not coming back beats staying up.
        assert!(low.is_better_than(&far) && half.is_better_than(&low));
        assert!(low.is_better_than(&down_far));
        let up = Return::new(19.2, 10.0, None, None, &sample(4.0, 3.0));
        assert!(far.is_better_than(&up) && down_far.is_better_than(&up));
    }
}
