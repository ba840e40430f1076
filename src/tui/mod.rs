//! The terminal UI: tune a throw and a boomerang and watch the flight change, over SSH.
//!
//! The Elm architecture: [`App`](crate::tui::App) is the model, [`Message`](crate::tui::Message) what the user asked for,
//! [`App::update`](crate::tui::App::update) the state change (no terminal, no files), and `impl Widget for &App` (in
//! [`view`](crate::tui::view)) the drawing, with no side effects. [`keys`](crate::tui::keys) maps key presses and mouse events to
//! messages. [`run`](crate::tui::run) is the event loop: it waits for input, drains every pending event, applies
//! them, then hands the flight the new state needs to a [`worker`](crate::tui::worker) thread and redraws; while the
//! worker flies, keys keep working (q always quits) and the screen shows the last flight. A
//! search (`f`) runs on a second worker, so that the screen's flights never wait behind it; the
//! Map tab's maps and the flight box's "comes back in P% of throws" run there too, after a
//! search (which stops them while it runs), on a one-thread pool. When the flight is on screen
//! and no key is waiting, the worker works out the one-step preview of the selected slider. Saving and suspending are [`Effect`](crate::tui::Effect)s the loop carries out (through
//! [`save`](crate::tui::save) and the caller's [`Host`](crate::tui::Host)). Terminal set-up and restoring live in the `tui` command
//! (`cli::tui_cmd`); the loop here works on any ratatui backend, which is how the tests and the
//! benchmark drive it.

pub mod app;
pub mod catch_map;
pub mod keys;
pub mod save;
pub mod sliders;
pub mod view;
pub mod worker;

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use anyhow::{Result, anyhow};
use crossterm::event::Event;
use ratatui::Terminal;
use ratatui::backend::Backend;
use ratatui::layout::Rect;

pub use app::{App, Effect, Message, Panel};

use keys::KeyContext;
use view::layout::ScreenLayout;

impl App {
    /// Hands the model the screen as the view would draw it now at [`App::screen`] (as the event
    /// loop does after each draw), for a test or a benchmark that does not draw.
    pub fn hand_in_drawn(&mut self) {
        let drawn = view::drawn(self, self.screen);
        self.update(Message::Drawn(drawn));
    }

    /// The Map tab's map computed here and now, on the screen at [`App::screen`] (the screen
    /// handed in first, as a draw would).
    pub fn settle_map(&mut self) {
        self.settle();
        self.hand_in_drawn();
        self.settle_map_on_drawn();
    }
}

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

/// What the event loop needs from whoever owns the terminal.
pub trait Host {
    /// Gives the terminal back to the shell and stops the process until it is continued
    /// (`fg`); then takes the terminal again. The loop redraws everything afterwards.
    fn suspend(&mut self) -> Result<()>;
}

/// A host that cannot suspend (tests, benchmarks): Ctrl-Z says so.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoHost;

impl Host for NoHost {
    fn suspend(&mut self) -> Result<()> {
        Ok(())
    }
}

/// How often the loop looks at the stop flag while waiting for input.
const STOP_CHECK: Duration = Duration::from_millis(200);
/// How often the loop looks for the worker's result while it flies.
const WORKER_CHECK: Duration = Duration::from_millis(10);
/// How often a running search's flight count is redrawn.
const PROGRESS_EVERY: Duration = Duration::from_millis(150);

/// Runs the UI on `terminal` until the user quits, `stop` is set (a signal), or an error.
/// Saves go into `save_dir`.
pub fn run<B: Backend>(
    terminal: &mut Terminal<B>,
    app: &mut App,
    events: &mut impl EventSource,
    save_dir: &Path,
    stop: &AtomicBool,
    host: &mut dyn Host,
) -> Result<()> {
    // Flights on one thread; a search (which may take many flights) on another, so that the
    // screen's flights never wait behind it.
    let worker = worker::Worker::start();
    let searcher = worker::Worker::start();
    let draw = |terminal: &mut Terminal<B>, app: &mut App| -> Result<()> {
        let size = terminal
            .size()
            .map_err(|e| anyhow!("cannot read the terminal's size: {e}"))?;
        app.screen = Rect::new(0, 0, size.width, size.height);
        terminal
            .draw(|frame| frame.render_widget(&*app, frame.area()))
            .map_err(|e| anyhow!("cannot draw: {e}"))?;
        Ok(())
    };
    let mut last_progress = std::time::Instant::now();
    let mut shown_map = None;
    loop {
        // The flight of the new state, or (with nothing waiting) the preview.
        if app.is_stale() || !events.poll(Duration::ZERO)? {
            while let Some(job) = app.next_job() {
                // Maps and the forgiveness go beside the searches (which stop them while they
                // run), so that the screen's flights never wait for one.
                if matches!(
                    job.kind,
                    app::JobKind::Search { .. }
                        | app::JobKind::Map { .. }
                        | app::JobKind::Forgiveness { .. }
                ) {
                    searcher.submit(job);
                } else {
                    worker.submit(job);
                }
            }
        }
        draw(terminal, app)?;
        // The screen as drawn, handed to the model: when it changes what the model needs (a map
        // of another size), the jobs are handed out and the screen drawn again at once.
        let drawn = view::drawn(app, app.screen);
        let reschedule = app.update(Message::Drawn(drawn)) == Some(Effect::Reschedule);
        if app.quit || stop.load(Ordering::Relaxed) {
            return Ok(());
        }
        if reschedule {
            continue;
        }
        // Wait for a key, a signal or the worker's result.
        loop {
            if let Some(result) = worker.try_result().or_else(|| searcher.try_result()) {
                app.accept(result);
                break;
            }
            let wait = if worker.busy() || searcher.busy() {
                WORKER_CHECK
            } else {
                STOP_CHECK
            };
            if events.poll(wait)? {
                break;
            }
            // A running search's count of flights, and a map's count of cells, a few times a
            // second.
            if searcher.busy() && last_progress.elapsed() >= PROGRESS_EVERY {
                let map_now = app.map_progress();
                if app.show_search_progress() || map_now != shown_map {
                    shown_map = map_now;
                    last_progress = std::time::Instant::now();
                    break;
                }
            }
            if stop.load(Ordering::Relaxed) {
                return Ok(());
            }
        }
        // Everything that is waiting; the next turn flies the state it leads to.
        while events.poll(Duration::ZERO)? {
            let event = events.read()?;
            // Clicks become messages through the layout of the screen as it is now.
            let message = {
                let layout = ScreenLayout::new(app, app.screen);
                let target = |column, row| view::target_at(app, &layout, column, row);
                keys::event_message(&event, KeyContext::of(app), target)
            };
            let Some(message) = message else {
                continue;
            };
            match app.update(message) {
                Some(Effect::Save) => {
                    let saved = save::save(save_dir, &app.design, &app.tuning, &app.throw)
                        .map(|s| s.files())
                        .map_err(|e| format!("{e:#}"));
                    app.update(Message::Saved(saved));
                }
                Some(Effect::Reschedule) | None => {}
                Some(Effect::Suspend) => {
                    host.suspend()?;
                    terminal
                        .clear()
                        .map_err(|e| anyhow!("cannot redraw after suspend: {e}"))?;
                    app.update(Message::Close);
                    app.status = "back from suspend (Ctrl-Z suspends, fg resumes)".to_string();
                }
            }
            if app.quit {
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

    fn run_script(app: &mut App, events: Vec<Event>, dir: &Path) {
        let mut terminal = Terminal::new(TestBackend::new(100, 30)).unwrap();
        let stop = AtomicBool::new(false);
        let mut script = Script(events.into());
        // The loop returns when the app quits; a script that ends without quitting sets the
        // stop flag, as a signal would.
        struct Stopping<'a>(&'a mut Script, &'a AtomicBool);
        impl EventSource for Stopping<'_> {
            fn poll(&mut self, t: Duration) -> std::io::Result<bool> {
                let ready = self.0.poll(t)?;
                if !ready {
                    self.1.store(true, Ordering::Relaxed);
                }
                Ok(ready)
            }
            fn read(&mut self) -> std::io::Result<Event> {
                self.0.read()
            }
        }
        run(
            &mut terminal,
            app,
            &mut Stopping(&mut script, &stop),
            dir,
            &stop,
            &mut NoHost,
        )
        .unwrap();
    }

    #[test]
    fn a_burst_of_keys_is_simulated_once() {
        let mut app = App::sample();
        let flights_before = app.simulations();
        let events = (0..30)
            .map(|_| key(KeyCode::Right))
            .chain([key(KeyCode::Char('q')), key(KeyCode::Char('y'))])
            .collect();
        let dir = tempfile::tempdir().unwrap();
        run_script(&mut app, events, dir.path());
        assert!(app.quit);
        assert_eq!(app.throw.spin_hz, 21.0 + 30.0 * 0.5);
        // Thirty pending presses cost at most one flight: of the state they lead to (the quit
        // may come before the worker is done with it).
        assert!(app.simulations() - flights_before <= 1);
    }

    #[test]
    fn the_loop_saves_and_shows_where() {
        let mut app = App::sample();
        let dir = tempfile::tempdir().unwrap();
        run_script(
            &mut app,
            vec![key(KeyCode::Char('s')), key(KeyCode::Char('q'))],
            dir.path(),
        );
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
    fn q_with_unsaved_changes_asks_and_esc_stays() {
        let mut app = App::sample();
        let dir = tempfile::tempdir().unwrap();
        run_script(
            &mut app,
            vec![
                key(KeyCode::Right),
                key(KeyCode::Char('q')),
                key(KeyCode::Esc),
                key(KeyCode::Esc),
                key(KeyCode::Char('q')),
            ],
            dir.path(),
        );
        // The first q asked, Esc closed the question, the second Esc only said what it does;
        // the last q asked again.
        assert!(!app.quit, "Esc never quits");
        assert_eq!(
            app.overlay,
            app::Overlay::Confirm(app::Question::Quit),
            "{}",
            app.status
        );
    }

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
            &mut NoHost,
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
