//! The terminal UI's whole screen for the sample flight (classic2d, its sample throw, coarse
//! preset), drawn onto ratatui's `TestBackend` and compared with committed insta snapshots: at
//! the 80×24 minimum and at 120×40, with the help overlay, in ASCII mode, on the tuning panel,
//! and too small. The snapshots follow the flight model: when the physics changes, review the
//! new screens (`cargo insta review`) and commit them.

use boomsim::tui::{App, Message};
use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use ratatui::Terminal;
use ratatui::backend::TestBackend;

fn draw(app: &App, cols: u16, rows: u16) -> Terminal<TestBackend> {
    let mut terminal = Terminal::new(TestBackend::new(cols, rows)).expect("a test backend");
    terminal
        .draw(|f| f.render_widget(app, f.area()))
        .expect("draw");
    terminal
}

/// Drives the app as the event loop does: key presses through the key map, then one settle and
/// the idle-time preview.
fn press(app: &mut App, keys: &[KeyCode]) {
    for code in keys {
        let key = KeyEvent::new(*code, KeyModifiers::NONE);
        if let Some(m) = boomsim::tui::keys::message_for(key, app.help) {
            app.update(m);
        }
    }
    app.settle();
    app.compute_preview();
}

#[test]
fn sample_flight_80x24() {
    insta::assert_snapshot!(draw(&App::sample(), 80, 24).backend());
}

#[test]
fn sample_flight_120x40() {
    insta::assert_snapshot!(draw(&App::sample(), 120, 40).backend());
}

#[test]
fn help_overlay_80x24() {
    let mut app = App::sample();
    press(&mut app, &[KeyCode::Char('?')]);
    assert!(app.help);
    insta::assert_snapshot!(draw(&app, 80, 24).backend());
}

#[test]
fn ascii_mode_80x24() {
    let mut app = App::sample();
    app.update(Message::ToggleAscii);
    insta::assert_snapshot!(draw(&app, 80, 24).backend());
}

#[test]
fn tuning_panel_after_two_keys_120x40() {
    let mut app = App::sample();
    // Tab to tuning, down to dihedral, one step up.
    press(&mut app, &[KeyCode::Tab, KeyCode::Down, KeyCode::Right]);
    assert_eq!(app.tuning.arms[0].dihedral_deg, 0.5);
    insta::assert_snapshot!(draw(&app, 120, 40).backend());
}

#[test]
fn too_small_asks_for_a_larger_window() {
    insta::assert_snapshot!(draw(&App::sample(), 60, 16).backend());
}
