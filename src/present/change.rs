//! What changed: a value as it was set, a throw value and how far it moved (in `solve`'s
//! report), and what a change in the terminal UI did to the return.

use crate::sim::FlightSummary;
use crate::throw::{Throw, ThrowParam};
use crate::units::{spaced_unit, with_unit};

use super::flight::return_words;

/// A value as it was set, for the terminal UI's status line and undo list: `spin 10.0 Hz`,
/// `elbow 119.0 °`, `weights 2` (no unit). The unit stands apart from the number, as in the
/// UI's slider rows, whose units line up in a column.
pub fn set_words(name: &str, shown: &str, unit: &str) -> String {
    format!("{name} {shown}{}", spaced_unit(unit))
}

/// A tuning offset as it was set on one arm: `lift: twist +0.5 °`, and back at none `lift:
/// twist 0 °` (never `+0`). `shown` is the offset as the row shows it.
pub fn offset_words(arm: &str, label: &str, shown: f64, unit: &str) -> String {
    let change = if shown == 0.0 {
        "0".to_string()
    } else {
        format!("{shown:+}")
    };
    format!("{arm}: {}", set_words(label, &change, unit))
}

/// A throw value as a report writes it: one decimal and the unit, `45.0°`, `9.5 Hz`.
pub fn value_words(p: ThrowParam, t: &Throw) -> String {
    with_unit(&format!("{:.1}", p.get(t)), p.unit())
}

/// A throw value's change in a thrower's words: `+4.2°`, `-1.0 Hz`, `no change` (under 0.05);
/// the angle to the wind goes the short way round ([`ThrowParam::change`]).
pub fn change_words(p: ThrowParam, from: &Throw, to: &Throw) -> String {
    signed_change_words(p.change(from, to), 1, p.unit())
}

/// A change by `d` with `decimals` decimals and its unit: `+4.2°`, `-0.35 g`; `no change` when
/// it would show as zero (under half the last decimal).
pub fn signed_change_words(d: f64, decimals: usize, unit: &str) -> String {
    if d.abs() < 0.5 / 10f64.powi(decimals as i32) {
        return "no change".to_string();
    }
    with_unit(&format!("{d:+.decimals$}"), unit)
}

/// What a change did to the return: the new return, and whether it comes back nearer than
/// before (`lands 3.1 m from the thrower (closer; was 5.2 m)`), or that the flight failed.
/// Nearer and farther are judged on the distances as shown, to a tenth of a metre, so the words
/// never say "farther" between two equal numbers (5.34 m after 5.28 m is "about the same; was
/// 5.3 m").
pub fn effect_words(before: Option<&FlightSummary>, after: Option<&FlightSummary>) -> String {
    let Some(after) = after else {
        return "the flight failed".to_string();
    };
    let now = return_words(&after.outcome);
    let shown = |d: f64| format!("{d:.1}");
    match (
        before.and_then(|b| b.outcome.distance_m()),
        after.outcome.distance_m(),
    ) {
        (Some(b), Some(a)) => {
            let (was, is) = (shown(b), shown(a));
            let tenths = |s: &str| s.parse::<f64>().unwrap_or(f64::NAN);
            let verdict = if tenths(&is) < tenths(&was) {
                "closer"
            } else if tenths(&is) > tenths(&was) {
                "farther"
            } else {
                "about the same"
            };
            format!("{now} ({verdict}; was {was} m)")
        }
        _ => now,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::Return;

    #[test]
    fn a_value_set_reads_as_its_row_shows_it() {
        assert_eq!(set_words("spin", "10.0", "Hz"), "spin 10.0 Hz");
        assert_eq!(set_words("weights", "2", ""), "weights 2");
        assert_eq!(
            offset_words("lift", "twist", 0.5, "°"),
            "lift: twist +0.5 °"
        );
        assert_eq!(offset_words("lift", "twist", -1.0, "°"), "lift: twist -1 °");
        assert_eq!(offset_words("lift", "twist", 0.0, "°"), "lift: twist 0 °");
    }

    #[test]
    fn a_change_under_a_twentieth_is_no_change_and_the_wind_goes_the_short_way() {
        let from = crate::design::Design::builtin("classic2d")
            .and_then(|d| d.throw)
            .expect("classic2d's sample throw");
        let mut to = from;
        ThrowParam::Spin.set(&mut to, from.spin_hz + 0.04);
        assert_eq!(change_words(ThrowParam::Spin, &from, &to), "no change");
        ThrowParam::Spin.set(&mut to, from.spin_hz - 1.0);
        assert_eq!(change_words(ThrowParam::Spin, &from, &to), "-1.0 Hz");
        let mut start = from;
        ThrowParam::WindAngle.set(&mut start, 89.0);
        ThrowParam::WindAngle.set(&mut to, -172.0);
        assert_eq!(change_words(ThrowParam::WindAngle, &start, &to), "+99.0°");
        assert_eq!(value_words(ThrowParam::WindAngle, &to), "-172.0°");
        assert_eq!(signed_change_words(0.0049, 2, "g"), "no change");
        assert_eq!(signed_change_words(-0.35, 2, "g"), "-0.35 g");
        assert_eq!(signed_change_words(1.5, 2, ""), "+1.50");
    }

    #[test]
    fn an_effect_says_closer_or_farther_only_when_the_shown_distances_differ() {
        let design = crate::design::Design::builtin("classic2d").expect("a built-in design");
        let throw = design.throw.expect("its sample throw");
        let flown = crate::sim::Simulator::new(&design.boomerang(), &Default::default())
            .and_then(|sim| sim.fly_summary(&throw))
            .expect("the sample throw flies");
        let summary = |d: f64| FlightSummary {
            outcome: Return::Landed { distance_m: d },
            ..flown
        };
        let (far, near, same) = (summary(5.2), summary(3.1), summary(5.23));
        // Regression: 5.34 m after 5.28 m read "caught 5.3 m … (farther; was 5.3 m)".
        assert_eq!(
            effect_words(Some(&summary(5.28)), Some(&summary(5.34))),
            "lands 5.3 m from the thrower (about the same; was 5.3 m)"
        );
        assert!(effect_words(Some(&summary(5.34)), Some(&summary(5.36))).contains("(farther;"));
        assert_eq!(
            effect_words(Some(&far), Some(&near)),
            "lands 3.1 m from the thrower (closer; was 5.2 m)"
        );
        assert_eq!(
            effect_words(Some(&near), Some(&far)),
            "lands 5.2 m from the thrower (farther; was 3.1 m)"
        );
        assert!(effect_words(Some(&far), Some(&same)).contains("(about the same; was 5.2 m)"));
        assert_eq!(
            effect_words(None, Some(&near)),
            "lands 3.1 m from the thrower"
        );
        assert_eq!(effect_words(Some(&far), None), "the flight failed");
    }
}
