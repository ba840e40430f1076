//! The 30 fixed, varied starting throws of issue 17's study, shared by the search tests and the
//! solve benchmark: the three designs in turn, layover 10–70°, angle to the wind 30–120°, aim
//! 0–25°, wind 0–4 m/s, spread over the ranges by coprime strides.

use boomsim::design::Design;
use boomsim::sim::{Throw, ThrowParam};

/// The designs, in turn.
pub const DESIGNS: [&str; 3] = ["classic2d", "tri3", "hex6"];

/// The `i`-th (0 to 29) starting throw and its design.
pub fn start(i: usize) -> (&'static str, Throw) {
    let design = DESIGNS[i % 3];
    let mut t = Design::builtin(design)
        .expect("a built-in design")
        .throw
        .expect("a recommended throw");
    let frac = |k: usize, m: usize| ((i * k) % m) as f64 / (m - 1) as f64;
    ThrowParam::Layover.set(&mut t, 10.0 + 60.0 * frac(7, 11));
    t.wind_angle_deg = 30.0 + 90.0 * frac(5, 13);
    t.aim_deg = 25.0 * frac(3, 7);
    t.wind_m_s = 4.0 * frac(11, 17);
    (design, t)
}
