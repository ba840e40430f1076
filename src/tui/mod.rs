//! The terminal UI: tune a throw and a boomerang and watch the flight change, over SSH.
//!
//! The Elm architecture: [`App`] is the model, [`Message`] what the user asked for,
//! [`App::update`] the state change (no terminal, no files), and `impl Widget for &App` (in
//! [`view`]) the drawing, with no side effects. [`keys::message_for`] maps key presses to messages.
//! [`run`] is the event loop: it waits for input, drains every pending event, applies them, then
//! re-simulates once and redraws, so a held key never builds a backlog; while no key is waiting it
//! works out the one-step preview of the selected slider. Saving, the only I/O the UI does, is an
//! [`Effect`] the loop carries out through [`save`]. Terminal set-up and restoring live in the
//! `tui` command (`cli::tui_cmd`); the loop here works on any ratatui backend, which is how the
//! tests and the benchmark drive it.

pub mod app;
pub mod keys;
pub mod plots;
pub mod save;
pub mod sliders;
pub mod view;

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use anyhow::{Result, anyhow};
use crossterm::event::Event;
use ratatui::Terminal;
use ratatui::backend::Backend;

pub use app::{App, Effect, Message, Panel};

/// Where events come from: the terminal, or a script in tests.
pub trait EventSource {
    /// Whether an event is ready within `timeout`.
    fn poll(&mut self, timeout: Duration) -> std::io::Result<bool>;
    /// The next event (blocks until there is one).
    fn read(&mut self) -> std::io::Result<Event>;
}

/// The terminal's events, through crossterm.
#[derive(Debug, Default, Clone, Copy)]
pub struct TerminalEvents;

impl EventSource for TerminalEvents {
    fn poll(&mut self, timeout: Duration) -> std::io::Result<bool> {
        crossterm::event::poll(timeout)
    }

    fn read(&mut self) -> std::io::Result<Event> {
        crossterm::event::read()
    }
}

/// How often the loop looks at the stop flag while waiting for input.
const STOP_CHECK: Duration = Duration::from_millis(200);

/// The message for an event, if any: key presses through the key map; a resize needs only the
/// redraw that follows every batch of events.
pub fn message_for_event(event: &Event, help_open: bool) -> Option<Message> {
    match event {
        Event::Key(key) => keys::message_for(*key, help_open),
        _ => None,
    }
}

/// Runs the UI on `terminal` until the user quits, `stop` is set (a signal), or an error.
/// Saves go into `save_dir`.
pub fn run<B: Backend>(
    terminal: &mut Terminal<B>,
    app: &mut App,
    events: &mut impl EventSource,
    save_dir: &Path,
    stop: &AtomicBool,
) -> Result<()> {
    let draw = |terminal: &mut Terminal<B>, app: &App| -> Result<()> {
        terminal
            .draw(|frame| frame.render_widget(app, frame.area()))
            .map_err(|e| anyhow!("cannot draw: {e}"))?;
        Ok(())
    };
    loop {
        app.settle();
        draw(terminal, app)?;
        if app.quit || stop.load(Ordering::Relaxed) {
            return Ok(());
        }
        // Idle: compute the preview, unless a key is already waiting.
        if !events.poll(Duration::ZERO)? && app.compute_preview() {
            draw(terminal, app)?;
        }
        while !events.poll(STOP_CHECK)? {
            if stop.load(Ordering::Relaxed) {
                return Ok(());
            }
        }
        // Everything that is waiting, then one simulation of the state it leads to.
        loop {
            let event = events.read()?;
            if let Some(message) = message_for_event(&event, app.help) {
                if let Some(Effect::Save) = app.update(message) {
                    let saved = save::save(save_dir, &app.design, &app.tuning, &app.throw)
                        .map(|s| s.describe(&app.design_source))
                        .map_err(|e| format!("{e:#}"));
                    app.update(Message::Saved(saved));
                }
            }
            if app.quit || !events.poll(Duration::ZERO)? {
                break;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use std::collections::VecDeque;

    use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
    use ratatui::backend::TestBackend;

    use super::*;

    /// A script of events, all pending at once (as when a key is held down and the simulation
    /// lags behind), then a quit.
    struct Script(VecDeque<Event>);

    impl EventSource for Script {
        fn poll(&mut self, _: Duration) -> std::io::Result<bool> {
            Ok(!self.0.is_empty())
        }

        fn read(&mut self) -> std::io::Result<Event> {
            self.0
                .pop_front()
                .ok_or_else(|| std::io::Error::other("script ran out"))
        }
    }

    fn key(code: KeyCode) -> Event {
        Event::Key(KeyEvent::new(code, KeyModifiers::NONE))
    }

    #[test]
    fn a_burst_of_keys_is_simulated_once() {
        let mut app = App::sample();
        let flights_before = app.simulations();
        let mut events = Script(
            (0..30)
                .map(|_| key(KeyCode::Right))
                .chain([key(KeyCode::Char('q'))])
                .collect(),
        );
        let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
        let dir = tempfile::tempdir().unwrap();
        run(
            &mut terminal,
            &mut app,
            &mut events,
            dir.path(),
            &AtomicBool::new(false),
        )
        .unwrap();
        assert!(app.quit);
        assert_eq!(app.throw.spin_hz, 21.0 + 30.0 * 0.5);
        // Thirty pending presses cost one simulation: of the state they lead to.
        assert_eq!(app.simulations() - flights_before, 1);
    }

    #[test]
    fn the_loop_saves_and_shows_where() {
        let mut app = App::sample();
        let mut events = Script([key(KeyCode::Char('s')), key(KeyCode::Char('q'))].into());
        let mut terminal = Terminal::new(TestBackend::new(100, 30)).unwrap();
        let dir = tempfile::tempdir().unwrap();
        run(
            &mut terminal,
            &mut app,
            &mut events,
            dir.path(),
            &AtomicBool::new(false),
        )
        .unwrap();
        assert!(dir.path().join("classic2d-throw-1.toml").exists());
        assert!(
            app.status.contains("classic2d-throw-1.toml"),
            "{}",
            app.status
        );
    }

    /// A signal sets the stop flag: the loop draws once and returns without reading the keys
    /// still waiting. (This test used to assert nothing: it passed as long as `run` returned.)
    #[test]
    fn a_stop_flag_ends_the_loop() {
        let mut app = App::sample();
        let spin_before = app.throw.spin_hz;
        let mut events = Script([key(KeyCode::Right), key(KeyCode::Char('s'))].into());
        let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
        let dir = tempfile::tempdir().unwrap();
        run(
            &mut terminal,
            &mut app,
            &mut events,
            dir.path(),
            &AtomicBool::new(true),
        )
        .unwrap();
        assert_eq!(events.0.len(), 2, "no key was read after the stop");
        assert_eq!(app.throw.spin_hz, spin_before);
        assert!(!app.quit, "stopped by the flag, not by a quit key");
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            0,
            "nothing saved"
        );
        let screen: String = terminal
            .backend()
            .buffer()
            .content
            .iter()
            .map(|c| c.symbol())
            .collect();
        assert!(
            screen.contains("comes back"),
            "the screen was drawn:\n{screen}"
        );
    }
}
