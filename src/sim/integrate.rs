//! Integrators, apart from the equations of motion (as nyx keeps propagators apart from dynamics):
//! each advances any [`Integrable`] state by one step, given a function that returns its derivative
//! ([`Dynamics::derivative`], or a closure).

use crate::dynamics::{Dynamics, Integrable};

/// One classic fourth-order Runge–Kutta step, the derivative evaluated at every stage:
/// `k1 = f(s)`, `k2 = f(s + h/2 k1)`, `k3 = f(s + h/2 k2)`, `k4 = f(s + h k3)`, then
/// `s + h (k1 + 2 k2 + 2 k3 + k4)/6`.
pub fn rk4_step<S: Integrable>(s: &S, h: f64, mut f: impl FnMut(&S) -> S::Derivative) -> S {
    let k1 = f(s);
    let k2 = f(&s.advanced(&k1, h / 2.0));
    let k3 = f(&s.advanced(&k2, h / 2.0));
    let k4 = f(&s.advanced(&k3, h));
    s.advanced(&S::rk4_mean([&k1, &k2, &k3, &k4]), h)
}

/// [`rk4_step`] with the equations of motion `dynamics`.
pub fn rk4_step_of<D: Dynamics>(dynamics: &D, s: &D::State, h: f64) -> D::State {
    rk4_step(s, h, |s| dynamics.derivative(s))
}
