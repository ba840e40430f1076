//! `boomsim compare`: one throw flown on two sides — Hess's model and the rigid body, or one
//! model with and without the arm wake, or on two presets ([`super::sides`]) — their summaries
//! side by side, and how far the two paths part (text or JSON).

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use serde::Serialize;

use super::scenario::{Scenario, ScenarioArgs};
use super::sides::{Sides, SidesArgs, fly};
use crate::present::settings_words;
use crate::present::summary_rows;
use crate::sim::{FlightSummary, SimConfig, Throw};
use crate::study::compare::{Comparison, Separation};

/// Output formats of `compare`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum CompareFormat {
    /// Both summaries side by side and the separation of the paths.
    #[default]
    Text,
    /// The same as JSON (settings and summaries, no time series).
    Json,
}

/// Options of `boomsim compare`.
// The scenario's model flag is hidden from the help: compare flies both models, and refuses
// the flag with that reason when it is typed.
#[derive(Debug, Clone, Default, Args)]
#[command(mut_arg("model", |a| a.hide(true)))]
pub struct CompareArgs {
    /// The design and throw; the step options (--preset, --dt, --phases, --refresh,
    /// --integrator) are the Hess sides', the environment (--gravity, --air-density, --t-max)
    /// both's.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The two sides: their models, what each changes, what each is called.
    #[command(flatten)]
    pub sides: SidesArgs,
    /// Output format [default: the --out file's extension, else text].
    #[arg(long, short = 'f', value_enum)]
    pub format: Option<CompareFormat>,
    /// Write to this file (atomically) instead of printing.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: Option<String>,
}

/// Runs `compare`.
pub fn run(args: &CompareArgs) -> Result<()> {
    let out = args.out.as_deref().map(Path::new);
    if let Some(out) = out {
        super::output::refuse_folder("compare", out, "compare.txt", "")?;
    }
    let format = super::output::choose_format("compare", args.format, out, CompareFormat::Text)?;
    if args.scenario.settings.has(crate::sim::Setting::Model) {
        bail!(
            "`compare` flies the throw with both models: leave out --model (--sides A,B sets the two sides' models)"
        );
    }
    args.sides.check()?;
    let scenario = args.scenario.resolve()?;
    let sides = args.sides.resolve(&scenario)?;
    let comparison = fly(&scenario, &sides)?;
    let text = match format {
        CompareFormat::Text => text_report(&scenario, &sides, &comparison),
        CompareFormat::Json => json_report(&scenario, &sides, &comparison)?,
    };
    match &args.out {
        // Its folder created if missing, as for every command's --out.
        Some(path) => {
            super::output::write_out_saying(Path::new(path), |w| w.write_all(text.as_bytes()))
        }
        None => super::output::print(&text),
    }
}

fn text_report(s: &Scenario, sides: &Sides, c: &Comparison) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "design   {} ({})",
        crate::present::named_for_hand(&s.design.name, s.design.hand),
        s.design_source
    );
    let _ = writeln!(out, "throw    {}", crate::present::throw_words(&s.throw));
    for (key, side) in sides.keys.iter().zip(&c.sides) {
        let config = settings_words(&side.config);
        if sides.labelled() {
            let _ = writeln!(out, "{key:<9}{}: {config}", side.label);
        } else {
            let _ = writeln!(out, "{key:<9}{config}");
        }
    }
    let _ = writeln!(out);
    let [a, b] = &c.sides;
    let (rows_a, rows_b) = (summary_rows(&a.flight), summary_rows(&b.flight));
    let width = rows_a
        .iter()
        .map(|r| r.value.chars().count())
        .chain([a.label.chars().count()])
        .max()
        .unwrap_or(0)
        + 3;
    let _ = writeln!(out, "{:<17}{:<width$}{}", "", a.label, b.label);
    for (h, r) in rows_a.iter().zip(&rows_b) {
        let _ = writeln!(out, "{:<17}{:<width$}{}", h.label, h.value, r.value);
    }
    let _ = writeln!(
        out,
        "{:<17}{:.2} (the same throw for both)",
        "ωR/Vc at release", a.flight.summary.tip_speed_ratio
    );
    let _ = writeln!(out);
    let [largest, parted] = crate::present::separation_words(&c.separation);
    let _ = writeln!(out, "paths    {largest}");
    let _ = writeln!(out, "         {parted}");
    out
}

/// One side in JSON: its label (when the sides are labelled), settings and summary.
#[derive(Serialize)]
struct SideJson<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    label: Option<&'a str>,
    config: &'a SimConfig,
    summary: &'a FlightSummary,
}

/// The report, its sides as members named by their keys (`hess` and `rigid`, or `a` and `b`).
struct JsonReport<'a> {
    design: &'a str,
    design_source: &'a str,
    throw: &'a Throw,
    sides: [(&'a str, SideJson<'a>); 2],
    separation: &'a Separation,
}

impl Serialize for JsonReport<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(6))?;
        map.serialize_entry("design", self.design)?;
        map.serialize_entry("design_source", self.design_source)?;
        map.serialize_entry("throw", self.throw)?;
        for (key, side) in &self.sides {
            map.serialize_entry(key, side)?;
        }
        map.serialize_entry("separation", self.separation)?;
        map.end()
    }
}

fn json_report(s: &Scenario, sides: &Sides, c: &Comparison) -> Result<String> {
    let labelled = sides.labelled();
    let side = |i: usize| {
        (
            sides.keys[i],
            SideJson {
                label: labelled.then_some(c.sides[i].label.as_str()),
                config: &c.sides[i].config,
                summary: &c.sides[i].flight.summary,
            },
        )
    };
    let report = JsonReport {
        design: &s.design.name,
        design_source: &s.design_source,
        throw: &s.throw,
        sides: [side(0), side(1)],
        separation: &c.separation,
    };
    let mut text = serde_json::to_string_pretty(&report)?;
    text.push('\n');
    Ok(text)
}
