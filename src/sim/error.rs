//! Why a flight could not be flown ([`SimError`]), what gave a diverged flight away
//! ([`DivergenceCause`]) and what to change ([`Remedy`]): shared by the [`super::Simulator`] and
//! both models' loops, which it depends on none of.

use crate::input::RangeError;
use crate::units::fmt_num;

/// The words for a refresh's worst case in [`SimError::TooMuchWork`]: nothing for one
/// evaluation a refresh.
fn inflow_note(per_refresh: usize) -> String {
    if per_refresh <= 1 {
        String::new()
    } else {
        format!(" × up to {per_refresh} load evaluations a refresh for the arm wake's inflow")
    }
}

/// `steps` (short of `min`) written with enough decimals that it reads as short of `min`: 39.99
/// rather than a `40.0` "needing at least 40".
pub fn short_of(steps: f64, min: f64) -> String {
    for decimals in 1..=9 {
        let text = format!("{steps:.decimals$}");
        if text.parse::<f64>().is_ok_and(|v| v < min) {
            return text;
        }
    }
    format!("just under {}", fmt_num(min))
}

/// Why a flight could not be flown, or stopped being a flight.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A simulation setting is out of its range.
    #[error("`--{}` = {} is out of range: allowed {}", .0.field, fmt_num(.0.value), .0.allowed)]
    Setting(RangeError),
    /// A throw value is out of its range.
    #[error("throw: `{}` = {} is out of range: allowed {}", .0.field, fmt_num(.0.value), .0.allowed)]
    Throw(RangeError),
    /// The body's mass properties cannot fly.
    #[error("design `{design}`: {reason}")]
    Body {
        /// The design's name.
        design: String,
        /// What is wrong.
        reason: String,
    },
    /// The flight would take too many steps.
    #[error(
        "the flight would take {} time steps (--t-max {} s / --dt {} s); at most {max} are allowed: use --dt {} s or more, or a shorter --t-max",
        fmt_num(format!("{steps:.3e}").parse().unwrap_or(*steps)),
        fmt_num(*t_max_s),
        fmt_num(*dt_s),
        fmt_num(*min_dt_s)
    )]
    TooManySteps {
        /// Steps asked for.
        steps: f64,
        /// The limit.
        max: usize,
        /// Δt (s).
        dt_s: f64,
        /// t_max (s).
        t_max_s: f64,
        /// The least Δt that fits at this t_max (s).
        min_dt_s: f64,
    },
    /// The spin-phase table would take too much memory.
    #[error(
        "the design's {elements} foil elements × --phases {phases} make {entries} phase-table entries; at most {max} are allowed: use fewer --phases (or a design with fewer elements)"
    )]
    TableTooLarge {
        /// Foil elements.
        elements: usize,
        /// Spin phases N.
        phases: usize,
        /// elements × phases.
        entries: usize,
        /// The limit.
        max: usize,
    },
    /// The flight would take too long.
    #[error(
        "the flight would need {evaluations:.2e} element-load evaluations ({breakdown}{}); at most {max:.0e} are allowed: {advice}",
        inflow_note(*per_refresh)
    )]
    TooMuchWork {
        /// Evaluations asked for.
        evaluations: f64,
        /// Foil elements.
        elements: usize,
        /// Spin phases N.
        phases: usize,
        /// How many times the loads are computed.
        refreshes: f64,
        /// The most load evaluations a refresh may take: 1, or with the arm wake's inflow in
        /// Hess's model the fixed point's limit.
        per_refresh: usize,
        /// The limit.
        max: f64,
        /// How the count is made, in words.
        breakdown: String,
        /// What to change, for this model and integrator: only the settings that change it.
        advice: &'static str,
    },
    /// The whole command would take too long: its flights' work together.
    #[error(
        "{count} would fly {flights} flights of up to {per_flight:.2e} element-load evaluations each: {evaluations:.2e} in all, and one command may take at most {max:.0e} (about ten hours of one core): {advice}"
    )]
    CommandTooMuchWork {
        /// Evaluations asked for, in all.
        evaluations: f64,
        /// Flights.
        flights: usize,
        /// The most one flight takes.
        per_flight: f64,
        /// The limit.
        max: f64,
        /// The flights as asked for (`--throws 100000000`).
        count: String,
        /// What to change.
        advice: String,
    },
    /// The rigid-body model's time step does not resolve the spin at release.
    #[error(
        "`--dt` = {} s is too coarse for the rigid-body model: it gives {} steps per revolution at the release spin of {} Hz, and the model needs at least {}: use --dt {} s or less",
        fmt_num(*dt_s),
        short_of(*steps_per_revolution, *min_steps),
        fmt_num(*spin_hz),
        fmt_num(*min_steps),
        fmt_num(*max_dt_s)
    )]
    SpinNotResolved {
        /// Δt (s).
        dt_s: f64,
        /// The spin at release (Hz).
        spin_hz: f64,
        /// 1/(f Δt).
        steps_per_revolution: f64,
        /// The least steps per revolution accepted.
        min_steps: f64,
        /// The largest Δt accepted at this spin, 1/(40 f) rounded down to three digits (s).
        max_dt_s: f64,
    },
    /// The flight blew up.
    #[error(
        "the flight diverged at step {step} (t = {t_s:.3} s): {cause}. {}",
        advice.text()
    )]
    Diverged {
        /// The step that failed (1 = the first step).
        step: usize,
        /// Its time (s).
        t_s: f64,
        /// What gave it away.
        cause: DivergenceCause,
        /// What to change, for the model that diverged.
        advice: Remedy,
    },
}

/// What to change when a flight diverges: it depends on the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Remedy {
    /// Hess's model: a smaller Δt or the fine preset.
    HessStep,
    /// The rigid-body model at a fixed step: a smaller Δt.
    RigidStep,
    /// The rigid-body model's adaptive step: a fixed step instead.
    RigidAdaptive,
}

impl Remedy {
    /// The advice in words.
    pub fn text(self) -> &'static str {
        match self {
            Remedy::HessStep => {
                "The time step is too large for these loads: use a smaller --dt, or --preset fine"
            }
            Remedy::RigidStep => {
                "The time step is too large for these loads: use a smaller --dt (the rigid-body model's fixed step is 1e-4 s by default)"
            }
            Remedy::RigidAdaptive => {
                "The adaptive step could not follow these loads: fly it at a fixed step, --dt 1e-4 (or smaller)"
            }
        }
    }
}

/// What showed that a flight diverged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DivergenceCause {
    /// The state went NaN or infinite.
    NonFinite,
    /// The energy per unit mass grew past its bound.
    EnergyGrew {
        /// ½|V|² + g·Z + ½·Rg²·ω² now (J/kg).
        energy_j_kg: f64,
        /// The bound (J/kg).
        bound_j_kg: f64,
        /// Speed now (m/s).
        speed_m_s: f64,
        /// Spin now (Hz).
        spin_hz: f64,
    },
    /// The rigid model's adaptive step had to fall below its least step to keep its error
    /// within tolerance.
    StepCollapsed {
        /// The step it asked for (s).
        step_s: f64,
        /// The least step (s).
        min_step_s: f64,
    },
    /// The rigid model's adaptive step took as many steps as it may (its work bound).
    StepLimit {
        /// The most steps tried.
        max_steps: usize,
    },
}

impl std::fmt::Display for DivergenceCause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DivergenceCause::NonFinite => {
                write!(f, "the state became non-finite (NaN or infinite)")
            }
            DivergenceCause::EnergyGrew {
                energy_j_kg,
                bound_j_kg,
                speed_m_s,
                spin_hz,
            } => write!(
                f,
                "speed {speed_m_s:.3e} m/s and spin {spin_hz:.3e} Hz carry {energy_j_kg:.3e} J/kg, more than the {bound_j_kg:.0} J/kg the throw and the wind could ever give"
            ),
            DivergenceCause::StepCollapsed { step_s, min_step_s } => write!(
                f,
                "the adaptive step fell to {step_s:.1e} s, below its least step of {} s",
                fmt_num(*min_step_s)
            ),
            DivergenceCause::StepLimit { max_steps } => {
                write!(f, "the adaptive step took its most steps, {max_steps}")
            }
        }
    }
}
