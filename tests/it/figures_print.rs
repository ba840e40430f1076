//! Figures as a journal or a newsletter prints them: a column-width figure's text (every kind:
//! the seven flight figures, compare, map and scatter) is at least 7 pt on paper (read from the SVG's font sizes against its physical width, and the PDF page's
//! size), no number is set with a hyphen for its minus sign, and a figure says which settings
//! changed its numbers (the arm wake, the model, the preset).

use crate::common;

use boomsim::design::{Adjustments, Param};
use boomsim::design::{Boomerang, Design};
use boomsim::render::map::MapFigure;
use boomsim::render::scatter::ScatterFigure;
use boomsim::render::{
    CompareReport, Figure, FigureOptions, FigureSize, FlightReport, PrintedSize, Render,
};
use boomsim::sim::{Flight, Inflow, SimConfig, Simulator, Throw, ThrowParam};
use boomsim::study::batch::{
    Axis, Control, Forgiveness, MapSpec, MapValue, Shard, compute_map, fly_scatter,
};
use boomsim::study::compare::{Comparison, Side, compare_sides};

/// A design flown with its own throw under `config`.
struct Flown {
    design: Design,
    boomerang: Boomerang,
    throw: Throw,
    flight: Flight,
    config: SimConfig,
}

impl Flown {
    fn new(name: &str, config: SimConfig) -> Flown {
        let design = common::design(name);
        let boomerang = design.boomerang();
        let throw = design.throw.expect("shipped designs carry a throw");
        let flight = common::simulate(&boomerang, &throw, &config);
        Flown {
            design,
            boomerang,
            throw,
            flight,
            config,
        }
    }

    fn report(&self) -> FlightReport<'_> {
        FlightReport {
            design_name: &self.design.name,
            boomerang: &self.boomerang,
            throw: &self.throw,
            flight: &self.flight,
            config: &self.config,
        }
    }

    /// The throw flown with and without the arm wake.
    fn comparison(&self) -> Comparison {
        let side = |label: &'static str, inflow| Side {
            label,
            boomerang: &self.boomerang,
            config: SimConfig {
                inflow,
                ..SimConfig::default()
            },
        };
        compare_sides(
            &self.throw,
            [
                side("Hess", Inflow::None),
                side("Hess, momentum inflow", Inflow::Momentum),
            ],
        )
        .unwrap_or_else(|e| panic!("{e}"))
    }
}

/// A journal's single column: 3.4 × 2.55 in.
const COLUMN: PrintedSize = PrintedSize {
    width_in: 3.4,
    height_in: 2.55,
};

/// An attribute's value in the document's opening tag.
fn svg_attribute<'a>(svg: &'a str, name: &str) -> &'a str {
    let head = &svg[..svg.find('>').expect("an svg tag")];
    let from = head
        .find(&format!(" {name}=\""))
        .unwrap_or_else(|| panic!("no {name} in {head}"))
        + name.len()
        + 3;
    &head[from..from + head[from..].find('"').expect("a closing quote")]
}

/// The smallest text of an SVG document on paper (points): its font sizes in view-box units
/// against its width in inches.
fn least_text_pt(svg: &str) -> f64 {
    let width = svg_attribute(svg, "width");
    let inches: f64 = width
        .strip_suffix("in")
        .unwrap_or_else(|| panic!("width {width} is not in inches"))
        .parse()
        .expect("a number of inches");
    let view_width: f64 = svg_attribute(svg, "viewBox")
        .split_whitespace()
        .nth(2)
        .expect("a view box")
        .parse()
        .expect("a number");
    let pt_per_unit = inches * 72.0 / view_width;
    let sizes: Vec<f64> = svg
        .split("font-size=\"")
        .skip(1)
        .map(|rest| rest.split('"').next().unwrap().parse::<f64>().unwrap())
        .collect();
    assert!(!sizes.is_empty(), "no text");
    sizes.iter().cloned().fold(f64::INFINITY, f64::min) * pt_per_unit
}

/// The PDF's page width and height (points).
pub(crate) fn pdf_page_pt(pdf: &[u8]) -> (f64, f64) {
    let text = String::from_utf8_lossy(pdf);
    // lopdf (which puts every PDF in one fixed order) writes `/MediaBox[`, svg2pdf `/MediaBox [`.
    let from = text.find("/MediaBox").expect("a media box") + "/MediaBox".len();
    let from = from + text[from..].find('[').expect("its numbers") + 1;
    let numbers: Vec<f64> = text[from..from + text[from..].find(']').unwrap()]
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect();
    (numbers[2] - numbers[0], numbers[3] - numbers[1])
}

#[test]
fn a_column_width_figure_of_each_kind_prints_its_text_at_7_pt_or_more() {
    let flown = Flown::new("classic2d", SimConfig::default());
    let options = FigureOptions::printed(COLUMN);
    let report = flown.report();
    let check = |name: &str, svg: &str, pdf: &[u8]| {
        assert_eq!(svg_attribute(svg, "width"), "3.4in", "{name}");
        assert_eq!(svg_attribute(svg, "height"), "2.55in", "{name}");
        let least = least_text_pt(svg);
        assert!(least >= 7.0, "{name}: text of {least:.2} pt");
        let (w, h) = pdf_page_pt(pdf);
        // The page is the layout's pixels at 150 to the inch: within half a pixel of the size.
        assert!((w - 3.4 * 72.0).abs() < 0.25, "{name}: page {w} pt wide");
        assert!((h - 2.55 * 72.0).abs() < 0.25, "{name}: page {h} pt high");
    };
    for f in Figure::ALL {
        let svg = report
            .figure(f)
            .svg(&options)
            .unwrap_or_else(|e| panic!("{f}: {e}"));
        let pdf = report
            .figure(f)
            .pdf(&options)
            .unwrap_or_else(|e| panic!("{f}: {e}"));
        check(f.name(), &svg, &pdf);
    }
    let comparison = flown.comparison();
    let compare = CompareReport {
        design_name: &flown.design.name,
        boomerang: &flown.boomerang,
        throw: &flown.throw,
        comparison: &comparison,
    };
    let svg = compare.svg(&options).expect("draws");
    let pdf = compare.pdf(&options).expect("draws");
    check("compare", &svg, &pdf);
    // The map and the scatter, flown small.
    let size = FigureSize::Printed(COLUMN);
    let map_spec = MapSpec {
        x: Axis {
            param: Param::Throw(ThrowParam::Layover),
            low: 30.0,
            high: 50.0,
            count: 3,
        },
        y: Axis {
            param: Param::Throw(ThrowParam::WindAngle),
            low: 60.0,
            high: 120.0,
            count: 3,
        },
        ..MapSpec::around(&flown.throw, MapValue::Catch)
    };
    let tuning = Adjustments::none(flown.design.arms.len());
    let map = compute_map(
        &flown.design,
        &tuning,
        &flown.throw,
        &flown.config,
        &map_spec,
        Shard::default(),
        &Control::default(),
    )
    .expect("flies");
    let figure = MapFigure {
        design: &flown.design,
        config: &flown.config,
        map: &map,
    };
    let svg = figure.svg(&size).expect("draws");
    let pdf = figure.pdf(&size).expect("draws");
    check("map", &svg, &pdf);
    let sim = Simulator::new(&flown.boomerang, &flown.config).expect("flies");
    let spec = Forgiveness {
        throws: 40,
        ..Forgiveness::default()
    };
    let scatter = fly_scatter(&sim, &flown.throw, &spec, &Control::default()).expect("flies");
    let stats = scatter.stats();
    let figure = ScatterFigure {
        design_name: &flown.design.name,
        config: &flown.config,
        scatter: &scatter,
        stats: &stats,
        base: &flown.flight,
    };
    let svg = figure.svg(&size).expect("draws");
    let pdf = figure.pdf(&size).expect("draws");
    check("scatter", &svg, &pdf);
    // A screen figure says its size in pixels, as before.
    let screen = report
        .figure(Figure::Top)
        .svg(&FigureOptions::default())
        .expect("draws");
    assert_eq!(svg_attribute(&screen, "width"), "1200");
}

/// Every text's content in an SVG document.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .map(|t| {
            let body = &t[t.find('>').expect("a text tag") + 1..];
            body[..body.find("</text>").expect("a closing tag")]
                .trim()
                .to_string()
        })
        .collect()
}

/// Where a text sets a number's sign with a hyphen-minus: a '-' before a digit (or a point and a
/// digit) that does not join two words.
fn hyphen_before_digit(text: &str) -> bool {
    let c: Vec<char> = text.chars().collect();
    (0..c.len()).any(|i| {
        c[i] == '-'
            && (c.get(i + 1).is_some_and(|n| n.is_ascii_digit())
                || (c.get(i + 1) == Some(&'.') && c.get(i + 2).is_some_and(|n| n.is_ascii_digit())))
            && !(i > 0 && c[i - 1].is_alphanumeric())
    })
}

#[test]
fn no_figure_sets_a_minus_sign_as_a_hyphen() {
    // classic2d's top and 3-D figures have negative metres on their axes, its angles negative
    // degrees, and hex6 with the arm wake a stand-up that goes below zero.
    let mut minus_signs = 0;
    for (name, config) in [
        ("classic2d", SimConfig::default()),
        (
            "hex6",
            SimConfig {
                inflow: Inflow::Momentum,
                ..SimConfig::default()
            },
        ),
    ] {
        let flown = Flown::new(name, config);
        let report = flown.report();
        let mut svgs: Vec<(String, String)> = Figure::ALL
            .iter()
            .map(|f| {
                let svg = report
                    .figure(*f)
                    .svg(&FigureOptions::default())
                    .expect("draws");
                (f.name().to_string(), svg)
            })
            .collect();
        let comparison = flown.comparison();
        let compare = CompareReport {
            design_name: &flown.design.name,
            boomerang: &flown.boomerang,
            throw: &flown.throw,
            comparison: &comparison,
        };
        svgs.push((
            "compare".to_string(),
            compare.svg(&FigureOptions::default()).expect("draws"),
        ));
        for (figure, svg) in &svgs {
            for t in texts(svg) {
                assert!(
                    !hyphen_before_digit(&t),
                    "{name} {figure}: `{t}` sets a minus sign as a hyphen"
                );
                minus_signs += t.matches('\u{2212}').count();
            }
        }
    }
    assert!(
        minus_signs > 10,
        "only {minus_signs} minus signs: the figures' negative numbers went missing"
    );
}

#[test]
fn a_figure_flown_with_the_arm_wake_names_it() {
    let wake = SimConfig {
        inflow: Inflow::Momentum,
        ..SimConfig::default()
    };
    let with = Flown::new("hex6", wake);
    let without = Flown::new("hex6", SimConfig::default());
    for f in Figure::ALL {
        let named = |flown: &Flown| {
            texts(
                &flown
                    .report()
                    .figure(f)
                    .svg(&FigureOptions::default())
                    .expect("draws"),
            )
            .iter()
            .any(|t| t.contains("arm wake: momentum inflow"))
        };
        assert!(named(&with), "{f} with the arm wake does not name it");
        assert!(!named(&without), "{f} without the arm wake names it");
    }
    // The compare figure names each side in full.
    let comparison = with.comparison();
    let compare = CompareReport {
        design_name: &with.design.name,
        boomerang: &with.boomerang,
        throw: &with.throw,
        comparison: &comparison,
    };
    let svg = compare.svg(&FigureOptions::default()).expect("draws");
    let all = texts(&svg).join("\n");
    assert!(all.contains("no arm wake"), "{all}");
    assert!(all.contains("arm wake: moment"), "{all}");
    // The rigid body and a preset other than coarse are named too.
    let rigid = Flown::new("classic2d", SimConfig::rigid());
    let svg = rigid
        .report()
        .figure(Figure::Top)
        .svg(&FigureOptions::default())
        .expect("draws");
    assert!(texts(&svg).iter().any(|t| t.contains("rigid body")));
}

#[test]
fn map_cells_tile_without_seams() {
    // Throws far too slow to come back: every cell is the one "fell short" grey, with nothing
    // drawn over the cells. Drawn edge to edge, each cell's anti-aliased edge let the paper show
    // through, a light line at every boundary that read as a grid; the cells must tile as one
    // colour.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m.png");
    common::boomsim()
        .args(["map", "--x", "speed=1:2:6", "--y", "spin=5:6:6", "--out"])
        .arg(&out)
        .assert()
        .success();
    let image = image::open(&out).unwrap().to_rgb8();
    let grey = boomsim::theme::FELL_SHORT.rgb;
    let is_grey =
        |p: &image::Rgb<u8>| (0..3).all(|c| p[c].abs_diff([grey.0, grey.1, grey.2][c]) <= 2);
    // The cells: the longest run across the middle row of pixels near the grey (a seam is a
    // lighter grey, text and axes dark), then down the middle of that run.
    let near_grey =
        |p: &image::Rgb<u8>| (0..3).all(|c| p[c].abs_diff([grey.0, grey.1, grey.2][c]) <= 40);
    let longest = |pixels: &mut dyn Iterator<Item = (u32, bool)>| {
        let (mut best, mut start) = ((0, 0), None);
        for (i, grey) in pixels {
            match (grey, start) {
                (true, None) => start = Some(i),
                (false, Some(s)) => {
                    if i - s > best.1 - best.0 {
                        best = (s, i - 1);
                    }
                    start = None;
                }
                _ => {}
            }
        }
        best
    };
    let (w, h) = image.dimensions();
    let (x0, x1) = longest(&mut (0..w).map(|x| (x, near_grey(image.get_pixel(x, h / 2)))));
    let (y0, y1) = longest(&mut (0..h).map(|y| (y, near_grey(image.get_pixel((x0 + x1) / 2, y)))));
    assert!(x1 > x0 + 500 && y1 > y0 + 400, "no map of cells found");
    let mut seams = 0;
    for y in y0 + 3..y1 - 3 {
        for x in x0 + 3..x1 - 3 {
            if !is_grey(image.get_pixel(x, y)) {
                seams += 1;
            }
        }
    }
    assert_eq!(
        seams, 0,
        "{seams} pixels between the cells are not the cells' grey"
    );
}

#[test]
fn built_ins_that_fly_alike_say_so_in_the_header_and_no_other_does() {
    // Each pair the note names flies one path (to rounding) under Hess's model without the arm
    // wake (on the first's own throw), and parts with it: the note cannot outlive the fact.
    let wake = SimConfig {
        inflow: Inflow::Momentum,
        ..SimConfig::default()
    };
    for (a, b) in boomsim::present::settings::FLY_ALIKE_UNDER_HESS {
        let first = Flown::new(a, SimConfig::default());
        let other = common::design(b).boomerang();
        let same = common::simulate(&other, &first.throw, &SimConfig::default());
        assert_eq!(first.flight.samples.len(), same.samples.len(), "{a}, {b}");
        // The same path to rounding (the loads are summed over twice the elements).
        for (p, q) in first.flight.samples.iter().zip(&same.samples) {
            let apart = (0..3)
                .map(|i| (p.position_m[i] - q.position_m[i]).abs())
                .fold(0.0, f64::max);
            assert!(apart < 1e-9, "{a}, {b} {apart} m apart at {} s", p.t_s);
            let turned = (p.stand_up_deg - q.stand_up_deg).abs();
            assert!(turned < 1e-9, "{a}, {b} {turned}° apart at {} s", p.t_s);
        }
        let waked = common::simulate(&first.boomerang, &first.throw, &wake);
        let other_waked = common::simulate(&other, &first.throw, &wake);
        assert_ne!(
            waked.samples.last().map(|s| s.position_m),
            other_waked.samples.last().map(|s| s.position_m),
            "{a} and {b} part with the arm wake"
        );
    }
    let note = |name: &str, config: SimConfig| {
        let flown = Flown::new(name, config);
        let svg = flown
            .report()
            .figure(Figure::Top)
            .svg(&FigureOptions::default())
            .expect("draws");
        texts(&svg)
            .into_iter()
            .map(|t| t.replace("&apos;", "'"))
            .find(|t| t.contains("flies this same path"))
    };
    assert_eq!(
        note("tri3", SimConfig::default()).as_deref(),
        Some(
            "hex6 flies this same path under Hess's model without the arm wake (hex6 is two tri3s joined)"
        )
    );
    assert_eq!(
        note("hex6", SimConfig::default()).as_deref(),
        Some(
            "tri3 flies this same path under Hess's model without the arm wake (hex6 is two tri3s joined)"
        )
    );
    assert_eq!(note("tri3", wake), None);
    assert_eq!(note("tri3", SimConfig::rigid()), None);
    assert_eq!(note("classic2d", SimConfig::default()), None);
}

/// A text's box in an SVG document (drawing pixels): plotters writes `x`, `y`, a `dy` for its
/// vertical anchor and `text-anchor`; the width and height are the bundled font's own layout
/// box for the text at its size, as plotters measured it when it placed the text.
#[derive(Debug, Clone)]
struct TextBox {
    text: String,
    x: (f64, f64),
    y: (f64, f64),
}

impl TextBox {
    /// The share of the smaller box that `other` covers.
    fn overlap(&self, other: &TextBox) -> f64 {
        let span = |a: (f64, f64), b: (f64, f64)| (a.1.min(b.1) - a.0.max(b.0)).max(0.0);
        let area = |t: &TextBox| (t.x.1 - t.x.0) * (t.y.1 - t.y.0);
        let common = span(self.x, other.x) * span(self.y, other.y);
        common / area(self).min(area(other)).max(1.0)
    }
}

/// Every text of `svg` with its box: a turned text (plotters' `rotate(θ, x, y)` about its anchor,
/// the y axes' names) by its box turned so.
fn text_boxes(svg: &str) -> Vec<TextBox> {
    use plotters::style::{FontDesc, FontFamily, FontStyle};
    boomsim::render::font::register();
    let attr = |tag: &str, name: &str| -> Option<String> {
        let key = format!(" {name}=\"");
        let at = tag.find(&key)? + key.len();
        Some(tag[at..at + tag[at..].find('"')?].to_string())
    };
    let mut out = Vec::new();
    for chunk in svg.split("<text").skip(1) {
        let close = chunk.find('>').expect("a text tag");
        let tag = &chunk[..close];
        let body = &chunk[close + 1..chunk.find("</text>").expect("a closing tag")];
        // plotters writes each text on a line of its own between the tags: the newlines are
        // not drawn, and measured they would widen every box by two missing glyphs.
        let text = body
            .trim()
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&apos;", "'")
            .replace("&quot;", "\"")
            .replace("&amp;", "&");
        let num = |name: &str| -> f64 {
            attr(tag, name)
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("text `{text}` has no number {name}"))
        };
        let (x, y, size) = (num("x"), num("y"), num("font-size"));
        let style = if attr(tag, "font-weight").as_deref() == Some("bold") {
            FontStyle::Bold
        } else {
            FontStyle::Normal
        };
        let font = FontDesc::new(FontFamily::Name("sans-serif"), size * 1.24, style);
        let (w, h) = font.box_size(&text).expect("the bundled font measures");
        let (w, h) = (w as f64, h as f64);
        let xs = match attr(tag, "text-anchor").as_deref() {
            Some("middle") => (x - w / 2.0, x + w / 2.0),
            Some("end") => (x - w, x),
            _ => (x, x + w),
        };
        let ys = match attr(tag, "dy").as_deref() {
            Some("0.76em") => (y, y + h),
            Some("-0.5ex") => (y - h, y),
            _ => (y - h / 2.0, y + h / 2.0),
        };
        let (xs, ys) = match attr(tag, "transform") {
            Some(t) => turned(&t, (x, y), xs, ys)
                .unwrap_or_else(|| panic!("text `{text}` has a transform `{t}` not measured")),
            None => (xs, ys),
        };
        out.push(TextBox { text, x: xs, y: ys });
    }
    out
}

/// The box `xs` × `ys` turned by an SVG `rotate(θ, cx, cy)` (SVG's sense: clockwise on the
/// screen, y running down) about its centre, which plotters makes the text's anchor `at`:
/// the box of the four corners turned. `None` for any other transform.
fn turned(
    transform: &str,
    at: (f64, f64),
    xs: (f64, f64),
    ys: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let args: Vec<f64> = transform
        .strip_prefix("rotate(")?
        .strip_suffix(')')?
        .split(',')
        .map(|v| v.trim().parse().ok())
        .collect::<Option<_>>()?;
    let (deg, (cx, cy)) = match args[..] {
        [deg] => (deg, (0.0, 0.0)),
        [deg, cx, cy] => (deg, (cx, cy)),
        _ => return None,
    };
    assert_eq!((cx, cy), at, "plotters turns a text about its anchor");
    let (sin, cos) = deg.to_radians().sin_cos();
    let corners = [(xs.0, ys.0), (xs.1, ys.0), (xs.0, ys.1), (xs.1, ys.1)].map(|(px, py)| {
        (
            cx + (px - cx) * cos - (py - cy) * sin,
            cy + (px - cx) * sin + (py - cy) * cos,
        )
    });
    let span = |f: fn(&(f64, f64)) -> f64| {
        corners
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            })
    };
    Some((span(|c| c.0), span(|c| c.1)))
}

/// The pairs of texts in `svg` whose boxes overlap by more than a tenth of the smaller (a
/// robust measure: the font's layout boxes include its line gap, so touching lines of one
/// paragraph overlap by a sliver, never by a tenth).
fn colliding_texts(svg: &str) -> Vec<String> {
    let boxes = text_boxes(svg);
    let mut out = Vec::new();
    for (i, a) in boxes.iter().enumerate() {
        for b in &boxes[i + 1..] {
            let share = a.overlap(b);
            if share > 0.1 {
                out.push(format!(
                    "`{}` and `{}` ({:.0}%)",
                    a.text,
                    b.text,
                    100.0 * share
                ));
            }
        }
    }
    out
}

/// The texts of `svg` whose boxes run past the edge of its view box (cut off on paper).
fn texts_off_the_page(svg: &str) -> Vec<String> {
    let view: Vec<f64> = svg_attribute(svg, "viewBox")
        .split_whitespace()
        .map(|v| v.parse().expect("a number"))
        .collect();
    let (w, h) = (view[2], view[3]);
    text_boxes(svg)
        .into_iter()
        .filter(|t| t.x.0 < -0.5 || t.x.1 > w + 0.5 || t.y.0 < -0.5 || t.y.1 > h + 0.5)
        .map(|t| format!("`{}` ({:.0}…{:.0} of {w:.0} across)", t.text, t.x.0, t.x.1))
        .collect()
}

#[test]
fn no_figure_draws_a_text_over_another() {
    // Every flight figure of the three built-ins (and hex6 with the wake, whose angles and
    // labels move), the compare figure, on screen and at a column's width: no text's box covers
    // another's (tick labels, marks' labels, the field's ring labels, the wind, the legends, the
    // axes' names turned beside them). At a column's width this found the 3-D figure's Y name
    // on its numbers (plotters moved it back inside the plot), the plan's arm notes on the axes'
    // numbers and on each other, compare's numbers and turned panel names in its short panels
    // and its inset's words on each other, and tri3's angles `0` on `180`.
    // Every figure is checked before the test fails, so that one run lists every collision.
    let mut checked = 0;
    let mut failures = Vec::new();
    for (name, config) in [
        ("classic2d", SimConfig::default()),
        ("tri3", SimConfig::default()),
        (
            "hex6",
            SimConfig {
                inflow: Inflow::Momentum,
                ..SimConfig::default()
            },
        ),
    ] {
        let flown = Flown::new(name, config);
        let report = flown.report();
        for options in [FigureOptions::default(), FigureOptions::printed(COLUMN)] {
            let mut svgs: Vec<(String, String)> = Figure::ALL
                .iter()
                .map(|f| {
                    let svg = report.figure(*f).svg(&options).expect("draws");
                    (f.name().to_string(), svg)
                })
                .collect();
            let comparison = flown.comparison();
            let compare = CompareReport {
                design_name: &flown.design.name,
                boomerang: &flown.boomerang,
                throw: &flown.throw,
                comparison: &comparison,
            };
            svgs.push(("compare".to_string(), compare.svg(&options).expect("draws")));
            for (figure, svg) in &svgs {
                let off = texts_off_the_page(svg);
                if !off.is_empty() {
                    failures.push(format!(
                        "{name} {figure} at {}×{}, off the page: {}",
                        options.width_px,
                        options.height_px,
                        off.join("; ")
                    ));
                }
                let found = colliding_texts(svg);
                if !found.is_empty() {
                    failures.push(format!(
                        "{name} {figure} at {}×{}: {}",
                        options.width_px,
                        options.height_px,
                        found.join("; ")
                    ));
                }
                checked += text_boxes(svg).len();
            }
        }
    }
    assert!(
        failures.is_empty(),
        "texts drawn over each other or off the page:\n{}",
        failures.join("\n")
    );
    assert!(checked > 500, "only {checked} texts measured");
}

#[test]
fn the_label_check_sees_two_texts_on_one_spot() {
    // A text that runs past the right edge is off the page; one inside is not.
    let page = |x: u32| {
        format!(
            r#"<svg width="3.4in" height="1in" viewBox="0 0 1000 300"><text x="{x}" y="100" dy="0.76em" text-anchor="start" font-family="sans-serif" font-size="40">wind 2.0 m/s</text></svg>"#
        )
    };
    let off = texts_off_the_page(&page(900));
    assert_eq!(off.len(), 1, "{off:?}");
    assert!(off[0].starts_with("`wind 2.0 m/s`"), "{off:?}");
    assert!(texts_off_the_page(&page(100)).is_empty());
    let svg = r#"<svg><text x="100" y="100" dy="0.76em" text-anchor="start" font-family="sans-serif" font-size="40">landing</text><text x="120" y="110" dy="0.76em" text-anchor="start" font-family="sans-serif" font-size="40">catch</text><text x="100" y="400" dy="0.76em" text-anchor="start" font-family="sans-serif" font-size="40">range</text></svg>"#;
    let found = colliding_texts(svg);
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].starts_with("`landing` and `catch`"), "{found:?}");
    // Two axis names turned beside two panels, one above the other, anchored 200 units apart:
    // unturned, two lines that do not meet; turned, each runs half its length either side of
    // its anchor, and the upper reaches down into the lower.
    let name = |y: u32, text: &str| {
        format!(
            r#"<text x="40" y="{y}" dy="0.76em" text-anchor="middle" font-family="sans-serif" font-size="40" transform="rotate(270, 40, {y})">{text}</text>"#
        )
    };
    let svg = format!(
        "<svg>{}{}</svg>",
        name(300, "direction (°)"),
        name(500, "angle (°)")
    );
    let found = colliding_texts(&svg);
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(
        found[0].starts_with("`direction (°)` and `angle (°)`"),
        "{found:?}"
    );
    let boxes = text_boxes(&svg);
    assert!(
        boxes[0].y.1 - boxes[0].y.0 > 3.0 * (boxes[0].x.1 - boxes[0].x.0),
        "a turned name's box stands upright: {boxes:?}"
    );
    // Far enough apart, turned, they do not meet.
    let svg = format!(
        "<svg>{}{}</svg>",
        name(300, "direction (°)"),
        name(900, "angle (°)")
    );
    assert!(colliding_texts(&svg).is_empty());
}

/// At a column's width the 3-D box is small: the rings' words and the catch's and landing's
/// labels are left to the legend (on screen they are drawn), and the wind's words keep off the
/// marks and every other text.
#[test]
fn a_column_width_3d_figure_leaves_the_rings_and_marks_to_the_legend() {
    let flown = Flown::new("classic2d", SimConfig::default());
    let report = flown.report();
    // The texts drawn in the box: those from the height scale's name on (the header and the
    // legend, which names the marks, come first).
    let in_box = |options: &FigureOptions| -> Vec<String> {
        let all = texts(
            &report
                .figure(Figure::Trajectory3d)
                .svg(options)
                .expect("draws"),
        );
        let from = all
            .iter()
            .position(|t| t == "height (m)")
            .expect("the height scale");
        all[from..].to_vec()
    };
    let screen = in_box(&FigureOptions::default());
    let column = in_box(&FigureOptions::printed(COLUMN));
    for l in ["2 m", "4 m", "catch", "landing"] {
        assert!(screen.iter().any(|t| t == l), "on screen `{l}`: {screen:?}");
        assert!(
            !column.iter().any(|t| t == l),
            "at a column `{l}`: {column:?}"
        );
    }
    assert!(column.iter().any(|t| t == "wind 1.8 m/s"), "{column:?}");
    assert!(column.iter().any(|t| t.starts_with("range ")), "{column:?}");
}
