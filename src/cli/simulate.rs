//! `boomsim simulate`: fly a throw and print or write the result as text, JSON or CSV.

use std::fmt::Write as _;
use std::io;
use std::path::Path;

use anyhow::Result;
use clap::{Args, ValueEnum};
use serde::Serialize;

use super::common::{MassJson, text_report};
use super::output::write_stdout;
use super::scenario::{Scenario, ScenarioArgs};
use crate::design::Boomerang;
use crate::sim::Simulator;
use crate::sim::{Flight, Sample, SimConfig, Throw};
use crate::study::events::{self, EventScore};

/// Output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum Format {
    /// A readable summary.
    #[default]
    Text,
    /// The summary and the whole time series.
    Json,
    /// One row per time step.
    Csv,
}

/// Options of `boomsim simulate`.
#[derive(Debug, Clone, Default, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Output format [default: the --out file's extension, else text].
    #[arg(long, short = 'f', value_enum)]
    pub format: Option<Format>,
    /// Write to this file (atomically; its folder is created if missing) instead of printing.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: Option<String>,
    /// Also fly throws scattered around this one (1000, or --throws) and say in what share of
    /// them it comes back (see `boomsim scatter` for the spread options). The old `--scatter N`
    /// is read as `--throws N`, with a note, in this release only.
    #[arg(long, value_name = "N", num_args = 0..=1,
        allow_negative_numbers = true, value_parser = super::counts::count(1, crate::study::batch::MAX_FLIGHTS as u64))]
    pub scatter: Option<Option<u64>>,
    /// How many scattered throws to fly around this one (default 1000; giving it implies
    /// --scatter).
    #[arg(long, value_name = "N",
        allow_negative_numbers = true, value_parser = super::counts::count(1, crate::study::batch::MAX_FLIGHTS as u64))]
    pub throws: Option<u64>,
    #[command(flatten)]
    pub spread: super::common::SpreadArgs,
    #[command(flatten)]
    pub events: super::common::EventArgs,
    /// The flags typed (filled in after parsing).
    #[arg(skip)]
    pub given: super::common::Given,
}

/// Runs `simulate`.
pub fn run(args: &SimulateArgs) -> Result<()> {
    let out = args.out.as_deref().map(Path::new);
    if let Some(out) = out {
        super::output::refuse_folder("simulate", out, "flight.json", "")?;
    }
    let format = super::output::choose_format("simulate", args.format, out, Format::Text)?;
    let throws = scatter_throws(args)?;
    if let (None, Some(flag)) = (throws, args.given.spread_flag()) {
        anyhow::bail!(
            "command line: `{flag}` is an option of the scattered throws, and none are flown: add --throws N (or --scatter), or leave it out"
        );
    }
    if throws.is_some() && format == Format::Csv {
        anyhow::bail!(
            "command line: `{}` with `--format csv`: the CSV is the flight's time series and has no place for the share that comes back; use --format text or json (or `boomsim scatter --format csv` for every scattered throw)",
            if args.scatter.is_some() {
                "--scatter"
            } else {
                "--throws"
            }
        );
    }
    let scenario = args.scenario.resolve()?;
    let boomerang = scenario.design.boomerang();
    let sim = Simulator::new(&boomerang, &scenario.config)?;
    let flight = sim.fly(&scenario.throw)?;
    let scores = events::score_all(&flight.summary, &args.events.options()?);
    let scatter = match throws {
        Some(n) => {
            let spec = args.spread.forgiveness(n)?;
            let stats = super::common::stats_with_progress(&sim, &scenario.throw, &spec)?;
            Some((spec, stats))
        }
        None => None,
    };
    // Streamed, never built whole in memory: a long time series goes straight to its file.
    let write = |out: &mut dyn io::Write| match format {
        Format::Text => {
            let mut text = text_report(&scenario, &boomerang, &flight);
            let _ = writeln!(
                text,
                "\nevents   the flight's score in each (rules: docs/solve-and-events.md)"
            );
            for e in &scores {
                let row = crate::present::event_row(e);
                let _ = writeln!(text, "{:<17}{}", row.label, row.value);
            }
            if let Some((spec, stats)) = &scatter {
                let _ = writeln!(text, "{}", crate::present::comes_back_line(stats, spec));
            }
            out.write_all(text.as_bytes())
        }
        Format::Json => write_json(
            out,
            &scenario,
            &boomerang,
            &flight,
            &scores,
            scatter.as_ref(),
        ),
        Format::Csv => write_csv(out, &flight),
    };
    match &args.out {
        Some(path) => super::output::write_out_saying(Path::new(path), write),
        None => write_stdout(write),
    }
}

/// The throws of the scatter asked for, if any: `--throws N` (alone or with `--scatter`),
/// `--scatter` alone (1000), or the old `--scatter N`, read with a note.
fn scatter_throws(args: &SimulateArgs) -> Result<Option<u64>> {
    match (args.scatter, args.throws) {
        (Some(Some(n)), Some(_)) => anyhow::bail!(
            "command line: `--scatter {n}` and `--throws`: give the count once, as --throws N"
        ),
        (Some(Some(n)), None) => {
            super::output::deprecated(
                &format!("simulate --scatter {n}"),
                &format!("simulate --throws {n}"),
                "one name for a throw count in every command",
            );
            Ok(Some(n))
        }
        (_, Some(n)) => Ok(Some(n)),
        (Some(None), None) => Ok(Some(crate::study::batch::DEFAULT_SCATTER_THROWS as u64)),
        (None, None) => Ok(None),
    }
}

#[derive(Serialize)]
struct JsonReport<'a> {
    design: &'a str,
    design_source: &'a str,
    mass: MassJson,
    throw: &'a Throw,
    config: &'a SimConfig,
    summary: &'a crate::sim::FlightSummary,
    events: Vec<crate::present::events::ScoreSheet>,
    #[serde(skip_serializing_if = "Option::is_none")]
    scatter: Option<ScatterJson<'a>>,
    samples: &'a [crate::sim::Sample],
}

/// `simulate --scatter` in JSON: how the throws were scattered and what came of them.
#[derive(Serialize)]
struct ScatterJson<'a> {
    spread: &'a crate::study::batch::Forgiveness,
    stats: &'a crate::study::batch::ScatterStats,
}

/// The spread and the shares of `simulate --scatter`.
type ScatterResult = (
    crate::study::batch::Forgiveness,
    crate::study::batch::ScatterStats,
);

fn write_json(
    out: &mut dyn io::Write,
    s: &Scenario,
    b: &Boomerang,
    f: &Flight,
    scores: &[EventScore],
    scatter: Option<&ScatterResult>,
) -> io::Result<()> {
    let report = JsonReport {
        design: &s.design.name,
        design_source: &s.design_source,
        mass: MassJson::new(&b.mass),
        throw: &s.throw,
        config: &s.config,
        summary: &f.summary,
        events: scores.iter().map(crate::present::score_sheet).collect(),
        scatter: scatter.map(|(spread, stats)| ScatterJson { spread, stats }),
        samples: &f.samples,
    };
    // An I/O error inside serde_json comes back out as itself (a closed pipe stays one).
    serde_json::to_writer_pretty(&mut *out, &report).map_err(io::Error::from)?;
    out.write_all(b"\n")
}

fn write_csv(out: &mut dyn io::Write, f: &Flight) -> io::Result<()> {
    // The columns are the sample's own list (Sample::COLUMNS, Sample::values): a quantity added
    // to the sample is a column here too.
    writeln!(out, "{}", Sample::COLUMNS.join(","))?;
    // Time to four decimals; the rest to six, never `-0.000000` (a value that rounds to zero is
    // zero).
    let mut line = String::new();
    for s in &f.samples {
        let [t_s, rest @ ..] = s.values();
        line.clear();
        line.push_str(&format!("{t_s:.4}"));
        for v in rest {
            line.push(',');
            line.push_str(&crate::units::fixed(v, 6));
        }
        writeln!(out, "{line}")?;
    }
    Ok(())
}
