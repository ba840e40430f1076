//! Input errors and value ranges shared by design and throw files, flags and sliders.
//!
//! A broken input is reported with the file, the line and column, the field, the value and the
//! allowed range. The physics library does no I/O: callers hand it a file's text and the name to
//! report it under, and it answers with an [`InputError`](crate::input::InputError) that says where the problem is.

use std::fmt;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::units::fmt_num;

/// What every parameter registry says of one value a user can change (the throw's
/// [`crate::throw::THROW_PARAMS`], the tuning's [`crate::design::params::TUNING_PARAMS`], the
/// shape's [`crate::design::shape::SHAPE_PARAMS`]): one schema, read by the flags, map axes,
/// `solve --free`, the terminal UI's sliders and rows and the CSV/JSON columns. Each registry's
/// entry adds what only its kind has (a throw's old spellings and scatter, a tuning's base).
#[derive(Debug, Clone, Copy)]
pub struct ParamMeta {
    /// The name as users type it (for a tuning or shape value, after `ARM.` or `WEIGHT.`):
    /// `wind-angle`, `added-mass`, `chord-tip`.
    pub name: &'static str,
    /// The file's field and the CSV/JSON column: `wind_angle_deg`, `added_mass_g`,
    /// `chord_tip_cm`.
    pub field: &'static str,
    /// A label for screens, figures and reports.
    pub label: &'static str,
    /// What it is, in a thrower's or maker's words (a flag's help, a slider's hint line).
    pub hint: &'static str,
    /// The unit on screens (`°`, `Hz`, `m/s`, `cm`, `g`, or none).
    pub unit: &'static str,
    /// The allowed range: a value outside it is refused.
    pub limits: Limits,
    /// The default step (a slider's ←/→).
    pub step: f64,
    /// The big step (Shift+←/→, PgUp/PgDn).
    pub big_step: f64,
    /// Decimals shown.
    pub decimals: usize,
    /// How far the UI's map reaches either side of the current value.
    pub map_half_span: f64,
    /// `solve`'s first step: a change a thrower would notice.
    pub search_step: f64,
}

/// An allowed interval for a numeric field. Ends may be open (`<`) or closed (`≤`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Lower end.
    pub min: f64,
    /// Upper end.
    pub max: f64,
    /// Whether `min` itself is excluded.
    pub min_open: bool,
    /// Whether `max` itself is excluded.
    pub max_open: bool,
}

impl Limits {
    /// The closed interval inside the range that a search may take: an open end is moved in
    /// by a hair (1e-9 of its size, at least 1e-9), a closed end kept.
    pub fn searchable(&self) -> (f64, f64) {
        let nudge = |v: f64| v.abs().max(1.0) * 1e-9;
        (
            if self.min_open {
                self.min + nudge(self.min)
            } else {
                self.min
            },
            if self.max_open {
                self.max - nudge(self.max)
            } else {
                self.max
            },
        )
    }

    /// `min ≤ v ≤ max`.
    pub const fn closed(min: f64, max: f64) -> Self {
        Limits {
            min,
            max,
            min_open: false,
            max_open: false,
        }
    }

    /// `min < v ≤ max`.
    pub const fn above(min: f64, max: f64) -> Self {
        Limits {
            min,
            max,
            min_open: true,
            max_open: false,
        }
    }

    /// Whether `v` is finite and inside the interval.
    pub fn contains(&self, v: f64) -> bool {
        v.is_finite()
            && (if self.min_open {
                v > self.min
            } else {
                v >= self.min
            })
            && (if self.max_open {
                v < self.max
            } else {
                v <= self.max
            })
    }

    /// Checks `v`, naming `field` (and its unit) in the error.
    pub fn check(&self, field: &str, unit: &str, v: f64) -> Result<f64, RangeError> {
        if self.contains(v) {
            Ok(v)
        } else {
            Err(RangeError {
                field: field.to_string(),
                value: v,
                allowed: self.describe(unit),
            })
        }
    }

    /// The range in words, e.g. `greater than 0 and at most 30 cm`.
    pub fn describe(&self, unit: &str) -> String {
        let unit = crate::units::spaced_unit(unit);
        let lo = if self.min_open {
            "greater than"
        } else {
            "at least"
        };
        let hi = if self.max_open {
            "less than"
        } else {
            "at most"
        };
        format!(
            "{lo} {} and {hi} {}{unit}",
            fmt_num(self.min),
            fmt_num(self.max)
        )
    }
}

/// What `c` is, when no name or label a user gives may hold it: a control character (C0, DEL
/// or C1: escape sequences, newlines, tabs, bells), a bidirectional override, isolate or mark
/// (U+202A–U+202E, U+2066–U+2069, U+200E, U+200F, U+061C), a line or paragraph separator
/// (U+2028, U+2029) or a noncharacter (U+FDD0–U+FDEF and every U+xxFFFE, U+xxFFFF, of which
/// U+FFFE and U+FFFF are not allowed in XML). Names are printed on the terminal, in the UI, in
/// CSV headers and in the figures' SVG and PDF, where an escape sequence would act on the
/// terminal instead of being shown, a bidi override would show the text reordered (a name that
/// reads as another), and a character XML does not allow would make the SVG unreadable.
pub fn unprintable_kind(c: char) -> Option<&'static str> {
    let code = c as u32;
    if c.is_control() {
        Some("control character")
    } else if matches!(c, '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}' | '\u{200E}' | '\u{200F}' | '\u{061C}')
    {
        Some("bidirectional-text control")
    } else if matches!(c, '\u{2028}' | '\u{2029}') {
        Some("line separator")
    } else if (0xFDD0..=0xFDEF).contains(&code) || code & 0xFFFE == 0xFFFE {
        Some("noncharacter")
    } else {
        None
    }
}

/// The first character of `text` that no name may hold (see [`unprintable_kind`]), in words:
/// `the control character U+001B (character 3)`.
pub fn first_unprintable(text: &str) -> Option<String> {
    text.chars().enumerate().find_map(|(i, c)| {
        unprintable_kind(c)
            .map(|kind| format!("the {kind} U+{:04X} (character {})", c as u32, i + 1))
    })
}

/// A value outside its allowed range, before the file and line are known.
#[derive(Debug, Clone, PartialEq)]
pub struct RangeError {
    /// The field's name as written in files and flags.
    pub field: String,
    /// The offending value.
    pub value: f64,
    /// The allowed range in words.
    pub allowed: String,
}

/// Where in a file something is: 1-based line and column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Location {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}, column {}", self.line, self.column)
    }
}

/// A design or throw that cannot be used, with where and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InputError {
    /// The file is not valid TOML, has a value of the wrong type, or a field of an unknown name.
    /// The message is TOML's own: it carries the line, the column and a snippet.
    #[error("{source_name}: {message}")]
    Syntax {
        /// The file (or built-in design) the text came from.
        source_name: String,
        /// The parser's message.
        message: String,
    },
    /// A field's value is outside its allowed range.
    #[error(
        "{source_name}{}: `{field}` = {} is out of range: allowed {allowed}",
        at(location),
        fmt_num(*value)
    )]
    OutOfRange {
        /// The file the text came from.
        source_name: String,
        /// Where the field is written, when it is written at all.
        location: Option<Location>,
        /// The field's dotted path, e.g. `arm[1].elements[3].chord_cm`.
        field: String,
        /// The offending value.
        value: f64,
        /// The allowed range in words.
        allowed: String,
    },
    /// Something else is wrong with the content (a missing field, no elements, conflicting fields).
    #[error("{source_name}{}: `{field}`: {message}", at(location))]
    Invalid {
        /// The file the text came from.
        source_name: String,
        /// Where the problem is written, when it is.
        location: Option<Location>,
        /// The field's dotted path.
        field: String,
        /// What is wrong and how to mend it.
        message: String,
    },
}

fn at(location: &Option<Location>) -> String {
    match location {
        Some(l) => format!(":{}:{}", l.line, l.column),
        None => String::new(),
    }
}

/// One step of a path into a TOML document.
#[derive(Debug, Clone, PartialEq)]
pub enum PathSeg {
    /// A table key.
    Key(String),
    /// An array index.
    Index(usize),
}

/// A path into a TOML document, e.g. `arm[1].elements[3].chord_cm`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FieldPath(pub Vec<PathSeg>);

impl FieldPath {
    /// The path with a key appended.
    pub fn key(&self, k: &str) -> FieldPath {
        let mut p = self.clone();
        p.0.push(PathSeg::Key(k.to_string()));
        p
    }

    /// The path with an index appended.
    pub fn index(&self, i: usize) -> FieldPath {
        let mut p = self.clone();
        p.0.push(PathSeg::Index(i));
        p
    }
}

impl fmt::Display for FieldPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, seg) in self.0.iter().enumerate() {
            match seg {
                PathSeg::Key(k) if i == 0 => write!(f, "{k}")?,
                PathSeg::Key(k) => write!(f, ".{k}")?,
                PathSeg::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

/// The text of one input file and the name to report it under.
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    /// The file's path or the built-in design's name.
    pub name: &'a str,
    /// The whole TOML text.
    pub text: &'a str,
}

impl<'a> Source<'a> {
    /// Deserializes the text, mapping TOML's errors (which already carry line, column and snippet)
    /// to [`InputError::Syntax`].
    pub fn parse<T: serde::de::DeserializeOwned>(&self) -> Result<T, InputError> {
        toml::from_str(self.text).map_err(|e| InputError::Syntax {
            source_name: self.name.to_string(),
            message: e.to_string().trim_end().to_string(),
        })
    }

    /// The line and column where the value at `path` is written, if it is written.
    pub fn locate(&self, path: &FieldPath) -> Option<Location> {
        let doc = DeTable::parse(self.text).ok()?;
        let mut span = doc.span();
        let mut table: Option<&DeTable> = Some(doc.get_ref());
        let mut array: Option<&toml::de::DeArray> = None;
        for seg in &path.0 {
            let value: &Spanned<DeValue> = match seg {
                PathSeg::Key(k) => table?.get(k.as_str())?,
                PathSeg::Index(i) => array?.get(*i)?,
            };
            span = value.span();
            table = None;
            array = None;
            match value.get_ref() {
                DeValue::Table(t) => table = Some(t),
                DeValue::Array(a) => array = Some(a),
                _ => {}
            }
        }
        Some(self.location_of(span.start))
    }

    fn location_of(&self, offset: usize) -> Location {
        let before = &self.text[..offset.min(self.text.len())];
        let line = before.matches('\n').count() + 1;
        let column = before.rsplit('\n').next().map_or(0, |s| s.chars().count()) + 1;
        Location { line, column }
    }

    /// An out-of-range error at `path`, located in the text.
    pub fn out_of_range(&self, path: &FieldPath, err: RangeError) -> InputError {
        InputError::OutOfRange {
            source_name: self.name.to_string(),
            location: self.locate(path),
            field: path.to_string(),
            value: err.value,
            allowed: err.allowed,
        }
    }

    /// A content error at `path`, located in the text.
    pub fn invalid(&self, path: &FieldPath, message: impl Into<String>) -> InputError {
        InputError::Invalid {
            source_name: self.name.to_string(),
            location: self.locate(path),
            field: path.to_string(),
            message: message.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_describe_and_check() {
        let l = Limits::above(0.0, 30.0);
        assert!(!l.contains(0.0));
        assert!(l.contains(30.0));
        assert!(!l.contains(f64::NAN));
        assert_eq!(l.describe("cm"), "greater than 0 and at most 30 cm");
        let e = l.check("chord_cm", "cm", -4.0).unwrap_err();
        assert_eq!(e.value, -4.0);
    }

    #[test]
    fn a_name_may_hold_no_control_bidi_or_xml_invalid_character() {
        for ok in [
            "lift",
            "coin 2",
            "Bumerang-Ä",
            "\u{200B}zw",
            "日本",
            "a\u{0301}",
        ] {
            assert_eq!(first_unprintable(ok), None, "{ok:?}");
        }
        for (bad, words) in [
            (
                "co\u{1b}[2Jin",
                "the control character U+001B (character 3)",
            ),
            ("a\u{7}", "the control character U+0007 (character 2)"),
            (
                "\u{202E}x",
                "the bidirectional-text control U+202E (character 1)",
            ),
            ("a\u{2028}b", "the line separator U+2028 (character 2)"),
            ("a\u{FFFE}", "the noncharacter U+FFFE (character 2)"),
            ("\u{FFFF}", "the noncharacter U+FFFF (character 1)"),
            ("\u{FDD0}", "the noncharacter U+FDD0 (character 1)"),
            ("\u{10FFFF}", "the noncharacter U+10FFFF (character 1)"),
        ] {
            assert_eq!(first_unprintable(bad).as_deref(), Some(words), "{bad:?}");
        }
    }

    #[test]
    fn locates_nested_fields() {
        let text = "name = \"x\"\n[[arm]]\nname = \"a\"\nelements = [\n  { x_cm = 1.0 },\n  { x_cm = 2.0, chord_cm = -1 },\n]\n";
        let src = Source {
            name: "t.toml",
            text,
        };
        let path = FieldPath::default()
            .key("arm")
            .index(0)
            .key("elements")
            .index(1)
            .key("chord_cm");
        assert_eq!(path.to_string(), "arm[0].elements[1].chord_cm");
        let loc = src.locate(&path).unwrap();
        assert_eq!(loc.line, 6);
        assert_eq!(&text.lines().nth(5).unwrap()[loc.column - 1..], "-1 },");
    }
}
