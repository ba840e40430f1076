//! Does `solve` find what a brute-force grid finds? The README's figures for the search come
//! from this harness. Run with `cargo run --release --example solve_vs_grid` (the grids alone fly
//! about 650,000 flights, minutes; `-- --starts 40` for a shorter run, `-- --design-starts 0` to
//! skip the design search; the README's figures: `-- --starts 120 --design-starts 12`).
//!
//! From a fixed seed it draws starts (spin 10–25 Hz, speed 12–22 m/s, wind 0–4 m/s, layover
//! 10–70°, angle to the wind 0–180°, aim 0–30°) on the three built-in designs and a `design new`
//! two-blader (30 cm arms, 5 cm chord, 6 mm birch ply) in turn, and for each flies
//!
//! * the grid: layover 0–90° in 5° steps × angle to the wind −180–170° in 10° steps × aim 0–30°
//!   in 5° steps (4,788 flights), the start's spin, speed and wind;
//! * `solve` with its defaults (layover, aim and angle to the wind free over their whole ranges,
//!   goal catch, the default budget), timed.
//!
//! A start is *solved* by the grid when one of its flights is caught within 0.5 m, by `solve` when
//! its best throw is; a *claim* is a search that says "found", checked by flying its throw as a
//! throw file writes it. Then the same for the accuracy event (the grid's best score against
//! `--goal accuracy`'s), and for a design value: `--free layover,wind-angle,dingle.twist` on the
//! two-bladers (the grid adds the dingle arm's twist, −4° to 4° in 1° steps, at the start's aim).
//!
//! The coarse preset (the default) throughout; times are each search's wall time in this
//! process, on the machine's threads, and (on Linux) the process's CPU time over all the searches
//! of a kind, from `/proc/self/stat` (in 10 ms ticks, so only the sum is meaningful).
//! `--grid-cache FILE` keeps the grids' answers for the catch and accuracy starts between runs
//! (they do not depend on the search).

use std::time::{Duration, Instant};

use boomsim::design::starter::StarterArgs;
use boomsim::design::{Adjustments, Design, Param};
use boomsim::sim::{FlightSummary, SimConfig, Simulator, StopReason, Throw, ThrowParam};
use boomsim::study::events::{self, Event, EventOptions};
use boomsim::study::solve::{FreeParam, Goal, Solution, SolveSpec, solve};
use boomsim::study::solve_design::{DesignFree, solve_design};
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rayon::prelude::*;

/// The grid's axes.
fn grid(design_twist: bool) -> Vec<(f64, f64, f64, f64)> {
    let mut cells = Vec::new();
    let twists: Vec<f64> = if design_twist {
        (-4..=4).map(f64::from).collect()
    } else {
        vec![0.0]
    };
    for twist in twists {
        for l in 0..=18 {
            for w in 0..36 {
                for a in 0..=6 {
                    let aim = if design_twist {
                        f64::NAN
                    } else {
                        5.0 * a as f64
                    };
                    if design_twist && a > 0 {
                        continue;
                    }
                    cells.push((5.0 * l as f64, -180.0 + 10.0 * w as f64, aim, twist));
                }
            }
        }
    }
    cells
}

struct Start {
    name: String,
    design: Design,
    throw: Throw,
}

fn starts(n: usize) -> Vec<Start> {
    let starter = StarterArgs {
        name: "new2".to_string(),
        ..StarterArgs::default()
    }
    .validate()
    .expect("design new's defaults make a design");
    let first = starter.first_throw();
    let made = Design::from_toml("design new", &starter.to_toml(&first, &[]))
        .expect("design new's design loads");
    let designs: Vec<(String, Design)> = ["classic2d", "tri3", "hex6"]
        .iter()
        .map(|n| (n.to_string(), Design::builtin(n).expect("a built-in")))
        .chain([("design-new".to_string(), made)])
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(2027);
    let mut u = move |lo: f64, hi: f64| {
        lo + (hi - lo) * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    };
    (0..n)
        .map(|i| {
            let (name, design) = &designs[i % designs.len()];
            let mut t = design.throw.unwrap_or(first);
            t.spin_hz = (u(10.0, 25.0) * 10.0).round() / 10.0;
            t.speed_m_s = (u(12.0, 22.0) * 10.0).round() / 10.0;
            t.wind_m_s = (u(0.0, 4.0) * 100.0).round() / 100.0;
            ThrowParam::Layover.set(&mut t, (u(10.0, 70.0) * 10.0).round() / 10.0);
            t.wind_angle_deg = (u(0.0, 180.0) * 10.0).round() / 10.0;
            t.aim_deg = (u(0.0, 30.0) * 10.0).round() / 10.0;
            Start {
                name: name.clone(),
                design: design.clone(),
                throw: t,
            }
        })
        .collect()
}

fn caught(s: &FlightSummary, within_m: f64) -> bool {
    s.stop != StopReason::TimeLimit && s.outcome.caught_within(within_m)
}

fn accuracy(s: &FlightSummary) -> f64 {
    events::score_event(Event::Accuracy, s, &EventOptions::default()).value_or_zero()
}

/// The grid's best over `cells` of the start: the nearest catch (m), the best accuracy score,
/// and the first cell that scores it.
fn fly_grid(
    sims: &[(f64, Simulator)],
    start: &Throw,
    cells: &[(f64, f64, f64, f64)],
) -> (f64, f64, usize) {
    cells
        .par_iter()
        .enumerate()
        .map(|(k, &(layover, wind_angle, aim, twist))| {
            let sim = &sims
                .iter()
                .find(|(t, _)| *t == twist)
                .expect("a simulator per twist")
                .1;
            let mut t = *start;
            ThrowParam::Layover.set(&mut t, layover);
            t.wind_angle_deg = wind_angle;
            if aim.is_finite() {
                t.aim_deg = aim;
            }
            match sim.fly_summary(&t) {
                Ok(s) => {
                    let d = match s.outcome {
                        boomsim::sim::Return::Caught { distance_m, .. }
                            if s.stop != StopReason::TimeLimit =>
                        {
                            distance_m
                        }
                        _ => f64::INFINITY,
                    };
                    (d, accuracy(&s), k)
                }
                Err(_) => (f64::INFINITY, 0.0, k),
            }
        })
        .reduce(
            || (f64::INFINITY, 0.0, usize::MAX),
            |a, b| {
                // The better score, the first cell among equals: the same whatever the threads.
                let best = if b.1 > a.1 || (b.1 == a.1 && b.2 < a.2) {
                    b.2
                } else {
                    a.2
                };
                (a.0.min(b.0), a.1.max(b.1), best)
            },
        )
}

/// Whether a search that says "found" made it: its throw, as a throw file holds it, flown again.
fn claim_holds(sim: &Simulator, sol: &Solution, goal: Goal) -> bool {
    let filed = Throw::from_toml("found.toml", &sol.throw.to_toml()).expect("a throw file");
    let Ok(s) = sim.fly_summary(&filed) else {
        return false;
    };
    match goal {
        Goal::Catch => caught(&s, sol.tolerance_m),
        _ => accuracy(&s) > 0.0,
    }
}

#[derive(Default)]
struct Tally {
    starts: usize,
    grid: usize,
    solve: usize,
    both: usize,
    claims: usize,
    false_claims: usize,
    times: Vec<Duration>,
    /// The process's CPU time in the searches (s), where the system tells it.
    cpu_s: Option<f64>,
    flights: Vec<usize>,
    misses: Vec<String>,
}

impl Tally {
    fn print(&mut self, what: &str, grid_words: &str) {
        self.times.sort();
        self.flights.sort();
        let median = self
            .times
            .get(self.times.len() / 2)
            .copied()
            .unwrap_or_default();
        let max = self.times.last().copied().unwrap_or_default();
        println!("{what}: {} starts", self.starts);
        println!("  grid ({grid_words}) solves {}", self.grid);
        println!(
            "  solve solves {} ({} of the grid's {}: {:.1}%)",
            self.solve,
            self.both,
            self.grid,
            100.0 * self.both as f64 / self.grid.max(1) as f64
        );
        println!(
            "  claims {} found, {} of them not made",
            self.claims, self.false_claims
        );
        println!(
            "  time median {:.0} ms, max {:.0} ms; flights median {}, max {}",
            median.as_secs_f64() * 1e3,
            max.as_secs_f64() * 1e3,
            self.flights
                .get(self.flights.len() / 2)
                .copied()
                .unwrap_or(0),
            self.flights.last().copied().unwrap_or(0)
        );
        if let Some(cpu) = self.cpu_s {
            println!(
                "  CPU time (all threads) {:.1} s in all, {:.0} ms a search on average",
                cpu,
                1e3 * cpu / self.starts.max(1) as f64
            );
        }
        for m in &self.misses {
            println!("  missed: {m}");
        }
    }
}

/// The search's verdict and the throw it ended on.
fn found_words(sol: &Solution) -> String {
    format!(
        "{}; at layover {:.1}, wind angle {:.1}, aim {:.1}",
        boomsim::present::verdict(sol),
        ThrowParam::Layover.get(&sol.throw),
        sol.throw.wind_angle_deg,
        sol.throw.aim_deg
    )
}

/// The process's CPU time so far (user and system, all threads; s), on Linux.
fn cpu_time_s() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // After the command name in parentheses: state is field 3, utime and stime fields 14 and 15.
    let rest = stat.rsplit_once(')')?.1;
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| fields.get(i - 3)?.parse::<f64>().ok();
    // /proc counts in USER_HZ, 100 a second on Linux.
    Some((ticks(14)? + ticks(15)?) / 100.0)
}

/// Adds the CPU time since `before` to `total`.
fn add_cpu(total: &mut Option<f64>, before: Option<f64>) {
    if let (Some(b), Some(a)) = (before, cpu_time_s()) {
        *total = Some(total.unwrap_or(0.0) + a - b);
    }
}

fn describe(s: &Start) -> String {
    let t = &s.throw;
    format!(
        "--design {} --spin {} --speed {} --wind {} --layover {:.1} --wind-angle {} --aim {}",
        s.name,
        t.spin_hz,
        t.speed_m_s,
        t.wind_m_s,
        ThrowParam::Layover.get(t),
        t.wind_angle_deg,
        t.aim_deg
    )
}

fn arg_text(name: &str) -> Option<String> {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .cloned()
}

fn arg(name: &str, default: usize) -> usize {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let config = SimConfig::default();
    let all = starts(arg("--starts", 120));
    let cells = grid(false);
    let mut catch = Tally::default();
    let mut acc = Tally::default();
    // `--grid-cache FILE`: the grids' answers kept between runs (they do not depend on the
    // search), one line a start.
    let cache = arg_text("--grid-cache");
    let cached: Vec<(f64, f64, usize)> = cache
        .as_ref()
        .and_then(|p| std::fs::read_to_string(p).ok())
        .map(|text| {
            text.lines()
                .filter_map(|l| {
                    let mut w = l.split(' ');
                    Some((
                        w.next()?.parse().ok()?,
                        w.next()?.parse().ok()?,
                        w.next()?.parse().ok()?,
                    ))
                })
                .collect()
        })
        .unwrap_or_default();
    let mut grids: Vec<String> = Vec::new();
    for (i, s) in all.iter().enumerate() {
        let sim = Simulator::new(&s.design.boomerang(), &config).expect("the design flies");
        let sims = [(0.0, sim)];
        let (nearest, best_points, best_cell) = match cached.get(i) {
            Some(&c) => c,
            None => fly_grid(&sims, &s.throw, &cells),
        };
        grids.push(format!("{nearest} {best_points} {best_cell}"));
        let sim = &sims[0].1;
        for (goal, tally) in [
            (Goal::Catch, &mut catch),
            (
                Goal::Event {
                    event: Event::Accuracy,
                },
                &mut acc,
            ),
        ] {
            let spec = SolveSpec::new(goal);
            let cpu = cpu_time_s();
            let began = Instant::now();
            let sol = solve(sim, &s.throw, &spec).expect("the search runs");
            tally.times.push(began.elapsed());
            add_cpu(&mut tally.cpu_s, cpu);
            tally.flights.push(sol.flights);
            tally.starts += 1;
            let (grid_ok, solve_ok) = match goal {
                Goal::Catch => (nearest <= 0.5, caught(&sol.summary, 0.5)),
                _ => {
                    let points = accuracy(&sol.summary);
                    (
                        best_points > 0.0,
                        best_points > 0.0 && points >= best_points,
                    )
                }
            };
            tally.grid += usize::from(grid_ok);
            tally.solve += usize::from(solve_ok);
            tally.both += usize::from(grid_ok && solve_ok);
            if sol.found {
                tally.claims += 1;
                tally.false_claims += usize::from(!claim_holds(sim, &sol, goal));
            }
            if grid_ok && !solve_ok {
                tally.misses.push(format!(
                    "start {i}: {} (grid {}, solve {})",
                    describe(s),
                    match goal {
                        Goal::Catch => format!("caught {nearest:.2} m"),
                        _ => {
                            let (l, w, a, _) = cells[best_cell];
                            format!("{best_points} points at layover {l}, wind angle {w}, aim {a}")
                        }
                    },
                    found_words(&sol)
                ));
            }
        }
        eprint!("\r{} of {} starts", i + 1, all.len());
    }
    eprintln!();
    if let Some(path) = cache.as_ref().filter(|_| grids.len() > cached.len()) {
        std::fs::write(path, grids.join("\n") + "\n").expect("the grid cache is written");
    }
    catch.print(
        "goal catch (layover, aim, angle to the wind free)",
        "layover 0–90° by 5°, angle to the wind by 10°, aim 0–30° by 5°: 4,788 flights",
    );
    acc.print(
        "goal accuracy (solved: a score at least the grid's best)",
        "the same cells",
    );
    let design_starts = arg("--design-starts", 40);
    if design_starts > 0 {
        design_search(&config, design_starts);
    }
}

/// `--free layover,wind-angle,dingle.twist` on the two-bladers against the grid with the
/// dingle arm's twist added.
fn design_search(config: &SimConfig, n: usize) {
    let two: Vec<Start> = starts(2 * n)
        .into_iter()
        .filter(|s| s.design.arms.len() == 2)
        .take(n)
        .collect();
    let cells = grid(true);
    let mut tally = Tally::default();
    for (i, s) in two.iter().enumerate() {
        let twist = Param::parse("dingle.twist", &s.design).expect("a dingle arm");
        let sims: Vec<(f64, Simulator)> = (-4..=4)
            .map(|v| {
                let mut tuning = Adjustments::none(s.design.arms.len());
                let mut t = s.throw;
                twist.set(&s.design, &mut t, &mut tuning, f64::from(v));
                let d = s.design.adjusted(&tuning).expect("a tuned design");
                (
                    f64::from(v),
                    Simulator::new(&d.boomerang(), config).expect("it flies"),
                )
            })
            .collect();
        let (nearest, _, _) = fly_grid(&sims, &s.throw, &cells);
        let spec = SolveSpec {
            free: [ThrowParam::Layover, ThrowParam::WindAngle]
                .iter()
                .map(|&p| FreeParam::full_range(p))
                .collect(),
            ..SolveSpec::new(Goal::Catch)
        };
        let cpu = cpu_time_s();
        let began = Instant::now();
        let found = solve_design(
            &s.design,
            &s.throw,
            config,
            &[DesignFree::full_range(twist)],
            &spec,
            &Default::default(),
            None,
        )
        .expect("the search runs");
        tally.times.push(began.elapsed());
        add_cpu(&mut tally.cpu_s, cpu);
        tally.flights.push(found.solution.flights);
        tally.starts += 1;
        let grid_ok = nearest <= 0.5;
        let solve_ok = caught(&found.solution.summary, 0.5);
        tally.grid += usize::from(grid_ok);
        tally.solve += usize::from(solve_ok);
        tally.both += usize::from(grid_ok && solve_ok);
        if found.solution.found {
            tally.claims += 1;
            let sim = Simulator::new(&found.design.boomerang(), config).expect("it flies");
            let s = sim.fly_summary(&found.solution.throw);
            tally.false_claims += usize::from(!s.is_ok_and(|s| caught(&s, spec.tolerance_m)));
        }
        if grid_ok && !solve_ok {
            tally.misses.push(format!(
                "design start {i}: {} (grid caught {nearest:.2} m, solve {})",
                describe(s),
                boomsim::present::verdict(&found.solution)
            ));
        }
        eprint!("\r{} of {} design starts", i + 1, two.len());
    }
    eprintln!();
    tally.print(
        "design value (layover, angle to the wind and dingle.twist free, aim as given)",
        "layover by 5° × angle to the wind by 10° × dingle twist −4–4° by 1°: 6,156 flights",
    );
}
