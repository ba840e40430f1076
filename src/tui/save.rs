//! Saving from the terminal UI: the current throw, and the tuned design when the boomerang is
//! tuned, each to a new TOML file that `--throw` and `--design` load again (a plan-form design
//! keeps its plan form: [`Design::to_design_file`]).
//!
//! Files are named `<design>-throw-N.toml` and `<design>-tuned-N.toml` with the smallest N for
//! which no such file exists, and written through [`write_new_atomically`], which refuses to
//! replace a file: a file that appears between the choice of N and the write makes the save move
//! on to the next N, never overwrite. A design saved from the UI and tuned again keeps its
//! stem (`classic2d-tuned` saves as `classic2d-tuned-N.toml`, never `classic2d-tuned-tuned-N`),
//! and its description notes each round of tuning once. A folder that cannot be written is
//! named, with the reason in plain words.

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow};

use crate::design::{Adjustments, Design};
use crate::files::write_new_atomically;
use crate::input::InputError;
use crate::sim::Throw;
use crate::units::{trimmed, with_unit};

use super::app::SavedFiles;

/// What a save wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Saved {
    /// The throw file.
    pub throw: PathBuf,
    /// The tuned design file, when the boomerang was tuned.
    pub design: Option<PathBuf>,
}

impl Saved {
    /// The files as the status line names them.
    pub fn files(&self) -> SavedFiles {
        SavedFiles {
            throw: self.throw.display().to_string(),
            design: self.design.as_ref().map(|d| d.display().to_string()),
        }
    }
}

/// The suffix of a tuned design's name.
const TUNED: &str = "-tuned";
/// How a tuned design's description notes the tuning.
const TUNED_NOTE: &str = " (tuned in boomsim: ";

/// The design's name without the suffix a save from the UI gave it.
fn untuned_name(name: &str) -> &str {
    name.strip_suffix(TUNED).unwrap_or(name)
}

/// The folder and the reason a save failed, in plain words.
fn cannot_write(dir: &Path, e: &std::io::Error) -> anyhow::Error {
    let shown = std::path::absolute(dir).unwrap_or_else(|_| dir.to_path_buf());
    let why = match e.kind() {
        std::io::ErrorKind::NotFound => "the folder does not exist".to_string(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        std::io::ErrorKind::ReadOnlyFilesystem => "the file system is read-only".to_string(),
        std::io::ErrorKind::StorageFull => "the disk is full".to_string(),
        _ => e.to_string(),
    };
    anyhow!("cannot write in the folder {}: {why}", shown.display())
}

/// Checks that `dir` takes new files, by creating (and removing) a temporary one there.
fn check_writable(dir: &Path) -> Result<()> {
    if let Ok(meta) = std::fs::metadata(dir)
        && !meta.is_dir()
    {
        let shown = std::path::absolute(dir).unwrap_or_else(|_| dir.to_path_buf());
        return Err(anyhow!(
            "cannot write in {}: it is not a folder",
            shown.display()
        ));
    }
    tempfile::Builder::new()
        .prefix(".boomsim-check")
        .tempfile_in(dir)
        .map(drop)
        .map_err(|e| cannot_write(dir, &e))
}

/// How many numbers to try before giving up (a folder with that many saves is a sign of trouble).
const MAX_TRIES: usize = 10_000;

/// Makes a name safe for a file: letters, digits, `-` and `_`; anything else becomes `_`.
fn file_stem(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() {
        "boomerang".to_string()
    } else {
        s
    }
}

/// The tuned design as saved: the tuning applied, renamed, with the throw as its recommended throw,
/// so that `--design FILE` alone flies the saved throw. A shape value the design refuses is the
/// error.
pub fn tuned_design_for_saving(
    design: &Design,
    tuning: &Adjustments,
    throw: &Throw,
) -> Result<Design, InputError> {
    let mut tuned = design.adjusted(tuning)?;
    tuned.name = format!("{}{TUNED}", untuned_name(&design.name));
    let adjustments: Vec<String> = tuning
        .arms
        .iter()
        .zip(&design.arms)
        .filter(|(t, _)| !t.is_zero())
        .map(|(t, arm)| format!("{}: {}", arm.name, arm_adjustments(t)))
        .chain(
            tuning
                .shape
                .iter()
                .filter(|(p, v)| design.shape_value(p).ok() != Some(*v))
                .map(|(p, v)| {
                    format!(
                        "{} to {}",
                        crate::design::Param::Shape(*p).name(design),
                        with_unit(&trimmed(*v, 4), p.info().meta.unit)
                    )
                }),
        )
        .collect();
    let adjustments = adjustments.join("; ");
    tuned.description = match design.description.strip_suffix(')') {
        _ if adjustments.is_empty() => design.description.clone(),
        // Tuned again: one note, each round after the one before.
        Some(before) if before.contains(TUNED_NOTE) => format!("{before}; then {adjustments})"),
        _ => format!("{}{TUNED_NOTE}{adjustments})", design.description),
    };
    tuned.throw = Some(*throw);
    // Made for the hand that throws it: a left-handed save says `hand = "left"`.
    Ok(tuned.with_hand(throw.hand))
}

/// An arm's adjustments in a description's words, only those it has, each as the UI shows it:
/// `twist -0.2°, 4 g at the tip`.
fn arm_adjustments(t: &crate::design::ArmTuning) -> String {
    let signed = |v: f64| {
        let text = trimmed(v, 4);
        if text.starts_with('-') || text == "0" {
            text
        } else {
            format!("+{text}")
        }
    };
    [
        (t.twist_deg != 0.0).then(|| format!("twist {}°", signed(t.twist_deg))),
        (t.dihedral_deg != 0.0).then(|| format!("dihedral {}°", signed(t.dihedral_deg))),
        (t.added_mass_g != 0.0).then(|| format!("{} g at the tip", trimmed(t.added_mass_g, 4))),
        (t.tape_drag != 0.0).then(|| format!("tape drag {}", trimmed(t.tape_drag, 4))),
    ]
    .into_iter()
    .flatten()
    .collect::<Vec<_>>()
    .join(", ")
}

/// Writes the throw (and, when `tuning` changes anything, the tuned design) into `dir`.
pub fn save(dir: &Path, design: &Design, tuning: &Adjustments, throw: &Throw) -> Result<Saved> {
    check_writable(dir)?;
    let stem = file_stem(untuned_name(&design.name));
    let throw_text = throw.to_toml();
    let design_text = match tuning.is_zero() {
        true => None,
        false => Some(
            tuned_design_for_saving(design, tuning, throw)
                .map_err(|e| anyhow!("not saved: the tuning does not cut ({e})"))?
                .to_design_file(),
        ),
    };
    // Tuning keeps every element value within the file's limits, but not the whole design's
    // (a heavy weight on a tiny boomerang gives an impossible mass per area): a tuned design
    // that would be refused on reload is refused now, before anything is written.
    if let Some(text) = &design_text
        && let Err(e) = Design::from_toml("the tuned design", text)
    {
        anyhow::bail!("not saved: the tuned design would not load again ({e})");
    }
    let free = |p: &Path| !p.exists();
    // Files in the current folder are named plainly, as the user would type them.
    let place = |name: String| {
        if dir == Path::new(".") {
            PathBuf::from(name)
        } else {
            dir.join(name)
        }
    };
    for n in 1..=MAX_TRIES {
        let throw_path = place(format!("{stem}-throw-{n}.toml"));
        let design_path = place(format!("{stem}-tuned-{n}.toml"));
        if !free(&throw_path) || (design_text.is_some() && !free(&design_path)) {
            continue;
        }
        match write_new_atomically(&throw_path, throw_text.as_bytes()) {
            Ok(()) => {}
            // Taken since we looked: try the next number.
            Err(_) if throw_path.exists() => continue,
            Err(e) => return Err(e),
        }
        let design = match &design_text {
            None => None,
            Some(text) => {
                if let Err(e) = write_new_atomically(&design_path, text.as_bytes()) {
                    // Keep the pair together: without its design the throw file is misleading.
                    let _ = std::fs::remove_file(&throw_path);
                    if design_path.exists() {
                        continue;
                    }
                    return Err(e);
                }
                Some(design_path)
            }
        };
        return Ok(Saved {
            throw: throw_path,
            design,
        });
    }
    anyhow::bail!(
        "no free file name in {} after {MAX_TRIES} tries",
        dir.display()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::files::{load_design, load_throw};
    use crate::sim::{SimConfig, Simulator};

    fn sample() -> (Design, Throw) {
        let d = Design::builtin("classic2d").unwrap();
        let t = d.throw.unwrap();
        (d, t)
    }

    #[test]
    fn an_untuned_save_writes_a_throw_that_loads_back_equal() {
        let dir = tempfile::tempdir().unwrap();
        let (design, mut throw) = sample();
        throw.spin_hz = 23.5;
        throw.height_m = 1.65;
        let saved = save(dir.path(), &design, &Adjustments::none(2), &throw).unwrap();
        assert_eq!(saved.throw, dir.path().join("classic2d-throw-1.toml"));
        assert_eq!(saved.design, None);
        assert_eq!(load_throw(saved.throw.to_str().unwrap()).unwrap(), throw);
    }

    #[test]
    fn saving_never_overwrites_and_picks_the_next_free_number() {
        let dir = tempfile::tempdir().unwrap();
        let (design, throw) = sample();
        std::fs::write(dir.path().join("classic2d-throw-1.toml"), "keep me").unwrap();
        let a = save(dir.path(), &design, &Adjustments::none(2), &throw).unwrap();
        let b = save(dir.path(), &design, &Adjustments::none(2), &throw).unwrap();
        assert_eq!(a.throw.file_name().unwrap(), "classic2d-throw-2.toml");
        assert_eq!(b.throw.file_name().unwrap(), "classic2d-throw-3.toml");
        assert_eq!(
            std::fs::read_to_string(dir.path().join("classic2d-throw-1.toml")).unwrap(),
            "keep me"
        );
    }

    #[test]
    fn a_tuned_save_round_trips_the_design_and_flies_the_same() {
        let dir = tempfile::tempdir().unwrap();
        let (design, throw) = sample();
        let mut tuning = Adjustments::none(2);
        tuning.arms[0].twist_deg = 1.5;
        tuning.arms[1].added_mass_g = 4.0;
        tuning.arms[1].tape_drag = 0.05;
        tuning.arms[0].dihedral_deg = -1.0;
        // A tuned file already taken at 1: both files move on to 2 together.
        std::fs::write(dir.path().join("classic2d-tuned-1.toml"), "x").unwrap();
        let saved = save(dir.path(), &design, &tuning, &throw).unwrap();
        assert_eq!(saved.throw.file_name().unwrap(), "classic2d-throw-2.toml");
        let path = saved.design.clone().unwrap();
        assert_eq!(path.file_name().unwrap(), "classic2d-tuned-2.toml");
        let loaded = load_design(path.to_str().unwrap()).unwrap();
        let expected = design.adjusted(&tuning).expect("cuts");
        assert_eq!(loaded.name, "classic2d-tuned");
        assert_eq!(loaded.throw, Some(throw));
        assert_eq!(loaded.elements.len(), expected.elements.len());
        for (a, b) in loaded.elements.iter().zip(&expected.elements) {
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * (1.0 + y.abs());
            assert!(
                close(a.twist_rad, b.twist_rad),
                "twist {} vs {}",
                a.twist_rad,
                b.twist_rad
            );
            assert!(close(a.dihedral_rad, b.dihedral_rad), "dihedral");
            assert!(
                close(a.mass_kg, b.mass_kg),
                "mass {} vs {}",
                a.mass_kg,
                b.mass_kg
            );
            assert!(
                close(a.section.drag_chordwise, b.section.drag_chordwise)
                    && close(a.section.drag_spanwise, b.section.drag_spanwise)
            );
        }
        let config = SimConfig::default();
        let here = Simulator::new(&expected.boomerang(), &config)
            .unwrap()
            .fly_summary(&throw)
            .unwrap();
        let there = Simulator::new(&loaded.boomerang(), &config)
            .unwrap()
            .fly_summary(&load_throw(saved.throw.to_str().unwrap()).unwrap())
            .unwrap();
        assert!(
            (here.range_m - there.range_m).abs() < 1e-6,
            "range {} vs {}",
            here.range_m,
            there.range_m
        );
        assert!((here.flight_time_s - there.flight_time_s).abs() < 1e-9);
    }

    /// A tuning whose saved design would be refused on reload is refused at save time, and
    /// nothing is written.
    #[test]
    fn a_tuned_design_that_would_not_reload_is_not_saved() {
        let text = "name = \"tiny\"\n[defaults]\nspan_cm = 1.0\nchord_cm = 1.0\nmass_g = 1.0\n\
            alpha_s_forward_deg = 2.0\nalpha_s_backward_deg = 1.0\nstall_deg = 12.0\n\
            drag_chordwise = 0.05\ndrag_spanwise = 0.05\n\
            [[arm]]\nname = \"a\"\nelements = [ { x_cm = 3.0, y_cm = 0.0, span_dir_deg = 0 } ]\n\
            [[arm]]\nname = \"b\"\nelements = [ { x_cm = 0.0, y_cm = 3.0, span_dir_deg = 90 } ]\n";
        let design = Design::from_toml("tiny.toml", text).unwrap();
        let (_, throw) = sample();
        let mut tuning = Adjustments::none(2);
        tuning.arms[0].added_mass_g = 30.0; // 31 g on 2 cm²: an impossible mass per area
        let dir = tempfile::tempdir().unwrap();
        let err = format!(
            "{:#}",
            save(dir.path(), &design, &tuning, &throw).unwrap_err()
        );
        assert!(
            err.starts_with("not saved: the tuned design would not load again (")
                && err.contains("mass per area"),
            "{err}"
        );
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }

    /// A plan-form design is saved as its plan form, the tuning folded into its arms.
    #[test]
    fn a_tuned_plan_form_design_is_saved_with_its_plan_form() {
        let dir = tempfile::tempdir().unwrap();
        let design = load_design(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/designs/classic2d-plan.toml"
        ))
        .unwrap();
        let throw = design.throw.unwrap();
        let mut tuning = Adjustments::none(2);
        tuning.arms[1].twist_deg = 1.0;
        let saved = save(dir.path(), &design, &tuning, &throw).unwrap();
        let path = saved.design.unwrap();
        assert_eq!(path.file_name().unwrap(), "classic2d-plan-tuned-1.toml");
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.contains("[arm.plan]") && !text.contains("elements"),
            "{text}"
        );
        let loaded = load_design(path.to_str().unwrap()).unwrap();
        let expected = design.adjusted(&tuning).expect("cuts");
        for (a, b) in loaded.elements.iter().zip(&expected.elements) {
            assert!((a.twist_rad - b.twist_rad).abs() < 1e-12);
            assert_eq!(a.position_m, b.position_m);
        }
    }

    #[test]
    fn an_unwritable_folder_is_an_error_not_a_loop() {
        let (design, throw) = sample();
        let err = save(
            Path::new("/nonexistent/boomsim"),
            &design,
            &Adjustments::none(2),
            &throw,
        )
        .unwrap_err();
        assert_eq!(
            format!("{err:#}"),
            "cannot write in the folder /nonexistent/boomsim: the folder does not exist"
        );
    }

    #[test]
    #[cfg(unix)]
    fn a_read_only_folder_names_the_folder_and_the_cause() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        std::fs::set_permissions(dir.path(), std::fs::Permissions::from_mode(0o555)).unwrap();
        let (design, throw) = sample();
        let result = save(dir.path(), &design, &Adjustments::none(2), &throw);
        std::fs::set_permissions(dir.path(), std::fs::Permissions::from_mode(0o755)).unwrap();
        // (root may write anyway.)
        if let Err(err) = result {
            let text = format!("{err:#}");
            assert!(
                text.contains(&dir.path().display().to_string())
                    && text.ends_with("permission denied"),
                "{text}"
            );
        }
    }

    /// Regression (issue 27): a tuned `design new` design was saved as "two-blader, 105 degree
    /// elbow, … (tuned in boomsim: lift: twist -0.19999999999999996 deg, dihedral +0 deg, 0 g at
    /// the tip, tape drag 0; elbow 111 °)", without design new's comments.
    #[test]
    fn a_tuned_plan_form_saves_its_values_words_and_comments_and_saves_again_the_same() {
        use crate::design::starter::StarterArgs;
        use crate::design::{ShapeParam, ShapeTarget, ShapeValue};
        let starter = StarterArgs::default().validate().unwrap();
        let made = starter.to_toml(&starter.first_throw(), &[]);
        let design = Design::from_toml("my-boomerang.toml", &made).unwrap();
        let throw = design.throw.unwrap();
        let mut tuning = Adjustments::none(2);
        // Two steps of -0.1 as the sliders once took them.
        tuning.arms[0].twist_deg = -0.19999999999999996;
        let elbow = ShapeParam {
            value: ShapeValue::Elbow,
            target: ShapeTarget::Design,
        };
        tuning.shape.set(elbow, 111.0);
        let dir = tempfile::tempdir().unwrap();
        let saved = save(dir.path(), &design, &tuning, &throw).unwrap();
        let path = saved.design.unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let loaded = load_design(path.to_str().unwrap()).unwrap();
        assert_eq!(
            loaded.description,
            "two-blader, 111 degree elbow, 30 cm arms, 5 cm chord, 6 mm birch-ply \
             (tuned in boomsim: lift: twist -0.2°; elbow to 111°)"
        );
        assert_eq!(loaded.shape_value(&elbow), Ok(111.0));
        // design new's explanations are kept, each where it was.
        for comment in [
            "# Weighed it? Give the measured mass (without the weights) and the strips are scaled to it:\n# mass_g = 62\n",
            "# The trailing arm: its leading edge is on the inside of the elbow.\n[[arm]]\n",
            "name = \"birch-ply\"  # Finnish birch plywood",
            "# The two arms meet at the elbow vertex (the plan origin), the elbow opening towards +y.\n[hub]\n",
        ] {
            assert!(text.contains(comment), "{comment} in\n{text}");
        }
        assert!(text.ends_with('\n') && !text.ends_with("\n\n"), "{text}");
        // Save → load → save: the same bytes.
        assert_eq!(loaded.to_design_file(), text);
        let again = Design::from_toml("again", &loaded.to_design_file()).unwrap();
        assert_eq!(again.to_design_file(), text);
        // And the same boomerang.
        let expected = design.adjusted(&tuning).expect("cuts");
        for (a, b) in loaded.elements.iter().zip(&expected.elements) {
            assert!((a.twist_rad - b.twist_rad).abs() < 1e-12);
            assert_eq!(a.position_m, b.position_m);
        }
    }

    #[test]
    fn tuning_a_saved_design_again_does_not_compound_its_name() {
        let dir = tempfile::tempdir().unwrap();
        let (design, throw) = sample();
        let mut tuning = Adjustments::none(2);
        tuning.arms[0].twist_deg = 1.0;
        let first = save(dir.path(), &design, &tuning, &throw).unwrap();
        let loaded = load_design(first.design.as_ref().unwrap().to_str().unwrap()).unwrap();
        let mut again = Adjustments::none(2);
        again.arms[1].added_mass_g = 2.0;
        let second = save(dir.path(), &loaded, &again, &throw).unwrap();
        let path = second.design.unwrap();
        assert_eq!(path.file_name().unwrap(), "classic2d-tuned-2.toml");
        let twice = load_design(path.to_str().unwrap()).unwrap();
        assert_eq!(twice.name, "classic2d-tuned");
        assert_eq!(twice.description.matches("tuned in boomsim").count(), 1);
        assert!(
            twice.description.contains("; then dingle"),
            "{}",
            twice.description
        );
    }
}
