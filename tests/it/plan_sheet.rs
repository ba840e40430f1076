//! The 1:1 cutting plan: pages of the paper's size, a scale bar that measures 100 mm in page
//! units (SVG millimetres; PDF points through the page's form XObject), tiling with alignment
//! marks when the plan is larger than a page, `plan`'s format following the extension, and a
//! golden image of a tiled two-blader at A4.

use crate::common;
use crate::golden;

use boomsim::design::Design;
use boomsim::render::plan_sheet::{PT_PER_MM, Paper, plan_pdf, plan_sheet, plan_svg};
use common::{assert_close, design};

/// A small two-blader (8 cm arms) that fits on one page.
fn small() -> Design {
    let text = "name = \"small\"\n[material]\nname = \"birch-ply\"\nthickness_mm = 5\n[defaults]\n\
                alpha_s_forward_deg = 4\nalpha_s_backward_deg = 0.5\nstall_deg = 10\n\
                drag_chordwise = 0.025\ndrag_spanwise = 0.01\n[hub]\nelbow_deg = 100\n\
                [[arm]]\nname = \"lift\"\n[arm.plan]\nlength_cm = 8\nchord_cm = 3\nstrips_start_cm = 2\nrounded_tip = true\n\
                [[arm]]\nname = \"dingle\"\n[arm.plan]\nlength_cm = 8\nchord_cm = 3\nstrips_start_cm = 2\n\
                [[weight]]\nname = \"coin\"\nmass_g = 2\narm = \"dingle\"\nalong = 0.8\n";
    Design::from_toml("small.toml", text).unwrap()
}

/// The value of attribute `name` in the first element of `tag` whose text contains `marker`.
fn attr(svg: &str, marker: &str, name: &str) -> f64 {
    let at = svg
        .find(marker)
        .unwrap_or_else(|| panic!("no {marker} in the SVG"));
    let start = svg[..=at].rfind('<').unwrap();
    let end = at + svg[at..].find('>').unwrap();
    let tag = &svg[start..end];
    let key = format!(" {name}=\"");
    let v = tag.find(&key).map(|i| &tag[i + key.len()..]).unwrap();
    let v = &v[..v.find('"').unwrap()];
    v.trim_end_matches("mm").parse().unwrap()
}

#[test]
fn svg_page_is_the_paper_in_millimetres_with_a_100_mm_scale_bar() {
    let d = small();
    let b = d.boomerang();
    for (paper, w, h) in [(Paper::A4, 210.0, 297.0), (Paper::Letter, 215.9, 279.4)] {
        let sheet = plan_sheet(&d, &b, paper);
        assert_eq!(sheet.grid, (1, 1), "8 cm arms fit on one page");
        let svg = &sheet.pages[0];
        assert_eq!(plan_svg(&d, &b, paper), *svg);
        assert_close("width (mm)", attr(svg, "<svg", "width"), w, 1e-9);
        assert_close("height (mm)", attr(svg, "<svg", "height"), h, 1e-9);
        assert!(
            svg.contains(&format!("viewBox=\"0 0 {w} {h}\"")),
            "user units are millimetres"
        );
        assert_close(
            "scale bar (mm)",
            attr(svg, "id=\"scale-bar\"", "width"),
            100.0,
            1e-9,
        );
        // usvg reads it the same way: the page 210 mm at 96 dpi, the bar 100 mm of it.
        let opt = usvg::Options::default();
        let tree = usvg::Tree::from_str(svg, &opt).unwrap();
        let px_per_mm = 96.0 / 25.4;
        assert_close(
            "usvg page width (mm)",
            tree.size().width() as f64 / px_per_mm,
            w,
            1e-3,
        );
        let bar = tree
            .node_by_id("scale-bar")
            .expect("the scale bar keeps its id");
        let bbox = bar.abs_bounding_box();
        assert_close(
            "usvg scale bar (mm)",
            bbox.width() as f64 / px_per_mm,
            100.0,
            1e-3,
        );
        // The name, the mass, I3, the weight and the leading edges are on it.
        for words in [
            "small — 1:1 plan",
            "M ",
            "I3 ",
            "coin 2 g",
            "bevel the red (leading) edge",
            "COM",
        ] {
            assert!(svg.contains(words), "the plan shows `{words}`");
        }
    }
}

/// The numbers after `key` in the PDF's uncompressed text.
fn numbers_after(pdf: &[u8], key: &str) -> Vec<Vec<f64>> {
    let text = String::from_utf8_lossy(pdf);
    text.match_indices(key)
        .map(|(i, _)| {
            text[i + key.len()..]
                .split(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-'))
                .filter(|s| !s.is_empty())
                .take(6)
                .filter_map(|s| s.parse().ok())
                .collect()
        })
        .collect()
}

#[test]
fn pdf_pages_are_the_paper_in_points_and_the_plan_fills_them_1_to_1() {
    // One PDF page per sheet page, its MediaBox the paper in points (A4 595.28 × 841.89), the
    // page's SVG drawn as a form XObject scaled to the whole MediaBox (`w 0 0 h 0 0 cm`). The SVG
    // page is the paper in millimetres, so its 100 mm scale bar is 100 × 72/25.4 = 283.46 pt.
    let d = design("classic2d-plan");
    let b = d.boomerang();
    for (paper, w_mm, h_mm) in [(Paper::A4, 210.0, 297.0), (Paper::Letter, 215.9, 279.4)] {
        let sheet = plan_sheet(&d, &b, paper);
        let pdf = plan_pdf(&d, &b, paper).unwrap();
        assert!(pdf.starts_with(b"%PDF-"));
        let boxes = numbers_after(&pdf, "/MediaBox");
        assert_eq!(boxes.len(), sheet.pages.len(), "a MediaBox per page");
        let (pw, ph) = sheet.page_mm;
        assert!(
            (pw, ph) == (w_mm, h_mm) || (pw, ph) == (h_mm, w_mm),
            "the paper, either way up"
        );
        for mb in &boxes {
            assert_eq!(&mb[..2], &[0.0, 0.0]);
            assert_close("MediaBox width (pt)", mb[2], pw * PT_PER_MM, 0.01);
            assert_close("MediaBox height (pt)", mb[3], ph * PT_PER_MM, 0.01);
        }
        let count = numbers_after(&pdf, "/Count ");
        assert_eq!(count[0][0] as usize, sheet.pages.len());
        // The content stream that places each page's drawing.
        let text = String::from_utf8_lossy(&pdf);
        let placements = text.matches("/P0 Do").count();
        assert_eq!(placements, sheet.pages.len());
        let cm = format!(
            "{} 0 0 {} 0 0 cm",
            fmt_pt(pw * PT_PER_MM),
            fmt_pt(ph * PT_PER_MM)
        );
        assert_eq!(
            text.matches(&cm).count(),
            sheet.pages.len(),
            "each page drawn as `{cm}`"
        );
        // The scale bar in page units: the SVG's 100 mm over its page width, times the MediaBox.
        for page in &sheet.pages {
            let bar_pt =
                attr(page, "id=\"scale-bar\"", "width") / attr(page, "<svg", "width") * boxes[0][2];
            assert_close("scale bar (pt)", bar_pt, 100.0 * 72.0 / 25.4, 0.01);
        }
    }
}

/// A point value as pdf-writer writes an f32.
fn fmt_pt(v: f64) -> String {
    format!("{}", v as f32)
}

#[test]
fn a_plan_larger_than_a_page_is_tiled_with_marks() {
    // classic2d is 35 cm tip to tip: two A4 pages, each with its window's dashed edge, the four +
    // marks, its name and its neighbour's.
    let d = design("classic2d-plan");
    let b = d.boomerang();
    let sheet = plan_sheet(&d, &b, Paper::A4);
    assert_eq!(sheet.grid, (1, 2));
    assert!(
        sheet.pages[0].contains("page A1 of 1×2 (right A2)"),
        "{}",
        sheet.pages[0]
    );
    assert!(sheet.pages[1].contains("page A2 of 1×2 (left A1)"));
    for p in &sheet.pages {
        assert!(p.contains("stroke-dasharray=\"2 2\""), "the window's edge");
        assert!(p.matches(" L").count() >= 8, "the + marks");
        assert!(p.contains("id=\"scale-bar\""), "every page has a scale bar");
    }
    // The SVG is then one sheet the size of the whole plan.
    let svg = plan_svg(&d, &b, Paper::A4);
    assert!(attr(&svg, "<svg", "width") > 350.0);
}

/// A page at 2 px per mm, through the crate's one rasteriser.
fn rasterise(svg: &str) -> image::RgbImage {
    boomsim::render::plan_sheet::page_rgb(svg, 2.0).expect("the page rasterises")
}

#[test]
fn golden_tiled_two_blader_on_a4() {
    // Pixels of both A4 pages of classic2d-plan at 2 px/mm against the references, through the
    // one harness at the plan pages' tolerance.
    let d = design("classic2d-plan");
    let b = d.boomerang();
    let sheet = plan_sheet(&d, &b, Paper::A4);
    for (i, page) in sheet.pages.iter().enumerate() {
        let name = format!("plan-classic2d-a4-{}", i + 1);
        golden::assert_matches(&name, &rasterise(page), golden::PLAN_PAGE);
    }
}

#[test]
fn plan_command_follows_the_extension() {
    let dir = tempfile::tempdir().unwrap();
    let pdf = dir.path().join("p.pdf");
    let svg = dir.path().join("p.svg");
    let design = common::design_path("classic2d-plan");
    for (path, magic) in [(&pdf, &b"%PDF-"[..]), (&svg, &b"<svg"[..])] {
        let out = common::boomsim()
            .args([
                "plan",
                "--design",
                &design,
                "--out",
                path.to_str().unwrap(),
                "--paper",
                "letter",
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let bytes = std::fs::read(path).unwrap();
        assert!(bytes.starts_with(magic), "{}", path.display());
        let said = String::from_utf8_lossy(&out.stderr);
        assert!(said.contains("print at 100%"), "{said}");
    }
    let out = common::boomsim()
        .args([
            "plan",
            "--design",
            "classic2d",
            "--out",
            dir.path().join("p.png").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("FILE.pdf or FILE.svg"), "{err}");
}

#[test]
fn bevel_lines_stay_on_their_own_arm() {
    // A two-blader's dingle arm has its leading edge inside the elbow: drawn whole, it ran about
    // 20 mm past the inner corner into the lift arm's wood. The marks are what is left of each
    // leading edge outside every other arm: no point of them lies inside another arm.
    use boomsim::render::plan_sheet::{edge_marks, within_wood};
    for d in [small(), design("classic2d-plan")] {
        let outlines: Vec<Vec<[f64; 2]>> = d
            .arms
            .iter()
            .map(|a| a.plan.as_ref().expect("plan-form arms").outline_m.clone())
            .collect();
        let into_other = |arm: usize, points: &[[f64; 2]]| {
            points.windows(2).any(|w| {
                (0..=20).any(|k| {
                    let f = k as f64 / 20.0;
                    let p = [
                        w[0][0] + f * (w[1][0] - w[0][0]),
                        w[0][1] + f * (w[1][1] - w[0][1]),
                    ];
                    outlines
                        .iter()
                        .enumerate()
                        .any(|(j, o)| j != arm && within_wood(p, o))
                })
            })
        };
        // The test can fail: some whole leading edge does run into the other arm.
        assert!(
            d.arms
                .iter()
                .enumerate()
                .any(|(i, a)| into_other(i, &a.plan.as_ref().expect("plan").leading_edge_m)),
            "{}: no leading edge crosses another arm, so this shows nothing",
            d.name
        );
        let marks = edge_marks(&d);
        for i in 0..d.arms.len() {
            assert!(
                marks.iter().any(|(a, _)| *a == i),
                "{}: arm {i} has no bevel line",
                d.name
            );
        }
        for (arm, run) in &marks {
            assert!(
                !into_other(*arm, run),
                "{}: arm {arm}'s bevel line {run:?} runs into another arm",
                d.name
            );
        }
    }
}

#[test]
fn a_tiled_page_carries_only_what_it_shows() {
    // Every page of a tiled plan used to carry the whole drawing. classic2d-plan on A4 is two
    // pages side by side: each arm's label is on the page that shows it, not on both.
    let d = design("classic2d-plan");
    let b = d.boomerang();
    let sheet = plan_sheet(&d, &b, Paper::A4);
    assert_eq!(sheet.pages.len(), 2);
    let whole = plan_svg(&d, &b, Paper::A4);
    for arm in &d.arms {
        let label = format!("{}: bevel", arm.name);
        let on: Vec<usize> = (0..2)
            .filter(|i| sheet.pages[*i].contains(&label))
            .collect();
        assert_eq!(on.len(), 1, "{label} is on pages {on:?}");
        assert!(whole.contains(&label));
    }
    // The plan names a generic family after DejaVu Sans, so a viewer without it stays sans-serif.
    assert!(whole.contains("font-family=\"DejaVu Sans, sans-serif\""));
    assert!(!whole.contains("font-family=\"DejaVu Sans\""));
}

/// The file `design new` writes for these arguments (its first throw: the plan does not need it).
fn starter(args: boomsim::design::starter::StarterArgs) -> Design {
    let s = args.validate().unwrap();
    Design::from_toml("starter", &s.to_toml(&s.first_throw(), &[])).unwrap()
}

/// The corners of the outline's strokes in `svg` (a whole-plan sheet, [`plan_svg`]), in the
/// drawing's millimetres (the sheet's group moves the drawing; its paths keep their own).
fn outline_points(svg: &str) -> Vec<[f64; 2]> {
    svg.lines()
        .filter(|l| l.contains("stroke=\"black\" stroke-width=\"0.8\""))
        .flat_map(|l| {
            let d = l.split("d=\"").nth(1).unwrap().split('"').next().unwrap();
            let n: Vec<f64> = d
                .split(['M', 'L', 'Z', ' '])
                .filter(|s| !s.is_empty())
                .map(|s| s.parse().unwrap())
                .collect();
            n.chunks(2).map(|p| [p[0], p[1]]).collect::<Vec<_>>()
        })
        .collect()
}

#[test]
fn a_tiled_plan_is_spread_evenly_over_its_pages() {
    // `design new --elbow 130` on A4 was cut from the drawing's left edge into four portrait
    // columns of 190 mm, the fourth carrying the last 2 mm of the drawing's margin and nothing
    // of the plan. The windows are now laid over what is drawn with the slack shared by the
    // first and last column: three pages, each end page more than half full.
    use boomsim::design::starter::StarterArgs;
    let wide = starter(StarterArgs {
        elbow_deg: Some(130.0),
        ..StarterArgs::default()
    });
    let sheet = plan_sheet(&wide, &wide.boomerang(), Paper::A4);
    assert_eq!(sheet.grid, (1, 3), "{:?}", sheet.windows_mm);
    let designs = [
        wide,
        starter(StarterArgs::default()),
        starter(StarterArgs {
            elbow_deg: Some(80.0),
            length_cm: 60.0,
            ..StarterArgs::default()
        }),
        starter(StarterArgs {
            arms: 3,
            length_cm: 40.0,
            ..StarterArgs::default()
        }),
        design("classic2d-plan"),
    ];
    for d in &designs {
        let b = d.boomerang();
        for paper in [Paper::A4, Paper::Letter] {
            let sheet = plan_sheet(d, &b, paper);
            let (rows, cols) = sheet.grid;
            let what = format!("{} on {paper:?}, {rows}×{cols}", d.name);
            assert!(rows * cols > 1, "{what}: tiled");
            assert_eq!(sheet.windows_mm.len(), rows * cols, "{what}");
            let (pw, ph) = sheet.page_mm;
            let win = (pw - 20.0, ph - 34.0);
            // Never more pages than cutting the whole drawing from its corner took: the sheet
            // is the drawing with a 10 mm margin on three sides and the 24 mm footer below.
            let whole = plan_svg(d, &b, paper);
            let (dw, dh) = (
                attr(&whole, "<svg", "width") - 20.0,
                attr(&whole, "<svg", "height") - 34.0,
            );
            let old = [paper.size_mm(), (paper.size_mm().1, paper.size_mm().0)]
                .map(|(w, h)| ((dw / (w - 20.0)).ceil() * (dh / (h - 34.0)).ceil()) as usize);
            assert!(
                rows * cols <= old[0].min(old[1]),
                "{what}: more pages than the {old:?} of old"
            );
            // The windows abut, row by row and column by column.
            for r in 0..rows {
                for c in 0..cols {
                    let w = sheet.windows_mm[r * cols + c];
                    assert_close("window width (mm)", w[2] - w[0], win.0, 1e-9);
                    assert_close("window height (mm)", w[3] - w[1], win.1, 1e-9);
                    if c > 0 {
                        assert_close(
                            "abut across",
                            w[0],
                            sheet.windows_mm[r * cols + c - 1][2],
                            1e-9,
                        );
                    }
                    if r > 0 {
                        assert_close(
                            "abut down",
                            w[1],
                            sheet.windows_mm[(r - 1) * cols + c][3],
                            1e-9,
                        );
                    }
                }
            }
            let (x0, y0) = (sheet.windows_mm[0][0], sheet.windows_mm[0][1]);
            let (x1, y1) = (x0 + cols as f64 * win.0, y0 + rows as f64 * win.1);
            // Every corner of the outline is on a page.
            let points = outline_points(&whole);
            assert!(points.len() > 10, "{what}: {} outline points", points.len());
            for p in &points {
                assert!(
                    (x0..=x1).contains(&p[0]) && (y0..=y1).contains(&p[1]),
                    "{what}: outline point {p:?} on no page ({x0}..{x1} × {y0}..{y1})"
                );
            }
            // No end column or row carries a sliver: along a side cut into two or more, every
            // window holds more than half its length of what is drawn.
            let drawn = sheet.drawn_mm;
            for (count, start, len, lo, hi, side) in [
                (cols, x0, win.0, drawn[0], drawn[2], "column"),
                (rows, y0, win.1, drawn[1], drawn[3], "row"),
            ] {
                for i in 0..count {
                    let a = start + i as f64 * len;
                    let share = (hi.min(a + len) - lo.max(a)) / len;
                    assert!(
                        count < 2 || share > 0.5,
                        "{what}: {side} {} holds {:.0}% of a window",
                        i + 1,
                        100.0 * share
                    );
                }
            }
        }
    }
}
