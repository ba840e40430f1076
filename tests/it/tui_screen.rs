//! The terminal UI's whole screen for the sample flight (classic2d, its sample throw, coarse
//! preset), drawn onto ratatui's `TestBackend` and compared with committed insta snapshots at
//! 80×24 (the minimum), 100×30 and 120×40: the main screen with its one-step preview, the help,
//! the tuning tab, an undo, the typed-value prompt, the quit question, ASCII mode and NO_COLOR.
//! The snapshots follow the flight model: when the physics changes, review the new screens
//! (`cargo insta review`) and commit them.
//!
//! Beside the pictures: no line is cut off at 80×24 (every slider's hint, every status message,
//! the whole save command), ASCII mode draws only ASCII, NO_COLOR marks the active tab without
//! colour, and every colour drawn keeps 3:1 contrast against a dark and a light background.

use boomsim::theme::{self, Ansi16, contrast_ratio, xterm_rgb};
use boomsim::tui::app::{Overlay, Question, SavedFiles};
use boomsim::tui::keys::{KeyContext, message_for};
use boomsim::tui::view::style::ansi_of;
use boomsim::tui::{App, Message};
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;
use ratatui::style::{Color, Modifier};

const SIZES: [(u16, u16); 3] = [(80, 24), (100, 30), (120, 40)];

/// The flight box's rows that must be on screen at every size.
const FLIGHT_BOX_LABELS: [&str; 6] = [
    "comes back",
    "range",
    "highest",
    "flight time",
    "landing",
    "catch",
];

fn draw(app: &App, cols: u16, rows: u16) -> Terminal<TestBackend> {
    let mut app = app.clone();
    app.screen = ratatui::layout::Rect::new(0, 0, cols, rows);
    let mut terminal = Terminal::new(TestBackend::new(cols, rows)).expect("a test backend");
    terminal
        .draw(|f| f.render_widget(&app, f.area()))
        .expect("draw");
    terminal
}

fn text(buf: &Buffer) -> String {
    let mut out = String::new();
    for y in 0..buf.area.height {
        for x in 0..buf.area.width {
            out.push_str(buf[(x, y)].symbol());
        }
        out.push('\n');
    }
    out
}

/// Drives the app as the event loop does: the screen as drawn handed in, key presses through
/// the key map, then the flight and the preview.
fn press(app: &mut App, keys: &[KeyCode]) {
    app.hand_in_drawn();
    for code in keys {
        let key = KeyEvent::new(*code, KeyModifiers::NONE);
        if let Some(m) = message_for(key, KeyContext::of(app)) {
            app.update(m);
        }
    }
    app.settle();
    app.compute_preview();
}

/// One snapshot per size.
fn snapshots(name: &str, app: &App) {
    for (w, h) in SIZES {
        insta::assert_snapshot!(format!("{name}_{w}x{h}"), draw(app, w, h).backend());
    }
}

#[test]
fn main_screen() {
    snapshots("main", &App::sample());
}

#[test]
fn help() {
    let mut app = App::sample();
    press(&mut app, &[KeyCode::Char('?')]);
    assert!(app.help());
    snapshots("help", &app);
}

#[test]
fn tuning_tab() {
    let mut app = App::sample();
    // Tab to tuning, down to dihedral, one step up.
    press(&mut app, &[KeyCode::Tab, KeyCode::Down, KeyCode::Right]);
    assert_eq!(app.tuning.arms[0].dihedral_deg, 0.5);
    snapshots("tuning", &app);
}

/// Issue 18 §7: the arm chooser's last place tunes all arms at once: each row shows the arms'
/// mean change and a step adds one offset to every arm (the lift arm two twist steps up, then
/// all arms one: lift +1.5°, dingle +0.5°); the plan picks out every arm, and the best step
/// looks over the tuning values with the throw held.
#[test]
fn tuning_all_arms_at_once() {
    let mut app = App::sample();
    press(
        &mut app,
        &[
            KeyCode::Tab,
            KeyCode::Right,
            KeyCode::Right,
            KeyCode::Char(']'),
            KeyCode::Char(']'),
            KeyCode::Right,
        ],
    );
    assert!(app.all_arms());
    assert_eq!(app.tuning.arms[0].twist_deg, 1.5);
    assert_eq!(app.tuning.arms[1].twist_deg, 0.5);
    for (w, h) in [(80, 24), (100, 30)] {
        let t = draw(&app, w, h);
        let s = text(t.backend().buffer());
        let panel = boomsim::tui::view::layout::ScreenLayout::new(
            &app,
            ratatui::layout::Rect::new(0, 0, w, h),
        )
        .panel_inner();
        let panel = region(
            t.backend().buffer(),
            panel.left(),
            panel.right(),
            panel.top(),
            panel.bottom(),
        );
        assert!(panel.contains("◀ all arms ▶ each of 2"), "{w}x{h}:\n{s}");
        assert!(
            panel.contains("tuned: lift twist +1.5°; dingle twist +0.5°"),
            "{w}x{h}:\n{s}"
        );
        let best = s
            .lines()
            .find(|l| l.contains("best step"))
            .unwrap_or_else(|| panic!("{w}x{h}: no best step\n{s}"));
        for throw_slider in ["spin", "speed", "layover", "aim", "wind"] {
            assert!(!best.contains(throw_slider), "{w}x{h}: {best}");
        }
        assert!(s.contains("╭ Plan "), "{w}x{h}: no plan\n{s}");
        insta::assert_snapshot!(format!("tuning_all_arms_{w}x{h}"), t.backend());
    }
}

/// Issue 19 §4: a plan-form design (`designs/classic2d-plan.toml`) shows its length, chord and
/// elbow as sliders on the Tuning tab, and its plan is drawn there (Braille, or ASCII), cut
/// again as they move: the elbow five degrees wider.
#[test]
fn tuning_a_plan_form_design() {
    use boomsim::scenario::Scenario;
    use boomsim::sim::{Preset, SimConfig};
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/designs/classic2d-plan.toml");
    let design = boomsim::files::load_design(path).expect("loads");
    let throw = design.throw.expect("a sample throw");
    let mut app = App::new(
        Scenario {
            design,
            design_source: "classic2d-plan.toml".to_string(),
            throw,
            config: SimConfig::preset(Preset::Coarse),
        },
        false,
    );
    let plan_before = {
        let mut a = app.clone();
        press(&mut a, &[KeyCode::Char('2')]);
        text(draw(&a, 100, 30).backend().buffer())
    };
    // The Tuning tab, down from the twist to the elbow, one big step up.
    press(
        &mut app,
        &[
            KeyCode::Char('2'),
            KeyCode::Down,
            KeyCode::Down,
            KeyCode::Down,
            KeyCode::Down,
            KeyCode::Down,
            KeyCode::Down,
            KeyCode::PageUp,
        ],
    );
    assert!(app.status.starts_with("elbow 123.0 °: "), "{}", app.status);
    for (w, h) in [(80, 24), (100, 30)] {
        let t = draw(&app, w, h);
        let s = text(t.backend().buffer());
        for row in [
            "│ length 19.35 cm 0",
            "│ chord 5.00 cm 0",
            "│▶ elbow 123.0 ° 40",
        ] {
            assert!(
                s.lines().any(|l| flat(l).starts_with(row)),
                "{w}x{h}: no {row:?}\n{s}"
            );
        }
        assert!(s.contains("╭ Plan "), "{w}x{h}:\n{s}");
        insta::assert_snapshot!(format!("tuning_plan_form_{w}x{h}"), t.backend());
    }
    // The plan follows the elbow.
    let after = text(draw(&app, 100, 30).backend().buffer());
    let plan = |s: &str| -> Vec<String> {
        s.lines()
            .skip_while(|l| !l.contains("╭ Plan "))
            .map(|l| l.chars().skip(46).collect())
            .collect()
    };
    assert_ne!(plan(&plan_before), plan(&after), "the plan did not change");
    let mut ascii = app.clone();
    ascii.ascii = true;
    let t = draw(&ascii, 80, 24);
    assert!(text(t.backend().buffer()).is_ascii());
    insta::assert_snapshot!("tuning_plan_form_ascii_80x24", t.backend());
}

#[test]
fn one_step_preview_of_layover() {
    let mut app = App::sample();
    press(&mut app, &[KeyCode::Down, KeyCode::Down]);
    assert!(app.preview().is_some());
    snapshots("preview_layover", &app);
}

#[test]
fn an_undo() {
    let mut app = App::sample();
    press(&mut app, &[KeyCode::Down, KeyCode::Down, KeyCode::PageUp]);
    press(&mut app, &[KeyCode::Char('u')]);
    assert_eq!(app.throw, app.start_throw);
    assert!(
        app.status.starts_with("undid layover 45 °"),
        "{}",
        app.status
    );
    snapshots("undo", &app);
}

#[test]
fn typed_value_prompt() {
    let mut app = App::sample();
    press(
        &mut app,
        &[KeyCode::Enter, KeyCode::Char('5'), KeyCode::Char('5')],
    );
    press(&mut app, &[KeyCode::Enter]);
    assert!(matches!(&app.overlay, Overlay::Prompt(p) if p.error.is_some()));
    snapshots("prompt", &app);
}

#[test]
fn found_throw_preview() {
    let mut app = App::sample();
    app.update(Message::Find);
    while let Some(job) = app.next_job() {
        let r = job.run();
        app.accept(r);
    }
    assert!(matches!(app.overlay, Overlay::Found(_)), "{}", app.status);
    // The timing differs from run to run: the snapshot shows it as 0 ms.
    if let Overlay::Found(f) = &mut app.overlay {
        f.solution.elapsed = std::time::Duration::ZERO;
    }
    app.status = "found: Enter takes it, Esc discards it".to_string();
    snapshots("found", &app);
}

#[test]
fn quit_question() {
    let mut app = App::sample();
    press(
        &mut app,
        &[KeyCode::Tab, KeyCode::Right, KeyCode::Char('q')],
    );
    assert_eq!(app.overlay, Overlay::Confirm(Question::Quit));
    snapshots("quit_question", &app);
}

#[test]
fn ascii_mode() {
    let mut app = App::sample();
    app.update(Message::ToggleAscii);
    snapshots("ascii", &app);
    for (w, h) in SIZES.into_iter().chain([(60, 20)]) {
        for overlay in [
            Overlay::None,
            Overlay::Help,
            Overlay::Confirm(Question::Quit),
        ] {
            app.overlay = overlay;
            let s = text(draw(&app, w, h).backend().buffer());
            let bad: String = s.chars().filter(|c| !c.is_ascii()).collect();
            assert!(bad.is_empty(), "{w}x{h} non-ASCII: {bad:?}\n{s}");
        }
    }
}

#[test]
fn no_color_marks_the_active_tab_without_colour() {
    let mut app = App::sample();
    app.colour = false;
    snapshots("no_color", &app);
    let t = draw(&app, 80, 24);
    let buf = t.backend().buffer();
    for y in 0..24 {
        for x in 0..80 {
            let c = &buf[(x, y)];
            assert_eq!(
                (c.fg, c.bg),
                (Color::Reset, Color::Reset),
                "colour at {x},{y}"
            );
        }
    }
    let top = text(buf).lines().nth(1).unwrap().to_string();
    assert!(
        top.contains("[Throw]") && !top.contains("[Tuning]"),
        "{top}"
    );
    // And reversed, for good measure.
    let x = top.find("[Throw]").unwrap() as u16;
    assert!(buf[(x, 1)].modifier.contains(Modifier::REVERSED));
}

#[test]
fn a_throw_that_cannot_be_flown_shows_why_whole() {
    // A time step far too large for a fast, fast-spinning throw: the flight diverges. The UI
    // shows the simulator's message, whole, instead of a flight, and never panics.
    let mut app = App::sample();
    app.config.dt_s = 0.09;
    app.throw.spin_hz = 40.0;
    app.throw.speed_m_s = 35.0;
    app.update(Message::ToggleAscii);
    app.update(Message::ToggleAscii);
    app.update(Message::TogglePreset);
    app.update(Message::Undo);
    app.settle();
    let Err(why) = app.outcome().map(|_| ()) else {
        panic!("the throw flew");
    };
    let why = why.to_string();
    assert!(why.contains("diverged"), "{why}");
    for (w, h) in SIZES {
        let s = text(draw(&app, w, h).backend().buffer());
        let right = flat(
            &region(
                draw(&app, w, h).backend().buffer(),
                match w {
                    80 => 44,
                    100 => 47,
                    _ => 51,
                },
                w,
                1,
                h - 1,
            )
            .replace('│', " "),
        );
        assert!(
            right.contains(&flat(&why)),
            "{w}x{h}: the message is cut off:\n{s}"
        );
        assert!(s.contains("cannot be flown"), "{s}");
    }
}

#[test]
fn too_small_asks_for_a_larger_window() {
    insta::assert_snapshot!(draw(&App::sample(), 60, 16).backend());
}

/// Every colour on screen against the background it is drawn on, in xterm's palette: at least
/// 3:1 (WCAG's figure for large text and graphics).
fn assert_readable(app: &App, light: bool, what: &str) {
    let background = if light { (255, 255, 255) } else { (0, 0, 0) };
    for (w, h) in SIZES {
        let t = draw(app, w, h);
        let buf = t.backend().buffer();
        for y in 0..h {
            for x in 0..w {
                let c = &buf[(x, y)];
                if c.symbol().trim().is_empty() {
                    continue;
                }
                let fg = ansi_of(c.fg).unwrap_or(Ansi16::Default);
                let bg = match ansi_of(c.bg) {
                    Some(Ansi16::Default) | None => background,
                    Some(a) => xterm_rgb(a, light),
                };
                if c.symbol() == "▀" {
                    // A map's half-blocks: two cells, each against the terminal's background
                    // (whatever the bucket beside it).
                    for (half, colour) in [("top", c.fg), ("bottom", c.bg)] {
                        let Some(a) = ansi_of(colour).filter(|a| *a != Ansi16::Default) else {
                            continue;
                        };
                        let ratio = contrast_ratio(xterm_rgb(a, light), background);
                        assert!(
                            ratio >= 3.0,
                            "{what} {w}x{h}: map cell ({half}) {colour:?} at {x},{y} has \
                             contrast {ratio:.2} on the background"
                        );
                    }
                    continue;
                }
                let ratio = contrast_ratio(xterm_rgb(fg, light), bg);
                assert!(
                    ratio >= 3.0,
                    "{what} {w}x{h}: {:?} on {:?} at {x},{y} ({:?}) has contrast {ratio:.2}",
                    c.fg,
                    c.bg,
                    c.symbol()
                );
            }
        }
    }
}

#[test]
fn colours_read_on_dark_and_light_backgrounds() {
    for light in [false, true] {
        let mut app = App::sample();
        app.light = light;
        assert_readable(&app, light, "main");
        press(&mut app, &[KeyCode::Tab, KeyCode::Right]);
        assert_readable(&app, light, "tuning");
        press(&mut app, &[KeyCode::Char('?')]);
        assert_readable(&app, light, "help");
        app.overlay = Overlay::Confirm(Question::Quit);
        assert_readable(&app, light, "question");
        app.overlay = Overlay::None;
        app.update(Message::Saved(Err("cannot write".into())));
        assert_readable(&app, light, "error");
        // The Map tab: every bucket it shows, the outline, the throw's mark and the legend.
        let mut map = map_app(80, 24, false, &[]);
        map.light = light;
        map.settle_map();
        assert_readable(&map, light, "map");
        let shown = map_colours(&map, light);
        for c in [
            theme::MAP_CAUGHT_2,
            theme::MAP_CAUGHT_5,
            theme::MAP_FAR,
            theme::CAUGHT_OUTLINE,
        ] {
            let a = if light { c.ansi_light } else { c.ansi };
            assert!(shown.contains(&a), "{a:?} not on the map: {shown:?}");
        }
    }
}

/// The colours the map's half-blocks are drawn in, at 80×24.
fn map_colours(app: &App, light: bool) -> Vec<Ansi16> {
    let _ = light;
    let t = draw(app, 80, 24);
    let mut out: Vec<Ansi16> = Vec::new();
    for c in &t.backend().buffer().content {
        if c.symbol() == "▀" {
            for a in [c.fg, c.bg].into_iter().filter_map(ansi_of) {
                if !out.contains(&a) {
                    out.push(a);
                }
            }
        }
    }
    out
}

/// The screen's text with every run of whitespace made one space, so that wrapped text reads
/// as one line again.
fn flat(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The text of a rectangle of the screen, rows joined.
fn region(buf: &Buffer, x0: u16, x1: u16, y0: u16, y1: u16) -> String {
    let mut out = String::new();
    for y in y0..y1 {
        for x in x0..x1 {
            out.push_str(buf[(x, y)].symbol());
        }
        out.push(' ');
    }
    flat(&out)
}

#[test]
fn nothing_is_cut_off_at_80x24() {
    use boomsim::design::TuningParam;
    use boomsim::sim::ThrowParam;
    use boomsim::tui::sliders::throw_hint;
    let mut app = App::sample();
    // Every throw slider: its hint and its one-step line, whole.
    for (i, p) in ThrowParam::ALL.iter().enumerate() {
        app.throw_tab.row = i;
        app.compute_preview();
        let t = draw(&app, 80, 24);
        let left = region(t.backend().buffer(), 0, 43, 1, 23);
        assert!(left.contains(throw_hint(*p)), "{p:?}: {left}");
        assert!(
            left.contains("one step") && !left.contains("working"),
            "{p:?} one step: {left}"
        );
    }
    // Every tuning slider.
    press(&mut app, &[KeyCode::Tab]);
    for (i, p) in TuningParam::ALL.iter().enumerate() {
        app.tuning_tab.row = i + 1;
        app.compute_preview();
        let t = draw(&app, 80, 24);
        let left = region(t.backend().buffer(), 0, 43, 1, 23);
        assert!(left.contains(p.hint()), "{p:?}: {left}");
        assert!(
            left.contains("one step") && !left.contains("working"),
            "{p:?} one step: {left}"
        );
        assert!(
            left.contains("change own→tuned") || left.contains("change own→ tuned"),
            "{left}"
        );
    }
    // The flight box, whole, including a catch that did not happen.
    for throw in [app.start_throw, {
        let mut t = app.start_throw;
        t.speed_m_s = 30.0;
        t
    }] {
        let mut a = App::sample();
        a.throw = throw;
        a.update(Message::Adjust {
            steps: 0,
            coarse: false,
        });
        a.update(Message::ToggleAscii);
        a.update(Message::ToggleAscii);
        let mut fresh = a.clone();
        fresh.throw = throw;
        fresh.update(Message::SelectNext);
        fresh.update(Message::SelectPrevious);
        fresh.update(Message::OpenPrompt);
        for c in format!("{}", throw.spin_hz).chars() {
            fresh.update(Message::PromptChar(c));
        }
        fresh.update(Message::Close);
        let s = text(draw(&fresh, 80, 24).backend().buffer());
        for label in FLIGHT_BOX_LABELS {
            assert!(s.contains(label), "{label}\n{s}");
        }
    }
    // Every status message the UI writes, whole: after each key, and the longest save.
    let keys = [
        KeyCode::Right,
        KeyCode::Tab,
        KeyCode::Char(']'),
        KeyCode::Char('p'),
        KeyCode::Char('r'),
        KeyCode::Char('u'),
        KeyCode::Char('a'),
        KeyCode::Char('a'),
        KeyCode::Char('z'),
        KeyCode::Char('z'),
        KeyCode::Esc,
        KeyCode::Char('x'),
    ];
    let mut app = App::sample();
    for k in keys {
        press(&mut app, &[k]);
        let status = app.status.clone();
        let s = text(draw(&app, 80, 24).backend().buffer());
        assert!(
            flat(&s).contains(&flat(&status)),
            "status {status:?} cut off:\n{s}"
        );
    }
    let mut app = App::sample();
    press(
        &mut app,
        &[KeyCode::Tab, KeyCode::Right, KeyCode::Char('p')],
    );
    app.update(Message::Saved(Ok(SavedFiles {
        throw: "classic2d-throw-12.toml".into(),
        design: Some("classic2d-tuned-12.toml".into()),
    })));
    let s = text(draw(&app, 80, 24).backend().buffer());
    let command =
        "boomsim --design classic2d-tuned-12.toml --throw classic2d-throw-12.toml --preset fine";
    assert!(
        flat(&s).contains(command),
        "the save command is cut off:\n{s}"
    );
    let s = flat(&s);
    for label in ["comes back", "landing"] {
        assert!(s.contains(label), "{label} lost under a long status:\n{s}");
    }
    // The plots' titles keep their last words, in both modes and at every size.
    for ascii in [false, true] {
        let mut a = App::sample();
        a.ascii = ascii;
        for (w, h) in SIZES {
            let s = text(draw(&a, w, h).backend().buffer());
            let unit = if ascii { "deg" } else { "°" };
            // Where curves are letters their names come first (words, never `u=up`): the turn
            // gives way where both do not fit (ASCII, two plots side by side).
            assert!(
                s.contains(&format!("turned 569{unit}")) || ascii && s.contains(" i inc"),
                "{w}x{h}:\n{s}"
            );
            assert!(s.contains("m/s") && s.contains("8.7 s"), "{w}x{h}:\n{s}");
            if h >= 28 {
                assert!(s.contains("catch 0.5"), "{w}x{h}:\n{s}");
            }
        }
    }
    // The help: every key and its words.
    app.overlay = Overlay::Help;
    let s = text(draw(&app, 80, 24).backend().buffer());
    for (keys, what) in boomsim::tui::keys::KEY_HELP {
        assert!(s.contains(keys) && s.contains(what), "{keys} {what}\n{s}");
    }
    assert!(
        flat(&s).contains("the retreating arm meets the air backwards"),
        "{s}"
    );
}

/// The app on the Map tab at `cols`×`rows`, its axes chosen with `keys` (`x`, `Y`, …), its
/// refined map and the flight box's share computed.
fn map_app(cols: u16, rows: u16, ascii: bool, keys: &[char]) -> App {
    let mut app = App::sample();
    app.screen = ratatui::layout::Rect::new(0, 0, cols, rows);
    app.ascii = ascii;
    press(&mut app, &[KeyCode::Tab, KeyCode::Tab]);
    let codes: Vec<KeyCode> = keys.iter().map(|c| KeyCode::Char(*c)).collect();
    press(&mut app, &codes);
    app.settle_map();
    app.compute_preview();
    app
}

/// The rows of the screen that hold map cells (half-blocks, or the cell characters between the
/// box's borders under the "y ↑" line and above the x axis's ticks, over the "x →" line).
fn map_rows(s: &str) -> (usize, usize) {
    let lines: Vec<&str> = s.lines().collect();
    let top = lines
        .iter()
        .position(|l| l.contains("y ↑") || l.contains("y ^"))
        .expect("the y axis line");
    let bottom = lines
        .iter()
        .position(|l| l.contains("x →") || l.contains("x ->"))
        .expect("the x axis line");
    (top, bottom - top - 2)
}

/// The Map tab over two different pairs of axes, at 80×24 and 100×30, in Unicode and ASCII:
/// every row of the refined map on screen (one screen cell a cell), the throw marked, the
/// outline of the cells caught within 2 m drawn, the axes named, the legend and the axis keys
/// whole.
#[test]
fn map_tab() {
    use boomsim::tui::view::map::grid_room;
    // (name, keys choosing the axes, the axis lines' words)
    let pairs: [(&str, &[char], [&str; 2]); 2] = [
        ("layover_wind", &[], ["layover", "angle to wind"]),
        ("aim_speed", &['x', 'Y', 'Y', 'Y'], ["aim", "speed"]),
    ];
    for (name, keys, words) in pairs {
        for ascii in [false, true] {
            for (w, h) in [(80, 24), (100, 30)] {
                let app = map_app(w, h, ascii, keys);
                let map = app.map().expect("the map of the throw");
                assert!(map.refined(), "{name} {w}x{h}");
                let (nx, ny) = (map.axes[0].count, map.axes[1].count);
                assert_eq!(
                    Some((nx, ny)),
                    grid_room(&app, app.screen),
                    "{name} {w}x{h}"
                );
                let t = draw(&app, w, h);
                let s = text(t.backend().buffer());
                let (_, drawn) = map_rows(&s);
                let want = if ascii { ny } else { ny.div_ceil(2) };
                assert_eq!(drawn, want, "{name} {w}x{h}: every map row on screen\n{s}");
                let (marker, outline, le) = if ascii {
                    ("@", "O", "<=")
                } else {
                    ("●", "outline", "≤")
                };
                for want in [
                    "Catch map",
                    marker,
                    words[0],
                    words[1],
                    &format!("outline {le}2m"),
                    "failed",
                    "x/X y/Y: axes",
                    "% caught within 5 m",
                ] {
                    assert!(s.contains(want), "{name} {w}x{h}: no {want:?}\n{s}");
                }
                assert!(s.contains(outline), "{name} {w}x{h}: no outline\n{s}");
                assert!(!s.contains("computing") && !s.contains("refining"), "{s}");
                if ascii {
                    let bad: String = s.chars().filter(|c| !c.is_ascii()).collect();
                    assert!(bad.is_empty(), "non-ASCII: {bad:?}\n{s}");
                }
                let mode = if ascii { "_ascii" } else { "" };
                insta::assert_snapshot!(format!("map_{name}{mode}_{w}x{h}"), t.backend());
            }
        }
    }
}

/// The outline is drawn in the outline colour (on a coloured screen) and as `O` without colour:
/// never by colour alone.
#[test]
fn the_map_outline_is_drawn_with_and_without_colour() {
    use boomsim::theme::CAUGHT_OUTLINE;
    use boomsim::tui::view::style::ansi;
    let mut app = map_app(80, 24, false, &[]);
    let t = draw(&app, 80, 24);
    let buf = t.backend().buffer();
    let outline = ansi(CAUGHT_OUTLINE.ansi);
    let cells = buf
        .content
        .iter()
        .filter(|c| c.symbol() == "▀" && (c.fg == outline || c.bg == outline))
        .count();
    assert!(cells > 0, "no outline half-cell\n{}", text(buf));
    app.colour = false;
    app.settle_map();
    let s = text(draw(&app, 80, 24).backend().buffer());
    let (top, rows) = map_rows(&s);
    let grid: String = s.lines().skip(top + 1).take(rows).collect();
    assert!(grid.contains('O') && grid.contains('#'), "{s}");
}

/// The flight box says "P% within 5 m of 1000 throws" (naming what it counts) with the share
/// `batch::forgiveness` gives for the throw on screen (same spread, seed and count), and dots
/// while it is computed.
#[test]
fn the_flight_box_shows_the_share_of_returning_throws() {
    use boomsim::sim::Simulator;
    use boomsim::study::batch::{Control, forgiveness};
    use boomsim::tui::app::forgiveness_spec;
    let mut app = App::sample();
    let s = text(draw(&app, 80, 24).backend().buffer());
    assert!(s.contains("…% caught within 5 m"), "computing:\n{s}");
    app.settle_forgiveness();
    let sim = Simulator::new(app.boomerang(), &app.config).unwrap();
    let stats = forgiveness(&sim, &app.throw, &forgiveness_spec(), &Control::default()).unwrap();
    let want = format!("{:.0}% caught within 5 m", stats.comes_back.percent());
    for (w, h) in SIZES {
        let t = draw(&app, w, h);
        let s = text(t.backend().buffer());
        assert!(s.contains(&want), "{w}x{h}: no {want:?}\n{s}");
        for label in FLIGHT_BOX_LABELS {
            assert!(s.contains(label), "{w}x{h}: {label} lost\n{s}");
        }
        if w == 80 {
            insta::assert_snapshot!("share_80x24", t.backend());
        }
    }
    // Moved on: the old share is not shown as the new throw's.
    press(&mut app, &[KeyCode::Right]);
    let s = text(draw(&app, 80, 24).backend().buffer());
    assert!(
        s.contains("…% caught within 5 m") && !s.contains(&want),
        "{s}"
    );
}

#[test]
fn the_arm_wake_on_is_named_in_the_header() {
    let mut app = App::sample();
    press(&mut app, &[KeyCode::Char('i')]);
    assert!(!app.config.inflow.is_none());
    for (w, h) in SIZES {
        let screen = text(draw(&app, w, h).backend().buffer());
        let header = screen.lines().next().unwrap_or_default();
        assert!(header.contains("· inflow momentum"), "{w}x{h}: {header}");
    }
    snapshots("inflow", &app);
}

#[test]
fn a_chosen_event_is_scored_in_the_flight_box() {
    let mut app = App::sample();
    press(&mut app, &[KeyCode::Char('e'), KeyCode::Char('e')]);
    let score = app.event_score().expect("Aussie Round chosen");
    for (w, h) in SIZES {
        let screen = text(draw(&app, w, h).backend().buffer());
        let row = format!("Aussie      {}", boomsim::present::score_words(&score));
        assert!(screen.contains(&row), "{w}x{h}: {row}\n{screen}");
        // Every row through the catch, at every size (at 80×24 the box gives up its border
        // for them).
        for label in FLIGHT_BOX_LABELS {
            assert!(screen.contains(label), "{w}x{h}: {label} is gone\n{screen}");
        }
    }
    snapshots("event_aussie", &app);
}

/// The UI on a built-in design's own throw (with the wind changed by `wind_m_s`, if given), on
/// the default preset, its flight and preview computed.
fn on_design(name: &str, wind_m_s: Option<f64>) -> App {
    use boomsim::design::Design;
    use boomsim::scenario::Scenario;
    use boomsim::sim::{Preset, SimConfig};
    let design = Design::builtin(name).expect("a built-in design");
    let mut throw = design.throw.expect("a sample throw");
    if let Some(w) = wind_m_s {
        throw.wind_m_s = w;
    }
    let mut app = App::new(
        Scenario {
            design,
            design_source: name.to_string(),
            throw,
            config: SimConfig::preset(Preset::Coarse),
        },
        false,
    );
    app.compute_preview();
    app
}

/// The field plot's inside as text.
fn field_text(app: &App, cols: u16, rows: u16) -> String {
    use boomsim::tui::view::layout::ScreenLayout;
    let t = draw(app, cols, rows);
    let buf = t.backend().buffer();
    let canvas = ScreenLayout::new(app, ratatui::layout::Rect::new(0, 0, cols, rows)).field_canvas;
    let mut out = String::new();
    for y in canvas.top()..canvas.bottom() {
        for x in canvas.left()..canvas.right() {
            out.push_str(buf[(x, y)].symbol());
        }
        out.push('\n');
    }
    out
}

/// Issue 18 §1: the thrower is drawn over the path and every label, for the default throw of
/// each design (and the windy throw the issue names), in colour, without colour and in ASCII, at
/// 80×24 and 100×30 — the ● used to be covered by the path or a ring label.
#[test]
fn the_thrower_is_drawn_over_the_field_for_every_design() {
    let mut cases: Vec<(String, App)> = boomsim::design::builtin::NAMES
        .iter()
        .map(|n| (n.to_string(), on_design(n, None)))
        .collect();
    cases.push((
        "classic2d wind 3.5".to_string(),
        on_design("classic2d", Some(3.5)),
    ));
    for (name, app) in cases {
        for (colour, ascii) in [(true, false), (false, false), (false, true)] {
            let mut a = app.clone();
            a.colour = colour;
            a.ascii = ascii;
            let thrower = if ascii { "@" } else { "●" };
            for (w, h) in [(80, 24), (100, 30)] {
                let field = field_text(&a, w, h);
                assert!(
                    field.contains(thrower),
                    "{name} {w}x{h} colour {colour} ascii {ascii}: no {thrower}\n{field}"
                );
                // Few ring labels, outward: never the 2…8 m rings' crowd near the centre.
                for crowd in [" 4 ", " 6 ", " 8 "] {
                    assert!(!field.contains(crowd), "{name} {w}x{h}: {crowd:?}\n{field}");
                }
            }
        }
    }
    let tri3 = on_design("tri3", None);
    insta::assert_snapshot!("thrower_tri3_100x30", draw(&tri3, 100, 30).backend());
    let windy = on_design("classic2d", Some(3.5));
    insta::assert_snapshot!("thrower_wind_80x24", draw(&windy, 80, 24).backend());
    let mut plain = windy.clone();
    plain.ascii = true;
    insta::assert_snapshot!("thrower_wind_ascii_80x24", draw(&plain, 80, 24).backend());
}

/// Issue 18 §2: the best step only ever names what a thrower controls, never the wind or the
/// release height (nor the incidence), whatever the design and the wind.
#[test]
fn the_best_step_never_names_wind_or_release_height() {
    for name in boomsim::design::builtin::NAMES {
        for wind in [None, Some(0.0), Some(3.5), Some(6.0)] {
            let app = on_design(name, wind);
            for (w, h) in [(80, 24), (100, 30)] {
                let s = text(draw(&app, w, h).backend().buffer());
                let line = s
                    .lines()
                    .find(|l| l.contains("best step"))
                    .unwrap_or_else(|| panic!("{name} {wind:?} {w}x{h}: no best step\n{s}"));
                for never in ["← wind", "→ wind", "release", "height", "incidence"] {
                    assert!(!line.contains(never), "{name} {wind:?} {w}x{h}: {line}");
                }
            }
        }
    }
    let windy = on_design("classic2d", Some(3.5));
    insta::assert_snapshot!("best_step_wind_100x30", draw(&windy, 100, 30).backend());
}

/// Issue 18 §3: the header's hint bar stays after changes (it used to be the status line's
/// welcome, gone at the first key) and names the keys of the tab shown.
#[test]
fn the_hint_bar_stays_after_changes_and_follows_the_tab() {
    let mut app = App::sample();
    press(
        &mut app,
        &[
            KeyCode::Right,
            KeyCode::Down,
            KeyCode::Right,
            KeyCode::Char('u'),
        ],
    );
    for (w, h) in [(80, 24), (100, 30)] {
        let s = text(draw(&app, w, h).backend().buffer());
        let header = s.lines().next().unwrap();
        assert!(
            header.contains("f find") && header.ends_with("? help · q quit "),
            "{w}x{h}: {header}"
        );
    }
    insta::assert_snapshot!("hint_bar_after_changes_80x24", draw(&app, 80, 24).backend());
    // The Tuning tab's search first (issue 18 §7), as the Throw tab's.
    press(&mut app, &[KeyCode::Char('2')]);
    let s = text(draw(&app, 100, 30).backend().buffer());
    assert!(s.lines().next().unwrap().contains("f find a tuning"), "{s}");
    press(&mut app, &[KeyCode::Char('3')]);
    let s = text(draw(&app, 100, 30).backend().buffer());
    assert!(s.lines().next().unwrap().contains("x/y axes"), "{s}");
    press(&mut app, &[KeyCode::BackTab]);
    let s = text(draw(&app, 100, 30).backend().buffer());
    assert!(
        s.lines().next().unwrap().contains("f find a tuning"),
        "Shift-Tab goes back:\n{s}"
    );
}

/// Issue 18 §8: ωR/Vc stays in the flight box and is flagged below 1 (tri3 at 15 Hz: 0.73),
/// where the retreating tip meets still air and then reverse flow.
#[test]
fn a_tip_speed_ratio_below_one_is_flagged() {
    let mut app = on_design("tri3", None);
    let s = text(draw(&app, 100, 30).backend().buffer());
    assert!(
        flat(&s).contains("at release") && !flat(&s).contains("below 1"),
        "{s}"
    );
    app.update(Message::OpenPrompt);
    for c in "15".chars() {
        app.update(Message::PromptChar(c));
    }
    app.update(Message::PromptSubmit);
    app.settle();
    app.compute_preview();
    assert_eq!(app.throw.spin_hz, 15.0);
    assert!(app.flight().unwrap().summary.tip_speed_ratio < 1.0);
    for (w, h) in [(80, 24), (100, 30)] {
        let t = draw(&app, w, h);
        let s = flat(&text(t.backend().buffer()));
        assert!(
            s.contains("ωR/Vc 0.73: more spin, less speed"),
            "{w}x{h}:\n{s}"
        );
        insta::assert_snapshot!(format!("tip_speed_ratio_below_one_{w}x{h}"), t.backend());
    }
}

/// Issue 18 §4: the found throw's values sit on the sliders' steps, so that the screen, a value
/// typed from it and the saved file fly the same throw.
#[test]
fn found_values_are_on_the_sliders_steps() {
    for name in boomsim::design::builtin::NAMES {
        let mut app = on_design(name, Some(3.5));
        app.update(Message::Find);
        app.settle();
        while app.searching() {
            match app.next_job() {
                Some(job) => {
                    let r = job.run();
                    app.accept(r);
                }
                None => break,
            }
        }
        let Overlay::Found(found) = &app.overlay else {
            continue;
        };
        for p in &found.free {
            let spec = app.throw_spec(*p);
            let v = p.get(&found.solution.throw);
            let shown: f64 = spec.format(v).parse().unwrap();
            assert_eq!(v, shown, "{name} {p:?}: {v} is shown as {shown}");
        }
        let flown = found.flight.as_ref().expect("the found path");
        assert_eq!(flown.summary, found.solution.summary, "{name}");
    }
}

/// Snapshots at 80×24 and 100×30.
fn snapshots_small(name: &str, app: &App) {
    for (w, h) in [(80, 24), (100, 30)] {
        insta::assert_snapshot!(format!("{name}_{w}x{h}"), draw(app, w, h).backend());
    }
}

/// Issue 18 §5: a click on a map cell takes that throw (through the event loop's message
/// path: the screen's layout and the map find the cell, the model takes it), undoably; the
/// map's axes have ticks (values at the first, middle and last cell), the same over the coarse
/// map as over the refined one; the Map tab's "one cell" lines say what the arrows do there.
#[test]
fn a_map_cell_click_takes_its_throw_and_the_axes_have_ticks() {
    use boomsim::tui::app::Target;
    use boomsim::tui::view::layout::ScreenLayout;
    use boomsim::tui::view::target_at;
    for ascii in [false, true] {
        for (w, h) in [(80, 24), (100, 30)] {
            let mut app = map_app(w, h, ascii, &[]);
            let map = app.map().expect("the refined map").clone();
            let s = text(draw(&app, w, h).backend().buffer());
            // The ticks: the y axis's ends and middle in the gutter, the x axis's under the map.
            let y = &map.key.axes[1];
            let x = &map.key.axes[0];
            let spec_y = app.axis_spec(y.param);
            let spec_x = app.axis_spec(x.param);
            let tick = if ascii { "|" } else { "┤" };
            for v in [y.low, y.high] {
                let want = format!("{}{tick}", spec_y.format(v));
                assert!(s.contains(&want), "{w}x{h}: no y tick {want:?}\n{s}");
            }
            let ticks_row = s
                .lines()
                .find(|l| {
                    l.contains(&format!(" {} ", spec_x.format(x.low)))
                        && l.contains(&format!(" {}", spec_x.format(x.high)))
                })
                .unwrap_or_else(|| panic!("{w}x{h}: no x ticks\n{s}"));
            assert!(
                ticks_row.contains(&spec_x.format(x.value((x.count - 1) / 2))),
                "{ticks_row}"
            );
            // The one-cell lines: the axes and their cells' sizes, and the neighbours' returns.
            assert!(
                flat(&s).contains(&format!("layover {} ", spec_x.format(x.step())))
                    && flat(&s).contains(&format!("to wind {} ", spec_y.format(y.step())))
                    && (ascii || flat(&s).contains("one cell layover")),
                "{w}x{h}: {s}"
            );
            // The coarse map, while the refined one is computed, has the same axes and ticks:
            // another spin (not an axis) asks for a new map, coarse first.
            let mut coarse = app.clone();
            coarse.update(Message::ShowPanel(boomsim::tui::Panel::Throw));
            coarse.update(Message::Adjust {
                steps: 1,
                coarse: false,
            });
            coarse.update(Message::ShowPanel(boomsim::tui::Panel::Map));
            coarse.settle();
            while let Some(job) = coarse.next_job() {
                let is_map = matches!(job.kind, boomsim::tui::app::JobKind::Map { .. });
                let r = job.run();
                coarse.accept(r);
                if is_map {
                    break;
                }
            }
            assert!(
                coarse.map().is_some_and(|m| !m.refined()),
                "{w}x{h}: the coarse map"
            );
            let axes_text = |a: &App| {
                use boomsim::tui::view::map::Y_GUTTER;
                let field = ScreenLayout::new(a, a.screen).field;
                let t = draw(a, w, h);
                let buf = t.backend().buffer();
                let s = text(buf);
                let ax = s
                    .lines()
                    .position(|l| l.contains("x →") || l.contains("x ->"))
                    .expect("the x axis line") as u16;
                let inside = |y0, y1| region(buf, field.x + 1, field.right() - 1, y0, y1);
                [
                    region(
                        buf,
                        field.x + 1,
                        field.x + 1 + Y_GUTTER,
                        field.y + 2,
                        ax - 1,
                    ),
                    inside(field.y + 1, field.y + 2),
                    inside(ax - 1, ax + 1),
                ]
            };
            let while_coarse = axes_text(&coarse);
            coarse.settle_map();
            assert!(coarse.map().is_some_and(|m| m.refined()));
            assert_eq!(while_coarse, axes_text(&coarse), "{w}x{h}");
            // A click on the map's top-left cell: the lowest layover, the highest angle to the
            // wind, undoable.
            let layout = ScreenLayout::new(&app, app.screen);
            let corner = (layout.field.y..layout.field.bottom())
                .flat_map(|r| (layout.field.x..layout.field.right()).map(move |c| (c, r)))
                .find_map(|(c, r)| match target_at(&app, &layout, c, r) {
                    Some(t @ Target::MapCell { .. }) => Some(t),
                    _ => None,
                })
                .expect("a map cell on screen");
            let before = app.throw;
            app.update(Message::Click(corner));
            app.settle();
            app.compute_preview();
            assert_eq!(app.throw.wind_angle_deg, y.high, "{w}x{h}");
            assert!(app.status.starts_with("map cell layover"), "{}", app.status);
            assert_eq!(app.map().map(|m| &m.key), Some(&map.key), "the map stays");
            let mode = if ascii { "_ascii" } else { "" };
            insta::assert_snapshot!(
                format!("map_cell_clicked{mode}_{w}x{h}"),
                draw(&app, w, h).backend()
            );
            app.update(Message::Undo);
            app.settle();
            assert_eq!(app.throw, before);
        }
    }
}

/// Issue 18 §6: after `m` the Hess path stays as a faint trace in the field, the flight box's
/// second row says what Hess's model gave ("with Hess …") and the status line says it and why
/// the two differ; `m` again shows the reverse.
#[test]
fn the_other_models_path_stays_after_m() {
    let mut app = App::sample();
    let hess = app.flight().unwrap().summary;
    // The rigid flight only (its preview and its 1000 scattered throws would take long in a
    // debug build: the screen says "working…" and "…%" for them).
    app.update(Message::ToggleModel);
    app.settle();
    for (w, h) in [(80, 24), (100, 30)] {
        let s = text(draw(&app, w, h).backend().buffer());
        assert!(
            flat(&s).contains(&format!(
                "with Hess {}",
                boomsim::present::return_words(&hess.outcome)
            )),
            "{w}x{h}:\n{s}"
        );
        assert!(
            s.contains("··· with Hess"),
            "{w}x{h}: the trace's note\n{s}"
        );
        assert!(flat(&s).contains("A two-blader is not a gyroscope"), "{s}");
    }
    snapshots_small("model_switch_rigid", &app);
    let mut plain = app.clone();
    plain.ascii = true;
    let s = text(draw(&plain, 80, 24).backend().buffer());
    assert!(s.contains("~~ with Hess") && s.contains('~'), "{s}");
    insta::assert_snapshot!(
        "model_switch_rigid_ascii_80x24",
        draw(&plain, 80, 24).backend()
    );
    let rigid = app.flight().unwrap().summary;
    press(&mut app, &[KeyCode::Char('m')]);
    let s = text(draw(&app, 100, 30).backend().buffer());
    assert!(
        flat(&s).contains(&format!(
            "rigid body {}",
            boomsim::present::short_return_words(&rigid.outcome)
        )),
        "the reverse:\n{s}"
    );
    assert!(app.status.contains(", rigid body). "), "{}", app.status);
    insta::assert_snapshot!("model_switch_back_100x30", draw(&app, 100, 30).backend());
}

/// The letters of the angles plot's rows of curves, and how many rows of curves it has.
fn angles_plot(s: &str) -> (String, usize) {
    let lines: Vec<&str> = s.lines().collect();
    let top = lines
        .iter()
        .position(|l| l.contains(" u stand") && l.contains(" e elev") && l.contains(" i inc"))
        .unwrap_or_else(|| panic!("no angles legend\n{s}"));
    // Down to the next plot's legend (`h height m`, `d direction`) or the time axis.
    let rows: Vec<&str> = lines[top + 1..]
        .iter()
        .take_while(|l| {
            !l.contains(" h height")
                && !l.contains(" d direction")
                && !l.trim_start().starts_with("0 s")
        })
        .copied()
        .collect();
    // The plot's own columns only: right of the flight box.
    let cut = |l: &str| l.chars().skip(45).collect::<String>();
    (rows.iter().map(|l| cut(l)).collect(), rows.len())
}

/// Issue 18 §9: without colour (NO_COLOR) and in ASCII mode each curve has its own letter with
/// a legend ("u=stand-up"), at least five rows of curves a plot, and where curves meet their
/// letters take turns, so the stand-up curve (drawn first) is never hidden.
#[test]
fn curves_are_told_apart_without_colour() {
    for (colour, ascii, name) in [(false, false, "no_color"), (true, true, "ascii")] {
        let mut app = App::sample();
        app.colour = colour;
        app.ascii = ascii;
        for (w, h) in [(80, 24), (100, 30)] {
            let s = text(draw(&app, w, h).backend().buffer());
            // The angles' names as long as the plot's title has room for, each a word beside its
            // letter (`u stand-up`, `u stand`), never `u=up`.
            assert!(
                !s.contains(" u=") && !s.contains(" e="),
                "{name} {w}x{h}:\n{s}"
            );
            for legend in ["s spin Hz", "v speed m/s", " u stand", " e elev", " i inc"] {
                assert!(s.contains(legend), "{name} {w}x{h}: no {legend:?}\n{s}");
            }
            let (cells, rows) = angles_plot(&s);
            assert!(rows >= 5, "{name} {w}x{h}: {rows} rows of curves\n{s}");
            for letter in ['u', 'e', 'i'] {
                assert!(
                    cells.contains(letter),
                    "{name} {w}x{h}: no {letter:?} curve\n{s}"
                );
            }
        }
    }
}

/// Issue 18 §10: `z` keeps the scale at 80 columns (the lock is said on the bottom row); the
/// layout does not move when the status line wraps (a long message is drawn over the rows
/// above it); the flight box at 80×24 has its border and title, and no label or value breaks
/// between a number and its unit; the wording.
#[test]
fn small_things_of_the_thrower() {
    use boomsim::tui::view::layout::ScreenLayout;
    let mut app = App::sample();
    press(&mut app, &[KeyCode::Char('z')]);
    assert!(app.zoom.is_some());
    for (w, h) in [(80, 24), (100, 30)] {
        let s = text(draw(&app, w, h).backend().buffer());
        assert!(
            s.contains(" m across") && s.contains("zoom locked"),
            "{w}x{h}: the scale hidden by z\n{s}"
        );
    }
    insta::assert_snapshot!("zoom_locked_80x24", draw(&app, 80, 24).backend());

    // A status line of one row and one of three: the same layout, the long one over the rows
    // above.
    let short = App::sample();
    let mut long = App::sample();
    long.status = "x ".repeat(100);
    for (w, h) in SIZES {
        let area = ratatui::layout::Rect::new(0, 0, w, h);
        let (a, b) = (
            ScreenLayout::new(&short, area),
            ScreenLayout::new(&long, area),
        );
        assert_eq!(
            (a.panel, a.summary, a.field, &a.plots),
            (b.panel, b.summary, b.field, &b.plots),
            "{w}x{h}: the layout moved with the status line"
        );
        let s = text(draw(&long, w, h).backend().buffer());
        assert!(flat(&s).contains(&flat(&long.status)), "{w}x{h}:\n{s}");
    }

    // The flight box at 80×24: bordered, titled (its title row the border under the panel,
    // issue 30 §5); "stand-up" not broken over two rows.
    let s = text(draw(&App::sample(), 80, 24).backend().buffer());
    assert!(
        s.lines().any(|l| l.contains("├ Flight ")),
        "no Flight box title\n{s}"
    );
    let s = text(draw(&App::sample(), 100, 30).backend().buffer());
    assert!(flat(&s).contains("stand-up least"), "{s}");
    assert!(!s.lines().any(|l| l.trim_end().ends_with("least")), "{s}");

    // "→ end from you": at the slider's end the one-step line says "at the end".
    let mut app = App::sample();
    let top = app.throw_spec(boomsim::sim::ThrowParam::Spin).max;
    press(&mut app, &[KeyCode::Enter]);
    let typed: Vec<KeyCode> = format!("{top}").chars().map(KeyCode::Char).collect();
    press(&mut app, &typed);
    press(&mut app, &[KeyCode::Enter]);
    assert_eq!(app.throw.spin_hz, top);
    let s = text(draw(&app, 80, 24).backend().buffer());
    let line = s.lines().find(|l| l.contains("one step")).unwrap();
    assert!(
        line.contains("→ at the end") && !line.contains("end from you"),
        "{line}"
    );
    // "twist +0 °": back at none the change reads "twist 0 °".
    let mut app = App::sample();
    press(&mut app, &[KeyCode::Tab, KeyCode::Right, KeyCode::Left]);
    assert!(app.status.starts_with("lift: twist 0 °:"), "{}", app.status);
}

#[test]
fn a_long_design_path_gives_way_to_the_state_and_help_in_the_header() {
    // Regression: a design opened from a long path pushed "not saved" and "? help · q quit" off
    // the header row, or ran them together.
    let mut app = App::sample();
    app.design_source =
        "some/rather/long/folder/name/for/designs/my-very-long-design-name-for-testing.toml"
            .to_string();
    press(&mut app, &[KeyCode::Right]);
    assert!(app.unsaved());
    for ascii in [false, true] {
        app.ascii = ascii;
        for (w, h) in SIZES {
            let screen = text(draw(&app, w, h).backend().buffer());
            let header = screen.lines().next().unwrap_or_default();
            let (dot, help) = if ascii {
                (" | ", "? help | q quit")
            } else {
                (" · ", "? help · q quit")
            };
            assert!(
                header.contains(&format!("{dot}not saved")) && header.trim_end().ends_with(help),
                "{w}x{h}: {header}"
            );
            // The file's name, whole or cut, and never the folders when they do not fit.
            assert!(header.contains("my-very-long"), "{w}x{h}: {header}");
            assert!(!header.contains("some/rather"), "{w}x{h}: {header}");
        }
    }
    // A short one stays whole.
    let mut short = App::sample();
    short.design_source = "designs/tri3.toml".to_string();
    let header = text(draw(&short, 80, 24).backend().buffer());
    assert!(
        header
            .lines()
            .next()
            .unwrap()
            .contains("boomsim · designs/tri3.toml")
    );
}
