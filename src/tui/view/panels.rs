//! The slider panel: the throw sliders or, on the second tab, the tuning of one arm, under
//! ratatui [`Tabs`] in the panel's top border; each with its hint and the one-step line. The
//! panel's lines take one row each (cut with an ellipsis where longer); [`panel_rows`] says how
//! many rows the panel takes.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Borders, Paragraph, Tabs, Widget};

use crate::sim::Return;
use crate::theme;
use crate::throw::ThrowParam;

use super::super::app::TUNING_ROWS;
use super::super::app::{App, Panel, Preview, StepOutcome};
use super::super::sliders::{param_spec, throw_hint_for, throw_short_label, tuning_spec};
use super::gauges::{label_cols, slider_line, tuning_heading, tuning_line};
use super::style::{Look, one_row};
use crate::design::{Param, TuningParam};

/// The two tabs' titles, as drawn (the active one marked by brackets without colour).
pub fn tab_titles(look: &Look, panel: Panel) -> [String; 3] {
    let mark = |name: &str, on: bool| {
        if on && !look.colour {
            format!("[{name}]")
        } else {
            name.to_string()
        }
    };
    [
        mark("Throw", panel == Panel::Throw),
        mark("Tuning", panel == Panel::Tuning),
        mark("Map", panel == Panel::Map),
    ]
}

/// Where each tab's title is in the panel's top border: (first column, width), padding
/// included, for mouse clicks. Matches [`Tabs`]' one-space padding and one-column divider.
pub fn tab_spans(look: &Look, panel: Panel, area: Rect) -> [(u16, u16); 3] {
    let [a, b, c] = tab_titles(look, panel);
    let wa = a.chars().count() as u16 + 2;
    let wb = b.chars().count() as u16 + 2;
    let wc = c.chars().count() as u16 + 2;
    let x = area.x + 1;
    [(x, wa), (x + wa + 1, wb), (x + wa + wb + 2, wc)]
}

/// The row (inside the panel's border) of a slider-panel row: throw rows from the top; on the
/// tuning tab the arm chooser, the column headings, then the four adjustments.
pub fn row_offset(panel: Panel, row: usize) -> u16 {
    match panel {
        Panel::Throw | Panel::Map => row as u16,
        Panel::Tuning => {
            if row == 0 {
                0
            } else {
                row as u16 + 1
            }
        }
    }
}

/// The preview line: the step's size, and how far from you one step each way brings it back.
fn preview_line(look: &Look, width: u16, step: String, preview: Option<Preview>) -> Line<'static> {
    let Some(p) = preview else {
        return Line::styled(look.text(&format!("one step {step}: working…")), look.dim());
    };
    // At a slider's end there is no step: "at the end", never "end from you".
    let side = |o: Option<StepOutcome>| match o {
        None => "at the end".to_string(),
        Some(o) => outcome_words(o.outcome),
    };
    let mut line = Line::from(vec![
        Span::styled(look.text(&format!("one step {step}: ")), look.dim()),
        Span::styled(look.text("← "), look.key()),
        Span::raw(side(p.down)),
        Span::styled(look.text(" · → "), look.key()),
        Span::raw(side(p.up)),
    ]);
    // "from you" after the last distance, where it fits on the line.
    let ends_in_metres = p.up.is_some_and(|o| o.comes_back_m().is_some());
    if ends_in_metres && line.width() + 9 <= width as usize {
        line.push_span(Span::styled(" from you", look.dim()));
    }
    line
}

/// How one step (or one map cell) away comes back, in a few words: the distance it comes back
/// from you, or why it does not.
fn outcome_words(outcome: Option<Return>) -> String {
    match (outcome.and_then(|r| r.distance_m()), outcome) {
        (Some(d), _) => format!("{d:.1} m"),
        (None, Some(Return::FellShort { .. })) => "fell short".to_string(),
        (None, Some(Return::NotBack { .. })) => "not back".to_string(),
        (None, Some(_)) => "not down".to_string(),
        (None, None) => "fails".to_string(),
    }
}

/// The Map tab's "one cell" lines, in place of the slider's hint and its one-step line: what the
/// arrow keys do there (one cell along each of the map's axes, with the cell's size) and how the
/// throw comes back on the neighbouring cells, read off the map (nothing is flown for them).
fn map_step_lines(app: &App, look: &Look, width: u16, wide: bool) -> Vec<Line<'static>> {
    let map = app.map().filter(|m| m.refined());
    let keys = [["←", "→"], ["↓", "↑"]];
    let names = [0, 1].map(|a| {
        let p = app.map_tab.axes[a];
        let short = match p {
            crate::design::Param::Throw(t) => throw_short_label(t).to_string(),
            p => app.axis_label(p),
        };
        let label = if wide {
            app.axis_label(p)
        } else {
            short.clone()
        };
        (label, short)
    });
    let Some(map) = map else {
        return (0..2)
            .map(|a| {
                Line::styled(
                    look.text(&format!(
                        "one cell {} {}: working…",
                        keys[a].join(""),
                        names[a].0
                    )),
                    look.dim(),
                )
            })
            .collect();
    };
    let here = [0, 1].map(|b| {
        crate::tui::catch_map::node(&map.key.axes[b], app.axis_value(app.map_tab.axes[b]))
    });
    // The return one cell down and up each axis, read off the map.
    let side = |a: usize, d: i64| -> String {
        let (Some(i), Some(j)) = (here[0], here[1]) else {
            return "off the map".to_string();
        };
        let (mut i, mut j) = (i as i64, j as i64);
        if a == 0 {
            i += d;
        } else {
            j += d;
        }
        if i < 0 || j < 0 || i >= axis_count(map, 0) || j >= axis_count(map, 1) {
            return "edge".to_string();
        }
        match map.cell(i as usize, j as usize) {
            Ok(r) => outcome_words(Some(*r)),
            Err(_) => "fails".to_string(),
        }
    };
    let parts: Vec<(String, [String; 2])> = (0..2)
        .map(|a| {
            let p = app.map_tab.axes[a];
            let size = format!(
                "{}{}",
                app.axis_spec(p).format(map.key.axes[a].step()),
                crate::units::spaced_unit(p.unit())
            );
            (size, [side(a, -1), side(a, 1)])
        })
        .collect();
    let heads = |a: usize| -> [String; 5] {
        let ((label, short), size) = (&names[a], &parts[a].0);
        [
            format!("one cell {label} {size}: "),
            format!("one cell {short} {size}: "),
            format!("{label} {size}: "),
            format!("{short} {size}: "),
            format!("{size}: "),
        ]
    };
    let line_width = |a: usize, head: &str| {
        let [down, up] = &parts[a].1;
        look.text(&format!(
            "{head}{} {down} · {} {up}",
            keys[a][0], keys[a][1]
        ))
        .chars()
        .count()
    };
    // The same words on both lines: the first form that keeps each on its one row.
    let form = (0..5)
        .find(|&k| (0..2).all(|a| line_width(a, &heads(a)[k]) <= width as usize))
        .unwrap_or(4);
    (0..2)
        .map(|a| {
            let [down, up] = parts[a].1.clone();
            Line::from(vec![
                Span::styled(look.text(&heads(a)[form]), look.dim()),
                Span::styled(look.text(&format!("{} ", keys[a][0])), look.key()),
                Span::raw(down),
                Span::styled(look.text(&format!(" · {} ", keys[a][1])), look.key()),
                Span::raw(up),
            ])
        })
        .collect()
}

/// Cells along axis `a` of the refined map.
fn axis_count(map: &crate::tui::catch_map::CatchMap, a: usize) -> i64 {
    map.key.axes[a].count as i64
}

/// The throw panel's lines; with `map_lines`, the Map tab's "one cell" lines in place of the
/// slider's hint and one-step line (as many lines, each kept to one row). The panel's height is
/// measured without them: it must not depend on the map, whose room depends on the panel's
/// height.
pub fn throw_lines(
    app: &App,
    look: &Look,
    width: u16,
    wide: bool,
    map_lines: bool,
) -> Vec<Line<'static>> {
    let mut lines = Vec::new();
    for (i, p) in ThrowParam::ALL.iter().enumerate() {
        let label = if wide {
            p.label()
        } else {
            throw_short_label(*p)
        };
        lines.push(slider_line(
            look,
            width,
            label,
            p.get(&app.throw),
            p.unit(),
            &app.throw_spec(*p),
            i == app.throw_tab.row,
            wide,
        ));
    }
    if map_lines {
        lines.extend(map_step_lines(app, look, width, wide));
    } else {
        let p = app.selected_param();
        let spec = app.throw_spec(p);
        lines.push(Line::styled(
            look.text(throw_hint_for(p, app.throw.hand)),
            look.dim(),
        ));
        let step = look.text(&format!(
            "{}{}",
            spec.format(spec.fine),
            crate::units::spaced_unit(p.unit())
        ));
        lines.push(preview_line(look, width, step, app.preview()));
    }
    lines.push(best_step_line(app, look));
    lines
}

/// The best next step: over the sliders the thrower controls, or (on the Tuning tab) over the
/// tuning values with the throw held.
fn best_step_line(app: &App, look: &Look) -> Line<'static> {
    let best = match app.preview() {
        None => return Line::styled(look.text("best step: working…"), look.dim()),
        Some(p) => p.best,
    };
    let Some(b) = best else {
        let what = if app.panel == Panel::Tuning {
            "a tuning"
        } else {
            "a throw"
        };
        return Line::styled(
            look.text(&format!("best step: none (f finds {what})")),
            look.dim(),
        );
    };
    if !b.better {
        return Line::styled(
            look.text("best step: none comes closer · f finds"),
            look.dim(),
        );
    }
    let spec = app.axis_spec(b.param);
    let arrow = if b.steps < 0 { "←" } else { "→" };
    let label = match b.param {
        Param::Throw(p) => throw_short_label(p).to_string(),
        p => app.axis_label(p),
    };
    let to = outcome_words(Some(b.outcome));
    Line::from(vec![
        Span::styled(look.text("best step: "), look.dim()),
        Span::styled(look.text(&format!("{arrow} ")), look.key()),
        Span::raw(look.text(&format!(
            "{label} {}{}",
            spec.format(b.size),
            crate::units::spaced_unit(b.param.unit())
        ))),
        Span::styled(" gives ", look.dim()),
        Span::styled(look.text(&to), look.bold()),
    ])
}

/// The tuning panel's lines.
pub fn tuning_lines(app: &App, look: &Look, width: u16, wide: bool) -> Vec<Line<'static>> {
    let mut lines = Vec::new();
    let arms = app.design.arms.len();
    let chooser_selected = app.tuning_tab.row == 0;
    let marker = if chooser_selected {
        look.g.selected
    } else {
        "  "
    };
    let cols = label_cols(wide);
    lines.push(Line::from(vec![
        Span::styled(
            format!("{marker}{:<cols$}", "arm"),
            if chooser_selected {
                look.selected()
            } else {
                Default::default()
            },
        ),
        Span::styled(look.text(&format!("◀ {} ▶", app.arm_name())), look.bold()),
        Span::styled(
            if app.all_arms() {
                format!("  each of {arms} [ ]")
            } else {
                format!("  {} of {arms}  [ ]", app.tuning_tab.arm + 1)
            },
            look.dim(),
        ),
    ]));
    lines.push(tuning_heading(look, wide));
    for (i, p) in TuningParam::ALL.iter().enumerate() {
        lines.push(tuning_line(
            look,
            width,
            p.label(),
            app.tuning_param(*p)
                .get(&app.design, &app.throw, &app.tuning),
            app.tuning_base(*p),
            crate::present::tuning_unit_words(*p),
            &tuning_spec(*p),
            app.tuning_tab.row == i + 1,
            wide,
        ));
    }
    // A plan-form design's plan: length, chord, elbow, as the throw sliders are drawn.
    for (i, sp) in app.shape_rows().into_iter().enumerate() {
        let p = Param::Shape(sp);
        lines.push(slider_line(
            look,
            width,
            sp.info().meta.label,
            p.get(&app.design, &app.throw, &app.tuning),
            p.unit(),
            &param_spec(p),
            app.tuning_tab.row == TUNING_ROWS + i,
            wide,
        ));
    }
    let tuned: Vec<(&str, String)> = app
        .tuning
        .arms
        .iter()
        .zip(&app.design.arms)
        .filter(|(t, _)| !t.is_zero())
        .map(|(t, a)| {
            let mut parts = Vec::new();
            let change = |p: TuningParam, v: f64| tuning_spec(p).format_change(v);
            if t.twist_deg != 0.0 {
                parts.push(format!(
                    "twist {}°",
                    change(TuningParam::Twist, t.twist_deg)
                ));
            }
            if t.dihedral_deg != 0.0 {
                parts.push(format!(
                    "dihedral {}°",
                    change(TuningParam::Dihedral, t.dihedral_deg)
                ));
            }
            if t.added_mass_g != 0.0 {
                parts.push(format!("+{:.1} g", t.added_mass_g));
            }
            if t.tape_drag != 0.0 {
                parts.push(format!("tape +{:.2}", t.tape_drag));
            }
            (a.name.as_str(), parts.join(" "))
        })
        .collect();
    // Every arm tuned alike (all arms at once): said once.
    let alike = arms > 1 && app.tuning.arms.windows(2).all(|w| w[0] == w[1]);
    // The plan form's values changed, by name: `elbow 123.0°`.
    let shaped = app.tuning.shape.iter().map(|(sp, v)| {
        let p = Param::Shape(*sp);
        format!(
            "{} {}{}",
            p.name(&app.design),
            param_spec(p).format(*v),
            p.unit()
        )
    });
    let each: Vec<String> = if alike && !tuned.is_empty() {
        vec![format!("all arms {}", tuned[0].1)]
    } else {
        tuned.iter().map(|(a, t)| format!("{a} {t}")).collect()
    };
    let each: Vec<String> = each.into_iter().chain(shaped).collect();
    let tuned = if each.is_empty() {
        "no arm tuned".to_string()
    } else {
        format!("tuned: {}", each.join("; "))
    };
    // Two rows, whatever it says (the second cut with an ellipsis where it needs more), so
    // that the panel's height never changes as arms are tuned.
    let mut tuned_rows = super::summary::wrap_value(&look.text(&tuned), width);
    if tuned_rows.len() > 2 {
        let rest = tuned_rows[1..].join(" ");
        tuned_rows.truncate(1);
        tuned_rows.push(rest);
    }
    tuned_rows.resize(2, String::new());
    for row in tuned_rows {
        lines.push(Line::styled(row, look.fg(theme::UI_ACCENT)));
    }
    match app.selected_row_param() {
        None => {
            lines.push(Line::styled(
                look.text("←/→ or [ ] choose the arm to tune"),
                look.dim(),
            ));
        }
        Some(p) => {
            let spec = param_spec(p);
            let unit = crate::units::spaced_unit(p.unit());
            let hint = match p {
                Param::Shape(sp) => sp.info().meta.hint,
                Param::Arm { value, .. } | Param::AllArms(value) => value.hint(),
                Param::Throw(t) => throw_hint_for(t, app.throw.hand),
            };
            // What the "own" column is (a tuning value), and the range, where they fit.
            let own = match p {
                Param::Arm { value, .. } | Param::AllArms(value) => {
                    Some(crate::present::tuning_own_words(value))
                }
                _ => None,
            };
            let range = format!(
                "{} to {}{unit}",
                crate::units::fmt_num(spec.min),
                crate::units::fmt_num(spec.max)
            );
            let candidates: Vec<String> = match own {
                Some(own) => vec![
                    format!("{hint}; {own}; {range}"),
                    format!("{hint}; {own}"),
                    format!("{hint}; {range}"),
                ],
                None => vec![format!("{hint}; {range}")],
            };
            let text = candidates
                .iter()
                .map(|c| look.text(c))
                .find(|c| c.chars().count() <= width as usize)
                .unwrap_or_else(|| look.text(hint));
            lines.push(Line::styled(text, look.dim()));
            let step = look.text(&format!("{}{unit}", spec.format(spec.fine)));
            lines.push(preview_line(look, width, step, app.preview()));
        }
    }
    lines.push(best_step_line(app, look));
    lines
}

/// The panel's lines for the current tab.
pub fn panel_lines(app: &App, look: &Look, width: u16, wide: bool) -> Vec<Line<'static>> {
    match app.panel {
        Panel::Throw => throw_lines(app, look, width, wide, false),
        Panel::Map => throw_lines(app, look, width, wide, true),
        Panel::Tuning => tuning_lines(app, look, width, wide),
    }
}

/// Whether a left column of `rows` rows is short: the panel and the flight box then share the
/// border between them (the flight box's title row), so that the flight box keeps its rows
/// through the catch (at 80×24 with an event scored).
pub fn brief(rows: u16) -> bool {
    rows < BRIEF_BELOW_ROWS
}

/// The left column's height below which the panel is [`brief`].
const BRIEF_BELOW_ROWS: u16 = 26;

/// Rows the panel needs at `width` columns, borders included.
/// `room` is the left column's height: both tabs get the same height, so that switching does not
/// move the boxes below, unless that would take the flight box's first nine rows (a plan-form
/// design's longer Tuning tab on a short screen): then each tab takes its own.
/// Every line takes one row (cut with an ellipsis where it is longer), so that the panel's
/// height, and the flight box's place under it, never change with what the lines say.
pub fn panel_rows(app: &App, tab: Panel, look: &Look, width: u16, wide: bool, room: u16) -> u16 {
    let inner = width.saturating_sub(2);
    let a = throw_lines(app, look, inner, wide, false).len() as u16;
    let b = tuning_lines(app, look, inner, wide).len() as u16;
    // One border row fewer where the flight box's title row is the border between them.
    let borders = if brief(room) { 1 } else { 2 };
    let both = a.max(b) + borders;
    if room.saturating_sub(both) >= FLIGHT_BOX_ROWS {
        return both;
    }
    match tab {
        Panel::Tuning => b + borders,
        Panel::Throw | Panel::Map => a + borders,
    }
}

/// The flight box's rows that the panel's equal height never takes.
const FLIGHT_BOX_ROWS: u16 = 9;

/// Draws the panel with its tabs.
/// `brief`: without its bottom border, which the flight box's title row draws (see [`brief`]).
pub fn render_panel(app: &App, look: &Look, area: Rect, buf: &mut Buffer, wide: bool, brief: bool) {
    let mut block = look.block(Line::raw(""));
    if brief {
        block = block.borders(Borders::TOP | Borders::LEFT | Borders::RIGHT);
    }
    let inner = block.inner(area);
    block.render(area, buf);
    let titles = tab_titles(look, app.panel);
    let selected = match app.panel {
        Panel::Throw => 0,
        Panel::Tuning => 1,
        Panel::Map => 2,
    };
    let tabs_width = titles
        .iter()
        .map(|t| t.chars().count() as u16 + 3)
        .sum::<u16>();
    Tabs::new(titles.to_vec())
        .select(selected)
        .style(look.dim())
        .highlight_style(look.active_tab())
        .divider(look.g.divider)
        .render(
            Rect::new(
                area.x + 1,
                area.y,
                tabs_width.min(area.width.saturating_sub(2)),
                1,
            ),
            buf,
        );
    let hint = look.text(" Tab ");
    let x = area.x + 1 + tabs_width;
    if x + hint.len() as u16 + 1 < area.right() {
        buf.set_string(x, area.y, &hint, look.dim());
    }
    let lines: Vec<Line<'static>> = panel_lines(app, look, inner.width, wide)
        .into_iter()
        .map(|l| one_row(look, l, inner.width))
        .collect();
    Paragraph::new(lines).render(inner, buf);
}
