//! `boomsim design list`, `boomsim design show` and `boomsim design new`.

use std::fmt::Write as _;

use anyhow::Result;
use clap::{Subcommand, ValueEnum};
use serde::Serialize;

use super::common::MassJson;
use super::output::{print, write_stdout};
use crate::design::{Boomerang, Design, builtin};
use crate::files::load_design;
use crate::units::{kg_m2_to_g_cm2, kg_to_g, m_to_cm, m2_to_cm2, rad_to_deg};

/// Design subcommands.
#[derive(Debug, Clone, Subcommand)]
pub enum DesignCommand {
    /// List the built-in designs.
    List,
    /// Print a design's mass properties and its elements aligned with the principal axes (text
    /// or JSON).
    Show(ShowArgs),
    /// Write a commented plan-form design (a TOML file, or standard output) from a few numbers,
    /// with a sample throw that comes back.
    New(NewArgs),
}

/// Output formats of `design show`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum ShowFormat {
    /// Mass properties, each source of mass, and the aligned elements.
    #[default]
    Text,
    /// The same as JSON (aligned element positions and axes included).
    Json,
}

/// Options of `boomsim design show`: `--design` and `--format`, as every command takes them.
#[derive(Debug, Clone, clap::Args)]
pub struct ShowArgs {
    /// Built-in design name (classic2d, tri3, hex6) or path to a design TOML file. The old
    /// `design show NAME` is read too, with a note, in this release only.
    #[arg(long, short = 'd', value_name = "NAME_OR_PATH", default_value = builtin::DEFAULT)]
    pub design: String,
    /// Output format. The old `--json` is read as `--format json`, with a note.
    #[arg(long, short = 'f', value_enum, default_value = "text")]
    pub format: ShowFormat,
    /// The hand it is made for: left shows the mirror image's (its elements are listed as the
    /// right-handed form's). Default: the design file's `hand`, else right.
    #[arg(long, value_enum, value_name = "HAND")]
    pub hand: Option<super::scenario::HandArg>,
    /// The old spelling of `--design`: the name as a bare word (hidden).
    #[arg(value_name = "NAME_OR_PATH", hide = true, conflicts_with = "design")]
    pub old_design: Option<String>,
    /// The old spelling of `--format json` (hidden).
    #[arg(long, hide = true, conflicts_with = "format")]
    pub json: bool,
}

impl ShowArgs {
    /// The design and the format asked for, saying so when an old spelling was read.
    fn resolve(&self) -> (&str, ShowFormat) {
        let design = match &self.old_design {
            Some(name) => {
                super::output::deprecated(
                    &format!("design show {name}"),
                    &format!("design show --design {name}"),
                    "`--design` as in every command",
                );
                name.as_str()
            }
            None => self.design.as_str(),
        };
        let format = if self.json {
            super::output::deprecated(
                "design show --json",
                "design show --format json",
                "`--format` as in every command",
            );
            ShowFormat::Json
        } else {
            self.format
        };
        (design, format)
    }
}

/// Options of `boomsim design new`.
#[derive(Debug, Clone, clap::Args)]
pub struct NewArgs {
    /// Number of arms (2 to 6).
    #[arg(long, default_value = "2", allow_hyphen_values = true)]
    pub arms: i64,
    /// A two-blader's elbow angle (degrees, 60 to 150; default 105).
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    pub elbow: Option<f64>,
    /// Each arm's length from the elbow vertex (or hub centre) to the tip (cm, 8 to 60).
    #[arg(
        long,
        value_name = "CM",
        default_value = "30",
        allow_hyphen_values = true
    )]
    pub length: f64,
    /// The chord (cm, 1.5 to 12).
    #[arg(
        long,
        value_name = "CM",
        default_value = "5",
        allow_hyphen_values = true
    )]
    pub chord: f64,
    /// The sheet's thickness (mm, 1 to 15).
    #[arg(
        long,
        value_name = "MM",
        default_value = "6",
        allow_hyphen_values = true
    )]
    pub thickness: f64,
    /// A named material (birch-ply, beech, phenolic, fibreglass, polypropylene, hdpe, acrylic,
    /// polycarbonate, pla) or a density in g/cm³.
    #[arg(long, value_name = "NAME|G_CM3", default_value = "birch-ply")]
    pub material: String,
    /// The design's name (default: the output file's name).
    #[arg(long)]
    pub name: Option<String>,
    /// The hand it is made for: left writes `hand = "left"` (the plan as its right-handed twin,
    /// mirrored by boomsim) and a sample throw thrown left of the wind.
    #[arg(long, value_enum, value_name = "HAND")]
    pub hand: Option<super::scenario::HandArg>,
    /// The design file to write (.toml; an existing file is not replaced). Standard output
    /// without it.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: Option<String>,
}

/// Runs a design subcommand.
pub fn run(cmd: &DesignCommand) -> Result<()> {
    match cmd {
        DesignCommand::List => write_stdout(|out| {
            for name in builtin::NAMES {
                let d = Design::builtin(name).expect("built-in designs load");
                let b = d.boomerang();
                writeln!(
                    out,
                    "{name:10} {:2} arms, {:2} elements, {:5.1} g  {}",
                    d.arms.len(),
                    d.elements.len(),
                    kg_to_g(b.mass.mass_kg),
                    d.description
                )?;
            }
            Ok(())
        }),
        DesignCommand::New(args) => new_design(args),
        DesignCommand::Show(args) => {
            let (design, format) = args.resolve();
            let d = load_design(design)?;
            let d = {
                let hand = super::scenario::chosen_hand(args.hand, &[d.hand]);
                d.with_hand(hand)
            };
            let b = d.boomerang();
            if format == ShowFormat::Json {
                let mut text = serde_json::to_string_pretty(&DesignJson::new(&d, &b))?;
                text.push('\n');
                print(&text)
            } else {
                print(&show_text(&d, &b))
            }
        }
    }
}

/// A design's mass properties and aligned elements, in file units.
#[derive(Debug, Serialize)]
pub struct DesignJson {
    name: String,
    description: String,
    /// `left` for a left-handed design (its elements are the right-handed form's); absent for
    /// the right hand.
    #[serde(skip_serializing_if = "crate::throw::Hand::is_right")]
    hand: crate::throw::Hand,
    #[serde(flatten)]
    mass: MassJson,
    com_in_file_cm: [f64; 2],
    principal_axis_deg: f64,
    /// The carved solid the strips' mass comes from, with a `[profile]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    solid: Option<SolidJson>,
    elements: Vec<ElementJson>,
}

/// The carved solid in file units.
#[derive(Debug, Serialize)]
struct SolidJson {
    volume_cm3: f64,
    mass_g: f64,
    plan_area_cm2: f64,
    fill: f64,
    leading_edge_mm: f64,
    trailing_bevel_mm: f64,
    edge_mm: f64,
}

#[derive(Debug, Serialize)]
struct ElementJson {
    arm: String,
    position_cm: [f64; 3],
    span_axis: [f64; 3],
    chord_axis: [f64; 3],
    normal: [f64; 3],
    aero_centre_cm: [f64; 3],
    span_cm: f64,
    chord_cm: f64,
    area_cm2: f64,
    mass_g: f64,
    alpha_s_forward_deg: f64,
    alpha_s_backward_deg: f64,
    stall_deg: f64,
    drag_chordwise: f64,
    drag_spanwise: f64,
    spanwise_lift: f64,
    dihedral_deg: f64,
    twist_deg: f64,
    aero_centre: f64,
}

fn cm3(v: &nalgebra::Vector3<f64>) -> [f64; 3] {
    [m_to_cm(v.x), m_to_cm(v.y), m_to_cm(v.z)]
}

impl DesignJson {
    /// The JSON view of `design` placed as `b`.
    pub fn new(design: &Design, b: &Boomerang) -> DesignJson {
        let m = &b.mass;
        DesignJson {
            name: design.name.clone(),
            description: design.description.clone(),
            hand: design.hand,
            mass: MassJson::new(m),
            com_in_file_cm: [m_to_cm(m.com_m[0]), m_to_cm(m.com_m[1])],
            principal_axis_deg: rad_to_deg(m.principal_angle_rad),
            solid: design.mass_sources.solid.as_ref().map(|s| SolidJson {
                volume_cm3: s.volume_m3 * 1e6,
                mass_g: kg_to_g(s.mass_kg),
                plan_area_cm2: m2_to_cm2(s.plan_area_m2),
                fill: s.fill(),
                leading_edge_mm: s.profile.leading_edge_m * 1e3,
                trailing_bevel_mm: s.profile.trailing_bevel_m * 1e3,
                edge_mm: s.profile.edge_m * 1e3,
            }),
            elements: b
                .elements
                .iter()
                .map(|e| ElementJson {
                    arm: b.arms[e.foil.arm].name.clone(),
                    position_cm: cm3(&e.position),
                    span_axis: e.span_axis.into(),
                    chord_axis: e.chord_axis.into(),
                    normal: e.normal.into(),
                    aero_centre_cm: cm3(&e.aero_centre_position()),
                    span_cm: m_to_cm(e.foil.span_m),
                    chord_cm: m_to_cm(e.foil.chord_m),
                    area_cm2: m2_to_cm2(e.foil.area_m2),
                    mass_g: kg_to_g(e.foil.mass_kg),
                    alpha_s_forward_deg: rad_to_deg(e.foil.section.alpha_s_forward_rad),
                    alpha_s_backward_deg: rad_to_deg(e.foil.section.alpha_s_backward_rad),
                    stall_deg: rad_to_deg(e.foil.section.stall_rad),
                    drag_chordwise: e.foil.section.drag_chordwise,
                    drag_spanwise: e.foil.section.drag_spanwise,
                    spanwise_lift: e.foil.section.spanwise_lift,
                    dihedral_deg: rad_to_deg(e.foil.dihedral_rad),
                    twist_deg: rad_to_deg(e.foil.twist_rad),
                    aero_centre: e.foil.aero_centre,
                })
                .collect(),
        }
    }
}

/// Where the mass comes from, one line a source: the elements (and what their mass was worked
/// out from), then each weight.
pub fn mass_source_lines(d: &Design) -> Vec<String> {
    let elements_g: f64 = d.elements.iter().map(|e| kg_to_g(e.mass_kg)).sum();
    let plan = d.arms.iter().any(|a| a.plan.is_some());
    let what = if plan { "strips" } else { "elements" };
    let src = &d.mass_sources;
    let from = match (&src.material, &src.solid, src.computed_g, src.measured_g) {
        (Some(mat), Some(solid), _, measured) => {
            let words = crate::present::solid_words(mat, solid);
            match measured {
                Some(meas) => format!(
                    "{words}, scaled to the measured {} g",
                    crate::units::fmt_num(meas)
                ),
                None => words,
            }
        }
        (material, _, computed, measured) => match (material, computed, measured) {
            (Some(mat), Some(c), Some(meas)) => format!(
                "{}: {c:.2} g, scaled to the measured {} g",
                crate::present::material_words(mat),
                crate::units::fmt_num(meas)
            ),
            (None, Some(c), Some(meas)) => format!(
                "their own masses: {c:.2} g, scaled to the measured {} g",
                crate::units::fmt_num(meas)
            ),
            (Some(mat), _, _) => format!("area × {}", crate::present::material_words(mat)),
            _ => "their own mass_g or density × thickness × fill".to_string(),
        },
    };
    let mut lines = vec![format!(
        "{:8.2} g  {} {what} ({from})",
        elements_g,
        d.elements.len()
    )];
    for w in &d.weights {
        lines.push(format!(
            "{:+8.2} g  weight `{}` at ({:.2}, {:.2}) cm{}",
            kg_to_g(w.mass_kg),
            w.name,
            m_to_cm(w.position_m[0]),
            m_to_cm(w.position_m[1]),
            if w.mass_kg < 0.0 { " (a hole)" } else { "" }
        ));
    }
    lines
}

fn show_text(d: &Design, b: &Boomerang) -> String {
    let m = &b.mass;
    let mut out = String::new();
    if d.description.trim().is_empty() {
        let _ = writeln!(out, "{}", d.name);
    } else {
        let _ = writeln!(out, "{}: {}", d.name, d.description);
    }
    if !d.hand.is_right() {
        let _ = writeln!(
            out,
            "  left-handed: the mirror image (y → −y) of the right-handed form listed here"
        );
    }
    let _ = writeln!(out, "  M      {:8.2} g", kg_to_g(m.mass_kg));
    for line in mass_source_lines(d) {
        let _ = writeln!(out, "         {line}");
    }
    let _ = writeln!(
        out,
        "  I1     {:8.1} g·cm²  (about x_b)",
        kg_m2_to_g_cm2(m.i1_kg_m2)
    );
    let _ = writeln!(
        out,
        "  I2     {:8.1} g·cm²  (about y_b)",
        kg_m2_to_g_cm2(m.i2_kg_m2)
    );
    let _ = writeln!(
        out,
        "  I3     {:8.1} g·cm²  (about the spin axis)",
        kg_m2_to_g_cm2(m.i3_kg_m2)
    );
    let _ = writeln!(out, "  A_tot  {:8.1} cm²", m2_to_cm2(m.area_m2));
    let _ = writeln!(out, "  Rg     {:8.2} cm", m_to_cm(m.radius_of_gyration_m));
    let _ = writeln!(out, "  R      {:8.2} cm", m_to_cm(m.radius_m));
    let _ = writeln!(
        out,
        "  COM at ({:.2}, {:.2}) cm in the file's plan; x_b axis at {:.2}° from the file's x",
        m_to_cm(m.com_m[0]),
        m_to_cm(m.com_m[1]),
        rad_to_deg(m.principal_angle_rad)
    );
    let _ = writeln!(
        out,
        "\n  elements in the body frame (COM at the origin, principal axes):"
    );
    let _ = writeln!(
        out,
        "  {:>3} {:8} {:>7} {:>7} {:>7} {:>5} {:>5} {:>5} {:>5} {:>5} {:>5}",
        "#", "arm", "x cm", "y cm", "span°", "span", "chord", "mass", "dih°", "twist", "αs f"
    );
    for (i, e) in b.elements.iter().enumerate() {
        let _ = writeln!(
            out,
            "  {:>3} {:8} {:7.2} {:7.2} {:7.1} {:5.2} {:5.2} {:5.2} {:5.1} {:5.1} {:5.1}",
            i,
            b.arms[e.foil.arm].name,
            m_to_cm(e.position.x),
            m_to_cm(e.position.y),
            rad_to_deg(e.span_dir_plan.y.atan2(e.span_dir_plan.x)),
            m_to_cm(e.foil.span_m),
            m_to_cm(e.foil.chord_m),
            kg_to_g(e.foil.mass_kg),
            rad_to_deg(e.foil.dihedral_rad),
            rad_to_deg(e.foil.twist_rad),
            rad_to_deg(e.foil.section.alpha_s_forward_rad)
        );
    }
    out
}

/// The simulator `design new` flies a new design with, and whether it is the fine preset's: the
/// default (coarse) step, or, for a boomerang too light for its size for that step (its first
/// throw diverges), the fine preset's; too light even for that is refused naming `--thickness`.
pub fn starter_simulator(
    design: &Design,
    first: &crate::throw::Throw,
    thickness_mm: f64,
) -> Result<(crate::sim::Simulator, bool)> {
    use crate::sim::{Preset, SimConfig, SimError, Simulator};
    let boomerang = design.boomerang();
    let flies = |config: SimConfig| {
        Simulator::new(&boomerang, &config).and_then(|sim| sim.fly_summary(first).map(|_| sim))
    };
    match flies(SimConfig::default()) {
        Ok(sim) => Ok((sim, false)),
        Err(SimError::Diverged { .. }) => match flies(SimConfig::preset(Preset::Fine)) {
            Ok(sim) => Ok((sim, true)),
            Err(SimError::Diverged { .. }) => anyhow::bail!(
                "--thickness {}: the boomerang is too light for its size to be flown (its \
                 flight diverges even at the fine preset's step); use a thicker sheet, a denser \
                 --material or shorter arms",
                crate::units::fmt_num(thickness_mm)
            ),
            Err(e) => Err(e.into()),
        },
        Err(e) => Err(e.into()),
    }
}

/// Runs `design new`: validates the numbers, writes the design with a first throw, searches the
/// throw that brings it back (layover, aim and the angle to the wind, as `solve` does), and
/// writes the design with that throw.
fn new_design(args: &NewArgs) -> Result<()> {
    use crate::design::starter::StarterArgs;
    use crate::study::solve::{Goal, SolveSpec, solve};
    let name = match (&args.name, &args.out) {
        (Some(n), _) => n.clone(),
        (None, Some(out)) => std::path::Path::new(out)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "my-boomerang".to_string()),
        (None, None) => "my-boomerang".to_string(),
    };
    // A name taken from the file's name is the file name's fault, not --name's.
    let name_from_out = args.name.is_none() && args.out.is_some();
    if let Some(out) = &args.out {
        let ext = std::path::Path::new(out)
            .extension()
            .map(|e| e.to_string_lossy().to_lowercase());
        // A standard stream (`--out -`) takes the TOML as it is.
        if ext.as_deref() != Some("toml")
            && crate::files::stream_named(std::path::Path::new(out))?.is_none()
        {
            anyhow::bail!("--out {out}: a design file is TOML: name it FILE.toml");
        }
        match std::fs::symlink_metadata(out) {
            Ok(m) if m.file_type().is_symlink() => anyhow::bail!(
                "--out {out}: a symlink is there (to {}); design new does not replace it: name a new file",
                std::fs::read_link(out)
                    .map(|t| t.display().to_string())
                    .unwrap_or_else(|_| "somewhere unreadable".to_string())
            ),
            Ok(_) => {
                anyhow::bail!("--out {out}: the file exists; design new does not replace a design")
            }
            Err(_) => {}
        }
    }
    let starter = StarterArgs {
        name,
        arms: u32::try_from(args.arms).unwrap_or(u32::MAX),
        elbow_deg: args.elbow,
        length_cm: args.length,
        chord_cm: args.chord,
        thickness_mm: args.thickness,
        material: args.material.clone(),
    }
    .validate()
    .map_err(|e| match (e.argument, &args.out) {
        ("name", Some(out)) if name_from_out => anyhow::anyhow!(
            "--out {out}: the design's name is taken from the file's name, and {}; name the \
             file otherwise, or give --name",
            e.reason
        ),
        _ => e.into(),
    })?;
    let mut first = starter.first_throw();
    first.hand = args.hand.map_or(crate::throw::Hand::Right, Into::into);
    let text = starter.to_toml(&first, &[]);
    let design = Design::from_toml("design new", &text).map_err(|e| {
        anyhow::anyhow!("design new made a design that does not load (a defect): {e}")
    })?;
    let (sim, fine) = starter_simulator(&design, &first, args.thickness)?;
    let fly_it = if fine {
        "`simulate --design THIS_FILE --preset fine` flies it (this boomerang is light for its \
         size: the default step diverges on it)"
    } else {
        "`simulate --design THIS_FILE` flies it"
    };
    let solution = solve(&sim, &first, &SolveSpec::new(Goal::Catch))?;
    let (throw, note) = if solution.found {
        // Rounded as a thrower types it, if the rounded throw still comes back.
        let mut rounded = solution.throw;
        for p in crate::throw::ThrowParam::ALL {
            p.set(&mut rounded, (p.get(&solution.throw) * 10.0).round() / 10.0);
        }
        let back = |t: &crate::throw::Throw| {
            sim.fly_summary(t)
                .is_ok_and(|s| matches!(s.outcome, crate::sim::Return::Caught { .. }))
        };
        let throw = if rounded.validate().is_ok() && back(&rounded) {
            rounded
        } else {
            solution.throw
        };
        (
            throw,
            vec![
                "The sample throw: found by `boomsim solve` (layover, aim and angle to the wind free)"
                    .to_string(),
                "so that it comes back to the thrower's feet.".to_string(),
                format!("{fly_it}."),
            ],
        )
    } else {
        (
            first,
            vec![
                "No throw was found that brings this design back (solve: layover, aim and angle to"
                    .to_string(),
                format!(
                    "the wind free). Try `boomsim solve --design THIS_FILE --free spin,speed,layover,aim{}`.",
                    if fine { " --preset fine" } else { "" }
                ),
            ],
        )
    };
    let text = starter.to_toml(&throw, &note);
    match &args.out {
        Some(out) if crate::files::stream_named(std::path::Path::new(out))?.is_some() => {
            super::output::write_out_saying(std::path::Path::new(out), |w| {
                std::io::Write::write_all(w, text.as_bytes())
            })
        }
        Some(out) => {
            // A missing folder is made, as every --out does.
            let path = std::path::Path::new(out);
            let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
            let created = dir.map(crate::files::missing_folders).unwrap_or_default();
            if let Some(dir) = dir {
                crate::files::prepare_folder(dir, "the design")?;
            }
            if let Err(e) = crate::files::write_new_atomically(path, text.as_bytes()) {
                crate::files::remove_empty_folders(&created);
                return Err(e);
            }
            super::output::eprint_line(&format!(
                "wrote {out}: {}{}",
                if solution.found {
                    "its sample throw comes back"
                } else {
                    "no throw found that comes back (see the comment above [throw])"
                },
                if fine {
                    "; fly it with --preset fine: the default step diverges on so light a boomerang"
                } else {
                    ""
                }
            ));
            Ok(())
        }
        None => print(&text),
    }
}
