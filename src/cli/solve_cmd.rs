//! `boomsim solve`: search the throw so the boomerang comes back to the thrower's feet, from the
//! given throw (all of `simulate`'s design, throw and model options).

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Result, anyhow, bail};
use clap::{Args, ValueEnum};
use serde::Serialize;

use super::scenario::{Scenario, ScenarioArgs};
use crate::design::{Design, Param};
use crate::files::write_out;
use crate::input::fmt_num;
use crate::sim::solve::{FreeParam, Goal, Solution, SolveSpec, solve};
use crate::sim::{FlightSummary, Simulator};
use crate::throw::{Throw, ThrowParam};

/// What to search for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum GoalArg {
    /// Caught as near the thrower's feet as possible.
    #[default]
    Catch,
    /// The longest flight that is caught or lands within --within metres (MTA).
    TimeAloft,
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
    /// The throw parameters the search may change, comma-separated: spin, speed, layover (or
    /// stand-up), aim, wind, wind-angle, height, incidence, release-phase.
    #[arg(long, value_name = "NAMES", default_value = "layover,aim,wind-angle")]
    pub free: String,
    /// Narrow a free parameter's range, NAME=LO:HI (repeatable), e.g. layover=20:60.
    #[arg(long, value_name = "NAME=LO:HI", allow_hyphen_values = true)]
    pub bound: Vec<String>,
    /// What to search for.
    #[arg(long, value_enum, default_value = "catch")]
    pub goal: GoalArg,
    /// With --goal time-aloft: the farthest from the thrower a flight may come back (m).
    #[arg(
        long,
        value_name = "M",
        default_value = "20",
        allow_hyphen_values = true
    )]
    pub within: f64,
    /// With --goal catch: stop once caught this near (m).
    #[arg(
        long,
        value_name = "M",
        default_value = "0.25",
        allow_hyphen_values = true
    )]
    pub tolerance: f64,
    /// The most flights to fly.
    #[arg(
        long,
        value_name = "N",
        default_value = "400",
        allow_hyphen_values = true
    )]
    pub max_flights: i64,
    /// Output format.
    #[arg(long, short = 'f', value_enum, default_value = "text")]
    pub format: SolveFormat,
    /// Write the found throw to this throw file (atomically); `simulate --throw FILE` flies it.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: Option<String>,
}

impl SolveArgs {
    /// The search these options ask for; every name and bound is checked.
    fn spec(&self, design: &Design) -> Result<SolveSpec> {
        let mut free = Vec::new();
        for name in self.free.split(',').filter(|n| !n.trim().is_empty()) {
            let param = param_named(name, "--free", design)?;
            if let Some(f) = free
                .iter()
                .find(|f: &&FreeParam| f.param.quantity() == param.quantity())
            {
                bail!(
                    "--free: `{}` is named twice{}",
                    param.name(),
                    if f.param == param {
                        String::new()
                    } else {
                        format!(" (as `{}`)", f.param.name())
                    }
                );
            }
            free.push(FreeParam::full_range(param));
        }
        if free.is_empty() {
            bail!("--free: name at least one throw parameter ({})", names());
        }
        for b in &self.bound {
            let (name, range) = b
                .split_once('=')
                .ok_or_else(|| anyhow!("--bound `{b}`: write NAME=LO:HI, e.g. layover=20:60"))?;
            let param = param_named(name, "--bound", design)?;
            let (lo, hi) = range
                .split_once(':')
                .and_then(|(l, h)| Some((l.trim().parse().ok()?, h.trim().parse().ok()?)))
                .ok_or_else(|| anyhow!("--bound `{b}`: write NAME=LO:HI with numbers"))?;
            let slot = free.iter_mut().find(|f| f.param == param).ok_or_else(|| {
                anyhow!("--bound `{b}`: `{}` is not free (see --free)", param.name())
            })?;
            *slot = FreeParam::bounded(param, lo, hi).map_err(|e| anyhow!("--bound: {e}"))?;
        }
        let limits = crate::input::Limits::closed(0.0, 1000.0);
        for (flag, v) in [("within", self.within), ("tolerance", self.tolerance)] {
            if !limits.contains(v) {
                bail!(
                    "command line: `--{flag}` = {} is out of range: allowed {}",
                    fmt_num(v),
                    limits.describe("m")
                );
            }
        }
        if !(1..=5000).contains(&self.max_flights) {
            bail!(
                "command line: `--max-flights` = {} is out of range: allowed at least 1 and at most 5000",
                self.max_flights
            );
        }
        Ok(SolveSpec {
            free,
            goal: match self.goal {
                GoalArg::Catch => Goal::Catch,
                GoalArg::TimeAloft => Goal::TimeAloft {
                    within_m: self.within,
                },
            },
            tolerance_m: self.tolerance,
            max_flights: self.max_flights as usize, // checked above: 1 to 5000
        })
    }
}

fn names() -> String {
    ThrowParam::names()
}

/// The throw parameter of a registry name. A tuning value is a parameter of the registry too,
/// but the search flies one design: it is refused with the way to explore it.
fn param_named(name: &str, flag: &str, design: &Design) -> Result<ThrowParam> {
    match Param::parse(name, design) {
        Ok(Param::Throw(p)) => Ok(p),
        Ok(p) => bail!(
            "{flag}: `{}` is a tuning value: solve searches the throw only ({}); map it with `boomsim map --x {}=LOW:HIGH:COUNT`",
            p.name(design),
            names(),
            p.name(design)
        ),
        Err(_) => Err(anyhow!(
            "{flag}: `{}` is not a throw parameter: use {}",
            name.trim(),
            names()
        )),
    }
}

/// Runs `solve`.
pub fn run(args: &SolveArgs) -> Result<()> {
    let scenario = args.scenario.resolve()?;
    let spec = args.spec(&scenario.design)?;
    let sim = scenario.simulator()?;
    let solution = solve(&sim, &scenario.throw, &spec)?;
    if solution.found
        && let Some(path) = &args.out
    {
        let text = solution.throw.to_toml();
        write_out(Path::new(path), |w| w.write_all(text.as_bytes()))?;
    }
    let text = match args.format {
        SolveFormat::Text => text_report(&scenario, &sim, &spec, &solution, args.out.as_deref()),
        SolveFormat::Json => json_report(&scenario, &spec, &solution)?,
    };
    super::output::print(&text)?;
    if !solution.found {
        let mut why = format!(
            "no throw inside the bounds {}",
            match spec.goal {
                Goal::Catch => "is caught".to_string(),
                Goal::TimeAloft { within_m } =>
                    format!("comes back within {} m", fmt_num(within_m)),
            }
        );
        if !solution.pressed.is_empty() {
            let needs: Vec<String> = solution.pressed.iter().map(|p| p.describe()).collect();
            let _ = write!(why, "; the best throw found {}", needs.join(" and "));
        }
        if args.out.is_some() {
            why.push_str(" (no throw file written)");
        }
        bail!(why);
    }
    Ok(())
}

/// A bound as a person writes it: at most three decimals.
fn short(v: f64) -> String {
    let s = format!("{v:.3}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn value(p: ThrowParam, t: &Throw) -> String {
    let unit = p.unit();
    let sep = if unit == "°" { "" } else { " " };
    format!("{:.1}{sep}{unit}", p.get(t))
}

fn text_report(
    s: &Scenario,
    sim: &Simulator,
    spec: &SolveSpec,
    sol: &Solution,
    out: Option<&str>,
) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "design   {} ({})", s.design.name, s.design_source);
    let _ = writeln!(o, "goal     {}", spec.goal.describe());
    let fixed: Vec<String> = ThrowParam::ALL
        .iter()
        .filter(|p| !spec.free.iter().any(|f| f.param.quantity() == p.quantity()))
        .map(|p| format!("{} {}", p.label(), value(*p, &sol.start)))
        .collect();
    let _ = writeln!(o, "fixed    {}", fixed.join(", "));
    let verdict = if sol.found { "found" } else { "not found" };
    let _ = writeln!(
        o,
        "search   {verdict} after {} flights in {:.0} ms (Nelder–Mead, {} free)",
        sol.flights,
        sol.elapsed.as_secs_f64() * 1e3,
        spec.free.len()
    );
    let _ = writeln!(o);
    for f in &spec.free {
        let p = f.param;
        let bound = if sol.pressed.iter().any(|q| q.param == p) {
            "   (at its bound)"
        } else {
            ""
        };
        let _ = writeln!(
            o,
            "{:<17}{} → {}   [{} to {}]{bound}",
            p.label(),
            value(p, &sol.start),
            value(p, &sol.throw),
            short(f.lo),
            short(f.hi),
        );
    }
    let _ = writeln!(o);
    let flight = sim
        .fly(&sol.throw)
        .expect("the found throw was flown by the search");
    for row in crate::present::summary_rows(&flight) {
        let _ = writeln!(o, "{:<17}{}", row.label, row.value);
    }
    if let Some(path) = out.filter(|_| sol.found) {
        let _ = writeln!(o);
        let _ = writeln!(
            o,
            "wrote {path}; fly it with: boomsim simulate --design {} --throw {path}",
            s.design_source
        );
    }
    o
}

#[derive(Serialize)]
struct FreeJson {
    name: &'static str,
    from: f64,
    to: f64,
    low: f64,
    high: f64,
    at_bound: Option<crate::sim::solve::Side>,
}

#[derive(Serialize)]
struct SolveJson<'a> {
    design: &'a str,
    design_source: &'a str,
    goal: Goal,
    found: bool,
    flights: usize,
    elapsed_ms: f64,
    free: Vec<FreeJson>,
    needs: Vec<String>,
    start: &'a Throw,
    throw: &'a Throw,
    summary: &'a FlightSummary,
}

fn json_report(s: &Scenario, spec: &SolveSpec, sol: &Solution) -> Result<String> {
    let report = SolveJson {
        design: &s.design.name,
        design_source: &s.design_source,
        goal: spec.goal,
        found: sol.found,
        flights: sol.flights,
        elapsed_ms: sol.elapsed.as_secs_f64() * 1e3,
        free: spec
            .free
            .iter()
            .map(|f| FreeJson {
                name: f.param.name(),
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
        needs: sol.pressed.iter().map(|p| p.describe()).collect(),
        start: &sol.start,
        throw: &sol.throw,
        summary: &sol.summary,
    };
    let mut text = serde_json::to_string_pretty(&report)?;
    text.push('\n');
    Ok(text)
}
