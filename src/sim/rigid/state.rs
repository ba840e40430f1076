//! The states the rigid loop flies, the body's alone or with the arm wake's ν, and what the
//! loop asks of them.

use super::model::initial_state;
use super::tolerance::{INFLOW_TOLERANCE, TOLERANCE, error_ratio};
use crate::dynamics::Integrable;
use crate::dynamics::rigid::{RigidState, WakeState};
use crate::throw::Throw;

/// A state the rigid loop flies: the body's, with the arm wake's ν ([`WakeState`]) or without
/// ([`RigidState`], ν = 0).
pub trait RigidFlightState: Integrable<Derivative: Copy> + Copy {
    /// The rigid body's state.
    fn body(&self) -> &RigidState;
    /// The state with q renormalized (after each step).
    fn renormalized(&self) -> Self;
    /// ν (m/s).
    fn inflow_m_s(&self) -> f64;
    /// The state at release.
    fn at_release(throw: &Throw) -> Self;
    /// The adaptive step's error ratio of a step from `self` to `end`, whose embedded
    /// lower-order end is `embedded`: the largest over the components of
    /// |end − embedded| / (tolerance × (1 + size)); at most 1 accepts the step
    /// ([`TOLERANCE`] for the body, [`INFLOW_TOLERANCE`] for ν).
    fn error_ratio(&self, end: &Self, embedded: &Self) -> f64;
}

/// A rigid state's thirteen components: X, V, q and Ω.
fn components(s: &RigidState) -> [f64; 13] {
    let (x, v, q, w) = (
        s.position,
        s.velocity,
        s.orientation.coords,
        s.angular_velocity,
    );
    [
        x.x, x.y, x.z, v.x, v.y, v.z, q.x, q.y, q.z, q.w, w.x, w.y, w.z,
    ]
}

impl RigidFlightState for RigidState {
    fn body(&self) -> &RigidState {
        self
    }
    fn renormalized(&self) -> RigidState {
        RigidState::renormalized(self)
    }
    fn inflow_m_s(&self) -> f64 {
        0.0
    }
    fn at_release(throw: &Throw) -> RigidState {
        initial_state(throw)
    }
    #[inline]
    fn error_ratio(&self, end: &RigidState, embedded: &RigidState) -> f64 {
        error_ratio(
            TOLERANCE,
            components(self),
            components(end),
            components(embedded),
        )
    }
}

impl RigidFlightState for WakeState {
    fn body(&self) -> &RigidState {
        &self.body
    }
    fn renormalized(&self) -> WakeState {
        WakeState {
            body: self.body.renormalized(),
            inflow_m_s: self.inflow_m_s,
        }
    }
    fn inflow_m_s(&self) -> f64 {
        self.inflow_m_s
    }
    /// ν(0) = 0.
    fn at_release(throw: &Throw) -> WakeState {
        WakeState {
            body: initial_state(throw),
            inflow_m_s: 0.0,
        }
    }
    #[inline]
    fn error_ratio(&self, end: &WakeState, embedded: &WakeState) -> f64 {
        self.body
            .error_ratio(&end.body, &embedded.body)
            .max(error_ratio(
                INFLOW_TOLERANCE,
                [self.inflow_m_s],
                [end.inflow_m_s],
                [embedded.inflow_m_s],
            ))
    }
}
