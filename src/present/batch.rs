//! The words of many flights: a scatter's spread and the share of its throws that comes back,
//! and how far two models' paths of one throw part.

use crate::study::batch::{Forgiveness, MapValue, ScatterStats, Share, Spread};
use crate::study::compare::{PARTED_M, Separation};
use crate::throw::ThrowParam;
use crate::units::{fmt_num, with_unit};

/// The spread in words: `σ spin 1 Hz, speed 0.5 m/s, …` (parameters that scatter only), or `no
/// scatter`.
pub fn spread_words(s: &Spread) -> String {
    let parts: Vec<String> = ThrowParam::ALL
        .into_iter()
        .filter(|p| s.get(*p) > 0.0)
        .map(|p| format!("{} {}", p.label(), with_unit(&fmt_num(s.get(p)), p.unit())))
        .collect();
    if parts.is_empty() {
        "no scatter".to_string()
    } else {
        format!("σ {}", parts.join(", "))
    }
}

/// A share as a table row writes it, its percent right-aligned: ` 37.4% (374 of 1000)`.
pub fn share_words(s: &Share) -> String {
    format!("{:5.1}% ({} of {})", s.percent(), s.count, s.of)
}

/// "comes back in P% of throws": the share of a scatter's throws that come back, in the words of
/// `simulate --scatter` (and the terminal UI's flight box).
pub fn comes_back_share(share: &Share) -> String {
    format!("comes back in {:.0}% of throws", share.percent())
}

/// The share as the terminal UI's flight box says it beside "scatter", naming what it counts:
/// "87% caught within 5 m" (of the usual spread of `simulate --scatter`'s throws; one row at
/// 80 columns).
pub fn comes_back_within(share: &Share, spec: &Forgiveness) -> String {
    format!(
        "{:.0}% caught within {} m",
        share.percent(),
        fmt_num(spec.within_m),
    )
}

/// The terminal UI's stand-in for [`comes_back_within`] while the share is computed.
pub fn comes_back_within_computing(spec: &Forgiveness) -> String {
    format!("…% caught within {} m", fmt_num(spec.within_m))
}

/// The terminal UI's stand-in for [`comes_back_share`] while the share is computed.
pub const COMES_BACK_COMPUTING: &str = "comes back in …% of throws";

/// The whole "comes back in P% of throws" line of `simulate --scatter` and `scatter`, with the
/// counts and what counts as coming back.
pub fn comes_back_line(stats: &ScatterStats, spec: &Forgiveness) -> String {
    format!(
        "{} ({} of {} scattered throws caught within {} m)",
        comes_back_share(&stats.comes_back),
        stats.comes_back.count,
        stats.comes_back.of,
        fmt_num(spec.within_m)
    )
}

/// What a map's cells show, as a figure's colour bar names it: `comes back`, `range`, `time
/// aloft`, `greatest height`, `landing distance`, `comes back in` (a share).
pub fn map_value_words(v: MapValue) -> &'static str {
    match v {
        MapValue::Catch => "comes back",
        MapValue::Range => "range",
        MapValue::TimeAloft => "time aloft",
        MapValue::Height => "greatest height",
        MapValue::Landing => "landing distance",
        MapValue::Forgiveness => "comes back in",
    }
}

/// The separation in words: the largest, and when the paths first part by 1 m.
pub fn separation_words(s: &Separation) -> [String; 2] {
    [
        format!(
            "largest separation {:.2} m at {:.2} s (over the {:.2} s both fly)",
            s.max_m, s.max_t_s, s.compared_until_s
        ),
        match s.first_parted_t_s {
            Some(t) => format!("first {PARTED_M:.0} m apart at {t:.2} s"),
            None => format!("never {PARTED_M:.0} m apart"),
        },
    ]
}
