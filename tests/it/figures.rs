//! Golden-image regression tests of the figures.
//!
//! Every figure of the classic2d sample flight, and tri3's trajectory3d and angles figures, are
//! drawn in memory at 640×480 and compared with the references in `tests/golden/`. Decoded pixels
//! are compared, never PNG bytes: a pixel differs when any channel is more than
//! [`CHANNEL_TOLERANCE`] away (anti-aliased text edges), and a figure fails when more than
//! [`ALLOWED_SHARE`] of its pixels differ. The suite also proves that the comparison catches real
//! changes — one degree more layover, a missing field circle, a changed path colour — and
//! absorbs faint noise.
//!
//! On a mismatch the actual image and a difference image are written side by side under
//! `target/golden/`, and the failure names the figure, the share of differing pixels and the
//! paths. `UPDATE_GOLDEN=1 cargo test --test it figures::` rewrites the references; with `CI` set, a
//! missing reference is a failure rather than something to create.

use crate::common;
use common::simulate;

use std::path::{Path, PathBuf};

use boomsim::design::{Boomerang, Design};
use boomsim::render::{
    CompareReport, Figure, FigureOptions, FlightReport, Rgb, encode_png, render_compare_rgb,
    render_rgb,
};
use boomsim::sim::{Flight, Preset, SimConfig, Throw};
use image::{Rgb as Pixel, RgbImage};

/// Size of the reference images (pixels): large enough to read, small enough to commit.
const SIZE: (u32, u32) = (640, 480);
/// Largest channel difference (of 255) that still counts as the same pixel.
const CHANNEL_TOLERANCE: u8 = 16;
/// Largest share of differing pixels a figure may have and still match: 0.02%, about 60 pixels
/// at 640×480. The smallest change the suite must catch, the 2 m circle missing from the 3-D
/// view, changes several times that.
const ALLOWED_SHARE: f64 = 0.0002;

/// A design flown with its own throw, owning everything a [`FlightReport`] borrows.
struct Case {
    design: Design,
    boomerang: Boomerang,
    throw: Throw,
    flight: Flight,
}

impl Case {
    /// `name` from `designs/`, its recommended throw changed by `tweak`, coarse preset.
    fn new(name: &str, tweak: impl FnOnce(&mut Throw)) -> Case {
        let design = common::design(name);
        let boomerang = design.boomerang();
        let mut throw = design.throw.expect("shipped designs carry a throw");
        tweak(&mut throw);
        let flight = simulate(&boomerang, &throw, &SimConfig::preset(Preset::Coarse));
        Case {
            design,
            boomerang,
            throw,
            flight,
        }
    }

    fn sample(name: &str) -> Case {
        Case::new(name, |_| {})
    }

    fn render(&self, figure: Figure, options: &FigureOptions) -> RgbImage {
        let report = FlightReport {
            design_name: &self.design.name,
            boomerang: &self.boomerang,
            throw: &self.throw,
            flight: &self.flight,
        };
        render_rgb(figure, &report, options).unwrap_or_else(|e| panic!("{figure}: {e}"))
    }
}

fn options() -> FigureOptions {
    FigureOptions {
        width_px: SIZE.0,
        height_px: SIZE.1,
        ..FigureOptions::default()
    }
}

/// How two images differ.
struct Comparison {
    /// Pixels with a channel more than [`CHANNEL_TOLERANCE`] apart.
    differing: usize,
    /// All pixels.
    total: usize,
    /// The reference faded to grey with the differing pixels in red, or `None` when the sizes
    /// differ.
    diff: Option<RgbImage>,
}

impl Comparison {
    fn share(&self) -> f64 {
        self.differing as f64 / self.total.max(1) as f64
    }

    fn matches(&self) -> bool {
        self.diff.is_some() && self.share() <= ALLOWED_SHARE
    }
}

fn compare(reference: &RgbImage, actual: &RgbImage) -> Comparison {
    let total = (actual.width() * actual.height()) as usize;
    if reference.dimensions() != actual.dimensions() {
        return Comparison {
            differing: total,
            total,
            diff: None,
        };
    }
    let mut diff = RgbImage::new(actual.width(), actual.height());
    let mut differing = 0;
    for ((r, a), d) in reference
        .pixels()
        .zip(actual.pixels())
        .zip(diff.pixels_mut())
    {
        let worst = (0..3).map(|c| r[c].abs_diff(a[c])).max().unwrap_or(0);
        *d = if worst > CHANNEL_TOLERANCE {
            differing += 1;
            Pixel([230, 0, 0])
        } else {
            let grey = (r[0] as u16 + r[1] as u16 + r[2] as u16) / 3;
            let faded = (170 + grey / 3) as u8;
            Pixel([faded, faded, faded])
        };
    }
    Comparison {
        differing,
        total,
        diff: Some(diff),
    }
}

fn golden_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{name}.png"))
}

fn failure_dir() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    target.join("golden")
}

fn write_png(path: &Path, image: &RgbImage) {
    std::fs::create_dir_all(path.parent().expect("a folder")).expect("create folder");
    let bytes = encode_png(image).expect("encode PNG");
    std::fs::write(path, bytes).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

/// Compares `actual` with the reference `name`; returns a failure message, or `None` on a match.
fn check_golden(name: &str, actual: &RgbImage) -> Option<String> {
    let path = golden_path(name);
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        write_png(&path, actual);
        eprintln!("updated {}", path.display());
        return None;
    }
    if !path.exists() {
        if std::env::var_os("CI").is_some() {
            return Some(format!(
                "{name}: no reference at {} (create it with UPDATE_GOLDEN=1 cargo test --test it figures::, check it, commit it)",
                path.display()
            ));
        }
        write_png(&path, actual);
        eprintln!(
            "created {}: open it, check it, and commit it",
            path.display()
        );
        return None;
    }
    let reference = image::open(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
        .to_rgb8();
    let cmp = compare(&reference, actual);
    if cmp.matches() {
        return None;
    }
    let dir = failure_dir();
    let actual_path = dir.join(format!("{name}.actual.png"));
    let diff_path = dir.join(format!("{name}.diff.png"));
    write_png(&actual_path, actual);
    let what = match &cmp.diff {
        Some(diff) => {
            write_png(&diff_path, diff);
            format!(
                "{:.3}% of pixels differ ({} of {}; allowed {:.3}% at a tolerance of {CHANNEL_TOLERANCE}/255 per channel)\n  difference: {}",
                100.0 * cmp.share(),
                cmp.differing,
                cmp.total,
                100.0 * ALLOWED_SHARE,
                diff_path.display()
            )
        }
        None => format!(
            "the size changed from {}x{} to {}x{}",
            reference.width(),
            reference.height(),
            actual.width(),
            actual.height()
        ),
    };
    Some(format!(
        "{name}: {what}\n  reference: {}\n  actual: {}\n  if the change is intended: UPDATE_GOLDEN=1 cargo test --test it figures::",
        path.display(),
        actual_path.display()
    ))
}

fn check_all(case: &Case, figures: &[Figure]) {
    let failures: Vec<String> = figures
        .iter()
        .filter_map(|f| {
            let name = format!("{}-{}", case.design.name, f.name());
            check_golden(&name, &case.render(*f, &options()))
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} figure(s) changed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn classic2d_sample_flight_figures_match_their_references() {
    check_all(&Case::sample("classic2d"), &Figure::ALL);
}

#[test]
fn tri3_figures_match_their_references() {
    check_all(
        &Case::sample("tri3"),
        &[Figure::Trajectory3d, Figure::Angles],
    );
}

#[test]
fn classic2d_compare_figure_matches_its_reference() {
    // The sample throw with Hess's model (coarse) and the rigid body (Δt 1e-4 s). Only a picture
    // shows the layout; the wobble it must show is checked in numbers too: the rigid model's
    // stand-up, plotted from every 0.01 s sample, turns back and forth about twice a revolution
    // (21 Hz: ~40 turns a second), Hess's never more than a few times.
    let case = Case::sample("classic2d");
    let comparison = boomsim::sim::compare::compare(
        &case.boomerang,
        &case.throw,
        &SimConfig::preset(Preset::Coarse),
        &SimConfig::rigid(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let turns = |f: &Flight| {
        let s: Vec<f64> = f
            .samples
            .iter()
            .filter(|s| s.t_s <= 1.0)
            .map(|s| s.stand_up_deg)
            .collect();
        s.windows(3)
            .filter(|w| (w[1] - w[0]) * (w[2] - w[1]) < 0.0)
            .count()
    };
    let (rigid, hess) = (turns(&comparison.rigid), turns(&comparison.hess));
    assert!(
        rigid >= 30 && hess <= 6,
        "stand-up turns in the first second: rigid {rigid}, Hess {hess}"
    );
    let report = CompareReport {
        design_name: &case.design.name,
        boomerang: &case.boomerang,
        throw: &case.throw,
        comparison: &comparison,
        labels: None,
    };
    let image = render_compare_rgb(&report, &options()).unwrap_or_else(|e| panic!("compare: {e}"));
    if let Some(failure) = check_golden("classic2d-compare", &image) {
        panic!("{failure}");
    }
}

#[test]
fn the_same_input_gives_the_same_pixels() {
    let case = Case::sample("classic2d");
    for f in [Figure::Trajectory3d, Figure::Plan] {
        assert!(
            case.render(f, &options()) == case.render(f, &options()),
            "{f} is not deterministic"
        );
    }
}

/// Asserts that `changed` fails the comparison with `base`, and says by how much.
#[track_caller]
fn assert_detected(what: &str, base: &RgbImage, changed: &RgbImage) {
    let cmp = compare(base, changed);
    eprintln!(
        "{what}: {} pixels differ ({:.4}%)",
        cmp.differing,
        100.0 * cmp.share()
    );
    assert!(
        !cmp.matches(),
        "{what} went unnoticed: {} differing pixels ({:.4}%), allowed {:.4}%",
        cmp.differing,
        100.0 * cmp.share(),
        100.0 * ALLOWED_SHARE
    );
    // The change must stand well clear of the threshold, not scrape past it.
    assert!(
        cmp.share() > 2.0 * ALLOWED_SHARE,
        "{what} is only just detected: {:.4}% against {:.4}% allowed",
        100.0 * cmp.share(),
        100.0 * ALLOWED_SHARE
    );
}

#[test]
fn one_degree_more_layover_is_detected() {
    let base = Case::sample("classic2d");
    let tilted = Case::new("classic2d", |t| t.stand_up_deg -= 1.0);
    assert!((tilted.throw.layover_deg() - base.throw.layover_deg() - 1.0).abs() < 1e-9);
    for f in [
        Figure::Trajectory3d,
        Figure::Top,
        Figure::Angles,
        Figure::Side,
    ] {
        assert_detected(
            &format!("{f} with 1° more layover"),
            &base.render(f, &options()),
            &tilted.render(f, &options()),
        );
    }
}

#[test]
fn a_missing_field_circle_is_detected() {
    let case = Case::sample("classic2d");
    let all = options();
    let visible = [2.0, 4.0, 6.0, 8.0, 10.0, 20.0];
    for f in [Figure::Trajectory3d, Figure::Top] {
        let base = case.render(f, &all);
        for r in visible {
            let mut fewer = options();
            fewer.field.accuracy_circles_m.retain(|c| *c != r);
            fewer.field.aussie_lines_m.retain(|c| *c != r);
            assert_detected(
                &format!("{f} without its {r} m circle"),
                &base,
                &case.render(f, &fewer),
            );
        }
    }
}

/// The theme's time ramp with red pushed up by 30: a slightly different path colour.
fn redder_ramp(s: f64) -> Rgb {
    let (r, g, b) = boomsim::theme::time_ramp(s);
    (r.saturating_add(30), g, b)
}

#[test]
fn a_changed_path_colour_is_detected() {
    let case = Case::sample("classic2d");
    let mut recoloured = options();
    recoloured.palette.time_ramp = redder_ramp;
    for f in [Figure::Trajectory3d, Figure::Top] {
        assert_detected(
            &format!("{f} with a redder path"),
            &case.render(f, &options()),
            &case.render(f, &recoloured),
        );
    }
    let mut recoloured = options();
    let (r, g, b) = recoloured.palette.stand_up;
    recoloured.palette.stand_up = (r, g.saturating_add(40), b);
    assert_detected(
        "angles with another stand-up colour",
        &case.render(Figure::Angles, &options()),
        &case.render(Figure::Angles, &recoloured),
    );
}

#[test]
fn faint_noise_is_absorbed() {
    let case = Case::sample("classic2d");
    let base = case.render(Figure::Side, &options());
    // Every channel of every pixel nudged by less than the tolerance, as anti-aliasing does.
    let mut nudged = base.clone();
    for (i, p) in nudged.pixels_mut().enumerate() {
        let d = (i % (CHANNEL_TOLERANCE as usize + 1)) as u8;
        for c in 0..3 {
            p[c] = if p[c] > 127 { p[c] - d } else { p[c] + d };
        }
    }
    assert!(
        compare(&base, &nudged).matches(),
        "noise within the tolerance counted as a change"
    );
    // A few stray pixels, fewer than the allowed share.
    let mut speckled = base.clone();
    let allowed = (ALLOWED_SHARE * (SIZE.0 * SIZE.1) as f64) as u32;
    for k in 0..allowed {
        let p = speckled.get_pixel_mut((k * 37) % SIZE.0, (k * 53) % SIZE.1);
        *p = Pixel([255 - p[0], 255 - p[1], 255 - p[2]]);
    }
    let cmp = compare(&base, &speckled);
    assert!(
        cmp.matches(),
        "{} stray pixels counted as a change",
        cmp.differing
    );
}

#[test]
fn a_size_change_is_a_mismatch() {
    let case = Case::sample("classic2d");
    let small = FigureOptions {
        width_px: 480,
        height_px: 360,
        ..FigureOptions::default()
    };
    let cmp = compare(
        &case.render(Figure::Side, &options()),
        &case.render(Figure::Side, &small),
    );
    assert!(!cmp.matches() && cmp.diff.is_none());
}
