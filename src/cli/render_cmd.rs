//! `boomsim render`: simulate a flight and write its figures (PNG, SVG or PDF) into a folder, one
//! file per figure named `DESIGN-FIGURE.EXT`, printing each path written.
//!
//! Every figure is drawn in memory before the first file is written, and the set is written all
//! or nothing ([`write_set_atomically`]: staged in a temporary folder, then renamed into place
//! under a lock on the output folder), so a failure never leaves a half-written image or a partial
//! set, and concurrent renders into one folder never leave figures of different throws mixed.

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};

use super::common::{file_stem, parse_figure_size};
use super::output::write_stdout;
use super::scenario::ScenarioArgs;
use super::settings::choice_of;
use super::sides::SidesArgs;
use crate::files::{prepare_folder, remove_temporaries_on_signals, write_set_atomically};
use crate::render::{
    self, CompareReport, Figure, FigureOptions, FigureSize, FlightReport, Render, RenderError, View,
};
use crate::sim::Simulator;

/// Image formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum ImageFormat {
    /// PNG, pixels exactly reproducible.
    #[default]
    Png,
    /// SVG, the same drawing the PNG is rasterised from (text as text, in sans-serif).
    Svg,
    /// PDF, one page a figure: vector, DejaVu Sans embedded (for LaTeX reports).
    Pdf,
}

impl ImageFormat {
    fn extension(self) -> &'static str {
        match self {
            ImageFormat::Png => "png",
            ImageFormat::Svg => "svg",
            ImageFormat::Pdf => "pdf",
        }
    }
}

/// Options of `boomsim render`.
#[derive(Debug, Clone, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The two sides of the compare figure (as for `compare`).
    #[command(flatten)]
    pub sides: SidesArgs,
    /// Folder to write the figures in (created if missing).
    #[arg(long, value_name = "DIR", default_value = "output")]
    pub out: PathBuf,
    /// A figure to draw; repeat for several. Default: all seven (`compare` only when asked for).
    #[arg(long = "figure", value_name = "NAME", value_parser = choice_of::<Figure>())]
    pub figures: Vec<Figure>,
    /// Image size: pixels, WIDTHxHEIGHT (1200x900), or a printed size in inches, centimetres or
    /// millimetres (3.4x2.55in, 8.6x6.5cm, 86x65mm): the SVG and PDF come out at that size,
    /// every text at least 7 pt, laid out at 150 pixels to the inch (the PNG's pixels).
    #[arg(long, value_name = "WxH", default_value = "1200x900", value_parser = parse_figure_size, allow_hyphen_values = true)]
    pub size: FigureSize,
    /// 3-D view: tilt above the ground (degrees, 0 to 90). Only the trajectory3d figure
    /// changes with the view; every figure asked for is still drawn and rewritten (the others
    /// the same as before): give --figure trajectory3d to write the 3-D one only.
    #[arg(long, value_name = "DEG", default_value_t = View::default().pitch_deg, value_parser = parse_pitch, allow_hyphen_values = true)]
    pub pitch: f64,
    /// 3-D view: turn about the vertical (degrees; 0 looks along +X from behind the thrower,
    /// positive moves the viewpoint to the thrower's right). Like --pitch, only trajectory3d
    /// changes, but every figure asked for is rewritten.
    #[arg(long, value_name = "DEG", default_value_t = View::default().yaw_deg, value_parser = parse_yaw, allow_hyphen_values = true)]
    pub yaw: f64,
    /// Image format.
    #[arg(long, value_enum, default_value = "png")]
    pub format: ImageFormat,
}

fn parse_angle(s: &str, (lo, hi): (f64, f64)) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("`{s}` is not a number of degrees"))?;
    if !(lo..=hi).contains(&v) {
        return Err(format!("{v}° is outside {lo}° to {hi}°"));
    }
    Ok(v)
}

fn parse_pitch(s: &str) -> Result<f64, String> {
    parse_angle(s, View::PITCH_DEG)
}

fn parse_yaw(s: &str) -> Result<f64, String> {
    parse_angle(s, View::YAW_DEG)
}

/// Runs `render`.
pub fn run(args: &RenderArgs) -> Result<()> {
    super::output::refuse_file_name(
        "render",
        &args.out,
        "figures",
        "with `--figure NAME` for one figure",
    )?;
    let scenario = args.scenario.resolve()?;
    let boomerang = scenario.design.boomerang();
    let flight = Simulator::new(&boomerang, &scenario.config)?.fly(&scenario.throw)?;
    let report = FlightReport {
        design_name: &scenario.design.name,
        boomerang: &boomerang,
        throw: &scenario.throw,
        flight: &flight,
        config: &scenario.config,
    };
    let base = FigureOptions::sized(args.size);
    let options = FigureOptions {
        view: View {
            pitch_deg: args.pitch,
            yaw_deg: args.yaw,
        },
        ..base
    };
    let mut figures: Vec<Figure> = Vec::new();
    for &f in &args.figures {
        if !figures.contains(&f) {
            figures.push(f);
        }
    }
    if figures.is_empty() {
        figures = Figure::ALL.to_vec();
    }
    let comparison = if figures.contains(&Figure::Compare) {
        let sides = args.sides.resolve(&scenario)?;
        Some(super::sides::fly(&scenario, &sides)?)
    } else {
        if args.sides.any() {
            bail!(
                "--sides, --inflow-a/-b, --hess-inflow, --rigid-inflow, --preset-a/-b, --label-a/-b and --rigid-dt set the sides of the compare figure: add --figure compare"
            );
        }
        None
    };
    // Draw everything first: a drawing failure writes nothing.
    let mut files = Vec::with_capacity(figures.len());
    for figure in figures {
        let bytes = match (&comparison, figure) {
            (Some(comparison), Figure::Compare) => {
                let report = CompareReport {
                    design_name: &scenario.design.name,
                    boomerang: &boomerang,
                    throw: &scenario.throw,
                    comparison,
                };
                encoded(&report, &options, args.format)?
            }
            (_, Figure::Solid) => {
                let (solid, lines) = super::solid_cmd::solid_and_words(&scenario.design)?;
                let report = render::solid::SolidReport {
                    design_name: &scenario.design.name,
                    solid: &solid,
                    lines: &lines,
                };
                encoded(&report, &options, args.format)?
            }
            _ => encoded(&report.figure(figure), &options, args.format)?,
        };
        let name = format!(
            "{}-{}.{}",
            file_stem(&scenario.design.name),
            figure.name(),
            args.format.extension()
        );
        files.push((name, bytes));
    }
    let created = crate::files::missing_folders(&args.out);
    prepare_folder(&args.out, "figures")?;
    remove_temporaries_on_signals()?;
    let written = match write_set_atomically(&args.out, &files) {
        Ok(w) => w,
        Err(e) => {
            // A folder made for figures that could not be written is not left behind.
            crate::files::remove_empty_folders(&created);
            return Err(e);
        }
    };
    write_stdout(|out| {
        for path in &written {
            writeln!(out, "{}", path.display())?;
        }
        Ok(())
    })
}

/// `figure` in the format asked for, from its one drawing.
fn encoded<F: Render>(
    figure: &F,
    options: &F::Options,
    format: ImageFormat,
) -> Result<Vec<u8>, RenderError> {
    Ok(match format {
        ImageFormat::Png => figure.png(options)?,
        ImageFormat::Svg => figure.svg(options)?.into_bytes(),
        ImageFormat::Pdf => figure.pdf(options)?,
    })
}

#[cfg(test)]
mod tests {
    use super::super::common::parse_size;
    use super::*;

    #[test]
    fn sizes_parse_and_are_checked() {
        assert_eq!(parse_size("640x480"), Ok((640, 480)));
        assert_eq!(parse_size("640X480"), Ok((640, 480)));
        assert!(parse_size("640").unwrap_err().contains("WIDTHxHEIGHT"));
        assert!(
            parse_size("axb")
                .unwrap_err()
                .contains("not a whole number")
        );
        assert!(
            parse_size("100x80").unwrap_err().contains("too small"),
            "{:?}",
            parse_size("100x80")
        );
        assert!(parse_size("99999x480").unwrap_err().contains("too large"));
    }

    #[test]
    fn printed_sizes_parse_in_inches_centimetres_and_millimetres() {
        let inches = |s: &str| match parse_figure_size(s) {
            Ok(FigureSize::Printed(p)) => (p.width_in, p.height_in),
            other => panic!("{s}: {other:?}"),
        };
        assert_eq!(inches("3.4x2.55in"), (3.4, 2.55));
        assert_eq!(inches("3.4inx2.55in"), (3.4, 2.55));
        let (w, h) = inches("8.6x6.5cm");
        assert!((w - 8.6 / 2.54).abs() < 1e-12 && (h - 6.5 / 2.54).abs() < 1e-12);
        let (w, h) = inches("86x65mm");
        assert!((w - 86.0 / 25.4).abs() < 1e-12 && (h - 65.0 / 25.4).abs() < 1e-12);
        assert_eq!(
            parse_figure_size("1200x900"),
            Ok(FigureSize::Pixels(1200, 900))
        );
        let small = parse_figure_size("2x1.5in").unwrap_err();
        assert!(
            small.contains("too small") && small.contains("3.2x2.4in"),
            "{small}"
        );
        assert!(
            parse_figure_size("axbmm")
                .unwrap_err()
                .contains("not a number of mm")
        );
        assert!(
            parse_figure_size("-3x2in")
                .unwrap_err()
                .contains("positive")
        );
        assert!(
            parse_figure_size("100x100in")
                .unwrap_err()
                .contains("too large")
        );
    }

    #[test]
    fn angles_are_checked() {
        assert_eq!(parse_pitch("30"), Ok(30.0));
        assert!(parse_pitch("95").unwrap_err().contains("outside"));
        assert!(parse_yaw("-30").is_ok());
    }

    #[test]
    fn file_stems_are_safe() {
        use crate::cli::common::MAX_STEM;
        assert_eq!(file_stem("classic2d"), "classic2d");
        assert_eq!(file_stem("my boom/2"), "my_boom_2");
        assert_eq!(file_stem(".."), "design");
        let long = "a".repeat(300);
        let stem = file_stem(&long);
        assert_eq!(stem.len(), MAX_STEM);
        assert!(stem.starts_with(&"a".repeat(55)));
        assert_ne!(
            stem,
            file_stem(&format!("{long}b")),
            "long names stay apart"
        );
    }
}
