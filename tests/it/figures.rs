//! Golden-image regression tests of the figures.
//!
//! Every figure of the classic2d sample flight, and tri3's trajectory3d and angles figures, are
//! drawn in memory at 640×480 and compared with the references in `tests/golden/` through the
//! one harness ([`crate::golden`], at its [`FIGURE`] tolerance). The suite also proves that the
//! comparison catches real changes — one degree more layover, a missing field circle, a changed
//! path colour — and absorbs faint noise.

use crate::common;
use crate::golden::{self, FIGURE};
use common::simulate;

use boomsim::design::{Boomerang, Design};
use boomsim::render::{CompareReport, Figure, FigureOptions, FlightReport, Render, Rgb};
use boomsim::sim::{Flight, Preset, SimConfig, Throw};
use image::{Rgb as Pixel, RgbImage};

/// Size of the reference images (pixels): large enough to read, small enough to commit.
const SIZE: (u32, u32) = (640, 480);
/// Largest channel difference (of 255) that still counts as the same pixel.
const CHANNEL_TOLERANCE: u8 = FIGURE.channel;
/// Largest share of differing pixels a figure may have and still match.
const ALLOWED_SHARE: f64 = FIGURE.share;

/// A design flown with its own throw, owning everything a [`FlightReport`] borrows.
struct Case {
    design: Design,
    boomerang: Boomerang,
    throw: Throw,
    flight: Flight,
    config: SimConfig,
}

impl Case {
    /// `name` from `designs/`, its recommended throw changed by `tweak`, coarse preset.
    fn new(name: &str, tweak: impl FnOnce(&mut Throw)) -> Case {
        let design = common::design(name);
        let boomerang = design.boomerang();
        let mut throw = design.throw.expect("shipped designs carry a throw");
        tweak(&mut throw);
        let config = SimConfig::preset(Preset::Coarse);
        let flight = simulate(&boomerang, &throw, &config);
        Case {
            design,
            boomerang,
            throw,
            flight,
            config,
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
            config: &self.config,
        };
        report
            .figure(figure)
            .rgb(options)
            .unwrap_or_else(|e| panic!("{figure}: {e}"))
    }
}

fn options() -> FigureOptions {
    FigureOptions {
        width_px: SIZE.0,
        height_px: SIZE.1,
        ..FigureOptions::default()
    }
}

/// `actual` against the golden image `name`, at the figures' tolerance.
fn compare(reference: &RgbImage, actual: &RgbImage) -> golden::Comparison {
    golden::compare(reference, actual, FIGURE)
}

/// Compares `actual` with the reference `name`; returns a failure message, or `None` on a match.
fn check_golden(name: &str, actual: &RgbImage) -> Option<String> {
    golden::check(name, &golden::reference(name), actual, FIGURE)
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
    // shows the layout; what the rigid body's band must show is checked in numbers too. A
    // two-blader nods at the spin rate: its stand-up and incidence swing by several degrees
    // every revolution (48 ms at 21 Hz), so over each 0.01 s between samples they move by a
    // good part of that swing, while Hess's averaged model has no nodding and no band at all.
    let case = Case::sample("classic2d");
    let side = |config: SimConfig| boomsim::study::compare::Side {
        label: boomsim::present::model_label(config.model),
        boomerang: &case.boomerang,
        config,
    };
    let comparison = boomsim::study::compare::compare_sides(
        &case.throw,
        [
            side(SimConfig::preset(Preset::Coarse)),
            side(SimConfig::rigid()),
        ],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let [hess, rigid] = &comparison.sides;
    assert!(hess.bands.is_empty(), "Hess's model samples every step");
    assert_eq!(rigid.bands.len(), rigid.flight.samples.len() - 1);
    let first_second: Vec<_> = rigid.bands.iter().filter(|b| b.t_to_s <= 1.0).collect();
    let mean_width = |f: fn(&boomsim::sim::SampleBand) -> boomsim::sim::Span| {
        first_second
            .iter()
            .map(|b| f(b).max - f(b).min)
            .sum::<f64>()
            / first_second.len() as f64
    };
    let (stand_up, incidence) = (
        mean_width(|b| b.stand_up_deg),
        mean_width(|b| b.incidence_deg),
    );
    assert!(
        stand_up > 1.0 && incidence > 2.0,
        "mean band width over the first second: stand-up {stand_up:.2}°, incidence {incidence:.2}°"
    );
    let report = CompareReport {
        design_name: &case.design.name,
        boomerang: &case.boomerang,
        throw: &case.throw,
        comparison: &comparison,
    };
    let image = report
        .rgb(&options())
        .unwrap_or_else(|e| panic!("compare: {e}"));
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
    let (r, g, b) = boomsim::render::colours::time_ramp(s);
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

#[test]
fn a_30_by_10_pixel_change_fails_the_suite() {
    // The smallest change a reader would notice: a 30×10 px patch anywhere in a figure.
    let case = Case::sample("classic2d");
    let base = case.render(Figure::Side, &options());
    let mut patched = base.clone();
    for x in 300..330 {
        for y in 200..210 {
            let p = patched.get_pixel_mut(x, y);
            *p = Pixel([255 - p[0], p[1] / 2, 255 - p[2]]);
        }
    }
    assert_detected("a 30×10 px patch", &base, &patched);
}

/// How much darker each pixel of `with` is than of `without` (0–765), over the whole image.
fn darkening(with: &RgbImage, without: &RgbImage) -> Vec<(f64, f64, f64)> {
    with.enumerate_pixels()
        .filter_map(|(x, y, a)| {
            let b = without.get_pixel(x, y);
            let d: i32 = (0..3).map(|c| (a[c] as i32 - b[c] as i32).abs()).sum();
            (d > 0).then_some((x as f64 + 0.5, y as f64 + 0.5, d as f64))
        })
        .collect()
}

/// Fits a circle to the pixels `ink` (x, y, weight) that form one ring: from the weighted
/// centroid, the centroid of the darkening along each of 180 rays (2° apart), then a least-squares
/// circle through those ray points, twice. Rays where something else crosses the ring (its
/// label, the path) are left out: their weight is off the median by more than a tenth. Returns
/// the centre, and the radii of the rays kept about it.
fn fit_ring(ink: &[(f64, f64, f64)]) -> ((f64, f64), Vec<f64>) {
    fn dims(ink: &[(f64, f64, f64)]) -> (usize, usize) {
        let w = ink.iter().map(|p| p.0 as usize + 1).max().unwrap_or(0);
        let h = ink.iter().map(|p| p.1 as usize + 1).max().unwrap_or(0);
        (w, h)
    }
    let w: f64 = ink.iter().map(|p| p.2).sum();
    let mut c = (
        ink.iter().map(|p| p.0 * p.2).sum::<f64>() / w,
        ink.iter().map(|p| p.1 * p.2).sum::<f64>() / w,
    );
    let mut radii = Vec::new();
    for _ in 0..3 {
        let r0 = ink
            .iter()
            .map(|p| (p.0 - c.0).hypot(p.1 - c.1) * p.2)
            .sum::<f64>()
            / w;
        // Per ray: the centroid of the darkening sampled along it every 0.05 px within 6 px of
        // the ring, read bilinearly between pixel centres.
        let (w_px, h_px) = dims(ink);
        let mut dense = vec![0.0; w_px * h_px];
        for &(x, y, d) in ink {
            dense[y as usize * w_px + x as usize] = d;
        }
        let at = |x: f64, y: f64| -> f64 {
            let (fx, fy) = (x - 0.5, y - 0.5);
            let (ix, iy) = (fx.floor(), fy.floor());
            let (tx, ty) = (fx - ix, fy - iy);
            let get = |i: f64, j: f64| {
                if i < 0.0 || j < 0.0 || i as usize >= w_px || j as usize >= h_px {
                    0.0
                } else {
                    dense[j as usize * w_px + i as usize]
                }
            };
            get(ix, iy) * (1.0 - tx) * (1.0 - ty)
                + get(ix + 1.0, iy) * tx * (1.0 - ty)
                + get(ix, iy + 1.0) * (1.0 - tx) * ty
                + get(ix + 1.0, iy + 1.0) * tx * ty
        };
        let rays: Vec<(f64, f64)> = (0..180)
            .map(|i| {
                let a = (2.0 * i as f64).to_radians();
                let (mut sum, mut weight) = (0.0, 0.0);
                for k in 0..=240 {
                    let r = r0 - 6.0 + 0.05 * k as f64;
                    let d = at(c.0 + r * a.cos(), c.1 + r * a.sin());
                    sum += r * d;
                    weight += d;
                }
                (sum, weight)
            })
            .collect();
        let mut weights: Vec<f64> = rays.iter().map(|r| r.1).collect();
        weights.sort_by(f64::total_cmp);
        let median = weights[90];
        let kept: Vec<(f64, f64)> = rays
            .iter()
            .enumerate()
            .filter(|(_, r)| (r.1 - median).abs() <= 0.1 * median && r.1 > 0.0)
            .map(|(i, r)| {
                let a = (2.0 * i as f64).to_radians();
                let rr = r.0 / r.1;
                (c.0 + rr * a.cos(), c.1 + rr * a.sin())
            })
            .collect();
        // Kåsa's algebraic fit: x² + y² + D x + E y + F = 0.
        let n = kept.len() as f64;
        let (mut sx, mut sy, mut sxx, mut syy, mut sxy, mut sz, mut sxz, mut syz) =
            (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for &(x, y) in &kept {
            let z = x * x + y * y;
            sx += x;
            sy += y;
            sxx += x * x;
            syy += y * y;
            sxy += x * y;
            sz += z;
            sxz += x * z;
            syz += y * z;
        }
        let m = nalgebra::Matrix3::new(sxx, sxy, sx, sxy, syy, sy, sx, sy, n);
        let v = nalgebra::Vector3::new(-sxz, -syz, -sz);
        let sol = m.lu().solve(&v).expect("a ring's points fix a circle");
        c = (-sol[0] / 2.0, -sol[1] / 2.0);
        radii = kept
            .iter()
            .map(|&(x, y)| (x - c.0).hypot(y - c.1))
            .collect();
    }
    (c, radii)
}

/// The ground's colour, as a time ramp: a path that cannot be seen.
fn ground_ramp(_: f64) -> Rgb {
    boomsim::render::Palette::default().ground
}

/// The top figure of the sample flight with only the field ring of `radius_m`, drawn in its
/// colour when `shown` (else in the ground's, so the legend and the layout stay the same), and
/// everything else that could cross it on the ground (grid, path, range line, marks) drawn in
/// the ground's colour, so that the ring's own pixels can be isolated.
fn top_with_ring(case: &Case, radius_m: f64, shown: bool) -> RgbImage {
    let mut o = options();
    o.field.accuracy_circles_m = vec![radius_m];
    o.field.aussie_lines_m.clear();
    if !shown {
        o.palette.accuracy_circle = o.palette.ground;
    }
    let ground = o.palette.ground;
    o.palette.grid = ground;
    o.palette.time_ramp = ground_ramp;
    o.palette.range_point = ground;
    o.palette.landing = ground;
    o.palette.catch = ground;
    case.render(Figure::Top, &o)
}

/// The pixels the ring of `radius_m` darkens in the top figure's plot (its legend swatch, above
/// the plot, left out).
fn ring_ink(case: &Case, radius_m: f64) -> Vec<(f64, f64, f64)> {
    let without = top_with_ring(case, radius_m, false);
    let ground = boomsim::render::Palette::default().ground;
    // The plot's top: the first row that is mostly ground (the swatch is a short line).
    let plot_top = (0..without.height())
        .find(|&y| {
            (0..without.width())
                .filter(|&x| {
                    let p = without.get_pixel(x, y);
                    (p[0], p[1], p[2]) == ground
                })
                .count()
                > without.width() as usize / 4
        })
        .unwrap_or(0);
    darkening(&top_with_ring(case, radius_m, true), &without)
        .into_iter()
        .filter(|p| p.1 as u32 > plot_top + 1)
        .collect()
}

#[test]
fn a_ring_is_round_in_the_png() {
    // The 8 m ring of the top figure, isolated as the pixels it darkens, measured along 180 rays
    // about its fitted centre: a circle drawn with sub-pixel geometry keeps its radius to a few
    // hundredths of a pixel; one snapped to whole pixels (the old bitmap path) swings by half a
    // pixel and more.
    let case = Case::sample("classic2d");
    let ink = ring_ink(&case, 6.0);
    let (_, radii) = fit_ring(&ink);
    // Each ray's radius is read as the mean of its own and its two neighbours' (a 6° arc, ~7 px
    // of ring): the 8-bit anti-aliasing of a 1.5 px line makes single rays noisy by ±0.1 px,
    // while a notch of snapped geometry is a pixel's step deep over several pixels.
    let radii: Vec<f64> = (0..radii.len())
        .map(|i| {
            let n = radii.len();
            (radii[(i + n - 1) % n] + radii[i] + radii[(i + 1) % n]) / 3.0
        })
        .collect();
    // The rays at the edges of the ring's label box, where the box cuts into the ring, are off by
    // far more than the rest: left out beyond four median absolute deviations.
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let mid = median(&mut radii.clone());
    let mad = median(&mut radii.iter().map(|r| (r - mid).abs()).collect());
    let radii: Vec<f64> = radii
        .into_iter()
        .filter(|r| (r - mid).abs() <= 4.0 * mad)
        .collect();
    assert!(radii.len() >= 140, "only {} clear rays", radii.len());
    let lo = radii.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = radii.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    assert!(lo > 20.0, "the ring is {lo:.1} px across at least");
    assert!(
        hi - lo < 0.3,
        "the ring's radius varies by {:.3} px ({lo:.3} to {hi:.3}) over {} rays",
        hi - lo,
        radii.len()
    );
}

#[test]
fn the_catch_marker_is_drawn_at_the_catch_point() {
    // The 10 m ring gives the thrower's pixel (its centre) and the scale (its radius / 10 m) of
    // the top figure, whose axes share one scale; the catch marker is found as the pixels that
    // change with its fill colour, and its centre must be where the catch point maps.
    let case = Case::sample("classic2d");
    let catch = case
        .flight
        .summary
        .catch
        .expect("the sample throw is caught");
    let ink = ring_ink(&case, 10.0);
    let ((ox, oy), radii) = fit_ring(&ink);
    let px_per_m = radii.iter().sum::<f64>() / radii.len() as f64 / 10.0;
    let expected = (
        ox + px_per_m * catch.position_m[0],
        oy - px_per_m * catch.position_m[1],
    );
    let mut a = options();
    let mut b = options();
    a.palette.catch = (255, 0, 255);
    b.palette.catch = (0, 255, 0);
    let fill = darkening(&case.render(Figure::Top, &a), &case.render(Figure::Top, &b));
    let near: Vec<_> = fill
        .iter()
        .filter(|p| (p.0 - expected.0).hypot(p.1 - expected.1) < 20.0)
        .collect();
    assert!(near.len() > 20, "no marker near {expected:?}");
    let w: f64 = near.iter().map(|p| p.2).sum();
    let centre = (
        near.iter().map(|p| p.0 * p.2).sum::<f64>() / w,
        near.iter().map(|p| p.1 * p.2).sum::<f64>() / w,
    );
    let off = (centre.0 - expected.0).hypot(centre.1 - expected.1);
    assert!(
        off < 0.75,
        "the catch marker is centred at {centre:?}, {off:.2} px from the catch point's pixel {expected:?}"
    );
}

#[test]
fn series_colours_stay_apart_for_a_deuteranope_and_time_rises_in_lightness() {
    use boomsim::render::Palette;
    use boomsim::render::colours::{delta_e, deuteranopia, lab, time_ramp};
    // CIE76 ΔE after Machado's deuteranopia simulation: 20 is plainly two colours side by side
    // (the old angle chart's red and green came to 8).
    const LEAST_DELTA_E: f64 = 20.0;
    let palette = Palette::default();
    let mut worst = (f64::INFINITY, String::new());
    for (chart, series) in palette.series_groups() {
        for (i, (a, ca)) in series.iter().enumerate() {
            for (b, cb) in &series[i + 1..] {
                let d = delta_e(deuteranopia(*ca), deuteranopia(*cb));
                eprintln!("{chart}: {a} / {b}: ΔE {d:.1}");
                if d < worst.0 {
                    worst = (d, format!("{chart}: {a} / {b}"));
                }
            }
        }
    }
    assert!(
        worst.0 >= LEAST_DELTA_E,
        "{} are only ΔE {:.1} apart under deuteranopia",
        worst.1,
        worst.0
    );
    let lightness: Vec<f64> = (0..=100)
        .map(|i| lab(time_ramp(i as f64 / 100.0))[0])
        .collect();
    assert!(
        lightness.windows(2).all(|w| w[1] > w[0]),
        "the time map's lightness is not monotonic: {lightness:?}"
    );
    assert!(
        lightness[100] - lightness[0] > 50.0,
        "the time map spans only {:.0} of lightness",
        lightness[100] - lightness[0]
    );
}

#[test]
fn text_is_at_least_11_px_at_640_by_480() {
    use boomsim::render::vector::SUPERSAMPLE;
    let case = Case::sample("classic2d");
    let report = FlightReport {
        design_name: &case.design.name,
        boomerang: &case.boomerang,
        throw: &case.throw,
        flight: &case.flight,
        config: &case.config,
    };
    for f in Figure::ALL {
        let svg = report.figure(f).svg(&options()).expect("draws");
        let sizes: Vec<f64> = svg
            .split("font-size=\"")
            .skip(1)
            .map(|rest| rest.split('"').next().unwrap().parse::<f64>().unwrap())
            .collect();
        assert!(!sizes.is_empty(), "{f}: no text");
        let least = sizes.iter().cloned().fold(f64::INFINITY, f64::min) / SUPERSAMPLE as f64;
        assert!(least >= 11.0 - 1e-9, "{f}: text of {least:.2} px");
    }
}

#[path = "../../examples/arm_wake.rs"]
mod arm_wake_example;

#[test]
fn readme_arm_wake_image_is_what_the_example_draws() {
    // `cargo run --release --example arm_wake` draws docs/arm-wake-tri3-hex6.png; nothing
    // checked it while the figures changed. `UPDATE_GOLDEN=1 cargo test --test it
    // figures::readme` redraws it with the others.
    let actual = arm_wake_example::draw().unwrap_or_else(|e| panic!("{e}"));
    let path = golden::docs_image("arm-wake-tri3-hex6.png");
    if let Some(failure) = golden::check("docs-arm-wake-tri3-hex6", &path, &actual, FIGURE) {
        panic!("what the example draws now differs from the README's image: {failure}");
    }
}

/// The README's figures: `docs/NAME.png`, the classic2d sample flight at 1000×750.
const README_FIGURES: [Figure; 2] = [Figure::Trajectory3d, Figure::Side];

#[test]
fn readme_images_are_what_the_code_draws() {
    // `UPDATE_GOLDEN=1 cargo test --test it figures::readme` redraws them.
    let case = Case::sample("classic2d");
    let size = FigureOptions {
        width_px: 1000,
        height_px: 750,
        ..FigureOptions::default()
    };
    let mut failures = Vec::new();
    for f in README_FIGURES {
        let path = golden::docs_image(&format!("{}.png", f.name()));
        let actual = case.render(f, &size);
        let name = format!("docs-{}", f.name());
        failures.extend(golden::check(&name, &path, &actual, FIGURE));
    }
    assert!(
        failures.is_empty(),
        "the README's images are out of date (UPDATE_GOLDEN=1 cargo test --test it figures::readme):\n{}",
        failures.join("\n")
    );
}

#[test]
fn series_tick_labels_keep_text_contrast_on_the_paper() {
    // The spin-speed chart labels each axis in its series' colour. Okabe–Ito orange is a good
    // line but, at 2.0:1 on white, poor small text: the labels take a darker shade of the hue
    // with at least WCAG's 4.5:1.
    use boomsim::render::Palette;
    use boomsim::render::colours::{TEXT_CONTRAST, contrast_ratio};
    let case = Case::sample("classic2d");
    let report = FlightReport {
        design_name: &case.design.name,
        boomerang: &case.boomerang,
        throw: &case.throw,
        flight: &case.flight,
        config: &case.config,
    };
    let paper = Palette::default().paper;
    assert!(contrast_ratio(Palette::default().speed, paper) < TEXT_CONTRAST);
    for f in [Figure::SpinSpeed, Figure::Angles] {
        let svg = report.figure(f).svg(&options()).expect("draws");
        let mut colours = 0;
        for text in svg.split("<text").skip(1) {
            let tag = text.split('>').next().unwrap();
            let Some(hex) = tag.split("fill=\"#").nth(1) else {
                continue;
            };
            let v = u32::from_str_radix(&hex[..6], 16).expect("a hex colour");
            let c: Rgb = ((v >> 16) as u8, (v >> 8) as u8, v as u8);
            colours += 1;
            let ratio = contrast_ratio(c, paper);
            assert!(
                ratio >= TEXT_CONTRAST,
                "{f}: text in {c:?} has contrast {ratio:.2}:1 on the paper"
            );
        }
        assert!(colours > 10, "{f}: only {colours} coloured texts found");
    }
}

/// The makers' map in the README (`docs/maker-elbow-twist.png`) is what the commands the README
/// gives draw now: `design new` with its defaults, then the map over the elbow and the dingle's
/// twist. `UPDATE_GOLDEN=1 cargo test --test it figures::readme` redraws it.
#[test]
fn readme_makers_map_is_what_the_commands_draw() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let o = common::boomsim()
            .current_dir(dir.path())
            .args(args)
            .output()
            .unwrap();
        assert!(
            o.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    };
    run(&["design", "new", "--out", "my.toml"]);
    run(&[
        "map",
        "--design",
        "my.toml",
        "--x",
        "elbow=90:120:31",
        "--y",
        "dingle.twist=-3:3:31",
        "--out",
        "elbow-twist.png",
    ]);
    let actual = image::open(dir.path().join("elbow-twist.png"))
        .unwrap()
        .to_rgb8();
    let path = golden::docs_image("maker-elbow-twist.png");
    if let Some(failure) = golden::check("docs-maker-elbow-twist", &path, &actual, FIGURE) {
        panic!("what the README's commands draw now differs from its image: {failure}");
    }
}

/// The solid figure (`render --figure solid`) of a small `design new` two-blader (12 cm arms,
/// 3 cm chord, 3 mm PLA, its profile: the leading edges rounded over 6 mm, the trailing edges
/// bevelled over 12 mm): the shaded mesh `boomsim solid` writes, from the fixed view.
#[test]
fn the_solid_figure_matches_its_reference() {
    let s = boomsim::design::starter::StarterArgs {
        name: "small".to_string(),
        length_cm: 12.0,
        chord_cm: 3.0,
        thickness_mm: 3.0,
        material: "pla".to_string(),
        ..boomsim::design::starter::StarterArgs::default()
    }
    .validate()
    .unwrap();
    let design =
        boomsim::design::Design::from_toml("small", &s.to_toml(&s.first_throw(), &[])).unwrap();
    let profile = design.mass_sources.solid.as_ref().unwrap().profile;
    let shapes = boomsim::design::solid::plan_shapes(&design.arms).unwrap();
    let solid = boomsim::design::solid::Heightfield::build(&shapes, &profile)
        .unwrap()
        .to_solid();
    let (lo, hi) = solid.bounds_m();
    let lines = boomsim::present::solid_lines(
        solid.triangles.len(),
        solid.volume_m3(),
        [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]],
        design.mass_sources.material.as_ref(),
        &profile,
        false,
        boomsim::throw::Hand::Right,
    );
    let report = boomsim::render::solid::SolidReport {
        design_name: "small",
        solid: &solid,
        lines: &lines,
    };
    let image = report.rgb(&options()).unwrap();
    if let Some(failure) = check_golden("small-solid", &image) {
        panic!("{failure}");
    }
}
