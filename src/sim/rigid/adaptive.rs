//! The rigid-body flight at an adaptive step, the rigid model's default
//! ([`RigidStep::Adaptive`]): Bogacki and Shampine's embedded pair 3(2) ([`Bs32Step`], [`Pair`])
//! with error control on every state (X, V, q, Ω and the arm wake's ν), its samples on the
//! fixed-step flight's 0.01 s grid by the cubic Hermite interpolant of each step, the landing and
//! the spin's fall to 1 Hz found on that interpolant where they happen within a step, and the
//! equations in the model's short-chain arithmetic ([`RigidModel::with_short_chain`]: the loads
//! four elements at a time in fused multiply–adds, [`crate::aero::BodyTable::loads_in_lanes`]).
//!
//! **What it guarantees.** Each step's error estimate (the third-order solution minus the
//! embedded second-order one), component by component, is at most [`TOLERANCE`] × (1 + the
//! component's size) in its own units (m, m/s, the unit quaternion, rad/s; ν: [`INFLOW_TOLERANCE`]);
//! a step that misses is taken again, shorter. No step is longer than
//! 1/[`MIN_STEPS_PER_REVOLUTION`] of a revolution at the current spin. That bounds each step's
//! estimated error, not the flight's: how far a whole flight strays from section 10's fixed-step
//! RK4 at Δt 1e-4 s depends on how much the flight amplifies a small error. Tested
//! (`tests/it/rigid_adaptive.rs`): within 1 mm — at most 0.42 mm — for the built-in designs, a
//! `design new` plan form and twenty throws of other spins, speeds, winds, stand-ups and release
//! phases, each with and without the arm wake. Not within 1 mm for every throw: one throw of the
//! test (hex6 at 14 Hz, 20 m/s, wind 2.5 m/s, 50°, release phase 170°, without the wake)
//! doubles any small difference every 0.2 s after its first second; RK4 at 1e-4 s moves 0.12 mm
//! on it when Δt is halved, and the adaptive flight strays by 1 to 10 mm depending only on the
//! rounding of the loads (checked within 2 cm). `--dt` flies the fixed step instead
//! (`super::integrate`); the tolerance does not apply there.
//!
//! **Beyond the test.** `examples/rigid_vs_fixed.rs` flies throws drawn at random over the
//! designs, spins 9–25 Hz, speeds 12–30 m/s, winds 0–4.5 m/s, stand-ups 45–85° and any release
//! phase. Over its seeds 1, 2 and 3 (180 flights), 168 came within 1 mm (at most 0.69 mm). Five
//! strayed 1.2 to 5.4 mm, on flights that amplify small differences, where RK4 itself moves
//! 0.07 to 0.6 mm when Δt is halved. Seven, classic2d throws at 9–15 Hz and 24–30 m/s that wobble
//! and lose their spin, strayed 3.5 cm to 16 m, and there halving the fixed step moves it as far
//! (3.6 cm to 29 m): no step reproduces such a flight but the one it was flown with. The code
//! before the short-chain arithmetic did the same on the same flights (170 within 1 mm).
//!
//! **Why a third-order pair.** The section law is not smooth in the spin phase: lift turns at the
//! stall angle and at twice it, and the angle of attack turns where an element's air comes from
//! behind (PHYSICS.md section 3). A step across such a place errs as the square of the step
//! whatever the method's order, so over a flight the error falls with how densely the loads are
//! sampled more than with the order, and a cheap step does as well as an accurate one. What
//! matters is that the estimate sees those places: this pair's second-order solution errs there
//! much more than its third-order one. Dormand and Prince's 5(4), the pair before this one,
//! compares a fifth-order solution with a fourth-order one, both nearly as wrong there, and its
//! estimate barely sees them. Over 32 of the test's flights at 5e-7 it took 465,000 evaluations
//! in all, and the farthest flight came 1.06 mm from the fixed step (the amplifying throw 75 mm);
//! this pair at 5e-6, 502,000 evaluations, 0.72 mm (12 mm); the 5(4) pair ten times tighter,
//! 1,050,000 evaluations, still 6 mm on that throw. This pair at its 2.5e-6: 632,000, 0.43 mm
//! (1.6 mm).
//!
//! **Its bound.** At most [`step_bound`]'s steps a flight (their derivative evaluations no more
//! than the fixed step's at Δt 1e-4 s), none shorter than [`MIN_STEP_S`]: a flight that needs
//! more, or less, stops as diverged, with the advice to fly the fixed step.

use std::f64::consts::TAU;

use super::model::{RigidModel, rotation_by_one_division};
use super::state::RigidFlightState;
use super::step::{SAMPLE_INTERVAL_S, check_state, sample_of};
pub use super::tolerance::{INFLOW_TOLERANCE, TOLERANCE};
use crate::dynamics::rigid::RigidState;
use crate::dynamics::{Dynamics, FlightFrame, Integrable};
use crate::sim::config::DEFAULT_RIGID_DT_S as DEFAULT_DT_S;
use crate::sim::config::{RigidStep, SimConfig};
use crate::sim::error::{DivergenceCause, Remedy, SimError};
use crate::sim::integrate::{Bs32Step, EmbeddedStep};
use crate::sim::record::{Recorder, StepCount};
use crate::sim::stop::{MIN_SPEED_M_S, MIN_SPIN_RAD_S, StopReason};
use crate::throw::Throw;
use crate::units::rad_s_to_hz;

/// The fewest steps a revolution at the current spin: the longest step.
pub const MIN_STEPS_PER_REVOLUTION: f64 = 12.0;
/// The least step (s): a flight that needs a shorter one to keep within [`TOLERANCE`] stops as
/// diverged.
pub const MIN_STEP_S: f64 = 1e-8;
/// The first step, as a share of a revolution at the release spin (the control lengthens it).
const FIRST_STEPS_PER_REVOLUTION: f64 = 100.0;
/// The embedded pair flown.
pub type Pair<S> = Bs32Step<S>;
/// Derivative evaluations a step of [`Pair`] (its first stage is the last step's last).
const EVALUATIONS_PER_STEP: usize = <Pair<RigidState> as EmbeddedStep<RigidState>>::EVALUATIONS;
/// The step-size control's exponent, 1/(q + 1) for the pair's embedded order q.
const EXPONENT: f64 =
    1.0 / (<Pair<RigidState> as EmbeddedStep<RigidState>>::EMBEDDED_ORDER as f64 + 1.0);
/// The step-size controller: after a step taken, the next is `h · SAFETY · ratio^(−(k −
/// 0.75 β)) · last^β` with k = [`EXPONENT`] and `last` the previous step taken's ratio (at least
/// [`LEAST_RATIO`]; the powers as exp(e ln r), one logarithm a step), the proportional–integral
/// control of Gustafsson as Hairer and Wanner's DOPRI5 has it (β = [`PI_BETA`]), which damps the
/// step's swings where the loads change abruptly (an element entering reverse flow or stall
/// within a step); after a step taken again, `h · SAFETY · ratio^(−k)`. Each is kept within
/// [`SHRINK_MOST`, `GROW_MOST`] times the last.
const SAFETY: f64 = 0.9;
/// The least previous ratio the controller's integral term takes (a step far inside the
/// tolerance does not make the next one grow without end).
const LEAST_RATIO: f64 = 1e-4;
/// The integral gain β of the step-size control (DOPRI5's default).
const PI_BETA: f64 = 0.04;
const SHRINK_MOST: f64 = 0.2;
const GROW_MOST: f64 = 5.0;
/// The range between samples is sampled at the fixed step's Δt: the points of each band.
const BAND_POINTS_PER_SAMPLE: usize = (SAMPLE_INTERVAL_S / DEFAULT_DT_S + 0.5) as usize;

/// The flight frame at the last point the loop passed (a sample or a step's end), the hint for
/// the next ([`FlightFrame::new`]'s previous x̂): built, or, at a step's end whose frame needs
/// no hint ([`FlightFrame::needs_no_previous`]), the state, whose frame is built only if a
/// later point asks for it (most steps have no sample; the same bits as building it at once).
#[derive(Clone, Copy)]
enum LastFrame<S> {
    Built(FlightFrame),
    Of(S),
}

impl<S: RigidFlightState> LastFrame<S> {
    /// x̂ of the frame, built now if it was not.
    fn x(&mut self) -> nalgebra::Vector3<f64> {
        match *self {
            LastFrame::Built(f) => f.x,
            LastFrame::Of(s) => {
                let f = FlightFrame::new(&s.body().reported(&s.body().rotation()), None);
                *self = LastFrame::Built(f);
                f.x
            }
        }
    }
}

/// The most a rigid flight may take, for the up-front work bound ([`crate::sim::Simulator`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepBound {
    /// The most steps (tried steps, for the adaptive step: those taken again included).
    pub max_steps: usize,
    /// Derivative evaluations (passes over the elements) a step: 4 for RK4, 3 for the adaptive
    /// pair (its first stage is the last step's last).
    pub evaluations_per_step: usize,
    /// Evaluations besides the steps' (the adaptive pair's first derivative at release).
    pub extra_evaluations: usize,
    /// The shortest step (s).
    pub min_step_s: f64,
}

impl StepBound {
    /// The most derivative evaluations in a flight.
    pub fn max_evaluations(&self) -> f64 {
        self.evaluations_per_step as f64 * self.max_steps as f64 + self.extra_evaluations as f64
    }
}

/// The most steps and derivative evaluations a rigid flight under `config` may take, and its
/// shortest step. Fixed: ⌈t_max/Δt⌉ RK4 steps of Δt. Adaptive: as many tried steps as make no
/// more evaluations than the fixed step at Δt 1e-4 s would (a flight that needs more stops as
/// diverged), none shorter than [`MIN_STEP_S`]. A typical flight takes about 1/40 of that
/// (`tests/it/rigid_adaptive.rs` prints the counts).
pub fn step_bound(config: &SimConfig) -> StepBound {
    let steps_at = |dt_s: f64| (config.t_max_s / dt_s * (1.0 - 1e-12)).ceil();
    match config.rigid_step {
        RigidStep::Fixed => StepBound {
            max_steps: steps_at(config.dt_s) as usize,
            evaluations_per_step: 4,
            extra_evaluations: 0,
            min_step_s: config.dt_s,
        },
        RigidStep::Adaptive => StepBound {
            max_steps: (4.0 * steps_at(DEFAULT_DT_S) / EVALUATIONS_PER_STEP as f64)
                .floor()
                .max(1.0) as usize,
            evaluations_per_step: EVALUATIONS_PER_STEP,
            extra_evaluations: 1,
            min_step_s: MIN_STEP_S,
        },
    }
}

/// Where in `step` (a share θ of it) `g` falls through zero, `g(0) > 0 ≥ g(1)`: by the Illinois
/// false position on the step's interpolant, to 1e-13 of the step.
fn crossing<S, P>(step: &P, g: impl Fn(&S) -> f64) -> f64
where
    S: Integrable + Clone,
    S::Derivative: Copy,
    P: EmbeddedStep<S>,
{
    let (mut a, mut b) = (0.0, 1.0);
    let (mut ga, mut gb) = (g(step.start()), g(&step.at(1.0)));
    if gb > 0.0 {
        return 1.0;
    }
    if ga <= 0.0 {
        return 0.0;
    }
    let mut side = 0;
    for _ in 0..100 {
        if b - a <= 1e-13 {
            break;
        }
        let mut m = (a * gb - b * ga) / (gb - ga);
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
        }
        let gm = g(&step.at(m));
        if gm > 0.0 {
            a = m;
            ga = gm;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        } else {
            b = m;
            gb = gm;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        }
    }
    b
}

/// The rigid-body flight loop at the adaptive step: from release to a stop, handing samples to
/// `out` at release, at every multiple of 0.01 s (by the dense output) and at the stop, and, when
/// the recorder asks for them ([`Recorder::STEPS`]), at every multiple of Δt 1e-4 s between (the
/// fixed step's points, so that the bands are those of the fixed-step flight). Stops and
/// divergence are those of the fixed-step loop ([`super::integrate`]), the landing and the spin's
/// fall to 1 Hz found where they happen within the step rather than by a straight line between
/// its ends; besides, a step that must fall below [`MIN_STEP_S`], or more steps than
/// [`step_bound`] allows, is divergence.
pub(super) fn integrate<D, R>(
    dynamics: &D,
    model: &RigidModel<'_>,
    throw: &Throw,
    config: &SimConfig,
    bound_j_kg: f64,
    out: &mut R,
) -> Result<StopReason, SimError>
where
    D: Dynamics,
    D::State: RigidFlightState,
    R: Recorder,
{
    let limit = step_bound(config);
    let t_max = config.t_max_s;
    let points_per_sample = if R::STEPS { BAND_POINTS_PER_SAMPLE } else { 1 };
    let point_time = |j: usize| {
        if j.is_multiple_of(points_per_sample) {
            (j / points_per_sample) as f64 * SAMPLE_INTERVAL_S
        } else {
            j as f64 * DEFAULT_DT_S
        }
    };
    let mut state = D::State::at_release(throw);
    let mut k1 = dynamics.derivative(&state);
    let view = state.body().reported(&state.body().rotation());
    let first_frame = FlightFrame::new(&view, None);
    let mut last = sample_of(0.0, &view, &first_frame, None, state.inflow_m_s());
    let mut frame = LastFrame::<D::State>::Built(first_frame);
    out.push(last);
    let mut t = 0.0;
    let mut h = TAU / (view.spin_rad_s.abs().max(MIN_SPIN_RAD_S) * FIRST_STEPS_PER_REVOLUTION);
    let mut next_point: usize = 1;
    let (mut tries, mut accepted) = (0usize, 0usize);
    let mut rejected_last = false;
    // ln of the last taken step's error ratio (at least LEAST_RATIO), for the controller's integral
    // term: the powers are taken as exp(e ln r), one logarithm a step.
    let mut last_ln_ratio: f64 = LEAST_RATIO.ln();
    let count = |steps: usize, tries: usize| StepCount {
        steps,
        rejected: tries - steps,
        evaluations: EVALUATIONS_PER_STEP * tries + 1,
    };
    loop {
        let spin = state.body().angular_velocity.z.abs().max(MIN_SPIN_RAD_S);
        h = h.min(TAU / (spin * MIN_STEPS_PER_REVOLUTION));
        let final_step = t + h >= t_max * (1.0 - 1e-12);
        if final_step {
            h = t_max - t;
        }
        let diverged = |step, t_s, cause| SimError::Diverged {
            step,
            t_s,
            cause,
            advice: Remedy::RigidAdaptive,
        };
        tries += 1;
        if tries > limit.max_steps {
            return Err(diverged(
                accepted + 1,
                t,
                DivergenceCause::StepLimit {
                    max_steps: limit.max_steps,
                },
            ));
        }
        let step = Pair::take(&state, k1, h, |s| dynamics.derivative(s));
        let ratio = step.start().error_ratio(step.end(), step.embedded());
        if ratio.is_nan() || ratio > 1.0 {
            // Rejected (a non-finite estimate too): again, shorter.
            let factor = if ratio.is_finite() {
                (SAFETY * (-EXPONENT * ratio.ln()).exp()).max(SHRINK_MOST)
            } else {
                SHRINK_MOST
            };
            h *= factor;
            rejected_last = true;
            if h < MIN_STEP_S {
                return Err(diverged(
                    accepted + 1,
                    t,
                    DivergenceCause::StepCollapsed {
                        step_s: h,
                        min_step_s: MIN_STEP_S,
                    },
                ));
            }
            continue;
        }
        accepted += 1;
        let t_next = if final_step { t_max } else { t + h };
        let next = *step.end();
        check_state(&next, model, bound_j_kg).map_err(|c| diverged(accepted, t_next, c))?;
        // Where in the step the flight stops, if it does: the earlier of the landing and the
        // spin's fall through 1 Hz, on the dense output.
        let landing = (next.body().position.z <= 0.0)
            .then(|| crossing(&step, |s: &D::State| s.body().position.z));
        // Ω_z is the reported spin ω (`RigidState::reported`).
        let spin_out = (next.body().angular_velocity.z <= MIN_SPIN_RAD_S).then(|| {
            crossing(&step, |s: &D::State| {
                s.body().angular_velocity.z - MIN_SPIN_RAD_S
            })
        });
        let stop = match (landing, spin_out) {
            (Some(l), w) if w.is_none_or(|w| w >= l) => Some((l, StopReason::Landed)),
            (_, Some(w)) => Some((w, StopReason::SpinTooLow)),
            _ => None,
        };
        let t_end = stop.map_or(t_next, |(theta, _)| t + theta * h);
        let at = |t_s: f64| step.at(((t_s - t) / h).clamp(0.0, 1.0));
        // Samples (and band points) due within the step, before any stop.
        loop {
            let t_s = point_time(next_point);
            let due = if stop.is_some() {
                t_s < t_end
            } else {
                t_s <= t_end * (1.0 + 1e-12)
            };
            if !due {
                break;
            }
            let s = at(t_s);
            let v = s.body().reported(&s.body().rotation());
            let f = FlightFrame::new(&v, Some(frame.x()));
            if next_point.is_multiple_of(points_per_sample) {
                let sample = sample_of(t_s, &v, &f, Some(last.direction_deg), s.inflow_m_s());
                if !sample.is_finite() {
                    return Err(diverged(accepted, t_s, DivergenceCause::NonFinite));
                }
                out.push(sample);
                last = sample;
            } else {
                out.step(&sample_of(t_s, &v, &f, None, s.inflow_m_s()));
            }
            frame = LastFrame::Built(f);
            next_point += 1;
        }
        if let Some((theta, reason)) = stop {
            let s = step.at(theta);
            let v = s.body().reported(&s.body().rotation());
            let f = FlightFrame::new(&v, Some(frame.x()));
            let mut end = sample_of(t_end, &v, &f, Some(last.direction_deg), s.inflow_m_s());
            match reason {
                StopReason::Landed => end.position_m[2] = 0.0,
                _ => end.spin_hz = rad_s_to_hz(MIN_SPIN_RAD_S),
            }
            if !end.is_finite() {
                return Err(diverged(accepted, t_end, DivergenceCause::NonFinite));
            }
            out.push(end);
            out.steps_taken(count(accepted, tries));
            return Ok(reason);
        }
        let too_slow = next.body().velocity.norm() <= MIN_SPEED_M_S;
        if too_slow || final_step {
            let next_view = next.body().reported(&next.body().rotation());
            let next_frame = FlightFrame::new(&next_view, Some(frame.x()));
            if last.t_s < t_next * (1.0 - 1e-12) {
                let sample = sample_of(
                    t_next,
                    &next_view,
                    &next_frame,
                    Some(last.direction_deg),
                    next.inflow_m_s(),
                );
                if !sample.is_finite() {
                    return Err(diverged(accepted, t_next, DivergenceCause::NonFinite));
                }
                out.push(sample);
            }
            out.steps_taken(count(accepted, tries));
            return Ok(if too_slow {
                StopReason::TooSlow
            } else {
                StopReason::TimeLimit
            });
        }
        let axis = rotation_by_one_division(&next.body().orientation)
            .column(2)
            .into_owned();
        frame = if FlightFrame::needs_no_previous(&axis, &next.body().velocity) {
            LastFrame::Of(next)
        } else {
            let next_view = next.body().reported(&next.body().rotation());
            LastFrame::Built(FlightFrame::new(&next_view, Some(frame.x())))
        };
        state = next;
        k1 = step.end_derivative();
        t = t_next;
        // After a step taken again the next may not grow (Hairer, Nørsett and Wanner II.4).
        let grow_most = if rejected_last { 1.0 } else { GROW_MOST };
        rejected_last = false;
        let previous_ln = last_ln_ratio;
        h *= if ratio > 0.0 {
            let ln_ratio = ratio.ln();
            last_ln_ratio = ln_ratio.max(LEAST_RATIO.ln());
            (SAFETY * (-(EXPONENT - 0.75 * PI_BETA) * ln_ratio + PI_BETA * previous_ln).exp())
                .clamp(SHRINK_MOST, grow_most)
        } else {
            last_ln_ratio = LEAST_RATIO.ln();
            grow_most
        };
    }
}
