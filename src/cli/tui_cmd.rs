//! `boomsim` / `boomsim tui`: open the terminal UI on a scenario, or print the flight summary
//! when standard output is not a terminal. Sets the terminal up and always restores it: on quit,
//! on an error, on a panic (ratatui's hook), on Ctrl-C (a key in raw mode) and on SIGTERM, SIGHUP
//! or SIGINT (a flag the event loop watches).

use std::io::IsTerminal;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use anyhow::{Context, Result};
use clap::Args;

use super::output::{eprint_line, print};
use super::scenario::ScenarioArgs;
use super::simulate::text_report;
use crate::sim::Simulator;
use crate::tui::{self, App, TerminalEvents};

/// Options of the terminal UI.
#[derive(Debug, Clone, Default, Args)]
pub struct TuiArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Plain ASCII plots and borders, for terminals or fonts without Braille or box drawing.
    #[arg(long)]
    pub ascii: bool,
}

/// Sets `stop` when the process is asked to end (SIGTERM, SIGHUP, SIGINT), so that the event
/// loop restores the terminal and returns. Should the loop not get there within half a second
/// (crossterm 0.29 spins inside `poll` once the terminal has hung up, so the flag is never
/// looked at), the watcher restores what it can and ends the process itself with the usual
/// 128 + signal status: a closed SSH session never leaves a process spinning behind.
fn watch_signals(stop: &Arc<AtomicBool>) -> Result<()> {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        let mut signals = signal_hook::iterator::Signals::new([SIGTERM, SIGHUP, SIGINT])
            .context("cannot watch for signals")?;
        let stop = Arc::clone(stop);
        std::thread::spawn(move || {
            if let Some(signal) = signals.forever().next() {
                stop.store(true, Ordering::Relaxed);
                std::thread::sleep(Duration::from_millis(500));
                let _ = ratatui::try_restore();
                // A save interrupted half-way leaves no temporary file.
                crate::files::exit_removing_temporaries(128 + signal);
            }
        });
    }
    #[cfg(not(unix))]
    let _ = stop;
    Ok(())
}

/// Runs the terminal UI.
pub fn run(args: &TuiArgs) -> Result<()> {
    let scenario = args.scenario.resolve()?;
    if !std::io::stdout().is_terminal() {
        let boomerang = scenario.design.boomerang();
        let flight = Simulator::new(&boomerang, &scenario.config)?.fly(&scenario.throw)?;
        print(&text_report(&scenario, &boomerang, &flight))?;
        eprint_line(
            "boomsim: standard output is not a terminal, so here is the flight summary. \
             Run `boomsim` in a terminal (80x24 or larger) to open the interactive UI; \
             `boomsim simulate --help` lists the reports.",
        );
        return Ok(());
    }
    let mut app = App::new(scenario, args.ascii)?;
    let stop = Arc::new(AtomicBool::new(false));
    watch_signals(&stop)?;
    // Installs the panic hook that restores the terminal.
    let mut terminal = match ratatui::try_init() {
        Ok(t) => t,
        Err(e) => {
            ratatui::restore();
            return Err(e).context("cannot open the terminal UI");
        }
    };
    let result = tui::run(
        &mut terminal,
        &mut app,
        &mut TerminalEvents,
        Path::new("."),
        &stop,
    );
    let restored = ratatui::try_restore().context("cannot restore the terminal");
    result.and(restored)
}
