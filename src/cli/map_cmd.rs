//! `boomsim map`: a return map over two parameters around a throw, as a PNG (or SVG), CSV or
//! JSON (with `--value` repeated, several values of one computed map, a file each in a folder);
//! and the machinery every batch command shares: the progress bar on stderr (only on a
//! terminal, only once the work has taken a second) and Ctrl-C, which stops the flights and
//! writes nothing.
//!
//! **Shards.** `--shard K/N` computes the cells whose index `i` (row-major, the CSV's `cell`
//! column) has `i mod N = K − 1`. Every shard's CSV carries the header; the full map's CSV is the
//! header followed by all shards' rows sorted by `cell`:
//! `{ head -n 1 part-1.csv; tail -q -n +2 part-*.csv | sort -t, -k1,1n; }`.

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use serde::Serialize;

use super::common::{
    SpreadArgs, file_stem, fmt_opt, parse_figure_size, run_batch, summary_cells, summary_header,
};
use super::output;
use super::scenario::ScenarioArgs;
use crate::design::Adjustments;
use crate::render::map::MapFigure;
use crate::render::{FigureSize, Render, font};
use crate::sim::FlightSummary;
use crate::study::batch::{self, Axis, MapSpec, MapValue, ReturnMap, Shard, compute_map};

/// Output formats of `map`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum MapFormat {
    /// A picture of the map.
    #[default]
    Png,
    /// The same as SVG.
    Svg,
    /// The same as a one-page PDF (vector, DejaVu Sans embedded).
    Pdf,
    /// One row per cell: axes, value, outcome and the flight's summary numbers.
    Csv,
    /// The axes, the settings and every cell.
    Json,
}

/// Options of `boomsim map`.
#[derive(Debug, Clone, Args)]
pub struct MapArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The horizontal axis, NAME=LOW:HIGH:COUNT: a throw parameter (spin, speed, layover, aim,
    /// wind, wind-angle, height, incidence) or ARM.twist, ARM.dihedral, ARM.added-mass,
    /// ARM.tape-drag; for a plan-form design also its shape: elbow, ARM.length, ARM.chord,
    /// ARM.chord-root, ARM.chord-tip, ARM.strips-start, ARM.direction, and WEIGHT.mass,
    /// WEIGHT.along, WEIGHT.x, WEIGHT.y (ARM `all` for every arm). Default: layover ± 25°
    /// around the throw, 41 values.
    #[arg(long, value_name = "NAME=LOW:HIGH:COUNT", allow_hyphen_values = true)]
    pub x: Option<String>,
    /// The vertical axis. Default: angle to the wind ± 45° around the throw, 41 values.
    #[arg(long, value_name = "NAME=LOW:HIGH:COUNT", allow_hyphen_values = true)]
    pub y: Option<String>,
    /// What each cell shows: catch (how far from the thrower it comes back), range, time-aloft,
    /// height, landing, or forgiveness (% of scattered throws that come back). Repeat it for
    /// several maps from one computation, one file per value (DESIGN-map-VALUE.EXT) in the
    /// --out folder (default output/).
    #[arg(long = "value", value_name = "VALUE", default_value = "catch")]
    pub values: Vec<String>,
    #[command(flatten)]
    pub spread: SpreadArgs,
    /// How many scattered throws to fly around each cell for `--value forgiveness` (besides the
    /// cell's own throw).
    #[arg(long, value_name = "N", default_value_t = batch::DEFAULT_FORGIVENESS_THROWS as u64,
        allow_negative_numbers = true, value_parser = super::counts::count(0, batch::MAX_FLIGHTS as u64))]
    pub throws: u64,
    /// Output format [default: the --out file's extension, else png].
    #[arg(long, short = 'f', value_enum)]
    pub format: Option<MapFormat>,
    /// Write to this file (atomically). PNG, SVG and PDF default to output/DESIGN-map-VALUE.EXT;
    /// CSV and JSON go to standard output. With several --value, a folder.
    #[arg(long, short = 'o', value_name = "FILE|DIR")]
    pub out: Option<PathBuf>,
    /// Image size: pixels, WIDTHxHEIGHT (1200x900), or a printed size in inches, centimetres or
    /// millimetres (3.4x2.55in, 8.6x6.5cm, 86x65mm): the SVG and PDF come out at that size,
    /// every text at least 7 pt, laid out at 150 pixels to the inch (the PNG's pixels).
    #[arg(long, value_name = "WxH", default_value = "1200x900", value_parser = parse_figure_size, allow_hyphen_values = true)]
    pub size: FigureSize,
    /// Compute only every N-th cell, starting at the K-th (CSV and JSON only).
    #[arg(long, value_name = "K/N", allow_hyphen_values = true)]
    pub shard: Option<String>,
    /// The flags typed (filled in after parsing).
    #[arg(skip)]
    pub given: super::common::Given,
}

fn axis_column(axis: &Axis, design: &crate::design::Design) -> String {
    axis.param.column(design)
}

/// The map as CSV: a header, then one row per cell in index order.
pub fn csv_report(map: &ReturnMap, design: &crate::design::Design) -> String {
    let mut out = String::new();
    let forgiveness = map.spec.value == MapValue::Forgiveness;
    let _ = write!(
        out,
        "cell,ix,iy,{},{},{},{}",
        axis_column(&map.spec.x, design),
        axis_column(&map.spec.y, design),
        map.spec.value.column(),
        summary_header()
    );
    if forgiveness {
        out.push_str(",comes_back,of");
    }
    out.push('\n');
    for c in &map.cells {
        let flight = c.flight.as_ref().map(|f| f.summary).map_err(Clone::clone);
        let _ = write!(
            out,
            "{},{},{},{},{},{},{}",
            c.index,
            c.ix,
            c.iy,
            c.x,
            c.y,
            fmt_opt(c.value()),
            summary_cells(&flight)
        );
        if forgiveness {
            match c.flight.as_ref().ok().and_then(|f| f.forgiveness) {
                Some(s) => {
                    let _ = write!(out, ",{},{}", s.count, s.of);
                }
                None => out.push_str(",,"),
            }
        }
        out.push('\n');
    }
    out
}

#[derive(Serialize)]
struct AxisJson {
    name: String,
    label: String,
    unit: &'static str,
    low: f64,
    high: f64,
    count: usize,
}

impl AxisJson {
    fn new(a: &Axis, design: &crate::design::Design) -> AxisJson {
        AxisJson {
            name: a.param.name(design),
            label: a.param.label(design),
            unit: a.param.unit(),
            low: a.low,
            high: a.high,
            count: a.count,
        }
    }
}

#[derive(Serialize)]
struct CellJson<'a> {
    cell: usize,
    ix: usize,
    iy: usize,
    x: f64,
    y: f64,
    outcome: &'static str,
    value: Option<f64>,
    forgiveness: Option<batch::Share>,
    summary: Option<&'a FlightSummary>,
    error: Option<String>,
}

#[derive(Serialize)]
struct MapJson<'a> {
    design: &'a str,
    design_source: &'a str,
    throw: &'a crate::throw::Throw,
    config: &'a crate::sim::SimConfig,
    x: AxisJson,
    y: AxisJson,
    value: MapValue,
    unit: &'static str,
    forgiveness: Option<&'a batch::Forgiveness>,
    shard: Shard,
    cells: Vec<CellJson<'a>>,
}

fn json_report(map: &ReturnMap, s: &crate::scenario::Scenario) -> Result<String> {
    let report = MapJson {
        design: &s.design.name,
        design_source: &s.design_source,
        throw: &map.throw,
        config: &s.config,
        x: AxisJson::new(&map.spec.x, &s.design),
        y: AxisJson::new(&map.spec.y, &s.design),
        value: map.spec.value,
        unit: map.spec.value.unit(),
        forgiveness: (map.spec.value == MapValue::Forgiveness).then_some(&map.spec.forgiveness),
        shard: map.shard,
        cells: map
            .cells
            .iter()
            .map(|c| CellJson {
                cell: c.index,
                ix: c.ix,
                iy: c.iy,
                x: c.x,
                y: c.y,
                outcome: c.outcome(),
                value: c.value(),
                forgiveness: c.flight.as_ref().ok().and_then(|f| f.forgiveness),
                summary: c.flight.as_ref().ok().map(|f| &f.summary),
                error: c.flight.as_ref().err().map(|e| e.to_string()),
            })
            .collect(),
    };
    let mut text = serde_json::to_string_pretty(&report)?;
    text.push('\n');
    Ok(text)
}

/// The values asked for, each once, in the order given.
fn map_values(names: &[String]) -> Result<Vec<MapValue>> {
    let mut values = Vec::new();
    for name in names {
        let v: MapValue = name.parse()?;
        if !values.contains(&v) {
            values.push(v);
        }
    }
    Ok(values)
}

impl MapFormat {
    fn extension(self) -> &'static str {
        match self {
            MapFormat::Png => "png",
            MapFormat::Svg => "svg",
            MapFormat::Pdf => "pdf",
            MapFormat::Csv => "csv",
            MapFormat::Json => "json",
        }
    }
}

/// Runs `map`: one value into one file (or standard output), or several values from one
/// computation into a folder, one file each.
pub fn run(args: &MapArgs) -> Result<()> {
    let values = map_values(&args.values)?;
    let several = values.len() > 1;
    if let Some(out) = args.out.as_deref() {
        if several {
            output::refuse_file_name("map", out, "maps", "or give one --value for one file")?;
        } else {
            output::refuse_folder(
                "map",
                out,
                "map.png",
                " (a folder takes --value repeated: one file per value)",
            )?;
        }
    }
    // A folder's name says nothing of the format.
    let named_out = if several { None } else { args.out.as_deref() };
    let format = output::choose_format("map", args.format, named_out, MapFormat::Png)?;
    let scenario = args.scenario.resolve()?;
    let design = &scenario.design;
    // One map is flown for all the values: the forgiveness map when it is asked for (its cells
    // fly their own throws too), else the first value's; the others are read from its cells.
    let flown = if values.contains(&MapValue::Forgiveness) {
        MapValue::Forgiveness
    } else {
        values[0]
    };
    let mut spec = MapSpec::around(&scenario.throw, flown);
    if let Some(x) = &args.x {
        spec.x = super::syntax::axis(x, design)?;
    }
    if let Some(y) = &args.y {
        spec.y = super::syntax::axis(y, design)?;
    }
    // The release phase turns the boomerang about its spin axis at release: Hess's model
    // averages the loads over a revolution, so there it changes nothing.
    if scenario.config.model == crate::sim::Model::Hess {
        for (flag, axis) in [("--x", &spec.x), ("--y", &spec.y)] {
            if axis.param == crate::design::Param::Throw(crate::throw::ThrowParam::ReleasePhase) {
                bail!(
                    "command line: `{flag} release-phase=…` maps a value that changes nothing under Hess's model (its loads are the mean over a revolution): give --model rigid, or map another parameter"
                );
            }
        }
    }
    let throws_flag = args.given.has("throws").then(|| "--throws".to_string());
    if let (false, Some(flag)) = (
        flown == MapValue::Forgiveness,
        throws_flag.or_else(|| args.given.spread_flag()),
    ) {
        bail!(
            "command line: `{flag}` is an option of the scattered throws of `--value forgiveness`, and no --value here flies them: add --value forgiveness, or leave it out"
        );
    }
    if flown == MapValue::Forgiveness && args.throws == 0 {
        bail!("command line: `--throws` = 0: forgiveness needs at least one throw per cell");
    }
    spec.forgiveness = args.spread.forgiveness(args.throws)?;
    let shard = match &args.shard {
        Some(s) => super::syntax::shard(s)?,
        None => Shard::default(),
    };
    let image = matches!(format, MapFormat::Png | MapFormat::Svg | MapFormat::Pdf);
    if image && !shard.is_whole() {
        bail!(
            "--shard draws part of a map: use --format csv (or json) for shards and concatenate them"
        );
    }
    let tuning = Adjustments::none(design.arms.len());
    let cells = (0..spec.cells()).filter(|i| shard.has(*i)).count();
    let map = run_batch(cells * spec.flights_per_cell(), |control| {
        compute_map(
            design,
            &tuning,
            &scenario.throw,
            &scenario.config,
            &spec,
            shard,
            control,
        )
    })?;
    let stem = file_stem(&design.name);
    if !several {
        let bytes = map_bytes(&map, &scenario, format, args.size)?;
        return output::write_report(
            args.out.as_deref(),
            image,
            format.extension(),
            || format!("{stem}-map-{}", flown.name()),
            &bytes,
        );
    }
    // Every file made in memory first: a failure writes none of them.
    let mut files = Vec::with_capacity(values.len());
    for v in values {
        let shown = map
            .showing(v)
            .expect("the flown map is the forgiveness one when forgiveness is asked for");
        let name = format!("{stem}-map-{}.{}", v.name(), format.extension());
        files.push((name, map_bytes(&shown, &scenario, format, args.size)?));
    }
    let dir = args.out.clone().unwrap_or_else(|| PathBuf::from("output"));
    let created = crate::files::missing_folders(&dir);
    crate::files::prepare_folder(&dir, "the maps")?;
    let written = match crate::files::write_set_atomically(&dir, &files) {
        Ok(w) => w,
        Err(e) => {
            // A folder made for maps that could not be written is not left behind.
            crate::files::remove_empty_folders(&created);
            return Err(e);
        }
    };
    // As for one map: a figure's path is the command's output, a report's is said on stderr.
    if image {
        output::write_stdout(|out| {
            for path in &written {
                writeln!(out, "{}", path.display())?;
            }
            Ok(())
        })
    } else {
        for path in &written {
            output::eprint_line(&format!("wrote {}", path.display()));
        }
        Ok(())
    }
}

/// The file of `map` in `format`.
fn map_bytes(
    map: &ReturnMap,
    scenario: &crate::scenario::Scenario,
    format: MapFormat,
    size: FigureSize,
) -> Result<Vec<u8>> {
    let design = &scenario.design;
    Ok(match format {
        MapFormat::Csv => csv_report(map, design).into_bytes(),
        MapFormat::Json => json_report(map, scenario)?.into_bytes(),
        MapFormat::Png | MapFormat::Svg | MapFormat::Pdf => {
            font::register();
            let figure = MapFigure {
                design,
                config: &scenario.config,
                map,
            };
            match format {
                MapFormat::Png => figure.png(&size)?,
                MapFormat::Pdf => figure.pdf(&size)?,
                _ => figure.svg(&size)?.into_bytes(),
            }
        }
    })
}
