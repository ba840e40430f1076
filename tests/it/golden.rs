//! The one golden-image harness: every golden test (the flight figures, compare, solid, map and
//! scatter in `tests/golden/`, the cutting plan's pages, the README's images in `docs/`) checks
//! its picture through [`check`] or [`assert_matches`].
//!
//! Decoded pixels are compared, never PNG bytes: a pixel differs when any channel is more than
//! the [`Tolerance`]'s `channel` away (anti-aliased text edges), and an image fails when more
//! than its `share` of pixels differ, or when its size changed. On a mismatch the actual image
//! and a difference image (the reference faded to grey, the differing pixels red) are written
//! under `target/golden/`, and the failure names the image, the share and the paths.
//! `UPDATE_GOLDEN=1` rewrites the references ([`UPDATE`]: open each before committing); with
//! `CI` set a missing reference is a failure, else it is created.

use std::path::{Path, PathBuf};

use boomsim::render::encode_png;
use image::{Rgb as Pixel, RgbImage};

/// The command that redraws every reference.
pub const UPDATE: &str =
    "UPDATE_GOLDEN=1 cargo test --test it -- figures:: batch::golden plan_sheet::golden";

/// How far an image may stray from its reference and still match.
#[derive(Debug, Clone, Copy)]
pub struct Tolerance {
    /// Largest channel difference (of 255) that still counts as the same pixel.
    pub channel: u8,
    /// Largest share of differing pixels an image may have and still match.
    pub share: f64,
}

/// The figures' tolerance: 16/255 a channel, 0.02% of the pixels (about 60 at 640×480). The
/// smallest change the figure suite must catch, the 2 m circle missing from the 3-D view,
/// changes several times that.
pub const FIGURE: Tolerance = Tolerance {
    channel: 16,
    share: 0.0002,
};

/// The cutting plan's pages at 2 px/mm: 16/255 a channel, 0.2% of the pixels (an A4 page is
/// nearly all white paper, and its hairlines and 3 mm text are a pixel or two wide).
pub const PLAN_PAGE: Tolerance = Tolerance {
    channel: 16,
    share: 0.002,
};

/// How two images differ.
pub struct Comparison {
    /// Pixels with a channel more than the tolerance apart.
    pub differing: usize,
    /// All pixels.
    pub total: usize,
    /// The reference faded to grey with the differing pixels in red, or `None` when the sizes
    /// differ.
    pub diff: Option<RgbImage>,
    /// The tolerance compared with.
    pub tolerance: Tolerance,
}

impl Comparison {
    /// The share of pixels that differ.
    pub fn share(&self) -> f64 {
        self.differing as f64 / self.total.max(1) as f64
    }

    /// The same size, and no more than the allowed share of pixels differ.
    pub fn matches(&self) -> bool {
        self.diff.is_some() && self.share() <= self.tolerance.share
    }
}

/// `actual` compared pixel by pixel with `reference`.
pub fn compare(reference: &RgbImage, actual: &RgbImage, tolerance: Tolerance) -> Comparison {
    let total = (actual.width() * actual.height()) as usize;
    if reference.dimensions() != actual.dimensions() {
        return Comparison {
            differing: total,
            total,
            diff: None,
            tolerance,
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
        *d = if worst > tolerance.channel {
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
        tolerance,
    }
}

/// The reference `tests/golden/NAME.png`.
pub fn reference(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{name}.png"))
}

/// An image the README shows, `docs/FILE`: checked like any reference.
pub fn docs_image(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("docs")
        .join(file)
}

/// Where a mismatch's actual and difference images go: `target/golden/` (or the
/// `CARGO_TARGET_DIR`'s).
fn failure_dir() -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target"));
    target.join("golden")
}

/// Writes `image` as a PNG at `path`, making its folder.
pub fn write_png(path: &Path, image: &RgbImage) {
    std::fs::create_dir_all(path.parent().expect("a folder")).expect("create folder");
    let bytes = encode_png(image).expect("encode PNG");
    std::fs::write(path, bytes).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

/// Compares `actual` with the reference at `path` (named `name` in messages and in the failure
/// images); returns a failure message, or `None` on a match (or when it wrote the reference).
pub fn check(name: &str, path: &Path, actual: &RgbImage, tolerance: Tolerance) -> Option<String> {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        write_png(path, actual);
        eprintln!("updated {}: open it and check it", path.display());
        return None;
    }
    if !path.exists() {
        if std::env::var_os("CI").is_some() {
            return Some(format!(
                "{name}: no reference at {} (create it with {UPDATE}, check it, commit it)",
                path.display()
            ));
        }
        write_png(path, actual);
        eprintln!(
            "created {}: open it, check it, and commit it",
            path.display()
        );
        return None;
    }
    let reference = image::open(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
        .to_rgb8();
    let cmp = compare(&reference, actual, tolerance);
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
                "{:.3}% of pixels differ ({} of {}; allowed {:.3}% at a tolerance of {}/255 per channel)\n  difference: {}",
                100.0 * cmp.share(),
                cmp.differing,
                cmp.total,
                100.0 * tolerance.share,
                tolerance.channel,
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
        "{name}: {what}\n  reference: {}\n  actual: {}\n  if the change is intended: {UPDATE}",
        path.display(),
        actual_path.display()
    ))
}

/// [`check`] of the reference `tests/golden/NAME.png`, failing the test on a mismatch.
#[track_caller]
pub fn assert_matches(name: &str, actual: &RgbImage, tolerance: Tolerance) {
    if let Some(failure) = check(name, &reference(name), actual, tolerance) {
        panic!("{failure}");
    }
}
