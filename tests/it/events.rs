//! Competition scoring on constructed flights, worked by hand from the rules (USBA, BAA): the
//! rings 2/4/6/8/10 m scoring 10/8/6/4/2, a landing on a line worth the average of its two
//! rings, the 20 m minimum, Aussie Round's distance, catch and accuracy points, Fast Catch's
//! and Endurance's cycle, MTA's circle; and a robust Aussie search that does at least as well
//! on average, over fresh scattered throws, as the nominal one.

use crate::common;

use boomsim::sim::{Catch, FlightSummary, Return, SimConfig, Simulator, StopReason};
use boomsim::study::batch::{Spread, normal_draws};
use boomsim::study::events::{
    Event, EventOptions, NoScore, RULES, ring_points, score_event, search_cost,
};
use boomsim::study::solve::{Goal, Robust, SolveSpec, solve};
use rayon::prelude::*;

/// A flight with range `range_m` that is caught `catch` = (distance, time) out, or lands
/// `landing_m` out, after `time_s`.
fn flight(range_m: f64, catch: Option<(f64, f64)>, landing_m: f64, time_s: f64) -> FlightSummary {
    let c = catch.map(|(d, t)| Catch {
        distance_m: d,
        t_s: t,
        position_m: [d, 0.0, 1.0],
    });
    let outcome = match c {
        Some(c) => Return::Caught {
            distance_m: c.distance_m,
            t_s: c.t_s,
        },
        None => Return::Landed {
            distance_m: landing_m,
        },
    };
    FlightSummary {
        tip_speed_ratio: 0.6,
        range_m,
        range_t_s: 2.0,
        range_point_m: [range_m, 0.0, 5.0],
        max_height_m: 6.0,
        max_height_t_s: 2.5,
        flight_time_s: time_s,
        stop: StopReason::Landed,
        landing_point_m: Some([landing_m, 0.0]),
        landing_distance_m: Some(landing_m),
        catch: c,
        outcome,
        nearest_pass: c.unwrap_or(Catch {
            distance_m: landing_m,
            t_s: time_s,
            position_m: [landing_m, 0.0, 0.0],
        }),
        final_spin_hz: 10.0,
        spin_left_fraction: 0.5,
        final_speed_m_s: 5.0,
        min_stand_up_deg: 10.0,
        min_stand_up_t_s: 3.0,
    }
}

fn score(e: Event, s: &FlightSummary) -> Option<f64> {
    score_event(e, s, &EventOptions::default()).score
}

#[test]
fn the_rings_score_ten_to_two_and_a_line_the_average_of_its_two_rings() {
    let cases = [
        (0.0, 10.0),
        (1.9, 10.0),
        (2.0, 9.0), // on the bullseye's line
        (2.1, 8.0),
        (3.99, 9.0 - 2.0), // within the line's half width of 4 m: (8 + 6) / 2
        (5.0, 6.0),
        (7.0, 4.0),
        (9.0, 2.0),
        (10.0, 1.0), // on the outer line: (2 + 0) / 2
        (10.1, 0.0),
        (30.0, 0.0),
    ];
    for (d, points) in cases {
        assert_eq!(ring_points(d), points, "{d} m out");
    }
    assert_eq!(RULES.line_half_width_m, 0.025);
    assert_eq!(ring_points(4.0 + 0.026), 6.0, "just off the 4 m line");
}

#[test]
fn accuracy_needs_twenty_metres_and_a_landing_and_ignores_the_catch() {
    let landed = flight(25.0, None, 3.0, 6.0);
    assert_eq!(score(Event::Accuracy, &landed), Some(8.0));
    let short = flight(19.9, None, 1.0, 4.0);
    let e = score_event(Event::Accuracy, &short, &EventOptions::default());
    assert_eq!(e.score, Some(0.0));
    assert_eq!(e.zero_because, Some(NoScore::Short));
    assert_eq!(
        boomsim::present::event_row(&e).value,
        "0 points (did not pass 20 m)"
    );
    // Untouched: a pass through the catch band does not count, where it lands does.
    let caught = flight(25.0, Some((0.5, 5.8)), 7.0, 6.0);
    assert_eq!(score(Event::Accuracy, &caught), Some(4.0));
    // Exactly 20 m passes the 20 m line.
    assert_eq!(
        score(Event::Accuracy, &flight(20.0, None, 1.0, 5.0)),
        Some(10.0)
    );
}

#[test]
fn aussie_round_adds_distance_catch_and_accuracy_points() {
    // 43 m out, caught 3 m from the centre: 4 + 4 + 8.
    let e = score_event(
        Event::Aussie,
        &flight(43.0, Some((3.0, 7.0)), 5.0, 7.5),
        &EventOptions::default(),
    );
    assert_eq!(e.score, Some(16.0));
    let parts: Vec<(&str, f64)> = e.parts.iter().map(|p| (p.name, p.value)).collect();
    assert_eq!(
        parts,
        [("distance", 4.0), ("catch", 4.0), ("accuracy", 8.0)]
    );
    // The perfect throw: past 50 m, caught in the bullseye.
    assert_eq!(
        score(Event::Aussie, &flight(50.0, Some((1.0, 8.0)), 3.0, 8.5)),
        Some(20.0)
    );
    assert_eq!(Event::Aussie.max_points(), Some(20.0));
    // 29.9 m: no distance points; not caught, lands 5 m out: accuracy only.
    assert_eq!(
        score(Event::Aussie, &flight(29.9, None, 5.0, 6.0)),
        Some(6.0)
    );
    // Not caught and down outside 10 m: zero, whatever the distance.
    assert_eq!(
        score(Event::Aussie, &flight(55.0, None, 12.0, 6.0)),
        Some(0.0)
    );
    // Caught 15 m out: catch and distance count, accuracy does not.
    assert_eq!(
        score(Event::Aussie, &flight(35.0, Some((15.0, 6.0)), 16.0, 6.5)),
        Some(6.0)
    );
    // Short of 20 m: zero, even caught at the feet.
    assert_eq!(
        score(Event::Aussie, &flight(19.0, Some((0.1, 5.0)), 0.5, 5.5)),
        Some(0.0)
    );
}

#[test]
fn fast_catch_and_endurance_count_the_cycle_with_the_stated_time_to_throw_again() {
    // Caught 6 m out after 4 s: 1 s back to the bullseye's edge at 4 m/s; 1.5 s to throw again.
    let s = flight(22.0, Some((6.0, 4.0)), 8.0, 4.5);
    let opts = EventOptions { rethrow_s: 1.5 };
    let fc = score_event(Event::FastCatch, &s, &opts).score.unwrap();
    common::assert_close("Fast Catch", fc, 5.0 * (4.0 + 1.0) + 4.0 * 1.5, 1e-12);
    // Catches at 4, 10.5, 17, … s: (300 − 4) / 6.5 = 45.5 → 45 more, 46 in all.
    assert_eq!(score_event(Event::Endurance, &s, &opts).score, Some(46.0));
    let slower = EventOptions { rethrow_s: 3.0 };
    assert!(score_event(Event::FastCatch, &s, &slower).score.unwrap() > fc);
    // Not caught: Fast Catch never completes, Endurance scores none.
    let dropped = flight(22.0, None, 1.0, 4.5);
    assert_eq!(score(Event::FastCatch, &dropped), None);
    assert_eq!(score(Event::Endurance, &dropped), Some(0.0));
    // Short of 20 m: neither counts.
    let short = flight(15.0, Some((0.5, 3.0)), 1.0, 3.5);
    assert_eq!(score(Event::FastCatch, &short), None);
    assert_eq!(score(Event::Endurance, &short), Some(0.0));
}

#[test]
fn mta_times_the_catch_inside_the_circle_with_no_twenty_metre_minimum() {
    assert_eq!(
        score(Event::Mta, &flight(12.0, Some((30.0, 21.5)), 31.0, 22.0)),
        Some(21.5)
    );
    assert_eq!(
        score(Event::Mta, &flight(60.0, Some((50.5, 30.0)), 51.0, 31.0)),
        None
    );
    assert_eq!(score(Event::Mta, &flight(12.0, None, 3.0, 22.0)), None);
    // A flight stopped by the time limit is still in the air: not caught.
    let mut aloft = flight(12.0, Some((4.0, 10.0)), 3.0, 15.0);
    aloft.stop = StopReason::TimeLimit;
    assert_eq!(score(Event::Mta, &aloft), None);
    assert_eq!(score(Event::Aussie, &aloft), Some(0.0));
}

#[test]
fn below_twenty_metres_the_search_cost_still_points_outward_and_home() {
    // Both score 0 Aussie points; the one nearer 20 m costs less, so a search moves on.
    let opts = EventOptions::default();
    let nearer = search_cost(
        Event::Aussie,
        &flight(18.0, Some((1.0, 5.0)), 1.0, 5.0),
        &opts,
    );
    let farther = search_cost(
        Event::Aussie,
        &flight(12.0, Some((1.0, 5.0)), 1.0, 5.0),
        &opts,
    );
    assert!(nearer < farther, "{nearer} vs {farther}");
    // Any point beats none; within equal points the nearer catch wins.
    let one = search_cost(Event::Aussie, &flight(22.0, None, 9.99, 6.0), &opts);
    assert!(one < nearer.min(farther));
    let a = search_cost(
        Event::Aussie,
        &flight(22.0, Some((0.2, 6.0)), 1.0, 6.0),
        &opts,
    );
    let b = search_cost(
        Event::Aussie,
        &flight(22.0, Some((1.5, 6.0)), 1.0, 6.0),
        &opts,
    );
    assert!(a < b && b < one);
}

#[test]
fn a_robust_aussie_solution_scores_at_least_the_nominal_one_on_fresh_scattered_throws() {
    let d = common::design("classic2d");
    let sim = Simulator::new(&d.boomerang(), &SimConfig::default()).unwrap();
    let start = d.throw.unwrap();
    let goal = Goal::Event {
        event: Event::Aussie,
    };
    let nominal = solve(&sim, &start, &SolveSpec::new(goal)).unwrap();
    let mut spec = SolveSpec::new(goal);
    spec.robust = Some(Robust::default());
    spec.max_flights = SolveSpec::DEFAULT_ROBUST_CANDIDATES * spec.flights_per_candidate();
    let robust = solve(&sim, &start, &spec).unwrap();
    // 1000 fresh throws: another seed than the search's.
    let spread = Spread::default();
    let draws = normal_draws(1000, 20_261_217);
    let mean = |t| {
        let total: f64 = draws
            .par_iter()
            .map(|z| {
                sim.fly_summary(&spread.apply(t, z))
                    .map_or(0.0, |s| score(Event::Aussie, &s).unwrap_or(0.0))
            })
            .collect::<Vec<f64>>()
            .iter()
            .sum();
        total / draws.len() as f64
    };
    let (m_robust, m_nominal) = (mean(&robust.throw), mean(&nominal.throw));
    assert!(
        m_robust >= m_nominal,
        "expected Aussie points: robust {m_robust:.3}, nominal {m_nominal:.3}"
    );
}
