//! `boomsim scatter`: fly N throws scattered around a throw as a thrower scatters them, and report
//! the share that comes back, the share caught within 2 and 5 m, inside the 10 m circle and fallen
//! short, and the landing spread; as text, CSV (every throw), JSON, or a PNG/SVG of the landing
//! and catch points over the field. The spread options are shared with `map --value forgiveness`
//! and `simulate --scatter`.

use std::fmt::Write as _;
use std::io::{self, Write};
use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use serde::Serialize;

use super::common::{
    EventArgs, SpreadArgs, file_stem, fly_with_progress, outcome_word, parse_figure_size,
    run_batch, summary_cells, summary_header,
};
use super::output;
use super::scenario::ScenarioArgs;
use crate::render::scatter::ScatterFigure;
use crate::render::{FigureSize, Render, font};
use crate::sim::Simulator;
use crate::study::batch::{self, Forgiveness, Scatter, ScatterStats};
use crate::study::events;
use crate::throw::{Throw, ThrowParam};

/// Output formats of `scatter`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum ScatterFormat {
    /// The shares and the landing spread.
    #[default]
    Text,
    /// Every throw with its outcome.
    Csv,
    /// The shares, the spread and every throw.
    Json,
    /// The landing and catch points over the field.
    Png,
    /// The same as SVG.
    Svg,
    /// The same as a one-page PDF (vector, DejaVu Sans embedded).
    Pdf,
}

/// Options of `boomsim scatter`.
#[derive(Debug, Clone, Args)]
pub struct ScatterArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub spread: SpreadArgs,
    /// How many scattered throws to fly. The old `-n N` is read too, with a note, in this
    /// release only.
    #[arg(long, value_name = "N", default_value_t = batch::DEFAULT_SCATTER_THROWS as u64,
        allow_negative_numbers = true, value_parser = super::counts::count(1, batch::MAX_FLIGHTS as u64))]
    pub throws: u64,
    /// The old spelling of `--throws` (hidden).
    #[arg(short = 'n', value_name = "N", hide = true, conflicts_with = "throws",
        allow_negative_numbers = true, value_parser = super::counts::count(1, batch::MAX_FLIGHTS as u64))]
    pub old_throws: Option<u64>,
    /// Output format [default: the --out file's extension, else text].
    #[arg(long, short = 'f', value_enum)]
    pub format: Option<ScatterFormat>,
    /// Write to this file (atomically). PNG, SVG and PDF default to output/DESIGN-scatter.EXT.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Image size: pixels, WIDTHxHEIGHT (1200x900), or a printed size in inches, centimetres or
    /// millimetres (3.4x2.55in, 8.6x6.5cm, 86x65mm): the SVG and PDF come out at that size,
    /// every text at least 7 pt, laid out at 150 pixels to the inch (the PNG's pixels).
    #[arg(long, value_name = "WxH", default_value = "1200x900", value_parser = parse_figure_size, allow_hyphen_values = true)]
    pub size: FigureSize,
    #[command(flatten)]
    pub events: EventArgs,
}

/// The counts, the landing spread and each event's expected score of the scatter `spec` around
/// `throw`, drawn and flown a chunk at a time (memory bounded whatever the count), with a
/// progress bar.
fn stats_and_expected_with_progress(
    sim: &Simulator,
    throw: &Throw,
    spec: &Forgiveness,
    event_options: events::EventOptions,
) -> Result<(ScatterStats, Vec<events::Expected>)> {
    let mut tally = events::ExpectedTally::new(event_options);
    let stats = run_batch(spec.throws, |control| {
        batch::fly_scatter_chunks(
            sim,
            throw,
            spec,
            control,
            batch::SCATTER_CHUNK,
            |_, chunk| {
                for t in chunk {
                    tally.add(t.flight.as_ref().ok());
                }
                true
            },
        )
    })?;
    Ok((stats, tally.finish()))
}

/// Runs `scatter`.
pub fn run(args: &ScatterArgs) -> Result<()> {
    if let Some(out) = args.out.as_deref() {
        output::refuse_folder("scatter", out, "scatter.csv", "")?;
    }
    let format = output::choose_format(
        "scatter",
        args.format,
        args.out.as_deref(),
        ScatterFormat::Text,
    )?;
    let throws = match args.old_throws {
        Some(n) => {
            output::deprecated(
                &format!("scatter -n {n}"),
                &format!("scatter --throws {n}"),
                "",
            );
            n
        }
        None => args.throws,
    };
    let scenario = args.scenario.resolve()?;
    let keeps_all = matches!(
        format,
        ScatterFormat::Json | ScatterFormat::Png | ScatterFormat::Svg | ScatterFormat::Pdf
    );
    if keeps_all && throws > batch::MAX_KEPT_THROWS as u64 {
        bail!(
            "command line: `--throws` = {} is too many for `--format {}`, which holds every throw in memory: at most {} (text and csv take up to {}, a chunk at a time)",
            throws,
            format_name(format),
            batch::MAX_KEPT_THROWS,
            batch::MAX_FLIGHTS
        );
    }
    let spec = args.spread.forgiveness(throws)?;
    let boomerang = scenario.design.boomerang();
    let sim = Simulator::new(&boomerang, &scenario.config)?;
    let event_options = args.events.options()?;
    let bytes = match format {
        ScatterFormat::Text => {
            let (stats, expected) =
                stats_and_expected_with_progress(&sim, &scenario.throw, &spec, event_options)?;
            text_report(&scenario, &spec, &stats, &expected).into_bytes()
        }
        ScatterFormat::Csv => {
            let write = |w: &mut dyn Write| write_csv(w, &sim, &scenario.throw, &spec);
            return match args.out.as_deref() {
                Some(path) => output::write_out_saying(path, write),
                None => output::write_stdout(write),
            };
        }
        ScatterFormat::Json => {
            let scatter = fly_with_progress(&sim, &scenario.throw, &spec)?;
            let expected = events::expected_over(&scatter, &event_options);
            json_report(&scenario, &scatter, &scatter.stats(), &expected)?.into_bytes()
        }
        ScatterFormat::Png | ScatterFormat::Svg | ScatterFormat::Pdf => {
            let base = sim.fly(&scenario.throw)?;
            let scatter = fly_with_progress(&sim, &scenario.throw, &spec)?;
            let stats = scatter.stats();
            font::register();
            let figure = ScatterFigure {
                design_name: &scenario.design.name,
                config: &scenario.config,
                scatter: &scatter,
                stats: &stats,
                base: &base,
            };
            match format {
                ScatterFormat::Png => figure.png(&args.size)?,
                ScatterFormat::Pdf => figure.pdf(&args.size)?,
                _ => figure.svg(&args.size)?.into_bytes(),
            }
        }
    };
    output::write_report(
        args.out.as_deref(),
        matches!(
            format,
            ScatterFormat::Png | ScatterFormat::Svg | ScatterFormat::Pdf
        ),
        &format_name(format),
        || format!("{}-scatter", file_stem(&scenario.design.name)),
        &bytes,
    )
}

fn format_name(f: ScatterFormat) -> String {
    f.to_possible_value()
        .map_or_else(String::new, |v| v.get_name().to_string())
}

fn text_report(
    s: &crate::scenario::Scenario,
    spec: &Forgiveness,
    stats: &ScatterStats,
    expected: &[events::Expected],
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "design   {} ({})",
        crate::present::named_for_hand(&s.design.name, s.design.hand),
        s.design_source
    );
    let _ = writeln!(out, "throw    {}", crate::present::throw_words(&s.throw));
    let _ = writeln!(
        out,
        "scatter  {} throws, seed {}: {}",
        spec.throws,
        spec.seed,
        crate::present::spread_words(&spec.spread)
    );
    let _ = writeln!(
        out,
        "model    {}",
        crate::present::settings_words(&s.config)
    );
    let _ = writeln!(out);
    let _ = writeln!(out, "{}", crate::present::comes_back_line(stats, spec));
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "caught within 2 m    {}",
        crate::present::share_words(&stats.caught_within_2m)
    );
    let _ = writeln!(
        out,
        "caught within 5 m    {}",
        crate::present::share_words(&stats.caught_within_5m)
    );
    let _ = writeln!(
        out,
        "landed inside 10 m   {}",
        crate::present::share_words(&stats.landed_within_10m)
    );
    let _ = writeln!(
        out,
        "fell short           {}",
        crate::present::share_words(&stats.fell_short)
    );
    if stats.failed.count > 0 {
        let _ = writeln!(
            out,
            "diverged             {}",
            crate::present::share_words(&stats.failed)
        );
    }
    match &stats.landing {
        Some(l) => {
            let _ = writeln!(
                out,
                "landing spread       {} landed; mean at X {:.1} m, Y {:.1} m ({:.1} m from the thrower); 1-σ ellipse {:.1} × {:.1} m, long axis at {}° from X",
                l.landed,
                l.mean_m[0],
                l.mean_m[1],
                l.mean_m[0].hypot(l.mean_m[1]),
                l.sigma_major_m,
                l.sigma_minor_m,
                crate::units::fixed(l.major_axis_deg, 0)
            );
        }
        None => {
            let _ = writeln!(out, "landing spread       fewer than two throws landed");
        }
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "expected score over the scatter, each event (rules: docs/solve-and-events.md)"
    );
    for e in expected {
        let _ = writeln!(
            out,
            "{:<21}{}",
            e.event.label(),
            crate::present::expected_words(e)
        );
    }
    out
}

/// Flies the scatter a chunk at a time and writes every throw as a CSV row as its chunk lands:
/// memory is bounded by the chunk, whatever the count.
fn write_csv(
    w: &mut dyn Write,
    sim: &Simulator,
    throw: &Throw,
    spec: &Forgiveness,
) -> io::Result<()> {
    let mut head = String::from("throw,");
    for p in ThrowParam::ALL {
        let _ = write!(head, "{},", p.field());
    }
    let _ = writeln!(head, "{}", summary_header());
    w.write_all(head.as_bytes())?;
    let mut failed = None;
    let flown = run_batch(spec.throws, |control| {
        batch::fly_scatter_chunks(
            sim,
            throw,
            spec,
            control,
            batch::SCATTER_CHUNK,
            |first, chunk| {
                let mut rows = String::new();
                for (k, t) in chunk.iter().enumerate() {
                    let _ = write!(rows, "{},", first + k);
                    for p in ThrowParam::ALL {
                        let _ = write!(rows, "{},", p.get(&t.throw));
                    }
                    let _ = writeln!(rows, "{}", summary_cells(&t.flight));
                }
                match w.write_all(rows.as_bytes()) {
                    Ok(()) => true,
                    Err(e) => {
                        failed = Some(e);
                        false
                    }
                }
            },
        )
    });
    if let Some(e) = failed {
        return Err(e);
    }
    flown
        .map(|_| ())
        .map_err(|e| io::Error::other(format!("{e:#}")))
}

#[derive(Serialize)]
struct ThrowJson<'a> {
    throw: &'a Throw,
    outcome: &'static str,
    summary: Option<&'a crate::sim::FlightSummary>,
    error: Option<String>,
}

#[derive(Serialize)]
struct ScatterJson<'a> {
    design: &'a str,
    design_source: &'a str,
    throw: &'a Throw,
    config: &'a crate::sim::SimConfig,
    scatter: &'a Forgiveness,
    stats: &'a ScatterStats,
    expected: &'a [events::Expected],
    throws: Vec<ThrowJson<'a>>,
}

fn json_report(
    s: &crate::scenario::Scenario,
    scatter: &Scatter,
    stats: &ScatterStats,
    expected: &[events::Expected],
) -> Result<String> {
    let report = ScatterJson {
        design: &s.design.name,
        design_source: &s.design_source,
        throw: &s.throw,
        config: &s.config,
        scatter: &scatter.spec,
        stats,
        expected,
        throws: scatter
            .throws
            .iter()
            .map(|t| ThrowJson {
                throw: &t.throw,
                outcome: outcome_word(&t.flight),
                summary: t.flight.as_ref().ok(),
                error: t.flight.as_ref().err().map(|e| e.to_string()),
            })
            .collect(),
    };
    let mut text = serde_json::to_string_pretty(&report)?;
    text.push('\n');
    Ok(text)
}
