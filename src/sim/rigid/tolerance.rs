//! The adaptive step's tolerances, and a step's error ratio against them.

/// The error control's tolerance: a step's error estimate in each component of the body's state
/// (X, V, q, Ω) is at most this × (1 + the component's size). Chosen from the test's 48 flights
/// (`tests/it/rigid_adaptive.rs`): at 2.5e-6 the farthest (apart from the one that amplifies
/// errors, see [`super::adaptive`]) came 0.43 mm from the fixed step, and 0.37 mm with the
/// loads summed one element at a time; at 3e-6, 0.67 mm and 0.65 mm. With the short-chain
/// arithmetic (`RigidModel::with_short_chain`) it comes 0.42 mm.
pub const TOLERANCE: f64 = 2.5e-6;
/// The tolerance on the arm wake's lag state ν (its error estimate at most this × (1 + |ν|), in
/// m/s): ten times the body's. ν enters the loads only through the air speed at the elements
/// (tens of m/s), so an error of 2.5e-5 m/s in it turns their angles of attack by about 1e-6 rad,
/// no more than the body's own tolerance does; held to the body's tolerance, ν set the step for
/// the whole flight (tri3's sample throw with the wake took 2.6 times the evaluations under the
/// earlier pair, and came no nearer the fixed step).
pub const INFLOW_TOLERANCE: f64 = 10.0 * TOLERANCE;
/// `|end − embedded| / (tolerance (1 + max(|start|, |end|)))` for one component.
fn scaled_error(tolerance: f64, start: f64, end: f64, embedded: f64) -> f64 {
    (end - embedded).abs() / (tolerance * (1.0 + start.abs().max(end.abs())))
}
/// The largest [`scaled_error`] at `tolerance` over the components given as `(start, end,
/// embedded)` arrays.
pub(super) fn error_ratio<const N: usize>(
    tolerance: f64,
    start: [f64; N],
    end: [f64; N],
    embedded: [f64; N],
) -> f64 {
    (0..N)
        .map(|i| scaled_error(tolerance, start[i], end[i], embedded[i]))
        .fold(0.0, f64::max)
}
