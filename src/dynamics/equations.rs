//! What every model gives and every integrator takes: a state that can be advanced
//! ([`Integrable`]) and the equations of motion that give its derivative ([`Dynamics`]).

/// A state the integrators can advance: a point of the state space and its tangent (the
/// derivative), with `self + h·d` and RK4's weighted mean of four derivatives.
pub trait Integrable: Sized {
    /// The time derivative of the state.
    type Derivative;

    /// `self + h·d`, with whatever the state keeps within a step (Hess's ẑ stays a unit vector).
    fn advanced(&self, d: &Self::Derivative, h: f64) -> Self;

    /// RK4's `(k1 + 2 k2 + 2 k3 + k4) / 6`, component by component.
    fn rk4_mean(k: [&Self::Derivative; 4]) -> Self::Derivative;
}

/// Equations of motion: the derivative of a state (nyx's `Dynamics::eom`).
pub trait Dynamics {
    /// The state these equations advance.
    type State: Integrable;

    /// d(state)/dt at `state`.
    fn derivative(&self, state: &Self::State) -> <Self::State as Integrable>::Derivative;
}
