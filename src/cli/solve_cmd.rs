//! `boomsim solve`: search the throw so the boomerang comes back to the thrower's feet, from the
//! given throw (all of `simulate`'s design, throw and model options).

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Result, anyhow, bail};
use clap::{Args, ValueEnum};
use serde::Serialize;

use std::io::IsTerminal as _;
use std::sync::atomic::{AtomicBool, AtomicUsize};
use std::sync::{Arc, mpsc};

use super::scenario::{Scenario, ScenarioArgs};
use crate::design::{Design, Param};
use crate::present::{Refly, ThrowGiven, change_words, value_words};
use crate::sim::{FlightSummary, SimConfig, Simulator};
use crate::study::events::Event;
use crate::study::solve::{
    FreeParam, Goal, MAX_FREE, Robust, Solution, SolveSpec, solve_controlled,
};
use crate::study::solve_design::{DesignFree, DesignSolution, solve_design};
use crate::throw::{Throw, ThrowParam};
use crate::units::{fmt_num, trimmed, with_unit};

/// What to search for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum GoalArg {
    /// Caught as near the thrower's feet as possible (within --tolerance).
    #[default]
    Catch,
    /// The longest flight that is caught or lands within --aloft-within metres (default 20).
    TimeAloft,
    /// Accuracy: the most points for where it lands untouched.
    Accuracy,
    /// Aussie Round: the most distance, catch and accuracy points.
    Aussie,
    /// Fast Catch: the least time for five throws and catches.
    FastCatch,
    /// Endurance: the most catches in 5 minutes.
    Endurance,
    /// MTA: the longest time aloft, caught inside the 50 m circle.
    Mta,
}

impl GoalArg {
    /// The library's goal.
    fn goal(self, within_m: f64) -> Goal {
        let event = |event| Goal::Event { event };
        match self {
            GoalArg::Catch => Goal::Catch,
            GoalArg::TimeAloft => Goal::TimeAloft { within_m },
            GoalArg::Accuracy => event(Event::Accuracy),
            GoalArg::Aussie => event(Event::Aussie),
            GoalArg::FastCatch => event(Event::FastCatch),
            GoalArg::Endurance => event(Event::Endurance),
            GoalArg::Mta => event(Event::Mta),
        }
    }
}

/// Output formats of `solve`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum SolveFormat {
    /// A readable report.
    #[default]
    Text,
    /// The report as JSON.
    Json,
}

/// Options of `boomsim solve`.
#[derive(Debug, Clone, Default, Args)]
pub struct SolveArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The parameters the search may change, comma-separated: the throw's (spin, speed, layover
    /// or stand-up, aim, wind, wind-angle, height, incidence, release-phase) and the design's
    /// (ARM.twist, all.dihedral, …; a plan form's elbow, ARM.length, weight1.mass, …).
    #[arg(long, value_name = "NAMES", default_value = "layover,aim,wind-angle")]
    pub free: String,
    /// Narrow a free parameter's range, NAME=LO:HI (repeatable), e.g. layover=20:60.
    #[arg(long, value_name = "NAME=LO:HI", allow_hyphen_values = true)]
    pub bound: Vec<String>,
    /// What to search for.
    #[arg(long, value_enum, default_value = "catch")]
    pub goal: GoalArg,
    /// With --goal time-aloft: the farthest from the thrower a flight may be caught or land and
    /// still count (m; default 20). It was `solve --within`, read with a note in this release
    /// only: `--within` is the catch radius of `simulate --scatter`, `scatter` and `map`.
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    pub aloft_within: Option<f64>,
    /// The old spelling of `--aloft-within` (hidden; see [`SolveArgs::aloft_within_m`]).
    #[arg(
        long,
        value_name = "M",
        allow_hyphen_values = true,
        hide = true,
        conflicts_with = "aloft_within"
    )]
    pub within: Option<f64>,
    /// With --goal catch: stop once caught this near (m).
    #[arg(
        long,
        value_name = "M",
        default_value = "0.25",
        allow_hyphen_values = true
    )]
    pub tolerance: f64,
    /// The most flights to fly (default 1000; with --robust 150 candidates' scatters).
    #[arg(long, value_name = "N", allow_hyphen_values = true, value_parser = max_flights_value)]
    pub max_flights: Option<i64>,
    /// Maximise the expected score over a fixed, seeded scatter of the thrower's spread (the
    /// same throws for every candidate) instead of one throw's score.
    #[arg(long)]
    pub robust: bool,
    /// With --robust: how many scattered throws to fly around each candidate (default 128).
    /// The old `--robust-throws N` is read too, with a note, in this release only.
    #[arg(long, value_name = "N", requires = "robust",
        allow_negative_numbers = true, value_parser = super::counts::count(1, MAX_ROBUST_THROWS))]
    pub throws: Option<u64>,
    /// The old spelling of `--throws` (hidden).
    #[arg(long, value_name = "N", requires = "robust", hide = true, conflicts_with = "throws",
        allow_negative_numbers = true, value_parser = super::counts::count(1, MAX_ROBUST_THROWS))]
    pub robust_throws: Option<u64>,
    /// Fast Catch and Endurance: the time to throw again once back in the bullseye (s).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub rethrow: Option<f64>,
    /// Output format.
    #[arg(long, short = 'f', value_enum, default_value = "text")]
    pub format: SolveFormat,
    /// Also say how long the search took (wall time, and the process's CPU time) on standard
    /// error. The report and the --out file never carry a time: they are the same bytes for the
    /// same inputs, run after run.
    #[arg(long)]
    pub timing: bool,
    /// Write the found throw to this throw file (TOML, atomically); `simulate --throw FILE` flies it.
    /// With design values free, the tuned design file instead (its plan form kept, the found
    /// throw as its sample throw); `simulate --design FILE` flies it.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: Option<String>,
    /// The flags typed (filled in after parsing).
    #[arg(skip)]
    pub given: super::common::Given,
}

impl SolveArgs {
    /// The search these options ask for, and the design values free; every name and bound is
    /// checked.
    fn spec(&self, design: &Design) -> Result<(SolveSpec, Vec<DesignFree>)> {
        let mut free = Vec::new();
        let mut design_free: Vec<DesignFree> = Vec::new();
        let mut named: Vec<Param> = Vec::new();
        for name in self.free.split(',').filter(|n| !n.trim().is_empty()) {
            let param = param_named(name, "--free", design)?;
            if let Some(f) = named.iter().find(|f| f.overlaps(&param)) {
                bail!(
                    "--free: `{}` is named twice{}",
                    param.name(design),
                    if *f == param {
                        String::new()
                    } else {
                        format!(" (as `{}`)", f.name(design))
                    }
                );
            }
            named.push(param);
            match param {
                Param::Throw(p) => free.push(FreeParam::full_range(p)),
                p => design_free.push(DesignFree::full_range(p)),
            }
        }
        if named.is_empty() {
            bail!(
                "--free: name at least one parameter: of the throw ({}), or of the design (ARM.twist, …)",
                names()
            );
        }
        if named.len() > MAX_FREE {
            bail!(
                "--free: {} parameters are free; a search takes at most {MAX_FREE}",
                named.len()
            );
        }
        let mut bounded: Vec<Param> = Vec::new();
        for b in &self.bound {
            let (name, range) = b
                .split_once('=')
                .ok_or_else(|| anyhow!("--bound `{b}`: write NAME=LO:HI, e.g. layover=20:60"))?;
            let param = param_named(name, "--bound", design)?;
            if bounded.contains(&param) {
                bail!(
                    "--bound `{b}`: `{}` is bounded twice; give one --bound per parameter",
                    param.name(design)
                );
            }
            bounded.push(param);
            let (lo, hi) = range
                .split_once(':')
                .and_then(|(l, h)| Some((l.trim().parse().ok()?, h.trim().parse().ok()?)))
                .ok_or_else(|| anyhow!("--bound `{b}`: write NAME=LO:HI with numbers"))?;
            let not_free = || {
                anyhow!(
                    "--bound `{b}`: `{}` is not free (see --free)",
                    param.name(design)
                )
            };
            match param {
                Param::Throw(p) => {
                    let slot = free
                        .iter_mut()
                        .find(|f| f.param == p)
                        .ok_or_else(not_free)?;
                    *slot = FreeParam::bounded(p, lo, hi).map_err(|e| anyhow!("--bound: {e}"))?;
                }
                p => {
                    let slot = design_free
                        .iter_mut()
                        .find(|f| f.param == p)
                        .ok_or_else(not_free)?;
                    *slot = DesignFree::bounded(p, lo, hi, design)
                        .map_err(|e| anyhow!("--bound: {e}"))?;
                }
            }
        }
        let (within_flag, within_m) = self.aloft_within_m()?;
        self.refuse_what_the_goal_ignores()?;
        let limits = crate::input::Limits::closed(0.0, 1000.0);
        for (flag, v) in [(within_flag, within_m), ("tolerance", self.tolerance)] {
            if !limits.contains(v) {
                bail!(
                    "command line: `--{flag}` = {} is out of range: allowed {}",
                    fmt_num(v),
                    limits.describe("m")
                );
            }
        }
        let mut robust = None;
        if self.robust {
            let throws = match self.robust_throws {
                Some(n) => {
                    super::output::deprecated(
                        &format!("solve --robust-throws {n}"),
                        &format!("solve --throws {n}"),
                        "one name for a throw count in every command",
                    );
                    n
                }
                None => self.throws.unwrap_or(Robust::default().throws as u64),
            };
            robust = Some(Robust {
                // At most MAX_ROBUST_THROWS: the parser's range.
                throws: throws as usize,
                ..Robust::default()
            });
        }
        let per = robust.map_or(1, |r: Robust| r.throws as i64 + 1);
        let max_flights = self.max_flights.unwrap_or(if robust.is_some() {
            SolveSpec::DEFAULT_ROBUST_CANDIDATES as i64 * per
        } else {
            SolveSpec::DEFAULT_MAX_FLIGHTS as i64
        });
        let most = 5000 * per;
        if !(per..=most).contains(&max_flights) {
            let one = if robust.is_some() {
                " (one candidate: its throw and its --throws scattered throws)"
            } else {
                ""
            };
            bail!(
                "command line: `--max-flights` = {max_flights} is out of range: allowed at least {per}{one} and at most {most}"
            );
        }
        let event_options = super::common::event_options(self.rethrow)?;
        let spec = SolveSpec {
            free,
            goal: self.goal.goal(within_m),
            tolerance_m: self.tolerance,
            max_flights: max_flights as usize, // checked above: positive
            event_options,
            robust,
        };
        Ok((spec, design_free))
    }
}

/// `--max-flights`' text as a whole number, worded as the other count flags are (`1e12` is "not a
/// whole number", not clap's "invalid digit"); its range depends on `--robust`, checked later.
fn max_flights_value(s: &str) -> Result<i64, String> {
    let v: i128 = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a whole number"))?;
    Ok(i64::try_from(v).unwrap_or(if v < 0 { i64::MIN } else { i64::MAX }))
}

/// The most scattered throws per candidate of a robust search.
const MAX_ROBUST_THROWS: u64 = 2000;

/// The time-aloft goal's limit when none is given (m).
const DEFAULT_ALOFT_WITHIN_M: f64 = 20.0;

impl SolveArgs {
    /// `--tolerance` (how near the feet goal catch stops) and `--rethrow` (Fast Catch's and
    /// Endurance's time to throw again) change nothing under other goals: refused there, as
    /// `--aloft-within` is, rather than ignored.
    fn refuse_what_the_goal_ignores(&self) -> Result<()> {
        let goal = self
            .goal
            .to_possible_value()
            .map_or(String::new(), |v| v.get_name().to_string());
        if self.given.has("tolerance") && self.goal != GoalArg::Catch {
            bail!(
                "command line: `--tolerance` is how near the feet `--goal catch` stops; with --goal {goal} it changes nothing: leave it out"
            );
        }
        if self.rethrow.is_some() && !matches!(self.goal, GoalArg::FastCatch | GoalArg::Endurance) {
            bail!(
                "command line: `--rethrow` counts only in Fast Catch and Endurance; with --goal {goal} it changes nothing: leave it out, or give --goal fast-catch or endurance"
            );
        }
        Ok(())
    }

    /// The time-aloft goal's limit (m) and its flag as typed: `--aloft-within`, or the old
    /// `solve --within` with a note. The two meanings of `--within` coincide only with
    /// `--goal time-aloft` (both are "back within d m of the thrower"), so only there is the old
    /// spelling read; with any other goal it did nothing and is refused, as is `--aloft-within`,
    /// rather than ignored.
    fn aloft_within_m(&self) -> Result<(&'static str, f64)> {
        let time_aloft = self.goal == GoalArg::TimeAloft;
        match (self.aloft_within, self.within) {
            (None, None) => Ok(("aloft-within", DEFAULT_ALOFT_WITHIN_M)),
            (Some(v), _) if time_aloft => Ok(("aloft-within", v)),
            (Some(_), _) => bail!(
                "command line: `--aloft-within` is the limit of `--goal time-aloft`: add --goal time-aloft, or leave it out"
            ),
            (None, Some(v)) if time_aloft => {
                super::output::deprecated(
                    &format!("solve --within {}", fmt_num(v)),
                    &format!("--aloft-within {}", fmt_num(v)),
                    "`--within` is the catch radius of `simulate --scatter`, `scatter` and `map`",
                );
                Ok(("within", v))
            }
            (None, Some(_)) => bail!(
                "command line: `solve` has no `--within`: that is the catch radius of `simulate --scatter`, `scatter` and `map`; the search's goals take --tolerance (goal catch: how near the feet) and --aloft-within (goal time-aloft)"
            ),
        }
    }
}

fn names() -> String {
    ThrowParam::names()
}

/// The parameter of a registry name: the throw's, or a tuning or shape value of the design.
fn param_named(name: &str, flag: &str, design: &Design) -> Result<Param> {
    Param::parse(name, design).map_err(|e| {
        if e.0.starts_with("unknown parameter") {
            anyhow!(
                "{flag}: `{}` is not a throw parameter, nor a value of the design: {e}",
                name.trim()
            )
        } else {
            anyhow!("{flag}: {e}")
        }
    })
}

/// What `--out` writes: a TOML file (a throw file, or with design values free a design file).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum OutFile {
    Toml,
}

/// `--out` by the one rule of output formats ([`super::output::choose_format`]): a folder, or
/// an extension naming another format than TOML, is refused.
fn check_out(out: &str) -> Result<()> {
    let path = Path::new(out);
    super::output::refuse_folder("solve", path, "found.toml", "")?;
    super::output::choose_format("solve --out", None, Some(path), OutFile::Toml)?;
    Ok(())
}

/// Runs `solve`: exit status 0 only when the goal is met; otherwise the best throw found is
/// still reported (and written with --out) and the status is 1.
pub fn run(args: &SolveArgs) -> Result<()> {
    let scenario = args.scenario.resolve()?;
    let (spec, design_free) = args.spec(&scenario.design)?;
    // Hess's model averages the loads over a revolution: the release phase changes nothing.
    if scenario.config.model == crate::sim::Model::Hess
        && spec
            .free
            .iter()
            .any(|f| f.param == crate::throw::ThrowParam::ReleasePhase)
    {
        bail!(
            "command line: `--free release-phase` searches a value that changes nothing under Hess's model (its loads are the mean over a revolution): give --model rigid, or leave it out"
        );
    }
    if let Some(out) = &args.out {
        check_out(out)?;
    }
    let sim = scenario.simulator()?;
    sim.check_command_work(
        spec.max_flights,
        &format!("--max-flights {}", spec.max_flights),
        if spec.robust.is_some() {
            "use a smaller --max-flights or fewer --throws"
        } else {
            "use a smaller --max-flights"
        },
    )?;
    if !design_free.is_empty() {
        return run_design(args, &scenario, &spec, &design_free);
    }
    let cpu_before = super::common::process_cpu_time();
    let (solution, signal) = with_progress(spec.max_flights, |flights, cancel| {
        solve_controlled(&sim, &scenario.throw, &spec, flights, Some(cancel))
    });
    let solution = solution?;
    let timing = timing_line(args, &solution, cpu_before);
    if let Some(path) = &args.out {
        let text = solution.throw.to_toml();
        super::output::write_out_saying(Path::new(path), |w| w.write_all(text.as_bytes()))?;
    }
    let throw = match &args.out {
        Some(path) => ThrowGiven::File(path),
        None => ThrowGiven::Values(&solution.throw),
    };
    let refly = refly_command(&args.scenario, &scenario.config, throw, []);
    let text = match args.format {
        SolveFormat::Text => text_report(&scenario, &sim, &spec, &solution, &[], &refly),
        SolveFormat::Json => json_report(&scenario, &spec, &solution, &[], &refly)?,
    };
    super::output::print(&text)?;
    if let Some(line) = timing {
        super::output::eprint_line(&line);
    }
    stopped_by(signal, args)?;
    finish(args, &solution)
}

/// With `--timing`: the search's wall time and the CPU time the process spent in it (from
/// `cpu_before`), for standard error; never in the report, whose bytes are the same every run.
fn timing_line(
    args: &SolveArgs,
    sol: &Solution,
    cpu_before: Option<std::time::Duration>,
) -> Option<String> {
    args.timing.then(|| {
        let cpu = super::common::process_cpu_time()
            .zip(cpu_before)
            .map(|(after, before)| after.saturating_sub(before));
        crate::present::timing_words(sol.flights, sol.elapsed, cpu)
    })
}

/// Exit status 0 only when the goal was met; otherwise the verdict as the error.
fn finish(args: &SolveArgs, solution: &Solution) -> Result<()> {
    if !solution.found {
        let mut why = crate::present::verdict(solution);
        if !solution.pressed.is_empty() {
            let needs: Vec<String> = solution
                .pressed
                .iter()
                .map(crate::present::pressed_words)
                .collect();
            let _ = write!(why, "; the best throw {}", needs.join(" and "));
        }
        if let Some(path) = &args.out {
            let _ = write!(why, " (the best found is written to {path})");
        }
        bail!(why);
    }
    Ok(())
}

/// The end of its interval a found design value sits on, when that bound is narrower than the
/// parameter's range (one the maker could move).
fn at_bound(f: &DesignFree, v: f64) -> Option<crate::study::solve::Side> {
    let full = DesignFree::full_range(f.param);
    let eps = 1e-4;
    if v <= f.lo + eps && f.lo > full.lo + eps {
        Some(crate::study::solve::Side::Low)
    } else if v >= f.hi - eps && f.hi < full.hi - eps {
        Some(crate::study::solve::Side::High)
    } else {
        None
    }
}

/// `solve` with design values free: the tuned design file to `--out`.
fn run_design(
    args: &SolveArgs,
    scenario: &Scenario,
    spec: &SolveSpec,
    free: &[DesignFree],
) -> Result<()> {
    let cpu_before = super::common::process_cpu_time();
    let (found, signal) = with_progress(spec.max_flights, |flights, cancel| {
        solve_design(
            &scenario.design,
            &scenario.throw,
            &scenario.config,
            free,
            spec,
            flights,
            Some(cancel),
        )
    });
    let found: DesignSolution = found?;
    let timing = timing_line(args, &found.solution, cpu_before);
    if let Some(path) = &args.out {
        super::output::write_out_saying(Path::new(path), |w| w.write_all(found.text.as_bytes()))?;
    }
    let sim = Simulator::new(&found.design.boomerang(), &scenario.config)?;
    let design = &scenario.design;
    let lines: Vec<String> = free
        .iter()
        .zip(&found.values)
        .map(|(f, (p, from, to))| {
            let shown = |v: f64| with_unit(&format!("{v:.2}"), p.unit());
            let change = crate::present::signed_change_words(to - from, 2, p.unit());
            let bound = if at_bound(f, *to).is_some() {
                "   (at its bound)"
            } else {
                ""
            };
            format!(
                // At least one space after a long label (`dingle arm dihedral 0.00°`).
                "{:<16} {} → {}   ({change})   [{} to {}]{bound}",
                p.label(design),
                shown(*from),
                shown(*to),
                trimmed(f.lo, 3),
                trimmed(f.hi, 3)
            )
        })
        .collect();
    let refly = match &args.out {
        // The written design holds the found values and the found throw.
        Some(path) => Refly {
            design: path,
            throw: ThrowGiven::InDesign,
            tunes: Vec::new(),
            config: &scenario.config,
        }
        .simulate_command(),
        None => refly_command(
            &args.scenario,
            &scenario.config,
            ThrowGiven::Values(&found.solution.throw),
            found
                .values
                .iter()
                .map(|(p, _, v)| format!("{}={v}", p.name(design))),
        ),
    };
    let design_json: Vec<FreeJson> = free
        .iter()
        .zip(&found.values)
        .map(|(f, (p, from, to))| FreeJson {
            name: p.name(design),
            from: *from,
            to: *to,
            low: f.lo,
            high: f.hi,
            at_bound: at_bound(f, *to),
        })
        .collect();
    let text = match args.format {
        SolveFormat::Text => text_report(scenario, &sim, spec, &found.solution, &lines, &refly),
        SolveFormat::Json => json_report(scenario, spec, &found.solution, &design_json, &refly)?,
    };
    super::output::print(&text)?;
    if let Some(line) = timing {
        super::output::eprint_line(&line);
    }
    stopped_by(signal, args)?;
    finish(args, &found.solution)
}

/// Runs `work` with its cancel flag set by the first Ctrl-C (or SIGTERM, SIGHUP) instead of the
/// process ending ([`crate::files::defer_signals`]; a second ends it at once), and the batch
/// commands' progress line on stderr (a terminal only, after the first second). Returns what
/// `work` returned and the signal that stopped it, if one did.
fn with_progress<T>(
    total: usize,
    work: impl FnOnce(&AtomicUsize, &AtomicBool) -> T,
) -> (T, Option<i32>) {
    let cancel = Arc::new(AtomicBool::new(false));
    crate::files::defer_signals(cancel.clone());
    let done = AtomicUsize::new(0);
    let result = std::thread::scope(|scope| {
        let (finished, wait) = mpsc::channel::<()>();
        if std::io::stderr().is_terminal() {
            let done = &done;
            scope.spawn(move || super::common::progress(total, done, &wait));
        }
        let r = work(&done, &cancel);
        drop(finished);
        r
    });
    (result, crate::files::stop_deferring())
}

/// After a search stopped by a signal has printed (and with `--out` written) its best so far:
/// the error that ends the command with the signal's status (130 for Ctrl-C).
fn stopped_by(signal: Option<i32>, args: &SolveArgs) -> Result<()> {
    match signal {
        Some(signal) => Err(super::common::Interrupted {
            signal,
            what: match &args.out {
                Some(path) => format!("the best throw so far is shown above and written to {path}"),
                None => "the best throw so far is shown above".to_string(),
            },
        }
        .into()),
        None => Ok(()),
    }
}

/// The command that flies the found throw again with every setting that changes its result:
/// the throw file when one was written, else every throw value in full (shortest round-trip
/// form, the same bits); the tuning given, then `more` tuning values; the model settings used.
fn refly_command(
    a: &ScenarioArgs,
    config: &SimConfig,
    throw: ThrowGiven,
    more: impl IntoIterator<Item = String>,
) -> String {
    Refly {
        design: &a.design,
        throw,
        tunes: a.tune.iter().cloned().chain(more).collect(),
        config,
    }
    .simulate_command()
}

fn text_report(
    s: &Scenario,
    sim: &Simulator,
    spec: &SolveSpec,
    sol: &Solution,
    design_lines: &[String],
    refly: &str,
) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "design   {} ({})",
        crate::present::named_for_hand(&s.design.name, s.design.hand),
        s.design_source
    );
    let _ = writeln!(o, "goal     {}", crate::present::goal_words(&spec.goal));
    let fixed: Vec<String> = ThrowParam::ALL
        .iter()
        .filter(|p| !spec.free.iter().any(|f| f.param.quantity() == p.quantity()))
        .map(|p| format!("{} {}", p.label(), value_words(*p, &sol.start)))
        .collect();
    let _ = writeln!(o, "fixed    {}", fixed.join(", "));
    let _ = writeln!(o, "search   {}", crate::present::verdict(sol));
    let robust = match spec.robust {
        Some(r) => format!(
            ", each over {} scattered throws (seed {})",
            r.throws, r.seed
        ),
        None => String::new(),
    };
    let _ = writeln!(
        o,
        "         {} flights{} (Halton cover, then Nelder–Mead; {} free{robust})",
        sol.flights,
        if sol.interrupted {
            ", interrupted: the best so far"
        } else {
            ""
        },
        spec.free.len() + design_lines.len()
    );
    let _ = writeln!(o);
    for line in design_lines {
        let _ = writeln!(o, "{line}");
    }
    for f in &spec.free {
        let p = f.param;
        let bound = if sol.pressed.iter().any(|q| q.param == p) {
            "   (at its bound)"
        } else {
            ""
        };
        let _ = writeln!(
            o,
            "{:<16} {} → {}   ({})   [{} to {}]{bound}",
            p.label(),
            value_words(p, &sol.start),
            value_words(p, &sol.throw),
            change_words(p, &sol.start, &sol.throw),
            trimmed(f.lo, 3),
            trimmed(f.hi, 3),
        );
    }
    if !sol.throw.hand.is_right() {
        let _ = writeln!(
            o,
            "thrown left-handed: {} (the mirror image of the right-handed throw)",
            crate::present::launch_words(&sol.throw)
        );
    }
    if let Some(e) = &sol.event {
        let _ = writeln!(o);
        let _ = writeln!(
            o,
            "{:<17}{}",
            e.event.label(),
            crate::present::score_words(e)
        );
        for p in &e.parts {
            let _ = writeln!(
                o,
                "  {:<15}{}   ({})",
                p.name,
                fmt_num((p.value * 100.0).round() / 100.0),
                crate::present::basis_words(&p.basis)
            );
        }
        if let Some(why) = e.zero_because {
            let why = crate::present::no_score_words(why);
            let _ = writeln!(o, "  {:<15}{why}", "no score:");
        }
    }
    let _ = writeln!(o);
    let flight = sim
        .fly(&sol.throw)
        .expect("the found throw was flown by the search");
    for row in crate::present::summary_rows(&flight) {
        let _ = writeln!(o, "{:<17}{}", row.label, row.value);
    }
    let _ = writeln!(o);
    let _ = writeln!(o, "fly it with: {refly}");
    o
}

#[derive(Serialize)]
struct FreeJson {
    name: String,
    from: f64,
    to: f64,
    low: f64,
    high: f64,
    at_bound: Option<crate::study::solve::Side>,
}

#[derive(Serialize)]
struct SolveJson<'a> {
    design: &'a str,
    design_source: &'a str,
    goal: Goal,
    met: bool,
    verdict: String,
    tolerance_m: f64,
    event: Option<crate::present::events::ScoreSheet>,
    expected_score: Option<f64>,
    refly: &'a str,
    interrupted: bool,
    flights: usize,
    free: Vec<FreeJson>,
    /// The design values free (a design search only).
    #[serde(skip_serializing_if = "no_design_free")]
    design_free: &'a [FreeJson],
    needs: Vec<String>,
    start: &'a Throw,
    throw: &'a Throw,
    summary: &'a FlightSummary,
}

fn no_design_free(free: &&[FreeJson]) -> bool {
    free.is_empty()
}

fn json_report(
    s: &Scenario,
    spec: &SolveSpec,
    sol: &Solution,
    design_free: &[FreeJson],
    refly: &str,
) -> Result<String> {
    let report = SolveJson {
        design: &s.design.name,
        design_source: &s.design_source,
        goal: spec.goal,
        met: sol.found,
        verdict: crate::present::verdict(sol),
        tolerance_m: spec.tolerance_m,
        event: sol.event.as_ref().map(crate::present::score_sheet),
        expected_score: sol.expected,
        refly,
        interrupted: sol.interrupted,
        flights: sol.flights,
        free: spec
            .free
            .iter()
            .map(|f| FreeJson {
                name: f.param.name().to_string(),
                from: f.param.get(&sol.start),
                to: f.param.get(&sol.throw),
                low: f.lo,
                high: f.hi,
                at_bound: sol
                    .pressed
                    .iter()
                    .find(|p| p.param == f.param)
                    .map(|p| p.side),
            })
            .collect(),
        design_free,
        needs: sol
            .pressed
            .iter()
            .map(crate::present::pressed_words)
            .collect(),
        start: &sol.start,
        throw: &sol.throw,
        summary: &sol.summary,
    };
    let mut text = serde_json::to_string_pretty(&report)?;
    text.push('\n');
    Ok(text)
}
