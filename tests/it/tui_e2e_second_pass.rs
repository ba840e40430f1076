//! End to end, issue 30 (the terminal UI's second pass: nothing hidden, nothing stale, nothing
//! rounded away): the real binary in tmux, each complaint at 80×24 and 120×40, in Unicode
//! (`--unicode`) and in ASCII (`--ascii`), every step waiting for the screen state it is about.
//! Needs tmux, as `tui_e2e` does (skipped without it, except under CI).

use std::time::Duration;

use super::tui_e2e::{Tmux, caught_m, slider_shows, ui_shown, ui_then_report_with};

/// The screens every complaint is tried on: (columns, rows, ASCII).
const SCREENS: [(u16, u16, bool); 4] = [
    (80, 24, false),
    (80, 24, true),
    (120, 40, false),
    (120, 40, true),
];

/// A screen of the UI in one mode: what the UI writes is looked for as that mode writes it.
struct Ui {
    t: Tmux,
    ascii: bool,
    what: String,
}

impl Ui {
    /// `text` as the mode draws it (the few characters these tests look for).
    fn t(&self, text: &str) -> String {
        if !self.ascii {
            return text.to_string();
        }
        text.replace('·', "|")
            .replace('→', "->")
            .replace('←', "<-")
            .replace('°', "deg")
            .replace('…', "...")
    }

    /// Waits until `done` holds, naming the screen in the failure message.
    fn wait(&self, what: &str, done: impl Fn(&str) -> bool) -> String {
        self.t
            .wait_until(&format!("{what} ({})", self.what), |s| done(s))
    }

    /// [`Ui::wait`] for a search (a few hundred flights in a debug build on a busy machine).
    fn wait_search(&self, what: &str, done: impl Fn(&str) -> bool) -> String {
        self.t.wait_within(
            Duration::from_secs(180),
            &format!("{what} ({})", self.what),
            |s| done(s),
        )
    }
}

/// Runs `check` on the UI opened with `args` on each of [`SCREENS`].
fn on_each_screen(name: &str, args: &str, check: impl Fn(&Ui)) {
    for (cols, rows, ascii) in SCREENS {
        let dir = tempfile::tempdir().unwrap();
        let mode = if ascii { "--ascii" } else { "--unicode" };
        let Some(t) = Tmux::start(
            &format!("{name}-{cols}x{rows}-{}", if ascii { "a" } else { "u" }),
            dir.path(),
            cols,
            rows,
            &ui_then_report_with(&format!("{args} {mode}")),
        ) else {
            return;
        };
        let ui = Ui {
            t,
            ascii,
            what: format!("{cols}x{rows} {mode}"),
        };
        ui.wait("the main screen", ui_shown);
        check(&ui);
        ui.t.keys(&["q", "y"]);
    }
}

/// The header line.
fn header(screen: &str) -> &str {
    screen.lines().next().unwrap_or("")
}

/// The status line (the last row).
/// The status line, which may take the screen's last two rows (a long "what it did", such as
/// "does not come back: catchable … past half its … range", wraps): the last two rows joined.
fn status(screen: &str) -> String {
    let rows: Vec<&str> = screen.lines().collect();
    rows[rows.len().saturating_sub(2)..].join(" ")
}

/// Whether a search's answer is offered, its box drawn whole (its title, and its last line).
fn offered(screen: &str) -> bool {
    [
        "Found a throw",
        "Best throw found",
        "Found a tuning",
        "Best tuning found",
    ]
    .iter()
    .any(|t| screen.contains(t))
        && screen.contains("Esc discards")
}

/// The flight box's value of the row `label` (its first line), where it is in sight.
fn flight_row<'a>(screen: &'a str, label: &str) -> Option<&'a str> {
    screen.lines().find_map(|l| {
        let row = l.strip_prefix(['│', '|'])?;
        let value = row.strip_prefix(label)?;
        value.starts_with(' ').then(|| {
            let value = value.trim_start();
            // The flight box's right side, then the plots.
            value.split(['│', '|']).next().unwrap_or(value).trim_end()
        })
    })
}

/// Where the flight box's first row ("comes back") is: (row, column).
fn comes_back_at(screen: &str) -> Option<(usize, usize)> {
    screen.lines().enumerate().find_map(|(r, l)| {
        let at = l.find("comes back")?;
        // Not the status line, nor the help.
        (r + 1 < screen.lines().count()).then(|| (r, l[..at].chars().count()))
    })
}

/// Issue 30 §1: at every size the keys needed now stay in the header: `s save` and `u undo`
/// once there is something to save and undo (after a found throw is taken, with the arm wake
/// on), `[ ] arm` on the Tuning tab. They used to go first (`… not saved   f find a return ·
/// ? help · q quit`).
#[test]
fn the_keys_needed_now_stay_in_the_header() {
    on_each_screen("keys-now", "--design tri3 --spin 15", |ui| {
        ui.t.keys(&["f"]);
        ui.wait_search("the throw found", offered);
        ui.t.keys(&["Enter"]);
        let s = ui.wait("the found throw taken", |s| {
            ui_shown(s) && s.contains("found throw taken")
        });
        let needs = |s: &str, tab: &[&str]| {
            let h = header(s);
            for k in ["s save", "u undo", "? help", "q quit"].iter().chain(tab) {
                assert!(
                    h.contains(&ui.t(k)),
                    "{}: no {k:?} in the header:\n{s}",
                    ui.what
                );
            }
        };
        needs(&s, &["f find"]);
        ui.t.keys(&["i"]);
        let s = ui.wait("the arm wake on", |s| {
            ui_shown(s) && header(s).contains("inflow")
        });
        needs(&s, &["f find"]);
        ui.t.keys(&["Tab"]);
        let s = ui.wait("the Tuning tab", |s| s.contains("arm1") && ui_shown(s));
        needs(&s, &["[ ] arm", "f find"]);
    });
}

/// Issue 30 §2: a value off its slider's steps is shown with the decimals it has: layover
/// 40.9 was shown `41` (and the prompt said `now 41`, and typing 41 flew another throw); three
/// steps up showed 44 and saved 43.9.
#[test]
fn a_value_is_shown_with_the_decimals_it_has() {
    on_each_screen("decimals", "--layover 40.9", |ui| {
        ui.wait("layover 40.9", |s| {
            slider_shows(s, "layover", &ui.t("40.9 °"))
        });
        ui.t.keys(&["Down", "Down"]);
        ui.wait("layover selected", |s| {
            s.lines()
                .any(|l| l.contains(&format!("{} layover", if ui.ascii { ">" } else { "▶" })))
        });
        ui.t.keys(&["Enter"]);
        let s = ui.wait("the prompt", |s| s.contains("Type a value"));
        assert!(s.contains("now 40.9,"), "{}:\n{s}", ui.what);
        ui.t.keys(&["Escape"]);
        ui.wait("the prompt closed", |s| !s.contains("Type a value"));
        for shown in ["41.9", "42.9", "43.9"] {
            ui.t.keys(&["Right"]);
            ui.wait(&format!("layover {shown}"), |s| {
                slider_shows(s, "layover", &ui.t(&format!("{shown} °")))
                    && s.contains(&ui.t(&format!("layover {shown} °:")))
            });
        }
    });
}

/// Issue 30 §3: Esc on a found throw leaves no stale "Enter takes it" in the status line.
#[test]
fn a_discarded_find_leaves_no_stale_prompt() {
    on_each_screen("discard", "--design tri3 --spin 15", |ui| {
        ui.t.keys(&["f"]);
        let s = ui.wait_search("the throw found", offered);
        assert!(s.contains("Enter takes it"), "{}:\n{s}", ui.what);
        ui.t.keys(&["Escape"]);
        let s = ui.wait("the find discarded", |s| {
            !offered(s) && s.contains("found throw discarded")
        });
        assert!(!s.contains("Enter takes it"), "{}:\n{s}", ui.what);
    });
}

/// Issue 30 §4: while a found throw is offered, the flight box shows the found throw's
/// numbers (as the plots show its curves) and says so; they are the numbers the throw has
/// once taken. They used to be the old flight's (`range 11.7 m`, `flight time 2.77 s`).
#[test]
fn the_found_overlay_shows_one_flights_numbers() {
    on_each_screen("one-flight", "--design tri3 --spin 15", |ui| {
        let before = ui.t.screen();
        let rows = ["range", "highest", "flight time"];
        let old: Vec<Option<String>> = rows
            .iter()
            .map(|r| flight_row(&before, r).map(str::to_string))
            .collect();
        ui.t.keys(&["f"]);
        // The found box and the flight box are one frame's: waited for together, so a frame
        // caught half drawn (the box up, the rows below not yet redrawn) is waited past. A
        // flight box that never says whose numbers it shows times the wait out.
        let s = ui.wait_search(
            "the throw found, the flight box saying it is its flight",
            |s| offered(s) && s.contains("Flight of the throw found"),
        );
        let during: Vec<Option<String>> = rows
            .iter()
            .map(|r| flight_row(&s, r).map(str::to_string))
            .collect();
        assert!(during.iter().any(Option::is_some), "{}:\n{s}", ui.what);
        ui.t.keys(&["Enter"]);
        let taken = ui.wait("the found throw taken", |s| {
            ui_shown(s) && s.contains("found throw taken")
        });
        for ((row, d), o) in rows.iter().zip(&during).zip(&old) {
            let Some(d) = d else { continue };
            assert_eq!(
                Some(d.as_str()),
                flight_row(&taken, row),
                "{}: {row} shown with the offer is not the found throw's:\n{s}\n{taken}",
                ui.what
            );
            assert_ne!(Some(d), o.as_ref(), "{}: {row}", ui.what);
        }
    });
}

/// Issue 30 §5: the flight box keeps one form (its title and sides) and its first number one
/// place while the throw is stepped, the model switched, an event chosen and the tab changed.
/// With `--wind 3.5` at 80×24 it used to lose its frame (`comes back` at column 0), get it back
/// after a few steps, and take a third form with `m`.
#[test]
fn the_flight_box_keeps_its_frame_and_place() {
    on_each_screen("frame", "--wind 3.5", |ui| {
        let first = ui.t.screen();
        let at = comes_back_at(&first).unwrap_or_else(|| panic!("{}:\n{first}", ui.what));
        let side = if ui.ascii { '|' } else { '│' };
        let check = |s: &str, after: &str| {
            assert_eq!(
                comes_back_at(s),
                Some(at),
                "{}: the flight box's first row moved after {after}:\n{first}\n{s}",
                ui.what
            );
            let line = s.lines().nth(at.0).unwrap();
            assert!(
                line.starts_with(side) && line.contains(&format!("{side}comes back")),
                "{}: no side border after {after}:\n{s}",
                ui.what
            );
        };
        check(&first, "nothing");
        ui.t.keys(&["Down", "Down"]);
        for to in ["35", "30", "25"] {
            ui.t.keys(&["PageDown"]);
            let s = ui.wait(&format!("layover {to}"), |s| {
                ui_shown(s)
                    && slider_shows(s, "layover", &ui.t(&format!("{to} °")))
                    && status(s).contains(&ui.t(&format!("layover {to} °:")))
            });
            check(&s, &format!("PgDn to {to}"));
        }
        ui.t.keys(&["m"]);
        let s = ui.wait("the rigid model", |s| {
            ui_shown(s) && flight_row(s, "with Hess").is_some()
        });
        check(&s, "m");
        ui.t.keys(&["e"]);
        let s = ui.wait("an event scored", |s| ui_shown(s) && s.contains("scoring"));
        check(&s, "e");
        ui.t.keys(&["Tab"]);
        let s = ui.wait("the Tuning tab", |s| ui_shown(s) && s.contains("arm"));
        check(&s, "Tab");
    });
}

/// Issue 30 §6: `f` on the Tuning tab searches every arm's twist and dihedral, each arm its
/// own value, says so, and finds tri3 at 15 Hz a tuning that brings it back within 2 m (it
/// used to search the first arm only: best found 2.3 m).
#[test]
fn f_on_the_tuning_tab_searches_every_arm() {
    on_each_screen("every-arm", "--design tri3 --spin 15", |ui| {
        ui.t.keys(&["2"]);
        ui.wait("the Tuning tab", |s| s.contains("arm1"));
        ui.t.keys(&["f"]);
        let found = ui.wait_search("the tuning found", offered);
        // The box says what was searched.
        let flat: String = found.split_whitespace().collect::<Vec<_>>().join(" ");
        assert!(
            flat.contains("every arm's twist") && flat.contains("(6 values,"),
            "{}:\n{found}",
            ui.what
        );
        for v in [
            "arm1 twist",
            "arm1 dihedral",
            "arm2 twist",
            "arm2 dihedral",
            "arm3 twist",
            "arm3 dihedral",
        ] {
            assert!(found.contains(v), "{}: {v} not searched:\n{found}", ui.what);
        }
        ui.t.keys(&["Enter"]);
        let taken = ui.wait("the tuning taken", |s| {
            ui_shown(s) && s.contains("found tuning taken")
        });
        let m = caught_m(&taken, "comes back")
            .unwrap_or_else(|| panic!("{}: not caught:\n{taken}", ui.what));
        assert!(m <= 2.0, "{}: caught {m} m:\n{taken}", ui.what);
    });
}

/// Issue 30 §10: `m m i` on classic2d kept `rigid body  lands 18.8 m` (flown without the arm
/// wake) beside a flight with it, and undoing kept it too. A change of the settings lets the
/// comparison go.
#[test]
fn a_comparison_goes_with_the_settings_it_was_flown_with() {
    on_each_screen("stale-compare", "", |ui| {
        ui.t.keys(&["m"]);
        ui.wait("the rigid model", |s| {
            ui_shown(s) && flight_row(s, "with Hess").is_some()
        });
        ui.t.keys(&["m"]);
        ui.wait("Hess again, beside the rigid body", |s| {
            ui_shown(s) && flight_row(s, "rigid body").is_some()
        });
        ui.t.keys(&["i"]);
        let s = ui.wait("the arm wake on, flown", |s| {
            ui_shown(s) && header(s).contains("inflow") && s.contains("arm wake: inflow")
        });
        assert!(
            !s.contains("rigid body"),
            "{}: the rigid flight without the arm wake is still shown:\n{s}",
            ui.what
        );
        ui.t.keys(&["u"]);
        let s = ui.wait("the arm wake undone", |s| {
            ui_shown(s) && !header(s).contains("inflow") && s.contains("undid")
        });
        assert!(!s.contains("rigid body"), "{}:\n{s}", ui.what);
    });
}

/// The text inside the box titled `title` (the first row with it), its rows joined into one
/// line with single spaces, so that words wrapped in the box still read as one.
fn boxed(screen: &str, title: &str) -> String {
    let rows: Vec<Vec<char>> = screen.lines().map(|l| l.chars().collect()).collect();
    let Some((top, at)) = rows.iter().enumerate().find_map(|(r, l)| {
        let text: String = l.iter().collect();
        text.find(title).map(|b| (r, text[..b].chars().count()))
    }) else {
        return String::new();
    };
    let row = &rows[top];
    let left = (0..at)
        .rev()
        .find(|&c| matches!(row[c], '╭' | '├' | '+'))
        .unwrap_or(0);
    let right = (at..row.len())
        .find(|&c| matches!(row[c], '╮' | '┤' | '+'))
        .unwrap_or(row.len());
    let mut words = Vec::new();
    for l in &rows[top + 1..] {
        if matches!(l.get(left), Some('╰' | '+' | '├')) || l.get(left).is_none() {
            break;
        }
        let inside: String = l.iter().take(right).skip(left + 1).collect();
        words.extend(inside.split_whitespace().map(str::to_string));
    }
    words.join(" ")
}

/// Issue 30 §7: words a thrower can act on. ωR/Vc below 1 says what to do; the scatter's share
/// says what it counts ("scatter 61% caught within 5 m"); the best step's "gives" is a word,
/// not the → key; the Tuning tab's middle column is the arm's own value (`own`), the tape
/// flaps' a drag factor (DF); ASCII legends name each curve's letter by a word (`u stand`),
/// never `u=up e=el i=in`.
#[test]
fn words_a_thrower_can_act_on() {
    on_each_screen("words", "--design tri3 --spin 15", |ui| {
        let s = ui.wait("the share and the best step", |s| {
            let j = boxed(s, "Flight");
            j.contains("% caught within 5 m")
                && !j.contains(&ui.t("…% caught"))
                && s.contains("best step:")
                && !s.contains(&ui.t("best step: working"))
        });
        let j = boxed(&s, "Flight");
        assert!(
            j.contains(if ui.ascii {
                "wR/Vc 0.73: more spin, less speed"
            } else {
                "ωR/Vc 0.73: more spin, less speed"
            }),
            "{}:\n{s}",
            ui.what
        );
        let best = s.lines().find(|l| l.contains("best step:")).unwrap_or("");
        assert!(
            best.contains(" gives ") && !best.contains(&ui.t(" → ")),
            "{}: {best}",
            ui.what
        );
        if ui.ascii {
            assert!(
                !s.contains("u=") && s.contains("u stand"),
                "{}:\n{s}",
                ui.what
            );
        }
        ui.t.keys(&["Tab"]);
        let s = ui.wait("the Tuning tab", |s| {
            s.contains("arm1") && s.contains("own")
        });
        assert!(
            s.lines()
                .any(|l| l.contains(&ui.t("own→tuned")) && l.contains("change")),
            "{}:\n{s}",
            ui.what
        );
        assert!(
            s.lines()
                .any(|l| l.contains("tape flaps") && l.contains(" DF ")),
            "{}:\n{s}",
            ui.what
        );
    });
}

/// Issue 30 §8: without colour the field's path differs in glyph from the rings (`·`) and the
/// Aussie lines (`:`): only the path is Braille. It used to be Braille all through, in one
/// colour. On the Linux console (`TERM=linux`) the screen is ASCII (its fonts lack Braille and
/// most box drawing), in colour.
#[test]
fn no_colour_tells_the_path_from_the_rings_and_the_console_gets_ascii() {
    let braille = |c: char| ('\u{2801}'..='\u{28ff}').contains(&c);
    for (cols, rows) in [(80, 24), (120, 40)] {
        for (env, console) in [("NO_COLOR=1", false), ("TERM=linux", true)] {
            let dir = tempfile::tempdir().unwrap();
            let mode = if console { "" } else { "--unicode" };
            let Some(t) = Tmux::start(
                &format!("plain-{cols}x{rows}-{console}"),
                dir.path(),
                cols,
                rows,
                &format!(
                    "{env} {}",
                    ui_then_report_with(&format!("--design classic2d --wind 3.5 {mode}"))
                ),
            ) else {
                return;
            };
            let s = t.wait_until(&format!("the main screen ({env} {cols}x{rows})"), ui_shown);
            // The field: the rows between its title and its bottom edge, right of the panel.
            let field: String = s
                .lines()
                .skip_while(|l| !l.contains("Field from above"))
                .skip(1)
                .take_while(|l| !l.contains("downrange"))
                .map(|l| l.split(['│', '|']).nth(3).unwrap_or(""))
                .collect();
            if console {
                assert!(s.is_ascii(), "{env} {cols}x{rows}:\n{s}");
            } else {
                assert!(
                    field.contains('·') && field.chars().any(braille),
                    "{env} {cols}x{rows}: rings and path alike:\n{s}"
                );
            }
            t.keys(&["q", "y"]);
        }
    }
}

/// Issue 30 §9: a design opened from a long path is named by its file name in the header
/// (which keeps its keys); the Tuning tab's gauges end a column short of the panel's border;
/// the plan's arm names stand clear of the outlines (a space or the frame either side), and its
/// scale is the boomerang's span, not the box's width.
#[test]
fn layout_collisions_are_gone() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir
        .path()
        .join("a-rather-long-folder-name")
        .join("another-level-of-folders");
    std::fs::create_dir_all(&folder).unwrap();
    let file = folder.join("my.toml");
    let made = std::process::Command::new(assert_cmd::cargo::cargo_bin("boomsim"))
        .args(["design", "new", "--out"])
        .arg(&file)
        .status()
        .unwrap();
    assert!(made.success());
    let path = file.display().to_string();
    on_each_screen("long-path", &format!("--design {path}"), |ui| {
        ui.t.keys(&["Tab", "Down", "Right"]);
        let s = ui.wait("a tuned design", |s| header(s).contains("not saved"));
        let h = header(&s);
        assert!(
            h.contains("my.toml") && !h.contains("another-level"),
            "{}: {h}",
            ui.what
        );
        for k in ["[ ] arm", "s save", "? help", "q quit"] {
            assert!(h.contains(&ui.t(k)), "{}: no {k} in {h}", ui.what);
        }
        let twist = s
            .lines()
            .find(|l| l.contains("twist") && l.contains(&ui.t("→")))
            .unwrap_or("");
        // The panel's row: up to its right border, where the field's left border stands.
        let end = twist.find("││").or_else(|| twist.find("||"));
        let panel_row = &twist[..end.unwrap_or(twist.len())];
        assert!(panel_row.ends_with(' '), "{}: {twist:?}", ui.what);
    });
    on_each_screen("plan", "--design tri3", |ui| {
        ui.t.keys(&["Tab"]);
        let s = ui.wait("the plan", |s| s.contains("arm3") && s.contains("span"));
        assert!(!s.contains("cm across"), "{}:\n{s}", ui.what);
        names_stand_clear(ui, &s, &["arm1", "arm2", "arm3"]);
    });
    // A plan form's names, as made and with the elbow opened (the dingle's name stood against
    // the outline at 80×24: `⠉⠱dingle│`).
    let plan_form = concat!(env!("CARGO_MANIFEST_DIR"), "/designs/classic2d-plan.toml");
    on_each_screen("plan-form", &format!("--design {plan_form}"), |ui| {
        ui.t.keys(&["2"]);
        let s = ui.wait("the plan", |s| {
            ui_shown(s) && s.contains("dingle") && s.contains("span")
        });
        names_stand_clear(ui, &s, &["lift", "dingle"]);
        ui.t.keys(&["Down", "Down", "Down", "Down", "Down", "Down"]);
        let marker = if ui.ascii { "> elbow" } else { "▶ elbow" };
        ui.wait("the elbow selected", |s| s.contains(marker));
        ui.t.keys(&["PageUp"]);
        let s = ui.wait("the elbow opened", |s| {
            ui_shown(s) && status(s).contains(&ui.t("elbow 123.0 °:")) && s.contains("dingle")
        });
        names_stand_clear(ui, &s, &["lift", "dingle"]);
    });
}

/// Each of `names` stands clear in the plan of `s`: a space or the plan's frame either side.
fn names_stand_clear(ui: &Ui, s: &str, names: &[&str]) {
    let rows: Vec<Vec<char>> = s.lines().map(|l| l.chars().collect()).collect();
    // The plan's box: its title row, and the column of its left side.
    let (top, left) = rows
        .iter()
        .enumerate()
        .find_map(|(r, l)| {
            let text: String = l.iter().collect();
            let b = text.find(" Plan ")?;
            Some((r, text[..b].chars().count().checked_sub(1)?))
        })
        .unwrap_or_else(|| panic!("{}: no plan:\n{s}", ui.what));
    // Below the title, above the status line, inside the box.
    for name in names {
        let found = rows[top + 1..rows.len() - 1].iter().find_map(|l| {
            let inside: String = l.iter().skip(left).collect();
            let at = inside.find(name)?;
            Some((l, left + inside[..at].chars().count()))
        });
        let (line, at) =
            found.unwrap_or_else(|| panic!("{}: no {name} in the plan:\n{s}", ui.what));
        for c in [
            line.get(at.wrapping_sub(1)),
            line.get(at + name.chars().count()),
        ] {
            assert!(
                matches!(c, Some(' ' | '│' | '|')),
                "{}: {name} touches the outline: {:?}\n{s}",
                ui.what,
                line.iter().collect::<String>()
            );
        }
    }
}

/// Issue 30 §7 on the Tuning tab: the line under the selected row says what the "own" column
/// holds, on each of the four tuning rows, at every size. The added mass's (`own: no weight`)
/// did not fit beside its hint at 80 columns, and misread the column, which is the arm's own
/// mass.
#[test]
fn the_tuning_tab_says_what_own_is_on_every_row() {
    on_each_screen("own", "--design tri3", |ui| {
        ui.t.keys(&["2"]);
        ui.wait("the Tuning tab", |s| {
            ui_shown(s) && s.contains("arm1") && s.contains("own")
        });
        let marker = if ui.ascii { ">" } else { "▶" };
        let rows = [
            ("twist", "own: as made"),
            ("dihedral", "own: as made"),
            ("added mass", "own: arm mass"),
            ("tape flaps", "own: the arm's DF_c"),
        ];
        for (i, (row, own)) in rows.iter().enumerate() {
            if i > 0 {
                ui.t.keys(&["Down"]);
            }
            ui.wait(&format!("{row} selected, and what own is"), |s| {
                s.lines().any(|l| l.contains(&format!("{marker} {row}")))
                    && s.lines()
                        .any(|l| l.starts_with(['│', '|']) && l.contains(own))
            });
        }
    });
}

/// Issue 30 §11: the prompt and the help say NAME=VALUE; the help's "comes back" is the
/// return definition (caught, or down within half its range); the rigid map counts its cells.
#[test]
fn the_smaller_things() {
    on_each_screen("smaller", "--design tri3", |ui| {
        ui.t.keys(&["Enter"]);
        // Each wait is for the whole condition, so a frame caught half drawn is waited past.
        ui.wait("the prompt naming NAME=VALUE", |s| {
            s.contains("Type a value")
                && boxed(s, "Type a value").contains("NAME=VALUE sets any value by name: spin=")
        });
        // Escape and the next key sent together can arrive in one read, which the terminal
        // reads as Alt and that key (`?` was lost so under load): each Escape is waited out.
        ui.t.keys(&["Escape"]);
        ui.wait("the prompt closed", |s| {
            ui_shown(s) && !s.contains("Type a value")
        });
        ui.t.keys(&["?"]);
        ui.wait(
            "the help with the return definition, NAME=VALUE and what is not saved",
            |s| {
                s.contains("Esc or ? closes")
                    && s.contains("comes down within half its range")
                    && s.contains("NAME=VALUE")
                    && s.contains("(p, m, i are not saved)")
            },
        );
        ui.t.keys(&["Escape"]);
        ui.wait("the help closed", |s| {
            ui_shown(s) && !s.contains("Esc or ? closes")
        });
        ui.t.keys(&["m", "3"]);
        ui.wait("the rigid map counting its cells", |s| {
            s.lines().any(|l| {
                l.contains("Catch map")
                    && l.split(&ui.t("…")).nth(1).is_some_and(|rest| {
                        let mut w = rest.split_whitespace();
                        w.next().is_some_and(|n| n.parse::<usize>().is_ok())
                            && w.next() == Some("of")
                    })
            })
        });
    });
}

/// The last `n` rows of the screen as one line of single-spaced words (the status line takes
/// up to three rows, wrapped at spaces).
fn last_rows(screen: &str, n: usize) -> String {
    let rows: Vec<&str> = screen.lines().collect();
    rows[rows.len().saturating_sub(n)..]
        .join(" ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// Issue 30 §11: a refused elbow says what can be done on this screen: open the angle again,
/// or the value to type to start the strips farther out (`all.strips-start=6`), never the
/// file's `strips_start_cm` (which has no slider); and typing what it says lets the elbow
/// through. classic2d-plan's first strips cross at the hub below about 53°.
#[test]
fn a_refused_elbow_says_what_to_type_and_that_works() {
    let plan_form = concat!(env!("CARGO_MANIFEST_DIR"), "/designs/classic2d-plan.toml");
    on_each_screen("elbow-refused", &format!("--design {plan_form}"), |ui| {
        ui.t.keys(&["2", "Down", "Down", "Down", "Down", "Down", "Down"]);
        let marker = if ui.ascii { "> elbow" } else { "▶ elbow" };
        ui.wait("the elbow selected", |s| ui_shown(s) && s.contains(marker));
        let type_in = |text: &str| {
            ui.t.keys(&["Enter"]);
            ui.wait("the prompt", |s| s.contains("Type a value"));
            ui.t.literal(text);
            ui.t.keys(&["Enter"]);
        };
        type_in("50");
        let s = ui.wait("the elbow refused, with the advice", |s| {
            let said = last_rows(s, 3);
            !s.contains("Type a value")
                && said.contains(&ui.t("not set: elbow 50.0 °:"))
                && said.contains("Enter, then all.strips-start=")
        });
        let said = last_rows(&s, 3);
        assert!(
            said.contains("open the angle between the arms again")
                && !said.contains("strips_start"),
            "{}: {said}",
            ui.what
        );
        let advised: String = said
            .split("all.strips-start=")
            .nth(1)
            .unwrap_or_default()
            .chars()
            .take_while(|c| c.is_ascii_digit() || *c == '.')
            .collect();
        assert_eq!(advised, "6", "{}: {said}", ui.what);
        type_in(&format!("all.strips-start={advised}"));
        ui.wait("the strips started farther out", |s| {
            ui_shown(s) && last_rows(s, 3).contains("all.strips-start 6.00 cm:")
        });
        type_in("50");
        let s = ui.wait("the elbow taken", |s| {
            ui_shown(s) && last_rows(s, 3).contains(&ui.t("elbow 50.0 °:"))
        });
        assert!(!last_rows(&s, 3).contains("not set"), "{}:\n{s}", ui.what);
        assert!(
            slider_shows(&s, "elbow", &ui.t("50.0 °")),
            "{}:\n{s}",
            ui.what
        );
    });
}
