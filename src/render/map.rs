//! The return-map figure: one coloured cell per throw of the map, with a labelled colour key,
//! the outline of the cells caught within 2 m, fell-short cells greyed, failed flights marked,
//! the given throw marked, axes with units, and a header naming the design, the value and the
//! parameters held fixed. Also the sizes and header shared with the scatter figure. No file I/O.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::batch_figure::{Drawn, Look, Swatch, header, legend, legend_height};
use super::error::RenderError;
use super::output::Render;
use super::size::FigureSize;
use super::ticks::format_tick;
use super::vector::SUPERSAMPLE;
use crate::design::Design;
use crate::design::Param;
use crate::sim::SimConfig;
use crate::study::batch::{MapValue, ReturnMap};
use crate::theme;
use crate::throw::ThrowParam;
use crate::units::fmt_num;
use crate::units::nice_step;

/// Distance within which the outlined cells are caught (m).
pub const OUTLINE_WITHIN_M: f64 = 2.0;

/// What the map figure shows.
#[derive(Debug, Clone, Copy)]
pub struct MapFigure<'a> {
    /// The design (for its name and arm names).
    pub design: &'a Design,
    /// The settings the map was flown with.
    pub config: &'a SimConfig,
    /// The computed map (the whole map, not a shard).
    pub map: &'a ReturnMap,
}

/// An axis title with its unit: `layover (°)`, `tape flaps`.
fn axis_title(label: &str, unit: &str) -> String {
    if unit.is_empty() {
        label.to_string()
    } else {
        format!("{label} ({unit})")
    }
}

/// What a map axis shows of its parameter: a throw parameter as it is; a tuning value as the
/// arm's own value plus the adjustment (the arm's twist −1.5° and an offset of 1° read −0.5°, not
/// "twist 1"), named after what it then is (`lift arm twist`, `lift arm mass`). `all.*` shows
/// the arms' mean; a shape value (`elbow`, `lift.length`) is shown as it is. Returns the value to add to the parameter's and the axis's name (no unit).
fn shown(param: Param, design: &Design) -> (f64, String) {
    let arm_name = |arm: usize| design.arms.get(arm).map_or("?", |a| a.name.as_str());
    match param {
        Param::Throw(p) => (0.0, p.label().to_string()),
        Param::Arm { arm, value } => (
            value.base(design, arm),
            format!("{} {}", arm_name(arm), value.base_name()),
        ),
        Param::AllArms(value) => {
            let n = design.arms.len().max(1);
            let mean = (0..design.arms.len())
                .map(|arm| value.base(design, arm))
                .sum::<f64>()
                / n as f64;
            (mean, format!("{}, mean of every arm", value.base_name()))
        }
        // A shape value is the design file's own value already.
        Param::Shape(_) => (0.0, param.label(design)),
    }
}

/// A parameter value with its unit, as a header says it: `spin 21.0 Hz`, `layover 40°`.
fn param_text(p: ThrowParam, v: f64) -> String {
    match p {
        ThrowParam::Spin | ThrowParam::Speed | ThrowParam::Wind => {
            format!("{} {v:.1} {}", p.label(), p.unit())
        }
        ThrowParam::Height => format!("released at {v:.2} m"),
        _ => format!("{} {v:.0}°", p.label()),
    }
}

/// The farthest distance the key of a `catch` or `landing` map tells apart (m): beyond it a
/// throw does not come back in a thrower's sense, and the key's last colour stands for that
/// distance or more ("≥ 25"), so that one far landing does not wash out the near cells.
pub const KEY_CAP_M: f64 = 25.0;

/// Whether the key's last colour stands for its top value or more (`≥` on its label).
fn key_is_open(value: MapValue) -> bool {
    matches!(value, MapValue::Catch | MapValue::Landing)
}

/// The value range of the key: `(low, high)`, from 0 for distances and shares; a catch or
/// landing key stops at [`KEY_CAP_M`].
fn key_range(map: &ReturnMap) -> (f64, f64) {
    let values = map
        .cells
        .iter()
        .filter(|c| c.outcome() != "fell_short")
        .filter_map(|c| c.value());
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    match map.spec.value {
        MapValue::Forgiveness => (0.0, 100.0),
        MapValue::Catch | MapValue::Landing | MapValue::Range | MapValue::Height => {
            let top = if hi.is_finite() {
                let step = nice_step(hi / 5.0);
                (hi / step).ceil().max(1.0) * step
            } else {
                10.0
            };
            if key_is_open(map.spec.value) {
                (0.0, top.min(KEY_CAP_M))
            } else {
                (0.0, top)
            }
        }
        MapValue::TimeAloft => {
            if lo.is_finite() && hi > lo {
                let step = nice_step((hi - lo) / 5.0);
                ((lo / step).floor() * step, (hi / step).ceil() * step)
            } else if hi.is_finite() {
                (0.0, hi.max(1.0))
            } else {
                (0.0, 10.0)
            }
        }
    }
}

/// Where `v` sits on the key, 0 to 1, bright for the better end.
fn key_share(value: MapValue, (lo, hi): (f64, f64), v: f64) -> f64 {
    let s = ((v - lo) / (hi - lo).max(1e-12)).clamp(0.0, 1.0);
    if value.smaller_is_better() {
        1.0 - s
    } else {
        s
    }
}

impl Render for MapFigure<'_> {
    type Options = FigureSize;

    fn size(size: &FigureSize) -> FigureSize {
        *size
    }

    fn draw_svg(&self, size: &FigureSize) -> Result<String, RenderError> {
        super::batch_figure::document(self, *size)
    }
}

impl super::batch_figure::BatchFigure for MapFigure<'_> {
    const NAME: &'static str = "map";
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>, look: &Look) -> Drawn<DB> {
        draw(root, self, look)
    }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &MapFigure<'_>,
    look: &Look,
) -> Drawn<DB> {
    let map = fig.map;
    let design = fig.design;
    let look = *look;
    root.fill(&Look::colour(theme::PAPER.rgb))?;

    // Header: what the cells show; what is held fixed; how it was flown and what came of it.
    let value = map.spec.value;
    let title = format!(
        "{} — return map: {}",
        crate::present::named_for_hand(&design.name, design.hand),
        match value {
            MapValue::Catch => "how far from the thrower it comes back".to_string(),
            MapValue::Forgiveness => format!(
                "share of scattered throws caught within {} m",
                fmt_num(map.spec.forgiveness.within_m)
            ),
            v => crate::present::map_value_words(v).to_string(),
        }
    );
    let on_axis = |p: ThrowParam| {
        [map.spec.x.param, map.spec.y.param]
            .iter()
            .any(|a| a.overlaps(&Param::Throw(p)))
    };
    let mut fixed: Vec<String> = ThrowParam::ALL
        .into_iter()
        .filter(|p| !on_axis(*p))
        .filter(|p| *p != ThrowParam::Incidence || map.throw.incidence_deg != 0.0)
        .map(|p| param_text(p, p.get(&map.throw)))
        .collect();
    if map.throw.wind_m_s == 0.0 {
        fixed.retain(|s| !s.starts_with("wind "));
        fixed.push("calm".to_string());
    }
    for (arm, t) in map.tuning.arms.iter().enumerate() {
        if !t.is_zero() {
            fixed.push(format!("{} arm tuned", design.arms[arm].name));
        }
    }
    let n = map.cells.len();
    let count = |f: &dyn Fn(&crate::study::batch::MapCell) -> bool| {
        map.cells.iter().filter(|c| f(c)).count()
    };
    let caught2 = count(&|c| {
        c.flight
            .as_ref()
            .is_ok_and(|f| f.summary.outcome.caught_within(OUTLINE_WITHIN_M))
    });
    let short = count(&|c| c.outcome() == "fell_short");
    let failed = count(&|c| c.flight.is_err());
    // Cells whose flight diverged, and cells whose design (a shape the file refuses: arms
    // overlapping at the hub, …) or settings could not be flown at all.
    let diverged = count(&|c| c.outcome() == "diverged");
    let refused = failed - diverged;
    let preset = fig
        .config
        .preset_name()
        .map_or("custom steps".to_string(), |p| {
            format!("{} preset", p.name())
        });
    let mut info = vec![
        format!(
            "{} × {} throws ({preset})",
            map.spec.x.count, map.spec.y.count
        ),
        format!("{caught2} caught within 2 m"),
        format!(
            "{short} fell short of {} m",
            fmt_num(fig.config.min_range_m)
        ),
    ];
    if diverged > 0 {
        info.push(format!("{diverged} diverged"));
    }
    if refused > 0 {
        info.push(format!("{refused} refused (design or settings)"));
    }
    if value == MapValue::Forgiveness {
        info.push(format!(
            "{} scattered throws a cell, seed {}",
            map.spec.forgiveness.throws, map.spec.forgiveness.seed
        ));
    }
    let _ = n;
    let body = header(root, &look, &title, [&fixed, &info])?;

    // Body: the chart, the key strip at its right, the legend row under both.
    let (bw, bh) = body.dim_in_pixel();
    let legend_h = legend_height(&look, 1);
    let (upper, lower) = body.split_vertically(bh.saturating_sub(legend_h));
    let key_w = (look.small_px * 8.0).round() as u32;
    let (chart_area, key_area) = upper.split_horizontally(bw.saturating_sub(key_w));

    let (xa, ya) = (&map.spec.x, &map.spec.y);
    let ((x_base, x_name), (y_base, y_name)) = (shown(xa.param, design), shown(ya.param, design));
    // Every position on the chart is a shown value: the parameter's plus the base.
    let (dx, dy) = (xa.step(), ya.step());
    let x_range = (xa.low + x_base - dx / 2.0)..(xa.high + x_base + dx / 2.0);
    let y_range = (ya.low + y_base - dy / 2.0)..(ya.high + y_base + dy / 2.0);
    let x_label = (look.small_px * 1.9 + look.text_px * 1.5).round() as u32;
    let y_label = (look.small_px * 3.4 + look.text_px * 1.7).round() as u32;
    let mut chart = ChartBuilder::on(&chart_area)
        .margin_top(look.margin / 2)
        .margin_bottom(look.margin / 2)
        .margin_left(look.margin)
        .margin_right(look.margin)
        .x_label_area_size(x_label)
        .y_label_area_size(y_label)
        .build_cartesian_2d(x_range.clone(), y_range.clone())?;
    let x_title = axis_title(&x_name, xa.param.unit());
    let y_title = axis_title(&y_name, ya.param.unit());
    // About eight ticks an axis; in print, as many as leave room for the 7 pt labels.
    let (x_div, y_div) = if look.printed {
        let (cw, ch) = chart_area.dim_in_pixel();
        let room = |px: u32, per: f64| (px as f64 / (look.small_px * per)).floor().clamp(2.0, 8.0);
        (room(cw, 4.5), room(ch, 2.4))
    } else {
        (8.0, 8.0)
    };
    let x_step = nice_step((xa.high - xa.low).abs().max(dx) / x_div);
    let y_step = nice_step((ya.high - ya.low).abs().max(dy) / y_div);
    let x_fmt = move |v: &f64| format_tick(*v, x_step);
    let y_fmt = move |v: &f64| format_tick(*v, y_step);
    let ink = Look::colour(theme::INK.rgb);
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(((x_range.end - x_range.start) / x_step).round() as usize + 1)
        .y_labels(((y_range.end - y_range.start) / y_step).round() as usize + 1)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .x_desc(x_title)
        .y_desc(y_title)
        .label_style(look.text(look.small_px))
        .axis_desc_style(look.text(look.text_px))
        .axis_style(ink.stroke_width(look.hair))
        .set_all_tick_mark_size(look.px(4.0))
        .draw()?;

    let range = key_range(map);
    let nx = xa.count;
    let ny = ya.count;
    let mut grid: Vec<Option<&crate::study::batch::MapCell>> = vec![None; nx * ny];
    for c in &map.cells {
        grid[c.iy * nx + c.ix] = Some(c);
    }
    let plot = chart.plotting_area();
    let rect = |ix: usize, iy: usize| {
        let (x, y) = (xa.value(ix) + x_base, ya.value(iy) + y_base);
        [(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)]
    };
    // Cells.
    for c in map.cells.iter() {
        let colour = match (&c.flight, c.outcome()) {
            (Err(_), _) => theme::DIVERGED.rgb,
            (Ok(_), "fell_short") => theme::FELL_SHORT.rgb,
            (Ok(f), _) => match f.value {
                Some(v) => theme::value_ramp(key_share(value, range, v)),
                None => theme::NO_VALUE.rgb,
            },
        };
        // Each cell reaches an image pixel into its neighbours: anti-aliased, two edges that
        // merely meet each let the paper show through half a pixel, a light seam at every cell
        // boundary that reads as a grid. Overlapping, the later cell's edge blends into the
        // earlier cell's colour instead, so equal cells tile as one colour.
        let [a, b] = rect(c.ix, c.iy);
        let (pa, pb) = (plot.map_coordinate(&a), plot.map_coordinate(&b));
        let k = SUPERSAMPLE as i32;
        let ext = |inner: bool| if inner { k } else { 0 };
        let (x0, x1) = (
            pa.0.min(pb.0) - ext(c.ix > 0),
            pa.0.max(pb.0) + ext(c.ix + 1 < nx),
        );
        // Screen y runs down: the cell above (iy + 1) is at smaller y.
        let (y0, y1) = (
            pa.1.min(pb.1) - ext(c.iy + 1 < ny),
            pa.1.max(pb.1) + ext(c.iy > 0),
        );
        plot.use_screen_coord().draw(&Rectangle::new(
            [(x0, y0), (x1, y1)],
            Look::colour(colour).filled(),
        ))?;
    }
    // Landed cells (came back far enough, but down on the ground rather than through the catch
    // band) are hatched, so they never read as catches of the same distance.
    let hatch = WHITE.mix(0.85).stroke_width(look.hair * 2);
    let landed = map.cells.iter().any(|c| c.outcome() == "landed");
    for c in map.cells.iter().filter(|c| c.outcome() == "landed") {
        let [(x0, y0), (x1, y1)] = rect(c.ix, c.iy);
        plot.draw(&PathElement::new(vec![(x0, y0), (x1, y1)], hatch))?;
    }
    // Failed flights carry a cross too, so they read without colour.
    let cross = ((look.small_px * 0.3).round() as i32).max(2);
    for c in map.cells.iter().filter(|c| c.flight.is_err()) {
        plot.draw(&Cross::new(
            (c.x + x_base, c.y + y_base),
            cross,
            WHITE.stroke_width(look.hair),
        ))?;
    }
    // The outline of the cells caught within 2 m: every edge between such a cell and one that
    // is not (or the map's border).
    let inside = |ix: isize, iy: isize| -> bool {
        if ix < 0 || iy < 0 || ix as usize >= nx || iy as usize >= ny {
            return false;
        }
        grid[iy as usize * nx + ix as usize].is_some_and(|c| {
            c.flight
                .as_ref()
                .is_ok_and(|f| f.summary.outcome.caught_within(OUTLINE_WITHIN_M))
        })
    };
    let outline = Look::colour(theme::CAUGHT_OUTLINE.rgb).stroke_width(look.thick());
    // A white halo under the outline, so it stands out on dark cells as on light ones.
    let halo = WHITE.stroke_width(look.thick() + 2 * look.line_w);
    let mut edges_drawn = Vec::new();
    for iy in 0..ny as isize {
        for ix in 0..nx as isize {
            if !inside(ix, iy) {
                continue;
            }
            let [(x0, y0), (x1, y1)] = rect(ix as usize, iy as usize);
            let edges = [
                (inside(ix - 1, iy), [(x0, y0), (x0, y1)]),
                (inside(ix + 1, iy), [(x1, y0), (x1, y1)]),
                (inside(ix, iy - 1), [(x0, y0), (x1, y0)]),
                (inside(ix, iy + 1), [(x0, y1), (x1, y1)]),
            ];
            for (neighbour, edge) in edges {
                if !neighbour {
                    edges_drawn.push(edge);
                }
            }
        }
    }
    for style in [halo, outline] {
        for edge in &edges_drawn {
            plot.draw(&PathElement::new(edge.to_vec(), style))?;
        }
    }
    // The given throw.
    let gx = xa.param.get(design, &map.throw, &map.tuning) + x_base;
    let gy = ya.param.get(design, &map.throw, &map.tuning) + y_base;
    let r = (look.small_px * 0.55).round() as i32;
    let given_shown = x_range.contains(&gx) && y_range.contains(&gy);
    if given_shown {
        plot.draw(&Circle::new((gx, gy), r, WHITE.filled()))?;
        plot.draw(&Circle::new((gx, gy), r, ink.stroke_width(2 * look.hair)))?;
        plot.draw(&Circle::new((gx, gy), look.px(2.0), ink.filled()))?;
    }

    draw_key(&key_area, &look, value, range, x_label)?;

    let mut items = vec![
        (
            Swatch::Outline(theme::CAUGHT_OUTLINE.rgb),
            format!("caught within {} m", fmt_num(OUTLINE_WITHIN_M)),
        ),
        (
            Swatch::Fill(theme::FELL_SHORT.rgb),
            "fell short".to_string(),
        ),
    ];
    if landed {
        items.push((
            Swatch::Hatched(theme::value_ramp(0.5)),
            "landed, not caught".to_string(),
        ));
    }
    // Cells without a value: those that do not come back, and the others (not down).
    let no_value = |back: bool| {
        map.cells.iter().any(|c| {
            c.outcome() != "fell_short"
                && (c.outcome() == "not_back") == back
                && c.flight.as_ref().is_ok_and(|f| f.value.is_none())
        })
    };
    let (not_back, not_down) = (no_value(true), no_value(false));
    if not_back || not_down {
        items.push((
            Swatch::Fill(theme::NO_VALUE.rgb),
            match (value, not_back, not_down) {
                (MapValue::Landing, _, _) => "did not land".to_string(),
                (_, true, true) => "not back or not down".to_string(),
                (_, true, false) => "does not come back".to_string(),
                _ => "not down".to_string(),
            },
        ));
    }
    if failed > 0 {
        let what = match (diverged > 0, refused > 0) {
            (true, false) => "diverged",
            (false, true) => "refused",
            _ => "diverged or refused",
        };
        items.push((Swatch::Fill(theme::DIVERGED.rgb), what.to_string()));
    }
    items.push((
        Swatch::Ring,
        if given_shown {
            format!(
                "given throw: {}, {}",
                value_text(&x_name, gx, xa.param.unit()),
                value_text(&y_name, gy, ya.param.unit())
            )
        } else {
            "the given throw is off the map".to_string()
        },
    ));
    legend(&lower, &look, &items)
}

/// An axis's value as the legend says it: `layover 40°`, `speed 15 m/s`, `lift arm twist
/// -0.5°`, to a tenth.
fn value_text(name: &str, v: f64, unit: &str) -> String {
    // `+ 0.0` turns a −0 into 0.
    let v = fmt_num((v * 10.0).round() / 10.0 + 0.0);
    match unit {
        "" => format!("{name} {v}"),
        "°" => format!("{name} {v}°"),
        u => format!("{name} {v} {u}"),
    }
}

/// The colour key: a vertical ramp with ticks, its title the value and unit.
fn draw_key<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    look: &Look,
    value: MapValue,
    (lo, hi): (f64, f64),
    bottom_pad: u32,
) -> Drawn<DB> {
    let (w, h) = area.dim_in_pixel();
    let top = (look.small_px * 3.2).round() as i32;
    let bottom = h as i32 - bottom_pad as i32 - (look.margin / 2) as i32;
    let bar_w = (look.small_px * 1.3).round() as i32;
    let x0 = (look.small_px * 1.2).round() as i32;
    let ink = Look::colour(theme::INK.rgb);
    let title = axis_title(crate::present::map_value_words(value), value.unit());
    area.draw(&Text::new(
        title,
        (w as i32 / 2, top - (look.small_px * 0.8) as i32),
        look.text(look.small_px)
            .pos(Pos::new(HPos::Center, VPos::Bottom)),
    ))?;
    let span = (bottom - top).max(2);
    let k = SUPERSAMPLE as i32;
    for y in (top..bottom).step_by(k as usize) {
        let t = ((bottom - k - y) as f64 / (span - k).max(1) as f64).clamp(0.0, 1.0);
        let v = lo + t * (hi - lo);
        let c = theme::value_ramp(key_share(value, (lo, hi), v));
        area.draw(&Rectangle::new(
            [(x0, y), (x0 + bar_w, (y + k).min(bottom))],
            Look::colour(c).filled(),
        ))?;
    }
    area.draw(&Rectangle::new(
        [(x0, top), (x0 + bar_w, bottom)],
        ink.stroke_width(look.hair),
    ))?;
    let step = nice_step((hi - lo) / 5.0);
    let label = look
        .text(look.small_px)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let mut v = (lo / step).ceil() * step;
    while v <= hi + step * 1e-9 {
        let y = bottom - (((v - lo) / (hi - lo).max(1e-12)) * span as f64).round() as i32;
        area.draw(&PathElement::new(
            vec![(x0 + bar_w, y), (x0 + bar_w + look.px(4.0), y)],
            ink.stroke_width(look.hair),
        ))?;
        // The last colour holds every value from the top up.
        let last = v + step > hi + step * 1e-9;
        let text = if last && key_is_open(value) {
            format!("≥ {}", format_tick(v, step))
        } else {
            format_tick(v, step)
        };
        area.draw(&Text::new(
            text,
            (x0 + bar_w + look.px(8.0), y),
            label.clone(),
        ))?;
        v += step;
    }
    Ok(())
}
