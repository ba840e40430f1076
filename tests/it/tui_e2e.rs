//! End to end: the real `boomsim` binary in a real pseudo-terminal (a private tmux server), driven
//! with key presses, its screen read back with `tmux capture-pane`. Checks that the screen changes
//! as the keys say, that a save writes a file and names it, that a too-small window and a resize
//! are handled, and that quitting (q, Ctrl-C, SIGTERM) exits with status 0 and leaves the terminal
//! restored: out of the alternate screen, with canonical mode and echo back on.
//!
//! Needs tmux. Without it the tests are skipped, except under CI (`CI` set), where a missing
//! tmux is a failure: CI must install it.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use assert_cmd::cargo::cargo_bin;

/// A tmux server of our own (its own socket), with one session running a command.
pub(crate) struct Tmux {
    socket: String,
}

impl Tmux {
    /// Starts `command` in a `cols`×`rows` window, in folder `dir`.
    pub(crate) fn start(
        name: &str,
        dir: &Path,
        cols: u16,
        rows: u16,
        command: &str,
    ) -> Option<Tmux> {
        if Command::new("tmux").arg("-V").output().is_err() {
            assert!(
                std::env::var_os("CI").is_none(),
                "tmux is needed for the terminal UI's end-to-end tests (apt-get install tmux)"
            );
            eprintln!("skipped: tmux is not installed");
            return None;
        }
        let socket = format!("boomsim-test-{}-{name}", std::process::id());
        let t = Tmux { socket };
        let status = Command::new("tmux")
            .args([
                "-L",
                &t.socket,
                "-f",
                "/dev/null",
                "new-session",
                "-d",
                "-s",
                "ui",
            ])
            .args(["-x", &cols.to_string(), "-y", &rows.to_string()])
            .arg("-c")
            .arg(dir)
            .arg(command)
            .env("TERM", "xterm-256color")
            .env("LANG", "C.UTF-8")
            .env_remove("LC_ALL")
            .env_remove("LC_CTYPE")
            .env_remove("NO_COLOR")
            .env_remove("COLORFGBG")
            .env_remove("CI")
            .status()
            .expect("tmux runs");
        assert!(status.success(), "tmux new-session failed");
        Some(t)
    }

    pub(crate) fn tmux(&self, args: &[&str]) -> String {
        let out = Command::new("tmux")
            .args(["-L", &self.socket])
            .args(args)
            .output()
            .expect("tmux runs");
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    pub(crate) fn screen(&self) -> String {
        self.tmux(&["capture-pane", "-p", "-t", "ui"])
    }

    /// The screen with its colours and attributes as escape sequences.
    fn screen_with_styles(&self) -> String {
        self.tmux(&["capture-pane", "-p", "-e", "-t", "ui"])
    }

    /// Types `text` as it is, byte for byte (escape sequences included).
    pub(crate) fn literal(&self, text: &str) {
        self.tmux(&["send-keys", "-t", "ui", "-l", text]);
    }

    pub(crate) fn keys(&self, keys: &[&str]) {
        for k in keys {
            self.tmux(&["send-keys", "-t", "ui", k]);
        }
    }

    /// Waits (up to 15 s) until `done` holds for the screen; returns the screen. `what` names the
    /// condition in the failure message.
    pub(crate) fn wait_until(&self, what: &str, done: impl Fn(&str) -> bool) -> String {
        self.wait_within(Duration::from_secs(15), what, done)
    }

    /// [`Tmux::wait_until`] with a limit of its own (a search of a few hundred flights in a
    /// debug build on a busy machine).
    pub(crate) fn wait_within(
        &self,
        limit: Duration,
        what: &str,
        done: impl Fn(&str) -> bool,
    ) -> String {
        let start = Instant::now();
        loop {
            let screen = self.screen();
            if done(&screen) {
                return screen;
            }
            assert!(
                start.elapsed() < limit,
                "timed out waiting for {what}; the screen:\n{screen}"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// Waits until the screen contains `text`. Only for text that appears nowhere else: the
    /// status line repeats a value and its verdict ("comes back"), and the help text says
    /// "comes back" too, so waits on what the UI shows use [`Tmux::wait_until`] with a screen
    /// condition ([`ui_shown`], [`slider_shows`]).
    fn wait_for(&self, text: &str) -> String {
        self.wait_until(&format!("{text:?}"), |screen| screen.contains(text))
    }

    /// Whether the pane is in the alternate screen (the UI's).
    fn alternate_screen(&self) -> bool {
        self.tmux(&["display-message", "-p", "-t", "ui", "#{alternate_on}"])
            .trim()
            == "1"
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        let _ = Command::new("tmux")
            .args(["-L", &self.socket, "kill-server"])
            .status();
    }
}

/// Whether `screen` is the UI's, fully drawn (the flight box's last row is there), and the
/// pane is in the alternate screen.
fn ui_up(t: &Tmux, screen: &str) -> bool {
    screen.contains("Field from above") && screen.contains("landing") && t.alternate_screen()
}

/// Whether the UI's main screen is up and not covered: the field plot's title and the Flight
/// box's first row ("comes back …", the row the help overlay covers), with no help overlay and no
/// "window too small" message.
pub(crate) fn ui_shown(screen: &str) -> bool {
    screen.contains("Field from above")
        && screen.lines().any(|l| {
            l.trim_start_matches(['│', '|', ' '])
                .starts_with("comes back")
        })
        && !screen.contains("Esc or ? closes")
        && !screen.contains("Please enlarge the window")
}

/// Whether the slider `name` shows `value` in its row of the Throw panel (not in the status
/// line, which also names the value): e.g. `slider_shows(s, "spin", "21.5 Hz")`.
pub(crate) fn slider_shows(screen: &str, name: &str, value: &str) -> bool {
    screen.lines().any(|l| {
        // A panel row starts with its border; the status line does not.
        let Some(row) = l.strip_prefix(['│', '|']) else {
            return false;
        };
        let row = row.trim_start_matches(['▶', '>', ' ']);
        row.strip_prefix(name)
            .is_some_and(|rest| rest.trim_start().starts_with(value))
    })
}

/// [`ui_then_report`] with arguments for the UI.
pub(crate) fn ui_then_report_with(args: &str) -> String {
    let bin = cargo_bin("boomsim");
    format!(
        "sh -c '\"{}\" {args}; echo \"exit=$?\"; echo \"tty: $(stty -a | tr \" ;\" \"\\n\\n\" | grep -x -e icanon -e -icanon -e echo -e -echo | tr \"\\n\" \" \")\"; sleep 60'",
        bin.display()
    )
}

/// A shell line that runs the UI, then reports its exit status and the terminal's mode.
fn ui_then_report(extra: &str) -> String {
    let bin = cargo_bin("boomsim");
    format!(
        "sh -c '{extra}\"{}\"; echo \"exit=$?\"; echo \"tty: $(stty -a | tr \" ;\" \"\\n\\n\" | grep -x -e icanon -e -icanon -e echo -e -echo | tr \"\\n\" \" \")\"; sleep 60'",
        bin.display()
    )
}

/// After the UI has exited: status 0, normal screen, cooked mode.
fn assert_exited_cleanly(t: &Tmux) {
    let screen = t.wait_for("tty:");
    assert!(
        screen.contains("exit=0"),
        "the UI did not exit with status 0:\n{screen}"
    );
    let tty = screen
        .lines()
        .find(|l| l.starts_with("tty:"))
        .unwrap_or_else(|| panic!("no tty line:\n{screen}"));
    assert!(
        tty.split_whitespace().any(|w| w == "icanon")
            && tty.split_whitespace().any(|w| w == "echo"),
        "the terminal was left in raw mode: {tty}"
    );
    assert!(
        !t.alternate_screen(),
        "the terminal was left in the alternate screen"
    );
    assert!(
        !screen.contains("comes back"),
        "the UI's screen was left behind:\n{screen}"
    );
}

#[test]
fn keys_change_the_screen_save_and_quit_restores_the_terminal() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("keys", dir.path(), 100, 30, &ui_then_report("")) else {
        return;
    };
    // Regression: every wait below used to be `wait_for("comes back")` or a status line, which
    // the status line or the help text satisfies while the screen still shows something else
    // (the help overlay up, the old value): the test passed or failed by timing. Each now waits
    // for the screen state that the step is about.
    let first = t.wait_until("the main screen", |s| {
        ui_shown(s) && slider_shows(s, "spin", "21.0 Hz")
    });
    assert!(t.alternate_screen(), "the UI runs in the alternate screen");
    assert!(slider_shows(&first, "speed", "15.0 m/s"), "{first}");

    // → on the selected slider (spin): one fine step, re-simulated, shown in the slider and
    // reported in the status line.
    t.keys(&["Right"]);
    t.wait_until("spin 21.5 Hz in the slider and the status line", |s| {
        ui_shown(s) && slider_shows(s, "spin", "21.5 Hz") && s.contains("spin 21.5 Hz: caught")
    });
    // ↓ then Shift+→ (coarse) on speed.
    t.keys(&["Down", "S-Right"]);
    t.wait_until("speed 17.0 m/s in the slider and the status line", |s| {
        ui_shown(s) && slider_shows(s, "speed", "17.0 m/s") && s.contains("speed 17.0 m/s: ")
    });
    // r resets the throw: both values back.
    t.keys(&["r"]);
    t.wait_until("the throw reset", |s| {
        ui_shown(s)
            && slider_shows(s, "spin", "21.0 Hz")
            && slider_shows(s, "speed", "15.0 m/s")
            && s.contains("throw reset (u undoes it): caught")
    });

    // The help overlay opens and closes: closed means the overlay gone and the main screen
    // whole again, not merely "comes back" somewhere (the help text itself says it).
    t.keys(&["?"]);
    t.wait_until("the help overlay", |s| {
        s.contains("Esc or ? closes") && s.contains("\"comes back\" in the Flight box")
    });
    t.keys(&["Escape"]);
    let closed = t.wait_until("the help overlay closed", |s| {
        ui_shown(s) && !s.contains("Esc or ? closes") && slider_shows(s, "spin", "21.0 Hz")
    });
    assert!(!closed.contains("Esc or ? closes"), "{closed}");

    // s saves into the current folder, never overwriting, and says where.
    t.keys(&["s"]);
    t.wait_for("saved classic2d-throw-1.toml");
    // Saving again with nothing changed writes no second copy.
    t.keys(&["s"]);
    t.wait_for("already saved as classic2d-throw-1.toml");
    assert!(!dir.path().join("classic2d-throw-2.toml").exists());
    let saved = std::fs::read_to_string(dir.path().join("classic2d-throw-1.toml")).unwrap();
    assert!(saved.contains("spin_hz = 21.0"), "{saved}");

    // Too small, then big enough again.
    t.tmux(&["resize-window", "-t", "ui", "-x", "60", "-y", "20"]);
    t.wait_for("Please enlarge the window");
    t.tmux(&["resize-window", "-t", "ui", "-x", "100", "-y", "30"]);
    t.wait_until("the main screen after the resize", ui_shown);

    t.keys(&["q"]);
    assert_exited_cleanly(&t);
}

#[test]
fn ctrl_c_quits_and_restores_the_terminal() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("ctrlc", dir.path(), 80, 24, &ui_then_report("")) else {
        return;
    };
    t.wait_until("the main screen", ui_shown);
    t.keys(&["C-c"]);
    assert_exited_cleanly(&t);
}

#[test]
fn sigterm_quits_and_restores_the_terminal() {
    let dir = tempfile::tempdir().unwrap();
    // Run the UI in the background so that its pid can be written down, and wait for it.
    let bin = cargo_bin("boomsim");
    let command = format!(
        "sh -c '\"{}\" --ascii & echo $! > pid; wait $!; echo \"exit=$?\"; echo \"tty: $(stty -a | tr \" ;\" \"\\n\\n\" | grep -x -e icanon -e -icanon -e echo -e -echo | tr \"\\n\" \" \")\"; sleep 60'",
        bin.display()
    );
    let Some(t) = Tmux::start("term", dir.path(), 80, 24, &command) else {
        return;
    };
    let screen = t.wait_until("the main screen", ui_shown);
    assert!(screen.is_ascii(), "--ascii draws plain ASCII:\n{screen}");
    let pid = std::fs::read_to_string(dir.path().join("pid")).unwrap();
    let status = Command::new("kill")
        .args(["-TERM", pid.trim()])
        .status()
        .unwrap();
    assert!(status.success());
    assert_exited_cleanly(&t);
}

/// Whether process `pid` is still running (a zombie waiting to be reaped has ended).
fn running(pid: &str) -> bool {
    std::fs::read_to_string(format!("/proc/{pid}/stat"))
        .map(|stat| {
            let state = stat.rsplit(')').next().unwrap_or("").trim_start();
            !state.starts_with('Z') && !state.starts_with('X')
        })
        .unwrap_or(false)
}

#[test]
fn a_hung_up_terminal_ends_the_process() {
    // Regression: with its terminal gone (an SSH session dropped, a tmux window killed), the UI
    // used to spin in crossterm's poll for ever. It must end within a second or two.
    let dir = tempfile::tempdir().unwrap();
    let bin = cargo_bin("boomsim");
    let command = format!("sh -c 'echo $$ > pid; exec \"{}\"'", bin.display());
    let Some(t) = Tmux::start("hup", dir.path(), 80, 24, &command) else {
        return;
    };
    t.wait_until("the main screen", ui_shown);
    let pid = std::fs::read_to_string(dir.path().join("pid")).unwrap();
    let pid = pid.trim().to_string();
    assert!(running(&pid));
    drop(t);
    let deadline = std::time::Instant::now() + Duration::from_secs(5);
    while running(&pid) && std::time::Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(50));
    }
    if running(&pid) {
        let _ = Command::new("kill").args(["-9", &pid]).status();
        panic!("the UI kept running after its terminal hung up");
    }
}

#[test]
fn without_a_terminal_it_prints_the_summary_and_says_how_to_open_the_ui() {
    let out = Command::new(cargo_bin("boomsim")).output().unwrap();
    assert!(out.status.success());
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stdout.contains("range") && stdout.contains("catch"),
        "{stdout}"
    );
    assert!(
        stderr.contains("not a terminal") && stderr.contains("Run `boomsim` in a terminal"),
        "{stderr}"
    );
    let tui = Command::new(cargo_bin("boomsim"))
        .args(["tui", "--spin-hz", "22"])
        .output()
        .unwrap();
    assert!(tui.status.success());
    assert!(String::from_utf8_lossy(&tui.stdout).contains("spin 22.0 Hz"));
}

#[test]
fn a_split_escape_sequence_does_not_quit() {
    // Regression: over a laggy link → can arrive as ESC, then `[C` 30 ms later. Esc used to quit
    // at once and leave `[C` to the shell. Now Esc only closes things; `[` tunes the arm before
    // the first: all arms at once.
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("split", dir.path(), 80, 24, &ui_then_report("")) else {
        return;
    };
    t.wait_until("the UI is up", |s| ui_up(&t, s));
    t.keys(&["Escape"]);
    std::thread::sleep(Duration::from_millis(30));
    t.literal("[C");
    // `[` reached the UI (its status line says what it tunes now), and the UI is still there.
    let screen = t.wait_for("tuning all 2 arms at once");
    assert!(t.alternate_screen(), "the UI quit:\n{screen}");
    assert!(!screen.contains("exit="), "{screen}");
    t.keys(&["q"]);
    assert_exited_cleanly(&t);
}

#[test]
fn q_with_unsaved_tuning_asks_first() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("unsaved", dir.path(), 80, 24, &ui_then_report("")) else {
        return;
    };
    t.wait_until("the UI is up", |s| ui_up(&t, s));
    t.keys(&["Tab", "Right"]);
    t.wait_for("lift: twist +0.5 °:");
    t.keys(&["q"]);
    t.wait_for("Quit without saving?");
    // n stays.
    t.keys(&["n"]);
    let screen = t.wait_until("the question closes", |s| {
        !s.contains("Quit without saving?")
    });
    assert!(t.alternate_screen(), "{screen}");
    // Esc at the question stays too; then q and y quit.
    t.keys(&["q"]);
    t.wait_for("Quit without saving?");
    t.keys(&["Escape"]);
    t.wait_until("the question closes", |s| {
        !s.contains("Quit without saving?")
    });
    assert!(t.alternate_screen());
    t.keys(&["q"]);
    t.wait_for("Quit without saving?");
    t.keys(&["y"]);
    assert_exited_cleanly(&t);
}

#[test]
fn ctrl_z_suspends_and_fg_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("suspend", dir.path(), 80, 24, "bash --norc --noprofile -i") else {
        return;
    };
    t.wait_until("the shell is up", |s| s.contains('$') || s.contains('#'));
    let bin = cargo_bin("boomsim");
    t.literal(&format!("PS1='shell> '; \"{}\"", bin.display()));
    t.keys(&["Enter"]);
    t.wait_until("the UI is up", |s| ui_up(&t, s));
    t.keys(&["C-z"]);
    // The shell is back, with the terminal restored and the job stopped.
    let shell = t.wait_until("the UI is suspended", |s| {
        !t.alternate_screen() && s.contains("Stopped")
    });
    assert!(!shell.contains("Field from above"), "{shell}");
    t.literal("stty -a | grep -o -w -e -icanon -e icanon; fg");
    t.keys(&["Enter"]);
    t.wait_until("the UI is back", |s| ui_up(&t, s));
    let back = t.wait_for("back from suspend");
    assert!(back.contains("21.0 Hz"), "{back}");
    // Keys work again.
    t.keys(&["Right"]);
    t.wait_for("spin 21.5 Hz:");
    t.keys(&["q", "y"]);
    let after = t.wait_until("the UI exits", |s| {
        !t.alternate_screen() && s.contains("shell> ")
    });
    assert!(
        after.lines().any(|l| l.trim() == "icanon"),
        "the terminal was not in cooked mode while suspended:\n{after}"
    );
}

#[test]
fn a_mouse_click_selects_a_slider() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("mouse", dir.path(), 80, 24, &ui_then_report("")) else {
        return;
    };
    let first = t.wait_until("the UI is up", |s| ui_up(&t, s) && s.contains("  aim "));
    let row = first
        .lines()
        .position(|l| l.contains("  aim "))
        .unwrap_or_else(|| panic!("no aim slider:\n{first}"));
    // A left press and release on the aim row's label (SGR mouse report, 1-based).
    t.literal(&format!("\x1b[<0;5;{}M\x1b[<0;5;{}m", row + 1, row + 1));
    let screen = t.wait_until("the aim slider is selected", |s| {
        s.lines().nth(row).is_some_and(|l| l.contains("▶ aim"))
    });
    assert!(!screen.contains("▶ spin"), "{screen}");
    let mouse_on = |t: &Tmux| t.tmux(&["display-message", "-p", "-t", "ui", "#{mouse_any_flag}"]);
    assert_eq!(mouse_on(&t).trim(), "1", "the UI asks for mouse reports");
    t.keys(&["q"]);
    assert_exited_cleanly(&t);
    assert_eq!(
        mouse_on(&t).trim(),
        "0",
        "mouse reports are off again after the UI"
    );
    // --no-mouse leaves the mouse to the terminal.
    let Some(n) = Tmux::start(
        "nomouse",
        dir.path(),
        80,
        24,
        &ui_then_report_with("--no-mouse"),
    ) else {
        return;
    };
    n.wait_until("the UI is up", |s| ui_up(&n, s));
    assert_eq!(
        mouse_on(&n).trim(),
        "0",
        "--no-mouse asks for no mouse reports"
    );
    n.keys(&["q"]);
    assert_exited_cleanly(&n);
}

/// Whether a capture with escape sequences sets a colour (SGR 30–38, 40–48, 90–97, 100–107).
fn sets_colour(styled: &str) -> bool {
    styled.split("\x1b[").skip(1).any(|seq| {
        let Some(end) = seq.find('m') else {
            return false;
        };
        seq[..end].split(';').any(|p| {
            p.parse::<u16>()
                .is_ok_and(|n| matches!(n, 30..=38 | 40..=48 | 90..=97 | 100..=107))
        })
    })
}

#[test]
fn term_dumb_gives_ascii_without_colour() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("dumb", dir.path(), 80, 24, &ui_then_report("TERM=dumb ")) else {
        return;
    };
    let screen = t.wait_until("the UI is up", |s| ui_up(&t, s));
    assert!(screen.is_ascii(), "TERM=dumb draws plain ASCII:\n{screen}");
    assert!(screen.contains("@ you"), "{screen}");
    assert!(
        !sets_colour(&t.screen_with_styles()),
        "TERM=dumb draws no colour"
    );
    // A UTF-8 terminal does get Braille and colour.
    let Some(u) = Tmux::start("utf8", dir.path(), 80, 24, &ui_then_report("")) else {
        return;
    };
    let screen = u.wait_until("the UI is up", |s| ui_up(&u, s));
    assert!(!screen.is_ascii() && sets_colour(&u.screen_with_styles()));
    t.keys(&["q"]);
    assert_exited_cleanly(&t);
}

#[test]
fn f_finds_a_throw_enter_takes_it_and_u_undoes_it() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("find", dir.path(), 80, 24, &ui_then_report("")) else {
        return;
    };
    t.wait_until("the main screen", |s| {
        ui_shown(s) && slider_shows(s, "layover", "40 °")
    });
    t.keys(&["f"]);
    let found = t.wait_for("Found a throw");
    assert!(found.contains("caught"), "{found}");
    t.keys(&["Enter"]);
    t.wait_until("the found throw in the sliders", |s| {
        ui_shown(s) && !slider_shows(s, "layover", "40 °") && s.contains("found throw taken")
    });
    t.keys(&["u"]);
    t.wait_until("the throw back", |s| {
        ui_shown(s) && slider_shows(s, "layover", "40 °") && s.contains("undid found throw")
    });
    t.keys(&["q"]);
    assert_exited_cleanly(&t);
}

/// Whether the Map tab shows a finished (refined) map over `x` across: the box's title has no
/// "computing…" or "refining…", its x axis line (only the map box draws "x → ") names `x`, and
/// the map's rows are drawn (half-blocks under the "y ↑" line).
fn refined_map_over(screen: &str, x: &str) -> bool {
    let lines: Vec<&str> = screen.lines().collect();
    let title = lines.iter().any(|l| l.contains("╭ Catch map ─"));
    let x_line = lines.iter().any(|l| l.contains(&format!("│x → {x} ")));
    let cells = lines
        .iter()
        .skip_while(|l| !l.contains("│y ↑ "))
        .skip(1)
        .take_while(|l| !l.contains("│x → "))
        .filter(|l| l.contains('▀'))
        .count();
    title && x_line && cells > 3
}

#[test]
fn the_map_tab_draws_a_map_and_x_changes_its_axis() {
    let dir = tempfile::tempdir().unwrap();
    let bin = cargo_bin("boomsim");
    let Some(t) = Tmux::start("map", dir.path(), 80, 24, &format!("{}", bin.display())) else {
        return;
    };
    t.wait_until("the UI", |s| ui_up(&t, s));
    t.keys(&["Tab", "Tab"]);
    let screen = t.wait_until("a refined map over layover", |s| {
        refined_map_over(s, "layover")
    });
    assert!(screen.contains("x/X y/Y: axes"), "{screen}");
    // x: the next slider across (aim); the map is computed again over it.
    t.keys(&["x"]);
    let screen = t.wait_until("a refined map over aim", |s| refined_map_over(s, "aim"));
    assert!(screen.contains("y ↑ angle to wind"), "{screen}");
    // The arrows now move the aim: the slider shows it one cell (1°) up.
    t.keys(&["Right"]);
    t.wait_until("aim 11°", |s| slider_shows(s, "aim", "11 °"));
    t.keys(&["q", "y"]);
}

/// Issue 26: the screen as drawn is handed to the model after each draw, so a resize on the Map
/// tab computes the map for the new room at once, with no key pressed (it used to wait for the
/// next key with the old map stretched and "computing…" in its title).
#[test]
fn a_resize_on_the_map_tab_computes_the_map_for_the_new_room_without_a_key() {
    let dir = tempfile::tempdir().unwrap();
    let bin = cargo_bin("boomsim");
    let Some(t) = Tmux::start(
        "resize-map",
        dir.path(),
        100,
        30,
        &format!("{}", bin.display()),
    ) else {
        return;
    };
    t.wait_until("the UI", |s| ui_up(&t, s));
    t.keys(&["Tab", "Tab"]);
    // The map's layover span follows its room: 46 cells across at 100×30, 61 at 120×40.
    t.wait_until("a refined map over layover 18…63° at 100×30", |s| {
        refined_map_over(s, "layover 18…63 °")
    });
    t.tmux(&["resize-window", "-t", "ui", "-x", "120", "-y", "40"]);
    t.wait_until("a refined map over layover 10…70° at 120×40", |s| {
        refined_map_over(s, "layover 10…70 °")
    });
    t.keys(&["q", "y"]);
}

/// Issue 18 §10: "save, then quit" leaves the saved paths and the `simulate` command that
/// flies them again in the shell (nothing was printed before), and that command flies them.
#[test]
fn save_then_quit_prints_the_paths_and_the_command() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("savequit", dir.path(), 100, 30, &ui_then_report("")) else {
        return;
    };
    t.wait_until("the UI is up", |s| ui_up(&t, s));
    t.keys(&["Tab", "Right"]);
    t.wait_for("lift: twist +0.5 °:");
    t.keys(&["q"]);
    t.wait_for("Quit without saving?");
    t.keys(&["s"]);
    let screen = t.wait_for("exit=0");
    assert!(!t.alternate_screen(), "{screen}");
    assert!(
        screen.contains("boomsim: saved classic2d-throw-1.toml and classic2d-tuned-1.toml"),
        "{screen}"
    );
    assert!(
        screen.contains(
            "fly it again: boomsim simulate --design classic2d-tuned-1.toml --throw classic2d-throw-1.toml"
        ),
        "{screen}"
    );
    // The command flies the saved files.
    let out = Command::new(cargo_bin("boomsim"))
        .args([
            "simulate",
            "--design",
            "classic2d-tuned-1.toml",
            "--throw",
            "classic2d-throw-1.toml",
        ])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The distance in "caught D m from the thrower" on a line starting with `label` (the flight
/// box's "comes back" row, or `simulate`'s).
pub(crate) fn caught_m(text: &str, label: &str) -> Option<f64> {
    text.lines().find_map(|l| {
        let row = l.trim_start_matches(['│', '|', ' ']);
        let rest = row.strip_prefix(label)?.trim_start();
        let d = rest.strip_prefix("caught ")?.split_whitespace().next()?;
        d.parse().ok()
    })
}

/// Issue 18 §7 (must be shown): on the Tuning tab `f` searches the tuning values with the throw
/// held. tri3 thrown at 15 Hz (ωR/Vc 0.73) does not come back to the thrower as designed; `f`
/// (with all arms chosen, which no longer narrows it: issue 30 §6) finds every arm's twist and
/// dihedral that bring it back within 2 m, Enter takes it, `s` saves it, and `boomsim simulate` on the saved files flies the same
/// catch.
#[test]
fn f_on_the_tuning_tab_finds_a_tuning_that_simulate_confirms() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start(
        "tunefind",
        dir.path(),
        100,
        30,
        &ui_then_report_with("--design tri3 --spin 15"),
    ) else {
        return;
    };
    let first = t.wait_until("tri3 at 15 Hz", |s| {
        ui_shown(s) && slider_shows(s, "spin", "15.0 Hz")
    });
    let before = caught_m(&first, "comes back");
    assert!(
        before.is_none_or(|d| d > 2.0),
        "tri3 at 15 Hz already comes back within 2 m:\n{first}"
    );
    // The Tuning tab (its twist row selected) and all arms (the place before the first arm).
    t.keys(&["2", "["]);
    t.wait_until("all arms' twist selected", |s| {
        s.contains("◀ all arms ▶") && s.contains("▶ twist")
    });
    t.keys(&["f"]);
    let found = t.wait_within(Duration::from_secs(120), "the tuning found", |s| {
        s.contains("Found a tuning") || s.contains("Best tuning found")
    });
    // Every arm's own twist and dihedral (issue 30 §6), whichever arm the rows show.
    for v in ["arm1 twist", "arm2 dihedral", "arm3 twist"] {
        assert!(found.contains(v), "{found}");
    }
    t.keys(&["Enter"]);
    let taken = t.wait_until("the found tuning flown", |s| {
        ui_shown(s) && s.contains("found tuning taken (u undoes it): caught")
    });
    let ui_m = caught_m(&taken, "comes back").unwrap_or_else(|| panic!("not caught:\n{taken}"));
    assert!(ui_m <= 2.0, "caught {ui_m} m:\n{taken}");
    t.keys(&["s"]);
    t.wait_for("saved tri3-throw-1.toml and tri3-tuned-1.toml");
    let out = Command::new(cargo_bin("boomsim"))
        .args([
            "simulate",
            "--design",
            "tri3-tuned-1.toml",
            "--throw",
            "tri3-throw-1.toml",
        ])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("spin 15.0 Hz"), "{stdout}");
    let simulated = caught_m(&stdout, "comes back").unwrap_or_else(|| panic!("{stdout}"));
    assert_eq!(simulated, ui_m, "simulate:\n{stdout}\nthe UI:\n{taken}");
    t.keys(&["q"]);
    assert_exited_cleanly(&t);
}

/// Issue 18 §5: a click on a map cell takes that throw. The UI in tmux, on the Map tab at
/// 80×24: a left click (an SGR mouse report, as a terminal sends it) on the map's top-left cell
/// sets layover to the low end of the x axis and the angle to the wind to the top of the y
/// axis, in the sliders; `u` gives the throw back.
#[test]
fn clicking_a_map_cell_takes_that_throw() {
    let dir = tempfile::tempdir().unwrap();
    let Some(t) = Tmux::start("mapclick", dir.path(), 80, 24, &ui_then_report("")) else {
        return;
    };
    t.wait_until("the UI", |s| ui_up(&t, s));
    t.keys(&["3"]);
    let screen = t.wait_until("a refined map over layover", |s| {
        refined_map_over(s, "layover")
    });
    let lines: Vec<&str> = screen.lines().collect();
    // The axes' ranges, from their lines: `x → layover 26…54 °`, `y ↑ angle to wind 59…119 °`.
    let range = |marker: &str| -> (String, String) {
        let line = lines
            .iter()
            .find(|l| l.contains(marker))
            .unwrap_or_else(|| panic!("no {marker:?} line:\n{screen}"));
        let rest = &line[line.find(marker).unwrap() + marker.len()..];
        let span = rest
            .split_whitespace()
            .find(|w| w.contains('…'))
            .unwrap_or_else(|| panic!("no range in {line:?}"));
        let (lo, hi) = span.split_once('…').unwrap();
        (lo.to_string(), hi.to_string())
    };
    let (layover_low, _) = range("x → layover");
    let (_, to_wind_high) = range("y ↑ angle to wind");
    // The map's top-left cell: the first half-block on the row under the y axis line.
    let top = lines.iter().position(|l| l.contains("│y ↑ ")).unwrap() + 1;
    let column = lines[top]
        .chars()
        .position(|c| c == '▀')
        .unwrap_or_else(|| panic!("no map cell on row {top}:\n{screen}"));
    assert!(
        !slider_shows(&screen, "layover", &format!("{layover_low} °")),
        "the throw is on that cell already:\n{screen}"
    );
    // A left press and release there (SGR mouse report, 1-based).
    t.literal(&format!(
        "\x1b[<0;{c};{r}M\x1b[<0;{c};{r}m",
        c = column + 1,
        r = top + 1
    ));
    let taken = t.wait_until("the cell's throw in the sliders", |s| {
        slider_shows(s, "layover", &format!("{layover_low} °"))
            && slider_shows(s, "to wind", &format!("{to_wind_high} °"))
            && s.contains("map cell layover")
    });
    // The map stays (the cell is its own): still a refined map over the same axes.
    assert!(refined_map_over(&taken, "layover"), "{taken}");
    t.keys(&["u"]);
    t.wait_until("the throw back", |s| {
        slider_shows(s, "layover", "40 °") && s.contains("undid map cell")
    });
    t.keys(&["q"]);
    assert_exited_cleanly(&t);
}
