//! Drawing: `impl Widget for &App`, a pure function of the model onto a buffer.
//!
//! The screen ([`layout`]): a header line, the slider panel ([`panels`], [`gauges`]) and the
//! flight box ([`summary`]) on the left, the field and the time plots ([`plot_layout`]) on the
//! right (on the Tuning tab the boomerang's [`plan`] in the time plots' place), and the status
//! line at the bottom; the help ([`help`]), the typed-value prompt and the questions are drawn
//! over it. Below 80×24 only a message asking for a larger window is drawn.
//! Colours and symbols come from [`style`]; in ASCII mode every character drawn is plain ASCII.

pub mod gauges;
pub mod help;
pub mod layout;
pub mod map;
pub mod panels;
pub mod plan;
pub mod plot_layout;
pub mod plots;
pub mod style;
pub mod summary;

use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph, Widget, Wrap};

use super::app::{App, Drawn, Found, Overlay, Panel, Question, StatusKind, Target};
use layout::{MIN_COLS, MIN_ROWS, ScreenLayout};
use style::Look;

use crate::theme;

/// The screen as drawn for `app` on `screen`, for the model ([`Drawn`], handed in after each
/// draw): the Map tab's room there, and the field plot's fit of the flight on screen.
pub fn drawn(app: &App, screen: Rect) -> Drawn {
    let field_view = app.flight().map(|flight| {
        let canvas = ScreenLayout::new(app, screen).field_canvas;
        plots::field_view(flight, app.other_model().map(|o| &o.flight), canvas)
    });
    Drawn {
        screen,
        map_room: map::grid_room(app, screen),
        field_view,
    }
}

/// What a click at (`column`, `row`) lands on: a cell of the Map tab's map (the throw there),
/// or what the layout has there (a tab, a slider row).
pub fn target_at(app: &App, layout: &ScreenLayout, column: u16, row: u16) -> Option<Target> {
    if app.panel == Panel::Map
        && !layout.too_small
        && let Some(values) = map::cell_at(app, &layout.look, layout.field, column, row)
    {
        return Some(Target::MapCell { values });
    }
    layout.target(column, row)
}

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let layout = ScreenLayout::new(self, area);
        let look = layout.look;
        if layout.too_small {
            render_too_small(&look, area, buf);
            return;
        }
        render_header(self, &look, layout.header, buf);
        panels::render_panel(self, &look, layout.panel, buf, layout.wide, layout.brief);
        summary::render_summary(self, &look, layout.summary, buf, layout.brief);
        plot_layout::render_plots(self, &look, &layout, buf);
        if self.panel == super::app::Panel::Map {
            map::render_map(self, &look, layout.field, buf);
        }
        if let Some(area) = layout.plan {
            plan::render_plan(self, &look, area, buf);
        }
        // Last, over the rows above it where a message is long.
        render_status(self, &look, layout.status, buf);
        match &self.overlay {
            Overlay::None => {}
            Overlay::Help => help::render_help(&look, area, buf),
            Overlay::Prompt(p) => {
                render_prompt(self, &look, &layout, &p.text, p.error.as_deref(), buf)
            }
            Overlay::Confirm(q) => render_question(self, &look, area, *q, buf),
            // Over the left column's top, so that the found path shows in the field beside it
            // and its numbers in the flight box below.
            Overlay::Found(f) => {
                let left = layout.panel.union(layout.summary);
                render_found(self, &look, left, f, buf)
            }
        }
    }
}

fn render_too_small(look: &Look, area: Rect, buf: &mut Buffer) {
    let text = vec![
        Line::styled(look.text("Please enlarge the window"), look.bold()),
        Line::raw(look.text(&format!("boomsim needs at least {MIN_COLS}×{MIN_ROWS};"))),
        Line::raw(look.text(&format!("this one is {}×{}.", area.width, area.height))),
        Line::styled("q quits", look.dim()),
    ];
    let h = (text.len() as u16).min(area.height);
    let y = area.y + area.height.saturating_sub(h) / 2;
    Paragraph::new(text)
        .alignment(Alignment::Center)
        .wrap(Wrap { trim: true })
        .render(Rect::new(area.x, y, area.width, h), buf);
}

fn render_header(app: &App, look: &Look, area: Rect, buf: &mut Buffer) {
    let (left, right) = header_words(app, look, area.width as usize);
    let pad = (area.width as usize).saturating_sub(left.chars().count() + right.chars().count());
    Line::from(vec![
        Span::styled(left, look.bold()),
        Span::raw(" ".repeat(pad)),
        Span::styled(right, look.key()),
    ])
    .render(area, buf);
}

/// The header's two sides in `width` columns: the state on the left (the design, the tuning,
/// the steps, the arm wake, "not saved") and the keys on the right. The keys needed now (the
/// search, save when there is something to save, undo when there is something to undo, the
/// arm on the Tuning tab, help and quit) are always there: the other keys go first, then the
/// left side's words are shortened ("boomsim · " goes, then "preset "), then the keys' own
/// words, then the steps go (but for "rigid") and the arm wake's name, then the design's file
/// name gives way to its first letters. The design's path is shown only where everything fits
/// in full beside it; otherwise the design is named by its file name.
fn header_words(app: &App, look: &Look, width: usize) -> (String, String) {
    let (steps, short_steps) = match (app.config.model, app.preset()) {
        (crate::sim::Model::Rigid, _) => (
            format!(
                "rigid model ({})",
                crate::present::settings::rigid_step_words(&app.config)
            ),
            "rigid".to_string(),
        ),
        (_, Some(p)) => (format!("preset {}", p.name()), p.name().to_string()),
        (_, None) => (
            format!("custom steps (Δt {} s)", app.config.dt_s),
            format!("Δt {} s", app.config.dt_s),
        ),
    };
    // Said only for the left hand, so that a right-handed screen looks as it always has.
    let tuned = match (app.tuning.is_zero(), app.throw.hand.is_right()) {
        (true, true) => "",
        (false, true) => ", tuned",
        (true, false) => ", left-handed",
        (false, false) => ", tuned, left-handed",
    };
    let unsaved = if app.unsaved() { " · not saved" } else { "" };
    // Said only when on, so that a flight without the arm wake looks as it always has.
    let (inflow, short_inflow) = if app.config.inflow.is_none() {
        (String::new(), "")
    } else {
        (
            format!(" · inflow {}", app.config.inflow.name()),
            " · inflow",
        )
    };
    // The rigid model is said in the fewest words too; the steps of Hess's model go.
    let model = match app.config.model {
        crate::sim::Model::Rigid => " · rigid",
        crate::sim::Model::Hess => "",
    };
    let needs = HintNeeds {
        save: app.unsaved(),
        undo: app.history().0 > 0,
    };
    let lefts = [
        format!(" boomsim · {{}}{tuned} · {steps}{inflow}{unsaved}"),
        format!(" {{}}{tuned} · {steps}{inflow}{unsaved}"),
        format!(" {{}}{tuned} · {short_steps}{inflow}{unsaved}"),
        format!(" {{}}{tuned}{model}{short_inflow}{unsaved}"),
    ];
    let count = |t: &str| t.chars().count();
    let fill = |form: &str, design: &str| look.text(&form.replacen("{}", design, 1));
    // The needed keys at least one space from the left side; the others only where two are
    // left between.
    let with_keys = |left: String, short: bool| {
        let room = width.saturating_sub(count(&left) + 2);
        let right = look.text(&hint_bar(app.panel, needs, short, room));
        (count(&left) + 1 + count(&right) <= width).then_some((left, right))
    };
    // The keys' short words before the left side loses the steps and the arm wake's name. The
    // design's folders are shown only beside every word and key in full: anything shorter names
    // it by its file name, so that a long path never fills the header.
    let file_name = design_in(&app.design_source, 0);
    if let Some(both) = with_keys(fill(&lefts[0], &app.design_source), false) {
        return both;
    }
    let (full, fewest) = lefts.split_at(lefts.len() - 1);
    for (forms, short) in [(full, false), (full, true), (fewest, false), (fewest, true)] {
        for form in forms {
            if let Some(both) = with_keys(fill(form, &file_name), short) {
                return both;
            }
        }
    }
    // The design's path cut to what is left.
    let last = &lefts[lefts.len() - 1];
    let needed = look.text(&hint_bar(app.panel, needs, true, 0));
    let room = width.saturating_sub(count(&fill(last, "")) + count(&needed) + 1);
    with_keys(fill(last, &design_in(&app.design_source, room)), true)
        .unwrap_or_else(|| (String::new(), needed))
}

/// What the header's keys must show besides the tab's own: save when there is something to
/// save, undo when there is something to undo.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct HintNeeds {
    /// Something to save.
    pub save: bool,
    /// Something to undo.
    pub undo: bool,
}

/// The hint bar's end, which the header always shows.
const HELP_AND_QUIT: &str = "? help · q quit ";

/// The design as the header names it in `room` columns: its path, else its file name, else the
/// file name cut with an ellipsis (at least its first letter; three columns kept for the
/// ellipsis, which ASCII writes `...`). A `room` of 0 asks for the file name whole.
fn design_in(source: &str, room: usize) -> String {
    if source.chars().count() <= room {
        return source.to_string();
    }
    let name = std::path::Path::new(source)
        .file_name()
        .map_or(source.to_string(), |n| n.to_string_lossy().into_owned());
    if room == 0 || name.chars().count() <= room {
        return name;
    }
    let keep: String = name.chars().take(room.saturating_sub(3).max(1)).collect();
    format!("{keep}…")
}

/// One key of the hint bar: its words, its short words, and whether it is needed now.
struct Hint {
    long: &'static str,
    short: &'static str,
    needed: bool,
}

/// The keys of `panel` in the hint bar's order.
fn hints(panel: Panel, needs: HintNeeds) -> Vec<Hint> {
    let h = |long, short, needed| Hint {
        long,
        short,
        needed,
    };
    match panel {
        Panel::Throw => vec![
            h("f find a return", "f find", true),
            h("s save", "s save", needs.save),
            h("u undo", "u undo", needs.undo),
            h("m model", "m model", false),
            h("z zoom", "z zoom", false),
            h("Enter type", "Enter type", false),
        ],
        Panel::Tuning => vec![
            h("f find a tuning", "f find", true),
            h("←/→ change", "←/→", false),
            h("[ ] arm", "[ ] arm", true),
            h("s save", "s save", needs.save),
            h("u undo", "u undo", needs.undo),
            h("Enter type", "Enter type", false),
        ],
        Panel::Map => vec![
            h("←↑↓→ move", "←↑↓→", true),
            h("x/y axes", "x/y", true),
            h("s save", "s save", needs.save),
            h("u undo", "u undo", needs.undo),
        ],
    }
}

/// The keys that matter on `panel`, in `room` columns: the keys needed now always (the search,
/// save and undo when there is something to save or undo, the arm on the Tuning tab; with
/// `short` in their short words, two spaces apart), the others in their order as many as fit, always ending with
/// help and quit: the header's hint bar, which never goes away.
pub fn hint_bar(panel: Panel, needs: HintNeeds, short: bool, room: usize) -> String {
    let keys = hints(panel, needs);
    let words = |k: &Hint| if short { k.short } else { k.long };
    // The short bar parts its keys with two spaces (help and quit as ever).
    let gap = if short { "  " } else { " · " };
    let bar = |shown: &[bool]| -> String {
        let mut bar = String::new();
        for (k, on) in keys.iter().zip(shown) {
            if *on {
                bar.push_str(words(k));
                bar.push_str(gap);
            }
        }
        bar + HELP_AND_QUIT
    };
    let mut shown: Vec<bool> = keys.iter().map(|k| k.needed).collect();
    // The others, in order, while they fit.
    for i in 0..keys.len() {
        if shown[i] {
            continue;
        }
        shown[i] = true;
        if bar(&shown).chars().count() > room {
            shown[i] = false;
        }
    }
    bar(&shown)
}

/// The status line: its one row, and a message too long for it drawn over the rows above (up
/// to three in all), so that the layout never moves with the message.
fn render_status(app: &App, look: &Look, area: Rect, buf: &mut Buffer) {
    let style = match app.status_kind {
        StatusKind::Info => Default::default(),
        StatusKind::Done => look.fg(theme::UI_GOOD),
        StatusKind::Error => look.bold().fg(look.colour(theme::UI_POOR)),
    };
    let rows = layout::status_rows(app, look, area.width).min(area.bottom());
    let area = Rect {
        y: area.bottom() - rows,
        height: rows,
        ..area
    };
    Clear.render(area, buf);
    Paragraph::new(Line::styled(look.text(&format!(" {}", app.status)), style))
        .wrap(Wrap { trim: false })
        .render(area, buf);
}

/// A box of `lines` centred over `over`, as wide as the longest line (within `over`).
fn render_box(look: &Look, over: Rect, title: &str, lines: Vec<Line<'_>>, buf: &mut Buffer) {
    render_box_at(look, over, false, title, lines, buf);
}

/// [`render_box`], at the top of `over` with `top`.
fn render_box_at(
    look: &Look,
    over: Rect,
    top: bool,
    title: &str,
    lines: Vec<Line<'_>>,
    buf: &mut Buffer,
) {
    let longest = lines.iter().map(Line::width).max().unwrap_or(0) as u16;
    // A box over the left column is as wide as it, so that no corner of the boxes under it
    // shows beside it.
    let w = if top {
        over.width
    } else {
        (longest.max(title.chars().count() as u16) + 4).min(over.width)
    };
    let rows = style::wrapped_rows(&lines, w.saturating_sub(2), over.height);
    let h = (rows + 2).min(over.height);
    let rect = Rect::new(
        over.x + (over.width - w) / 2,
        over.y + if top { 0 } else { (over.height - h) / 2 },
        w,
        h,
    );
    Clear.render(rect, buf);
    let block = look
        .block(Line::styled(look.text(title), look.bold()))
        .border_style(look.overlay());
    let inner = block.inner(rect);
    block.render(rect, buf);
    Paragraph::new(lines)
        .wrap(Wrap { trim: false })
        .render(inner, buf);
}

fn render_prompt(
    app: &App,
    look: &Look,
    layout: &ScreenLayout,
    text: &str,
    error: Option<&str>,
    buf: &mut Buffer,
) {
    let Some((label, spec, value, unit)) = app.selected_slider() else {
        return;
    };
    let unit_text = crate::units::spaced_unit(unit);
    // A typed `NAME=VALUE` names its own parameter.
    let typed = if text.contains('=') {
        Line::from(Span::styled(format!("{text}_"), look.bold()))
    } else {
        Line::from(vec![
            Span::raw(look.text(&format!("{label} = "))),
            Span::styled(format!("{text}_"), look.bold()),
            Span::raw(look.text(&unit_text)),
        ])
    };
    let mut lines = vec![
        typed,
        Line::styled(
            look.text(&format!(
                "now {}, range {} to {}{unit_text}",
                spec.format(value),
                spec.format(spec.min),
                spec.format(spec.max)
            )),
            look.dim(),
        ),
    ];
    match error {
        Some(e) => lines.push(Line::styled(look.text(e), look.fg(theme::UI_POOR))),
        None => lines.push(Line::styled(
            look.text("Enter sets it · Esc cancels"),
            look.key(),
        )),
    }
    // Any value can be typed by its name, the selected one's given as the example.
    let selected = match app.panel {
        Panel::Tuning => app.selected_row_param(),
        Panel::Throw | Panel::Map => Some(crate::design::Param::Throw(app.selected_param())),
    };
    if let Some(p) = selected {
        lines.push(Line::styled(
            look.text(&format!(
                "or NAME=VALUE sets any value by name: {}={}",
                p.name(&app.design),
                spec.format(value)
            )),
            look.dim(),
        ));
    }
    let over = Rect::new(
        layout.area.x,
        layout.area.y,
        layout.area.width,
        layout.area.height,
    );
    render_box(look, over, " Type a value ", lines, buf);
}

fn render_question(app: &App, look: &Look, area: Rect, q: Question, buf: &mut Buffer) {
    let (title, lines) = match q {
        Question::Quit => (
            " Quit without saving? ",
            vec![
                Line::raw(look.text(if app.tuning.is_zero() {
                    "The throw has changed since it was last saved."
                } else {
                    "The throw or the tuning has changed since it was last saved."
                })),
                Line::styled(
                    look.text("y quit · s save, then quit · n or Esc stay"),
                    look.key(),
                ),
            ],
        ),
        Question::RemoveTuning => (
            " Remove all tuning? ",
            vec![
                Line::raw(look.text("Every arm goes back to the design as loaded (u undoes it).")),
                Line::styled(look.text("y remove · n or Esc keep"), look.key()),
            ],
        ),
    };
    render_box(look, area, title, lines, buf);
}

fn render_found(app: &App, look: &Look, area: Rect, found: &Found, buf: &mut Buffer) {
    let s = &found.solution;
    let mut lines = Vec::new();
    // A tuning found: each free value from → to, at the precision flown.
    for (p, from, to) in found.tuning.iter().flat_map(|t| &t.values) {
        let changed = (to - from).abs() > 1e-9;
        lines.push(Line::from(vec![
            Span::styled(
                look.text(&format!("{:<14}", app.axis_label(*p))),
                look.dim(),
            ),
            Span::styled(
                look.text(&format!("{from:+.2} → {to:+.2} {}", p.unit())),
                if changed {
                    look.bold()
                } else {
                    Default::default()
                },
            ),
        ]));
    }
    for p in &found.free {
        let spec = app.throw_spec(*p);
        let (from, to) = (p.get(&s.start), p.get(&s.throw));
        let changed = spec.format(from) != spec.format(to);
        lines.push(Line::from(vec![
            Span::styled(look.text(&format!("{:<14}", p.label())), look.dim()),
            Span::styled(
                look.text(&format!(
                    "{} → {} {}",
                    spec.format(from),
                    spec.format(to),
                    p.unit()
                )),
                if changed {
                    look.bold()
                } else {
                    Default::default()
                },
            ),
        ]));
    }
    // A best found that is not a return is poor; one that comes back is coloured by how near.
    let verdict = if s.found {
        theme::UI_GOOD
    } else {
        match crate::present::Verdict::of(&s.summary.outcome) {
            crate::present::Verdict::Near => theme::UI_GOOD,
            crate::present::Verdict::Middling => theme::UI_FAIR,
            _ => theme::UI_POOR,
        }
    };
    // The words of `boomsim solve`: found, or the best found (and, for a catch, that the
    // tolerance only stops the search early).
    let words = if s.found {
        crate::present::verdict(s)
    } else {
        crate::present::verdict_in_flights(s)
    };
    lines.push(Line::styled(
        look.text(&words),
        look.bold().fg(look.colour(verdict)),
    ));
    if !s.found {
        for p in &s.pressed {
            lines.push(Line::raw(look.text(&crate::present::pressed_words(p))));
        }
    }
    let held = if found.tuning.is_some() {
        format!("{}, the throw held", app.tuning_search_words())
    } else {
        "spin, speed, wind, height and incidence held".to_string()
    };
    lines.push(Line::styled(
        look.text(&format!(
            "{} flights, {} ms · {held}",
            s.flights,
            s.elapsed.as_millis()
        )),
        look.dim(),
    ));
    lines.push(Line::styled(
        look.text("Enter takes it (u undoes) · Esc discards it"),
        look.key(),
    ));
    let title = match (found.tuning.is_some(), s.found) {
        (true, true) => " Found a tuning ",
        (true, false) => " Best tuning found ",
        (false, true) => " Found a throw ",
        (false, false) => " Best throw found ",
    };
    // Over the slider panel, so that the flight box under it (the found flight's numbers, its
    // title saying so) stays in sight where there is room.
    render_box_at(look, area, true, title, lines, buf);
}
