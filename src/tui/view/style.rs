//! How the screen looks: the symbols of Unicode and ASCII mode ([`Glyphs`]) and the colours
//! ([`Look`]), taken from the shared theme (`crate::theme`) for a dark or a light background, or
//! none at all (`NO_COLOR`, dumb terminals), in which case the active tab and the selected slider
//! are marked by their symbols and by bold and reversed text instead.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::border;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use crate::theme::{self, Ansi16, ThemeColour};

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
    /// The catch: the flight's closest pass through the catch band.
    pub catch: &'static str,
    /// The last point of a flight that did not land.
    pub end: &'static str,
    /// The wind's direction on screen (down: from +X towards the thrower).
    pub wind_arrow: &'static str,
    /// Downrange on screen.
    pub up_arrow: &'static str,
    /// The zero line of a time plot in ASCII mode.
    pub zero_line: char,
    /// The borders.
    pub border: border::Set<'static>,
    /// Between tabs.
    pub divider: &'static str,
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
                catch: "O",
                end: "?",
                wind_arrow: "v",
                up_arrow: "^",
                zero_line: '.',
                border: ASCII_BORDER,
                divider: "|",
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
                catch: "○",
                end: "?",
                wind_arrow: "↓",
                up_arrow: "↑",
                zero_line: '.',
                border: border::ROUNDED,
                divider: "│",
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
}

/// The symbols and colours of the screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Look {
    /// The symbols.
    pub g: Glyphs,
    /// Whether colours are used at all.
    pub colour: bool,
    /// Colours for a light background.
    pub light: bool,
}

impl Look {
    /// A look.
    pub fn new(ascii: bool, colour: bool, light: bool) -> Look {
        Look {
            g: Glyphs::new(ascii),
            colour,
            light,
        }
    }

    /// A theme colour as this look draws it (`Reset`: the terminal's own, or no colour).
    pub fn colour(&self, c: ThemeColour) -> Color {
        if !self.colour {
            return Color::Reset;
        }
        ansi(if self.light { c.ansi_light } else { c.ansi })
    }

    /// Text in a theme colour.
    pub fn fg(&self, c: ThemeColour) -> Style {
        Style::default().fg(self.colour(c))
    }

    /// Faint text: labels, units, ranges.
    pub fn dim(&self) -> Style {
        self.fg(theme::UI_DIM)
    }

    /// Bold text.
    pub fn bold(&self) -> Style {
        Style::default().add_modifier(Modifier::BOLD)
    }

    /// The selected slider's label.
    pub fn selected(&self) -> Style {
        self.bold().fg(self.colour(theme::UI_ACCENT))
    }

    /// Key hints.
    pub fn key(&self) -> Style {
        self.fg(theme::UI_KEY)
    }

    /// The active tab: coloured, or reversed and underlined without colour.
    pub fn active_tab(&self) -> Style {
        if self.colour {
            self.bold()
                .fg(self.colour(theme::UI_ON_ACCENT))
                .bg(self.colour(theme::UI_TAB))
        } else {
            self.bold()
                .add_modifier(Modifier::REVERSED | Modifier::UNDERLINED)
        }
    }

    /// Overlay frames.
    pub fn overlay(&self) -> Style {
        self.fg(theme::UI_OVERLAY)
    }

    /// A block with this mode's borders and a title.
    pub fn block<'a>(&self, title: Line<'a>) -> Block<'a> {
        Block::bordered().border_set(self.g.border).title(title)
    }

    /// `text` as this mode writes it.
    pub fn text(&self, text: &str) -> String {
        self.g.text(text)
    }
}

/// The ratatui colour of a 16-colour stand-in.
pub fn ansi(a: Ansi16) -> Color {
    match a {
        Ansi16::Default => Color::Reset,
        Ansi16::Black => Color::Black,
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

/// The stand-in a ratatui colour came from (for checking contrast), if it is one of the 16.
pub fn ansi_of(c: Color) -> Option<Ansi16> {
    Some(match c {
        Color::Reset => Ansi16::Default,
        Color::Black => Ansi16::Black,
        Color::Red => Ansi16::Red,
        Color::Green => Ansi16::Green,
        Color::Yellow => Ansi16::Yellow,
        Color::Blue => Ansi16::Blue,
        Color::Magenta => Ansi16::Magenta,
        Color::Cyan => Ansi16::Cyan,
        Color::Gray => Ansi16::Gray,
        Color::DarkGray => Ansi16::DarkGray,
        Color::LightRed => Ansi16::LightRed,
        Color::LightGreen => Ansi16::LightGreen,
        Color::LightYellow => Ansi16::LightYellow,
        Color::LightBlue => Ansi16::LightBlue,
        Color::LightMagenta => Ansi16::LightMagenta,
        Color::LightCyan => Ansi16::LightCyan,
        Color::White => Ansi16::White,
        _ => return None,
    })
}

/// How many rows `lines` take when wrapped at `width` (ratatui's own wrapping, measured by
/// drawing them off screen; at most `max` rows are looked at).
pub fn wrapped_rows(lines: &[Line<'_>], width: u16, max: u16) -> u16 {
    if width == 0 {
        return 0;
    }
    let area = Rect::new(0, 0, width, max);
    let mut buf = Buffer::empty(area);
    Paragraph::new(lines.to_vec())
        .wrap(Wrap { trim: false })
        .render(area, &mut buf);
    (0..max)
        .rev()
        .find(|&y| (0..width).any(|x| buf[(x, y)].symbol() != " "))
        .map_or(0, |y| y + 1)
}

/// `line` kept to one row of `width` columns: cut with an ellipsis (`...` in ASCII mode) where
/// it is longer, so that a panel's rows never depend on what its lines say.
pub fn one_row(look: &Look, line: Line<'static>, width: u16) -> Line<'static> {
    let width = usize::from(width);
    if line.width() <= width {
        return line;
    }
    let dots = look.text("…");
    let keep = width.saturating_sub(dots.chars().count());
    let mut out = Line::default().style(line.style);
    let mut used = 0;
    for span in line.spans {
        let n = span.content.chars().count();
        if used + n <= keep {
            used += n;
            out.push_span(span);
            continue;
        }
        let part: String = span.content.chars().take(keep - used).collect();
        out.push_span(Span::styled(part, span.style));
        break;
    }
    out.push_span(Span::raw(dots));
    out
}
