//! The scatter figure: where N scattered throws were caught and where every one came down, seen
//! from above over the field's grey circles (X into the wind to the right, the thrower's left
//! up, one scale), the catch radius the title's share counts drawn, the mean landing point and
//! the 1-σ ellipse of the landings drawn (so every landing it summarises is plotted), the given
//! throw's own path for reference, and a header with the shares. No file I/O.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::batch_figure::{Drawn, Look, Swatch, header, legend, legend_height};
use super::colours::Rgb;
use super::error::RenderError;
use super::field::{Ground, circle_runs, ground_step};
use super::lines::smooth_line;
use super::options::{ACCURACY_CIRCLES_M, AUSSIE_LINES_M};
use super::output::Render;
use super::size::FigureSize;
use crate::sim::{Flight, Return, SimConfig};
use crate::study::batch::{Scatter, ScatterStats};
use crate::theme;
use crate::throw::ThrowParam;
use crate::units::fmt_num;

/// A caught throw's dot (Okabe–Ito blue).
const CAUGHT: Rgb = super::colours::OI_BLUE;
/// A landed throw's cross (Okabe–Ito vermillion).
const LANDED: Rgb = super::colours::OI_VERMILLION;
/// The given throw's path: lighter than the grey rings, as the flight figures' shadow.
const GIVEN_PATH: Rgb = (200, 200, 200);

/// What the scatter figure shows.
#[derive(Debug, Clone, Copy)]
pub struct ScatterFigure<'a> {
    /// The design's name.
    pub design_name: &'a str,
    /// The settings the throws were flown with.
    pub config: &'a SimConfig,
    /// The throws and their flights.
    pub scatter: &'a Scatter,
    /// What they add up to.
    pub stats: &'a ScatterStats,
    /// The flight of the throw scattered around (its path is drawn faintly).
    pub base: &'a Flight,
}

impl Render for ScatterFigure<'_> {
    type Options = FigureSize;

    fn size(size: &FigureSize) -> FigureSize {
        *size
    }

    fn draw_svg(&self, size: &FigureSize) -> Result<String, RenderError> {
        super::batch_figure::document(self, *size)
    }
}

impl super::batch_figure::BatchFigure for ScatterFigure<'_> {
    const NAME: &'static str = "scatter";
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, look: &Look) -> Drawn<DB> {
        draw(root, self, look)
    }
}

fn pct(s: &crate::study::batch::Share) -> String {
    format!("{:.0}%", s.percent())
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &ScatterFigure<'_>,
    look: &Look,
) -> Drawn<DB> {
    let look = *look;
    root.fill(&Look::colour(theme::PAPER.rgb))?;
    let sc = fig.scatter;
    let st = fig.stats;
    let t = &sc.base;

    let title = format!(
        "{} — {} scattered throws: {} caught within {} m",
        crate::present::named_for_hand(fig.design_name, t.hand),
        st.throws,
        pct(&st.comes_back),
        fmt_num(sc.spec.within_m)
    );
    let mut throw_line = crate::present::throw_parts(t);
    throw_line.push(crate::present::to_wind_words(t));
    let sigmas: Vec<String> = ThrowParam::ALL
        .into_iter()
        .filter(|p| sc.spec.spread.get(*p) > 0.0)
        .map(|p| {
            let sigma = format!("±{}", fmt_num(sc.spec.spread.get(p)));
            format!(
                "{} {}",
                p.label(),
                crate::units::with_unit(&sigma, p.unit())
            )
        })
        .collect();
    throw_line.push(if sigmas.is_empty() {
        "no scatter".to_string()
    } else {
        format!("1 σ: {}", sigmas.join(", "))
    });
    let mut shares = vec![
        format!("caught within 2 m {}", pct(&st.caught_within_2m)),
        format!("within 5 m {}", pct(&st.caught_within_5m)),
        format!("landed inside 10 m {}", pct(&st.landed_within_10m)),
        format!(
            "fell short of {} m {}",
            fmt_num(fig.config.min_range_m),
            pct(&st.fell_short)
        ),
    ];
    if st.failed.count > 0 {
        shares.push(format!("diverged {}", pct(&st.failed)));
    }
    shares.push(format!("seed {}", sc.spec.seed));
    let body = header(root, &look, &title, [&throw_line, &shares])?;

    let (bw, bh) = body.dim_in_pixel();
    let legend_h = legend_height(&look, 2);
    let (chart_area, lower) = body.split_vertically(bh.saturating_sub(legend_h));

    // The ground: the 10 m circle and every point, one scale on both axes.
    let (mut x0, mut x1, mut y0, mut y1) = (-10.5f64, 10.5f64, -10.5f64, 10.5f64);
    let mut extend = |p: [f64; 2]| {
        if p[0].is_finite() && p[1].is_finite() {
            x0 = x0.min(p[0]);
            x1 = x1.max(p[0]);
            y0 = y0.min(p[1]);
            y1 = y1.max(p[1]);
        }
    };
    for f in sc.throws.iter().filter_map(|t| t.flight.as_ref().ok()) {
        if let Some(p) = f.landing_point_m {
            extend(p);
        }
        if let Some(c) = f.catch {
            extend([c.position_m[0], c.position_m[1]]);
        }
    }
    let pad = 0.04 * (x1 - x0).max(y1 - y0);
    let x_label = (look.small_px * 1.9 + look.text_px * 1.5).round() as u32;
    let y_label = (look.small_px * 3.0 + look.text_px * 1.7).round() as u32;
    let pw = bw.saturating_sub(x_label + 3 * look.margin).max(1) as f64;
    let ph = (bh - legend_h).saturating_sub(x_label + look.margin).max(1) as f64;
    let step_round = 1.0;
    let ground = Ground {
        x_min: ((x0 - pad) / step_round).floor() * step_round,
        x_max: ((x1 + pad) / step_round).ceil() * step_round,
        y_min: ((y0 - pad) / step_round).floor() * step_round,
        y_max: ((y1 + pad) / step_round).ceil() * step_round,
    }
    .with_aspect(pw / ph);
    let mut chart = ChartBuilder::on(&chart_area)
        .margin_top(look.margin / 2)
        .margin_bottom(look.margin / 2)
        .margin_left(look.margin)
        .margin_right(2 * look.margin)
        .x_label_area_size(x_label)
        .y_label_area_size(y_label)
        .build_cartesian_2d(ground.x_min..ground.x_max, ground.y_min..ground.y_max)?;
    chart
        .plotting_area()
        .fill(&Look::colour(theme::GROUND.rgb))?;
    let step = ground_step(ground.size().0.max(ground.size().1));
    let fmt = |v: &f64| format!("{v:.0}");
    let ink = Look::colour(theme::INK.rgb);
    chart
        .configure_mesh()
        .x_labels((ground.size().0 / step).round() as usize + 1)
        .y_labels((ground.size().1 / step).round() as usize + 1)
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .x_desc("X, into the wind (m)")
        .y_desc(if look.printed {
            "Y, left (m)"
        } else {
            "Y, thrower's left (m)"
        })
        .label_style(look.text(look.small_px))
        .axis_desc_style(look.text(look.text_px))
        .bold_line_style(Look::colour(theme::GRID.rgb).stroke_width(look.hair))
        .light_line_style(TRANSPARENT)
        .axis_style(ink.stroke_width(look.hair))
        .set_all_tick_mark_size(look.px(4.0))
        .draw()?;
    let plot = chart.plotting_area();

    // The field's circles (labelled after the points, on the ray clearest of them).
    let circles: Vec<(f64, Rgb)> = ACCURACY_CIRCLES_M
        .iter()
        .map(|r| (*r, super::colours::ACCURACY_GREY))
        .chain(AUSSIE_LINES_M.iter().map(|r| (*r, theme::AUSSIE_LINE.rgb)))
        .collect();
    for (radius, colour) in &circles {
        for run in circle_runs(*radius, &ground) {
            smooth_line(plot, run, Look::colour(*colour).stroke_width(2 * look.hair))?;
        }
    }

    // The given throw's own path, faint, for orientation.
    let path: Vec<(f64, f64)> = fig
        .base
        .samples
        .iter()
        .map(|s| (s.position_m[0], s.position_m[1]))
        .filter(|(x, y)| ground.contains(*x, *y))
        .collect();
    if path.len() > 1 {
        plot.draw(&PathElement::new(
            path,
            Look::colour(GIVEN_PATH).stroke_width(2 * look.hair),
        ))?;
    }

    // The catch radius the title's share counts: dashed, in the caught dots' blue.
    let catch_radius = Look::colour(CAUGHT).stroke_width(2 * look.hair);
    for run in circle_runs(sc.spec.within_m, &ground) {
        // Dashes of 8 points in 720 around the circle, gaps of 4.
        for (i, dash) in run.chunks(4).enumerate() {
            if i % 3 != 2 {
                let mut dash = dash.to_vec();
                if let Some(next) = run.get((i + 1) * 4) {
                    dash.push(*next);
                }
                plot.draw(&PathElement::new(dash, catch_radius))?;
            }
        }
    }

    // Each throw by its outcome's shape, half transparent so that crowds show: a caught throw
    // as a dot where it was caught and a ring where it came down after (the ellipse summarises
    // every landing, so every landing is drawn), any other as a cross where it came down
    // (vermillion when it passed the minimum range but was not caught on its way back, grey
    // when it fell short). Colours from Okabe–Ito, told apart by shape too.
    let r = ((look.small_px * 0.28).round() as i32).max(2);
    for f in sc.throws.iter().filter_map(|t| t.flight.as_ref().ok()) {
        match (f.outcome, f.catch, f.landing_point_m) {
            (Return::Caught { .. }, Some(c), landing) => {
                if let Some(p) = landing {
                    plot.draw(&Circle::new(
                        (p[0], p[1]),
                        r,
                        Look::colour(CAUGHT).mix(0.5).stroke_width(look.hair),
                    ))?;
                }
                plot.draw(&Circle::new(
                    (c.position_m[0], c.position_m[1]),
                    r,
                    Look::colour(CAUGHT).mix(0.5).filled(),
                ))?;
            }
            (outcome, _, Some(p)) => {
                let colour = if matches!(outcome, Return::FellShort { .. }) {
                    theme::RELEASE_HEIGHT.rgb
                } else {
                    LANDED
                };
                plot.draw(&Cross::new(
                    (p[0], p[1]),
                    r,
                    Look::colour(colour).mix(0.5).stroke_width(look.hair * 2),
                ))?;
            }
            _ => {}
        }
    }

    // Mean landing point and the 1-σ ellipse.
    if let Some(l) = &st.landing {
        let a = l.major_axis_deg.to_radians();
        let pts: Vec<(f64, f64)> = (0..=180)
            .map(|i| {
                let u = std::f64::consts::TAU * i as f64 / 180.0;
                let (ex, ey) = (l.sigma_major_m * u.cos(), l.sigma_minor_m * u.sin());
                (
                    l.mean_m[0] + ex * a.cos() - ey * a.sin(),
                    l.mean_m[1] + ex * a.sin() + ey * a.cos(),
                )
            })
            .collect();
        plot.draw(&PathElement::new(pts, ink.stroke_width(look.line_w)))?;
        let (mx, my) = (l.mean_m[0], l.mean_m[1]);
        let arm = (look.small_px * 0.7).round() as i32;
        let s = ink.stroke_width(look.thick());
        plot.draw(&(EmptyElement::at((mx, my)) + PathElement::new(vec![(-arm, 0), (arm, 0)], s)))?;
        plot.draw(&(EmptyElement::at((mx, my)) + PathElement::new(vec![(0, -arm), (0, arm)], s)))?;
    }

    // Circle labels on the diagonal ray with the fewest points near them, boxed.
    let points: Vec<[f64; 2]> = sc
        .throws
        .iter()
        .filter_map(|t| t.flight.as_ref().ok())
        .flat_map(|f| {
            f.landing_point_m
                .into_iter()
                .chain(f.catch.map(|c| [c.position_m[0], c.position_m[1]]))
        })
        .collect();
    let crowding = |a: f64| {
        ACCURACY_CIRCLES_M
            .iter()
            .map(|r| {
                let (x, y) = (r * a.cos(), r * a.sin());
                points
                    .iter()
                    .filter(|p| (p[0] - x).hypot(p[1] - y) < 1.0)
                    .count()
            })
            .sum::<usize>()
    };
    let ray = (0..8)
        .map(|i| std::f64::consts::FRAC_PI_4 * i as f64 + std::f64::consts::FRAC_PI_8)
        .min_by_key(|a| crowding(*a))
        .unwrap_or(0.0);
    let small = look
        .text(look.small_px)
        .pos(Pos::new(HPos::Center, VPos::Center));
    for (radius, _) in &circles {
        let (x, y) = (radius * ray.cos(), radius * ray.sin());
        if ground.contains(x, y) {
            let text = format!("{radius:.0} m");
            let (tw, th) = plot.estimate_text_size(&text, &small).unwrap_or((0, 0));
            plot.draw(
                &(EmptyElement::at((x, y))
                    + Rectangle::new(
                        [
                            (
                                -(tw as i32) / 2 - look.px(2.0),
                                -(th as i32) / 2 - look.px(2.0),
                            ),
                            (tw as i32 / 2 + look.px(2.0), th as i32 / 2 + look.px(2.0)),
                        ],
                        Look::colour(theme::GROUND.rgb).filled(),
                    )
                    + Text::new(text, (0, 0), small.clone())),
            )?;
        }
    }

    // The thrower.
    let tr = (look.small_px * 0.42).round() as i32;
    let label = look
        .text(look.small_px)
        .pos(Pos::new(HPos::Right, VPos::Top));
    let (lw, lh) = plot.estimate_text_size("thrower", &label).unwrap_or((0, 0));
    let (lx, ly) = (-tr - look.px(3.0), tr + look.px(2.0));
    plot.draw(
        &(EmptyElement::at((0.0, 0.0))
            + Circle::new(
                (0, 0),
                tr + look.px(1.0),
                Look::colour(theme::THROWER.rgb).filled(),
            )
            + Rectangle::new(
                [
                    (lx - lw as i32 - look.px(2.0), ly - look.px(1.0)),
                    (lx + look.px(2.0), ly + lh as i32 + look.px(1.0)),
                ],
                Look::colour(theme::GROUND.rgb).filled(),
            )
            + Text::new("thrower".to_string(), (lx, ly), label.clone())),
    )?;

    // In print, the words a column has room for.
    let words = |screen: &str, print: &str| if look.printed { print } else { screen }.to_string();
    let mut items = vec![
        (Swatch::Dot(CAUGHT), "caught".to_string()),
        (
            Swatch::Hollow(CAUGHT),
            words("came down after a catch", "its landing"),
        ),
        (
            Swatch::Dashed(CAUGHT),
            format!(
                "{} m{}",
                fmt_num(sc.spec.within_m),
                words(" from the thrower", "")
            ),
        ),
        (
            Swatch::Cross(LANDED),
            words("down, not caught", "not caught"),
        ),
        (
            Swatch::Cross(theme::RELEASE_HEIGHT.rgb),
            "fell short".to_string(),
        ),
    ];
    if let Some(l) = &st.landing {
        items.push((
            Swatch::Plus(theme::INK.rgb),
            format!(
                "{}, 1 σ ellipse (semi-axes {:.1} and {:.1} m)",
                words("mean landing", "mean"),
                l.sigma_major_m,
                l.sigma_minor_m
            ),
        ));
    }
    items.push((Swatch::Line(GIVEN_PATH), "given throw".to_string()));
    legend(&lower, &look, &items)
}
