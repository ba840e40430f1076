//! Competition events: what a flight scores in Accuracy, Aussie Round, Fast Catch, Endurance and
//! MTA, with the parts that make the score up, and the shaped costs a search minimises.
//!
//! **Rule set.** The individual events as the USBA rulebook (usba.org/rules, 2007 revision, and
//! usba.org/australian-round), the Boomerang Association of Australia (boomerang.org.au/how-to-play;
//! btansw.boomerang.org.au/details.html) and the world championships run them. The field: throws
//! from the bullseye; circles of 2, 4, 6, 8 and 10 m radius scoring 10, 8, 6, 4 and 2 points; a
//! throw must pass the 20 m circle in every event but MTA. Every number is in [`RULES`].
//!
//! * **Accuracy**: the boomerang is not touched; points for the ring it comes down in. On a line
//!   (within [`Rules::line_half_width_m`] of a circle) it scores the average of the two rings
//!   (USBA: "the average of the zones"; the edge of the bullseye is worth 9).
//! * **Aussie Round**: distance points for passing 30, 40 and 50 m (2, 4, 6), 4 catch points,
//!   and accuracy points for where it is caught, or where it comes down when it is not. A throw
//!   short of 20 m, or not caught and down outside the 10 m circle, scores 0 (USBA).
//! * **Fast Catch**: the time for five throws and catches from the bullseye; the clock stops when
//!   the last catch is made and the thrower is back in the bullseye. Each catch is followed by the
//!   walk back to the bullseye at [`Rules::run_speed_m_s`] and, between catches, the time to throw
//!   again (an option, [`EventOptions::rethrow_s`]). A throw that is not caught past 20 m does not
//!   count, and the same throw again never completes the event.
//! * **Endurance**: catches in 5 minutes, with the same cycle as Fast Catch.
//! * **MTA** (MTA 100): the time from release to the catch, caught inside the 100 m circle
//!   (50 m radius, bumerang-sport.de); no 20 m minimum.
//!
//! The model's catch is the closest pass through the catch band after the range point (PHYSICS.md
//! section 8); a flight stopped by the time limit is never caught (it is still in the air and the
//! pass may not be the one a thrower would take). A model choice: the run back to the bullseye
//! and the time to throw again are the thrower's, not the boomerang's, and are stated with each
//! score.

use serde::Serialize;

use crate::sim::{FlightSummary, StopReason};

/// The numbers of the rules, in one table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rules {
    /// Every event but MTA: the throw must pass this circle (m).
    pub min_range_m: f64,
    /// The accuracy circles' radii (m), inside out.
    pub ring_radius_m: [f64; 5],
    /// Their points.
    pub ring_points: [f64; 5],
    /// Half the width of a painted line (m): a landing this near a circle is on the line.
    pub line_half_width_m: f64,
    /// Aussie Round distance points: (radius passed in m, points), increasing.
    pub aussie_distance: [(f64, f64); 3],
    /// Aussie Round points for a catch.
    pub aussie_catch_points: f64,
    /// Fast Catch: throws and catches to make.
    pub fast_catch_throws: usize,
    /// The bullseye the thrower throws from (m radius).
    pub bullseye_radius_m: f64,
    /// How fast a thrower runs back to the bullseye after a catch outside it (m/s).
    pub run_speed_m_s: f64,
    /// Endurance: the time allowed (s).
    pub endurance_time_s: f64,
    /// MTA 100: the circle the catch must be made in (m radius).
    pub mta_radius_m: f64,
    /// The default time to throw again after a catch, back in the bullseye (s).
    pub default_rethrow_s: f64,
}

/// The rules this crate scores with (see the module docs for their source).
pub const RULES: Rules = Rules {
    min_range_m: 20.0,
    ring_radius_m: [2.0, 4.0, 6.0, 8.0, 10.0],
    ring_points: [10.0, 8.0, 6.0, 4.0, 2.0],
    line_half_width_m: 0.025,
    aussie_distance: [(30.0, 2.0), (40.0, 4.0), (50.0, 6.0)],
    aussie_catch_points: 4.0,
    fast_catch_throws: 5,
    bullseye_radius_m: 2.0,
    run_speed_m_s: 4.0,
    endurance_time_s: 300.0,
    mta_radius_m: 50.0,
    default_rethrow_s: 1.5,
};

impl Rules {
    /// The lines a field is marked with for the Aussie Round (m radius): the minimum range and
    /// the distance lines, inside out. The figures and the terminal UI draw these.
    pub const fn aussie_lines_m(&self) -> [f64; 4] {
        [
            self.min_range_m,
            self.aussie_distance[0].0,
            self.aussie_distance[1].0,
            self.aussie_distance[2].0,
        ]
    }
}

/// A competition event.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Event {
    /// Where it lands untouched.
    Accuracy,
    /// Distance, catch and accuracy points.
    Aussie,
    /// The time for five throws and catches.
    FastCatch,
    /// Catches in five minutes.
    Endurance,
    /// Time aloft, caught inside the circle.
    Mta,
}

impl Event {
    /// Every event, in the order reports list them.
    pub const ALL: [Event; 5] = [
        Event::Accuracy,
        Event::Aussie,
        Event::FastCatch,
        Event::Endurance,
        Event::Mta,
    ];

    /// The name as typed (`--goal aussie`).
    pub fn name(self) -> &'static str {
        match self {
            Event::Accuracy => "accuracy",
            Event::Aussie => "aussie",
            Event::FastCatch => "fast-catch",
            Event::Endurance => "endurance",
            Event::Mta => "mta",
        }
    }

    /// The name a thrower reads.
    pub fn label(self) -> &'static str {
        match self {
            Event::Accuracy => "Accuracy",
            Event::Aussie => "Aussie Round",
            Event::FastCatch => "Fast Catch",
            Event::Endurance => "Endurance",
            Event::Mta => "MTA",
        }
    }

    /// The unit of the score: `points`, `s` or `catches`.
    pub fn unit(self) -> &'static str {
        match self {
            Event::Accuracy | Event::Aussie => "points",
            Event::FastCatch | Event::Mta => "s",
            Event::Endurance => "catches",
        }
    }

    /// The best score the event allows, when it has one (20 for Aussie Round).
    pub fn max_points(self) -> Option<f64> {
        match self {
            Event::Accuracy => Some(RULES.ring_points[0]),
            Event::Aussie => {
                Some(RULES.aussie_distance[2].1 + RULES.aussie_catch_points + RULES.ring_points[0])
            }
            _ => None,
        }
    }
}

/// The thrower's part of a score.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EventOptions {
    /// Fast Catch and Endurance: the time to throw again once back in the bullseye (s).
    pub rethrow_s: f64,
}

impl Default for EventOptions {
    fn default() -> EventOptions {
        EventOptions {
            rethrow_s: RULES.default_rethrow_s,
        }
    }
}

/// One part of a score, e.g. `distance 4 points (range 43.2 m)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Part {
    /// What it is for.
    pub name: &'static str,
    /// Its value in the event's unit (points; seconds or catches for the timed events).
    pub value: f64,
    /// What it was measured from ([`crate::present`] words it).
    pub basis: Basis,
}

/// What a part of a score was measured from: the numbers; [`crate::present`] has the words.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Basis {
    /// The flight's range (m): Aussie Round's distance points.
    Range {
        /// The range (m).
        range_m: f64,
    },
    /// Where it came back for accuracy points: caught, or down untouched, this far from the
    /// centre (m; to the centimetre, as the rings' lines need).
    Ring {
        /// Caught, rather than down.
        caught: bool,
        /// The distance from the centre (m).
        distance_m: f64,
    },
    /// Whether it was caught: Aussie Round's catch points.
    Catch {
        /// Caught.
        caught: bool,
    },
    /// Caught this far from the centre (m): the timed events' flight.
    CaughtAt {
        /// The distance from the centre (m).
        distance_m: f64,
    },
    /// The run back to the bullseye, at this speed (m/s).
    RunBack {
        /// The thrower's speed (m/s).
        speed_m_s: f64,
    },
    /// The time to throw again, the thrower's (`--rethrow`), assumed.
    Rethrow,
}

/// Why a throw scores nothing in an event.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoScore {
    /// It did not pass [`Rules::min_range_m`].
    Short,
    /// Accuracy: it landed outside the last circle.
    LandedOutside,
    /// It did not come down.
    NotDown,
    /// Aussie Round: not caught, and down outside the last circle.
    NotCaughtAndOutside,
    /// Not caught.
    NotCaught,
    /// MTA: caught outside [`Rules::mta_radius_m`].
    CaughtOutside,
}

/// What a flight scores in one event.
#[derive(Debug, Clone, PartialEq)]
pub struct EventScore {
    /// The event.
    pub event: Event,
    /// The score in [`Event::unit`]; `None` when the throw does not count (Fast Catch never
    /// completes, MTA not caught inside the circle).
    pub score: Option<f64>,
    /// The parts that make it up.
    pub parts: Vec<Part>,
    /// Why it scores nothing, if it does not.
    pub zero_because: Option<NoScore>,
}

impl EventScore {
    /// The score as a number where more is better and nothing counts as 0 (Fast Catch: 0 when not
    /// completed, otherwise the time, which callers compare the other way).
    pub fn value_or_zero(&self) -> f64 {
        self.score.unwrap_or(0.0)
    }
}

/// Points for coming back `d` m from the centre: the ring's, the average of two on a line, 0
/// beyond the last circle.
pub fn ring_points(d: f64) -> f64 {
    let hw = RULES.line_half_width_m;
    for (i, &r) in RULES.ring_radius_m.iter().enumerate() {
        let inner = RULES.ring_points[i];
        if (d - r).abs() <= hw {
            let outer = RULES.ring_points.get(i + 1).copied().unwrap_or(0.0);
            return (inner + outer) / 2.0;
        }
        if d < r {
            return inner;
        }
    }
    0.0
}

/// The catch a thrower can make: the summary's catch, unless the flight was stopped in the air.
fn catch_of(s: &FlightSummary) -> Option<(f64, f64)> {
    if s.stop == StopReason::TimeLimit {
        return None;
    }
    s.catch.map(|c| (c.distance_m, c.t_s))
}

/// Where it came down, when it did.
fn landing_of(s: &FlightSummary) -> Option<f64> {
    if s.stop != StopReason::Landed {
        return None;
    }
    s.landing_distance_m
}

fn part(name: &'static str, value: f64, basis: Basis) -> Part {
    Part { name, value, basis }
}

/// The cycle after a catch `d_m` out: back to the bullseye (s).
fn run_back_s(d_m: f64) -> f64 {
    (d_m - RULES.bullseye_radius_m).max(0.0) / RULES.run_speed_m_s
}

/// What `s` scores in `event`.
pub fn score_event(event: Event, s: &FlightSummary, opts: &EventOptions) -> EventScore {
    let short = s.range_m < RULES.min_range_m && event != Event::Mta;
    let mut out = EventScore {
        event,
        score: None,
        parts: Vec::new(),
        zero_because: None,
    };
    let range = Basis::Range { range_m: s.range_m };
    match event {
        Event::Accuracy => {
            out.score = Some(0.0);
            if short {
                out.zero_because = Some(NoScore::Short);
            } else if let Some(d) = landing_of(s) {
                let p = ring_points(d);
                let ring = Basis::Ring {
                    caught: false,
                    distance_m: d,
                };
                out.parts.push(part("accuracy", p, ring));
                out.score = Some(p);
                if p == 0.0 {
                    out.zero_because = Some(NoScore::LandedOutside);
                }
            } else {
                out.zero_because = Some(NoScore::NotDown);
            }
        }
        Event::Aussie => {
            out.score = Some(0.0);
            let caught = catch_of(s);
            let back = caught.map(|c| c.0).or(landing_of(s));
            if short {
                out.zero_because = Some(NoScore::Short);
            } else if caught.is_none() && back.is_none_or(|d| d > RULES.ring_radius_m[4]) {
                out.zero_because = Some(NoScore::NotCaughtAndOutside);
            } else {
                let dist = RULES
                    .aussie_distance
                    .iter()
                    .rev()
                    .find(|(r, _)| s.range_m >= *r)
                    .map_or(0.0, |(_, p)| *p);
                out.parts.push(part("distance", dist, range));
                let catch_p = if caught.is_some() {
                    RULES.aussie_catch_points
                } else {
                    0.0
                };
                out.parts.push(part(
                    "catch",
                    catch_p,
                    Basis::Catch {
                        caught: caught.is_some(),
                    },
                ));
                let d = back.expect("caught, or down inside 10 m");
                let acc = ring_points(d);
                let ring = Basis::Ring {
                    caught: caught.is_some(),
                    distance_m: d,
                };
                out.parts.push(part("accuracy", acc, ring));
                out.score = Some(dist + catch_p + acc);
            }
        }
        Event::FastCatch | Event::Endurance => match catch_of(s) {
            Some((d, t)) if !short => {
                let back = run_back_s(d);
                out.parts
                    .push(part("flight", t, Basis::CaughtAt { distance_m: d }));
                out.parts.push(part(
                    "back to the bullseye",
                    back,
                    Basis::RunBack {
                        speed_m_s: RULES.run_speed_m_s,
                    },
                ));
                out.parts
                    .push(part("time to throw again", opts.rethrow_s, Basis::Rethrow));
                let n = RULES.fast_catch_throws as f64;
                if event == Event::FastCatch {
                    out.score = Some(n * (t + back) + (n - 1.0) * opts.rethrow_s);
                } else {
                    let cycle = t + back + opts.rethrow_s;
                    let catches = if t <= RULES.endurance_time_s {
                        ((RULES.endurance_time_s - t) / cycle).floor() + 1.0
                    } else {
                        0.0
                    };
                    out.score = Some(catches);
                }
            }
            _ => {
                out.zero_because = Some(if short {
                    NoScore::Short
                } else {
                    NoScore::NotCaught
                });
                if event == Event::Endurance {
                    out.score = Some(0.0);
                }
            }
        },
        Event::Mta => match catch_of(s) {
            Some((d, t)) if d <= RULES.mta_radius_m => {
                out.parts
                    .push(part("time aloft", t, Basis::CaughtAt { distance_m: d }));
                out.score = Some(t);
            }
            Some(_) => out.zero_because = Some(NoScore::CaughtOutside),
            None => out.zero_because = Some(NoScore::NotCaught),
        },
    }
    out
}

/// What `s` scores in every event, in [`Event::ALL`] order.
pub fn score_all(s: &FlightSummary, opts: &EventOptions) -> Vec<EventScore> {
    Event::ALL
        .iter()
        .map(|&e| score_event(e, s, opts))
        .collect()
}

/// How near a flight came to coming back past `min_range_m` (m, smaller is better, 0 for a
/// catch at the feet): a caught flight's catch distance; a flight back but not caught 1000 plus
/// how near it came relative to its range; one short of the minimum 2000 plus what it lacked.
/// Continuous enough to steer a search where a score is flat (see [`search_cost`]).
pub fn return_shape(s: &FlightSummary, min_range_m: f64) -> f64 {
    if s.range_m < min_range_m {
        return SHORT + (min_range_m - s.range_m);
    }
    if let Some((d, _)) = catch_of(s) {
        return d;
    }
    let p = &s.nearest_pass;
    let h = p.position_m[2];
    let (lo, hi) = crate::sim::summary::CATCH_BAND_M;
    let outside = (lo - h).max(h - hi).max(0.0);
    // Relative to the range: a flight straight out and down scores the same whatever its range,
    // so the search is not drawn to one that barely passes the minimum.
    MISS + 100.0 * (p.distance_m + 2.0 * outside) / s.range_m.max(1e-9)
}

/// A flight that came back but was not caught: the base of [`return_shape`].
pub const MISS: f64 = 1000.0;
/// A flight short of the minimum range: the base of [`return_shape`].
pub const SHORT: f64 = 2000.0;

/// Accuracy's search: metres of landing distance one metre short of the minimum range costs.
const ACCURACY_SHORT_WEIGHT: f64 = 2.0;

/// `x ≥ 0` squeezed into [0, 1), increasing.
fn squash(x: f64) -> f64 {
    x / (x + 100.0)
}

/// The cost a search minimises for `event` (smaller is better): minus the score, plus less than
/// one point of [`return_shape`] so that among equal scores (and where the score is a flat zero,
/// below 20 m) the nearer return wins; for Accuracy, of a flight that lands, less than one point
/// of its landing distance plus 2 m for each metre it fell short of 20 m (so between rings the
/// nearer landing wins, and a flight short of 20 m still says which way both landing and range
/// improve, rather than its range alone: the scoring throws lie on the edge of the short ones). Endurance is searched on its continuous catch rate and
/// Fast Catch on its time (plus 10 000 s and the shape when it does not complete).
pub fn search_cost(event: Event, s: &FlightSummary, opts: &EventOptions) -> f64 {
    let min_range = if event == Event::Mta {
        0.0
    } else {
        RULES.min_range_m
    };
    let shape = squash(return_shape(s, min_range));
    let e = score_event(event, s, opts);
    match event {
        // Accuracy scores where the flight lands: between rings, the nearer landing wins.
        Event::Accuracy => match landing_of(s) {
            Some(d) => {
                -e.value_or_zero()
                    + 0.99 * squash(d + ACCURACY_SHORT_WEIGHT * (min_range - s.range_m).max(0.0))
            }
            _ => -e.value_or_zero() + 0.99 * shape,
        },
        Event::Aussie => -e.value_or_zero() + 0.99 * shape,
        Event::FastCatch => match e.score {
            Some(t) => t,
            None => 10_000.0 + return_shape(s, min_range),
        },
        Event::Endurance => match catch_of(s) {
            Some((d, t)) if e.score.is_some_and(|c| c > 0.0) => {
                -(RULES.endurance_time_s + opts.rethrow_s) / (t + run_back_s(d) + opts.rethrow_s)
            }
            _ => 0.99 * shape,
        },
        Event::Mta => match e.score {
            Some(t) => -t,
            None => 0.99 * shape,
        },
    }
}

/// Whether `s` scores at all in `event` (a positive score; Fast Catch completed).
pub fn scores(event: Event, s: &FlightSummary, opts: &EventOptions) -> bool {
    score_event(event, s, opts).score.is_some_and(|v| v > 0.0)
}

/// An event's expected score over many throws.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Expected {
    /// The event.
    pub event: Event,
    /// The expected score in the event's unit (`None`: Fast Catch when no throw completes).
    pub expected: Option<f64>,
    /// The share of throws that score.
    pub scoring_share: f64,
}

/// Each event's expected score over `flights` (failed flights score nothing). Accuracy, Aussie
/// and MTA: the mean score, zeros included. Endurance: the mean rate of catches over the
/// throws' cycles, times the share caught. Fast Catch: a throw that is not caught is thrown
/// again, so five catches take 5/p throws on average at the throws' mean cycle.
pub fn expected_scores(flights: &[Option<&FlightSummary>], opts: &EventOptions) -> Vec<Expected> {
    let mut tally = ExpectedTally::new(*opts);
    for f in flights {
        tally.add(*f);
    }
    tally.finish()
}

/// The running sums behind [`expected_scores`], added a flight at a time in draw order, so a
/// scatter flown a chunk at a time ([`super::batch::fly_scatter_chunks`]) needs no more memory
/// than its chunk and gives the same bits as the whole list.
#[derive(Debug, Clone)]
pub struct ExpectedTally {
    opts: EventOptions,
    throws: usize,
    /// Per event of [`Event::ALL`]: the sum of the scores (zeros included) and how many scored.
    score_sum: [f64; Event::ALL.len()],
    scoring: [usize; Event::ALL.len()],
    /// The sum of the throws' cycles (to the catch or landing, back, and thrown again).
    cycle_sum: f64,
}

impl ExpectedTally {
    /// No flights yet.
    pub fn new(opts: EventOptions) -> ExpectedTally {
        ExpectedTally {
            opts,
            throws: 0,
            score_sum: [0.0; Event::ALL.len()],
            scoring: [0; Event::ALL.len()],
            cycle_sum: 0.0,
        }
    }

    /// One more throw's flight (`None`: the flight failed, and scores nothing).
    pub fn add(&mut self, flight: Option<&FlightSummary>) {
        let opts = &self.opts;
        self.throws += 1;
        for (k, &event) in Event::ALL.iter().enumerate() {
            let score = flight.map(|s| score_event(event, s, opts));
            let value = score.as_ref().map_or(0.0, |e| e.value_or_zero());
            self.score_sum[k] += value;
            if value > 0.0 {
                self.scoring[k] += 1;
            }
        }
        // Each throw's cycle: to the catch (or the landing) and back, then again.
        self.cycle_sum += flight.map_or(opts.rethrow_s, |s| {
            let (d, t) =
                catch_of(s).unwrap_or((s.landing_distance_m.unwrap_or(0.0), s.flight_time_s));
            t + run_back_s(d) + opts.rethrow_s
        });
    }

    /// Each event's expected score over the flights added.
    pub fn finish(&self) -> Vec<Expected> {
        let n = self.throws.max(1) as f64;
        let cycle = self.cycle_sum / n;
        let opts = &self.opts;
        Event::ALL
            .iter()
            .enumerate()
            .map(|(k, &event)| {
                let share = self.scoring[k] as f64 / n;
                let expected = match event {
                    Event::Accuracy | Event::Aussie | Event::Mta => Some(self.score_sum[k] / n),
                    Event::FastCatch => (share > 0.0)
                        .then(|| RULES.fast_catch_throws as f64 / share * cycle - opts.rethrow_s),
                    Event::Endurance => {
                        Some(share * (RULES.endurance_time_s + opts.rethrow_s) / cycle)
                    }
                };
                Expected {
                    event,
                    expected,
                    scoring_share: share,
                }
            })
            .collect()
    }
}

/// Each event's expected score over a scatter's throws (see [`expected_scores`]).
pub fn expected_over(scatter: &super::batch::Scatter, opts: &EventOptions) -> Vec<Expected> {
    let flights: Vec<Option<&FlightSummary>> = scatter
        .throws
        .iter()
        .map(|t| t.flight.as_ref().ok())
        .collect();
    expected_scores(&flights, opts)
}
