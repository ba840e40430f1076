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

/// Dormand and Prince's stage weights a_ij, row by row (row 7 is the fifth-order solution's b).
const DP_A: [&[f64]; 6] = [
    &[1.0 / 5.0],
    &[3.0 / 40.0, 9.0 / 40.0],
    &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
    &[
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
    ],
    &[
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ],
    &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// The fifth-order solution minus the embedded fourth-order one, per stage: `y5 − y4 = h Σ e_j k_j`.
const DP_E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// Shampine's continuous extension of the pair (Hairer, Nørsett and Wanner's `dopri5`).
const DP_D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// `s + h Σ w_j k_j`, one stage at a time (the zero weights skipped).
#[inline]
fn combined<S: Integrable + Clone>(s: &S, h: f64, weights: &[f64], k: &[S::Derivative]) -> S {
    let mut out = s.clone();
    for (w, k) in weights.iter().zip(k) {
        if *w != 0.0 {
            out = out.advanced(k, h * w);
        }
    }
    out
}

/// One step of Dormand and Prince's embedded Runge–Kutta pair 5(4) (the pair of MATLAB's `ode45`
/// and scipy's `RK45`): the fifth-order solution, the difference the fourth-order one would make
/// (for error control) and the seven stages, which give the state anywhere in the step
/// ([`Dp54Step::at`], fourth order) and whose last is the derivative at the step's end (the next
/// step's first stage: six derivative evaluations a step).
#[derive(Debug, Clone)]
pub struct Dp54Step<S: Integrable> {
    /// The state at the step's start.
    pub start: S,
    /// The fifth-order state at its end.
    pub end: S,
    /// The embedded fourth-order state at its end: `end` minus this is the error estimate.
    pub embedded: S,
    /// The step (s).
    pub h: f64,
    /// The stages k1 … k7; k7 is the derivative at `end`.
    pub stages: [S::Derivative; 7],
}

impl<S> Dp54Step<S>
where
    S: Integrable + Clone,
    S::Derivative: Copy,
{
    /// Takes one step of `h` from `s`, whose derivative `k1` is known, with the derivative `f`.
    pub fn new(s: &S, k1: S::Derivative, h: f64, mut f: impl FnMut(&S) -> S::Derivative) -> Self {
        let mut stages = [k1; 7];
        // The last stage is the fifth-order solution itself (its weights are b): FSAL.
        let mut end = s.clone();
        for (i, a) in DP_A.iter().enumerate() {
            end = combined(s, h, a, &stages[..=i]);
            stages[i + 1] = f(&end);
        }
        let b = DP_A[DP_A.len() - 1];
        let mut embedded_weights = [0.0; 7];
        for (j, w) in embedded_weights.iter_mut().enumerate() {
            *w = b.get(j).copied().unwrap_or(0.0) - DP_E[j];
        }
        Dp54Step {
            start: s.clone(),
            embedded: combined(s, h, &embedded_weights, &stages),
            end,
            h,
            stages,
        }
    }

    /// The state at `θ h` into the step (0 ≤ θ ≤ 1), by the pair's continuous extension: fourth
    /// order, `start` at θ = 0 and `end` (up to rounding) at θ = 1.
    pub fn at(&self, theta: f64) -> S {
        let b = DP_A[DP_A.len() - 1];
        let t1 = 1.0 - theta;
        let hermite = theta * theta * (3.0 - 2.0 * theta);
        let mut weights = [0.0; 7];
        for (j, w) in weights.iter_mut().enumerate() {
            *w = hermite * b.get(j).copied().unwrap_or(0.0) + theta * theta * t1 * t1 * DP_D[j];
        }
        weights[0] += theta * t1 * t1;
        weights[6] -= theta * theta * t1;
        combined(&self.start, self.h, &weights, &self.stages)
    }
}

/// An embedded Runge–Kutta pair's step, as the adaptive loop uses it: the solution at the step's
/// end, the embedded lower-order one (their difference is the error estimate), the state anywhere
/// in the step, and the derivative at the end (the next step's first stage).
pub trait EmbeddedStep<S: Integrable>: Sized {
    /// Derivative evaluations a step, the first stage being the last step's last.
    const EVALUATIONS: usize;
    /// The embedded solution's order q: the step-size control's exponent is 1/(q + 1).
    const EMBEDDED_ORDER: u32;
    /// Takes one step of `h` from `s`, whose derivative `k1` is known, with the derivative `f`.
    fn take(s: &S, k1: S::Derivative, h: f64, f: impl FnMut(&S) -> S::Derivative) -> Self;
    /// The state at the step's start.
    fn start(&self) -> &S;
    /// The state at its end.
    fn end(&self) -> &S;
    /// The embedded lower-order state at its end.
    fn embedded(&self) -> &S;
    /// The state at `θ h` into the step (0 ≤ θ ≤ 1).
    fn at(&self, theta: f64) -> S;
    /// The derivative at the end.
    fn end_derivative(&self) -> S::Derivative;
}

impl<S> EmbeddedStep<S> for Dp54Step<S>
where
    S: Integrable + Clone,
    S::Derivative: Copy,
{
    const EVALUATIONS: usize = 6;
    const EMBEDDED_ORDER: u32 = 4;
    fn take(s: &S, k1: S::Derivative, h: f64, f: impl FnMut(&S) -> S::Derivative) -> Self {
        Dp54Step::new(s, k1, h, f)
    }
    fn start(&self) -> &S {
        &self.start
    }
    fn end(&self) -> &S {
        &self.end
    }
    fn embedded(&self) -> &S {
        &self.embedded
    }
    fn at(&self, theta: f64) -> S {
        Dp54Step::at(self, theta)
    }
    fn end_derivative(&self) -> S::Derivative {
        self.stages[6]
    }
}

/// Bogacki and Shampine's stage weights (row 4 is the third-order solution's b).
const BS_A: [&[f64]; 3] = [
    &[1.0 / 2.0],
    &[0.0, 3.0 / 4.0],
    &[2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0],
];
/// The embedded second-order solution's weights.
const BS_EMBEDDED: [f64; 4] = [7.0 / 24.0, 1.0 / 4.0, 1.0 / 3.0, 1.0 / 8.0];

/// One step of Bogacki and Shampine's embedded pair 3(2) (MATLAB's `ode23`, scipy's `RK23`):
/// the third-order solution, the embedded second-order one, and the four stages, whose last is
/// the derivative at the end (three derivative evaluations a step); the state within the step by
/// the cubic Hermite interpolant of the ends and their derivatives (third order).
#[derive(Debug, Clone)]
pub struct Bs32Step<S: Integrable> {
    /// The state at the step's start.
    pub start: S,
    /// The third-order state at its end.
    pub end: S,
    /// The embedded second-order state at its end.
    pub embedded: S,
    /// The step (s).
    pub h: f64,
    /// The stages k1 … k4; k4 is the derivative at `end`.
    pub stages: [S::Derivative; 4],
}

impl<S> EmbeddedStep<S> for Bs32Step<S>
where
    S: Integrable + Clone,
    S::Derivative: Copy,
{
    const EVALUATIONS: usize = 3;
    const EMBEDDED_ORDER: u32 = 2;
    #[inline]
    fn take(s: &S, k1: S::Derivative, h: f64, mut f: impl FnMut(&S) -> S::Derivative) -> Self {
        let mut stages = [k1; 4];
        let mut end = s.clone();
        for (i, a) in BS_A.iter().enumerate() {
            end = combined(s, h, a, &stages[..=i]);
            stages[i + 1] = f(&end);
        }
        Bs32Step {
            start: s.clone(),
            embedded: combined(s, h, &BS_EMBEDDED, &stages),
            end,
            h,
            stages,
        }
    }
    fn start(&self) -> &S {
        &self.start
    }
    fn end(&self) -> &S {
        &self.end
    }
    fn embedded(&self) -> &S {
        &self.embedded
    }
    fn at(&self, theta: f64) -> S {
        let b = BS_A[2];
        let (t2, t3) = (theta * theta, theta * theta * theta);
        let ends = 3.0 * t2 - 2.0 * t3;
        let mut weights = [0.0; 4];
        for (j, w) in weights.iter_mut().enumerate() {
            *w = ends * b.get(j).copied().unwrap_or(0.0);
        }
        weights[0] += t3 - 2.0 * t2 + theta;
        weights[3] += t3 - t2;
        combined(&self.start, self.h, &weights, &self.stages)
    }
    fn end_derivative(&self) -> S::Derivative {
        self.stages[3]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point (t, y) of a scalar equation with time as a state, so that y' may depend on t.
    #[derive(Debug, Clone, Copy, PartialEq)]
    struct Point {
        t: f64,
        y: f64,
    }

    impl Integrable for Point {
        type Derivative = Point;
        fn advanced(&self, d: &Point, h: f64) -> Point {
            Point {
                t: self.t + h * d.t,
                y: self.y + h * d.y,
            }
        }
        fn rk4_mean([a, b, c, d]: [&Point; 4]) -> Point {
            Point {
                t: (a.t + 2.0 * b.t + 2.0 * c.t + d.t) / 6.0,
                y: (a.y + 2.0 * b.y + 2.0 * c.y + d.y) / 6.0,
            }
        }
    }

    #[test]
    fn dormand_prince_is_exact_for_quartics_and_its_dense_output_too() {
        // y' = 4t³ (y = t⁴): within the pair's fifth order and the dense output's fourth.
        let f = |p: &Point| Point {
            t: 1.0,
            y: 4.0 * p.t.powi(3),
        };
        let start = Point { t: 0.5, y: 0.0625 };
        let h = 0.7;
        let step = Dp54Step::new(&start, f(&start), h, f);
        let exact = |t: f64| t.powi(4);
        assert!((step.end.y - exact(1.2)).abs() < 1e-14, "{:?}", step.end);
        for theta in [0.0, 0.1, 0.37, 0.5, 0.81, 1.0] {
            let p = step.at(theta);
            let t = 0.5 + theta * h;
            assert!((p.t - t).abs() < 1e-15, "{theta}: t {}", p.t);
            assert!(
                (p.y - exact(t)).abs() < 1e-14,
                "{theta}: {} vs {}",
                p.y,
                exact(t)
            );
        }
        // The last stage is the derivative at the end (the next step's first).
        assert!((step.stages[6].y - 4.0 * 1.2f64.powi(3)).abs() < 1e-13);
    }

    #[test]
    fn dormand_prince_errors_fall_at_their_orders() {
        // y' = y from y(0) = 1: the step's error falls as h⁶ (fifth order), the embedded
        // estimate as h⁵, and the dense output's error mid-step as h⁵ (fourth order).
        let f = |p: &Point| Point { t: 1.0, y: p.y };
        let start = Point { t: 0.0, y: 1.0 };
        let errors = |h: f64| {
            let s = Dp54Step::new(&start, f(&start), h, f);
            (
                (s.end.y - h.exp()).abs(),
                (s.end.y - s.embedded.y).abs(),
                (s.at(0.5).y - (h / 2.0).exp()).abs(),
            )
        };
        let (a, b) = (errors(0.2), errors(0.1));
        assert!((a.0 / b.0).log2() > 5.5, "end: {} then {}", a.0, b.0);
        assert!((a.1 / b.1).log2() > 4.5, "estimate: {} then {}", a.1, b.1);
        assert!((a.2 / b.2).log2() > 4.5, "dense: {} then {}", a.2, b.2);
    }

    #[test]
    fn bogacki_shampine_is_exact_for_cubics_and_its_interpolant_too() {
        // y' = 3t² (y = t³): within the pair's third order, and the cubic Hermite interpolant
        // of exact ends and slopes is exact.
        let f = |p: &Point| Point {
            t: 1.0,
            y: 3.0 * p.t * p.t,
        };
        let start = Point { t: 0.5, y: 0.125 };
        let h = 0.7;
        let step = Bs32Step::take(&start, f(&start), h, f);
        let exact = |t: f64| t.powi(3);
        assert!((step.end.y - exact(1.2)).abs() < 1e-14, "{:?}", step.end);
        // The embedded second-order solution is not exact: the estimate is not zero.
        assert!((step.end.y - step.embedded.y).abs() > 1e-3);
        for theta in [0.0, 0.1, 0.37, 0.5, 0.81, 1.0] {
            let p = EmbeddedStep::at(&step, theta);
            let t = 0.5 + theta * h;
            assert!((p.t - t).abs() < 1e-15, "{theta}: t {}", p.t);
            assert!(
                (p.y - exact(t)).abs() < 1e-14,
                "{theta}: {} vs {}",
                p.y,
                exact(t)
            );
        }
        // The last stage is the derivative at the end (the next step's first).
        assert!((step.end_derivative().y - 3.0 * 1.2f64.powi(2)).abs() < 1e-13);
    }

    #[test]
    fn bogacki_shampine_errors_fall_at_their_orders() {
        // y' = y from y(0) = 1: the step's error falls as h⁴ (third order), the embedded
        // estimate as h³, and the interpolant's error mid-step as h⁴.
        let f = |p: &Point| Point { t: 1.0, y: p.y };
        let start = Point { t: 0.0, y: 1.0 };
        let errors = |h: f64| {
            let s = Bs32Step::take(&start, f(&start), h, f);
            (
                (s.end.y - h.exp()).abs(),
                (s.end.y - s.embedded.y).abs(),
                (EmbeddedStep::at(&s, 0.5).y - (h / 2.0).exp()).abs(),
            )
        };
        let (a, b) = (errors(0.2), errors(0.1));
        assert!((a.0 / b.0).log2() > 3.5, "end: {} then {}", a.0, b.0);
        assert!((a.1 / b.1).log2() > 2.5, "estimate: {} then {}", a.1, b.1);
        assert!((a.2 / b.2).log2() > 3.5, "dense: {} then {}", a.2, b.2);
    }
}
