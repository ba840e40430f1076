//! Drawing: `impl Widget for &App`, a pure function of the model onto a buffer.
//!
//! The screen: a header line, the slider panel (throw or tuning) and the flight summary on the
//! left, the plots on the right, and the status line at the bottom. Below 80×24 only a message
//! asking for a larger window is drawn. In ASCII mode every character drawn is plain ASCII.

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::border;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Widget, Wrap};

use crate::input::fmt_num;
use crate::sim::{FlightSummary, ThrowParam};
use crate::theme::{self, Ansi16, ThemeColour};

use super::app::{App, Panel, Preview, StatusKind, return_distance_m};
use super::keys::KEY_HELP;
use super::plots::{Series, TimePlot, TopDown};
use super::sliders::{SliderSpec, TuningParam, throw_short_label};

/// The smallest screen the UI draws on.
pub const MIN_COLS: u16 = 80;
/// The smallest screen the UI draws on.
pub const MIN_ROWS: u16 = 24;

/// A theme colour's 16-colour stand-in as a ratatui colour.
pub fn colour(c: ThemeColour) -> Color {
    match c.ansi {
        Ansi16::Red => Color::Red,
        Ansi16::Green => Color::Green,
        Ansi16::Yellow => Color::Yellow,
        Ansi16::Blue => Color::Blue,
        Ansi16::Magenta => Color::Magenta,
        Ansi16::Cyan => Color::Cyan,
        Ansi16::Gray => Color::Gray,
        Ansi16::DarkGray => Color::DarkGray,
        Ansi16::LightRed => Color::LightRed,
        Ansi16::LightGreen => Color::LightGreen,
        Ansi16::LightYellow => Color::LightYellow,
        Ansi16::LightBlue => Color::LightBlue,
        Ansi16::LightMagenta => Color::LightMagenta,
        Ansi16::LightCyan => Color::LightCyan,
        Ansi16::White => Color::White,
    }
}

/// The symbols of one mode: Unicode, or plain ASCII.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Glyphs {
    /// Plain ASCII.
    pub ascii: bool,
    /// Marks the selected row.
    pub selected: &'static str,
    /// The gauge's filled part.
    pub filled: char,
    /// The gauge's knob.
    pub knob: char,
    /// The gauge's empty part.
    pub empty: char,
    /// The thrower in the field plot.
    pub thrower: &'static str,
    /// The landing point.
    pub landing: &'static str,
    /// The last point of a flight that did not land.
    pub end: &'static str,
    /// The wind's direction on screen (down: from +X towards the thrower).
    pub wind_arrow: &'static str,
    /// The zero line of a time plot in ASCII mode.
    pub zero_line: char,
    /// The borders.
    pub border: border::Set<'static>,
}

/// Borders made of `+ - |`.
pub const ASCII_BORDER: border::Set<'static> = border::Set {
    top_left: "+",
    top_right: "+",
    bottom_left: "+",
    bottom_right: "+",
    vertical_left: "|",
    vertical_right: "|",
    horizontal_top: "-",
    horizontal_bottom: "-",
};

impl Glyphs {
    /// The symbols for ASCII mode or not.
    pub fn new(ascii: bool) -> Glyphs {
        if ascii {
            Glyphs {
                ascii,
                selected: "> ",
                filled: '=',
                knob: '|',
                empty: '-',
                thrower: "@",
                landing: "X",
                end: "?",
                wind_arrow: "v",
                zero_line: '.',
                border: ASCII_BORDER,
            }
        } else {
            Glyphs {
                ascii,
                selected: "▶ ",
                filled: '━',
                knob: '●',
                empty: '─',
                thrower: "●",
                landing: "×",
                end: "?",
                wind_arrow: "↓",
                zero_line: '.',
                border: border::ROUNDED,
            }
        }
    }

    /// `text` as this mode writes it: unchanged, or with every non-ASCII character spelled out.
    pub fn text(&self, text: &str) -> String {
        if !self.ascii {
            return text.to_string();
        }
        let mut out = String::with_capacity(text.len());
        for c in text.chars() {
            match c {
                c if c.is_ascii() => out.push(c),
                '°' => out.push_str("deg"),
                'ω' => out.push('w'),
                'Δ' => out.push('d'),
                '·' | '│' => out.push('|'),
                '→' => out.push_str("->"),
                '←' => out.push_str("<-"),
                '↔' => out.push_str("<->"),
                '↑' => out.push('^'),
                '↓' => out.push('v'),
                '▶' => out.push('>'),
                '◀' => out.push('<'),
                '–' | '−' | '─' | '━' => out.push('-'),
                '×' => out.push('x'),
                '●' => out.push('@'),
                '…' => out.push_str("..."),
                '²' => out.push('2'),
                '³' => out.push('3'),
                _ => out.push('?'),
            }
        }
        out
    }

    /// A block with this mode's borders and a title.
    pub fn block<'a>(&self, title: Line<'a>) -> Block<'a> {
        Block::bordered().border_set(self.border).title(title)
    }
}

fn dim() -> Style {
    Style::default().fg(Color::DarkGray)
}

fn bold() -> Style {
    Style::default().add_modifier(Modifier::BOLD)
}

/// The help overlay's advice, before the key list: one paragraph per entry, wrapped to fit.
const HELP_TEXT: [&str; 3] = [
    "The field plot shows the flight from above: you are the ● at the centre of the accuracy rings, \
     looking up the screen into the wind. The boomerang goes out to your right and turns left, back \
     towards you; × is where it lands.",
    "To bring it back to you, watch \"comes back\" in the Flight box: how far from you it comes down. \
     The \"one step\" line under the sliders says what one small step each way would make it: pick a \
     slider with ↑/↓, then press ← or → towards the smaller number, and again.",
    "Tab opens the boomerang's tuning, arm by arm. s saves the throw to a new file; r goes back to \
     the starting throw.",
];

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let g = Glyphs::new(self.ascii);
        if area.width < MIN_COLS || area.height < MIN_ROWS {
            render_too_small(&g, area, buf);
            return;
        }
        let [header, body, status] = Layout::vertical([
            Constraint::Length(1),
            Constraint::Min(0),
            Constraint::Length(1),
        ])
        .areas(area);
        self.render_header(&g, header, buf);
        self.render_status(&g, status, buf);
        let wide = area.width >= 110;
        let tall = area.height >= 32;
        let left_cols = if wide { 48 } else { 42 };
        let [left, right] =
            Layout::horizontal([Constraint::Length(left_cols), Constraint::Min(0)]).areas(body);
        let [panel, rest] =
            Layout::vertical([Constraint::Length(12), Constraint::Min(0)]).areas(left);
        let summary_rows = if tall { 14 } else { rest.height };
        let [summary, below] =
            Layout::vertical([Constraint::Length(summary_rows), Constraint::Min(0)]).areas(rest);
        match self.panel {
            Panel::Throw => self.render_throw_panel(&g, panel, buf, wide),
            Panel::Tuning => self.render_tuning_panel(&g, panel, buf, wide),
        }
        self.render_summary(&g, summary, buf);
        // Height over time where there is room for it, under the summary.
        self.render_plots(&g, right, (below.height >= 6).then_some(below), buf);
        if self.help {
            render_help(&g, area, buf);
        }
    }
}

fn render_too_small(g: &Glyphs, area: Rect, buf: &mut Buffer) {
    let text = vec![
        Line::styled(g.text("Please enlarge the window"), bold()),
        Line::raw(g.text(&format!("boomsim needs at least {MIN_COLS}×{MIN_ROWS};"))),
        Line::raw(g.text(&format!("this one is {}×{}.", area.width, area.height))),
        Line::styled("q quits", dim()),
    ];
    let h = (text.len() as u16).min(area.height);
    let y = area.y + area.height.saturating_sub(h) / 2;
    Paragraph::new(text)
        .alignment(ratatui::layout::Alignment::Center)
        .wrap(Wrap { trim: true })
        .render(
            Rect {
                x: area.x,
                y,
                width: area.width,
                height: h,
            },
            buf,
        );
}

fn render_help(g: &Glyphs, area: Rect, buf: &mut Buffer) {
    let w = 80.min(area.width);
    let h = 22.min(area.height);
    let rect = Rect {
        x: area.x + (area.width - w) / 2,
        y: area.y + (area.height - h) / 2,
        width: w,
        height: h,
    };
    Clear.render(rect, buf);
    let block = g
        .block(Line::styled(g.text(" Help · Esc or ? closes "), bold()))
        .border_style(Style::default().fg(Color::Yellow));
    let inner = block.inner(rect);
    block.render(rect, buf);
    let mut lines: Vec<Line> = Vec::new();
    for (i, paragraph) in HELP_TEXT.iter().enumerate() {
        if i > 0 {
            lines.push(Line::raw(""));
        }
        lines.extend(
            word_wrap(&g.text(paragraph), inner.width as usize)
                .into_iter()
                .map(Line::raw),
        );
    }
    lines.push(Line::raw(""));
    lines.push(Line::styled("Keys", bold()));
    let half = KEY_HELP.len().div_ceil(2);
    let col = (inner.width / 2) as usize;
    for i in 0..half {
        let mut spans = Vec::new();
        for (keys, what) in [KEY_HELP.get(i), KEY_HELP.get(i + half)]
            .into_iter()
            .flatten()
        {
            let keys = g.text(keys);
            let what = g.text(what);
            let cell = format!(" {keys:<15}{what}");
            let width = cell.chars().count();
            spans.push(Span::styled(
                format!(" {keys:<15}"),
                Style::default().fg(Color::LightYellow),
            ));
            spans.push(Span::raw(format!(
                "{what}{}",
                " ".repeat(col.saturating_sub(width))
            )));
        }
        lines.push(Line::from(spans));
    }
    Paragraph::new(lines).render(inner, buf);
}

/// `text` broken into lines of at most `width` characters, at spaces.
fn word_wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        let needed = line.chars().count() + usize::from(!line.is_empty()) + word.chars().count();
        if !line.is_empty() && needed > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// One slider row: marker, label, value, unit, and a gauge between the range's ends. The
/// columns line up from row to row.
fn slider_line(
    g: &Glyphs,
    width: u16,
    label: &str,
    value: f64,
    unit: &str,
    spec: &SliderSpec,
    selected: bool,
) -> Line<'static> {
    let width = width as usize;
    let label_cols = if width >= 44 { 15 } else { 10 };
    let marker = if selected { g.selected } else { "  " };
    let unit = g.text(unit);
    let value_text = spec.format(value);
    let lo = fmt_num(spec.min);
    let hi = fmt_num(spec.max);
    // marker, label, value (5), space, unit (3), space, low end (4), space, bar, space, high end (3)
    let used = 2 + label_cols + 5 + 1 + 3 + 1 + 4 + 1 + 1 + 3;
    let bar_len = width.saturating_sub(used).max(3);
    let knob = (spec.fraction(value) * (bar_len - 1) as f64).round() as usize;
    let bar_style = if selected {
        Style::default().fg(Color::Cyan)
    } else {
        dim()
    };
    let filled: String = std::iter::repeat_n(g.filled, knob).collect();
    let empty: String = std::iter::repeat_n(g.empty, bar_len - knob - 1).collect();
    let label_style = if selected {
        bold().fg(Color::LightYellow)
    } else {
        Style::default()
    };
    Line::from(vec![
        Span::styled(format!("{marker}{label:<label_cols$}"), label_style),
        Span::styled(
            format!("{value_text:>5} {unit:<3} "),
            if selected { bold() } else { Style::default() },
        ),
        Span::styled(format!("{lo:>4} "), dim()),
        Span::styled(filled, bar_style),
        Span::styled(
            g.knob.to_string(),
            if selected {
                Style::default().fg(Color::LightCyan)
            } else {
                Style::default()
            },
        ),
        Span::styled(empty, dim()),
        Span::styled(format!(" {hi:<3}"), dim()),
    ])
}

/// The preview line: how far from you one step each way would bring it back.
fn preview_line(g: &Glyphs, preview: Option<Preview>) -> Line<'static> {
    let Some(p) = preview else {
        return Line::styled(g.text("one step: working…"), dim());
    };
    let side = |o: Option<super::app::StepOutcome>| match o {
        None => "end".to_string(),
        Some(o) => match o.comes_back_m {
            Some(d) => format!("{d:.1} m"),
            None => "no return".to_string(),
        },
    };
    Line::from(vec![
        Span::styled(g.text("one step: "), dim()),
        Span::styled(g.text("← "), Style::default().fg(Color::LightYellow)),
        Span::raw(side(p.down)),
        Span::styled(g.text(" · → "), Style::default().fg(Color::LightYellow)),
        Span::raw(side(p.up)),
        Span::styled(" from you", dim()),
    ])
}

fn tab_title(g: &Glyphs, panel: Panel) -> Line<'static> {
    let on = bold().fg(Color::Black).bg(Color::Cyan);
    let off = dim();
    let (a, b) = match panel {
        Panel::Throw => (on, off),
        Panel::Tuning => (off, on),
    };
    Line::from(vec![
        Span::raw(" "),
        Span::styled(" Throw ", a),
        Span::raw(" "),
        Span::styled(" Tuning ", b),
        Span::styled(g.text(" Tab "), dim()),
    ])
}

fn throw_hint(p: ThrowParam) -> &'static str {
    match p {
        ThrowParam::Spin => "spin at release",
        ThrowParam::Speed => "how hard you throw",
        ThrowParam::Layover => "tilt from vertical: 0 upright, 90 flat",
        ThrowParam::Aim => "aim above the horizon",
        ThrowParam::Wind => "wind speed, blowing in your face",
        ThrowParam::WindAngle => "throw this far right of the wind",
        ThrowParam::Height => "hand height at release",
        ThrowParam::Incidence => "nose up against the flight at release",
    }
}

impl App {
    fn render_header(&self, g: &Glyphs, area: Rect, buf: &mut Buffer) {
        let preset = match self.preset() {
            Some(p) => format!("preset {}", p.name()),
            None => format!("custom steps (Δt {} s)", self.config.dt_s),
        };
        let tuned = if self.tuning.is_zero() { "" } else { ", tuned" };
        let left = g.text(&format!(
            " boomsim · {}{tuned} · {preset}",
            self.design_source
        ));
        let right = g.text("? help · q quit ");
        let pad =
            (area.width as usize).saturating_sub(left.chars().count() + right.chars().count());
        Line::from(vec![
            Span::styled(left, bold()),
            Span::raw(" ".repeat(pad)),
            Span::styled(right, Style::default().fg(Color::LightYellow)),
        ])
        .render(area, buf);
    }

    fn render_status(&self, g: &Glyphs, area: Rect, buf: &mut Buffer) {
        let style = match self.status_kind {
            StatusKind::Info => Style::default(),
            StatusKind::Done => Style::default().fg(Color::LightGreen),
            StatusKind::Error => bold().fg(Color::LightRed),
        };
        Line::styled(g.text(&format!(" {}", self.status)), style).render(area, buf);
    }

    fn render_throw_panel(&self, g: &Glyphs, area: Rect, buf: &mut Buffer, wide: bool) {
        let block = g.block(tab_title(g, self.panel));
        let inner = block.inner(area);
        block.render(area, buf);
        let mut lines = Vec::new();
        for (i, p) in ThrowParam::ALL.iter().enumerate() {
            let label = if wide {
                p.label()
            } else {
                throw_short_label(*p)
            };
            let spec = self.throw_spec(*p);
            lines.push(slider_line(
                g,
                inner.width,
                label,
                p.get(&self.throw),
                p.unit(),
                &spec,
                i == self.throw_row,
            ));
        }
        let p = self.selected_param();
        let spec = self.throw_spec(p);
        let unit = g.text(p.unit());
        lines.push(Line::styled(
            g.text(&format!(
                "{}; steps {} / {} {unit}",
                throw_hint(p),
                spec.format(spec.fine),
                spec.format(spec.coarse)
            )),
            dim(),
        ));
        lines.push(preview_line(g, self.preview()));
        Paragraph::new(lines).render(inner, buf);
    }

    fn render_tuning_panel(&self, g: &Glyphs, area: Rect, buf: &mut Buffer, wide: bool) {
        let block = g.block(tab_title(g, self.panel));
        let inner = block.inner(area);
        block.render(area, buf);
        let mut lines = Vec::new();
        let arms = self.design.arms.len();
        let chooser_selected = self.tuning_row == 0;
        let marker = if chooser_selected { g.selected } else { "  " };
        let label_cols = if wide { 15 } else { 10 };
        lines.push(Line::from(vec![
            Span::styled(
                format!("{marker}{:<label_cols$}", "arm"),
                if chooser_selected {
                    bold().fg(Color::LightYellow)
                } else {
                    Style::default()
                },
            ),
            Span::styled(g.text(&format!("◀ {} ▶", self.arm_name())), bold()),
            Span::styled(format!("  {} of {arms}  [ ]", self.arm + 1), dim()),
        ]));
        let arm = self.tuning.arms.get(self.arm).copied().unwrap_or_default();
        for (i, p) in TuningParam::ALL.iter().enumerate() {
            lines.push(slider_line(
                g,
                inner.width,
                p.label(),
                p.get(&arm),
                p.unit(),
                &p.spec(),
                self.tuning_row == i + 1,
            ));
        }
        let tuned: Vec<String> = self
            .tuning
            .arms
            .iter()
            .zip(&self.design.arms)
            .filter(|(t, _)| !t.is_zero())
            .map(|(t, a)| {
                let mut parts = Vec::new();
                if t.twist_deg != 0.0 {
                    parts.push(format!("twist {:+.1}°", t.twist_deg));
                }
                if t.dihedral_deg != 0.0 {
                    parts.push(format!("dihedral {:+.1}°", t.dihedral_deg));
                }
                if t.added_mass_g != 0.0 {
                    parts.push(format!("{:.1} g", t.added_mass_g));
                }
                if t.tape_drag != 0.0 {
                    parts.push(format!("tape {:.2}", t.tape_drag));
                }
                format!("{} {}", a.name, parts.join(" "))
            })
            .collect();
        let tuned = if tuned.is_empty() {
            "no arm tuned (R removes all tuning)".to_string()
        } else {
            tuned.join("; ")
        };
        lines.push(Line::styled(
            g.text(&tuned),
            Style::default().fg(Color::Cyan),
        ));
        lines.push(Line::raw(""));
        let hint = match self.selected_tuning() {
            None => "←/→ or [ ] choose the arm to tune".to_string(),
            Some(p) => {
                let spec = p.spec();
                let unit = if p.unit().is_empty() {
                    String::new()
                } else {
                    format!(" {}", p.unit())
                };
                format!(
                    "{}; steps {} / {}{unit}",
                    p.hint(),
                    spec.format(spec.fine),
                    spec.format(spec.coarse)
                )
            }
        };
        lines.push(Line::styled(g.text(&hint), dim()));
        match self.selected_tuning() {
            Some(_) => lines.push(preview_line(g, self.preview())),
            None => lines.push(Line::raw("")),
        }
        Paragraph::new(lines).render(inner, buf);
    }

    fn render_summary(&self, g: &Glyphs, area: Rect, buf: &mut Buffer) {
        let block = g.block(Line::styled(" Flight ", bold()));
        let inner = block.inner(area);
        block.render(area, buf);
        let s: &FlightSummary = &self.flight().summary;
        let last = self.flight().samples.last().copied();
        let row = |label: &str, value: String| -> Line<'static> {
            Line::from(vec![
                Span::styled(g.text(&format!("{label:<12}")), dim()),
                Span::raw(g.text(&value)),
            ])
        };
        let mut lines = Vec::new();
        let back = match return_distance_m(s) {
            Some(d) => {
                let c = if d <= 3.0 {
                    Color::LightGreen
                } else if d <= 10.0 {
                    Color::LightYellow
                } else {
                    Color::LightRed
                };
                Line::from(vec![
                    Span::styled(g.text(&format!("{:<12}", "comes back")), bold()),
                    Span::styled(format!("{d:.1} m from you"), bold().fg(c)),
                ])
            }
            None => row("comes back", "no: still flying at the end".to_string()),
        };
        lines.push(back);
        lines.push(row(
            "range",
            format!("{:5.1} m at {:.1} s", s.range_m, s.range_t_s),
        ));
        lines.push(row(
            "height",
            format!("{:5.1} m at {:.1} s", s.max_height_m, s.max_height_t_s),
        ));
        lines.push(row(
            "time",
            format!("{:5.2} s, {}", s.flight_time_s, s.stop.describe()),
        ));
        match (s.landing_distance_m, s.landing_point_m) {
            (Some(d), Some(p)) => {
                let ahead = if p[0] >= 0.0 {
                    format!("{:.0} ahead", p[0])
                } else {
                    format!("{:.0} behind", -p[0])
                };
                let side = if p[1] <= 0.0 {
                    format!("{:.0} right", -p[1])
                } else {
                    format!("{:.0} left", p[1])
                };
                lines.push(row("landing", format!("{d:5.1} m: {ahead}, {side}")));
            }
            _ => {
                let h = last.map_or(0.0, |l| l.height_m());
                lines.push(row("landing", format!("none; {h:.1} m up at the end")));
            }
        }
        lines.push(match s.catch {
            Some(c) => row(
                "catch",
                format!(
                    "{:5.1} m at {:.1} s, {:.1} m up",
                    c.distance_m, c.t_s, c.position_m[2]
                ),
            ),
            None => row("catch", "none between 0.5 and 2.5 m up".to_string()),
        });
        lines.push(row(
            "spin left",
            format!(
                "{:5.1} Hz ({:.0}%)",
                s.final_spin_hz,
                100.0 * s.spin_left_fraction
            ),
        ));
        lines.push(row(
            "ωR/Vc",
            format!("{:5.2} at release", s.tip_speed_ratio),
        ));
        if inner.height >= 12 {
            lines.push(row("speed left", format!("{:5.1} m/s", s.final_speed_m_s)));
            lines.push(row(
                "stand-up",
                format!(
                    "{:5.1}° at least, at {:.1} s",
                    s.min_stand_up_deg, s.min_stand_up_t_s
                ),
            ));
            let m = &self.boomerang().mass;
            lines.push(row(
                "boomerang",
                format!(
                    "{:.1} g, radius {:.1} cm",
                    m.mass_kg * 1000.0,
                    m.radius_m * 100.0
                ),
            ));
            lines.push(row(
                "steps",
                format!(
                    "Δt {} s, {} spin phases",
                    self.config.dt_s, self.config.phases
                ),
            ));
        }
        Paragraph::new(lines).render(inner, buf);
    }

    fn render_plots(&self, g: &Glyphs, area: Rect, extra: Option<Rect>, buf: &mut Buffer) {
        let flight = self.flight();
        let samples = &flight.samples;
        let t_end = samples.last().map_or(1.0, |s| s.t_s);
        let rings = Span::styled(
            " rings 2-10 m ",
            Style::default().fg(colour(theme::ACCURACY_CIRCLE)),
        );
        let mut top_down_title = vec![
            Span::styled(" Field from above ", bold()),
            Span::styled(
                g.text(&format!("{} you ", g.thrower)),
                Style::default().fg(colour(theme::THROWER)),
            ),
            Span::styled(
                g.text(&format!("{} landing", g.landing)),
                Style::default().fg(colour(theme::LANDING)),
            ),
        ];
        if area.width >= 50 {
            top_down_title.push(rings);
        }
        let side_by_side = area.width >= 60;
        let plots_rows = if side_by_side {
            (area.height / 3).clamp(7, 14)
        } else {
            10
        };
        let [field_area, plots_area] =
            Layout::vertical([Constraint::Min(8), Constraint::Length(plots_rows)]).areas(area);
        TopDown {
            block: g.block(Line::from(top_down_title)),
            flight,
            wind_m_s: self.throw.wind_m_s,
            ascii: self.ascii,
            glyphs: *g,
        }
        .render(field_area, buf);

        let narrow = if side_by_side {
            area.width / 2 < 50
        } else {
            area.width < 50
        };
        let max_points = (area.width as usize * 2).max(8);
        let name = |long: &'static str, short: &'static str| if narrow { short } else { long };
        let spin_speed = vec![
            Series::of(
                "spin Hz",
                colour(theme::SPIN),
                's',
                samples,
                max_points,
                |s| s.spin_hz,
            ),
            Series::of(
                "speed m/s",
                colour(theme::SPEED),
                'v',
                samples,
                max_points,
                |s| s.speed_m_s,
            ),
        ];
        let angles = vec![
            Series::of(
                name("stand-up", "stand"),
                colour(theme::STAND_UP),
                'u',
                samples,
                max_points,
                |s| s.stand_up_deg,
            ),
            Series::of(
                name("direction", "dir"),
                colour(theme::DIRECTION),
                'd',
                samples,
                max_points,
                |s| s.direction_deg,
            ),
            Series::of(
                name("elevation", "elev"),
                colour(theme::ELEVATION),
                'e',
                samples,
                max_points,
                |s| s.elevation_deg,
            ),
            Series::of(
                name("incidence", "incid"),
                colour(theme::INCIDENCE),
                'i',
                samples,
                max_points,
                |s| s.incidence_deg,
            ),
        ];
        let areas: [Rect; 2] = if side_by_side {
            Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(plots_area)
        } else {
            Layout::vertical([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(plots_area)
        };
        // Where the rows allow, direction (unwrapped, it runs to hundreds of degrees) gets a plot
        // of its own above the other angles, which would otherwise be squashed flat.
        let mut plots = vec![(areas[0], "", spin_speed)];
        if areas[1].height >= 10 {
            let [dir_area, rest_area] =
                Layout::vertical([Constraint::Ratio(2, 5), Constraint::Ratio(3, 5)])
                    .areas(areas[1]);
            let (direction, rest): (Vec<Series>, Vec<Series>) =
                angles.into_iter().partition(|s| s.ascii_mark == 'd');
            plots.push((dir_area, " °", direction));
            plots.push((rest_area, " °", rest));
        } else {
            plots.push((areas[1], " °", angles));
        }
        if let Some(extra) = extra {
            let height = vec![Series::of(
                "height m",
                colour(theme::HEIGHT),
                'h',
                samples,
                max_points,
                |s| s.height_m(),
            )];
            plots.push((extra, "", height));
        }
        for (area, unit, series) in plots {
            let mut title = vec![Span::raw(" ")];
            title.extend(TimePlot::legend(&series, self.ascii));
            title.push(Span::raw(g.text(&format!("{unit} vs time "))));
            // Small plots keep only the top border, to leave rows for the curves.
            let block = if area.height >= 7 {
                g.block(Line::from(title))
            } else {
                Block::new()
                    .borders(Borders::TOP)
                    .border_set(g.border)
                    .title(Line::from(title))
            };
            TimePlot {
                block,
                series,
                include: Some(0.0),
                ascii: self.ascii,
                t_end_s: t_end,
                glyphs: *g,
            }
            .render(area, buf);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::Terminal;
    use ratatui::backend::TestBackend;

    fn screen(app: &App, w: u16, h: u16) -> String {
        let mut t = Terminal::new(TestBackend::new(w, h)).unwrap();
        t.draw(|f| f.render_widget(app, f.area())).unwrap();
        let buf = t.backend().buffer().clone();
        let mut out = String::new();
        for y in 0..h {
            for x in 0..w {
                out.push_str(buf[(x, y)].symbol());
            }
            out.push('\n');
        }
        out
    }

    #[test]
    fn ascii_mode_draws_only_ascii() {
        let mut app = App::sample();
        app.ascii = true;
        for (w, h) in [(80, 24), (120, 40), (60, 20)] {
            let s = screen(&app, w, h);
            let bad: String = s.chars().filter(|c| !c.is_ascii()).collect();
            assert!(bad.is_empty(), "{w}x{h} non-ASCII: {bad:?}\n{s}");
        }
        app.help = true;
        let s = screen(&app, 80, 24);
        assert!(s.is_ascii(), "{s}");
    }

    #[test]
    fn a_small_terminal_gets_asked_to_grow() {
        let app = App::sample();
        let s = screen(&app, 79, 24);
        assert!(s.contains("Please enlarge the window"), "{s}");
        assert!(s.contains("79×24"), "{s}");
        let s = screen(&app, 30, 6);
        assert!(s.contains("enlarge"), "{s}");
        let s = screen(&app, 80, 24);
        assert!(!s.contains("enlarge"), "{s}");
    }

    #[test]
    fn every_throw_slider_shows_its_value_unit_and_range() {
        let app = App::sample();
        let s = screen(&app, 80, 24);
        for p in ThrowParam::ALL {
            let spec = app.throw_spec(p);
            let line = s
                .lines()
                .map(|l| l.chars().take(42).collect::<String>())
                .find(|l| l.contains(throw_short_label(p)))
                .unwrap_or_else(|| panic!("{p:?}\n{s}"));
            assert!(
                line.contains(&spec.format(p.get(&app.throw))),
                "{p:?} value: {line}"
            );
            assert!(line.contains(p.unit()), "{p:?} unit: {line}");
            assert!(
                line.contains(&fmt_num(spec.min)) && line.contains(&fmt_num(spec.max)),
                "{p:?} range: {line}"
            );
        }
    }

    #[test]
    fn the_help_overlay_lists_every_key() {
        let mut app = App::sample();
        app.help = true;
        let s = screen(&app, 80, 24);
        for (keys, what) in KEY_HELP {
            assert!(s.contains(keys) && s.contains(what), "{keys} {what}\n{s}");
        }
    }
}
