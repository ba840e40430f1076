//! `boomsim compare`: one throw flown with Hess's model and with the rigid body; their summaries
//! side by side, and how far the two paths part (text or JSON).

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use serde::Serialize;

use super::scenario::{InflowArg, Scenario, ScenarioArgs};
use crate::input::fmt_num;
use crate::present::settings_words;
use crate::present::summary_rows;
use crate::sim::compare::{Comparison, PARTED_M, Separation, compare};
use crate::sim::{FlightSummary, Inflow, Model, SimConfig, SimError, Throw, rigid};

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
#[derive(Debug, Clone, Default, Args)]
pub struct CompareArgs {
    /// The design and throw; the step options (--preset, --dt, --phases, --refresh,
    /// --integrator) are Hess's, the environment (--gravity, --air-density, --t-max) both's.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The arm wake of Hess's side only (overrides --inflow there).
    #[arg(long, value_enum)]
    pub hess_inflow: Option<InflowArg>,
    /// The arm wake of the rigid side only (overrides --inflow there).
    #[arg(long, value_enum)]
    pub rigid_inflow: Option<InflowArg>,
    /// The rigid model's time step (s).
    #[arg(long, value_name = "S", default_value_t = rigid::DEFAULT_DT_S, allow_negative_numbers = true)]
    pub rigid_dt: f64,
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
        super::output::refuse_folder("compare", out, "compare.txt")?;
    }
    let format = super::output::choose_format("compare", args.format, out, CompareFormat::Text)?;
    if args.scenario.model.is_some() {
        bail!("`compare` flies the throw with both models: leave out --model");
    }
    if !SimConfig::DT_S.contains(args.rigid_dt) {
        bail!(
            "command line: `--rigid-dt` = {} is out of range: allowed {}",
            fmt_num(args.rigid_dt),
            SimConfig::DT_S.describe("s")
        );
    }
    let scenario = args.scenario.resolve()?;
    if let Err(SimError::SpinNotResolved {
        steps_per_revolution,
        min_steps,
        max_dt_s,
        ..
    }) = rigid::check_time_step(&scenario.throw, args.rigid_dt)
    {
        bail!(
            "`--rigid-dt` = {} s is too coarse for the rigid-body model: it gives {} steps per revolution at the release spin of {} Hz, and the model needs at least {}: use --rigid-dt {} s or less",
            fmt_num(args.rigid_dt),
            crate::sim::short_of(steps_per_revolution, min_steps),
            fmt_num(scenario.throw.spin_hz),
            fmt_num(min_steps),
            fmt_num(max_dt_s)
        );
    }
    // The rigid body's work is bounded by `--rigid-dt`, not `--dt`: say so in the advice.
    let rigid_config = SimConfig {
        dt_s: args.rigid_dt,
        t_max_s: scenario.config.t_max_s,
        ..SimConfig::rigid()
    };
    if let Err(e @ (SimError::TooManySteps { .. } | SimError::TooMuchWork { .. })) =
        crate::sim::Simulator::new(&scenario.boomerang(), &rigid_config)
    {
        bail!(
            "for the rigid body, {}",
            e.to_string().replace("--dt", "--rigid-dt")
        );
    }
    let inflow = scenario.config.inflow;
    let sides = (
        args.hess_inflow.map_or(inflow, Inflow::from),
        args.rigid_inflow.map_or(inflow, Inflow::from),
    );
    let comparison = fly_both(&scenario, Some(args.rigid_dt), sides)?;
    let text = match format {
        CompareFormat::Text => text_report(&scenario, &comparison),
        CompareFormat::Json => json_report(&scenario, &comparison)?,
    };
    match &args.out {
        // Its folder created if missing, as for every command's --out.
        Some(path) => {
            super::output::write_out_saying(Path::new(path), |w| w.write_all(text.as_bytes()))
        }
        None => super::output::print(&text),
    }
}

/// The scenario's throw with both models in the scenario's environment: Hess's steps from the
/// scenario (the coarse preset when the scenario is the rigid model's), the rigid body at
/// `rigid_dt_s` (the scenario's Δt when it is the rigid model's); the arm wake of each side
/// from `inflow` (Hess's, the rigid body's).
pub(super) fn fly_both(
    scenario: &Scenario,
    rigid_dt_s: Option<f64>,
    inflow: (Inflow, Inflow),
) -> Result<Comparison> {
    let (hess, rigid_dt_s) = match scenario.config.model {
        Model::Hess => (scenario.config, rigid_dt_s.unwrap_or(rigid::DEFAULT_DT_S)),
        Model::Rigid => (
            SimConfig {
                t_max_s: scenario.config.t_max_s,
                gravity_m_s2: scenario.config.gravity_m_s2,
                air_density_kg_m3: scenario.config.air_density_kg_m3,
                min_range_m: scenario.config.min_range_m,
                ..SimConfig::default()
            },
            rigid_dt_s.unwrap_or(scenario.config.dt_s),
        ),
    };
    let rigid = SimConfig {
        dt_s: rigid_dt_s,
        ..SimConfig {
            t_max_s: hess.t_max_s,
            gravity_m_s2: hess.gravity_m_s2,
            air_density_kg_m3: hess.air_density_kg_m3,
            min_range_m: hess.min_range_m,
            ..SimConfig::rigid()
        }
    };
    let hess = SimConfig {
        inflow: inflow.0,
        ..hess
    };
    let rigid = SimConfig {
        inflow: inflow.1,
        ..rigid
    };
    Ok(compare(
        &scenario.boomerang(),
        &scenario.throw,
        &hess,
        &rigid,
    )?)
}

/// The separation in words: the largest, and when the paths first part by 1 m.
pub fn describe_separation(s: &Separation) -> [String; 2] {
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

fn text_report(s: &Scenario, c: &Comparison) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "design   {} ({})", s.design.name, s.design_source);
    let _ = writeln!(out, "throw    {}", s.throw.describe());
    let _ = writeln!(out, "hess     {}", settings_words(&c.hess_config));
    let _ = writeln!(out, "rigid    {}", settings_words(&c.rigid_config));
    let _ = writeln!(out);
    let (hess, rigid) = (summary_rows(&c.hess), summary_rows(&c.rigid));
    let width = hess
        .iter()
        .map(|r| r.value.chars().count())
        .max()
        .unwrap_or(0)
        + 3;
    let _ = writeln!(out, "{:<17}{:<width$}rigid body", "", "Hess");
    for (h, r) in hess.iter().zip(&rigid) {
        let _ = writeln!(out, "{:<17}{:<width$}{}", h.label, h.value, r.value);
    }
    let _ = writeln!(
        out,
        "{:<17}{:.2} (the same throw for both)",
        "ωR/Vc at release", c.hess.summary.tip_speed_ratio
    );
    let _ = writeln!(out);
    let [largest, parted] = describe_separation(&c.separation);
    let _ = writeln!(out, "paths    {largest}");
    let _ = writeln!(out, "         {parted}");
    out
}

#[derive(Serialize)]
struct ModelJson<'a> {
    config: &'a SimConfig,
    summary: &'a FlightSummary,
}

#[derive(Serialize)]
struct JsonReport<'a> {
    design: &'a str,
    design_source: &'a str,
    throw: &'a Throw,
    hess: ModelJson<'a>,
    rigid: ModelJson<'a>,
    separation: &'a Separation,
}

fn json_report(s: &Scenario, c: &Comparison) -> Result<String> {
    let report = JsonReport {
        design: &s.design.name,
        design_source: &s.design_source,
        throw: &s.throw,
        hess: ModelJson {
            config: &c.hess_config,
            summary: &c.hess.summary,
        },
        rigid: ModelJson {
            config: &c.rigid_config,
            summary: &c.rigid.summary,
        },
        separation: &c.separation,
    };
    let mut text = serde_json::to_string_pretty(&report)?;
    text.push('\n');
    Ok(text)
}
